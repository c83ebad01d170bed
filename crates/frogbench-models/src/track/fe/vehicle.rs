//! Vehicles for the FE track model: masses and Kelvin elements in the vertical plane of one
//! rail (the thesis' DARTS_NL half-vehicle over a symmetric half-track), each wheel on the
//! rail through a Hertz spring `N = C_H max(0, delta)^1.5`.
//!
//! Degrees of freedom are vertical displacements (m, up) and pitch angles (rad, front up)
//! from the unloaded, spring-free reference; gravity is an applied load.

use super::model::{finite, positive, Kelvin};
use super::{FeError, GRAVITY};

/// One wheel (half a wheelset's unsprung mass) pressed on the rail by a constant static load:
/// the fast configuration for live editing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OneWheel {
    /// Unsprung mass of the wheel, kg (half a wheelset).
    pub unsprung_mass: f64,
    /// Static wheel load, N (the constant downward force, the wheel's own weight included).
    pub static_load: f64,
    /// Hertz constant `C_H`, N/m^1.5.
    pub hertz_constant: f64,
}

/// A four-axle vehicle with two two-axle bogies, car body bounce and pitch, bogie bounce and
/// pitch, and four wheels: 10 degrees of freedom. Masses and inertias are those of the whole
/// vehicle (the model takes half of them: one rail side); suspension values are per axlebox
/// (primary) and per bogie side (secondary).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullVehicle {
    /// Car body mass, kg.
    pub car_body_mass: f64,
    /// Car body pitch inertia, kg m2.
    pub car_body_pitch_inertia: f64,
    /// Mass of one bogie frame, kg.
    pub bogie_mass: f64,
    /// Pitch inertia of one bogie frame, kg m2.
    pub bogie_pitch_inertia: f64,
    /// Mass of one wheelset, kg.
    pub wheelset_mass: f64,
    /// Half the distance between the bogie centres, m.
    pub bogie_half_distance: f64,
    /// Half the wheelbase of a bogie, m.
    pub half_wheelbase: f64,
    /// Primary suspension, per axlebox.
    pub primary: Kelvin,
    /// Secondary suspension, per bogie side.
    pub secondary: Kelvin,
    /// Hertz constant `C_H`, N/m^1.5.
    pub hertz_constant: f64,
}

/// The vehicle of an FE run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FeVehicle {
    /// One wheel under a static load.
    OneWheel(OneWheel),
    /// Car body, two bogies, four wheels.
    Full(FullVehicle),
}

/// Vehicle matrices (dense, row-major) and the wheel data the integrator needs.
#[derive(Debug, Clone)]
pub(crate) struct VehicleMatrices {
    /// Number of dofs.
    pub n: usize,
    /// Diagonal mass, kg or kg m2.
    pub m: Vec<f64>,
    /// Stiffness, row-major n x n.
    pub k: Vec<f64>,
    /// Damping, row-major n x n.
    pub c: Vec<f64>,
    /// Constant applied loads (gravity, static load), N.
    pub f: Vec<f64>,
    /// Dof of each wheel, leading wheel first.
    pub wheel_dof: Vec<usize>,
    /// Wheel positions relative to the leading wheel (<= 0), m.
    pub wheel_offset: Vec<f64>,
    /// Hertz constant, N/m^1.5.
    pub hertz: f64,
}

impl FeVehicle {
    /// Checks every value; the error names the field.
    pub fn validate(&self) -> Result<(), FeError> {
        match self {
            FeVehicle::OneWheel(w) => {
                positive("vehicle.one_wheel.unsprung_mass", w.unsprung_mass)?;
                positive("vehicle.one_wheel.static_load", w.static_load)?;
                positive("vehicle.one_wheel.hertz_constant", w.hertz_constant)
            }
            FeVehicle::Full(v) => {
                let f = |n: &str| format!("vehicle.full.{n}");
                positive(&f("car_body_mass"), v.car_body_mass)?;
                positive(&f("car_body_pitch_inertia"), v.car_body_pitch_inertia)?;
                positive(&f("bogie_mass"), v.bogie_mass)?;
                positive(&f("bogie_pitch_inertia"), v.bogie_pitch_inertia)?;
                positive(&f("wheelset_mass"), v.wheelset_mass)?;
                positive(&f("half_wheelbase"), v.half_wheelbase)?;
                if v.bogie_half_distance.partial_cmp(&v.half_wheelbase)
                    != Some(std::cmp::Ordering::Greater)
                {
                    return Err(FeError::invalid(
                        f("bogie_half_distance"),
                        "must exceed half_wheelbase",
                    ));
                }
                positive(&f("primary.stiffness"), v.primary.stiffness)?;
                positive(&f("secondary.stiffness"), v.secondary.stiffness)?;
                finite(&f("primary.damping"), v.primary.damping)?;
                finite(&f("secondary.damping"), v.secondary.damping)?;
                if v.primary.damping < 0.0 || v.secondary.damping < 0.0 {
                    return Err(FeError::invalid(f("damping"), "must not be negative"));
                }
                positive(&f("hertz_constant"), v.hertz_constant)
            }
        }
    }

