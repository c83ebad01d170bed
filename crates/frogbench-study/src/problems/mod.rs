//! The thesis' optimisation problems as ready-made [`Problem`](super::Problem)s on frogbench's
//! models (thesis chapters 4-6; Papers B 5, C 5, E 5-6):
//!
//! - I, nose shape by semi-ellipses `[a1, b1, a2, b2]` on the moving-track model (Paper C 5);
//! - II, B-spline nose `[h, t, lambda]` over two wheel profiles and three alignments (Paper E 5);
//! - III, the robust version of II (Paper E 6);
//! - IV, track elasticity on the 2-D FE track model (Paper B 5).
//!
//! Each problem is built from a session (the design, vehicle, track and run settings) and keeps
//! the reference design's results so that objectives are normalised as in the papers. Nothing
//! here prints; long runs report through the optimiser's observer ([`Observed`]).
//!
//! Also here: the two-level full factorial of Paper D 8 on the moving-track model
//! ([`doe`]) and the SVG plots of an optimisation history and of a weight sweep ([`plots`]).
//! `docs/optim.md` documents problems I-III and the CLI.

pub mod bspline;
pub mod catalogue;
pub mod definition;
pub mod doe;
pub mod elasticity;
pub mod grind_fit;
pub mod nose;
pub mod passage;
pub mod plots;
pub mod report;
pub mod robust;
pub mod semi_ellipse;
mod start;
#[cfg(test)]
mod tests;

pub use bspline::BsplineProblem;
pub use catalogue::{
    build, build_carrying, optimise, reference_key, HistoryEntry, OptimiseRequest, Optimised,
    ProblemKind, Progress, SweepRecord,
};
pub use robust::RobustBspline;
pub use semi_ellipse::SemiEllipseProblem;
pub use start::{has_session_point, StartFrom};
// The optimisation library's observed method, named here where the problems use it.
pub use crate::optim::{Observed, SharedObserver};

use crate::optim::Problem;
use crate::run::resolved::InputKey;
use crate::session::Session;
use thiserror::Error;

/// A ready-made problem on frogbench's models: a [`Problem`] that knows its reference point
/// and how to write a point back into a session.
pub trait ModelProblem: Problem + Send {
    /// The reference design's (or track's) variables: where the thesis starts.
    fn reference_point(&self) -> Vec<f64>;
    /// The weights `[w1, w2]` of the objective `w1 S/S* + w2 W/W*` this problem runs with;
    /// `None` for a problem with another objective (IV: Paper B's forces; the grinding fit:
    /// volumes).
    fn objective_weights(&self) -> Option<[f64; 2]> {
        None
    }
    /// The session's own design as [`Self::session_point`] without clamping into the bounds
    /// (for scoring it); by default the clamped point.
    fn exact_session_point(&self, session: &Session) -> Option<Vec<f64>> {
        self.session_point(session)
    }
    /// The session's own design (or track) as a point of this problem, clamped into the
    /// bounds; `None` when the session's design is not one of the problem's points (another
    /// nose family, a measured crossing, or a problem that only starts from its reference).
    fn session_point(&self, _session: &Session) -> Option<Vec<f64>> {
        None
    }
    /// Scores the session's own design (`frogbench evaluate`): its point (None when the
    /// design is not a point of the problem but can still be evaluated, as problem IV's
    /// sleeper edits under a coarse variant) and the evaluation with the values behind it.
    /// The error says why the session's design cannot be scored by this problem. By default
    /// the evaluation of [`Self::session_point`].
    fn score(&self, session: &Session) -> Result<(Option<Vec<f64>>, report::Detailed), String> {
        let x = self.exact_session_point(session).ok_or_else(|| {
            format!(
                "the session's design is not a point of problem {}: its crossing is of \
                 another nose family or measured",
                self.name()
            )
        })?;
        crate::optim::validate_point(&self.variables(), &x).map_err(|e| {
            format!(
                "the session's design is outside problem {}'s side limits: {e}",
                self.name()
            )
        })?;
        let d = self.evaluate_detailed(&x);
        Ok((Some(x), d))
    }
    /// Evaluates `x` as [`Problem::evaluate`] does, with the values behind the evaluation
    /// case by case (the passages' indices, the FE forces); by default none.
    fn evaluate_detailed(&self, x: &[f64]) -> report::Detailed {
        report::Detailed {
            evaluation: self.evaluate(x),
            details: Vec::new(),
        }
    }
    /// The session with the design variables set to `x` (so the workbench can show any
    /// iteration's design, and the CLI can save the best design).
    fn apply(&self, session: &Session, x: &[f64]) -> Result<Session, ProblemError>;
    /// The values this problem normalises by, with the content key of the session and files
    /// they were computed from ([`passage::CaseSet::inputs`]), so that the same problem can
    /// be built elsewhere without running its reference ([`build_carrying`]); `None` for a
    /// problem whose reference is no passage's (IV, the grinding fit) or cannot be carried
    /// (a reference that derailed).
    fn reference_values(&self) -> Option<(InputKey, passage::ReferenceValues)> {
        None
    }
}

/// Why a problem could not be built from a session.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProblemError {
    /// The session or a data file it names cannot be used for this problem (bad input): the
    /// message names the field and what was expected.
    #[error("{0}")]
    Input(String),
    /// The reference design could not be evaluated by the model (a modelling failure, not the
    /// user's input).
    #[error("reference design: {0}")]
    Reference(String),
}
