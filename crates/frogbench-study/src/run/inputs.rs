//! The one adapter from a session to model inputs: every model input that a session describes
//! is built here, and nothing below `run` reads a [`Session`]. It loads the profiles (library
//! or file), the crossing geometry (parametric or measured), the vehicle and track data files
//! and the FE case with the session's sleeper edits, converts the session's edge units (mm,
//! kN, km/h, MN/m) to SI once, and builds the track alignment. Relative file names start at
//! `base`, the session file's folder.

use crate::contact::search::{SurfaceTable, WheelPlacement, DEFAULT_GRID};
use crate::contact::sweep::WheelsetGeometry;
use crate::contact::wheel_rail::WheelRailContact;
use crate::damage::DamageSettings;
use crate::data::fe_case::{FeCase, FeCaseError};
use crate::design::{constraints_on, CrossingDesign};
use crate::fsutil::resolve;
use crate::geometry::{
    check_geometry, nose_and_wing, BodyKind, Constraint, Crossing, CrossingGeometry,
    MeasuredCrossing, MeasuredSource, Split,
};
use crate::profile::{rail, s1002, Profile, ProfileKind};
use crate::profile_io::measured::{
    read_slice_set, DatumKind, LateralDatum, SliceReadOptions, SliceReadReport, VerticalAxis,
};
use crate::profile_io::{read_profile, LengthUnit, ReadOptions};
use crate::session::{ProfileRef, Session, SessionError};
use crate::sim::{Passage, Prepared, SimError};
use crate::vehicle::{VehicleData, VehicleModel};
use frogbench_models::units::{from_kn, from_mm, to_mm};
use std::path::Path;
use std::sync::Arc;

pub(crate) fn invalid(s: &Session, key: &str, why: impl std::fmt::Display) -> SessionError {
    SessionError::Invalid {
        line: 0,
        path: s.name.clone(),
        key: key.to_string(),
        why: why.to_string(),
    }
}

fn load_ref(
    s: &Session,
    key: &str,
    r: &ProfileRef,
    kind: ProfileKind,
    base: &Path,
) -> Result<Profile, SessionError> {
    let bad = |why: String| invalid(s, key, why);
    if let Some(p) = &r.path {
        let opts = ReadOptions {
            kind: Some(kind),
            ..ReadOptions::default()
        };
        return read_profile(resolve(base, p), &opts).map_err(|e| bad(e.to_string()));
    }
    let name = r.library.as_deref().unwrap_or_default();
    match kind {
        ProfileKind::Wheel if name.eq_ignore_ascii_case("s1002") => {
            s1002::profile(0.2e-3).map_err(|e| bad(e.to_string()))
        }
        ProfileKind::Wheel => Err(bad(format!(
            "unknown library wheel {name:?}: expected \"S1002\" or a file `path`"
        ))),
        ProfileKind::Rail => {
            let head = rail::head(name).map_err(|e| bad(e.to_string()))?;
            let incl = rail::inclination_one_in(s.crossing.inclination_one_in);
            head.track_profile(incl, rail::DEFAULT_STEP)
                .map_err(|e| bad(e.to_string()))
        }
    }
}

/// The session's wheel profile (`profiles.wheel`: library or file).
pub fn wheel_profile(s: &Session, base: &Path) -> Result<Profile, SessionError> {
    load_ref(
        s,
        "profiles.wheel",
        &s.profiles.wheel,
        ProfileKind::Wheel,
        base,
    )
}

/// The through-route rail profile (`profiles.rail`) in track coordinates (library rails with
/// the crossing's rail inclination).
pub fn rail_profile(s: &Session, base: &Path) -> Result<Profile, SessionError> {
    load_ref(
        s,
        "profiles.rail",
        &s.profiles.rail,
        ProfileKind::Rail,
        base,
    )
}

/// Whether the session simulates a measured crossing: `profiles.measured_crossing` names slice
/// sets (its parametric `[crossing]` is then only edited, drawn and ground towards; a crossing
/// named in `profiles.grind_from` alone is never simulated). The one rule every path follows
/// ([`simulated_crossing`]).
pub fn simulates_measured(s: &Session) -> bool {
    !s.profiles.measured_crossing.is_empty()
}

