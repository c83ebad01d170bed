//! The FE case reader: the reference case's crossing sleepers, bad files and values out of
//! range named by the file, the line and the field, a tabulated trajectory and one wheel.

use super::*;
use crate::track::fe::FeVehicle;
use std::path::Path;

/// The Paper B case file of the repository.
pub(super) fn case_path() -> std::path::PathBuf {
    Path::new(crate::REPO_ROOT).join("profiles/tracks/fe_1in9_paper_b.toml")
}

#[test]
fn reference_case_has_the_eleven_crossing_sleepers_of_paper_b() {
    // Paper B Figure B-5: 11 crossing sleepers, 0.6 m apart.
    let m = reference_case().unwrap().model;
    let p = m.crossing_supports();
    assert_eq!(p.len(), 11);
    for w in p.windows(2) {
        assert!((m.supports[w[1]].x - m.supports[w[0]].x - 0.6).abs() < 1e-9);
    }
}

#[test]
fn bad_files_name_the_file_and_the_field() {
    let text = std::fs::read_to_string(case_path()).unwrap();
    let p = case_path();
    let err = |t: &str| parse_case(t, &p).unwrap_err().to_string();
    // A negative pad stiffness under crossing sleeper 4 (index 3).
    let bad = text.replace(
        "pad_stiffness_mn_per_m = [3032, 3032, 3032, 3032,",
        "pad_stiffness_mn_per_m = [3032, 3032, 3032, -5,",
    );
    let e = err(&bad);
    assert!(
        e.contains("fe_1in9_paper_b.toml")
            && e.contains("track.crossing.pad_stiffness_mn_per_m[3]"),
        "{e}"
    );
    // Zero sleeper mass.
    let e = err(&text.replace("sleeper_mass_kg = 140.0", "sleeper_mass_kg = 0.0"));
    assert!(e.contains("track.plain_support.sleeper_mass_kg"), "{e}");
    // Mismatched per-sleeper array length.
    let e = err(&text.replace(
        "pad_damping_kns_per_m = [120, 120,",
        "pad_damping_kns_per_m = [120,",
    ));
    assert!(
        e.contains("track.crossing.pad_damping_kns_per_m") && e.contains("11 sleepers"),
        "{e}"
    );
    // Unknown field (a unit-less name).
    let e = err(&text.replace("spacing_m = 0.6 ", "spacing = 0.6 "));
    assert!(e.contains("track.plain_support"), "{e}");
    // A missing file.
    let e = load_model(Path::new("/no/such/case.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("/no/such/case.toml"), "{e}");
}

#[test]
fn tabulated_trajectory_and_one_wheel_from_a_case_file() {
    // A case whose trajectory is a table exported by another model (x_mm,z_mm) and whose
    // vehicle is the one-wheel configuration; the table's dip shows in the trajectory.
    let dir = std::env::temp_dir().join(format!("frogbench-fe-case-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("traj.csv"), "x_mm,z_mm\n-1000,0\n0,-1.5\n500,0\n").unwrap();
    let text = std::fs::read_to_string(case_path()).unwrap();
    let start = text.find("[vehicle.full]").unwrap();
    let end = text.find("[run]").unwrap();
    let new = format!(
        "{}[vehicle.one_wheel]\nunsprung_mass_kg = 1000.0\nstatic_load_kn = 82.0\n\
         hertz_constant_n_per_m1p5 = 9.3e10\n\n[trajectory]\nkind = \"tabulated\"\n\
         file = \"traj.csv\"\nirregularities = [{{ sine = {{ start_x_m = 2.0, end_x_m = 3.2, \
         wavelength_m = 1.2, amplitude_mm = 0.3 }} }}]\n\n{}",
        &text[..start],
        &text[end..]
    );
    let p = dir.join("case.toml");
    std::fs::write(&p, &new).unwrap();
    let c = load_case(&p).unwrap();
    let tr = c.trajectory.unwrap();
    assert!((tr.height(0.0) + 1.5e-3).abs() < 1e-15);
    assert!((tr.height(2.3) - 0.3e-3).abs() < 1e-12);
    assert!(matches!(c.vehicle, Some(FeVehicle::OneWheel(_))));
    // Only one of the two transition bounds is an error naming the field.
    let ts = text.find("[trajectory]").unwrap();
    let bad = format!(
        "{}[trajectory]\nkind = \"vdbwn\"\nfile = \"vdbwn_1in9_engineering.csv\"\n\
         wing_drop_start_x_m = -0.2\nwing_drop_slope = 5.56e-3\ntransition_start_x_m = 0.25\n\n{}",
        &text[..ts],
        &text[end..]
    );
    let e = parse_case(&bad, &case_path()).unwrap_err().to_string();
    assert!(e.contains("trajectory.transition_end_x_m"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn objective_weights_and_limits_out_of_range_are_refused_at_their_line() {
    let path = std::path::Path::new(crate::REPO_ROOT).join("profiles/tracks/fe_1in9_paper_b.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let line_of = |t: &str, s: &str| t.lines().position(|l| l.starts_with(s)).unwrap() + 1;
    let refused = |from: &str, to: &str, expected: &str| {
        let bad = text.replacen(from, to, 1);
        assert_ne!(bad, text, "{from}");
        let e = parse_case(&bad, &path).unwrap_err().to_string();
        let line = line_of(&bad, to);
        assert!(
            e.contains("fe_1in9_paper_b.toml")
                && e.contains(&format!(":{line}"))
                && e.contains(expected),
            "{to}: {e}"
        );
    };
    for p1 in ["nan", "0.0", "-1.0", "1e300"] {
        refused(
            "p1 = 0.80",
            &format!("p1 = {p1}"),
            "`objective.p1`: expected a number in (0, 1]",
        );
    }
    refused(
        "ur_mm = 2.0",
        "ur_mm = 1e300",
        "`limits.ur_mm`: expected 0.01..=50, found 1e300",
    );
    refused(
        "shr_kn = 300.0",
        "shr_kn = 0.0",
        "`limits.shr_kn`: expected 1..=10000, found 0",
    );
    // The reference case itself loads.
    parse_case(&text, &path).unwrap();
}

#[test]
fn fe_case_files_refuse_counts_and_values_out_of_range_with_the_line() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../profiles/tracks/fe_1in9_paper_b.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let err = |from: &str, to: &str| {
        let t = text.replacen(from, to, 1);
        assert_ne!(t, text, "{from} not in the file");
        let e = parse_case(&t, &path).unwrap_err().to_string();
        let name = path.display().to_string();
        assert!(e.starts_with(&name), "{e}");
        e.replacen(&name, "case.toml", 1)
    };
    // A count: a billion crossing sleepers refused before any is built.
    let e = err("sleepers = 11 ", "sleepers = 1000000000 ");
    assert!(
        e.starts_with("case.toml:47: ") && e.contains("track.crossing.sleepers"),
        "{e}"
    );
    // A per-sleeper value names the sleeper's index and the line of the array.
    let e = err(
        "sleeper_mass_kg = [150, 153,",
        "sleeper_mass_kg = [150, 1.53e300,",
    );
    assert!(
        e.starts_with("case.toml:60: ")
            && e.contains("track.crossing.sleeper_mass_kg[1]")
            && e.contains("expected 10..=5000, found 1.53e300"),
        "{e}"
    );
    // The vehicle and the run.
    let e = err(
        "hertz_constant_n_per_m1p5 = 9.3e10",
        "hertz_constant_n_per_m1p5 = 9.3",
    );
    assert!(
        e.starts_with("case.toml:80: ") && e.contains("vehicle.full.hertz_constant_n_per_m1p5"),
        "{e}"
    );
    let e = err("speed_km_per_h = 140.0", "speed_km_per_h = 1e6");
    assert!(
        e.starts_with("case.toml:96: ") && e.contains("found 1000000"),
        "{e}"
    );
    let e = err("x_end_m = 25.0", "x_end_m = 1e300");
    assert!(e.contains("track.x_end_m") && e.contains("1e300"), "{e}");
    parse_case(&text, &path).unwrap();
}

#[test]
fn the_fields_the_models_name_are_the_case_files_keys() {
    // Every FE field the models name and a case file holds has its key in a case file: the
    // Paper B file (full vehicle), or its one-wheel form for the one-wheel vehicle's keys.
    let text = std::fs::read_to_string(case_path()).unwrap();
    let start = text.find("[vehicle.full]").unwrap();
    let one_wheel = format!(
        "{}[vehicle.one_wheel]\nunsprung_mass_kg = 1000.0\nstatic_load_kn = 82.0\n\
         hertz_constant_n_per_m1p5 = 9.3e10\n",
        &text[..start]
    );
    for (field, key) in super::error::CASE_KEYS {
        let file = if key.starts_with("vehicle.one_wheel.") {
            &one_wheel
        } else {
            &text
        };
        assert!(crate::data::file::key_line(file, key) > 0, "{field}: {key}");
        assert_eq!(case_key(field), Some(key));
    }
    assert_eq!(case_key("supports[3].pad.stiffness"), None);
}

#[test]
fn a_passage_the_step_cannot_resolve_names_the_case_files_key() {
    // The models refuse a step of 4 ms (it cannot resolve the P2 cut-off of 100 Hz) naming
    // their field `settings.time_step`; the case's passage names `run.time_step_s`.
    let c = reference_case().unwrap();
    let mut s = c.settings.clone().unwrap();
    s.time_step = 4e-3;
    let (v, t) = (c.vehicle.as_ref().unwrap(), c.trajectory.as_ref().unwrap());
    let e = crate::track::fe::simulate(&c.model, v, t, &s)
        .unwrap_err()
        .to_string();
    assert!(e.contains("`settings.time_step`"), "{e}");
    let e = simulate(&c.model, v, t, &s).unwrap_err().to_string();
    assert!(
        e.contains("`run.time_step_s`") && e.contains("cannot resolve"),
        "{e}"
    );
}
