//! A crossing made of measured (or exported) variable profiles: one or more [`SliceSet`]s, e.g.
//! a nose slice set and a wing slice set, used in place of the parametric crossing.
//!
//! Between slices each lateral part (the stretch of a slice profile between two consecutive
//! features) is resampled at equal fractions of its summed chord length and every coordinate of
//! every resampled point is interpolated along the track by the shape-preserving piecewise cubic
//! Hermite interpolant (PCHIP, Fritsch and Carlson 1980, slopes of Fritsch and Butland 1984:
//! [`super::interp`]) through the slices (`.slcs`: docs/geometry.md 14). Between two slices each
//! coordinate stays between its values at the two slices, whatever the spacing, so the surface
//! never rises above (or sinks below) the measured slices around it. A part is present in a
//! slice when both of its bounding features have a non-negative chord length, and along the track
//! only between slices where it is present; an absent part (or one whose kind is `None`, e.g. the
//! flangeway bottom) interrupts the profile, which splits it into bodies. Outside the slice range
//! the end slices continue unchanged.
//!
//! An interpolated body that is not a valid profile (it intersects itself) is repaired by taking
//! the nearer slice's body there; [`MeasuredCrossing::new`] checks every interval at its middle
//! and reports the repairs in [`MeasuredCrossing::warnings`], naming the slices. A slice that is
//! not a valid profile itself is refused.

use super::interp::pchip_slopes;
use super::{Body, BodyKind, CrossingGeometry, GeometryError};
use crate::profile::slices::SliceSet;
use crate::profile::{rail, Profile, ProfileKind};
use crate::units::to_mm;

/// Largest spacing of the resampled points along a part, m.
const RESAMPLE_STEP: f64 = 0.5e-3;

/// One slice set of a measured crossing and what its bodies are.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredSource {
    /// Kind of the bodies made from this slice set.
    pub kind: BodyKind,
    /// Optional kind per lateral part (as many as the set has parts); a body takes the kind of
    /// its first part, and a part of kind `None` (e.g. the flangeway bottom) is left out.
    /// Empty: every body is `kind`.
    pub part_kinds: Vec<Option<BodyKind>>,
    /// How points of a part correspond from slice to slice: `false` at equal fractions of the
    /// part's chord length (parts bounded by the file's features, or a whole profile);
    /// `true` at equal chord lengths from the part's gauge point (the smallest-y point
    /// 14 mm below its top), so that a body whose far side grows or shrinks between slices
    /// (a raised field-side part appearing, the nose's second leg ending) keeps its running
    /// top and gauge corner in step (bodies split from field slices).
    pub anchored: bool,
    /// The slices.
    pub set: SliceSet,
}

/// A crossing geometry interpolated from slice sets.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredCrossing {
    sets: Vec<SetModel>,
    range: (f64, f64),
    warnings: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
struct SetModel {
    kind: BodyKind,
    part_kinds: Vec<Option<BodyKind>>,
    name: String,
    xs: Vec<f64>,
    parts: Vec<Vec<Run>>,
}

/// A part over a run of consecutive slices where it is present.
#[derive(Debug, Clone, PartialEq)]
struct Run {
    /// Slice positions of the run, m.
    xs: Vec<f64>,
    /// Resampled points per slice of the run, m.
    pts: Vec<Vec<[f64; 2]>>,
    /// Slopes along x of every point coordinate per slice (PCHIP), m/m.
    d: Vec<Vec<[f64; 2]>>,
}

