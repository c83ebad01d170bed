//! One-polyline slices (nose rail, flangeway and wing rail in one curve per slice, the common
//! form of measured crossings) split into the nose-rail and wing-rail bodies at the groove
//! between them (docs/geometry.md 10).
//!
//! The groove of a slice is its deepest valley between two tops: at each point, the depth below
//! the lower of the highest points on either side of it; the deepest point is the groove bottom
//! and must lie at least [`MIN_GROOVE_DEPTH`] below both tops. Without feature positions, the
//! flangeway is the stretch of the curve around the bottom lying below half the groove depth:
//! what comes before it is the nose rail, what comes after it the wing rail. With feature
//! positions, the part holding the groove bottom is the flangeway (the same part in every slice),
//! the parts before it are the nose rail and those after it the wing rail. The flangeway is left
//! out of the bodies.
//!
//! A set as the field delivers it (no features) also holds slices of one rail head: the wing rail
//! alone before the nose tip, the nose alone after the wing rail ends, plain rail far from the
//! nose. Such a slice is the body it continues: starting from the slices that hold both rails,
//! each one-head slice takes the body of its already assigned neighbour towards them whose
//! lateral extent overlaps its own the most ([`Split`] reports the runs). A head that overlaps
//! none is refused, naming the slice; a body absent between slices that hold it is reported.
use super::measured::{chord_lengths as chord, MeasuredSource};
use super::{BodyKind, GeometryError};
use crate::profile::slices::{Slice, SliceSet};
use crate::units::to_mm;

/// Smallest depth of the groove below both tops, m (a flangeway is about 40 mm deep; a nose
/// rail's own crown has no valley at all).
pub const MIN_GROOVE_DEPTH: f64 = 0.010;

/// The groove bottom of a curve ordered from small y: its point index and depth, m.
pub fn groove(pts: &[[f64; 2]]) -> Option<(usize, f64)> {
    let n = pts.len();
    if n < 3 {
        return None;
    }
    let mut right = vec![f64::NEG_INFINITY; n];
    let mut acc = f64::NEG_INFINITY;
    for i in (0..n).rev() {
        acc = acc.max(pts[i][1]);
        right[i] = acc;
    }
    let mut left = f64::NEG_INFINITY;
    let mut best: Option<(usize, f64)> = None;
    for i in 0..n {
        left = left.max(pts[i][1]);
        let depth = left.min(right[i]) - pts[i][1];
        if best.is_none_or(|(_, d)| depth > d) {
            best = Some((i, depth));
        }
    }
    best
}

/// The measured source of a set of one-polyline slices: nose rail, flangeway (left out) and
/// wing rail, found from the groove of each slice (module documentation), and which slices hold
/// which bodies. Errors name the slice.
pub fn nose_and_wing(set: SliceSet) -> Result<(MeasuredSource, Split), GeometryError> {
    if set.slices.is_empty() {
        return Err(GeometryError::Slices {
            name: set.name.clone(),
            why: "no slices".into(),
        });
    }
    if set.slices[0].features.len() >= 2 {
        with_features(set)
    } else {
        field(set)
    }
}

/// What a slice of a one-polyline set holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SliceBodies {
    /// Nose rail and wing rail, split at the groove.
    Both,
    /// One rail head, taken as the nose rail.
    Nose,
    /// One rail head, taken as the wing rail.
    Wing,
}

impl SliceBodies {
    fn describe(self) -> &'static str {
        match self {
            SliceBodies::Both => "nose and wing rail",
            SliceBodies::Nose => "nose rail alone",
            SliceBodies::Wing => "wing rail alone",
        }
    }
}

/// Which slices of a one-polyline set hold which bodies, and what is odd about it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Split {
    /// Runs of consecutive slices holding the same bodies: first and last slice (0-based),
    /// their positions (m) and what they hold.
    pub runs: Vec<(usize, usize, f64, f64, SliceBodies)>,
    /// A body absent between slices that hold it, naming the slices.
    pub warnings: Vec<String>,
}

