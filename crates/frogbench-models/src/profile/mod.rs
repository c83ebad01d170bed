//! Profiles: 2-D curves in the (y, z) plane of a wheel or a rail, in metres.
//!
//! Conventions (README "Data conventions", docs/geometry.md 14): `y` lateral, positive towards the
//! field side of the crossing-side rail; `z` vertical, up. A rail profile is the head contour with
//! the gauge point (14 mm below the top, on the gauge side) at `y = 0` and the nominal top at
//! `z = 0`. A wheel profile is in the tape-circle convention: `y = S` (0 at the tape circle, flange
//! at `y < 0`, flange back at `y = -70 mm`) and `z = -F(S)`, the height of the wheel surface above
//! the tape circle's lowest point, so that the flange tip of an S1002 wheel is at `z = -28 mm` and
//! the rolling radius is `r(y) = r0 - z(y)`.
//!
//! A profile is kept as the ordered points it was given (after normalisation) split into smooth
//! *pieces* at break points: kinks (jumps of the tangent) and curvature jumps of analytic
//! profiles. Each piece is a pair of natural cubic splines `y(t)`, `z(t)` in the chord-length
//! parameter `t`, so evaluation never smooths across a kink.

mod crossings;
pub mod rail;
pub mod s1002;
pub mod slices;
mod smooth;
mod spline;
pub mod wheel;

use crate::units::{from_mm, to_mm};
use crossings::check_self_intersection;
use serde::Serialize;
use spline::{Cubic, Span};
use thiserror::Error;

/// What a profile describes; decides which side of the curve is the running surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProfileKind {
    /// A wheel: its running surface is the lower envelope of the curve.
    Wheel,
    /// A rail: its running surface is the upper envelope of the curve.
    Rail,
}

impl ProfileKind {
    /// Whether a height `z` (m) of the curve lies on the running surface's side of `than`
    /// (m): above it for a rail, below it for a wheel (of several heights at one lateral
    /// position, the running surface is the one no other lies beyond).
    #[inline]
    fn beyond(self, z: f64, than: f64) -> bool {
        match self {
            ProfileKind::Rail => z > than,
            ProfileKind::Wheel => z < than,
        }
    }
}

/// Why a set of points is not an acceptable profile.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProfileError {
    /// A coordinate is NaN or infinite; `index` is the 0-based point number.
    #[error("point {index} is not a finite number")]
    NotFinite {
        /// Point index (0-based) in the input order.
        index: usize,
    },
    /// Fewer than 3 distinct points.
    #[error("a profile needs at least 3 distinct points, found {found}")]
    TooFewPoints {
        /// Number of distinct points found.
        found: usize,
    },
    /// Two non-adjacent segments cross.
    #[error("the curve intersects itself: segment {first} crosses segment {second}")]
    SelfIntersection {
        /// Index of the first segment (points `first`, `first + 1`).
        first: usize,
        /// Index of the second segment.
        second: usize,
    },
    /// A wheel profile whose tread is not a single-valued function of y.
    #[error("the wheel profile is not single-valued over the tread near y = {y_mm:.3} mm")]
    WheelNotSingleValued {
        /// Lateral position of the fold, mm.
        y_mm: f64,
    },
    /// A break index outside the point list.
    #[error("break index {index} is outside the {len} points")]
    BadBreak {
        /// The offending index.
        index: usize,
        /// Number of points.
        len: usize,
    },
}

/// Point of the running surface at one lateral position (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SurfacePoint {
    /// Lateral position, m.
    pub y: f64,
    /// Height of the surface, m.
    pub z: f64,
    /// Slope dz/dy (dimensionless).
    pub slope: f64,
    /// Curvature of the curve, 1/m: `z'' / (1 + z'^2)^1.5`, positive where the curve is convex
    /// seen from above (a rail crown has negative curvature, a wheel tread seen from below has
    /// positive curvature when convex towards the rail).
    pub curvature: f64,
}

/// Axis-aligned bounding box of a profile, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoundingBox {
    /// Smallest y, m.
    pub y_min: f64,
    /// Largest y, m.
    pub y_max: f64,
    /// Smallest z, m.
    pub z_min: f64,
    /// Largest z, m.
    pub z_max: f64,
}

