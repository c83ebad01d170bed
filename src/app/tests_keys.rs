//! The key table against the key handler: in every view and mode the handler takes exactly
//! the keys the table lists (and does what the table says), and the dialogs and the undo of a
//! restore behave as the table's help says.

use super::super::tests::{app, key};
use super::super::*;
use super::*;
use std::path::PathBuf;

/// Every key the terminal can give the workbench: the named keys, the printable ASCII
/// characters, and Ctrl with a letter.
fn all_keys() -> Vec<Key> {
    use KeyCode as K;
    let named = [
        K::Enter,
        K::Esc,
        K::Backspace,
        K::Tab,
        K::BackTab,
        K::Up,
        K::Down,
        K::Left,
        K::Right,
        K::PageUp,
        K::PageDown,
        K::Home,
        K::End,
        K::Delete,
    ];
    let mut v: Vec<Key> = named.into_iter().map(Key::plain).collect();
    v.extend((b' '..=b'~').map(|c| Key::ch(c as char)));
    v.extend((b'a'..=b'z').map(|c| Key::ctrl(c as char)));
    v
}

fn recovered() -> Recovered {
    Recovered {
        session: Box::new(Session::default_session()),
        path: None,
        file: PathBuf::from("r/1.toml"),
        owner: "pid 7 on h".into(),
    }
}

/// An app in each view and in each mode, with the scopes that should apply.
fn states() -> Vec<(String, App, Vec<Scope>)> {
    let mut out = Vec::new();
    for v in View::ALL {
        let mut a = app();
        a.view = v;
        out.push((format!("{v:?}"), a, vec![Scope::View(v), Scope::Global]));
    }
    let prompts = [
        Prompt::Value {
            target: Target::Field("crossing.nose.h_mm"),
            text: "8".into(),
            fresh: true,
        },
        Prompt::SaveAs { text: "x".into() },
        Prompt::Open {
            files: vec![PathBuf::from("a.toml")],
            selected: 0,
        },
        Prompt::Restore {
            found: Box::new(recovered()),
            more: vec![],
        },
        Prompt::Locked {
            holder: "pid 1 on h".into(),
        },
        Prompt::ExternalConflict {
            session: Box::new(Session::default_session()),
            stamp: None,
        },
        Prompt::SaveConflict {
            path: PathBuf::from("a.toml"),
            why: "changed".into(),
        },
        Prompt::ConfirmQuit,
        Prompt::ConfirmOverwrite {
            path: PathBuf::from("a.toml"),
            text: "a".into(),
        },
        Prompt::ConfirmOpen {
            path: PathBuf::from("a.toml"),
        },
    ];
    for p in prompts {
        let mut a = app();
        let m = Mode::of_prompt(&p);
        a.prompt = Some(p);
        out.push((format!("{m:?}"), a, vec![Scope::Mode(m)]));
    }
    let mut a = app();
    a.help = true;
    out.push(("help".into(), a, vec![Scope::Mode(Mode::Help)]));
    let mut a = app();
    a.log_view = Some(0);
    out.push(("log".into(), a, vec![Scope::Mode(Mode::Log)]));
    let mut a = app();
    a.inspect = Some(inspect::Inspector {
        index: 0,
        table: false,
    });
    out.push(("inspect".into(), a, vec![Scope::Mode(Mode::Inspect)]));
    out
}

