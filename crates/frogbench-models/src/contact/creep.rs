//! Creepages from wheelset kinematics, and the energy index T-gamma (thesis eq. 2.5).
//!
//! Axes: `x` forward (direction of travel), `y` lateral, `z` up, right-handed; the wheelset
//! axle lies along `y`. Creepage is the rigid slip velocity of the wheel material point at the
//! contact relative to the rail, divided by the forward speed `V` (Kalker's definition), resolved
//! in the contact frame: `x` rolling direction, `y` in the tangent plane, `z` along the contact
//! normal pointing into the wheel, `n = (0, -sin delta, cos delta)`.
//!
//! Linearised form (small yaw `psi`; wheelset roll and vertical motion enter only through the
//! non-penetration constraint), derived here from the rigid-body velocity of the contact point;
//! it is the common textbook form (e.g. Garg & Dukkipati, *Dynamics of railway vehicle
//! systems*, 1984; Iwnicki (ed.), *Handbook of railway vehicle dynamics*, 2006), not checked
//! line by line against those texts:
//!
//! - `xi  = (V - Omega r - psi_dot l) / V`
//! - `eta = (y_dot - V psi) / (V cos delta)`
//! - `phi = (psi_dot cos delta - Omega sin delta) / V`   (1/m)
//!
//! with `r` the rolling radius at the contact, `l` its lateral position from the wheelset
//! centre, `Omega` the wheelset angular speed about its axle (`V / r0` by default). The factor
//! `1/cos delta` of `eta` is the lateral slip in the inclined contact plane when the wheel is kept
//! on the rail (the normal relative velocity is zero). The roll-rate term `r phi_dot` of the
//! lateral slip is not included.

use super::ContactError;
use serde::Serialize;

/// Creepages in Kalker's convention.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Creepage {
    /// Longitudinal creepage `xi` (dimensionless).
    pub xi: f64,
    /// Lateral creepage `eta` (dimensionless).
    pub eta: f64,
    /// Spin creepage `phi`, 1/m.
    pub phi: f64,
}

impl Creepage {
    /// Creepages `xi`, `eta` (dimensionless) and `phi` (1/m), all finite.
    pub fn new(xi: f64, eta: f64, phi: f64) -> Result<Creepage, ContactError> {
        let c = Creepage { xi, eta, phi };
        c.check()?;
        Ok(c)
    }

    /// `Ok` when every creepage is finite, else the error naming them.
    pub fn check(&self) -> Result<(), ContactError> {
        if self.xi.is_finite() && self.eta.is_finite() && self.phi.is_finite() {
            Ok(())
        } else {
            Err(ContactError::NonFiniteCreepage {
                xi: self.xi,
                eta: self.eta,
                phi: self.phi,
            })
        }
    }
}

/// Rigid-body motion of a wheelset relative to the track (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetKinematics {
    /// Forward speed `V`, m/s (> 0).
    pub forward_speed: f64,
    /// Lateral velocity of the wheelset centre `y_dot`, m/s.
    pub lateral_velocity: f64,
    /// Yaw angle `psi` (about `z`, positive turning the wheelset nose towards `+y`), rad.
    pub yaw: f64,
    /// Yaw rate `psi_dot`, rad/s.
    pub yaw_rate: f64,
    /// Nominal rolling radius `r0`, m (> 0).
    pub nominal_radius: f64,
    /// Angular speed about the axle `Omega`, rad/s (positive rolling forward); `None` for the
    /// nominal spin `V / r0`.
    pub angular_speed: Option<f64>,
}

/// Where and how the wheel touches the rail (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactPoint {
    /// Rolling radius of the wheel at the contact `r`, m (> 0).
    pub rolling_radius: f64,
    /// Contact angle `delta`, rad, in (-pi/2, pi/2): angle of the normal from the vertical,
    /// positive when the normal on the wheel leans towards `-y` (e.g. flange contact of the
    /// wheel on the `+y` side of the track).
    pub contact_angle: f64,
    /// Lateral position `l` of the contact from the wheelset centre, m.
    pub lateral_position: f64,
}