#[derive(Debug, Clone, PartialEq)]
struct Piece {
    /// Index of the first point of the piece in `Profile::pts`.
    first: usize,
    y: Cubic,
    z: Cubic,
}

/// A wheel or rail profile: an ordered curve in (y, z), metres, with its smooth pieces.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    name: String,
    kind: ProfileKind,
    pts: Vec<[f64; 2]>,
    /// Interior point indices where one smooth piece ends and the next begins.
    breaks: Vec<usize>,
    pieces: Vec<Piece>,
}

/// The most points a resampling of one profile piece makes (500 m at 0.5 mm; a profile is
/// some 150 mm long): a cap, so that a step or a length from a bad file cannot ask for
/// unbounded memory.
pub const MAX_RESAMPLE: usize = 1_000_000;

/// Tangent-angle jump above which a break point counts as a kink, rad (0.5 degree).
pub const KINK_ANGLE: f64 = 0.5 * std::f64::consts::PI / 180.0;

impl Profile {
    /// Builds a profile from points in metres, ordered along the curve, with the indices of
    /// interior break points (kinks or curvature jumps). Consecutive duplicate points are
    /// dropped; a curve running from large to small `y` is reversed so that the first point is
    /// the gauge-side (small y) end.
    pub fn new(
        name: impl Into<String>,
        kind: ProfileKind,
        pts: Vec<[f64; 2]>,
        breaks: &[usize],
    ) -> Result<Profile, ProfileError> {
        let (keep, brk) = normalised(&pts, breaks)?;
        let pieces = build_pieces(&keep, &brk);
        let prof = Profile {
            name: name.into(),
            kind,
            pts: keep,
            breaks: brk,
            pieces,
        };
        if kind == ProfileKind::Wheel {
            prof.check_wheel_single_valued()?;
        }
        Ok(prof)
    }

    /// Whether `pts` (m) and `breaks` make a rail profile: the checks of [`Profile::new`] and
    /// its error, without building the profile's splines.
    pub fn check_rail(pts: &[[f64; 2]], breaks: &[usize]) -> Result<(), ProfileError> {
        normalised(pts, breaks).map(|_| ())
    }

    /// Builds a profile from points in millimetres (see [`Profile::new`]).
    pub fn from_mm(
        name: impl Into<String>,
        kind: ProfileKind,
        pts_mm: &[[f64; 2]],
        breaks: &[usize],
    ) -> Result<Profile, ProfileError> {
        let pts = pts_mm
            .iter()
            .map(|p| [from_mm(p[0]), from_mm(p[1])])
            .collect();
        Profile::new(name, kind, pts, breaks)
    }

    /// As [`Profile::new`], also splitting the curve where consecutive segments turn by more
    /// than `angle` radians (kink detection for measured data).
    pub fn with_detected_kinks(
        name: impl Into<String>,
        kind: ProfileKind,
        pts: Vec<[f64; 2]>,
        angle: f64,
    ) -> Result<Profile, ProfileError> {
        let mut breaks = Vec::new();
        for i in 1..pts.len().saturating_sub(1) {
            let a = (pts[i][1] - pts[i - 1][1]).atan2(pts[i][0] - pts[i - 1][0]);
            let b = (pts[i + 1][1] - pts[i][1]).atan2(pts[i + 1][0] - pts[i][0]);
            if wrap_angle(b - a).abs() > angle {
                breaks.push(i);
            }
        }
        Profile::new(name, kind, pts, &breaks)
    }

    /// The profile's name (file stem or library name).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Wheel or rail.
    pub fn kind(&self) -> ProfileKind {
        self.kind
    }

