//! The problem panel and the design view's caption of an applied history point, at 80x24
//! and 120x40.

use super::tests::{press, ready, snap};
use crate::app::{update, Action, Key};

/// The workbench after opening a session file with one problem II history, in the
/// optimisation view.
fn with_history(path: &str) -> crate::app::App {
    let mut app = ready();
    press(&mut app, Key::ch('3'));
    update(
        &mut app,
        Action::HistoryRead {
            path: path.into(),
            result: Ok(crate::app::optim::problem_ii_session().to_toml().unwrap()),
        },
    );
    app
}

/// The screen's text without borders and line ends: what wraps is read whole.
fn flat(s: &str) -> String {
    s.lines()
        .map(|l| l.trim_matches(['│', ' ']))
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn the_problem_panel_defines_the_historys_problem_80x24_and_120x40() {
    let mut app = with_history("sessions/opt.toml");
    press(&mut app, Key::ch('P'));
    let s = snap(&app, 120, 40);
    assert!(
        s.contains("problem II: B-spline nose [h, t, lambda] (Paper E 5)"),
        "{s}"
    );
    assert!(s.contains("g_iml: 0.98"), "{s}");
    assert!(flat(&s).contains("not this problem's"), "{s}");
    insta::assert_snapshot!("problem_panel_120x40", s);
    let s = snap(&app, 80, 24);
    assert!(s.contains("problem II"), "{s}");
    // Every constraint's row is there at 80x24.
    assert!(
        s.contains("g_iml: 0.98") && s.contains("g_drm: 0.70"),
        "{s}"
    );
    insta::assert_snapshot!("problem_panel_80x24", s);
}

#[test]
fn the_design_view_says_whose_point_it_holds_at_80x24() {
    let mut app = with_history("sessions/opt.toml");
    press(&mut app, Key::ch('a'));
    let s = snap(&app, 80, 24);
    let f = flat(&s);
    assert!(f.contains("design: sessions/opt.toml #1"), "{s}");
    assert!(f.contains("P: its problem"), "{s}");
    insta::assert_snapshot!("design_applied_80x24", s);
    // The reference values are shown whole or not at all: `ref 0` for lambda's 0.333 would
    // read as another value.
    let lambda = |s: &str| {
        s.lines()
            .find(|l| l.contains("lambda, P3"))
            .unwrap()
            .to_string()
    };
    assert!(!lambda(&s).contains("ref"), "{s}");
    let wide = snap(&app, 120, 40);
    assert!(lambda(&wide).contains("ref 0.333"), "{wide}");
}

#[test]
fn a_long_history_source_wraps_whole_in_the_from_column_at_80_columns() {
    let path = "sessions/measured_crossing_2026_grinding_study.toml";
    let app = with_history(path);
    let s = snap(&app, 80, 24);
    // The source wraps in its column; none of it is cut.
    let words: Vec<String> = flat(&s).split_whitespace().map(String::from).collect();
    let joined = words.join("");
    assert!(joined.contains(&format!("{path}#1start1/1")), "{s}");
}
