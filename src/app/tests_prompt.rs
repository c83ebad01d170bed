//! The message log and the prompts' line editing, as pure functions: keys and ticks in,
//! state out.

use super::tests::{app, key};
use super::*;

fn typed(a: &mut App, s: &str) {
    for c in s.chars() {
        key(a, Key::ch(c));
    }
}

fn text(a: &App) -> String {
    match &a.prompt {
        Some(Prompt::SaveAs { text } | Prompt::Export { text } | Prompt::Value { text, .. }) => {
            text.clone()
        }
        p => panic!("a text prompt expected, found {p:?}"),
    }
}

#[test]
fn every_message_is_logged_with_its_time_and_the_status_line_clears() {
    let mut a = app();
    update(&mut a, Action::Tick(3_600.0 * 25.0 + 61.0)); // 01:01:01 UTC, a day later
    a.say(
        Level::Error,
        format!("could not save {}: no room", "x/".repeat(100)),
    );
    assert!(a.status_message().is_some());
    assert_eq!(a.status_clears_in(), Some(log::STATUS_SECS));
    update(&mut a, Action::Tick(90_061.0 + log::STATUS_SECS + 0.1));
    assert!(a.status_message().is_none(), "an old message clears");
    assert_eq!(a.status_clears_in(), None);
    a.say(Level::Info, "saved".into());
    assert_eq!(a.status_message().unwrap().1, "saved");
    // The log keeps both in full, with their times; `!` shows it and Esc closes it.
    assert_eq!(a.log.len(), 2);
    assert_eq!(a.log[0].clock(), "01:01:01");
    assert!(a.log[0].text.ends_with("x/x/: no room"));
    key(&mut a, Key::ch('!'));
    assert_eq!(a.log_view, Some(0));
    key(&mut a, Key::plain(KeyCode::Up));
    assert_eq!(a.log_view, Some(1));
    key(&mut a, Key::plain(KeyCode::Up)); // no further than the oldest
    assert_eq!(a.log_view, Some(1));
    key(&mut a, Key::plain(KeyCode::Esc));
    assert_eq!(a.log_view, None);
    let global = keys::lookup(&[keys::Scope::Global], Key::ch('!'));
    assert!(matches!(global, Some((_, Action::ToggleLog))));
}

#[test]
fn save_as_and_value_prompts_alike_replace_the_selected_prefill_when_typing() {
    let mut a = app();
    key(&mut a, Key::ch('S'));
    assert_eq!(text(&a), "default.toml");
    assert!(a.line.selected);
    typed(&mut a, "mine");
    assert_eq!(text(&a), "mine");
    key(&mut a, Key::plain(KeyCode::Esc));
    key(&mut a, Key::plain(KeyCode::Enter)); // the value of h
    assert_eq!(text(&a), "9.00");
    typed(&mut a, "8");
    assert_eq!(text(&a), "8");
    key(&mut a, Key::plain(KeyCode::Esc));
    // Moving first keeps the pre-filled text and edits it at the cursor.
    key(&mut a, Key::ch('S'));
    key(&mut a, Key::plain(KeyCode::Home));
    typed(&mut a, "my_");
    assert_eq!(text(&a), "my_default.toml");
}

#[test]
fn readline_keys_and_a_long_paste_in_a_prompt() {
    let mut a = app();
    key(&mut a, Key::ch('x'));
    assert_eq!(text(&a), "exports/default.dxf");
    key(&mut a, Key::ctrl('w'));
    assert_eq!(text(&a), "");
    typed(&mut a, "a/b c.svg");
    key(&mut a, Key::ctrl('a'));
    key(&mut a, Key::plain(KeyCode::Delete));
    assert_eq!(text(&a), "/b c.svg");
    key(&mut a, Key::ctrl('e'));
    key(&mut a, Key::ctrl('w'));
    assert_eq!(text(&a), "/b ");
    key(&mut a, Key::plain(KeyCode::Left));
    key(&mut a, Key::ctrl('k'));
    assert_eq!(text(&a), "/b");
    key(&mut a, Key::plain(KeyCode::End));
    key(&mut a, Key::ctrl('u'));
    assert_eq!(text(&a), "");
    // A 10 000-character paste arrives whole (not cut at 200 characters).
    let long = format!("exports/{}.svg", "d".repeat(10_000));
    update(&mut a, Action::PromptPaste(format!("{long}\n")));
    assert_eq!(text(&a), long);
    assert_eq!(a.line.cursor, long.chars().count());
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert!(
        matches!(fx.as_slice(), [Effect::Export(r)] if r.out.to_string_lossy() == long),
        "{fx:?}"
    );
}

#[test]
fn opening_or_restoring_a_session_keeps_the_time_and_the_log() {
    let mut a = app();
    update(&mut a, Action::Tick(1000.0));
    a.say(Level::Info, "before".into());
    let mut s = frogbench_study::session::Session::default_session();
    s.name = "restored one".into();
    update(
        &mut a,
        Action::RecoveryFound(vec![crate::app::Recovered {
            session: Box::new(s),
            path: None,
            file: "/tmp/fb-sessions/.recovery/unnamed.1.toml".into(),
            owner: "pid 1 on here".into(),
        }]),
    );
    key(&mut a, Key::ch('y'));
    assert_eq!(a.session.name, "restored one");
    assert_eq!(a.now, 1000.0);
    update(&mut a, Action::Tick(1002.0));
    let (_, shown) = a.status_message().expect("the restore message still shows");
    assert!(shown.contains("restored"), "{shown}");
    assert_eq!(a.log.first().map(|e| e.text.as_str()), Some("before"));
}