impl Split {
    /// One line per run for the engineer, slices numbered from 1, positions in mm.
    pub fn summary(&self) -> String {
        self.runs
            .iter()
            .map(|&(a, b, xa, xb, what)| {
                format!(
                    "slices {}-{} ({:.1} to {:.1} mm): {}",
                    a + 1,
                    b + 1,
                    to_mm(xa),
                    to_mm(xb),
                    what.describe()
                )
            })
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// Slice `k` for a message: its number from 1, position (mm) and file (the profile's name).
fn named(k: usize, s: &Slice) -> String {
    format!(
        "slice {} (x = {:.3} mm, '{}')",
        k + 1,
        to_mm(s.x),
        s.profile.name()
    )
}

fn slice_err(name: &str, k: usize, s: &Slice, why: String) -> GeometryError {
    GeometryError::Slices {
        name: name.to_string(),
        why: format!("{}: {why}", named(k, s)),
    }
}

/// Slices with feature positions: every slice holds nose and wing rail, the flangeway is the
/// part holding the groove bottom.
fn with_features(mut set: SliceSet) -> Result<(MeasuredSource, Split), GeometryError> {
    let name = set.name.clone();
    let mut groove_part: Option<usize> = None;
    for (k, s) in set.slices.iter_mut().enumerate() {
        let pts = s.profile.points();
        let cum = chord(pts);
        let (g, depth) = groove(pts).unwrap_or((0, 0.0));
        if depth < MIN_GROOVE_DEPTH {
            return Err(slice_err(&name, k, s, no_groove(depth)));
        }
        let f = &s.features;
        let part = (0..f.len() - 1)
            .find(|&j| f[j] >= 0.0 && f[j + 1] >= 0.0 && f[j] <= cum[g] && cum[g] <= f[j + 1]);
        let Some(part) = part else {
            return Err(slice_err(
                &name,
                k,
                s,
                format!(
                    "the groove bottom (chord {:.3} mm) lies in no part bounded by the slice's \
                     features",
                    to_mm(cum[g])
                ),
            ));
        };
        match groove_part {
            Some(p) if p != part => {
                return Err(slice_err(
                    &name,
                    k,
                    s,
                    format!(
                        "the groove lies in part {} here but in part {} of slice 1: the features \
                         do not mark the same parts in every slice",
                        part + 1,
                        p + 1
                    ),
                ))
            }
            _ => groove_part = Some(part),
        }
    }
    let nparts = set.slices[0].features.len() - 1;
    let fw = groove_part.unwrap_or(1);
    let part_kinds = (0..nparts)
        .map(|j| match j.cmp(&fw) {
            std::cmp::Ordering::Less => Some(BodyKind::NoseRail),
            std::cmp::Ordering::Equal => None,
            std::cmp::Ordering::Greater => Some(BodyKind::WingRail),
        })
        .collect();
    let n = set.slices.len();
    let split = Split {
        runs: vec![(
            0,
            n - 1,
            set.slices[0].x,
            set.slices[n - 1].x,
            SliceBodies::Both,
        )],
        warnings: Vec::new(),
    };
    let src = MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds,
        anchored: false,
        set,
    };
    Ok((src, split))
}

fn no_groove(depth: f64) -> String {
    format!(
        "no groove to split nose and wing rail at: the deepest valley between two tops is \
         {:.1} mm deep, at least {:.0} mm expected (a slice of the nose or wing rail alone? give \
         the set's `body`)",
        to_mm(depth),
        to_mm(MIN_GROOVE_DEPTH)
    )
}

/// One slice's heads: the chord range and lateral extent (m) of the nose part and of the wing
/// part, or of its one head.
#[derive(Debug, Clone, Copy)]
enum Heads {
    Two {
        nose: (f64, f64),
        wing: (f64, f64),
        nose_y: (f64, f64),
        wing_y: (f64, f64),
    },
    One {
        len: f64,
        y: (f64, f64),
    },
}

/// Lateral extent of the points whose chord length lies in `[a, b]`, m.
fn y_range(pts: &[[f64; 2]], cum: &[f64], a: f64, b: f64) -> (f64, f64) {
    pts.iter()
        .zip(cum)
        .filter(|(_, &c)| c >= a && c <= b)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (p, _)| {
            (lo.min(p[0]), hi.max(p[0]))
        })
}

fn overlap(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.1.min(b.1) - a.0.max(b.0)).max(0.0)
}

/// The heads of one slice without features.
fn heads(pts: &[[f64; 2]]) -> Option<Heads> {
    let cum = chord(pts);
    let len = cum[pts.len() - 1];
    let (g, depth) = groove(pts).unwrap_or((0, 0.0));
    if depth < MIN_GROOVE_DEPTH {
        return Some(Heads::One {
            len,
            y: y_range(pts, &cum, 0.0, len),
        });
    }
    let mid = pts[g][1] + 0.5 * depth;
    let a = (0..g)
        .rev()
        .find(|&i| pts[i][1] >= mid)
        .map(|i| cut(pts, &cum, i, mid))?;
    let b = (g + 1..pts.len())
        .find(|&i| pts[i][1] >= mid)
        .map(|i| cut(pts, &cum, i - 1, mid))?;
    Some(Heads::Two {
        nose: (0.0, a),
        wing: (b, len),
        nose_y: y_range(pts, &cum, 0.0, a),
        wing_y: y_range(pts, &cum, b, len),
    })
}

