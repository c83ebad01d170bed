//! The contact of one wheel in a time step: the contact module's search, Hertz and FASTSIM on
//! the rail bodies of a [`RailView`], with two caches that save work without changing the
//! result beyond the stated tolerances (docs/simulation.md):
//!
//! - **Geometry.** The search (`contact::search::search`) finds every local minimum of the gap
//!   within [`GAP_MARGIN`] of touching. While the bodies are the same (same view version) and
//!   the wheel's lateral position and roll relative to the rail have moved by less than
//!   [`TOL_Y`] and [`TOL_ROLL`] since the search, and the wheel has not dropped by more than
//!   half the margin, the candidates are reused and only their penetration is updated, to
//!   first order (envelope theorem on the gap minimum): `d pen = tan(delta) dy - dz - s droll`.
//!   The first-order error is below `g'' TOL_Y^2`, about 1e-9 m even at a 10 mm flange-root
//!   radius; a vertical move alone is exact. The Hertz shape (relative curvatures) of a reused
//!   candidate is reused with it. After the crossing zone, whose series the damage indices
//!   read only through the low-pass filter's decaying tail, the integrator sets
//!   [`WheelContact::settling`] and the tolerances are [`SETTLING_TOL_Y`] and
//!   [`SETTLING_TOL_ROLL`] (docs/simulation.md 2).
//! - **Creep forces.** FASTSIM is rerun only when its inputs (semi-axes, load, creepages)
//!   changed by more than [`TOL_CREEP_REL`] (relative) or [`TOL_CREEPAGE`] (absolute) since it
//!   last ran for that candidate. In between, the last FASTSIM forces are carried forward
//!   linearly: scaled with the load and corrected by Kalker's linear coefficients for the
//!   creepage change (`dFx = -f11 dxi`, `dFy = -f22 deta - f23 dphi`, `f = G c^2 C`, `c^2 =
//!   a b`). A force held constant instead would remove the creep damping inside the tolerance
//!   band and let the light lateral rail mass ring at the band's amplitude; the linear update
//!   keeps the damping, and its error is below `f22 TOL_CREEPAGE`, about 1 N. While the
//!   wheel is settling the tolerances are [`SETTLING_TOL_CREEP_REL`] and
//!   [`SETTLING_TOL_CREEPAGE`] (error below some 100 N, measured 70 N at most).
//!
//! `solve` mirrors `WheelRailContact::solve_patch` (tested to agree exactly).

use super::rails::RailView;
use crate::contact::search::{
    search, GeometricContact, SearchSettings, SurfaceTable, WheelPlacement,
};
use crate::contact::wheel_rail::{ContactPatch, PatchCache, PatchOutcome, WheelRailContact};
use crate::contact::{ContactError, CreepForces, WheelsetKinematics};

/// Candidates within this gap of touching are kept by the search, m.
pub const GAP_MARGIN: f64 = 0.2e-3;
/// Lateral move of the wheel relative to the rail after which the search is redone, m.
pub const TOL_Y: f64 = 1e-6;
/// Roll change after which the search is redone, rad.
pub const TOL_ROLL: f64 = 1e-5;
/// Relative change of a FASTSIM input (semi-axis, load) that reruns FASTSIM.
pub const TOL_CREEP_REL: f64 = 1e-5;
/// Absolute change of a creepage (xi, eta dimensionless; phi in 1/m) that reruns FASTSIM.
pub const TOL_CREEPAGE: f64 = 1e-7;
/// Lateral move after which the search is redone while the wheel is settling
/// ([`WheelContact::settling`]: after the crossing zone), m. The
/// first-order penetration update's error stays below `g'' TOL^2`, about 2.5e-9 m at a 10 mm
/// flange-root radius (against some 1e-4 m of penetration).
pub const SETTLING_TOL_Y: f64 = 5e-6;
/// Roll change after which the search is redone while the wheel is settling, rad.
pub const SETTLING_TOL_ROLL: f64 = 5e-5;
/// Relative change of a FASTSIM input (semi-axis, load) that reruns FASTSIM while the wheel is
/// settling ([`WheelContact::settling`]). The carried forces are scaled with the load and
/// follow Kalker's linear coefficients, so their error is FASTSIM's departure from that
/// linear update over the band: measured against a fresh FASTSIM at every carried step after
/// the zone, at most 11 N on the default passages (wheelset, bogie, vehicle) and 70 N over
/// the irregular alignments, 80 and 200 km/h and friction 0.2 (the bound `f22
/// SETTLING_TOL_CREEPAGE`, about 100 N, holds). Twice as large moved the leading wheel's load
/// after the zone by up to 1.7 times what halving the far step moves it on `irr_3`
/// (docs/simulation.md 2).
pub const SETTLING_TOL_CREEP_REL: f64 = 1e-3;
/// Absolute change of a creepage (xi, eta dimensionless; phi in 1/m) that reruns FASTSIM while
/// the wheel is settling (see [`SETTLING_TOL_CREEP_REL`]).
pub const SETTLING_TOL_CREEPAGE: f64 = 1e-5;

