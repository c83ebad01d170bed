//! Run outputs over the crossing zone (Paper B 3, 5): P1, P2, Fbl, Fsl, Ur, Usl, Dp, Mr, Shr
//! with their locations, the constraint values and series for plots, in SI.
//!
//! Sign conventions of the outputs: forces in compression, displacements downward and pad
//! compression positive; moments and shear forces as absolute values.

use super::model::TrackModel;
use super::monitor::{Peak, ZoneMonitor};
use super::settings::SimSettings;
use crate::signal::filter::lowpass_zero_phase;
use serde::Serialize;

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

/// Peak responses at one support of the crossing zone (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SleeperPeaks {
    /// Support position, m.
    pub x: f64,
    /// Largest low-frequency pad (rail-on-sleeper) force, N (low-passed as P2).
    pub fsl: f64,
    /// Largest low-frequency ballast force, N (low-passed as P2).
    pub fbl: f64,
    /// Largest unfiltered pad force, N.
    pub fsl_raw: f64,
    /// Largest unfiltered ballast force, N.
    pub fbl_raw: f64,
    /// Largest sleeper displacement (down), m.
    pub usl: f64,
    /// Largest pad compression, m.
    pub dp: f64,
}

/// Time series of a run, sampled at the output rate (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct FeSeries {
    /// Time, s.
    pub time: Vec<f64>,
    /// Position of each wheel (leading first), m: `[wheel][sample]`.
    pub wheel_x: Vec<Vec<f64>>,
    /// Wheel-rail contact force of each wheel, N.
    pub contact_force: Vec<Vec<f64>>,
    /// The same low-pass filtered at the P2 cut-off (its low-frequency part), N.
    pub contact_force_p2: Vec<Vec<f64>>,
    /// Where the rail acceleration is taken, m.
    pub rail_accel_x: f64,
    /// Vertical rail acceleration there, low-pass filtered (zero phase), m/s2 (up positive).
    pub rail_accel: Vec<f64>,
}

/// Result of one passage (SI). The thesis' elasticity objective, which normalises P1, Fbl
/// and Fsl by a reference run, is the study layer's.
#[derive(Debug, Clone, PartialEq)]
pub struct FeRunResult {
    /// P1: peak wheel-rail force of any wheel in the crossing zone, N.
    pub p1: f64,
    /// Wheel position at P1, m.
    pub p1_x: f64,
    /// Wheel (0 = leading) at P1.
    pub p1_wheel: usize,
    /// Time of P1, s.
    pub p1_time: f64,
    /// P2: peak of the low-pass filtered wheel-rail force in the crossing zone, N.
    pub p2: f64,
    /// Wheel position at P2, m.
    pub p2_x: f64,
    /// Fbl: largest low-frequency ballast force under the crossing, N (the ballast force
    /// low-passed like P2: Paper B 6.1 counts Fbl and Fsl among the low-frequency forces).
    pub fbl: f64,
    /// Its support position, m.
    pub fbl_x: f64,
    /// Fsl: largest low-frequency force on a sleeper (pad force, low-passed like P2) under the
    /// crossing, N.
    pub fsl: f64,
    /// Its support position, m.
    pub fsl_x: f64,
    /// Largest unfiltered ballast force under the crossing, N.
    pub fbl_raw: f64,
    /// Largest unfiltered pad force under the crossing, N.
    pub fsl_raw: f64,
    /// Largest rail deflection in the crossing zone, m.
    pub ur: f64,
    /// Where, m.
    pub ur_x: f64,
    /// Largest sleeper displacement under the crossing, m.
    pub usl: f64,
    /// Where, m.
    pub usl_x: f64,
    /// Largest pad compression under the crossing, m.
    pub dp: f64,
    /// Where, m.
    pub dp_x: f64,
    /// Largest absolute rail bending moment in the crossing zone, N m.
    pub mr: f64,
    /// Where, m.
    pub mr_x: f64,
    /// Largest absolute rail shear force in the crossing zone, N.
    pub shr: f64,
    /// Where (element midpoint), m.
    pub shr_x: f64,
    /// Peak positive (up) filtered rail acceleration at the chosen point, m/s2.
    pub rail_accel_max: f64,
    /// Peak negative filtered rail acceleration there, m/s2.
    pub rail_accel_min: f64,
    /// Total time any wheel was out of contact inside the crossing zone, s.
    pub contact_loss: f64,
    /// Static wheel loads, N.
    pub static_wheel_loads: Vec<f64>,
    /// Constraint values `g <= 1`.
    pub constraints: Constraints,
    /// Per-support peaks under the crossing.
    pub per_sleeper: Vec<SleeperPeaks>,
    /// Time step, s.
    pub time_step: f64,
    /// Number of steps.
    pub steps: usize,
    /// Most Newton iterations the contact needed in one step.
    pub max_contact_iterations: usize,
    /// Series for plots.
    pub series: FeSeries,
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
    let pick = |v: &[f64]| idx.iter().map(|&k| v[k]).collect::<Vec<f64>>();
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
    FeRunResult {
        p1: p1.get(),
        p1_x: p1.x,
        p1_wheel,
        p1_time: p1.t,
        p2: p2.get(),
        p2_x: p2.x,
        fbl: fbl.get(),
        fbl_x: fbl.x,
        fsl: fsl.get(),
        fsl_x: fsl.x,
        fbl_raw: m.fbl.get(),
        fsl_raw: m.fsl.get(),
        ur: m.ur.get(),
        ur_x: m.ur.x,
        usl: m.usl.get(),
        usl_x: m.usl.x,
        dp: m.dp.get(),
        dp_x: m.dp.x,
        mr: m.mr.get(),
        mr_x: m.mr.x,
        shr: m.shr.get(),
        shr_x: m.shr.x,
        rail_accel_max: acc.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        rail_accel_min: acc.iter().cloned().fold(f64::INFINITY, f64::min),
        contact_loss: f.loss_time,
        static_wheel_loads: f.q_static.to_vec(),
        constraints: m.constraints(&s.limits),
        per_sleeper: m.sleeper_peaks(f.model, &low),
        time_step: dt,
        steps: f.steps,
        max_contact_iterations: f.max_it,
        series: FeSeries {
            time: idx.iter().map(|&k| k as f64 * dt).collect(),
            wheel_x: (0..f.forces.len())
                .map(|i| idx.iter().map(|&k| xw(i, k)).collect())
                .collect(),
            contact_force: f.forces.iter().map(|v| pick(v)).collect(),
            contact_force_p2: p2_series.iter().map(|v| pick(v)).collect(),
            rail_accel_x: s.accel_point_x,
            rail_accel: pick(&acc),
        },
    }
}