/// Slices as the field delivers them (no features): each slice holds both rails (split at the
/// groove) or one head, assigned to the body it continues (module documentation).
fn field(mut set: SliceSet) -> Result<(MeasuredSource, Split), GeometryError> {
    let name = set.name.clone();
    let mut found = Vec::with_capacity(set.slices.len());
    for (k, s) in set.slices.iter().enumerate() {
        let h = heads(s.profile.points())
            .ok_or_else(|| slice_err(&name, k, s, "the groove has no two sides".into()))?;
        found.push(h);
    }
    let Some(first) = found.iter().position(|h| matches!(h, Heads::Two { .. })) else {
        let deepest = set
            .slices
            .iter()
            .filter_map(|s| groove(s.profile.points()))
            .map(|(_, d)| d)
            .fold(0.0, f64::max);
        return Err(GeometryError::Slices {
            name,
            why: format!(
                "no slice holds both the nose and the wing rail (the deepest valley between two \
                 tops of any slice is {:.1} mm deep, at least {:.0} mm expected), so the \
                 slices cannot be told apart: a set of one rail (a nose or wing rail alone, a \
                 check rail, a stock rail)? give the set's `body`",
                to_mm(deepest),
                to_mm(MIN_GROOVE_DEPTH)
            ),
        });
    };
    let mut what: Vec<Option<SliceBodies>> = found
        .iter()
        .map(|h| matches!(h, Heads::Two { .. }).then_some(SliceBodies::Both))
        .collect();
    // Outward from the first slice holding both rails: after it, then before it.
    let order: Vec<(usize, usize)> = (first + 1..found.len())
        .map(|k| (k, k - 1))
        .chain((0..first).rev().map(|k| (k, k + 1)))
        .collect();
    for (k, from) in order {
        let Heads::One { y, .. } = found[k] else {
            continue;
        };
        let prev = what[from].unwrap_or(SliceBodies::Both);
        let (nose, wing) = match (found[from], prev) {
            (Heads::Two { nose_y, wing_y, .. }, _) => (overlap(y, nose_y), overlap(y, wing_y)),
            (Heads::One { y: py, .. }, SliceBodies::Nose) => (overlap(y, py), 0.0),
            (Heads::One { y: py, .. }, _) => (0.0, overlap(y, py)),
        };
        if nose <= 0.0 && wing <= 0.0 {
            return Err(slice_err(
                &name,
                k,
                &set.slices[k],
                format!(
                    "its rail head (y = {:.1} to {:.1} mm) lies beside every body of its \
                     neighbour, {}: a slice of another rail, or a misplaced slice?",
                    to_mm(y.0),
                    to_mm(y.1),
                    named(from, &set.slices[from])
                ),
            ));
        }
        what[k] = Some(if nose > wing {
            SliceBodies::Nose
        } else {
            SliceBodies::Wing
        });
    }
    let what: Vec<SliceBodies> = what
        .into_iter()
        .map(|w| w.unwrap_or(SliceBodies::Both))
        .collect();
    for (s, (h, w)) in set.slices.iter_mut().zip(found.iter().zip(&what)) {
        s.features = match (*h, *w) {
            (Heads::Two { nose, wing, .. }, _) => vec![nose.0, nose.1, wing.0, wing.1],
            (Heads::One { len, .. }, SliceBodies::Nose) => vec![0.0, len, -1.0, -1.0],
            (Heads::One { len, .. }, _) => vec![-1.0, -1.0, 0.0, len],
        };
    }
    let split = runs_of(&set, &what);
    let src = MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![Some(BodyKind::NoseRail), None, Some(BodyKind::WingRail)],
        anchored: true,
        set,
    };
    Ok((src, split))
}

/// The runs of slices holding the same bodies, and a warning for each body absent between
/// slices that hold it.
fn runs_of(set: &SliceSet, what: &[SliceBodies]) -> Split {
    let xs: Vec<f64> = set.slices.iter().map(|s| s.x).collect();
    let mut split = Split::default();
    let mut a = 0;
    for k in 1..=what.len() {
        if k == what.len() || what[k] != what[a] {
            split.runs.push((a, k - 1, xs[a], xs[k - 1], what[a]));
            a = k;
        }
    }
    for (body, holds) in [
        ("nose rail", SliceBodies::Nose),
        ("wing rail", SliceBodies::Wing),
    ] {
        let has: Vec<bool> = what
            .iter()
            .map(|&w| w == SliceBodies::Both || w == holds)
            .collect();
        let (Some(lo), Some(hi)) = (has.iter().position(|&h| h), has.iter().rposition(|&h| h))
        else {
            continue;
        };
        let mut k = lo;
        while k < hi {
            if has[k] {
                k += 1;
                continue;
            }
            let gap = k;
            while !has[k] {
                k += 1;
            }
            split.warnings.push(format!(
                "slice set '{}': the {body} is absent from {} to {} between slices that hold \
                 it; it is left out there",
                set.name,
                named(gap, &set.slices[gap]),
                named(k - 1, &set.slices[k - 1])
            ));
        }
    }
    split
}

/// Chord length where segment `i`..`i + 1` crosses height `z` (clamped to the segment).
fn cut(pts: &[[f64; 2]], cum: &[f64], i: usize, z: f64) -> f64 {
    let (z0, z1) = (pts[i][1], pts[i + 1][1]);
    let t = if z1 != z0 {
        ((z - z0) / (z1 - z0)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    cum[i] + t * (cum[i + 1] - cum[i])
}

#[cfg(test)]
#[path = "measured_split_tests.rs"]
mod tests;
