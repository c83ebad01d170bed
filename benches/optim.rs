//! MAM against the COBYLA baseline on the analytic problems (evaluations to reach a stated
//! accuracy, printed as a table), and the optimiser's own overhead per iteration against
//! evaluations of a simulated cost (printed), plus criterion timings of whole cheap runs.
//!
//! Accuracy: a feasible point (g <= 1 + 1e-6) with a true objective `f <= f* + 1e-3 |f*|`.
//!
//! Group `elasticity_benches`: the same comparison on problem IV (track elasticity on the FE
//! track model; about a minute), and one problem-IV evaluation on the pooled simulator against
//! a new one.

use criterion::{criterion_group, criterion_main, Criterion};
use frogbench_optim::testproblems::*;
use frogbench_optim::{
    evaluate_batch, evaluations_to_accuracy, multi_start, Cobyla, DesignVariable, Evaluation, Mam,
    MamSettings, NoObserver, OptimResult, Optimiser, Problem,
};
use std::time::{Duration, Instant};

/// Evaluations until the history first holds a feasible point within the accuracy, judged on
/// the noiseless problem `truth` (the same as the optimised one unless noise was added).
fn to_accuracy(r: &OptimResult, truth: &Analytic) -> Option<usize> {
    let tol = 1e-3 * truth.f_star.abs();
    r.history.points().enumerate().find_map(|(i, p)| {
        let e = truth.evaluate(&p.x);
        (p.failed.is_none() && e.is_feasible(1e-6) && e.objective <= truth.f_star + tol)
            .then_some(i + 1)
    })
}

fn table() {
    println!(
        "\nEvaluations to reach f <= f* + 1e-3|f*| (feasible); total evaluations; final true f"
    );
    println!(
        "{:<26} {:>9} {:>9} {:>11} | {:>9} {:>9} {:>11} | ratio",
        "problem", "MAM acc", "MAM tot", "MAM f", "COB acc", "COB tot", "COB f"
    );
    let mam = Mam::default();
    let cob = Cobyla::default();
    let cases: Vec<(String, Analytic, Option<f64>)> = [
        quadratic3(),
        negative_lambda(),
        two_bar_truss(),
        monomial_area(),
        cantilever_beam(),
    ]
    .into_iter()
    .flat_map(|p| {
        vec![
            (p.name.to_string(), p.clone(), None),
            (format!("{} +1% noise", p.name), p, Some(0.01)),
        ]
    })
    .collect();
    for (name, p, noise) in cases {
        let run = |o: &dyn Optimiser| -> OptimResult {
            match noise {
                None => o.minimise(&p, &p.x0, &mut NoObserver),
                Some(s) => o.minimise(
                    &Noisy {
                        inner: p.clone(),
                        sigma: s,
                        seed: 11,
                    },
                    &p.x0,
                    &mut NoObserver,
                ),
            }
            .expect("run")
        };
        let (a, b) = (run(&mam), run(&cob));
        let (na, nb) = (to_accuracy(&a, &p), to_accuracy(&b, &p));
        let fmt = |n: Option<usize>| n.map_or("-".to_string(), |n| n.to_string());
        let ratio = match (na, nb) {
            (Some(x), Some(y)) => format!("{:.2}", x as f64 / y as f64),
            _ => "-".into(),
        };
        println!(
            "{:<26} {:>9} {:>9} {:>11.6} | {:>9} {:>9} {:>11.6} | {}",
            name,
            fmt(na),
            a.evaluations,
            p.evaluate(&a.best_x).objective,
            fmt(nb),
            b.evaluations,
            p.evaluate(&b.best_x).objective,
            ratio
        );
    }
}

/// A separable quadratic in 44 variables (the size of problem IV, every sleeper independent).
struct Quadratic44;
impl Problem for Quadratic44 {
    fn variables(&self) -> Vec<DesignVariable> {
        (0..44)
            .map(|i| DesignVariable::new(&format!("k{i}"), 10.0, 200.0, "MN/m"))
            .collect()
    }
    fn constraint_names(&self) -> Vec<String> {
        vec!["g".into()]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let f = 1.0
            + x.iter()
                .enumerate()
                .map(|(i, v)| ((v - 60.0 - i as f64) / 100.0).powi(2))
                .sum::<f64>();
        Evaluation::ok(f, vec![x.iter().sum::<f64>() / (44.0 * 150.0)])
    }
}

