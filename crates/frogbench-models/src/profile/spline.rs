//! Natural cubic splines over a strictly increasing parameter, used for the smooth pieces of a
//! profile curve (between kinks and curvature breaks, never across them).

/// A natural cubic spline `v(t)` through `(t[k], v[k])`; units are those of the data.
#[derive(Debug, Clone, PartialEq)]
pub struct Cubic {
    t: Vec<f64>,
    v: Vec<f64>,
    /// Second derivatives at the nodes.
    m: Vec<f64>,
}

/// One interval of a [`Cubic`]: its end nodes `t`, width `h`, second derivatives `m` and
/// values `v` at the ends, read once for several evaluations on it.
#[derive(Debug, Clone, Copy)]
pub struct Span {
    t: [f64; 2],
    h: f64,
    m: [f64; 2],
    v: [f64; 2],
}

/// The weights `a = (t1 - t) / h` and `b = (t - t0) / h` of a parameter on a [`Span`].
#[derive(Clone, Copy)]
struct Weights {
    a: f64,
    b: f64,
}

impl Span {
    /// The node parameters at the span's ends.
    pub fn nodes(&self) -> [f64; 2] {
        self.t
    }

    /// The values at the span's ends: those of [`Span::value`] at [`Span::nodes`] (there the
    /// weights are exactly 1 and 0, so the cubic terms vanish), up to the sign of a zero.
    pub fn node_values(&self) -> [f64; 2] {
        self.v
    }

    #[inline(always)]
    fn weights(&self, t: f64) -> Weights {
        Weights {
            a: (self.t[1] - t) / self.h,
            b: (t - self.t[0]) / self.h,
        }
    }

    #[inline(always)]
    fn value_of(&self, w: Weights) -> f64 {
        let (Span { h, m, v, .. }, Weights { a, b }) = (*self, w);
        a * v[0] + b * v[1] + ((a * a * a - a) * m[0] + (b * b * b - b) * m[1]) * h * h / 6.0
    }

    #[inline(always)]
    fn slope_of(&self, w: Weights) -> f64 {
        let (Span { h, m, v, .. }, Weights { a, b }) = (*self, w);
        (v[1] - v[0]) / h + (-(3.0 * a * a - 1.0) * m[0] + (3.0 * b * b - 1.0) * m[1]) * h / 6.0
    }

    /// Value, first and second derivative with respect to the parameter at `t` (the cubic of
    /// this interval, extended beyond its ends).
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let w = self.weights(t);
        (
            self.value_of(w),
            self.slope_of(w),
            w.a * self.m[0] + w.b * self.m[1],
        )
    }

    /// The value of [`Span::eval`] alone (the same bits, without the derivatives).
    #[inline(always)]
    pub fn value(&self, t: f64) -> f64 {
        self.value_of(self.weights(t))
    }

    /// The value and first derivative of [`Span::eval`] (the same bits).
    #[inline(always)]
    pub fn value_slope(&self, t: f64) -> (f64, f64) {
        let w = self.weights(t);
        (self.value_of(w), self.slope_of(w))
    }
}

impl Cubic {
    /// Builds the natural spline; `t` must be strictly increasing and as long as `v` (>= 2).
    pub fn new(t: &[f64], v: &[f64]) -> Cubic {
        let n = t.len();
        debug_assert!(n >= 2 && v.len() == n);
        let mut m = vec![0.0; n];
        if n > 2 {
            // Tridiagonal system for the interior second derivatives (Thomas algorithm).
            let mut c = vec![0.0; n];
            let mut d = vec![0.0; n];
            for i in 1..n - 1 {
                let h0 = t[i] - t[i - 1];
                let h1 = t[i + 1] - t[i];
                let a = h0 / 6.0;
                let b = (h0 + h1) / 3.0;
                let cc = h1 / 6.0;
                let rhs = (v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0;
                let denom = b - a * c[i - 1];
                c[i] = cc / denom;
                d[i] = (rhs - a * d[i - 1]) / denom;
            }
            for i in (1..n - 1).rev() {
                m[i] = d[i] - c[i] * m[i + 1];
            }
        }
        Cubic {
            t: t.to_vec(),
            v: v.to_vec(),
            m,
        }
    }

    /// Parameter range `(t_first, t_last)`.
    pub fn range(&self) -> (f64, f64) {
        (self.t[0], self.t[self.t.len() - 1])
    }

    /// Index of the interval holding `t` (clamped to the ends).
    fn interval(&self, t: f64) -> usize {
        let n = self.t.len();
        match self.t.partition_point(|&tk| tk <= t) {
            0 => 0,
            k if k >= n => n - 2,
            k => k - 1,
        }
    }

    /// Value, first and second derivative with respect to the parameter at `t`; outside the
    /// range the end interval's cubic is extended.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let k = self.interval(t);
        self.eval_in(k, t)
    }

