//! The full wheel-rail contact evaluation of one wheel: search on every rail body, the normal
//! model ([`ContactModel`]: Kik-Piotrowski, Hertz or the thesis-like index) on every
//! penetrating patch, creepages from the wheelset kinematics, FASTSIM creep forces and the
//! energy index T-gamma.
//!
//! Geometry of a Hertz patch (see [`super::search`]; the other models sample the separation
//! itself, [`super::gap`]): the search measures the gap vertically. In the
//! contact plane, inclined by the contact angle `delta`, the normal approach is
//! `delta_n = penetration * cos(delta)` and the relative lateral curvature is
//! `g'' * cos^3(delta)` (the gap parabola seen along the tangent); the wheel's curvature in the
//! rolling direction, in the normal plane, is `cos(delta) / r` with `r` the rolling radius at
//! the contact. Johnson's relative curvatures are half of these sums:
//! `A = cos(delta) / (2 r) + 1 / (2 R_rail,x)`, `B = g'' cos^3(delta) / 2`.

use super::gap::GapProfile;
use super::model::{ContactModel, NormalPatch};
use super::search::{search, GeometricContact, SearchSettings, SurfaceTable, WheelPlacement};
use super::{
    energy_dissipation, ContactError, ContactPoint, CreepForces, Creepage, Curvatures,
    FastsimOptions, HertzShape, MaterialPair, WheelsetKinematics,
};
use serde::Serialize;

/// One loaded contact patch: geometry, normal and tangential solution (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactPatch {
    /// Index of the rail body carrying the patch.
    pub body: usize,
    /// Lateral position on the rail, m (track frame).
    pub y: f64,
    /// Height of the contact point, m.
    pub z: f64,
    /// Position on the wheel profile (S), m.
    pub s_wheel: f64,
    /// Contact angle, rad (positive towards flange contact).
    pub contact_angle: f64,
    /// Rolling radius at the contact, m.
    pub rolling_radius: f64,
    /// The normal solution (force, peak pressure S, outline) of the contact model.
    pub normal: NormalPatch,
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
    /// The normal patch.
    pub normal: NormalPatch,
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
    /// The normal contact model.
    pub model: ContactModel,
}

