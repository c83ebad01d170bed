//! Tests of the Hertz solver (kept apart to keep `hertz.rs` short).

use super::*;
use crate::contact::{complete_elliptic_complementary, Material};

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

/// `docs/reference/kalker_hertz.txt` section 3: theta [deg], m, n, r.
const TABLE: [[f64; 4]; 21] = [
    [0.5, 60.9690, 0.1022, 0.0812],
    [1.0, 36.9319, 0.1313, 0.1211],
    [2.0, 22.2432, 0.1692, 0.1793],
    [5.0, 11.2381, 0.2381, 0.2969],
    [10.0, 6.6115, 0.3110, 0.4280],
    [15.0, 4.8077, 0.3657, 0.5253],
    [20.0, 3.8160, 0.4121, 0.6038],
    [25.0, 3.1788, 0.4540, 0.6698],
    [30.0, 2.7306, 0.4931, 0.7263],
    [35.0, 2.3961, 0.5306, 0.7752],
    [40.0, 2.1357, 0.5673, 0.8177],
    [45.0, 1.9265, 0.6038, 0.8547],
    [50.0, 1.7541, 0.6407, 0.8867],
    [55.0, 1.6094, 0.6783, 0.9143],
    [60.0, 1.4858, 0.7171, 0.9376],
    [65.0, 1.3788, 0.7575, 0.9570],
    [70.0, 1.2851, 0.7999, 0.9726],
    [75.0, 1.2020, 0.8448, 0.9847],
    [80.0, 1.1278, 0.8927, 0.9932],
    [85.0, 1.0609, 0.9442, 0.9983],
    [90.0, 1.0000, 1.0000, 1.0000],
];

#[test]
fn matches_the_m_n_r_table_in_both_orientations() {
    // Source: docs/reference/kalker_hertz.txt section 3 (Johnson ch. 4, elliptic integrals), values
    // to 4 decimals; tolerance 1e-3 relative. A + B = 1, 3F/(4E*(A+B)) = 1e-6, so that
    // a = m * 1e-2 m, b = n * 1e-2 m, delta = r * 1e-4 m. theta <= 2 deg has A/B < 1e-3, below
    // the default fallback floor, so the floor is lowered to 1e-6 here.
    let e_star = 1e11;
    let load = 4.0 * e_star * 1e-6 / 3.0;
    for [theta, m, n, r] in TABLE {
        let c = theta.to_radians().cos();
        let (a_c, b_c) = (0.5 * (1.0 - c), 0.5 * (1.0 + c));
        let s =
            HertzShape::with_min_ratio(Curvatures::new(a_c, b_c).unwrap(), e_star, 1e-6).unwrap();
        assert!(!s.conformal_fallback());
        let p = s.patch(load).unwrap();
        assert!(
            rel(p.a, m * 1e-2) < 1e-3,
            "theta {theta}: a {} vs m {m}",
            p.a
        );
        assert!(
            rel(p.b, n * 1e-2) < 1e-3,
            "theta {theta}: b {} vs n {n}",
            p.b
        );
        assert!(
            rel(p.delta, r * 1e-4) < 1e-3,
            "theta {theta}: delta {}",
            p.delta
        );
        // Swapped curvatures: the long axis moves to y, the approach is unchanged.
        let q = HertzShape::with_min_ratio(Curvatures::new(b_c, a_c).unwrap(), e_star, 1e-6)
            .unwrap()
            .patch(load)
            .unwrap();
        assert!(rel(q.a, p.b) < 1e-14 && rel(q.b, p.a) < 1e-14);
        assert!(rel(q.delta, p.delta) < 1e-14 && rel(q.c_h, p.c_h) < 1e-14);
    }
}

#[test]
fn the_long_axis_lies_along_the_smaller_curvature() {
    // Johnson 4.2: the ellipse is elongated in the direction of the smaller relative curvature.
    let mat = MaterialPair::steel();
    let along_x = HertzPatch::new(Curvatures::new(1.0, 3.0).unwrap(), &mat, 1e5).unwrap();
    assert!(along_x.a > along_x.b);
    let along_y = HertzPatch::new(Curvatures::new(3.0, 1.0).unwrap(), &mat, 1e5).unwrap();
    assert!(along_y.b > along_y.a);
}

