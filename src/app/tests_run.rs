//! Starting, following, stopping and storing an optimisation from the optimisation view, as
//! pure functions: the background run itself is the `tui`'s; here its reports arrive as
//! actions.

use super::tests::{app, key};
use super::*;
use frogbench_optim::{DesignVariable, History, IterationRecord};
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::{HistoryEntry as Entry, OptimiseRequest, Optimised, ProblemKind};

fn started(fx: &[Effect]) -> Option<&OptimiseRequest> {
    fx.iter().find_map(|e| match e {
        Effect::StartOptimisation(r) => Some(r.as_ref()),
        _ => None,
    })
}

fn record(iteration: usize, evaluations: usize, best: f64, feasible: bool) -> IterationRecord {
    IterationRecord {
        iteration,
        evaluations,
        best_objective: best,
        best_feasible: feasible,
        ..IterationRecord::default()
    }
}

/// A finished two-start run of problem II whose variables are in m (as the problem keeps
/// them); start 2 is the best, at h 10 mm, t 2.5 mm, lambda 0.4.
fn finished_bspline() -> Optimised {
    let mut h = optim::synthetic_history();
    h.variables = vec![
        DesignVariable::new("h", 0.005, 0.014, "m"),
        DesignVariable::new("t", 0.0, 0.006, "m"),
        DesignVariable::new("lambda", -0.2, 1.0, ""),
    ];
    for it in &mut h.iterations {
        it.best_x[0] /= 1e3;
        it.best_x[1] /= 1e3;
    }
    let session = Session::default_session();
    Optimised {
        entry: Entry {
            kind: "workbench".into(),
            problem: h.problem.clone(),
            method: "mam".into(),
            seed: 1,
            starts: 2,
            best_run: 1,
            best_objective: 0.93,
            feasible: true,
            weights: None,
            best_x: vec![0.010, 0.0025, 0.4],
            runs: vec![h.clone(), h],
            sweep: None,
        },
        best_session: session,
    }
}

#[test]
fn g_starts_the_chosen_problem_on_the_session_and_g_again_asks_it_to_stop() {
    let mut a = app();
    key(&mut a, Key::ch('3')); // the optimisation view's keys
    assert_eq!(a.optim.problem, ProblemKind::Bspline);
    let fx = key(&mut a, Key::ch('g'));
    let req = started(&fx).expect("a start effect");
    assert_eq!(req.kind, ProblemKind::Bspline);
    assert_eq!(req.session, *a.session);
    assert_eq!(req.starts, ProblemKind::Bspline.default_starts());
    assert_eq!(a.view, View::Optimisation);
    let run = a.optim.running.as_ref().unwrap();
    assert_eq!((run.start, run.evaluations, run.stopping), (0, 0, false));
    // The second press stops it; the run stays until its report of the end arrives.
    let fx = key(&mut a, Key::ch('g'));
    assert!(matches!(fx.as_slice(), [Effect::StopOptimisation]));
    assert!(a.optim.running.as_ref().unwrap().stopping);
    // A third press while stopping asks again but starts nothing new.
    let fx = key(&mut a, Key::ch('g'));
    assert!(started(&fx).is_none());
}

#[test]
fn p_cycles_through_the_problems_and_is_refused_while_a_run_is_going() {
    let mut a = app();
    key(&mut a, Key::ch('3')); // the optimisation view's keys
    let mut seen = vec![(a.optim.problem, a.optim.variant)];
    for _ in 0..8 {
        key(&mut a, Key::ch('p'));
        seen.push((a.optim.problem, a.optim.variant));
    }
    // Eight choices (the thesis' problems, IV's four variants, the grinding fit), back at the
    // start after eight presses.
    assert_eq!(seen[0], seen[8]);
    let mut distinct = seen[..8].to_vec();
    distinct.dedup();
    assert_eq!(distinct.len(), 8);
    assert!(seen.contains(&(ProblemKind::GrindFit, ElasticityVariant::HomogeneousPads)));
    assert!(seen.contains(&(ProblemKind::Elasticity, ElasticityVariant::ThreeZones)));
    assert!(seen.contains(&(ProblemKind::Robust, ElasticityVariant::HomogeneousPads)));
    // The chosen problem is what g runs.
    while a.optim.problem != ProblemKind::Elasticity {
        key(&mut a, Key::ch('p'));
    }
    let fx = key(&mut a, Key::ch('g'));
    let req = started(&fx).unwrap();
    assert_eq!((req.kind, req.variant), (a.optim.problem, a.optim.variant));
    let before = (a.optim.problem, a.optim.variant);
    key(&mut a, Key::ch('p'));
    assert_eq!((a.optim.problem, a.optim.variant), before);
    assert_eq!(a.message.as_ref().unwrap().0, Level::Error);
}