    /// The points, m, ordered from the gauge-side end.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.pts
    }

    /// The points in millimetres.
    pub fn points_mm(&self) -> Vec<[f64; 2]> {
        self.pts
            .iter()
            .map(|p| [to_mm(p[0]), to_mm(p[1])])
            .collect()
    }

    /// Interior break indices (piece boundaries).
    pub fn breaks(&self) -> &[usize] {
        &self.breaks
    }

    /// The break points where the tangent jumps by more than [`KINK_ANGLE`]: `(y, z, jump)`
    /// in m, m, rad.
    pub fn kinks(&self) -> Vec<[f64; 3]> {
        let mut out = Vec::new();
        for w in self.pieces.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let (_, ya, _) = a.y.eval(a.y.range().1);
            let (_, za, _) = a.z.eval(a.z.range().1);
            let (_, yb, _) = b.y.eval(0.0);
            let (_, zb, _) = b.z.eval(0.0);
            let jump = wrap_angle(zb.atan2(yb) - za.atan2(ya));
            if jump.abs() > KINK_ANGLE {
                let p = self.pts[b.first];
                out.push([p[0], p[1], jump]);
            }
        }
        out
    }

    /// Bounding box, m.
    pub fn bbox(&self) -> BoundingBox {
        let mut b = BoundingBox {
            y_min: f64::INFINITY,
            y_max: f64::NEG_INFINITY,
            z_min: f64::INFINITY,
            z_max: f64::NEG_INFINITY,
        };
        for p in &self.pts {
            b.y_min = b.y_min.min(p[0]);
            b.y_max = b.y_max.max(p[0]);
            b.z_min = b.z_min.min(p[1]);
            b.z_max = b.z_max.max(p[1]);
        }
        b
    }

    /// Total arc length of the polyline, m.
    pub fn length(&self) -> f64 {
        self.pts
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum()
    }

    /// The running surface at lateral position `y` (m): the upper envelope for a rail, the
    /// lower envelope for a wheel; `None` outside the profile's lateral extent.
    pub fn surface_at(&self, y: f64) -> Option<SurfacePoint> {
        let mut best: Option<SurfacePoint> = None;
        for (pi, piece) in self.pieces.iter().enumerate() {
            let last = self.piece_last(pi);
            for i in piece.first..last {
                let (y0, y1) = (self.pts[i][0], self.pts[i + 1][0]);
                if (y - y0) * (y - y1) > 0.0 || y0 == y1 {
                    continue;
                }
                let sp = self.solve_y(piece, i - piece.first, y);
                if best.as_ref().is_none_or(|b| self.kind.beyond(sp.z, b.z)) {
                    best = Some(sp);
                }
            }
        }
        best
    }

    /// The running-surface heights (m) at `y0 + i * dy` for `i in 0..n` (NaN where the
    /// profile has no surface), in one pass over the curve: O(points + n), the same values as
    /// [`Profile::z_at`] at each grid position (only the height is evaluated: no slope or
    /// curvature).
    pub fn envelope_on_grid(&self, y0: f64, dy: f64, n: usize) -> Vec<f64> {
        let mut out = vec![f64::NAN; n];
        self.walk_grid(y0, dy, n, |j, piece, k, ends, y| {
            let z = piece.z.value_in(k, solve_between(ends, y));
            // A finite spline gives finite heights, so NaN marks a position not yet reached.
            let slot = &mut out[j];
            if slot.is_nan() || self.kind.beyond(z, *slot) {
                *slot = z;
            }
        });
        out
    }

    /// The running surface at `y0 + i * dy` (m) for `i in 0..n` (`None` where the profile has
    /// no surface), in one pass over the curve: O(points + n), the same points as
    /// [`Profile::surface_at`] at each grid position.
    pub fn surface_on_grid(&self, y0: f64, dy: f64, n: usize) -> Vec<Option<SurfacePoint>> {
        let mut out: Vec<Option<SurfacePoint>> = vec![None; n];
        self.walk_grid(y0, dy, n, |j, piece, k, ends, y| {
            let v = self.surface_from(piece, k, solve_between(ends, y), y);
            if out[j].as_ref().is_none_or(|b| self.kind.beyond(v.z, b.z)) {
                out[j] = Some(v);
            }
        });
        out
    }

    /// The grid walk behind [`Profile::surface_on_grid`] and [`Profile::envelope_on_grid`]:
    /// `visit(j, piece, k, ends, y)` for every grid position `j` (at `y`, m) within interval
    /// `k` of `piece`, `ends` being the interval's end nodes and their `y` values (taken once
    /// per interval); of several values at one position the caller keeps the envelope's.
    fn walk_grid(
        &self,
        y0: f64,
        dy: f64,
        n: usize,
        mut visit: impl FnMut(usize, &Piece, usize, IntervalEnds, f64),
    ) {
        if dy.is_nan() || dy <= 0.0 || n == 0 {
            return;
        }
        for (pi, piece) in self.pieces.iter().enumerate() {
            let last = self.piece_last(pi);
            for i in piece.first..last {
                let (ya, yb) = (self.pts[i][0], self.pts[i + 1][0]);
                if ya == yb {
                    continue;
                }
                let (lo, hi) = (ya.min(yb), ya.max(yb));
                let i0 = ceil_index((lo - y0) / dy, n);
                // Below 0 exactly where its floor is; from 0 on the index's truncation is the
                // floor.
                let i1 = (hi - y0) / dy;
                if i1 < 0.0 {
                    continue;
                }
                let i1 = crate::num::clamp_index(i1, n - 1);
                if i0 > i1 {
                    continue;
                }
                let k = i - piece.first;
                let ends = IntervalEnds::of(&piece.y, k);
                for j in i0..=i1 {
                    visit(j, piece, k, ends, y0 + j as f64 * dy);
                }
            }
        }
    }

    /// Height of the running surface at `y`, m (see [`Profile::surface_at`]).
    pub fn z_at(&self, y: f64) -> Option<f64> {
        self.surface_at(y).map(|s| s.z)
    }

    /// All lateral positions (m, ascending) where the curve crosses the height `z` (m).
    pub fn crossings_at_height(&self, z: f64) -> Vec<f64> {
        let mut out = Vec::new();
        for (pi, piece) in self.pieces.iter().enumerate() {
            let last = self.piece_last(pi);
            for i in piece.first..last {
                let (z0, z1) = (self.pts[i][1], self.pts[i + 1][1]);
                if (z - z0) * (z - z1) > 0.0 || z0 == z1 {
                    continue;
                }
                let k = i - piece.first;
                let t = solve_between(IntervalEnds::of(&piece.z, k), z);
                out.push(piece.y.value_in(k, t));
            }
        }
        out.sort_by(f64::total_cmp);
        out.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        out
    }

    /// Width of the profile at height `z` (m): distance between the outermost crossings, m.
    pub fn width_at_height(&self, z: f64) -> Option<f64> {
        let c = self.crossings_at_height(z);
        (c.len() >= 2).then(|| c[c.len() - 1] - c[0])
    }

    /// The same curve resampled at a uniform arc-length step `ds` (m) within each piece,
    /// keeping every break point.
    pub fn resampled(&self, ds: f64) -> Profile {
        let ds = ds.max(1e-7);
        let mut pts = Vec::new();
        let mut breaks = Vec::new();
        for piece in &self.pieces {
            let (t0, t1) = piece.y.range();
            let n = crate::num::ceil_index((t1 - t0) / ds, MAX_RESAMPLE).max(1);
            if !pts.is_empty() {
                breaks.push(pts.len() - 1);
                pts.pop();
            }
            for j in 0..=n {
                let t = t0 + (t1 - t0) * j as f64 / n as f64;
                pts.push([piece.y.eval(t).0, piece.z.eval(t).0]);
            }
        }
        self.rebuilt(pts, &breaks)
    }

    /// A smoothed copy: each piece's points are replaced by the Whittaker smoother with
    /// second-difference penalty `lambda` (dimensionless; 0 returns the same points); the end
    /// points of each piece are kept fixed so kinks stay where they are.
    pub fn smoothed(&self, lambda: f64) -> Profile {
        if lambda <= 0.0 {
            return self.clone();
        }
        let mut pts = self.pts.clone();
        for (pi, piece) in self.pieces.iter().enumerate() {
            let last = self.piece_last(pi);
            smooth::whittaker_fixed_ends(&mut pts[piece.first..=last], lambda);
        }
        self.rebuilt(pts, &self.breaks.clone())
    }

    /// A copy moved by `(dy, dz)`, m (the splines are shifted, not rebuilt).
    pub fn translated(&self, dy: f64, dz: f64) -> Profile {
        Profile {
            name: self.name.clone(),
            kind: self.kind,
            pts: self.pts.iter().map(|p| [p[0] + dy, p[1] + dz]).collect(),
            breaks: self.breaks.clone(),
            pieces: self
                .pieces
                .iter()
                .map(|p| Piece {
                    first: p.first,
                    y: p.y.shifted(dy),
                    z: p.z.shifted(dz),
                })
                .collect(),
        }
    }

    /// A copy rotated by `angle` (rad, counter-clockwise in the y-z plane) about `(yc, zc)`, m.
    pub fn rotated(&self, angle: f64, yc: f64, zc: f64) -> Profile {
        let (s, c) = angle.sin_cos();
        let pts = self
            .pts
            .iter()
            .map(|p| {
                let (dy, dz) = (p[0] - yc, p[1] - zc);
                [yc + c * dy - s * dz, zc + s * dy + c * dz]
            })
            .collect();
        self.rebuilt(pts, &self.breaks.clone())
    }

    /// A copy mirrored about `y = 0`.
    pub fn mirrored_y(&self) -> Profile {
        let pts = self.pts.iter().map(|p| [-p[0], p[1]]).collect();
        self.rebuilt(pts, &self.breaks.clone())
    }

    /// A copy with another name.
    pub fn renamed(mut self, name: impl Into<String>) -> Profile {
        self.name = name.into();
        self
    }

    /// Rebuilds the pieces for transformed points; transformations of a valid profile stay
    /// valid, so only the ordering is normalised again.
    fn rebuilt(&self, mut pts: Vec<[f64; 2]>, breaks: &[usize]) -> Profile {
        let mut brk = breaks.to_vec();
        if pts[0][0] > pts[pts.len() - 1][0] {
            pts.reverse();
            let n = pts.len();
            brk = brk.into_iter().map(|b| n - 1 - b).collect();
            brk.sort_unstable();
        }
        let pieces = build_pieces(&pts, &brk);
        Profile {
            name: self.name.clone(),
            kind: self.kind,
            pts,
            breaks: brk,
            pieces,
        }
    }

    fn piece_last(&self, pi: usize) -> usize {
        self.pieces
            .get(pi + 1)
            .map_or(self.pts.len() - 1, |p| p.first)
    }

    /// Solves `y(t) = y` on interval `k` of a piece and evaluates the surface there.
    fn solve_y(&self, piece: &Piece, k: usize, y: f64) -> SurfacePoint {
        let t = solve_between(IntervalEnds::of(&piece.y, k), y);
        self.surface_from(piece, k, t, y)
    }

    /// The surface point at parameter `t` of interval `k` of a piece, at lateral position `y`.
    fn surface_from(&self, piece: &Piece, k: usize, t: f64, y: f64) -> SurfacePoint {
        let (_, y1, y2) = piece.y.eval_in(k, t);
        let (z, z1, z2) = piece.z.eval_in(k, t);
        let slope = z1 / y1;
        // Curvature of the curve as a graph z(y): (y' z'' - z' y'') / |y'|^3 * sign handling.
        let curvature = (y1 * z2 - z1 * y2) / (y1 * y1 + z1 * z1).powf(1.5) * y1.signum();
        SurfacePoint {
            y,
            z,
            slope,
            curvature,
        }
    }

    fn check_wheel_single_valued(&self) -> Result<(), ProfileError> {
        // Over the tread and flange (everything but the near-vertical flange back and the
        // field-side end) y must increase monotonically along the curve.
        let b = self.bbox();
        let lo = b.y_min + 2e-3;
        let hi = b.y_max - 2e-3;
        for w in self.pts.windows(2) {
            if w[1][0] < w[0][0] - 1e-9 && w[0][0] > lo && w[0][0] < hi {
                return Err(ProfileError::WheelNotSingleValued {
                    y_mm: to_mm(w[0][0]),
                });
            }
        }
        Ok(())
    }
}

