//! The simulation settings of a session: user irregularities, numerics, and their checks.

use super::{Session, SessionError};
use crate::check;
use serde::{Deserialize, Serialize};

/// Vehicle configuration of a session (`vehicle.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VehicleKind {
    /// One wheelset under its frame.
    Wheelset,
    /// One bogie: two wheelsets.
    Bogie,
    /// The whole vehicle: two bogies, four wheelsets.
    Vehicle,
}

impl VehicleKind {
    /// Every configuration, in the order of the session docs.
    pub const ALL: [VehicleKind; 3] = [
        VehicleKind::Wheelset,
        VehicleKind::Bogie,
        VehicleKind::Vehicle,
    ];

    /// Name as in the session ("wheelset", "bogie", "vehicle").
    pub fn name(self) -> &'static str {
        match self {
            VehicleKind::Wheelset => "wheelset",
            VehicleKind::Bogie => "bogie",
            VehicleKind::Vehicle => "vehicle",
        }
    }
}

impl std::str::FromStr for VehicleKind {
    type Err = String;

    /// From its session name; the error lists the names.
    fn from_str(s: &str) -> Result<VehicleKind, String> {
        VehicleKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown vehicle model {s:?}: expected \"wheelset\", \"bogie\" or \"vehicle\""
                )
            })
    }
}

/// Frame of the single-wheelset configuration (`vehicle.frame`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrameKind {
    /// The frame moves with the track centre line.
    Fixed,
    /// A mass carried by the primary suspension, free to move vertically.
    Sprung,
}

/// Numerical settings of the moving-track simulation (docs/simulation.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// The crossing zone `[start, end]`, m from TP: small time step there, and the range of
    /// the damage indices.
    pub fine_zone_m: [f64; 2],
    /// Time step in the crossing zone, microseconds (must divide the output period).
    pub fine_step_us: f64,
    /// Time step elsewhere, microseconds (must divide the output period).
    pub far_step_us: f64,
    /// Spacing of the tabulated rail bodies along the crossing, mm.
    pub table_step_mm: f64,
    /// FASTSIM elements per direction.
    pub fastsim_grid: usize,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            fine_zone_m: [-1.0, 1.5],
            fine_step_us: 50.0,
            far_step_us: 200.0,
            table_step_mm: 10.0,
            fastsim_grid: 20,
        }
    }
}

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
