//! The physical ranges of a session: every value that could ask for unbounded
//! memory or time, or overflow a conversion, is refused naming its key and its line.

use super::*;

fn with(replace: &str, by: &str) -> String {
    assert!(DEFAULT_TOML.contains(replace), "test setup: '{replace}'");
    DEFAULT_TOML.replacen(replace, by, 1)
}

fn line(needle: &str) -> usize {
    DEFAULT_TOML
        .lines()
        .position(|l| l.contains(needle))
        .unwrap()
        + 1
}

/// `from` replaced by `to` is refused as `s.toml:<line of from>: <key>: ...<why>...`.
fn refused(from: &str, to: &str, key: &str, why: &str) {
    let e = Session::parse(&with(from, to), "s.toml")
        .unwrap_err()
        .to_string();
    let start = format!("s.toml:{}: {key}: ", line(from));
    assert!(e.starts_with(&start) && e.contains(why), "{to}: {e}");
    // Huge values print short (no 300-digit decimals).
    assert!(e.len() < 300, "{e}");
}

#[test]
fn huge_and_infinite_values_are_refused_with_key_and_line() {
    // gauge_mm = 1e300 panicked in the contact search (a saturating float cast).
    refused(
        "gauge_mm = 1435.0",
        "gauge_mm = 1e300",
        "track.gauge_mm",
        "500..=2000, found 1e300",
    );
    refused(
        "x_end_m = 30.0",
        "x_end_m = 1e300",
        "run.x_end_m",
        "found 1e300",
    );
    refused(
        "x_end_m = 30.0",
        "x_end_m = inf",
        "run.x_end_m",
        "found inf",
    );
    refused(
        "output_rate_hz = 5000.0",
        "output_rate_hz = 1e300",
        "run.output_rate_hz",
        "10..=1000000, found 1e300",
    );
    refused(
        "output_rate_hz = 5000.0",
        "output_rate_hz = inf",
        "run.output_rate_hz",
        "inf",
    );
    // 1e6 km/h ran with 0 steps and exit 0.
    refused(
        "speed_kmh = 140.0",
        "speed_kmh = 1e6",
        "run.speed_kmh",
        "1..=600, found 1000000",
    );
    refused(
        "static_wheel_load_kn = 89.0",
        "static_wheel_load_kn = 1e9",
        "vehicle.static_wheel_load_kn",
        "1..=500, found 1000000000",
    );
    refused(
        "friction = 0.4",
        "friction = 7",
        "run.friction",
        "0..=1, found 7",
    );
}

