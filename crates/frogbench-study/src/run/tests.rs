use super::*;
use crate::signal::ks::{ks, RHO as KS_RHO};

#[test]
fn grid_points_include_both_ends() {
    let p = XGrid::fast().points();
    assert_eq!(p.len(), 301);
    assert!((p[0] + 0.3).abs() < 1e-12 && (p[300] - 1.2).abs() < 1e-9);
    assert!(XGrid {
        start: 1.0,
        end: 0.0,
        step: 0.1
    }
    .points()
    .is_empty());
    assert!(XGrid {
        start: 0.0,
        end: 1.0,
        step: 0.0
    }
    .points()
    .is_empty());
}

fn result() -> RunResult {
    let x = vec![0.0, 0.1, 0.2, 0.3];
    let mut wing = BodySeries::empty(BodyKind::WingRail, 4, false);
    let mut nose = BodySeries::empty(BodyKind::NoseRail, 4, false);
    wing.normal_force = vec![9e4, 9e4, 4e4, f64::NAN];
    wing.pressure = vec![1e9, 1e9, 0.8e9, f64::NAN];
    nose.normal_force = vec![f64::NAN, f64::NAN, 5e4, 9e4];
    nose.pressure = vec![f64::NAN, f64::NAN, 2e9, 1.5e9];
    let mut r = RunResult {
        model: "test",
        x,
        wheel_z: vec![0.0; 4],
        bodies: vec![wing, nose],
        transition_zone: None,
        impact: None,
        max_force: 0.0,
        max_t_gamma: None,
        objective: None,
        model_constraints: Vec::new(),
    };
    r.finish();
    r
}

#[test]
fn finish_finds_transition_impact_and_maxima() {
    let r = result();
    assert_eq!(r.transition_zone, Some((0.2, 0.2)));
    let i = r.impact.unwrap();
    assert_eq!((i.x, i.pressure, i.body), (0.2, 2e9, BodyKind::NoseRail));
    assert_eq!(r.max_force, 9e4);
    assert_eq!(r.max_t_gamma, None);
}

#[test]
fn ks_is_a_smooth_maximum_above_the_maximum() {
    let f = [1.0, 2.0, f64::NAN, 3.0];
    let k = ks(&f, KS_RHO).unwrap();
    assert!(
        k >= 3.0 && k < 3.0 * (1.0 + (3f64).ln() / KS_RHO) + 1e-12,
        "{k}"
    );
    // One sample: KS is the sample.
    assert!((ks(&[2.0], KS_RHO).unwrap() - 2.0).abs() < 1e-12);
    assert!(ks(&[f64::NAN], KS_RHO).is_none());
}

#[test]
fn objectives_compare_with_the_reference() {
    let r = result();
    let mut better = result();
    better.bodies[1].pressure[2] = 1.6e9;
    better.finish();
    let o = objectives(&better, Some(&r));
    let s = o.iter().find(|o| o.name == "S max").unwrap();
    assert_eq!(s.value, Some(1.6e9));
    assert_eq!(s.reference, Some(2e9));
    assert!((s.normalised().unwrap() - 0.8).abs() < 1e-12);
    assert!((s.change().unwrap() + 400.0).abs() < 1e-9);
    let w = o.iter().find(|o| o.name == "W max").unwrap();
    assert_eq!(w.value, None);
    let design = crate::session::Session::default_session().crossing;
    let geo = design.crossing().unwrap();
    let c = constraints(
        crate::design::constraints(&design),
        Some(&geo),
        Some(&better),
    );
    // Impact at 200 mm on the nose, 200/15 = 13.3 mm wide: too narrow.
    let g = c
        .iter()
        .find(|c| c.name == "nose width >= 15 mm at impact")
        .unwrap();
    assert!(
        !g.feasible && (g.value - 0.015 / (0.2 / 15.0)).abs() < 1e-9,
        "{g:?}"
    );
    assert_eq!(
        constraints(crate::design::constraints(&design), None, Some(&better)).len(),
        c.len() - 1
    );
}

#[test]
fn a_missing_fe_case_names_its_session_key() {
    // Named since the hardening: "nope.toml: No such file" without the key before.
    let mut s = crate::session::Session::default_session();
    s.track.fe_case = "nope.toml".to_string();
    let e = inputs::fe_case_data(&s, std::path::Path::new("/no/such/dir"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("/no/such/dir/nope.toml: ") && e.ends_with(" (the file of track.fe_case)"),
        "{e}"
    );
}
