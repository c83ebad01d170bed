//! The parametric crossing: rail bodies at any `x` from a [`ResolvedDesign`], and the derived
//! quantities of the design (nose width, nose and wing tops, flangeway, gauge change, VDBWN).

use super::head::HeadShape;
use super::height::Longitudinal;
use super::resolve::{ResolvedDesign, ResolvedSection};
use super::section::{half_section, Shape, N_HALF};
use super::spline::SplineKnots;
use super::{Body, BodyKind, CrossingGeometry, GeometryError, GAUGE_LINE_DEPTH};
use crate::profile::rail;
use crate::profile::{Profile, ProfileKind};
use crate::units::to_mm;

/// Longitudinal zone of the crossing (docs/geometry.md section 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Zone {
    /// `x < x_knuckle`: the closure rail.
    Closure,
    /// `x_knuckle <= x < 0`: the wing rail only.
    Throat,
    /// `0 <= x <= x_end`: nose rail and wing rail.
    Nose,
    /// `x > x_end`: plain rail.
    Plain,
}

/// Longitudinal step of the build-time check of the nose sections, m.
const CHECK_STEP: f64 = 5e-3;

/// Sampling step along the rail-head contour of the closure, wing and plain rail bodies, m.
/// The profile's cubic splines through points 0.5 mm apart on the head's arcs (radius 13 mm
/// and more) reproduce them within 0.01 micrometres; twice the rail library's default step
/// halves the cost of moving the wing rail in every call of `bodies_at`.
pub const RAIL_STEP: f64 = 0.5e-3;

/// Rigid placement of an upright body in the inclined track: `p -> R(theta) (p - c) + t`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Tilt {
    cos: f64,
    sin: f64,
    centre: [f64; 2],
    shift: [f64; 2],
}

impl Tilt {
    /// The inverse placement: track coordinates back to the upright design frame.
    fn invert(&self, p: [f64; 2]) -> [f64; 2] {
        let (dy, dz) = (p[0] - self.shift[0], p[1] - self.shift[1]);
        [
            self.cos * dy + self.sin * dz + self.centre[0],
            -self.sin * dy + self.cos * dz + self.centre[1],
        ]
    }

    fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        let (dy, dz) = (p[0] - self.centre[0], p[1] - self.centre[1]);
        [
            self.cos * dy - self.sin * dz + self.shift[0],
            self.sin * dy + self.cos * dz + self.shift[1],
        ]
    }
}

/// A parametric fixed common crossing built from a [`ResolvedDesign`]. Building precomputes the
/// rail heads and checks the nose section every 5 mm; [`CrossingGeometry::bodies_at`] then
/// evaluates the nose section at `x` directly (no table along the track).
#[derive(Debug, Clone)]
pub struct Crossing {
    design: ResolvedDesign,
    long: Longitudinal,
    shape: Shape,
    head: HeadShape,
    /// The rail head in track position (gauge point at y = 0, top at z = 0), inclined.
    rail: Profile,
    tilt: Option<Tilt>,
    /// The thesis' construction: the nose surface through the generated profiles.
    surface: Option<Surface>,
}

/// The nose surface of the thesis' construction: the generated profiles (their points in
/// track coordinates, all of one structure) and, per coordinate, the knot slopes of the cubic
/// along x through them (Paper C 4: "the 3D surface of the crossing rail was generated ... by
/// using the third-order interpolating spline functions"; module `spline`).
#[derive(Debug, Clone)]
struct Surface {
    knots: SplineKnots,
    /// Coordinates per profile, `[y0, z0, y1, z1, ...]`, m.
    values: Vec<Vec<f64>>,
    /// Slopes along x of each coordinate, per profile (dimensionless).
    slope: Vec<Vec<f64>>,
    breaks: Vec<usize>,
}

impl Surface {
    /// The surface through the profiles of `c` at the knots, or why a profile cannot be used.
    fn new(c: &Crossing, knots: SplineKnots) -> Result<Surface, GeometryError> {
        let mut values = Vec::with_capacity(knots.knots().len());
        let mut breaks = Vec::new();
        for &x in knots.knots() {
            let (pts, b) = c.nose_points(x);
            if values
                .first()
                .is_some_and(|v: &Vec<f64>| v.len() != 2 * pts.len())
            {
                return Err(GeometryError::Invalid {
                    variable: "x_mm".into(),
                    value: to_mm(x),
                    why: "the generated nose profile here has another point structure than \
                          the first one; choose another profile_spacing_mm"
                        .into(),
                });
            }
            breaks = b;
            values.push(pts.iter().flatten().copied().collect());
        }
        let width = values.first().map_or(0, Vec::len);
        let mut slope = vec![vec![0.0; width]; values.len()];
        let mut series = vec![0.0; values.len()];
        for j in 0..width {
            for (s, v) in series.iter_mut().zip(&values) {
                *s = v[j];
            }
            for (m, d) in slope.iter_mut().zip(knots.slopes(&series)) {
                m[j] = d;
            }
        }
        Ok(Surface {
            knots,
            values,
            slope,
            breaks,
        })
    }

