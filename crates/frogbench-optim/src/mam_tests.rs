//! MAM (and the library around it) on analytic problems with known optima; tolerances are
//! stated per test (relative to the optimum's objective, or as a fraction of each range).

use super::testproblems::*;
use super::*;

fn run(p: &dyn Problem, x0: &[f64]) -> OptimResult {
    Mam::default().minimise(p, x0, &mut NoObserver).unwrap()
}

/// Largest coordinate distance as a fraction of the variable's range.
fn dist(a: &[f64], b: &[f64], vars: &[DesignVariable]) -> f64 {
    a.iter()
        .zip(b)
        .zip(vars)
        .map(|((a, b), v)| ((a - b) / v.range()).abs())
        .fold(0.0, f64::max)
}

#[test]
fn unconstrained_convex_minimum_inside_the_box() {
    let p = quadratic3();
    let r = run(&p, &p.x0);
    assert_eq!(r.termination, Termination::Converged);
    // Tolerance: f within 0.2 % of f* = 1, x within 2 % of each range.
    assert!(r.best.objective - p.f_star < 2e-3, "{}", r.best.objective);
    assert!(dist(&r.best_x, &p.x_star, &p.vars) < 0.02, "{:?}", r.best_x);
    assert!(r.evaluations < 80);
}

#[test]
fn variable_with_negative_lower_bound() {
    let p = negative_lambda();
    let r = run(&p, &p.x0);
    assert!(r.best.objective - p.f_star < 2e-3, "{}", r.best.objective);
    assert!(dist(&r.best_x, &p.x_star, &p.vars) < 0.02, "{:?}", r.best_x);
    assert!(r.best_x[1] < 0.0);
}

#[test]
fn two_bar_truss_active_stress_constraint() {
    let p = two_bar_truss();
    let r = run(&p, &p.x0);
    assert!(r.feasible);
    // Tolerance: f within 0.1 % of f* = 1.50865, x within 1 % of each range, g1 active to 1 %.
    assert!(
        (r.best.objective - p.f_star).abs() < 1e-3 * p.f_star,
        "{}",
        r.best.objective
    );
    assert!(dist(&r.best_x, &p.x_star, &p.vars) < 0.01, "{:?}", r.best_x);
    assert!((r.best.constraints[0] - 1.0).abs() < 0.01);
}

#[test]
fn monomial_problem_solved_exactly() {
    let p = monomial_area();
    let r = run(&p, &p.x0);
    // Every approximation is exact, so the LP sub-problem finds the analytic optimum.
    assert!(
        (r.best.objective - p.f_star).abs() < 1e-9,
        "{}",
        r.best.objective
    );
    assert!(dist(&r.best_x, &p.x_star, &p.vars) < 1e-6);
    assert!(r.feasible);
}

#[test]
fn cantilever_beam_five_variables() {
    let p = cantilever_beam();
    let r = run(&p, &p.x0);
    assert!(r.feasible);
    // Tolerance: f within 0.5 % of f* = 1.33996.
    assert!(
        (r.best.objective - p.f_star).abs() < 5e-3 * p.f_star,
        "{}",
        r.best.objective
    );
}

#[test]
fn noisy_objective() {
    // 1 % seeded uniform noise on the objective.
    let p = Noisy {
        inner: quadratic3(),
        sigma: 0.01,
        seed: 7,
    };
    let r = run(&p, &p.inner.x0);
    let f_true = p.inner.evaluate(&r.best_x).objective;
    // Tolerance: the true objective within 3 % of f* = 1, x within 10 % of each range.
    assert!(f_true - 1.0 < 0.03, "{f_true}");
    assert!(
        dist(&r.best_x, &p.inner.x_star, &p.inner.vars) < 0.1,
        "{:?}",
        r.best_x
    );
}

