//! The safety of slice sets: paths stay inside the set's folder, errors do not quote
//! files that are not profiles, exports switch atomically and leave nothing stale, and the
//! readers refuse files beyond [`super::MAX_FILE_BYTES`].

use super::tests::{measured, temp_dir};
use super::*;
use std::path::{Path, PathBuf};

/// A folder with three small rail slices `sl/s1.txt`.. and a `.slcs` naming `names` (one per
/// slice, at x = 0, 100, 200 mm).
fn set_with(tag: &str, names: [&str; 3]) -> (PathBuf, PathBuf) {
    let dir = temp_dir(tag);
    std::fs::create_dir_all(dir.join("sl")).unwrap();
    for k in 1..=3 {
        let text = "# kind: rail\n-20 -6\n-10 -1.5\n0 0\n10 -1.5\n20 -6\n";
        std::fs::write(dir.join(format!("sl/s{k}.txt")), text).unwrap();
    }
    let mut t = String::from(
        " 0.0 1.0 U_OFFSET U_SCALE\n 3 NSLC\n 0 0 0 NFEAT NKINK NACCEL\n 1 U_INTPOL\n",
    );
    for (k, n) in names.iter().enumerate() {
        t.push_str(&format!(" {}.0 '{n}'\n", 100 * k));
    }
    let path = dir.join("t.slcs");
    std::fs::write(&path, t).unwrap();
    (dir, path)
}

fn read(path: &Path, outside: bool) -> Result<crate::profile::slices::SliceSet, IoError> {
    let opts = ReadOptions {
        outside_files: outside,
        ..ReadOptions::default()
    };
    read_slcs(path, &opts)
}

#[test]
fn parent_and_absolute_slice_paths_are_refused_unless_allowed() {
    let (dir, path) = set_with("slcs-parent", ["sl/s1.txt", "../outside.txt", "sl/s3.txt"]);
    std::fs::copy(
        dir.join("sl/s2.txt"),
        dir.parent().unwrap().join("outside.txt"),
    )
    .ok();
    let e = read(&path, false).unwrap_err().to_string();
    assert!(
        e.contains("t.slcs, line 6") && e.contains("outside the set's folder"),
        "{e}"
    );
    let abs = dir.join("sl/s2.txt").display().to_string();
    let (_d2, path2) = set_with("slcs-abs", ["sl/s1.txt", &abs, "sl/s3.txt"]);
    let e = read(&path2, false).unwrap_err().to_string();
    assert!(e.contains("outside the set's folder"), "{e}");
    // Allowed explicitly (the session key outside_files = true).
    assert_eq!(read(&path2, true).unwrap().slices.len(), 3);
}

#[cfg(unix)]
#[test]
fn a_symlink_leaving_the_folder_is_refused_and_not_quoted() {
    let (dir, path) = set_with("slcs-link", ["sl/s1.txt", "sl/link.txt", "sl/s3.txt"]);
    // A file that is not a profile, outside the folder, reached through a link.
    let secret = temp_dir("slcs-secret").join("passwd");
    std::fs::write(&secret, "root:x:0:0:root:/root:/bin/bash\n").unwrap();
    std::os::unix::fs::symlink(&secret, dir.join("sl/link.txt")).unwrap();
    let e = read(&path, false).unwrap_err().to_string();
    assert!(e.contains("symbolic link leading outside"), "{e}");
    // Allowed: read, but the error does not quote the file.
    let e = read(&path, true).unwrap_err().to_string();
    assert!(!e.contains("root"), "content quoted: {e}");
    assert!(e.contains("link.txt"), "{e}");
    // A file inside the folder that is not a profile: its tokens are not quoted either.
    std::fs::remove_file(dir.join("sl/link.txt")).unwrap();
    std::fs::write(dir.join("sl/link.txt"), "1 2\n3 s3cret-token\n4 5\n").unwrap();
    let e = read(&path, false).unwrap_err().to_string();
    assert!(!e.contains("s3cret"), "content quoted: {e}");
    assert!(
        e.contains("line 2") && e.contains("does not read as a profile"),
        "{e}"
    );
    // A link inside the folder is fine.
    std::fs::remove_file(dir.join("sl/link.txt")).unwrap();
    std::os::unix::fs::symlink("s2.txt", dir.join("sl/link.txt")).unwrap();
    assert_eq!(read(&path, false).unwrap().slices.len(), 3);
}

/// The names in `dir`, sorted.
fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