#[derive(Debug, Clone)]
struct Candidate {
    geo: GeometricContact,
    normal: PatchCache,
    /// Last FASTSIM inputs `[a, b, load, xi, eta, phi]` and result.
    creep: Option<([f64; 6], CreepForces)>,
}

/// Kalker's linear creep coefficients of a patch, N: `f11 = G a b C11`, `f22 = G a b C22`,
/// `f23 = G (a b)^1.5 C23` (N m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Linear {
    /// Longitudinal, N.
    pub f11: f64,
    /// Lateral, N.
    pub f22: f64,
    /// Lateral-spin, N m.
    pub f23: f64,
}

/// Counters of the work done, for the bench (`frogbench bench --json`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct WorkCounts {
    /// Searches run.
    pub searches: u64,
    /// FASTSIM runs.
    pub fastsim: u64,
    /// Contact evaluations.
    pub evaluations: u64,
    /// Loaded patches solved (each by one of the normal solutions below).
    pub patches: u64,
    /// Fresh non-Hertzian normal solutions (Kik-Piotrowski or the thesis-like index).
    pub normal_solutions: u64,
    /// Of those, on a freshly sampled separation (the others on the kept one, moved).
    pub samplings: u64,
    /// Non-Hertzian solutions scaled from the last one (`PatchCache`).
    pub rescaled: u64,
    /// FASTSIM forces carried forward by Kalker's linear coefficients instead of a run.
    pub carried: u64,
}

impl WorkCounts {
    /// `f` applied to each counter of `self` and `o`.
    fn each(self, o: WorkCounts, f: impl Fn(u64, u64) -> u64) -> WorkCounts {
        WorkCounts {
            searches: f(self.searches, o.searches),
            fastsim: f(self.fastsim, o.fastsim),
            evaluations: f(self.evaluations, o.evaluations),
            patches: f(self.patches, o.patches),
            normal_solutions: f(self.normal_solutions, o.normal_solutions),
            samplings: f(self.samplings, o.samplings),
            rescaled: f(self.rescaled, o.rescaled),
            carried: f(self.carried, o.carried),
        }
    }

    /// The sum of two counts.
    pub fn plus(self, o: WorkCounts) -> WorkCounts {
        self.each(o, u64::saturating_add)
    }

    /// The counts done since `earlier` (an earlier reading of the same counters).
    pub fn since(self, earlier: WorkCounts) -> WorkCounts {
        self.each(earlier, u64::saturating_sub)
    }
}

/// One wheel's contact state between steps.
#[derive(Debug, Clone)]
pub struct WheelContact {
    /// The contact model (wheel surface, radius, material, friction, FASTSIM options).
    pub model: WheelRailContact,
    /// Whether the caches of the module docs are used.
    pub caching: bool,
    /// Whether the search is reused within the looser [`SETTLING_TOL_Y`] and
    /// [`SETTLING_TOL_ROLL`] instead of [`TOL_Y`] and [`TOL_ROLL`], and the creep forces carried
    /// within [`SETTLING_TOL_CREEP_REL`] and [`SETTLING_TOL_CREEPAGE`] instead of
    /// [`TOL_CREEP_REL`] and [`TOL_CREEPAGE`] (set by the integrator after the crossing zone,
    /// docs/simulation.md 2).
    pub settling: bool,
    cached: Vec<Candidate>,
    key: Option<(u64, WheelPlacement)>,
    scratch: Vec<GeometricContact>,
    /// The loaded patches of the last evaluation.
    pub patches: Vec<ContactPatch>,
    /// Kalker's linear coefficients of each patch (same order as `patches`).
    pub linear: Vec<Linear>,
    /// Work counters.
    pub work: WorkCounts,
}

impl WheelContact {
    /// A wheel contact for `model`.
    pub fn new(model: WheelRailContact) -> WheelContact {
        WheelContact {
            model,
            caching: true,
            settling: false,
            cached: Vec::new(),
            key: None,
            scratch: Vec::new(),
            patches: Vec::new(),
            linear: Vec::new(),
            work: WorkCounts::default(),
        }
    }