fn bad(name: &'static str, value: f64) -> ContactError {
    ContactError::BadKinematics { name, value }
}

impl WheelsetKinematics {
    /// Kinematics of a wheelset rolling straight at speed `v` (m/s) with nominal radius `r0`
    /// (m) and nominal spin.
    pub fn straight(v: f64, r0: f64) -> WheelsetKinematics {
        WheelsetKinematics {
            forward_speed: v,
            lateral_velocity: 0.0,
            yaw: 0.0,
            yaw_rate: 0.0,
            nominal_radius: r0,
            angular_speed: None,
        }
    }

    /// Creepages at the contact `c`, from the linearised formulas of the module docs.
    pub fn creepages(&self, c: &ContactPoint) -> Result<Creepage, ContactError> {
        let v = self.forward_speed;
        if !(v.is_finite() && v > 0.0) {
            return Err(bad("forward_speed", v));
        }
        let r0 = self.nominal_radius;
        if !(r0.is_finite() && r0 > 0.0) {
            return Err(bad("nominal_radius", r0));
        }
        let r = c.rolling_radius;
        if !(r.is_finite() && r > 0.0) {
            return Err(bad("rolling_radius", r));
        }
        let d = c.contact_angle;
        if !(d.is_finite() && d.abs() < 0.5 * std::f64::consts::PI * (1.0 - 1e-9)) {
            return Err(bad("contact_angle", d));
        }
        let omega = self.angular_speed.unwrap_or(v / r0);
        for (name, value) in [
            ("lateral_velocity", self.lateral_velocity),
            ("yaw", self.yaw),
            ("yaw_rate", self.yaw_rate),
            ("angular_speed", omega),
            ("lateral_position", c.lateral_position),
        ] {
            if !value.is_finite() {
                return Err(bad(name, value));
            }
        }
        let (s, co) = d.sin_cos();
        let xi = (v - omega * r - self.yaw_rate * c.lateral_position) / v;
        let eta = (self.lateral_velocity - v * self.yaw) / (v * co);
        let phi = (self.yaw_rate * co - omega * s) / v;
        Creepage::new(xi, eta, phi)
    }
}

