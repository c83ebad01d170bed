//! More views in the test backend: the message log, the prompts' input line (cursor,
//! selection, horizontal scroll), and the views not covered at both sizes in `tests`.

use super::tests::{press, ready, render, snap, text};
use super::*;
use crate::app::{update, Action, Key, KeyCode};
use ratatui::style::Modifier;

#[test]
fn the_message_log_shows_every_message_in_full_with_its_time_80x24_and_120x40() {
    let mut app = ready();
    update(&mut app, Action::Tick(12.0 * 3600.0 + 34.0 * 60.0 + 56.0));
    let long = format!(
        "TOML rejected, keeping the last good version: /tmp/{}/session.toml line 3",
        "very/long/folder".repeat(8)
    );
    app.say(Level::Error, long.clone());
    update(&mut app, Action::Tick(12.0 * 3600.0 + 35.0 * 60.0));
    app.say(Level::Info, "saved sessions/mine.toml".into());
    press(&mut app, Key::ch('!'));
    let s = snap(&app, 80, 24);
    assert!(s.contains("Message log: 2 message(s)"), "{s}");
    assert!(
        s.contains("12:34:56 ! TOML rejected") && s.contains("12:35:00 saved"),
        "{s}"
    );
    // The whole text is there, wrapped: its end included.
    let flat: String = s.lines().map(|l| l.trim_matches(['│', ' '])).collect();
    assert!(flat.contains("session.toml line 3"), "{s}");
    insta::assert_snapshot!("log_80x24", s);
    insta::assert_snapshot!("log_120x40", snap(&app, 120, 40));
    // Closed, the status line shows the latest message for a few seconds only.
    press(&mut app, Key::plain(KeyCode::Esc));
    assert!(snap(&app, 120, 40).contains("saved sessions/mine.toml"));
    // Too long for 80 columns: cut where it says the log has the rest.
    let s = snap(&app, 80, 24);
    assert!(s.contains("... (! log)"), "{s}");
    update(&mut app, Action::Tick(12.0 * 3600.0 + 35.0 * 60.0 + 10.0));
    assert!(!snap(&app, 120, 40).contains("saved sessions/mine.toml"));
}

#[test]
fn a_prompt_shows_the_cursor_the_selection_and_the_end_of_long_input() {
    let mut app = ready();
    press(&mut app, Key::ch('S'));
    let t = render(&app, 80, 24, &Theme::test());
    let s = text(&t);
    let row = s
        .lines()
        .position(|l| l.contains("> default.toml"))
        .unwrap();
    let col = s
        .lines()
        .nth(row)
        .unwrap()
        .chars()
        .position(|c| c == '>')
        .unwrap() as u16;
    let buf = t.backend().buffer();
    // The pre-filled text is underlined (selected), the cursor after it reversed.
    let cursor = &buf[(col + 2 + "default.toml".len() as u16, row as u16)];
    assert!(cursor.modifier.contains(Modifier::REVERSED), "{cursor:?}");
    let first = &buf[(col + 2, row as u16)];
    assert!(first.modifier.contains(Modifier::UNDERLINED), "{first:?}");
    // Typing replaces it: no longer underlined.
    press(&mut app, Key::ch('m'));
    let t = render(&app, 80, 24, &Theme::test());
    let first = &t.backend().buffer()[(col + 2, row as u16)];
    assert_eq!(first.symbol(), "m");
    assert!(!first.modifier.contains(Modifier::UNDERLINED), "{first:?}");
    press(&mut app, Key::plain(KeyCode::Esc));
    press(&mut app, Key::ch('S'));
    insta::assert_snapshot!("prompt_save_as_80x24", snap(&app, 80, 24));
    insta::assert_snapshot!("prompt_save_as_120x40", snap(&app, 120, 40));
    // A 10 000-character paste: the end of it shows, the start is marked hidden.
    press(&mut app, Key::plain(KeyCode::Esc));
    press(&mut app, Key::ch('x'));
    let long = format!("exports/{}end.svg", "d".repeat(10_000));
    update(&mut app, Action::PromptPaste(long));
    let s = snap(&app, 80, 24);
    assert!(s.contains("< ddddd") && s.contains("dddend.svg "), "{s}");
}

