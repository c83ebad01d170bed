//! Tests of the split of one-polyline slices, on the CONTACT testbank's `cross+wing.slcs`
//! (profiles/measured/: an artificial nose and wing rail in one polyline per slice, NFEAT = 10).

use crate::geometry::test_designs::chord_lengths as chord;
use crate::geometry::{nose_and_wing, BodyKind, SliceBodies};
use crate::geometry::{CrossingGeometry, MeasuredCrossing};
use crate::profile::slices::SliceSet;
use crate::profile_io::{read_slcs, ReadOptions};

fn cross_wing() -> SliceSet {
    let p = std::path::Path::new(crate::REPO_ROOT).join("profiles/measured/cross+wing.slcs");
    read_slcs(p, &ReadOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// Highest point of the slice's curve over the chord range `[a, b]`, m.
fn top_between(pts: &[[f64; 2]], a: f64, b: f64) -> f64 {
    let c = chord(pts);
    pts.iter()
        .zip(&c)
        .filter(|(_, &s)| s >= a && s <= b)
        .map(|(p, _)| p[1])
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn features_mark_nose_flangeway_and_wing() {
    let set = cross_wing();
    let src = nose_and_wing(set.clone()).unwrap().0;
    use BodyKind::{NoseRail as N, WingRail as W};
    // The file's parts: nose gauge flank, corner, top, corner, field flank (1-5), the groove
    // bottom (6), wing flank, corner, top (7-9).
    assert_eq!(
        src.part_kinds,
        [
            Some(N),
            Some(N),
            Some(N),
            Some(N),
            Some(N),
            None,
            Some(W),
            Some(W),
            Some(W)
        ]
    );
    let m = MeasuredCrossing::new(vec![src]).unwrap();
    assert!(m.warnings().is_empty(), "{:?}", m.warnings());
    for s in &set.slices {
        let pts = s.profile.points();
        let f = &s.features;
        let kinds: Vec<BodyKind> = m.bodies_at(s.x).iter().map(|b| b.kind).collect();
        assert_eq!(kinds, [N, W], "at {}", s.x);
        // At a slice, the bodies' tops are the file's tops before and after the groove part
        // (resampling at <= 0.5 mm along a flat top: within 1 micrometre).
        let nose = top_between(pts, f[0], f[5]);
        let wing = top_between(pts, f[6], f[9]);
        assert!((m.nose_top(s.x).unwrap() - nose).abs() < 1e-6, "{}", s.x);
        assert!((m.wing_top(s.x).unwrap() - wing).abs() < 1e-6, "{}", s.x);
    }
}

#[test]
fn without_features_the_groove_gives_the_same_bodies() {
    let set = cross_wing();
    let mut bare = set.clone();
    bare.slices.iter_mut().for_each(|s| s.features.clear());
    let src = nose_and_wing(bare).unwrap().0;
    use BodyKind::{NoseRail as N, WingRail as W};
    assert_eq!(src.part_kinds, [Some(N), None, Some(W)]);
    let a = MeasuredCrossing::new(vec![nose_and_wing(set.clone()).unwrap().0]).unwrap();
    let b = MeasuredCrossing::new(vec![src]).unwrap();
    // The two splits cut the groove at different places, far below the gauge line: tops,
    // widths and the flangeway at z = -14 mm agree (1 micrometre: resampling of the tops).
    for x in [0.0, 0.05, 0.2, 0.37, 0.6] {
        for (p, q) in [
            (a.nose_top(x), b.nose_top(x)),
            (a.wing_top(x), b.wing_top(x)),
            (a.flangeway(x), b.flangeway(x)),
            (a.nose_width(x), b.nose_width(x)),
        ] {
            let (p, q) = (p.unwrap(), q.unwrap());
            assert!((p - q).abs() < 1e-6, "{x}: {p} vs {q}");
        }
    }
}

#[test]
fn a_one_head_slice_between_two_rail_slices_is_the_body_it_continues() {
    let mut set = cross_wing();
    // Slice 4 cut to the nose alone (up to the groove part).
    let s = &mut set.slices[3];
    let f5 = s.features[5];
    let c = chord(s.profile.points());
    let nose: Vec<[f64; 2]> = s
        .profile
        .points()
        .iter()
        .zip(&c)
        .filter(|(_, &cs)| cs <= f5)
        .map(|(p, _)| *p)
        .collect();
    let mut bare = set.clone();
    bare.slices.iter_mut().for_each(|s| s.features.clear());
    bare.slices[3].profile =
        crate::profile::Profile::new("s004", crate::profile::ProfileKind::Rail, nose, &[]).unwrap();
    let (src, split) = nose_and_wing(bare).unwrap();
    assert_eq!(
        split.runs.iter().map(|r| r.4).collect::<Vec<_>>(),
        [SliceBodies::Both, SliceBodies::Nose, SliceBodies::Both]
    );
    assert_eq!(split.warnings.len(), 1, "{:?}", split.warnings);
    let w = &split.warnings[0];
    assert!(
        w.contains("wing rail is absent from slice 4 (x = 60.000 mm, 's004')"),
        "{w}"
    );
    // There the crossing has its nose alone; the wing rail resumes at the next slice.
    let m = MeasuredCrossing::new(vec![src]).unwrap();
    let kinds = |x: f64| m.bodies_at(x).iter().map(|b| b.kind).collect::<Vec<_>>();
    assert_eq!(kinds(0.060), [BodyKind::NoseRail]);
    assert_eq!(kinds(0.080), [BodyKind::NoseRail, BodyKind::WingRail]);
    // Features that put the groove bottom in another part in slice 7.
    let s = &mut set.slices[6];
    s.features[5] = s.features[6] - 1e-3;
    s.features[6] -= 0.5e-3;
    let e = nose_and_wing(set).unwrap_err().to_string();
    assert!(
        e.contains("slice 7 (x = 120.000 mm,") && e.contains("part 5 here but in part 6"),
        "{e}"
    );
}

/// One-polyline slices of the default session's parametric crossing at `xs` (m): nose rail,
/// a flangeway bottom 70 mm below the top, wing rail.
fn parametric_polylines(c: &crate::geometry::Crossing, xs: &[f64]) -> SliceSet {
    use crate::profile::slices::{Slice, SliceInterpolation};
    use crate::profile::{Profile, ProfileKind};
    let slices = xs
        .iter()
        .map(|&x| {
            let b = c.bodies_at(x);
            assert_eq!(b.len(), 2, "at {x}");
            let (n, w) = (b[0].profile.points(), b[1].profile.points());
            let mut pts = n.to_vec();
            pts.push([n[n.len() - 1][0] + 1e-3, -0.070]);
            pts.push([w[0][0] - 1e-3, -0.070]);
            pts.extend_from_slice(w);
            Slice {
                x,
                profile: Profile::new("p", ProfileKind::Rail, pts, &[]).unwrap(),
                features: Vec::new(),
            }
        })
        .collect();
    SliceSet {
        name: "param".into(),
        slices,
        interpolation: SliceInterpolation::Interpolate,
        kinks: vec![],
        accelerations: vec![],
    }
}

#[test]
fn parametric_crossing_round_trips_through_awkward_forms() {
    use crate::profile_io::measured::tests::{write_form, Form};
    use crate::profile_io::measured::{read_slice_set, LateralDatum, SliceReadOptions};
    let design = crate::geometry::test_designs::reference_design("ref_1in15_bspline").unwrap();
    let c = crate::geometry::Crossing::new(&design).unwrap();
    // Dense near the nose, sparse after it: spacing from 10 mm to 300 mm.
    let xs = [0.15, 0.16, 0.17, 0.3, 0.6, 0.9];
    let set = parametric_polylines(&c, &xs);
    let dir = crate::profile_io::tests::temp_dir("param-awkward");
    let forms = [
        // Metres, z down, the files' y = 0 at the rail centre (35.3 mm outside the gauge
        // point), a folder with positions.csv.
        (
            Form {
                metres: true,
                z_down: true,
                y_origin: -0.0353,
                folder: true,
                features: false,
            },
            LateralDatum::RailCentre { half_width: 0.0353 },
        ),
        // mm, z up, the gauge point 12 mm into the file's y, a .slcs file.
        (
            Form {
                y_origin: 0.012,
                ..Form::default()
            },
            LateralDatum::Offset { y: 0.012 },
        ),
    ];
    for (k, (form, datum)) in forms.into_iter().enumerate() {
        let path = write_form(&set, &dir, &format!("p{k}"), form);
        let opts = SliceReadOptions {
            datum,
            ..SliceReadOptions::default()
        };
        let (back, _) = read_slice_set(&path, &opts).unwrap_or_else(|e| panic!("{e}"));
        let m = MeasuredCrossing::new(vec![nose_and_wing(back).unwrap().0]).unwrap();
        // A measured crossing read back: the same geometry within 0.05 mm at the slices.
        for &x in &xs {
            for (what, p, q) in [
                ("nose top", c.nose_top(x), m.nose_top(x)),
                ("wing top", c.wing_top(x), m.wing_top(x)),
                ("VDBWN", c.vdbwn(x), m.vdbwn(x)),
                ("flangeway", c.flangeway(x), m.flangeway(x)),
                ("nose width", c.nose_width(x), m.nose_width(x)),
            ] {
                let (p, q) = (p.unwrap(), q.unwrap());
                assert!(
                    (p - q).abs() < 0.05e-3,
                    "form {k}, {what} at {x}: {p} vs {q}"
                );
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
