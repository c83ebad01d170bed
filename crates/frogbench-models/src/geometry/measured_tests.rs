//! Tests of the measured crossing on small synthetic slice sets.

use super::*;
use crate::profile::slices::{Slice, SliceInterpolation};

/// A flat-topped trapezoid `w` wide on top at height `z` (m), lateral offset `y0`.
fn trapezoid(y0: f64, w: f64, z: f64) -> Profile {
    let pts = vec![
        [y0 - 0.002, z - 0.02],
        [y0, z],
        [y0 + 0.5 * w, z],
        [y0 + w, z],
        [y0 + w + 0.002, z - 0.02],
    ];
    Profile::new("t", ProfileKind::Rail, pts, &[1, 3]).unwrap()
}

fn chord(p: &Profile) -> Vec<f64> {
    cumulative(p)
}

fn set(name: &str, slices: Vec<Slice>) -> SliceSet {
    SliceSet {
        name: name.into(),
        slices,
        interpolation: SliceInterpolation::Interpolate,
        kinks: vec![],
        accelerations: vec![],
    }
}

#[test]
fn interpolates_between_slices_and_keeps_the_slices() {
    // A nose rising linearly (10 mm per 100 mm) and widening: interpolation of linear data
    // by the natural spline is exact.
    let slices: Vec<Slice> = (0..4)
        .map(|i| {
            let x = 0.1 * i as f64;
            let p = trapezoid(0.0, 0.01 + 0.02 * x, -0.03 + 0.1 * x);
            let c = chord(&p);
            Slice {
                x,
                features: vec![0.0, c[1], c[3], c[4]],
                profile: p,
            }
        })
        .collect();
    let m = MeasuredCrossing::new(vec![MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![],
        anchored: false,
        set: set("nose", slices),
    }])
    .unwrap();
    assert_eq!(m.x_range(), (0.0, 0.30000000000000004));
    for x in [0.0, 0.05, 0.1, 0.17, 0.3] {
        let b = m.bodies_at(x);
        assert_eq!(b.len(), 1);
        assert_eq!(b[0].kind, BodyKind::NoseRail);
        let top = m.nose_top(x).unwrap();
        assert!((top - (-0.03 + 0.1 * x)).abs() < 1e-12, "{x}: {top}");
        let w = b[0]
            .profile
            .width_at_height(-0.03 + 0.1 * x - 1e-9)
            .unwrap();
        assert!((w - (0.01 + 0.02 * x)).abs() < 1e-6, "{x}: {w}");
        // The features stay kinks of the interpolated profile.
        assert_eq!(b[0].profile.kinks().len(), 2);
    }
    // Constant beyond the ends.
    assert!((m.nose_top(-1.0).unwrap() + 0.03).abs() < 1e-12);
}

#[test]
fn absent_features_remove_parts_and_split_bodies() {
    // Six features, five parts: nose left flank (1), nose top and right flank (2), the
    // flangeway (3, 4, around the absent feature 4), the wing (5). Slice 0 has only the
    // wing; slices 1 and 2 have nose and wing in one polyline jumping over the flangeway.
    let wing = |x: f64| trapezoid(0.04 + x, 0.07, 0.0);
    let mk = |x: f64, with_nose: bool| {
        let w = wing(x);
        if !with_nose {
            let c = chord(&w);
            return Slice {
                x,
                features: vec![-1.0, -1.0, -1.0, -1.0, 0.0, c[4]],
                profile: w,
            };
        }
        let n = trapezoid(0.0, 0.01, -0.005);
        let mut pts = n.points().to_vec();
        pts.extend_from_slice(w.points());
        let p = Profile::new("nw", ProfileKind::Rail, pts, &[1, 3, 4, 5, 6, 8]).unwrap();
        let c = chord(&p);
        Slice {
            x,
            features: vec![0.0, c[2], c[4], -1.0, c[5], c[9]],
            profile: p,
        }
    };
    let sl = vec![mk(0.0, false), mk(0.1, true), mk(0.2, true)];
    use BodyKind::{NoseRail, WingRail};
    let m = MeasuredCrossing::new(vec![MeasuredSource {
        kind: WingRail,
        part_kinds: vec![
            Some(NoseRail),
            Some(NoseRail),
            Some(NoseRail),
            Some(WingRail),
            Some(WingRail),
        ],
        anchored: false,
        set: set("cross+wing", sl),
    }])
    .unwrap();
    // Between slices 0 and 1 the nose parts are absent (slice 0 lacks them).
    let kinds = |x: f64| m.bodies_at(x).iter().map(|b| b.kind).collect::<Vec<_>>();
    assert_eq!(kinds(0.05), [WingRail]);
    assert_eq!(kinds(0.15), [NoseRail, WingRail]);
    assert!((m.nose_top(0.15).unwrap() + 0.005).abs() < 1e-12);
    assert!(m.wing_top(0.05).unwrap().abs() < 1e-12);
    // The wing is the same rail whichever polyline it came from.
    let b = m.bodies_at(0.15);
    // Mid-flank, 10 mm below the top: 1 mm outside the top corner at 0.19 m.
    let y0 = b[1].profile.crossings_at_height(-0.010)[0];
    assert!((y0 - 0.189).abs() < 1e-9, "{y0}");
    assert!(m.bodies_at(0.15)[0].profile.bbox().y_max < 0.0125);
}

