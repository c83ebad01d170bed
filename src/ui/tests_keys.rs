//! The key bar, the per-view help and the mouse hit-map, rendered at 80x24, 120x40 and
//! 200x60: what the bar shows is whole (an entry that does not fit is left out, never cut),
//! the help starts with the view's own keys, and a click lands on the row drawn there.

use super::tests::{press, ready, render, text};
use super::*;
use crate::app::keys::{active_scopes, bindings_of, Scope};
use crate::app::views::Rows;
use crate::app::{update, Action, Key, KeyCode, Prompt};
use ratatui::backend::TestBackend;
use ratatui::Terminal;
use std::path::PathBuf;

const SIZES: [(u16, u16); 3] = [(80, 24), (120, 40), (200, 60)];

fn last_line(s: &str) -> String {
    s.lines().last().unwrap_or_default().to_string()
}

/// The app in each view and in a few modes.
fn states() -> Vec<(&'static str, App)> {
    let mut out = Vec::new();
    let base = ready();
    for (name, k) in [("design", '1'), ("track", '2'), ("optimisation", '3')] {
        let mut a = base.clone();
        press(&mut a, Key::ch(k));
        out.push((name, a));
    }
    let mut a = base.clone();
    press(&mut a, Key::plain(KeyCode::Enter));
    out.push(("value prompt", a));
    let mut a = base.clone();
    press(&mut a, Key::ch('i'));
    out.push(("inspector", a));
    let mut a = base.clone();
    a.prompt = Some(Prompt::ConfirmOpen {
        path: PathBuf::from("sessions/other.toml"),
    });
    out.push(("open dialog", a));
    out
}

#[test]
fn the_key_bar_shows_whole_entries_of_the_view_or_mode_at_every_size() {
    for (name, a) in states() {
        for (w, h) in SIZES {
            let bar = last_line(&text(&render(&a, w, h, &Theme::test())));
            let (shown, pinned) = keybar::shown(&a, usize::from(w));
            assert!(!shown.is_empty(), "{name} {w}x{h}: {bar}");
            for (k, l) in shown.iter().chain(&pinned) {
                assert!(bar.contains(&format!("{k} {l}")), "{name} {w}x{h}: {bar}");
            }
            // Nothing else is on the bar: no cut entry.
            let all: Vec<String> = active_scopes(&a)
                .iter()
                .flat_map(|s| bindings_of(std::slice::from_ref(s)))
                .filter_map(|b| b.bar.map(|(k, l)| format!("{k} {l}")))
                .collect();
            let mut rest = bar.clone();
            for e in shown.iter().chain(&pinned) {
                rest = rest.replacen(&format!("{} {}", e.0, e.1), "", 1);
            }
            assert!(
                rest.trim().is_empty(),
                "{name} {w}x{h}: left {rest:?} of {bar}"
            );
            // The widest sizes show every entry.
            if w == 200 {
                assert_eq!(
                    shown.len() + pinned.iter().count(),
                    all.len(),
                    "{name}: {bar}"
                );
            }
        }
    }
}

#[test]
fn the_key_bar_says_that_h_l_change_the_value_and_follows_the_mode() {
    let mut a = ready();
    for (w, h) in SIZES {
        let bar = last_line(&text(&render(&a, w, h, &Theme::test())));
        assert!(
            bar.contains("h/l value") && bar.trim_end().ends_with("? help"),
            "{bar}"
        );
    }
    press(&mut a, Key::ch('2'));
    let bar = last_line(&text(&render(&a, 80, 24, &Theme::test())));
    assert!(
        bar.contains("h/l value") && bar.contains("j/k row"),
        "{bar}"
    );
    press(&mut a, Key::plain(KeyCode::Enter));
    let bar = last_line(&text(&render(&a, 80, 24, &Theme::test())));
    assert!(
        bar.contains("Enter accept") && bar.contains("Esc cancel"),
        "{bar}"
    );
    assert!(!bar.contains("? help"), "{bar}");
    insta::assert_snapshot!("keybar_track_value_prompt_80x24", bar);
}