#[test]
fn objective_weights_count_two_and_sum_to_one() {
    // Three weights were accepted (serde's arrays ignore extra elements).
    let from = "objective_weights = [0.5, 0.5]";
    let e = Session::parse(&with(from, "objective_weights = [0.5, 0.5, 0.5]"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(&format!("s.toml:{}: run.objective_weights: ", line(from)))
            && e.contains("exactly two weights")
            && e.contains("found 3"),
        "{e}"
    );
    refused(
        from,
        "objective_weights = [0.5]",
        "run.objective_weights",
        "found 1",
    );
    refused(
        from,
        "objective_weights = [0.3, 0.3]",
        "run.objective_weights",
        "sum to 1",
    );
    refused(
        from,
        "objective_weights = [1.5, -0.5]",
        "run.objective_weights",
        ">= 0",
    );
    for ok in ["[1.0, 0.0]", "[0.25, 0.75]", "[0.1, 0.9]"] {
        Session::parse(&with(from, &format!("objective_weights = {ok}")), "s.toml").unwrap();
    }
}

#[test]
fn a_table_read_far_outside_is_nan_not_a_panic() {
    use crate::contact::search::SurfaceTable;
    let t = SurfaceTable {
        y0: -0.01,
        dy: 0.001,
        z: vec![0.0, 1.0, 2.0],
    };
    for y in [1e300, f64::INFINITY, -1e300, f64::NAN, 0.0105] {
        assert!(t.z_at(y).is_nan(), "{y}");
    }
    assert_eq!(t.z_at(-0.008), 2.0);
    assert!((t.z_at(-0.0095) - 0.5).abs() < 1e-9);
}

#[test]
fn zones_are_bounded() {
    refused(
        "fine_zone_m = [-1.0, 1.5]",
        "fine_zone_m = [-1.0, 1e300]",
        "run.numerics.fine_zone_m",
        "1e300",
    );
    refused(
        "impact_zone_mm = [250.0, 650.0]",
        "impact_zone_mm = [250.0, 1e300]",
        "run.impact_zone_mm",
        "1e300",
    );
}

/// The default session with one irregularity entry appended.
fn irregularity(body: &str) -> Result<Session, SessionError> {
    let text = format!("{DEFAULT_TOML}\n[[run.irregularities]]\n{body}\n");
    Session::parse(&text, "s.toml")
}

#[test]
fn irregularities_are_bounded_and_on_the_passage() {
    let ok = "kind = \"dip\"\nrail = \"both\"\ndirection = \"vertical\"\nstart_m = 1.0\n\
              end_m = 2.0\namplitude_mm = -2.0";
    irregularity(ok).unwrap();
    let e = irregularity(&ok.replace("-2.0", "1e300"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.irregularities[0].amplitude_mm: expected -50..=50, found 1e300"),
        "{e}"
    );
    let e = irregularity(&ok.replace("end_m = 2.0", "end_m = 0.5"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.irregularities[0].end_m") && e.contains("found 1 .. 0.5 m"),
        "{e}"
    );
    let e = irregularity(&ok.replace(
        "start_m = 1.0\nend_m = 2.0",
        "start_m = 500.0\nend_m = 600.0",
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("on the passage"), "{e}");
    let sine = "kind = \"sine\"\nrail = \"both\"\ndirection = \"vertical\"\nstart_m = 1.0\n\
                end_m = 2.0\namplitude_mm = 1.0\nwavelength_m = 0.0";
    let e = irregularity(sine).unwrap_err().to_string();
    assert!(
        e.contains("run.irregularities[0].wavelength_m: expected 0.01..=1000"),
        "{e}"
    );
}

#[test]
fn a_step_longer_than_the_output_period_is_refused_not_ignored() {
    let default = DEFAULT_TOML
        .lines()
        .find(|l| l.starts_with("fine_step_us"))
        .unwrap();
    refused(
        default,
        "fine_step_us = 1e300",
        "run.numerics.fine_step_us",
        "found 1e300",
    );
}

#[test]
fn a_passage_must_cross_the_impact_zone() {
    refused(
        "x_start_m = -15.0",
        "x_start_m = 15.0",
        "run.x_start_m",
        "run.x_end_m (15 .. 30 m) must cross the impact zone run.impact_zone_mm (250 .. 650 mm",
    );
    let e = Session::parse(&with("x_end_m = 30.0", "x_end_m = 0.3"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("must cross the impact zone"), "{e}");
}

#[test]
fn sleeper_edits_out_of_range_are_refused_even_without_an_fe_case() {
    // Kept unused before: a session without an FE case applied its edits nowhere, so a pad of
    // 1e300 MN/m was read and ignored.
    let edit = |body: &str| format!("{DEFAULT_TOML}\n[[track.fe_sleepers]]\n{body}\n");
    let e = Session::parse(
        &edit("sleeper = 3\npad_stiffness_mn_per_m = 1e300"),
        "s.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("track.fe_sleepers[0].pad_stiffness_mn_per_m") && e.contains("1e300"),
        "{e}"
    );
    assert!(e.len() < 300, "{e}");
    let e = Session::parse(&edit("sleeper = 3\nusp_modulus_mn_per_m3 = -1"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("usp_modulus_mn_per_m3"), "{e}");
    let e = Session::parse(&edit("sleeper = 0"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("track.fe_sleepers[0].sleeper"), "{e}");
    // In range: read.
    Session::parse(
        &edit("sleeper = 3\npad_stiffness_mn_per_m = 300.0\nusp_modulus_mn_per_m3 = 0"),
        "s.toml",
    )
    .unwrap();
}