/// The crossing a session simulates ([`simulated_crossing`]): its geometry and the geometric
/// constraints it is held to.
#[derive(Debug, Clone)]
pub enum SimulatedCrossing {
    /// The parametric design of `[crossing]`.
    Parametric {
        /// The design.
        design: Box<CrossingDesign>,
        /// Its geometry, or why it cannot be built.
        crossing: Result<Arc<Crossing>, String>,
    },
    /// The measured crossing of `profiles.measured_crossing`.
    Measured(Arc<MeasuredCrossing>),
}

impl SimulatedCrossing {
    /// The parametric crossing of `design` (reads no file).
    pub fn parametric(design: &CrossingDesign) -> SimulatedCrossing {
        SimulatedCrossing::Parametric {
            design: Box::new(design.clone()),
            crossing: design.crossing().map(Arc::new).map_err(|e| e.to_string()),
        }
    }

    /// Whether this is a measured crossing.
    pub fn is_measured(&self) -> bool {
        matches!(self, SimulatedCrossing::Measured(_))
    }

    /// The geometry (SI), or why the parametric design cannot be built.
    pub fn geometry(&self) -> Result<Arc<dyn CrossingGeometry>, String> {
        match self {
            SimulatedCrossing::Parametric { crossing, .. } => {
                crossing.clone().map(|c| c as Arc<dyn CrossingGeometry>)
            }
            SimulatedCrossing::Measured(m) => Ok(m.clone()),
        }
    }

    /// The geometric constraints (`g <= 1`): of the parametric design
    /// ([`crate::design::constraints`]: side limits, semi-axis pairs, monotone heights, convex
    /// sections, flangeway; one infeasible `geometry (why)` when it cannot be built) or of the
    /// measured geometry ([`crate::geometry::check_geometry`]).
    pub fn constraints(&self) -> Vec<Constraint> {
        match self {
            SimulatedCrossing::Parametric { design, crossing } => {
                constraints_on(design, crossing.as_deref().ok())
            }
            SimulatedCrossing::Measured(m) => check_geometry(m.as_ref()),
        }
    }
}

/// The crossing the session simulates: the measured crossing when
/// [`simulates_measured`], otherwise the parametric crossing of `[crossing]`. Every run, the
/// geometry report, the FE wheel input and the workbench take their crossing and its
/// geometric constraints from here. Errors: a slice set that cannot be read.
pub fn simulated_crossing(s: &Session, base: &Path) -> Result<SimulatedCrossing, SessionError> {
    if simulates_measured(s) {
        return Ok(SimulatedCrossing::Measured(Arc::new(
            measured_crossing(s, base)?.0,
        )));
    }
    Ok(SimulatedCrossing::parametric(&s.crossing))
}

/// The geometry of the crossing the session simulates ([`simulated_crossing`]); the error
/// names the key that failed (a slice set, or `crossing` for a design that cannot be built).
pub fn crossing_geometry(
    s: &Session,
    base: &Path,
) -> Result<Arc<dyn CrossingGeometry>, SessionError> {
    simulated_crossing(s, base)?
        .geometry()
        .map_err(|e| invalid(s, "crossing", e))
}

/// The geometric constraints of the crossing the session simulates
/// ([`SimulatedCrossing::constraints`]).
pub fn geometric_constraints(s: &Session, base: &Path) -> Result<Vec<Constraint>, SessionError> {
    Ok(simulated_crossing(s, base)?.constraints())
}

/// What was read for one slice set of a measured crossing (for the CLI and the workbench).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredSetReport {
    /// The session key (`profiles.measured_crossing[i]` or `profiles.grind_from[i]`).
    pub key: String,
    /// The set's path as the session gives it.
    pub path: String,
    /// Unit, vertical axis and datum found or given.
    pub read: SliceReadReport,
    /// Number of slices.
    pub slices: usize,
    /// `None`: split at the groove into nose and wing rail; else the one body it describes.
    pub body: Option<BodyKind>,
    /// For a set without `body`: which slices hold which bodies.
    pub split: Option<Split>,
    /// The files' x of the theoretical point TP (`x_tp_mm`), m: frogbench's x is the files'
    /// minus this.
    pub x_tp: f64,
}

