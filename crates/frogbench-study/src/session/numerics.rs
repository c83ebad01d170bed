//! Numerical settings of the moving-track simulation as a session stores them
//! (`[run.numerics]`): time steps, the crossing zone, the rail tabulation, the FASTSIM grid and
//! the normal contact model, in the units their keys name; [`NumericsSettings::to_si`] gives
//! the models' [`Numerics`].

use crate::contact::model::ContactModel;
use crate::sim::Numerics;
use frogbench_models::units::{from_mm, from_us};
use serde::{Deserialize, Serialize};

/// Numerical settings of the moving-track simulation (docs/simulation.md), `[run.numerics]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NumericsSettings {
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

impl NumericsSettings {
    /// The settings in SI.
    pub fn to_si(&self) -> Numerics {
        Numerics {
            fine_zone: self.fine_zone_m,
            fine_step: from_us(self.fine_step_us),
            far_step: from_us(self.far_step_us),
            table_step: from_mm(self.table_step_mm),
            fastsim_grid: self.fastsim_grid,
            contact_model: self.contact_model,
        }
    }
}

impl Default for NumericsSettings {
    fn default() -> Self {
        NumericsSettings {
            fine_zone_m: [-1.0, 1.5],
            fine_step_us: 50.0,
            far_step_us: 200.0,
            table_step_mm: 5.0,
            fastsim_grid: 20,
            contact_model: ContactModel::default(),
        }
    }
}
