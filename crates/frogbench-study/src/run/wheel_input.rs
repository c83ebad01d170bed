//! The wheel input of the 2-D FE track model from the crossing model: the
//! vertical trajectory of the centred wheelset's crossing-side wheel resting on the rigid rail
//! bodies of the session's crossing (parametric design or measured crossing), so that the
//! design view and the track view talk about the same wheel.
//!
//! The trajectory is the rigid touching height of the wheel's tape circle along the crossing
//! (no load, no dynamics: the FE model adds the Hertz contact, the track and the vehicle)
//! relative to its value on plain track, sampled every [`STEP_M`] over at least
//! [`X_FROM_M`]..[`X_TO_M`] and the crossing's range with margins, the sampling of the
//! reference case's `wheel_1in9_bspline_kinematic.csv`. `track.fe_wheel_input = "design"`
//! puts it in place of the FE case's own `[trajectory]` base; the case's smoothing length and
//! irregularities stay.

use super::inputs::{
    crossing_geometry, rail_profile, simulates_measured, wheel_profile, wheelset_geometry,
};
use crate::contact::search::{touching_height, SurfaceTable, WheelPlacement, DEFAULT_GRID};
use crate::contact::sweep::{contact_at_shift, WheelContact, WheelsetGeometry};
use crate::data::fe_case::FeCase;
use crate::geometry::{BodyKind, CrossingGeometry};
use crate::session::{FeWheelInput, Session, SessionError};
use crate::track::fe::{FeError, Trajectory, TrajectoryBase};
use frogbench_models::units::to_mm;
use std::path::Path;
use std::sync::Arc;

/// Sample step of the design trajectory, m (the reference case's 5 mm).
pub const STEP_M: f64 = 0.005;
/// The design trajectory starts at the latest here, m from TP.
pub const X_FROM_M: f64 = -2.0;
/// The design trajectory ends at the earliest here, m from TP.
pub const X_TO_M: f64 = 2.5;
/// Margin before the crossing's range (its knuckle side), m.
const MARGIN_BEFORE_M: f64 = 0.5;
/// Margin after the crossing's range (its nose end), m.
const MARGIN_AFTER_M: f64 = 1.0;

/// The rigid contact models of a sweep along the crossing: wheel, opposite plain rail,
/// wheelset geometry and the crossing's rail bodies.
pub struct KinematicSetup {
    /// Wheelset geometry (tape circles, nominal radius), m.
    pub wheelset: WheelsetGeometry,
    /// The wheel profile's table.
    pub wheel: SurfaceTable,
    /// The plain rail's table (the opposite rail, and the reference height).
    pub plain: SurfaceTable,
    /// The crossing geometry under the crossing-side wheel.
    pub geometry: Arc<dyn CrossingGeometry>,
}

/// One x of a sweep along the crossing.
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicSample {
    /// Distance from TP, m.
    pub x: f64,
    /// Rigid touching height of the crossing-side wheel's tape circle, m (up).
    pub wheel_z: f64,
    /// The crossing-side wheel's contact points.
    pub contact: WheelContact,
    /// The kind of rail body behind each `contact.points[i].body`.
    pub kinds: Vec<BodyKind>,
}

impl KinematicSetup {
    /// The setup of a session: its wheel and rail profiles, wheelset and crossing; the error
    /// names the session key that failed.
    pub fn of_session(s: &Session, base: &Path) -> Result<KinematicSetup, SessionError> {
        let wheel = wheel_profile(s, base)?;
        let plain = rail_profile(s, base)?;
        Ok(KinematicSetup {
            wheelset: wheelset_geometry(s),
            wheel: SurfaceTable::from_profile(&wheel, DEFAULT_GRID),
            plain: SurfaceTable::from_profile(&plain, DEFAULT_GRID),
            geometry: crossing_geometry(s, base)?,
        })
    }