#[test]
fn the_help_lists_the_views_keys_first_then_every_views_whole_at_every_size() {
    for (view, k) in [
        (View::Design, '1'),
        (View::Track, '2'),
        (View::Optimisation, '3'),
    ] {
        let mut a = ready();
        press(&mut a, Key::ch(k));
        press(&mut a, Key::ch('?'));
        for (w, h) in SIZES {
            let s = text(&render(&a, w, h, &Theme::test()));
            let title = format!("Keys: {}", help::view_name(view));
            assert!(s.contains(&title), "{w}x{h}\n{s}");
            let own = s.find(&format!("│{}", help::view_name(view))).expect(&s);
            let every = s.find("Every view").expect(&s);
            assert!(own < every, "{w}x{h}\n{s}");
            for b in bindings_of(&[Scope::View(view), Scope::Global]) {
                assert!(s.contains(b.help), "{w}x{h}: {} cut\n{s}", b.help);
            }
        }
    }
    let mut a = ready();
    press(&mut a, Key::ch('?'));
    insta::assert_snapshot!(
        "help_design_80x24",
        text(&render(&a, 80, 24, &Theme::test()))
    );
}

fn mapped(app: &App, w: u16, h: u16) -> (HitMap, String) {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    let mut hits = HitMap::default();
    t.draw(|f| hits = draw_mapped(f, app, &Theme::test()))
        .unwrap();
    (hits, text(&t))
}

/// Where `needle` is drawn (column, row).
fn find(s: &str, needle: &str) -> (u16, u16) {
    for (y, line) in s.lines().enumerate() {
        if let Some(i) = line.find(needle) {
            return (line[..i].chars().count() as u16, y as u16);
        }
    }
    panic!("{needle} not drawn:\n{s}");
}

#[test]
fn a_click_on_a_row_selects_it_and_on_a_tab_switches_view_at_every_size() {
    for (w, h) in SIZES {
        let mut a = ready();
        let (hits, s) = mapped(&a, w, h);
        let label = a.fields()[2].label;
        let (x, y) = find(&s, label);
        let act = hits.click(x, y).expect("a row there");
        assert!(
            matches!(
                act,
                Action::SelectRow {
                    rows: Rows::Targets,
                    row: 2,
                    ..
                }
            ),
            "{act:?}"
        );
        update(&mut a, act);
        assert_eq!(a.selected, 2);
        let (x, y) = find(&s, "2 Track");
        let act = hits.click(x + 2, y).expect("a tab there");
        update(&mut a, act);
        assert_eq!(a.view, View::Track);
        // A sleeper row of the track view: the target after the track's fields.
        let (hits, s) = mapped(&a, w, h);
        let fields = a.fields().len();
        let (r, act) = hits
            .areas
            .iter()
            .find(|(_, act)| matches!(act, Action::SelectRow { row, .. } if *row == fields + 1))
            .cloned()
            .expect("the second sleeper's row");
        let panel = a.fe.panel.clone().unwrap();
        let line = s.lines().nth(usize::from(r.y)).unwrap();
        assert!(
            line.contains(&format!("{:.0}", panel.sleepers[1].x_mm)),
            "{line}"
        );
        update(&mut a, act);
        assert_eq!(a.selected, fields + 1);
        // Under a prompt nothing is clickable.
        press(&mut a, Key::plain(KeyCode::Enter));
        assert!(mapped(&a, w, h).0.areas.is_empty());
    }
}

#[test]
fn a_click_selects_an_optimisation_history_and_an_iteration() {
    let mut s = frogbench_study::session::Session::default_session();
    let h = crate::app::optim::synthetic_history();
    s.history.push(toml::Table::try_from(&h).unwrap());
    s.history.push(toml::Table::try_from(&h).unwrap());
    let mut a = App::new(s, None, PathBuf::from("sessions"));
    press(&mut a, Key::ch('3'));
    for (w, h) in SIZES {
        let (hits, _) = mapped(&a, w, h);
        let click = |rows: Rows, row: usize| {
            hits.areas
                .iter()
                .find(|(_, act)| matches!(act, Action::SelectRow { rows: r, row: i, .. } if *r == rows && *i == row))
                .map(|(r, act)| (*r, act.clone()))
                .unwrap_or_else(|| panic!("{rows:?} {row} at {w}x{h}"))
        };
        let (r, act) = click(Rows::Histories, 1);
        assert_eq!(
            hits.click(r.x, r.y).map(|a| format!("{a:?}")),
            Some(format!("{act:?}"))
        );
        update(&mut a, act);
        assert_eq!(a.optim.selected, 1);
        let (_, act) = click(Rows::Iterations, 0);
        update(&mut a, act);
        assert_eq!(a.optim.iteration, 0);
        let (_, act) = click(Rows::Histories, 0);
        update(&mut a, act);
        assert_eq!(a.optim.selected, 0);
    }
}
