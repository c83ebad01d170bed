//! The crossing along the track: nose height profile, nose width and foot, blend towards the
//! rail head, wing-rail path and raise, all as smooth functions of `x` (m).
//!
//! Every quantity that shapes a cross-section is interpolated along `x` with the design's
//! construction. The thesis' (the default): linear between the control sections and a linear
//! blend towards the rail head, sampled at the profile spacing and joined by the
//! shape-preserving cubic the nose surface is built with (module `spline`), so the derived
//! quantities are those of the surface. PCHIP: C1 and monotone between monotone data, with a C1 smoothstep blend.
//! Linear: the control values joined by straight lines, the smoothstep blend.

use super::design::Interpolation;
use super::interp::{smoothstep, Interp1};
use super::resolve::{ResolvedDesign, ResolvedSection};
use super::spline::{sample_positions, SplineKnots};

/// Longitudinal description of a parametric crossing, SI.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Longitudinal {
    /// Crossing angle 1:alpha.
    pub alpha: f64,
    /// Flangeway, m.
    pub flangeway: f64,
    /// Knuckle position, m (negative).
    pub x_knuckle: f64,
    /// End of the nose (section IV), m.
    pub x_end: f64,
    /// Nose top above the gauge line, m, over x.
    pub height: Along,
    /// Semi-ellipse only: foot half-width `a(x)` on the gauge line, m.
    pub foot: Option<Along>,
    /// Where the blend towards the rail head starts, m (III for the semi-ellipse, V for the
    /// B-spline); it ends at IV.
    pub blend_start: f64,
    /// Wing-rail raise, m, over x (0 at the knuckle).
    pub raise: Along,
    /// Half width of the rail head at the gauge line, m: the nose centre line at IV.
    pub head_half_width: f64,
    /// The thesis' construction: the positions of the generated profiles that carry the nose
    /// surface's spline, from the first one whose top is above the gauge line to IV (`None`
    /// for the other constructions).
    pub surface: Option<SplineKnots>,
}

/// A quantity along x: its interpolant between the control sections and, in the thesis'
/// construction, the spline through its values at the profiles (which it follows from the
/// first profile on).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Along {
    control: Interp1,
    spline: Option<Interp1>,
}

impl Along {
    fn new(control: Interp1, knots: Option<&SplineKnots>) -> Along {
        let spline = knots.map(|k| control.sampled(k));
        Along { control, spline }
    }

    /// Value at `x` (m).
    pub(crate) fn eval(&self, x: f64) -> f64 {
        match &self.spline {
            Some(s) if x >= s.knots()[0] => s.eval(x),
            _ => self.control.eval(x),
        }
    }
}

impl Longitudinal {
    pub(crate) fn new(d: &ResolvedDesign, head_half_width: f64) -> Longitudinal {
        let xs = d.x_sections;
        let kind = d.interpolation;
        let height = Interp1::new(&xs, &d.heights, kind);
        let x_end = xs[4];
        let (foot, blend_start) = match d.section {
            ResolvedSection::SemiEllipse { a1, a2 } => {
                let kx = [xs[0], xs[1], xs[2], xs[4]];
                let ka = [0.0, a1, a2, head_half_width];
                (Some(Interp1::new(&kx, &ka, kind)), xs[2])
            }
            ResolvedSection::BSpline { .. } => (None, xs[3]),
        };
        let mut rx = vec![d.knuckle];
        rx.extend_from_slice(&xs);
        let mut rv = vec![0.0];
        rv.extend_from_slice(&d.wing_raise);
        let raise = Interp1::new(&rx, &rv, kind);
        // The thesis' profiles: those whose nose top is above the gauge line carry the surface
        // (below it the section is the flanks cut flat, of another point structure, and no
        // wheel reaches it); the wing raise is sampled at every profile from the knuckle on.
        let (surface, raise_knots) = if kind == Interpolation::Thesis {
            let all = sample_positions(&xs, d.profile_spacing);
            let first = all
                .iter()
                .position(|&x| x > 0.0 && height.eval(x) > 0.0)
                .unwrap_or(all.len() - 1)
                .min(all.len() - 2);
            let mut wx = vec![d.knuckle];
            wx.extend_from_slice(&all);
            (
                Some(SplineKnots::new(all[first..].to_vec())),
                Some(SplineKnots::new(wx)),
            )
        } else {
            (None, None)
        };
        Longitudinal {
            alpha: d.alpha,
            flangeway: d.flangeway,
            x_knuckle: d.knuckle,
            x_end,
            height: Along::new(height, surface.as_ref()),
            foot: foot.map(|f| Along::new(f, surface.as_ref())),
            blend_start,
            raise: Along::new(raise, raise_knots.as_ref()),
            head_half_width,
            surface,
        }
    }

    /// Nose width on the gauge line of the theoretical V, `x / alpha`, m.
    pub(crate) fn v_width(&self, x: f64) -> f64 {
        (x / self.alpha).max(0.0)
    }

    /// Lateral position of the nose centre line, m: the V's bisector (half its width),
    /// shifted in the blend zone by the small difference between the head's half width and
    /// the V's at IV, so that the nose at IV is the rail head exactly (the 54E1 head is
    /// 69.989 mm wide, the V 70 mm at 70 alpha: 5.3 micrometres).
    pub(crate) fn centre(&self, x: f64) -> f64 {
        let correction = self.head_half_width - 0.5 * self.v_width(self.x_end);
        0.5 * self.v_width(x) + self.blend(x) * correction
    }

    /// Half-width of the nose section's foot on the gauge line, m.
    pub(crate) fn foot_half_width(&self, x: f64) -> f64 {
        match &self.foot {
            Some(a) => a.eval(x).max(0.0),
            None => self.centre(x),
        }
    }

    /// Nose top above the gauge line, m.
    pub(crate) fn nose_height(&self, x: f64) -> f64 {
        self.height.eval(x)
    }

    /// Blend weight towards the rail head (0 before the blend zone, 1 at IV): linear in the
    /// thesis' construction (the control section and the rail head interpolated linearly,
    /// Paper C 4; the spline through the profiles rounds its ends), a C1 smoothstep otherwise.
    pub(crate) fn blend(&self, x: f64) -> f64 {
        if self.surface.is_some() {
            ((x - self.blend_start) / (self.x_end - self.blend_start)).clamp(0.0, 1.0)
        } else {
            smoothstep(self.blend_start, self.x_end, x)
        }
    }

    /// Running edge (gauge point) of the wing rail, m: 0 before the knuckle, then a straight
    /// line reaching the flangeway at TP (slope 1/alpha for the default knuckle), then
    /// parallel to the nose's field-side edge, `flangeway + x / alpha`.
    pub(crate) fn wing_edge(&self, x: f64) -> f64 {
        if x <= self.x_knuckle {
            0.0
        } else if x < 0.0 {
            self.flangeway * (x - self.x_knuckle) / (-self.x_knuckle)
        } else {
            self.flangeway + x / self.alpha
        }
    }

    /// Wing-rail raise above the nominal top, m.
    pub(crate) fn wing_raise(&self, x: f64) -> f64 {
        self.raise.eval(x)
    }
}
