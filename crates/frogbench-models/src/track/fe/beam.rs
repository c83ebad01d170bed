//! Two-node rail beam element, degrees of freedom `[w1, theta1, w2, theta2]` (m, rad), `w` up.
//!
//! Timoshenko: the interdependent-interpolation element (IIE) of Friedman and Kosmatka
//! (Computers & Structures 47, 1993), whose cubic/quadratic shape functions solve the static
//! Timoshenko equations exactly, so nodal displacements under nodal loads are exact for any
//! element length and there is no shear locking. Its consistent mass matrix has a translational
//! (`rho A`) and a rotary (`rho I`) part. With the shear parameter `phi = 0` and no rotary
//! inertia the element is the Euler-Bernoulli Hermite element.

use super::model::{BeamTheory, RailSection};

/// Section data of one element in the form the matrices need (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamElement {
    /// Element length, m.
    pub length: f64,
    /// Bending stiffness EI, N m2.
    pub ei: f64,
    /// Shear parameter `phi = 12 EI / (kappa G A L^2)` (0 for Euler-Bernoulli).
    pub phi: f64,
    /// Mass per length rho A, kg/m.
    pub rho_a: f64,
    /// Rotary inertia per length rho I, kg m (0 for Euler-Bernoulli).
    pub rho_i: f64,
}

impl BeamElement {
    /// The element of length `length` (m) for `section` under `theory`.
    pub fn new(section: &RailSection, length: f64, theory: BeamTheory) -> BeamElement {
        let ei = section.bending_stiffness();
        let (phi, rho_i) = match theory {
            BeamTheory::EulerBernoulli => (0.0, 0.0),
            BeamTheory::Timoshenko => (
                12.0 * ei
                    / (section.shear_coefficient
                        * section.shear_modulus
                        * section.area
                        * length
                        * length),
                section.density * section.inertia,
            ),
        };
        BeamElement {
            length,
            ei,
            phi,
            rho_a: section.mass_per_length(),
            rho_i,
        }
    }

    /// Stiffness matrix, row-major 4x4 (N/m, N, N m).
    pub fn stiffness(&self) -> [[f64; 4]; 4] {
        let l = self.length;
        let p = self.phi;
        let f = self.ei / ((1.0 + p) * l * l * l);
        let l2 = l * l;
        [
            [12.0 * f, 6.0 * l * f, -12.0 * f, 6.0 * l * f],
            [
                6.0 * l * f,
                (4.0 + p) * l2 * f,
                -6.0 * l * f,
                (2.0 - p) * l2 * f,
            ],
            [-12.0 * f, -6.0 * l * f, 12.0 * f, -6.0 * l * f],
            [
                6.0 * l * f,
                (2.0 - p) * l2 * f,
                -6.0 * l * f,
                (4.0 + p) * l2 * f,
            ],
        ]
    }

