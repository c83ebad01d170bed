//! Tests of the parametric crossing against the definitions of docs/geometry.md and the thesis.

use super::constraints::dent_depth;
use super::*;
use crate::profile::rail::{head, inclination_one_in};

fn crossing(name: &str) -> Crossing {
    Crossing::new(&reference_design(name).unwrap()).unwrap()
}

fn bspline(h: f64, t: f64, lambda: f64, interp: Interpolation) -> Crossing {
    let mut d = with_bspline(reference_design("ref_1in15_bspline").unwrap(), h, t, lambda);
    d.interpolation = interp;
    Crossing::new(&d).unwrap()
}

fn kinds(c: &dyn CrossingGeometry, x: f64) -> Vec<BodyKind> {
    c.bodies_at(x).iter().map(|b| b.kind).collect()
}

/// Largest vertical distance between the running surfaces of two profiles over `ys`, m.
fn max_dz(a: &Profile, b: &Profile, ys: impl Iterator<Item = f64>) -> f64 {
    ys.filter_map(|y| Some((a.z_at(y)? - b.z_at(y)?).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn bodies_in_each_zone() {
    use BodyKind::*;
    let c = crossing("ref_1in15_bspline");
    assert!((c.x_knuckle() + 0.630).abs() < 1e-12);
    assert!((c.x_end() - 1.050).abs() < 1e-12);
    assert_eq!(kinds(&c, -2.0), [ClosureRail]);
    assert_eq!(kinds(&c, -0.631), [ClosureRail]);
    assert_eq!(kinds(&c, -0.630), [WingRail]);
    assert_eq!(kinds(&c, -0.2), [WingRail]);
    for x in [0.0, 0.1, 0.15, 0.5, 1.0, 1.05] {
        assert_eq!(kinds(&c, x), [NoseRail, WingRail], "x = {x}");
    }
    assert_eq!(kinds(&c, 1.0501), [PlainRail]);
    assert_eq!(c.zone(-0.1), Zone::Throat);
    // The wing rail leaves the gauge line at 1:alpha from the knuckle and keeps the flangeway.
    for x in [-0.6, -0.3, 0.0, 0.3] {
        let w = c.bodies_at(x).pop().unwrap();
        let edge = w.profile.crossings_at_height(-GAUGE_LINE_DEPTH)[0];
        assert!((edge - (x + 0.630) / 15.0).abs() < 1e-9, "x = {x}: {edge}");
    }
}

#[test]
fn closure_wing_and_plain_rail_join_continuously() {
    let c = crossing("ref_1in15_bspline");
    let ys = || (0..=70).map(|i| i as f64 * 1e-3);
    let closure = &c.bodies_at(-0.6301)[0].profile;
    let wing = &c.bodies_at(-0.630)[0].profile;
    assert_eq!(c.bodies_at(-0.630)[0].kind, BodyKind::WingRail);
    assert!(max_dz(closure, wing, ys()) < 1e-15);
    // At the end of the nose the section is the rail head.
    let nose = c.nose_profile(c.x_end()).unwrap();
    let plain = &c.bodies_at(1.0501)[0].profile;
    let d = max_dz(&nose, plain, (1..70).map(|i| i as f64 * 1e-3));
    assert!(d < 2e-5, "nose at IV vs plain rail: {d}");
    // Inclined 60E1: the same, with the tilt applied to the nose.
    let c = crossing("ref_1in12_60e1_bspline");
    let nose = c.nose_profile(c.x_end()).unwrap();
    let plain = &c.bodies_at(c.x_end() + 1e-4)[0].profile;
    let expected = head("60E1")
        .unwrap()
        .track_profile(inclination_one_in(40.0), RAIL_STEP)
        .unwrap();
    assert_eq!(plain, &expected);
    let d = max_dz(&nose, plain, (1..71).map(|i| i as f64 * 1e-3));
    assert!(d < 5e-5, "60E1 nose at IV vs plain rail: {d}");
    // Tilted with the through rail, the nose top at III is lower than designed: the nose
    // centre (10 mm from the gauge line) is 26 mm on the gauge side of the head centre,
    // which the 1:40 tilt lowers by 26/40 = 0.65 mm.
    let x = c.design().x_sections[2];
    let designed = c.design().heights[2] - GAUGE_LINE_DEPTH;
    let top = c.nose_top(x).unwrap();
    assert!(
        (designed - top - 0.026 / 40.0).abs() < 0.15e-3,
        "{designed} {top}"
    );
}

#[test]
fn control_section_widths_are_x_over_alpha() {
    // Thesis Figure 5.1: sections I, II, III, IV where the nose is 0, 10, 20 and 70 mm wide.
    for (name, alpha) in [("ref_1in15_bspline", 15.0), ("ref_1in9_bspline", 9.0)] {
        let c = crossing(name);
        for w_mm in [0.0, 10.0, 20.0, 40.0, 70.0] {
            let x = w_mm * alpha * 1e-3;
            let w = c.nose_width(x).unwrap();
            // At IV the nose is the 54E1 head, 69.989 mm wide (rail_arcs.txt).
            let tol = if w_mm == 70.0 { 0.02e-3 } else { 1e-12 };
            assert!((w - w_mm * 1e-3).abs() < tol, "{name}: {w}");
            if w_mm >= 10.0 {
                // The body itself, on the gauge line: feet at y = 0 and y = x / alpha.
                let b = &c.bodies_at(x)[0].profile;
                let cr = b.crossings_at_height(-GAUGE_LINE_DEPTH);
                assert!(cr[0].abs() < 1e-9, "{name}: {cr:?}");
                assert!((cr[cr.len() - 1] - w).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn heights_at_control_sections_equal_the_design() {
    let c = crossing("ref_1in15_bspline");
    let want = [-14.0, 4.0, 9.0, 11.0, 14.0];
    for (k, &x) in c.design().x_sections.iter().enumerate() {
        let top = c.nose_top(x).unwrap();
        assert!((top - (want[k] - 14.0) * 1e-3).abs() < 1e-12, "section {k}");
        let body = c.nose_profile(x).unwrap().bbox().z_max;
        assert!((body - top).abs() < 1e-12, "section {k}: {body} vs {top}");
    }
    let c = crossing("ref_1in15_semi_ellipse");
    for (k, b) in [(1, 4.0), (2, 9.0)] {
        let x = c.design().x_sections[k];
        assert!((c.nose_top(x).unwrap() - (b - 14.0) * 1e-3).abs() < 1e-12);
    }
}

#[test]
fn height_profile_is_monotone_and_vdbwn_falls_to_zero() {
    for name in [
        "ref_1in15_bspline",
        "ref_1in15_semi_ellipse",
        "ref_1in9_bspline",
    ] {
        let c = crossing(name);
        let n = 1000;
        let mut prev_top = f64::NEG_INFINITY;
        let mut prev_v = f64::INFINITY;
        for i in 0..=n {
            let x = c.x_end() * i as f64 / n as f64;
            let top = c.nose_top(x).unwrap();
            let v = c.vdbwn(x).unwrap();
            assert!(top >= prev_top - 1e-15, "{name}: height falls at {x}");
            assert!(v <= prev_v + 1e-15, "{name}: VDBWN rises at {x}");
            if i < n {
                assert!(v > 0.0, "{name}: VDBWN {v} at {x}");
            }
            prev_top = top;
            prev_v = v;
        }
        assert!(c.vdbwn(c.x_end()).unwrap().abs() < 1e-15);
        assert_eq!(c.vdbwn(-0.1), None);
        assert_eq!(c.vdbwn(1.2), None);
    }
}

#[test]
fn vdbwn_of_the_thesis_designs() {
    // Thesis 5.5.4 (Paper E 5.2): optimum [h, t, lambda] = [7.030, 3.186, 0.155], impact at
    // about 500 mm from TP, "where the vertical distance between the top of the wing rail and
    // the nose rail was 4.82 mm". Linear interpolation III-V gives 14 - (7.030 + 3.186 * 2/3)
    // = 4.846 mm; tolerance 0.05 mm (the impact location is "approximately" 500 mm).
    let c = bspline(7.030, 3.186, 0.155, Interpolation::Linear);
    let v = c.vdbwn(0.5).unwrap() * 1e3;
    assert!((v - 4.82).abs() < 0.05, "{v}");
    let c = bspline(7.030, 3.186, 0.155, Interpolation::Pchip);
    let v = c.vdbwn(0.5).unwrap() * 1e3;
    assert!((v - 4.82).abs() < 0.15, "{v}");
    // The thesis' construction follows the linear heights 100 mm from V within 1 micrometre.
    let c = bspline(7.030, 3.186, 0.155, Interpolation::Thesis);
    let v = c.vdbwn(0.5).unwrap() * 1e3;
    assert!((v - 4.846).abs() < 1e-3, "{v}");
    // Paper C optimum of problem I: b1 "around 9", b2 "around 10" mm, impact at about 205 mm
    // with a VDBWN of 4.63 mm (thesis 5.5.4): 14 - (9 + 55/150) = 4.633 mm.
    let mut d = with_semi_ellipse(
        reference_design("ref_1in15_semi_ellipse").unwrap(),
        [7.0, 9.0, 9.0, 10.0],
    );
    d.interpolation = Interpolation::Linear;
    let c = Crossing::new(&d).unwrap();
    let v = c.vdbwn(0.205).unwrap() * 1e3;
    assert!((v - 4.63).abs() < 0.05, "{v}");
}

#[test]
fn bspline_sections_are_symmetric_convex_and_interpolate_their_ends() {
    let c = crossing("ref_1in15_bspline");
    for x_mm in [150.0, 200.0, 300.0, 450.0, 600.0, 750.0, 900.0, 1050.0] {
        let x = x_mm * 1e-3;
        let half = c.nose_half_section(x).unwrap();
        let h = c.nose_top(x).unwrap() + GAUGE_LINE_DEPTH;
        assert!(
            half[0][0].abs() < 1e-15 && (half[0][1] - h).abs() < 1e-15,
            "top at {x_mm}"
        );
        let rf = 0.5 * c.nose_width(x).unwrap();
        let foot = half[half.len() - 1];
        assert!(
            (foot[0] - rf).abs() < 1e-15 && foot[1].abs() < 1e-15,
            "foot at {x_mm}"
        );
        // Convex: no dent deeper than 2 micrometres (measured: none on Paper D's sections with
        // the continuous exchange; the former construction's P2 on P1 dented by 1.6
        // micrometres near 477 mm; constraint tolerance 10).
        let dent = dent_depth(&half);
        assert!(dent < 2e-6, "dent {dent} at {x_mm}");
        // The body is symmetric about the nose centre line.
        let p = c.nose_profile(x).unwrap();
        let yc = rf;
        for f in [0.1, 0.3, 0.6, 0.9] {
            let r = f * yc;
            let (a, b) = (p.z_at(yc - r).unwrap(), p.z_at(yc + r).unwrap());
            assert!((a - b).abs() < 1e-12, "{x_mm}: {a} vs {b}");
        }
    }
}

#[test]
fn semi_ellipse_reproduces_its_semi_axes() {
    let c = crossing("ref_1in15_semi_ellipse");
    for (x, a, b) in [(0.150, 4e-3, 4e-3), (0.300, 9e-3, 9e-3)] {
        let half = c.nose_half_section(x).unwrap();
        let (top, foot) = (half[0], half[half.len() - 1]);
        assert!(top[0] == 0.0 && (top[1] - b).abs() < 1e-15, "{top:?}");
        assert!((foot[0] - a).abs() < 1e-15 && foot[1] == 0.0, "{foot:?}");
        for p in &half {
            assert!(((p[0] / a).powi(2) + (p[1] / b).powi(2) - 1.0).abs() < 1e-12);
        }
        assert!((c.nose_width(x).unwrap() - 2.0 * a).abs() < 1e-15);
        let w = c.nose_profile(x).unwrap();
        let cr = w.crossings_at_height(-GAUGE_LINE_DEPTH);
        assert!((cr[cr.len() - 1] - cr[0] - 2.0 * a).abs() < 1e-9, "{cr:?}");
        // The nose is 1 mm narrower than the V on each side: the gauge widens by 1 mm.
        assert!((c.gauge_change(x).unwrap() - 1e-3).abs() < 1e-15);
        // Flangeway: wing at 42 + x/alpha, nose edge at x/(2 alpha) + a.
        let f = c.flangeway(x).unwrap();
        assert!((f - (0.042 + x / 30.0 - a)).abs() < 1e-12, "{f}");
    }
}

#[test]
fn derived_quantities_of_the_bspline_reference() {
    let c = crossing("ref_1in15_bspline");
    for x in [0.0, 0.2, 0.6, 1.0] {
        let f = c.flangeway(x).unwrap();
        assert!((f - 0.042).abs() < 1.1e-5, "{f}");
        assert_eq!(c.wing_top(x), Some(0.0));
    }
    assert_eq!(c.gauge_change(0.3), Some(0.0));
    assert_eq!(c.gauge_change(0.05), None); // the nose is below the gauge line there
    assert_eq!(c.gauge_change(-0.3), None);
    assert_eq!(c.gauge_change(-1.0), Some(0.0));
    assert_eq!(c.flangeway(-0.1), None);
    assert_eq!(c.nose_width(1.2), None);
    // The default (body-measuring) implementations agree with the exact ones.
    struct ByBodies<'a>(&'a Crossing);
    impl CrossingGeometry for ByBodies<'_> {
        fn bodies_at(&self, x: f64) -> Vec<Body> {
            self.0.bodies_at(x)
        }
        fn x_range(&self) -> (f64, f64) {
            self.0.x_range()
        }
    }
    let m = ByBodies(&c);
    for x in [0.2, 0.45, 0.8] {
        assert!((m.nose_top(x).unwrap() - c.nose_top(x).unwrap()).abs() < 1e-12);
        assert!((m.vdbwn(x).unwrap() - c.vdbwn(x).unwrap()).abs() < 1e-12);
        assert!((m.flangeway(x).unwrap() - c.flangeway(x).unwrap()).abs() < 1e-9);
        assert!((m.nose_width(x).unwrap() - c.nose_width(x).unwrap()).abs() < 1e-9);
        assert!(m.gauge_change(x).unwrap().abs() < 1e-9);
    }
}

#[test]
fn wing_raise_shifts_the_wing_and_the_vdbwn() {
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    d.wing_raise[2] = 1.0 * 1e-3;
    d.wing_raise[3] = 1.0 * 1e-3;
    let c = Crossing::new(&d).unwrap();
    let r = crossing("ref_1in15_bspline");
    for x in [0.3, 0.6] {
        assert!((c.wing_top(x).unwrap() - 1e-3).abs() < 1e-15);
        let dv = c.vdbwn(x).unwrap() - r.vdbwn(x).unwrap();
        assert!((dv - 1e-3).abs() < 1e-15, "Paper D eq. 6: dVDBWN = d - h");
        let top = c.bodies_at(x)[1].profile.bbox().z_max;
        assert!((top - 1e-3).abs() < 1e-12);
    }
    assert_eq!(c.wing_top(c.x_knuckle()), Some(0.0));
    // Raised 1 mm, the wing's 1:20 flank reaches 0.05 mm further into the flangeway.
    let f = c.flangeway(0.3).unwrap();
    assert!((f - (0.042 - 0.05e-3)).abs() < 2e-6, "{f}");
}

#[test]
fn the_surface_is_continuous_along_the_track() {
    // No steps: every point of the half-section moves with a bounded slope along x. The
    // steepest part is the tip ramp I-II (PCHIP slope 0.16 at TP); beyond II the nose rises
    // by less than 0.06 per unit length and widens by 1/(2 alpha) = 0.033.
    for name in ["ref_1in15_bspline", "ref_1in15_semi_ellipse"] {
        let c = crossing(name);
        let dx = 0.25e-3;
        let n = crate::num::floor_index(c.x_end() / dx, 1 << 20);
        let mut prev: Option<Vec<[f64; 2]>> = None;
        for i in 0..=n {
            let x = i as f64 * dx;
            let cur = c.nose_half_section(x);
            if let (Some(a), Some(b)) = (&prev, &cur) {
                let s = a
                    .iter()
                    .zip(b)
                    .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]) / dx)
                    .fold(0.0, f64::max);
                let bound = if x <= 0.155 { 0.25 } else { 0.1 };
                assert!(s < bound, "{name}: slope {s} at {x}");
            }
            prev = cur;
        }
        // Where the nose top rises through the gauge line the flat-topped tip and the curved
        // section meet without a step.
        let x0 = (0..=n)
            .map(|i| i as f64 * dx)
            .find(|&x| c.nose_top(x).unwrap() > -GAUGE_LINE_DEPTH)
            .unwrap();
        for x in [x0 - dx, x0, x0 + dx] {
            let a = c.nose_profile(x).unwrap().bbox().z_max;
            let b = c.nose_profile(x + dx).unwrap().bbox().z_max;
            assert!((a - b).abs() < 0.25 * dx, "{name} at {x}");
        }
    }
}

#[test]
fn every_design_in_bounds_builds() {
    // Corners of the design spaces (Paper C eq. 7, Paper E eq. 5).
    for h in [5.0, 14.0] {
        for t in [0.0, 6.0] {
            for l in [-0.2, 1.0] {
                bspline(h, t, l, Interpolation::Pchip);
                bspline(h, t, l, Interpolation::Thesis);
                bspline(h, t, l, Interpolation::Linear);
            }
        }
    }
    // Raised and lowered noses at section II (Paper D's DOE raises the whole profile by up to
    // 2 mm): the thesis' surface builds them without a self-intersecting section.
    for ii in [2.0, 4.5, 5.0, 6.0, 8.0] {
        for h in [5.0, 9.0, 11.0, 14.0] {
            let mut d = with_bspline(
                reference_design("ref_1in15_bspline").unwrap(),
                h,
                2.0,
                1.0 / 3.0,
            );
            d.heights[1] = ii * 1e-3;
            Crossing::new(&d).unwrap_or_else(|e| panic!("II {ii} h {h}: {e}"));
        }
    }
    for a1 in [2.0, 13.0] {
        for b1 in [2.0, 14.0] {
            for a2 in [2.0, 18.0] {
                for b2 in [2.0, 14.0] {
                    let d = with_semi_ellipse(
                        reference_design("ref_1in15_semi_ellipse").unwrap(),
                        [a1, b1, a2, b2],
                    );
                    Crossing::new(&d).unwrap_or_else(|e| panic!("{a1} {b1} {a2} {b2}: {e}"));
                }
            }
        }
    }
}

#[test]
fn the_thesis_surface_passes_through_its_profiles_and_joins_the_plain_rail_smoothly() {
    let c = crossing("ref_1in15_bspline");
    let mut lin = reference_design("ref_1in15_bspline").unwrap();
    lin.interpolation = Interpolation::Linear;
    let lin = Crossing::new(&lin).unwrap();
    // At the generated profiles (every 15 mm, Paper D Table D-1) the surface is the section
    // built there: the heights are linear between the control sections.
    for k in 10..=70 {
        let x = k as f64 * 0.015;
        let (a, b) = (c.nose_profile(x).unwrap(), lin.nose_profile(x).unwrap());
        let y0 = a.bbox().y_min.max(b.bbox().y_min);
        let dz = max_dz(&a, &b, (0..=200).map(|i| y0 + i as f64 * 0.2e-3));
        // The linear construction's blend is a smoothstep, the thesis' linear: equal at the
        // profiles before V only.
        if x <= 0.6 + 1e-9 {
            assert!(dz < 1e-9, "{x}: {dz}");
        }
        let h = c.nose_top(x).unwrap() - lin.nose_top(x).unwrap();
        assert!(h.abs() < 1e-12, "height at {x}: {h}");
    }
    // Between profiles the surface is the linear construction, except within one profile
    // interval of a control section, where it rounds the slope break without overshoot: it
    // stays between the linear heights at the interval's ends.
    for i in 0..=1000 {
        let x = 0.12 + 0.93 * i as f64 / 1000.0;
        let d = (c.nose_top(x).unwrap() - lin.nose_top(x).unwrap()).abs();
        let near = [0.15, 0.3, 0.6, 1.05]
            .iter()
            .any(|&xc| (x - xc).abs() < 0.015 + 1e-9);
        if near {
            let (a, b) = (
                lin.nose_top(x - 0.015).unwrap(),
                lin.nose_top(x.min(1.035) + 0.015).unwrap(),
            );
            let t = c.nose_top(x).unwrap();
            assert!(t >= a.min(b) - 1e-12 && t <= a.max(b) + 1e-12, "{x}: {t}");
        } else {
            assert!(d < 1e-12, "{x}: {d}");
        }
    }
    // At IV the surface meets the plain rail with zero slope; the linear heights break by
    // 3 mm / 450 mm = 6.7 mrad there.
    let slope =
        |g: &Crossing| (g.nose_top(1.05).unwrap() - g.nose_top(1.05 - 1e-6).unwrap()) / 1e-6;
    assert!(slope(&c).abs() < 2e-6, "{}", slope(&c));
    assert!((slope(&lin) - 3.0 / 450.0).abs() < 1e-6, "{}", slope(&lin));
}

#[test]
fn the_reference_sections_are_smooth_where_the_wheel_lands() {
    // Paper D 4: "a smooth convex curve". The sharpest section of the 1:15 and 1:9 references
    // where the wheel can land is 4.3 mm or more (where P2 passes P1), above the 3 mm
    // threshold; Paper D's literal exchange bends with about 2.5 mm there and a knee of P2
    // placed on P1 with 0.6-1.8 mm (docs/geometry.md 4).
    for name in [
        "ref_1in15_bspline",
        "ref_1in9_bspline",
        "ref_1in15_semi_ellipse",
    ] {
        let c = crossing(name);
        let (x, s) = sharpest_section(&c).unwrap();
        assert!(s.radius > 4.0e-3, "{name}: {} mm at {x}", s.radius * 1e3);
        assert!(s.radius > MIN_SECTION_RADIUS);
    }
}

/// A nose body whose half-section above the gauge line is the B-spline of `ctrl` (m),
/// standing on the gauge line with its centre at `yc`.
fn body_of(ctrl: &[[f64; 2]; 6], yc: f64) -> Vec<Body> {
    let half: Vec<[f64; 2]> = (0..=40)
        .map(|k| bspline_point(ctrl, k as f64 / 40.0))
        .collect();
    let zg = -GAUGE_LINE_DEPTH;
    let mut pts: Vec<[f64; 2]> = half.iter().rev().map(|p| [yc - p[0], zg + p[1]]).collect();
    pts.extend(half[1..].iter().map(|p| [yc + p[0], zg + p[1]]));
    let profile = Profile::new("nose", crate::profile::ProfileKind::Rail, pts, &[]).unwrap();
    vec![Body {
        kind: BodyKind::NoseRail,
        profile,
    }]
}

#[test]
fn a_knee_and_paper_ds_literal_exchange_are_reported_sharp() {
    // 480 mm on the 1:15 reference (linear heights): h = 10.2 mm, r_f = 16 mm, just after
    // P2 passes P1.
    let (h, rf) = (10.2e-3, 16e-3);
    let lit = control_points_with(Exchange::PaperD, h, rf, 1.0 / 3.0, 1.0 / 25.0);
    let cont = bspline_control_points(h, rf, 1.0 / 3.0, 1.0 / 25.0);
    let r = |c: &[[f64; 2]; 6]| nose_sharpness(&body_of(c, rf)).unwrap().radius;
    assert!(r(&lit) < MIN_SECTION_RADIUS, "{}", r(&lit));
    assert!(r(&cont) > 4.5e-3, "{}", r(&cont));
    // The former construction at 300 mm: P2 on P1, a double point off the top centre.
    let (h, rf) = (9e-3, 10e-3);
    let mut knee = bspline_control_points(h, rf, 1.0 / 3.0, 1.0 / 25.0);
    knee[1] = knee[2];
    assert!(r(&knee) < 1.5e-3, "{}", r(&knee));
}

#[test]
fn the_1in9_25_56e1_nose_ends_on_the_56e1_rail() {
    // At IV the nose is the upright 56E1 head, though the V is 70.28 mm wide there (IV at the
    // benchmark's full-height section, 648.2 mm) and the head 69.775 mm (rail_arcs.txt): the
    // foot approaches the head's half width between V and IV (docs/geometry.md 4).
    let c = crossing("ref_1in9_25_56e1_bspline");
    let nose = c.nose_profile(c.x_end()).unwrap();
    let plain = &c.bodies_at(c.x_end() + 1e-4)[0].profile;
    let expected = head("56E1").unwrap().track_profile(0.0, RAIL_STEP).unwrap();
    assert_eq!(plain, &expected);
    let w = c.nose_width(c.x_end()).unwrap();
    assert!((w - 69.775e-3).abs() < 1e-6, "{w}");
    let d = max_dz(&nose, plain, (1..70).map(|i| i as f64 * 1e-3));
    assert!(d < 5e-5, "56E1 nose at IV vs plain rail: {d}");
    // The height profile rises monotonically to the nominal top at IV; VDBWN falls to the
    // wing raise there (3.30 mm, measured) instead of 0.
    let n = 500;
    let mut prev = f64::NEG_INFINITY;
    for i in 0..=n {
        let x = c.x_end() * i as f64 / n as f64;
        let top = c.nose_top(x).unwrap();
        assert!(top >= prev - 1e-15, "height falls at {x}");
        prev = top;
    }
    assert!(prev.abs() < 1e-12);
    assert!((c.vdbwn(c.x_end()).unwrap() - 3.30e-3).abs() < 1e-9);
    let (x, s) = sharpest_section(&c).unwrap();
    assert!(
        s.radius > MIN_SECTION_RADIUS,
        "{} mm at {x}",
        s.radius * 1e3
    );
}