    /// As [`Cubic::eval`], on interval `k` (between nodes `k` and `k + 1`).
    #[inline]
    pub fn eval_in(&self, k: usize, t: f64) -> (f64, f64, f64) {
        self.span(k).eval(t)
    }

    /// The value of [`Cubic::eval_in`] alone (the same bits, without the derivatives).
    #[inline(always)]
    pub fn value_in(&self, k: usize, t: f64) -> f64 {
        self.span(k).value(t)
    }

    /// Interval `k` (between nodes `k` and `k + 1`).
    #[inline(always)]
    pub fn span(&self, k: usize) -> Span {
        Span {
            t: [self.t[k], self.t[k + 1]],
            h: self.t[k + 1] - self.t[k],
            m: [self.m[k], self.m[k + 1]],
            v: [self.v[k], self.v[k + 1]],
        }
    }

    /// The same spline with every value moved by `dv` (the second derivatives are unchanged).
    pub fn shifted(&self, dv: f64) -> Cubic {
        Cubic {
            t: self.t.clone(),
            v: self.v.iter().map(|v| v + dv).collect(),
            m: self.m.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_straight_line_exactly() {
        let t = [0.0, 1.0, 2.5, 4.0];
        let v: Vec<f64> = t.iter().map(|x| 2.0 * x - 1.0).collect();
        let s = Cubic::new(&t, &v);
        for &x in &[0.3, 1.7, 3.9] {
            let (val, d1, d2) = s.eval(x);
            assert!((val - (2.0 * x - 1.0)).abs() < 1e-12);
            assert!((d1 - 2.0).abs() < 1e-12);
            assert!(d2.abs() < 1e-12);
        }
    }

    #[test]
    fn partial_evaluations_have_the_bits_of_the_full_one() {
        // value_in and Span::value_slope feed the profiles' grid walk: they must give the
        // very bits of eval_in, also outside the interval.
        let t = [0.0, 0.7, 1.1, 2.5, 4.0];
        let v = [0.3, -1.2, 0.4, 2.9, 1.0];
        let s = Cubic::new(&t, &v);
        for k in 0..t.len() - 1 {
            for i in -3..=23 {
                let x = t[k] + f64::from(i) * 0.05 * (t[k + 1] - t[k]);
                let (val, d1, _) = s.eval_in(k, x);
                assert_eq!(s.value_in(k, x).to_bits(), val.to_bits());
                let (w, d) = s.span(k).value_slope(x);
                assert_eq!((w.to_bits(), d.to_bits()), (val.to_bits(), d1.to_bits()));
            }
        }
    }

    #[test]
    fn node_values_are_the_values_at_the_nodes() {
        // The grid walk reads an interval's end values from its nodes instead of evaluating
        // the cubic there: equal as numbers, on irregular nodes and curvatures of both signs.
        let t = [0.0, 0.37, 1.1, 1.15, 2.5, 4.0, 4.0001];
        let v = [0.3, -1.2, 0.4, 2.9, -0.0, 1e-9, 7.5];
        let s = Cubic::new(&t, &v);
        for k in 0..t.len() - 1 {
            let span = s.span(k);
            let ([ta, tb], [fa, fb]) = (span.nodes(), span.node_values());
            assert!(span.value(ta) == fa && span.value(tb) == fb, "interval {k}");
        }
    }

    #[test]
    fn interpolates_a_circle_with_small_curvature_error() {
        // Unit circle sampled every 1 degree: curvature 1 to 1e-3 in the interior.
        let n = 91;
        let t: Vec<f64> = (0..n).map(|i| (i as f64).to_radians()).collect();
        let y: Vec<f64> = t.iter().map(|a| a.cos()).collect();
        let z: Vec<f64> = t.iter().map(|a| a.sin()).collect();
        let (sy, sz) = (Cubic::new(&t, &y), Cubic::new(&t, &z));
        let a = 45.5_f64.to_radians();
        let (_, y1, y2) = sy.eval(a);
        let (_, z1, z2) = sz.eval(a);
        let kappa = (y1 * z2 - z1 * y2) / (y1 * y1 + z1 * z1).powf(1.5);
        assert!((kappa - 1.0).abs() < 1e-3, "kappa {kappa}");
    }
}
