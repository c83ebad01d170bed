//! Physics tests of the passage (simulate) on a plain track: static start, loss of contact.
//! The tests on the Paper B case file are the study layer's (`data::fe_case`).

use super::test_inputs::{one_wheel, settings, short_track};
use super::*;

#[test]
fn static_start_on_level_track_stays_near_the_static_load() {
    // Starting from static equilibrium on a level uniform track the contact force starts at the
    // static load exactly and then only varies with the sleeper passing (parametric excitation
    // at 65 Hz for 0.6 m and 140 km/h; measured 78.7-85.3 kN): within 6 % of 82 kN, and its
    // time mean equals the static load (momentum balance of the wheel) within 0.5 %.
    let r = simulate(
        &short_track(),
        &one_wheel(),
        &Trajectory::flat(),
        &settings(1e-4, -4.0, 0.15),
    )
    .unwrap();
    let f = &r.series.contact_force[0];
    assert!((f[0] - 82e3).abs() < 1e-6, "{}", f[0]);
    let (lo, hi) = f
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
    assert!(lo > 0.94 * 82e3 && hi < 1.06 * 82e3, "{lo} {hi}");
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    assert!((mean / 82e3 - 1.0).abs() < 0.005, "{mean}");
    assert_eq!(r.contact_loss, 0.0);
}

#[test]
fn the_wheel_may_lose_contact() {
    // A 2 mm step-down ramp over 5 cm at 140 km/h: the wheel flies (N = 0 for a while), lands,
    // and the force stays finite and non-negative.
    let tr = Trajectory {
        base: TrajectoryBase::Tabulated {
            x: vec![0.0, 0.05],
            z: vec![0.0, -2e-3],
        },
        irregularities: vec![],
        smoothing_length: 0.0,
    };
    let r = simulate(
        &short_track(),
        &one_wheel(),
        &tr,
        &settings(1e-4, -4.0, 0.2),
    )
    .unwrap();
    assert!(r.contact_loss > 1e-3, "{}", r.contact_loss);
    let f = &r.series.contact_force[0];
    assert!(f.iter().all(|v| v.is_finite() && *v >= 0.0));
    assert!(f.contains(&0.0));
}
