//! The moving track's data files (`profiles/tracks/*.toml` with `[rail]`, `[sleeper]`,
//! `[lateral]` and `[check_rail]`) and the built-in ballasted 54E1 track: the schema with its
//! units in the field names, the physical ranges, and the conversion into the models'
//! [`TrackData`] (SI).

use super::file::{self, DataFileError};
use crate::check::X_LIMIT_M;
use crate::track::moving::{CheckRailData, LateralData, RailData, SleeperData, TrackData};
use crate::track::Kelvin;
use frogbench_models::units::{from_gn_per_m1_5, from_gpa_cm4, from_mm};
use serde::Deserialize;
use std::path::Path;

/// The built-in track data file (`profiles/tracks/ballasted_54e1.toml`).
pub const DEFAULT_TRACK_TOML: &str =
    include_str!("../../../../profiles/tracks/ballasted_54e1.toml");
/// Name of the built-in track data.
pub const DEFAULT_TRACK_NAME: &str = "ballasted_54e1";

/// Why track data could not be read (file, key and what was expected).
pub type TrackError = DataFileError;

/// `[rail]` of a track file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct RailFile {
    mass_kg_per_m: f64,
    youngs_modulus_gpa: f64,
    vertical_inertia_cm4: f64,
    lateral_inertia_cm4: f64,
}

/// `[sleeper]` of a track file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct SleeperFile {
    spacing_m: f64,
    mass_per_rail_seat_kg: f64,
}

/// `[lateral]` of a track file (per rail seat).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct LateralFile {
    pad_stiffness_mn_per_m: f64,
    pad_damping_kns_per_m: f64,
    ballast_stiffness_mn_per_m: f64,
    ballast_damping_kns_per_m: f64,
}

/// `[check_rail]` of a track file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct CheckRailFile {
    start_m: f64,
    end_m: f64,
    flangeway_mm: f64,
    flare_length_m: f64,
    flare_mm: f64,
    contact_constant_gn_per_m1_5: f64,
}

/// A track data file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrackFile {
    name: String,
    /// Free text for the file's readers; the models do not use it.
    #[serde(default, rename = "description")]
    _description: String,
    rail: RailFile,
    sleeper: SleeperFile,
    lateral: LateralFile,
    check_rail: CheckRailFile,
}

