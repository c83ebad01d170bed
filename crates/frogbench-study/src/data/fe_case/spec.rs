//! The serde form of case files: every table and field, unit-suffixed, unknown fields denied.

use crate::data::fe_report::ObjectiveWeights;
use crate::track::fe::BeamTheory;
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CaseSpec {
    pub(super) track: TrackSpec,
    pub(super) vehicle: Option<VehicleSpec>,
    pub(super) trajectory: Option<TrajectorySpec>,
    pub(super) run: Option<RunSpec>,
    pub(super) limits: Option<LimitsSpec>,
    pub(super) objective: Option<ObjectiveWeights>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TrackSpec {
    pub(super) x_start_m: f64,
    pub(super) x_end_m: f64,
    #[serde(default = "default_element")]
    pub(super) element_length_m: f64,
    /// Largest element length away from the crossing, m (absent: `element_length_m` everywhere).
    #[serde(default)]
    pub(super) far_element_length_m: Option<f64>,
    #[serde(default)]
    pub(super) beam_theory: BeamTheory,
    pub(super) rail: RailSpec,
    pub(super) plain_support: SupportSpec,
    pub(super) crossing: Option<CrossingSpec>,
}

pub(super) fn default_element() -> f64 {
    0.1
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RailSpec {
    pub(super) youngs_modulus_gpa: f64,
    pub(super) shear_modulus_gpa: f64,
    pub(super) density_kg_per_m3: f64,
    pub(super) area_cm2: f64,
    pub(super) inertia_cm4: f64,
    pub(super) shear_coefficient: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SupportSpec {
    pub(super) spacing_m: f64,
    pub(super) pad_stiffness_mn_per_m: f64,
    pub(super) pad_damping_kns_per_m: f64,
    pub(super) sleeper_mass_kg: f64,
    pub(super) support_area_m2: f64,
    pub(super) ballast_modulus_mn_per_m3: f64,
    pub(super) ballast_damping_kns_per_m3: f64,
    #[serde(default)]
    pub(super) ballast_mass_kg: f64,
    #[serde(default)]
    pub(super) usp_modulus_mn_per_m3: f64,
    #[serde(default)]
    pub(super) usp_damping_kns_per_m3: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CrossingSpec {
    pub(super) first_sleeper_x_m: f64,
    pub(super) sleeper_spacing_m: f64,
    pub(super) sleepers: usize,
    pub(super) rail_area_cm2: Option<Vec<f64>>,
    pub(super) rail_inertia_cm4: Option<Vec<f64>>,
    pub(super) pad_stiffness_mn_per_m: Option<Vec<f64>>,
    pub(super) pad_damping_kns_per_m: Option<Vec<f64>>,
    pub(super) sleeper_mass_kg: Option<Vec<f64>>,
    pub(super) support_area_m2: Option<Vec<f64>>,
    pub(super) ballast_modulus_mn_per_m3: Option<Vec<f64>>,
    pub(super) ballast_damping_kns_per_m3: Option<Vec<f64>>,
    pub(super) ballast_mass_kg: Option<Vec<f64>>,
    pub(super) usp_modulus_mn_per_m3: Option<Vec<f64>>,
    pub(super) usp_damping_kns_per_m3: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub(super) enum VehicleSpec {
    Full(FullSpec),
    OneWheel(OneWheelSpec),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FullSpec {
    pub(super) car_body_mass_kg: f64,
    pub(super) car_body_pitch_inertia_kg_m2: f64,
    pub(super) bogie_mass_kg: f64,
    pub(super) bogie_pitch_inertia_kg_m2: f64,
    pub(super) wheelset_mass_kg: f64,
    pub(super) bogie_half_distance_m: f64,
    pub(super) half_wheelbase_m: f64,
    pub(super) primary_stiffness_mn_per_m: f64,
    pub(super) primary_damping_kns_per_m: f64,
    pub(super) secondary_stiffness_mn_per_m: f64,
    pub(super) secondary_damping_kns_per_m: f64,
    pub(super) hertz_constant_n_per_m1p5: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct OneWheelSpec {
    pub(super) unsprung_mass_kg: f64,
    pub(super) static_load_kn: f64,
    pub(super) hertz_constant_n_per_m1p5: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub(super) enum TrajectoryKind {
    Flat,
    Vdbwn,
    Tabulated,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TrajectorySpec {
    pub(super) kind: TrajectoryKind,
    pub(super) file: Option<String>,
    pub(super) wing_drop_start_x_m: Option<f64>,
    pub(super) wing_drop_slope: Option<f64>,
    pub(super) transition_start_x_m: Option<f64>,
    pub(super) transition_end_x_m: Option<f64>,
    /// The wheel's averaging length, mm (0 or absent: none).
    #[serde(default)]
    pub(super) smoothing_length_mm: f64,
    #[serde(default)]
    pub(super) irregularities: Vec<IrregularitySpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub(super) enum IrregularitySpec {
    Dip {
        centre_x_m: f64,
        length_m: f64,
        depth_mm: f64,
    },
    Sine {
        start_x_m: f64,
        end_x_m: f64,
        wavelength_m: f64,
        amplitude_mm: f64,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RunSpec {
    pub(super) speed_km_per_h: f64,
    pub(super) duration_s: f64,
    pub(super) leading_wheel_start_x_m: f64,
    pub(super) time_step_s: f64,
    #[serde(default = "quarter")]
    pub(super) newmark_beta: f64,
    #[serde(default = "half")]
    pub(super) newmark_gamma: f64,
    #[serde(default = "default_rate")]
    pub(super) output_rate_hz: f64,
    #[serde(default = "default_p2")]
    pub(super) p2_cutoff_hz: f64,
    pub(super) accel_point_x_m: f64,
    #[serde(default = "default_accel")]
    pub(super) accel_cutoff_hz: f64,
}

pub(super) fn quarter() -> f64 {
    0.25
}
pub(super) fn half() -> f64 {
    0.5
}
pub(super) fn default_rate() -> f64 {
    5000.0
}
pub(super) fn default_p2() -> f64 {
    100.0
}
pub(super) fn default_accel() -> f64 {
    500.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct LimitsSpec {
    pub(super) ur_mm: f64,
    pub(super) usl_mm: f64,
    pub(super) dp_mm: f64,
    pub(super) mr_knm: f64,
    pub(super) shr_kn: f64,
}
