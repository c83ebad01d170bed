//! CLI tests of `frogbench geometry` and of session files given to the CLI.

mod common;
use common::{bad_input, bad_usage, json, measured_session, temp_dir};

#[test]
fn at_reports_the_contract_fields() {
    // Default session: 1:15 B-spline reference; 300 mm after TP is section III: nose width
    // 300/15 = 20 mm, nose top h = 9 mm above the gauge line = -5 mm (Paper E 4).
    let v = json(&["geometry", "--at", "300", "--json"]);
    assert!((v["nose_width_mm"].as_f64().unwrap() - 20.0).abs() < 1e-3);
    assert!((v["nose_top_mm"].as_f64().unwrap() + 5.0).abs() < 1e-3);
    assert!((v["wing_top_mm"].as_f64().unwrap()).abs() < 1e-3);
    assert!((v["vdbwn_mm"].as_f64().unwrap() - 5.0).abs() < 1e-3);
    assert!((v["flangeway_mm"].as_f64().unwrap() - 42.0).abs() < 1e-3);
    let bodies = v["bodies"].as_array().unwrap();
    let names: Vec<&str> = bodies.iter().map(|b| b["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["nose_rail", "wing_rail"]);
    assert!(bodies[0]["points_mm"].as_array().unwrap().len() > 10);
}

#[test]
fn sweep_gives_monotone_vdbwn_over_the_nose() {
    let v = json(&["geometry", "--sweep", "150:1050:50", "--json"]);
    let s = v["samples"].as_array().unwrap();
    assert_eq!(s.len(), 19);
    let vd: Vec<f64> = s.iter().map(|p| p["vdbwn_mm"].as_f64().unwrap()).collect();
    assert!(vd.windows(2).all(|w| w[1] <= w[0] + 1e-9), "{vd:?}");
    assert!(vd[vd.len() - 1].abs() < 1e-3);
}

#[test]
fn check_lists_feasible_constraints() {
    let v = json(&["geometry", "--check", "--json"]);
    assert_eq!(v["feasible"], true);
    let c = v["constraints"].as_array().unwrap();
    assert!(c
        .iter()
        .any(|c| c["name"].as_str().unwrap().contains("flangeway")));
    assert!(c.iter().all(|c| c["value"].as_f64().unwrap() <= 1.0));
}

#[test]
fn measured_crossing_from_slcs_files() {
    // A session whose crossing is the CONTACT testbank's artificial nose (rising 1:10): the
    // nose rises along x, so its top at +100 mm is above its top at -100 mm.
    let d = temp_dir("measured");
    let root = env!("CARGO_MANIFEST_DIR");
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "rail = { library = \"54E1\" }",
        &format!(
            "rail = {{ library = \"54E1\" }}\nmeasured_crossing = [{{ path = \"{root}/profiles/measured/cross_nose.slcs\", body = \"nose_rail\" }}]"
        ),
        1,
    );
    let s = d.join("m.toml");
    std::fs::write(&s, text).unwrap();
    let s = s.to_str().unwrap();
    let lo = json(&["geometry", s, "--at", "-100", "--json"]);
    let hi = json(&["geometry", s, "--at", "100", "--json"]);
    let top = |v: &serde_json::Value| v["nose_top_mm"].as_f64().unwrap();
    assert!(top(&hi) > top(&lo) + 5.0, "{} {}", top(&lo), top(&hi));
}

#[test]
fn bad_session_files_name_file_line_and_key() {
    let d = temp_dir("badsession");
    let f = d.join("s.toml");
    let text =
        frogbench_study::session::DEFAULT_TOML.replacen("friction = 0.4", "friction = \"x\"", 1);
    std::fs::write(&f, &text).unwrap();
    let line = text
        .lines()
        .position(|l| l.contains("friction = \"x\""))
        .unwrap()
        + 1;
    let p = f.to_str().unwrap();
    bad_input(
        &["geometry", p, "--at", "0"],
        &[&format!("{p}:{line}"), "run.friction"],
    );
    let text = frogbench_study::session::DEFAULT_TOML.replacen("h_mm = 9.0", "h_mm = 20.0", 1);
    std::fs::write(&f, &text).unwrap();
    bad_input(&["geometry", p, "--check"], &["h_mm", "20"]);
    bad_input(
        &["geometry", "/no/such.toml", "--check"],
        &["/no/such.toml"],
    );
}

#[test]
fn bad_arguments() {
    bad_input(&["geometry", "--sweep", "0:10:0"], &["--sweep"]);
    bad_usage(
        &["geometry"],
        &["<--at <X_MM>|--sweep <FROM:TO:STEP>|--check>"],
    );
}

#[test]
fn one_polyline_crossing_is_split_and_reported() {
    // The testbank's cross+wing.slcs: nose and wing rail in one polyline per slice, z down
    // (SIMPACK), the nose top widening 2 mm per 20 mm (its features), nose top 2.249 mm and
    // wing top 2.534 mm in the file's downward z, i.e. -2.249 and +2.534 mm.
    let d = temp_dir("crosswing");
    let root = env!("CARGO_MANIFEST_DIR");
    let s = measured_session_path(
        &d,
        &format!(
            "{{ path = \"{root}/profiles/measured/cross+wing.slcs\", datum = \"gauge_point\" }}"
        ),
    );
    let a = json(&["geometry", &s, "--at", "0", "--json"]);
    let b = json(&["geometry", &s, "--at", "300", "--json"]);
    let crossing = b["crossing"].to_string();
    for n in [
        "split at the groove",
        "z down in the files (detected)",
        "unit mm (detected)",
    ] {
        assert!(crossing.contains(n), "{n} not in {crossing}");
    }
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    assert!((f(&b, "nose_width_mm") - f(&a, "nose_width_mm") - 30.0).abs() < 0.01);
    assert!((f(&b, "vdbwn_mm") - (2.534143 + 2.249259)).abs() < 1e-3);
    let names: Vec<&str> = b["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["nose_rail", "wing_rail"]);
    // Its own constraints, not those of the session's (unused) B-spline design.
    let c = json(&["geometry", &s, "--check", "--json"]);
    let names: Vec<String> = c["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        names,
        [
            "height profile monotone",
            "convex sections",
            "flangeway >= 34 mm"
        ]
    );
}

#[test]
fn bad_measured_sets_exit_2_naming_the_slice() {
    let d = temp_dir("badmeasured");
    std::fs::create_dir_all(d.join("set")).unwrap();
    std::fs::write(d.join("s.txt"), "# kind: rail\n-20 -6\n0 0\n20 -6\n").unwrap();
    std::fs::write(
        d.join("set/bad.slcs"),
        "0 1\n2\n0 0 0\n1\n0 'a.txt'\n10 '../s.txt'\n",
    )
    .unwrap();
    let s = measured_session_path(&d, "{ path = \"set/bad.slcs\", body = \"nose_rail\" }");
    bad_input(
        &["geometry", &s, "--at", "0"],
        &["bad.slcs, line 6", "outside the set's folder"],
    );
    let s = measured_session_path(&d, "{ path = \"set/bad.slcs\", unit = \"furlong\" }");
    bad_input(
        &["geometry", &s, "--at", "0"],
        &["profiles.measured_crossing[0].unit", "unknown unit"],
    );
}

#[test]
fn a_measured_crossing_drives_the_fe_track_through_its_vdbwn() {
    // The measured one-polyline crossing's VDBWN along the sweep, written as the FE case's
    // table, then the Paper B case with `[trajectory] kind = "vdbwn"` on that file: the FE
    // track runs on the measured crossing's wheel input.
    let d = temp_dir("vdbwn_fe");
    let root = env!("CARGO_MANIFEST_DIR");
    let s = measured_session_path(
        &d,
        &format!(
            "{{ path = \"{root}/profiles/measured/cross+wing.slcs\", datum = \"gauge_point\" }}"
        ),
    );
    let csv = d.join("vdbwn.csv");
    let v = json(&[
        "geometry",
        &s,
        "--sweep",
        "-100:400:20",
        "--vdbwn-csv",
        csv.to_str().unwrap(),
        "--json",
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.contains("of the measured crossing") && text.contains("x_mm,vdbwn_mm"));
    let rows: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("x_mm"))
        .map(|l| {
            let (a, b) = l.split_once(',').unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect();
    // Every written row is the sweep's VDBWN at that x.
    let samples = v["samples"].as_array().unwrap();
    for (x, vd) in &rows {
        let s = samples
            .iter()
            .find(|s| s["x_mm"].as_f64() == Some(*x))
            .unwrap();
        assert!((s["vdbwn_mm"].as_f64().unwrap() - vd).abs() < 1e-3, "{x}");
    }
    assert!(rows.len() >= 10, "{rows:?}");
    // The Paper B case driven by it.
    let case =
        std::fs::read_to_string(format!("{root}/profiles/tracks/fe_1in9_paper_b.toml")).unwrap();
    let start = case.find("[trajectory]").unwrap();
    let end = start + case[start..].find("\n[run]").unwrap();
    let (x0, x1) = (rows[0].0 * 1e-3, rows[rows.len() - 1].0 * 1e-3);
    let traj = format!(
        "[trajectory]\nkind = \"vdbwn\"\nfile = \"vdbwn.csv\"\nwing_drop_start_x_m = {x0}\n\
         wing_drop_slope = 0.0025\ntransition_start_x_m = {}\ntransition_end_x_m = {}\n",
        x0 + 0.02,
        x1 - 0.02
    );
    let case = format!("{}{}{}", &case[..start], traj, &case[end..]);
    let case_path = d.join("case.toml");
    std::fs::write(&case_path, case).unwrap();
    let session = frogbench_study::session::DEFAULT_TOML;
    let with_case = session.replacen(
        "fe_case = \"\"",
        &format!("fe_case = \"{}\"", case_path.display()),
        1,
    );
    assert_ne!(
        with_case, session,
        "the default session names an empty fe_case"
    );
    let sess = d.join("fe.toml");
    std::fs::write(&sess, with_case).unwrap();
    let r = json(&["track", "simulate", sess.to_str().unwrap(), "--json"]);
    let p1 = r["p1_kn"]
        .as_f64()
        .or_else(|| r["result"]["p1_kn"].as_f64());
    assert!(p1.is_some_and(|p| p > 0.0 && p.is_finite()), "{r}");
}

/// [`measured_session`] as a path string.
fn measured_session_path(d: &std::path::Path, measured: &str) -> String {
    measured_session(d, measured).to_str().unwrap().to_string()
}

#[test]
fn a_vdbwn_table_needs_a_sweep() {
    // `--at` with `--vdbwn-csv` used to write nothing and say nothing.
    let d = common::temp_dir("vdbwn-at");
    let csv = d.join("v.csv");
    common::bad_input(
        &[
            "geometry",
            "--at",
            "300",
            "--vdbwn-csv",
            csv.to_str().unwrap(),
        ],
        &["--vdbwn-csv", "--sweep"],
    );
    assert!(!csv.exists());
}

#[test]
fn the_1in9_25_56e1_design_on_a_56e1_session_is_feasible() {
    // The default session with the 56E1 rail and profiles/crossings/ref_1in9_25_56e1_bspline.toml
    // as its [crossing]: feasible, and 300 mm after TP the nose is 300 / 9.223 mm wide with the
    // UK benchmark crossing's 41.24 mm flangeway and 3.35 mm wing raise (measured on its
    // slices, tools/uk-crossing/measure.py).
    let d = temp_dir("uk56e1");
    let root = env!("CARGO_MANIFEST_DIR");
    let design = std::fs::read_to_string(format!(
        "{root}/profiles/crossings/ref_1in9_25_56e1_bspline.toml"
    ))
    .unwrap();
    let mut design = design;
    for t in ["control_x_mm", "nose_height_mm", "wing_raise_mm", "nose"] {
        design = design.replace(&format!("\n[{t}]\n"), &format!("\n[crossing.{t}]\n"));
    }
    let base = frogbench_study::session::DEFAULT_TOML;
    let head = &base[..base.find("\n[crossing]\n").unwrap()];
    assert!(head.contains("rail = { library = \"54E1\" }"));
    let text = format!(
        "{}\n[crossing]\n{design}",
        head.replacen(
            "rail = { library = \"54E1\" }",
            "rail = { library = \"56E1\" }",
            1
        )
    );
    let s = d.join("uk.toml");
    std::fs::write(&s, text).unwrap();
    let s = s.to_str().unwrap();
    let c = json(&["geometry", s, "--check", "--json"]);
    assert_eq!(c["feasible"], true, "{c}");
    let names: Vec<&str> = c["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert!(names.contains(&"flangeway >= 34 mm"), "{names:?}");
    let v = json(&["geometry", s, "--at", "300", "--json"]);
    let f = |k: &str| v[k].as_f64().unwrap();
    assert!((f("nose_width_mm") - 300.0 / 9.223).abs() < 1e-3);
    assert!(
        (f("flangeway_mm") - 41.24).abs() < 0.01,
        "{}",
        f("flangeway_mm")
    );
    assert!((f("wing_top_mm") - 3.35).abs() < 1e-3);
}
