//! The track view's sleeper editing and FE runs, the model switch and the optimisation view,
//! as pure functions: actions in, state and effects out.

use super::tests::{app, key};
use super::*;
use frogbench_study::run::fe::{FePanel, FeRequest, FeRunner};
use frogbench_study::run::ModelKind;
use frogbench_study::session::SleeperEdit;

fn fe_runs(fx: &[Effect]) -> Vec<(u64, bool)> {
    fx.iter()
        .filter_map(|e| match e {
            Effect::RunFe(g, _) => Some((*g, false)),
            Effect::RunFeReference(g, _) => Some((*g, true)),
            _ => None,
        })
        .collect()
}

/// The track view with the first sleeper row selected.
fn on_sleepers() -> App {
    let mut a = app();
    key(&mut a, Key::ch('2'));
    a.selected = a.fields().len();
    assert_eq!(
        a.selected_cell(),
        Some(SleeperCell {
            sleeper: 1,
            column: SleeperColumn::Pad
        })
    );
    a
}

fn edits(a: &App) -> &[SleeperEdit] {
    &a.session.track.fe_sleepers
}

#[test]
fn start_runs_the_fe_reference_and_the_fe_case() {
    let mut a = app();
    let fx = update(&mut a, Action::Start);
    assert_eq!(fe_runs(&fx), vec![(1, true), (1, false)]);
    assert_eq!(a.fe.run, RunStatus::Running { generation: 1 });
    // The reference is the case without edits.
    let reference = fx.iter().find_map(|e| match e {
        Effect::RunFeReference(_, r) => Some(r),
        _ => None,
    });
    assert!(reference.unwrap().session.track.fe_sleepers.is_empty());
    // A design edit does not re-run the FE model; a sleeper edit does, without the reference.
    let fx = key(&mut a, Key::ch('+'));
    assert!(fe_runs(&fx).is_empty());
    let mut a = on_sleepers();
    update(&mut a, Action::Start);
    let fx = key(&mut a, Key::ch('-'));
    assert_eq!(fe_runs(&fx), vec![(2, false)]);
}

#[test]
fn a_case_file_is_read_by_an_effect_not_by_update() {
    // `App::new` and `update` read no file: a session naming an FE case file shows "reading"
    // until the start's `ReadFeCase` effect is answered; an answer for another case is ignored.
    let mut s = Session::default_session();
    s.track.fe_case = "no/such/case.toml".into();
    let mut a = App::new(s, None, PathBuf::from("/tmp/fb-sessions"));
    assert!(a.fe.panel.as_ref().is_err_and(|e| e.contains("reading")));
    let fx = update(&mut a, Action::Start);
    let read = fx.iter().find_map(|e| match e {
        Effect::ReadFeCase { session, .. } => Some(session.track.fe_case.clone()),
        _ => None,
    });
    assert_eq!(read.as_deref(), Some("no/such/case.toml"));
    assert!(a.fe.reading);
    assert!(
        matches!(a.fe.run, RunStatus::Running { .. }),
        "{:?}",
        a.fe.run
    );
    let panel = FePanel::of_session(&Session::default_session(), std::path::Path::new("."));
    let panel = Arc::new(panel.unwrap());
    update(
        &mut a,
        Action::FeCaseRead {
            fe_case: "other.toml".into(),
            result: Ok(panel.clone()),
        },
    );
    assert!(a.fe.reading && a.fe.panel.is_err());
    update(
        &mut a,
        Action::FeCaseRead {
            fe_case: "no/such/case.toml".into(),
            result: Ok(panel),
        },
    );
    assert!(!a.fe.reading);
    assert_eq!(a.fe.sleepers(), 11);
    // A failed read is shown as the FE run's failure.
    update(
        &mut a,
        Action::FeCaseRead {
            fe_case: "no/such/case.toml".into(),
            result: Err("no/such/case.toml: not found".into()),
        },
    );
    assert!(matches!(&a.fe.run, RunStatus::Failed { why } if why.contains("not found")));
}

