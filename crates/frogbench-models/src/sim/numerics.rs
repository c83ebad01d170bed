//! Numerical settings of the moving-track simulation in SI: the crossing zone, the time steps,
//! the rail tabulation, the FASTSIM grid and the normal contact model (docs/simulation.md 2).
//! A session stores them as `[run.numerics]` in microseconds and millimetres; the study layer
//! converts them.

use crate::contact::model::ContactModel;

/// Numerical settings of a passage (docs/simulation.md).
#[derive(Debug, Clone, PartialEq)]
pub struct Numerics {
    /// The crossing zone `[start, end]`, m from TP: the fine time step there, and the range of
    /// the damage indices.
    pub fine_zone: [f64; 2],
    /// Time step in the crossing zone, s (divides the output period into whole steps; the
    /// passage rounds the division).
    pub fine_step: f64,
    /// Time step elsewhere, s (as [`Numerics::fine_step`]).
    pub far_step: f64,
    /// Spacing of the tabulated rail bodies along the crossing, m.
    pub table_step: f64,
    /// FASTSIM elements per direction.
    pub fastsim_grid: usize,
    /// Normal contact model of the wheel-rail patches (docs/contact.md).
    pub contact_model: ContactModel,
}