/// What the table says `key` does under `scopes`, read from the bindings directly (not
/// through the handler's lookup): a listed key (either case for dialog answers), else
/// typing, else "any other key".
fn table_says(scopes: &[Scope], key: Key) -> Option<String> {
    let bs: Vec<&Binding> = keys::all_bindings()
        .filter(|b| scopes.contains(&b.scope))
        .collect();
    let any_case = scopes
        .iter()
        .any(|s| matches!(s, Scope::Mode(m) if m.any_case()));
    let folded = match key.code {
        KeyCode::Char(c) if any_case && !key.ctrl => Key::ch(c.to_ascii_lowercase()),
        _ => key,
    };
    let listed = bs
        .iter()
        .find(|b| matches!(b.keys, Keys::List(ks) if ks.contains(&folded)));
    let printable = !key.ctrl && matches!(key.code, KeyCode::Char(_));
    let b = listed
        .or_else(|| bs.iter().find(|b| b.keys == Keys::Typing && printable))
        .or_else(|| bs.iter().find(|b| b.keys == Keys::Other))?;
    Some(match (&b.does, key.code) {
        (Does::Act(a), _) => format!("{a:?}"),
        (Does::Type, KeyCode::Char(c)) => format!("{:?}", Action::PromptChar(c)),
        (Does::Type, _) => return None,
    })
}

#[test]
fn in_every_view_and_mode_the_handler_takes_exactly_the_keys_of_the_table() {
    let keys = all_keys();
    for (name, a, scopes) in states() {
        assert_eq!(active_scopes(&a), scopes, "{name}");
        for &k in &keys {
            let handled = action_for_key(&a, k).map(|x| format!("{x:?}"));
            assert_eq!(handled, table_says(&scopes, k), "{name}: {k:?}");
        }
    }
}

#[test]
fn no_key_is_bound_twice_where_it_applies_and_every_binding_is_explained() {
    let mut scopes: Vec<Vec<Scope>> = View::ALL
        .iter()
        .map(|&v| vec![Scope::View(v), Scope::Global])
        .collect();
    scopes.extend(Mode::ALL.iter().map(|&m| vec![Scope::Mode(m)]));
    for s in &scopes {
        let mut seen = Vec::new();
        for b in bindings_of(s) {
            assert!(!b.help.is_empty() && b.help.len() <= 29, "{}", b.help);
            if let Keys::List(ks) = b.keys {
                for k in ks {
                    assert!(!seen.contains(k), "{k:?} bound twice in {s:?}");
                    seen.push(*k);
                }
            }
        }
        // Every scope has at least one binding the key bar shows.
        assert!(bindings_of(s).any(|b| b.bar.is_some()), "{s:?}");
    }
    // Every mode a state can be in has bindings (no mode without keys).
    for m in Mode::ALL {
        assert!(bindings_of(&[Scope::Mode(m)]).count() > 0, "{m:?}");
    }
}

#[test]
fn keys_are_scoped_to_their_view() {
    let mut a = app();
    // `m` switches the model in the design view only, `w` the wheel input in the track view.
    assert!(matches!(
        action_for_key(&a, Key::ch('m')),
        Some(Action::ToggleModel)
    ));
    assert!(action_for_key(&a, Key::ch('w')).is_none());
    assert!(action_for_key(&a, Key::ch('g')).is_none());
    a.view = View::Track;
    assert!(action_for_key(&a, Key::ch('m')).is_none());
    assert!(matches!(
        action_for_key(&a, Key::ch('w')),
        Some(Action::ToggleWheelInput)
    ));
    a.view = View::Optimisation;
    assert!(matches!(
        action_for_key(&a, Key::ch('g')),
        Some(Action::ToggleOptimisation)
    ));
    // h/l step the value in the editing views (shown as "h/l value" on the key bar).
    a.view = View::Design;
    let l = lookup(&active_scopes(&a), Key::ch('l')).unwrap();
    assert_eq!(l.0.bar, Some(("h/l", "value")));
}

#[test]
fn after_a_restore_u_undoes_back_to_the_session_before_it() {
    let mut a = app();
    let before = a.session.clone();
    let mut r = recovered();
    r.session.crossing.flangeway_mm = 46.0;
    update(&mut a, Action::RecoveryFound(vec![r]));
    key(&mut a, Key::ch('y'));
    assert_eq!(a.session.crossing.flangeway_mm, 46.0);
    assert!(a.dirty);
    let fx = key(&mut a, Key::ch('u'));
    assert_eq!(a.session, before);
    assert!(!a.dirty);
    assert!(fx.contains(&Effect::DeleteRecovery), "{fx:?}");
    key(&mut a, Key::ch('U'));
    assert_eq!(a.session.crossing.flangeway_mm, 46.0);
}

