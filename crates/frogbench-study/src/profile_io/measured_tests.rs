//! Tests of reading slice sets in the forms users have them: written here from the testbank's
//! `cross+wing.slcs` in metres, z down, another lateral datum, as a folder with a positions
//! table, without features, and read back.

use super::super::tests::{measured, temp_dir};
use super::*;
use crate::profile_io::read_slcs;
use std::fmt::Write as _;
use std::path::PathBuf;

/// How a slice set is written for a test.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Form {
    /// Coordinates in metres (no unit header: the reader's default is mm), else mm.
    pub metres: bool,
    /// Vertical numbers pointing down.
    pub z_down: bool,
    /// The file's y of frogbench's y = 0, m.
    pub y_origin: f64,
    /// A folder with `positions.csv` instead of a `.slcs` file.
    pub folder: bool,
    /// Write the features (`.slcs` only).
    pub features: bool,
}

/// Writes `set` in `form` under `dir` as `name` (a folder or `name.slcs`); returns its path.
pub(crate) fn write_form(set: &SliceSet, dir: &Path, name: &str, form: Form) -> PathBuf {
    let folder = dir.join(name);
    std::fs::create_dir_all(&folder).unwrap();
    let f = if form.metres { 1.0 } else { 1e3 };
    let zs = if form.z_down { -1.0 } else { 1.0 };
    let mut rows = String::from("x_mm,file\n");
    let nfeat = if form.features {
        set.slices[0].features.len()
    } else {
        0
    };
    let mut slcs = format!("0 1\n{}\n{nfeat} 0 0\n1\n", set.slices.len());
    let mut feats = String::new();
    for (k, s) in set.slices.iter().enumerate() {
        let mut t = String::new();
        for p in s.profile.points() {
            let _ = writeln!(t, "{:.9} {:.9}", (p[0] + form.y_origin) * f, zs * p[1] * f);
        }
        let file = format!("s{k:03}.txt");
        std::fs::write(folder.join(&file), t).unwrap();
        let _ = writeln!(rows, "{:.6},{file}", s.x * 1e3);
        let _ = writeln!(slcs, "{:.6} '{name}/{file}'", s.x * 1e3);
        let _ = write!(feats, "{:.6}", s.x * 1e3);
        for v in &s.features {
            let _ = write!(feats, " {:.9}", v * 1e3);
        }
        feats.push('\n');
    }
    if form.folder {
        std::fs::write(folder.join(POSITIONS_FILE), rows).unwrap();
        return folder;
    }
    if nfeat > 1 {
        slcs.push_str(&feats);
    }
    let path = dir.join(format!("{name}.slcs"));
    std::fs::write(&path, slcs).unwrap();
    path
}

pub(crate) fn cross_wing() -> SliceSet {
    read_slcs(measured("cross+wing.slcs"), &ReadOptions::default()).unwrap()
}

/// Largest distance between corresponding points of two sets, m (the same point counts).
fn largest_difference(a: &SliceSet, b: &SliceSet, dy: f64) -> f64 {
    assert_eq!(a.slices.len(), b.slices.len());
    let mut worst: f64 = 0.0;
    for (p, q) in a.slices.iter().zip(&b.slices) {
        assert!((p.x - q.x).abs() < 1e-9);
        assert_eq!(p.profile.points().len(), q.profile.points().len());
        for (u, v) in p.profile.points().iter().zip(q.profile.points()) {
            worst = worst.max((u[0] + dy - v[0]).hypot(u[1] - v[1]));
        }
    }
    worst
}

