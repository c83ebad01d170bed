//! The full wheel-rail contact evaluation of one wheel: search on every rail body, Hertz on
//! every penetrating patch, creepages from the wheelset kinematics, FASTSIM creep forces and
//! the energy index T-gamma.
//!
//! Geometry of a patch (see [`super::search`]): the search measures the gap vertically. In the
//! contact plane, inclined by the contact angle `delta`, the normal approach is
//! `delta_n = penetration * cos(delta)` and the relative lateral curvature is
//! `g'' * cos^3(delta)` (the gap parabola seen along the tangent); the wheel's curvature in the
//! rolling direction, in the normal plane, is `cos(delta) / r` with `r` the rolling radius at
//! the contact. Johnson's relative curvatures are half of these sums:
//! `A = cos(delta) / (2 r) + 1 / (2 R_rail,x)`, `B = g'' cos^3(delta) / 2`.

use super::search::{search, GeometricContact, SearchSettings, SurfaceTable, WheelPlacement};
use super::{
    energy_dissipation, fastsim_on_patch, ContactError, ContactPoint, CreepForces, Creepage,
    Curvatures, FastsimOptions, HertzPatch, HertzShape, MaterialPair, WheelsetKinematics,
};
use serde::Serialize;

/// One loaded contact patch: geometry, normal and tangential solution (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactPatch {
    /// Index of the rail body carrying the patch.
    pub body: usize,
    /// Lateral position on the rail, m.
    pub y: f64,
    /// Height of the contact point, m.
    pub z: f64,
    /// Position on the wheel profile (S), m.
    pub s_wheel: f64,
    /// Contact angle, rad (positive towards flange contact).
    pub contact_angle: f64,
    /// Rolling radius at the contact, m.
    pub rolling_radius: f64,
    /// Normal approach used by Hertz, m.
    pub approach: f64,
    /// Relative curvatures used by Hertz (after any conformal fallback), 1/m.
    pub curvatures: Curvatures,
    /// The Hertz solution (semi-axes, peak pressure S, load).
    pub hertz: HertzPatch,
    /// Creepages at the patch.
    pub creepage: Creepage,
    /// FASTSIM creep forces on the wheel in the contact frame.
    pub forces: CreepForces,
    /// Energy dissipation T-gamma `|Fx xi + Fy eta|`, N (J/m).
    pub t_gamma: f64,
}

/// The normal solution of one contact patch (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NormalSolution {
    /// Rolling radius at the contact, m.
    pub rolling_radius: f64,
    /// Normal approach used by Hertz, m.
    pub approach: f64,
    /// Relative curvatures used by Hertz (after any conformal fallback), 1/m.
    pub curvatures: Curvatures,
    /// The Hertz solution (semi-axes, peak pressure S, load).
    pub hertz: HertzPatch,
}

/// Everything that stays the same from one contact evaluation to the next for one wheel.
#[derive(Debug, Clone)]
pub struct WheelRailContact {
    /// The wheel's running surface in its own frame.
    pub wheel: SurfaceTable,
    /// Nominal rolling radius, m.
    pub r0: f64,
    /// Elastic constants of wheel and rail.
    pub material: MaterialPair,
    /// Friction coefficient (>= 0).
    pub mu: f64,
    /// Longitudinal radius of the rail surface, m (infinite for straight rails).
    pub rail_longitudinal_radius: f64,
    /// FASTSIM grid and traction bound.
    pub fastsim: FastsimOptions,
    /// Search settings (only penetrating minima are loaded).
    pub search: SearchSettings,
    /// Lateral distance of the rail frame's origin (gauge point) from the wheelset centre, m
    /// (half the gauge, for creepage lever arms).
    pub rail_origin_from_centre: f64,
}

