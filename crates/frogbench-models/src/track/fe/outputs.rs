//! Run outputs over the crossing zone (Paper B 3, 5): P1, P2, Fbl, Fsl, Ur, Usl, Dp, Mr, Shr
//! with their locations, the objective and the constraint values, and series for plots.
//!
//! Sign conventions of the outputs: forces in compression, displacements downward and pad
//! compression positive; moments and shear forces as absolute values.

use super::model::TrackModel;
use super::monitor::{Peak, ZoneMonitor};
use super::settings::SimSettings;
use crate::signal::filter::lowpass_zero_phase;
use crate::units::{to_kn, to_knm, to_mm};
use serde::{Deserialize, Serialize};

/// Limits of the track responses for the constraints `g = value / limit <= 1` (Paper B
/// Table B-5; the table's values are not printed in the thesis: the data file states its
/// choices). SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Rail deflection, m.
    pub ur: f64,
    /// Sleeper displacement, m.
    pub usl: f64,
    /// Rail-pad compression, m.
    pub dp: f64,
    /// Rail bending moment, N m.
    pub mr: f64,
    /// Rail shear force, N.
    pub shr: f64,
}

/// Weights of the elasticity objective `w_p1 P1/P1* + w_fbl Fbl/Fbl* + w_fsl Fsl/Fsl*`.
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

/// The reference run's forces that normalise the objective (computed by the same model).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceForces {
    /// P1*, kN.
    pub p1_kn: f64,
    /// Fbl*, kN.
    pub fbl_kn: f64,
    /// Fsl*, kN.
    pub fsl_kn: f64,
}

/// Constraint values `g = response / limit` (feasible when <= 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Constraints {
    /// Ur / limit.
    pub ur: f64,
    /// Usl / limit.
    pub usl: f64,
    /// Dp / limit.
    pub dp: f64,
    /// Mr / limit.
    pub mr: f64,
    /// Shr / limit.
    pub shr: f64,
}

/// Peak responses at one support of the crossing zone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SleeperPeaks {
    /// Support position, m.
    pub x_m: f64,
    /// Largest low-frequency pad (rail-on-sleeper) force, kN (low-passed as P2).
    pub fsl_kn: f64,
    /// Largest low-frequency ballast force, kN (low-passed as P2).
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

/// Time series of a run, sampled at the output rate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeSeries {
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Position of each wheel (leading first), m: `[wheel][sample]`.
    pub wheel_x_m: Vec<Vec<f64>>,
    /// Wheel-rail contact force of each wheel, kN.
    pub contact_force_kn: Vec<Vec<f64>>,
    /// The same low-pass filtered at the P2 cut-off (its low-frequency part), kN.
    pub contact_force_p2_kn: Vec<Vec<f64>>,
    /// Where the rail acceleration is taken, m.
    pub rail_accel_x_m: f64,
    /// Vertical rail acceleration there, low-pass filtered (zero phase), m/s2 (up positive).
    pub rail_accel_m_per_s2: Vec<f64>,
}

/// Result of one passage.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeRunResult {
    /// P1: peak wheel-rail force of any wheel in the crossing zone, kN.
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
    /// Fbl: largest low-frequency ballast force under the crossing, kN (the ballast force
    /// low-passed like P2: Paper B 6.1 counts Fbl and Fsl among the low-frequency forces).
    pub fbl_kn: f64,
    /// Its support position, m.
    pub fbl_x_m: f64,
    /// Fsl: largest low-frequency force on a sleeper (pad force, low-passed like P2) under the
    /// crossing, kN.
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
    /// Peak positive (up) filtered rail acceleration at the chosen point, m/s2.
    pub rail_accel_max_m_per_s2: f64,
    /// Peak negative filtered rail acceleration there, m/s2.
    pub rail_accel_min_m_per_s2: f64,
    /// Total time any wheel was out of contact inside the crossing zone, s.
    pub contact_loss_s: f64,
    /// Static wheel loads, kN.
    pub static_wheel_loads_kn: Vec<f64>,
    /// The objective normalised by `reference` (None without a reference).
    pub objective: Option<f64>,
    /// The forces that normalised it.
    pub reference: Option<ReferenceForces>,
    /// Constraint values `g <= 1`.
    pub constraints: Constraints,
    /// Per-support peaks under the crossing.
    pub per_sleeper: Vec<SleeperPeaks>,
    /// Time step, s.
    pub time_step_s: f64,
    /// Number of steps.
    pub steps: usize,
    /// Most Newton iterations the contact needed in one step.
    pub max_contact_iterations: usize,
    /// Series for plots.
    pub series: FeSeries,
}

impl FeRunResult {
    /// This run's forces, to normalise later runs.
    pub fn reference_forces(&self) -> ReferenceForces {
        ReferenceForces {
            p1_kn: self.p1_kn,
            fbl_kn: self.fbl_kn,
            fsl_kn: self.fsl_kn,
        }
    }

    /// The objective `w_p1 P1/P1* + w_fbl Fbl/Fbl* + w_fsl Fsl/Fsl*` against `reference`.
    pub fn objective_against(&self, reference: &ReferenceForces, w: &ObjectiveWeights) -> f64 {
        w.p1 * self.p1_kn / reference.p1_kn
            + w.fbl * self.fbl_kn / reference.fbl_kn
            + w.fsl * self.fsl_kn / reference.fsl_kn
    }
}

