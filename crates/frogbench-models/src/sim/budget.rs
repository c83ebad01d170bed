//! The budget of a passage: the most output samples and time steps a run may take, checked
//! before anything is allocated, so that no session (`run.x_end_m = 1e300`,
//! `run.output_rate_hz = inf`, a speed of 1 km/h over a kilometre) asks for unbounded memory
//! or time. The default passage (45 m at 140 km/h, 5 kHz) takes 5 786 samples and some
//! 7 000 steps.

use super::integrate::Stepping;
use super::SimError;
use crate::check::show;
use crate::num::count;
use crate::units::to_us;

/// The most output samples of one passage (about 1 GB of series at the most).
pub const MAX_OUTPUT_SAMPLES: usize = 1_000_000;
/// Values kept per output sample: time, position, six wheel and rail values, six per channel
/// ([`super::series::Series`]).
pub const VALUES_PER_SAMPLE: usize = 8 + 6 * super::series::Channel::ALL.len();

/// The most time steps of one passage (hours of computing at the most).
pub const MAX_TIME_STEPS: usize = 20_000_000;

/// The stepping of a passage from `x_start` to `x_end` (m) at `speed` (m/s), sampled at
/// `output_rate` (Hz) with steps of `fine_us`/`far_us` (us) inside/outside `zone` (m): refused
/// with the figures when it would exceed [`MAX_OUTPUT_SAMPLES`] or [`MAX_TIME_STEPS`], or
/// when the passage is shorter than one output period.
pub fn stepping(
    (x_start, x_end): (f64, f64),
    speed: f64,
    output_rate: f64,
    (fine_us, far_us): (f64, f64),
    zone: (f64, f64),
) -> Result<Stepping, SimError> {
    let period = 1.0 / output_rate;
    let duration = (x_end - x_start) / speed;
    let samples = (duration / period + 1e-9).floor();
    let intervals = count(samples, MAX_OUTPUT_SAMPLES).ok_or_else(|| {
        SimError::Input(format!(
            "the passage ({} m at {} km/h, {} s) sampled at {} Hz takes {} output samples, \
             more than the budget of {MAX_OUTPUT_SAMPLES}: shorten run.x_start_m..run.x_end_m \
             or lower run.output_rate_hz",
            show(x_end - x_start),
            show(speed * 3.6),
            show(duration),
            show(output_rate),
            show(samples),
        ))
    })?;
    #[allow(clippy::cast_precision_loss)] // an estimate
    let bytes = 8.0 * (VALUES_PER_SAMPLE * (intervals + 1)) as f64;
    crate::memory::within_budget(
        "the passage's series",
        bytes,
        "run.output_rate_hz or shorten run.x_start_m..run.x_end_m",
    )
    .map_err(SimError::Input)?;
    if intervals == 0 {
        return Err(SimError::Input(format!(
            "the passage ({} m at {} km/h) lasts {} s, less than one output period ({} s): \
             lower run.speed_kmh or lengthen run.x_start_m..run.x_end_m",
            show(x_end - x_start),
            show(speed * 3.6),
            show(duration),
            show(period)
        )));
    }
    let sub = |us: f64, key: &str| {
        count((to_us(period) / us).round().max(1.0), 10_000).ok_or_else(|| {
            SimError::Input(format!(
                "{key} = {} us divides the output period ({} us) into more than 10000 steps",
                show(us),
                show(to_us(period))
            ))
        })
    };
    let fine_sub = sub(fine_us, "run.numerics.fine_step_us")?;
    let far_sub = sub(far_us, "run.numerics.far_step_us")?;
    // Steps: the part of the passage in the crossing zone at the fine step, the rest far.
    let inside = (x_end.min(zone.1) - x_start.max(zone.0)).max(0.0) / (x_end - x_start);
    #[allow(clippy::cast_precision_loss)]
    let (n, fine, far) = (intervals as f64, fine_sub as f64, far_sub as f64);
    let steps = n * (inside * fine + (1.0 - inside) * far);
    if count(steps.ceil(), MAX_TIME_STEPS).is_none() {
        return Err(SimError::Input(format!(
            "the passage takes about {} time steps, more than the budget of {MAX_TIME_STEPS}: \
             shorten run.x_start_m..run.x_end_m or raise run.numerics.fine_step_us/far_step_us",
            show(steps.ceil())
        )));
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
            (50.0, 200.0),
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
        let e = stepping((-15.0, 1e300), 38.9, 5000.0, (50.0, 200.0), (-1.0, 1.5))
            .unwrap_err()
            .to_string();
        assert!(e.contains("budget of 1000000") && e.contains("e30"), "{e}");
        let e = stepping(
            (-15.0, 30.0),
            38.9,
            f64::INFINITY,
            (50.0, 200.0),
            (-1.0, 1.5),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("inf output samples"), "{e}");
        let e = stepping((-15.0, 30.0), 1e6 / 3.6, 5000.0, (50.0, 200.0), (-1.0, 1.5))
            .unwrap_err()
            .to_string();
        assert!(e.contains("run.speed_kmh"), "{e}");
        // 40 m at 1 m/s sampled at 20 kHz with 1 us steps: 800 000 samples, 40 million steps.
        let e = stepping((-20.0, 20.0), 1.0, 2e4, (1.0, 1.0), (-5.0, 5.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("budget of 20000000"), "{e}");
    }
}
