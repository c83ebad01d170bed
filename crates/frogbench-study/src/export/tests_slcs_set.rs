//! Tests of the `.slcs` export as one file set: killed at every step of its plan, two exports
//! to one name at once, a user's slice folder, a symlinked index, a step too coarse to read
//! back. The reader is the measured-crossing reader a session uses.

use super::slcs::SetPlan;
use super::*;
use crate::design::reference_design;
use crate::fileset::{Plan, SetError};
use crate::profile::slices::SliceSet;
use crate::profile_io::measured::{read_slice_set, LateralDatum, SliceReadOptions};
use std::path::Path;

fn crossing(name: &str) -> Crossing {
    reference_design(name).unwrap().crossing().unwrap()
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("frogbench-slcs-set-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The rails of `c` sliced every `step` m (both exist on every reference design).
fn rails(c: &Crossing, step: f64) -> Vec<(BodyKind, SliceSet)> {
    let xs = slcs::slice_positions(c.x_range(), step).unwrap();
    [BodyKind::NoseRail, BodyKind::WingRail]
        .into_iter()
        .map(|k| (k, slcs::slice_set(c, k, &xs, "t").unwrap().unwrap()))
        .collect()
}

/// The slice positions (µm, rounded) of `frog_<tag>.slcs` in `dir` as a session reads it
/// (`body = ...`: datum as in the file); every slice file is read.
fn positions(dir: &Path, tag: &str) -> Vec<i64> {
    let opts = SliceReadOptions {
        datum: LateralDatum::AsInFile,
        ..SliceReadOptions::default()
    };
    let p = dir.join(format!("frog_{tag}.slcs"));
    let (set, _) = read_slice_set(&p, &opts).unwrap_or_else(|e| panic!("{tag}: {e}"));
    set.slices
        .iter()
        .map(|s| crate::num::clamp_i64((s.x * 1e6).round()))
        .collect()
}

/// Which export (`"A"`, `"B"`) the rail `tag` in `dir` reads as, given the positions of each.
fn which(dir: &Path, tag: &str, a: &[i64], b: &[i64]) -> &'static str {
    let got = positions(dir, tag);
    if got == a {
        "A"
    } else if got == b {
        "B"
    } else {
        panic!("{tag}: neither export ({} slices)", got.len())
    }
}

#[test]
fn an_export_killed_after_any_step_reads_as_the_whole_previous_or_the_whole_new_crossing() {
    // Design A sliced every 80 mm, design B every 75 mm: each rail's positions tell them apart.
    let (ca, cb) = (
        crossing("ref_1in15_bspline"),
        crossing("ref_1in15_semi_ellipse"),
    );
    let dir = scratch("kill");
    let out = dir.join("frog.slcs");
    let plan_a = SetPlan::new(&out, rails(&ca, 0.08)).unwrap();
    let plan_b = SetPlan::new(&out, rails(&cb, 0.075)).unwrap();
    plan_b.write(&mut Plan::default()).unwrap();
    let pos = |_| (positions(&dir, "nose"), positions(&dir, "wing"));
    let b = pos(());
    plan_a.write(&mut Plan::default()).unwrap();
    let a = pos(());
    assert_ne!(a.0, b.0);
    assert_ne!(a.1, b.1);
    let mut full = Plan::default();
    plan_b.write(&mut full).unwrap();
    let n = full.steps;
    let (mut old, mut new) = (0, 0);
    for k in 1..=n {
        plan_a.write(&mut Plan::default()).unwrap();
        let mut hooks = Plan {
            stop_after: Some(k),
            ..Plan::default()
        };
        let r = plan_b.write(&mut hooks);
        assert!(
            matches!(r, Err(ExportError::Set(SetError::Stopped(s))) if s == k),
            "{r:?}"
        );
        let nose = which(&dir, "nose", &a.0, &b.0);
        let wing = which(&dir, "wing", &a.1, &b.1);
        assert_eq!(nose, wing, "killed after step {k} of {n}: a mixed crossing");
        if nose == "A" {
            old += 1;
        } else {
            new += 1;
        }
        // The killed export's lock, as a process that is gone leaves it.
        std::fs::write(dir.join("frog.set.lock"), "pid 999999999 start 1\n").unwrap();
    }
    assert!(old > 0 && new > 0, "{old} old, {new} new");
    // The next export takes the lock over and leaves one version folder.
    plan_a.write(&mut Plan::default()).unwrap();
    let dirs: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(dirs.len(), 1, "{dirs:?}");
    assert_eq!(pos(()), a);
    eprintln!("killed after each of {n} steps: {n}/{n} whole sets ({old} old, {new} new)");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn two_exports_to_one_name_at_once_leave_one_whole_crossing() {
    let (ca, cb) = (
        crossing("ref_1in15_bspline"),
        crossing("ref_1in15_semi_ellipse"),
    );
    let dir = scratch("race");
    let out = dir.join("frog.slcs");
    let plans = [
        SetPlan::new(&out, rails(&ca, 0.08)).unwrap(),
        SetPlan::new(&out, rails(&cb, 0.075)).unwrap(),
    ];
    plans[0].write(&mut Plan::default()).unwrap();
    let a = (positions(&dir, "nose"), positions(&dir, "wing"));
    plans[1].write(&mut Plan::default()).unwrap();
    let b = (positions(&dir, "nose"), positions(&dir, "wing"));
    for round in 0..4 {
        let r: Vec<bool> = std::thread::scope(|s| {
            let h: Vec<_> = plans
                .iter()
                .map(|p| s.spawn(|| p.write(&mut Plan::default()).is_ok()))
                .collect();
            h.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert!(r.iter().any(|&ok| ok), "round {round}: neither written");
        let nose = which(&dir, "nose", &a.0, &b.0);
        assert_eq!(nose, which(&dir, "wing", &a.1, &b.1), "round {round}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_user_folder_of_slices_under_the_old_name_is_never_emptied() {
    let c = crossing("ref_1in15_bspline");
    let dir = scratch("user");
    std::fs::create_dir_all(dir.join("frog_nose")).unwrap();
    std::fs::write(dir.join("frog_nose/slice_001.txt"), "0 0\n1 1\n").unwrap();
    let mut opts = ExportOptions::new(ExportFormat::Slcs, dir.join("frog.slcs"));
    opts.step = 0.05;
    for _ in 0..2 {
        export_design(&ExportDesign::parametric(&c), None, &opts).unwrap();
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("frog_nose/slice_001.txt")).unwrap(),
        "0 0\n1 1\n"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn an_export_through_a_symlinked_index_writes_the_set_in_the_link_target_folder() {
    let c = crossing("ref_1in15_bspline");
    let dir = scratch("link");
    std::fs::create_dir_all(dir.join("real")).unwrap();
    for tag in ["nose", "wing"] {
        let target = format!("real/frog_{tag}.slcs");
        std::os::unix::fs::symlink(target, dir.join(format!("frog_{tag}.slcs"))).unwrap();
    }
    let mut opts = ExportOptions::new(ExportFormat::Slcs, dir.join("frog.slcs"));
    opts.step = 0.05;
    let r = export_design(&ExportDesign::parametric(&c), None, &opts).unwrap();
    assert!(r.files.iter().all(|f| f.path.starts_with(dir.join("real"))));
    assert!(dir.join("real/frog.set").is_file());
    // Read through the links (from the target's folder) and directly.
    assert_eq!(
        positions(&dir, "nose"),
        positions(&dir.join("real"), "nose")
    );
    assert_eq!(positions(&dir, "nose").len(), 22);
    // One link into another folder, the other file not: refused, naming both.
    std::fs::remove_file(dir.join("frog_wing.slcs")).unwrap();
    let e = export_design(&ExportDesign::parametric(&c), None, &opts).unwrap_err();
    assert!(e.to_string().contains("share one folder"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_step_too_coarse_to_read_back_is_refused_and_the_previous_set_kept() {
    let c = crossing("ref_1in15_bspline");
    let dir = scratch("coarse");
    let mut opts = ExportOptions::new(ExportFormat::Slcs, dir.join("frog.slcs"));
    opts.step = 0.05;
    export_design(&ExportDesign::parametric(&c), None, &opts).unwrap();
    let before = positions(&dir, "nose");
    opts.step = 0.1;
    let e = export_design(&ExportDesign::parametric(&c), None, &opts).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("would not read back"), "{msg}");
    assert!(msg.contains("smaller slice step"), "{msg}");
    assert_eq!(positions(&dir, "nose"), before);
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 4, "{names:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