fn overhead() {
    println!("\nOptimiser overhead against evaluations of a simulated cost (busy wait)");
    println!(
        "{:<28} {:>6} {:>6} {:>12} {:>14} {:>10}",
        "problem", "evals", "iters", "eval wall s", "overhead ms/it", "overhead %"
    );
    for ms in [10u64, 50] {
        for (name, p, x0, iters) in [
            (
                "two_bar_truss",
                Box::new(two_bar_truss()) as Box<dyn Problem>,
                two_bar_truss().x0,
                60,
            ),
            (
                "cantilever_beam",
                Box::new(cantilever_beam()),
                cantilever_beam().x0,
                60,
            ),
            (
                "quadratic44 (10 iterations)",
                Box::new(Quadratic44),
                vec![150.0; 44],
                10,
            ),
        ] {
            if ms == 50 && name.starts_with("quadratic44") {
                continue;
            }
            let costly = Costly {
                inner: p,
                cost: Duration::from_millis(ms),
            };
            let s = MamSettings {
                max_iterations: iters,
                ..Default::default()
            };
            let r = Mam::new(s)
                .minimise(&costly, &x0, &mut NoObserver)
                .expect("run");
            let ev: f64 = r
                .history
                .iterations
                .iter()
                .map(|i| i.evaluation_seconds)
                .sum();
            let op: f64 = r
                .history
                .iterations
                .iter()
                .map(|i| i.optimiser_seconds)
                .sum();
            println!(
                "{:<28} {:>6} {:>6} {:>12.3} {:>14.3} {:>9.3}%   ({ms} ms per evaluation)",
                name,
                r.evaluations,
                r.iterations,
                ev,
                1e3 * op / r.iterations as f64,
                100.0 * op / ev
            );
        }
    }
}

fn runs(c: &mut Criterion) {
    table();
    overhead();
    let p = two_bar_truss();
    c.bench_function("mam two_bar_truss whole run (cheap evaluations)", |b| {
        b.iter(|| {
            Mam::default()
                .minimise(&p, &p.x0, &mut NoObserver)
                .unwrap()
                .evaluations
        })
    });
    c.bench_function("cobyla two_bar_truss whole run (cheap evaluations)", |b| {
        b.iter(|| {
            Cobyla::default()
                .minimise(&p, &p.x0, &mut NoObserver)
                .unwrap()
                .evaluations
        })
    });
    let s = MamSettings {
        max_iterations: 5,
        ..Default::default()
    };
    c.bench_function("mam quadratic44 5 iterations (cheap evaluations)", |b| {
        b.iter(|| {
            Mam::new(s.clone())
                .minimise(&Quadratic44, &[150.0; 44], &mut NoObserver)
                .unwrap()
                .evaluations
        })
    });
}

/// Evaluations until the runs (in order, one after the other) first hold a feasible point with
/// `f <= f_star + tol`, counting every evaluation of the earlier runs.
fn starts_to_accuracy(runs: &[OptimResult], f_star: f64, tol: f64) -> Option<usize> {
    let mut before = 0;
    for r in runs {
        if let Some(n) = evaluations_to_accuracy(&r.history, f_star, tol, 1e-6) {
            return Some(before + n);
        }
        before += r.evaluations;
    }
    None
}

