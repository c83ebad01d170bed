//! The vehicle data files (`profiles/vehicles/*.toml`, docs/simulation.md 1) and the two
//! built-in vehicles: the schema with its units in the field names, the physical ranges, and
//! the conversion into the models' [`VehicleData`] (SI).

use super::file::{self, DataFileError};
use crate::vehicle::{BogieData, CarBodyData, SuspensionData, VehicleData, WheelsetData};
use frogbench_models::units::{from_kn_s_per_m, from_mn_per_m};
use serde::Deserialize;
use std::path::Path;
use thiserror::Error;

/// The built-in vehicle files: `(name, TOML text)`.
pub const BUILTIN_VEHICLES: [(&str, &str); 2] = [
    (
        "virm",
        include_str!("../../../../profiles/vehicles/virm.toml"),
    ),
    (
        "manchester",
        include_str!("../../../../profiles/vehicles/manchester.toml"),
    ),
];

// Physical ranges of vehicle data files, far wider than any railway vehicle yet narrow enough
// that no value overflows the model (the files in `profiles/vehicles/` sit well inside):
// wheelsets weigh 1-2.5 t (the VIRM-like coach 1 813 kg), bogie frames 2-8 t with motors
// (2 615 kg; the FE case's motor bogie 7.5 t), car bodies 20-100 t loaded (60 t; a 35 t axle
// load caps four axles at 140 t); inertias follow m r^2 with r of a metre for wheelsets and
// bogies (1e2-1e4 kg m^2) and of 10 m for car bodies (3.7e6 kg m^2); bogie wheelbases are
// 1.8-3.5 m, bogie centres 11-19 m apart; suspensions have stiffnesses of 0.1-50 MN/m and
// dampings of 0-100 kN s/m per element (Iwnicki, Handbook of Railway Vehicle Dynamics, 2006,
// ch. 4-5; the Manchester benchmark, parameters.md).

/// The accepted range of a wheelset mass, kg.
const MASS_WHEELSET: (f64, f64) = (100.0, 10_000.0);
/// The accepted range of a bogie frame mass, kg.
const MASS_BOGIE: (f64, f64) = (100.0, 50_000.0);
/// The accepted range of a car body mass, kg.
const MASS_BODY: (f64, f64) = (1_000.0, 500_000.0);
/// The largest inertia of a wheelset or bogie frame, kg m^2.
const INERTIA_SMALL: f64 = 1e6;
/// The largest inertia of a car body, kg m^2.
const INERTIA_BODY: f64 = 1e9;
/// The largest suspension stiffness per element, MN/m.
const STIFFNESS: f64 = 1e4;
/// The largest suspension damping per element, kN s/m.
const DAMPING: f64 = 1e4;

/// Why vehicle data could not be used.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum VehicleError {
    /// The data file could not be read or has a bad value.
    #[error(transparent)]
    Data(#[from] DataFileError),
}

/// `[wheelset]` of a vehicle file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct WheelsetFile {
    mass_kg: f64,
    roll_inertia_kg_m2: f64,
    yaw_inertia_kg_m2: f64,
    spin_inertia_kg_m2: f64,
}

/// `[bogie]` of a vehicle file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct BogieFile {
    mass_kg: f64,
    roll_inertia_kg_m2: f64,
    pitch_inertia_kg_m2: f64,
    yaw_inertia_kg_m2: f64,
    semi_wheelbase_m: f64,
    cog_height_m: f64,
}

/// `[car_body]` of a vehicle file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct CarBodyFile {
    mass_kg: f64,
    roll_inertia_kg_m2: f64,
    pitch_inertia_kg_m2: f64,
    yaw_inertia_kg_m2: f64,
    semi_bogie_distance_m: f64,
    cog_height_m: f64,
}

/// `[primary]` or `[secondary]` of a vehicle file: one Kelvin element per axlebox or side.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct SuspensionFile {
    longitudinal_stiffness_mn_per_m: f64,
    lateral_stiffness_mn_per_m: f64,
    vertical_stiffness_mn_per_m: f64,
    longitudinal_damping_kns_per_m: f64,
    lateral_damping_kns_per_m: f64,
    vertical_damping_kns_per_m: f64,
    semi_spacing_m: f64,
    #[serde(default)]
    height_m: Option<f64>,
}

