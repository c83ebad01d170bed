//! The problem panel: the optimisation view names the selected history's problem, the design
//! view the problem of the history whose point it holds (while it does), else the session's
//! own run.

use super::problem::{applied_caption, panel};
use super::tests::{app, key};
use super::*;
use crate::app::keys::{mode, Mode};

fn with_history() -> App {
    let mut a = app();
    key(&mut a, Key::ch('3'));
    update(
        &mut a,
        Action::HistoryRead {
            path: "sessions/opt.toml".into(),
            result: Ok(optim::problem_ii_session().to_toml().unwrap()),
        },
    );
    a
}

#[test]
fn p_in_the_optimisation_view_defines_the_selected_historys_problem() {
    let mut a = with_history();
    key(&mut a, Key::ch('P'));
    assert_eq!(mode(&a), Some(Mode::Problem));
    let p = panel(&a);
    let d = &p.definition;
    assert!(d.title.starts_with("problem II"), "{}", d.title);
    assert!(
        d.objective.contains("1.00 S/S* + 0.00 W/W*"),
        "{}",
        d.objective
    );
    assert!(d.passages.contains("ideal, irr_1, irr_2"), "{}", d.passages);
    // The last iteration's best point is p1 of the synthetic history: g = 0.98, 0.7.
    assert!(p.source.ends_with("iteration 2"), "{}", p.source);
    assert_eq!(p.objective, Some(0.93));
    assert_eq!(p.values, vec![Some(0.98), Some(0.7)]);
    assert!(
        d.constraints[0].1.contains("250-650 mm"),
        "{:?}",
        d.constraints
    );
    // It says that the design view's table is not this problem's: other weights, one wheel.
    let note = p.note.unwrap();
    assert!(note.contains("0.50 S/S* + 0.50 W/W*"), "{note}");
    assert!(note.contains("not this problem's"), "{note}");
    key(&mut a, Key::plain(KeyCode::Esc));
    assert_eq!(mode(&a), None);
}

#[test]
fn the_design_view_names_the_history_whose_point_it_holds_until_it_is_edited() {
    let mut a = with_history();
    // With no history point applied, the design view's panel is the session's run.
    key(&mut a, Key::ch('1'));
    assert_eq!(applied_caption(&a), None);
    let own = panel(&a);
    assert!(own.definition.title.contains("session's run"), "{own:?}");
    assert!(own.definition.objective.starts_with("none"), "{own:?}");
    key(&mut a, Key::ch('3'));
    key(&mut a, Key::ch('a'));
    assert_eq!(a.view, View::Design);
    let caption = applied_caption(&a).expect("a caption while the design is the point");
    assert!(caption.contains("sessions/opt.toml #1") && caption.contains("bspline"));
    key(&mut a, Key::ch('P'));
    assert!(panel(&a).definition.title.starts_with("problem II"));
    key(&mut a, Key::ch('P'));
    // An edit makes it the engineer's design: the session's own run again.
    key(&mut a, Key::ch('+'));
    assert_eq!(applied_caption(&a), None);
    assert!(panel(&a).definition.title.contains("session's run"));
    // Undo brings the history's point back, and its name with it.
    key(&mut a, Key::ch('u'));
    assert!(applied_caption(&a).is_some());
}

#[test]
fn the_session_run_panel_names_the_dynamic_models_weights_and_constraints() {
    let mut a = app();
    key(&mut a, Key::ch('m'));
    a.constraints = vec![frogbench_models::geometry::Constraint::new(
        "no danger-zone contact",
        0.5,
    )];
    let p = panel(&a);
    assert!(
        p.definition.objective.starts_with("0.50 S/S* + 0.50 W/W*"),
        "{p:?}"
    );
    assert!(p
        .definition
        .passages
        .contains("dynamic moving-track (wheelset)"));
    assert_eq!(p.values, vec![Some(0.5)]);
    assert!(p.definition.constraints[0].1.contains("45 mm"), "{p:?}");
}