#[test]
fn sleeper_steps_columns_typed_values_undo_and_reset() {
    let mut a = on_sleepers();
    key(&mut a, Key::ch('j')); // sleeper 2
    key(&mut a, Key::ch('H')); // coarse down: 3032 - 100
    assert_eq!(
        edits(&a),
        [SleeperEdit {
            sleeper: 2,
            pad_stiffness_mn_per_m: Some(2932.0),
            usp_modulus_mn_per_m3: None
        }]
    );
    assert!(a.dirty);
    // The USP column: none in the case; a step up adds one, a step down to 0 removes it.
    key(&mut a, Key::ch(']'));
    assert_eq!(a.fe.column, SleeperColumn::Usp);
    key(&mut a, Key::ch('+'));
    assert_eq!(edits(&a)[0].usp_modulus_mn_per_m3, Some(10.0));
    key(&mut a, Key::ch('-'));
    assert_eq!(edits(&a)[0].usp_modulus_mn_per_m3, None);
    // Typed: 150 MN/m3 on sleeper 2; a negative value is refused with the field named.
    key(&mut a, Key::plain(KeyCode::Enter));
    for c in "150".chars() {
        key(&mut a, Key::ch(c));
    }
    key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(edits(&a)[0].usp_modulus_mn_per_m3, Some(150.0));
    key(&mut a, Key::plain(KeyCode::Enter));
    for c in "-5".chars() {
        key(&mut a, Key::ch(c));
    }
    key(&mut a, Key::plain(KeyCode::Enter));
    let (level, text) = a.message.clone().unwrap();
    assert_eq!(level, Level::Error);
    assert!(
        text.contains("sleeper 2 USP modulus") && text.contains(">= 0"),
        "{text}"
    );
    assert!(a.prompt.is_some());
    key(&mut a, Key::plain(KeyCode::Esc));
    // Undo the typed USP, redo it; reset the cell (r) and everything (R).
    key(&mut a, Key::ch('u'));
    assert_eq!(edits(&a)[0].usp_modulus_mn_per_m3, None);
    key(&mut a, Key::ch('U'));
    assert_eq!(edits(&a)[0].usp_modulus_mn_per_m3, Some(150.0));
    key(&mut a, Key::ch('r'));
    assert_eq!(edits(&a)[0].usp_modulus_mn_per_m3, None);
    assert_eq!(edits(&a)[0].pad_stiffness_mn_per_m, Some(2932.0));
    key(&mut a, Key::ch('R'));
    assert!(edits(&a).is_empty());
    assert!(!a.dirty);
}

#[test]
fn pads_stay_positive_and_a_pad_back_at_the_case_value_is_no_edit() {
    let mut a = on_sleepers();
    key(&mut a, Key::plain(KeyCode::Enter));
    for c in "5".chars() {
        key(&mut a, Key::ch(c));
    }
    key(&mut a, Key::plain(KeyCode::Enter));
    key(&mut a, Key::ch('H'));
    assert_eq!(
        edits(&a)[0].pad_stiffness_mn_per_m,
        Some(fe::MIN_PAD_MN_PER_M)
    );
    key(&mut a, Key::plain(KeyCode::Enter));
    for c in "3032".chars() {
        key(&mut a, Key::ch(c));
    }
    key(&mut a, Key::plain(KeyCode::Enter));
    assert!(edits(&a).is_empty());
}

fn fe_result(session: &Session) -> Arc<frogbench_models::track::fe::FeRunResult> {
    let req = FeRequest {
        session: Arc::new(session.clone()),
        base: ".".into(),
    };
    Arc::new(FeRunner::default().run(&req).unwrap())
}

