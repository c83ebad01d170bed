//! Sessions: the whole design state in one versioned TOML file (`sessions/*.toml`).
//!
//! A session names the crossing design, the wheel and rail profiles (from the built-in library
//! or by path with a checksum), the vehicle, track and run settings, and keeps the results and
//! the optimisation history of later runs. Loading reports unknown keys and wrong types with
//! their key path and line; saving is atomic. The embedded default session is
//! `sessions/default.toml`, compiled in.

use crate::design::CrossingDesign;
use crate::fsutil::{atomic_write, resolve};
use crate::geometry::BodyKind;
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

/// The schema version this build reads and writes.
pub const SCHEMA: u32 = 1;

/// The embedded default session (identical to `sessions/default.toml`).
pub const DEFAULT_TOML: &str = include_str!("../../../sessions/default.toml");

/// A complete design session.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Session {
    /// Schema version of the file; must equal [`SCHEMA`].
    pub schema: u32,
    /// Short name shown in the workbench's status line.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// The crossing design (parametric geometry).
    pub crossing: CrossingDesign,
    /// The profiles used.
    pub profiles: ProfileRefs,
    /// Vehicle settings.
    #[serde(default)]
    pub vehicle: VehicleSettings,
    /// Track settings of the moving-track model.
    #[serde(default)]
    pub track: TrackSettings,
    /// Run settings of a passage.
    #[serde(default)]
    pub run: RunSettings,
    /// Results of the last run; reserved for the simulation models, kept verbatim.
    #[serde(default, skip_serializing_if = "toml::Table::is_empty")]
    pub results: toml::Table,
    /// Optimisation history; reserved for the optimiser, kept verbatim.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub history: Vec<toml::Table>,
}

/// The profiles of a session.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileRefs {
    /// The wheel profile.
    pub wheel: ProfileRef,
    /// The rail of the through route (and of the crossing's rail heads).
    pub rail: ProfileRef,
    /// Optional measured crossing: `.slcs` files (one per body) replacing the parametric one.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub measured_crossing: Vec<ProfileRef>,
    /// Optional measured crossing a grinding plan starts from (`frogbench grind`, the
    /// workbench's removal overlay): slice sets read as `measured_crossing` is, while the
    /// session's design stays the crossing that is simulated.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub grind_from: Vec<ProfileRef>,
}

/// A profile: either from the built-in library (`library = "S1002"`) or a file (`path`, with
/// the checksum it had when the session was saved).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileRef {
    /// Library name: "S1002" for wheels; "54E1", "60E1", "60E2", "54E2", "56E1" for rails.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub library: Option<String>,
    /// File path, relative to the session file's folder (or absolute).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<String>,
    /// Checksum of the file (`fnv1a64:...`) when the session was saved.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checksum: Option<String>,
    /// For a measured crossing's slice set: which rail body it describes ("nose_rail",
    /// "wing_rail", "closure_rail", "plain_rail"); omitted: each slice holds nose rail,
    /// flangeway and wing rail, split at the groove (docs/geometry.md 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub body: Option<BodyKind>,
    /// For a measured crossing: length unit of the slice files ("mm", "cm", "m", "in");
    /// omitted: detected from the size of the slices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// For a measured crossing: the direction of the slice files' vertical numbers ("up" or
    /// "down"); omitted: detected (rail tops up).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z_axis: Option<VerticalAxis>,
    /// For a measured crossing: where the slice files' lateral zero is ("file": frogbench's
    /// frame, the default; "gauge_point": found on the last slice; "rail_centre": the centre
    /// of the session's rail head; "offset": at `datum_offset_mm`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub datum: Option<DatumKind>,
    /// For a measured crossing with `datum = "offset"`: the files' y of the gauge point, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub datum_offset_mm: Option<f64>,
    /// For a measured crossing: `true` lets its slice set name slice files outside the set's
    /// folder (absolute paths, `..`, symbolic links leaving it); omitted: refused.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outside_files: Option<bool>,
    /// For a measured crossing: the slice positions' x of the crossing's theoretical point TP,
    /// mm (frogbench's x = the file's x minus this); omitted: 0, the file's x is from TP.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x_tp_mm: Option<f64>,
}

