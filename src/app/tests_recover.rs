//! The dialogs that keep work: restore (y / n / Esc), read-only, the conflicts of an external
//! edit and of a save; the field bounds and the saved session at every bound.

use super::tests::{app, key, runs};
use super::*;
use frogbench_study::design::{reference_design, NoseSection};
use frogbench_study::session_layout::text_keeping_layout;
use std::path::Path;

fn recovered(file: &str, flangeway: f64) -> Recovered {
    let mut s = Session::default_session();
    s.crossing.flangeway_mm = flangeway;
    Recovered {
        session: Box::new(s),
        path: None,
        file: PathBuf::from(file),
        owner: "pid 7 on h".into(),
    }
}

fn stamp(sum: &str) -> Option<FileStamp> {
    Some(FileStamp {
        modified_ms: Some(1),
        checksum: sum.into(),
    })
}

fn loaded(s: Session, sum: &str) -> Loaded {
    Loaded {
        path: "sessions/x.toml".into(),
        result: Ok((s, vec![])),
        stamp: stamp(sum),
        held_by: None,
    }
}

#[test]
fn restore_y_restores_n_discards_only_that_file_esc_keeps_it_and_enter_does_nothing() {
    let mut a = app();
    let found = vec![recovered("r/1.toml", 44.0), recovered("r/2.toml", 46.0)];
    update(&mut a, Action::RecoveryFound(found));
    assert!(key(&mut a, Key::plain(KeyCode::Enter)).is_empty());
    assert!(matches!(&a.prompt, Some(Prompt::Restore { more, .. }) if more.len() == 1));
    // Esc: nothing deleted, the next one offered.
    assert!(key(&mut a, Key::plain(KeyCode::Esc)).is_empty());
    assert!(a.message.as_ref().unwrap().1.contains("offered again"));
    assert!(
        matches!(&a.prompt, Some(Prompt::Restore { found, more }) if found.file == Path::new("r/2.toml") && more.is_empty())
    );
    let fx = key(&mut a, Key::ch('y'));
    assert_eq!(a.session.crossing.flangeway_mm, 46.0);
    assert!(a.dirty && a.prompt.is_none());
    assert!(!runs(&fx).is_empty());
    // Its own recovery file first, then the restored one goes.
    let w = fx
        .iter()
        .position(|e| matches!(e, Effect::WriteRecovery(_)));
    let d = fx
        .iter()
        .position(|e| *e == Effect::DeleteRecoveryFile("r/2.toml".into()));
    assert!(w.is_some() && d.is_some() && w < d, "{fx:?}");
    assert!(!fx.contains(&Effect::DeleteRecovery));
    // n: that file only, not this workbench's.
    let mut b = app();
    update(
        &mut b,
        Action::RecoveryFound(vec![recovered("r/3.toml", 44.0)]),
    );
    assert_eq!(
        key(&mut b, Key::ch('n')),
        vec![Effect::DeleteRecoveryFile("r/3.toml".into())]
    );
    assert_eq!(b.session.crossing.flangeway_mm, 42.0);
}

#[test]
fn a_held_session_is_read_only_saves_are_refused_and_a_copy_is_allowed() {
    let mut a = app();
    a.path = Some("/tmp/fb-sessions/x.toml".into());
    update(&mut a, Action::LockedBy("pid 9 on h".into()));
    assert!(matches!(&a.prompt, Some(Prompt::Locked { holder }) if holder == "pid 9 on h"));
    assert!(key(&mut a, Key::ch('y')).is_empty());
    assert!(a.prompt.is_none() && a.read_only.is_some());
    key(&mut a, Key::ch('+'));
    assert!(key(&mut a, Key::ch('s')).is_empty());
    let why = &a.message.as_ref().unwrap().1;
    assert!(
        why.contains("read-only") && why.contains("pid 9 on h"),
        "{why}"
    );
    // Save as the same name: refused too; another name: a save expecting nothing.
    key(&mut a, Key::ch('S'));
    assert!(key(&mut a, Key::plain(KeyCode::Enter)).is_empty());
    for _ in 0.."x.toml".len() {
        key(&mut a, Key::plain(KeyCode::Backspace));
    }
    key(&mut a, Key::ch('y'));
    let fx = key(&mut a, Key::plain(KeyCode::Enter));
    let Some(Effect::Save { path, expect, .. }) = fx.first() else {
        panic!("{fx:?}")
    };
    assert_eq!(
        (path, expect),
        (&PathBuf::from("/tmp/fb-sessions/y.toml"), &None)
    );
    let saved = Box::new((*a.session).clone());
    update(
        &mut a,
        Action::Saved {
            path: path.clone(),
            result: Ok(saved),
            stamp: stamp("s1"),
        },
    );
    assert!(a.read_only.is_none() && a.disk == stamp("s1"));
    // q in the dialog quits.
    let mut b = app();
    update(&mut b, Action::LockedBy("pid 9 on h".into()));
    assert!(key(&mut b, Key::ch('q')).contains(&Effect::Quit) && b.quit);
}