#[test]
fn fe_results_latest_wins_stale_marking_and_the_objective() {
    let mut a = on_sleepers();
    update(&mut a, Action::Start);
    let reference = fe_result(&a.session);
    let finish = |a: &mut App, generation, reference, r: &Arc<_>| {
        update(
            a,
            Action::FeRunFinished {
                generation,
                reference,
                result: Ok(Arc::clone(r)),
                ms: 9,
            },
        )
    };
    finish(&mut a, 1, true, &reference);
    key(&mut a, Key::ch('<')); // generation 2
    key(&mut a, Key::ch('<')); // generation 3
    for _ in 0..3 {
        key(&mut a, Key::ch('<'));
    }
    let soft = fe_result(&a.session); // 3032 - 500 on sleeper 1
                                      // The result of generation 2 is ignored: the design on screen is generation 6.
    finish(&mut a, 2, false, &soft);
    assert!(a.fe.result.is_none());
    assert_eq!(a.fe.run, RunStatus::Running { generation: 6 });
    finish(&mut a, 6, false, &soft);
    assert_eq!(a.fe.run, RunStatus::Done { ms: 9 });
    assert!(!a.fe.is_stale());
    // Objective: 0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl* (Paper B eq. 5).
    let o = a.fe.objective().unwrap();
    let want = 0.80 * soft.p1 / reference.p1
        + 0.15 * soft.fbl / reference.fbl
        + 0.05 * soft.fsl / reference.fsl;
    assert!((o - want).abs() < 1e-12, "{o} {want}");
    key(&mut a, Key::ch('+'));
    assert!(a.fe.is_stale());
    let fx = update(
        &mut a,
        Action::FeRunFinished {
            generation: 7,
            reference: false,
            result: Err("solver: not positive definite".into()),
            ms: 1,
        },
    );
    assert!(fx.is_empty());
    assert!(matches!(&a.fe.run, RunStatus::Failed { why } if why.contains("solver")));
    // The last good result is kept (stale).
    assert!(a.fe.result.is_some() && a.fe.is_stale());
}

#[test]
fn the_model_switch_reruns_both_with_the_dynamic_model_and_ignores_late_results() {
    let mut a = app();
    update(&mut a, Action::Start);
    let g = a.generation;
    let fx = key(&mut a, Key::ch('m'));
    assert_eq!(a.model, ModelKind::Dynamic);
    assert_eq!(a.generation, g + 1);
    let models: Vec<(bool, ModelKind)> = fx
        .iter()
        .filter_map(|e| match e {
            Effect::Run(_, r) => Some((false, r.model)),
            Effect::RunReference(_, r) => Some((true, r.model)),
            _ => None,
        })
        .collect();
    assert_eq!(
        models,
        vec![(true, ModelKind::Dynamic), (false, ModelKind::Dynamic)]
    );
    // The FE model does not depend on it and is not re-run.
    assert!(fe_runs(&fx).is_empty());
    // A quasi-static answer to the earlier request is ignored.
    let old = frogbench_study::run::RunResult {
        model: "quasi-static",
        x: vec![],
        wheel_z: vec![],
        bodies: vec![],
        transition_zone: None,
        impact: None,
        max_force: 0.0,
        max_t_gamma: None,
        objective: None,
        model_constraints: Vec::new(),
    };
    update(
        &mut a,
        Action::RunFinished {
            generation: g,
            reference: false,
            result: Ok(Arc::new(old)),
            ms: 1,
        },
    );
    assert!(a.result.is_none());
    key(&mut a, Key::ch('m'));
    assert_eq!(a.model, ModelKind::QuasiStatic);
}

fn with_history() -> App {
    let mut s = Session::default_session();
    let h = optim::synthetic_history();
    s.history.push(toml::Table::try_from(&h).unwrap());
    let mut bad = toml::Table::new();
    bad.insert("iterations".into(), toml::Value::String("many".into()));
    s.history.push(bad);
    let mut a = App::new(s, None, PathBuf::from("/tmp/fb-sessions"));
    key(&mut a, Key::ch('3'));
    a
}

#[test]
fn histories_are_listed_and_stepped_through() {
    let mut a = with_history();
    assert_eq!(a.optim.entries.len(), 2);
    assert!(a.optim.entries[1].history.is_err());
    let h = a.optim.history().unwrap();
    assert_eq!((h.method.as_str(), h.iterations.len()), ("mam", 3));
    assert_eq!(optim::evaluations(h), 21);
    assert_eq!(optim::termination(h), "converged");
    // Starts at the last iteration; Up/Down and Left/Right step, clamped.
    assert_eq!(a.optim.iteration, 2);
    key(&mut a, Key::ch('k'));
    assert_eq!(a.optim.iteration, 1);
    key(&mut a, Key::ch('H'));
    assert_eq!(a.optim.iteration, 0);
    key(&mut a, Key::ch('L'));
    assert_eq!(a.optim.iteration, 2);
    // The best point of iteration 2 is iteration 1's (the worse candidate is not taken):
    // its largest constraint is 0.98.
    let g = optim::best_max_constraint(a.optim.history().unwrap(), 2).unwrap();
    assert!((g - 0.98).abs() < 1e-12);
    key(&mut a, Key::ch(']'));
    assert_eq!(a.optim.selected, 1);
    assert!(a.optim.history().is_none());
    key(&mut a, Key::ch(']'));
    assert_eq!(a.optim.selected, 0);
}

