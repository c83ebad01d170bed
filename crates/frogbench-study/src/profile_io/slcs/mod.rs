//! CONTACT `.slcs` files: a variable rail profile as slices along the track (docs/geometry.md 14).
//!
//! ```text
//! % comments start with %; free text after the leading numbers of a line is ignored
//! U_OFFSET  U_SCALE        slice position in mm = U_SCALE * (U_SLC + U_OFFSET)
//! NSLC                     number of slices
//! NFEAT  NKINK  NACCEL     features per slice (0 or 1: whole profile), kinks, accelerations
//! U_INTPOL                 1 = interpolating spline, 2 = smoothing approximation
//! U_SLC  'file'            NSLC lines; the file relative to the .slcs file, any profile format
//! P_KINK(1..NKINK)         one line, if NKINK > 0: part numbers P, kink between parts P, P+1
//! P_ACCEL(1..NACCEL)       one line, if NACCEL > 0
//! U_SLC  S_F(1..NFEAT)     NSLC lines if NFEAT > 1: summed chord length (mm) at each feature
//! ```
//!
//! Slice positions must increase by at least 0.001 mm. Slice profiles are read as rails with
//! [`Placement::AsInFile`]: axes and units are converted (z up, m) but every slice keeps the
//! file's origin, which is common to all slices (normalising each slice on its own would remove
//! e.g. the rise of a crossing nose). [`ReadOptions::unit`] and [`ReadOptions::mirror_y`] are
//! passed on to the slice files. If all slice files run from large to small y, their points are
//! reversed and the feature chord lengths and part numbers are mapped to the new order.

use super::{leading_numbers, read_text, split_fields, IoError, IoReason, Placement, ReadOptions};
use crate::memory::{MAX_POINTS_PER_SLICE, MAX_SET_POINTS, MAX_SLICES};
use crate::profile::slices::{Slice, SliceInterpolation, SliceSet};
use crate::profile::ProfileKind;
use crate::units::{from_mm, to_mm};
use std::path::{Path, PathBuf};

/// Smallest step between slice positions, m (CONTACT: 0.001 mm).
const MIN_SLICE_STEP: f64 = 1e-6;

/// Reads a `.slcs` file and its slice files (relative to the `.slcs` file's folder); slice
/// positions, profiles and feature chord lengths of the result are in metres.
pub fn read_slcs(path: impl AsRef<Path>, opts: &ReadOptions) -> Result<SliceSet, IoError> {
    // A member of a frogbench file set is read as its manifest says (docs/export.md).
    let path = &crate::fileset::member_to_read(path.as_ref());
    let text = read_text(path)?;
    parse_slcs(&text, path, opts)
}

/// As [`read_slcs`] on the text of the `.slcs` file at `path` (which names it in errors and
/// locates the slice files).
pub fn parse_slcs(text: &str, path: &Path, opts: &ReadOptions) -> Result<SliceSet, IoError> {
    load_layout(parse_layout(text, path)?, path, opts)
}

/// One slice line of a slice set: where it is in the set's file, its position and its file.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry {
    /// 1-based line of the set's file (`.slcs` or positions table) naming the slice.
    pub line: usize,
    /// Slice position, m.
    pub x: f64,
    /// The slice file, relative to the set's folder.
    pub name: String,
}

/// What a slice set's file says before any slice file is read.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Layout {
    /// The slices in file order (positions increasing).
    pub entries: Vec<Entry>,
    /// Feature chord lengths per slice, m (`None`: no features).
    pub features: Vec<Option<Vec<f64>>>,
    /// Interpolation between slices.
    pub interpolation: SliceInterpolation,
    /// Kink part numbers (1-based).
    pub kinks: Vec<usize>,
    /// Acceleration part numbers (1-based).
    pub accelerations: Vec<usize>,
    /// Number of parts bounded by the features.
    pub nparts: usize,
}

