//! Cubic interpolation along the track through the generated profiles of the thesis'
//! construction (Paper C 4: "the 3D surface of the crossing rail was generated in the VI-Rail
//! package by using the third-order interpolating spline functions"; profiles every 15 mm,
//! Paper D Table D-1), point by point.
//!
//! The interpolant is the shape-preserving piecewise cubic (PCHIP: Fritsch-Butland slopes)
//! through the profiles, with zero slope at the last one, section IV, where the plain rail
//! continues ("1050 ~: constant rail profile", Table D-1). Between profiles of a straight stretch
//! of the linear construction it is that straight line; each slope break at a control section is
//! rounded within one profile interval on either side, without overshoot. The C2 cubic spline
//! through the same profiles rings after every slope break (a 0.14 mm bump after section II on
//! Paper C's optimum, which the wheel hit) and can carry crown points across each other, so it
//! is not used (docs/geometry.md section 3).

use super::interp::pchip_slopes;

/// The knots of the interpolation along x, shared by every quantity sampled at them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SplineKnots {
    x: Vec<f64>,
}

impl SplineKnots {
    /// The knots `x` (m, strictly increasing, at least two).
    pub(crate) fn new(x: Vec<f64>) -> SplineKnots {
        SplineKnots { x }
    }

    /// The knots, m.
    pub(crate) fn knots(&self) -> &[f64] {
        &self.x
    }

    /// Knot slopes dy/dx of the interpolant through `y` (one value per knot): shape-preserving,
    /// zero at the last knot.
    pub(crate) fn slopes(&self, y: &[f64]) -> Vec<f64> {
        let mut d = pchip_slopes(&self.x, y);
        if let Some(last) = d.last_mut() {
            *last = 0.0;
        }
        d
    }

    /// Where `x` (m) lies: the interval `k` and the weights `w` with which the value is
    /// `w0 y_k + w1 y_{k+1} + w2 d_k + w3 d_{k+1}` (cubic Hermite). `None` outside the knots.
    pub(crate) fn weights(&self, x: f64) -> Option<(usize, [f64; 4])> {
        let n = self.x.len();
        if n < 2 || !(self.x[0] <= x && x <= self.x[n - 1]) {
            return None;
        }
        let k = self.x.partition_point(|&xk| xk <= x).clamp(1, n - 1) - 1;
        let h = self.x[k + 1] - self.x[k];
        let t = (x - self.x[k]) / h;
        let (t2, t3) = (t * t, t * t * t);
        Some((
            k,
            [
                2.0 * t3 - 3.0 * t2 + 1.0,
                -2.0 * t3 + 3.0 * t2,
                (t3 - 2.0 * t2 + t) * h,
                (t3 - t2) * h,
            ],
        ))
    }

    /// Value and slope at `x` (m) of the interpolant through `y` with knot slopes `d`
    /// (constant beyond the knots).
    pub(crate) fn eval_d(&self, y: &[f64], d: &[f64], x: f64) -> (f64, f64) {
        let n = self.x.len().min(y.len());
        if n == 0 {
            return (0.0, 0.0);
        }
        if x < self.x[0] {
            return (y[0], 0.0);
        }
        let Some((k, w)) = self.weights(x) else {
            return (y[n - 1], 0.0);
        };
        let h = self.x[k + 1] - self.x[k];
        let t = (x - self.x[k]) / h;
        let v = w[0] * y[k] + w[1] * y[k + 1] + w[2] * d[k] + w[3] * d[k + 1];
        let dv = ((6.0 * t * t - 6.0 * t) * (y[k] - y[k + 1])) / h
            + (3.0 * t * t - 4.0 * t + 1.0) * d[k]
            + (3.0 * t * t - 2.0 * t) * d[k + 1];
        (v, dv)
    }
}

/// Sample positions along the nose: every control section, and each interval between them
/// divided into equal parts no longer than `spacing` (m). `xs` increasing.
pub(crate) fn sample_positions(xs: &[f64], spacing: f64) -> Vec<f64> {
    let mut out = vec![xs[0]];
    for w in xs.windows(2) {
        let n = crate::num::ceil_index((w[1] - w[0]) / spacing - 1e-9, 10_000).max(1);
        for i in 1..=n {
            out.push(if i == n {
                w[1]
            } else {
                w[0] + (w[1] - w[0]) * i as f64 / n as f64
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_stretches_stay_straight_and_a_slope_break_is_rounded_without_overshoot() {
        // Linear data with a break at 0.15 (slope 0.1 then 0.02), sampled every 15 mm, and
        // flat beyond the last knot.
        let x: Vec<f64> = (0..=20).map(|i| i as f64 * 0.015).collect();
        let f = |x: f64| {
            if x < 0.15 {
                0.1 * x
            } else {
                0.015 + 0.02 * (x - 0.15)
            }
        };
        let y: Vec<f64> = x.iter().map(|&v| f(v)).collect();
        let k = SplineKnots::new(x.clone());
        let d = k.slopes(&y);
        let mut prev = f64::NEG_INFINITY;
        for i in 0..=3000 {
            let t = i as f64 * 1e-4;
            let (v, _) = k.eval_d(&y, &d, t);
            // Monotone, and between the neighbouring knots' values: no overshoot.
            assert!(v >= prev - 1e-15, "{t}");
            prev = v;
            // Exact away from the break and the clamped end (one interval each side).
            if (t < 0.135 || (0.165..=0.285).contains(&t)) && t > 0.015 {
                assert!((v - f(t)).abs() < 1e-15, "{t}: {v} {}", f(t));
            }
        }
        for (a, b) in x.iter().zip(&y) {
            assert!((k.eval_d(&y, &d, *a).0 - b).abs() < 1e-15);
        }
        assert_eq!(k.eval_d(&y, &d, 0.3).1, 0.0);
    }

    #[test]
    fn the_slope_is_that_of_the_hermite_cubic() {
        let x = vec![0.0, 0.3, 0.7, 1.0];
        let y = vec![0.0, 0.5, 0.6, 1.2];
        let k = SplineKnots::new(x);
        let d = k.slopes(&y);
        for i in 1..100 {
            let t = i as f64 * 0.01;
            let (a, s) = k.eval_d(&y, &d, t);
            let b = k.eval_d(&y, &d, t + 1e-7).0;
            assert!(((b - a) / 1e-7 - s).abs() < 1e-5, "{t}");
        }
    }

    #[test]
    fn samples_include_every_control_section() {
        let s = sample_positions(&[0.0, 0.12, 0.24, 0.48, 0.864], 0.015);
        for c in [0.0, 0.12, 0.24, 0.48, 0.864] {
            assert!(s.contains(&c));
        }
        assert!(s
            .windows(2)
            .all(|w| w[1] > w[0] && w[1] - w[0] <= 0.015 + 1e-12));
        assert_eq!(sample_positions(&[0.0, 0.15, 0.3], 0.015).len(), 21);
    }
}
