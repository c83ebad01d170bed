//! Runs of the 2-D FE track model for the workbench's track view: the crossing panel's
//! sleepers as the session's case gives them ([`FePanel`]), what a run is asked
//! ([`FeRequest`]) and the runner that answers ([`FeRunner`], keeping the factorised track
//! between runs when only support values change).
//!
//! The reference of the FE objective `0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl*` is the
//! session's case without its per-sleeper edits, run by the same model (as `frogbench track
//! simulate` does).

use super::inputs::fe_case_data;
use super::wheel_input;
use crate::data::fe_case::{in_case_terms, FeCase};
use crate::data::fe_report::ObjectiveWeights;
use crate::session::{FeWheelInput, Session};
use crate::track::fe::{
    FeError, FeRunResult, Limits, SimSettings, Simulator, Trajectory, TrajectoryBase,
};
use frogbench_models::units::{to_mm, to_mn_per_m, to_mn_per_m3};
use std::path::{Path, PathBuf};

/// One crossing sleeper of the case, before the session's edits (data units at the edge).
#[derive(Debug, Clone, PartialEq)]
pub struct FeSleeper {
    /// Crossing sleeper number, from 1.
    pub number: usize,
    /// Position along the track, mm from TP.
    pub x_mm: f64,
    /// Rail-pad stiffness of the case, MN/m.
    pub pad_mn_per_m: f64,
    /// USP bedding modulus of the case, MN/m3 (`None`: no USP).
    pub usp_mn_per_m3: Option<f64>,
    /// Rail cross-section area above the sleeper, cm2.
    pub rail_area_cm2: f64,
    /// Rail second moment of area above the sleeper, cm4.
    pub rail_inertia_cm4: f64,
}

/// The crossing panel of a session's FE case and the case's objective settings.
#[derive(Debug, Clone, PartialEq)]
pub struct FePanel {
    /// The crossing sleepers in order along the track.
    pub sleepers: Vec<FeSleeper>,
    /// Weights of the objective.
    pub weights: ObjectiveWeights,
    /// Limits of the constraints `g = response / limit <= 1` (SI).
    pub limits: Option<Limits>,
    /// The case's own wheel trajectory (`[trajectory]`), before `track.fe_wheel_input`.
    pub trajectory: Option<Trajectory>,
}

impl FePanel {
    /// The panel of `case` (its values without any session edit).
    pub fn of_case(case: &FeCase) -> FePanel {
        let m = &case.model;
        let sleepers = m
            .crossing_supports()
            .into_iter()
            .enumerate()
            .map(|(k, i)| {
                let s = &m.supports[i];
                let rail = m
                    .rail_zones
                    .iter()
                    .find(|z| s.x >= z.x_from && s.x <= z.x_to)
                    .map_or(&m.rail, |z| &z.section);
                FeSleeper {
                    number: k + 1,
                    x_mm: to_mm(s.x),
                    pad_mn_per_m: to_mn_per_m(s.pad.stiffness),
                    usp_mn_per_m3: m.usp_modulus(i).map(to_mn_per_m3),
                    rail_area_cm2: rail.area * 1e4,
                    rail_inertia_cm4: rail.inertia * 1e8,
                }
            })
            .collect();
        FePanel {
            sleepers,
            weights: case.weights,
            limits: case.settings.as_ref().map(|s| s.limits),
            trajectory: case.trajectory.clone(),
        }
    }

    /// What drives the wheel for session `s`, in words (`run::wheel_input::describe`).
    pub fn wheel_input(&self, s: &Session) -> String {
        wheel_input::describe(s, self.trajectory.as_ref())
    }

    /// The same in a few words for a border: `case trajectory, 15 mm`, `design NAME`.
    pub fn wheel_label(&self, s: &Session) -> String {
        wheel_input::label(s, self.trajectory.as_ref())
    }

    /// The panel of the session's case without its edits; the error names the file and field.
    /// The design trajectory of `track.fe_wheel_input = "design"` is not computed here (the
    /// runs do it).
    pub fn of_session(s: &Session, base: &Path) -> Result<FePanel, String> {
        fe_case_data(&unedited(s), base)
            .map(|c| FePanel::of_case(&c))
            .map_err(|e| e.to_string())
    }
}

/// The session with its per-sleeper edits removed: the FE reference.
pub fn unedited(s: &Session) -> Session {
    let mut r = s.clone();
    r.track.fe_sleepers.clear();
    r
}

/// What an FE run is asked: the session snapshot (its `track.fe_case` and
/// `track.fe_sleepers`).
#[derive(Debug, Clone, PartialEq)]
pub struct FeRequest {
    /// The session as it was when the request was made (shared with the caller's state).
    pub session: std::sync::Arc<Session>,
    /// Folder that a relative `track.fe_case` starts from.
    pub base: PathBuf,
}

/// Runs FE requests, reusing the factorised track of the previous run when the mesh is the
/// same (only pad or USP values changed).
#[derive(Debug, Default)]
pub struct FeRunner {
    sim: Option<(f64, Simulator)>,
    /// The session's case, read again only when its files change.
    reader: super::fe_case::FeCaseReader,
    /// The last design trajectory (`track.fe_wheel_input = "design"`) and its design's key.
    design: Option<(super::key::InputKey, TrajectoryBase)>,
}