/// Parses the `.slcs` text at `path` into its layout, without reading the slice files.
pub(crate) fn parse_layout(text: &str, path: &Path) -> Result<Layout, IoError> {
    let err = |line: usize, reason: IoReason| IoError::new(path, Some(line), reason);
    let invalid = |line: usize, msg: String| err(line, IoReason::Invalid(msg));
    let mut rows = text.lines().enumerate().filter_map(|(i, l)| {
        let content = l.split('%').next().unwrap_or("").trim();
        (!content.is_empty()).then_some((i + 1, content))
    });
    let last_line = text.lines().count().max(1);
    let mut header = |what: &str, min: usize| -> Result<(usize, Vec<f64>), IoError> {
        let (ln, s) = rows
            .next()
            .ok_or_else(|| IoError::new(path, None, IoReason::MissingKey(what.to_string())))?;
        let fields = split_fields(s);
        let (v, n) = leading_numbers(&fields);
        if v.len() < min {
            return Err(match fields.get(n) {
                Some(f) => err(ln, IoReason::BadNumber(f.clone())),
                None => err(ln, IoReason::MissingKey(what.to_string())),
            });
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err(err(ln, IoReason::NotFinite));
        }
        Ok((ln, v))
    };
    let (ln, v) = header("U_OFFSET U_SCALE", 2)?;
    let (offset, scale) = (v[0], v[1]);
    if scale <= 0.0 {
        return Err(invalid(
            ln,
            format!("U_SCALE must be positive, not {scale}"),
        ));
    }
    let (ln, v) = header("NSLC", 1)?;
    let nslc = count(v[0]).filter(|&n| n >= 1).ok_or_else(|| {
        invalid(
            ln,
            format!("NSLC must be a whole number >= 1, not {}", v[0]),
        )
    })?;
    if nslc > MAX_SLICES {
        return Err(invalid(ln, too_many_slices(nslc)));
    }
    let (ln, v) = header("NFEAT NKINK NACCEL", 1)?;
    let mut counts = [0usize; 3];
    for (k, x) in v.iter().take(3).enumerate() {
        counts[k] = count(*x).ok_or_else(|| {
            invalid(
                ln,
                format!("NFEAT, NKINK, NACCEL must be whole numbers >= 0, not {x}"),
            )
        })?;
    }
    let [nfeat, nkink, naccel] = counts;
    let (ln, v) = header("U_INTPOL", 1)?;
    let interpolation = if v[0] == 1.0 {
        SliceInterpolation::Interpolate
    } else if v[0] == 2.0 {
        SliceInterpolation::Approximate
    } else {
        return Err(invalid(
            ln,
            format!("U_INTPOL must be 1 or 2, not {}", v[0]),
        ));
    };

    // Slice lines.
    // `found`: the number of slice lines before a line that is not one; `None`: one too many.
    let wrong_count = |ln: usize, found: Option<usize>| {
        invalid(
            ln,
            match found {
                Some(k) => format!(
                    "wrong NSLC count: NSLC = {nslc}, but only {k} slice lines (U_SLC 'file') come before this line"
                ),
                None => format!(
                    "wrong NSLC count: NSLC = {nslc}, but this is one more slice line (U_SLC 'file')"
                ),
            },
        )
    };
    let mut entries: Vec<Entry> = Vec::with_capacity(nslc.min(4096));
    for k in 0..nslc {
        let Some((ln, s)) = rows.next() else {
            return Err(invalid(
                last_line,
                format!("wrong NSLC count: NSLC = {nslc} but the file ends after {k} slice lines"),
            ));
        };
        let Some((u, name)) = slice_line(s) else {
            return Err(wrong_count(ln, Some(k)));
        };
        let u = u.ok_or_else(|| {
            let f = s.split_whitespace().next().unwrap_or("").to_string();
            err(ln, IoReason::BadNumber(f))
        })?;
        let x = from_mm(scale * (u + offset));
        if !x.is_finite() {
            return Err(err(ln, IoReason::NotFinite));
        }
        // A slice of a crossing lies within a kilometre of its datum (the bound of every
        // position along the track): beyond it U_SCALE or U_OFFSET is wrong, not the track.
        if x.abs() > crate::check::X_LIMIT_M {
            return Err(invalid(
                ln,
                format!(
                    "slice position {} m from U_SCALE = {} and U_OFFSET = {}: expected within \
                     {} m of the datum",
                    crate::check::show(x),
                    crate::check::show(scale),
                    crate::check::show(offset),
                    crate::check::X_LIMIT_M
                ),
            ));
        }
        if let Some(Entry { x: prev, .. }) = entries.last() {
            if x - prev < MIN_SLICE_STEP {
                return Err(invalid(
                    ln,
                    format!(
                        "slice positions must increase: {:.4} mm after {:.4} mm",
                        to_mm(x),
                        to_mm(*prev)
                    ),
                ));
            }
        }
        entries.push(Entry { line: ln, x, name });
    }
    let u_of = |x: f64| to_mm(x) / scale - offset;

    // Kink and acceleration part numbers.
    let nparts = nfeat.saturating_sub(1);
    let mut parts = |n: usize, what: &str| -> Result<Vec<usize>, IoError> {
        if n == 0 {
            return Ok(Vec::new());
        }
        let (ln, s) = rows
            .next()
            .ok_or_else(|| IoError::new(path, None, IoReason::MissingKey(what.to_string())))?;
        if slice_line(s).is_some() {
            return Err(wrong_count(ln, None));
        }
        let fields = split_fields(s);
        let (v, k) = leading_numbers(&fields);
        if v.len() != n {
            return Err(match fields.get(k) {
                Some(f) if v.len() < n => err(ln, IoReason::BadNumber(f.clone())),
                _ => invalid(
                    ln,
                    format!("{what}: expected {n} part numbers, found {}", v.len()),
                ),
            });
        }
        v.iter()
            .map(|&p| {
                count(p)
                    .filter(|&p| p >= 1 && p < nparts)
                    .ok_or_else(|| {
                        invalid(
                            ln,
                            format!(
                                "{what}: part number {p} must lie between 1 and {} (NFEAT = {nfeat} features bound {nparts} parts)",
                                nparts.saturating_sub(1)
                            ),
                        )
                    })
            })
            .collect()
    };
    let kinks = parts(nkink, "P_KINK")?;
    let accelerations = parts(naccel, "P_ACCEL")?;

    // Feature chord lengths.
    let mut features: Vec<Option<Vec<f64>>> = vec![None; nslc];
    if nfeat > 1 {
        for k in 0..nslc {
            let Some((ln, s)) = rows.next() else {
                return Err(invalid(
                    last_line,
                    format!("feature lines for {k} of the NSLC = {nslc} slices only"),
                ));
            };
            if slice_line(s).is_some() {
                return Err(wrong_count(ln, None));
            }
            let fields = split_fields(s);
            let (v, n) = leading_numbers(&fields);
            if n < fields.len() && v.len() < nfeat + 1 {
                return Err(err(ln, IoReason::BadNumber(fields[n].clone())));
            }
            if v.len() != nfeat + 1 {
                return Err(invalid(
                    ln,
                    format!(
                        "a feature line holds U_SLC and NFEAT = {nfeat} chord lengths, found {} numbers",
                        v.len()
                    ),
                ));
            }
            if v.iter().any(|x| !x.is_finite()) {
                return Err(err(ln, IoReason::NotFinite));
            }
            let nearest = entries
                .iter()
                .map(|e| (u_of(e.x) - v[0]).abs())
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some(j) = nearest.filter(|(_, d)| *d < 1e-3).map(|(j, _)| j) else {
                return Err(invalid(
                    ln,
                    format!("no slice at U_SLC = {} for these features", v[0]),
                ));
            };
            if features[j].is_some() {
                return Err(invalid(
                    ln,
                    format!("features of the slice at U_SLC = {} given twice", v[0]),
                ));
            }
            features[j] = Some(v[1..].iter().map(|&f| from_mm(f)).collect());
        }
    }
    if let Some((ln, s)) = rows.next() {
        return Err(if slice_line(s).is_some() {
            wrong_count(ln, None)
        } else {
            invalid(ln, "unexpected line after the slice data".into())
        });
    }
    Ok(Layout {
        entries,
        features,
        interpolation,
        kinks,
        accelerations,
        nparts,
    })
}

