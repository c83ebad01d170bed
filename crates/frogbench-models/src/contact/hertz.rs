//! Hertz elliptic contact (Johnson, *Contact Mechanics*, 1985, section 4.2).
//!
//! The gap between the undeformed surfaces near the contact point is `h = A x^2 + B y^2` with
//! `x` the rolling direction, `y` lateral, and `A + B = (1/2)(sum of the principal curvatures of
//! both bodies)`, principal axes of both bodies assumed aligned (no yaw of the wheel relative to
//! the rail axes). The contact area is an ellipse whose LONGER semi-axis lies along the direction
//! of the SMALLER relative curvature. With `g = (short/long) <= 1`, `e^2 = 1 - g^2` and `A_s`,
//! `B_l` the smaller and larger curvature (Johnson eq. 4.39, 4.40):
//!
//! - `B_l / A_s = ((1/g^2) E(e) - K(e)) / (K(e) - E(e))`, solved for `g` by false position in
//!   `ln g` (no table lookup);
//! - `long^3 = 3 N (K - E) / (2 pi E* e^2 A_s)`, `short = g long`;
//! - `p0 = 3 N / (2 pi a b)`, `delta = p0 short K(e) / E*`, hence `N = c_h delta^1.5`.
//!
//! Non-convex case: if the smaller relative curvature is below a floor times the larger (default
//! [`MIN_CURVATURE_RATIO`], settable with [`HertzShape::with_min_ratio`]), including zero or
//! negative values (e.g. a concave wheel throat more conformal than the rail crown), it is
//! raised to the floor times the larger and the patch carries `conformal_fallback = true`. The
//! result is then only an order-of-magnitude estimate of a strongly non-Hertzian contact (at the
//! default floor the patch is about 68 times longer than wide), but it is finite and continuous
//! in the curvatures. Example: a wheel of radius 0.46 m on a conformal profile under 50 kN gets
//! a = 1.4 mm, b = 96 mm and p0 = 177 MPa, an artefact of the floor: read the flag before using
//! such patches for damage indices. Both curvatures `<= 0` is an error
//! ([`ContactError::NonConvex`]).

use super::elliptic::agm_ks;
use super::material::MaterialPair;
use super::ContactError;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, PI};

/// Floor of the ratio (smaller / larger) of the relative curvatures, see the module docs.
pub const MIN_CURVATURE_RATIO: f64 = 1e-3;

/// Principal relative curvatures in Johnson's convention, 1/m: the gap is `A x^2 + B y^2`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Curvatures {
    /// `A`, relative curvature in the rolling direction `x`, 1/m.
    pub a: f64,
    /// `B`, relative curvature in the lateral direction `y`, 1/m.
    pub b: f64,
}

fn curvature_of(radius: f64) -> Result<f64, ContactError> {
    if radius.is_nan() || radius == 0.0 {
        return Err(ContactError::BadRadius { value: radius });
    }
    Ok(1.0 / radius) // +-inf gives 0: flat
}

impl Curvatures {
    /// From `A` and `B` directly, 1/m (must be finite; convexity is checked by the solver).
    pub fn new(a: f64, b: f64) -> Result<Curvatures, ContactError> {
        for value in [a, b] {
            if !value.is_finite() {
                return Err(ContactError::BadCurvature { value });
            }
        }
        Ok(Curvatures { a, b })
    }

    /// From the principal radii of both bodies, m: `A = (1/r_w + 1/R_rx) / 2`,
    /// `B = (1/R_wy + 1/R_ry) / 2`. A radius is positive where the body is convex towards the
    /// other, negative where concave (a wheel throat), infinite where flat. Zero or NaN radii
    /// are errors.
    pub fn from_radii(
        wheel_rolling_radius: f64,
        wheel_lateral_radius: f64,
        rail_lateral_radius: f64,
        rail_longitudinal_radius: f64,
    ) -> Result<Curvatures, ContactError> {
        let a =
            0.5 * (curvature_of(wheel_rolling_radius)? + curvature_of(rail_longitudinal_radius)?);
        let b = 0.5 * (curvature_of(wheel_lateral_radius)? + curvature_of(rail_lateral_radius)?);
        Curvatures::new(a, b)
    }
}

/// The load-independent part of a Hertz solution: ellipse shape and contact stiffness for given
/// curvatures and material. Build once per geometry and evaluate [`HertzShape::patch`] per load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HertzShape {
    effective: Curvatures,
    e_star: f64,
    axis_ratio: f64,
    long_along_x: bool,
    c_h: f64,
    conformal_fallback: bool,
    /// `long = alpha (N / (E* A_s))^(1/3)`.
    alpha: f64,
    /// `K(e)`.
    k_e: f64,
    /// Smaller effective curvature `A_s`, 1/m.
    a_small: f64,
}