    /// The cache tolerances in force: the settling ones while [`WheelContact::settling`] is
    /// set.
    fn tolerances(&self) -> Tolerances {
        if self.settling {
            SETTLING
        } else {
            TIGHT
        }
    }

    /// Solves the contact at `at` on the bodies of `view`; the loaded patches are left in
    /// [`WheelContact::patches`] (their `body` indexes `view.kinds`).
    pub fn evaluate(
        &mut self,
        at: WheelPlacement,
        view: &RailView,
        kin: &WheelsetKinematics,
    ) -> Result<(), ContactError> {
        self.work.evaluations += 1;
        let tol = self.tolerances();
        let reuse = self.caching
            && self.key.is_some_and(|(v, p)| {
                v == view.version
                    && (at.y - p.y).abs() <= tol.y
                    && (at.roll - p.roll).abs() <= tol.roll
                    && p.z - at.z <= 0.5 * GAP_MARGIN
            });
        let mut dy = 0.0;
        let mut dz = 0.0;
        let mut dr = 0.0;
        if reuse {
            let (_, p) = self.key.expect("checked");
            (dy, dz, dr) = (at.y - p.y, at.z - p.z, at.roll - p.roll);
        } else {
            self.work.searches += 1;
            let st = SearchSettings {
                max_gap: GAP_MARGIN,
                ..SearchSettings::default()
            };
            search(&self.model.wheel, at, &view.tables, &st, &mut self.scratch);
            self.cached.clear();
            let enabled = self.caching;
            self.cached.extend(self.scratch.iter().map(|g| Candidate {
                geo: *g,
                normal: if enabled {
                    PatchCache::enabled()
                } else {
                    PatchCache::default()
                },
                creep: None,
            }));
            self.key = Some((view.version, at));
        }
        self.patches.clear();
        self.linear.clear();
        for i in 0..self.cached.len() {
            let mut g = self.cached[i].geo;
            g.penetration += g.contact_angle.tan() * dy - dz - g.s_wheel * dr;
            if g.penetration <= 0.0 {
                continue;
            }
            self.solve(i, &g, &at, &view.tables[g.body], kin)?;
        }
        Ok(())
    }

    /// Normal and tangential solution of candidate `i` with geometry `g` (module docs), added
    /// to the patches with its linear creep coefficients; nothing when the contact model finds
    /// no overlap. The patch (some 700 bytes with its strips) is built in its place.
    fn solve(
        &mut self,
        i: usize,
        g: &GeometricContact,
        at: &WheelPlacement,
        rail: &SurfaceTable,
        kin: &WheelsetKinematics,
    ) -> Result<(), ContactError> {
        let m = &self.model;
        let Some(n) = m.normal_patch_with(g, at, rail, &mut self.cached[i].normal)? else {
            return Ok(());
        };
        self.work.patches += 1;
        match self.cached[i].normal.outcome {
            PatchOutcome::Rescaled => self.work.rescaled += 1,
            PatchOutcome::Solved { sampled } => {
                self.work.normal_solutions += 1;
                self.work.samplings += u64::from(sampled);
            }
            PatchOutcome::Hertz | PatchOutcome::None => {}
        }
        let creepage = m.creepage(g, &n, kin)?;
        let (ae, be) = n.normal.equivalent_ellipse();
        let inputs = [
            ae,
            be,
            n.normal.load,
            creepage.xi,
            creepage.eta,
            creepage.phi,
        ];
        let kalker = n.normal.kalker(&m.material)?;
        let [f11, f22, f23] = n.normal.linear_from(&m.material, &kalker);
        let lin = Linear { f11, f22, f23 };
        let forces = match self.cached[i].creep {
            Some((last, f)) if self.caching && self.tolerances().close(&last, &inputs) => {
                self.work.carried += 1;
                let scale = if last[2] > 0.0 {
                    inputs[2] / last[2]
                } else {
                    1.0
                };
                let (dxi, deta, dphi) = (
                    inputs[3] - last[3],
                    inputs[4] - last[4],
                    inputs[5] - last[5],
                );
                CreepForces {
                    fx: f.fx * scale - lin.f11 * dxi,
                    fy: f.fy * scale - lin.f22 * deta - lin.f23 * dphi,
                    mz: f.mz * scale,
                    ..f
                }
            }
            _ => {
                self.work.fastsim += 1;
                let f = n.normal.creep_forces_with(
                    &m.material,
                    m.mu,
                    &creepage,
                    &m.fastsim,
                    &kalker,
                )?;
                self.cached[i].creep = Some((inputs, f));
                f
            }
        };
        self.patches
            .push(ContactPatch::new(g, &n, creepage, forces));
        self.linear.push(lin);
        Ok(())
    }
}

