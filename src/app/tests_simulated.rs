//! The crossing the workbench simulates: the measured crossing of a session that names one
//! (read once as an effect), with its own constraints; the parametric design otherwise; the
//! reference stays parametric; a design edit of a measured session says what it changes.

use super::*;
use frogbench_models::geometry::{check_geometry, CrossingGeometry};
use frogbench_study::run::inputs::{measured_crossing, simulated_crossing};
use frogbench_study::session::ProfileRef;

/// The default session simulating the testbank's one-polyline crossing (`cross+wing.slcs`,
/// lateral datum at the gauge point).
fn measured_session() -> Session {
    let mut s = Session::default_session();
    s.profiles.measured_crossing = vec![ProfileRef {
        path: Some(
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/profiles/measured/cross+wing.slcs"
            )
            .into(),
        ),
        datum: Some(frogbench_study::profile_io::measured::DatumKind::GaugePoint),
        ..ProfileRef::default()
    }];
    s
}

/// A started workbench on `s` with every read of a measured crossing answered, and the
/// effects of the start.
pub(super) fn started(s: Session) -> (App, Vec<Effect>) {
    let mut a = App::new(s, None, PathBuf::from("/tmp/fb-sessions"));
    let fx = update(&mut a, Action::Start);
    for e in &fx {
        if let Effect::ReadMeasuredCrossing { session, base } = e {
            let answer = simulated::read_action(session, base);
            update(&mut a, answer);
        }
    }
    (a, fx)
}

fn values(c: &[Constraint]) -> Vec<(String, f64)> {
    c.iter().map(|c| (c.name.clone(), c.value)).collect()
}

#[test]
fn a_measured_session_shows_the_measured_crossings_constraints_and_geometry() {
    let s = measured_session();
    let base = PathBuf::from(".");
    let (a, fx) = started(s.clone());
    let reads = fx
        .iter()
        .filter(|e| matches!(e, Effect::ReadMeasuredCrossing { .. }))
        .count();
    assert_eq!(reads, 1);
    assert!(!a.simulated.reading && a.simulated.error.is_none());
    let (m, _) = measured_crossing(&s, &base).unwrap();
    let expected = check_geometry(&m);
    // Before any run the constraints are the measured crossing's geometric ones, exactly as
    // the engine's rule gives them (`geometry --check`), not the parametric design's.
    assert_eq!(values(&a.constraints), values(&expected));
    assert_eq!(
        values(&a.constraints),
        values(&simulated_crossing(&s, &base).unwrap().constraints())
    );
    assert!(!a.constraints.iter().any(|c| c.name.starts_with("nose.")));
    // The simulated geometry is the measured one: its nose at 300 mm is 53.7 mm wide and 2.25
    // mm below the rail top; the parametric design's is 20 mm wide and 5 mm below.
    let geo = a.simulated.geometry().unwrap();
    let x = 0.3;
    assert_eq!(geo.nose_top(x), m.nose_top(x));
    assert_eq!(geo.nose_width(x), m.nose_width(x));
    let design = a.crossing.as_deref().unwrap();
    assert!((design.nose_top(x).unwrap() + 5e-3).abs() < 1e-9);
    assert!((geo.nose_top(x).unwrap() - design.nose_top(x).unwrap()).abs() > 2e-3);
    // The reference run is the study layer's one rule, as `frogbench simulate` normalises:
    // with `run.reference_design = "auto"` a measured crossing is its own reference.
    let reference = fx.iter().find_map(|e| match e {
        Effect::RunReference(_, r) => Some(r),
        _ => None,
    });
    assert_eq!(
        frogbench_study::run::assess::reference_session(&s).unwrap(),
        None
    );
    assert_eq!(
        reference.unwrap().session.profiles.measured_crossing,
        s.profiles.measured_crossing
    );
    // The design run simulates the measured crossing.
    let run = fx.iter().find_map(|e| match e {
        Effect::Run(_, r) => Some(r),
        _ => None,
    });
    assert_eq!(
        run.unwrap().session.profiles.measured_crossing,
        s.profiles.measured_crossing
    );
}

#[test]
fn editing_the_design_of_a_measured_session_says_the_simulated_crossing_stays() {
    let (mut a, _) = started(measured_session());
    let before = values(&a.constraints);
    let fx = super::tests::key(&mut a, Key::ch('+'));
    // The design changed (one undo step), the crossing simulated did not: no read again.
    assert_eq!(a.undo.len(), 1);
    assert!(!fx
        .iter()
        .any(|e| matches!(e, Effect::ReadMeasuredCrossing { .. })));
    assert_eq!(values(&a.constraints), before);
    let said = a.message.as_ref().map(|m| m.1.clone()).unwrap_or_default();
    assert!(said.contains("simulates its measured crossing"), "{said}");
}

#[test]
fn an_unreadable_measured_crossing_is_an_infeasible_constraint_with_its_reason() {
    let mut s = Session::default_session();
    s.profiles.measured_crossing = vec![ProfileRef {
        path: Some("no/such/set.slcs".into()),
        ..ProfileRef::default()
    }];
    let (a, _) = started(s);
    assert!(a.simulated.error.is_some());
    assert_eq!(a.constraints.len(), 1, "{:?}", a.constraints);
    assert!(!a.constraints[0].feasible);
    assert!(a.constraints[0].name.contains("measured crossing"));
}

#[test]
fn a_parametric_session_shows_its_designs_constraints() {
    let s = Session::default_session();
    let (mut a, fx) = started(s.clone());
    assert!(!fx
        .iter()
        .any(|e| matches!(e, Effect::ReadMeasuredCrossing { .. })));
    assert_eq!(
        values(&a.constraints),
        values(&frogbench_study::design::constraints(&s.crossing))
    );
    // A design edit changes the constraints shown, and says nothing about a measured crossing.
    super::tests::key(&mut a, Key::ch('+'));
    assert_eq!(
        values(&a.constraints),
        values(&frogbench_study::design::constraints(&a.session.crossing))
    );
    assert_ne!(
        values(&a.constraints),
        values(&frogbench_study::design::constraints(&s.crossing))
    );
    let said = a.message.as_ref().map(|m| m.1.clone()).unwrap_or_default();
    assert!(!said.contains("measured"), "{said}");
}