#[test]
fn an_external_edit_with_unsaved_edits_asks_and_never_drops_the_recovery_file() {
    let mut a = app();
    a.path = Some("sessions/x.toml".into());
    a.disk = stamp("mine");
    let mut theirs = Session::default_session();
    theirs.crossing.flangeway_mm = 40.0;
    // Our own save's event (same bytes): nothing.
    assert!(update(&mut a, Action::ExternalEdit(loaded(theirs.clone(), "mine"))).is_empty());
    key(&mut a, Key::ch('+'));
    let mine = a.session.clone();
    assert!(update(&mut a, Action::ExternalEdit(loaded(theirs.clone(), "t"))).is_empty());
    assert_eq!(a.session, mine, "the edits stay until the user chooses");
    assert!(matches!(a.prompt, Some(Prompt::ExternalConflict { .. })));
    // r: their version, the edits one undo away, the recovery file kept.
    let mut r = a.clone();
    let fx = key(&mut r, Key::ch('r'));
    assert_eq!(r.session.crossing.flangeway_mm, 40.0);
    assert!(!r.dirty && r.disk == stamp("t"));
    assert!(!fx.contains(&Effect::DeleteRecovery), "{fx:?}");
    key(&mut r, Key::ch('u'));
    assert_eq!(r.session, mine);
    // k: mine kept; the file's version is what a save now expects (and overwrites).
    let mut k = a.clone();
    let fx = key(&mut k, Key::ch('k'));
    assert!(!fx.contains(&Effect::DeleteRecovery));
    assert!(k.dirty && k.session == mine && k.disk == stamp("t"));
    assert!(
        matches!(key(&mut k, Key::ch('s')).first(), Some(Effect::Save { expect, .. }) if *expect == stamp("t"))
    );
    // Esc: mine kept, the save will find the change.
    let mut e = a.clone();
    assert!(key(&mut e, Key::plain(KeyCode::Esc)).is_empty());
    assert!(e.session == mine && e.disk == stamp("mine"));
    // Without unsaved edits the file's version is taken at once.
    let mut c = app();
    c.path = Some("sessions/x.toml".into());
    let fx = update(&mut c, Action::ExternalEdit(loaded(theirs, "t")));
    assert_eq!(c.session.crossing.flangeway_mm, 40.0);
    assert!(c.prompt.is_none() && runs(&fx).len() == 1);
}

#[test]
fn a_save_over_a_changed_file_asks_overwrite_reload_or_save_as() {
    let mut a = app();
    a.path = Some("sessions/x.toml".into());
    a.disk = stamp("loaded");
    key(&mut a, Key::ch('+'));
    let fx = key(&mut a, Key::ch('s'));
    assert!(matches!(fx.first(), Some(Effect::Save { expect, .. }) if *expect == stamp("loaded")));
    update(
        &mut a,
        Action::SaveConflict {
            path: "sessions/x.toml".into(),
            why: "it was changed on disk 3 s ago".into(),
        },
    );
    assert!(a.message.as_ref().unwrap().1.contains("not saved"));
    let mut o = a.clone();
    let fx = key(&mut o, Key::ch('o'));
    assert!(
        matches!(fx.first(), Some(Effect::Save { expect: None, path, .. }) if path == &PathBuf::from("sessions/x.toml"))
    );
    let mut r = a.clone();
    assert_eq!(
        key(&mut r, Key::ch('r')),
        vec![Effect::Reload("sessions/x.toml".into())]
    );
    let mut s = a.clone();
    key(&mut s, Key::ch('a'));
    assert!(matches!(s.prompt, Some(Prompt::SaveAs { .. })));
    // Other letters do nothing; Esc cancels without saving.
    let mut e = a.clone();
    assert!(key(&mut e, Key::ch('z')).is_empty());
    assert!(matches!(e.prompt, Some(Prompt::SaveConflict { .. })));
    assert!(key(&mut e, Key::plain(KeyCode::Esc)).is_empty() && e.prompt.is_none() && e.dirty);
}