impl MeasuredCrossing {
    /// Builds the crossing from its slice sets (each with increasing slice positions and
    /// consistent feature counts).
    pub fn new(sources: Vec<MeasuredSource>) -> Result<MeasuredCrossing, GeometryError> {
        let mut sets = Vec::with_capacity(sources.len());
        let mut range = (f64::INFINITY, f64::NEG_INFINITY);
        if sources.is_empty() {
            return Err(GeometryError::Slices {
                name: String::new(),
                why: "no slice sets given".into(),
            });
        }
        let mut warnings = Vec::new();
        for src in sources {
            let m = SetModel::new(&src)?;
            m.check(&mut warnings)?;
            let (a, b) = varying(&src.set);
            range.0 = range.0.min(a);
            range.1 = range.1.max(b);
            sets.push(m);
        }
        Ok(MeasuredCrossing {
            sets,
            range,
            warnings,
        })
    }

    /// The repairs made while building (intervals between slices where the interpolated
    /// profile is not valid and the nearer slice is used), each naming the slices.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

impl SetModel {
    fn new(src: &MeasuredSource) -> Result<SetModel, GeometryError> {
        let set = &src.set;
        let err = |why: String| GeometryError::Slices {
            name: set.name.clone(),
            why,
        };
        if set.slices.is_empty() {
            return Err(err("no slices".into()));
        }
        let xs: Vec<f64> = set.slices.iter().map(|s| s.x).collect();
        if let Some(i) = xs
            .windows(2)
            .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(err(format!(
                "slice positions must increase: slice {} at {} m follows {} m",
                i + 2,
                xs[i + 1],
                xs[i]
            )));
        }
        let nfeat = set.slices[0].features.len();
        if let Some(i) = set.slices.iter().position(|s| s.features.len() != nfeat) {
            return Err(err(format!(
                "slice {} has {} features, slice 1 has {nfeat}",
                i + 1,
                set.slices[i].features.len()
            )));
        }
        let nparts = nfeat.saturating_sub(1).max(1);
        if !src.part_kinds.is_empty() && src.part_kinds.len() != nparts {
            return Err(err(format!(
                "{} part kinds given for {nparts} parts",
                src.part_kinds.len()
            )));
        }
        // Chord-length bounds of each part per slice (None: absent).
        let cum: Vec<Vec<f64>> = set.slices.iter().map(|s| cumulative(&s.profile)).collect();
        let bounds = |s: usize, j: usize| -> Option<(f64, f64)> {
            let len = *cum[s].last().unwrap_or(&0.0);
            if nfeat < 2 {
                return Some((0.0, len));
            }
            let f = &set.slices[s].features;
            let (a, b) = (f[j], f[j + 1]);
            if a < 0.0 || b < 0.0 {
                return None;
            }
            let (a, b) = (a.min(len), b.min(len));
            (b > a).then_some((a, b))
        };
        let mut parts = Vec::with_capacity(nparts);
        for j in 0..nparts {
            let present: Vec<Option<(f64, f64)>> = (0..xs.len()).map(|s| bounds(s, j)).collect();
            let longest = present
                .iter()
                .flatten()
                .map(|(a, b)| b - a)
                .fold(0.0, f64::max);
            let n =
                (crate::num::ceil_index(longest / RESAMPLE_STEP, crate::num::MAX_GRID) + 1).max(4);
            let mut runs = Vec::new();
            let mut s = 0;
            while s < xs.len() {
                if present[s].is_none() {
                    s += 1;
                    continue;
                }
                let start = s;
                while s < xs.len() && present[s].is_some() {
                    s += 1;
                }
                let pts: Vec<Vec<[f64; 2]>> = if src.anchored {
                    let run: Vec<PartSlice> = (start..s)
                        .map(|i| {
                            let ab = present[i].unwrap_or((0.0, 0.0));
                            (set.slices[i].profile.points(), cum[i].as_slice(), ab)
                        })
                        .collect();
                    resample_anchored(&run)
                } else {
                    (start..s)
                        .map(|i| {
                            let (a, b) = present[i].unwrap_or((0.0, 0.0));
                            resample(set.slices[i].profile.points(), &cum[i], a, b, n)
                        })
                        .collect()
                };
                let rx = xs[start..s].to_vec();
                let d = pchip_point_slopes(&rx, &pts);
                runs.push(Run { xs: rx, pts, d });
            }
            parts.push(runs);
        }
        Ok(SetModel {
            kind: src.kind,
            part_kinds: src.part_kinds.clone(),
            name: set.name.clone(),
            xs,
            parts,
        })
    }

