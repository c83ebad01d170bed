//! CLI tests of `frogbench evaluate`: the session's design scored against a
//! problem without optimising, normalised by the reference design, with the indices behind the
//! objective; bad input. A fast session (passage -3..3 m around TP) keeps each run short.

mod common;
use common::{bad_input, frogbench, json, short_session_toml, temp_dir};
use std::path::PathBuf;

fn session(dir: &std::path::Path, name: &str, edits: &[(&str, &str)], tail: &str) -> PathBuf {
    let mut text = short_session_toml();
    for (a, b) in edits {
        assert!(text.contains(a), "the default session has no `{a}`");
        text = text.replacen(a, b, 1);
    }
    text.push_str(tail);
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn objective(v: &serde_json::Value) -> f64 {
    v["objective"].as_f64().expect("an objective")
}

#[test]
fn the_reference_design_scores_one_and_an_edited_design_is_normalised_by_it() {
    let dir = temp_dir("evaluate-bspline");
    let reference = session(&dir, "ref.toml", &[], "");
    let v = json(&[
        "evaluate",
        reference.to_str().unwrap(),
        "--problem",
        "bspline",
        "--json",
    ]);
    assert_eq!(objective(&v), 1.0, "{v}");
    assert_eq!(v["x"], v["reference_x"]);
    // The report says how the reference is built: by the session's rules.
    assert_eq!(
        v["reference_construction"], "linear, profiles every 15 mm, cubic through them",
        "{v}"
    );
    let names: Vec<&str> = v["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["g_geo", "g_iml", "g_drm"]);
    // Problem II: two wheels on three alignments (Paper E 5), one case each.
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 6);

    let edited = session(&dir, "h10.toml", &[("h_mm = 9.0", "h_mm = 10.5")], "");
    let e = json(&[
        "evaluate",
        edited.to_str().unwrap(),
        "--problem",
        "bspline",
        "--json",
    ]);
    assert_eq!(e["x"][0]["value"].as_f64(), Some(10.5));
    assert_eq!(e["x"][0]["unit"], "mm");
    let f = objective(&e);
    assert!(
        (f - 1.0).abs() > 1e-4,
        "a 1.5 mm higher nose changes the objective: {f}"
    );
    // The objective is the indices behind it: sum_i alpha_i S_i/S_i* on the ideal alignment
    // with alpha = [0.25, 0.75] for S1002 and HIT (Paper E 5.1.2; weights [1, 0]).
    let ratio = |case: &str| {
        let c = e["cases"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["case"] == case)
            .unwrap_or_else(|| panic!("no case {case}: {e}"));
        let get = |n: &str| {
            c["values"]
                .as_array()
                .unwrap()
                .iter()
                .find(|x| x["name"] == n)
                .unwrap()
                .clone()
        };
        let ks = get("KS S");
        ks["value"].as_f64().unwrap() / ks["reference"].as_f64().unwrap()
    };
    let behind = 0.25 * ratio("S1002 on ideal") + 0.75 * ratio("HIT on ideal");
    assert!((behind - f).abs() < 1e-6 * f, "{behind} against {f}");
}

#[test]
fn the_text_report_lists_the_constraints_and_the_cases() {
    let dir = temp_dir("evaluate-text");
    let s = session(&dir, "s.toml", &[("h_mm = 9.0", "h_mm = 10.5")], "");
    let (code, out, err) = frogbench(&["evaluate", s.to_str().unwrap(), "--problem", "bspline"]);
    assert_eq!(code, 0, "{err}");
    for needle in [
        "problem bspline",
        "h = 10.5 mm",
        "g_iml",
        "HIT on irr_2",
        "KS S",
    ] {
        assert!(out.contains(needle), "no `{needle}` in:\n{out}");
    }
}

#[test]
fn problem_four_scores_the_sessions_sleeper_edits() {
    let dir = temp_dir("evaluate-fe");
    let plain = session(&dir, "plain.toml", &[], "");
    let v = json(&[
        "evaluate",
        plain.to_str().unwrap(),
        "--problem",
        "elasticity",
        "--json",
    ]);
    assert_eq!(
        objective(&v),
        1.0,
        "the unedited FE case is the reference: {v}"
    );
    assert_eq!(v["x"], v["reference_x"]);
    assert!(v["reference_construction"].is_null(), "{v}");
    let one = "\n[[track.fe_sleepers]]\nsleeper = 5\npad_stiffness_mn_per_m = 60.0\n";
    let edited = session(&dir, "soft5.toml", &[], one);
    // One soft pad is not a point of the homogeneous-pad variant: scored as it is, x null.
    let e = json(&[
        "evaluate",
        edited.to_str().unwrap(),
        "--problem",
        "elasticity",
        "--json",
    ]);
    assert!(e["x"].is_null(), "{e}");
    let f = objective(&e);
    assert!(
        (f - 1.0).abs() > 1e-6,
        "a 60 MN/m pad changes the objective: {f}"
    );
    let case = &e["cases"][0];
    assert_eq!(case["case"], "FE passage");
    assert_eq!(case["values"][0]["name"], "P1");
    // The objective is Paper B's 0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl*.
    let ratio = |k: usize| {
        let v = &case["values"][k];
        v["value"].as_f64().unwrap() / v["reference"].as_f64().unwrap()
    };
    let behind = 0.80 * ratio(0) + 0.15 * ratio(2) + 0.05 * ratio(3);
    assert!((behind - f).abs() < 1e-9, "{behind} against {f}");
}

#[test]
fn a_design_of_another_family_or_grind_fit_is_refused() {
    let dir = temp_dir("evaluate-bad");
    let s = session(&dir, "s.toml", &[], "");
    bad_input(
        &["evaluate", s.to_str().unwrap(), "--problem", "semi-ellipse"],
        &["not a design of problem semi-ellipse", "crossing.nose"],
    );
    // Outside problem II's side limits (h 5-14 mm, Paper E eq. 5): refused (by the session's
    // loader, naming the line), not clamped into them and scored as another design.
    let high = session(&dir, "h16.toml", &[("h_mm = 9.0", "h_mm = 16.0")], "");
    // The message gives the line of the key itself, not of its [crossing] table.
    let text = std::fs::read_to_string(&high).unwrap();
    let line = 1 + text
        .lines()
        .position(|l| l.trim_start().starts_with("h_mm = 16.0"))
        .expect("the edited key");
    bad_input(
        &["evaluate", high.to_str().unwrap(), "--problem", "bspline"],
        &[
            &format!("h16.toml:{line}: crossing.nose.h_mm: 16 is outside"),
            "[5, 14]",
        ],
    );
    bad_input(
        &["evaluate", s.to_str().unwrap(), "--problem", "grind-fit"],
        &["frogbench grind"],
    );
    bad_input(
        &[
            "evaluate",
            s.to_str().unwrap(),
            "--problem",
            "bspline",
            "--weights",
            "1,x",
        ],
        &["--weights"],
    );
}
