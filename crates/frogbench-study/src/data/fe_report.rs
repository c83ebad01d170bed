//! The FE track's results in the FE case file's units, and the thesis' elasticity objective.
//!
//! The models give a passage ([`FeRunResult`]) and a static response ([`StaticResult`]) in
//! SI. This module is their one conversion to the units a railway engineer reads and the
//! JSON of `track simulate --json` and `track static --json` carries: forces in kN, moments
//! in kNm, displacements in mm, stiffness in MN/m (field names say so: `p1_kn`, `ur_mm`).
//!
//! The objective of problem IV (Paper B eq. 5, thesis eq. 6.1) is `w_p1 P1/P1* + w_fbl
//! Fbl/Fbl* + w_fsl Fsl/Fsl*`, normalised by a reference run of the same model
//! ([`ReferenceForces`]). Its ratios are formed of the forces in kN, as they are reported, so
//! that the objective is the reported forces' to the last bit.

use crate::track::fe::{FeRunResult, FeSeries, SleeperPeaks, StaticResult};
use crate::units::{to_kn, to_knm, to_mm, to_mn_per_m};
use frogbench_models::track::fe::Constraints;
use serde::{Deserialize, Serialize};

/// Weights of the elasticity objective `w_p1 P1/P1* + w_fbl Fbl/Fbl* + w_fsl Fsl/Fsl*`
/// (dimensionless; the FE case file's `[objective]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveWeights {
    /// Weight of P1.
    pub p1: f64,
    /// Weight of the ballast force.
    pub fbl: f64,
    /// Weight of the sleeper force.
    pub fsl: f64,
}

impl Default for ObjectiveWeights {
    /// Paper B eq. 5 / thesis eq. 6.1: 0.80, 0.15, 0.05.
    fn default() -> Self {
        ObjectiveWeights {
            p1: 0.80,
            fbl: 0.15,
            fsl: 0.05,
        }
    }
}

/// The reference run's forces that normalise the objective (computed by the same model), N;
/// a file (the CLI's reference cache) names them with their unit (`p1_n`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceForces {
    /// P1*, N.
    #[serde(rename = "p1_n")]
    pub p1: f64,
    /// Fbl*, N.
    #[serde(rename = "fbl_n")]
    pub fbl: f64,
    /// Fsl*, N.
    #[serde(rename = "fsl_n")]
    pub fsl: f64,
}

impl ReferenceForces {
    /// The forces of `run`, to normalise later runs.
    pub fn of(run: &FeRunResult) -> ReferenceForces {
        ReferenceForces {
            p1: run.p1,
            fbl: run.fbl,
            fsl: run.fsl,
        }
    }

    /// Whether every force is positive (else it cannot normalise).
    pub fn is_positive(&self) -> bool {
        self.p1 > 0.0 && self.fbl > 0.0 && self.fsl > 0.0
    }

    /// The objective `w_p1 P1/P1* + w_fbl Fbl/Fbl* + w_fsl Fsl/Fsl*` of `run` against these
    /// forces (dimensionless; the ratios of the forces in kN, as reported).
    pub fn objective(&self, run: &FeRunResult, w: &ObjectiveWeights) -> f64 {
        w.p1 * to_kn(run.p1) / to_kn(self.p1)
            + w.fbl * to_kn(run.fbl) / to_kn(self.fbl)
            + w.fsl * to_kn(run.fsl) / to_kn(self.fsl)
    }

    /// The same forces in kN, as reported.
    pub fn report(&self) -> ReferenceReport {
        ReferenceReport {
            p1_kn: to_kn(self.p1),
            fbl_kn: to_kn(self.fbl),
            fsl_kn: to_kn(self.fsl),
        }
    }
}

/// [`ReferenceForces`] in kN.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceReport {
    /// P1*, kN.
    pub p1_kn: f64,
    /// Fbl*, kN.
    pub fbl_kn: f64,
    /// Fsl*, kN.
    pub fsl_kn: f64,
}

/// [`SleeperPeaks`] in kN and mm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SleeperReport {
    /// Support position, m.
    pub x_m: f64,
    /// Largest low-frequency pad force, kN.
    pub fsl_kn: f64,
    /// Largest low-frequency ballast force, kN.
    pub fbl_kn: f64,
    /// Largest unfiltered pad force, kN.
    pub fsl_raw_kn: f64,
    /// Largest unfiltered ballast force, kN.
    pub fbl_raw_kn: f64,
    /// Largest sleeper displacement (down), mm.
    pub usl_mm: f64,
    /// Largest pad compression, mm.
    pub dp_mm: f64,
}

impl SleeperReport {
    fn of(p: &SleeperPeaks) -> SleeperReport {
        SleeperReport {
            x_m: p.x,
            fsl_kn: to_kn(p.fsl),
            fbl_kn: to_kn(p.fbl),
            fsl_raw_kn: to_kn(p.fsl_raw),
            fbl_raw_kn: to_kn(p.fbl_raw),
            usl_mm: to_mm(p.usl),
            dp_mm: to_mm(p.dp),
        }
    }
}