#[test]
fn apply_to_design_sets_the_design_fields_and_can_be_undone() {
    let mut a = with_history();
    let loaded = a.session.clone();
    key(&mut a, Key::ch('k')); // iteration 1: best [10, 2.5, 0.4]
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(super::tests::runs(&fx).len(), 1);
    assert_eq!(a.view, View::Design);
    match a.session.crossing.nose {
        frogbench_study::design::NoseSection::BSpline {
            h_mm, t_mm, lambda, ..
        } => assert_eq!((h_mm, t_mm, lambda), (10.0, 2.5, 0.4)),
        _ => panic!("B-spline nose expected"),
    }
    key(&mut a, Key::ch('u'));
    assert_eq!(a.session, loaded);
    // Variables that are not design fields (a pad of Paper B) are not guessed.
    let mut h = optim::synthetic_history();
    h.variables[0].name = "pad_5".into();
    a.optim.add_file(
        PathBuf::from("h.toml"),
        optim::FileHistories::Bare(Box::new(h)),
    );
    key(&mut a, Key::ch('3'));
    let fx = key(&mut a, Key::ch('a'));
    assert!(fx.is_empty());
    let (level, text) = a.message.clone().unwrap();
    assert_eq!(level, Level::Error);
    assert!(text.contains("'pad_5' is not a field"), "{text}");
}

#[test]
fn a_history_file_is_opened_by_path() {
    let mut a = app();
    key(&mut a, Key::ch('3'));
    key(&mut a, Key::ch('O'));
    for c in "runs/h.toml".chars() {
        key(&mut a, Key::ch(c));
    }
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(fx, vec![Effect::ReadHistory(PathBuf::from("runs/h.toml"))]);
    let text = optim::synthetic_history().to_toml().unwrap();
    update(
        &mut a,
        Action::HistoryRead {
            path: "runs/h.toml".into(),
            result: Ok(text),
        },
    );
    assert_eq!(a.optim.entries.len(), 1);
    assert_eq!(a.optim.entries[0].source, "runs/h.toml");
    update(
        &mut a,
        Action::HistoryRead {
            path: "bad.toml".into(),
            result: Ok("method = 3".into()),
        },
    );
    let (level, text) = a.message.clone().unwrap();
    assert!(level == Level::Error && text.contains("bad.toml"), "{text}");
    assert_eq!(a.optim.entries.len(), 1);
}

#[test]
fn variable_names_match_the_design_fields() {
    for (name, key) in [
        ("h", "crossing.nose.h_mm"),
        ("h_mm", "crossing.nose.h_mm"),
        ("lambda", "crossing.nose.lambda"),
        ("gamma", "crossing.nose.gamma_deg"),
        ("a1", "crossing.nose.a1_mm"),
        ("crossing.flangeway_mm", "crossing.flangeway_mm"),
    ] {
        assert_eq!(fields::by_variable_name(name).map(|f| f.key), Some(key));
    }
    // Short names are matched for the nose design vector only ("i" would be ambiguous).
    assert!(fields::by_variable_name("i").is_none());
    assert!(fields::by_variable_name("flangeway").is_none());
}

#[test]
fn a_sleeper_edit_runs_only_the_fe_model_and_a_design_edit_only_the_design() {
    let mut a = on_sleepers();
    update(&mut a, Action::Start);
    let g = a.generation;
    let fx = key(&mut a, Key::ch('+'));
    assert!(super::tests::runs(&fx).is_empty());
    assert_eq!(a.generation, g);
    assert_eq!(fe_runs(&fx).len(), 1);
    // Undoing it is an FE change only, too.
    let fx = key(&mut a, Key::ch('u'));
    assert!(super::tests::runs(&fx).is_empty() && fe_runs(&fx).len() == 1);
    // A profile file changed on disk re-runs the design even though the session is the same.
    let fx = update(&mut a, Action::ProfileChanged("w.txt".into()));
    assert_eq!(super::tests::runs(&fx), vec![g + 1]);
    assert!(fe_runs(&fx).is_empty());
}

