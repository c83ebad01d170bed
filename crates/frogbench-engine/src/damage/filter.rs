//! The zero-phase low-pass filter applied before the damage indices (Paper D 2: "all the
//! results are low-pass filtered with a cut-off frequency of 500 Hz").
//!
//! A second-order Butterworth section (bilinear transform with pre-warping, so that its -3 dB
//! point is exactly the cut-off) run forward and then backward over the series ("filtfilt"):
//! zero phase, fourth-order roll-off, gain `0.5` (-6 dB) at the cut-off frequency, 1 at DC.
//! The ends are padded by odd reflection over [`PAD`] samples and the filter starts in its
//! steady state for the first padded value, so a constant series passes unchanged.

/// Samples of odd reflection at each end.
pub const PAD: usize = 64;

/// Coefficients `[b0, b1, b2, a1, a2]` of the second-order Butterworth low-pass at `fc` (Hz)
/// for the sampling rate `fs` (Hz), `0 < fc < fs / 2`.
pub fn butterworth2(fc: f64, fs: f64) -> [f64; 5] {
    let k = (std::f64::consts::PI * fc / fs).tan();
    let s2 = std::f64::consts::SQRT_2;
    let norm = 1.0 / (1.0 + s2 * k + k * k);
    let b0 = k * k * norm;
    [
        b0,
        2.0 * b0,
        b0,
        2.0 * (k * k - 1.0) * norm,
        (1.0 - s2 * k + k * k) * norm,
    ]
}

/// One pass of the section over `x` in place, starting at steady state for `x[0]`.
fn pass(c: &[f64; 5], x: &mut [f64]) {
    let [b0, b1, b2, a1, a2] = *c;
    let Some(&x0) = x.first() else { return };
    let (mut x1, mut x2, mut y1, mut y2) = (x0, x0, x0, x0);
    for v in x.iter_mut() {
        let xn = *v;
        let y = b0 * xn + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1;
        x1 = xn;
        y2 = y1;
        y1 = y;
        *v = y;
    }
}

/// Zero-phase low-pass of `x` sampled at `fs` (Hz) with cut-off `fc` (Hz) (module docs).
/// Series shorter than 3 samples, and cut-offs at or above `fs / 2`, are returned unchanged.
pub fn lowpass_zero_phase(x: &[f64], fs: f64, fc: f64) -> Vec<f64> {
    let n = x.len();
    if n < 3 || !(fc > 0.0 && fc < 0.5 * fs) {
        return x.to_vec();
    }
    let pad = PAD.min(n - 1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    for i in (1..=pad).rev() {
        ext.push(2.0 * x[0] - x[i]);
    }
    ext.extend_from_slice(x);
    for i in 1..=pad {
        ext.push(2.0 * x[n - 1] - x[n - 1 - i]);
    }
    let c = butterworth2(fc, fs);
    pass(&c, &mut ext);
    ext.reverse();
    pass(&c, &mut ext);
    ext.reverse();
    ext[pad..pad + n].to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine_gain(f: f64) -> f64 {
        let fs = 5000.0;
        let x: Vec<f64> = (0..5000)
            .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
            .collect();
        let y = lowpass_zero_phase(&x, fs, 500.0);
        // Amplitude from the RMS in the middle (whole periods), away from the ends.
        let ms = y[1000..4000].iter().map(|v| v * v).sum::<f64>() / 3000.0;
        (2.0 * ms).sqrt()
    }

    #[test]
    fn butterworth_gains_and_zero_phase() {
        // Forward-backward second-order digital Butterworth: the gain is |H|^2 of one pass,
        // 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^4): 0.5 at the cut-off, 1/26 at 1 kHz
        // for fs = 5 kHz. Tolerance 0.005 (amplitude from the RMS of 3000 samples).
        let expect = |f: f64| {
            let r = (PI * f / 5000.0).tan() / (PI * 500.0 / 5000.0).tan();
            1.0 / (1.0 + r.powi(4))
        };
        for f in [50.0, 300.0, 500.0, 1000.0, 2000.0] {
            let g = sine_gain(f);
            assert!(
                (g - expect(f)).abs() < 0.005,
                "{f} Hz: {g} vs {}",
                expect(f)
            );
        }
        assert!((expect(500.0) - 0.5).abs() < 1e-12);
        // Zero phase: a symmetric pulse keeps its peak where it was.
        let mut x = vec![0.0; 501];
        for (i, v) in x.iter_mut().enumerate() {
            let d = (i as f64 - 250.0) / 4.0;
            *v = (-d * d).exp();
        }
        let y = lowpass_zero_phase(&x, 5000.0, 500.0);
        let peak = y
            .iter()
            .enumerate()
            .fold((0, 0.0), |b, (i, &v)| if v > b.1 { (i, v) } else { b });
        assert_eq!(peak.0, 250);
        assert!((y[240] - y[260]).abs() < 1e-12);
        // A constant passes unchanged (steady-state start, odd padding).
        let c = lowpass_zero_phase(&[3.0; 100], 5000.0, 500.0);
        assert!(c.iter().all(|v| (v - 3.0).abs() < 1e-12));
    }
}