/// The reuse tolerances in force for one evaluation (module docs).
#[derive(Debug, Clone, Copy)]
struct Tolerances {
    /// Lateral move that redoes the search, m.
    y: f64,
    /// Roll change that redoes the search, rad.
    roll: f64,
    /// Relative change of a semi-axis or the load that reruns FASTSIM.
    creep_rel: f64,
    /// Absolute change of a creepage that reruns FASTSIM.
    creepage: f64,
}

impl Tolerances {
    /// FASTSIM inputs `[a, b, load, xi, eta, phi]` equal within these tolerances.
    fn close(&self, a: &[f64; 6], b: &[f64; 6]) -> bool {
        (0..3).all(|k| (a[k] - b[k]).abs() <= self.creep_rel * a[k].abs().max(b[k].abs()))
            && (3..6).all(|k| (a[k] - b[k]).abs() <= self.creepage)
    }
}

/// The tolerances of the caches (module docs).
const TIGHT: Tolerances = Tolerances {
    y: TOL_Y,
    roll: TOL_ROLL,
    creep_rel: TOL_CREEP_REL,
    creepage: TOL_CREEPAGE,
};

/// The tolerances of the caches while the wheel is settling ([`WheelContact::settling`]).
const SETTLING: Tolerances = Tolerances {
    y: SETTLING_TOL_Y,
    roll: SETTLING_TOL_ROLL,
    creep_rel: SETTLING_TOL_CREEP_REL,
    creepage: SETTLING_TOL_CREEPAGE,
};

