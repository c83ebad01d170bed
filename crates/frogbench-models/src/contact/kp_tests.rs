//! Tests of the Kik-Piotrowski patch (kept apart to keep `kp.rs` short).

use super::*;
use crate::contact::MaterialPair;

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

/// A sampled separation `f(s)` over `[-l, l]` at step `ds`, constant radius `r`.
fn profile(f: impl Fn(f64) -> f64, l: f64, ds: f64, r: f64, delta: f64) -> GapProfile {
    let n = crate::num::round_index(l / ds, 1 << 20);
    let s0 = -(n as f64) * ds;
    let v = (0..=2 * n).map(|k| f(s0 + k as f64 * ds)).collect();
    GapProfile::from_samples(s0, ds, v, vec![r; 2 * n + 1], delta)
}

/// Hertz's patch (Johnson 4.2, frogbench's `HertzShape`) for the curvatures `a`, `b` (1/m) at
/// the approach `delta` (m), steel on steel.
fn hertz(a: f64, b: f64, delta: f64) -> crate::contact::HertzPatch {
    HertzShape::new(Curvatures { a, b }, MaterialPair::steel().e_star())
        .unwrap()
        .from_penetration(delta)
        .unwrap()
}

#[test]
fn inner_integral_matches_quadrature() {
    // int_{-h}^{h} sqrt(h^2 - x^2) / sqrt(x^2 + s^2) dx by the midpoint rule with 2e6 points
    // (x = h sin t removes the edge singularity); tolerance 1e-6 relative.
    for (h, s) in [(5e-3, 1e-4), (5e-3, 3e-3), (1e-3, 8e-3), (2e-3, 2e-6)] {
        let n = 2_000_000;
        let dt = std::f64::consts::PI / n as f64;
        let q: f64 = (0..n)
            .map(|i| {
                let t = -0.5 * std::f64::consts::PI + (i as f64 + 0.5) * dt;
                let x = h * t.sin();
                h * t.cos() * h * t.cos() / (x * x + s * s).sqrt() * dt
            })
            .sum();
        assert!(
            rel(inner(h, s), q) < 1e-6,
            "h {h} s {s}: {} vs {q}",
            inner(h, s)
        );
    }
}

#[test]
fn a_parabolic_gap_gives_hertz_at_every_curvature_ratio() {
    // f = B s^2 and A = 1/(2 r): Hertz (Johnson 4.2, frogbench's HertzShape, itself tested
    // against Kalker's table) at the same approach. The tolerance is 2 % on force,
    // peak pressure and area; the strips reach 1 %.
    let mat = MaterialPair::steel();
    let r = 0.46;
    let a_curv = 0.5 / r;
    for q in [0.003, 0.03, 0.3, 1.0, 3.0, 30.0] {
        let b_curv = a_curv / q;
        let delta: f64 = 60e-6;
        let half = (delta / b_curv).sqrt();
        let ds = (half / 40.0).min(0.2e-3);
        let g = profile(|s| b_curv * s * s, 1.5 * half, ds, r, delta);
        let k = solve(&g, mat.e_star(), f64::INFINITY).unwrap();
        let h = hertz(a_curv, b_curv, delta);
        assert!(
            rel(k.load, h.load) < 0.01,
            "q {q}: N {} vs {}",
            k.load,
            h.load
        );
        assert!(
            rel(k.p_max, h.p0) < 0.01,
            "q {q}: p {} vs {}",
            k.p_max,
            h.p0
        );
        assert!(
            rel(k.area, h.area()) < 0.01,
            "q {q}: area {} vs {}",
            k.area,
            h.area()
        );
        let w = k.extent.1 - k.extent.0;
        assert!(
            rel(w, 2.0 * h.b) < 0.005,
            "q {q}: width {w} vs {}",
            2.0 * h.b
        );
        assert!(rel(k.half_length(), h.a) < 0.005, "q {q}");
    }
}

#[test]
fn a_coarse_grid_still_gives_hertz() {
    // A patch only 0.3 mm wide sampled at 0.2 mm: the parabola through three samples is the
    // gap itself, so the result is Hertz's within 1 %.
    let mat = MaterialPair::steel();
    let (a_curv, b_curv, delta) = (1.0 / 0.92, 250.0, 5e-6);
    let g = profile(|s| b_curv * s * s, 2e-3, 0.2e-3, 0.46, delta);
    let k = solve(&g, mat.e_star(), f64::INFINITY).unwrap();
    let h = hertz(a_curv, b_curv, delta);
    assert!(h.b < 0.2e-3, "patch narrower than a cell: b {}", h.b);
    assert!(rel(k.load, h.load) < 0.01, "N {} vs {}", k.load, h.load);
    assert!(rel(k.p_max, h.p0) < 0.01);
}

#[test]
fn a_flat_top_carries_a_flat_pressure_over_its_whole_width() {
    // A flat-topped gap (flat over 3 mm, then a 1.5 mm-radius shoulder): the patch covers the
    // whole flat top and the pressure is uniform across it (every strip on the flat has the
    // same half-length), as the virtual interpenetration is the same there.
    let mat = MaterialPair::steel();
    let (r_sh, flat) = (1.5e-3, 1.5e-3);
    let f = |s: f64| {
        let d = (s.abs() - flat).max(0.0);
        d * d / (2.0 * r_sh)
    };
    let g = profile(f, 6e-3, 0.05e-3, 0.46, 40e-6);
    let k = solve(&g, mat.e_star(), f64::INFINITY).unwrap();
    let w = k.extent.1 - k.extent.0;
    assert!(w > 2.0 * flat, "the flat top is inside the patch: {w}");
    // Pressure is flat across the top (strips at |s| < flat have the same half-length).
    let inner: Vec<f64> = k
        .strips
        .iter()
        .filter(|s| s.s.abs() < 0.8 * flat)
        .map(|s| s.half_length)
        .collect();
    let (lo, hi) = inner
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
    assert!(hi - lo < 1e-9, "flat top: {lo} .. {hi}");
    assert!(k.load > 0.0 && k.p_max > 0.0);
}

#[test]
fn force_grows_monotonically_with_the_approach() {
    let mat = MaterialPair::steel();
    let f = |s: f64| 40.0 * s * s + 3e4 * s.powi(4).abs();
    let mut last = 0.0;
    for i in 1..40 {
        let delta = i as f64 * 5e-6;
        let g = profile(f, 8e-3, 0.2e-3, 0.46, delta);
        let k = solve(&g, mat.e_star(), f64::INFINITY).unwrap();
        assert!(k.load > last, "delta {delta}: {} after {last}", k.load);
        last = k.load;
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let mat = MaterialPair::steel();
    let g = profile(|s| 50.0 * s * s, 5e-3, 0.2e-3, 0.46, 0.0);
    assert!(matches!(
        solve(&g, mat.e_star(), f64::INFINITY),
        Err(ContactError::BadApproach { .. })
    ));
    let g = profile(|s| 50.0 * s * s, 5e-3, 0.2e-3, 0.46, f64::NAN);
    assert!(solve(&g, mat.e_star(), f64::INFINITY).is_err());
    let g = profile(|s| 50.0 * s * s, 5e-3, 0.2e-3, 0.46, 1e-5);
    assert!(solve(&g, -1.0, f64::INFINITY).is_err());
}