/// What the passage hands to [`finish`].
pub(crate) struct FinishInput<'a> {
    pub(crate) settings: &'a SimSettings,
    pub(crate) model: &'a TrackModel,
    pub(crate) x0: &'a [f64],
    pub(crate) forces: &'a [Vec<f64>],
    pub(crate) accel: &'a [f64],
    pub(crate) monitor: &'a ZoneMonitor,
    pub(crate) q_static: &'a [f64],
    pub(crate) steps: usize,
    pub(crate) max_it: usize,
    pub(crate) loss_time: f64,
}

/// The FE outputs' low-pass: 4th-order zero-phase Butterworth at `fc` (Hz) for the rate `fs`
/// (Hz), the ends padded over three cut-off periods.
fn lowpass(x: &[f64], fs: f64, fc: f64) -> Vec<f64> {
    // The filter pads with at most the series' length anyway.
    lowpass_zero_phase(x, fs, fc, 4, crate::num::ceil_index(3.0 * fs / fc, x.len()))
}

/// Filters, picks the peaks inside the crossing zone and assembles the result.
pub(crate) fn finish(f: FinishInput<'_>) -> FeRunResult {
    let s = f.settings;
    let dt = s.time_step;
    let fs = 1.0 / dt;
    let (za, zb) = f.model.output_zone();
    let xw = |i: usize, k: usize| f.x0[i] + s.speed * k as f64 * dt;
    let (mut p1, mut p2) = (Peak::new(), Peak::new());
    let mut p1_wheel = 0;
    let p2_series: Vec<Vec<f64>> = f
        .forces
        .iter()
        .map(|fw| lowpass(fw, fs, s.p2_cutoff))
        .collect();
    for (i, fw) in f.forces.iter().enumerate() {
        for (k, &v) in fw.iter().enumerate() {
            let x = xw(i, k);
            if x >= za && x <= zb {
                if v > p1.value {
                    p1_wheel = i;
                }
                p1.offer(v, x, k as f64 * dt);
                p2.offer(p2_series[i][k], x, k as f64 * dt);
            }
        }
    }
    let acc = lowpass(f.accel, fs, s.accel_cutoff);
    // A stride beyond the run keeps only the first sample, as any larger one would.
    let stride = crate::num::round_index(fs / s.output_rate, f.steps.max(1)).max(1);
    let idx: Vec<usize> = (0..=f.steps).step_by(stride).collect();
    let pick = |v: &[f64], scale: f64| idx.iter().map(|&k| v[k] * scale).collect::<Vec<f64>>();
    let m = f.monitor;
    // Low-frequency pad and ballast forces per support (Fsl, Fbl).
    let sx = m.support_x(f.model);
    let (mut fsl, mut fbl) = (Peak::new(), Peak::new());
    let low: Vec<[f64; 2]> = m
        .forces
        .iter()
        .zip(&sx)
        .map(|(pair, &x)| {
            let peak = |v: &[f64]| {
                lowpass(v, fs, s.p2_cutoff).into_iter().enumerate().fold(
                    Peak::new(),
                    |mut p, (k, y)| {
                        p.offer(y, x, (k + 1) as f64 * dt);
                        p
                    },
                )
            };
            let (a, b) = (peak(&pair[0]), peak(&pair[1]));
            if a.value > fsl.value {
                fsl = a;
            }
            if b.value > fbl.value {
                fbl = b;
            }
            [a.get(), b.get()]
        })
        .collect();
    let mut r = FeRunResult {
        p1_kn: to_kn(p1.get()),
        p1_x_m: p1.x,
        p1_wheel,
        p1_time_s: p1.t,
        p2_kn: to_kn(p2.get()),
        p2_x_m: p2.x,
        fbl_kn: to_kn(fbl.get()),
        fbl_x_m: fbl.x,
        fsl_kn: to_kn(fsl.get()),
        fsl_x_m: fsl.x,
        fbl_raw_kn: to_kn(m.fbl.get()),
        fsl_raw_kn: to_kn(m.fsl.get()),
        ur_mm: to_mm(m.ur.get()),
        ur_x_m: m.ur.x,
        usl_mm: to_mm(m.usl.get()),
        usl_x_m: m.usl.x,
        dp_mm: to_mm(m.dp.get()),
        dp_x_m: m.dp.x,
        mr_knm: to_knm(m.mr.get()),
        mr_x_m: m.mr.x,
        shr_kn: to_kn(m.shr.get()),
        shr_x_m: m.shr.x,
        rail_accel_max_m_per_s2: acc.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        rail_accel_min_m_per_s2: acc.iter().cloned().fold(f64::INFINITY, f64::min),
        contact_loss_s: f.loss_time,
        static_wheel_loads_kn: f.q_static.iter().map(|&q| to_kn(q)).collect(),
        objective: None,
        reference: s.reference,
        constraints: m.constraints(&s.limits),
        per_sleeper: m.sleeper_peaks(f.model, &low),
        time_step_s: dt,
        steps: f.steps,
        max_contact_iterations: f.max_it,
        series: FeSeries {
            time_s: idx.iter().map(|&k| k as f64 * dt).collect(),
            wheel_x_m: (0..f.forces.len())
                .map(|i| idx.iter().map(|&k| xw(i, k)).collect())
                .collect(),
            contact_force_kn: f.forces.iter().map(|v| pick(v, 1e-3)).collect(),
            contact_force_p2_kn: p2_series.iter().map(|v| pick(v, 1e-3)).collect(),
            rail_accel_x_m: s.accel_point_x,
            rail_accel_m_per_s2: pick(&acc, 1.0),
        },
    };
    r.objective = s.reference.map(|rf| r.objective_against(&rf, &s.weights));
    r
}
