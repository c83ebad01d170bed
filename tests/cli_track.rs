//! CLI tests of `frogbench track`: the JSON contracts and bad inputs of the FE track model.

mod common;
use common::{bad_input, json, temp_dir};

#[test]
fn static_contract_and_equilibrium() {
    let v = json(&["track", "static", "--load-kn", "100", "--json"]);
    for k in [
        "max_deflection_mm",
        "max_moment_knm",
        "rail_ei_nm2",
        "rail_mass_kg_per_m",
        "support_stiffness_mn_per_m",
        "sleeper_spacing_m",
    ] {
        assert!(v[k].as_f64().unwrap() > 0.0, "{k}");
    }
    // The support forces carry the load (static equilibrium, to round-off).
    let sum: f64 = v["support_forces_kn"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_f64().unwrap())
        .sum();
    assert!((sum - 100.0).abs() < 1e-6, "{sum}");
}

#[test]
fn receptance_contract_and_resonances() {
    let v = json(&["track", "receptance", "--json"]);
    let f = v["frequencies_hz"].as_array().unwrap();
    assert_eq!(f.len(), 300);
    assert_eq!(
        v["receptance_m_per_n"]["mid_span"]
            .as_array()
            .unwrap()
            .len(),
        300
    );
    // Pinned-pinned within 10 % of the closed form of the beam theory used (the case's rail at
    // the chosen point), track resonance in the classic 40-150 Hz band.
    let pp = v["pinned_pinned_hz"].as_f64().unwrap();
    let cf = v["pinned_pinned_closed_form_hz"].as_f64().unwrap();
    assert!((pp - cf).abs() < 0.1 * cf, "{pp} vs {cf}");
    let tr = v["track_resonance_hz"].as_f64().unwrap();
    assert!(tr > 40.0 && tr < 150.0, "{tr}");
}