/// Vehicle settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleSettings {
    /// Vehicle configuration: "wheelset", "bogie" or "vehicle".
    pub model: VehicleKind,
    /// Vehicle data file (under `profiles/vehicles/`), empty for the built-in default.
    pub file: String,
    /// Static wheel load, kN (89 kN: the VIRM coach of Papers D and E).
    pub static_wheel_load_kn: f64,
    /// Nominal wheel rolling radius, mm.
    pub wheel_radius_mm: f64,
    /// Flange-back distance of the wheelsets, mm.
    pub flange_back_distance_mm: f64,
    /// Frame of the single-wheelset configuration: "fixed" (moves with the track centre line)
    /// or "sprung" (a mass carried by the primary suspension, free to move vertically).
    pub frame: FrameKind,
}

impl Default for VehicleSettings {
    fn default() -> Self {
        VehicleSettings {
            model: VehicleKind::Wheelset,
            file: String::new(),
            static_wheel_load_kn: 89.0,
            wheel_radius_mm: 460.0,
            flange_back_distance_mm: 1360.0,
            frame: FrameKind::Fixed,
        }
    }
}

/// Track settings of the moving-track model (uniform along the track by definition).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackSettings {
    /// Track data file (under `profiles/tracks/`), empty for the built-in default.
    pub file: String,
    /// Rail pad stiffness, MN/m (200: studded rubber pad, railFE).
    pub rail_pad_stiffness_mn_per_m: f64,
    /// Rail pad damping, kN s/m.
    pub rail_pad_damping_kns_per_m: f64,
    /// Ballast stiffness per rail seat, MN/m.
    pub ballast_stiffness_mn_per_m: f64,
    /// Ballast damping per rail seat, kN s/m.
    pub ballast_damping_kns_per_m: f64,
    /// Track gauge, mm.
    pub gauge_mm: f64,
    /// Case file of the 2-D FE track model (relative to the session's folder); empty for the
    /// built-in Paper B reference case (`profiles/tracks/fe_1in9_paper_b.toml`).
    pub fe_case: String,
    /// Per-sleeper edits of the FE track model's crossing panel (`[[track.fe_sleepers]]`),
    /// applied on top of `fe_case` ([`SleeperEdit`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub fe_sleepers: Vec<SleeperEdit>,
    /// What drives the FE track's wheel (`track.fe_wheel_input`): the case's own
    /// `[trajectory]` or the session's crossing through the crossing model.
    pub fe_wheel_input: FeWheelInput,
}

/// The wheel input of the FE track model (`track.fe_wheel_input`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FeWheelInput {
    /// The FE case's own `[trajectory]` (`"case"`, the default).
    #[default]
    Case,
    /// The vertical trajectory of the session's crossing (parametric design or measured
    /// crossing) from the crossing model's rigid contact, in place of the case's trajectory
    /// base (`"design"`; `run::wheel_input`).
    Design,
}

impl Default for TrackSettings {
    fn default() -> Self {
        TrackSettings {
            file: String::new(),
            rail_pad_stiffness_mn_per_m: 200.0,
            rail_pad_damping_kns_per_m: 28.0,
            ballast_stiffness_mn_per_m: 40.0,
            ballast_damping_kns_per_m: 47.0,
            gauge_mm: 1435.0,
            fe_case: String::new(),
            fe_sleepers: Vec::new(),
            fe_wheel_input: FeWheelInput::Case,
        }
    }
}

