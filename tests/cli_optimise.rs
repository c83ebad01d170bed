//! CLI tests of `frogbench optimise`, `pareto` and `doe`: JSON contracts, the saved session
//! with its history, the plots, and bad input. A fast session (passage -3..3 m around TP)
//! keeps each run to seconds.

mod common;
use common::{bad_input, bad_usage, frogbench, json, temp_dir};
use std::path::PathBuf;

fn fast_session(dir: &std::path::Path, extra: &[(&str, &str)]) -> PathBuf {
    let mut text = frogbench_study::session::DEFAULT_TOML
        .replacen("x_start_m = -15.0", "x_start_m = -3.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 3.0", 1);
    for (a, b) in extra {
        text = text.replacen(a, b, 1);
    }
    let p = dir.join("fast.toml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn optimise_json_contract_history_save_and_plot() {
    let dir = temp_dir("optimise");
    let s = fast_session(&dir, &[]);
    let out = dir.join("best.toml");
    let svg = dir.join("history.svg");
    let v = json(&[
        "optimise",
        s.to_str().unwrap(),
        "--problem",
        "semi-ellipse",
        "--max-evaluations",
        "8",
        "--seed",
        "3",
        "--json",
        "--save",
        out.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    for key in [
        "best_objective",
        "best_x",
        "feasible",
        "constraints",
        "evaluations",
        "iterations",
        "history",
    ] {
        assert!(v.get(key).is_some(), "missing {key}: {v}");
    }
    let x = v["best_x"].as_array().unwrap();
    let names: Vec<&str> = x.iter().map(|n| n["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["a1", "b1", "a2", "b2"]);
    assert!(x.iter().all(|n| n["unit"] == "mm"));
    // mm at the edge: inside Paper C's side limits 2..18 mm.
    assert!(x
        .iter()
        .all(|n| (2.0..=18.0).contains(&n["value"].as_f64().unwrap())));
    assert_eq!(v["reference_objective"].as_f64(), Some(1.0));
    assert!(v["best_objective"].as_f64().unwrap() <= 1.0);
    let c = v["constraints"].as_array().unwrap();
    assert!(c.iter().any(|c| c["name"] == "no danger-zone contact"));
    assert!(c
        .iter()
        .all(|c| c["value"].is_number() && c["active"].is_boolean()));
    let evals = v["evaluations"].as_u64().unwrap();
    assert!((2..=8).contains(&evals), "{evals}");
    let h = v["history"].as_array().unwrap();
    assert_eq!(h.len() as u64, v["iterations"].as_u64().unwrap());
    let it = &h[0];
    assert!(
        it["points"].as_array().unwrap()[0]["x"]
            .as_array()
            .unwrap()
            .len()
            == 4
    );
    assert!(it["points"][0]["constraints"].as_array().unwrap().len() == 7);
    assert_eq!(it["move_limits_lower"].as_array().unwrap().len(), 4);
    // The saved session: the best design and the history, loadable.
    let saved = frogbench_study::session::Session::load(&out)
        .unwrap()
        .session;
    assert_eq!(saved.history.len(), 1);
    assert_eq!(saved.history[0]["kind"].as_str(), Some("optimise"));
    assert_eq!(saved.history[0]["problem"].as_str(), Some("semi-ellipse"));
    // Problem I ran with the session's weights (the default session's 0.5/0.5): recorded.
    let w = saved.history[0]["weights"]
        .as_array()
        .expect("weights recorded");
    let w: Vec<f64> = w.iter().map(|v| v.as_float().unwrap()).collect();
    assert_eq!(w, [0.5, 0.5]);
    match saved.crossing.nose {
        frogbench_study::design::NoseSection::SemiEllipse { a1_mm, .. } => {
            assert!((a1_mm - x[0]["value"].as_f64().unwrap()).abs() < 1e-5)
        }
        other => panic!("{other:?}"),
    }
    let runs = saved.history[0]["runs"].as_array().unwrap();
    let replay: frogbench_optim::History = runs[0].clone().try_into().unwrap();
    assert_eq!(
        replay.iterations.len() as u64,
        v["iterations"].as_u64().unwrap()
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("design path"));
}

#[test]
fn optimise_bad_input() {
    let dir = temp_dir("optimise-bad");
    let s = fast_session(&dir, &[]);
    let sp = s.to_str().unwrap();
    bad_input(
        &[
            "optimise",
            sp,
            "--problem",
            "semi-ellipse",
            "--weights",
            "1",
        ],
        &["--weights", "w1,w2"],
    );
    bad_input(
        &["optimise", sp, "--problem", "semi-ellipse", "--starts", "0"],
        &["--starts"],
    );
    bad_usage(
        &["optimise", sp, "--problem", "nope"],
        &["nope", "expected semi-ellipse, bspline"],
    );
    bad_input(
        &["optimise", "missing.toml", "--problem", "bspline"],
        &["missing.toml"],
    );
    bad_input(
        &[
            "optimise",
            sp,
            "--problem",
            "semi-ellipse",
            "--max-evaluations",
            "3",
            "--save",
            sp,
        ],
        &["--save", "input session"],
    );
    // A B-spline reference named for the semi-ellipse problem.
    let d2 = temp_dir("optimise-bad-ref");
    let s2 = fast_session(
        &d2,
        &[(
            "reference_design = \"auto\"",
            "reference_design = \"ref_1in15_bspline\"",
        )],
    );
    bad_input(
        &[
            "optimise",
            s2.to_str().unwrap(),
            "--problem",
            "semi-ellipse",
        ],
        &["run.reference_design", "semi-ellipse"],
    );
    let (code, _, _) = frogbench(&["optimise", "--help"]);
    assert_eq!(code, 0);
}

#[test]
fn pareto_and_doe_json_and_plots() {
    let dir = temp_dir("pareto-doe");
    let s = fast_session(&dir, &[]);
    let sp = s.to_str().unwrap();
    let svg = dir.join("sweep.svg");
    let saved = dir.join("swept.toml");
    let v = json(&[
        "pareto",
        sp,
        "--steps",
        "2",
        "--max-evaluations",
        "4",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
        "--save",
        saved.to_str().unwrap(),
    ]);
    // The saved session keeps the design and holds the sweep as a history entry.
    let s2 = frogbench_study::session::Session::load(&saved)
        .unwrap()
        .session;
    let s1 = frogbench_study::session::Session::load(&s).unwrap().session;
    assert_eq!(s2.crossing, s1.crossing);
    let e =
        frogbench_study::problems::HistoryEntry::from_table(s2.history.last().unwrap()).unwrap();
    assert_eq!(e.kind, "pareto");
    let rec = e.sweep.expect("the sweep");
    assert_eq!(rec.sweep.points.len(), 2);
    assert_eq!(rec.variables.len(), 4);
    // JSON rounds to 1e-6.
    let json_ratio = v["points"][1]["pressure_ratio"].as_f64().unwrap();
    assert!((rec.sweep.points[1].objectives[0] - json_ratio).abs() < 1e-6);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 2);
    assert_eq!(pts[0]["weights"][0].as_f64(), Some(0.0));
    assert!(pts.iter().all(|p| p["pressure_ratio"].is_number()));
    assert!(v["pareto"].is_array());
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    let svg = dir.join("doe.svg");
    let d = json(&["doe", sp, "--json", "--plot", svg.to_str().unwrap()]);
    assert_eq!(d["runs"].as_array().unwrap().len(), 16);
    assert_eq!(d["factors"].as_array().unwrap().len(), 4);
    let names: Vec<&str> = d["responses"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["ks_pressure_mpa", "ks_t_gamma_n", "impact_x_mm", "combined"]
    );
    // Combined response of eq. 9 has mean 1 (each part normalised by its mean, weights 0.5).
    let m = d["responses"][3]["analysis"]["mean"].as_f64().unwrap();
    assert!((m - 1.0).abs() < 1e-9, "{m}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("Effects"));
    bad_input(&["pareto", sp, "--steps", "1"], &["--steps"]);
}

#[test]
fn optimise_elasticity_homogeneous_pads_improves_and_saves_the_pads() {
    // Problem IV on the built-in Paper B case; three starts (the default for elasticity), 12
    // evaluations each: the reference (3032 MN/m) scores 1 and a softer pad wins, as Paper B.
    let dir = temp_dir("optimise_elasticity");
    let out = dir.join("pads.toml");
    let v = json(&[
        "optimise",
        "--problem",
        "elasticity",
        "--variant",
        "pads",
        "--max-evaluations",
        "12",
        "--json",
        "--save",
        out.to_str().unwrap(),
    ]);
    assert_eq!(v["runs"].as_array().unwrap().len(), 3, "{v}");
    assert_eq!(v["reference_objective"].as_f64(), Some(1.0));
    let best = v["best_objective"].as_f64().unwrap();
    assert!(best < 0.99, "{best}");
    assert_eq!(v["feasible"], true);
    let kp = &v["best_x"][0];
    assert_eq!(kp["unit"], "MN/m");
    let kp = kp["value"].as_f64().unwrap();
    assert!(kp < 3000.0, "{kp}");
    let saved = frogbench_study::session::Session::load(&out)
        .unwrap()
        .session;
    assert_eq!(saved.track.fe_sleepers.len(), 11);
    assert!(saved
        .track
        .fe_sleepers
        .iter()
        .all(|e| (e.pad_stiffness_mn_per_m.unwrap() - kp).abs() < 1e-3 * kp));
    bad_input(
        &["optimise", "--problem", "elasticity", "--weights", "1,0"],
        &["--weights", "Paper B"],
    );
}
