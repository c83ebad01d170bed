//! CLI tests of `frogbench profile show`: the JSON contract and bad input handling.

mod common;
use common::{bad_input, bad_usage, frogbench, json};

#[test]
fn s1002_flange_measures() {
    // EN 13715 S1002: Sh 28 mm, Sd 32.5 mm, qR 10.8 mm (nominal, 0.1 mm rounding).
    let v = json(&["profile", "show", "S1002", "--json"]);
    assert!((v["flange_height_mm"].as_f64().unwrap() - 28.0).abs() < 1e-3);
    assert!((v["flange_thickness_mm"].as_f64().unwrap() - 32.5).abs() < 0.01);
    assert!((v["qr_mm"].as_f64().unwrap() - 10.8).abs() < 0.05);
    assert!(v["points_mm"].as_array().unwrap().len() > 100);
    assert!(v.get("head_width_mm").is_none());
}

#[test]
fn rail_head_widths() {
    // EN 13674-1: 54E1 70 mm, 60E1 72 mm at 14 mm below the top (arc data: 69.988, 71.962);
    // 56E1 69.85 mm where its R12.7 gauge corner meets the flank, 14.53 mm below the top, and
    // 69.775 mm at 14 mm (profiles/rails/NOTICE.md).
    for (name, w, tol) in [
        ("54E1", 70.0, 0.05),
        ("60E1", 72.0, 0.05),
        ("56E1", 69.85, 0.1),
    ] {
        let v = json(&["profile", "show", name, "--json"]);
        let got = v["head_width_mm"].as_f64().unwrap();
        assert!((got - w).abs() < tol, "{name}: {got}");
    }
}

#[test]
fn human_output_names_the_measures() {
    let (code, out, _) = frogbench(&["profile", "show", "S1002"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("flange thickness Sd") && out.contains("32.5"),
        "{out}"
    );
}

#[test]
fn missing_file_is_bad_input_with_one_line() {
    bad_input(
        &["profile", "show", "no/such/file.prr"],
        &["no/such/file.prr"],
    );
}

#[test]
fn measured_files_read_and_report() {
    // MiniProf wheel from the CONTACT testbank: flange measures of a worn wheel (Sh ~ 28 mm).
    let v = json(&[
        "profile",
        "show",
        "profiles/measured/avg_wheel.whl",
        "--json",
    ]);
    assert_eq!(v["kind"], "wheel");
    let sh = v["flange_height_mm"].as_f64().unwrap();
    assert!(sh > 26.0 && sh < 30.0, "{sh}");
    // SIMPACK rail (Manchester benchmark UIC60, canted 1:40): the head width measured 14 mm
    // below the highest point of the canted head is close to 72 mm.
    let v = json(&[
        "profile",
        "show",
        "profiles/measured/MBench_UIC60_v3.prr",
        "--json",
    ]);
    let w = v["head_width_mm"].as_f64().unwrap();
    assert!((w - 72.0).abs() < 0.5, "{w}");
}

#[test]
fn a_bad_file_names_file_and_line() {
    let d = common::temp_dir("badprofile");
    let f = d.join("bad.csv");
    std::fs::write(&f, "# kind: rail\n0 0\n1 nan\n2 0\n3 1\n").unwrap();
    let p = f.to_str().unwrap();
    bad_input(&["profile", "show", p], &[p, "line 3"]);
}

#[test]
fn unknown_flag_exits_2() {
    bad_usage(
        &["profile", "show", "S1002", "--bogus"],
        &[
            "unexpected argument '--bogus'",
            "Usage: frogbench profile show",
        ],
    );
}

#[test]
fn negative_inclination_is_rejected() {
    bad_input(
        &["profile", "show", "54E1", "--inclination=-3"],
        &["--inclination"],
    );
}