#[test]
fn simulate_contract_and_soft_pads_lower_p1() {
    let v = json(&["track", "simulate", "--json"]);
    for k in [
        "p1_kn", "p2_kn", "fbl_kn", "fsl_kn", "ur_mm", "usl_mm", "dp_mm", "mr_knm", "shr_kn",
    ] {
        assert!(v[k].as_f64().unwrap() > 0.0, "{k}");
    }
    // The unedited case is its own reference: 0.80 + 0.15 + 0.05 = 1.
    assert!((v["objective"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    // Paper B 7: softer pads lower P1 (and the objective).
    let d = temp_dir("pads");
    let p = d.join("soft.csv");
    let mut text = String::from("x_m,pad_stiffness_mn_per_m\n");
    for k in 0..11 {
        text.push_str(&format!("{:.1},65\n", -2.1 + 0.6 * k as f64));
    }
    std::fs::write(&p, text).unwrap();
    let series = d.join("series.csv");
    let soft = json(&[
        "track",
        "simulate",
        "--pads",
        p.to_str().unwrap(),
        "--series",
        series.to_str().unwrap(),
        "--json",
    ]);
    assert!(soft["p1_kn"].as_f64().unwrap() < v["p1_kn"].as_f64().unwrap());
    assert!(soft["objective"].as_f64().unwrap() < 1.0);
    let csv = std::fs::read_to_string(series).unwrap();
    assert!(csv.starts_with("time_s,wheel1_x_m,wheel1_force_kn"));
    assert!(csv.lines().count() > 100);
}

#[test]
fn bad_track_inputs() {
    bad_input(&["track", "static", "--load-kn", "-5"], &["--load-kn"]);
    // A load beyond any wheel's is refused, printed short.
    bad_input(
        &["track", "static", "--load-kn", "1e300"],
        &["--load-kn", "(0, 1000]", "found 1e300"],
    );
    let d = temp_dir("badpads");
    let p = d.join("pads.csv");
    std::fs::write(&p, "x_m,pad_stiffness_mn_per_m\n0.3,-65\n").unwrap();
    let ps = p.to_str().unwrap();
    bad_input(
        &["track", "simulate", "--pads", ps],
        &[format!("{ps}:2:").as_str(), "0.1..=100000", "-65"],
    );
    std::fs::write(&p, "x_m,pad_stiffness_mn_per_m\n17.0,65\n").unwrap();
    bad_input(
        &["track", "simulate", "--pads", ps],
        &[format!("{ps}:2:").as_str(), "no sleeper"],
    );
    std::fs::write(&p, "x,k\n0.3,65\n").unwrap();
    bad_input(
        &["track", "simulate", "--pads", ps],
        &[format!("{ps}:1:").as_str(), "header"],
    );
}

#[test]
fn simulate_reference_is_cached_by_the_case_checksum() {
    // With --pads the reference passage of the unedited case is run once and stored under its
    // checksum; a second run takes it from the cache and gives the same result.
    let d = temp_dir("fecache");
    let pads = d.join("pads.csv");
    std::fs::write(&pads, "x_m,pad_stiffness_mn_per_m\n0.3,100\n").unwrap();
    let run = || {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_frogbench"))
            .args([
                "track",
                "simulate",
                "--pads",
                pads.to_str().unwrap(),
                "--json",
            ])
            .env("FROGBENCH_CACHE_DIR", &d)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let first = run();
    let cached: Vec<_> = std::fs::read_dir(d.join("fe_reference")).unwrap().collect();
    assert_eq!(cached.len(), 1);
    assert_eq!(run(), first);
    let v: serde_json::Value = serde_json::from_str(&first).unwrap();
    assert!(v["reference"]["p1_kn"].as_f64().unwrap() > v["p1_kn"].as_f64().unwrap() * 0.5);
}

#[test]
fn bad_pads_values_and_time_step() {
    let d = temp_dir("badfe");
    let p = d.join("pads.csv");
    std::fs::write(&p, "x_m,pad_stiffness_mn_per_m\n0.3,NaN\n").unwrap();
    let ps = p.to_str().unwrap();
    bad_input(
        &["track", "simulate", "--pads", ps],
        &[format!("{ps}:2:").as_str(), "pad_stiffness_mn_per_m", "NaN"],
    );
    std::fs::write(
        &p,
        "x_m,pad_stiffness_mn_per_m,usp_modulus_mn_per_m3\n0.3,100,0\n",
    )
    .unwrap();
    bad_input(
        &["track", "simulate", "--pads", ps],
        &[format!("{ps}:2:").as_str(), "usp_modulus_mn_per_m3"],
    );
    // A case whose time step cannot resolve the wheel's passage over the rail elements.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let case = std::fs::read_to_string(root.join("profiles/tracks/fe_1in9_paper_b.toml")).unwrap();
    let case = case
        .replace("time_step_s = 2.0e-4", "time_step_s = 4.0e-3")
        .replace("p2_cutoff_hz = 100.0", "p2_cutoff_hz = 50.0")
        .replace("accel_cutoff_hz = 500.0", "accel_cutoff_hz = 100.0")
        .replace("output_rate_hz = 5000.0", "output_rate_hz = 200.0")
        .replace(
            "file = \"wheel_1in9_bspline_kinematic.csv\"",
            &format!(
                "file = \"{}\"",
                root.join("profiles/tracks/wheel_1in9_bspline_kinematic.csv")
                    .display()
            ),
        );
    std::fs::write(d.join("case.toml"), case).unwrap();
    let session = std::fs::read_to_string(root.join("sessions/default.toml"))
        .unwrap()
        .replace("fe_case = \"\"", "fe_case = \"case.toml\"");
    let s = d.join("session.toml");
    std::fs::write(&s, session).unwrap();
    bad_input(
        &["track", "simulate", s.to_str().unwrap()],
        &["run.time_step_s", "cannot resolve"],
    );
}

#[test]
fn simulate_says_which_wheel_drives_the_track_and_takes_the_sessions_design() {
    // `track.fe_wheel_input = "design"`: the default 1:15 session's crossing drives the FE
    // track instead of the built-in case's 1:9 trajectory (docs/track_fe.md: P1 262.4 kN
    // against 383.6 kN, `frogbench track simulate [--json]` on the final binary, 2026-12-24),
    // and the text output names the input; an unknown value is bad input
    // naming the key.
    let d = temp_dir("wheel-input");
    let text = include_str!("../sessions/default.toml");
    let design = d.join("design.toml");
    std::fs::write(
        &design,
        text.replace("fe_wheel_input = \"case\"", "fe_wheel_input = \"design\""),
    )
    .unwrap();
    let s = design.to_str().unwrap();
    let (code, out, err) = common::frogbench(&["track", "simulate", s]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("wheel input: design 'ref_1in15_bspline' via the crossing model"),
        "{out}"
    );
    let case = json(&["track", "simulate", "--json"]);
    let own = json(&["track", "simulate", s, "--json"]);
    let (p_case, p_own) = (
        case["p1_kn"].as_f64().unwrap(),
        own["p1_kn"].as_f64().unwrap(),
    );
    assert!((p_case - 383.7).abs() < 1.0, "{p_case}");
    assert!((p_own - 262.4).abs() < 1.0, "{p_own}");
    let (_, out, _) = common::frogbench(&["track", "simulate"]);
    assert!(
        out.contains("wheel input: the FE case's trajectory (tabulated)"),
        "{out}"
    );
    let wrong = d.join("wrong.toml");
    std::fs::write(
        &wrong,
        text.replace("fe_wheel_input = \"case\"", "fe_wheel_input = \"wing\""),
    )
    .unwrap();
    bad_input(
        &["track", "simulate", wrong.to_str().unwrap()],
        &["fe_wheel_input"],
    );
}