impl MeasuredSetReport {
    /// What the set's slices are, for the engineer: the one body it describes, or which slices
    /// hold which bodies after the split at the groove.
    pub fn bodies(&self) -> String {
        let tp = if self.x_tp != 0.0 {
            format!(
                "TP at the files' x = {:.1} mm, x from TP; ",
                to_mm(self.x_tp)
            )
        } else {
            String::new()
        };
        tp + &match (&self.split, self.body) {
            (_, Some(k)) => format!("all {}", k.key()),
            (Some(sp), None) => format!("split at the groove: {}", sp.summary()),
            (None, None) => "split at the groove into nose rail and wing rail".into(),
        }
    }

    /// The warnings of reading the set: a datum that disagrees with the slices, a body absent
    /// between slices that hold it.
    pub fn warnings(&self) -> Vec<String> {
        let mut w: Vec<String> = self.read.warning.iter().cloned().collect();
        if let Some(sp) = &self.split {
            w.extend(sp.warnings.iter().cloned());
        }
        w
    }
}

/// The session's measured crossing (`profiles.measured_crossing`), what was detected per slice
/// set, and the repairs made while interpolating ([`MeasuredCrossing::warnings`]).
pub fn measured_crossing(
    s: &Session,
    base: &Path,
) -> Result<(MeasuredCrossing, Vec<MeasuredSetReport>), SessionError> {
    measured_sets(
        s,
        "profiles.measured_crossing",
        &s.profiles.measured_crossing,
        base,
    )
}

/// The measured crossing a grinding plan starts from: `profiles.grind_from` when it names slice
/// sets, else the session's measured crossing (`profiles.measured_crossing`); an error naming
/// both keys when the session has neither.
pub fn grind_from(
    s: &Session,
    base: &Path,
) -> Result<(MeasuredCrossing, Vec<MeasuredSetReport>), SessionError> {
    if !s.profiles.grind_from.is_empty() {
        return measured_sets(s, "profiles.grind_from", &s.profiles.grind_from, base);
    }
    if s.profiles.measured_crossing.is_empty() {
        return Err(invalid(
            s,
            "profiles.grind_from",
            "a grinding plan needs a measured crossing: name its slice sets in \
             profiles.grind_from (or profiles.measured_crossing), or give --measured",
        ));
    }
    measured_crossing(s, base)
}

/// The crossing of the slice sets `refs` (the session list `list`), with what was detected.
fn measured_sets(
    s: &Session,
    list: &str,
    refs: &[ProfileRef],
    base: &Path,
) -> Result<(MeasuredCrossing, Vec<MeasuredSetReport>), SessionError> {
    let mut sources = Vec::new();
    let mut reports = Vec::new();
    for (i, r) in refs.iter().enumerate() {
        let key = format!("{list}[{i}]");
        // A nose or wing rail described twice: one would silently replace the other.
        let split = |b: Option<BodyKind>| match b {
            None => vec![BodyKind::NoseRail, BodyKind::WingRail],
            Some(k) => vec![k],
        };
        if let Some(j) = refs[..i].iter().position(|q| {
            split(q.body).iter().any(|k| {
                split(r.body).contains(k) && matches!(k, BodyKind::NoseRail | BodyKind::WingRail)
            })
        }) {
            return Err(invalid(
                s,
                &format!("{key}.body"),
                format!(
                    "{list}[{j}] already describes this body ({}): give each of nose_rail and \
                     wing_rail once (a set without body holds both)",
                    match r.body {
                        Some(BodyKind::WingRail) => "wing_rail",
                        Some(BodyKind::NoseRail) => "nose_rail",
                        _ => "nose and wing rail",
                    }
                ),
            ));
        }
        let Some(p) = &r.path else {
            return Err(invalid(s, &key, "needs `path`"));
        };
        let opts = slice_read_options(s, r, &key, base)?;
        let (mut set, read) =
            read_slice_set(resolve(base, p), &opts).map_err(|e| invalid(s, &key, e))?;
        let x_tp = from_mm(r.x_tp_mm.unwrap_or(0.0));
        set.slices.iter_mut().for_each(|sl| sl.x -= x_tp);
        let slices = set.slices.len();
        let (source, split) = match r.body {
            Some(kind) => (
                MeasuredSource {
                    kind,
                    part_kinds: Vec::new(),
                    anchored: false,
                    set,
                },
                None,
            ),
            None => {
                let (src, split) = nose_and_wing(set).map_err(|e| invalid(s, &key, e))?;
                (src, Some(split))
            }
        };
        reports.push(MeasuredSetReport {
            key: key.clone(),
            path: p.clone(),
            read,
            slices,
            body: r.body,
            split,
            x_tp,
        });
        sources.push(source);
    }
    let m = MeasuredCrossing::new(sources).map_err(|e| invalid(s, list, e))?;
    Ok((m, reports))
}