    /// Consistent mass matrix, row-major 4x4 (kg, kg m, kg m2).
    pub fn mass(&self) -> [[f64; 4]; 4] {
        let l = self.length;
        let p = self.phi;
        let p2 = p * p;
        let d = (1.0 + p) * (1.0 + p);
        // Translational part, rho A L / (210 (1 + phi)^2) times:
        let t = self.rho_a * l / (210.0 * d);
        let a11 = 70.0 * p2 + 147.0 * p + 78.0;
        let a12 = (35.0 * p2 + 77.0 * p + 44.0) * l / 4.0;
        let a13 = 35.0 * p2 + 63.0 * p + 27.0;
        let a14 = -(35.0 * p2 + 63.0 * p + 26.0) * l / 4.0;
        let a22 = (7.0 * p2 + 14.0 * p + 8.0) * l * l / 4.0;
        let a24 = -(7.0 * p2 + 14.0 * p + 6.0) * l * l / 4.0;
        let mt = [
            [a11, a12, a13, a14],
            [a12, a22, -a14, a24],
            [a13, -a14, a11, -a12],
            [a14, a24, -a12, a22],
        ];
        // Rotary part, rho I / (30 (1 + phi)^2 L) times:
        let r = self.rho_i / (30.0 * d * l);
        let b12 = -(15.0 * p - 3.0) * l;
        let b22 = (10.0 * p2 + 5.0 * p + 4.0) * l * l;
        let b24 = (5.0 * p2 - 5.0 * p - 1.0) * l * l;
        let mr = [
            [36.0, b12, -36.0, b12],
            [b12, b22, -b12, b24],
            [-36.0, -b12, 36.0, -b12],
            [b12, b24, -b12, b22],
        ];
        let mut m = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] = t * mt[i][j] + r * mr[i][j];
            }
        }
        m
    }

    /// Displacement shape functions at `xi = s / L` in [0, 1]: `w(s) = N . [w1, t1, w2, t2]`.
    /// They are also the consistent nodal loads of a unit point force at `s`.
    pub fn shape(&self, xi: f64) -> [f64; 4] {
        let l = self.length;
        let p = self.phi;
        let q = 1.0 / (1.0 + p);
        let x2 = xi * xi;
        let x3 = x2 * xi;
        [
            q * (2.0 * x3 - 3.0 * x2 - p * xi + 1.0 + p),
            q * l * (x3 - (2.0 + 0.5 * p) * x2 + (1.0 + 0.5 * p) * xi),
            q * (-2.0 * x3 + 3.0 * x2 + p * xi),
            q * l * (x3 - (1.0 - 0.5 * p) * x2 - 0.5 * p * xi),
        ]
    }

    /// Internal forces from the element's nodal displacements `u` (m, rad): bending moment at
    /// the left and right end (N m, sagging positive) and the shear force (N, constant along
    /// an element without span loads). These are the end forces `K u` of the element.
    pub fn internal_forces(&self, u: &[f64; 4]) -> (f64, f64, f64) {
        let k = self.stiffness();
        let f: Vec<f64> = (0..4)
            .map(|i| (0..4).map(|j| k[i][j] * u[j]).sum())
            .collect();
        // End forces on the element: f0 = shear at left (up), f1 = moment at left (ccw);
        // sagging moment at the left end is -f1, at the right end +f3.
        (-f[1], f[3], f[0])
    }
}