/// Run settings of a passage over the crossing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunSettings {
    /// Train speed, km/h.
    pub speed_kmh: f64,
    /// Start of the passage, m from TP (negative: before).
    pub x_start_m: f64,
    /// End of the passage, m from TP.
    pub x_end_m: f64,
    /// Wheel-rail friction coefficient.
    pub friction: f64,
    /// Track alignment: "ideal", "irr_1", "irr_2", "irr_3" or a user file.
    pub alignment: String,
    /// Output sampling rate, Hz.
    pub output_rate_hz: f64,
    /// Cut-off of the zero-phase low-pass filter applied before the damage indices, Hz.
    pub lowpass_hz: f64,
    /// Weights `[w1, w2]` of the objective `w1 S/S* + w2 W/W*` (Paper C eq. 14): exactly two,
    /// each >= 0, summing to 1.
    #[serde(deserialize_with = "exactly_two")]
    pub objective_weights: [f64; 2],
    /// The reference design the objectives are normalised by: a name of
    /// `profiles/crossings/` (e.g. "ref_1in15_bspline"), "auto" (the reference with the same
    /// crossing angle, rail and nose type, else the session's own design) or "self".
    pub reference_design: String,
    /// Allowed zone of the impact location, mm from TP (Paper E 5.1.3: 250-650 mm).
    pub impact_zone_mm: [f64; 2],
    /// User-defined irregularities added to `alignment`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub irregularities: Vec<IrregularitySpec>,
    /// Numerical settings of the simulation.
    pub numerics: NumericsSettings,
}

impl Default for RunSettings {
    fn default() -> Self {
        RunSettings {
            speed_kmh: 140.0,
            x_start_m: -15.0,
            x_end_m: 30.0,
            friction: 0.4,
            alignment: "ideal".into(),
            output_rate_hz: 5000.0,
            lowpass_hz: 500.0,
            objective_weights: [0.5, 0.5],
            reference_design: "auto".into(),
            impact_zone_mm: [250.0, 650.0],
            irregularities: Vec::new(),
            numerics: NumericsSettings::default(),
        }
    }
}

/// Reads `[a, b]` refusing any other count (serde's fixed-size arrays ignore extra elements).
fn exactly_two<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    let v = Vec::<f64>::deserialize(d)?;
    <[f64; 2]>::try_from(v.as_slice()).map_err(|_| {
        serde::de::Error::custom(format!(
            "expected exactly two weights [w1, w2], found {}",
            v.len()
        ))
    })
}

/// Why a session could not be loaded or saved.
#[derive(Debug, Error)]
pub enum SessionError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// TOML syntax, an unknown key or a wrong type.
    #[error("{path}:{line}: {key}: {why}")]
    Parse {
        /// The file (or `<embedded default>`).
        path: String,
        /// 1-based line of the offending key or value (0 if unknown).
        line: usize,
        /// Dotted key path, e.g. `run.speed_kmh`.
        key: String,
        /// What was wrong.
        why: String,
    },
    /// A value out of its range, or an inconsistent combination.
    #[error("{path}{}: {key}: {why}", lines::line_suffix(*line))]
    Invalid {
        /// The file.
        path: String,
        /// 1-based line of the key (or of its table when the key is not written; 0 if
        /// unknown, and then not shown).
        line: usize,
        /// Dotted key path.
        key: String,
        /// What was expected.
        why: String,
    },
}

/// A loaded session with the notes made while loading.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The session.
    pub session: Session,
    /// Non-fatal findings, e.g. a profile file whose checksum changed since the session was
    /// saved.
    pub warnings: Vec<String>,
}

impl Session {
    /// The embedded default session.
    pub fn default_session() -> Session {
        // The embedded file is checked by a unit test; a failure here is a build defect.
        Session::parse(DEFAULT_TOML, "<embedded default>")
            .expect("embedded sessions/default.toml is valid")
    }

