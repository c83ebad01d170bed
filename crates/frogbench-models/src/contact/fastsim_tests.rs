//! Tests of FASTSIM (kept apart to keep `fastsim.rs` short).

use super::*;
use crate::contact::model::NormalPatch;
use crate::contact::HertzShape;

const A: f64 = 6e-3;
const B: f64 = 5e-3;
const N: f64 = 8e4;
const MU: f64 = 0.35;

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

fn run(creep: Creepage, n: usize, bound: TractionBound) -> CreepForces {
    let mat = MaterialPair::steel();
    let flex = Flexibilities::new(A, B, &mat).unwrap();
    let opts = FastsimOptions::new(n, n, bound).unwrap();
    fastsim(A, B, N, MU, &flex, &creep, &opts).unwrap()
}

fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
    Creepage::new(xi, eta, phi).unwrap()
}

#[test]
fn small_creepage_gives_kalkers_linear_theory() {
    // Kalker linear theory (docs/reference/kalker_hertz.txt section 1): Fx = -G c^2 C11 xi,
    // Fy = -G c^2 C22 eta - G c^3 C23 phi. FASTSIM's flexibilities (section 2) reproduce these
    // in the continuum limit; 40 x 40 grid, tolerance 1 % (Fx, Fy from eta) and 2 % (spin).
    let mat = MaterialPair::steel();
    let g = mat.shear_modulus();
    let c = kalker_coefficients(A / B, mat.poisson_ratio()).unwrap();
    let c2 = A * B;
    let c3 = c2 * c2.sqrt();
    for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
        let f = run(creep(1e-7, 0.0, 0.0), 40, bound);
        assert!(
            rel(f.fx, -g * c2 * c.c11 * 1e-7) < 0.01,
            "{bound:?} fx {}",
            f.fx
        );
        assert!(f.fy.abs() < 1e-9 * f.fx.abs());
        assert!(f.adhesion_fraction > 0.99);
        let f = run(creep(0.0, 1e-7, 0.0), 40, bound);
        assert!(
            rel(f.fy, -g * c2 * c.c22 * 1e-7) < 0.01,
            "{bound:?} fy {}",
            f.fy
        );
        let f = run(creep(0.0, 0.0, 1e-5), 40, bound);
        assert!(
            rel(f.fy, -g * c3 * c.c23 * 1e-5) < 0.02,
            "{bound:?} spin fy {}",
            f.fy
        );
        assert!(f.fx.abs() < 1e-9 * f.fy.abs());
    }
}

#[test]
fn large_creepage_saturates_at_mu_n() {
    // Coulomb limit: with full slip |F| = integral of the traction bound = mu N; 20 x 20 grid
    // (default), tolerance 1 %.
    for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
        for cr in [
            creep(0.5, 0.0, 0.0),
            creep(0.0, -0.5, 0.0),
            creep(0.3, 0.4, 0.0),
        ] {
            let f = run(cr, 20, bound);
            let total = f.fx.hypot(f.fy);
            assert!(rel(total, MU * N) < 0.01, "{bound:?} {cr:?}: {total}");
            assert!(f.slip_fraction > 0.999 && f.adhesion_fraction < 1e-3);
            // Full slip: FASTSIM's traction everywhere points along -(xi/L1, eta/L2), the
            // direction of its first trial step (not along the creepage unless L1 = L2);
            // tolerance 1e-9.
            let flex = Flexibilities::new(A, B, &MaterialPair::steel()).unwrap();
            let (dx, dy) = (cr.xi / flex.l1, cr.eta / flex.l2);
            let cross = f.fx * dy - f.fy * dx;
            assert!(cross.abs() < 1e-9 * total * dx.hypot(dy));
            assert!(f.fx * cr.xi + f.fy * cr.eta < 0.0);
        }
    }
}

#[test]
fn reversing_the_creepage_reverses_the_forces() {
    // Odd symmetry of the simplified theory: tolerance 1e-12 relative.
    for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
        let p = run(creep(1e-3, -7e-4, 0.4), 20, bound);
        let m = run(creep(-1e-3, 7e-4, -0.4), 20, bound);
        for (x, y) in [(p.fx, m.fx), (p.fy, m.fy), (p.mz, m.mz)] {
            assert!((x + y).abs() <= 1e-12 * x.abs().max(y.abs()), "{x} vs {y}");
        }
        assert_eq!(p.adhesion_fraction, m.adhesion_fraction);
    }
}

#[test]
fn grid_refinement_converges() {
    // Discretisation error must shrink with the grid (partial slip, about half saturated).
    for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
        let f: Vec<CreepForces> = [10, 20, 40, 80, 160]
            .iter()
            .map(|&n| run(creep(1e-3, 5e-4, 0.2), n, bound))
            .collect();
        let d: Vec<f64> = f
            .windows(2)
            .map(|w| (w[1].fx - w[0].fx).hypot(w[1].fy - w[0].fy))
            .collect();
        for w in d.windows(2) {
            assert!(w[1] < w[0], "{bound:?}: differences {d:?}");
        }
        assert!(d[3] < 2e-3 * MU * N, "{bound:?}: {d:?}");
        assert!(f[4].slip_fraction > 0.1 && f[4].adhesion_fraction > 0.1);
    }
}