    /// The profile points at `x` (m) (their breaks are `breaks`); `None` outside the
    /// profiles.
    fn at(&self, x: f64) -> Option<Vec<[f64; 2]>> {
        let (k, w) = self.knots.weights(x)?;
        let (v0, v1, m0, m1) = (
            &self.values[k],
            &self.values[k + 1],
            &self.slope[k],
            &self.slope[k + 1],
        );
        let pts = (0..v0.len() / 2)
            .map(|i| {
                let c = |j: usize| w[0] * v0[j] + w[1] * v1[j] + w[2] * m0[j] + w[3] * m1[j];
                [c(2 * i), c(2 * i + 1)]
            })
            .collect();
        Some(pts)
    }
}

impl Crossing {
    /// Builds the crossing of `design` (SI; its side limits are checked where it is resolved).
    pub fn new(design: &ResolvedDesign) -> Result<Crossing, GeometryError> {
        Crossing::from_resolved(design.clone())
    }

    /// As [`Crossing::new`], taking the design.
    pub fn from_resolved(design: ResolvedDesign) -> Result<Crossing, GeometryError> {
        let head = rail::head(design.rail.as_str())?;
        let shape = match design.section {
            ResolvedSection::SemiEllipse { .. } => Shape::SemiEllipse,
            ResolvedSection::BSpline { lambda, tan_gamma } => Shape::BSpline { lambda, tan_gamma },
        };
        let theta = design.inclination;
        let rail = head.track_profile(theta, RAIL_STEP)?;
        let tilt = if theta == 0.0 {
            None
        } else {
            // The same placement as RailHead::track_profile, for a body drawn upright with the
            // head's gauge point at the origin.
            let up = head.upright_profile(RAIL_STEP)?;
            let r_h = -up
                .crossings_at_height(-GAUGE_LINE_DEPTH)
                .first()
                .copied()
                .unwrap_or(-0.035);
            let rot = up.rotated(theta, 0.0, 0.0);
            let top = rot.bbox().z_max;
            let g = rot
                .crossings_at_height(top - GAUGE_LINE_DEPTH)
                .first()
                .copied()
                .unwrap_or(0.0);
            Some(Tilt {
                cos: theta.cos(),
                sin: theta.sin(),
                centre: [r_h, 0.0],
                shift: [-g, -top],
            })
        };
        let head_shape = HeadShape::new(head, GAUGE_LINE_DEPTH);
        let mut c = Crossing {
            long: Longitudinal::new(&design, head_shape.half_width),
            head: head_shape,
            design,
            shape,
            rail,
            tilt,
            surface: None,
        };
        if let Some(knots) = c.long.surface.clone() {
            c.surface = Some(Surface::new(&c, knots)?);
        }
        let n = crate::num::ceil_index(c.long.x_end / CHECK_STEP, crate::num::MAX_GRID);
        for i in 0..=n {
            let x = (i as f64 * CHECK_STEP).min(c.long.x_end);
            c.check_nose(x)?;
        }
        Ok(c)
    }

    /// The resolved design (SI) this crossing was built from.
    pub fn design(&self) -> &ResolvedDesign {
        &self.design
    }

    /// Knuckle position, m (negative).
    pub fn x_knuckle(&self) -> f64 {
        self.long.x_knuckle
    }

    /// End of the nose (section IV), m.
    pub fn x_end(&self) -> f64 {
        self.long.x_end
    }

    /// The zone `x` (m) lies in.
    pub fn zone(&self, x: f64) -> Zone {
        if x < self.long.x_knuckle {
            Zone::Closure
        } else if x < 0.0 {
            Zone::Throat
        } else if x <= self.long.x_end {
            Zone::Nose
        } else {
            Zone::Plain
        }
    }

