//! One-dimensional interpolation along the track: piecewise linear; the shape-preserving
//! piecewise cubic Hermite interpolant (PCHIP, Fritsch and Carlson 1980, with the end slopes
//! and harmonic-mean interior slopes of Fritsch and Butland 1984, as in MATLAB's `pchip`); or
//! the thesis' construction, linear between the control sections, sampled at the profile
//! spacing and joined by a shape-preserving cubic through those samples (Paper C 4, Paper D
//! Table D-1).
//!
//! PCHIP is C1, never overshoots the data and is monotone wherever the data are (no dimples
//! between control sections, Paper C 5.4). Through the thesis' samples it is the linear
//! interpolation except within one sample interval of a control section, where it rounds the
//! slope break.

use super::design::Interpolation;
use super::spline::SplineKnots;

/// An interpolant through `(x[k], y[k])` with constant extension outside `[x_0, x_last]`.
/// Units are those of the data.
#[derive(Debug, Clone, PartialEq)]
pub struct Interp1 {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Slopes dy/dx at the knots (linear: unused zeros).
    d: Vec<f64>,
    method: Method,
}

#[derive(Debug, Clone, PartialEq)]
enum Method {
    Linear,
    Pchip,
    Spline(SplineKnots),
}

impl Interp1 {
    /// Builds the interpolant; `x` must be strictly increasing and as long as `y` (>= 1). The
    /// thesis' kind is linear between the knots here; [`Interp1::sampled`] adds its spline.
    pub fn new(x: &[f64], y: &[f64], kind: Interpolation) -> Interp1 {
        let n = x.len().min(y.len());
        let (x, y) = (x[..n].to_vec(), y[..n].to_vec());
        let (d, method) = match kind {
            Interpolation::Linear | Interpolation::Thesis => (vec![0.0; n], Method::Linear),
            Interpolation::Pchip => (pchip_slopes(&x, &y), Method::Pchip),
        };
        Interp1 { x, y, d, method }
    }

    /// The cubic interpolant through this interpolant's values at the knots of `samples`
    /// (shape-preserving, zero slope at the last sample; module `spline`).
    pub(crate) fn sampled(&self, samples: &SplineKnots) -> Interp1 {
        let x = samples.knots().to_vec();
        let y: Vec<f64> = x.iter().map(|&v| self.eval(v)).collect();
        let d = samples.slopes(&y);
        Interp1 {
            x,
            y,
            d,
            method: Method::Spline(samples.clone()),
        }
    }

    /// The knots.
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// The values at the knots.
    pub fn values(&self) -> &[f64] {
        &self.y
    }

    /// Value at `x` (constant beyond the end knots).
    pub fn eval(&self, x: f64) -> f64 {
        self.eval_d(x).0
    }

    /// Value and slope at `x`.
    pub fn eval_d(&self, x: f64) -> (f64, f64) {
        let n = self.x.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        if n == 1 || x <= self.x[0] {
            return (self.y[0], 0.0);
        }
        if x >= self.x[n - 1] {
            return (self.y[n - 1], 0.0);
        }
        let k = self.x.partition_point(|&xk| xk <= x).clamp(1, n - 1) - 1;
        let (x0, x1, y0, y1) = (self.x[k], self.x[k + 1], self.y[k], self.y[k + 1]);
        let h = x1 - x0;
        match &self.method {
            Method::Linear => {
                let s = (y1 - y0) / h;
                (y0 + s * (x - x0), s)
            }
            Method::Spline(knots) => knots.eval_d(&self.y, &self.d, x),
            Method::Pchip => {
                let t = (x - x0) / h;
                let (d0, d1) = (self.d[k] * h, self.d[k + 1] * h);
                let t2 = t * t;
                let t3 = t2 * t;
                let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
                let h10 = t3 - 2.0 * t2 + t;
                let h01 = -2.0 * t3 + 3.0 * t2;
                let h11 = t3 - t2;
                let v = h00 * y0 + h10 * d0 + h01 * y1 + h11 * d1;
                let dv = (6.0 * t2 - 6.0 * t) * y0
                    + (3.0 * t2 - 4.0 * t + 1.0) * d0
                    + (-6.0 * t2 + 6.0 * t) * y1
                    + (3.0 * t2 - 2.0 * t) * d1;
                (v, dv / h)
            }
        }
    }
}