    /// The rigid contact of the wheelset at lateral `shift` (m) with the crossing-side wheel
    /// at `x` (m from TP); `None` where a wheel finds no rail under it.
    pub fn sample(&self, x: f64, shift: f64) -> Option<KinematicSample> {
        let (kinds, tables) = self.bodies_at(x);
        let refs: Vec<&SurfaceTable> = tables.iter().collect();
        let p = contact_at_shift(&self.wheelset, &self.wheel, &refs, &self.plain, shift)?;
        Some(KinematicSample {
            x,
            wheel_z: self.height(&refs, shift, p.roll)?,
            contact: p.crossing_wheel,
            kinds,
        })
    }

    /// The kinds and surface tables of the rail bodies at `x` (m from TP), gauge side first.
    pub fn bodies_at(&self, x: f64) -> (Vec<BodyKind>, Vec<SurfaceTable>) {
        self.geometry
            .bodies_at(x)
            .into_iter()
            .map(|b| (b.kind, SurfaceTable::from_profile(&b.profile, DEFAULT_GRID)))
            .unzip()
    }

    /// Height of the crossing-side wheel touching `bodies` at `shift` (m) and `roll` (rad).
    fn height(&self, bodies: &[&SurfaceTable], shift: f64, roll: f64) -> Option<f64> {
        let at = WheelPlacement {
            y: self.wheelset.tape_y + shift,
            z: 0.0,
            roll,
        };
        touching_height(&self.wheel, at, bodies)
    }

    /// The wheel's height on plain track at `shift`, m (the zero of the trajectory).
    pub fn plain_height(&self, shift: f64) -> Option<f64> {
        let plain = [&self.plain];
        let p = contact_at_shift(&self.wheelset, &self.wheel, &plain, &self.plain, shift)?;
        self.height(&plain, shift, p.roll)
    }

    /// The centred wheel's trajectory along the crossing relative to plain track: positions
    /// and heights, m, every [`STEP_M`] from the earlier of [`X_FROM_M`] and the crossing's
    /// start minus 0.5 m to the later of [`X_TO_M`] and its end plus 1 m, on multiples of the
    /// step. Points where no rail carries the wheel are left out; fewer than two points is an
    /// error.
    pub fn trajectory(&self) -> Result<(Vec<f64>, Vec<f64>), String> {
        let (a, b) = self.geometry.x_range();
        let from = crate::num::clamp_i64((X_FROM_M.min(a - MARGIN_BEFORE_M) / STEP_M).floor());
        let to = crate::num::clamp_i64((X_TO_M.max(b + MARGIN_AFTER_M) / STEP_M).ceil());
        let samples = to.saturating_sub(from).saturating_add(1);
        if crate::num::unsigned(samples) > crate::num::MAX_GRID {
            return Err(format!(
                "the crossing's range {a:.3}..{b:.3} m needs {samples} samples of {} mm, more \
                 than {}",
                to_mm(STEP_M),
                crate::num::MAX_GRID
            ));
        }
        let z0 = self
            .plain_height(0.0)
            .ok_or("the wheel does not touch the plain rail")?;
        let (mut xs, mut zs) = (Vec::new(), Vec::new());
        for k in from..=to {
            let x = x_of(k);
            if let Some(s) = self.sample(x, 0.0) {
                xs.push(x);
                zs.push(s.wheel_z - z0);
            }
        }
        if xs.len() < 2 {
            return Err(format!(
                "the wheel touches the crossing at {} of {} positions from {:.3} to {:.3} m",
                xs.len(),
                samples,
                x_of(from),
                x_of(to)
            ));
        }
        Ok((xs, zs))
    }
}

/// Position of sample `k` of the design trajectory, m (`k` is bounded by the crossing's range
/// and [`crate::num::MAX_GRID`], exact in a float).
fn x_of(k: i64) -> f64 {
    #[allow(clippy::cast_precision_loss)]
    let k = k as f64;
    k * STEP_M
}

/// What drives the FE track, in words for the track view and the CLI: the case's own
/// trajectory (its kind) or the session's design through the crossing model.
pub fn describe(s: &Session, case_trajectory: Option<&Trajectory>) -> String {
    match s.track.fe_wheel_input {
        FeWheelInput::Design => {
            let what = if !simulates_measured(s) {
                format!("design '{}'", s.crossing.name)
            } else {
                "the measured crossing".to_string()
            };
            format!(
                "{what} via the crossing model (rigid contact){}",
                smoothing(case_trajectory)
            )
        }
        FeWheelInput::Case => describe_case(case_trajectory),
    }
}

