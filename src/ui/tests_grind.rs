//! The design view with a grinding plan at 80x24, 120x40 and 200x60: the default design
//! (h = 9 mm) grinding from the same crossing with h = 10 mm sliced every 10 mm (as
//! `docs/plots/grind_h9_against_h10.svg`), the sections chosen with `c` so that the first
//! is at 590 mm, where the plan removes 1.0 mm.

use super::tests::{press, settle, snap};
use crate::app::{update, Action, App, Key, KeyCode};
use frogbench_study::design::NoseSection;
use frogbench_study::export::slcs::as_measured;
use frogbench_study::session::{ProfileRef, Session};
use std::path::PathBuf;
use std::sync::Arc;

/// The default design with nose height `h` mm at section III, sliced every 10 mm.
fn sliced_with_h(h: f64) -> Arc<frogbench_models::geometry::MeasuredCrossing> {
    let mut d = Session::default_session().crossing;
    if let NoseSection::BSpline { h_mm, .. } = &mut d.nose {
        *h_mm = h;
    }
    let c = d.crossing().unwrap();
    let xs: Vec<f64> = (0..=120).map(|k| k as f64 * 0.01).collect();
    Arc::new(as_measured(&c, &xs).unwrap())
}

/// The default session grinding from the crossing with nose height `h` mm, its runs done, the
/// sections at 590, 300, 150 and 900 mm.
fn grinding_from_h(h: f64) -> App {
    let mut s = Session::default_session();
    s.profiles.grind_from = vec![ProfileRef {
        path: Some("h10.slcs".into()),
        ..ProfileRef::default()
    }];
    let mut app = App::new(s, None, PathBuf::from("sessions"));
    let fx = update(&mut app, Action::Start);
    settle(&mut app, fx);
    let source = app.grind.source.clone();
    update(
        &mut app,
        Action::GrindFromRead {
            source,
            result: Ok((sliced_with_h(h), vec!["h10.slcs 121 slices".into()])),
        },
    );
    press(&mut app, Key::ch('c'));
    for _ in 0..40 {
        press(&mut app, Key::plain(KeyCode::Backspace));
    }
    for c in "590 300 150 900".chars() {
        press(&mut app, Key::ch(c));
    }
    press(&mut app, Key::plain(KeyCode::Enter));
    assert_eq!(app.sections_mm, [590.0, 300.0, 150.0, 900.0]);
    app
}

/// The cells of the first section's depth strip with at least 6 of their 8 braille dots set:
/// how much of the strip the removal fills (the outlines and the strip's line have fewer).
fn dense_strip_cells(s: &str) -> usize {
    let lines: Vec<Vec<char>> = s.lines().map(|l| l.chars().collect()).collect();
    let top = lines
        .iter()
        .position(|l| l.starts_with(&['┌', 'x']))
        .expect("the sections' titles");
    let foot = lines
        .iter()
        .position(|l| l.first() == Some(&'└') && l.iter().collect::<String>().contains("mm2"))
        .expect("the sections' feet");
    let end = lines[foot].iter().position(|&c| c == '┘').unwrap();
    let rows = usize::from(super::grind::strip_rows((foot - top - 1) as u16));
    lines[foot - rows..foot]
        .iter()
        .flat_map(|l| l[1..end].iter())
        .filter(|&&c| {
            ('\u{2800}'..='\u{28ff}').contains(&c) && (c as u32 - 0x2800).count_ones() >= 6
        })
        .count()
}

fn check(s: &str) {
    // The legend, and the areas of the sections in mm2 in their feet.
    assert!(s.contains("design") && s.contains("measured"), "{s}");
    assert!(s.contains("mm2"), "{s}");
    // The 1 mm removal at 590 mm fills several cells of its strip.
    assert!(dense_strip_cells(s) >= 6, "{s}");
    // The totals: both rails, volumes in mm3.
    assert!(
        s.contains("mm3") && s.contains("│nose") && s.contains("│wing"),
        "{s}"
    );
}

#[test]
fn design_view_grinding_80x24() {
    let s = snap(&grinding_from_h(10.0), 80, 24);
    check(&s);
    // Every grinding row whole: the volumes and the deepest points of both rails.
    assert!(s.contains("rem removed, mis missing"), "{s}");
    assert!(s.contains("rem mm3 deep mm mis mm3 deep mm"), "{s}");
    assert!(s.contains("│nose   15352    1.00       8    0.01"), "{s}");
    assert!(s.contains("│wing       0    0.00      91    0.00"), "{s}");
    insta::assert_snapshot!("grind_80x24", s);
}

#[test]
fn design_view_grinding_120x40() {
    let s = snap(&grinding_from_h(10.0), 120, 40);
    check(&s);
    insta::assert_snapshot!("grind_120x40", s);
}

#[test]
fn design_view_grinding_200x60() {
    let s = snap(&grinding_from_h(10.0), 200, 60);
    check(&s);
    insta::assert_snapshot!("grind_200x60", s);
}

#[test]
fn without_removal_the_strip_stays_empty() {
    // The design against its own slices: nothing beyond the tolerance, no bar.
    for (w, h) in [(80, 24), (120, 40), (200, 60)] {
        let s = snap(&grinding_from_h(9.0), w, h);
        assert_eq!(dense_strip_cells(&s), 0, "{s}");
    }
}