#[test]
fn at_80x24_the_views_show_their_essentials_without_cut_labels() {
    let mut app = ready();
    let s = snap(&app, 80, 24);
    // Two cross-sections, every design variable (the crossing settings after them scroll),
    // the objectives with their full names.
    assert!(
        s.contains("x 150 VDBWN 10.0") && s.contains("x 300 VDBWN 5.0"),
        "{s}"
    );
    let nose = crate::app::FieldGroup::Nose;
    for f in app.fields().iter().filter(|f| f.group == nose) {
        assert!(s.contains(f.label), "variable {} missing:\n{s}", f.label);
    }
    for o in [
        "S max on nose MPa",
        "transition start mm",
        "transition end mm",
    ] {
        assert!(s.contains(o), "{o} missing:\n{s}");
    }
    // A violated constraint is listed, in full (wrapped), first.
    app.constraints
        .push(frogbench_models::geometry::Constraint::new(
            "nose width >= 15 mm at impact",
            1.5,
        ));
    let s = snap(&app, 80, 24);
    let first = s
        .lines()
        .position(|l| l.contains("g nose width >= 15 mm"))
        .unwrap();
    assert!(s.lines().nth(first).unwrap().contains("VIOLATED"), "{s}");
    assert!(
        s.lines().nth(first + 1).unwrap().contains("at impact"),
        "{s}"
    );
    assert!(first < s.lines().position(|l| l.contains("S max MPa")).unwrap());
    press(&mut app, Key::ch('2'));
    let s = snap(&app, 80, 24);
    for name in [
        "g Ur rail deflection",
        "g Dp pad compression",
        "USP modulus",
    ] {
        assert!(s.contains(name), "{name} missing:\n{s}");
    }
    assert!(s.contains("displacement") && s.contains("moment"), "{s}");
}

#[test]
fn the_inspector_marks_its_cursor_and_shows_the_numbers_80x24_and_120x40() {
    let mut app = ready();
    press(&mut app, Key::ch('i'));
    let s = snap(&app, 120, 40);
    assert!(s.contains("x 470 mm | nose S 6143 MPa F 90.1 kN"), "{s}");
    insta::assert_snapshot!("inspect_120x40", s);
    insta::assert_snapshot!("inspect_80x24", snap(&app, 80, 24));
    press(&mut app, Key::plain(KeyCode::Enter));
    let s = snap(&app, 80, 24);
    assert!(s.contains("Numbers along x") && s.contains("S nose"), "{s}");
    insta::assert_snapshot!("inspect_table_80x24", s);
    insta::assert_snapshot!("inspect_table_120x40", snap(&app, 120, 40));
}

#[test]
fn one_optimisation_entry_shows_its_wrapped_history_row_at_80x24() {
    // `frogbench optimise --save` stores one entry of one start: its source
    // ("session #1 start 1/1 (best)") wraps into two lines at 80 columns.
    let h = crate::app::optim::synthetic_history();
    let entry = frogbench_study::problems::HistoryEntry {
        kind: "optimise".into(),
        problem: h.problem.clone(),
        method: h.method.clone(),
        seed: 1,
        starts: 1,
        best_run: 0,
        best_objective: 0.93,
        feasible: true,
        weights: None,
        best_x: vec![10.0, 2.5, 0.4],
        runs: vec![h],
        sweep: None,
    };
    let mut s = frogbench_study::session::Session::default_session();
    s.history.push(entry.to_table().unwrap());
    let mut app = App::new(s, None, std::path::PathBuf::from("sessions"));
    press(&mut app, Key::ch('3'));
    let s = snap(&app, 80, 24);
    assert!(
        s.contains(">mam     nose_bspline     3     21     converged      session #1 start 1/1"),
        "{s}"
    );
    assert!(s.contains("(best)"), "{s}");
    insta::assert_snapshot!("optimisation_one_entry_80x24", s);
}