/// The error of a set of `n` slices, over [`MAX_SLICES`].
pub(crate) fn too_many_slices(n: usize) -> String {
    format!(
        "{n} slices: a slice set holds at most {MAX_SLICES} (the cap of a set's slice count; \
         each slice is a whole profile in memory)"
    )
}

/// `Err` when a slice of `points` points, `total` points with those of the slices before it,
/// passes [`MAX_POINTS_PER_SLICE`] or [`MAX_SET_POINTS`].
fn check_points(points: usize, total: usize) -> Result<(), String> {
    if points > MAX_POINTS_PER_SLICE {
        return Err(format!(
            "the slice has {points} points: at most {MAX_POINTS_PER_SLICE} per slice (the cap \
             of a slice's points)"
        ));
    }
    if total > MAX_SET_POINTS {
        return Err(format!(
            "the slices up to this one have {total} points: at most {MAX_SET_POINTS} in a set \
             (the cap of a set's points)"
        ));
    }
    Ok(())
}

/// A slice file name must stay inside the set's folder: relative, without `..`.
pub(crate) fn check_inside(name: &str) -> Result<(), String> {
    let p = Path::new(name);
    let outside = p.is_absolute()
        || name.starts_with(['/', '\\'])
        || p.components().any(|c| {
            matches!(
                c,
                std::path::Component::ParentDir | std::path::Component::Prefix(_)
            )
        });
    if outside {
        return Err(format!(
            "slice file '{name}' lies outside the set's folder: give it relative to the folder, \
             without '..'"
        ));
    }
    Ok(())
}