#[test]
fn sphere_on_plane_closed_form() {
    // Johnson eq. 4.22-4.23 (sphere radius R on a flat): a = (3NR/(4E*))^(1/3), delta = a^2/R,
    // p0 = 3N/(2 pi a^2). Tolerance 1e-12 relative.
    let (r, load) = (0.5, 2e4);
    let mat = MaterialPair::steel();
    let e_star = mat.e_star();
    let a_ref = (3.0 * load * r / (4.0 * e_star)).cbrt();
    let curv = Curvatures::from_radii(r, r, f64::INFINITY, f64::INFINITY).unwrap();
    let p = HertzPatch::new(curv, &mat, load).unwrap();
    assert!(
        rel(p.a, a_ref) < 1e-12 && rel(p.b, a_ref) < 1e-12,
        "{} {}",
        p.a,
        a_ref
    );
    assert!(rel(p.delta, a_ref * a_ref / r) < 1e-12);
    assert!(rel(p.p0, 3.0 * load / (2.0 * PI * a_ref * a_ref)) < 1e-12);
    // Two equal cylinders crossed at right angles behave like the sphere on a flat (Johnson 4.2):
    // here a wheel of radius r flat laterally on a rail crown of radius r, straight rail.
    let crossed = Curvatures::from_radii(r, f64::INFINITY, r, f64::INFINITY).unwrap();
    let q = HertzPatch::new(crossed, &mat, load).unwrap();
    assert!(rel(q.a, a_ref) < 1e-12 && rel(q.delta, p.delta) < 1e-12);
}

#[test]
fn semi_axes_satisfy_johnsons_curvature_relations() {
    // Johnson eq. 4.39 (independent check through the public elliptic integrals):
    // A_s = (p0/E*)(short/(e^2 long^2))(K - E), B_l = (p0/E*)(short/(e^2 long^2))(long^2/short^2 E - K).
    // Tolerance 1e-10 relative.
    let mat = MaterialPair::steel();
    for (ca, cb) in [(1.087, 1.667), (1.087, 40.0), (25.0, 1.1), (1.0, 999.0)] {
        let p = HertzPatch::new(Curvatures::new(ca, cb).unwrap(), &mat, 8e4).unwrap();
        let (long, short) = (p.a.max(p.b), p.a.min(p.b));
        let g = short / long;
        let (k, e) = complete_elliptic_complementary(g).unwrap();
        let e2 = 1.0 - g * g;
        let f = p.p0 / mat.e_star() * short / (e2 * long * long);
        let a_s = f * (k - e);
        let b_l = f * (e / (g * g) - k);
        assert!(rel(a_s, ca.min(cb)) < 1e-10, "A {a_s} vs {}", ca.min(cb));
        assert!(rel(b_l, ca.max(cb)) < 1e-10, "B {b_l} vs {}", ca.max(cb));
    }
}

#[test]
fn wheel_on_r300_crown_stiffness() {
    // Source: docs/parameters.md, "Hertz constant, wheel r = 0.46 m on the R300 crown:
    // about 9.3e10 N/m^1.5" (steel E = 210 GPa, nu = 0.3, wheel flat laterally, straight rail).
    // Tolerance 5 %.
    let curv = Curvatures::from_radii(0.46, f64::INFINITY, 0.3, f64::INFINITY).unwrap();
    let mat = MaterialPair::new(Material::STEEL, Material::STEEL).unwrap();
    let p = HertzPatch::new(curv, &mat, 1e5).unwrap();
    assert!(rel(p.c_h, 9.3e10) < 0.05, "c_h {}", p.c_h);
    // A = 1.087 < B = 1.667: the ellipse is longer in the rolling direction.
    assert!(p.a > p.b);
    // Definition N = c_h delta^1.5; tolerance 1e-12.
    assert!(rel(p.c_h * p.delta.powf(1.5), 1e5) < 1e-12);
}