/// Shape-preserving knot slopes dy/dx (Fritsch-Butland interior, three-point ends); `x`
/// strictly increasing, as long as `y`.
pub(crate) fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut d = vec![0.0; n];
    if n < 2 {
        return d;
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let del: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    if n == 2 {
        d[0] = del[0];
        d[1] = del[0];
        return d;
    }
    for k in 1..n - 1 {
        if del[k - 1] * del[k] > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            d[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
        }
    }
    d[0] = end_slope(h[0], h[1], del[0], del[1]);
    d[n - 1] = end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
    d
}

fn end_slope(h0: f64, h1: f64, del0: f64, del1: f64) -> f64 {
    let mut d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
    if d * del0 <= 0.0 {
        d = 0.0;
    } else if del0 * del1 <= 0.0 && d.abs() > (3.0 * del0).abs() {
        d = 3.0 * del0;
    }
    d
}

/// C1 ramp from 0 at `a` to 1 at `b` (cubic smoothstep; 0 before `a`, 1 after `b`).
pub(crate) fn smoothstep(a: f64, b: f64, x: f64) -> f64 {
    if x <= a {
        return 0.0;
    }
    if x >= b {
        return 1.0;
    }
    let t = (x - a) / (b - a);
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_and_pchip_interpolate_the_knots() {
        let x = [0.0, 1.0, 3.0, 4.0];
        let y = [-14.0, 4.0, 9.0, 14.0];
        for kind in [Interpolation::Linear, Interpolation::Pchip] {
            let f = Interp1::new(&x, &y, kind);
            for (a, b) in x.iter().zip(&y) {
                assert!((f.eval(*a) - b).abs() < 1e-12);
            }
            assert_eq!(f.eval(-1.0), -14.0);
            assert_eq!(f.eval(9.0), 14.0);
        }
        let f = Interp1::new(&x, &y, Interpolation::Linear);
        assert!((f.eval(2.0) - 6.5).abs() < 1e-12);
    }

    #[test]
    fn pchip_is_monotone_on_monotone_data_and_flat_on_plateaus() {
        let x = [0.0, 150.0, 300.0, 600.0, 1050.0];
        let y = [-14.0, 4.0, 9.0, 9.0, 14.0];
        let f = Interp1::new(&x, &y, Interpolation::Pchip);
        let mut prev = f64::NEG_INFINITY;
        for i in 0..=1050 {
            let v = f.eval(i as f64);
            assert!(v >= prev - 1e-12, "not monotone at {i}");
            prev = v;
        }
        // A plateau stays flat: no overshoot above 9 between 300 and 600.
        for i in 300..=600 {
            assert!((f.eval(i as f64) - 9.0).abs() < 1e-12);
        }
    }

    #[test]
    fn pchip_slope_is_continuous() {
        let x = [0.0, 1.0, 2.5, 4.0];
        let y = [0.0, 1.0, 1.5, 3.0];
        let f = Interp1::new(&x, &y, Interpolation::Pchip);
        for &k in &x[1..3] {
            let (_, a) = f.eval_d(k - 1e-9);
            let (_, b) = f.eval_d(k + 1e-9);
            assert!((a - b).abs() < 1e-6);
        }
    }

    #[test]
    fn smoothstep_ends() {
        assert_eq!(smoothstep(1.0, 2.0, 0.5), 0.0);
        assert_eq!(smoothstep(1.0, 2.0, 2.5), 1.0);
        assert!((smoothstep(1.0, 2.0, 1.5) - 0.5).abs() < 1e-15);
    }
}