    /// Refuses a slice whose bodies are not valid profiles; notes the intervals whose middle
    /// needs the repair of [`SetModel::bodies_at`].
    fn check(&self, warnings: &mut Vec<String>) -> Result<(), GeometryError> {
        for (i, &x) in self.xs.iter().enumerate() {
            if let Err(why) = self.try_bodies_at(x, &mut Vec::new()) {
                return Err(GeometryError::Slices {
                    name: self.name.clone(),
                    why: format!("slice {} (x = {:.3} mm): {why}", i + 1, to_mm(x)),
                });
            }
        }
        for (i, w) in self.xs.windows(2).enumerate() {
            let mid = 0.5 * (w[0] + w[1]);
            if let Err(why) = self.try_bodies_at(mid, &mut Vec::new()) {
                warnings.push(format!(
                    "slice set '{}': between slice {} (x = {:.3} mm) and slice {} (x = {:.3} mm) \
                     the interpolated profile is not valid ({why}); the nearer slice is used there",
                    self.name,
                    i + 1,
                    to_mm(w[0]),
                    i + 2,
                    to_mm(w[1])
                ));
            }
        }
        Ok(())
    }

    /// The bodies at `x`; where the interpolated profile is not valid, the nearer slice's.
    fn bodies_at(&self, x: f64, out: &mut Vec<Body>) {
        let x = x.clamp(self.xs[0], self.xs[self.xs.len() - 1]);
        let n0 = out.len();
        if self.try_bodies_at(x, out).is_err() {
            out.truncate(n0);
            let k = self.xs.partition_point(|&v| v < x).min(self.xs.len() - 1);
            let nearer = if k > 0 && x - self.xs[k - 1] < self.xs[k] - x {
                self.xs[k - 1]
            } else {
                self.xs[k]
            };
            // The slices themselves are valid (checked when built).
            let _ = self.try_bodies_at(nearer, out);
        }
    }

    fn try_bodies_at(&self, x: f64, out: &mut Vec<Body>) -> Result<(), String> {
        let mut cur: Vec<[f64; 2]> = Vec::new();
        let mut breaks: Vec<usize> = Vec::new();
        let mut first_part = 0;
        for (j, runs) in self.parts.iter().enumerate() {
            let dropped = self.part_kinds.get(j).is_some_and(|k| k.is_none());
            match runs.iter().find_map(|r| r.eval(x)).filter(|_| !dropped) {
                Some(p) => {
                    if cur.is_empty() {
                        first_part = j;
                        cur = p;
                    } else {
                        // Joint of two parts: one point, a profile break.
                        let last = cur.len() - 1;
                        cur[last] = [
                            0.5 * (cur[last][0] + p[0][0]),
                            0.5 * (cur[last][1] + p[0][1]),
                        ];
                        breaks.push(last);
                        cur.extend_from_slice(&p[1..]);
                    }
                }
                None => self.finish(&mut cur, &mut breaks, first_part, out)?,
            }
        }
        self.finish(&mut cur, &mut breaks, first_part, out)
    }

    fn finish(
        &self,
        cur: &mut Vec<[f64; 2]>,
        breaks: &mut Vec<usize>,
        part: usize,
        out: &mut Vec<Body>,
    ) -> Result<(), String> {
        if cur.is_empty() {
            return Ok(());
        }
        let pts = std::mem::take(cur);
        let kind = self
            .part_kinds
            .get(part)
            .copied()
            .flatten()
            .unwrap_or(self.kind);
        let profile = Profile::new("slices", ProfileKind::Rail, pts, breaks);
        breaks.clear();
        out.push(Body {
            kind,
            profile: profile.map_err(|e| e.to_string())?,
        });
        Ok(())
    }
}