/// The points of [`Profile::new`] checked (finite, breaks in range, three distinct points, no
/// self-intersection) and normalised (consecutive duplicates dropped, gauge-side end first),
/// with their interior breaks sorted: the points and breaks its pieces are built from.
fn normalised(
    pts: &[[f64; 2]],
    breaks: &[usize],
) -> Result<(Vec<[f64; 2]>, Vec<usize>), ProfileError> {
    for (index, p) in pts.iter().enumerate() {
        if !p[0].is_finite() || !p[1].is_finite() {
            return Err(ProfileError::NotFinite { index });
        }
    }
    for &b in breaks {
        if b >= pts.len() {
            return Err(ProfileError::BadBreak {
                index: b,
                len: pts.len(),
            });
        }
    }
    // Drop consecutive duplicates, remapping break indices.
    let mut keep: Vec<[f64; 2]> = Vec::with_capacity(pts.len());
    let mut map = vec![0usize; pts.len()];
    for (i, p) in pts.iter().enumerate() {
        // The distance is at least either coordinate difference, so points apart by 1e-12 m
        // in one coordinate need no distance.
        let dup = keep.last().is_some_and(|q| {
            let (dy, dz) = (q[0] - p[0], q[1] - p[1]);
            dy.abs() < 1e-12 && dz.abs() < 1e-12 && dy.hypot(dz) < 1e-12
        });
        if !dup {
            keep.push(*p);
        }
        map[i] = keep.len() - 1;
    }
    if keep.len() < 3 {
        return Err(ProfileError::TooFewPoints { found: keep.len() });
    }
    let mut brk: Vec<usize> = breaks.iter().map(|&b| map[b]).collect();
    if keep[0][0] > keep[keep.len() - 1][0] {
        keep.reverse();
        let n = keep.len();
        brk = brk.into_iter().map(|b| n - 1 - b).collect();
    }
    brk.retain(|&b| b > 0 && b + 1 < keep.len());
    brk.sort_unstable();
    brk.dedup();
    check_self_intersection(&keep)?;
    Ok((keep, brk))
}