/// A vehicle data file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    name: String,
    /// Free text for the file's readers; the models do not use it.
    #[serde(default, rename = "description")]
    _description: String,
    wheelset: WheelsetFile,
    bogie: BogieFile,
    car_body: CarBodyFile,
    primary: SuspensionFile,
    secondary: SuspensionFile,
}

/// Parses and checks vehicle data; `origin` names the source in errors.
pub fn parse(text: &str, origin: &str) -> Result<VehicleData, VehicleError> {
    let d: VehicleFile = file::parse(text, origin)?;
    d.check(origin).map_err(|e| e.with_line(text))?;
    Ok(d.to_si())
}

/// A built-in vehicle by name (see [`BUILTIN_VEHICLES`]).
pub fn builtin(name: &str) -> Option<VehicleData> {
    let (n, text) = BUILTIN_VEHICLES.iter().find(|(n, _)| *n == name)?;
    // Checked by a unit test; a failure here is a packaging defect.
    Some(parse(text, n).expect("built-in vehicle data"))
}

/// Vehicle data by session reference: empty gives the built-in VIRM-like coach, a built-in
/// name that vehicle, anything else a file path relative to `base`.
pub fn load(file: &str, base: &Path) -> Result<VehicleData, VehicleError> {
    let name = if file.is_empty() { "virm" } else { file };
    if let Some(d) = builtin(name) {
        return Ok(d);
    }
    let path = crate::fsutil::resolve(base, file);
    parse(&file::read(&path)?, &path.display().to_string())
}

impl SuspensionFile {
    /// The stage in SI.
    fn to_si(&self) -> SuspensionData {
        SuspensionData {
            stiffness: [
                from_mn_per_m(self.longitudinal_stiffness_mn_per_m),
                from_mn_per_m(self.lateral_stiffness_mn_per_m),
                from_mn_per_m(self.vertical_stiffness_mn_per_m),
            ],
            damping: [
                from_kn_s_per_m(self.longitudinal_damping_kns_per_m),
                from_kn_s_per_m(self.lateral_damping_kns_per_m),
                from_kn_s_per_m(self.vertical_damping_kns_per_m),
            ],
            semi_spacing: self.semi_spacing_m,
            height: self.height_m,
        }
    }
}

impl VehicleFile {
    /// The vehicle in SI.
    fn to_si(&self) -> VehicleData {
        let (w, b, c) = (&self.wheelset, &self.bogie, &self.car_body);
        VehicleData {
            name: self.name.clone(),
            wheelset: WheelsetData {
                mass: w.mass_kg,
                roll_inertia: w.roll_inertia_kg_m2,
                yaw_inertia: w.yaw_inertia_kg_m2,
                spin_inertia: w.spin_inertia_kg_m2,
            },
            bogie: BogieData {
                mass: b.mass_kg,
                roll_inertia: b.roll_inertia_kg_m2,
                pitch_inertia: b.pitch_inertia_kg_m2,
                yaw_inertia: b.yaw_inertia_kg_m2,
                semi_wheelbase: b.semi_wheelbase_m,
                cog_height: b.cog_height_m,
            },
            car_body: CarBodyData {
                mass: c.mass_kg,
                roll_inertia: c.roll_inertia_kg_m2,
                pitch_inertia: c.pitch_inertia_kg_m2,
                yaw_inertia: c.yaw_inertia_kg_m2,
                semi_bogie_distance: c.semi_bogie_distance_m,
                cog_height: c.cog_height_m,
            },
            primary: self.primary.to_si(),
            secondary: self.secondary.to_si(),
        }
    }