impl WheelRailContact {
    /// A contact model for `wheel` with nominal radius `r0` (m), steel on steel, friction `mu`,
    /// straight rails, default FASTSIM grid, gauge point at `half_gauge` (m) from the centre,
    /// the default normal model ([`ContactModel::Kp`]).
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
            model: ContactModel::default(),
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
        check_placement(&at)?;
        if !(self.mu.is_finite() && self.mu >= 0.0) {
            return Err(ContactError::BadFriction { mu: self.mu });
        }
        search(&self.wheel, at, bodies, &self.search, scratch);
        for c in scratch.iter().filter(|c| c.penetration > 0.0) {
            if let Some(p) = self.solve_patch(c, &at, bodies[c.body], kin)? {
                out.push(p);
            }
        }
        Ok(())
    }

    /// The normal solution of one penetrating candidate `c` of the wheel at `at` on `rail`,
    /// without the tangential problem: what a quasi-static evaluation needs. `None` when the
    /// model finds no overlap at the candidate (a grazing contact).
    pub fn normal_patch(
        &self,
        c: &GeometricContact,
        at: &WheelPlacement,
        rail: &SurfaceTable,
    ) -> Result<Option<NormalSolution>, ContactError> {
        self.normal_patch_with(c, at, rail, &mut PatchCache::default())
    }

    /// As [`WheelRailContact::normal_patch`], with `cache` holding what stays valid while
    /// the geometry of candidate `c` is reused ([`PatchCache`]); an empty cache gives exactly
    /// [`WheelRailContact::normal_patch`].
    pub fn normal_patch_with(
        &self,
        c: &GeometricContact,
        at: &WheelPlacement,
        rail: &SurfaceTable,
        cache: &mut PatchCache,
    ) -> Result<Option<NormalSolution>, ContactError> {
        let r = self.r0 - self.wheel.z_at(c.s_wheel);
        let cos = c.contact_angle.cos();
        let normal = match self.model {
            ContactModel::Hertz => {
                let s = match cache.shape {
                    Some(s) => s,
                    None => *cache.shape.insert(self.hertz_shape(c, r)?),
                };
                cache.outcome = PatchOutcome::Hertz;
                NormalPatch::hertz(&s, c.penetration * cos)?
            }
            m => {
                let delta_new = c.penetration * cos;
                if let Some(p) = cache.scaled(delta_new) {
                    cache.outcome = PatchOutcome::Rescaled;
                    p
                } else {
                    // The cached separation, moved in place to this approach, or a fresh
                    // sample that reaches GAP_REACH deeper (kept when the cache is on).
                    let moved = cache.gap.as_mut().is_some_and(|(g, pen)| {
                        let ok = g.set_approach(g.approach + (c.penetration - *pen) * cos);
                        *pen = c.penetration;
                        ok
                    });
                    cache.outcome = PatchOutcome::Solved { sampled: !moved };
                    if !moved {
                        let reach = if cache.enabled { GAP_REACH } else { 0.0 };
                        let Some(g) =
                            GapProfile::sample_to(&self.wheel, at, rail, c, self.r0, reach)
                        else {
                            return Ok(None);
                        };
                        cache.gap = Some((g, c.penetration));
                    }
                    let (gap, _) = cache.gap.as_ref().expect("sampled or moved above");
                    let p = NormalPatch::from_gap(
                        m,
                        gap,
                        self.material.e_star(),
                        self.rail_longitudinal_radius,
                    )?;
                    if !cache.enabled {
                        cache.gap = None;
                    }
                    cache.store(delta_new, p);
                    p
                }
            }
        };
        Ok(Some(NormalSolution {
            rolling_radius: r,
            normal,
        }))
    }

    /// The Hertz shape of candidate `c` at rolling radius `r` (m): Johnson's curvatures of
    /// the module docs.
    fn hertz_shape(&self, c: &GeometricContact, r: f64) -> Result<HertzShape, ContactError> {
        let cd = c.contact_angle.cos();
        let a = 0.5 * cd / r + 0.5 / self.rail_longitudinal_radius;
        let b = 0.5 * c.gap_curvature * cd * cd * cd;
        HertzShape::new(Curvatures { a, b }, self.material.e_star())
    }

    /// The creepages at candidate `c` with the rolling radius of its normal solution `n`.
    pub fn creepage(
        &self,
        c: &GeometricContact,
        n: &NormalSolution,
        kin: &WheelsetKinematics,
    ) -> Result<Creepage, ContactError> {
        kin.creepages(&ContactPoint {
            rolling_radius: n.rolling_radius,
            contact_angle: c.contact_angle,
            lateral_position: self.rail_origin_from_centre + c.y,
        })
    }

    /// The creepages and creep forces of a normal solution at candidate `c`.
    pub fn tangential(
        &self,
        c: &GeometricContact,
        n: &NormalSolution,
        kin: &WheelsetKinematics,
    ) -> Result<(Creepage, CreepForces), ContactError> {
        let creepage = self.creepage(c, n, kin)?;
        let forces = n
            .normal
            .creep_forces(&self.material, self.mu, &creepage, &self.fastsim)?;
        Ok((creepage, forces))
    }

    /// Normal and tangential solution of one penetrating candidate (`None` as in
    /// [`WheelRailContact::normal_patch`]).
    pub fn solve_patch(
        &self,
        c: &GeometricContact,
        at: &WheelPlacement,
        rail: &SurfaceTable,
        kin: &WheelsetKinematics,
    ) -> Result<Option<ContactPatch>, ContactError> {
        let Some(n) = self.normal_patch(c, at, rail)? else {
            return Ok(None);
        };
        let (creepage, forces) = self.tangential(c, &n, kin)?;
        Ok(Some(ContactPatch::new(c, &n, creepage, forces)))
    }

    /// The summed vertical force (N) of the normal contact of the wheel at `at` on `bodies`
    /// (`scratch` holds the geometric candidates between calls).
    pub fn vertical_force(
        &self,
        at: WheelPlacement,
        bodies: &[&SurfaceTable],
        scratch: &mut Vec<GeometricContact>,
    ) -> Result<f64, ContactError> {
        search(&self.wheel, at, bodies, &self.search, scratch);
        let mut sum = 0.0;
        for c in scratch.iter().filter(|c| c.penetration > 0.0) {
            if let Some(n) = self.normal_patch(c, &at, bodies[c.body])? {
                sum += n.normal.load * c.contact_angle.cos();
            }
        }
        Ok(sum)
    }

    /// The wheel height (m) at which the summed vertical contact force on `bodies` equals
    /// `load` (N), with the rest of the placement fixed: the quasi-static elastic contact.
    /// The force grows about as the 1.5th power of the approach, so the root is found by
    /// false position (Illinois) on `F^(2/3)` within a bracket, to 1e-9 of the load or
    /// 1e-12 m. Errors if the wheel finds no rail or the surfaces cannot carry the load
    /// within 10 mm of approach.
    pub fn height_for_load(
        &self,
        at: WheelPlacement,
        bodies: &[&SurfaceTable],
        load: f64,
    ) -> Result<f64, ContactError> {
        if !(load.is_finite() && load > 0.0) {
            return Err(ContactError::BadLoad { value: load });
        }
        check_placement(&at)?;
        let touch = super::search::touching_height(&self.wheel, at, bodies).ok_or(
            ContactError::BadKinematics {
                name: "wheel lateral position (no rail under the wheel)",
                value: at.y,
            },
        )?;
        let mut scratch = Vec::new();
        let target = load.powf(2.0 / 3.0);
        // h(u) = F(touch - u)^(2/3) - load^(2/3), increasing in the approach u.
        let mut h = |u: f64| -> Result<f64, ContactError> {
            let f =
                self.vertical_force(WheelPlacement { z: touch - u, ..at }, bodies, &mut scratch)?;
            Ok(f.max(0.0).powf(2.0 / 3.0) - target)
        };
        // Bracket: no force at u = 0; grow u until the force exceeds the load.
        let (mut lo, mut h_lo) = (0.0, -target);
        let mut hi = 1e-5;
        let mut h_hi = h(hi)?;
        while h_hi < 0.0 {
            (lo, h_lo) = (hi, h_hi);
            hi *= 3.0;
            if hi > 0.01 {
                return Err(ContactError::BadLoad { value: load });
            }
            h_hi = h(hi)?;
        }
        let mut side = 0i8;
        let mut u = hi;
        for _ in 0..100 {
            u = if h_hi > h_lo {
                (lo * h_hi - hi * h_lo) / (h_hi - h_lo)
            } else {
                0.5 * (lo + hi)
            };
            let hu = h(u)?;
            if hu.abs() <= 1e-9 * target || hi - lo < 1e-12 {
                break;
            }
            if hu < 0.0 {
                (lo, h_lo) = (u, hu);
                if side == -1 {
                    h_hi *= 0.5;
                }
                side = -1;
            } else {
                (hi, h_hi) = (u, hu);
                if side == 1 {
                    h_lo *= 0.5;
                }
                side = 1;
            }
        }
        Ok(touch - u)
    }
}

