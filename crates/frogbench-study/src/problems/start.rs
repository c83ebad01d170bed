//! Where an optimisation's first start is: the reference design's point (as the thesis
//! starts) or the session's own design.

use super::ProblemKind;
use crate::session::Session;

/// Where the first start of an optimisation is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StartFrom {
    /// The reference design's (or unedited track's) point, as the thesis starts.
    #[default]
    Reference,
    /// The session's own design ([`ModelProblem::session_point`]); the reference point when
    /// the problem has none for the session (see [`OptimiseRequest::starts_from_design`]).
    Design,
}

/// Whether problem `kind` has a point for `session`'s own design: problems I-III when the
/// session's crossing is a parametric nose of the problem's family (not a measured crossing),
/// the grinding fit always (it starts from the design); problem IV never (it starts from the
/// unedited FE case).
pub fn has_session_point(kind: ProblemKind, session: &Session) -> bool {
    use crate::design::NoseSection;
    let parametric = !crate::run::inputs::simulates_measured(session);
    match (kind, &session.crossing.nose) {
        (ProblemKind::SemiEllipse, NoseSection::SemiEllipse { .. }) => parametric,
        (ProblemKind::Bspline | ProblemKind::Robust, NoseSection::BSpline { .. }) => parametric,
        (ProblemKind::GrindFit, _) => true,
        _ => false,
    }
}