/// An app with an unsaved edit (saved to `sessions/mine.toml`), its open list showing
/// `sessions/other.toml`, and Enter pressed on it.
fn asked_to_open() -> App {
    let mut a = app();
    a.path = Some(PathBuf::from("sessions/mine.toml"));
    key(&mut a, Key::ch('l'));
    assert!(a.dirty);
    update(
        &mut a,
        Action::SessionFiles(vec![PathBuf::from("sessions/other.toml")]),
    );
    assert!(key(&mut a, Key::plain(KeyCode::Enter)).is_empty());
    assert!(matches!(&a.prompt, Some(Prompt::ConfirmOpen { .. })));
    a
}

#[test]
fn open_with_unsaved_edits_offers_save_discard_and_cancel() {
    let other = PathBuf::from("sessions/other.toml");
    // Esc: nothing opened, the edit kept.
    let mut a = asked_to_open();
    let edited = a.session.clone();
    assert!(key(&mut a, Key::plain(KeyCode::Esc)).is_empty());
    assert!(a.prompt.is_none() && a.dirty && a.session == edited);
    // d: opens without saving, this workbench's recovery file of the edits removed.
    let mut a = asked_to_open();
    let fx = key(&mut a, Key::ch('d'));
    assert_eq!(
        fx,
        vec![Effect::DeleteRecovery, Effect::Open(other.clone())]
    );
    // s: saves; the file opens only once the save succeeded.
    let mut a = asked_to_open();
    let fx = key(&mut a, Key::ch('s'));
    let Some(Effect::Save { path, session, .. }) = fx.first() else {
        panic!("a save expected: {fx:?}");
    };
    assert_eq!(path, &PathBuf::from("sessions/mine.toml"));
    let saved = Action::Saved {
        path: path.clone(),
        result: Ok(Box::new((**session).clone())),
        stamp: None,
    };
    let fx = update(&mut a, saved);
    assert!(fx.contains(&Effect::Open(other.clone())), "{fx:?}");
    // A failed save opens nothing, and the next save opens nothing either.
    let mut a = asked_to_open();
    key(&mut a, Key::ch('s'));
    let failed = Action::Saved {
        path: PathBuf::from("sessions/mine.toml"),
        result: Err("disk full".into()),
        stamp: None,
    };
    assert!(update(&mut a, failed).is_empty());
    assert!(a.message.as_ref().unwrap().1.contains("not opened"));
    assert!(a.dirty && a.pending_open.is_none());
}

#[test]
fn save_then_open_of_a_session_without_a_file_asks_its_name_and_cancel_forgets_the_open() {
    let mut a = asked_to_open();
    a.path = None;
    key(&mut a, Key::ch('s'));
    assert!(matches!(&a.prompt, Some(Prompt::SaveAs { .. })));
    assert!(a.pending_open.is_some());
    key(&mut a, Key::plain(KeyCode::Esc));
    assert!(a.pending_open.is_none() && a.dirty);
}

#[test]
fn a_click_selects_a_row_of_the_view_shown_only() {
    use super::super::views::Rows;
    let mut a = app();
    a.view = View::Track;
    let click = |view, row| Action::SelectRow {
        view,
        rows: Rows::Targets,
        row,
    };
    update(&mut a, click(View::Track, 3));
    assert_eq!(a.selected, 3);
    // A click on a frame of another view, past the rows, or under a prompt does nothing.
    update(&mut a, click(View::Design, 1));
    update(&mut a, click(View::Track, 10_000));
    a.prompt = Some(Prompt::ConfirmQuit);
    update(&mut a, click(View::Track, 0));
    assert_eq!(a.selected, 3);
}