/// Problem IV (leading-bogie passage, `LEADING_BOGIE_DURATION_S`): MAM and COBYLA from the
/// same three starts (the reference and two seeded random points, seed 7), evaluations to reach
/// `f <= f* + 1e-3 f*` (f*: for homogeneous pads a 1 MN/m scan of the Ur-active boundary, for
/// pads + USPs the best point either method found), totals, and the optimiser's own time as a
/// fraction of the evaluation time.
fn elasticity_table() {
    use frogbench_study::problems::elasticity::*;
    use frogbench_study::problems::ModelProblem;
    let session = frogbench_study::session::Session::default_session();
    let o = ElasticityOptions {
        duration_s: Some(LEADING_BOGIE_DURATION_S),
    };
    println!(
        "\nProblem IV (leading-bogie passage), 3 starts (reference + 2 seeded), accuracy 1e-3 f*"
    );
    println!(
        "{:<10} {:>8} | {:>7} {:>7} {:>9} {:>7} {:>9} | {:>7} {:>7} {:>9} {:>7} {:>9} | ratio",
        "variant",
        "f*",
        "MAM acc",
        "MAM tot",
        "MAM f",
        "wall s",
        "overhead",
        "COB acc",
        "COB tot",
        "COB f",
        "wall s",
        "overhead"
    );
    for v in [
        ElasticityVariant::HomogeneousPads,
        ElasticityVariant::PadsAndUsps,
    ] {
        let p = ElasticityProblem::from_session_with(&session, std::path::Path::new("."), v, &o)
            .expect("problem IV");
        let x0 = p.reference_point();
        let mut results = Vec::new();
        for opt in [&Mam::default() as &dyn Optimiser, &Cobyla::default()] {
            let t = Instant::now();
            let r = multi_start(opt, &p, Some(&x0), 3, 7).expect("multi-start");
            results.push((r, t.elapsed().as_secs_f64()));
        }
        let best_found = results
            .iter()
            .map(|(r, _)| r.best_run().best.objective)
            .fold(f64::INFINITY, f64::min);
        let f_star = if v == ElasticityVariant::HomogeneousPads {
            let scan: Vec<Vec<f64>> = (100..=130).map(|k| vec![k as f64]).collect();
            evaluate_batch(&p, &scan)
                .iter()
                .filter(|e| e.is_feasible(1e-6))
                .map(|e| e.objective)
                .fold(best_found, f64::min)
        } else {
            best_found
        };
        let tol = 1e-3 * f_star;
        let mut cols = Vec::new();
        let mut acc = Vec::new();
        for (r, wall) in &results {
            let n = starts_to_accuracy(&r.runs, f_star, tol);
            let it = r.runs.iter().flat_map(|r| r.history.iterations.iter());
            let (ev, op) = it.fold((0.0, 0.0), |(e, o), i| {
                (e + i.evaluation_seconds, o + i.optimiser_seconds)
            });
            acc.push(n);
            cols.push(format!(
                "{:>7} {:>7} {:>9.5} {:>7.1} {:>8.3}%",
                n.map_or("-".to_string(), |n| n.to_string()),
                r.evaluations(),
                r.best_run().best.objective,
                wall,
                100.0 * op / ev
            ));
        }
        let ratio = match (acc[0], acc[1]) {
            (Some(a), Some(b)) => format!("{:.2}", a as f64 / b as f64),
            _ => "-".into(),
        };
        println!(
            "{:<10} {:>8.5} | {} | {} | {}",
            v.to_string(),
            f_star,
            cols[0],
            cols[1],
            ratio
        );
        for (r, _) in &results {
            let b = r.best_run();
            println!("    {:<7} best x {:?}", b.method, b.best_x);
        }
    }
}

/// One passage of problem IV's homogeneous-pad design at 114 MN/m (full 0.61 s): a new
/// simulator per passage (what `ElasticityProblem::evaluate` does) against a kept `Simulator`
/// whose symbolic factorisation `set_model` re-uses (what a pool of simulators would save).
fn elasticity(c: &mut Criterion) {
    use frogbench_models::track::fe::{simulate, Simulator};
    use frogbench_study::data::fe_case::reference_case;
    use frogbench_study::problems::elasticity::*;
    elasticity_table();
    let session = frogbench_study::session::Session::default_session();
    let v = ElasticityVariant::HomogeneousPads;
    let p = ElasticityProblem::from_session(&session, std::path::Path::new("."), v)
        .expect("problem IV");
    let case = reference_case().expect("case");
    let (veh, traj, st) = (
        case.vehicle.expect("vehicle"),
        case.trajectory.expect("trajectory"),
        case.settings.expect("run"),
    );
    let (soft, stiff) = (
        p.model_at(&[114.0]).expect("model"),
        p.model_at(&[120.0]).expect("model"),
    );
    c.bench_function("problem IV passage, new simulator", |b| {
        b.iter(|| simulate(&soft, &veh, &traj, &st).expect("run").p1)
    });
    let mut sim = Simulator::new(&soft, st.time_step, st.newmark).expect("simulator");
    let mut flip = false;
    c.bench_function("problem IV passage, kept simulator (set_model)", |b| {
        b.iter(|| {
            flip = !flip;
            sim.set_model(if flip { &stiff } else { &soft })
                .expect("edit");
            sim.run(&veh, &traj, &st).expect("run").p1
        })
    });
}

criterion_group! {
    name = elasticity_benches;
    config = Criterion::default().sample_size(10).measurement_time(Duration::from_secs(3));
    targets = elasticity
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(Duration::from_secs(3));
    targets = runs
}
criterion_main!(benches, elasticity_benches);