#[test]
fn pure_longitudinal_creepage_matches_the_strip_solution() {
    // Closed form of the simplified theory with the parabolic bound G0 (a_j^2 - x^2)/a^2,
    // G0 = 2 mu N/(pi a b), k = xi/L1 (derived in each strip as in Kalker 1982): strip force per
    // unit width -(4/3) G0 a_j^3/a^2 (1 - (1 - u)^3), u = min(1, k a^2/(2 a_j G0)).
    // Integrated over y with 200 000 midpoints; FASTSIM on 200 x 200; tolerance 0.5 %.
    let mat = MaterialPair::steel();
    let flex = Flexibilities::new(A, B, &mat).unwrap();
    let g0 = MU * 2.0 * N / (PI * A * B);
    for xi in [2e-4, 1e-3, 3e-3] {
        let k = xi / flex.l1;
        let m = 200_000;
        let dy = 2.0 * B / m as f64;
        let exact: f64 = (0..m)
            .map(|j| {
                let y = -B + (j as f64 + 0.5) * dy;
                let aj = A * (1.0 - (y / B).powi(2)).sqrt();
                let u = (k * A * A / (2.0 * aj * g0)).min(1.0);
                -(4.0 / 3.0) * g0 * aj.powi(3) / (A * A) * (1.0 - (1.0 - u).powi(3)) * dy
            })
            .sum();
        let f = run(creep(xi, 0.0, 0.0), 200, TractionBound::Parabolic);
        assert!(rel(f.fx, exact) < 5e-3, "xi {xi}: {} vs {exact}", f.fx);
    }
}

#[test]
fn no_creepage_or_no_friction_gives_no_force() {
    let f = run(creep(0.0, 0.0, 0.0), 20, TractionBound::Parabolic);
    assert_eq!((f.fx, f.fy, f.mz), (0.0, 0.0, 0.0));
    assert_eq!(f.adhesion_fraction, 1.0);
    let mat = MaterialPair::steel();
    let flex = Flexibilities::new(A, B, &mat).unwrap();
    let opts = FastsimOptions::default();
    let f = fastsim(A, B, N, 0.0, &flex, &creep(1e-3, 0.0, 0.0), &opts).unwrap();
    assert_eq!((f.fx, f.fy), (0.0, 0.0));
    assert_eq!(f.slip_fraction, 1.0);
}

#[test]
fn works_on_a_hertz_patch() {
    // Wheel r = 0.46 m on a 0.3 m crown (parameters.md), 80 kN: within 1 % of mu N at
    // full slip (as above).
    let mat = MaterialPair::steel();
    let curv =
        crate::contact::Curvatures::from_radii(0.46, f64::INFINITY, 0.3, f64::INFINITY).unwrap();
    let patch = HertzShape::new(curv, mat.e_star())
        .unwrap()
        .patch(N)
        .unwrap();
    let opts = FastsimOptions::default();
    let shape = HertzShape::new(curv, mat.e_star()).unwrap();
    let loaded = NormalPatch::hertz(&shape, patch.delta).unwrap();
    let f = loaded
        .creep_forces(&mat, MU, &creep(0.2, 0.0, 0.0), &opts)
        .unwrap();
    assert!(rel(-f.fx, MU * N) < 0.01);
    let none = NormalPatch::hertz(&shape, 0.0).unwrap();
    let f = none
        .creep_forces(&mat, MU, &creep(0.2, 0.0, 0.0), &opts)
        .unwrap();
    assert_eq!((f.fx, f.fy, f.mz), (0.0, 0.0, 0.0));
}

#[test]
fn bad_inputs_are_typed_errors() {
    let mat = MaterialPair::steel();
    let flex = Flexibilities::new(A, B, &mat).unwrap();
    let o = FastsimOptions::default();
    let c = creep(1e-3, 0.0, 0.0);
    assert!(matches!(
        FastsimOptions::new(0, 20, TractionBound::Parabolic),
        Err(ContactError::BadGrid { .. })
    ));
    assert!(FastsimOptions::new(20, MAX_GRID + 1, TractionBound::Elliptic).is_err());
    assert!(matches!(
        fastsim(A, B, N, -0.1, &flex, &c, &o),
        Err(ContactError::BadFriction { .. })
    ));
    assert!(matches!(
        fastsim(0.0, B, N, MU, &flex, &c, &o),
        Err(ContactError::BadSemiAxis { .. })
    ));
    assert!(matches!(
        fastsim(A, B, f64::NAN, MU, &flex, &c, &o),
        Err(ContactError::BadLoad { .. })
    ));
    let nan = Creepage {
        xi: f64::NAN,
        eta: 0.0,
        phi: 0.0,
    };
    assert!(matches!(
        fastsim(A, B, N, MU, &flex, &nan, &o),
        Err(ContactError::NonFiniteCreepage { .. })
    ));
    let bad_flex = Flexibilities { l1: 0.0, ..flex };
    assert!(matches!(
        fastsim(A, B, N, MU, &bad_flex, &c, &o),
        Err(ContactError::BadFlexibility { .. })
    ));
    // Huge but finite creepage: still saturated (no overflow to zero), tolerance 1 %.
    let f = fastsim(A, B, N, MU, &flex, &creep(1e200, 0.0, 0.0), &o).unwrap();
    assert!(rel(-f.fx, MU * N) < 0.01);
    let huge = creep(1e305, 0.0, 0.0);
    assert!(matches!(
        fastsim(A, B, N, MU, &flex, &huge, &o),
        Err(ContactError::NonFiniteCreepage { .. })
    ));
    let bad_grid = FastsimOptions { nx: 0, ..o };
    assert!(fastsim(A, B, N, MU, &flex, &c, &bad_grid).is_err());
}