/// Separation below the approach to which a cached [`GapProfile`] is sampled, m: the wheel
/// may move this much further down before the profile is sampled again.
pub const GAP_REACH: f64 = 0.3e-3;
/// Relative change of the approach within which a cached non-Hertzian solution is scaled
/// instead of solved again ([`PatchCache`]).
pub const TOL_APPROACH_REL: f64 = 2e-3;

/// What stays valid while the geometry of a candidate is reused (the dynamic model's search
/// cache, `sim/wheel.rs`): the Hertz shape; for the non-Hertzian models the sampled
/// separation (moved along the normal as the approach changes) and the last two solutions.
/// Within [`TOL_APPROACH_REL`] of the last solved approach the solution is scaled by local
/// power laws in the approach, their exponents taken from the last two solutions (Hertz's
/// 1.5 for the force and 0.5 for the pressure and the outline until there are two): the
/// error is second order in the change, below 1e-6 of the force with measured exponents and
/// below 4e-4 with Hertz's.
#[derive(Debug, Clone, Default)]
pub struct PatchCache {
    /// Keep the separation and the solutions (the Hertz shape is always kept).
    pub enabled: bool,
    /// What the last normal solution through this cache did (for work counts).
    pub outcome: PatchOutcome,
    shape: Option<HertzShape>,
    gap: Option<(GapProfile, f64)>,
    last: Option<(f64, NormalPatch)>,
    prev: Option<(f64, NormalPatch)>,
}

/// How [`WheelRailContact::normal_patch_with`] found its last solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PatchOutcome {
    /// No solution yet (or the candidate had no overlap).
    #[default]
    None,
    /// A Hertz solution from the (kept) shape.
    Hertz,
    /// The last non-Hertzian solution scaled to the new approach.
    Rescaled,
    /// A fresh non-Hertzian solution, on a freshly sampled separation (`sampled`) or on the
    /// kept one moved to the new approach.
    Solved {
        /// Whether the separation was sampled afresh.
        sampled: bool,
    },
}

impl PatchCache {
    /// An empty cache that keeps the separation and the solutions.
    pub fn enabled() -> PatchCache {
        PatchCache {
            enabled: true,
            ..PatchCache::default()
        }
    }

    fn store(&mut self, delta: f64, p: NormalPatch) {
        if self.enabled {
            self.prev = self.last.take();
            self.last = Some((delta, p));
        }
    }