/// [`FeSeries`] with the forces in kN.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeriesReport {
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Position of each wheel (leading first), m: `[wheel][sample]`.
    pub wheel_x_m: Vec<Vec<f64>>,
    /// Wheel-rail contact force of each wheel, kN.
    pub contact_force_kn: Vec<Vec<f64>>,
    /// The same low-pass filtered at the P2 cut-off, kN.
    pub contact_force_p2_kn: Vec<Vec<f64>>,
    /// Where the rail acceleration is taken, m.
    pub rail_accel_x_m: f64,
    /// Vertical rail acceleration there, low-pass filtered, m/s2 (up positive).
    pub rail_accel_m_per_s2: Vec<f64>,
}

impl SeriesReport {
    fn of(s: &FeSeries) -> SeriesReport {
        let kn = |v: &Vec<Vec<f64>>| -> Vec<Vec<f64>> {
            v.iter()
                .map(|w| w.iter().map(|&f| to_kn(f)).collect())
                .collect()
        };
        SeriesReport {
            time_s: s.time.clone(),
            wheel_x_m: s.wheel_x.clone(),
            contact_force_kn: kn(&s.contact_force),
            contact_force_p2_kn: kn(&s.contact_force_p2),
            rail_accel_x_m: s.rail_accel_x,
            rail_accel_m_per_s2: s.rail_accel.clone(),
        }
    }
}

/// An FE passage ([`FeRunResult`]) in kN, kNm and mm, with its objective when it was
/// normalised by a reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeReport {
    /// P1: peak wheel-rail force in the crossing zone, kN.
    pub p1_kn: f64,
    /// Wheel position at P1, m.
    pub p1_x_m: f64,
    /// Wheel (0 = leading) at P1.
    pub p1_wheel: usize,
    /// Time of P1, s.
    pub p1_time_s: f64,
    /// P2: peak of the low-pass filtered wheel-rail force in the crossing zone, kN.
    pub p2_kn: f64,
    /// Wheel position at P2, m.
    pub p2_x_m: f64,
    /// Fbl: largest low-frequency ballast force under the crossing, kN.
    pub fbl_kn: f64,
    /// Its support position, m.
    pub fbl_x_m: f64,
    /// Fsl: largest low-frequency pad force under the crossing, kN.
    pub fsl_kn: f64,
    /// Its support position, m.
    pub fsl_x_m: f64,
    /// Largest unfiltered ballast force under the crossing, kN.
    pub fbl_raw_kn: f64,
    /// Largest unfiltered pad force under the crossing, kN.
    pub fsl_raw_kn: f64,
    /// Largest rail deflection in the crossing zone, mm.
    pub ur_mm: f64,
    /// Where, m.
    pub ur_x_m: f64,
    /// Largest sleeper displacement under the crossing, mm.
    pub usl_mm: f64,
    /// Where, m.
    pub usl_x_m: f64,
    /// Largest pad compression under the crossing, mm.
    pub dp_mm: f64,
    /// Where, m.
    pub dp_x_m: f64,
    /// Largest absolute rail bending moment in the crossing zone, kNm.
    pub mr_knm: f64,
    /// Where, m.
    pub mr_x_m: f64,
    /// Largest absolute rail shear force in the crossing zone, kN.
    pub shr_kn: f64,
    /// Where (element midpoint), m.
    pub shr_x_m: f64,
    /// Peak positive (up) filtered rail acceleration, m/s2.
    pub rail_accel_max_m_per_s2: f64,
    /// Peak negative filtered rail acceleration, m/s2.
    pub rail_accel_min_m_per_s2: f64,
    /// Total time any wheel was out of contact inside the crossing zone, s.
    pub contact_loss_s: f64,
    /// Static wheel loads, kN.
    pub static_wheel_loads_kn: Vec<f64>,
    /// The objective normalised by `reference` (None without a reference).
    pub objective: Option<f64>,
    /// The forces that normalised it, kN.
    pub reference: Option<ReferenceReport>,
    /// Constraint values `g <= 1`.
    pub constraints: Constraints,
    /// Per-support peaks under the crossing.
    pub per_sleeper: Vec<SleeperReport>,
    /// Time step, s.
    pub time_step_s: f64,
    /// Number of steps.
    pub steps: usize,
    /// Most Newton iterations the contact needed in one step.
    pub max_contact_iterations: usize,
    /// Series for plots.
    pub series: SeriesReport,
}