/// Forces of a patch on the wheel in the rail's own frame: `(fx, fy, fz)`, N (fx along the
/// track, fy towards the rail's field side, fz up). The normal on the wheel is
/// `(0, -sin delta, cos delta)` and the contact-plane lateral axis `(0, cos delta, sin delta)`.
pub fn patch_forces(p: &ContactPatch) -> (f64, f64, f64) {
    let (s, c) = p.contact_angle.sin_cos();
    let n = p.normal.load;
    (
        p.forces.fx,
        p.forces.fy * c - n * s,
        p.forces.fy * s + n * c,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::search::SurfaceTable;
    use crate::contact::search::DEFAULT_GRID;
    use crate::geometry::BodyKind;
    use crate::profile::{rail, s1002};

    fn setup() -> (WheelContact, RailView) {
        let w = SurfaceTable::from_profile(&s1002::profile(0.2e-3).unwrap(), DEFAULT_GRID);
        let r = rail::head("54E1")
            .unwrap()
            .track_profile(0.0, rail::DEFAULT_STEP)
            .unwrap();
        let view = RailView::single(BodyKind::PlainRail, &r, DEFAULT_GRID, 7).unwrap();
        (
            WheelContact::new(WheelRailContact::new(w, 0.46, 0.4, 0.7175)),
            view,
        )
    }

    #[test]
    fn uncached_evaluation_equals_the_contact_module() {
        // With the caches off, the patches are exactly those of WheelRailContact::evaluate.
        let (mut c, view) = setup();
        c.caching = false;
        let kin = WheelsetKinematics {
            lateral_velocity: 0.01,
            yaw: 1e-3,
            ..WheelsetKinematics::straight(38.9, 0.46)
        };
        let refs: Vec<&SurfaceTable> = view.tables.iter().collect();
        for (y, z) in [
            (0.0325, -1e-4),
            (0.036, -8e-5),
            (0.039, -5e-5),
            (0.029, -1.2e-4),
        ] {
            let at = WheelPlacement { y, z, roll: 1e-4 };
            c.evaluate(at, &view, &kin).unwrap();
            let (mut s, mut p) = (Vec::new(), Vec::new());
            c.model.evaluate(at, &refs, &kin, &mut s, &mut p).unwrap();
            assert_eq!(c.patches, p, "at {at:?}");
        }
    }

    #[test]
    fn work_counts_add_up() {
        // Every loaded patch is solved once, fresh or rescaled, and has its creep forces once,
        // from FASTSIM or carried; without the caches everything is fresh.
        let (mut c, view) = setup();
        let kin = WheelsetKinematics::straight(38.9, 0.46);
        for caching in [true, false] {
            c.caching = caching;
            c.work = WorkCounts::default();
            for k in 0..20 {
                // Four placements 0.4 um apart, each evaluated five times.
                let at = WheelPlacement {
                    y: 0.0335 + 0.4e-6 * (k / 5) as f64,
                    z: -9e-5,
                    roll: 0.0,
                };
                c.evaluate(at, &view, &kin).unwrap();
            }
            let w = c.work;
            assert_eq!(w.evaluations, 20);
            assert!(w.patches >= 20, "{w:?}");
            assert_eq!(w.patches, w.normal_solutions + w.rescaled, "{w:?}");
            assert_eq!(w.patches, w.fastsim + w.carried, "{w:?}");
            if caching {
                // 1.2 um in all: two searches; the repeated placements rescale and carry.
                assert_eq!(w.searches, 2, "{w:?}");
                assert!(w.rescaled >= 15 && w.carried >= 15, "{w:?}");
                assert!(w.samplings <= w.normal_solutions, "{w:?}");
            } else {
                assert_eq!(w.searches, 20);
                assert_eq!((w.rescaled, w.carried), (0, 0), "{w:?}");
                assert_eq!(w.samplings, w.normal_solutions, "{w:?}");
            }
        }
    }

    #[test]
    fn cached_geometry_is_first_order_exact() {
        // A lateral move below TOL_Y, a roll and a vertical move reuse the search: the approach
        // of the reused candidate differs from a fresh search by less than 2e-9 m, the noise of
        // the search's own parabola through grid gaps 0.2 mm apart (measured 6e-10 m on a
        // 0.42 mm approach).
        let (mut c, view) = setup();
        let kin = WheelsetKinematics::straight(38.9, 0.46);
        let at = WheelPlacement {
            y: 0.0335,
            z: -9e-5,
            roll: 0.0,
        };
        c.evaluate(at, &view, &kin).unwrap();
        let moved = WheelPlacement {
            y: at.y + 0.9e-6,
            z: at.z - 3e-6,
            roll: 2e-6,
        };
        c.evaluate(moved, &view, &kin).unwrap();
        assert_eq!(c.work.searches, 1);
        let cached = c.patches[0].normal.approach;
        c.caching = false;
        c.evaluate(moved, &view, &kin).unwrap();
        let fresh = c.patches[0].normal.approach;
        assert!((cached - fresh).abs() < 2e-9, "{cached} vs {fresh}");
    }

    #[test]
    fn settling_carries_the_creep_forces_within_the_stated_error() {
        // While settling, a lateral creepage drifting by 2.5e-6 per evaluation (0.1 mm/s at
        // 38.9 m/s) on a 93 kN tread patch reruns FASTSIM at 5 of 20 evaluations (the rest
        // carried within SETTLING_TOL_CREEPAGE), where the tight tolerances rerun it at every
        // one. The carried forces stay within a fifth of f22 SETTLING_TOL_CREEPAGE (118 N, the
        // constant's bound) of a fresh FASTSIM: measured 10.8 N, FASTSIM's own slope at small
        // creepage being some 9 % off Kalker's f22; a force held constant would be off by
        // about the whole bound.
        let (mut c, view) = setup();
        let at = WheelPlacement {
            y: 0.0335,
            z: 2.2e-4,
            roll: 0.0,
        };
        let mut fresh = c.clone();
        fresh.caching = false;
        for settling in [true, false] {
            c.settling = settling;
            c.work = WorkCounts::default();
            c.key = None;
            let mut worst: f64 = 0.0;
            let mut bound = f64::INFINITY;
            for k in 0..20 {
                let kin = WheelsetKinematics {
                    lateral_velocity: 2e-3 + 0.97e-4 * k as f64,
                    ..WheelsetKinematics::straight(38.9, 0.46)
                };
                c.evaluate(at, &view, &kin).unwrap();
                fresh.evaluate(at, &view, &kin).unwrap();
                let (a, b) = (c.patches[0].forces, fresh.patches[0].forces);
                worst = worst.max((a.fy - b.fy).abs()).max((a.fx - b.fx).abs());
                bound = bound.min(c.linear[0].f22 * SETTLING_TOL_CREEPAGE);
            }
            assert!(worst < 0.2 * bound, "{worst} N against {bound} N");
            let expected = if settling { 5 } else { 20 };
            assert_eq!(c.work.fastsim, expected, "{:?}", c.work);
        }
    }
}
