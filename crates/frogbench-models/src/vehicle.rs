//! Vehicle data (thesis 2.2; docs/simulation.md 1) in SI: wheelsets, bogie frames and the car
//! body as rigid bodies with primary and secondary suspensions (Kelvin elements). The study
//! layer reads them from the vehicle data files (`profiles/vehicles/*.toml`).
//!
//! Configurations ([`VehicleModel`]): one wheelset under the static load through its primary
//! suspension to a frame that is fixed (moves with the track centre line) or sprung (a mass
//! free to move vertically); one bogie under the static load through its secondary suspension;
//! the full vehicle (car body, two bogies, four wheelsets). The static wheel load of the
//! session is used by every configuration: as the preload of the primary (wheelset) or
//! secondary (bogie) suspension, and for the full vehicle as the car-body mass (payload)
//! `M_body = 8 Q / g - 2 M_bogie - 4 M_wheelset`.

use serde::{Deserialize, Serialize};

/// Gravitational acceleration, m/s^2.
pub const GRAVITY: f64 = 9.81;

/// A wheelset's mass and inertias.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelsetData {
    /// Mass, kg.
    pub mass: f64,
    /// Roll inertia Ixx, kg m^2.
    pub roll_inertia: f64,
    /// Yaw inertia Izz, kg m^2.
    pub yaw_inertia: f64,
    /// Spin inertia Iyy, kg m^2.
    pub spin_inertia: f64,
}

/// A bogie frame's mass, inertias and dimensions.
#[derive(Debug, Clone, PartialEq)]
pub struct BogieData {
    /// Mass, kg.
    pub mass: f64,
    /// Roll inertia Ixx, kg m^2.
    pub roll_inertia: f64,
    /// Pitch inertia Iyy, kg m^2.
    pub pitch_inertia: f64,
    /// Yaw inertia Izz, kg m^2.
    pub yaw_inertia: f64,
    /// Half the wheelbase, m.
    pub semi_wheelbase: f64,
    /// Height of the centre of gravity above the rail top, m.
    pub cog_height: f64,
}

/// The car body's mass, inertias and dimensions.
#[derive(Debug, Clone, PartialEq)]
pub struct CarBodyData {
    /// Mass, kg (replaced by the payload rule of the module docs in the full vehicle).
    pub mass: f64,
    /// Roll inertia Ixx, kg m^2.
    pub roll_inertia: f64,
    /// Pitch inertia Iyy, kg m^2.
    pub pitch_inertia: f64,
    /// Yaw inertia Izz, kg m^2.
    pub yaw_inertia: f64,
    /// Half the distance between the bogie centres, m.
    pub semi_bogie_distance: f64,
    /// Height of the centre of gravity above the rail top, m.
    pub cog_height: f64,
}

/// A suspension stage: one Kelvin element per axlebox (primary) or per side (secondary).
#[derive(Debug, Clone, PartialEq)]
pub struct SuspensionData {
    /// Stiffness `[kx, ky, kz]` (longitudinal, lateral, vertical), N/m.
    pub stiffness: [f64; 3],
    /// Damping `[cx, cy, cz]` (longitudinal, lateral, vertical), N s/m.
    pub damping: [f64; 3],
    /// Lateral distance of the elements from the track centre line, m.
    pub semi_spacing: f64,
    /// Height of the elements above the rail top, m (secondary only; the primary sits at the
    /// axle).
    pub height: Option<f64>,
}

/// A vehicle's bodies and suspensions.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleData {
    /// Short name.
    pub name: String,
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
    /// Static wheel load of the full vehicle with the car-body mass of the data, N.
    pub fn static_wheel_load(&self) -> f64 {
        (self.car_body.mass / 8.0 + self.bogie.mass / 4.0 + self.wheelset.mass / 2.0) * GRAVITY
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
        let a = 2.0 * d.bogie.semi_wheelbase;
        let l = 2.0 * d.car_body.semi_bogie_distance;
        match self {
            VehicleModel::Wheelset { .. } => vec![0.0],
            VehicleModel::Bogie => vec![0.0, -a],
            VehicleModel::Vehicle => vec![0.0, -a, -l, -l - a],
        }
    }
}
