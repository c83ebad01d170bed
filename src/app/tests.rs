//! The update logic as pure functions: actions in, state and effects out.

use super::*;
use frogbench_models::geometry::BodyKind;
use frogbench_study::design::NoseSection;
use frogbench_study::run::{BodySeries, RunResult};

pub(super) fn app() -> App {
    App::new(
        Session::default_session(),
        None,
        PathBuf::from("/tmp/fb-sessions"),
    )
}

fn h(app: &App) -> f64 {
    match app.session.crossing.nose {
        NoseSection::BSpline { h_mm, .. } => h_mm,
        _ => panic!("B-spline nose expected"),
    }
}

pub(super) fn key(app: &mut App, k: Key) -> Vec<Effect> {
    match action_for_key(app, k) {
        Some(a) => update(app, a),
        None => vec![],
    }
}

fn fake_result(s_max: f64) -> Arc<RunResult> {
    let mut nose = BodySeries::empty(BodyKind::NoseRail, 2, false);
    nose.normal_force = vec![5e4, 9e4];
    nose.pressure = vec![1e9, s_max];
    result_of(vec![0.3, 0.4], vec![nose])
}

/// A finished result of `generation` at `x` (m) with these bodies.
pub(super) fn result_of(x: Vec<f64>, bodies: Vec<BodySeries>) -> Arc<RunResult> {
    let mut r = RunResult {
        model: "quasi-static",
        wheel_z: vec![0.0; x.len()],
        x,
        bodies,
        transition_zone: None,
        impact: None,
        max_force: 0.0,
        max_t_gamma: None,
        objective: None,
        model_constraints: Vec::new(),
    };
    r.finish();
    Arc::new(r)
}

pub(super) fn runs(fx: &[Effect]) -> Vec<u64> {
    fx.iter()
        .filter_map(|e| match e {
            Effect::Run(g, _) => Some(*g),
            _ => None,
        })
        .collect()
}

#[test]
fn start_runs_the_reference_and_the_design_and_watches() {
    let mut a = app();
    let fx = update(&mut a, Action::Start);
    assert!(fx.iter().any(|e| matches!(e, Effect::RunReference(1, _))));
    assert_eq!(runs(&fx), vec![0]);
    assert!(fx
        .iter()
        .any(|e| matches!(e, Effect::Watch(p) if p.is_empty())));
    assert_eq!(a.run, RunStatus::Running { generation: 0 });
}

#[test]
fn a_step_edits_the_selected_variable_and_reruns() {
    let mut a = app();
    assert_eq!(a.selected_field().unwrap().key, "crossing.nose.h_mm");
    let fx = key(&mut a, Key::ch('+'));
    assert!((h(&a) - 9.1).abs() < 1e-12);
    assert_eq!(runs(&fx), vec![1]);
    assert!(a.dirty);
    assert!(fx
        .iter()
        .any(|e| matches!(e, Effect::WriteRecovery(t) if t.starts_with(RECOVERY_HEADER))));
    key(&mut a, Key::ch('L'));
    assert!((h(&a) - 10.1).abs() < 1e-12);
    key(&mut a, Key::plain(KeyCode::PageDown));
    key(&mut a, Key::ch('-'));
    assert!((h(&a) - 9.0).abs() < 1e-12);
    assert_eq!(a.generation, 4);
}

#[test]
fn undo_redo_and_reset() {
    let mut a = app();
    key(&mut a, Key::ch('+'));
    key(&mut a, Key::ch('+'));
    key(&mut a, Key::ch('u'));
    assert!((h(&a) - 9.1).abs() < 1e-12);
    // Back where the file is: nothing unsaved, no recovery file.
    assert!(key(&mut a, Key::ch('u')).contains(&Effect::DeleteRecovery));
    assert!(!a.dirty);
    key(&mut a, Key::ch('U'));
    assert!(a.dirty);
    key(&mut a, Key::ctrl('r'));
    assert!((h(&a) - 9.2).abs() < 1e-12);
    key(&mut a, Key::ch('r'));
    assert!((h(&a) - 9.0).abs() < 1e-12);
    key(&mut a, Key::ch('j'));
    key(&mut a, Key::ch('+'));
    key(&mut a, Key::ch('R'));
    assert_eq!(a.session.crossing, a.reference);
    // Nothing left to redo after a new edit.
    let fx = key(&mut a, Key::ch('U'));
    assert!(fx.is_empty());
    assert!(a.message.as_ref().unwrap().1.contains("nothing to redo"));
}