    /// Exponents `(load, pressure, size)` of the local power laws.
    fn exponents(&self) -> (f64, f64, f64) {
        // By reference: a solution is some 650 bytes (its strips), not copied to be read.
        match (&self.prev, &self.last) {
            (&Some((d0, ref p0)), &Some((d1, ref p1))) if (d1 / d0).ln().abs() > 1e-5 => {
                let l = (d1 / d0).ln();
                let e = |a: f64, b: f64, lo: f64, hi: f64, dflt: f64| {
                    let v = (b / a).ln() / l;
                    if v.is_finite() {
                        v.clamp(lo, hi)
                    } else {
                        dflt
                    }
                };
                (
                    e(p0.load, p1.load, 0.5, 3.0, 1.5),
                    e(p0.p_max, p1.p_max, 0.0, 1.5, 0.5),
                    e(p0.b, p1.b, 0.0, 1.5, 0.5),
                )
            }
            _ => (1.5, 0.5, 0.5),
        }
    }

    /// The cached solution scaled to the approach `delta` (m), if within tolerance.
    fn scaled(&self, delta: f64) -> Option<NormalPatch> {
        let (d1, p) = self.last.as_ref()?;
        let t = delta / d1;
        if !(self.enabled && (t - 1.0).abs() <= TOL_APPROACH_REL) {
            return None;
        }
        let (nl, np, ns) = self.exponents();
        // t^n as exp(n ln t): one logarithm for the three powers.
        let lt = t.ln();
        Some(p.scaled(delta, (nl * lt).exp(), (np * lt).exp(), (ns * lt).exp()))
    }
}

impl ContactPatch {
    /// The patch of candidate `c` with its normal solution, creepages and creep forces.
    pub fn new(
        c: &GeometricContact,
        n: &NormalSolution,
        creepage: Creepage,
        forces: CreepForces,
    ) -> ContactPatch {
        ContactPatch {
            body: c.body,
            y: c.y,
            z: c.z,
            s_wheel: c.s_wheel,
            contact_angle: c.contact_angle,
            rolling_radius: n.rolling_radius,
            normal: n.normal,
            t_gamma: energy_dissipation(forces.fx, forces.fy, creepage.xi, creepage.eta),
            creepage,
            forces,
        }
    }
}

fn check_placement(at: &WheelPlacement) -> Result<(), ContactError> {
    if at.y.is_finite() && at.z.is_finite() && at.roll.is_finite() {
        Ok(())
    } else {
        Err(ContactError::BadKinematics {
            name: "wheel placement",
            value: if at.y.is_finite() {
                at.z + at.roll
            } else {
                at.y
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::search::DEFAULT_GRID;
    use crate::profile::{rail, s1002};

    fn model_pair() -> (WheelRailContact, SurfaceTable) {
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
        // railway vehicle dynamics, ch. 4 examples; parameters.md C_H ~ 9.3e10 N/m^1.5). The
        // Kik-Piotrowski patch of this nearly conformal contact is wider and flatter (below).
        for model in [ContactModel::Hertz, ContactModel::Kp] {
            let (mut m, r) = model_pair();
            m.model = model;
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
            let total: f64 = p
                .iter()
                .map(|q| q.normal.load * q.contact_angle.cos())
                .sum();
            assert!(
                (total - 89e3).abs() < 1.0,
                "{model:?}: vertical force {total}"
            );
            let q = p[0];
            let n = q.normal;
            assert!(
                n.p_max > 0.8e9 && n.p_max < 2.0e9,
                "{model:?}: p0 {}",
                n.p_max
            );
            assert!(n.a > 3e-3 && n.a < 10e-3, "{model:?}: a {}", n.a);
            // With nominal spin V/r0 the rolling-radius offset (0.4 mm) gives xi = 1 - r/r0.
            assert!((q.creepage.xi - (1.0 - q.rolling_radius / 0.46)).abs() < 1e-12);
            // Free rolling at this radius, spin of the 3.9 degree contact angle only.
            let free = WheelsetKinematics {
                angular_speed: Some(38.9 / q.rolling_radius),
                ..kin
            };
            m.evaluate(WheelPlacement { z, ..at }, &[&r], &free, &mut s, &mut p)
                .unwrap();
            let f = p[0].forces;
            assert!(f.fy.abs() < 0.3 * 0.4 * n.load, "{model:?}: fy {}", f.fy);
            match model {
                // Hertz's ellipse is symmetric about the contact point: spin gives no Fx.
                ContactModel::Hertz => assert!(f.fx.abs() < 1e-3 * n.load, "fx {}", f.fx),
                // The KP patch is 18 mm wide and lies mostly on the field side of the deepest
                // point (its centre 5.7 mm away): the spin's slip -phi y then has a net sign
                // and gives Fx, below mu N, with the sign of phi times the centre offset.
                _ => {
                    assert!(n.b > 7e-3 && n.centre > 3e-3, "{n:?}");
                    assert!(f.fx.hypot(f.fy) < 0.4 * n.load);
                    assert!(f.fx * q.creepage.phi * n.centre > 0.0, "fx {}", f.fx);
                }
            }
        }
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
        let (mut m, r) = model_pair();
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