impl WheelRailContact {
    /// A contact model for `wheel` with nominal radius `r0` (m), steel on steel, friction `mu`,
    /// straight rails, default FASTSIM grid, gauge point at `half_gauge` (m) from the centre.
    pub fn new(wheel: SurfaceTable, r0: f64, mu: f64, half_gauge: f64) -> WheelRailContact {
        WheelRailContact {
            wheel,
            r0,
            material: MaterialPair::steel(),
            mu,
            rail_longitudinal_radius: f64::INFINITY,
            fastsim: FastsimOptions::default(),
            search: SearchSettings::default(),
            rail_origin_from_centre: half_gauge,
        }
    }

    /// Solves the contact of the wheel at `at` on `bodies` with wheelset kinematics `kin`;
    /// the patches are appended to `out` (cleared first), `scratch` holds the geometric
    /// candidates between calls so that no allocation happens in steady state.
    pub fn evaluate(
        &self,
        at: WheelPlacement,
        bodies: &[&SurfaceTable],
        kin: &WheelsetKinematics,
        scratch: &mut Vec<GeometricContact>,
        out: &mut Vec<ContactPatch>,
    ) -> Result<(), ContactError> {
        out.clear();
        if !(at.y.is_finite() && at.z.is_finite() && at.roll.is_finite()) {
            return Err(ContactError::BadKinematics {
                name: "wheel placement",
                value: if at.y.is_finite() {
                    at.z + at.roll
                } else {
                    at.y
                },
            });
        }
        if !(self.mu.is_finite() && self.mu >= 0.0) {
            return Err(ContactError::BadFriction { mu: self.mu });
        }
        search(&self.wheel, at, bodies, &self.search, scratch);
        for c in scratch.iter().filter(|c| c.penetration > 0.0) {
            out.push(self.solve_patch(c, kin)?);
        }
        Ok(())
    }

    /// The normal (Hertz) solution of one penetrating candidate, without the tangential
    /// problem: what a quasi-static evaluation needs.
    pub fn normal_patch(&self, c: &GeometricContact) -> Result<NormalSolution, ContactError> {
        let cd = c.contact_angle.cos();
        let r = self.r0 - self.wheel.z_at(c.s_wheel);
        let a = 0.5 * cd / r + 0.5 / self.rail_longitudinal_radius;
        let b = 0.5 * c.gap_curvature * cd * cd * cd;
        let shape = HertzShape::new(Curvatures { a, b }, self.material.e_star())?;
        let approach = c.penetration * cd;
        Ok(NormalSolution {
            rolling_radius: r,
            approach,
            curvatures: shape.effective(),
            hertz: shape.from_penetration(approach)?,
        })
    }

    /// Normal and tangential solution of one penetrating candidate.
    pub fn solve_patch(
        &self,
        c: &GeometricContact,
        kin: &WheelsetKinematics,
    ) -> Result<ContactPatch, ContactError> {
        let n = self.normal_patch(c)?;
        let point = ContactPoint {
            rolling_radius: n.rolling_radius,
            contact_angle: c.contact_angle,
            lateral_position: self.rail_origin_from_centre + c.y,
        };
        let creepage = kin.creepages(&point)?;
        let forces = fastsim_on_patch(&n.hertz, &self.material, self.mu, &creepage, &self.fastsim)?;
        Ok(ContactPatch {
            body: c.body,
            y: c.y,
            z: c.z,
            s_wheel: c.s_wheel,
            contact_angle: c.contact_angle,
            rolling_radius: n.rolling_radius,
            approach: n.approach,
            curvatures: n.curvatures,
            t_gamma: energy_dissipation(forces.fx, forces.fy, creepage.xi, creepage.eta),
            hertz: n.hertz,
            creepage,
            forces,
        })
    }