#[test]
fn metres_z_down_rail_centre_folder_round_trip() {
    let set = cross_wing();
    let dir = temp_dir("slices-awkward");
    // The file's y = 0 at the centre of a 72 mm rail head: frogbench's y = 0 lies at -36 mm.
    let form = Form {
        metres: true,
        z_down: true,
        y_origin: -0.036,
        folder: true,
        features: false,
    };
    let path = write_form(&set, &dir, "cw", form);
    let opts = SliceReadOptions {
        datum: LateralDatum::RailCentre { half_width: 0.036 },
        ..SliceReadOptions::default()
    };
    let (back, rep) = read_slice_set(&path, &opts).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.name, "cw");
    assert_eq!((rep.unit, rep.unit_detected), (LengthUnit::Metre, true));
    assert!(rep.z_down && rep.z_detected);
    assert!((rep.y_shift - 0.036).abs() < 1e-15);
    // Slices 20 mm apart up to 200 mm, then 40 mm.
    assert!((rep.spacing.0 - 0.02).abs() < 1e-9 && (rep.spacing.1 - 0.04).abs() < 1e-9);
    // Written with 1 nm resolution: the same points (0.05 mm would do for measured data).
    let d = largest_difference(&set, &back, 0.0);
    assert!(d < 1e-8, "{d}");
    assert!(back.slices.iter().all(|s| s.features.is_empty()));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn slcs_in_mm_with_the_gauge_point_found_and_overrides() {
    let set = cross_wing();
    let dir = temp_dir("slices-gauge");
    let form = Form {
        features: true,
        ..Form::default()
    };
    let path = write_form(&set, &dir, "cw", form);
    let opts = SliceReadOptions {
        datum: LateralDatum::GaugePoint,
        ..SliceReadOptions::default()
    };
    let (back, rep) = read_slice_set(&path, &opts).unwrap();
    assert_eq!(rep.unit, LengthUnit::Millimetre);
    assert!(!rep.z_down);
    // The last slice's gauge point, 14 mm below its highest point on its first flank: the
    // nose's gauge flank, a straight line in the file.
    let last = &set.slices[set.slices.len() - 1].profile;
    let g = gauge_point(last).unwrap();
    assert!((rep.y_shift + g).abs() < 1e-12);
    assert!(largest_difference(&set, &back, -g) < 1e-8);
    assert_eq!(back.slices[0].features.len(), 10);
    // The orientation and unit given explicitly: z "down" turns the set upside down.
    let opts = SliceReadOptions {
        unit: Some(LengthUnit::Millimetre),
        z_down: Some(true),
        ..SliceReadOptions::default()
    };
    let (flipped, rep) = read_slice_set(&path, &opts).unwrap();
    assert!(!rep.unit_detected && !rep.z_detected && rep.z_down);
    let (z0, z1) = (
        set.slices[0].profile.bbox().z_max,
        flipped.slices[0].profile.bbox().z_min,
    );
    assert!((z0 + z1).abs() < 1e-12);
    // Metre numbers read as mm are too small for a rail.
    let m = write_form(
        &set,
        &dir,
        "cwm",
        Form {
            metres: true,
            ..Form::default()
        },
    );
    let opts = SliceReadOptions {
        unit: Some(LengthUnit::Millimetre),
        ..SliceReadOptions::default()
    };
    let e = read_slice_set(&m, &opts).unwrap_err().to_string();
    assert!(
        e.contains("cwm.slcs, line 5") && e.contains("wrong length unit"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_sets_name_the_slice() {
    let set = cross_wing();
    let dir = temp_dir("slices-bad");
    let opts = SliceReadOptions {
        whole_crossing: true,
        ..SliceReadOptions::default()
    };
    let folder = write_form(
        &set,
        &dir,
        "f",
        Form {
            folder: true,
            ..Form::default()
        },
    );
    let table = folder.join(POSITIONS_FILE);
    let good = std::fs::read_to_string(&table).unwrap();
    // Duplicate position on line 3.
    std::fs::write(&table, good.replacen("20.000000,", "0.000000,", 1)).unwrap();
    let e = read_slice_set(&folder, &opts).unwrap_err().to_string();
    assert!(
        e.contains("positions.csv, line 3") && e.contains("must increase"),
        "{e}"
    );
    // A slice file outside the folder.
    std::fs::write(&table, good.replacen("s001.txt", "../s001.txt", 1)).unwrap();
    let e = read_slice_set(&folder, &opts).unwrap_err().to_string();
    assert!(
        e.contains("line 3") && e.contains("outside the set's folder"),
        "{e}"
    );
    // One slice cut to the nose alone: its width breaks the trend of its neighbours.
    std::fs::write(&table, &good).unwrap();
    let s4 = folder.join("s004.txt");
    let text = std::fs::read_to_string(&s4).unwrap();
    let cut: String = text
        .lines()
        .filter(|l| {
            l.split_whitespace()
                .next()
                .and_then(|v| v.parse::<f64>().ok())
                .is_some_and(|y| y < 40.0)
        })
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(&s4, cut).unwrap();
    let e = read_slice_set(&folder, &opts).unwrap_err().to_string();
    assert!(
        e.contains("positions.csv, line 6")
            && e.contains("slice 5 (x = 80.000 mm, 's004.txt')")
            && e.contains("a slice of another rail or body"),
        "{e}"
    );
    // No positions table.
    std::fs::remove_file(&table).unwrap();
    let e = read_slice_set(&folder, &opts).unwrap_err().to_string();
    assert!(e.contains("positions table"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A slice of the S&C benchmark crossing (profiles/measured/uk_crossing/`name`: metres, z down)
/// as a rail profile with z up and the file's frame kept.
pub(crate) fn uk_slice(name: &str) -> crate::profile::Profile {
    let path = Path::new(crate::REPO_ROOT)
        .join("profiles/measured/uk_crossing")
        .join(name);
    let opts = crate::profile_io::ReadOptions {
        kind: Some(crate::profile::ProfileKind::Rail),
        unit: Some(crate::profile_io::LengthUnit::Metre),
        flip_z: Some(true),
        placement: crate::profile_io::Placement::AsInFile,
        ..Default::default()
    };
    crate::profile_io::read_profile(path, &opts).unwrap_or_else(|e| panic!("{e}"))
}

/// The slice files of an index are the ones its reader takes: the quoted names of a `.slcs`
/// file's slice lines (not a name in a comment), the second column of a positions table, and
/// nothing for an index that does not parse.
#[test]
fn the_slice_files_of_an_index_are_the_readers() {
    let slcs = "% 'not/a/slice.txt'\n 0.0 1.0 U_OFFSET, U_SCALE\n 2 NSLC\n 1 0 0 NFEAT\n\
                1 U_INTPOL\n-75.0 'a/Crossing_1.txt'\n 10.0 \"a/Crossing 2.txt\" % second\n";
    let path = Path::new("set.slcs");
    let layout = parse_layout(slcs, path).expect("the test's .slcs text parses");
    let names: Vec<&str> = layout.entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        slice_files(path, slcs, false),
        Some(names.iter().map(|n| n.to_string()).collect())
    );
    assert_eq!(names, ["a/Crossing_1.txt", "a/Crossing 2.txt"]);
    let table = "x_mm,file\n0,s0.prr\n15.0,s1.prr\n";
    let file = Path::new("positions.csv");
    assert_eq!(
        slice_files(file, table, true),
        Some(vec!["s0.prr".to_string(), "s1.prr".to_string()])
    );
    assert_eq!(slice_files(file, "x_mm,file\n15.0,a\n0,b\n", true), None);
    assert_eq!(slice_files(path, "not a slice set", false), None);
}
