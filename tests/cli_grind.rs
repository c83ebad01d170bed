//! CLI tests of `frogbench grind`: the plan of a design against its own slice export (zero),
//! against another design (the depth difference of the nose heights), the fit back to that
//! design, the written files and bad input.

mod common;
use common::{bad_input, bad_usage, frogbench, json, temp_dir};
use std::path::{Path, PathBuf};

/// The default session with `h_mm` set, written into `dir` as `name`.
fn session_with_h(dir: &Path, name: &str, h: f64, extra: &str) -> PathBuf {
    let text =
        include_str!("../sessions/default.toml").replace("h_mm = 9.0", &format!("h_mm = {h}"));
    let text = text.replacen("[profiles]\n", &format!("[profiles]\n{extra}"), 1);
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Exports the session at `s` as nose and wing slice sets `<dir>/<stem>_{nose,wing}.slcs`.
fn export(s: &Path, dir: &Path, stem: &str) {
    let out = dir.join(stem);
    let (code, _, err) = frogbench(&[
        "export",
        s.to_str().unwrap(),
        "--format",
        "slcs",
        "--out",
        out.to_str().unwrap(),
        "--step-mm",
        "10",
    ]);
    assert_eq!(code, 0, "{err}");
}

fn grind_from(stem: &str) -> String {
    format!(
        "grind_from = [{{ path = \"{stem}_nose.slcs\", body = \"nose_rail\" }}, \
         {{ path = \"{stem}_wing.slcs\", body = \"wing_rail\" }}]\n"
    )
}

/// A folder with the default design at h = 10 mm exported as slices (`m_*.slcs`) and a session
/// `s.toml` with the design at h = 9 mm grinding from them.
fn design_h9_against_h10(tag: &str) -> (PathBuf, PathBuf) {
    let dir = temp_dir(tag);
    let m = session_with_h(&dir, "m.toml", 10.0, "");
    export(&m, &dir, "m");
    let s = session_with_h(&dir, "s.toml", 9.0, &grind_from("m"));
    (dir, s)
}

/// `grind SESSION` on a coarse plan (to 700 mm, sections every 20 mm, 0.2 mm grid) with
/// `extra`, as JSON.
fn coarse<'a>(session: &'a Path, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "grind",
        session.to_str().unwrap(),
        "--to-mm",
        "700",
        "--step-mm",
        "20",
        "--dy-mm",
        "0.2",
        "--json",
    ];
    v.extend_from_slice(extra);
    v
}

fn nose_totals(v: &serde_json::Value) -> &serde_json::Value {
    v["totals"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["body"] == "nose_rail")
        .unwrap()
}

#[test]
fn a_design_against_its_own_export_is_zero_and_against_a_lower_one_removes_the_difference() {
    let dir = temp_dir("grind_self");
    let s = session_with_h(&dir, "a.toml", 9.0, "");
    export(&s, &dir, "a");
    let own = session_with_h(&dir, "own.toml", 9.0, &grind_from("a"));
    let v = json(&[
        "grind",
        own.to_str().unwrap(),
        "--to-mm",
        "600",
        "--step-mm",
        "20",
        "--json",
    ]);
    // At the slices (the nose slices of the export are 20 mm apart) only the 0.5 mm chord
    // resampling of the measured crossing differs: below the 0.05 mm of a round trip.
    for t in v["totals"].as_array().unwrap() {
        assert!(t["max_removal"]["depth_mm"].as_f64().unwrap() < 0.05, "{t}");
        assert!(t["max_missing"]["depth_mm"].as_f64().unwrap() < 0.05, "{t}");
        assert_eq!(t["sections_missing"], 0, "{t}");
    }
    // A design 0.5 mm higher at section III than the measured crossing (h 9.5 against 9):
    // material is missing, about the 0.5 mm of the height difference (the B-spline between
    // the control sections moves a little more: 0.53 mm at 470 mm).
    let high = session_with_h(&dir, "high.toml", 9.5, &grind_from("a"));
    let v = json(&[
        "grind",
        high.to_str().unwrap(),
        "--to-mm",
        "600",
        "--step-mm",
        "20",
        "--json",
    ]);
    let n = nose_totals(&v);
    let deepest = n["max_missing"]["depth_mm"].as_f64().unwrap();
    assert!(deepest > 0.45 && deepest < 0.6, "{n}");
    // Little removal: the higher B-spline section dips by about 0.1 mm near the tip.
    assert!(
        n["max_removal"]["depth_mm"].as_f64().unwrap() < 0.25 * deepest,
        "{n}"
    );
    assert!(n["missing_volume_mm3"].as_f64().unwrap() > 100.0, "{n}");
}