/// A Hertz contact patch (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HertzPatch {
    /// Semi-axis in the rolling direction `x`, m.
    pub a: f64,
    /// Lateral semi-axis `y`, m.
    pub b: f64,
    /// Peak pressure `3 N / (2 pi a b)`, Pa (0 for no load).
    pub p0: f64,
    /// Approach of distant points of the two bodies, m.
    pub delta: f64,
    /// Contact stiffness in `N = c_h delta^1.5`, N/m^1.5.
    pub c_h: f64,
    /// Normal load, N.
    pub load: f64,
    /// `true` if the conformal fallback was applied (see module docs).
    pub conformal_fallback: bool,
}

impl HertzPatch {
    /// Patch for the curvatures, material and normal load `load` (N, finite, >= 0).
    pub fn new(
        curv: Curvatures,
        material: &MaterialPair,
        load: f64,
    ) -> Result<HertzPatch, ContactError> {
        HertzShape::new(curv, material.e_star())?.patch(load)
    }

    /// Patch for a given approach `delta` (m, finite, >= 0): the load is `c_h delta^1.5`.
    pub fn from_penetration(
        curv: Curvatures,
        material: &MaterialPair,
        delta: f64,
    ) -> Result<HertzPatch, ContactError> {
        HertzShape::new(curv, material.e_star())?.from_penetration(delta)
    }

    /// Contact area `pi a b`, m^2.
    pub fn area(&self) -> f64 {
        PI * self.a * self.b
    }
}

/// `f(g) = B_l / A_s` for the axis ratio `g`, with `K(e)` and `S_e = (K - E) / (K e^2)`.
fn curvature_ratio(g: f64) -> (f64, f64, f64) {
    let (k, s_e) = agm_ks(g, (1.0 - g) * (1.0 + g));
    ((1.0 - s_e) / (g * g * s_e), k, s_e)
}

/// Solves `curvature_ratio(g) = q` for `q >= 1`; returns `(g, K, S_e)`.
fn solve_axis_ratio(q: f64) -> (f64, f64, f64) {
    if q <= 1.0 + 1e-15 {
        return (1.0, FRAC_PI_2, 0.5);
    }
    let ln_q = q.ln();
    // h(u) = ln f(e^u) - ln q decreases from +inf (u -> -inf) to -ln q (u = 0).
    let h = |u: f64| {
        let r = curvature_ratio(u.exp());
        (r.0.ln() - ln_q, r)
    };
    // Bracket, starting from the approximation g = q^(-2/3) (Greenwood).
    let (mut lo, mut hi) = (-ln_q * (2.0 / 3.0), 0.0);
    let (mut h_lo, mut last) = h(lo);
    let mut u = lo;
    let mut h_hi = -ln_q;
    let mut step = 0.5 * ln_q;
    while h_lo < 0.0 {
        (hi, h_hi) = (lo, h_lo);
        lo -= step;
        step *= 2.0;
        (h_lo, last) = h(lo);
        u = lo;
    }
    // Illinois false position on [lo, hi]; `last` holds the evaluation at `u`.
    let mut side = 0i8;
    for _ in 0..100 {
        u = (lo * h_hi - hi * h_lo) / (h_hi - h_lo);
        let hu;
        (hu, last) = h(u);
        if hu.abs() < 1e-15 || hi - lo < 1e-14 {
            break;
        }
        if hu > 0.0 {
            (lo, h_lo) = (u, hu);
            if side == 1 {
                h_hi *= 0.5;
            }
            side = 1;
        } else {
            (hi, h_hi) = (u, hu);
            if side == -1 {
                h_lo *= 0.5;
            }
            side = -1;
        }
    }
    (u.exp(), last.1, last.2)
}

impl HertzShape {
    /// Shape for the curvatures `curv` (1/m) and combined modulus `e_star` (Pa), with the
    /// conformal fallback at [`MIN_CURVATURE_RATIO`].
    pub fn new(curv: Curvatures, e_star: f64) -> Result<HertzShape, ContactError> {
        HertzShape::with_min_ratio(curv, e_star, MIN_CURVATURE_RATIO)
    }