#[test]
fn reproducible_from_a_seed() {
    let p = Noisy {
        inner: two_bar_truss(),
        sigma: 0.005,
        seed: 3,
    };
    // Everything but the wall times is identical.
    let untimed = |mut m: MultiStartResult| {
        for r in &mut m.runs {
            for it in &mut r.history.iterations {
                it.optimiser_seconds = 0.0;
                it.evaluation_seconds = 0.0;
            }
        }
        m
    };
    let a = untimed(multi_start(&Mam::default(), &p, None, 3, 42).unwrap());
    let b = untimed(multi_start(&Mam::default(), &p, None, 3, 42).unwrap());
    assert_eq!(a, b);
    let c = multi_start(&Mam::default(), &p, None, 3, 43).unwrap();
    assert_ne!(a.starts, c.starts);
    assert!(a.best_run().feasible);
    assert!((a.best_run().best.objective - 1.5087).abs() < 0.02);
}

#[test]
fn failures_are_reported_not_panicking() {
    // "Derails" wherever x1 > 3: the plan and candidates there come back as failures.
    let p = Failing {
        inner: quadratic3(),
        index: 0,
        above: 3.0,
    };
    let r = run(&p, &[2.9, 2.5, 1.5]);
    assert!(r
        .history
        .points()
        .any(|q| q.failed.as_deref() == Some("derailed")));
    assert!(r.best.objective - 1.0 < 5e-3, "{}", r.best.objective);
    // A start where everything fails is an error, not a panic.
    let all = Failing {
        inner: quadratic3(),
        index: 0,
        above: 0.0,
    };
    assert!(matches!(
        Mam::default().minimise(&all, &[2.0, 1.0, 3.0], &mut NoObserver),
        Err(OptimError::NoSuccessfulEvaluation(_))
    ));
    // Bad input is a typed error.
    assert!(Mam::default()
        .minimise(&p, &[9.0, 1.0, 1.0], &mut NoObserver)
        .is_err());
    let bad = MamSettings {
        shrink_factor: 1.5,
        ..Default::default()
    };
    assert!(Mam::new(bad)
        .minimise(&p, &[2.0, 1.0, 3.0], &mut NoObserver)
        .is_err());
}

#[test]
fn observer_history_toml_and_caps() {
    let p = two_bar_truss();
    let mut seen = Vec::new();
    let mut obs = |r: &IterationRecord| seen.push((r.iteration, r.evaluations, r.size));
    let r = Mam::default().minimise(&p, &p.x0, &mut obs).unwrap();
    assert_eq!(seen.len(), r.iterations);
    assert_eq!(seen.last().unwrap().1, r.evaluations);
    assert_eq!(r.history.points().count(), r.evaluations);
    let text = r.history.to_toml().unwrap();
    assert_eq!(History::from_toml(&text).unwrap(), r.history);
    let capped = MamSettings {
        max_evaluations: 12,
        ..Default::default()
    };
    let r = Mam::new(capped)
        .minimise(&p, &p.x0, &mut NoObserver)
        .unwrap();
    assert!(r.evaluations <= 12);
    assert_eq!(r.termination, Termination::EvaluationCap);
}

#[test]
fn cobyla_baseline_same_interface() {
    let p = two_bar_truss();
    let r = Cobyla::default()
        .minimise(&p, &p.x0, &mut NoObserver)
        .unwrap();
    assert!(r.feasible && (r.best.objective - p.f_star).abs() < 1e-3 * p.f_star);
    let n = evaluations_to_accuracy(&r.history, p.f_star, 1e-3 * p.f_star, 1e-6).unwrap();
    assert!(n <= r.evaluations);
    let m = run(&p, &p.x0);
    assert!(evaluations_to_accuracy(&m.history, p.f_star, 1e-3 * p.f_star, 1e-6).is_some());
}

struct Bi;
impl BiObjectiveProblem for Bi {
    fn variables(&self) -> Vec<DesignVariable> {
        vec![DesignVariable::new("x", 0.1, 3.0, "")]
    }
    fn constraint_names(&self) -> Vec<String> {
        vec![]
    }
    fn evaluate2(&self, x: &[f64]) -> BiEvaluation {
        BiEvaluation {
            objectives: [1.0 + x[0] * x[0], 1.0 + (x[0] - 2.0).powi(2)],
            constraints: vec![],
            failed: None,
        }
    }
}