/// The session's parametric crossing (`[crossing]`), whatever measured crossing it names: the
/// design of a grinding plan (the crossing it simulates is [`simulated_crossing`]).
pub fn design_crossing(s: &Session) -> Result<Crossing, SessionError> {
    s.crossing.crossing().map_err(|e| invalid(s, "crossing", e))
}

/// The reading options of one measured slice set from its session keys.
fn slice_read_options(
    s: &Session,
    r: &ProfileRef,
    key: &str,
    base: &Path,
) -> Result<SliceReadOptions, SessionError> {
    let unit = match &r.unit {
        None => None,
        Some(u) => Some(
            LengthUnit::parse(u)
                .ok_or_else(|| invalid(s, &format!("{key}.unit"), format!("unknown unit {u:?}")))?,
        ),
    };
    let datum = match r.datum {
        // A set of one body says nothing of where the through route's gauge point is.
        None if r.body.is_some() => LateralDatum::AsInFile,
        None => LateralDatum::Detect,
        Some(DatumKind::File) => LateralDatum::AsInFile,
        Some(DatumKind::GaugePoint) => LateralDatum::GaugePoint,
        Some(DatumKind::Offset) => LateralDatum::Offset {
            y: from_mm(r.datum_offset_mm.unwrap_or(0.0)),
        },
        Some(DatumKind::RailCentre) => {
            let rail = rail_profile(s, base)?;
            let w = rail
                .width_at_height(-rail::GAUGE_POINT_DEPTH)
                .ok_or_else(|| {
                    invalid(
                        s,
                        "profiles.rail",
                        "the rail has no width 14 mm below its top",
                    )
                })?;
            LateralDatum::RailCentre {
                half_width: 0.5 * w,
            }
        }
    };
    Ok(SliceReadOptions {
        unit,
        z_down: r.z_axis.map(|a| a == VerticalAxis::Down),
        datum,
        mirror_y: None,
        // One-polyline slices cover the crossing: nose, flangeway and wing rail.
        whole_crossing: r.body.is_none(),
        outside_files: r.outside_files == Some(true),
    })
}

/// The wheelset's lateral geometry from `track.gauge_mm`, `vehicle.flange_back_distance_mm`
/// and `vehicle.wheel_radius_mm` (SI).
pub fn wheelset_geometry(s: &Session) -> WheelsetGeometry {
    let p = super::resolved::passage_settings(s);
    WheelsetGeometry::new(p.gauge, p.flange_back_distance, p.wheel_radius)
}

/// The static wheel load `vehicle.static_wheel_load_kn`, N.
pub fn static_wheel_load(s: &Session) -> f64 {
    from_kn(s.vehicle.static_wheel_load_kn)
}

/// The crossing-side wheel's contact inputs of a quasi-static evaluation or a contact sweep:
/// the wheel's contact model, the crossing geometry, the centred wheel's placement and the
/// static load, all SI.
pub struct ContactInputs {
    /// The wheel's contact model (wheel surface, radius, friction, half gauge).
    pub contact: WheelRailContact,
    /// The crossing geometry.
    pub geometry: Arc<dyn CrossingGeometry>,
    /// The wheelset's lateral geometry.
    pub wheelset: WheelsetGeometry,
    /// The centred wheel's placement in the rail frame (tape circle over the rail, no roll).
    pub placement: WheelPlacement,
    /// The static wheel load, N.
    pub static_wheel_load: f64,
}

