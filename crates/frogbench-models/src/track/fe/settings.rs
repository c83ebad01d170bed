//! Settings of a passage (SI): speed, duration, start, time step, Newmark parameters, output
//! and filter choices and the response limits of the constraints.

use super::model::{finite, positive};
use super::outputs::Limits;
use super::FeError;
use crate::check::show;

/// The most time steps of one FE passage (the duration over the time step).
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
}

impl SimSettings {
    /// Checks every value; the error names the field (`settings.time_step`, in SI like the
    /// values its reason quotes).
    pub fn validate(&self) -> Result<(), FeError> {
        positive("settings.speed", self.speed)?;
        positive("settings.duration", self.duration)?;
        finite("settings.leading_wheel_start_x", self.leading_wheel_start_x)?;
        positive("settings.time_step", self.time_step)?;
        #[allow(clippy::cast_precision_loss)] // 5e6 is exact in f64
        if self.duration / self.time_step > MAX_STEPS as f64 {
            return Err(FeError::invalid(
                "settings.time_step",
                format!("more than {MAX_STEPS} steps"),
            ));
        }
        positive("settings.newmark.beta", self.newmark.beta)?;
        if self.newmark.gamma < 0.5 || 2.0 * self.newmark.beta < self.newmark.gamma {
            return Err(FeError::invalid(
                "settings.newmark.gamma",
                "unconditional stability needs 2 beta >= gamma >= 1/2",
            ));
        }
        positive("settings.output_rate", self.output_rate)?;
        positive("settings.p2_cutoff", self.p2_cutoff)?;
        finite("settings.accel_point_x", self.accel_point_x)?;
        positive("settings.accel_cutoff", self.accel_cutoff)?;
        // A step the outputs cannot resolve: the filters need their cut-offs below the
        // Nyquist frequency of the step, the series at most one sample per step.
        let nyquist = 0.5 / self.time_step;
        for (f, v) in [
            ("the P2 cut-off", self.p2_cutoff),
            ("the rail acceleration's cut-off", self.accel_cutoff),
        ] {
            if v >= nyquist {
                return Err(FeError::invalid(
                    "settings.time_step",
                    format!(
                        "a step of {} s cannot resolve {f} of {} Hz (Nyquist {} Hz); use a \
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
                "settings.output_rate",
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
            positive(&format!("settings.limits.{f}"), v)?;
        }
        Ok(())
    }
}