#[test]
fn progress_counts_iterations_and_evaluations_over_starts_and_keeps_the_best() {
    let mut a = app();
    key(&mut a, Key::ch('3')); // the optimisation view's keys
    key(&mut a, Key::ch('g'));
    let report = |a: &mut App, r: IterationRecord| {
        update(a, Action::OptimisationProgress(Box::new(r)));
    };
    // The problem's description arrives first: the live history names its variables.
    let skeleton = History {
        problem: "nose_bspline".into(),
        variables: optim::synthetic_history().variables,
        ..History::default()
    };
    update(&mut a, Action::OptimisationStarted(Box::new(skeleton)));
    report(&mut a, record(0, 7, 1.0, false));
    report(&mut a, record(1, 14, 0.9, true));
    report(&mut a, record(2, 21, 0.8, true));
    let run = a.optim.running.clone().unwrap();
    assert_eq!((run.start, run.iterations, run.evaluations), (1, 3, 21));
    assert_eq!(run.best, Some((0.8, true)));
    // The view shows the running start as a history and follows its last iteration.
    let live = a.optim.entries.last().unwrap();
    assert_eq!(live.source, "running: start 1/1");
    assert_eq!(a.optim.selected, a.optim.entries.len() - 1);
    assert_eq!(a.optim.history().unwrap().iterations.len(), 3);
    assert_eq!(a.optim.iteration, 2);
    // Looking at an earlier iteration stops the following.
    key(&mut a, Key::ch('k'));
    report(&mut a, record(3, 28, 0.8, true));
    assert_eq!(a.optim.iteration, 1);
    key(&mut a, Key::ch('L'));
    assert_eq!(a.optim.iteration, 3);
    // Start 2: its evaluations add to start 1's; an infeasible lower objective is not better
    // than a feasible one, a feasible lower one is.
    report(&mut a, record(0, 7, 0.5, false));
    assert_eq!(a.optim.running.as_ref().unwrap().best, Some((0.8, true)));
    report(&mut a, record(1, 14, 0.7, true));
    let run = a.optim.running.clone().unwrap();
    assert_eq!((run.start, run.iterations, run.evaluations), (2, 6, 42));
    assert_eq!(run.best, Some((0.7, true)));
    // A non-finite best (all points failed so far) changes nothing.
    report(&mut a, record(2, 21, f64::NAN, true));
    assert_eq!(a.optim.running.as_ref().unwrap().best, Some((0.7, true)));
    // The live history holds the current start only, with the problem's variables.
    let h = &a.optim.running.as_ref().unwrap().live;
    assert_eq!(
        (h.problem.as_str(), h.iterations.len()),
        ("nose_bspline", 3)
    );
    assert_eq!(h.variables.len(), 3);
    assert_eq!(a.optim.entries.last().unwrap().source, "running: start 2/1");
}

#[test]
fn a_finished_run_becomes_a_session_history_whose_best_applies_in_mm() {
    let mut a = app();
    key(&mut a, Key::ch('3')); // the optimisation view's keys
    key(&mut a, Key::ch('g'));
    let n = a.session.history.len();
    update(
        &mut a,
        Action::OptimisationFinished(Ok(Box::new(finished_bspline()))),
    );
    assert!(a.optim.running.is_none());
    assert_eq!(a.session.history.len(), n + 1);
    assert!(a.dirty);
    // One view entry per start; the best start is selected at its last iteration.
    let sources: Vec<&str> = a.optim.entries.iter().map(|e| e.source.as_str()).collect();
    assert_eq!(
        sources[n..],
        [
            format!("session #{} start 1/2", n + 1),
            format!("session #{} start 2/2 (best)", n + 1)
        ]
    );
    assert_eq!(a.optim.selected, n + 1);
    assert_eq!(a.optim.iteration, 2);
    assert!(a.message.as_ref().unwrap().1.contains("0.9300"));
    // Applying converts the problem's metres to the design's millimetres.
    key(&mut a, Key::ch('k'));
    key(&mut a, Key::ch('a'));
    match a.session.crossing.nose {
        frogbench_study::design::NoseSection::BSpline {
            h_mm, t_mm, lambda, ..
        } => {
            assert!((h_mm - 10.0).abs() < 1e-9 && (t_mm - 2.5).abs() < 1e-9);
            assert_eq!(lambda, 0.4);
        }
        _ => panic!("B-spline nose expected"),
    }
    // Undo twice: the design, then the stored history.
    key(&mut a, Key::ch('u'));
    key(&mut a, Key::ch('u'));
    assert_eq!(a.session.history.len(), n);
}

#[test]
fn a_failed_run_says_why_and_stores_nothing() {
    let mut a = app();
    key(&mut a, Key::ch('3')); // the optimisation view's keys
    key(&mut a, Key::ch('g'));
    let n = a.session.history.len();
    update(
        &mut a,
        Action::OptimisationFinished(Err("the reference design derails".into())),
    );
    assert!(a.optim.running.is_none());
    assert_eq!(a.session.history.len(), n);
    let (level, text) = a.message.clone().unwrap();
    assert_eq!(level, Level::Error);
    assert!(
        text.contains("FAILED") && text.contains("derails"),
        "{text}"
    );
}

