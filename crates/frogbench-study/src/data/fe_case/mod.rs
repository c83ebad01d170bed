//! TOML case files of the FE model (`profiles/tracks/*.toml`), read into the models' SI
//! types: track, and optionally vehicle, trajectory, run settings, limits and objective
//! weights. Field names carry their units; unknown fields are rejected; every error names the
//! file and the field.

use super::fe_report::ObjectiveWeights;
use crate::track::fe::{
    FeError, FeVehicle, FullVehicle, Irregularity, Kelvin, Limits, Newmark, OneWheel, SimSettings,
    TrackModel, Trajectory, TrajectoryBase, VdbwnTrajectory,
};
use crate::units::{from_kn, from_knm, from_mm};
pub use csv::{parse_mm_table, read_mm_table, PADS};
pub use error::{case_key, in_case_terms, FeCaseError};
use spec::{CaseSpec, IrregularitySpec, TrajectoryKind, TrajectorySpec, VehicleSpec};
use std::path::Path;
pub use track::check as check_track_value;
use track::{build_track, ranged};

mod csv;
mod error;
#[cfg(test)]
mod physics_tests;
mod spec;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_ranges;
mod track;

/// A loaded case: the track model and what else the file gives.
#[derive(Debug, Clone, PartialEq)]
pub struct FeCase {
    /// The track.
    pub model: TrackModel,
    /// The vehicle, if the file has `[vehicle]`.
    pub vehicle: Option<FeVehicle>,
    /// The wheel trajectory, if the file has `[trajectory]`.
    pub trajectory: Option<Trajectory>,
    /// Run settings, if the file has `[run]` (and then `[limits]`).
    pub settings: Option<SimSettings>,
    /// The elasticity objective's weights (`[objective]`; Paper B's when the file has none).
    pub weights: ObjectiveWeights,
}

/// Loads a case file; errors name the file and the field.
pub fn load_case(path: &Path) -> Result<FeCase, FeCaseError> {
    load_case_with_files(path).map(|(case, _)| case)
}

/// Loads a case file as [`load_case`] does, and names the data files its tables were read
/// from (trajectory, VDBWN), so that a caller can tell later whether any of them changed.
pub fn load_case_with_files(path: &Path) -> Result<(FeCase, Vec<std::path::PathBuf>), FeCaseError> {
    let text =
        crate::fsutil::read::read_text(path, crate::fsutil::read::DATA_FILE).map_err(|e| {
            FeCaseError::Io {
                path: path.to_path_buf(),
                message: e.to_string(),
            }
        })?;
    let files = std::cell::RefCell::new(Vec::new());
    let case = parse_case_with(&text, path, &|p: &Path, h: [&str; 2]| {
        files.borrow_mut().push(p.to_path_buf());
        read_mm_table(p, h)
    })?;
    Ok((case, files.into_inner()))
}

/// Loads only the track model of a case file.
pub fn load_model(path: &Path) -> Result<TrackModel, FeCaseError> {
    load_case(path).map(|c| c.model)
}

/// Parses case text; `path` names the file in errors and anchors relative data files.
pub fn parse_case(text: &str, path: &Path) -> Result<FeCase, FeCaseError> {
    parse_case_with(text, path, &|p: &Path, h: [&str; 2]| read_mm_table(p, h))
}

/// The reference case of Paper B (`profiles/tracks/fe_1in9_paper_b.toml` with its VDBWN and wheel trajectory tables),
/// compiled in, so that it loads from any working directory.
pub fn reference_case() -> Result<FeCase, FeCaseError> {
    const CASE: &str = include_str!("../../../../../profiles/tracks/fe_1in9_paper_b.toml");
    const VDBWN: &str = include_str!("../../../../../profiles/tracks/vdbwn_1in9_engineering.csv");
    const WHEEL: &str =
        include_str!("../../../../../profiles/tracks/wheel_1in9_bspline_kinematic.csv");
    let path = Path::new("profiles/tracks/fe_1in9_paper_b.toml");
    parse_case_with(CASE, path, &|p: &Path, h: [&str; 2]| {
        let name = p.file_name().and_then(|n| n.to_str());
        match name {
            Some("vdbwn_1in9_engineering.csv") => parse_mm_table(VDBWN, p, h),
            Some("wheel_1in9_bspline_kinematic.csv") => parse_mm_table(WHEEL, p, h),
            _ => read_mm_table(p, h),
        }
    })
}