#[test]
fn an_export_switches_as_a_file_set_and_removes_only_what_it_wrote() {
    let set = read_slcs(measured("cross_nose.slcs"), &ReadOptions::default()).unwrap();
    let dir = temp_dir("slcs-switch");
    let path = dir.join("rt.slcs");
    write_slcs(&set, &path).unwrap();
    assert_eq!(names_in(&dir), ["rt.set", "rt.set.v1", "rt.slcs"]);
    assert!(dir.join("rt.set.v1/rt/slice_001.txt").is_file());
    // A user's folder of slices under the stem's name, a folder that only looks like a
    // version, and a write killed after its first slice (its temporary folder and lock left).
    std::fs::create_dir_all(dir.join("rt")).unwrap();
    std::fs::write(dir.join("rt/slice_099.txt"), "the user's").unwrap();
    std::fs::create_dir_all(dir.join("rt.set.v9x")).unwrap();
    let mut kill = crate::fileset::Plan {
        stop_after: Some(3),
        ..Default::default()
    };
    assert!(slcs::write_slcs_planned(&set, &path, &mut kill).is_err());
    std::fs::remove_file(dir.join("rt.set.lock")).unwrap();
    assert!(names_in(&dir).iter().any(|n| n.ends_with(".tmp")));
    let mut fewer = set.clone();
    fewer.slices.truncate(5);
    let files = write_slcs(&fewer, &path).unwrap();
    assert_eq!(files.len(), 5);
    assert_eq!(
        names_in(&dir),
        ["rt", "rt.set", "rt.set.v3", "rt.set.v9x", "rt.slcs"],
        "the earlier version and the killed write's folder go, nothing else"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("rt/slice_099.txt")).unwrap(),
        "the user's"
    );
    assert_eq!(
        std::fs::read_dir(dir.join("rt.set.v3/rt")).unwrap().count(),
        5
    );
    let back = read_slcs(&path, &ReadOptions::default()).unwrap();
    assert_eq!(back.slices.len(), 5);
}

#[test]
fn an_export_failing_at_any_step_before_the_switch_keeps_the_old_set_and_no_temporary() {
    let set = read_slcs(measured("cross_nose.slcs"), &ReadOptions::default()).unwrap();
    let dir = temp_dir("slcs-fail");
    let path = dir.join("rt.slcs");
    write_slcs(&set, &path).unwrap();
    let before = std::fs::read_to_string(&path).unwrap();
    let mut other = set.clone();
    other.slices.truncate(4);
    // The steps before the manifest's rename: the folder, the marker, 4 slices, the index
    // copy, the version folder's rename.
    for k in 1..=8 {
        let mut full = crate::fileset::Plan {
            fail_after: Some(k),
            ..Default::default()
        };
        let e = slcs::write_slcs_planned(&other, &path, &mut full).unwrap_err();
        assert!(e.to_string().contains("nothing changed"), "step {k}: {e}");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), before, "step {k}");
        assert_eq!(
            names_in(&dir),
            ["rt.set", "rt.set.v1", "rt.slcs"],
            "step {k}: no temporary or new folder, no lock"
        );
        let back = read_slcs(&path, &ReadOptions::default()).unwrap();
        assert_eq!(back.slices.len(), set.slices.len());
        for (a, b) in back.slices.iter().zip(&set.slices) {
            assert!((a.x - b.x).abs() < 1e-12);
        }
    }
}

#[cfg(unix)]
#[test]
fn oversized_and_endless_files_are_refused_quickly() {
    let e = read_profile("/dev/zero", &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("it is a device"), "{e}");
    let dir = temp_dir("big");
    let p = dir.join("big.txt");
    let f = std::fs::File::create(&p).unwrap();
    f.set_len(MAX_FILE_BYTES + 1).unwrap();
    let e = read_profile(&p, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("big.txt") && e.contains("larger than 64 MiB"),
        "{e}"
    );
}

#[test]
fn a_slice_of_another_rail_inside_a_set_is_refused() {
    let dir = temp_dir("slcs-uic60");
    std::fs::create_dir_all(dir.join("cross_nose")).unwrap();
    std::fs::copy(measured("cross_nose.slcs"), dir.join("cross_nose.slcs")).unwrap();
    for e in std::fs::read_dir(measured("cross_nose")).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), dir.join("cross_nose").join(e.file_name())).unwrap();
    }
    let opts = measured::SliceReadOptions::default();
    measured::read_slice_set(dir.join("cross_nose.slcs"), &opts).unwrap();
    // Slice 11 (x = 0) replaced by a whole UIC60 rail: the nose width jumped from 21 to 72 mm.
    std::fs::copy(
        measured("MBench_UIC60_v3.prr"),
        dir.join("cross_nose/nose_11.prr"),
    )
    .unwrap();
    let e = measured::read_slice_set(dir.join("cross_nose.slcs"), &opts)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("cross_nose.slcs") && e.contains("nose_11.prr"),
        "{e}"
    );
    assert!(e.contains("another rail"), "{e}");
}

#[test]
fn a_u_scale_that_puts_slices_beyond_a_kilometre_is_refused_naming_it() {
    // U_SCALE = 1e300 used to be read as given: slices 1e299 m apart, a crossing of nonsense.
    let (dir, path) = set_with("slcs-u-scale", ["sl/s1.txt", "sl/s2.txt", "sl/s3.txt"]);
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(
        &path,
        text.replace(" 0.0 1.0 U_OFFSET", " 0.0 1e300 U_OFFSET"),
    )
    .unwrap();
    let e = read(&path, false).unwrap_err().to_string();
    assert!(e.contains("U_SCALE = 1e300") && e.contains("1000 m"), "{e}");
    assert!(e.len() < 300, "numbers are printed short: {e}");
    // A small scale (u in hundredths of a millimetre) reads.
    std::fs::write(
        &path,
        text.replace(" 0.0 1.0 U_OFFSET", " 0.0 0.01 U_OFFSET"),
    )
    .unwrap();
    read(&path, false).expect("a set 2 mm long reads");
    let _ = std::fs::remove_dir_all(&dir);
}