    /// Hertz constant, N/m^1.5.
    pub fn hertz_constant(&self) -> f64 {
        match self {
            FeVehicle::OneWheel(w) => w.hertz_constant,
            FeVehicle::Full(v) => v.hertz_constant,
        }
    }

    /// Wheel positions relative to the leading wheel (0, then negative), m.
    pub fn wheel_offsets(&self) -> Vec<f64> {
        self.matrices().wheel_offset
    }

    /// Static wheel loads on rigid, level rails, N, leading wheel first (the vehicle is
    /// statically determinate, so these hold on any track).
    pub fn static_wheel_loads(&self) -> Vec<f64> {
        let vm = self.matrices();
        vm.wheel_reactions(&vec![0.0; vm.wheel_dof.len()])
            .unwrap_or_default()
    }

    /// Assembles the half-vehicle matrices (valid input assumed: call `validate` first).
    pub(crate) fn matrices(&self) -> VehicleMatrices {
        match self {
            FeVehicle::OneWheel(w) => VehicleMatrices {
                n: 1,
                m: vec![w.unsprung_mass],
                k: vec![0.0],
                c: vec![0.0],
                f: vec![-w.static_load],
                wheel_dof: vec![0],
                wheel_offset: vec![0.0],
                hertz: w.hertz_constant,
            },
            FeVehicle::Full(v) => full_matrices(v),
        }
    }
}

/// Dofs: 0 car body z, 1 car body pitch, 2/3 front bogie z/pitch, 4/5 rear bogie, 6..9 wheels
/// (front bogie front, front bogie rear, rear bogie front, rear bogie rear).
fn full_matrices(v: &FullVehicle) -> VehicleMatrices {
    let n = 10;
    let mut m = vec![0.0; n];
    m[0] = 0.5 * v.car_body_mass;
    m[1] = 0.5 * v.car_body_pitch_inertia;
    for b in 0..2 {
        m[2 + 2 * b] = 0.5 * v.bogie_mass;
        m[3 + 2 * b] = 0.5 * v.bogie_pitch_inertia;
    }
    for w in 0..4 {
        m[6 + w] = 0.5 * v.wheelset_mass;
    }
    let f: Vec<f64> = (0..n)
        .map(|i| {
            if i == 1 || i == 3 || i == 5 {
                0.0
            } else {
                -GRAVITY * m[i]
            }
        })
        .collect();
    let mut k = vec![0.0; n * n];
    let mut c = vec![0.0; n * n];
    let mut link = |t: &[(usize, f64)], e: &Kelvin| {
        for &(i, a) in t {
            for &(j, b) in t {
                k[i * n + j] += e.stiffness * a * b;
                c[i * n + j] += e.damping * a * b;
            }
        }
    };
    let (lc, lb) = (v.bogie_half_distance, v.half_wheelbase);
    let mut wheel_offset = Vec::new();
    for b in 0..2 {
        let s = if b == 0 { lc } else { -lc };
        let (zb, pb) = (2 + 2 * b, 3 + 2 * b);
        // Secondary: car body point at s minus bogie centre.
        link(&[(0, 1.0), (1, s), (zb, -1.0)], &v.secondary);
        for w in 0..2 {
            let sw = if w == 0 { lb } else { -lb };
            link(&[(zb, 1.0), (pb, sw), (6 + 2 * b + w, -1.0)], &v.primary);
            wheel_offset.push(s + sw - (lc + lb));
        }
    }
    VehicleMatrices {
        n,
        m,
        k,
        c,
        f,
        wheel_dof: (6..10).collect(),
        wheel_offset,
        hertz: v.hertz_constant,
    }
}