/// Every slice name of `entries` checked with [`slice_path`] before any file is read, so that
/// the first name leaving the folder is the error (`path` is the set's file).
pub(crate) fn check_entries(
    entries: &[Entry],
    dir: &Path,
    outside: bool,
    path: &Path,
) -> Result<(), IoError> {
    for e in entries {
        slice_path(dir, &e.name, outside)
            .map_err(|why| IoError::new(path, Some(e.line), IoReason::Invalid(why)))?;
    }
    Ok(())
}

/// The file of slice `name` in the set's folder `dir`: refused when it leaves the folder
/// (absolute, `..`, a symbolic link leading out) unless `outside` allows it.
pub(crate) fn slice_path(dir: &Path, name: &str, outside: bool) -> Result<PathBuf, String> {
    let file = dir.join(name);
    if !outside {
        check_inside(name)?;
        check_no_escape(dir, &file, name)?;
    }
    Ok(file)
}

/// A slice file inside the folder by name must stay inside it after its symbolic links are
/// followed (a missing file is left to the read, which names it).
fn check_no_escape(dir: &Path, file: &Path, name: &str) -> Result<(), String> {
    let base = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let (Ok(d), Ok(f)) = (base.canonicalize(), file.canonicalize()) else {
        return Ok(());
    };
    if f.starts_with(&d) {
        Ok(())
    } else {
        Err(format!(
            "slice file '{name}' is a symbolic link leading outside the set's folder: refused \
             (a session allows it with outside_files = true on the slice set)"
        ))
    }
}

