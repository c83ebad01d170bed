//! The grinding plan in the workbench: the measured crossing is read once as an effect, the
//! plan follows every design edit without reading again, and a stale answer is ignored.

use super::tests::key;
use super::*;
use frogbench_engine::export::slcs::as_measured;
use frogbench_engine::geometry::{BodyKind, MeasuredCrossing, NoseSection};
use frogbench_engine::session::ProfileRef;

/// The default design with `h_mm = h`, as a measured crossing sliced every 20 mm.
fn measured_with_h(h: f64) -> Arc<MeasuredCrossing> {
    let mut d = Session::default_session().crossing;
    if let NoseSection::BSpline { h_mm, .. } = &mut d.nose {
        *h_mm = h;
    }
    let c = Crossing::new(&d).unwrap();
    let xs: Vec<f64> = (0..=60).map(|k| k as f64 * 0.02).collect();
    Arc::new(as_measured(&c, &xs).unwrap())
}

fn nose_removed(a: &App) -> f64 {
    a.grind
        .plan
        .as_ref()
        .and_then(|p| p.totals_of(BodyKind::NoseRail))
        .map(|t| t.removed_volume)
        .unwrap()
}

fn reads(fx: &[Effect]) -> usize {
    fx.iter()
        .filter(|e| matches!(e, Effect::ReadGrindFrom { .. }))
        .count()
}

#[test]
fn the_plan_follows_design_edits_without_reading_again() {
    let mut s = Session::default_session();
    s.profiles.grind_from = vec![ProfileRef {
        path: Some("worn.slcs".into()),
        ..ProfileRef::default()
    }];
    let mut a = App::new(s, None, PathBuf::from("/tmp/fb-sessions"));
    let fx = update(&mut a, Action::Start);
    assert_eq!(reads(&fx), 1);
    assert!(a.grind.reading && a.grind.plan.is_none());
    // An answer for other slice sets is ignored.
    update(
        &mut a,
        Action::GrindFromRead {
            source: vec![],
            result: Ok((measured_with_h(10.0), vec![])),
        },
    );
    assert!(a.grind.reading);
    let source = a.grind.source.clone();
    update(
        &mut a,
        Action::GrindFromRead {
            source: source.clone(),
            result: Ok((
                measured_with_h(10.0),
                vec!["worn.slcs 61 slices, unit mm (detected)".into()],
            )),
        },
    );
    assert!(!a.grind.reading && a.grind.error.is_none());
    // What was detected is said.
    let said = a.message.as_ref().map(|m| m.1.clone()).unwrap_or_default();
    assert!(said.contains("unit mm (detected)"), "{said}");
    // The design (h 9 mm) is 1 mm below the measured nose (h 10 mm) at section III: grinding.
    let before = nose_removed(&a);
    assert!(before > 1e-6, "{before}");
    assert_eq!(a.grind.at_sections.len(), 4);
    assert!(a.grind.at_sections.iter().all(|s| s.is_some()));
    // Raising h towards the measured nose removes less, and reads nothing again.
    let fx = key(&mut a, Key::ch('+'));
    assert_eq!(reads(&fx), 0);
    let after = nose_removed(&a);
    assert!(after < before, "{after} vs {before}");
    // A failed read shows its reason and no plan.
    update(
        &mut a,
        Action::GrindFromRead {
            source,
            result: Err("worn.slcs: no such file".into()),
        },
    );
    assert_eq!(a.grind.error.as_deref(), Some("worn.slcs: no such file"));
}

#[test]
fn a_session_without_a_measured_crossing_has_no_plan() {
    let mut a = super::tests::app();
    let fx = update(&mut a, Action::Start);
    assert_eq!(reads(&fx), 0);
    assert!(a.grind.plan.is_none() && a.grind.source.is_empty());
}