impl VehicleMatrices {
    /// Static state with the wheels held at `zw` (m): the other dofs in equilibrium under
    /// the applied loads. Returns the full dof vector.
    pub fn static_state(&self, zw: &[f64]) -> Option<Vec<f64>> {
        let n = self.n;
        let free: Vec<usize> = (0..n).filter(|i| !self.wheel_dof.contains(i)).collect();
        let mut q = vec![0.0; n];
        for (w, &d) in self.wheel_dof.iter().enumerate() {
            q[d] = zw[w];
        }
        if !free.is_empty() {
            let nf = free.len();
            let mut a = vec![0.0; nf * nf];
            let mut b = vec![0.0; nf];
            for (r, &i) in free.iter().enumerate() {
                b[r] = self.f[i];
                for &d in &self.wheel_dof {
                    b[r] -= self.k[i * n + d] * q[d];
                }
                for (s, &j) in free.iter().enumerate() {
                    a[r * nf + s] = self.k[i * n + j];
                }
            }
            let x = crate::linalg::solve(nf, &a, &b)?;
            for (r, &i) in free.iter().enumerate() {
                q[i] = x[r];
            }
        }
        Some(q)
    }

    /// Upward contact forces the wheels need for static equilibrium with the wheels at `zw`.
    pub fn wheel_reactions(&self, zw: &[f64]) -> Option<Vec<f64>> {
        let q = self.static_state(zw)?;
        let n = self.n;
        Some(
            self.wheel_dof
                .iter()
                .map(|&d| (0..n).map(|j| self.k[d * n + j] * q[j]).sum::<f64>() - self.f[d])
                .collect(),
        )
    }
}

/// Hertz constant `C_H` (N/m^1.5) of two bodies of Young's modulus `e` (Pa) and Poisson's
/// ratio `nu` with principal relative radii `r_wheel` (rolling radius) and `r_rail` (crown
/// radius), m, in the equivalent-sphere approximation `C_H = (4/3) E* sqrt(R_e)`, with
/// `E* = E / (2 (1 - nu^2))` and `R_e = sqrt(r_wheel r_rail)` (Johnson, Contact Mechanics,
/// 1985, sec. 4.2; within ~1 % of the exact elliptic value for radius ratios up to 2).
pub fn hertz_constant_sphere(e: f64, nu: f64, r_wheel: f64, r_rail: f64) -> f64 {
    let e_star = e / (2.0 * (1.0 - nu * nu));
    4.0 / 3.0 * e_star * (r_wheel * r_rail).sqrt().sqrt()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The ICE-like locomotive of profiles/tracks/fe_1in9_paper_b.toml.
    pub fn loco() -> FullVehicle {
        FullVehicle {
            car_body_mass: 43_900.0,
            car_body_pitch_inertia: 1.65e6,
            bogie_mass: 7_500.0,
            bogie_pitch_inertia: 4_200.0,
            wheelset_mass: 2_000.0,
            bogie_half_distance: 5.73,
            half_wheelbase: 1.5,
            primary: Kelvin {
                stiffness: 1.6e6,
                damping: 20e3,
            },
            secondary: Kelvin {
                stiffness: 1.0e6,
                damping: 30e3,
            },
            hertz_constant: 9.3e10,
        }
    }

    #[test]
    fn static_wheel_loads_share_the_weight() {
        // Determinate vehicle, symmetric: each of the 4 wheels carries 1/8 of the weight,
        // 82.04 kN for 66 900 kg (Paper B: "about 82 kN").
        let v = FeVehicle::Full(loco());
        v.validate().unwrap();
        let q = v.static_wheel_loads();
        assert_eq!(q.len(), 4);
        let total = 43_900.0 + 2.0 * 7_500.0 + 4.0 * 2_000.0;
        for qi in &q {
            assert!((qi - total * GRAVITY / 8.0).abs() < 1e-6, "{qi}");
        }
        assert!((q[0] / 1e3 - 82.0).abs() < 0.1);
        for (a, b) in v.wheel_offsets().iter().zip([0.0, -3.0, -11.46, -14.46]) {
            assert!((a - b).abs() < 1e-12, "{a} {b}");
        }
    }

    #[test]
    fn hertz_constant_for_r046_on_r300() {
        // parameters.md: about 9.3e10 N/m^1.5 for r = 0.46 m on an R300 crown (E = 210 GPa,
        // nu = 0.3); the sphere approximation is within 1.5 % of it.
        let c = hertz_constant_sphere(210e9, 0.3, 0.46, 0.30);
        assert!((c / 9.3e10 - 1.0).abs() < 0.015, "{c}");
    }

    #[test]
    fn invalid_vehicle_names_field() {
        let mut v = loco();
        v.bogie_mass = 0.0;
        let e = FeVehicle::Full(v).validate().unwrap_err().to_string();
        assert!(e.contains("vehicle.full.bogie_mass"), "{e}");
    }
}