fn h(a: &App) -> f64 {
    match a.session.crossing.nose {
        NoseSection::BSpline { h_mm, .. } => h_mm,
        _ => f64::NAN,
    }
}

#[test]
fn stepping_stops_at_the_bounds_and_typing_beyond_them_is_refused_naming_them() {
    let mut a = app();
    a.selected = 0; // h, 9 mm, bounds [5, 14]
    for _ in 0..6 {
        key(&mut a, Key::ch('L'));
    }
    assert_eq!(h(&a), 14.0);
    assert!(key(&mut a, Key::ch('L')).is_empty());
    assert!(a
        .message
        .as_ref()
        .unwrap()
        .1
        .contains("at its bound ([5, 14] mm)"));
    key(&mut a, Key::plain(KeyCode::Enter));
    key(&mut a, Key::ch('1'));
    key(&mut a, Key::ch('5'));
    assert!(key(&mut a, Key::plain(KeyCode::Enter)).is_empty());
    let why = &a.message.as_ref().unwrap().1;
    assert!(why.contains("15 is outside the bounds [5, 14] mm"), "{why}");
    assert!(
        matches!(a.prompt, Some(Prompt::Value { .. })),
        "the typed text stays"
    );
    // A field with a physical range (session::PHYSICAL_RANGES, the loader's) stops at it:
    // pads 0.1..=1e5 MN/m.
    let f = fields::by_key("track.rail_pad_stiffness_mn_per_m").unwrap();
    assert_eq!(bounds::stepped(f, 15.0, 5.0), Ok(5.0));
    assert_eq!(bounds::stepped(f, 15.0, -35.0), Ok(0.1));
    assert!(bounds::stepped(f, 0.1, -4.9).is_err());
    assert!(bounds::typed(f, 0.0).unwrap_err().contains("[0.1, 100000]"));
    // A positive field without one (a sleeper-independent load) never reaches 0.
    let b = bounds::of_key("vehicle.unlisted_stiffness_mn_per_m");
    assert!(b.lower_open && b.lower == 0.0);
}

/// Every field at its lower and at its upper bound saves into a session the loader reads
/// back as it was; just outside a finite bound the loader refuses it.
#[test]
fn every_field_at_its_bounds_saves_a_session_the_loader_reads_back() {
    let bspline = Session::default_session();
    let mut ellipse = Session::default_session();
    ellipse.crossing = reference_design("ref_1in15_semi_ellipse").unwrap();
    let mut tried = 0;
    for f in FIELDS {
        let base = [&bspline, &ellipse]
            .into_iter()
            .find(|s| (f.get)(s).is_some())
            .unwrap_or_else(|| panic!("{}: applies to no session", f.key));
        let b = bounds::of_key(f.key);
        assert!(
            b.lower > f64::MIN && b.lower.is_finite(),
            "{}: no bounds",
            f.key
        );
        let lowest = if b.lower_open {
            f64::MIN_POSITIVE
        } else {
            b.lower
        };
        for v in [lowest, b.upper] {
            assert!(bounds::typed(f, v).is_ok(), "{} = {v}", f.key);
            let mut s = base.clone();
            (f.set)(&mut s, v);
            let text = text_keeping_layout(&s, Some(frogbench_study::session::DEFAULT_TOML), "t")
                .unwrap_or_else(|e| panic!("{} = {v}: {e}", f.key));
            assert_eq!(Session::parse(&text, "t").unwrap(), s, "{} = {v}", f.key);
            tried += 1;
        }
        let mut outside = vec![b.lower - 1e-6];
        if b.upper < f64::MAX {
            outside.push(b.upper + 1e-6);
        }
        for v in outside {
            assert!(bounds::typed(f, v).is_err(), "{} = {v}", f.key);
            let mut s = base.clone();
            (f.set)(&mut s, v);
            assert!(
                text_keeping_layout(&s, None, "t").is_err(),
                "{} = {v}: the loader takes it, the bounds are too narrow",
                f.key
            );
        }
    }
    assert_eq!(tried, 2 * FIELDS.len());
}