    /// The nose half-section at `x` in the untilted design frame: `(r, z)` in m with `r` from
    /// the nose centre line and `z` above the gauge line, from the top to the foot (in the
    /// thesis' construction, of the surface through the generated profiles). `None` outside
    /// the nose zone or where the nose top is not above the gauge line.
    pub fn nose_half_section(&self, x: f64) -> Option<Vec<[f64; 2]>> {
        if self.zone(x) != Zone::Nose {
            return None;
        }
        let h = self.long.nose_height(x);
        let rf = self.long.foot_half_width(x);
        if h <= 0.0 || rf <= 0.0 {
            return None;
        }
        if let Some(pts) = self.surface.as_ref().and_then(|s| s.at(x)) {
            // The field-side half of the surface's profile: the top centre is the last point
            // of the mirrored half, after the gauge-side flank.
            let centre = self.head.flank.len() + N_HALF - 1;
            let (yc, zg) = (self.long.centre(x), -GAUGE_LINE_DEPTH);
            let half = pts.get(centre..=centre + N_HALF)?;
            return Some(
                half.iter()
                    .map(|&p| {
                        let q = self.tilt.as_ref().map_or(p, |t| t.invert(p));
                        [q[0] - yc, q[1] - zg]
                    })
                    .collect(),
            );
        }
        let mut out = Vec::with_capacity(N_HALF + 1);
        let beta = self.long.blend(x);
        half_section(self.shape, &self.head, h, rf, beta, &mut out);
        Some(out)
    }

    /// Running edge (gauge point) of the wing rail, m; `None` outside `x_knuckle..=x_end`.
    pub fn wing_edge(&self, x: f64) -> Option<f64> {
        matches!(self.zone(x), Zone::Throat | Zone::Nose).then(|| self.long.wing_edge(x))
    }

    /// The nose cross-section at `x` (m, `0 <= x <= x_end`) in track coordinates: in the
    /// thesis' construction the spline through the generated profiles, else the section built
    /// at `x`.
    pub fn nose_profile(&self, x: f64) -> Result<Profile, GeometryError> {
        self.with_nose_points(x, |pts, breaks| {
            Profile::new("nose", ProfileKind::Rail, pts, breaks)
        })
        .map_err(|source| nose_error(x, source))
    }

    /// The check of [`Crossing::nose_profile`] at `x` (m) and its error, without building the
    /// profile's splines.
    fn check_nose(&self, x: f64) -> Result<(), GeometryError> {
        self.with_nose_points(x, |pts, breaks| Profile::check_rail(&pts, breaks))
            .map_err(|source| nose_error(x, source))
    }

    /// `f` of the points and breaks of the nose cross-section at `x` (m): in the thesis'
    /// construction the spline through the generated profiles, else the section built at `x`.
    fn with_nose_points<T>(&self, x: f64, f: impl FnOnce(Vec<[f64; 2]>, &[usize]) -> T) -> T {
        // The surface's profiles share one point structure, so their breaks are kept once.
        match self.surface.as_ref().and_then(|s| Some((s.at(x)?, s))) {
            Some((pts, s)) => f(pts, &s.breaks),
            None => {
                let (pts, breaks) = self.nose_points(x);
                f(pts, &breaks)
            }
        }
    }

    /// The points and break indices of the nose cross-section built at `x` (m), in track
    /// coordinates.
    fn nose_points(&self, x: f64) -> (Vec<[f64; 2]>, Vec<usize>) {
        let l = &self.long;
        let h = l.nose_height(x);
        let rf = l.foot_half_width(x);
        let yc = l.centre(x);
        let zg = -GAUGE_LINE_DEPTH;
        let flank = &self.head.flank;
        let fb = &self.head.flank_breaks;
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(2 * (N_HALF + flank.len()) + 2);
        let mut breaks: Vec<usize> = Vec::with_capacity(2 * fb.len() + 2);
        if h > 0.0 && rf > 0.0 {
            let mut half = Vec::with_capacity(N_HALF + 1);
            half_section(self.shape, &self.head, h, rf, l.blend(x), &mut half);
            for (i, f) in flank.iter().enumerate().rev() {
                if fb.contains(&i) || i == 0 {
                    breaks.push(pts.len());
                }
                pts.push([yc - rf - f[0], zg + f[1]]);
            }
            for p in half[..N_HALF].iter().rev() {
                pts.push([yc - p[0], zg + p[1]]);
            }
            for p in &half[1..] {
                pts.push([yc + p[0], zg + p[1]]);
            }
            let foot = pts.len() - 1;
            breaks.push(foot);
            for (i, f) in flank.iter().enumerate().skip(1) {
                if fb.contains(&i) {
                    breaks.push(pts.len());
                }
                pts.push([yc + rf + f[0], zg + f[1]]);
            }
        } else {
            // The nose top is below the gauge line: the flanks cut flat at the top height.
            let cut = self.head.flank_dr(h);
            for (i, f) in flank.iter().enumerate().rev().filter(|(_, f)| f[1] < h) {
                if fb.contains(&i) {
                    breaks.push(pts.len());
                }
                pts.push([yc - rf - f[0], zg + f[1]]);
            }
            breaks.push(pts.len());
            pts.push([yc - rf - cut, zg + h]);
            pts.push([yc, zg + h]);
            breaks.push(pts.len());
            pts.push([yc + rf + cut, zg + h]);
            for (i, f) in flank.iter().enumerate().filter(|(_, f)| f[1] < h) {
                if fb.contains(&i) {
                    breaks.push(pts.len());
                }
                pts.push([yc + rf + f[0], zg + f[1]]);
            }
        }
        if let Some(t) = &self.tilt {
            for p in pts.iter_mut() {
                *p = t.apply(*p);
            }
        }
        (pts, breaks)
    }