/// The [`ContactInputs`] of the session's design.
pub fn contact_inputs(s: &Session, base: &Path) -> Result<ContactInputs, SessionError> {
    let wheel = wheel_profile(s, base)?;
    let geometry = crossing_geometry(s, base)?;
    let passage = super::resolved::passage_settings(s);
    Ok(ContactInputs::new(&wheel, geometry, &passage))
}

impl ContactInputs {
    /// The contact inputs of `wheel` on `geometry` with the wheelset, friction, contact model
    /// and static load of `passage`.
    pub fn new(
        wheel: &Profile,
        geometry: Arc<dyn CrossingGeometry>,
        passage: &crate::sim::PassageSettings,
    ) -> ContactInputs {
        let wheelset = WheelsetGeometry::new(
            passage.gauge,
            passage.flange_back_distance,
            passage.wheel_radius,
        );
        let mut contact = WheelRailContact::new(
            SurfaceTable::from_profile(wheel, DEFAULT_GRID),
            wheelset.r0,
            passage.friction,
            0.5 * passage.gauge,
        );
        contact.model = passage.numerics.contact_model;
        ContactInputs {
            contact,
            geometry,
            placement: WheelPlacement {
                y: wheelset.tape_y,
                z: 0.0,
                roll: 0.0,
            },
            wheelset,
            static_wheel_load: passage.static_wheel_load,
        }
    }
}

/// The vehicle configuration of `vehicle.model` and `vehicle.frame`.
pub fn vehicle_model(s: &Session) -> VehicleModel {
    VehicleModel::new(s.vehicle.model, s.vehicle.frame)
}

/// The vehicle data of `vehicle.file` (the built-in coach when empty).
pub fn vehicle_data(s: &Session, base: &Path) -> Result<VehicleData, SimError> {
    crate::data::vehicle::load(&s.vehicle.file, base)
        .map_err(|e| SimError::Input(format!("vehicle.file: {e}")))
}

/// Prepares the session's passage, reading every file it names
/// ([`super::resolved::resolve`]).
pub fn prepare(s: &Session, base: &Path) -> Result<Prepared, SimError> {
    super::resolved::resolve(s, base)?.prepare()
}

/// As [`prepare`] with the wheel profile (tape-circle convention) and the vehicle data given
/// instead of read from the session (wheel-profile sets of the optimisation problems, tests).
pub fn prepare_with(
    s: &Session,
    base: &Path,
    wheel: &Profile,
    vehicle_data: &VehicleData,
) -> Result<Prepared, SimError> {
    super::resolved::resolve(s, base)?.prepare_with(wheel, vehicle_data)
}

/// Prepares and runs the session's passage.
pub fn simulate(s: &Session, base: &Path) -> Result<Passage, SimError> {
    prepare(s, base)?.run()
}

/// The FE case of a session: `track.fe_case` (relative to `base`) or the built-in Paper B
/// reference case when that is empty, with `track.fe_sleepers` applied and the wheel input
/// of `track.fe_wheel_input` (`run::wheel_input`).
pub fn fe_case(s: &Session, base: &Path) -> Result<FeCase, FeCaseError> {
    let mut case = fe_case_data(s, base)?;
    super::wheel_input::apply(&mut case, s, base, None)?;
    Ok(case)
}

/// The FE case as its file gives it with `track.fe_sleepers` applied, its own trajectory kept
/// (no `track.fe_wheel_input`): the sleepers and settings without computing a design
/// trajectory.
pub fn fe_case_data(s: &Session, base: &Path) -> Result<FeCase, FeCaseError> {
    super::fe_case::FeCaseReader::default().edited(s, base)
}

/// The damage settings of the session's passages: `run.lowpass_hz`, the crossing zone
/// `run.numerics.fine_zone_m` and the KS parameter.
pub fn damage_settings(s: &Session) -> DamageSettings {
    DamageSettings {
        lowpass_hz: s.run.lowpass_hz,
        zone: (s.run.numerics.fine_zone_m[0], s.run.numerics.fine_zone_m[1]),
        rho: crate::signal::ks::RHO,
    }
}

/// The allowed zone of the impact location `run.impact_zone_mm`, m from TP.
pub fn impact_zone(s: &Session) -> (f64, f64) {
    let z = s.run.impact_zone_mm;
    (from_mm(z[0]), from_mm(z[1]))
}
