//! Kreisselmeier-Steinhauser aggregation of a time history (Paper C eq. 12-13).

/// The thesis' rho (its mu): 50 (Paper C 5.3).
pub const RHO: f64 = 50.0;

/// `KS = fmax (1 + ln(sum_i exp(rho (f_i / fmax - 1))) / rho)` of the non-negative history
/// `f`; 0 for an empty history or one that is zero everywhere. Non-finite samples are skipped.
/// Bounds: `fmax <= KS <= fmax (1 + ln(N) / rho)`.
pub fn ks(f: &[f64], rho: f64) -> f64 {
    let fmax = f
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    if fmax <= 0.0 {
        return 0.0;
    }
    let sum: f64 = f
        .iter()
        .filter(|v| v.is_finite())
        .map(|&v| (rho * (v / fmax - 1.0)).exp())
        .sum();
    fmax * (1.0 + sum.ln() / rho)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ks_bounds_and_limits() {
        // Closed forms: a single sample gives fmax; N equal samples give fmax (1 + ln N / rho).
        assert_eq!(ks(&[], RHO), 0.0);
        assert_eq!(ks(&[0.0, 0.0], RHO), 0.0);
        assert!((ks(&[7.0], RHO) - 7.0).abs() < 1e-12);
        let n = 100.0f64;
        let k = ks(&[2.0; 100], RHO);
        assert!((k - 2.0 * (1.0 + n.ln() / RHO)).abs() < 1e-12);
        // A dominant peak: KS within a few per cent above it.
        let mut f = vec![1.0; 1000];
        f[500] = 3.0;
        let k = ks(&f, RHO);
        assert!((3.0..3.0 * 1.01).contains(&k), "{k}");
    }
}
