//! Vehicle data (thesis 2.2; docs/simulation.md 1): wheelsets, bogie frames and the car body as
//! rigid bodies with primary and secondary suspensions (Kelvin elements), read from
//! `profiles/vehicles/*.toml`.
//!
//! Configurations ([`VehicleModel`]): one wheelset under the static load through its primary
//! suspension to a frame that is fixed (moves with the track centre line) or sprung (a mass
//! free to move vertically); one bogie under the static load through its secondary suspension;
//! the full vehicle (car body, two bogies, four wheelsets). The static wheel load of the
//! session is used by every configuration: as the preload of the primary (wheelset) or
//! secondary (bogie) suspension, and for the full vehicle as the car-body mass (payload)
//! `M_body = 8 Q / g - 2 M_bogie - 4 M_wheelset`.

use crate::datafile::{self, DataFileError};
use crate::units::{from_kn_s_per_m, from_mn_per_m};
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

/// Gravitational acceleration, m/s^2.
pub const GRAVITY: f64 = 9.81;

/// The built-in vehicle files: `(name, TOML text)`.
pub const BUILTIN_VEHICLES: [(&str, &str); 2] = [
    ("virm", include_str!("../../../profiles/vehicles/virm.toml")),
    (
        "manchester",
        include_str!("../../../profiles/vehicles/manchester.toml"),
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

/// Wheelset mass data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsetData {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Roll inertia Ixx, kg m^2.
    pub roll_inertia_kg_m2: f64,
    /// Yaw inertia Izz, kg m^2.
    pub yaw_inertia_kg_m2: f64,
    /// Spin inertia Iyy, kg m^2.
    pub spin_inertia_kg_m2: f64,
}

/// Bogie frame data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BogieData {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Roll inertia Ixx, kg m^2.
    pub roll_inertia_kg_m2: f64,
    /// Pitch inertia Iyy, kg m^2.
    pub pitch_inertia_kg_m2: f64,
    /// Yaw inertia Izz, kg m^2.
    pub yaw_inertia_kg_m2: f64,
    /// Half the wheelbase, m.
    pub semi_wheelbase_m: f64,
    /// Height of the centre of gravity above the rail top, m.
    pub cog_height_m: f64,
}

/// Car body data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarBodyData {
    /// Mass, kg (replaced by the payload rule of the module docs in the full vehicle).
    pub mass_kg: f64,
    /// Roll inertia Ixx, kg m^2.
    pub roll_inertia_kg_m2: f64,
    /// Pitch inertia Iyy, kg m^2.
    pub pitch_inertia_kg_m2: f64,
    /// Yaw inertia Izz, kg m^2.
    pub yaw_inertia_kg_m2: f64,
    /// Half the distance between the bogie centres, m.
    pub semi_bogie_distance_m: f64,
    /// Height of the centre of gravity above the rail top, m.
    pub cog_height_m: f64,
}

/// A suspension stage: one Kelvin element per axlebox (primary) or per side (secondary).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionData {
    /// Longitudinal stiffness, MN/m.
    pub longitudinal_stiffness_mn_per_m: f64,
    /// Lateral stiffness, MN/m.
    pub lateral_stiffness_mn_per_m: f64,
    /// Vertical stiffness, MN/m.
    pub vertical_stiffness_mn_per_m: f64,
    /// Longitudinal damping, kN s/m.
    pub longitudinal_damping_kns_per_m: f64,
    /// Lateral damping, kN s/m.
    pub lateral_damping_kns_per_m: f64,
    /// Vertical damping, kN s/m.
    pub vertical_damping_kns_per_m: f64,
    /// Lateral distance of the elements from the track centre line, m.
    pub semi_spacing_m: f64,
    /// Height of the elements above the rail top, m (secondary only; the primary sits at the
    /// axle).
    #[serde(default)]
    pub height_m: Option<f64>,
}

impl SuspensionData {
    /// Stiffness `[kx, ky, kz]`, N/m.
    pub fn stiffness(&self) -> [f64; 3] {
        [
            from_mn_per_m(self.longitudinal_stiffness_mn_per_m),
            from_mn_per_m(self.lateral_stiffness_mn_per_m),
            from_mn_per_m(self.vertical_stiffness_mn_per_m),
        ]
    }

    /// Damping `[cx, cy, cz]`, N s/m.
    pub fn damping(&self) -> [f64; 3] {
        [
            from_kn_s_per_m(self.longitudinal_damping_kns_per_m),
            from_kn_s_per_m(self.lateral_damping_kns_per_m),
            from_kn_s_per_m(self.vertical_damping_kns_per_m),
        ]
    }
}

/// A vehicle data file (`profiles/vehicles/*.toml`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleData {
    /// Short name.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Wheelsets.
    pub wheelset: WheelsetData,
    /// Bogie frames.
    pub bogie: BogieData,
    /// Car body.
    pub car_body: CarBodyData,
    /// Primary suspension, per axlebox.
    pub primary: SuspensionData,
    /// Secondary suspension, per side.
    pub secondary: SuspensionData,
}

