//! The parametric 1:9.25 56E1 design against the S&C benchmark crossing's measured slices
//! (`profiles/measured/uk_crossing/`).

use crate::geometry::test_designs::reference_design;
use crate::geometry::{BodyKind, Crossing, CrossingGeometry, GAUGE_LINE_DEPTH};

fn crossing(name: &str) -> Crossing {
    Crossing::new(&reference_design(name).unwrap()).unwrap()
}

fn kinds(c: &dyn CrossingGeometry, x: f64) -> Vec<BodyKind> {
    c.bodies_at(x).iter().map(|b| b.kind).collect()
}

#[test]
fn the_1in9_25_56e1_design_has_the_plan_of_the_uk_benchmark_crossing() {
    use BodyKind::*;
    let c = crossing("ref_1in9_25_56e1_bspline");
    let d = c.design();
    let mm = d.x_sections.map(|v| (v * 1e5).round() / 1e2);
    assert_eq!(mm, [0.0, 92.23, 184.46, 368.92, 648.2]);
    // The knuckle measured on the slices (profiles/crossings/ref_1in9_25_56e1_bspline.toml).
    assert_eq!(kinds(&c, -0.4709), [ClosureRail]);
    assert_eq!(kinds(&c, -0.4707), [WingRail]);
    assert_eq!(kinds(&c, 0.6482), [NoseRail, WingRail]);
    assert_eq!(kinds(&c, 0.6483), [PlainRail]);
    // The benchmark's slices at 163.84, 326.96 and 366.26 mm (Crossing_57, _75, _77), 3.53 mm
    // after TP in frogbench's x (tools/uk-crossing/measure.py), against the design there:
    // nose width and flangeway on the gauge line and the wing top. Tolerances: 0.03 mm on the
    // width (the TP offset's 0.2 mm uncertainty over 9.223), 0.01 mm on the flangeway and
    // wing top (the design's values are the slices' to 0.01 mm).
    for (x_bench_mm, text) in [
        (163.84, "Crossing_57.txt"),
        (326.96, "Crossing_75.txt"),
        (366.26, "Crossing_77.txt"),
    ] {
        let s = crate::profile_io::measured::tests::uk_slice(text);
        // Nose gauge-side edge, nose field-side edge, wing running edge.
        let e = s.crossings_at_height(-GAUGE_LINE_DEPTH);
        assert_eq!(e.len(), 3, "{x_bench_mm}: {e:?}");
        let x = (x_bench_mm + 3.53) * 1e-3;
        let w = c.nose_width(x).unwrap();
        assert!(
            (w - (e[1] - e[0])).abs() < 0.03e-3,
            "{x_bench_mm}: {w} {e:?}"
        );
        let f = c.flangeway(x).unwrap();
        assert!(
            (f - (e[2] - e[1])).abs() < 0.01e-3,
            "{x_bench_mm}: {f} {e:?}"
        );
        let top = s
            .points()
            .iter()
            .filter(|p| p[0] > e[2])
            .fold(f64::NEG_INFINITY, |m, p| m.max(p[1]));
        let wt = c.wing_top(x).unwrap();
        assert!((wt - top).abs() < 0.01e-3, "{x_bench_mm}: {wt} {top}");
        // The bodies themselves: the nose's gauge-side edge on the through gauge line, the
        // wing's running edge a flangeway beyond the nose (within 0.015 mm: the raised wing
        // body's sampled flank against the flank line the flangeway is computed on).
        let b = c.bodies_at(x);
        let n = b[0].profile.crossings_at_height(-GAUGE_LINE_DEPTH);
        let wg = b[1].profile.crossings_at_height(-GAUGE_LINE_DEPTH);
        // (1 um: the last slice is just past V, where the body is blended towards the head.)
        assert!(
            n[0].abs() < 1e-9 && (n[n.len() - 1] - w).abs() < 1e-6,
            "{x_bench_mm}: {n:?} {w}"
        );
        assert!((wg[0] - w - f).abs() < 0.015e-3, "{x_bench_mm}: {wg:?}");
    }
}
