//! The grinding plan of a session: its parametric design ([`inputs::design_crossing`]) against
//! the measured crossing it starts from ([`inputs::grind_from`]). The fit of the design to that
//! crossing is an optimisation problem: `optim::problems::grind_fit`.

use super::inputs::{self, MeasuredSetReport};
use crate::geometry::MeasuredCrossing;
use crate::geometry::{grinding_plan, Crossing, GeometryError, GrindPlan, GrindSettings};
use crate::session::{Session, SessionError};
use std::path::Path;
use thiserror::Error;

/// Why a grinding plan could not be made; every variant is bad input.
#[derive(Debug, Error)]
pub enum GrindError {
    /// The session, its design or its measured crossing.
    #[error(transparent)]
    Session(#[from] SessionError),
    /// The plan's settings or the two crossings' ranges.
    #[error(transparent)]
    Plan(#[from] GeometryError),
}

/// The two crossings of a plan and what was read for the measured one.
#[derive(Debug, Clone)]
pub struct GrindInputs {
    /// The session's parametric design.
    pub design: Crossing,
    /// The measured crossing.
    pub measured: MeasuredCrossing,
    /// What was detected per slice set.
    pub reports: Vec<MeasuredSetReport>,
}

impl GrindInputs {
    /// The design of `s` against its measured crossing (`profiles.grind_from`, else
    /// `profiles.measured_crossing`); relative paths from `base`.
    pub fn load(s: &Session, base: &Path) -> Result<GrindInputs, GrindError> {
        let (measured, reports) = inputs::grind_from(s, base)?;
        Ok(GrindInputs {
            design: inputs::design_crossing(s)?,
            measured,
            reports,
        })
    }

    /// The plan with `settings`.
    pub fn plan(&self, settings: &GrindSettings) -> Result<GrindPlan, GrindError> {
        Ok(grinding_plan(&self.design, &self.measured, settings)?)
    }
}