#[test]
fn weight_sweep_gives_the_convex_front() {
    let w: Vec<[f64; 2]> = [0.2, 0.5, 0.8].iter().map(|&a| [a, 1.0 - a]).collect();
    let s = weight_sweep(&Mam::default(), &Bi, &w, Some(&[1.0]), 1, 5).unwrap();
    for p in &s.points {
        // Minimiser of w1 x^2 + w2 (x - 2)^2 is x = 2 w2; within 2 % of the range.
        assert!((p.x[0] - 2.0 * p.weights[1]).abs() < 0.06, "{p:?}");
    }
    assert_eq!(s.pareto.len(), 3);
}

/// Stops after `after` iterations.
struct StopAfter {
    seen: usize,
    after: usize,
}

impl Observer for StopAfter {
    fn observe(&mut self, _r: &IterationRecord) {
        self.seen += 1;
    }
    fn stop_requested(&self) -> bool {
        self.seen >= self.after
    }
}

#[test]
fn a_stop_request_ends_both_methods_with_the_best_so_far() {
    let p = quadratic3();
    let x0 = p.x0.clone();
    let mut obs = StopAfter { seen: 0, after: 2 };
    let r = Mam::default().minimise(&p, &x0, &mut obs).unwrap();
    assert_eq!(r.termination, Termination::Stopped);
    assert_eq!(r.iterations, 2);
    assert_eq!(r.history.iterations.len(), 2);
    assert_eq!(r.history.termination, Some(Termination::Stopped));
    let mut obs = StopAfter { seen: 0, after: 5 };
    let r = Cobyla::default().minimise(&p, &x0, &mut obs).unwrap();
    assert_eq!(r.termination, Termination::Stopped);
    // No evaluation after the request is recorded.
    assert_eq!(r.evaluations, 5);
    assert!(r.best.objective <= p.evaluate(&x0).objective);
}

#[test]
fn parallel_starts_report_each_run_whole_and_match_one_thread() {
    // multi_start runs its starts in parallel: through `Observed` every run's records still
    // arrive together (a new run where iteration == 0, iterations counting up within it), one
    // run per start, and the result equals a run on a one-thread pool (the same seed).
    use crate::Observed;
    use std::sync::Mutex;
    let p = Noisy {
        inner: two_bar_truss(),
        sigma: 0.005,
        seed: 3,
    };
    let seen: Mutex<Vec<usize>> = Mutex::new(Vec::new());
    let mam = Mam::default();
    let observed = Observed::new(&mam, |r: &IterationRecord| {
        seen.lock().unwrap().push(r.iteration)
    });
    let parallel = multi_start(&observed, &p, None, 4, 42).unwrap();
    drop(observed);
    let seen = seen.into_inner().unwrap();
    let mut runs: Vec<Vec<usize>> = Vec::new();
    for it in seen {
        if it == 0 {
            runs.push(Vec::new());
        }
        runs.last_mut()
            .expect("the first record starts a run")
            .push(it);
    }
    assert_eq!(runs.len(), 4);
    for r in &runs {
        assert!(r.iter().enumerate().all(|(k, &it)| k == it), "{r:?}");
    }
    let mut lengths: Vec<usize> = runs.iter().map(Vec::len).collect();
    let mut expected: Vec<usize> = parallel
        .runs
        .iter()
        .map(|r| r.history.iterations.len())
        .collect();
    lengths.sort_unstable();
    expected.sort_unstable();
    assert_eq!(lengths, expected);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| multi_start(&Mam::default(), &p, None, 4, 42).unwrap());
    let objectives = |m: &MultiStartResult| {
        m.runs
            .iter()
            .map(|r| (r.best.objective, r.evaluations))
            .collect::<Vec<_>>()
    };
    assert_eq!(objectives(&parallel), objectives(&one));
    assert_eq!(parallel.best, one.best);
}