/// Energy dissipation per unit rolling distance ("T-gamma"), `W = |Fx xi + Fy eta|`, N = J/m,
/// with forces in N and creepages dimensionless; the spin term is neglected (through route,
/// thesis eq. 2.5). With forces on the wheel in Kalker's convention the sum is <= 0 whenever
/// the creep forces dissipate, so `W = -(Fx xi + Fy eta)`; the absolute value makes `W >= 0`
/// whichever body the forces are taken on. NaN inputs give NaN.
pub fn energy_dissipation(fx: f64, fy: f64, xi: f64, eta: f64) -> f64 {
    (fx * xi + fy * eta).abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{fastsim, FastsimOptions, Flexibilities, MaterialPair};

    const V: f64 = 38.9; // 140 km/h, m/s
    const R0: f64 = 0.46;

    fn tread() -> ContactPoint {
        ContactPoint {
            rolling_radius: R0,
            contact_angle: 0.0,
            lateral_position: 0.75,
        }
    }

    #[test]
    fn pure_rolling_has_no_creepage() {
        // Definition (module docs): r = r0, Omega = V/r0, no yaw, delta = 0 -> all zero.
        // Tolerance 1e-15.
        let c = WheelsetKinematics::straight(V, R0)
            .creepages(&tread())
            .unwrap();
        assert!(c.xi.abs() < 1e-15 && c.eta == 0.0 && c.phi == 0.0, "{c:?}");
    }

    #[test]
    fn yaw_gives_minus_yaw_lateral_creepage() {
        // Linearised wheelset creepage eta = y_dot/V - psi at delta = 0 (module formulas, the
        // textbook form of Garg & Dukkipati 1984). Tolerance 1e-15.
        let mut k = WheelsetKinematics::straight(V, R0);
        k.yaw = 2e-3;
        let c = k.creepages(&tread()).unwrap();
        assert!((c.eta + 2e-3).abs() < 1e-15 && c.xi.abs() < 1e-15);
        k.yaw = 0.0;
        k.lateral_velocity = 0.1;
        let c = k.creepages(&tread()).unwrap();
        assert!((c.eta - 0.1 / V).abs() < 1e-15);
        // In an inclined contact plane the lateral slip is y_dot / (V cos delta).
        let flange = ContactPoint {
            contact_angle: 1.0,
            ..tread()
        };
        let c = k.creepages(&flange).unwrap();
        assert!((c.eta - 0.1 / (V * 1.0_f64.cos())).abs() < 1e-15);
    }

    #[test]
    fn radius_difference_yaw_rate_and_contact_angle() {
        // Module formulas: xi = 1 - r/r0 at nominal spin; xi = -l psi_dot / V;
        // phi = -sin(delta)/r0 (the spin of a coned wheel at nominal speed). Tolerance 1e-14.
        let k = WheelsetKinematics::straight(V, R0);
        let big = ContactPoint {
            rolling_radius: 0.465,
            ..tread()
        };
        let c = k.creepages(&big).unwrap();
        assert!((c.xi - (1.0 - 0.465 / R0)).abs() < 1e-14 && c.xi < 0.0);
        let mut y = k;
        y.yaw_rate = 0.05;
        let c = y.creepages(&tread()).unwrap();
        assert!((c.xi + 0.75 * 0.05 / V).abs() < 1e-14);
        assert!((c.phi - 0.05 / V).abs() < 1e-14);
        let coned = ContactPoint {
            contact_angle: 0.025,
            ..tread()
        };
        let c = k.creepages(&coned).unwrap();
        assert!((c.phi + 0.025_f64.sin() / R0).abs() < 1e-14);
        // A given angular speed overrides the nominal spin.
        let mut w = k;
        w.angular_speed = Some(1.01 * V / R0);
        assert!((w.creepages(&tread()).unwrap().xi + 0.01).abs() < 1e-14);
    }

    #[test]
    fn bad_kinematics_are_typed_errors() {
        let k = WheelsetKinematics::straight(0.0, R0);
        assert!(matches!(
            k.creepages(&tread()),
            Err(ContactError::BadKinematics {
                name: "forward_speed",
                ..
            })
        ));
        let k = WheelsetKinematics::straight(V, R0);
        let vertical = ContactPoint {
            contact_angle: std::f64::consts::FRAC_PI_2,
            ..tread()
        };
        assert!(k.creepages(&vertical).is_err());
        let mut n = k;
        n.yaw = f64::NAN;
        assert!(n.creepages(&tread()).is_err());
        assert!(Creepage::new(f64::INFINITY, 0.0, 0.0).is_err());
    }

    #[test]
    fn energy_dissipation_is_non_negative() {
        // Thesis eq. 2.5: W = Fx gx + Fy gy; FASTSIM forces oppose the creepage, so
        // W = -(Fx xi + Fy eta) >= 0. Tolerance 1e-12 relative.
        let mat = MaterialPair::steel();
        let (a, b) = (6e-3, 5e-3);
        let flex = Flexibilities::new(a, b, &mat).unwrap();
        let creep = Creepage::new(1e-3, -2e-3, 0.1).unwrap();
        let opts = FastsimOptions::default();
        let f = fastsim(a, b, 8e4, 0.35, &flex, &creep, &opts).unwrap();
        let w = energy_dissipation(f.fx, f.fy, creep.xi, creep.eta);
        let signed = -(f.fx * creep.xi + f.fy * creep.eta);
        assert!(w > 0.0 && ((w - signed) / w).abs() < 1e-12);
        assert_eq!(energy_dissipation(-f.fx, -f.fy, creep.xi, creep.eta), w);
    }
}
