//! The rail head library against a measured rail: the S&C benchmark crossing's plain-rail
//! slice, read from `profiles/measured/uk_crossing/`.

use crate::profile::rail::{head, inclination_one_in, DEFAULT_STEP, GAUGE_POINT_DEPTH};
use crate::profile::Profile;

/// RMS and largest distance (m) of the points of `measured` at most 14 mm below its top to
/// the polyline of `model`.
fn distance_to(measured: &Profile, model: &Profile) -> (f64, f64) {
    let q = model.points();
    let d: Vec<f64> = measured
        .points()
        .iter()
        .filter(|p| p[1] >= -GAUGE_POINT_DEPTH)
        .map(|p| {
            q.windows(2)
                .map(|s| {
                    let (a, b) = (s[0], s[1]);
                    let ab = [b[0] - a[0], b[1] - a[1]];
                    let l2 = ab[0] * ab[0] + ab[1] * ab[1];
                    let t = if l2 > 0.0 {
                        (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    (p[0] - a[0] - t * ab[0]).hypot(p[1] - a[1] - t * ab[1])
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    (rms, d.iter().fold(0.0, |m: f64, &x| m.max(x)))
}

#[test]
fn the_56e1_head_is_the_uk_benchmark_crossings_plain_rail() {
    // The S&C benchmark crossing's plain-rail slice 75 m before the nose (CONTACT testbank,
    // profiles/measured/uk_crossing/Crossing_1.txt: metres, z down, gauge side at -y), placed
    // as frogbench places a rail (highest point at z = 0, gauge point at y = 0), against the
    // 56E1 chain placed the same way. Upright, the 151 points above the gauge point lie on
    // the chain with RMS 0.010 mm (largest 0.051 mm): tolerance 0.02 mm RMS, 0.06 mm largest,
    // the UIC60 check's 0.022 mm (profiles/rails/NOTICE.md). Inclined 1:40 or 1:20, as on
    // plain track, the slice fits far worse (RMS 0.34 and 0.68 mm): the benchmark crossing
    // is vertical.
    let m = crate::profile_io::measured::tests::uk_slice("Crossing_1.txt");
    assert_eq!(m.points().len(), 163);
    let top = m.bbox().z_max;
    let gauge = m.crossings_at_height(top - GAUGE_POINT_DEPTH)[0];
    let m = m.translated(-gauge, -top);
    let h = head("56E1").unwrap();
    let (rms, max) = distance_to(&m, &h.track_profile(0.0, DEFAULT_STEP).unwrap());
    assert!(rms < 0.02e-3 && max < 0.06e-3, "upright: {rms} {max}");
    for n in [40.0, 20.0] {
        let inclined = h
            .track_profile(inclination_one_in(n), DEFAULT_STEP)
            .unwrap();
        let (rms, _) = distance_to(&m, &inclined);
        assert!(rms > 0.25e-3, "1:{n}: {rms}");
    }
}