/// First natural frequency (Hz) of a simply supported span `a` (m) of the rail `section`:
/// the pinned-pinned frequency of a rail on supports at spacing `a`. Euler-Bernoulli:
/// `(pi / (2 a^2)) sqrt(EI / m)`; Timoshenko: the lower root of the frequency equation
/// `(kGA k^2 - rho A w^2)(EI k^2 + kGA - rho I w^2) = (kGA k)^2` with `k = pi / a`.
pub fn pinned_pinned_frequency(section: &RailSection, a: f64, theory: BeamTheory) -> f64 {
    let k = std::f64::consts::PI / a;
    let ei = section.bending_stiffness();
    let ra = section.mass_per_length();
    let w2 = match theory {
        BeamTheory::EulerBernoulli => ei * k.powi(4) / ra,
        BeamTheory::Timoshenko => {
            let kga = section.shear_coefficient * section.shear_modulus * section.area;
            let ri = section.density * section.inertia;
            // ra ri W^2 - (ra (EI k^2 + kGA) + ri kGA k^2) W + kGA EI k^4 = 0, W = w^2.
            let a2 = ra * ri;
            let b = ra * (ei * k * k + kga) + ri * kga * k * k;
            let c = kga * ei * k.powi(4);
            // Lower root written to avoid cancellation.
            2.0 * c / (b + (b * b - 4.0 * a2 * c).sqrt())
        }
    };
    w2.sqrt() / (2.0 * std::f64::consts::PI)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rail() -> RailSection {
        RailSection::uic54()
    }

    #[test]
    fn euler_bernoulli_limit_is_hermite() {
        // phi = 0: the textbook Hermite stiffness and consistent mass (Przemieniecki 1968).
        let e = BeamElement::new(&rail(), 0.1, BeamTheory::EulerBernoulli);
        let k = e.stiffness();
        let l: f64 = 0.1;
        assert!((k[0][0] - 12.0 * e.ei / l.powi(3)).abs() < 1e-6 * k[0][0]);
        assert!((k[1][3] - 2.0 * e.ei / l).abs() < 1e-9 * k[1][3]);
        let m = e.mass();
        let t = e.rho_a * l / 420.0;
        assert!((m[0][0] - 156.0 * t).abs() < 1e-12);
        assert!((m[0][3] + 13.0 * l * t).abs() < 1e-12);
        assert!((m[1][3] + 3.0 * l * l * t).abs() < 1e-12);
    }

    #[test]
    fn mass_sums_to_rail_mass_and_shapes_partition_unity() {
        // Rigid translation: 1^T M 1 over the w dofs equals rho A L (any phi), and the w shape
        // functions sum to 1 (exact for the IIE element, Friedman & Kosmatka 1993).
        let e = BeamElement::new(&rail(), 0.1, BeamTheory::Timoshenko);
        let m = e.mass();
        let tot = m[0][0] + m[0][2] + m[2][0] + m[2][2];
        assert!((tot - e.rho_a * 0.1).abs() < 1e-12 * tot, "{tot}");
        for xi in [0.0, 0.3, 0.71, 1.0] {
            let n = e.shape(xi);
            assert!((n[0] + n[2] - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn timoshenko_cantilever_tip_deflection_is_exact() {
        // One element, clamped at node 1, tip load P: w = P L^3/(3 EI) + P L/(kappa G A)
        // (Timoshenko & Gere). The IIE element reproduces it to round-off.
        let s = rail();
        let l = 0.5;
        let e = BeamElement::new(&s, l, BeamTheory::Timoshenko);
        let k = e.stiffness();
        // Solve the 2x2 system of the free dofs (w2, t2) for the load (-P, 0).
        let p = 1.0e5;
        let (a, b, c, d) = (k[2][2], k[2][3], k[3][2], k[3][3]);
        let det = a * d - b * c;
        let w2 = (d * -p) / det;
        let expected = -(p * l.powi(3) / (3.0 * e.ei)
            + p * l / (s.shear_coefficient * s.shear_modulus * s.area));
        assert!(
            (w2 - expected).abs() < 1e-12 * expected.abs(),
            "{w2} {expected}"
        );
    }

    #[test]
    fn internal_forces_of_pure_bending() {
        // Constant curvature: theta1 = -c L/2, theta2 = c L/2, w1 = w2 = 0 gives M = EI c and
        // zero shear in both theories (the IIE element holds pure bending exactly).
        for theory in [BeamTheory::EulerBernoulli, BeamTheory::Timoshenko] {
            let e = BeamElement::new(&rail(), 0.1, theory);
            let c = 1.0e-3;
            let (m1, m2, v) = e.internal_forces(&[0.0, -c * 0.05, 0.0, c * 0.05]);
            assert!((m1 - e.ei * c).abs() < 1e-9 * e.ei * c, "{m1}");
            assert!((m2 - e.ei * c).abs() < 1e-9 * e.ei * c);
            assert!(v.abs() < 1e-6);
        }
    }

    #[test]
    fn pinned_pinned_closed_forms() {
        // parameters.md: EB pinned-pinned f = (pi/(2 a^2)) sqrt(EI/m); 54E1 at a = 0.6 m gives
        // 1309 Hz. Shear and rotary inertia lower it (Timoshenko, kappa = 0.4): 1017 Hz, in
        // the 1000-1100 Hz range measured on 0.6 m sleeper spacing (Knothe & Grassie 1993).
        let s = rail();
        let eb = pinned_pinned_frequency(&s, 0.6, BeamTheory::EulerBernoulli);
        let direct = std::f64::consts::PI / (2.0 * 0.36)
            * (s.bending_stiffness() / s.mass_per_length()).sqrt();
        assert!((eb - direct).abs() < 1e-9 * eb, "{eb} {direct}");
        assert!((eb - 1309.0).abs() < 5.0, "{eb}");
        let ti = pinned_pinned_frequency(&s, 0.6, BeamTheory::Timoshenko);
        assert!((ti - 1017.0).abs() < 2.0 && ti < 0.8 * eb, "{ti} {eb}");
    }
}
