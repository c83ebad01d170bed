//! The budget of a passage: the most output samples and time steps a run may take, checked
//! before anything is allocated, so that no input (a range ending at 1e300 m, an infinite
//! output rate, a speed of 1 km/h over a kilometre) asks for unbounded memory or time. The
//! default passage (45 m at 140 km/h, 5 kHz) takes 5 786 samples and some 7 000 steps.
//!
//! A refusal is a [`BudgetError`]: the figures, and the settings that would bring the passage
//! within the budget ([`PassageSetting`]), which the study layer names by their session keys
//! ([`BudgetError::render`]).

use super::integrate::Stepping;
use crate::check::show;
use crate::num::count;
use crate::units::to_us;
use thiserror::Error;

/// The most output samples of one passage (about 1 GB of series at the most).
pub const MAX_OUTPUT_SAMPLES: usize = 1_000_000;
/// Values kept per output sample: time, position, six wheel and rail values, six per channel
/// ([`super::series::Series`]).
pub const VALUES_PER_SAMPLE: usize = 8 + 6 * super::series::Channel::ALL.len();

/// The most time steps of one passage (hours of computing at the most).
pub const MAX_TIME_STEPS: usize = 20_000_000;

/// A setting of a passage that a budget refusal asks to change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PassageSetting {
    /// The passage's range `x_start..x_end`.
    Range,
    /// The output sampling rate.
    OutputRate,
    /// The speed.
    Speed,
    /// The time step inside the crossing zone.
    FineStep,
    /// The time step outside the crossing zone.
    FarStep,
}

impl PassageSetting {
    /// Its plain name ("the passage's range"), for messages that name no file.
    pub fn describe(self) -> &'static str {
        match self {
            PassageSetting::Range => "the passage's range",
            PassageSetting::OutputRate => "the output rate",
            PassageSetting::Speed => "the speed",
            PassageSetting::FineStep => "the fine time step",
            PassageSetting::FarStep => "the far time step",
        }
    }
}

/// Why a passage's stepping is refused before anything is allocated (SI figures).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{}", self.render(PassageSetting::describe))]
pub enum BudgetError {
    /// More output samples than [`MAX_OUTPUT_SAMPLES`].
    Samples {
        /// Length of the passage, m.
        length: f64,
        /// Speed, m/s.
        speed: f64,
        /// Duration, s.
        duration: f64,
        /// Output rate, Hz.
        output_rate: f64,
        /// Output samples it would take.
        samples: f64,
    },
    /// The series would exceed the memory budget ([`crate::memory::over_budget`]'s text).
    Memory(String),
    /// The passage is shorter than one output period.
    TooShort {
        /// Length of the passage, m.
        length: f64,
        /// Speed, m/s.
        speed: f64,
        /// Duration, s.
        duration: f64,
        /// Output period, s.
        period: f64,
    },
    /// A time step divides the output period into more than 10 000 steps.
    StepDivision {
        /// The step ([`PassageSetting::FineStep`] or [`PassageSetting::FarStep`]).
        step: PassageSetting,
        /// Its value, s.
        value: f64,
        /// Output period, s.
        period: f64,
    },
    /// More time steps than [`MAX_TIME_STEPS`].
    Steps {
        /// Time steps it would take.
        steps: f64,
    },
}

impl BudgetError {
    /// The message with each setting called by `name` (a plain name, or a session key).
    pub fn render(&self, name: impl Fn(PassageSetting) -> &'static str) -> String {
        use PassageSetting::{FarStep, FineStep, OutputRate, Range, Speed};
        let km_per_h = |v: f64| show(v * 3.6);
        match self {
            BudgetError::Samples {
                length,
                speed,
                duration,
                output_rate,
                samples,
            } => format!(
                "the passage ({} m at {} km/h, {} s) sampled at {} Hz takes {} output samples, \
                 more than the budget of {MAX_OUTPUT_SAMPLES}: shorten {} or lower {}",
                show(*length),
                km_per_h(*speed),
                show(*duration),
                show(*output_rate),
                show(*samples),
                name(Range),
                name(OutputRate),
            ),
            BudgetError::Memory(problem) => {
                format!(
                    "{problem}: lower {} or shorten {}",
                    name(OutputRate),
                    name(Range)
                )
            }
            BudgetError::TooShort {
                length,
                speed,
                duration,
                period,
            } => format!(
                "the passage ({} m at {} km/h) lasts {} s, less than one output period ({} s): \
                 lower {} or lengthen {}",
                show(*length),
                km_per_h(*speed),
                show(*duration),
                show(*period),
                name(Speed),
                name(Range),
            ),
            BudgetError::StepDivision {
                step,
                value,
                period,
            } => format!(
                "{} = {} us divides the output period ({} us) into more than 10000 steps",
                name(*step),
                show(to_us(*value)),
                show(to_us(*period))
            ),
            BudgetError::Steps { steps } => format!(
                "the passage takes about {} time steps, more than the budget of \
                 {MAX_TIME_STEPS}: shorten {} or raise {} and {}",
                show(*steps),
                name(Range),
                name(FineStep),
                name(FarStep),
            ),
        }
    }
}

