//! Tests of the export writers: round trips through the project's readers (CSV, `.slcs`) and
//! this module's DXF reader, header fields, true scale of the SVG, rejected sections.

use super::dxf::{dxf_text, read_dxf};
use super::*;
use crate::design::reference_design;
use crate::geometry::{MeasuredCrossing, MeasuredSource};
use crate::grinding::{grinding_plan, GrindSettings};
use crate::profile_io::{read_profile, read_slcs, Placement, ReadOptions};
use std::sync::atomic::{AtomicU64, Ordering};

/// Round-trip tolerance of the brief: 1e-3 mm (the files carry 1e-6 mm).
const RT_TOL: f64 = 1e-6;

fn crossing(name: &str) -> Crossing {
    reference_design(name).unwrap().crossing().unwrap()
}

fn scratch(tag: &str) -> PathBuf {
    static N: AtomicU64 = AtomicU64::new(0);
    let d = std::env::temp_dir().join(format!(
        "frogbench-export-{}-{tag}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn header() -> Header {
    Header {
        design: "test design".into(),
        crossing_type: "fixed common crossing 1:15".into(),
        parameters: "B-spline h 8.5 mm".into(),
        reference: Some("ref_1in15_semi_ellipse".into()),
        reference_parameters: Some("semi-ellipse a1 8 mm".into()),
        date: "2024-02-29".into(),
        source: "parametric [crossing] named 'ref_1in15_bspline'".into(),
        session_file: Some("sessions/test.toml".into()),
    }
}

fn assert_same_points(a: &[[f64; 2]], b: &[[f64; 2]], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: point count");
    for (p, q) in a.iter().zip(b) {
        assert!(
            (p[0] - q[0]).abs() < RT_TOL && (p[1] - q[1]).abs() < RT_TOL,
            "{what}: {p:?} vs {q:?}"
        );
    }
}

#[test]
fn utc_dates_of_known_instants() {
    // Unix time of 1970-01-01, 2000-02-29 (leap day of a century leap year), 2023-11-14
    // 22:13:20 (1.7e9 s) and 1969-12-31 23:59:59 (-1 s).
    assert_eq!(utc_date(0), "1970-01-01");
    assert_eq!(utc_date(951_782_400), "2000-02-29");
    assert_eq!(utc_date(1_700_000_000), "2023-11-14");
    assert_eq!(utc_date(-1), "1969-12-31");
    assert_eq!(today_utc().len(), 10);
}

#[test]
fn default_sections_add_the_control_sections_after_tp() {
    // 54E1 1:15: control sections II, III, V, IV at 10, 20, 40, 70 alpha = 150, 300, 600,
    // 1050 mm (docs/geometry.md); I (TP) is left out; 300 and 600 are not repeated.
    let c = crossing("ref_1in15_bspline");
    let d = ExportDesign::parametric(&c);
    let s: Vec<f64> = default_sections(&d.control_sections)
        .iter()
        .map(|x| (x * 1e3).round())
        .collect();
    assert_eq!(s, [150.0, 300.0, 600.0, 900.0, 1050.0]);
    assert!(d.crossing_type.contains("1:15") && d.crossing_type.contains("B-spline"));
    let m = ExportDesign::measured("m", &c);
    assert_eq!(default_sections(&m.control_sections).len(), 3);
}

#[test]
fn bad_sections_are_rejected_with_the_reason() {
    let c = crossing("ref_1in15_bspline");
    let msg = |x: f64, wing: bool| templates(&c, &[x], wing).unwrap_err().to_string();
    // Before TP (in the throat, -630 mm .. 0) there is only the wing rail.
    let e = msg(-0.1, false);
    assert!(
        e.contains("x = -100 mm") && e.contains("no nose rail"),
        "{e}"
    );
    assert!(e.contains("wing rail") && e.contains("TP"), "{e}");
    // Beyond the end of the nose (1050 mm) and before the knuckle: outside the crossing.
    for x in [1.2, -0.8] {
        let e = msg(x, false);
        assert!(
            e.contains("outside the crossing") && e.contains("1050"),
            "{e}"
        );
    }
    assert!(matches!(
        sorted_sections(&[0.3, f64::NAN]),
        Err(ExportError::Options(_))
    ));
    // Within the crossing: nose, and with the wing option nose and wing, per section.
    let t = templates(&c, &[0.3, 0.6], true).unwrap();
    let kinds: Vec<BodyKind> = t.iter().map(|t| t.kind).collect();
    use BodyKind::{NoseRail, WingRail};
    assert_eq!(kinds, [NoseRail, WingRail, NoseRail, WingRail]);
    assert!(t[0].label().contains("nose rail, x = 300 mm"));
}

#[test]
fn csv_templates_read_back_with_the_header_fields() {
    let c = crossing("ref_1in15_bspline");
    let dir = scratch("csv");
    let t = templates(&c, &[0.3, 0.9], true).unwrap();
    let files = csv::write(&t, &header(), &dir.join("frog.csv")).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|f| f.path.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "frog_nose_x300.csv",
            "frog_wing_x300.csv",
            "frog_nose_x900.csv",
            "frog_wing_x900.csv"
        ]
    );
    let opts = ReadOptions {
        placement: Placement::AsInFile,
        ..ReadOptions::default()
    };
    for (f, t) in files.iter().zip(&t) {
        let text = std::fs::read_to_string(&f.path).unwrap();
        for field in [
            "# design: test design\n",
            "# crossing_type: fixed common crossing 1:15\n",
            "# date: 2024-02-29\n",
            "# datum: x from TP",
            "# reference_design: ref_1in15_semi_ellipse\n",
            "# frogbench_version: ",
            "# units: mm\n",
            "\ny_mm,z_mm\n",
        ] {
            assert!(
                text.contains(field),
                "{field} missing in {}",
                f.path.display()
            );
        }
        assert!(text.contains(&format!("# section_x_mm: {}\n", fmt_mm(t.x))));
        assert_eq!(f.points, t.profile.points().len());
        let back = read_profile(&f.path, &opts).unwrap();
        assert_same_points(back.points(), t.profile.points(), &names[0]);
        assert_eq!(back.breaks(), t.profile.breaks());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn dxf_parses_back_to_the_same_points_on_one_layer_per_section() {
    // The inclined 60E1 crossing: its profiles are not symmetric about any vertical line.
    let c = crossing("ref_1in12_60e1_bspline");
    let t = templates(&c, &[0.24, 0.6, 0.8125], true).unwrap();
    let text = dxf_text(&t, &[], &header());
    let d = read_dxf(&text).unwrap();
    assert_eq!(d.version, "AC1015");
    assert_eq!(d.insunits, Some(4), "millimetres");
    assert_eq!(
        d.sections,
        ["HEADER", "CLASSES", "TABLES", "BLOCKS", "ENTITIES", "OBJECTS"]
    );
    assert!(text.ends_with("  0\nEOF\n"));
    // One block per section, inserted side by side from left to right.
    let blocks: Vec<&str> = d.inserts.iter().map(|i| i.0.as_str()).collect();
    assert_eq!(blocks, ["SECTION_X240", "SECTION_X600", "SECTION_X812_5"]);
    assert!(d
        .inserts
        .windows(2)
        .all(|w| w[1].1[0] > w[0].1[0] && w[1].1[1] == 0.0));
    assert_eq!(d.inserts[0].1, [0.0, 0.0]);
    assert_eq!(d.polylines.len(), t.len());
    let layers: Vec<&str> = d.polylines.iter().map(|p| p.0.as_str()).collect();
    assert_eq!(
        layers,
        [
            "NOSE_X240",
            "WING_X240",
            "NOSE_X600",
            "WING_X600",
            "NOSE_X812_5",
            "WING_X812_5"
        ]
    );
    for l in layers.iter().chain(&["DATUM", "INFO"]) {
        assert!(
            d.layers.iter().any(|x| x == l),
            "layer {l} not in the table"
        );
    }
    for ((layer, pts), t) in d.polylines.iter().zip(&t) {
        let m: Vec<[f64; 2]> = pts.iter().map(|p| [p[0] * 1e-3, p[1] * 1e-3]).collect();
        assert_same_points(&m, t.profile.points(), layer);
        assert!(
            d.texts.iter().any(|(l, s)| l == layer && *s == t.label()),
            "no label on {layer}"
        );
    }
    let info: Vec<&str> = d
        .texts
        .iter()
        .filter(|(l, _)| l == "INFO")
        .map(|(_, s)| s.as_str())
        .collect();
    let all = info.join("\n");
    for field in [
        "test design",
        "crossing type: fixed common crossing 1:15",
        "date: 2024-02-29",
        "units: mm",
        "reference design: ref_1in15_semi_ellipse",
        "datum:",
        "frogbench",
    ] {
        assert!(all.contains(field), "{field} not in {all}");
    }
}

#[test]
fn dxf_reference_is_dashed_and_text_is_drawing_size() {
    let c = crossing("ref_1in15_bspline");
    let e = crossing("ref_1in15_semi_ellipse");
    let t = templates(&c, &[0.3, 0.6], false).unwrap();
    let r = reference_templates(&e, &[0.3, 0.6], false);
    let text = dxf_text(&t, &r, &header());
    let d = read_dxf(&text).unwrap();
    assert!(
        d.linetypes.iter().any(|l| l == "DASHED"),
        "{:?}",
        d.linetypes
    );
    for layer in ["REF_NOSE_X300", "REF_NOSE_X600"] {
        assert!(
            d.layer_linetypes
                .iter()
                .any(|(l, lt)| l == layer && lt == "DASHED"),
            "{layer}: {:?}",
            d.layer_linetypes
        );
        assert!(d.polylines.iter().any(|p| p.0 == layer));
    }
    // Every text height (group 40 after a TEXT's insertion point) is at least 2.5 mm.
    let lines: Vec<&str> = text.lines().collect();
    let mut heights = Vec::new();
    let mut in_text = false;
    for pair in lines.chunks(2) {
        match (pair[0].trim(), pair[1].trim()) {
            ("0", v) => in_text = v == "TEXT",
            ("40", v) if in_text => heights.push(v.parse::<f64>().unwrap()),
            _ => {}
        }
    }
    assert!(
        heights.len() > 10 && heights.iter().all(|&h| h >= 2.5),
        "{heights:?}"
    );
}

#[test]
fn dxf_reader_rejects_broken_files() {
    let c = crossing("ref_1in15_bspline");
    let good = dxf_text(&templates(&c, &[0.3], false).unwrap(), &[], &header());
    let no_eof = good.trim_end_matches("  0\nEOF\n");
    assert!(read_dxf(no_eof).unwrap_err().contains("EOF"));
    assert!(read_dxf(&good[..good.len() - 1].replace("\nEOF", ""))
        .unwrap_err()
        .contains("lines"));
    // The first vertex's X of the polyline made unreadable.
    let at = good.find("LWPOLYLINE").unwrap();
    let k = at + good[at..].find("\n 10\n").unwrap() + 5;
    let end = k + good[k..].find('\n').unwrap();
    let bad_num = format!("{}abc{}", &good[..k], &good[end..]);
    assert!(read_dxf(&bad_num)
        .unwrap_err()
        .contains("'abc' is not a number"));
    let stray = "  0\nSECTION\n  2\nENTITIES\n  0\nVERTEX\n 10\n1\n 20\n2\n  0\nENDSEC\n  0\nEOF\n";
    assert!(read_dxf(stray).unwrap_err().contains("VERTEX outside"));
    let open = "  0\nSECTION\n  2\nENTITIES\n  0\nPOLYLINE\n  8\nA\n  0\nENDSEC\n  0\nEOF\n";
    assert!(read_dxf(open).unwrap_err().contains("inside a POLYLINE"));
}

#[test]
fn svg_is_a_true_scale_drawing_with_the_reference_overlaid() {
    let c = crossing("ref_1in15_bspline");
    let e = crossing("ref_1in15_semi_ellipse");
    let xs = [0.3, 0.6, 0.9];
    let t = templates(&c, &xs, false).unwrap();
    let r = reference_templates(&e, &xs, false);
    assert_eq!(r.len(), 3);
    let pages = svg::svg_pages(&t, &r, &header());
    for p in &pages {
        assert!(p.starts_with("<svg") && p.trim_end().ends_with("</svg>"));
    }
    let s = pages.concat();
    // width="W mm" with a view box W * PX_PER_MM wide: 1 mm of drawing is 1 mm of rail.
    let attr = |name: &str| -> String {
        let i = s.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
        s[i..i + s[i..].find('"').unwrap()].to_string()
    };
    let w_mm: f64 = attr("width").trim_end_matches("mm").parse().unwrap();
    let vb: Vec<f64> = attr("viewBox")
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        (vb[2] / w_mm - svg::PX_PER_MM).abs() < 1e-3,
        "{w_mm} {vb:?}"
    );
    // Per panel: 3 datum lines, the design's and the reference's nose.
    assert_eq!(s.matches("<polyline").count(), 3 * (3 + 2));
    assert_eq!(s.matches(r#"stroke-dasharray="6 3""#).count(), 3 + 1);
    for field in [
        "x = 300 mm from TP",
        "x = 900 mm from TP",
        "10 mm",
        "test design",
        "ref_1in15_semi_ellipse",
        "2024-02-29",
        "true scale",
        "y [mm]",
        "z [mm]",
    ] {
        assert!(s.contains(field), "{field}");
    }
}

#[test]
fn svg_pages_fit_a4_with_margins_and_drawing_size_text() {
    // The wing with the nose at five sections: more than one A4 page.
    let c = crossing("ref_1in15_bspline");
    let e = crossing("ref_1in15_semi_ellipse");
    let xs = [0.2, 0.3, 0.45, 0.6, 0.9];
    let t = templates(&c, &xs, true).unwrap();
    let r = reference_templates(&e, &xs, true);
    let pages = svg::svg_pages(&t, &r, &header());
    assert!(pages.len() > 1, "{} pages", pages.len());
    let number = |s: &str, at: usize| -> f64 {
        let end = s[at..].find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'));
        s[at..at + end.unwrap()].parse().unwrap()
    };
    for (k, p) in pages.iter().enumerate() {
        assert!(
            p.contains(r#"width="210.000mm" height="297.000mm""#),
            "page {k}"
        );
        assert!(p.contains(&format!("page {} of {}", k + 1, pages.len())));
        // Every text at least 2.5 mm high.
        for (at, _) in p.match_indices("font-size=\"") {
            let px = number(p, at + 11);
            assert!(px / svg::PX_PER_MM >= 2.5 - 1e-9, "page {k}: {px} px");
        }
        // Everything drawn inside the 10 mm margins: every path and polyline point.
        let (lo, hi) = (svg::MARGIN_MM, [200.0, 287.0]);
        for (at, _) in p.match_indices("points=\"") {
            let list = &p[at + 8..at + 8 + p[at + 8..].find('"').unwrap()];
            for xy in list.split_whitespace() {
                let (x, y) = xy.split_once(',').unwrap();
                let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
                let (x, y) = (x / svg::PX_PER_MM, y / svg::PX_PER_MM);
                assert!(x >= lo - 1e-6 && x <= hi[0] + 1e-6, "page {k}: x {x} mm");
                assert!(y >= lo - 1e-6 && y <= hi[1] + 1e-6, "page {k}: y {y} mm");
            }
        }
    }
    // Every section's nose and wing are drawn once, on some page.
    let all = pages.concat();
    for x in ["200", "300", "450", "600", "900"] {
        for rail in ["nose rail", "wing rail"] {
            let label = format!("x = {x} mm from TP: {rail}");
            assert_eq!(all.matches(&label).count(), 1, "{label}");
        }
    }
}
#[test]
fn slcs_export_reads_back_and_serves_as_a_measured_crossing() {
    let c = crossing("ref_1in15_bspline");
    let dir = scratch("slcs");
    let mut opts = ExportOptions::new(ExportFormat::Slcs, dir.join("frog.slcs"));
    opts.step = 0.025;
    let design = ExportDesign::parametric(&c);
    let r = export_design(&design, None, &opts).unwrap();
    let nose = read_slcs(dir.join("frog_nose.slcs"), &ReadOptions::default()).unwrap();
    let wing = read_slcs(dir.join("frog_wing.slcs"), &ReadOptions::default()).unwrap();
    // Nose from TP to the end of the nose (1050 mm) every 25 mm; the wing rail from the
    // knuckle (-630 mm) on.
    assert_eq!(nose.slices.len(), 43);
    assert!(nose.slices[0].x.abs() < 1e-12);
    assert!((nose.slices[42].x - 1.05).abs() < 1e-9);
    assert!((wing.slices[0].x + 0.63).abs() < 1e-9);
    assert!(r.files.iter().all(|f| f.path.exists()), "{:?}", r.files);
    assert_eq!(r.files.len(), nose.slices.len() + wing.slices.len() + 2);
    for (set, kind) in [(&nose, BodyKind::NoseRail), (&wing, BodyKind::WingRail)] {
        for s in &set.slices {
            let body = c
                .bodies_at(s.x)
                .into_iter()
                .find(|b| b.kind == kind)
                .unwrap();
            assert_same_points(s.profile.points(), body.profile.points(), &set.name);
        }
    }
    // Used as a measured crossing, the slices give back the design's nose top (at a slice)
    // and interpolate it between slices.
    let m = MeasuredCrossing::new(vec![
        MeasuredSource {
            kind: BodyKind::NoseRail,
            part_kinds: vec![],
            anchored: false,
            set: nose,
        },
        MeasuredSource {
            kind: BodyKind::WingRail,
            part_kinds: vec![],
            anchored: false,
            set: wing,
        },
    ])
    .unwrap();
    for x in [0.3, 0.6, 0.4125, 0.7625] {
        let (a, b) = (m.vdbwn(x).unwrap(), c.vdbwn(x).unwrap());
        assert!((a - b).abs() < 0.05e-3, "vdbwn at {x}: {a} vs {b}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn slice_positions_are_anchored_at_tp() {
    let v = slcs::slice_positions((-0.0305, 0.0502), 0.01).unwrap();
    let mm: Vec<f64> = v.iter().map(|x| (x * 1e4).round() / 10.0).collect();
    assert_eq!(mm, [-30.5, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.2]);
    assert!(slcs::slice_positions((0.0, 1.0), 1e-4).is_err());
    assert!(slcs::slice_positions((0.0, 1000.0), 1e-3).is_err());
}

#[test]
fn measured_crossing_templates_and_errors() {
    // The CONTACT testbank's artificial nose (slices from -100 to 100 mm): a nose before TP.
    let root = std::path::Path::new(crate::REPO_ROOT);
    let set = read_slcs(
        root.join("profiles/measured/cross_nose.slcs"),
        &ReadOptions::default(),
    )
    .unwrap();
    let m = MeasuredCrossing::new(vec![MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![],
        anchored: false,
        set,
    }])
    .unwrap();
    let d = ExportDesign::measured("cross_nose", &m);
    let dir = scratch("measured");
    let mut opts = ExportOptions::new(ExportFormat::Dxf, dir.join("m.dxf"));
    // Every default section (300, 600, 900 mm) lies outside its range: refused, naming them
    // and the range.
    let e = export_design(&d, None, &opts).unwrap_err().to_string();
    assert!(
        e.contains("300, 600, 900 mm") && e.contains("runs from -100 to 100 mm"),
        "{e}"
    );
    // A section asked for outside it is refused by name.
    opts.sections = vec![0.3];
    let e = export_design(&d, None, &opts).unwrap_err().to_string();
    assert!(
        e.contains("x = 300 mm") && e.contains("outside the crossing"),
        "{e}"
    );
    opts.sections = vec![-0.05, 0.05];
    let r = export_design(&d, None, &opts).unwrap();
    let back = read_dxf(&std::fs::read_to_string(dir.join("m.dxf")).unwrap()).unwrap();
    let layers: Vec<&str> = back.polylines.iter().map(|p| p.0.as_str()).collect();
    assert_eq!(layers, ["NOSE_XM50", "NOSE_X50"]);
    assert_eq!(r.templates.len(), 2);
    // It has no wing rail: asking for one is an error naming the section.
    opts.wing = true;
    let e = export_design(&d, None, &opts).unwrap_err().to_string();
    assert!(
        e.contains("x = -50 mm") && e.contains("no wing rail"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The grinding plan of a design against its own `.slcs` export read as a measured crossing: at
/// the slices the plan is zero to the resampling of the slices (0.5 mm chords, `measured::RESAMPLE_STEP`): the
/// chord sag is largest at the narrow tip near TP; the bound is the 0.05 mm of a round trip.
#[test]
fn a_design_against_its_own_slice_export_is_zero_at_the_slices() {
    let c = reference_design("ref_1in15_bspline")
        .unwrap()
        .crossing()
        .unwrap();
    let xs: Vec<f64> = (0..=12).map(|k| k as f64 * 0.05).collect();
    let m = slcs::as_measured(&c, &xs).unwrap();
    let s = GrindSettings {
        to: Some(0.6),
        step: 0.05,
        ..GrindSettings::default()
    };
    let plan = grinding_plan(&c, &m, &s).unwrap();
    let mut worst = (0.0f64, 0.0, BodyKind::NoseRail);
    for sec in &plan.sections {
        for b in &sec.bodies {
            let w = b.depth.iter().fold(0.0f64, |a, d| a.max(d.abs()));
            if w > worst.0 {
                worst = (w, sec.x, b.kind);
            }
        }
    }
    assert!(worst.0 < 0.05e-3, "{worst:?}");
    eprintln!("largest |depth| against the slice export: {worst:?}");
}

/// The design each current member of the CSV set `frog.csv` in `dir` holds, read as a
/// frogbench reader does (through the manifest), with the manifest's version.
fn csv_set_designs(dir: &std::path::Path) -> (u64, Vec<String>) {
    let m = crate::fileset::Manifest::read(&dir.join("frog.csv.set")).unwrap();
    let designs = m
        .members
        .iter()
        .map(|f| {
            let p = crate::fileset::member_to_read(&dir.join(f));
            let text = std::fs::read_to_string(&p).unwrap();
            let line = text.lines().find(|l| l.starts_with("# design: ")).unwrap();
            line["# design: ".len()..].to_string()
        })
        .collect();
    (m.version, designs)
}

#[test]
fn a_csv_template_export_is_switched_as_one_set_at_every_kill_and_removes_only_its_own_files() {
    let c = crossing("ref_1in15_bspline");
    let a = templates(&c, &[0.3, 0.9], true).unwrap();
    let b = templates(&c, &[0.3, 0.6], true).unwrap();
    let named = |d: &str| Header {
        design: d.into(),
        ..header()
    };
    let mut kills = 0;
    for k in 1.. {
        let dir = scratch("csv-set");
        let out = dir.join("frog.csv");
        csv::write(&a, &named("A"), &out).unwrap();
        // A CSV file of the user's under a template's name pattern: never removed.
        std::fs::write(dir.join("frog_nose_x999.csv"), "y_mm,z_mm\n0,0\n").unwrap();
        let mut plan = crate::fileset::Plan {
            stop_after: Some(k),
            ..Default::default()
        };
        match csv::write_planned(&b, &named("B"), &out, &mut plan) {
            Err(_) => {
                kills += 1;
                // Killed after step k: every member reads as one whole export.
                let (v, designs) = csv_set_designs(&dir);
                let want = if v == 1 { "A" } else { "B" };
                assert_eq!(designs.len(), 4, "kill after step {k}");
                assert!(
                    designs.iter().all(|d| d == want),
                    "kill after step {k}: {designs:?}"
                );
                // The killed export's lock, as a process that is gone leaves it.
                std::fs::write(dir.join("frog.csv.set.lock"), "pid 999999999 start 1\n").unwrap();
                // The next export completes the set and clears what the killed one left.
                csv::write(&b, &named("B"), &out).unwrap();
            }
            Ok(_) => {
                assert!(kills > 5, "only {kills} steps");
                break;
            }
        }
        let (_, designs) = csv_set_designs(&dir);
        assert!(designs.iter().all(|d| d == "B"), "{designs:?}");
        let mut left: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|f| f.ends_with(".csv"))
            .collect();
        left.sort();
        assert_eq!(
            left,
            [
                "frog_nose_x300.csv",
                "frog_nose_x600.csv",
                "frog_nose_x999.csv",
                "frog_wing_x300.csv",
                "frog_wing_x600.csv"
            ],
            "the x900 templates of export A removed, the user's file left (kill after {k})"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