    /// The physical ranges of every value (module constants), naming the first key outside.
    fn check(&self, origin: &str) -> Result<(), DataFileError> {
        let (w, b, c) = (&self.wheelset, &self.bogie, &self.car_body);
        let mut limits = vec![
            (
                "wheelset.mass_kg",
                w.mass_kg,
                MASS_WHEELSET.0,
                MASS_WHEELSET.1,
            ),
            (
                "wheelset.roll_inertia_kg_m2",
                w.roll_inertia_kg_m2,
                1.0,
                INERTIA_SMALL,
            ),
            (
                "wheelset.yaw_inertia_kg_m2",
                w.yaw_inertia_kg_m2,
                1.0,
                INERTIA_SMALL,
            ),
            (
                "wheelset.spin_inertia_kg_m2",
                w.spin_inertia_kg_m2,
                1.0,
                INERTIA_SMALL,
            ),
            ("bogie.mass_kg", b.mass_kg, MASS_BOGIE.0, MASS_BOGIE.1),
            (
                "bogie.roll_inertia_kg_m2",
                b.roll_inertia_kg_m2,
                1.0,
                INERTIA_SMALL,
            ),
            (
                "bogie.pitch_inertia_kg_m2",
                b.pitch_inertia_kg_m2,
                1.0,
                INERTIA_SMALL,
            ),
            (
                "bogie.yaw_inertia_kg_m2",
                b.yaw_inertia_kg_m2,
                1.0,
                INERTIA_SMALL,
            ),
            ("bogie.semi_wheelbase_m", b.semi_wheelbase_m, 0.5, 2.5),
            ("bogie.cog_height_m", b.cog_height_m, 0.1, 5.0),
            ("car_body.mass_kg", c.mass_kg, MASS_BODY.0, MASS_BODY.1),
            (
                "car_body.roll_inertia_kg_m2",
                c.roll_inertia_kg_m2,
                100.0,
                INERTIA_BODY,
            ),
            (
                "car_body.pitch_inertia_kg_m2",
                c.pitch_inertia_kg_m2,
                100.0,
                INERTIA_BODY,
            ),
            (
                "car_body.yaw_inertia_kg_m2",
                c.yaw_inertia_kg_m2,
                100.0,
                INERTIA_BODY,
            ),
            (
                "car_body.semi_bogie_distance_m",
                c.semi_bogie_distance_m,
                1.0,
                15.0,
            ),
            ("car_body.cog_height_m", c.cog_height_m, 0.1, 5.0),
            (
                "secondary.height_m",
                // Required for the secondary stage (NaN: absent, refused by the range).
                self.secondary.height_m.unwrap_or(f64::NAN),
                0.1,
                5.0,
            ),
        ];
        let keys: Vec<[String; 7]> = [("primary", &self.primary), ("secondary", &self.secondary)]
            .iter()
            .map(|(stage, _)| {
                [
                    "semi_spacing_m",
                    "vertical_stiffness_mn_per_m",
                    "longitudinal_stiffness_mn_per_m",
                    "lateral_stiffness_mn_per_m",
                    "longitudinal_damping_kns_per_m",
                    "lateral_damping_kns_per_m",
                    "vertical_damping_kns_per_m",
                ]
                .map(|name| format!("{stage}.{name}"))
            })
            .collect();
        for (k, s) in keys.iter().zip([&self.primary, &self.secondary]) {
            limits.extend([
                (k[0].as_str(), s.semi_spacing_m, 0.1, 2.0),
                (
                    k[1].as_str(),
                    s.vertical_stiffness_mn_per_m,
                    0.01,
                    STIFFNESS,
                ),
                (
                    k[2].as_str(),
                    s.longitudinal_stiffness_mn_per_m,
                    0.0,
                    STIFFNESS,
                ),
                (k[3].as_str(), s.lateral_stiffness_mn_per_m, 0.0, STIFFNESS),
                (
                    k[4].as_str(),
                    s.longitudinal_damping_kns_per_m,
                    0.0,
                    DAMPING,
                ),
                (k[5].as_str(), s.lateral_damping_kns_per_m, 0.0, DAMPING),
                (k[6].as_str(), s.vertical_damping_kns_per_m, 0.0, DAMPING),
            ]);
        }
        file::check_within(origin, &limits)
    }
}
