//! Tests of the `.slcs` reader and writer on the sample sets and on scratch sets.

use super::super::tests::{assert_err, measured, temp_dir};
use super::*;
use std::path::PathBuf;

fn read(name: &str) -> SliceSet {
    read_slcs(measured(name), &ReadOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn cross_nose_sample() {
    let s = read("cross_nose.slcs");
    assert_eq!(s.name, "cross_nose");
    assert_eq!(s.slices.len(), 21);
    assert_eq!(s.interpolation, SliceInterpolation::Interpolate);
    assert!(s.kinks.is_empty() && s.accelerations.is_empty());
    for (k, sl) in s.slices.iter().enumerate() {
        assert!((sl.x - (-0.1 + 0.01 * k as f64)).abs() < 1e-12, "{}", sl.x);
        assert_eq!(sl.features.len(), 5);
    }
    let f = &s.slices[0].features;
    for (a, b) in f.iter().zip([0.0, 33.0541, 50.9076, 87.0158, 299.0]) {
        assert!((a - b * 1e-3).abs() < 1e-12);
    }
    // The nose rises 1:10 from 10 mm below to 10 mm above the file's origin: the slices keep
    // it (SIMPACK z down, negated).
    assert!((s.slices[0].profile.bbox().z_max + 0.010).abs() < 1e-9);
    assert!((s.slices[20].profile.bbox().z_max - 0.010).abs() < 1e-9);
    // Features 2-4 are the chord lengths (from the first point, in file order) of the 45
    // degree points of the R5 arcs between the nose flanks and its top and foot: the curve
    // runs at slope +-1 there.
    let p = s.slices[0].profile.points();
    let mut acc = vec![0.0];
    for w in p.windows(2) {
        acc.push(acc[acc.len() - 1] + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    for &feature in &f[1..4] {
        let i = (1..p.len() - 1)
            .min_by(|&a, &b| {
                (acc[a] - feature)
                    .abs()
                    .total_cmp(&(acc[b] - feature).abs())
            })
            .unwrap();
        assert!((acc[i] - feature).abs() < 0.1e-3, "{feature}");
        let slope = (p[i + 1][1] - p[i - 1][1]) / (p[i + 1][0] - p[i - 1][0]);
        assert!(
            (slope.abs() - 1.0).abs() < 0.05,
            "slope {slope} at {feature}"
        );
    }
}

#[test]
fn wing_rail_sample() {
    let s = read("wing_rail.slcs");
    assert_eq!(s.slices.len(), 21);
    assert!((s.slices[20].x - 0.2).abs() < 1e-12);
    // Feature 2 moves by 1 mm of chord length per slice as the wing rail shifts sideways.
    for (k, sl) in s.slices.iter().enumerate() {
        assert!((sl.features[1] - (3.9267 + k as f64) * 1e-3).abs() < 1e-12);
    }
}

#[test]
fn write_and_read_back() {
    let mut set = read("cross_nose.slcs");
    set.kinks = vec![2];
    set.accelerations = vec![1, 3];
    set.interpolation = SliceInterpolation::Approximate;
    let dir = temp_dir("slcs-rt");
    let path = dir.join("rt.slcs");
    write_slcs(&set, &path).unwrap();
    assert!(dir.join("rt.set.v1/rt/slice_001.txt").is_file());
    assert!(dir.join("rt.set.v1/rt/slice_021.txt").is_file());
    let back = read_slcs(&path, &ReadOptions::default()).unwrap();
    assert_eq!(back.name, "rt");
    assert_eq!(back.interpolation, set.interpolation);
    assert_eq!(back.kinks, set.kinks);
    assert_eq!(back.accelerations, set.accelerations);
    assert_eq!(back.slices.len(), set.slices.len());
    for (a, b) in back.slices.iter().zip(&set.slices) {
        assert!((a.x - b.x).abs() < 1e-12);
        assert_eq!(a.features.len(), b.features.len());
        for (f, g) in a.features.iter().zip(&b.features) {
            assert!((f - g).abs() < 1e-9);
        }
        assert_eq!(a.profile.points().len(), b.profile.points().len());
        for (p, q) in a.profile.points().iter().zip(b.profile.points()) {
            assert!((p[0] - q[0]).abs() < 1e-9 && (p[1] - q[1]).abs() < 1e-9);
        }
    }
    // Writing again over the same files works (atomic replacement).
    write_slcs(&back, &path).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

/// Writes two plain slice files and returns the folder.
fn scratch(tag: &str) -> PathBuf {
    let dir = temp_dir(tag);
    std::fs::create_dir_all(dir.join("sl")).unwrap();
    for (k, dz) in [(1, 0.0), (2, 1.0), (3, 2.0)] {
        let text = format!(
            "# kind: rail\n-20 {}\n-10 {}\n0 {}\n10 {}\n20 {}\n",
            -6.0 + dz,
            -1.5 + dz,
            dz,
            -1.5 + dz,
            -6.0 + dz
        );
        std::fs::write(dir.join(format!("sl/s{k}.txt")), text).unwrap();
    }
    dir
}

fn slcs_text(nslc: usize, nfeat: usize, intpol: usize, body: &str) -> String {
    format!("% test\n 0.0 1.0  U_OFFSET, U_SCALE\n {nslc}  NSLC\n {nfeat} 0 0\n {intpol}\n{body}")
}

fn try_read(dir: &Path, text: &str) -> Result<SliceSet, IoError> {
    let path = dir.join("t.slcs");
    std::fs::write(&path, text).unwrap();
    read_slcs(&path, &ReadOptions::default())
}

#[test]
fn missing_slice_file() {
    let dir = scratch("slcs-missing");
    let text = slcs_text(2, 0, 1, " 0 'sl/s1.txt'\n 10 'sl/nope.txt'\n");
    let e = try_read(&dir, &text).unwrap_err();
    assert_err(&e, "t.slcs", Some(7), "slice file");
    let msg = e.to_string();
    assert!(
        msg.contains("nope.txt") && msg.contains("I/O error"),
        "{msg}"
    );
    // A broken slice file names both files and the slice file's line.
    std::fs::write(dir.join("sl/bad.txt"), "# kind: rail\n0 0\n1 x\n2 0\n").unwrap();
    let text = slcs_text(2, 0, 1, " 0 'sl/s1.txt'\n 10 'sl/bad.txt'\n");
    let e = try_read(&dir, &text).unwrap_err();
    assert_err(
        &e,
        "t.slcs",
        Some(7),
        "bad.txt, line 3: unreadable number: the file does not read as a profile",
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn non_increasing_positions() {
    let dir = scratch("slcs-order");
    let text = slcs_text(
        3,
        0,
        1,
        " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n 10 'sl/s3.txt'\n",
    );
    let e = try_read(&dir, &text).unwrap_err();
    assert_err(&e, "t.slcs", Some(8), "slice positions must increase");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn wrong_nslc_count() {
    let dir = scratch("slcs-count");
    let text = slcs_text(
        3,
        2,
        1,
        " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n 0 0 5\n 10 0 5\n",
    );
    let e = try_read(&dir, &text).unwrap_err();
    assert_err(
        &e,
        "t.slcs",
        Some(8),
        "wrong NSLC count: NSLC = 3, but only 2 slice lines",
    );
    let text = slcs_text(1, 0, 1, " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n");
    let e = try_read(&dir, &text).unwrap_err();
    assert_err(
        &e,
        "t.slcs",
        Some(7),
        "wrong NSLC count: NSLC = 1, but this is one more",
    );
    let text = slcs_text(3, 0, 1, " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n");
    let e = try_read(&dir, &text).unwrap_err();
    assert_err(&e, "t.slcs", Some(7), "the file ends after 2 slice lines");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn header_and_feature_errors() {
    let dir = scratch("slcs-header");
    let e = try_read(
        &dir,
        &slcs_text(2, 0, 3, " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n"),
    )
    .unwrap_err();
    assert_err(&e, "t.slcs", Some(5), "U_INTPOL must be 1 or 2");
    let e = try_read(&dir, "% only a comment\n").unwrap_err();
    assert_err(&e, "t.slcs", None, "missing header key 'U_OFFSET U_SCALE'");
    let e = try_read(&dir, " 0 abc\n").unwrap_err();
    assert_err(&e, "t.slcs", Some(1), "unreadable number: a field");
    assert!(!e.to_string().contains("abc"), "{e}");
    let body = " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n 0 0 5\n 10 0\n";
    let e = try_read(&dir, &slcs_text(2, 2, 1, body)).unwrap_err();
    assert_err(
        &e,
        "t.slcs",
        Some(9),
        "NFEAT = 2 chord lengths, found 2 numbers",
    );
    let body = " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n 0 0 5\n 7 0 5\n";
    let e = try_read(&dir, &slcs_text(2, 2, 1, body)).unwrap_err();
    assert_err(&e, "t.slcs", Some(9), "no slice at U_SLC = 7");
    let body = " 0 'sl/s1.txt'\n 10 'sl/s2.txt'\n 0 0 5\n 10 0 5\n extra\n";
    let e = try_read(&dir, &slcs_text(2, 2, 1, body)).unwrap_err();
    assert_err(&e, "t.slcs", Some(10), "unexpected line");
    // NKINK = 1 with a part number outside 1..NFEAT-2.
    let text = "0 1\n2\n4 1 0\n1\n0 'sl/s1.txt'\n10 'sl/s2.txt'\n9\n0 0 1 2 3\n10 0 1 2 3\n";
    let e = try_read(&dir, text).unwrap_err();
    assert_err(
        &e,
        "t.slcs",
        Some(7),
        "P_KINK: part number 9 must lie between 1 and 2",
    );
    let ok = text.replace("\n9\n", "\n2\n");
    assert_eq!(try_read(&dir, &ok).unwrap().kinks, vec![2]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn offset_and_scale_give_metres() {
    let dir = scratch("slcs-scale");
    let text = "-0.5 1000.0\n2\n0\n2\n0.5 'sl/s1.txt'\n0.6 \"sl/s2.txt\"\n";
    let s = try_read(&dir, text).unwrap();
    assert!(s.slices[0].x.abs() < 1e-12 && (s.slices[1].x - 0.1).abs() < 1e-12);
    assert_eq!(s.interpolation, SliceInterpolation::Approximate);
    assert!(s.slices[0].features.is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn reversed_slice_files_remap_the_features() {
    let dir = temp_dir("slcs-rev");
    std::fs::create_dir_all(dir.join("sl")).unwrap();
    // Straight 40 mm roofs written from large to small y.
    for k in 1..=2 {
        std::fs::write(
            dir.join(format!("sl/r{k}.txt")),
            "20 -20\n10 -10\n0 0\n-10 -10\n-20 -20\n",
        )
        .unwrap();
    }
    let l = 4.0 * 200f64.sqrt();
    let text = "0 1\n2\n3 0 0\n1\n0 'sl/r1.txt'\n10 'sl/r2.txt'\n0 0 10 299\n10 0 10 299\n";
    let s = try_read(&dir, text).unwrap();
    let f = &s.slices[0].features;
    assert!(
        f[0].abs() < 1e-12
            && (f[1] * 1e3 - (l - 10.0)).abs() < 1e-9
            && (f[2] * 1e3 - l).abs() < 1e-9,
        "{f:?}"
    );
    assert!(s.slices[0].profile.points()[0][0] < 0.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn write_rejects_bad_sets() {
    let mut set = read("wing_rail.slcs");
    set.slices.swap(0, 1);
    let dir = temp_dir("slcs-wbad");
    let e = write_slcs(&set, dir.join("w.slcs")).unwrap_err();
    assert_err(&e, "w.slcs", None, "slice positions must increase");
    assert!(!dir.join("w.slcs").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