impl FeRunner {
    /// Runs one passage of the case's vehicle over its trajectory with the session's edits
    /// (no objective: the caller normalises by the reference run).
    pub fn run(&mut self, req: &FeRequest) -> Result<FeRunResult, String> {
        let case = self.case(&req.session, &req.base)?;
        let missing = |what: &str| format!("the FE case has no [{what}] section");
        let vehicle = case.vehicle.as_ref().ok_or_else(|| missing("vehicle"))?;
        let trajectory = case
            .trajectory
            .as_ref()
            .ok_or_else(|| missing("trajectory"))?;
        let settings: &SimSettings = case.settings.as_ref().ok_or_else(|| missing("run"))?;
        let sim = match self.sim.take() {
            Some((dt, mut sim)) if dt == settings.time_step => {
                sim.set_model(&case.model).map_err(named)?;
                sim
            }
            _ => {
                Simulator::new(&case.model, settings.time_step, settings.newmark).map_err(named)?
            }
        };
        let (dt, mut sim) = (settings.time_step, sim);
        let r = sim.run(vehicle, trajectory, settings).map_err(named);
        self.sim = Some((dt, sim));
        r
    }
}

impl FeRunner {
    /// The session's case with its wheel input; the design trajectory is computed again only
    /// when the design changed since the last run.
    fn case(&mut self, s: &Session, base: &Path) -> Result<FeCase, String> {
        let mut case = self.reader.edited(s, base).map_err(|e| e.to_string())?;
        let known = if s.track.fe_wheel_input == FeWheelInput::Design {
            let key = wheel_input::design_key(s);
            if self.design.as_ref().is_none_or(|(k, _)| *k != key) {
                let b = wheel_input::design_base(s, base)
                    .map_err(|e| format!("invalid `track.fe_wheel_input`: {e}"))?;
                self.design = Some((key, b));
            }
            self.design.as_ref().map(|(_, b)| b)
        } else {
            None
        };
        wheel_input::apply(&mut case, s, base, known).map_err(|e| e.to_string())?;
        Ok(case)
    }
}

/// An error of the models as the FE case file names its fields.
fn named(e: FeError) -> String {
    in_case_terms(e).to_string()
}

/// The FE constraints of a result, `(name, g)`, feasible when `g <= 1`.
pub fn fe_constraints(r: &FeRunResult) -> [(&'static str, f64); 5] {
    let c = &r.constraints;
    [
        ("Ur rail deflection", c.ur),
        ("Usl sleeper displacement", c.usl),
        ("Dp pad compression", c.dp),
        ("Mr rail bending moment", c.mr),
        ("Shr rail shear force", c.shr),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::SleeperEdit;
    use crate::units::to_kn;

    #[test]
    fn the_default_panel_is_paper_b_table_b1() {
        // Paper B Figure B-5 / Table B-1 (profiles/tracks/fe_1in9_paper_b.toml): 11 sleepers
        // from -2.1 m, 0.6 m apart, pads 3032 MN/m, no USP, rail area 277 cm2 at sleeper 5.
        let p = FePanel::of_session(&Session::default_session(), Path::new(".")).unwrap();
        assert_eq!(p.sleepers.len(), 11);
        assert!((p.sleepers[0].x_mm + 2100.0).abs() < 1e-6);
        assert!((p.sleepers[4].x_mm - 300.0).abs() < 1e-6);
        assert!(p
            .sleepers
            .iter()
            .all(|s| (s.pad_mn_per_m - 3032.0).abs() < 1e-9));
        assert!(p.sleepers.iter().all(|s| s.usp_mn_per_m3.is_none()));
        assert!((p.sleepers[4].rail_area_cm2 - 277.0).abs() < 1e-9);
        assert!((p.sleepers[0].rail_inertia_cm4 - 2346.0).abs() < 1e-9);
        assert_eq!(p.weights, ObjectiveWeights::default());
    }

    #[test]
    fn a_softer_pad_under_the_nose_lowers_p1_and_the_runner_reuses_its_track() {
        // Paper B 6.2 / Table 6.2: softer pads in the transition zone reduce P1 (the thesis'
        // optimum lowers P1 from 257 to about 200 kN); here one pad (sleeper 5, under the
        // nose) from 3032 to 100 MN/m: P1 must drop.
        let mut s = Session::default_session();
        let mut runner = FeRunner::default();
        let req = |s: &Session, _generation: u64| FeRequest {
            session: s.clone().into(),
            base: ".".into(),
        };
        let stiff = runner.run(&req(&s, 1)).unwrap();
        s.track.fe_sleepers.push(SleeperEdit {
            sleeper: 5,
            pad_stiffness_mn_per_m: Some(100.0),
            usp_modulus_mn_per_m3: None,
        });
        let soft = runner.run(&req(&s, 2)).unwrap();
        assert!(
            to_kn(soft.p1) < to_kn(stiff.p1) - 1.0,
            "{} {}",
            to_kn(soft.p1),
            to_kn(stiff.p1)
        );
        // A fresh runner gives the same answer as the reused factorisation.
        let fresh = FeRunner::default().run(&req(&s, 3)).unwrap();
        assert!((to_kn(fresh.p1) - to_kn(soft.p1)).abs() < 1e-9 * to_kn(soft.p1));
        s.track.fe_sleepers[0].sleeper = 40;
        let e = runner.run(&req(&s, 4)).unwrap_err();
        assert!(e.contains("track.fe_sleepers[0].sleeper"), "{e}");
    }
}