impl Run {
    /// The part's points at `x`, or `None` outside the run.
    fn eval(&self, x: f64) -> Option<Vec<[f64; 2]>> {
        let n = self.xs.len();
        let (x0, x1) = (self.xs[0], self.xs[n - 1]);
        if n == 1 {
            return ((x - x0).abs() < 1e-12).then(|| self.pts[0].clone());
        }
        if x < x0 || x > x1 {
            return None;
        }
        let s = self.xs.partition_point(|&v| v <= x).clamp(1, n - 1) - 1;
        let h = self.xs[s + 1] - self.xs[s];
        let t = (x - self.xs[s]) / h;
        let (t2, t3) = (t * t, t * t * t);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = (t3 - 2.0 * t2 + t) * h;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = (t3 - t2) * h;
        let (p0, p1, d0, d1) = (&self.pts[s], &self.pts[s + 1], &self.d[s], &self.d[s + 1]);
        Some(
            (0..p0.len())
                .map(|k| {
                    let c = |q: usize| {
                        h00 * p0[k][q] + h10 * d0[k][q] + h01 * p1[k][q] + h11 * d1[k][q]
                    };
                    [c(0), c(1)]
                })
                .collect(),
        )
    }
}

impl CrossingGeometry for MeasuredCrossing {
    fn bodies_at(&self, x: f64) -> Vec<Body> {
        let mut out = Vec::new();
        for s in &self.sets {
            s.bodies_at(x, &mut out);
        }
        out
    }

    fn x_range(&self) -> (f64, f64) {
        self.range
    }
}

/// The range of a set's slices where its geometry changes, m: from the last of the slices equal
/// to the first to the first of those equal to the last (a field set starts and ends with
/// copies of one plain-rail slice, tens of metres apart, which the end slices continue anyway).
fn varying(set: &SliceSet) -> (f64, f64) {
    let s = &set.slices;
    let n = s.len();
    let same = |i: usize, j: usize| {
        let (a, b) = (&s[i], &s[j]);
        a.profile.points() == b.profile.points()
            && a.profile.breaks() == b.profile.breaks()
            && a.features == b.features
    };
    let a = (1..n).take_while(|&i| same(i, 0)).last().unwrap_or(0);
    let b = (0..n - 1)
        .rev()
        .take_while(|&i| same(i, n - 1))
        .last()
        .unwrap_or(n - 1);
    (s[a].x, s[b.max(a)].x)
}

/// Summed chord length at each point of the profile, m.
fn cumulative(p: &Profile) -> Vec<f64> {
    chord_lengths(p.points())
}

/// Summed chord length at each point of a polyline, m.
pub(super) fn chord_lengths(pts: &[[f64; 2]]) -> Vec<f64> {
    let mut c = Vec::with_capacity(pts.len());
    let mut acc = 0.0;
    c.push(0.0);
    for w in pts.windows(2) {
        acc += (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
        c.push(acc);
    }
    c
}

/// `n` points at equal chord-length steps from `a` to `b` along the polyline `pts`.
fn resample(pts: &[[f64; 2]], cum: &[f64], a: f64, b: f64, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|j| point_at(pts, cum, a + (b - a) * j as f64 / (n - 1) as f64))
        .collect()
}

/// One slice's part: the slice's polyline, its summed chord lengths (m) and the part's chord
/// range (m).
type PartSlice<'a> = (&'a [[f64; 2]], &'a [f64], (f64, f64));

