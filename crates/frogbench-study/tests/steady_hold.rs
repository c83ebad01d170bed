//! The steady hold of the moving-track passage (`frogbench_models::sim::hold`,
//! docs/simulation.md 2): held and integrated passages agree within the stated tolerances,
//! no hold runs into a stretch that varies, and the session key is range-checked and optional.

use frogbench_models::damage::{evaluate, Indices};
use frogbench_models::sim::{Passage, HOLD_TOLERANCE_UM};
use frogbench_study::run::inputs::{damage_settings, simulate};
use frogbench_study::session::{
    Direction, IrregularityKind, IrregularitySpec, RailSide, Session, VehicleKind, DEFAULT_TOML,
};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The default session's wheelset from `x_start_m` to `x_end_m`, hold tolerance `tol_um`.
fn session(x_start_m: f64, x_end_m: f64, tol_um: f64) -> Session {
    let mut s = Session::default_session();
    s.vehicle.model = VehicleKind::Wheelset;
    s.run.x_start_m = x_start_m;
    s.run.x_end_m = x_end_m;
    s.run.numerics.hold_tolerance_um = tol_um;
    s
}

fn run(s: &Session) -> (Passage, Indices) {
    let p = simulate(s, root()).unwrap();
    let (i, _) = evaluate(&p, &damage_settings(s));
    (p, i)
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn held_and_integrated_passages_give_the_same_zone_indices() {
    // Tolerances (docs/simulation.md 2): the zone's indices within 1e-9 relative (measured at
    // the default 0.01 um: at most 3.7e-10 over the three models and four alignments of the
    // default passage, the worn wheel and the Paper C session), the series within the hold
    // tolerance, 0.01 um (measured: at most 0.1 nm).
    let (off, i_off) = run(&session(-8.0, 6.0, 0.0));
    let (on, i_on) = run(&session(-8.0, 6.0, HOLD_TOLERANCE_UM));
    assert_eq!(off.stats.held, 0);
    assert!(on.stats.held > 100, "{:?}", on.stats);
    assert_eq!(
        on.stats.steps + on.stats.held,
        off.stats.steps,
        "held steps are counted apart"
    );
    for (name, a, b) in [
        ("KS S", i_on.ks_pressure, i_off.ks_pressure),
        ("KS W", i_on.ks_t_gamma, i_off.ks_t_gamma),
        ("F max", i_on.max_normal_force.0, i_off.max_normal_force.0),
    ] {
        assert!(((a - b) / b).abs() <= 1e-9, "{name}: {a} against {b}");
    }
    let (s, r) = (&on.series, &off.series);
    for (name, a, b) in [
        ("wheel y", &s.wheel_y, &r.wheel_y),
        ("wheel z", &s.wheel_z, &r.wheel_z),
        ("rail z", &s.rail_z, &r.rail_z),
    ] {
        let d = largest_difference(a, b);
        assert!(d < HOLD_TOLERANCE_UM * 1e-6, "{name}: {d} m");
    }
}

#[test]
fn a_hold_stops_before_an_irregularity_ahead() {
    // A 2 mm dip of the crossing-side rail from 7 m to 5 m before TP: the hold before it must
    // end one output interval before the dip, so the wheel follows the dip as in the run
    // without the hold. Tolerance 1 nm on the wheel height in the dip (a hold into it would
    // leave the wheel up to 2 mm above the integrated one).
    let dip = IrregularitySpec {
        kind: IrregularityKind::Dip,
        rail: RailSide::Crossing,
        direction: Direction::Vertical,
        start_m: -7.0,
        end_m: -5.0,
        amplitude_mm: -2.0,
        wavelength_m: None,
        file: None,
    };
    let with_dip = |tol| {
        let mut s = session(-12.0, 3.0, tol);
        s.run.irregularities = vec![dip.clone()];
        run(&s).0
    };
    let (off, on) = (with_dip(0.0), with_dip(HOLD_TOLERANCE_UM));
    let travel = on.series.x[1] - on.series.x[0];
    let before_dip = ((-7.0 - -12.0) / travel).floor() as u64;
    assert!(
        on.stats.held > 0 && on.stats.held < before_dip,
        "{:?}, {before_dip} intervals before the dip",
        on.stats
    );
    let mut compared = 0;
    for (k, &x) in on.series.x.iter().enumerate() {
        if (-7.0..=-5.0).contains(&x) {
            let d = (on.series.wheel_z[k] - off.series.wheel_z[k]).abs();
            assert!(d < 1e-9, "x = {x}: {d} m");
            compared += 1;
        }
    }
    assert!(compared > 200, "{compared}");
    let deepest = off.series.wheel_z.iter().copied().fold(0.0, f64::min);
    assert!(deepest < -2e-3, "the wheel follows the dip: {deepest} m");
}

#[test]
fn the_tolerance_key_is_range_checked_and_optional() {
    let line = DEFAULT_TOML
        .lines()
        .find(|l| l.starts_with("hold_tolerance_um"))
        .expect("the default session sets the key");
    for bad in ["-0.5", "1000.0", "inf"] {
        let text = DEFAULT_TOML.replacen(line, &format!("hold_tolerance_um = {bad}"), 1);
        let e = Session::parse(&text, "s.toml").unwrap_err().to_string();
        assert!(e.contains("run.numerics.hold_tolerance_um"), "{bad}: {e}");
    }
    let off = DEFAULT_TOML.replacen(line, "hold_tolerance_um = 0", 1);
    let s = Session::parse(&off, "s.toml").unwrap();
    assert_eq!(s.run.numerics.hold_tolerance_um, 0.0);
    // A session written before the key existed reads, with the default tolerance.
    let old = DEFAULT_TOML.replacen(line, "", 1);
    let s = Session::parse(&old, "s.toml").unwrap();
    assert_eq!(s.run.numerics.hold_tolerance_um, HOLD_TOLERANCE_UM);
}
