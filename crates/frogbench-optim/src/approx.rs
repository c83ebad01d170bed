//! Multiplicative approximations `F(x) = a0 prod_i y_i^a_i - s` (Paper B eq. 11) fitted by
//! weighted least squares in log variables, where `y` is `x` mapped to positive values and `s`
//! a shift that makes the response positive.

use super::DesignVariable;
use serde::{Deserialize, Serialize};

/// The affine map of the design variables to positive values `y_i = x_i + o_i`: variables with
/// a positive lower bound are kept (`o_i = 0`, so a monomial in `x` is fitted exactly); a
/// variable whose bounds include 0 or negatives (lambda in [-0.2, 1]) gets
/// `o_i = -lower + offset * range`, mapping its range to `[offset R, (1 + offset) R]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariableMap {
    /// The offsets `o_i`.
    pub offsets: Vec<f64>,
}

impl VariableMap {
    /// The map for `vars` with the given `offset` (fraction of the range, > 0).
    pub fn new(vars: &[DesignVariable], offset: f64) -> Self {
        let offsets = vars
            .iter()
            .map(|v| {
                if v.lower > 0.0 {
                    0.0
                } else {
                    -v.lower + offset * v.range()
                }
            })
            .collect();
        Self { offsets }
    }

    /// `z_i = ln(y_i) = ln(x_i + o_i)`.
    pub fn to_log(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .zip(&self.offsets)
            .map(|(x, o)| (x + o).ln())
            .collect()
    }

    /// The inverse of [`VariableMap::to_log`].
    pub fn from_log(&self, z: &[f64]) -> Vec<f64> {
        z.iter()
            .zip(&self.offsets)
            .map(|(z, o)| z.exp() - o)
            .collect()
    }
}

/// A fitted multiplicative approximation `F(x) = a0 prod_i y_i^a_i - shift`, `y` from the
/// [`VariableMap`]; kept in the history so that a workbench can redraw it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Monomial {
    /// `ln a0`.
    pub ln_a0: f64,
    /// The exponents `a_i`.
    pub exponents: Vec<f64>,
    /// The shift `s >= 0` added to the response before the fit.
    pub shift: f64,
    /// Weighted RMS residual of the fit in log space (a relative error of the shifted response).
    pub rms_log_residual: f64,
}

impl Monomial {
    /// The approximation at log variables `z`.
    pub fn value_log(&self, z: &[f64]) -> f64 {
        self.ln_value_log(z).exp() - self.shift
    }

    /// `ln(F(z) + shift)`, linear in `z`.
    pub fn ln_value_log(&self, z: &[f64]) -> f64 {
        self.ln_a0
            + self
                .exponents
                .iter()
                .zip(z)
                .map(|(a, z)| a * z)
                .sum::<f64>()
    }

    /// Fits `ln(F_p + s) = ln a0 + sum a_i z_pi` to responses `values` at log points `z`, with
    /// weights. `zm`, `hz` are the centre and half-width of the sub-region in log variables
    /// (the fit is done in `u = (z - zm) / hz`, in [-1, 1], for conditioning). The shift `s`
    /// lifts the smallest response to `shift_fraction` times the spread when it is below that
    /// (a constant non-positive response is lifted to 1).
    pub(crate) fn fit(
        z: &[Vec<f64>],
        values: &[f64],
        weights: &[f64],
        zm: &[f64],
        hz: &[f64],
        shift_fraction: f64,
        ridge: f64,
    ) -> Option<Self> {
        if values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let shift = super::plan::shift_for(values, shift_fraction);
        let rows: Vec<Vec<f64>> = z
            .iter()
            .map(|zp| {
                zp.iter()
                    .zip(zm)
                    .zip(hz)
                    .map(|((z, m), h)| (z - m) / h)
                    .collect()
            })
            .collect();
        let t: Vec<f64> = values.iter().map(|v| (v + shift).ln()).collect();
        let c = crate::lsq::weighted_least_squares(&rows, &t, weights, ridge)?;
        let exponents: Vec<f64> = c[1..].iter().zip(hz).map(|(b, h)| b / h).collect();
        let ln_a0 = c[0] - exponents.iter().zip(zm).map(|(a, m)| a * m).sum::<f64>();
        let mut m = Self {
            ln_a0,
            exponents,
            shift,
            rms_log_residual: 0.0,
        };
        let (mut num, mut den) = (0.0, 0.0);
        for ((zp, tp), w) in z.iter().zip(&t).zip(weights) {
            num += w * (m.ln_value_log(zp) - tp).powi(2);
            den += w;
        }
        m.rms_log_residual = if den > 0.0 { (num / den).sqrt() } else { 0.0 };
        Some(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monomial_fitted_exactly_and_map_inverts() {
        let vars = vec![
            DesignVariable::new("a", 1.0, 3.0, ""),
            DesignVariable::new("lambda", -0.2, 1.0, ""),
        ];
        let map = VariableMap::new(&vars, 1.0);
        assert_eq!(map.offsets[0], 0.0);
        assert!((map.offsets[1] - 1.4).abs() < 1e-15);
        let x = [2.0, -0.1];
        let back = map.from_log(&map.to_log(&x));
        assert!((back[0] - 2.0).abs() < 1e-14 && (back[1] + 0.1).abs() < 1e-14);
        // F = 3 a^2 (lambda + 1.4)^-1 is a monomial in y: recovered exactly.
        let pts = [[1.5, 0.0], [2.0, 0.3], [2.5, -0.1], [1.8, 0.9]];
        let z: Vec<Vec<f64>> = pts.iter().map(|p| map.to_log(p)).collect();
        let v: Vec<f64> = pts
            .iter()
            .map(|p| 3.0 * p[0] * p[0] / (p[1] + 1.4))
            .collect();
        let zm = map.to_log(&[2.0, 0.4]);
        let m = Monomial::fit(&z, &v, &[1.0; 4], &zm, &[0.3, 0.3], 1e-3, 1e-12).unwrap();
        assert_eq!(m.shift, 0.0);
        assert!((m.exponents[0] - 2.0).abs() < 1e-7 && (m.exponents[1] + 1.0).abs() < 1e-7);
        assert!((m.ln_a0 - 3f64.ln()).abs() < 1e-6);
        // Non-positive responses are shifted; the fit still reproduces the sign of the trend.
        let v2: Vec<f64> = v.iter().map(|f| f - 5.0).collect();
        let m2 = Monomial::fit(&z, &v2, &[1.0; 4], &zm, &[0.3, 0.3], 0.1, 1e-12).unwrap();
        assert!(m2.shift > 0.0);
        assert!(m2.exponents[0] > 0.0);
    }
}
