//! Input limits of the FE model: lengths and counts derived from input are checked
//! before anything is tabulated or allocated, and the errors name the key.

use super::*;

fn smoothed(l: f64) -> Trajectory {
    Trajectory {
        smoothing_length: l,
        ..Trajectory::flat()
    }
}

#[test]
fn a_huge_smoothing_length_is_refused_by_its_key() {
    // 1e12 mm would average over 2e12 samples of 0.5 mm (a saturating cast before).
    smoothed(0.02).validate().unwrap();
    let e = smoothed(1e9).validate().unwrap_err().to_string();
    assert!(
        e.contains("trajectory.smoothing_length") && e.contains("got 1000000000 m"),
        "{e}"
    );
    assert!(smoothed(f64::INFINITY).validate().is_err());
}

#[test]
fn a_wheel_travel_beyond_the_tabulated_grid_is_refused_not_allocated() {
    // 2 km at 0.5 mm would be 4 million samples (32 MB); 2000 km 32 GB.
    let t = smoothed(0.02);
    assert!(t.sampled(-1.0, 1.0).is_ok());
    let e = t.sampled(-1e6, 1e6).unwrap_err().to_string();
    assert!(
        e.contains("settings.duration") && e.contains("2000000 m"),
        "{e}"
    );
}

#[test]
fn a_passage_over_the_memory_budget_is_refused_before_it_runs() {
    use super::test_inputs::{one_wheel, plain_support, settings};
    // 1.5 km of plain track without a crossing: every one of its 2 500 sleepers is in the
    // output zone, and 6 s at 0.2 ms keep 30 000 steps of 5 000 series: about 2.2 GiB.
    let m = TrackModel::uniform(0.0, 1500.0, 0.6, RailSection::uic54(), plain_support());
    let s = settings(2e-4, 10.0, 6.0);
    let e = simulate(&m, &one_wheel(), &Trajectory::flat(), &s)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("settings.duration")
            && e.contains("would need about 2.2 GiB, the budget is 2 GiB"),
        "{e}"
    );
}

#[test]
fn settings_messages_print_numbers_short() {
    // A step of 1e-300 s printed in full was 300 digits; check::show prints 1e-300.
    use super::test_inputs::settings;
    let mut s = settings(2e-4, 0.0, 0.5);
    s.output_rate = 1e300;
    let e = s.validate().unwrap_err().to_string();
    assert!(
        e.contains("1e300 Hz is more than one sample per step of 0.0002 s"),
        "{e}"
    );
    let mut s = settings(0.01, 0.0, 0.5);
    s.p2_cutoff = 1.0 / 3.0;
    s.accel_cutoff = 60.0;
    let e = s.validate().unwrap_err().to_string();
    assert!(
        e.contains("the rail acceleration's cut-off of 60 Hz (Nyquist 50 Hz)"),
        "{e}"
    );
    assert!(e.len() < 200, "{e}");
}