#[test]
fn an_elasticity_history_applies_its_pads_to_the_fe_sleepers() {
    let mut a = app();
    let sleepers = match &a.fe.panel {
        Ok(p) => p.sleepers.len(),
        Err(e) => panic!("the default session has an FE case: {e}"),
    };
    let h = History {
        method: "mam".into(),
        problem: "elasticity-pads".into(),
        variables: vec![DesignVariable::new("k_pad", 50.0, 3032.0, "MN/m")],
        constraint_names: vec![],
        settings: None,
        iterations: vec![IterationRecord {
            best_x: vec![114.0],
            best_objective: 0.9064,
            best_feasible: true,
            ..IterationRecord::default()
        }],
        termination: None,
    };
    a.session_mut()
        .history
        .push(toml::Table::try_from(&h).unwrap());
    a.optim.refresh(&a.session.history);
    key(&mut a, Key::ch('3'));
    a.optim.selected = a.optim.entries.len() - 1;
    key(&mut a, Key::ch('a'));
    assert_eq!(a.view, View::Track);
    let edits = &a.session.track.fe_sleepers;
    assert_eq!(edits.len(), sleepers);
    assert!(edits
        .iter()
        .all(|e| e.pad_stiffness_mn_per_m == Some(114.0)));
}

/// The default session with a stored weight sweep of problem I (semi-ellipse variables in m):
/// three pairs, the first two in the compromise set.
fn with_sweep() -> App {
    use frogbench_optim::{SweepPoint, WeightSweep};
    let point = |w1: f64, x: [f64; 4], o: [f64; 2], feasible| SweepPoint {
        weights: [w1, 1.0 - w1],
        x: x.to_vec(),
        objectives: o,
        objective: w1 * o[0] + (1.0 - w1) * o[1],
        feasible,
        evaluations: 50,
    };
    let mm = |v: f64| v / 1e3;
    let rec = frogbench_study::problems::SweepRecord {
        objectives: ["S/S*".into(), "W/W*".into()],
        variables: ["a1", "b1", "a2", "b2"]
            .iter()
            .map(|n| DesignVariable::new(n, 0.002, 0.018, "m"))
            .collect(),
        sweep: WeightSweep {
            points: vec![
                point(
                    0.0,
                    [mm(5.3), mm(2.0), mm(5.3), mm(8.3)],
                    [1.59, 0.64],
                    true,
                ),
                point(
                    0.5,
                    [mm(7.0), mm(2.0), mm(10.3), mm(8.1)],
                    [0.78, 0.88],
                    true,
                ),
                point(
                    1.0,
                    [mm(5.5), mm(6.7), mm(13.3), mm(8.4)],
                    [0.57, 1.65],
                    false,
                ),
            ],
            pareto: vec![1, 0],
        },
    };
    let entry = Entry {
        kind: "pareto".into(),
        problem: "semi-ellipse".into(),
        method: "mam".into(),
        seed: 1,
        starts: 1,
        best_run: 1,
        best_objective: 0.83,
        feasible: true,
        weights: None,
        best_x: rec.sweep.points[1].x.clone(),
        runs: vec![],
        sweep: Some(rec),
    };
    let mut s = Session::default_session();
    s.history.push(entry.to_table().unwrap());
    let mut a = App::new(s, None, std::path::PathBuf::from("/tmp/fb-sessions"));
    key(&mut a, Key::ch('3'));
    a
}

#[test]
fn a_weight_sweep_is_one_entry_whose_pairs_step_and_apply_to_a_semi_ellipse_nose() {
    let mut a = with_sweep();
    assert_eq!(a.optim.entries.len(), 1);
    let e = &a.optim.entries[0];
    assert_eq!(e.source, "session #1 weight sweep");
    assert!(e.sweep.is_some());
    let h = a.optim.history().unwrap();
    assert_eq!(h.problem, "semi-ellipse sweep");
    // One record per pair, evaluations counted up.
    let evals: Vec<usize> = h.iterations.iter().map(|r| r.evaluations).collect();
    assert_eq!(evals, [50, 100, 150]);
    assert_eq!(a.optim.iteration, 2);
    key(&mut a, Key::ch('k'));
    // The default session's nose is a B-spline: the semi-ellipse pair replaces the section.
    assert!(matches!(
        a.session.crossing.nose,
        frogbench_study::design::NoseSection::BSpline { .. }
    ));
    key(&mut a, Key::ch('a'));
    assert_eq!(a.view, View::Design);
    match a.session.crossing.nose {
        frogbench_study::design::NoseSection::SemiEllipse {
            a1_mm,
            b1_mm,
            a2_mm,
            b2_mm,
        } => {
            for (got, want) in [(a1_mm, 7.0), (b1_mm, 2.0), (a2_mm, 10.3), (b2_mm, 8.1)] {
                assert!((got - want).abs() < 1e-9, "{got} vs {want}");
            }
        }
        ref n => panic!("semi-ellipse nose expected, found {n:?}"),
    }
    key(&mut a, Key::ch('u'));
    assert!(matches!(
        a.session.crossing.nose,
        frogbench_study::design::NoseSection::BSpline { .. }
    ));
}