/// Points of one part over a run of slices (each slice's polyline, its summed chord lengths and
/// the part's chord range), corresponding at equal chord lengths from the part's gauge point
/// (the first point, from the part's start, [`rail::GAUGE_POINT_DEPTH`] below its top; the
/// start when it does not reach that deep), at most [`RESAMPLE_STEP`] apart over the union of
/// the slices' ranges; where a slice's part is shorter, it is continued straight down from its
/// end point (below the running surface, so that no point is repeated and no surface made up).
fn resample_anchored(run: &[PartSlice]) -> Vec<Vec<[f64; 2]>> {
    let anchors: Vec<f64> = run
        .iter()
        .map(|&(pts, cum, (a, b))| gauge_chord(pts, cum, a, b))
        .collect();
    let (lo, hi) = run
        .iter()
        .zip(&anchors)
        .fold((0.0f64, 0.0f64), |(lo, hi), (&(_, _, (a, b)), &s0)| {
            (lo.min(a - s0), hi.max(b - s0))
        });
    let n = (crate::num::ceil_index((hi - lo) / RESAMPLE_STEP, crate::num::MAX_GRID) + 1).max(4);
    run.iter()
        .zip(&anchors)
        .map(|(&(pts, cum, (a, b)), &s0)| {
            (0..n)
                .map(|j| {
                    let t = lo + (hi - lo) * j as f64 / (n - 1) as f64;
                    // Beyond the part's ends: straight down from the end point, inside the
                    // rail, never a running surface.
                    let s = s0 + t;
                    let p = point_at(pts, cum, s.clamp(a, b));
                    [p[0], p[1] - (a - s).max(s - b).max(0.0)]
                })
                .collect()
        })
        .collect()
}

/// Chord length of the part `[a, b]`'s gauge point: where the polyline, from `a`, first reaches
/// [`rail::GAUGE_POINT_DEPTH`] below the part's highest point (`a` when it never does).
fn gauge_chord(pts: &[[f64; 2]], cum: &[f64], a: f64, b: f64) -> f64 {
    let inside = |k: usize| cum[k] >= a && cum[k] <= b;
    let top = (0..pts.len())
        .filter(|&k| inside(k))
        .map(|k| pts[k][1])
        .fold(f64::NEG_INFINITY, f64::max);
    let level = top - rail::GAUGE_POINT_DEPTH;
    let first = (0..pts.len()).find(|&k| inside(k));
    let Some(first) = first else { return a };
    if pts[first][1] >= level {
        return a;
    }
    for k in first + 1..pts.len() {
        if !inside(k) {
            break;
        }
        let (z0, z1) = (pts[k - 1][1], pts[k][1]);
        if z1 >= level {
            let t = if z1 > z0 {
                (level - z0) / (z1 - z0)
            } else {
                0.0
            };
            return (cum[k - 1] + t * (cum[k] - cum[k - 1])).clamp(a, b);
        }
    }
    a
}

/// The point at summed chord length `s` along the polyline `pts`.
fn point_at(pts: &[[f64; 2]], cum: &[f64], s: f64) -> [f64; 2] {
    let k = cum.partition_point(|&c| c <= s).clamp(1, cum.len() - 1);
    let (c0, c1) = (cum[k - 1], cum[k]);
    let t = if c1 > c0 { (s - c0) / (c1 - c0) } else { 0.0 };
    let (p, q) = (pts[k - 1], pts[k]);
    [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
}

/// PCHIP slopes along x of every point coordinate (`pts[slice][point]`), m/m.
fn pchip_point_slopes(xs: &[f64], pts: &[Vec<[f64; 2]>]) -> Vec<Vec<[f64; 2]>> {
    let np = pts.first().map_or(0, |p| p.len());
    let mut d = vec![vec![[0.0; 2]; np]; xs.len()];
    let mut series = vec![0.0; xs.len()];
    for k in 0..np {
        for q in 0..2 {
            for (v, p) in series.iter_mut().zip(pts) {
                *v = p[k][q];
            }
            for (ds, slope) in d.iter_mut().zip(pchip_slopes(xs, &series)) {
                ds[k][q] = slope;
            }
        }
    }
    d
}

#[cfg(test)]
#[path = "measured_tests.rs"]
mod tests;
