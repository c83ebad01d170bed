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

use super::{
    atomic_write, leading_numbers, read_text, split_fields, write::plain_text, IoError, IoReason,
    Placement, ReadOptions,
};
use crate::profile::slices::{Slice, SliceInterpolation, SliceSet};
use crate::profile::ProfileKind;
use std::fmt::Write as _;
use std::path::Path;

/// Smallest step between slice positions, m (CONTACT: 0.001 mm).
const MIN_SLICE_STEP: f64 = 1e-6;

/// Reads a `.slcs` file and its slice files (relative to the `.slcs` file's folder); slice
/// positions, profiles and feature chord lengths of the result are in metres.
pub fn read_slcs(path: impl AsRef<Path>, opts: &ReadOptions) -> Result<SliceSet, IoError> {
    let path = path.as_ref();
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
        let x = scale * (u + offset) * 1e-3;
        if !x.is_finite() {
            return Err(err(ln, IoReason::NotFinite));
        }
        if let Some(Entry { x: prev, .. }) = entries.last() {
            if x - prev < MIN_SLICE_STEP {
                return Err(invalid(
                    ln,
                    format!(
                        "slice positions must increase: {:.4} mm after {:.4} mm",
                        x * 1e3,
                        prev * 1e3
                    ),
                ));
            }
        }
        check_inside(&name).map_err(|why| invalid(ln, why))?;
        entries.push(Entry { line: ln, x, name });
    }
    let u_of = |x: f64| x * 1e3 / scale - offset;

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
            features[j] = Some(v[1..].iter().map(|f| f * 1e-3).collect());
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
    let mut slices = Vec::with_capacity(nslc);
    let mut reversed = Vec::with_capacity(nslc);
    for (Entry { line: ln, x, name }, feats) in entries.into_iter().zip(features) {
        let file = dir.join(&name);
        let loaded = read_text(&file)
            .and_then(|t| super::load(&t, &file, None, &slice_opts))
            .map_err(|e| err(ln, IoReason::SliceFile(Box::new(e))))?;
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

/// Writes `set` as a `.slcs` file at `path` and one plain-table slice file per slice in the
/// folder named after the file's stem beside it (`<stem>/slice_001.txt`, ...); positions and
/// chord lengths in mm. Every file is written atomically, the `.slcs` file last. Features are
/// written when the slices have more than one (NFEAT 0 or 1 means "whole profile").
pub fn write_slcs(set: &SliceSet, path: impl AsRef<Path>) -> Result<(), IoError> {
    let path = path.as_ref();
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
    let nfeat_written = if nfeat > 1 { nfeat } else { 0 };
    let nparts = nfeat.saturating_sub(1);
    for &p in set.kinks.iter().chain(&set.accelerations) {
        if p < 1 || p >= nparts {
            return Err(invalid(format!(
                "part number {p} of a kink or acceleration does not lie between two of the {nparts} parts"
            )));
        }
    }
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .ok_or_else(|| invalid("the .slcs path has no file name".into()))?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let folder = dir.join(stem);
    std::fs::create_dir_all(&folder).map_err(|e| IoError::new(&folder, None, IoReason::Io(e)))?;
    let width = set.slices.len().to_string().len().max(3);
    let mut names = Vec::with_capacity(set.slices.len());
    for (k, s) in set.slices.iter().enumerate() {
        let name = format!("{stem}/slice_{:0width$}.txt", k + 1);
        let file = dir.join(&name);
        atomic_write(&file, plain_text(&s.profile).as_bytes())?;
        names.push(name);
    }
    let mut t = String::new();
    let _ = writeln!(t, "% frogbench slice set '{}'", set.name);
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
    for (s, name) in set.slices.iter().zip(&names) {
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
    atomic_write(path, t.as_bytes())
}

#[cfg(test)]
mod tests {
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
        assert!(dir.join("rt/slice_001.txt").is_file());
        assert!(dir.join("rt/slice_021.txt").is_file());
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
        format!(
            "% test\n 0.0 1.0  U_OFFSET, U_SCALE\n {nslc}  NSLC\n {nfeat} 0 0\n {intpol}\n{body}"
        )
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
            "bad.txt, line 3: unreadable number 'x'",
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
        assert_err(&e, "t.slcs", Some(1), "unreadable number 'abc'");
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
}
