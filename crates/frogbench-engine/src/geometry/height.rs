//! The crossing along the track: nose height profile, nose width and foot, blend towards the
//! rail head, wing-rail path and raise, all as smooth functions of `x` (m).
//!
//! Every quantity that shapes a cross-section is interpolated along `x` with the design's
//! interpolation (PCHIP by default: C1 and monotone between monotone data), and the blend
//! towards the rail head uses a C1 smoothstep, so the surface has no steps or dimples between
//! control sections and the contact does not chatter.

use super::interp::{smoothstep, Interp1};
use super::resolve::{ResolvedDesign, ResolvedSection};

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
    pub height: Interp1,
    /// Semi-ellipse only: foot half-width `a(x)` on the gauge line, m.
    pub foot: Option<Interp1>,
    /// Where the blend towards the rail head starts, m (III for the semi-ellipse, V for the
    /// B-spline); it ends at IV.
    pub blend_start: f64,
    /// Wing-rail raise, m, over x (0 at the knuckle).
    pub raise: Interp1,
    /// Half width of the rail head at the gauge line, m: the nose centre line at IV.
    pub head_half_width: f64,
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
        Longitudinal {
            alpha: d.alpha,
            flangeway: d.flangeway,
            x_knuckle: d.knuckle,
            x_end,
            height,
            foot,
            blend_start,
            raise,
            head_half_width,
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

    /// Blend weight towards the rail head (0 before the blend zone, 1 at IV).
    pub(crate) fn blend(&self, x: f64) -> f64 {
        smoothstep(self.blend_start, self.x_end, x)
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