/// The stepping of a passage from `x_start` to `x_end` (m) at `speed` (m/s), sampled at
/// `output_rate` (Hz) with steps of `fine_step`/`far_step` (s) inside/outside `zone` (m): refused
/// with the figures when it would exceed [`MAX_OUTPUT_SAMPLES`] or [`MAX_TIME_STEPS`], or
/// when the passage is shorter than one output period.
pub fn stepping(
    (x_start, x_end): (f64, f64),
    speed: f64,
    output_rate: f64,
    (fine_step, far_step): (f64, f64),
    zone: (f64, f64),
) -> Result<Stepping, BudgetError> {
    let period = 1.0 / output_rate;
    let length = x_end - x_start;
    let duration = length / speed;
    let samples = (duration / period + 1e-9).floor();
    let intervals = count(samples, MAX_OUTPUT_SAMPLES).ok_or(BudgetError::Samples {
        length,
        speed,
        duration,
        output_rate,
        samples,
    })?;
    #[allow(clippy::cast_precision_loss)] // an estimate
    let bytes = 8.0 * (VALUES_PER_SAMPLE * (intervals + 1)) as f64;
    if let Some(problem) = crate::memory::over_budget("the passage's series", bytes) {
        return Err(BudgetError::Memory(problem));
    }
    if intervals == 0 {
        return Err(BudgetError::TooShort {
            length,
            speed,
            duration,
            period,
        });
    }
    let sub = |value: f64, step: PassageSetting| {
        count((period / value).round().max(1.0), 10_000).ok_or(BudgetError::StepDivision {
            step,
            value,
            period,
        })
    };
    let fine_sub = sub(fine_step, PassageSetting::FineStep)?;
    let far_sub = sub(far_step, PassageSetting::FarStep)?;
    // Steps: the part of the passage in the crossing zone at the fine step, the rest far.
    let inside = (x_end.min(zone.1) - x_start.max(zone.0)).max(0.0) / (x_end - x_start);
    #[allow(clippy::cast_precision_loss)]
    let (n, fine, far) = (intervals as f64, fine_sub as f64, far_sub as f64);
    let steps = n * (inside * fine + (1.0 - inside) * far);
    if count(steps.ceil(), MAX_TIME_STEPS).is_none() {
        return Err(BudgetError::Steps {
            steps: steps.ceil(),
        });
    }
    Ok(Stepping {
        period,
        fine_sub,
        far_sub,
        zone,
        settling: true,
        intervals,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_passage_is_within_the_budget() {
        let s = stepping(
            (-15.0, 30.0),
            140.0 / 3.6,
            5000.0,
            (50e-6, 200e-6),
            (-1.0, 1.5),
        )
        .unwrap();
        assert_eq!((s.intervals, s.fine_sub, s.far_sub), (5785, 4, 1));
    }

    #[test]
    fn the_sample_cap_keeps_the_series_within_the_memory_budget() {
        // The cap on samples is the stricter limit: its series (352 MB) fit the memory budget,
        // so a session is refused by the sample count first (raise one, check the other).
        #[allow(clippy::cast_precision_loss)]
        let bytes = 8.0 * (VALUES_PER_SAMPLE * (MAX_OUTPUT_SAMPLES + 1)) as f64;
        assert!(
            crate::memory::within_budget("s", bytes, "-").is_ok(),
            "{bytes}"
        );
    }

    #[test]
    fn passages_beyond_the_budget_are_refused_with_the_figure() {
        let e = stepping((-15.0, 1e300), 38.9, 5000.0, (50e-6, 200e-6), (-1.0, 1.5))
            .unwrap_err()
            .to_string();
        assert!(e.contains("budget of 1000000") && e.contains("e30"), "{e}");
        // The plain names: the study layer renders the session keys instead.
        assert!(
            e.ends_with("shorten the passage's range or lower the output rate"),
            "{e}"
        );
        let e = stepping(
            (-15.0, 30.0),
            38.9,
            f64::INFINITY,
            (50e-6, 200e-6),
            (-1.0, 1.5),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("inf output samples"), "{e}");
        let e = stepping(
            (-15.0, 30.0),
            1e6 / 3.6,
            5000.0,
            (50e-6, 200e-6),
            (-1.0, 1.5),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("lower the speed"), "{e}");
        // 40 m at 1 m/s sampled at 20 kHz with 1 us steps: 800 000 samples, 40 million steps.
        let e = stepping((-20.0, 20.0), 1.0, 2e4, (1e-6, 1e-6), (-5.0, 5.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("budget of 20000000"), "{e}");
    }
}
