//! CLI tests of `frogbench simulate` and `frogbench bench`: the JSON contracts, the series file,
//! the reference normalisation and bad input.

mod common;
use common::{frogbench, json};

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("frogbench-cli-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn simulate_json_contract() {
    let v = json(&["simulate", "--json"]);
    for key in [
        "static_wheel_load_kn",
        "max_normal_force_kn",
        "max_pressure_mpa",
        "impact_x_mm",
        "transition_start_mm",
        "transition_end_mm",
        "ks_pressure_mpa",
        "ks_t_gamma_n",
        "derailed",
        "objective",
        "constraints",
    ] {
        assert!(v.get(key).is_some(), "missing {key}: {v}");
    }
    assert_eq!(v["static_wheel_load_kn"].as_f64(), Some(89.0));
    assert!(v["max_normal_force_kn"].as_f64().unwrap() > 89.0 * 1.3);
    assert_eq!(v["derailed"].as_bool(), Some(false));
    // The default session is the reference design itself: objective 1.
    assert_eq!(v["reference_design"].as_str(), Some("self"));
    assert!((v["objective"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    let c = v["constraints"].as_array().unwrap();
    assert!(c.iter().any(|c| c["name"] == "no danger-zone contact"));
    assert!(c
        .iter()
        .all(|c| c["value"].is_number() && c["feasible"].is_boolean()));
    let x = v["impact_x_mm"].as_f64().unwrap();
    assert!(x > 0.0 && x < 1050.0, "{x}");
}

#[test]
fn a_modified_design_is_normalised_by_its_reference() {
    // Raising the nose (h 9 -> 10 mm) raises T-gamma (Paper D 5.2: the earlier transition
    // "causes both higher contact pressure and higher energy dissipation"): the objective
    // against the automatically chosen reference ref_1in15_bspline exceeds 1 (measured
    // 1.189, W/W* 1.396). The pressure falls slightly instead (S/S* 0.982): the raised nose
    // takes the wheel where Paper D's sections are round (docs/thesis.md, passage_tests.rs).
    let text = frogbench_study::session::DEFAULT_TOML.replacen("h_mm = 9.0", "h_mm = 10.0", 1);
    let path = temp("raised.toml");
    std::fs::write(&path, text).unwrap();
    let v = json(&["simulate", path.to_str().unwrap(), "--json"]);
    assert_eq!(v["reference_design"].as_str(), Some("ref_1in15_bspline"));
    assert!(v["objective"].as_f64().unwrap() > 1.0, "{v}");
    assert!(v["t_gamma_ratio"].as_f64().unwrap() > 1.2, "{v}");
    assert!(
        (v["pressure_ratio"].as_f64().unwrap() - 1.0).abs() < 0.1,
        "{v}"
    );
}

#[test]
fn series_file_and_human_output() {
    let path = temp("series.csv");
    let (code, out, err) = frogbench(&["simulate", "--series", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("max normal force") && out.contains("Objective"),
        "{out}"
    );
    let csv = std::fs::read_to_string(&path).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("t_s,x_mm,") && header.contains("nose_rail_pressure_mpa"));
    // 45 m at 140 km/h sampled at 5 kHz: 5785 intervals, 5786 samples.
    assert_eq!(lines.count(), 5786);
}

#[test]
fn bad_input_is_reported_in_one_line() {
    let (code, _, err) = frogbench(&["simulate", "--model", "tram"]);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = frogbench(&["simulate", "no/such/session.toml"]);
    assert_eq!(code, 2);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "reference_design = \"auto\"",
        "reference_design = \"ref_nowhere\"",
        1,
    );
    let path = temp("badref.toml");
    std::fs::write(&path, text).unwrap();
    let (code, _, err) = frogbench(&["simulate", path.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("reference_design"), "{err}");
}

#[test]
fn bench_json_contract() {
    let v = json(&["bench", "--json", "--runs", "1", "--models", "wheelset"]);
    let w = &v["wheelset"];
    assert!(w["passage_ms"].as_f64().unwrap() > 0.0);
    assert!(w["steps"].as_u64().unwrap() > 1000);
    assert!(w["real_time_factor"].as_f64().unwrap() > 0.0);
}

#[test]
fn the_reference_is_built_by_the_sessions_construction_rules() {
    // The shipped reference design with PCHIP heights along x: its reference is the shipped
    // design built by the same rules, i.e. itself (objective 1), not the thesis' construction
    // of the shipped file (against which PCHIP's higher nose would score about 1.1).
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "interpolation = \"thesis\"",
        "interpolation = \"pchip\"",
        1,
    );
    let path = temp("pchip.toml");
    std::fs::write(&path, text).unwrap();
    let v = json(&["simulate", path.to_str().unwrap(), "--json"]);
    assert_eq!(v["reference_design"].as_str(), Some("self"), "{v}");
    assert!(
        (v["objective"].as_f64().unwrap() - 1.0).abs() < 1e-12,
        "{v}"
    );
    // A PCHIP design with h = 10 mm is normalised by the PCHIP reference, and says so.
    let raised = std::fs::read_to_string(&path)
        .unwrap()
        .replacen("h_mm = 9.0", "h_mm = 10.0", 1);
    let path = temp("pchip_raised.toml");
    std::fs::write(&path, raised).unwrap();
    let v = json(&["simulate", path.to_str().unwrap(), "--json"]);
    assert_eq!(v["reference_design"].as_str(), Some("ref_1in15_bspline"));
    assert_eq!(v["reference_construction"].as_str(), Some("PCHIP"), "{v}");
    let (_, out, _) = frogbench(&["simulate", path.to_str().unwrap()]);
    assert!(out.contains("built like the design: PCHIP"), "{out}");
}
