//! Settings of a passage (SI): speed, duration, start, time step, Newmark parameters, output
//! and filter choices, limits and objective weights.

use super::model::{finite, positive};
use super::outputs::{Limits, ObjectiveWeights, ReferenceForces};
use super::FeError;
use crate::check::show;

/// The most time steps of one FE passage (`run.duration_s / run.time_step_s`).
pub const MAX_STEPS: usize = 5_000_000;

/// Newmark parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    /// beta (1/4: average acceleration).
    pub beta: f64,
    /// gamma (1/2: no numerical damping).
    pub gamma: f64,
}

impl Default for Newmark {
    fn default() -> Self {
        Newmark {
            beta: 0.25,
            gamma: 0.5,
        }
    }
}

/// Settings of one passage (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct SimSettings {
    /// Train speed, m/s.
    pub speed: f64,
    /// Simulated time, s.
    pub duration: f64,
    /// Position of the leading wheel at t = 0, m.
    pub leading_wheel_start_x: f64,
    /// Time step, s.
    pub time_step: f64,
    /// Newmark parameters.
    pub newmark: Newmark,
    /// Sampling rate of the output series, Hz.
    pub output_rate: f64,
    /// Cut-off of the zero-phase low-pass giving P2, Hz.
    pub p2_cutoff: f64,
    /// Where the rail acceleration is taken, m.
    pub accel_point_x: f64,
    /// Cut-off of the zero-phase low-pass of the rail acceleration, Hz.
    pub accel_cutoff: f64,
    /// Limits for the constraints.
    pub limits: Limits,
    /// Objective weights.
    pub weights: ObjectiveWeights,
    /// Reference forces for the objective (None: no objective).
    pub reference: Option<ReferenceForces>,
}

impl SimSettings {
    /// Checks every value; the error names the FE case file's key (`run.time_step_s`).
    pub fn validate(&self) -> Result<(), FeError> {
        // Named by the FE case file's keys and units (the API's fields are SI: speed m/s).
        positive("run.speed_km_per_h", self.speed * 3.6)?;
        positive("run.duration_s", self.duration)?;
        finite("run.leading_wheel_start_x_m", self.leading_wheel_start_x)?;
        positive("run.time_step_s", self.time_step)?;
        #[allow(clippy::cast_precision_loss)] // 5e6 is exact in f64
        if self.duration / self.time_step > MAX_STEPS as f64 {
            return Err(FeError::invalid(
                "run.time_step_s",
                format!("more than {MAX_STEPS} steps"),
            ));
        }
        positive("run.newmark_beta", self.newmark.beta)?;
        if self.newmark.gamma < 0.5 || 2.0 * self.newmark.beta < self.newmark.gamma {
            return Err(FeError::invalid(
                "run.newmark_gamma",
                "unconditional stability needs 2 beta >= gamma >= 1/2",
            ));
        }
        positive("run.output_rate_hz", self.output_rate)?;
        positive("run.p2_cutoff_hz", self.p2_cutoff)?;
        finite("run.accel_point_x_m", self.accel_point_x)?;
        positive("run.accel_cutoff_hz", self.accel_cutoff)?;
        // A step the outputs cannot resolve: the filters need their cut-offs below the
        // Nyquist frequency of the step, the series at most one sample per step.
        let nyquist = 0.5 / self.time_step;
        for (f, v) in [
            ("run.p2_cutoff_hz", self.p2_cutoff),
            ("run.accel_cutoff_hz", self.accel_cutoff),
        ] {
            if v >= nyquist {
                return Err(FeError::invalid(
                    "run.time_step_s",
                    format!(
                        "a step of {} s cannot resolve {f} = {} Hz (Nyquist {} Hz); use a \
                         step below {} s",
                        show(self.time_step),
                        show(v),
                        show(nyquist),
                        show(0.5 / v)
                    ),
                ));
            }
        }
        if self.output_rate * self.time_step > 1.0 + 1e-9 {
            return Err(FeError::invalid(
                "run.output_rate_hz",
                format!(
                    "{} Hz is more than one sample per step of {} s",
                    show(self.output_rate),
                    show(self.time_step)
                ),
            ));
        }
        let l = &self.limits;
        for (f, v) in [
            ("ur", l.ur),
            ("usl", l.usl),
            ("dp", l.dp),
            ("mr", l.mr),
            ("shr", l.shr),
        ] {
            positive(&format!("limits.{f}"), v)?;
        }
        if let Some(r) = &self.reference {
            positive("reference.p1_kn", r.p1_kn)?;
            positive("reference.fbl_kn", r.fbl_kn)?;
            positive("reference.fsl_kn", r.fsl_kn)?;
        }
        Ok(())
    }
}