#[test]
fn penetration_round_trip_and_load_scaling() {
    // Hertz scaling (Johnson 4.2): a ~ N^(1/3), delta ~ N^(2/3); c_h independent of N.
    // Tolerance 1e-12 relative.
    let mat = MaterialPair::steel();
    let shape = HertzShape::new(Curvatures::new(1.1, 7.0).unwrap(), mat.e_star()).unwrap();
    let p1 = shape.patch(1e4).unwrap();
    let p8 = shape.patch(8e4).unwrap();
    assert!(rel(p8.a, 2.0 * p1.a) < 1e-12 && rel(p8.b, 2.0 * p1.b) < 1e-12);
    assert!(rel(p8.delta, 4.0 * p1.delta) < 1e-12 && p8.c_h == p1.c_h);
    let back = shape.from_penetration(p8.delta).unwrap();
    assert!(rel(back.load, 8e4) < 1e-12 && rel(back.a, p8.a) < 1e-12);
    let zero = shape.patch(0.0).unwrap();
    assert_eq!((zero.a, zero.b, zero.p0, zero.delta), (0.0, 0.0, 0.0, 0.0));
    assert_eq!(shape.from_penetration(0.0).unwrap().load, 0.0);
}

fn c_unit() -> Curvatures {
    Curvatures::new(1.0, 1.0).unwrap()
}

#[test]
fn conformal_fallback_is_flagged_and_finite() {
    // Module docs: smaller curvature floored at MIN_CURVATURE_RATIO times the larger.
    let mat = MaterialPair::steel();
    // Concave wheel throat (R = -0.1 m) on a flatter crown (R = 0.3 m): B < 0.
    let curv = Curvatures::from_radii(0.46, -0.1, 0.3, f64::INFINITY).unwrap();
    assert!(curv.b < 0.0);
    let p = HertzPatch::new(curv, &mat, 5e4).unwrap();
    assert!(p.conformal_fallback);
    for v in [p.a, p.b, p.p0, p.delta, p.c_h] {
        assert!(v.is_finite() && v > 0.0);
    }
    assert!(p.b > 10.0 * p.a, "long lateral patch");
    // Exactly at the floor the two branches agree (continuity).
    let big = 2.0;
    let at = HertzPatch::new(Curvatures::new(big * 1e-3, big).unwrap(), &mat, 5e4).unwrap();
    let below = HertzPatch::new(Curvatures::new(-5.0, big).unwrap(), &mat, 5e4).unwrap();
    assert!(!at.conformal_fallback && below.conformal_fallback);
    assert!(rel(at.a, below.a) < 1e-14 && rel(at.b, below.b) < 1e-14);
    let normal = HertzPatch::new(Curvatures::new(1.0, 2.0).unwrap(), &mat, 5e4).unwrap();
    assert!(!normal.conformal_fallback);
    // Convex but more elongated than the floor allows: also clamped and flagged.
    let thin = HertzPatch::new(Curvatures::new(1e-4, 1.0).unwrap(), &mat, 5e4).unwrap();
    assert!(thin.conformal_fallback);
    assert!(HertzShape::with_min_ratio(c_unit(), mat.e_star(), 0.0).is_err());
}

#[test]
fn bad_inputs_are_typed_errors() {
    let mat = MaterialPair::steel();
    let c = Curvatures::new(1.0, 2.0).unwrap();
    for load in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            HertzPatch::new(c, &mat, load),
            Err(ContactError::BadLoad { .. })
        ));
    }
    assert!(matches!(
        HertzPatch::from_penetration(c, &mat, -1e-6),
        Err(ContactError::BadApproach { .. })
    ));
    assert!(matches!(
        HertzPatch::new(Curvatures { a: -1.0, b: 0.0 }, &mat, 1.0),
        Err(ContactError::NonConvex { .. })
    ));
    assert!(matches!(
        Curvatures::new(f64::NAN, 1.0),
        Err(ContactError::BadCurvature { .. })
    ));
    assert!(matches!(
        Curvatures::from_radii(0.0, 1.0, 1.0, 1.0),
        Err(ContactError::BadRadius { .. })
    ));
    for (e, nu) in [(0.0, 0.3), (210e9, 0.5), (210e9, -1.0), (f64::NAN, 0.3)] {
        assert!(matches!(
            Material::new(e, nu),
            Err(ContactError::BadMaterial { .. })
        ));
        assert!(matches!(
            MaterialPair::from_combined(e, nu),
            Err(ContactError::BadMaterial { .. })
        ));
    }
}