impl FeReport {
    /// `r` in report units, with the objective against `normalised` (the reference forces and
    /// the weights) when given.
    pub fn new(r: &FeRunResult, normalised: Option<(&ReferenceForces, &ObjectiveWeights)>) -> Self {
        FeReport {
            p1_kn: to_kn(r.p1),
            p1_x_m: r.p1_x,
            p1_wheel: r.p1_wheel,
            p1_time_s: r.p1_time,
            p2_kn: to_kn(r.p2),
            p2_x_m: r.p2_x,
            fbl_kn: to_kn(r.fbl),
            fbl_x_m: r.fbl_x,
            fsl_kn: to_kn(r.fsl),
            fsl_x_m: r.fsl_x,
            fbl_raw_kn: to_kn(r.fbl_raw),
            fsl_raw_kn: to_kn(r.fsl_raw),
            ur_mm: to_mm(r.ur),
            ur_x_m: r.ur_x,
            usl_mm: to_mm(r.usl),
            usl_x_m: r.usl_x,
            dp_mm: to_mm(r.dp),
            dp_x_m: r.dp_x,
            mr_knm: to_knm(r.mr),
            mr_x_m: r.mr_x,
            shr_kn: to_kn(r.shr),
            shr_x_m: r.shr_x,
            rail_accel_max_m_per_s2: r.rail_accel_max,
            rail_accel_min_m_per_s2: r.rail_accel_min,
            contact_loss_s: r.contact_loss,
            static_wheel_loads_kn: r.static_wheel_loads.iter().map(|&q| to_kn(q)).collect(),
            objective: normalised.map(|(rf, w)| rf.objective(r, w)),
            reference: normalised.map(|(rf, _)| rf.report()),
            constraints: r.constraints,
            per_sleeper: r.per_sleeper.iter().map(SleeperReport::of).collect(),
            time_step_s: r.time_step,
            steps: r.steps,
            max_contact_iterations: r.max_contact_iterations,
            series: SeriesReport::of(&r.series),
        }
    }
}

/// A static response ([`StaticResult`]) in kN, kNm, mm and MN/m.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticReport {
    /// The load, kN (downward).
    pub load_kn: f64,
    /// Where it acts, m.
    pub load_x_m: f64,
    /// Largest downward rail deflection, mm.
    pub max_deflection_mm: f64,
    /// Where, m.
    pub max_deflection_x_m: f64,
    /// Rail deflection under the load, mm.
    pub deflection_under_load_mm: f64,
    /// Largest absolute rail bending moment (at the nodes), kNm.
    pub max_moment_knm: f64,
    /// Where, m.
    pub max_moment_x_m: f64,
    /// Support positions, m.
    pub support_x_m: Vec<f64>,
    /// Rail-pad forces (compression positive), kN, one per support.
    pub support_forces_kn: Vec<f64>,
    /// Sum of the pad forces, kN (equals the load).
    pub support_forces_sum_kn: f64,
    /// Rail bending stiffness at the load, N m2.
    pub rail_ei_nm2: f64,
    /// Rail mass per length at the load, kg/m.
    pub rail_mass_kg_per_m: f64,
    /// Static stiffness of the support nearest the load (pad, USP and ballast in series), MN/m.
    pub support_stiffness_mn_per_m: f64,
    /// Sleeper spacing at that support, m.
    pub sleeper_spacing_m: f64,
    /// Winkler `beta = (k / 4 EI)^(1/4)` with `k = k_s / a`, 1/m.
    pub winkler_beta_per_m: f64,
    /// Winkler deflection under the load `P beta / (2 k)`, mm.
    pub winkler_deflection_mm: f64,
    /// Winkler moment under the load `P / (4 beta)`, kNm.
    pub winkler_moment_knm: f64,
    /// Rail node positions, m.
    pub x_m: Vec<f64>,
    /// Rail deflection at the nodes (downward positive), mm.
    pub deflection_mm: Vec<f64>,
    /// Rail bending moment at the nodes (sagging positive), kNm.
    pub moment_knm: Vec<f64>,
}

impl StaticReport {
    /// `r` in report units.
    pub fn new(r: &StaticResult) -> StaticReport {
        let support_forces_kn: Vec<f64> = r.support_forces.iter().map(|&f| to_kn(f)).collect();
        StaticReport {
            load_kn: to_kn(r.load),
            load_x_m: r.load_x,
            max_deflection_mm: to_mm(r.max_deflection),
            max_deflection_x_m: r.max_deflection_x,
            deflection_under_load_mm: to_mm(r.deflection_under_load),
            max_moment_knm: to_knm(r.max_moment),
            max_moment_x_m: r.max_moment_x,
            support_x_m: r.support_x.clone(),
            support_forces_sum_kn: support_forces_kn.iter().sum(),
            support_forces_kn,
            rail_ei_nm2: r.rail_ei,
            rail_mass_kg_per_m: r.rail_mass_per_length,
            support_stiffness_mn_per_m: to_mn_per_m(r.support_stiffness),
            sleeper_spacing_m: r.sleeper_spacing,
            winkler_beta_per_m: r.winkler_beta,
            winkler_deflection_mm: to_mm(r.winkler_deflection),
            winkler_moment_knm: to_knm(r.winkler_moment),
            x_m: r.x.clone(),
            deflection_mm: r.deflection.iter().map(|&d| to_mm(d)).collect(),
            moment_knm: r.moment.iter().map(|&m| to_knm(m)).collect(),
        }
    }
}
