//! Kreisselmeier-Steinhauser (KS) aggregate of a time history: a smooth maximum (Paper C
//! eq. 12-13; docs/simulation.md 3).

/// The thesis' rho (its mu): 50 (Paper C 5.3), dimensionless.
pub const RHO: f64 = 50.0;

/// `KS = fmax (1 + ln(sum_i exp(rho (f_i / fmax - 1))) / rho)` of the samples `f` (in their
/// own unit, the result in the same unit), non-finite samples skipped; `None` without a
/// positive sample. Bounds: `fmax <= KS <= fmax (1 + ln(N) / rho)`.
pub fn ks(f: &[f64], rho: f64) -> Option<f64> {
    let fmax = f
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::NAN, f64::max);
    if fmax.is_nan() || fmax <= 0.0 {
        return None;
    }
    let sum: f64 = f
        .iter()
        .filter(|v| v.is_finite())
        .map(|v| (rho * (v / fmax - 1.0)).exp())
        .sum();
    Some(fmax * (1.0 + sum.ln() / rho))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ks_bounds_and_limits() {
        // Closed forms: a single sample gives fmax; N equal samples give fmax (1 + ln N / rho).
        // Tolerance 1e-12.
        assert_eq!(ks(&[], RHO), None);
        assert_eq!(ks(&[0.0, 0.0], RHO), None);
        assert_eq!(ks(&[f64::NAN, -1.0], RHO), None);
        assert!((ks(&[7.0, f64::NAN], RHO).unwrap() - 7.0).abs() < 1e-12);
        let n = 100.0f64;
        let k = ks(&[2.0; 100], RHO).unwrap();
        assert!((k - 2.0 * (1.0 + n.ln() / RHO)).abs() < 1e-12);
        // A dominant peak: KS within a few per cent above it.
        let mut f = vec![1.0; 1000];
        f[500] = 3.0;
        let k = ks(&f, RHO).unwrap();
        assert!((3.0..3.0 * 1.01).contains(&k), "{k}");
    }
}
