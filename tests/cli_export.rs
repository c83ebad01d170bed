//! CLI tests of `frogbench export`: every format on the default session, the written files
//! read back by the project's readers, and bad input rejected with exit 2.

mod common;
use common::{bad_input, bad_usage, frogbench, json, measured_session, temp_dir};
use frogbench_study::export::dxf::read_dxf;
use frogbench_study::profile_io::{read_profile, Placement, ReadOptions};

fn s(p: &std::path::Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn csv_writes_one_file_per_section_at_the_default_and_control_sections() {
    let d = temp_dir("export-csv");
    let out = d.join("frog.csv");
    let v = json(&[
        "export",
        "--format",
        "csv",
        "--out",
        s(&out),
        "--date",
        "2024-01-31",
        "--json",
    ]);
    // Default session: 54E1 1:15 B-spline; 300, 600, 900 mm and the control sections
    // II 150, III 300, V 600, IV 1050 mm.
    let secs: Vec<f64> = v["sections_mm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(secs, [150.0, 300.0, 600.0, 900.0, 1050.0]);
    let files = v["files"].as_array().unwrap();
    assert_eq!(files.len(), 5);
    let opts = ReadOptions {
        placement: Placement::AsInFile,
        ..ReadOptions::default()
    };
    for (f, x) in files.iter().zip(&secs) {
        let path = std::path::PathBuf::from(f["path"].as_str().unwrap());
        assert_eq!(path, d.join(format!("frog_nose_x{x}.csv")));
        assert_eq!(f["rail"], "nose_rail");
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains("# date: 2024-01-31\n") && text.contains("# units: mm\n"));
        let p = read_profile(&path, &opts).unwrap();
        assert_eq!(p.points().len() as u64, f["points"].as_u64().unwrap());
    }
    // Section III (300 mm): nose top h = 9 mm above the gauge line, i.e. z = -5 mm
    // (Paper E 4; the same value `geometry --at 300` reports).
    let p = read_profile(d.join("frog_nose_x300.csv"), &opts).unwrap();
    assert!(
        (p.bbox().z_max * 1e3 + 5.0).abs() < 1e-3,
        "{}",
        p.bbox().z_max
    );
}

#[test]
fn dxf_and_svg_hold_all_sections_in_one_file() {
    let d = temp_dir("export-dxf");
    let dxf = d.join("frog.dxf");
    let v = json(&[
        "export",
        "--format",
        "dxf",
        "--out",
        s(&dxf),
        "--sections",
        "300,600",
        "--wing",
        "--json",
    ]);
    assert_eq!(v["files"].as_array().unwrap().len(), 1);
    assert_eq!(v["templates"].as_array().unwrap().len(), 4);
    let back = read_dxf(&std::fs::read_to_string(&dxf).unwrap()).unwrap();
    let layers: Vec<&str> = back.polylines.iter().map(|p| p.0.as_str()).collect();
    assert_eq!(layers, ["NOSE_X300", "WING_X300", "NOSE_X600", "WING_X600"]);
    let total: usize = back.polylines.iter().map(|p| p.1.len()).sum();
    assert_eq!(total as u64, v["files"][0]["points"].as_u64().unwrap());

    let svg = d.join("frog.svg");
    let v = json(&[
        "export",
        "--format",
        "svg",
        "--out",
        s(&svg),
        "--sections",
        "300,600,900",
        "--reference",
        "ref_1in15_semi_ellipse",
        "--json",
    ]);
    assert_eq!(v["reference"], "ref_1in15_semi_ellipse");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("ref_1in15_semi_ellipse") && text.contains("x = 900 mm from TP"));
    // The text report names the file.
    let (code, out, _) = frogbench(&["export", "--format", "svg", "--out", s(&svg)]);
    assert_eq!(code, 0);
    assert!(
        out.contains("frog.svg") && out.contains("sections (mm from TP)"),
        "{out}"
    );
    // The five default sections do not fit one A4 page: page 1 is the --out file, page 2
    // beside it; each an A4 sheet.
    assert!(out.contains("frog_page2.svg"), "{out}");
    for page in [svg.clone(), d.join("frog_page2.svg")] {
        let text = std::fs::read_to_string(&page).unwrap();
        assert!(
            text.contains(r#"width="210.000mm" height="297.000mm""#),
            "{}",
            page.display()
        );
    }
}

#[test]
fn slcs_export_is_usable_as_the_measured_crossing_of_a_session() {
    let d = temp_dir("export-slcs");
    let out = d.join("frog.slcs");
    let v = json(&[
        "export",
        "--format",
        "slcs",
        "--out",
        s(&out),
        "--step-mm",
        "50",
        "--json",
    ]);
    let files = v["files"].as_array().unwrap();
    let slcs: Vec<&str> = files
        .iter()
        .map(|f| f["path"].as_str().unwrap())
        .filter(|p| p.ends_with(".slcs"))
        .collect();
    assert_eq!(slcs.len(), 2);
    assert!(files
        .iter()
        .all(|f| std::path::Path::new(f["path"].as_str().unwrap()).exists()));
    // A session using the two slice sets as its crossing: the nose top at section III is
    // the parametric design's (-5 mm), the flangeway 42 mm (cli_geometry's values).
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "rail = { library = \"54E1\" }",
        &format!(
            "rail = {{ library = \"54E1\" }}\nmeasured_crossing = [\
             {{ path = \"{}\", body = \"nose_rail\" }}, {{ path = \"{}\", body = \"wing_rail\" }}]",
            d.join("frog_nose.slcs").display(),
            d.join("frog_wing.slcs").display()
        ),
        1,
    );
    let session = d.join("m.toml");
    std::fs::write(&session, text).unwrap();
    let g = json(&["geometry", s(&session), "--at", "300", "--json"]);
    assert!(
        (g["nose_top_mm"].as_f64().unwrap() + 5.0).abs() < 1e-3,
        "{g}"
    );
    assert!(
        (g["flangeway_mm"].as_f64().unwrap() - 42.0).abs() < 0.05,
        "{g}"
    );
    // The measured session exports templates too (no control sections: 300, 600, 900 mm).
    let v = json(&[
        "export",
        s(&session),
        "--format",
        "csv",
        "--out",
        s(&d.join("m.csv")),
        "--json",
    ]);
    assert_eq!(v["files"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_input_exits_2_with_the_reason() {
    let d = temp_dir("export-bad");
    let out = d.join("t.csv");
    let o = s(&out);
    let named = |ext: &str| d.join(format!("t.{ext}")).display().to_string();
    let (dxf, svg, slcs) = (named("dxf"), named("svg"), named("slcs"));
    bad_input(
        &[
            "export",
            "--format",
            "csv",
            "--out",
            o,
            "--sections",
            "-100",
        ],
        &["x = -100 mm", "no nose rail", "TP"],
    );
    bad_input(
        &[
            "export",
            "--format",
            "dxf",
            "--out",
            &dxf,
            "--sections",
            "300,2000",
        ],
        &["x = 2000 mm", "outside the crossing", "1050"],
    );
    bad_input(
        &["export", "--format", "csv", "--out", o, "--step-mm", "5"],
        &["--step-mm", "slcs"],
    );
    bad_input(
        &[
            "export",
            "--format",
            "slcs",
            "--out",
            &slcs,
            "--sections",
            "300",
        ],
        &["--sections", "slcs"],
    );
    bad_input(
        &[
            "export",
            "--format",
            "slcs",
            "--out",
            &slcs,
            "--step-mm",
            "0.1",
        ],
        &["step", "at least 1 mm"],
    );
    bad_input(
        &[
            "export",
            "--format",
            "svg",
            "--out",
            &svg,
            "--reference",
            "nosuch",
        ],
        &["--reference", "nosuch"],
    );
    bad_input(
        &[
            "export",
            "--format",
            "csv",
            "--out",
            o,
            "--date",
            "31.1.2024",
        ],
        &["--date", "YYYY-MM-DD"],
    );
    bad_usage(&["export", "--format", "pdf", "--out", o], &["pdf"]);
    bad_usage(
        &[
            "export",
            "--format",
            "csv",
            "--out",
            o,
            "--sections",
            "300,abc",
        ],
        &["abc"],
    );
    // A folder of --out that cannot be made: a file stands where it should be.
    let blocker = temp_dir("export-bad-blocker").join("plain");
    std::fs::write(&blocker, "x").unwrap();
    bad_input(
        &["export", "--out", s(&blocker.join("t.dxf"))],
        &["cannot create the folder", "plain"],
    );
    bad_input(
        &["export", "--format", "csv", "--out", s(&d)],
        &["is a folder", "frog.csv"],
    );
    // Nothing was written by the failed runs.
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
}

#[test]
fn a_short_measured_crossing_exports_the_default_sections_that_lie_on_it() {
    // The testbank's cross+wing.slcs runs from 0 to 600 mm: the default 900 mm is left out,
    // 300 and 600 mm are written; sections asked for outside it are still refused.
    let d = temp_dir("export-short");
    let root = env!("CARGO_MANIFEST_DIR");
    let session = measured_session(
        &d,
        &format!(
            "{{ path = \"{root}/profiles/measured/cross+wing.slcs\", datum = \"gauge_point\" }}"
        ),
    );
    let out = d.join("t.csv");
    let v = json(&[
        "export",
        s(&session),
        "--format",
        "csv",
        "--out",
        s(&out),
        "--json",
    ]);
    let xs: Vec<f64> = v["sections_mm"]
        .as_array()
        .unwrap_or_else(|| panic!("{v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(xs.iter().all(|&x| x <= 600.0 + 1e-6), "{xs:?}");
    assert!(xs.contains(&300.0) && !xs.contains(&900.0), "{xs:?}");
    bad_input(
        &[
            "export",
            s(&session),
            "--format",
            "csv",
            "--out",
            s(&out),
            "--sections",
            "900",
        ],
        &["900", "outside the crossing"],
    );
}

#[test]
fn an_slcs_export_to_a_bare_file_name_keeps_its_slices_and_replaces_the_previous_set() {
    // Written from inside the output folder (`--out frog.slcs`): the folder just written
    // must not be taken for an earlier version, and a second export replaces the first.
    let d = temp_dir("export-slcs-bare");
    let run = || {
        let args = ["export", "--format", "slcs", "--out", "frog.slcs"];
        let (code, _, err) =
            common::frogbench_in(&d, &[&args[..], &["--step-mm", "50", "--wing"]].concat());
        assert_eq!(code, 0, "{err}");
    };
    let folders = || {
        let mut v: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .flatten()
            .filter(|e| e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    run();
    assert_eq!(folders(), ["frog.set.v1"]);
    run();
    assert_eq!(folders(), ["frog.set.v2"]);
    assert!(d.join("frog.set").is_file() && !d.join("frog.set.lock").exists());
    for set in ["frog_nose.slcs", "frog_wing.slcs"] {
        let p = d.join(set);
        frogbench_study::profile_io::read_slcs(&p, &ReadOptions::default())
            .unwrap_or_else(|e| panic!("{set} does not load: {e}"));
    }
}

#[test]
fn the_format_follows_the_extension_of_out_and_missing_folders_are_made() {
    let d = temp_dir("export-infer");
    for (ext, format) in [("dxf", "dxf"), ("SVG", "svg"), ("csv", "csv")] {
        let out = d.join(format!("new/{ext}/frog.{ext}"));
        let v = json(&["export", "--out", s(&out), "--sections", "300", "--json"]);
        assert_eq!(v["format"], format, "{v}");
        let files = v["files"].as_array().unwrap();
        assert!(!files.is_empty(), "{v}");
        for f in files {
            let p = std::path::Path::new(f["path"].as_str().unwrap());
            assert!(p.is_file(), "{}", p.display());
            assert_eq!(p.parent(), out.parent(), "{}", p.display());
        }
        // No temporary file of the atomic writes is left beside them.
        let left: Vec<_> = std::fs::read_dir(out.parent().unwrap())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp"))
            .collect();
        assert!(left.is_empty(), "{left:?}");
    }
    let dxf = std::fs::read_to_string(d.join("new/dxf/frog.dxf")).unwrap();
    assert!(read_dxf(&dxf).is_ok());
}

#[test]
fn an_out_without_a_known_extension_needs_format_and_a_contradiction_is_refused() {
    let d = temp_dir("export-infer-bad");
    for name in ["frog", "frog.pdf", "frog.dxf.bak"] {
        bad_input(
            &["export", "--out", s(&d.join(name))],
            &[
                name,
                "cannot tell the format",
                ".csv, .dxf, .svg, .slcs",
                "--format",
            ],
        );
    }
    bad_input(
        &["export", "--format", "svg", "--out", s(&d.join("frog.dxf"))],
        &["--format svg contradicts", "frog.dxf", ".svg"],
    );
    // An extension that names no format is the user's choice once --format says which.
    let v = json(&[
        "export",
        "--format",
        "svg",
        "--out",
        s(&d.join("frog.drawing")),
        "--json",
    ]);
    assert_eq!(v["format"], "svg");
    assert!(d.join("frog.drawing").is_file());
    // Its two A4 pages keep the extension given.
    assert!(d.join("frog_page2.drawing").is_file());
    // The refused runs wrote nothing, and made no folder: only the pages are there, with
    // the manifest and the version folder of their file set (docs/export.md, "SVG pages as
    // one set").
    let pages = v["files"].as_array().unwrap().len();
    assert_eq!(pages, 2, "{v}");
    let mut names: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "frog.drawing",
            "frog.drawing.set",
            "frog.drawing.set.v1",
            "frog_page2.drawing"
        ]
    );
}

#[test]
fn an_slcs_step_too_coarse_to_read_back_is_refused_and_a_fine_one_reads_back() {
    // 100 mm puts the nose tip's slice (6 mm high) beside one 18 mm high: the measured reader
    // would take it for another body, so the export refuses it (exit 2) and keeps the set.
    let d = temp_dir("export-slcs-coarse");
    let run = |step: &str| {
        let args = ["export", "--format", "slcs", "--out", "frog.slcs", "--wing"];
        common::frogbench_in(&d, &[&args[..], &["--step-mm", step]].concat())
    };
    let (code, _, err) = run("75");
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = run("100");
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    assert!(
        err.contains("would not read back") && err.contains("smaller"),
        "{err}"
    );
    // The 75 mm set is still there and reads back as a session's measured crossing.
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "rail = { library = \"54E1\" }",
        "rail = { library = \"54E1\" }\nmeasured_crossing = [\
         { path = \"frog_nose.slcs\", body = \"nose_rail\" }, \
         { path = \"frog_wing.slcs\", body = \"wing_rail\" }]",
        1,
    );
    std::fs::write(d.join("m.toml"), text).unwrap();
    let (code, out, err) =
        common::frogbench_in(&d, &["geometry", "m.toml", "--at", "300", "--json"]);
    assert_eq!(code, 0, "{err}");
    let g: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        (g["nose_top_mm"].as_f64().unwrap() + 5.0).abs() < 1e-3,
        "{g}"
    );
}