    /// The summed vertical force (N) of the normal contact of the wheel at `at` on `bodies`
    /// (Hertz only; `scratch` holds the geometric candidates between calls).
    pub fn vertical_force(
        &self,
        at: WheelPlacement,
        bodies: &[&SurfaceTable],
        scratch: &mut Vec<GeometricContact>,
    ) -> Result<f64, ContactError> {
        search(&self.wheel, at, bodies, &self.search, scratch);
        let mut sum = 0.0;
        for c in scratch.iter().filter(|c| c.penetration > 0.0) {
            sum += self.normal_patch(c)?.hertz.load * c.contact_angle.cos();
        }
        Ok(sum)
    }

    /// The wheel height (m) at which the summed vertical contact force on `bodies` equals
    /// `load` (N), by bisection on the height with the rest of the placement fixed; the
    /// quasi-static elastic contact. Errors if the wheel finds no rail.
    pub fn height_for_load(
        &self,
        at: WheelPlacement,
        bodies: &[&SurfaceTable],
        load: f64,
    ) -> Result<f64, ContactError> {
        if !(load.is_finite() && load > 0.0) {
            return Err(ContactError::BadLoad { value: load });
        }
        let touch = super::search::touching_height(&self.wheel, at, bodies).ok_or(
            ContactError::BadKinematics {
                name: "wheel lateral position (no rail under the wheel)",
                value: at.y,
            },
        )?;
        let mut scratch = Vec::new();
        let mut vertical =
            |z: f64| self.vertical_force(WheelPlacement { z, ..at }, bodies, &mut scratch);
        // Bracket: at the touching height the force is 0; go down until it exceeds the load.
        let (mut hi, mut lo) = (touch, touch - 1e-5);
        while vertical(lo)? < load {
            hi = lo;
            lo -= 2.0 * (touch - lo);
            if touch - lo > 0.01 {
                return Err(ContactError::BadLoad { value: load });
            }
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if vertical(mid)? < load {
                hi = mid;
            } else {
                lo = mid;
            }
            if hi - lo < 1e-12 {
                break;
            }
        }
        Ok(0.5 * (lo + hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::search::DEFAULT_GRID;
    use crate::profile::{rail, s1002};

    fn model() -> (WheelRailContact, SurfaceTable) {
        let w = SurfaceTable::from_profile(&s1002::profile(0.2e-3).unwrap(), DEFAULT_GRID);
        let r = rail::head("54E1")
            .unwrap()
            .track_profile(rail::inclination_one_in(40.0), rail::DEFAULT_STEP)
            .unwrap();
        (
            WheelRailContact::new(w, 0.46, 0.4, 0.7175),
            SurfaceTable::from_profile(&r, DEFAULT_GRID),
        )
    }

    #[test]
    fn static_load_is_carried_with_a_plausible_patch() {
        // 89 kN on S1002/54E1 1:40 at the centred position: Hertz patches on a new wheel and
        // rail are of order 5-8 mm semi-axes with p0 around 1-1.6 GPa (Iwnicki, Handbook of
        // railway vehicle dynamics, ch. 4 examples; parameters.md C_H ~ 9.3e10 N/m^1.5).
        let (m, r) = model();
        let at = WheelPlacement {
            y: 0.0325,
            z: 0.0,
            roll: 0.0,
        };
        let z = m.height_for_load(at, &[&r], 89e3).unwrap();
        let kin = WheelsetKinematics::straight(38.9, 0.46);
        let (mut s, mut p) = (Vec::new(), Vec::new());
        m.evaluate(WheelPlacement { z, ..at }, &[&r], &kin, &mut s, &mut p)
            .unwrap();
        let total: f64 = p.iter().map(|q| q.hertz.load * q.contact_angle.cos()).sum();
        assert!((total - 89e3).abs() < 1.0, "vertical force {total}");
        let q = p[0];
        assert!(
            q.hertz.p0 > 0.8e9 && q.hertz.p0 < 2.0e9,
            "p0 {}",
            q.hertz.p0
        );
        assert!(q.hertz.a > 3e-3 && q.hertz.a < 10e-3, "a {}", q.hertz.a);
        // With nominal spin V/r0 the rolling-radius offset (0.4 mm) gives xi = 1 - r/r0.
        assert!((q.creepage.xi - (1.0 - q.rolling_radius / 0.46)).abs() < 1e-12);
        // Free rolling at this radius: no longitudinal force; the small spin creepage of the
        // 3.9 degree contact angle leaves a lateral force well below mu N.
        let free = WheelsetKinematics {
            angular_speed: Some(38.9 / q.rolling_radius),
            ..kin
        };
        m.evaluate(WheelPlacement { z, ..at }, &[&r], &free, &mut s, &mut p)
            .unwrap();
        let f = p[0].forces;
        assert!(f.fx.abs() < 1e-3 * q.hertz.load, "fx {}", f.fx);
        assert!(f.fy.abs() < 0.3 * 0.4 * q.hertz.load, "fy {}", f.fy);
    }

    #[test]
    fn two_patches_on_wing_and_nose_only_in_the_transition() {
        // The reference 1:15 crossing of the default session, 89 kN, centred wheelset: the
        // wheel rolls on the wing rail after TP, then on the nose; in between both carry it
        // (Paper C Figure C-23, Paper D 5). Two-patch positions must exist and lie between TP
        // and the last position with wing contact.
        use crate::geometry::{reference_design, Crossing, CrossingGeometry};
        let design = reference_design("ref_1in15_bspline").unwrap();
        let s1002 = crate::profile::s1002::profile(0.2e-3).unwrap();
        let wheel = SurfaceTable::from_profile(&s1002, DEFAULT_GRID);
        let geo = Crossing::new(&design).unwrap();
        let m = WheelRailContact::new(wheel, 0.46, 0.4, 0.7175);
        let kin = WheelsetKinematics::straight(38.9, 0.46);
        let (mut sc, mut out) = (Vec::new(), Vec::new());
        let (mut two, mut last_wing) = (Vec::new(), f64::NEG_INFINITY);
        for k in 0..=60 {
            let x = -0.1 + k as f64 * 0.01;
            let bodies = geo.bodies_at(x);
            let tables: Vec<SurfaceTable> = bodies
                .iter()
                .map(|b| SurfaceTable::from_profile(&b.profile, DEFAULT_GRID))
                .collect();
            let refs: Vec<&SurfaceTable> = tables.iter().collect();
            let at = WheelPlacement {
                y: 0.0325,
                z: 0.0,
                roll: 0.0,
            };
            let z = m.height_for_load(at, &refs, 89e3).unwrap();
            m.evaluate(WheelPlacement { z, ..at }, &refs, &kin, &mut sc, &mut out)
                .unwrap();
            let kinds: Vec<_> = out.iter().map(|p| bodies[p.body].kind).collect();
            if kinds.contains(&crate::geometry::BodyKind::WingRail) {
                last_wing = x;
            }
            if out.len() == 2 && kinds[0] != kinds[1] {
                two.push(x);
            }
        }
        assert!(!two.is_empty(), "no two-patch position found");
        assert!(
            two.iter().all(|&x| x > 0.0 && x <= last_wing),
            "{two:?} / {last_wing}"
        );
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let (mut m, r) = model();
        let kin = WheelsetKinematics::straight(38.9, 0.46);
        let (mut s, mut p) = (Vec::new(), Vec::new());
        let nan = WheelPlacement {
            y: f64::NAN,
            z: 0.0,
            roll: 0.0,
        };
        assert!(m.evaluate(nan, &[&r], &kin, &mut s, &mut p).is_err());
        let ok = WheelPlacement {
            y: 0.0325,
            z: 0.0,
            roll: 0.0,
        };
        assert!(matches!(
            m.height_for_load(ok, &[&r], -5.0),
            Err(ContactError::BadLoad { .. })
        ));
        m.mu = -0.1;
        assert!(matches!(
            m.evaluate(ok, &[&r], &kin, &mut s, &mut p),
            Err(ContactError::BadFriction { .. })
        ));
    }
}