    /// Parses and validates a session from TOML text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Session, SessionError> {
        let de = toml::Deserializer::new(text);
        let session: Session = serde_path_to_error::deserialize(de).map_err(|e| {
            let key = e.path().to_string();
            let inner = e.into_inner();
            let line = inner.span().map_or(0, |s| lines::line_at(text, s.start));
            let why = inner.message().trim().to_string();
            SessionError::Parse {
                path: origin.to_string(),
                line,
                key: if key == "." {
                    "(top level)".into()
                } else {
                    key
                },
                why,
            }
        })?;
        session.validate(origin).map_err(|e| e.with_line(text))?;
        Ok(session)
    }

    /// Loads a session file, checking the checksums of the profile files it names.
    pub fn load(path: &Path) -> Result<Loaded, SessionError> {
        let text = crate::fsutil::read::read_text(path, crate::fsutil::read::SESSION).map_err(
            |source| SessionError::Io {
                path: path.display().to_string(),
                source,
            },
        )?;
        let session = Session::parse(&text, &path.display().to_string())?;
        let base = path.parent().unwrap_or(Path::new("."));
        let mut warnings = Vec::new();
        for (key, r) in session.profile_refs() {
            let (Some(p), Some(sum)) = (&r.path, &r.checksum) else {
                continue;
            };
            let full = resolve(base, p);
            match crate::fsutil::read::checksum_file(&full) {
                Ok(now) if now != *sum => warnings.push(format!(
                    "{key}: {} changed since the session was saved (checksum {} now {})",
                    full.display(),
                    sum,
                    now
                )),
                Ok(_) => {}
                Err(e) => warnings.push(format!("{key}: {}: {e}", full.display())),
            }
        }
        Ok(Loaded { session, warnings })
    }

    /// Serialises the session to TOML text.
    pub fn to_toml(&self) -> Result<String, SessionError> {
        toml::to_string_pretty(self).map_err(|e| SessionError::Invalid {
            line: 0,
            path: self.name.clone(),
            key: "(session)".into(),
            why: e.to_string(),
        })
    }

    /// Saves the session atomically to `path`, refreshing the checksums of the profile
    /// files it names (paths relative to the folder of `path`).
    pub fn save(&mut self, path: &Path) -> Result<(), SessionError> {
        let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        self.refresh_checksums(&base);
        let text = self.to_toml()?;
        atomic_write(path, text.as_bytes()).map_err(|source| SessionError::Io {
            path: path.display().to_string(),
            source,
        })
    }

    /// Sets the checksum of every profile file the session names (paths relative to `base`)
    /// to the file's current content; files that cannot be read keep theirs.
    pub fn refresh_checksums(&mut self, base: &Path) {
        for r in self.profile_refs_mut() {
            if let Some(p) = &r.path {
                if let Ok(sum) = crate::fsutil::read::checksum_file(&resolve(base, p)) {
                    r.checksum = Some(sum);
                }
            }
        }
    }

    /// The profile references with their key paths.
    pub fn profile_refs(&self) -> Vec<(String, &ProfileRef)> {
        let mut v = vec![
            ("profiles.wheel".to_string(), &self.profiles.wheel),
            ("profiles.rail".to_string(), &self.profiles.rail),
        ];
        for (i, r) in self.profiles.measured_crossing.iter().enumerate() {
            v.push((format!("profiles.measured_crossing[{i}]"), r));
        }
        for (i, r) in self.profiles.grind_from.iter().enumerate() {
            v.push((format!("profiles.grind_from[{i}]"), r));
        }
        v
    }

    fn profile_refs_mut(&mut self) -> impl Iterator<Item = &mut ProfileRef> {
        [&mut self.profiles.wheel, &mut self.profiles.rail]
            .into_iter()
            .chain(self.profiles.measured_crossing.iter_mut())
            .chain(self.profiles.grind_from.iter_mut())
    }
}

/// An edit of one crossing sleeper of the FE track model (Paper B 6.2 optimises each sleeper's
/// pad and USP): absent values keep the case's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SleeperEdit {
    /// Crossing sleeper number, from 1 at the start of the case's crossing panel.
    pub sleeper: usize,
    /// Rail-pad stiffness, MN/m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad_stiffness_mn_per_m: Option<f64>,
    /// Under-sleeper-pad bedding modulus, MN/m3 (0 removes the USP).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub usp_modulus_mn_per_m3: Option<f64>,
}

mod lines;
mod numerics;
pub(crate) use lines::{key_line, line_at, line_suffix};
mod validate;
pub use crate::data::alignment::{IrregularityKind, IrregularitySpec};
pub use crate::profile_io::measured::{DatumKind, VerticalAxis};
pub use crate::sim::alignment::{Direction, RailSide};
pub use crate::vehicle::{FrameKind, VehicleKind};
pub use numerics::NumericsSettings;
pub use validate::{physical_range, PHYSICAL_KEYS, X_LIMIT_M};

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_limits;
