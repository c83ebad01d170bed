//! The grinding plan of a session: its parametric design ([`inputs::design_crossing`]) against
//! the measured crossing it starts from ([`inputs::grind_from`]), and the fit of the design to
//! that crossing (least removal, or least missing material, meeting the geometric constraints)
//! by MAM on the design's own variables ([`crate::optim::problems::grind_fit`]).

use super::inputs::{self, MeasuredSetReport};
use crate::geometry::MeasuredCrossing;
use crate::geometry::{grinding_plan, Crossing, GeometryError, GrindPlan, GrindSettings};
use crate::optim::problems::grind_fit::{FitGoal, GrindFit};
use crate::optim::problems::{ModelProblem, ProblemError};
use crate::optim::{Mam, MamSettings, Observer, OptimResult, Optimiser};
use crate::session::{Session, SessionError};
use std::path::Path;
use std::sync::Arc;
use thiserror::Error;

/// Why a grinding plan or fit could not be made: bad input, except [`GrindError::Optimiser`].
#[derive(Debug, Error)]
pub enum GrindError {
    /// The session, its design or its measured crossing.
    #[error(transparent)]
    Session(#[from] SessionError),
    /// The plan's settings or the two crossings' ranges.
    #[error(transparent)]
    Plan(#[from] GeometryError),
    /// The fit's problem could not be set up from the session.
    #[error("{0}")]
    Problem(#[from] ProblemError),
    /// The optimiser failed (not the user's input).
    #[error("the fit's optimiser failed: {0}")]
    Optimiser(String),
}

/// The outcome of a fit: the optimiser's result, the session with the fitted design, and the
/// plans of the start and the fitted design.
#[derive(Debug, Clone)]
pub struct Fitted {
    /// What the optimiser returned.
    pub result: OptimResult,
    /// The session with the fitted design (see [`GrindFit`]'s `apply`).
    pub session: Session,
    /// The plan of the session's design.
    pub before: GrindPlan,
    /// The plan of the fitted design.
    pub after: GrindPlan,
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

/// Fits the session's design to its measured crossing (MAM with its default settings, from the
/// session's design), reporting every iteration to `observer`.
pub fn fit(
    s: &Session,
    inputs: &GrindInputs,
    settings: &GrindSettings,
    goal: FitGoal,
    observer: &mut dyn Observer,
) -> Result<Fitted, GrindError> {
    let before = inputs.plan(settings)?;
    let problem = GrindFit::new(s, Arc::new(inputs.measured.clone()), *settings, goal)?;
    let x0 = problem.reference_point();
    let result = Mam::new(MamSettings::default())
        .minimise(&problem, &x0, observer)
        .map_err(|e| GrindError::Optimiser(e.to_string()))?;
    let session = problem.apply(s, &result.best_x)?;
    let after = grinding_plan(
        &inputs::design_crossing(&session)?,
        &inputs.measured,
        settings,
    )?;
    Ok(Fitted {
        result,
        session,
        before,
        after,
    })
}
