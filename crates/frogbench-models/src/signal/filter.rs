//! Zero-phase Butterworth low-pass filter of any even order ("filtfilt").
//!
//! The filter is a cascade of `order / 2` second-order sections, each the bilinear transform
//! (with the cut-off pre-warped) of one pole pair of the analog Butterworth prototype, with
//! the quality factors `Q_k = 1 / (2 sin((2k + 1) pi / (2 order)))` from the largest pole
//! angle down. The cascade is run forward and then backward over the series: zero phase, the
//! magnitude response is the Butterworth's squared (gain `0.5`, -6 dB, at the cut-off; 1 at
//! DC; roll-off of `2 order` times 20 dB per decade). The ends are padded by odd reflection
//! over a number of samples the caller chooses, and each section starts in the steady state
//! of its first sample, so a constant series passes unchanged.
//!
//! Users: the damage indices (order 2, 64 samples of padding, Paper D 2) and the FE track
//! outputs (order 4, three cut-off periods of padding).

use std::f64::consts::PI;

/// One second-order low-pass section, coefficients normalised by `a0`.
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// The section with quality factor `q` at cut-off `fc` (Hz) for the sampling rate `fs`
    /// (Hz).
    fn lowpass(fc: f64, fs: f64, q: f64) -> Biquad {
        let w0 = 2.0 * PI * fc / fs;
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

/// The second-order sections of the Butterworth low-pass of even `order` (module docs).
fn sections(order: usize, fc: f64, fs: f64) -> Vec<Biquad> {
    let half = order / 2;
    (0..half)
        .map(|k| {
            let j = half - 1 - k;
            let angle = PI * (2 * j + 1) as f64 / (2 * order) as f64;
            Biquad::lowpass(fc, fs, 0.5 / angle.sin())
        })
        .collect()
}

/// Zero-phase Butterworth low-pass of `x` sampled at `fs` (Hz) with cut-off `fc` (Hz), of the
/// even `order` (2, 4, ...; an odd order is rounded down, 0 or 1 return `x` unchanged), the
/// ends padded by odd reflection over `pad` samples (at most `x.len() - 1`). Series shorter
/// than 2 samples and cut-offs outside `(0, fs / 2)` are returned unchanged.
pub fn lowpass_zero_phase(x: &[f64], fs: f64, fc: f64, order: usize, pad: usize) -> Vec<f64> {
    let n = x.len();
    if n < 2 || order < 2 || !(fc > 0.0 && fc < 0.5 * fs) {
        return x.to_vec();
    }
    let pad = pad.min(n - 1);
    let mut y = Vec::with_capacity(n + 2 * pad);
    y.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
    y.extend_from_slice(x);
    y.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
    let sections = sections(order, fc, fs);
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

    /// Amplitude of the filtered unit sine of frequency `f`, and its phase shift in samples
    /// (lag of the output's largest sample after the input's), in the middle half.
    fn response(f: f64, fs: f64, fc: f64, order: usize) -> (f64, f64) {
        let n = 20_000;
        let x: Vec<f64> = (0..n)
            .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
            .collect();
        let y = lowpass_zero_phase(&x, fs, fc, order, 256);
        let mid = n / 4..3 * n / 4;
        // Least-squares fit y = a sin + b cos over the middle half: gain and phase.
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in mid {
            let w = 2.0 * PI * f * i as f64 / fs;
            let (s, c) = w.sin_cos();
            ss += s * s;
            sc += s * c;
            cc += c * c;
            ys += y[i] * s;
            yc += y[i] * c;
        }
        let det = ss * cc - sc * sc;
        let a = (ys * cc - yc * sc) / det;
        let b = (yc * ss - ys * sc) / det;
        (a.hypot(b), b.atan2(a))
    }

    #[test]
    fn butterworth_gain_and_zero_phase_orders_2_and_4() {
        // The forward-backward gain is |H|^2 of one pass, 1 / (1 + r^(2 order)) with
        // r = tan(pi f / fs) / tan(pi fc / fs) (pre-warped bilinear Butterworth): 0.5 (-6 dB,
        // i.e. -3 dB per pass) at the cut-off for every order. The phase is 0 (zero phase).
        // Tolerances: gain 1e-3, phase 1e-3 rad (least-squares fit over 10000 samples).
        let (fs, fc) = (10_000.0, 500.0);
        for order in [2, 4] {
            let expect = |f: f64| {
                let r = (PI * f / fs).tan() / (PI * fc / fs).tan();
                1.0 / (1.0 + r.powi(2 * i32::try_from(order).unwrap_or(i32::MAX / 2)))
            };
            for f in [50.0, 250.0, 500.0, 1000.0] {
                let (g, phase) = response(f, fs, fc, order);
                assert!((g - expect(f)).abs() < 1e-3, "order {order}, {f} Hz: {g}");
                if f <= fc {
                    assert!(phase.abs() < 1e-3, "order {order}, {f} Hz: phase {phase}");
                }
            }
            let (g, _) = response(fc, fs, fc, order);
            assert!(
                (20.0 * g.log10() + 6.0206).abs() < 0.01,
                "order {order}: {g}"
            );
        }
    }

    #[test]
    fn constants_pass_and_pulses_stay_centred() {
        for order in [2, 4] {
            let y = lowpass_zero_phase(&[3.0; 500], 10_000.0, 100.0, order, 300);
            assert!(y.iter().all(|v| (v - 3.0).abs() < 1e-9), "order {order}");
            let x: Vec<f64> = (0..2001)
                .map(|i| (-((i as f64 - 1000.0) / 30.0).powi(2)).exp())
                .collect();
            let y = lowpass_zero_phase(&x, 10_000.0, 200.0, order, 64);
            let imax = (0..y.len()).max_by(|&a, &b| y[a].total_cmp(&y[b])).unwrap();
            assert_eq!(imax, 1000, "order {order}");
        }
        // Degenerate inputs come back unchanged.
        assert_eq!(lowpass_zero_phase(&[1.0], 100.0, 10.0, 2, 5), vec![1.0]);
        assert_eq!(
            lowpass_zero_phase(&[1.0, 2.0], 100.0, 60.0, 2, 5),
            vec![1.0, 2.0]
        );
    }
}