/// Interval `k` of a spline `s`, its end nodes `ta`, `tb` and its values `fa`, `fb` there.
#[derive(Debug, Clone, Copy)]
struct IntervalEnds {
    span: Span,
    ta: f64,
    tb: f64,
    fa: f64,
    fb: f64,
}

impl IntervalEnds {
    fn of(s: &Cubic, k: usize) -> IntervalEnds {
        let span = s.span(k);
        let ([ta, tb], [fa, fb]) = (span.nodes(), span.node_values());
        IntervalEnds {
            span,
            ta,
            tb,
            fa,
            fb,
        }
    }
}

/// Finds `t` in `[ends.ta, ends.tb]` with `s(t) = target` (s monotone across the interval
/// ends) by safeguarded Newton iteration.
#[inline]
fn solve_between(ends: IntervalEnds, target: f64) -> f64 {
    let IntervalEnds {
        span,
        ta,
        tb,
        fa,
        fb,
    } = ends;
    let (mut lo, mut hi) = (ta, tb);
    let increasing = fb >= fa;
    let mut t = if fb != fa {
        ta + (target - fa) / (fb - fa) * (tb - ta)
    } else {
        0.5 * (ta + tb)
    };
    for _ in 0..30 {
        let (f, d) = span.value_slope(t);
        let r = f - target;
        if r.abs() < 1e-13 {
            break;
        }
        if (r > 0.0) == increasing {
            hi = t;
        } else {
            lo = t;
        }
        let mut next = if d != 0.0 { t - r / d } else { f64::NAN };
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        t = next;
    }
    t
}