impl VehicleData {
    /// Parses and checks vehicle data; `origin` names the source in errors.
    pub fn parse(text: &str, origin: &str) -> Result<VehicleData, VehicleError> {
        let d: VehicleData = datafile::parse(text, origin)?;
        d.check(origin).map_err(|e| e.with_line(text))?;
        Ok(d)
    }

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
        datafile::check_within(origin, &limits)
    }

    /// A built-in vehicle by name (see [`BUILTIN_VEHICLES`]).
    pub fn builtin(name: &str) -> Option<VehicleData> {
        let (n, text) = BUILTIN_VEHICLES.iter().find(|(n, _)| *n == name)?;
        // Checked by a unit test; a failure here is a packaging defect.
        Some(VehicleData::parse(text, n).expect("built-in vehicle data"))
    }

    /// Vehicle data by session reference: empty gives the built-in VIRM-like coach, a
    /// built-in name that vehicle, anything else a file path relative to `base`.
    pub fn load(file: &str, base: &Path) -> Result<VehicleData, VehicleError> {
        let name = if file.is_empty() { "virm" } else { file };
        if let Some(d) = VehicleData::builtin(name) {
            return Ok(d);
        }
        let path = crate::fsutil::resolve(base, file);
        VehicleData::parse(&datafile::read(&path)?, &path.display().to_string())
    }

    /// Static wheel load of the full vehicle with the car-body mass of the file, N.
    pub fn static_wheel_load(&self) -> f64 {
        (self.car_body.mass_kg / 8.0 + self.bogie.mass_kg / 4.0 + self.wheelset.mass_kg / 2.0)
            * GRAVITY
    }
}

/// Vehicle configuration as a session names it (`vehicle.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VehicleKind {
    /// One wheelset under its frame.
    Wheelset,
    /// One bogie: two wheelsets.
    Bogie,
    /// The whole vehicle: two bogies, four wheelsets.
    Vehicle,
}

impl VehicleKind {
    /// Every configuration, in the order of the session docs.
    pub const ALL: [VehicleKind; 3] = [
        VehicleKind::Wheelset,
        VehicleKind::Bogie,
        VehicleKind::Vehicle,
    ];

    /// Name as in the session ("wheelset", "bogie", "vehicle").
    pub fn name(self) -> &'static str {
        match self {
            VehicleKind::Wheelset => "wheelset",
            VehicleKind::Bogie => "bogie",
            VehicleKind::Vehicle => "vehicle",
        }
    }
}

impl std::str::FromStr for VehicleKind {
    type Err = String;

    /// From its session name; the error lists the names.
    fn from_str(s: &str) -> Result<VehicleKind, String> {
        VehicleKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown vehicle model {s:?}: expected \"wheelset\", \"bogie\" or \"vehicle\""
                )
            })
    }
}

/// Frame of the single-wheelset configuration as a session names it (`vehicle.frame`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrameKind {
    /// The frame moves with the track centre line.
    Fixed,
    /// A mass carried by the primary suspension, free to move vertically.
    Sprung,
}

/// The vehicle configuration of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VehicleModel {
    /// One wheelset, primary suspension to a fixed frame (`sprung = false`) or to a mass that
    /// moves vertically (`sprung = true`).
    Wheelset {
        /// Whether the frame is a vertically sprung mass.
        sprung: bool,
    },
    /// One bogie (two wheelsets), secondary suspension to a fixed car body.
    Bogie,
    /// Car body, two bogies, four wheelsets.
    Vehicle,
}

impl VehicleModel {
    /// From the session's `vehicle.model` and `vehicle.frame`.
    pub fn new(model: VehicleKind, frame: FrameKind) -> VehicleModel {
        match model {
            VehicleKind::Wheelset => VehicleModel::Wheelset {
                sprung: frame == FrameKind::Sprung,
            },
            VehicleKind::Bogie => VehicleModel::Bogie,
            VehicleKind::Vehicle => VehicleModel::Vehicle,
        }
    }

    /// Name as in the session.
    pub fn name(self) -> &'static str {
        match self {
            VehicleModel::Wheelset { .. } => "wheelset",
            VehicleModel::Bogie => "bogie",
            VehicleModel::Vehicle => "vehicle",
        }
    }

    /// Longitudinal positions of the wheelsets relative to the leading one, m (0 first, then
    /// negative: behind).
    pub fn wheelset_offsets(self, d: &VehicleData) -> Vec<f64> {
        let a = 2.0 * d.bogie.semi_wheelbase_m;
        let l = 2.0 * d.car_body.semi_bogie_distance_m;
        match self {
            VehicleModel::Wheelset { .. } => vec![0.0],
            VehicleModel::Bogie => vec![0.0, -a],
            VehicleModel::Vehicle => vec![0.0, -a, -l, -l - a],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_vehicles_parse_with_their_static_loads() {
        // Manchester benchmark: about 54.5 kN (docs/parameters.md, computed); the VIRM-like
        // coach is loaded to the thesis' 89 kN (Papers D, E). Tolerance 0.1 kN.
        let m = VehicleData::builtin("manchester").unwrap();
        assert!(
            (m.static_wheel_load() - 54.5e3).abs() < 100.0,
            "{}",
            m.static_wheel_load()
        );
        let v = VehicleData::load("", Path::new(".")).unwrap();
        assert_eq!(v.name, "virm");
        assert!(
            (v.static_wheel_load() - 89e3).abs() < 100.0,
            "{}",
            v.static_wheel_load()
        );
    }

    #[test]
    fn bad_values_and_files_name_the_key() {
        let (_, text) = BUILTIN_VEHICLES[0];
        let bad = text.replacen("mass_kg = 1813.0", "mass_kg = 0.0", 1);
        let e = VehicleData::parse(&bad, "v.toml").unwrap_err().to_string();
        assert!(e.contains("wheelset.mass_kg"), "{e}");
        let typo = text.replacen("mass_kg = 1813.0", "mass = 1813.0", 1);
        assert!(VehicleData::parse(&typo, "v.toml").is_err());
        assert!(matches!(
            VehicleData::load("no/such.toml", Path::new(".")),
            Err(VehicleError::Data(DataFileError::Io { .. }))
        ));
    }
}
