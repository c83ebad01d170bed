//! Cubic interpolating splines along the track through sampled values or whole profiles: the
//! surface VI-Rail builds through the rail profiles of the thesis' crossing models ("third-order
//! interpolating spline functions", Paper C 4; profiles every 15 mm, Paper D Table D-1).
//!
//! The spline starts natural (zero second derivative at the first sample) and ends with zero
//! slope at the last one, section IV, where the nose becomes the plain rail: beyond IV the
//! thesis' models continue with constant rail profiles, so the surface joins them with a
//! continuous slope and the slope break of the height profile at IV is rounded within the
//! nose zone (docs/geometry.md section 3).

/// The knots of a spline along x and the factorised tridiagonal system of its second
/// derivatives, shared by every quantity sampled at those knots.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SplineKnots {
    x: Vec<f64>,
    /// Forward-eliminated upper diagonal (Thomas algorithm).
    c: Vec<f64>,
    /// Forward-eliminated pivots.
    piv: Vec<f64>,
}

impl SplineKnots {
    /// The knots `x` (m, strictly increasing, at least two).
    pub(crate) fn new(x: Vec<f64>) -> SplineKnots {
        let n = x.len();
        let (mut c, mut piv) = (vec![0.0; n], vec![1.0; n]);
        // Row 0: M0 = 0 (natural). Rows 1..n-1: h_{k-1} M_{k-1} / 6 + (h_{k-1} + h_k) M_k / 3
        // + h_k M_{k+1} / 6. Row n-1: h M_{n-2} / 6 + h M_{n-1} / 3 (end slope given).
        for k in 1..n {
            let hl = x[k] - x[k - 1];
            let (diag, upper) = if k + 1 < n {
                let hr = x[k + 1] - x[k];
                ((hl + hr) / 3.0, hr / 6.0)
            } else {
                (hl / 3.0, 0.0)
            };
            let lower = if k == 1 { 0.0 } else { hl / 6.0 };
            piv[k] = diag - lower * c[k - 1];
            c[k] = upper / piv[k];
        }
        SplineKnots { x, c, piv }
    }

    /// The knots, m.
    pub(crate) fn knots(&self) -> &[f64] {
        &self.x
    }

    /// Second derivatives at the knots of the spline through `y` (one value per knot) with
    /// zero slope at the last knot.
    pub(crate) fn second_derivatives(&self, y: &[f64]) -> Vec<f64> {
        let (x, n) = (&self.x, self.x.len());
        let mut m = vec![0.0; n];
        if n < 2 || y.len() != n {
            return m;
        }
        // Right-hand sides, forward elimination.
        for k in 1..n {
            let hl = x[k] - x[k - 1];
            let left = (y[k] - y[k - 1]) / hl;
            let rhs = if k + 1 < n {
                (y[k + 1] - y[k]) / (x[k + 1] - x[k]) - left
            } else {
                -left
            };
            let lower = if k == 1 { 0.0 } else { hl / 6.0 };
            m[k] = (rhs - lower * m[k - 1]) / self.piv[k];
        }
        for k in (1..n - 1).rev() {
            m[k] -= self.c[k] * m[k + 1];
        }
        m
    }

    /// Where `x` (m) lies: the interval `k` and the weights `(a, b, ca, cb)` with which the
    /// value is `a y_k + b y_{k+1} + ca M_k + cb M_{k+1}`. `None` outside the knots.
    pub(crate) fn weights(&self, x: f64) -> Option<(usize, [f64; 4])> {
        let n = self.x.len();
        if n < 2 || !(self.x[0] <= x && x <= self.x[n - 1]) {
            return None;
        }
        let k = self.x.partition_point(|&xk| xk <= x).clamp(1, n - 1) - 1;
        let h = self.x[k + 1] - self.x[k];
        let a = (self.x[k + 1] - x) / h;
        let b = 1.0 - a;
        let s = h * h / 6.0;
        Some((k, [a, b, (a * a * a - a) * s, (b * b * b - b) * s]))
    }

    /// Value and slope at `x` (m) of the spline through `y` with second derivatives `m`
    /// (constant beyond the knots).
    pub(crate) fn eval_d(&self, y: &[f64], m: &[f64], x: f64) -> (f64, f64) {
        let n = self.x.len().min(y.len());
        if n == 0 {
            return (0.0, 0.0);
        }
        if x <= self.x[0] {
            return (y[0], 0.0);
        }
        let Some((k, w)) = self.weights(x) else {
            return (y[n - 1], 0.0);
        };
        let h = self.x[k + 1] - self.x[k];
        let (a, b) = (w[0], w[1]);
        let v = a * y[k] + b * y[k + 1] + w[2] * m[k] + w[3] * m[k + 1];
        let d = (y[k + 1] - y[k]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m[k]
            + (3.0 * b * b - 1.0) / 6.0 * h * m[k + 1];
        (v, d)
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
    fn the_spline_reproduces_a_straight_line_away_from_the_clamped_end_and_its_knots() {
        // Data on a line: the natural start is exact; the zero end slope bends the last
        // intervals only, and the knots are interpolated exactly everywhere.
        let x: Vec<f64> = (0..=10).map(|i| i as f64 * 0.015).collect();
        let y: Vec<f64> = x.iter().map(|x| 2.0 + 0.5 * x).collect();
        let k = SplineKnots::new(x.clone());
        let m = k.second_derivatives(&y);
        for (xi, yi) in x.iter().zip(&y) {
            assert!((k.eval_d(&y, &m, *xi).0 - yi).abs() < 1e-14);
        }
        let (_, slope_end) = k.eval_d(&y, &m, 0.15);
        assert!(slope_end.abs() < 1e-12, "{slope_end}");
        // The natural spline's disturbance from the end condition decays by about
        // 2 - sqrt(3) = 0.268 per interval: 5 intervals from the end it is below 0.2 %.
        let (_, s) = k.eval_d(&y, &m, 0.0375);
        assert!((s - 0.5).abs() < 0.5 * 2e-3, "{s}");
    }

    #[test]
    fn the_spline_matches_a_cubic_with_the_same_end_conditions() {
        // y = x^3 - 3x^2 on [0, 2]: y'(2) = 0 but y''(0) = -6, so the natural start differs;
        // use y = x^3 - 3 x^2 + ... with y''(0) = 0: y = x^3 - 12 x on [0, 2] (y'(2) = 0).
        let x: Vec<f64> = vec![0.0, 0.3, 0.7, 1.0, 1.6, 2.0];
        let f = |x: f64| x * x * x - 12.0 * x;
        let y: Vec<f64> = x.iter().map(|&x| f(x)).collect();
        let k = SplineKnots::new(x);
        let m = k.second_derivatives(&y);
        for i in 0..=40 {
            let t = i as f64 * 0.05;
            let (v, d) = k.eval_d(&y, &m, t);
            assert!((v - f(t)).abs() < 1e-12, "{t}: {v}");
            assert!((d - (3.0 * t * t - 12.0)).abs() < 1e-11, "{t}: {d}");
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
