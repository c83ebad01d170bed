//! Writing `.slcs` slice sets: the index and its slice files written as one file set
//! ([`crate::fileset`]: a version folder, a manifest switched by one rename, a lock), so that a
//! reader never sees an index beside another write's slices.

use super::super::{write::plain_text, IoError, IoReason, ReadOptions};
use super::MIN_SLICE_STEP;
use crate::fileset::{FileSet, Member, Plan, SetFile};
use crate::profile::slices::{SliceInterpolation, SliceSet};
use crate::units::to_mm;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Writes `set` as a `.slcs` file at `path` and one plain-table slice file per slice, as the
/// file set named after the file's stem (docs/export.md, "How a slice set is switched"):
/// `rt.slcs` -> the manifest `rt.set` and the version folder `rt.set.v1/` holding the slices
/// (`rt/slice_001.txt`, ...) and a copy of the index; positions and chord lengths in mm. A
/// symbolic link at `path` is followed (the set goes to the target's folder). The set is read
/// back from its version folder before the switch; a failure before the switch leaves the
/// previous set and no temporary folder. Only earlier version folders carrying the set's marker
/// are removed. Returns the slice files written, in slice order. Features are written when the
/// slices have more than one (NFEAT 0 or 1 means "whole profile").
pub fn write_slcs(set: &SliceSet, path: impl AsRef<Path>) -> Result<Vec<PathBuf>, IoError> {
    write_slcs_planned(set, path.as_ref(), &mut Plan::default())
}

/// As [`write_slcs`] with the file set's test hooks (a simulated kill or full disk).
#[doc(hidden)]
pub fn write_slcs_planned(
    set: &SliceSet,
    path: &Path,
    plan: &mut Plan,
) -> Result<Vec<PathBuf>, IoError> {
    check_set(set, path)?;
    let invalid = |msg: String| IoError::new(path, None, IoReason::Invalid(msg));
    let target = crate::fileset::follow_links(path)
        .map_err(|e| IoError::new(path, None, IoReason::Io(e)))?;
    let file = target
        .file_name()
        .and_then(|s| s.to_str())
        .map(str::to_string)
        .ok_or_else(|| invalid("the .slcs path has no file name".into()))?;
    let stem = target
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .ok_or_else(|| invalid("the .slcs path has no file name".into()))?;
    let names: Vec<String> = slice_names(set.slices.len())
        .map(|n| format!("{stem}/{n}"))
        .collect();
    let files = set
        .slices
        .iter()
        .zip(&names)
        .map(|(s, n)| SetFile {
            path: n.clone(),
            bytes: plain_text(&s.profile).into_bytes(),
        })
        .collect();
    let member = Member {
        name: file.clone(),
        text: Box::new(|prefix: &str, mark: &str| {
            let named: Vec<String> = names.iter().map(|n| format!("{prefix}{n}")).collect();
            index_text(set, &named, Some(mark))
        }),
    };
    let fs = FileSet {
        dir: target.parent().map(Path::to_path_buf).unwrap_or_default(),
        name: stem,
        members: vec![member],
        files,
    };
    let verify = |folder: &Path| {
        super::read_slcs(folder.join(&file), &ReadOptions::default())
            .map(|_| ())
            .map_err(|e| format!("the written set would not read back: {e}; refused"))
    };
    crate::fileset::write_set_planned(&fs, &verify, plan)
        .map(|w| w.files)
        .map_err(|e| invalid(e.to_string()))
}

/// The slice file names of a set of `n` slices: `slice_001.txt`, ... (at least 3 digits, more
/// when `n` needs them).
pub fn slice_names(n: usize) -> impl Iterator<Item = String> {
    let width = n.to_string().len().max(3);
    (1..=n).map(move |k| format!("slice_{k:0width$}.txt"))
}

/// Checks that `set` can be written as a `.slcs` file at `path` (named in the errors): at least
/// one slice, positions increasing, the same number of features on every slice, kinks and
/// accelerations between parts.
pub fn check_set(set: &SliceSet, path: &Path) -> Result<(), IoError> {
    let invalid = |msg: String| IoError::new(path, None, IoReason::Invalid(msg));
    if set.slices.is_empty() {
        return Err(invalid("a slice set needs at least one slice".into()));
    }
    for w in set.slices.windows(2) {
        let step = w[1].x - w[0].x;
        if step.is_nan() || step < MIN_SLICE_STEP {
            return Err(invalid(format!(
                "slice positions must increase: {:.4} mm after {:.4} mm",
                to_mm(w[1].x),
                to_mm(w[0].x)
            )));
        }
    }
    let nfeat = set.slices[0].features.len();
    if set.slices.iter().any(|s| s.features.len() != nfeat) {
        return Err(invalid(
            "all slices must have the same number of features".into(),
        ));
    }
    let nparts = nfeat.saturating_sub(1);
    for &p in set.kinks.iter().chain(&set.accelerations) {
        if p < 1 || p >= nparts {
            return Err(invalid(format!(
                "part number {p} of a kink or acceleration does not lie between two of the {nparts} parts"
            )));
        }
    }
    Ok(())
}

/// The text of the `.slcs` file of `set` whose slice files are `names` (relative to the file's
/// folder), with the comment line `marker` after the first line when given (a file set's
/// version, [`crate::fileset::marker`]).
pub fn index_text(set: &SliceSet, names: &[String], marker: Option<&str>) -> String {
    let nfeat = set.slices[0].features.len();
    let nfeat_written = if nfeat > 1 { nfeat } else { 0 };
    let mut t = String::new();
    let _ = writeln!(t, "% frogbench slice set '{}'", set.name);
    if let Some(m) = marker {
        let _ = writeln!(t, "% {m}");
    }
    let _ = writeln!(t, "\n%  - general parameters and counters\n");
    let _ = writeln!(
        t,
        "   0.0        1.0      U_OFFSET [mm], U_SCALE [mm/usr],  usr = mm"
    );
    let _ = writeln!(t, "   {:<16} NSLC", set.slices.len());
    let _ = writeln!(
        t,
        "   {} {} {}            NFEAT, NKINK, NACCEL",
        nfeat_written,
        set.kinks.len(),
        set.accelerations.len()
    );
    let code = match set.interpolation {
        SliceInterpolation::Interpolate => 1,
        SliceInterpolation::Approximate => 2,
    };
    let _ = writeln!(t, "   {code:<16} U_INTPOL (1=intpol, 2=approx)");
    let _ = writeln!(t, "\n%  - slice positions U_SLC [mm] and file names\n");
    for (s, name) in set.slices.iter().zip(names) {
        let _ = writeln!(t, "   {:14.6}   '{name}'", to_mm(s.x));
    }
    for (list, what) in [(&set.kinks, "P_KINK"), (&set.accelerations, "P_ACCEL")] {
        if !list.is_empty() {
            let v: Vec<String> = list.iter().map(usize::to_string).collect();
            let _ = writeln!(t, "\n   {}      {what}", v.join(" "));
        }
    }
    if nfeat_written > 0 {
        let _ = writeln!(t, "\n%  - S_F summed chord lengths at the features [mm]\n");
        for s in &set.slices {
            let _ = write!(t, "   {:14.6}", to_mm(s.x));
            for f in &s.features {
                let _ = write!(t, " {:12.6}", to_mm(*f));
            }
            let _ = writeln!(t);
        }
    }
    t
}