    /// The wing-rail cross-section at `x` (m) in track coordinates.
    pub fn wing_profile(&self, x: f64) -> Profile {
        self.rail
            .translated(self.long.wing_edge(x), self.long.wing_raise(x))
            .renamed("wing")
    }
}

/// The error of a nose cross-section at `x` (m) that is no valid profile.
fn nose_error(x: f64, source: crate::profile::ProfileError) -> GeometryError {
    GeometryError::Profile {
        what: "nose",
        x_mm: to_mm(x),
        source,
    }
}

impl CrossingGeometry for Crossing {
    fn bodies_at(&self, x: f64) -> Vec<Body> {
        match self.zone(x) {
            Zone::Closure => vec![Body {
                kind: BodyKind::ClosureRail,
                profile: self.rail.clone(),
            }],
            Zone::Throat => vec![Body {
                kind: BodyKind::WingRail,
                profile: self.wing_profile(x),
            }],
            Zone::Nose => {
                let mut v = Vec::with_capacity(2);
                // Checked every 5 mm when built; a failure in between leaves the nose out
                // rather than panic.
                if let Ok(p) = self.nose_profile(x) {
                    v.push(Body {
                        kind: BodyKind::NoseRail,
                        profile: p,
                    });
                }
                v.push(Body {
                    kind: BodyKind::WingRail,
                    profile: self.wing_profile(x),
                });
                v
            }
            Zone::Plain => vec![Body {
                kind: BodyKind::PlainRail,
                profile: self.rail.clone(),
            }],
        }
    }

    fn x_range(&self) -> (f64, f64) {
        (self.long.x_knuckle, self.long.x_end)
    }

    /// `2 a(x)` for the semi-ellipse, `x / alpha` for the B-spline (m), on the gauge line;
    /// between V and IV it approaches the head width (69.989 mm for 54E1) instead of 70 mm.
    fn nose_width(&self, x: f64) -> Option<f64> {
        (self.zone(x) == Zone::Nose).then(|| 2.0 * self.long.foot_half_width(x))
    }

    /// The design's nose height minus 14 mm (m). With a rail inclination the nose is tilted
    /// with the through rail, and its top is measured on the tilted body instead.
    fn nose_top(&self, x: f64) -> Option<f64> {
        if self.zone(x) != Zone::Nose {
            return None;
        }
        match self.tilt {
            None => Some(self.long.nose_height(x) - GAUGE_LINE_DEPTH),
            Some(_) => self.nose_profile(x).ok().map(|p| p.bbox().z_max),
        }
    }

    /// The wing raise `d(x)` (m).
    fn wing_top(&self, x: f64) -> Option<f64> {
        matches!(self.zone(x), Zone::Throat | Zone::Nose).then(|| self.long.wing_raise(x))
    }

    /// Gap on the nominal gauge line between the nose's field-side foot and the (raised)
    /// wing rail's running edge (m; untilted design frame).
    fn flangeway(&self, x: f64) -> Option<f64> {
        if self.zone(x) != Zone::Nose {
            return None;
        }
        let l = &self.long;
        let wing = l.wing_edge(x) + self.head.edge_offset(-l.wing_raise(x));
        Some(wing - l.centre(x) - l.foot_half_width(x))
    }

    /// 0 on the closure and plain rail; on the nose `centre - a(x)` where the nose reaches
    /// above the gauge line (m); `None` in the throat and where the nose is below the line.
    fn gauge_change(&self, x: f64) -> Option<f64> {
        match self.zone(x) {
            Zone::Closure | Zone::Plain => Some(0.0),
            Zone::Throat => None,
            Zone::Nose => (self.long.nose_height(x) > 0.0)
                .then(|| self.long.centre(x) - self.long.foot_half_width(x)),
        }
    }
}
