//! Zero-phase low-pass filter: a 4th-order Butterworth (two bilinear-transform biquads with
//! a prewarped cut-off) run forward and backward, so the result has no phase shift and the
//! magnitude response is the Butterworth's squared (-6 dB at the cut-off, 8th-order roll-off).
//! The ends are padded by odd reflection over three cut-off periods and each pass starts in the
//! steady state of its first sample, so a constant signal passes unchanged.

/// Q factors of the two sections of a 4th-order Butterworth.
const Q4: [f64; 2] = [0.541_196_100_146_197, 1.306_562_964_876_376_6];

#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    fn lowpass(fc: f64, fs: f64, q: f64) -> Biquad {
        let w0 = 2.0 * std::f64::consts::PI * fc / fs;
        let (s, c) = w0.sin_cos();
        let alpha = s / (2.0 * q);
        let a0 = 1.0 + alpha;
        let b0 = (1.0 - c) / 2.0 / a0;
        Biquad {
            b: [b0, 2.0 * b0, b0],
            a: [-2.0 * c / a0, (1.0 - alpha) / a0],
        }
    }

    /// Filters `x` in place (direct form II transposed), starting in the steady state of
    /// `x[0]`.
    fn run(&self, x: &mut [f64]) {
        let Some(&c) = x.first() else { return };
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let mut z2 = (b2 - a2) * c;
        let mut z1 = (b1 - a1) * c + z2;
        for v in x.iter_mut() {
            let xi = *v;
            let y = b0 * xi + z1;
            z1 = b1 * xi - a1 * y + z2;
            z2 = b2 * xi - a2 * y;
            *v = y;
        }
    }
}

/// Zero-phase 4th-order Butterworth low-pass of `x` sampled at `fs` (Hz) with cut-off `fc`
/// (Hz). Returns `x` unchanged when `fc >= fs / 2` or the signal is shorter than 2 samples.
pub(crate) fn lowpass_zero_phase(x: &[f64], fs: f64, fc: f64) -> Vec<f64> {
    let n = x.len();
    if n < 2 || !(fc > 0.0 && fc < 0.5 * fs) {
        return x.to_vec();
    }
    let pad = ((3.0 * fs / fc).ceil() as usize).min(n - 1);
    let mut y = Vec::with_capacity(n + 2 * pad);
    y.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
    y.extend_from_slice(x);
    y.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
    let sections = Q4.map(|q| Biquad::lowpass(fc, fs, q));
    for s in &sections {
        s.run(&mut y);
    }
    y.reverse();
    for s in &sections {
        s.run(&mut y);
    }
    y.reverse();
    y[pad..pad + n].to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gain(f: f64, fs: f64, fc: f64) -> f64 {
        let n = 20_000;
        let x: Vec<f64> = (0..n)
            .map(|i| (2.0 * std::f64::consts::PI * f * i as f64 / fs).sin())
            .collect();
        let y = lowpass_zero_phase(&x, fs, fc);
        // Amplitude in the middle half (away from the ends).
        let mid = &y[n / 4..3 * n / 4];
        mid.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    #[test]
    fn butterworth_zero_phase_response() {
        // Forward-backward 4th-order Butterworth: |H|^2 = 1 / (1 + (f/fc)^8) for the analog
        // prototype (bilinear warping is negligible below fs/10): 0.5 at fc, ~1 at fc/2,
        // 1/257 at 2 fc.
        let (fs, fc) = (10_000.0, 100.0);
        assert!((gain(50.0, fs, fc) - 1.0 / (1.0 + 0.5f64.powi(8))).abs() < 0.01);
        assert!((gain(100.0, fs, fc) - 0.5).abs() < 0.01);
        assert!((gain(200.0, fs, fc) - 1.0 / 257.0).abs() < 0.002);
        // Constants pass unchanged, no end transients.
        let y = lowpass_zero_phase(&[3.0; 500], fs, fc);
        assert!(y.iter().all(|v| (v - 3.0).abs() < 1e-9));
    }

    #[test]
    fn zero_phase_keeps_peak_position() {
        // A symmetric pulse stays centred (no delay).
        let fs = 10_000.0;
        let x: Vec<f64> = (0..2001)
            .map(|i| (-((i as f64 - 1000.0) / 30.0).powi(2)).exp())
            .collect();
        let y = lowpass_zero_phase(&x, fs, 200.0);
        let imax = (0..y.len()).max_by(|&a, &b| y[a].total_cmp(&y[b])).unwrap();
        assert_eq!(imax, 1000);
    }
}
