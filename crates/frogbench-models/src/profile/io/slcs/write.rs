//! Writing `.slcs` slice sets: one new numbered folder of slice files per export, switched in
//! by the atomic write of the index (never an index beside another run's slices).

use super::super::{atomic_write, write::plain_text, IoError, IoReason};
use super::MIN_SLICE_STEP;
use crate::profile::slices::{SliceInterpolation, SliceSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Writes `set` as a `.slcs` file at `path` and one plain-table slice file per slice in a new
/// folder beside it named after the file's stem and the export's number
/// (`<stem>.v1/slice_001.txt`, ...; the next export `<stem>.v2/`); positions and chord lengths
/// in mm. The folder is filled under a temporary name and renamed when complete, then the
/// `.slcs` file is replaced atomically: a reader sees the old set or the new one, never a mix.
/// The folders of earlier exports (and temporary ones of exports killed midway) are removed
/// after the switch. Returns the slice files written, in slice order. Features are
/// written when the slices have more than one (NFEAT 0 or 1 means "whole profile").
pub fn write_slcs(set: &SliceSet, path: impl AsRef<Path>) -> Result<Vec<PathBuf>, IoError> {
    let path = path.as_ref();
    check_set(set, path)?;
    let invalid = |msg: String| IoError::new(path, None, IoReason::Invalid(msg));
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .ok_or_else(|| invalid("the .slcs path has no file name".into()))?;
    let dir = path.parent().unwrap_or(Path::new(""));
    // A new folder per export, filled under a temporary name and renamed when complete; the
    // index written last (atomically) is the one switch from the old set to the new.
    let version = format!("{stem}.v{}", next_version(dir, stem));
    let io = |p: &Path, e| IoError::new(p, None, IoReason::Io(e));
    let tmp = dir.join(format!(".{version}.tmp"));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
    let width = set.slices.len().to_string().len().max(3);
    let mut names = Vec::with_capacity(set.slices.len());
    for (k, s) in set.slices.iter().enumerate() {
        let file = format!("slice_{:0width$}.txt", k + 1);
        atomic_write(tmp.join(&file), plain_text(&s.profile).as_bytes())?;
        names.push(format!("{version}/{file}"));
    }
    let folder = dir.join(&version);
    std::fs::rename(&tmp, &folder).map_err(|e| io(&folder, e))?;
    let t = index_text(set, &names, None);
    atomic_write(path, t.as_bytes())?;
    remove_old_versions(dir, stem, &version);
    Ok(names.iter().map(|n| dir.join(n)).collect())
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
                w[1].x * 1e3,
                w[0].x * 1e3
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
        let _ = writeln!(t, "   {:14.6}   '{name}'", s.x * 1e3);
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
            let _ = write!(t, "   {:14.6}", s.x * 1e3);
            for f in &s.features {
                let _ = write!(t, " {:12.6}", f * 1e3);
            }
            let _ = writeln!(t);
        }
    }
    t
}

/// 1 + the largest `N` of the `<stem>.vN` folders (and their temporary `.<stem>.vN.tmp`) in
/// `dir`.
fn next_version(dir: &Path, stem: &str) -> u64 {
    versions(dir, stem).map(|(n, _)| n).max().unwrap_or(0) + 1
}

/// The slice folders of earlier exports of `stem` in `dir` (`<stem>.vN`, `.<stem>.vN.tmp`):
/// their number and path.
fn versions<'a>(dir: &Path, stem: &'a str) -> impl Iterator<Item = (u64, PathBuf)> + 'a {
    let base = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    std::fs::read_dir(base)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(move |e| {
            let name = e.file_name().into_string().ok()?;
            let inner = name.strip_prefix('.').and_then(|n| n.strip_suffix(".tmp"));
            let n = inner
                .unwrap_or(&name)
                .strip_prefix(stem)?
                .strip_prefix(".v")?
                .parse::<u64>()
                .ok()?;
            e.file_type().ok()?.is_dir().then(|| (n, e.path()))
        })
}

/// Removes the slice folders of `stem` other than `keep` (earlier exports, and the temporary
/// folders of exports killed midway), and the `slice_*.txt` files of the `<stem>/` folder of
/// exports before the versioned folders (the folder too when that empties it). Best effort.
fn remove_old_versions(dir: &Path, stem: &str, keep: &str) {
    // Compared by name: `read_dir(".")` yields `./<name>` where `dir.join(keep)` is `<name>`
    // for a set written to a bare file name, and the folder just written must stay.
    for (_, p) in versions(dir, stem).collect::<Vec<_>>() {
        if p.file_name() != Some(std::ffi::OsStr::new(keep)) {
            let _ = std::fs::remove_dir_all(&p);
        }
    }
    let legacy = dir.join(stem);
    let Ok(entries) = std::fs::read_dir(&legacy) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        if name.starts_with("slice_") && name.ends_with(".txt") {
            let _ = std::fs::remove_file(e.path());
        }
    }
    let _ = std::fs::remove_dir(&legacy);
}