    /// As [`HertzShape::new`] with the fallback floor `min_ratio` (dimensionless, in
    /// [1e-12, 1]) instead of [`MIN_CURVATURE_RATIO`]: the smaller relative curvature is raised
    /// to at least `min_ratio` times the larger.
    pub fn with_min_ratio(
        curv: Curvatures,
        e_star: f64,
        min_ratio: f64,
    ) -> Result<HertzShape, ContactError> {
        if !(1e-12..=1.0).contains(&min_ratio) {
            return Err(ContactError::BadAspectRatio { value: min_ratio });
        }
        let curv = Curvatures::new(curv.a, curv.b)?;
        if !(e_star.is_finite() && e_star > 0.0) {
            return Err(ContactError::BadMaterial {
                e: e_star,
                nu: f64::NAN,
            });
        }
        let big = curv.a.max(curv.b);
        if big <= 0.0 {
            return Err(ContactError::NonConvex {
                a: curv.a,
                b: curv.b,
            });
        }
        let floor = min_ratio * big;
        let small_raw = curv.a.min(curv.b);
        let fallback = small_raw < floor;
        let small = small_raw.max(floor);
        let long_along_x = curv.a <= curv.b;
        let effective = if long_along_x {
            Curvatures { a: small, b: big }
        } else {
            Curvatures { a: big, b: small }
        };
        let (g, k_e, s_e) = solve_axis_ratio(big / small);
        let alpha = (3.0 * k_e * s_e / (2.0 * PI)).cbrt();
        let c_h = (2.0 * PI * alpha / (3.0 * k_e)).powf(1.5) * e_star / small.sqrt();
        if !(c_h.is_finite() && c_h > 0.0) {
            // Only for curvatures or moduli near the limits of f64.
            return Err(ContactError::BadCurvature { value: small });
        }
        Ok(HertzShape {
            effective,
            e_star,
            axis_ratio: g,
            long_along_x,
            c_h,
            conformal_fallback: fallback,
            alpha,
            k_e,
            a_small: small,
        })
    }

    /// Curvatures actually used (after the conformal fallback), 1/m.
    pub fn effective(&self) -> Curvatures {
        self.effective
    }

    /// Combined modulus E*, Pa.
    pub fn e_star(&self) -> f64 {
        self.e_star
    }

    /// Ratio short / long semi-axis (dimensionless, in (0, 1]).
    pub fn axis_ratio(&self) -> f64 {
        self.axis_ratio
    }

    /// `true` if the long semi-axis lies along the rolling direction `x` (A <= B).
    pub fn long_along_x(&self) -> bool {
        self.long_along_x
    }

    /// Contact stiffness `c_h` in `N = c_h delta^1.5`, N/m^1.5.
    pub fn c_h(&self) -> f64 {
        self.c_h
    }

    /// `true` if the conformal fallback of the module docs was applied.
    pub fn conformal_fallback(&self) -> bool {
        self.conformal_fallback
    }

    /// The patch under the normal load `load`, N (finite, >= 0; 0 gives a point patch).
    pub fn patch(&self, load: f64) -> Result<HertzPatch, ContactError> {
        if !(load.is_finite() && load >= 0.0) {
            return Err(ContactError::BadLoad { value: load });
        }
        let (mut a, mut b, mut p0, mut delta) = (0.0, 0.0, 0.0, 0.0);
        if load > 0.0 {
            let long = self.alpha * (load / (self.e_star * self.a_small)).cbrt();
            let short = self.axis_ratio * long;
            p0 = 3.0 * load / (2.0 * PI * long * short);
            delta = 3.0 * load * self.k_e / (2.0 * PI * self.e_star * long);
            if !(long.is_finite() && short > 0.0 && p0.is_finite()) {
                // Only for loads or curvatures near the limits of f64.
                return Err(ContactError::BadLoad { value: load });
            }
            (a, b) = if self.long_along_x {
                (long, short)
            } else {
                (short, long)
            };
        }
        Ok(HertzPatch {
            a,
            b,
            p0,
            delta,
            c_h: self.c_h,
            load,
            conformal_fallback: self.conformal_fallback,
        })
    }

    /// The patch for the approach `delta`, m (finite, >= 0): load `c_h delta^1.5`.
    pub fn from_penetration(&self, delta: f64) -> Result<HertzPatch, ContactError> {
        if !(delta.is_finite() && delta >= 0.0) {
            return Err(ContactError::BadApproach { value: delta });
        }
        let mut p = self.patch(self.c_h * delta.powf(1.5))?;
        p.delta = delta; // exact, instead of the round trip
        Ok(p)
    }
}

#[cfg(test)]
#[path = "hertz_tests.rs"]
mod tests;
