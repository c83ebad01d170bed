//! CLI tests of `frogbench contact`: the JSON contracts of hertz, fastsim, sweep and at.

mod common;
use common::{bad_input, json};

#[test]
fn hertz_sphere_on_plane_closed_form() {
    // Sphere R = 0.1 m on a plane, 10 kN, E = 210 GPa, nu = 0.3 (Johnson, Contact Mechanics
    // eq. 4.22-4.23): a = (3 N R / (4 E*))^(1/3), delta = a^2 / R, p0 = 3N / (2 pi a^2).
    let v = json(&[
        "contact",
        "hertz",
        "--wheel-radius-mm",
        "100",
        "--wheel-lateral-radius-mm",
        "100",
        "--rail-lateral-radius-mm",
        "inf",
        "--load-kn",
        "10",
        "--json",
    ]);
    let e_star: f64 = 210e9 / (2.0 * (1.0 - 0.09));
    let a = (3.0 * 1e4 * 0.1 / (4.0 * e_star)).cbrt();
    assert!((v["a_mm"].as_f64().unwrap() - a * 1e3).abs() < 1e-5);
    assert!((v["b_mm"].as_f64().unwrap() - a * 1e3).abs() < 1e-5);
    assert!((v["delta_mm"].as_f64().unwrap() - a * a / 0.1 * 1e3).abs() < 1e-6);
    let p0 = 3.0 * 1e4 / (2.0 * std::f64::consts::PI * a * a) * 1e-6;
    assert!((v["p0_mpa"].as_f64().unwrap() - p0).abs() < 1e-2);
    assert!(v["c_h_n_per_m1_5"].as_f64().unwrap() > 0.0);
}

#[test]
fn fastsim_saturates_at_mu_n() {
    let v = json(&[
        "contact",
        "fastsim",
        "--a-mm",
        "6",
        "--b-mm",
        "4",
        "--load-kn",
        "80",
        "--xi",
        "0.05",
        "--eta",
        "0",
        "--phi-per-mm",
        "0",
        "--mu",
        "0.3",
        "--json",
    ]);
    let f = v["fx_n"]
        .as_f64()
        .unwrap()
        .hypot(v["fy_n"].as_f64().unwrap());
    assert!((f - 0.3 * 80e3).abs() < 0.01 * 0.3 * 80e3, "{f}");
    assert!(v["mz_nmm"].as_f64().unwrap().abs() < 1.0);
}

#[test]
fn sweep_reports_shifts_and_conicity() {
    let v = json(&["contact", "sweep", "--json"]);
    let shifts = v["shifts"].as_array().unwrap();
    assert_eq!(shifts.len(), 41);
    let c = v["equivalent_conicity"].as_f64().unwrap();
    assert!(c > 0.02 && c < 0.5, "{c}");
    let mid = &shifts[20];
    assert_eq!(mid["shift_mm"].as_f64().unwrap(), 0.0);
    assert!(mid["delta_r_mm"].as_f64().unwrap().abs() < 1e-6);
    assert!(!mid["crossing_wheel"].as_array().unwrap().is_empty());
}

#[test]
fn x_sweep_shows_the_wheel_moving_from_wing_to_nose() {
    let v = json(&["contact", "sweep", "--x-sweep", "-200:1000:100", "--json"]);
    let s = v["samples"].as_array().unwrap();
    let first = s.first().unwrap()["points"][0]["body"].as_str().unwrap();
    let last = s.last().unwrap()["points"][0]["body"].as_str().unwrap();
    assert_eq!(first, "wing_rail");
    assert_eq!(last, "nose_rail");
}

#[test]
fn bad_contact_inputs() {
    bad_input(
        &[
            "contact",
            "hertz",
            "--wheel-radius-mm",
            "460",
            "--wheel-lateral-radius-mm",
            "inf",
            "--rail-lateral-radius-mm",
            "300",
            "--load-kn",
            "-5",
        ],
        &["load"],
    );
    bad_input(
        &[
            "contact",
            "fastsim",
            "--a-mm",
            "0",
            "--b-mm",
            "4",
            "--load-kn",
            "80",
            "--xi",
            "0",
            "--eta",
            "0",
            "--phi-per-mm",
            "0",
            "--mu",
            "0.3",
        ],
        // The flag, not the engine's parameter.
        &["--a-mm", "found 0"],
    );
    bad_input(
        &[
            "contact",
            "fastsim",
            "--a-mm",
            "6",
            "--b-mm",
            "4",
            "--load-kn",
            "80",
            "--xi",
            "0",
            "--eta",
            "0",
            "--phi-per-mm",
            "0",
            "--mu",
            "-0.3",
        ],
        &["-0.3"],
    );
    bad_input(
        &["contact", "sweep", "--amplitude-mm", "0"],
        &["--amplitude-mm"],
    );
}

#[test]
fn contact_at_reports_every_patch_and_its_model() {
    // The reference nose alone at 452 mm, 90 kN: the patches carry the load; KP's peak is
    // within 15 % of CONTACT's exact 6112 MPa (docs/reference/contact/cases.csv,
    // fbnose_x450_y0; CONTACT's contact lies 2 mm ahead of the wheel there; KP gives 5737 MPa
    // with the branch-nose binary); Hertz's is below 80 % of it (4599 MPa; docs/contact.md).
    let run = |model: &str| {
        json(&[
            "contact",
            "at",
            "--x-mm",
            "452",
            "--load-kn",
            "90",
            "--body",
            "nose",
            "--model",
            model,
            "--strips",
            "--json",
        ])
    };
    let kp = run("kp");
    assert_eq!(kp["model"], "kp");
    assert!((kp["vertical_force_kn"].as_f64().unwrap() - 90.0).abs() < 1e-3);
    let p = &kp["patches"][0];
    assert_eq!(p["body"], "nose_rail");
    let s = p["max_pressure_mpa"].as_f64().unwrap();
    assert!((s - 6112.0).abs() < 0.15 * 6112.0, "{s}");
    assert_eq!(p["strips"].as_array().unwrap().len(), 24);
    for k in [
        "width_mm",
        "length_mm",
        "area_mm2",
        "y_rail_mm",
        "s_wheel_mm",
        "fx_n",
        "fy_n",
    ] {
        assert!(p[k].as_f64().is_some(), "{k}");
    }
    let hz = run("hertz");
    assert!(hz["patches"][0]["max_pressure_mpa"].as_f64().unwrap() < 0.8 * 6112.0);
    assert!(hz["patches"][0].get("strips").is_none());
}

#[test]
fn contact_at_refuses_bad_states() {
    bad_input(
        &["contact", "at", "--x-mm", "300", "--load-kn", "-5"],
        &["--load-kn", "(0, 2000]", "found -5"],
    );
    bad_input(
        &["contact", "at", "--x-mm", "300", "--approach-mm", "0"],
        &["--approach-mm", "(0, 2]", "found 0"],
    );
    bad_input(
        &[
            "contact",
            "at",
            "--x-mm",
            "300",
            "--load-kn",
            "90",
            "--xi",
            "inf",
        ],
        &["--xi", "-1..=1", "found inf"],
    );
    bad_input(
        &[
            "contact",
            "at",
            "--x-mm",
            "300",
            "--load-kn",
            "90",
            "--lateral-mm",
            "500",
        ],
        &["--lateral-mm", "-50..=50", "found 500"],
    );
}
