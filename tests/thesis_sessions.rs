//! The shipped sessions of the thesis' papers (`sessions/thesis/*.toml`, docs/thesis.md): each
//! loads and runs through the CLI on the fast wheelset model, and Paper C's comparison holds as
//! docs/thesis.md states it. Runs in a few seconds (two-passage evaluation, one passage per
//! session, the 16-passage DOE of Paper D, one FE passage each of Papers A and B).

mod common;
use common::json;
use std::path::PathBuf;

fn thesis_sessions() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("sessions/thesis");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

fn case_value(v: &serde_json::Value, name: &str) -> (f64, f64) {
    let values = v["cases"][0]["values"].as_array().expect("case values");
    let x = values
        .iter()
        .find(|x| x["name"] == name)
        .unwrap_or_else(|| panic!("no `{name}` in {v}"));
    (
        x["value"].as_f64().unwrap(),
        x["reference"].as_f64().unwrap_or(f64::NAN),
    )
}

#[test]
fn thesis_sessions_load_run_and_paper_c_holds() {
    let sessions = thesis_sessions();
    let names: Vec<String> = sessions
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for expected in ["paper_a", "paper_b", "paper_c", "paper_d", "paper_e"] {
        assert!(
            names.iter().any(|n| n == expected),
            "no {expected}: {names:?}"
        );
    }

    // Every shipped session loads and runs its passage on the wheelset model.
    for p in &sessions {
        let s = p.to_str().unwrap();
        let v = json(&["simulate", s, "--json"]);
        assert_eq!(v["model"], "wheelset", "{s}: {v}");
        assert_eq!(v["derailed"].as_bool(), Some(false), "{s}: {v}");
        let x = v["impact_x_mm"].as_f64().unwrap();
        assert!(x > 0.0 && x < 1050.0, "{s}: impact {x}");
    }

    // Paper C (sessions/thesis/paper_c.toml; docs/thesis.md "Paper C"): 54.5 kN, 140 km/h,
    // friction 0.35, ideal track, contact "virail". The optimum Paper C 6.3 prints for the
    // weights [0.5, 0.5], X = [5.267, 9.012, 10.232, 9.752], is feasible and ranks better than
    // the reference x_ref = [4, 4, 9, 9] (measured: objective 0.9427).
    let c = json(&[
        "evaluate",
        "sessions/thesis/paper_c.toml",
        "--problem",
        "semi-ellipse",
        "--json",
    ]);
    let x: Vec<f64> = c["x"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["value"].as_f64().unwrap())
        .collect();
    let close = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(p, q)| (p - q).abs() < 1e-9)
    };
    assert!(close(&x, &[5.267, 9.012, 10.232, 9.752]), "{c}");
    let r: Vec<f64> = c["reference_x"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["value"].as_f64().unwrap())
        .collect();
    assert!(close(&r, &[4.0, 4.0, 9.0, 9.0]), "{c}");
    assert_eq!(c["feasible"].as_bool(), Some(true), "{c}");
    let f = c["objective"].as_f64().unwrap();
    assert!(
        f < 1.0,
        "the Paper C optimum must rank better than the reference: {f}"
    );
    // The reference's impact: Paper C 4 (Figure C-15(c), b2 = 9 mm) "the impact occurs around
    // 450 mm"; measured 438.9 mm (docs/thesis.md). Tolerance: two output samples (7.8 mm
    // each at 5 kHz and 140 km/h); the PCHIP construction gave 407.8 mm.
    let (opt_impact, ref_impact) = case_value(&c, "impact x");
    assert!(
        (ref_impact - 438.9).abs() <= 16.0,
        "reference impact {ref_impact} mm, measured 438.9 mm"
    );
    // The optimum transfers earlier (Paper C 6.2: "the wheel transferred earlier") and its
    // impact is where the nose is at least 15 mm wide (the constraint above); measured 275.6.
    assert!(opt_impact < ref_impact, "{opt_impact} against {ref_impact}");
    // The normal-force constraint of eq. 16 holds with a margin (measured KS F ratio 0.800).
    let (ks_f, ks_f_ref) = case_value(&c, "KS F");
    assert!(ks_f < ks_f_ref, "{ks_f} against {ks_f_ref}");

    // Paper D's session runs its DOE (docs/thesis.md "Paper D"): the nose height x2 is the
    // largest effect on the KS pressure, as Figure D-26(a).
    let d = json(&["doe", "sessions/thesis/paper_d.toml", "--json"]);
    let main = d["responses"][0]["analysis"]["main"].as_array().unwrap();
    assert_eq!(d["responses"][0]["name"], "ks_pressure_mpa");
    let largest = main
        .iter()
        .max_by(|a, b| {
            let e = |v: &serde_json::Value| v["normalised_effect"].as_f64().unwrap().abs();
            e(a).total_cmp(&e(b))
        })
        .unwrap();
    assert_eq!(largest["name"], "x2", "{d}");

    // Paper B's session runs the FE passage of its built-in case: P1 383.6 kN on the trajectory
    // of the final 1:9 design (docs/track_fe.md "Reference case"; Paper B's P1* is 257 kN).
    // Measured 2026-12-24 with `frogbench track simulate sessions/thesis/paper_b.toml --json`
    // on the final binary: p1_kn 383.626.
    let p1 = fe_p1_kn("sessions/thesis/paper_b.toml");
    assert!((p1 - 383.6).abs() < 1.0, "P1 {p1} kN");
    // Paper A's session: the same track at 20 m/s (Table A-5's middle column; Paper A's 2-D
    // model: 132 kN with its speed-dependent trajectory, ours keeps one): P1 228.6 kN measured
    // (docs/thesis.md "Paper A"; 2026-12-24, `frogbench track simulate
    // sessions/thesis/paper_a.toml --json` on the final binary: p1_kn 228.576).
    let p1 = fe_p1_kn("sessions/thesis/paper_a.toml");
    assert!((p1 - 228.6).abs() < 1.0, "P1 {p1} kN");
}

/// P1 (kN) of the FE passage of `session` (`track simulate --json`).
fn fe_p1_kn(session: &str) -> f64 {
    let v = json(&["track", "simulate", session, "--json"]);
    v["p1_kn"]
        .as_f64()
        .unwrap_or_else(|| panic!("no p1_kn: {v}"))
}
