//! Numerical settings of the moving-track simulation, as a session stores them
//! (`[run.numerics]`): time steps, the crossing zone, the rail tabulation, the FASTSIM grid and the normal contact model.

use crate::contact::model::ContactModel;
use serde::{Deserialize, Serialize};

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
    /// Normal contact model of the wheel-rail patches (`hertz`, `kp`, `virail`;
    /// docs/contact.md). The FE track keeps its Hertz spring.
    pub contact_model: ContactModel,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            fine_zone_m: [-1.0, 1.5],
            fine_step_us: 50.0,
            far_step_us: 200.0,
            table_step_mm: 5.0,
            fastsim_grid: 20,
            contact_model: ContactModel::default(),
        }
    }
}