fn build_pieces(pts: &[[f64; 2]], breaks: &[usize]) -> Vec<Piece> {
    let mut bounds = vec![0usize];
    bounds.extend_from_slice(breaks);
    bounds.push(pts.len() - 1);
    bounds
        .windows(2)
        .map(|w| {
            let seg = &pts[w[0]..=w[1]];
            let mut t = Vec::with_capacity(seg.len());
            let mut acc = 0.0;
            t.push(0.0);
            for q in seg.windows(2) {
                acc += (q[1][0] - q[0][0]).hypot(q[1][1] - q[0][1]);
                t.push(acc);
            }
            let ys: Vec<f64> = seg.iter().map(|p| p[0]).collect();
            let zs: Vec<f64> = seg.iter().map(|p| p[1]).collect();
            Piece {
                first: w[0],
                y: Cubic::new(&t, &ys),
                z: Cubic::new(&t, &zs),
            }
        })
        .collect()
}

/// [`crate::num::ceil_index`] without the library call: `x.ceil()` as an index in `0..=max`.
#[inline]
fn ceil_index(x: f64, max: usize) -> usize {
    // The truncation is the ceiling unless a fraction is left above it (x > 0).
    let i = crate::num::clamp_index(x, max);
    #[allow(clippy::cast_precision_loss)]
    let below = (i as f64) < x;
    if i < max && below {
        i + 1
    } else {
        i
    }
}