/// Parses and checks track data; `origin` names the source in errors.
pub fn parse(text: &str, origin: &str) -> Result<TrackData, TrackError> {
    let d: TrackFile = file::parse(text, origin)?;
    // Physical ranges, far wider than any track (the built-in 54E1 data sit well inside):
    // rails of 30-80 kg/m with E = 200-210 GPa and I = 500-4 000 cm^4 (EN 13674-1; 60E1
    // 3 038 cm^4), crossings up to some 1e4 cm^4; sleepers 0.5-0.75 m apart with
    // 100-200 kg per rail seat, long bearers heavier; lateral pads and ballast of 5-200
    // MN/m and 0-100 kN s/m; flangeways of 38-45 mm, flares of some 20 mm over 0.3 m;
    // the check rail's contact constant of Hertz order 10-100 GN/m^1.5 (Esveld, Modern
    // Railway Track, 2001, ch. 6, 14; docs/parameters.md).
    let (r, s, l, c) = (&d.rail, &d.sleeper, &d.lateral, &d.check_rail);
    let limits = [
        ("rail.mass_kg_per_m", r.mass_kg_per_m, 10.0, 500.0),
        ("rail.youngs_modulus_gpa", r.youngs_modulus_gpa, 50.0, 400.0),
        (
            "rail.vertical_inertia_cm4",
            r.vertical_inertia_cm4,
            10.0,
            1e5,
        ),
        ("rail.lateral_inertia_cm4", r.lateral_inertia_cm4, 10.0, 1e5),
        ("sleeper.spacing_m", s.spacing_m, 0.2, 2.0),
        (
            "sleeper.mass_per_rail_seat_kg",
            s.mass_per_rail_seat_kg,
            10.0,
            2000.0,
        ),
        (
            "lateral.pad_stiffness_mn_per_m",
            l.pad_stiffness_mn_per_m,
            0.1,
            1e5,
        ),
        (
            "lateral.ballast_stiffness_mn_per_m",
            l.ballast_stiffness_mn_per_m,
            0.1,
            1e5,
        ),
        (
            "lateral.pad_damping_kns_per_m",
            l.pad_damping_kns_per_m,
            0.0,
            1e5,
        ),
        (
            "lateral.ballast_damping_kns_per_m",
            l.ballast_damping_kns_per_m,
            0.0,
            1e5,
        ),
        ("check_rail.start_m", c.start_m, -X_LIMIT_M, X_LIMIT_M),
        ("check_rail.end_m", c.end_m, -X_LIMIT_M, X_LIMIT_M),
        ("check_rail.flangeway_mm", c.flangeway_mm, 10.0, 200.0),
        ("check_rail.flare_length_m", c.flare_length_m, 0.0, 10.0),
        ("check_rail.flare_mm", c.flare_mm, 0.0, 200.0),
        (
            "check_rail.contact_constant_gn_per_m1_5",
            c.contact_constant_gn_per_m1_5,
            0.1,
            1e4,
        ),
    ];
    file::check_within(origin, &limits).map_err(|e| e.with_line(text))?;
    let c = &d.check_rail;
    if !(c.start_m.is_finite() && c.end_m.is_finite() && c.end_m > c.start_m) {
        return Err(file::invalid(
            origin,
            "check_rail.end_m",
            c.end_m,
            "must be beyond start_m",
        )
        .with_line(text));
    }
    Ok(d.to_si())
}

/// The built-in track data.
pub fn builtin() -> TrackData {
    // Checked by a unit test; a failure here is a packaging defect.
    parse(DEFAULT_TRACK_TOML, DEFAULT_TRACK_NAME).expect("built-in track data")
}

/// Track data by session reference: empty or the built-in name gives the built-in data,
/// anything else is a file path relative to `base`.
pub fn load(file: &str, base: &Path) -> Result<TrackData, TrackError> {
    if file.is_empty() || file == DEFAULT_TRACK_NAME {
        return Ok(builtin());
    }
    let path = crate::fsutil::resolve(base, file);
    parse(&file::read(&path)?, &path.display().to_string())
}

impl TrackFile {
    /// The track in SI.
    fn to_si(&self) -> TrackData {
        let (r, l, c) = (&self.rail, &self.lateral, &self.check_rail);
        TrackData {
            name: self.name.clone(),
            rail: RailData {
                mass_per_m: r.mass_kg_per_m,
                vertical_bending_stiffness: from_gpa_cm4(
                    r.youngs_modulus_gpa,
                    r.vertical_inertia_cm4,
                ),
                lateral_bending_stiffness: from_gpa_cm4(
                    r.youngs_modulus_gpa,
                    r.lateral_inertia_cm4,
                ),
            },
            sleeper: SleeperData {
                spacing: self.sleeper.spacing_m,
                mass_per_rail_seat: self.sleeper.mass_per_rail_seat_kg,
            },
            lateral: LateralData {
                pad: Kelvin::from_mn_per_m(l.pad_stiffness_mn_per_m, l.pad_damping_kns_per_m),
                ballast: Kelvin::from_mn_per_m(
                    l.ballast_stiffness_mn_per_m,
                    l.ballast_damping_kns_per_m,
                ),
            },
            check_rail: CheckRailData {
                start: c.start_m,
                end: c.end_m,
                flangeway: from_mm(c.flangeway_mm),
                flare_length: c.flare_length_m,
                flare: from_mm(c.flare_mm),
                contact_constant: from_gn_per_m1_5(c.contact_constant_gn_per_m1_5),
            },
        }
    }
}
