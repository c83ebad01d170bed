//! Tests of the readers on the sample files in `profiles/measured/` (copied from the CONTACT
//! testbank) and on junk, plus helpers shared by the readers' own tests.

use super::*;
use crate::profile::{rail, s1002, wheel};
use std::sync::atomic::{AtomicU64, Ordering};

/// A sample file in `profiles/measured/`.
pub(crate) fn measured(name: &str) -> PathBuf {
    Path::new(crate::REPO_ROOT)
        .join("profiles/measured")
        .join(name)
}

/// A fresh, empty folder under the system temp dir.
pub(crate) fn temp_dir(tag: &str) -> PathBuf {
    static N: AtomicU64 = AtomicU64::new(0);
    let d = std::env::temp_dir().join(format!(
        "frogbench-io-{}-{tag}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Asserts that `e` is about `file` (its path ends with it), at `line`, and that its message
/// names the file, the line and contains `reason`.
#[track_caller]
pub(crate) fn assert_err(e: &IoError, file: &str, line: Option<usize>, reason: &str) {
    let msg = e.to_string();
    assert!(
        e.path.ends_with(file),
        "path {:?} is not {file}: {msg}",
        e.path
    );
    assert!(msg.contains(file), "message does not name {file}: {msg}");
    assert_eq!(e.line, line, "line of: {msg}");
    if let Some(l) = line {
        assert!(msg.contains(&format!("line {l}")), "no line {l} in: {msg}");
    }
    assert!(msg.contains(reason), "reason '{reason}' not in: {msg}");
}

const SINGLE_FILES: [&str; 10] = [
    "MBench_S1002_v3.prw",
    "MBench_UIC60_v3.prr",
    "worn_high_mileage.prw",
    "avg_wheel.whl",
    "Car7216_0001r.whl",
    "Car7813_0001r.whl",
    "avg_HR.BAN",
    "avg_low2.ban",
    "cross_nose/nose_1.prr",
    "wing_rail/wing_21.prr",
];

fn read(name: &str) -> Profile {
    read_profile(measured(name), &ReadOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn mm(m: f64) -> f64 {
    m * 1e3
}

/// Distance from `p` to the segment `a`-`b`.
fn seg_dist(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dz) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dz * dz;
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dz) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dz)
}

#[test]
fn every_sample_file_reads() {
    let mut files: Vec<String> = SINGLE_FILES.iter().map(|s| s.to_string()).collect();
    for (set, stem) in [("cross_nose", "nose"), ("wing_rail", "wing")] {
        for k in 1..=21 {
            files.push(format!("{set}/{stem}_{k}.prr"));
        }
    }
    for f in &files {
        let p = read(f);
        let b = p.bbox();
        match p.kind() {
            ProfileKind::Rail => {
                assert!(b.z_max.abs() < 1e-12, "{f}: top at {}", b.z_max);
                let c = p.crossings_at_height(-rail::GAUGE_POINT_DEPTH);
                assert!(c[0].abs() < 1e-9, "{f}: gauge point at {}", c[0]);
            }
            ProfileKind::Wheel => {
                assert!(p.z_at(0.0).unwrap().abs() < 1e-12, "{f}");
                let tip = p
                    .points()
                    .iter()
                    .min_by(|a, b| a[1].total_cmp(&b[1]))
                    .unwrap();
                assert!(tip[0] < -0.04 && tip[1] < -0.02, "{f}: tip {tip:?}");
            }
        }
    }
    for set in ["cross_nose.slcs", "wing_rail.slcs"] {
        let s = read_slcs(measured(set), &ReadOptions::default()).unwrap();
        assert_eq!(s.slices.len(), 21, "{set}");
    }
}

#[test]
fn mbench_s1002_matches_the_analytic_profile() {
    // docs/reference/s1002.txt and profiles/wheels/NOTICE.md: the MBench point file lies on the DLR
    // polynomial within 1.6e-6 mm. At the file's points (after normalisation) we find 1.58e-6 mm.
    let p = read("MBench_S1002_v3.prw");
    assert_eq!(p.kind(), ProfileKind::Wheel);
    let at_points = p
        .points()
        .iter()
        .map(|q| (mm(q[1]) + s1002::f_s1002(mm(q[0])).0).abs())
        .fold(0.0, f64::max);
    assert!(at_points < 1e-5, "max |dz| at the points {at_points} mm");
    // Against the sampled analytic profile, both as splines, over the tread and flange from
    // 2 mm inside the flange back (y = -68 mm; nearer the back the flank slope exceeds 4 and
    // the two samplings differ by up to 0.03 mm) to the field end: 4.8e-4 mm, at the curvature
    // jump between sections D and E where neither spline has a break.
    let a = s1002::profile(0.1e-3).unwrap();
    let mut worst: f64 = 0.0;
    let mut y = -68.0e-3;
    while y < 59.9e-3 {
        worst = worst.max(mm((p.z_at(y).unwrap() - a.z_at(y).unwrap()).abs()));
        y += 0.05e-3;
    }
    assert!(worst < 1e-3, "max |dz| {worst} mm");
    let m = wheel::measures(&p).unwrap();
    // EN 13715 S1002: Sh 28, Sd 32.5, qR 10.8 mm (the analytic profile gives qR 10.79).
    assert!((mm(m.flange_height) - 28.0).abs() < 1e-3, "{m:?}");
    assert!((mm(m.flange_thickness) - 32.5).abs() < 0.01, "{m:?}");
    assert!((mm(m.qr) - 10.8).abs() < 0.05, "{m:?}");
}

#[test]
fn mbench_uic60_matches_60e1_canted_1_in_40() {
    // docs/reference/rails.txt: un-canted by atan(1/40), the MBench UIC60 points above z = -30 mm lie
    // on the 60E1 arc reconstruction with RMS 0.022 mm, max 0.039 mm (after a crown fit). We
    // place the file by its top and gauge point instead of fitting and compare with the 60E1
    // head canted 1:40 placed the same way: RMS 0.0225, max 0.0405 mm. Tolerance 0.05 mm.
    let r = read("MBench_UIC60_v3.prr");
    let head = rail::head("60E1")
        .unwrap()
        .track_profile(rail::inclination_one_in(40.0), 0.05e-3)
        .unwrap();
    let (mut worst, mut sum2, mut n) = (0.0f64, 0.0, 0);
    for q in r.points().iter().filter(|q| q[1] > -0.030) {
        let d = head
            .points()
            .windows(2)
            .map(|w| seg_dist(*q, w[0], w[1]))
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(mm(d));
        sum2 += mm(d).powi(2);
        n += 1;
    }
    let rms = (sum2 / n as f64).sqrt();
    assert!(n > 300, "{n} points above -30 mm");
    assert!(worst < 0.05, "max distance {worst} mm");
    assert!(rms < 0.03, "rms {rms} mm");
}

#[test]
fn measured_rails_have_the_gauge_face_on_the_small_y_side() {
    // avg_HR.BAN covers the crown and the gauge face only: after reading, that face (down to
    // 25 mm below the top) is at y < 0 and the field side ends near the top.
    let hr = read("avg_HR.BAN");
    let b = hr.bbox();
    let first = hr.points()[0];
    let last = hr.points()[hr.points().len() - 1];
    assert!(
        first[0] < 0.0 && first[1] < -0.024,
        "gauge face end {first:?}"
    );
    assert!(last[1] > -0.003 && mm(b.y_max) > 50.0, "field end {last:?}");
    // avg_low2.ban: the point "added to extend the gauge face" (its last row, X = 25.591 mm) is
    // now at the gauge-side end, and the head is about 76 mm wide at the gauge point height
    // (a worn low rail with a field-side lip).
    let low = read("avg_low2.ban");
    let p0 = low.points()[0];
    assert!(mm(p0[1]).round() == -34.0 && mm(p0[0]) < 0.0, "{p0:?}");
    let w = mm(low.width_at_height(-rail::GAUGE_POINT_DEPTH).unwrap());
    assert!((70.0..80.0).contains(&w), "width {w} mm");
    // Overriding the rule puts the crown-only field side at small y: no gauge point there.
    let opts = ReadOptions {
        mirror_y: Some(false),
        ..Default::default()
    };
    let e = read_profile(measured("avg_HR.BAN"), &opts).unwrap_err();
    assert_err(&e, "avg_HR.BAN", None, "no gauge point");
}

#[test]
fn measured_wheels_give_plausible_flange_measures() {
    // Computed here (mm): Sh, Sd, qR. The old-style headers of all three MiniProf wheels print the
    // same "32.58 37.11 14.71 (Sd/Sh/qR)": evidently a copied template, as the data's flange
    // heights (27.6-28.0 mm) are nowhere near 37.11. Only Car7216's Sd (33.06) is near 32.58.
    let cases = [
        ("avg_wheel.whl", 28.03, 30.14, 8.08),
        ("Car7216_0001r.whl", 27.72, 33.06, 11.69),
        ("Car7813_0001r.whl", 27.58, 29.52, 7.60),
        ("worn_high_mileage.prw", 35.36, 30.89, 7.88),
    ];
    for (f, sh, sd, qr) in cases {
        let p = read(f);
        let m = wheel::measures(&p).unwrap_or_else(|| panic!("{f}: no measures"));
        let got = [mm(m.flange_height), mm(m.flange_thickness), mm(m.qr)];
        for (g, want) in got.iter().zip([sh, sd, qr]) {
            assert!((g - want).abs() < 0.01, "{f}: {got:?}");
        }
        // Plausible for wheels in service (EN 15313 limits: Sh 26-36, Sd 22-33, qR >= 6.5 mm).
        assert!((26.0..=36.0).contains(&got[0]), "{f}: {got:?}");
        assert!((22.0..=34.0).contains(&got[1]), "{f}: {got:?}");
        assert!(got[2] >= 6.5, "{f}: {got:?}");
        if f.ends_with(".whl") {
            let text = std::fs::read_to_string(measured(f)).unwrap();
            assert_eq!(
                miniprof::header_measures(&text),
                Some([32.58, 37.11, 14.71]),
                "{f}"
            );
        }
    }
}

#[test]
fn wheel_lateral_reference_per_format() {
    // MiniProf and worn_high_mileage.prw are measured from the flange back (tip at +15 mm in
    // the file), MBench from the tape circle (tip at -55 mm): all end with the tip near -55 mm.
    for f in [
        "avg_wheel.whl",
        "worn_high_mileage.prw",
        "MBench_S1002_v3.prw",
    ] {
        let m = wheel::measures(&read(f)).unwrap();
        assert!((-58.0..-48.0).contains(&mm(m.flange_tip_y)), "{f}: {m:?}");
    }
    // Car7813 contains its back face; X = 0 (the MiniProf reference) becomes y = -70 mm.
    let p = read("Car7813_0001r.whl");
    assert!((mm(p.bbox().y_min) + 70.0).abs() < 0.1);
}

#[test]
fn small_fold_backs_of_measured_wheels_are_dropped() {
    // Car7216_0001r.whl lines 223-224 run back 0.6 mm in y at the flange tip.
    let text = std::fs::read_to_string(measured("Car7216_0001r.whl")).unwrap();
    let rows = text
        .lines()
        .skip(10)
        .filter(|l| !l.trim().is_empty())
        .count();
    let p = read("Car7216_0001r.whl");
    assert_eq!(p.points().len(), rows - 2);
    // A larger fold is rejected with its line.
    let bent: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == 300 {
                "20.0 14.0\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let e = parse_profile(&bent, "bent.whl", None, &ReadOptions::default()).unwrap_err();
    assert_err(
        &e,
        "bent.whl",
        Some(300),
        "not single-valued over the tread",
    );
}

#[test]
fn read_profile_dispatches_on_extension_and_content() {
    let text = std::fs::read_to_string(measured("MBench_UIC60_v3.prr")).unwrap();
    // SIMPACK content in a .txt file is still SIMPACK (z down, mm).
    let opts = ReadOptions {
        kind: Some(ProfileKind::Rail),
        ..Default::default()
    };
    let p = parse_profile(&text, "uic60.txt", None, &opts).unwrap();
    assert_eq!(p.points(), read("MBench_UIC60_v3.prr").points());
    assert_eq!(ProfileFormat::sniff(&text), Some(ProfileFormat::Simpack));
    let whl = std::fs::read_to_string(measured("avg_wheel.whl")).unwrap();
    assert_eq!(ProfileFormat::sniff(&whl), Some(ProfileFormat::MiniProf));
    let ban = std::fs::read_to_string(measured("avg_low2.ban")).unwrap();
    assert_eq!(ProfileFormat::sniff(&ban), Some(ProfileFormat::MiniProf));
    let e = parse_profile("0 0\n1 1\n2 0\n", "x.prof", None, &opts).unwrap_err();
    assert_err(&e, "x.prof", None, "unknown format");
    let e = parse_profile("", "cross.slcs", None, &opts).unwrap_err();
    assert_err(&e, "cross.slcs", None, "read_slcs");
    let e = parse_profile("0 0\n10 1\n20 0\n", "x.csv", None, &ReadOptions::default()).unwrap_err();
    assert_err(&e, "x.csv", None, "cannot tell a wheel from a rail");
}

#[test]
fn upside_down_files_are_caught() {
    let opts = ReadOptions {
        flip_z: Some(false),
        ..Default::default()
    };
    let e = read_profile(measured("MBench_UIC60_v3.prr"), &opts).unwrap_err();
    assert_err(&e, "MBench_UIC60_v3.prr", None, "upside down");
    let e = read_profile(measured("MBench_S1002_v3.prw"), &opts).unwrap_err();
    assert_err(&e, "MBench_S1002_v3.prw", None, "no flange below the tread");
}

#[test]
fn placement_as_in_file_keeps_the_origin() {
    let opts = ReadOptions {
        placement: Placement::AsInFile,
        ..Default::default()
    };
    let p = read_profile(measured("cross_nose/nose_1.prr"), &opts).unwrap();
    // SIMPACK z down: the nose top at z = 10 mm in the file is 10 mm below the origin.
    assert!((mm(p.bbox().z_max) + 10.0).abs() < 1e-9);
    assert!((mm(p.points()[0][0]) + 5.133484).abs() < 1e-9);
}

#[test]
fn kink_detection_splits_measured_profiles() {
    let opts = ReadOptions {
        kink_angle: Some(10f64.to_radians()),
        ..Default::default()
    };
    let p = read_profile(measured("cross_nose/nose_1.prr"), &ReadOptions::default()).unwrap();
    assert!(p.breaks().is_empty());
    // nose_1.prr is built of lines and arcs at 0.2 mm steps: no turn above 10 degrees.
    let q = read_profile(measured("cross_nose/nose_1.prr"), &opts).unwrap();
    assert!(q.breaks().is_empty());
    let roof = "# kind: rail\n-20 -20\n-10 -10\n0 0\n10 -10\n20 -20\n";
    let r = parse_profile(roof, "roof.csv", None, &opts).unwrap();
    assert_eq!(r.breaks(), &[2]);
}

#[test]
fn empty_binary_and_junk_inputs_give_errors() {
    let opts = ReadOptions::default();
    for name in ["e.csv", "e.whl", "e.ban", "e.prr", "e.prw", "e.dat"] {
        let e = parse_profile("", name, None, &opts).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
    let dir = temp_dir("junk");
    let bin = dir.join("junk.prw");
    std::fs::write(&bin, [0u8, 159, 146, 150, 1, 2, 3, 10, 0]).unwrap();
    let e = read_profile(&bin, &opts).unwrap_err();
    assert_err(&e, "junk.prw", None, "binary data");
    let e = read_profile(dir.join("missing.csv"), &opts).unwrap_err();
    assert_err(&e, "missing.csv", None, "I/O error");
    let _ = std::fs::remove_dir_all(&dir);
    // Lines made only of separators among the points, and a huge NSLC.
    let rail = ReadOptions {
        kind: Some(ProfileKind::Rail),
        ..Default::default()
    };
    for (text, name, line) in [
        ("0 0\n10 1\n,\n20 0\n", "s.csv", 3),
        ("0;0\n10;1\n;;\n20;0\n", "s.csv", 3),
        ("ColumnDef=X,Y\n0 0\n10 1\n,,\n20 0\n", "s.ban", 4),
    ] {
        let e = parse_profile(text, name, None, &rail).unwrap_err();
        assert_err(&e, name, Some(line), "unreadable number");
    }
    let e = slcs::parse_slcs("0 1\n999999999\n0\n1\n", Path::new("big.slcs"), &opts).unwrap_err();
    assert_err(&e, "big.slcs", Some(2), "a slice set holds at most 10000");
    // Pseudo-random text made of digits, signs, separators and keywords: never a panic.
    let alphabet: Vec<&str> = vec![
        "0",
        "1",
        "7",
        "-",
        ".",
        "e",
        " ",
        "\t",
        ",",
        ";",
        "\n",
        "\n",
        "nan",
        "#",
        "!",
        "=",
        "'",
        "\"",
        "point.begin",
        "point.end",
        "header.begin",
        "type = 1",
        "MINIPROF",
        "ColumnDef=X,Y",
        "units.len.f = 1000",
        "[m]",
        "y_mm",
        "E+03",
        "(Sd/Sh/qR)",
    ];
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for case in 0..400 {
        let mut s = String::new();
        for _ in 0..(case % 60) * 8 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            s.push_str(alphabet[usize::try_from(state % alphabet.len() as u64).unwrap_or(0)]);
        }
        for name in ["j.csv", "j.whl", "j.prr", "j.txt"] {
            let _ = parse_profile(&s, name, None, &opts);
        }
        let _ = slcs::parse_slcs(&s, Path::new("/nonexistent-frogbench-dir/j.slcs"), &opts);
    }
}

#[test]
fn truncated_sample_files_never_panic() {
    let opts = ReadOptions::default();
    for f in SINGLE_FILES {
        let text = std::fs::read_to_string(measured(f)).unwrap();
        let mut cut = 0;
        while cut < text.len() {
            if text.is_char_boundary(cut) {
                let r = parse_profile(&text[..cut], f, None, &opts);
                if let Err(e) = r {
                    assert!(e.to_string().contains(f), "{e}");
                }
            }
            cut += 97;
        }
    }
    for f in ["cross_nose.slcs", "wing_rail.slcs"] {
        let path = measured(f);
        let text = std::fs::read_to_string(&path).unwrap();
        for cut in (0..text.len()).step_by(17) {
            if let Err(e) = slcs::parse_slcs(&text[..cut], &path, &opts) {
                assert!(e.to_string().contains(f), "{e}");
            }
        }
    }
}
