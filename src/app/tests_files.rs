//! The update logic around files: save-as, quit, recovery, external edits; the README's key
//! table.

use super::tests::{app, key, runs};
use super::*;
use std::path::PathBuf;

#[test]
fn save_without_a_file_asks_for_a_name_in_the_sessions_folder() {
    let mut a = app();
    key(&mut a, Key::ch('+'));
    key(&mut a, Key::ch('s'));
    assert!(matches!(&a.prompt, Some(Prompt::SaveAs { text }) if text == "default.toml"));
    for _ in 0.."default.toml".len() {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    for c in "mine".chars() {
        key(&mut a, Key::ch(c));
    }
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    let Some(Effect::Save { path, session, .. }) = fx.first() else {
        panic!("{fx:?}")
    };
    assert_eq!(path, &PathBuf::from("/tmp/fb-sessions/mine.toml"));
    let saved = Box::new((**session).clone());
    let fx = update(
        &mut a,
        Action::Saved {
            path: path.clone(),
            result: Ok(saved),
            stamp: None,
        },
    );
    assert!(!a.dirty && fx.contains(&Effect::DeleteRecovery));
    assert_eq!(a.file_name(), "mine.toml");
    assert!(fx
        .iter()
        .any(|e| matches!(e, Effect::Watch(p) if p.len() == 1)));
    assert!(prompt::save_as_path(&a.sessions_dir, "../x").is_err());
}

#[test]
fn quit_asks_when_dirty() {
    let mut a = app();
    assert!(key(&mut a, Key::ch('q')).contains(&Effect::Quit));
    let mut a = app();
    key(&mut a, Key::ch('+'));
    assert!(key(&mut a, Key::ch('q')).is_empty());
    assert_eq!(a.prompt, Some(Prompt::ConfirmQuit));
    assert!(key(&mut a, Key::ch('x')).is_empty());
    key(&mut a, Key::ch('n'));
    assert!(a.prompt.is_none() && !a.quit);
}

#[test]
fn external_edits_reload_or_are_rejected() {
    let mut a = app();
    a.path = Some("sessions/x.toml".into());
    let mut s = Session::default_session();
    s.crossing.flangeway_mm = 40.0;
    let fx = update(
        &mut a,
        Action::ExternalEdit(Loaded {
            path: "sessions/x.toml".into(),
            result: Ok((s.clone(), vec![])),
            stamp: None,
            held_by: None,
        }),
    );
    assert_eq!(a.session.crossing.flangeway_mm, 40.0);
    assert_eq!(runs(&fx).len(), 1);
    // The same content again (e.g. our own save) changes nothing.
    assert!(update(
        &mut a,
        Action::ExternalEdit(Loaded {
            path: "x".into(),
            result: Ok((s, vec![])),
            stamp: None,
            held_by: None,
        })
    )
    .is_empty());
    let fx = update(
        &mut a,
        Action::ExternalEdit(Loaded {
            path: "x".into(),
            result: Err("x.toml:3: bad".into()),
            stamp: None,
            held_by: None,
        }),
    );
    assert!(fx.is_empty());
    assert_eq!(a.session.crossing.flangeway_mm, 40.0);
    assert!(a
        .message
        .as_ref()
        .unwrap()
        .1
        .contains("keeping the last good version"));
    key(&mut a, Key::ch('u'));
    assert_eq!(a.session.crossing.flangeway_mm, 42.0);
}

#[test]
fn the_readme_lists_every_binding() {
    let readme = include_str!("../../README.md");
    for b in keys::all_bindings() {
        let keys = match b.keys {
            keys::Keys::List(ks) => ks
                .iter()
                .map(|k| format!("`{}`", k.label()))
                .collect::<Vec<_>>()
                .join(" "),
            _ => b.keys_label(),
        };
        let row = format!("| {keys} | {} |", b.help);
        assert!(readme.contains(&row), "README lacks the key row: {row}");
    }
}

#[test]
fn open_lists_the_sessions_folder_and_opens_the_chosen_file() {
    let mut a = app();
    let fx = key(&mut a, Key::ch('o'));
    assert_eq!(
        fx,
        vec![Effect::ListSessions(PathBuf::from("/tmp/fb-sessions"))]
    );
    update(&mut a, Action::SessionFiles(vec![]));
    assert!(a.prompt.is_none() && a.message.as_ref().unwrap().1.contains("no session files"));
    let files = vec![PathBuf::from("s/a.toml"), PathBuf::from("s/b.toml")];
    update(&mut a, Action::SessionFiles(files));
    key(&mut a, Key::plain(KeyCode::Down));
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert_eq!(fx, vec![Effect::Open(PathBuf::from("s/b.toml"))]);
    let mut s = Session::default_session();
    s.name = "b".into();
    let fx = update(
        &mut a,
        Action::Opened(Loaded {
            path: "s/b.toml".into(),
            result: Ok((s, vec![])),
            stamp: None,
            held_by: None,
        }),
    );
    assert_eq!(
        (a.session.name.as_str(), a.file_name().as_str()),
        ("b", "b.toml")
    );
    assert_eq!(a.base, PathBuf::from("s"));
    assert!(fx.iter().any(|e| matches!(e, Effect::RunReference(..))));
    assert_eq!(runs(&fx).len(), 1);
    assert!(fx.contains(&Effect::Watch(vec![PathBuf::from("s/b.toml")])));
    // A bad file is reported and the session kept.
    update(
        &mut a,
        Action::Opened(Loaded {
            path: "s/c.toml".into(),
            result: Err("c.toml:1: bad".into()),
            stamp: None,
            held_by: None,
        }),
    );
    assert_eq!(a.session.name, "b");
    assert!(a.message.as_ref().unwrap().1.contains("cannot open"));
}

#[test]
fn a_failed_save_keeps_the_changes_and_says_why() {
    let mut a = app();
    a.path = Some("/nonexistent/x.toml".into());
    key(&mut a, Key::ch('+'));
    let fx = key(&mut a, Key::ch('s'));
    assert!(matches!(fx.first(), Some(Effect::Save { .. })));
    let fx = update(
        &mut a,
        Action::Saved {
            path: "/nonexistent/x.toml".into(),
            result: Err("permission denied".into()),
            stamp: None,
        },
    );
    assert!(fx.is_empty() && a.dirty);
    assert!(a.message.as_ref().unwrap().1.contains("permission denied"));
}

#[test]
fn a_changed_profile_file_reruns_and_profile_files_are_watched() {
    let mut a = app();
    a.session_mut().profiles.wheel = frogbench_study::session::ProfileRef {
        library: None,
        path: Some("../profiles/w.whl".into()),
        checksum: None,
        body: None,
        ..Default::default()
    };
    a.path = Some("sessions/x.toml".into());
    a.base = "sessions".into();
    assert_eq!(
        a.watched_files(),
        vec![
            PathBuf::from("sessions/x.toml"),
            PathBuf::from("sessions/../profiles/w.whl")
        ]
    );
    let g = a.generation;
    let fx = update(
        &mut a,
        Action::ProfileChanged("sessions/../profiles/w.whl".into()),
    );
    assert_eq!(runs(&fx), vec![g + 1]);
    assert!(a.result_is_stale() || a.result.is_none());
}

#[test]
fn export_asks_for_a_path_whose_extension_is_the_format() {
    let mut a = app();
    let fx = key(&mut a, Key::ch('x'));
    assert!(fx.is_empty());
    match &a.prompt {
        Some(Prompt::Export { text }) => assert_eq!(text, "exports/default.dxf"),
        p => panic!("export prompt expected, found {p:?}"),
    }
    // A path without a known extension is refused and the prompt stays, with the text.
    for _ in 0.."dxf".len() {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    for c in "txt".chars() {
        key(&mut a, Key::ch(c));
    }
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert!(fx.is_empty());
    assert!(matches!(&a.prompt, Some(Prompt::Export { text }) if text == "exports/default.txt"));
    let (level, why) = a.message.clone().unwrap();
    assert_eq!(level, Level::Error);
    assert!(why.contains(".csv, .dxf, .svg or .slcs"), "{why}");
    // .svg: the request carries the session, the design's own name and the design view's
    // sections (those chosen with `c`); no grinding plan without a measured crossing.
    for _ in 0.."txt".len() {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    for c in "SVG".chars() {
        key(&mut a, Key::ch(c));
    }
    a.sections_mm = [200.0, 300.0, 600.0, 900.0];
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert!(a.prompt.is_none());
    match fx.as_slice() {
        [Effect::Export(r)] => {
            assert_eq!(r.format, frogbench_study::export::ExportFormat::Svg);
            assert_eq!(r.out, PathBuf::from("exports/default.SVG"));
            assert_eq!(r.sections_mm, vec![200.0, 300.0, 600.0, 900.0]);
            assert!(r.grind.is_none());
            assert_eq!(r.design_name, "default");
            assert_eq!(r.session, a.session);
        }
        fx => panic!("one export effect expected, found {fx:?}"),
    }
    // The answer goes to the status line.
    update(
        &mut a,
        Action::Exported(Err("section x = 200 mm from TP: no nose".into())),
    );
    let (level, why) = a.message.clone().unwrap();
    assert_eq!(level, Level::Error);
    assert!(
        why.starts_with("export FAILED: section x = 200 mm"),
        "{why}"
    );
}

#[test]
fn export_path_formats() {
    use frogbench_study::export::ExportFormat as F;
    let f = |p: &str| export::format_of(std::path::Path::new(p));
    assert_eq!(f("a/b.csv"), Ok(F::Csv));
    assert_eq!(f("b.Dxf"), Ok(F::Dxf));
    assert_eq!(f("b.slcs"), Ok(F::Slcs));
    assert!(f("b").is_err() && f("b.dwg").is_err());
}

/// Types `s` into the prompt open.
fn type_text(a: &mut App, s: &str) {
    for c in s.chars() {
        key(a, Key::ch(c));
    }
}

#[test]
fn save_as_asks_before_overwriting_another_file_and_keeps_the_name_typed() {
    let mut a = app();
    a.path = Some(PathBuf::from("/tmp/fb-sessions/own.toml"));
    key(&mut a, Key::ch('+'));
    key(&mut a, Key::ch('S'));
    type_text(&mut a, "other");
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    let path = PathBuf::from("/tmp/fb-sessions/other.toml");
    assert!(
        matches!(fx.as_slice(), [Effect::Save { path: p, confirm: Some(t), expect: None, .. }]
            if *p == path && t == "other"),
        "{fx:?}"
    );
    // The file exists: asked, nothing written.
    let fx = update(
        &mut a,
        Action::SaveTargetExists {
            path: path.clone(),
            text: "other".into(),
        },
    );
    assert!(fx.is_empty());
    assert!(matches!(&a.prompt, Some(Prompt::ConfirmOverwrite { path: p, .. }) if *p == path));
    assert_eq!(
        a.message.as_ref().unwrap().1,
        "/tmp/fb-sessions/other.toml exists: overwrite? y/n"
    );
    // Any key but `y` (Enter too) goes back to the name as typed, the cursor at its end.
    for k in [
        Key::ch('n'),
        Key::plain(KeyCode::Enter),
        Key::plain(KeyCode::Esc),
    ] {
        update(
            &mut a,
            Action::SaveTargetExists {
                path: path.clone(),
                text: "other".into(),
            },
        );
        assert!(key(&mut a, k).is_empty());
        assert!(
            matches!(&a.prompt, Some(Prompt::SaveAs { text }) if text == "other"),
            "{:?}",
            a.prompt
        );
        assert!(a.dirty && !a.quit);
    }
    // Typing goes on after the name (it is not replaced).
    type_text(&mut a, "2");
    assert!(matches!(&a.prompt, Some(Prompt::SaveAs { text }) if text == "other2"));
    // `y` overwrites.
    key(&mut a, Key::plain(KeyCode::Backspace));
    key(&mut a, Key::plain(KeyCode::Enter));
    update(
        &mut a,
        Action::SaveTargetExists {
            path: path.clone(),
            text: "other".into(),
        },
    );
    let fx = key(&mut a, Key::ch('y'));
    assert!(
        matches!(fx.as_slice(), [Effect::Save { path: p, confirm: None, expect: None, .. }]
            if *p == path),
        "{fx:?}"
    );
    assert!(a.prompt.is_none());
}

#[test]
fn save_as_to_the_sessions_own_file_does_not_ask() {
    let mut a = app();
    a.path = Some(PathBuf::from("/tmp/fb-sessions/own.toml"));
    key(&mut a, Key::ch('S'));
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    assert!(
        matches!(fx.as_slice(), [Effect::Save { confirm: None, .. }]),
        "{fx:?}"
    );
}

#[test]
fn the_first_save_of_a_grind_from_session_adds_checksums_and_clears_unsaved() {
    use frogbench_study::session_layout::save_keeping_layout;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("fb-first-save-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("sessions")).unwrap();
    std::fs::create_dir_all(dir.join("profiles/measured")).unwrap();
    for f in ["MBench_S1002_v3.prw", "uk_crossing.slcs"] {
        let from = root.join("profiles/measured").join(f);
        std::fs::copy(from, dir.join("profiles/measured").join(f)).unwrap();
    }
    let original = std::fs::read_to_string(root.join("sessions/uk_crossing_grind.toml")).unwrap();
    let path = dir.join("sessions/grind.toml");
    std::fs::write(&path, &original).unwrap();
    let loaded = Session::load(&path).unwrap().session;
    assert!(loaded.profiles.grind_from[0].checksum.is_none());
    assert!(loaded.profiles.wheel.checksum.is_none());
    let mut a = App::new(loaded, Some(path.clone()), dir.join("sessions"));
    // An edit, then its save (as the tui writes it).
    key(&mut a, Key::ch('+'));
    assert!(a.dirty);
    let fx = key(&mut a, Key::ch('s'));
    let Some(Effect::Save { session, .. }) = fx.first() else {
        panic!("{fx:?}")
    };
    let mut written = (**session).clone();
    save_keeping_layout(&mut written, &path, Some(&original)).unwrap();
    assert!(written.profiles.grind_from[0].checksum.is_some());
    assert!(written.profiles.wheel.checksum.is_some());
    let fx = update(
        &mut a,
        Action::Saved {
            path: path.clone(),
            result: Ok(Box::new(written.clone())),
            stamp: None,
        },
    );
    assert!(!a.dirty, "a saved session is not unsaved");
    assert_eq!(*a.session, written);
    assert_eq!(
        a.saved_key,
        Some(frogbench_study::run::key::session_key(&written))
    );
    assert!(fx.contains(&Effect::DeleteRecovery), "{fx:?}");
    assert!(key(&mut a, Key::ch('q')).contains(&Effect::Quit));
    assert!(a.prompt.is_none());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_edit_made_while_a_save_was_in_flight_stays_unsaved() {
    let mut a = app();
    a.path = Some("/tmp/fb-sessions/x.toml".into());
    key(&mut a, Key::ch('+'));
    let fx = key(&mut a, Key::ch('s'));
    let Some(Effect::Save { session, .. }) = fx.first() else {
        panic!("{fx:?}")
    };
    let mut written = (**session).clone();
    written.profiles.wheel.checksum = Some("fnv1a64:0123".into());
    key(&mut a, Key::ch('+'));
    let fx = update(
        &mut a,
        Action::Saved {
            path: "/tmp/fb-sessions/x.toml".into(),
            result: Ok(Box::new(written)),
            stamp: None,
        },
    );
    assert!(a.dirty && !fx.contains(&Effect::DeleteRecovery));
    assert!(key(&mut a, Key::ch('q')).is_empty());
    assert_eq!(a.prompt, Some(Prompt::ConfirmQuit));
}