/// A slice file's error without the file's content: a file named by a set may be anything
/// (a wrong path), so a token that does not read as a number is not quoted.
pub(crate) fn redact(mut e: IoError) -> IoError {
    if let IoReason::BadNumber(_) = e.reason {
        e.reason = IoReason::Invalid(
            "unreadable number: the file does not read as a profile (its content is not shown)"
                .into(),
        );
    }
    e
}

/// Reads the slice files of `layout` (relative to the folder of `path`, the set's file, which
/// names the set in errors) with `opts` (rails, the file's origin kept).
pub(crate) fn load_layout(
    layout: Layout,
    path: &Path,
    opts: &ReadOptions,
) -> Result<SliceSet, IoError> {
    let err = |line: usize, reason: IoReason| IoError::new(path, Some(line), reason);
    let Layout {
        entries,
        features,
        interpolation,
        mut kinks,
        mut accelerations,
        nparts,
    } = layout;
    let nslc = entries.len();
    // The slice profiles.
    let dir = path.parent().unwrap_or(Path::new(""));
    let slice_opts = ReadOptions {
        kind: Some(ProfileKind::Rail),
        placement: Placement::AsInFile,
        ..opts.clone()
    };
    check_entries(&entries, dir, opts.outside_files, path)?;
    let mut slices = Vec::with_capacity(nslc);
    let mut reversed = Vec::with_capacity(nslc);
    let mut total_points = 0usize;
    for (Entry { line: ln, x, name }, feats) in entries.into_iter().zip(features) {
        let file = slice_path(dir, &name, opts.outside_files)
            .map_err(|why| err(ln, IoReason::Invalid(why)))?;
        let loaded = read_text(&file)
            .and_then(|t| super::load(&t, &file, None, &slice_opts))
            .map_err(|e| err(ln, IoReason::SliceFile(Box::new(redact(e)))))?;
        let points = loaded.profile.points().len();
        total_points += points;
        check_points(points, total_points).map_err(|why| err(ln, IoReason::Invalid(why)))?;
        reversed.push(loaded.reversed);
        slices.push(Slice {
            x,
            profile: loaded.profile,
            features: feats.unwrap_or_default(),
        });
    }
    if reversed.iter().any(|&r| r) {
        if !reversed.iter().all(|&r| r) {
            return Err(IoError::new(
                path,
                None,
                IoReason::Invalid(
                    "the slice files run in opposite lateral directions (some from small to \
                     large y, some back): their features cannot be matched"
                        .into(),
                ),
            ));
        }
        for s in &mut slices {
            let total = s.profile.length();
            s.features = s
                .features
                .iter()
                .rev()
                .map(|&f| if f < 0.0 { f } else { total - f.min(total) })
                .collect();
        }
        for p in kinks.iter_mut().chain(accelerations.iter_mut()) {
            *p = nparts - *p;
        }
    }
    let name = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("slices")
        .to_string();
    Ok(SliceSet {
        name,
        slices,
        interpolation,
        kinks,
        accelerations,
    })
}

/// A non-negative whole number given as a float.
fn count(x: f64) -> Option<usize> {
    (x.fract() == 0.0)
        .then(|| crate::num::count(x, 999_999_999))
        .flatten()
}

/// `U_SLC 'file'` (or with double quotes): the position (if it reads) and the file name; `None`
/// if the line has no quoted name.
fn slice_line(s: &str) -> Option<(Option<f64>, String)> {
    let q = s.find(['\'', '"'])?;
    let quote = s[q..].chars().next()?;
    let rest = &s[q + 1..];
    let end = rest.find(quote)?;
    let name = rest[..end].trim();
    if name.is_empty() {
        return None;
    }
    let before = s[..q].trim().trim_end_matches(',').trim();
    let u = super::parse_number(before);
    Some((u, name.to_string()))
}

mod write;
pub use write::write_slcs;
pub use write::{check_set, index_text, slice_names, write_slcs_planned};

#[cfg(test)]
mod tests;