fn wrap_angle(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    (a + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arc(r: f64, n: usize) -> Vec<[f64; 2]> {
        // Upper half of a circle of radius r centred at (0, -r): a rail crown.
        (0..=n)
            .map(|i| {
                let a = std::f64::consts::PI * (0.25 + 0.5 * i as f64 / n as f64);
                [-r * a.cos(), -r + r * a.sin()]
            })
            .collect()
    }

    #[test]
    fn crown_arc_has_the_radius_as_curvature() {
        let p = Profile::new("arc", ProfileKind::Rail, arc(0.3, 200), &[]).unwrap();
        let s = p.surface_at(0.01).unwrap();
        // z = -r + sqrt(r^2 - y^2): curvature -1/r.
        let z_exact = -0.3 + (0.09_f64 - 1e-4).sqrt();
        assert!((s.z - z_exact).abs() < 1e-9, "z {}", s.z);
        assert!((s.curvature + 1.0 / 0.3).abs() < 1e-3, "k {}", s.curvature);
        assert!((s.slope - (-0.01 / (0.09_f64 - 1e-4).sqrt())).abs() < 1e-6);
    }

    #[test]
    fn reversed_input_is_normalised() {
        let mut pts = arc(0.3, 50);
        pts.reverse();
        let p = Profile::new("arc", ProfileKind::Rail, pts, &[10]).unwrap();
        assert!(p.points()[0][0] < p.points()[p.points().len() - 1][0]);
        assert_eq!(p.breaks(), &[40]);
    }

    #[test]
    fn kinks_are_reported_and_kept() {
        // A roof: two straight lines meeting at a 90 degree corner.
        let pts = vec![
            [-0.01, -0.01],
            [-0.005, -0.005],
            [0.0, 0.0],
            [0.005, -0.005],
            [0.01, -0.01],
        ];
        let p = Profile::new("roof", ProfileKind::Rail, pts, &[2]).unwrap();
        let k = p.kinks();
        assert_eq!(k.len(), 1);
        assert!((k[0][2].abs() - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        // No overshoot next to the kink: the surface is exactly the straight lines.
        let s = p.surface_at(-0.001).unwrap();
        assert!((s.z + 0.001).abs() < 1e-12 && (s.slope - 1.0).abs() < 1e-9);
        let s = p.surface_at(0.001).unwrap();
        assert!((s.z + 0.001).abs() < 1e-12 && (s.slope + 1.0).abs() < 1e-9);
    }

    #[test]
    fn rejects_bad_inputs() {
        let e = Profile::new("x", ProfileKind::Rail, vec![[0.0, 0.0], [1.0, 0.0]], &[]);
        assert_eq!(e.unwrap_err(), ProfileError::TooFewPoints { found: 2 });
        let e = Profile::new(
            "x",
            ProfileKind::Rail,
            vec![[0.0, 0.0], [1.0, f64::NAN], [2.0, 0.0]],
            &[],
        );
        assert_eq!(e.unwrap_err(), ProfileError::NotFinite { index: 1 });
        let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0], [2.0, 2.0]];
        let e = Profile::new("x", ProfileKind::Rail, bow, &[]);
        assert!(matches!(e, Err(ProfileError::SelfIntersection { .. })));
        let fold = vec![
            [0.0, 0.0],
            [0.01, 0.0],
            [0.02, 0.001],
            [0.015, 0.002],
            [0.03, 0.003],
        ];
        let e = Profile::new("x", ProfileKind::Wheel, fold, &[]);
        assert!(matches!(e, Err(ProfileError::WheelNotSingleValued { .. })));
    }

    #[test]
    fn the_rail_check_gives_the_result_of_a_build() {
        // Profile::check_rail must accept and refuse exactly what Profile::new does for a
        // rail, with the same error.
        let bow = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0], [2.0, 2.0]];
        let cases: Vec<(Vec<[f64; 2]>, Vec<usize>)> = vec![
            (arc(0.3, 200), vec![]),
            (arc(0.3, 60), vec![25]),
            (vec![[0.0, 0.0], [1.0, 0.0]], vec![]),
            (vec![[0.0, 0.0], [1.0, f64::NAN], [2.0, 0.0]], vec![]),
            (arc(0.3, 20), vec![20]),
            (
                vec![[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [1.0, 1e-13], [2.0, 1.0]],
                vec![1],
            ),
            (bow, vec![]),
        ];
        for (pts, breaks) in cases {
            let built = Profile::new("x", ProfileKind::Rail, pts.clone(), &breaks).map(|_| ());
            assert_eq!(Profile::check_rail(&pts, &breaks), built, "{pts:?}");
        }
    }

    #[test]
    fn translation_equals_a_rebuild() {
        let p = Profile::new("arc", ProfileKind::Rail, arc(0.3, 60), &[25]).unwrap();
        let t = p.translated(0.01, -0.002);
        let r = Profile::new("arc", ProfileKind::Rail, t.points().to_vec(), &[25]).unwrap();
        for y in [-0.05, 0.0, 0.012, 0.07] {
            let (a, b) = (t.surface_at(y).unwrap(), r.surface_at(y).unwrap());
            assert!((a.z - b.z).abs() < 1e-12 && (a.curvature - b.curvature).abs() < 1e-6);
        }
    }

    #[test]
    fn self_intersection_found_far_apart_in_the_point_list() {
        // A long zig-zag-free curve that loops back over its start at the end.
        let mut pts: Vec<[f64; 2]> = (0..200).map(|i| [i as f64 * 1e-3, 0.0]).collect();
        pts.push([0.199, 0.01]);
        pts.push([0.0005, -0.01]);
        let e = Profile::new("loop", ProfileKind::Rail, pts, &[]);
        // The closing segment (200) crosses z = 0 at y = 0.09975 m, inside segment 99.
        assert!(
            matches!(
                e,
                Err(ProfileError::SelfIntersection {
                    first: 99,
                    second: 200
                })
            ),
            "{e:?}"
        );
    }

    #[test]
    fn resampling_keeps_shape_and_breaks() {
        let p = Profile::new("arc", ProfileKind::Rail, arc(0.3, 40), &[20]).unwrap();
        let r = p.resampled(0.5e-3);
        assert_eq!(r.breaks().len(), 1);
        for y in [-0.05, 0.0, 0.07] {
            assert!((p.z_at(y).unwrap() - r.z_at(y).unwrap()).abs() < 1e-8);
        }
    }

    #[test]
    fn envelope_on_grid_equals_pointwise_evaluation() {
        let p = Profile::new("arc", ProfileKind::Rail, arc(0.3, 77), &[20, 50]).unwrap();
        let (y0, dy, n) = (-0.25, 0.7e-3, 720);
        let g = p.envelope_on_grid(y0, dy, n);
        for (i, z) in g.iter().enumerate() {
            let y = y0 + i as f64 * dy;
            match p.z_at(y) {
                Some(e) => assert!((z - e).abs() < 1e-12, "at {y}: {z} vs {e}"),
                None => assert!(z.is_nan(), "at {y}"),
            }
        }
    }

    #[test]
    fn width_at_height_of_a_circle() {
        let p = Profile::new("arc", ProfileKind::Rail, arc(0.3, 400), &[]).unwrap();
        let w = p.width_at_height(-0.01).unwrap();
        let exact = 2.0 * (0.09_f64 - 0.29_f64 * 0.29).sqrt();
        assert!((w - exact).abs() < 1e-9, "{w} vs {exact}");
    }

    #[test]
    fn smoothing_reduces_noise_and_keeps_ends() {
        let pts: Vec<[f64; 2]> = (0..101)
            .map(|i| {
                let y = i as f64 * 1e-3;
                let noise = if i % 2 == 0 { 1e-5 } else { -1e-5 };
                [y, if i == 0 || i == 100 { 0.0 } else { noise }]
            })
            .collect();
        let p = Profile::new("noisy", ProfileKind::Rail, pts, &[]).unwrap();
        let s = p.smoothed(10.0);
        assert!(s.z_at(0.05).unwrap().abs() < 2e-6);
        assert_eq!(s.points()[0], p.points()[0]);
    }
}