#[test]
fn nose_and_wing_sets_give_vdbwn_and_flangeway() {
    let nose: Vec<Slice> = (0..3)
        .map(|i| {
            let x = 0.3 * i as f64;
            let p = trapezoid(0.0, 0.01 + x / 15.0, -0.014 + 0.014 * x / 0.6);
            let c = chord(&p);
            Slice {
                x,
                features: vec![0.0, c[1], c[3], c[4]],
                profile: p,
            }
        })
        .collect();
    let wing: Vec<Slice> = (0..3)
        .map(|i| {
            let x = 0.3 * i as f64;
            let p = trapezoid(0.05 + x / 15.0, 0.07, 0.0);
            let c = chord(&p);
            Slice {
                x,
                features: vec![0.0, c[1], c[3], c[4]],
                profile: p,
            }
        })
        .collect();
    let m = MeasuredCrossing::new(vec![
        MeasuredSource {
            kind: BodyKind::NoseRail,
            part_kinds: vec![],
            anchored: false,
            set: set("nose", nose),
        },
        MeasuredSource {
            kind: BodyKind::WingRail,
            part_kinds: vec![],
            anchored: false,
            set: set("wing", wing),
        },
    ])
    .unwrap();
    let v = m.vdbwn(0.45).unwrap();
    assert!((v - (0.014 - 0.014 * 0.45 / 0.6)).abs() < 1e-9, "{v}");
    // At z = -14 mm both trapezoids' flanks: nose right flank and wing left flank.
    let f = m.flangeway(0.3).unwrap();
    let nose_edge = 0.01 + 0.3 / 15.0 + 0.002 * (0.014 - 0.007) / 0.02;
    let wing_edge = 0.05 + 0.3 / 15.0 - 0.002 * 0.014 / 0.02;
    assert!((f - (wing_edge - nose_edge)).abs() < 1e-6, "{f}");
}

#[test]
fn bad_slice_sets_are_errors() {
    let p = trapezoid(0.0, 0.01, 0.0);
    let s = |x| Slice {
        x,
        features: vec![],
        profile: p.clone(),
    };
    let e = MeasuredCrossing::new(vec![MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![],
        anchored: false,
        set: set("n", vec![s(0.1), s(0.1)]),
    }])
    .unwrap_err();
    assert!(e.to_string().contains("must increase"), "{e}");
    assert!(MeasuredCrossing::new(vec![]).is_err());
}

/// A nose-like trapezoid slice of height `z` at `x`, its corners as features.
fn trapezoid_slice(x: f64, z: f64) -> Slice {
    let p = trapezoid(0.0, 0.01, z);
    let c = chord(&p);
    Slice {
        x,
        features: vec![0.0, c[1], c[3], c[4]],
        profile: p,
    }
}

#[test]
fn interpolation_stays_within_the_slices_around_it() {
    // Spacing jumping by 1000x (10 mm near the nose, 10 m away from it) and heights going up
    // and down: between two slices every point stays between its two slice values (PCHIP,
    // Fritsch and Carlson 1980). The natural spline used before left this envelope by up to
    // 728 mm (233 mm above both slices between -20 and -10 m; computed by hand, Thomas
    // algorithm on the same data).
    let xs = [-20.0, -10.0, 0.0, 0.01, 0.02, 10.02];
    let zs = [0.0, 0.003, -0.002, 0.001, -0.001, 0.002];
    let slices: Vec<Slice> = xs
        .iter()
        .zip(zs)
        .map(|(&x, z)| trapezoid_slice(x, z))
        .collect();
    let m = MeasuredCrossing::new(vec![MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![],
        anchored: false,
        set: set("uneven", slices),
    }])
    .unwrap();
    for i in 0..xs.len() - 1 {
        let (lo, hi) = (zs[i].min(zs[i + 1]), zs[i].max(zs[i + 1]));
        for k in 0..=200 {
            let x = xs[i] + (xs[i + 1] - xs[i]) * k as f64 / 200.0;
            let top = m.nose_top(x).unwrap();
            assert!(
                top >= lo - 1e-12 && top <= hi + 1e-12,
                "{x}: {top} not in [{lo}, {hi}]"
            );
        }
    }
}

#[test]
fn an_interval_that_cannot_be_interpolated_is_repaired_and_named() {
    // Two valid hooks whose halfway shape crosses itself (found by a random search): the
    // interval is reported and the nearer slice is used in it; nothing is dropped.
    let a = [
        [0.0, 0.0],
        [10.0, 0.0],
        [10.0, 10.0],
        [5.3, 10.4],
        [4.1, 0.2],
    ];
    let b = [
        [0.0, 0.0],
        [10.0, 0.0],
        [10.0, 10.0],
        [-2.0, -1.7],
        [9.0, -1.1],
    ];
    let mk = |x: f64, pts: &[[f64; 2]]| {
        let p = Profile::from_mm("hook", ProfileKind::Rail, pts, &[1, 2, 3]).unwrap();
        let c = chord(&p);
        Slice {
            x,
            features: c.clone(),
            profile: p,
        }
    };
    let m = MeasuredCrossing::new(vec![MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![],
        anchored: false,
        set: set("hooks", vec![mk(0.0, &a), mk(1.0, &b)]),
    }])
    .unwrap();
    let w = m.warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("'hooks'")
            && w[0].contains("slice 1 (x = 0.000 mm)")
            && w[0].contains("slice 2 (x = 1000.000 mm)"),
        "{}",
        w[0]
    );
    // Nearer slice 1 at 0.45 m: its top 10.4 mm; nearer slice 2 at 0.55 m: 10 mm.
    assert!((m.nose_top(0.45).unwrap() - 0.0104).abs() < 1e-12);
    assert!((m.nose_top(0.55).unwrap() - 0.010).abs() < 1e-12);
}
