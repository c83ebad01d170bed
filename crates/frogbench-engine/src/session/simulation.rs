//! The checks of a session's simulation settings: the objective weights, the impact zone and
//! the numerics.

use super::{Session, SessionError};
use crate::check;

impl Session {
    /// Checks the objective and the numerics, naming the key.
    pub(super) fn validate_simulation(&self, origin: &str) -> Result<(), SessionError> {
        let bad = |key: &str, why: String| SessionError::Invalid {
            line: 0,
            path: origin.to_string(),
            key: key.to_string(),
            why,
        };
        let r = &self.run;
        let w = r.objective_weights;
        if !(w.iter().all(|v| v.is_finite() && *v >= 0.0) && w[0] + w[1] > 0.0) {
            return Err(bad(
                "run.objective_weights",
                format!("expected two numbers >= 0, not both 0, found {w:?}"),
            ));
        }
        let z = r.impact_zone_mm;
        if !(z[0].is_finite() && z[1].is_finite() && z[0] > 0.0 && z[1] > z[0]) {
            return Err(bad(
                "run.impact_zone_mm",
                format!("expected [from, to] with 0 < from < to, found {z:?}"),
            ));
        }
        let n = &r.numerics;
        let f = n.fine_zone_m;
        if !(f[0].is_finite() && f[1].is_finite() && f[1] > f[0]) {
            return Err(bad(
                "run.numerics.fine_zone_m",
                format!("expected [from, to] with from < to, found {f:?}"),
            ));
        }
        let period_us = 1e6 / r.output_rate_hz;
        for (key, h) in [
            ("run.numerics.fine_step_us", n.fine_step_us),
            ("run.numerics.far_step_us", n.far_step_us),
        ] {
            let k = period_us / h;
            if !(h.is_finite() && h > 0.0 && (k - k.round()).abs() < 1e-6 && k.round() <= 1e4) {
                return Err(bad(
                    key,
                    format!(
                        "must divide the output period ({period_us} us) into at most 10000 steps, found {h}"
                    ),
                ));
            }
        }
        let range = |e: check::RangeError| bad(&e.key, e.why());
        check::in_range("run.numerics.table_step_mm", n.table_step_mm, 0.5, 50.0).map_err(range)?;
        let grid = n.fastsim_grid as f64;
        check::in_range("run.numerics.fastsim_grid", grid, 4.0, 100.0).map_err(range)?;
        Ok(())
    }
}