/// Reads an `x_mm,<value>` table named by the case (the header's two names given).
type TableReader<'a> = &'a dyn Fn(&Path, [&str; 2]) -> Result<(Vec<f64>, Vec<f64>), FeCaseError>;

fn parse_case_with(text: &str, path: &Path, tables: TableReader) -> Result<FeCase, FeCaseError> {
    let de = toml::Deserializer::new(text);
    let spec: CaseSpec = serde_path_to_error::deserialize(de).map_err(|e| FeCaseError::Parse {
        path: path.to_path_buf(),
        field: e.path().to_string(),
        message: e.inner().message().to_string(),
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    build(spec, dir, tables).map_err(|e| e.in_file(path, text))
}

fn build(spec: CaseSpec, dir: &Path, tables: TableReader) -> Result<FeCase, FeCaseError> {
    let model = build_track(&spec.track)?;
    let vehicle = spec.vehicle.as_ref().map(build_vehicle).transpose()?;
    let trajectory = spec
        .trajectory
        .as_ref()
        .map(|t| build_trajectory(t, dir, tables))
        .transpose()?;
    let settings = match (&spec.run, &spec.limits) {
        (None, _) => None,
        (Some(_), None) => return Err(FeError::invalid("limits", "[run] needs [limits]").into()),
        (Some(r), Some(l)) => Some({
            ranged("run.speed_km_per_h", r.speed_km_per_h)?;
            check_limits(l)?;
            SimSettings {
                speed: r.speed_km_per_h / 3.6,
                duration: r.duration_s,
                leading_wheel_start_x: r.leading_wheel_start_x_m,
                time_step: r.time_step_s,
                newmark: Newmark {
                    beta: r.newmark_beta,
                    gamma: r.newmark_gamma,
                },
                output_rate: r.output_rate_hz,
                p2_cutoff: r.p2_cutoff_hz,
                accel_point_x: r.accel_point_x_m,
                accel_cutoff: r.accel_cutoff_hz,
                limits: Limits {
                    ur: from_mm(l.ur_mm),
                    usl: from_mm(l.usl_mm),
                    dp: from_mm(l.dp_mm),
                    mr: from_knm(l.mr_knm),
                    shr: from_kn(l.shr_kn),
                },
            }
        }),
    };
    if let Some(w) = &spec.objective {
        check_weights(w)?;
    }
    if let Some(s) = &settings {
        s.validate()?;
    }
    Ok(FeCase {
        model,
        vehicle,
        trajectory,
        settings,
        weights: spec.objective.unwrap_or_default(),
    })
}

/// The response limits of `[limits]` checked against their ranges (the range table).
fn check_limits(l: &spec::LimitsSpec) -> Result<(), FeError> {
    let values = [
        ("limits.ur_mm", l.ur_mm),
        ("limits.usl_mm", l.usl_mm),
        ("limits.dp_mm", l.dp_mm),
        ("limits.mr_knm", l.mr_knm),
        ("limits.shr_kn", l.shr_kn),
    ];
    for (key, v) in values {
        ranged(key, v)?;
    }
    Ok(())
}

/// The objective's weights: each in (0, 1] (the range table's `objective.*`).
fn check_weights(w: &ObjectiveWeights) -> Result<(), FeError> {
    for (key, v) in [
        ("objective.p1", w.p1),
        ("objective.fbl", w.fbl),
        ("objective.fsl", w.fsl),
    ] {
        ranged(key, v)?;
    }
    Ok(())
}

/// Checks the FE vehicle's values against their ranges (the range table's `vehicle.*`).
fn check_vehicle(v: &VehicleSpec) -> Result<(), FeError> {
    let values: Vec<(&str, f64)> = match v {
        VehicleSpec::Full(f) => vec![
            ("vehicle.full.car_body_mass_kg", f.car_body_mass_kg),
            (
                "vehicle.full.car_body_pitch_inertia_kg_m2",
                f.car_body_pitch_inertia_kg_m2,
            ),
            ("vehicle.full.bogie_mass_kg", f.bogie_mass_kg),
            (
                "vehicle.full.bogie_pitch_inertia_kg_m2",
                f.bogie_pitch_inertia_kg_m2,
            ),
            ("vehicle.full.wheelset_mass_kg", f.wheelset_mass_kg),
            (
                "vehicle.full.bogie_half_distance_m",
                f.bogie_half_distance_m,
            ),
            ("vehicle.full.half_wheelbase_m", f.half_wheelbase_m),
            (
                "vehicle.full.primary_stiffness_mn_per_m",
                f.primary_stiffness_mn_per_m,
            ),
            (
                "vehicle.full.primary_damping_kns_per_m",
                f.primary_damping_kns_per_m,
            ),
            (
                "vehicle.full.secondary_stiffness_mn_per_m",
                f.secondary_stiffness_mn_per_m,
            ),
            (
                "vehicle.full.secondary_damping_kns_per_m",
                f.secondary_damping_kns_per_m,
            ),
            (
                "vehicle.full.hertz_constant_n_per_m1p5",
                f.hertz_constant_n_per_m1p5,
            ),
        ],
        VehicleSpec::OneWheel(w) => vec![
            ("vehicle.one_wheel.unsprung_mass_kg", w.unsprung_mass_kg),
            ("vehicle.one_wheel.static_load_kn", w.static_load_kn),
            (
                "vehicle.one_wheel.hertz_constant_n_per_m1p5",
                w.hertz_constant_n_per_m1p5,
            ),
        ],
    };
    for (key, v) in values {
        ranged(key, v)?;
    }
    Ok(())
}

fn build_vehicle(v: &VehicleSpec) -> Result<FeVehicle, FeError> {
    check_vehicle(v)?;
    let veh = match v {
        VehicleSpec::Full(f) => FeVehicle::Full(FullVehicle {
            car_body_mass: f.car_body_mass_kg,
            car_body_pitch_inertia: f.car_body_pitch_inertia_kg_m2,
            bogie_mass: f.bogie_mass_kg,
            bogie_pitch_inertia: f.bogie_pitch_inertia_kg_m2,
            wheelset_mass: f.wheelset_mass_kg,
            bogie_half_distance: f.bogie_half_distance_m,
            half_wheelbase: f.half_wheelbase_m,
            primary: Kelvin::from_mn_per_m(
                f.primary_stiffness_mn_per_m,
                f.primary_damping_kns_per_m,
            ),
            secondary: Kelvin::from_mn_per_m(
                f.secondary_stiffness_mn_per_m,
                f.secondary_damping_kns_per_m,
            ),
            hertz_constant: f.hertz_constant_n_per_m1p5,
        }),
        VehicleSpec::OneWheel(w) => FeVehicle::OneWheel(OneWheel {
            unsprung_mass: w.unsprung_mass_kg,
            static_load: from_kn(w.static_load_kn),
            hertz_constant: w.hertz_constant_n_per_m1p5,
        }),
    };
    veh.validate()?;
    Ok(veh)
}

/// Checks irregularity `k` of the trajectory against the range table (`dip.*`, `sine.*`),
/// naming its key `trajectory.irregularities[k].dip.depth_mm`.
fn check_irregularity(k: usize, i: &IrregularitySpec) -> Result<(), FeError> {
    let values: Vec<(&str, f64)> = match *i {
        IrregularitySpec::Dip {
            centre_x_m,
            length_m,
            depth_mm,
        } => vec![
            ("dip.centre_x_m", centre_x_m),
            ("dip.length_m", length_m),
            ("dip.depth_mm", depth_mm),
        ],
        IrregularitySpec::Sine {
            start_x_m,
            end_x_m,
            wavelength_m,
            amplitude_mm,
        } => vec![
            ("sine.start_x_m", start_x_m),
            ("sine.end_x_m", end_x_m),
            ("sine.wavelength_m", wavelength_m),
            ("sine.amplitude_mm", amplitude_mm),
        ],
    };
    for (name, v) in values {
        let key = format!("trajectory.irregularities[{k}].{name}");
        match crate::ranges::find(crate::ranges::Scope::FeCase, name) {
            Some(r) => r.check_as(&key, v)?,
            None => ranged(&key, v)?,
        };
    }
    Ok(())
}

fn build_trajectory(
    t: &TrajectorySpec,
    dir: &Path,
    table: TableReader,
) -> Result<Trajectory, FeCaseError> {
    let need = |name: &str, v: Option<f64>| {
        let key = format!("trajectory.{name}");
        let v = v.ok_or_else(|| FeError::invalid(key.clone(), "required for this kind"))?;
        ranged(&key, v)
    };
    let file = || -> Result<std::path::PathBuf, FeError> {
        t.file
            .as_ref()
            .map(|f| dir.join(f))
            .ok_or_else(|| FeError::invalid("trajectory.file", "required for this kind"))
    };
    let base = match t.kind {
        TrajectoryKind::Flat => TrajectoryBase::Flat,
        TrajectoryKind::Vdbwn => {
            let (x, vdbwn) = table(&file()?, ["x_mm", "vdbwn_mm"])?;
            let transition = match (t.transition_start_x_m, t.transition_end_x_m) {
                (Some(a), Some(b)) => Some((
                    ranged("trajectory.transition_start_x_m", a)?,
                    ranged("trajectory.transition_end_x_m", b)?,
                )),
                (None, None) => None,
                _ => {
                    return Err(FeError::invalid(
                        "trajectory.transition_end_x_m",
                        "give both transition_start_x_m and transition_end_x_m, or neither",
                    )
                    .into())
                }
            };
            TrajectoryBase::Vdbwn(VdbwnTrajectory {
                x,
                vdbwn,
                wing_drop_start_x: need("wing_drop_start_x_m", t.wing_drop_start_x_m)?,
                wing_drop_slope: need("wing_drop_slope", t.wing_drop_slope)?,
                transition,
            })
        }
        TrajectoryKind::Tabulated => {
            let (x, z) = table(&file()?, ["x_mm", "z_mm"])?;
            TrajectoryBase::Tabulated { x, z }
        }
    };
    let irregularities = t
        .irregularities
        .iter()
        .enumerate()
        .map(|(k, i)| {
            check_irregularity(k, i).map(|()| match *i {
                IrregularitySpec::Dip {
                    centre_x_m,
                    length_m,
                    depth_mm,
                } => Irregularity::Dip {
                    centre_x: centre_x_m,
                    length: length_m,
                    depth: from_mm(depth_mm),
                },
                IrregularitySpec::Sine {
                    start_x_m,
                    end_x_m,
                    wavelength_m,
                    amplitude_mm,
                } => Irregularity::Sine {
                    start_x: start_x_m,
                    end_x: end_x_m,
                    wavelength: wavelength_m,
                    amplitude: from_mm(amplitude_mm),
                },
            })
        })
        .collect::<Result<Vec<_>, FeError>>()?;
    let tr = Trajectory {
        base,
        irregularities,
        smoothing_length: from_mm(ranged(
            "trajectory.smoothing_length_mm",
            t.smoothing_length_mm,
        )?),
    };
    tr.validate()?;
    Ok(tr)
}

/// One passage of the FE track ([`crate::track::fe::simulate`]), its errors naming the case
/// file's keys.
pub fn simulate(
    model: &TrackModel,
    vehicle: &FeVehicle,
    trajectory: &Trajectory,
    settings: &SimSettings,
) -> Result<crate::track::fe::FeRunResult, FeError> {
    crate::track::fe::simulate(model, vehicle, trajectory, settings).map_err(in_case_terms)
}