/// The FE case's own trajectory in words (`track.fe_wheel_input = "case"`).
pub fn describe_case(t: Option<&Trajectory>) -> String {
    let kind = match t.map(|t| &t.base) {
        None => "none",
        Some(TrajectoryBase::Flat) => "level rail",
        Some(TrajectoryBase::Vdbwn(_)) => "VDBWN, Paper A Figure A-4",
        Some(TrajectoryBase::Tabulated { .. }) => "tabulated",
    };
    format!("the FE case's trajectory ({kind}){}", smoothing(t))
}

/// The wheel input in a few words: `case trajectory, 15 mm`, `design NAME, 15 mm`,
/// `measured crossing, 15 mm` (the smoothing length when there is one).
pub fn label(s: &Session, t: Option<&Trajectory>) -> String {
    let what = match s.track.fe_wheel_input {
        FeWheelInput::Case => "case trajectory".to_string(),
        FeWheelInput::Design if !simulates_measured(s) => {
            format!("design {}", s.crossing.name)
        }
        FeWheelInput::Design => "measured crossing".to_string(),
    };
    match smoothing_mm(t) {
        Some(mm) => format!("{what}, {mm:.0} mm"),
        None => what,
    }
}

fn smoothing(t: Option<&Trajectory>) -> String {
    smoothing_mm(t).map_or_else(String::new, |mm| format!(", averaged over {mm:.0} mm"))
}

/// The trajectory's smoothing length, mm, when it has one.
fn smoothing_mm(t: Option<&Trajectory>) -> Option<f64> {
    t.map(|t| to_mm(t.smoothing_length)).filter(|&mm| mm > 0.0)
}

/// Puts the session's wheel input into `case`: with `track.fe_wheel_input = "design"` the
/// crossing model's trajectory replaces the case's trajectory base (computed here, or taken
/// from `known` when given: the same session's design computed before). The error names
/// `track.fe_wheel_input`.
pub fn apply(
    case: &mut FeCase,
    s: &Session,
    base: &Path,
    known: Option<&TrajectoryBase>,
) -> Result<(), FeError> {
    if s.track.fe_wheel_input == FeWheelInput::Case {
        return Ok(());
    }
    let bad = |reason: String| FeError::Invalid {
        field: "track.fe_wheel_input".into(),
        reason,
    };
    let Some(t) = case.trajectory.as_mut() else {
        return Err(bad(
            "\"design\" needs a [trajectory] section in the FE case (its smoothing length)".into(),
        ));
    };
    t.base = match known {
        Some(b) => b.clone(),
        None => design_base(s, base).map_err(bad)?,
    };
    Ok(())
}

/// The crossing model's trajectory of the session's design as a tabulated trajectory base;
/// the error says what failed (a profile, the crossing, no contact).
pub fn design_base(s: &Session, base: &Path) -> Result<TrajectoryBase, String> {
    let setup = KinematicSetup::of_session(s, base).map_err(|e| e.to_string())?;
    let (x, z) = setup.trajectory()?;
    Ok(TrajectoryBase::Tabulated { x, z })
}

/// The key of the part of a session the design trajectory depends on: crossing, profiles,
/// gauge, flange-back distance and wheel radius (mm, as the session gives them).
pub fn design_key(s: &Session) -> super::key::InputKey {
    #[derive(Debug, serde::Serialize)]
    struct TrajectoryInputs<'a> {
        crossing: &'a crate::design::CrossingDesign,
        profiles: &'a crate::session::ProfileRefs,
        gauge_mm: f64,
        flange_back_distance_mm: f64,
        wheel_radius_mm: f64,
    }
    super::key::key_of(&TrajectoryInputs {
        crossing: &s.crossing,
        profiles: &s.profiles,
        gauge_mm: s.track.gauge_mm,
        flange_back_distance_mm: s.vehicle.flange_back_distance_mm,
        wheel_radius_mm: s.vehicle.wheel_radius_mm,
    })
}
