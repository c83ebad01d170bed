//! Why an FE case file was refused: the file, and the line or the field.

use crate::track::fe::FeError;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why an FE case file, or a table it names, was refused, or a value of the case it gives.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FeCaseError {
    /// A value refused by the models, not (yet) placed in a file: a session's edit of the
    /// case, or a check before [`FeCaseError::in_file`] names the file.
    #[error(transparent)]
    Model(#[from] FeError),
    /// A file could not be read.
    #[error("{}: {message}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// A data file does not parse; `field` is the dotted path where parsing failed.
    #[error("{}: at `{field}`: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// Dotted path of the field (empty at the top level).
        field: String,
        /// The parser's message.
        message: String,
    },
    /// A value in a data file is out of range.
    #[error("{}{}: {source}", path.display(), crate::data::file::line_suffix(*line))]
    InFile {
        /// The file.
        path: PathBuf,
        /// 1-based line of the field in the file (0: not known).
        line: usize,
        /// The models' validation error.
        source: FeError,
    },
    /// A CSV table is malformed.
    #[error("{}: line {line}: {message}", path.display())]
    Csv {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

impl FeCaseError {
    /// The same error attributed to the file `path`, at the line of its field in the file's
    /// TOML `text` (empty: no line); an error that names its file already is kept.
    pub fn in_file(self, path: &Path, text: &str) -> FeCaseError {
        match self {
            FeCaseError::Model(e) => {
                let e = in_case_terms(e);
                FeCaseError::InFile {
                    path: path.to_path_buf(),
                    line: match &e {
                        FeError::Invalid { field, .. } if !text.is_empty() => {
                            crate::data::file::key_line(text, field)
                        }
                        _ => 0,
                    },
                    source: e,
                }
            }
            e => e,
        }
    }
}

/// The models' names of the FE fields a case file holds, with the case file's keys: the
/// models name their SI fields (`settings.time_step`), the case file holds them in the unit
/// its key names (`run.time_step_s`).
pub(super) const CASE_KEYS: [(&str, &str); 31] = [
    ("settings.speed", "run.speed_km_per_h"),
    ("settings.duration", "run.duration_s"),
    (
        "settings.leading_wheel_start_x",
        "run.leading_wheel_start_x_m",
    ),
    ("settings.time_step", "run.time_step_s"),
    ("settings.newmark.beta", "run.newmark_beta"),
    ("settings.newmark.gamma", "run.newmark_gamma"),
    ("settings.output_rate", "run.output_rate_hz"),
    ("settings.p2_cutoff", "run.p2_cutoff_hz"),
    ("settings.accel_point_x", "run.accel_point_x_m"),
    ("settings.accel_cutoff", "run.accel_cutoff_hz"),
    ("settings.limits.ur", "limits.ur_mm"),
    ("settings.limits.usl", "limits.usl_mm"),
    ("settings.limits.dp", "limits.dp_mm"),
    ("settings.limits.mr", "limits.mr_knm"),
    ("settings.limits.shr", "limits.shr_kn"),
    (
        "trajectory.smoothing_length",
        "trajectory.smoothing_length_mm",
    ),
    (
        "vehicle.one_wheel.unsprung_mass",
        "vehicle.one_wheel.unsprung_mass_kg",
    ),
    (
        "vehicle.one_wheel.static_load",
        "vehicle.one_wheel.static_load_kn",
    ),
    (
        "vehicle.one_wheel.hertz_constant",
        "vehicle.one_wheel.hertz_constant_n_per_m1p5",
    ),
    (
        "vehicle.full.car_body_mass",
        "vehicle.full.car_body_mass_kg",
    ),
    (
        "vehicle.full.car_body_pitch_inertia",
        "vehicle.full.car_body_pitch_inertia_kg_m2",
    ),
    ("vehicle.full.bogie_mass", "vehicle.full.bogie_mass_kg"),
    (
        "vehicle.full.bogie_pitch_inertia",
        "vehicle.full.bogie_pitch_inertia_kg_m2",
    ),
    (
        "vehicle.full.wheelset_mass",
        "vehicle.full.wheelset_mass_kg",
    ),
    (
        "vehicle.full.half_wheelbase",
        "vehicle.full.half_wheelbase_m",
    ),
    (
        "vehicle.full.bogie_half_distance",
        "vehicle.full.bogie_half_distance_m",
    ),
    (
        "vehicle.full.primary.stiffness",
        "vehicle.full.primary_stiffness_mn_per_m",
    ),
    (
        "vehicle.full.secondary.stiffness",
        "vehicle.full.secondary_stiffness_mn_per_m",
    ),
    (
        "vehicle.full.primary.damping",
        "vehicle.full.primary_damping_kns_per_m",
    ),
    (
        "vehicle.full.secondary.damping",
        "vehicle.full.secondary_damping_kns_per_m",
    ),
    (
        "vehicle.full.hertz_constant",
        "vehicle.full.hertz_constant_n_per_m1p5",
    ),
];

/// The FE case file's key of a field the models name (`settings.time_step` is
/// `run.time_step_s`); `None` for a field the case file does not hold under one key.
pub fn case_key(field: &str) -> Option<&'static str> {
    CASE_KEYS
        .iter()
        .find(|(model, _)| *model == field)
        .map(|&(_, key)| key)
}

/// `e` naming the case file's key instead of the models' field, where the case file holds
/// the field under one key (the reason, in SI like the models' values, is kept).
pub fn in_case_terms(e: FeError) -> FeError {
    match e {
        FeError::Invalid { field, reason } => FeError::Invalid {
            field: case_key(&field).map_or(field, str::to_string),
            reason,
        },
        e => e,
    }
}