#[test]
fn typed_values_and_bad_text() {
    let mut a = app();
    key(&mut a, Key::plain(KeyCode::Enter));
    assert!(matches!(&a.prompt, Some(Prompt::Value { text, .. }) if text == "9.00"));
    for _ in 0..4 {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    for c in "1x".chars() {
        key(&mut a, Key::ch(c));
    }
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert!(fx.is_empty() && a.prompt.is_some());
    assert!(a.message.as_ref().unwrap().1.contains("not a number"));
    key(&mut a, Key::plain(KeyCode::Backspace));
    key(&mut a, Key::ch('2'));
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(h(&a), 12.0);
    assert_eq!(runs(&fx).len(), 1);
    assert!(a.prompt.is_none());
    // The first character typed replaces the pre-filled value.
    key(&mut a, Key::ch('='));
    for c in "7.5".chars() {
        key(&mut a, Key::ch(c));
    }
    key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(h(&a), 7.5);
}

#[test]
fn an_invalid_design_says_why_keeps_the_result_and_does_not_run() {
    let mut a = app();
    update(&mut a, Action::Start);
    update(
        &mut a,
        Action::RunFinished {
            generation: 0,
            reference: false,
            result: Ok(fake_result(2e9)),
            ms: 40,
        },
    );
    assert_eq!(a.run, RunStatus::Done { ms: 40 });
    assert!(!a.result_is_stale());
    key(&mut a, Key::plain(KeyCode::Enter));
    key(&mut a, Key::ch('9')); // "9.009"... then "99"
    for _ in 0..5 {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    key(&mut a, Key::ch('9'));
    key(&mut a, Key::ch('9'));
    // Typed beyond its bounds: refused at the field, the prompt kept.
    assert!(key(&mut a, Key::plain(KeyCode::Enter)).is_empty());
    assert!(a.message.as_ref().unwrap().1.contains("[5, 14]"));
    assert!(a.design_error.is_none() && matches!(a.prompt, Some(Prompt::Value { .. })));
    key(&mut a, Key::plain(KeyCode::Esc));
    // An invalid design arriving otherwise (an applied point of another problem) is shown.
    let fx = super::update::edit(&mut a, |s| {
        if let NoseSection::BSpline { h_mm, .. } = &mut s.crossing.nose {
            *h_mm = 99.0;
        }
    });
    assert!(runs(&fx).is_empty());
    let why = a.design_error.clone().unwrap();
    assert!(
        why.contains("nose.h_mm") && why.contains("[5, 14]"),
        "{why}"
    );
    assert!(matches!(&a.run, RunStatus::Failed { why } if why.contains("invalid design")));
    assert!(a.result.is_some() && a.result_is_stale());
    assert!(a.crossing.is_none());
}

#[test]
fn latest_wins_older_results_are_ignored() {
    let mut a = app();
    update(&mut a, Action::Start);
    key(&mut a, Key::ch('+'));
    key(&mut a, Key::ch('+'));
    assert_eq!(a.generation, 2);
    update(
        &mut a,
        Action::RunFinished {
            generation: 1,
            reference: false,
            result: Ok(fake_result(3e9)),
            ms: 5,
        },
    );
    assert!(a.result.is_none());
    assert_eq!(a.run, RunStatus::Running { generation: 2 });
    update(
        &mut a,
        Action::RunFinished {
            generation: 2,
            reference: false,
            result: Err("boom".into()),
            ms: 5,
        },
    );
    assert!(matches!(&a.run, RunStatus::Failed { why } if why == "boom"));
}

#[test]
fn objectives_compare_with_the_reference_run() {
    let mut a = app();
    update(&mut a, Action::Start);
    update(
        &mut a,
        Action::RunFinished {
            generation: 1,
            reference: true,
            result: Ok(fake_result(2e9)),
            ms: 5,
        },
    );
    update(
        &mut a,
        Action::RunFinished {
            generation: 0,
            reference: false,
            result: Ok(fake_result(2.5e9)),
            ms: 5,
        },
    );
    let s = a.objectives.iter().find(|o| o.name == "S max").unwrap();
    assert_eq!((s.value, s.reference), (Some(2.5e9), Some(2e9)));
    // Impact at 400 mm on the nose, 26.7 mm wide.
    let g = a
        .constraints
        .iter()
        .find(|c| c.name == "nose width >= 15 mm at impact")
        .unwrap();
    assert!(g.feasible && (g.value - 0.015 / (0.4 / 15.0)).abs() < 1e-9);
    assert!(a
        .reference_constraints
        .iter()
        .any(|c| c.name == "nose width >= 15 mm at impact"));
}

#[test]
fn views_selection_sections_and_help() {
    let mut a = app();
    key(&mut a, Key::plain(KeyCode::Tab));
    assert_eq!(a.view, View::Track);
    assert_eq!(
        a.selected_field().unwrap().key,
        "track.rail_pad_stiffness_mn_per_m"
    );
    // Up from the first row wraps to the last FE sleeper, then the last field.
    key(&mut a, Key::ch('k'));
    assert_eq!(a.selected_cell().map(|c| c.sleeper), Some(11));
    a.selected = a.fields().len();
    key(&mut a, Key::ch('k'));
    assert_eq!(
        a.selected_field().unwrap().key,
        "vehicle.static_wheel_load_kn"
    );
    key(&mut a, Key::plain(KeyCode::BackTab));
    key(&mut a, Key::plain(KeyCode::BackTab));
    assert_eq!(a.view, View::Optimisation);
    assert!(a.selected_field().is_none());
    assert!(key(&mut a, Key::ch('+')).is_empty());
    key(&mut a, Key::ch('1'));
    key(&mut a, Key::ch('c'));
    for _ in 0..30 {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    for c in "100 200 400 800".chars() {
        key(&mut a, Key::ch(c));
    }
    key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(a.sections_mm, [100.0, 200.0, 400.0, 800.0]);
    key(&mut a, Key::ch('['));
    assert_eq!(a.section_focus, 3);
    key(&mut a, Key::ch('?'));
    assert!(a.help);
    // While the help is open other keys do nothing.
    assert!(action_for_key(&a, Key::ch('+')).is_none());
    key(&mut a, Key::plain(KeyCode::Esc));
    assert!(!a.help);
}

#[test]
fn the_semi_ellipse_nose_offers_its_semi_axes() {
    let mut s = Session::default_session();
    s.crossing = frogbench_study::design::reference_design("ref_1in15_semi_ellipse").unwrap();
    let a = App::new(s, None, PathBuf::from("."));
    let keys: Vec<&str> = a.fields().iter().map(|f| f.key).collect();
    assert_eq!(
        &keys[..4],
        [
            "crossing.nose.a1_mm",
            "crossing.nose.b1_mm",
            "crossing.nose.a2_mm",
            "crossing.nose.b2_mm"
        ]
    );
    assert!(!keys.contains(&"crossing.nose_height_mm.ii"));
    assert!(a.design_error.is_none());
}

#[test]
fn extreme_typed_values_never_panic() {
    use ratatui::backend::TestBackend;
    let semi = {
        let mut s = Session::default_session();
        s.crossing = frogbench_study::design::reference_design("ref_1in15_semi_ellipse").unwrap();
        s
    };
    for session in [Session::default_session(), semi] {
        for view in [0, 1] {
            let mut a = App::new(session.clone(), None, PathBuf::from("."));
            update(&mut a, Action::GoView(view));
            for i in 0..a.targets().len() {
                a.selected = i;
                for v in ["1e300", "-1e300", "0", "-0.001", "1e-300", "5000"] {
                    key(&mut a, Key::plain(KeyCode::Enter));
                    for c in v.chars() {
                        key(&mut a, Key::ch(c));
                    }
                    key(&mut a, Key::plain(KeyCode::Enter));
                    let mut t = ratatui::Terminal::new(TestBackend::new(100, 30)).unwrap();
                    t.draw(|f| crate::ui::draw(f, &a, &crate::ui::Theme::test()))
                        .unwrap();
                    key(&mut a, Key::ch('r'));
                }
            }
        }
    }
}