#[test]
fn w_switches_the_fe_wheel_input_and_design_edits_then_drive_the_fe_track() {
    // `w`: the FE track's wheel from the case's trajectory to the session's design (one undo
    // step, the reference re-run because its wheel changed, the old reference dropped); with
    // the design input a design edit re-runs the FE track and its reference, with the case
    // input it does not (the first test above).
    use frogbench_study::session::FeWheelInput;
    let mut a = app();
    update(&mut a, Action::Start);
    a.fe.reference = Some(Arc::new(
        FeRunner::default()
            .run(&FeRequest {
                session: a.session.clone(),
                base: ".".into(),
            })
            .unwrap(),
    ));
    a.view = View::Track; // the track view's key
    let fx = key(&mut a, Key::ch('w'));
    assert_eq!(a.session.track.fe_wheel_input, FeWheelInput::Design);
    assert_eq!(fe_runs(&fx), vec![(2, true), (2, false)]);
    assert!(a.fe.reference.is_none());
    let shown = a.fe.panel.as_ref().unwrap().wheel_input(&a.session);
    assert!(shown.starts_with("design 'ref_1in15_bspline'"), "{shown}");
    let label = a.fe.panel.as_ref().unwrap().wheel_label(&a.session);
    assert_eq!(label, "design ref_1in15_bspline, 15 mm");
    a.view = View::Design;
    let fx = key(&mut a, Key::ch('+'));
    assert_eq!(fe_runs(&fx), vec![(3, true), (3, false)]);
    key(&mut a, Key::ch('u'));
    key(&mut a, Key::ch('u'));
    assert_eq!(a.session.track.fe_wheel_input, FeWheelInput::Case);
    let shown = a.fe.panel.as_ref().unwrap().wheel_input(&a.session);
    assert!(shown.starts_with("the FE case's trajectory"), "{shown}");
}

/// The text of a session file holding one optimisation entry of two starts (the second best).
fn session_file_with_histories() -> String {
    let h = optim::synthetic_history();
    let entry = frogbench_study::problems::HistoryEntry {
        kind: "optimise".into(),
        problem: h.problem.clone(),
        method: h.method.clone(),
        seed: 1,
        starts: 2,
        best_run: 1,
        best_objective: 0.93,
        feasible: true,
        weights: None,
        best_x: vec![10.0, 2.5, 0.4],
        runs: vec![h.clone(), h],
        sweep: None,
    };
    let mut s = Session::default_session();
    s.history.push(entry.to_table().unwrap());
    s.to_toml().unwrap()
}

#[test]
fn o_opens_the_histories_of_a_session_file() {
    let mut a = app();
    key(&mut a, Key::ch('3'));
    for _ in 0..2 {
        update(
            &mut a,
            Action::HistoryRead {
                path: "sessions/opt.toml".into(),
                result: Ok(session_file_with_histories()),
            },
        );
    }
    // Opened twice: its entries once, the first selected.
    let sources: Vec<&str> = a.optim.entries.iter().map(|e| e.source.as_str()).collect();
    assert_eq!(
        sources,
        [
            "sessions/opt.toml #1 start 1/2",
            "sessions/opt.toml #1 start 2/2 (best)"
        ]
    );
    assert_eq!(a.optim.selected, 0);
    assert_eq!(a.optim.history().unwrap().iterations.len(), 3);
    assert_eq!(
        a.message.clone().unwrap(),
        (
            Level::Info,
            "opened 1 history table of sessions/opt.toml".into()
        )
    );
}

#[test]
fn o_on_a_session_file_without_histories_says_so() {
    let mut a = app();
    key(&mut a, Key::ch('3'));
    for text in [
        Session::default_session().to_toml().unwrap(),
        frogbench_optim::History::default().to_toml().unwrap(),
    ] {
        update(
            &mut a,
            Action::HistoryRead {
                path: "sessions/plain.toml".into(),
                result: Ok(text),
            },
        );
        assert!(a.optim.entries.is_empty());
        assert_eq!(
            a.message.clone().unwrap(),
            (
                Level::Error,
                "sessions/plain.toml has no optimisation history".into()
            )
        );
    }
}