#[test]
fn fit_removal_finds_the_measured_design_back() {
    // The measured crossing is the design with h = 10 mm; the session's design has h = 9 mm
    // (1 mm of nose height to remove at section III). The grinding-only fit must end within
    // 0.1 mm of h = 10 mm with less removal and no missing material beyond the tolerance.
    let (dir, s) = design_h9_against_h10("grind_fit");
    let saved = dir.join("fitted.toml");
    let v = json(&coarse(
        &s,
        &["--fit", "removal", "--save", saved.to_str().unwrap()],
    ));
    let start = nose_totals(&v)["removed_volume_mm3"].as_f64().unwrap();
    let fit = &v["fit"];
    assert_eq!(fit["feasible"], true, "{fit}");
    let h = fit["variables"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p[0] == "h_mm")
        .unwrap()[1]
        .as_f64()
        .unwrap();
    assert!((h - 10.0).abs() < 0.1, "h = {h}: {fit}");
    let after = nose_totals(fit);
    assert!(
        after["removed_volume_mm3"].as_f64().unwrap() < 0.2 * start,
        "{after} vs {start}"
    );
    assert!(
        after["max_missing"]["depth_mm"].as_f64().unwrap() <= 0.05 + 1e-9,
        "{after}"
    );
    // The saved session has the fitted design and still grinds from the measured crossing.
    let text = std::fs::read_to_string(&saved).unwrap();
    assert!(text.contains("grind_from"), "{text}");
    let v2 = json(&coarse(&saved, &[]));
    let again = nose_totals(&v2)["removed_volume_mm3"].as_f64().unwrap();
    let expect = after["removed_volume_mm3"].as_f64().unwrap();
    assert!(
        (again - expect).abs() <= 1e-3 * expect.max(1.0),
        "{again} vs {expect}"
    );
}

#[test]
fn files_are_written_and_complete() {
    let dir = temp_dir("grind_files");
    let (csv, svg) = (dir.join("p.csv"), dir.join("p.svg"));
    let v = json(&[
        "grind",
        "--measured",
        "profiles/measured/cross+wing.slcs",
        "--to-mm",
        "300",
        "--step-mm",
        "50",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert!(v["measured"][0]
        .as_str()
        .unwrap()
        .contains("z down in the files (detected)"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "x_mm,body,y_mm,z_design_mm,z_measured_mm,depth_mm"
    );
    let rows = lines.count();
    let points: usize = v["sections"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["bodies"].as_array().unwrap().len())
        .sum();
    assert!(rows > 100 * points, "{rows} rows for {points} bodies");
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(
        svg.starts_with("<svg") || svg.starts_with("<?xml"),
        "{}",
        &svg[..60]
    );
    assert!(svg.contains("<polygon") && svg.trim_end().ends_with("</svg>"));
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let dir = temp_dir("grind_bad");
    let csv = dir.join("never.csv");
    let c = csv.to_str().unwrap();
    bad_input(
        &["grind", "--csv", c],
        &["profiles.grind_from", "--measured"],
    );
    bad_input(
        &["grind", "--measured", "nope.slcs", "--csv", c],
        &["nope.slcs"],
    );
    let m = "profiles/measured/cross+wing.slcs";
    // A lateral grid coarser than the rail head's radii gives nonsense volumes: refused.
    bad_input(
        &["grind", "--measured", m, "--dy-mm", "1e300", "--csv", c],
        &["--dy-mm", "at most 2 mm"],
    );
    bad_input(
        &["grind", "--measured", m, "--step-mm", "0", "--csv", c],
        &["--step-mm"],
    );
    bad_input(
        &["grind", "--measured", m, "--dy-mm", "nan", "--csv", c],
        &["--dy-mm"],
    );
    bad_input(
        &["grind", "--measured", m, "--z-axis", "sideways"],
        &["--z-axis", "sideways"],
    );
    bad_input(
        &["grind", "--measured", m, "--unit", "furlong"],
        &["unit", "furlong"],
    );
    bad_input(
        &[
            "grind",
            "--measured",
            m,
            "--from-mm",
            "500",
            "--to-mm",
            "100",
        ],
        &["no sections"],
    );
    bad_usage(
        &["grind", "--unit", "mm"],
        &["required", "--measured <SET>"],
    );
    assert!(!csv.exists());
    let s = session_with_h(&dir, "s.toml", 9.0, "");
    bad_input(
        &[
            "grind",
            s.to_str().unwrap(),
            "--measured",
            m,
            "--fit",
            "removal",
            "--save",
            s.to_str().unwrap(),
        ],
        &["input session"],
    );
}

#[test]
fn the_fit_is_also_an_optimisation_problem() {
    // `optimise --problem grind-fit` (the workbench's `p` choice) builds the same fit from the
    // session's grind_from.
    let (_, s) = design_h9_against_h10("grind_problem");
    let (code, out, err) = frogbench(&["optimise", s.to_str().unwrap(), "--problem", "grind-fit"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("grind-fit-removal") && out.contains("(feasible)"),
        "{out}"
    );
    // Without a measured crossing the problem cannot be built: bad input.
    bad_input(
        &["optimise", "--problem", "grind-fit"],
        &["profiles.grind_from"],
    );
}