#[test]
fn a_cancel_flag_ends_a_multi_start_and_a_sweep_after_the_current_iteration() {
    use crate::Observed;
    use std::sync::atomic::{AtomicBool, Ordering};
    let p = quadratic3();
    let flag = AtomicBool::new(false);
    // The flag is raised by the first evaluation of any start (as an interrupt arrives while
    // the starts evaluate), so that every start begun sees it within its first iteration,
    // whatever the threads' timing.
    let raising = RaiseOnEvaluate {
        inner: &p,
        flag: &flag,
    };
    let mam = Mam::default();
    let observed = Observed::new(&mam, |_r: &IterationRecord| {}).with_stop(&flag);
    // The starts run in parallel: those begun before the first one stopped (at most one per
    // thread) stop after their current iteration, none begins after it. On one thread exactly
    // one runs.
    let ms = multi_start(&observed, &raising, Some(&p.x0), 3, 42).unwrap();
    assert!(
        ms.runs.len() <= rayon::current_num_threads().min(3),
        "{}",
        ms.runs.len()
    );
    assert!(ms
        .runs
        .iter()
        .all(|r| r.termination == Termination::Stopped));
    flag.store(false, Ordering::Relaxed);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let ms = one.install(|| multi_start(&observed, &raising, Some(&p.x0), 3, 42).unwrap());
    assert_eq!(ms.runs.len(), 1, "no start after the stop");
    assert_eq!(ms.runs[0].termination, Termination::Stopped);
    assert_eq!(ms.runs[0].iterations, 1);
    assert!(ms.best_run().best.objective <= p.evaluate(&p.x0).objective);
    let w: Vec<[f64; 2]> = [0.2, 0.5, 0.8].iter().map(|&a| [a, 1.0 - a]).collect();
    flag.store(false, Ordering::Relaxed);
    let observed = Observed::new(&mam, |_r: &IterationRecord| {
        flag.store(true, Ordering::Relaxed)
    })
    .with_stop(&flag);
    let s = weight_sweep(&observed, &Bi, &w, Some(&[1.0]), 2, 5).unwrap();
    assert_eq!(s.points.len(), 1, "no pair after the stop");
}

/// A problem that raises `flag` whenever it is evaluated (an interrupt during the evaluations).
struct RaiseOnEvaluate<'a> {
    inner: &'a Analytic,
    flag: &'a std::sync::atomic::AtomicBool,
}

impl Problem for RaiseOnEvaluate<'_> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.flag.store(true, std::sync::atomic::Ordering::Relaxed);
        self.inner.evaluate(x)
    }
}

/// A problem whose batches go "elsewhere" (as the Slurm executor sends them to a job array):
/// here a recorder that evaluates them itself, in reverse order to catch a lost ordering.
struct Elsewhere<'a> {
    inner: &'a Analytic,
    batches: std::sync::Mutex<Vec<usize>>,
}

impl Problem for Elsewhere<'_> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, _: &[f64]) -> Evaluation {
        Evaluation::failure("evaluated here, not elsewhere")
    }
    fn evaluate_elsewhere(&self, points: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        self.batches.lock().unwrap().push(points.len());
        let mut out: Vec<(usize, Evaluation)> = points
            .iter()
            .enumerate()
            .rev()
            .map(|(i, x)| (i, self.inner.evaluate(x)))
            .collect();
        out.sort_by_key(|(i, _)| *i);
        Some(out.into_iter().map(|(_, e)| e).collect())
    }
}

#[test]
fn batches_sent_elsewhere_give_the_same_run_as_evaluating_here() {
    let p = two_bar_truss();
    let here = run(&p, &p.x0);
    let away = Elsewhere {
        inner: &p,
        batches: std::sync::Mutex::new(Vec::new()),
    };
    let there = run(&away, &p.x0);
    assert_eq!(here.best_x, there.best_x);
    assert_eq!(here.best, there.best);
    assert_eq!(here.evaluations, there.evaluations);
    let batches = away.batches.lock().unwrap();
    assert_eq!(
        batches.iter().sum::<usize>(),
        there.evaluations,
        "{batches:?}"
    );
    // MAM's first plan is one batch of several points (the design of experiments).
    assert!(batches[0] > 1, "{batches:?}");
}
