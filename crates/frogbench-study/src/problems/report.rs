//! The evaluation of one design without optimising (`frogbench evaluate`): the session's own
//! design as a point of a problem, its objective and constraints normalised by the reference
//! as the optimiser sees them, and the indices behind them case by case.

use super::catalogue::{build, ProblemKind};
use super::elasticity::ElasticityVariant;
use super::start::has_session_point;
use super::ProblemError;
use crate::optim::{check_evaluation, DesignVariable, Evaluation};
use crate::session::Session;
use serde::Serialize;
use std::path::Path;

/// One named value behind an evaluation, with the reference design's value of the same case
/// where there is one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IndexValue {
    /// Name ("KS S", "P1", "g no derailment").
    pub name: String,
    /// Unit of `value` and `reference` ("MPa", "kN", "mm", "" for ratios).
    pub unit: String,
    /// The design's value (NaN where the index does not exist, e.g. no impact).
    pub value: f64,
    /// The reference design's value, when the index is normalised by one.
    pub reference: Option<f64>,
}

impl IndexValue {
    /// A value `name` in `unit` with an optional reference.
    pub fn new(name: &str, unit: &str, value: f64, reference: Option<f64>) -> Self {
        Self {
            name: name.into(),
            unit: unit.into(),
            value,
            reference,
        }
    }
}

/// The values behind one case of an evaluation (a passage, a variance, the FE run).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Detail {
    /// The case ("S1002 on irr_1", "h -0.5 mm, t +0.5 mm", "FE passage").
    pub case: String,
    /// Its values.
    pub values: Vec<IndexValue>,
}

/// An evaluation and the cases behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct Detailed {
    /// The evaluation, as the optimiser sees it.
    pub evaluation: Evaluation,
    /// The values behind it, case by case (empty for a failed evaluation's missing cases).
    pub details: Vec<Detail>,
}

/// The scoring of a session's design against a problem.
#[derive(Debug, Clone)]
pub struct Report {
    /// The problem (`bspline`, `elasticity-pads`...).
    pub problem: String,
    /// The design variables.
    pub variables: Vec<DesignVariable>,
    /// The session's design as a point of the problem (variable units); None when it is not
    /// one but was evaluated as it is (problem IV's sleeper edits under a coarse variant).
    pub point: Option<Vec<f64>>,
    /// The reference design's point.
    pub reference_point: Vec<f64>,
    /// The constraint names, in the order of the evaluation's constraints.
    pub constraint_names: Vec<String>,
    /// The evaluation and the cases behind it.
    pub detailed: Detailed,
}

/// Scores the design of `session` (folder `base`) against problem `kind` (`variant` for
/// problem IV, objective `weights` as in [`build`]), normalised by the reference design as the
/// optimiser does, without optimising. Errors: the session's design is not a point of the
/// problem (another nose family, a measured crossing, a point outside the variable bounds, FE
/// edits the variant cannot express), or the problem cannot be built.
pub fn evaluate_session(
    kind: ProblemKind,
    variant: ElasticityVariant,
    session: &Session,
    base: &Path,
    weights: Option<[f64; 2]>,
) -> Result<Report, ProblemError> {
    if kind == ProblemKind::GrindFit {
        return Err(ProblemError::Input(
            "--problem grind-fit: the grinding fit is scored by `frogbench grind`".into(),
        ));
    }
    if kind != ProblemKind::Elasticity && crate::run::inputs::simulates_measured(session) {
        return Err(ProblemError::Input(format!(
            "the session simulates its measured crossing (profiles.measured_crossing), which is \
             not a design of problem {kind}: name it in profiles.grind_from instead to score the \
             parametric design, or use `frogbench simulate` and `geometry --check` for the \
             measured crossing"
        )));
    }
    if kind != ProblemKind::Elasticity && !has_session_point(kind, session) {
        return Err(ProblemError::Input(format!(
            "the session's crossing is not a design of problem {kind}: crossing.nose must be {}",
            match kind {
                ProblemKind::SemiEllipse => "a semi-ellipse nose (kind = \"semi-ellipse\")",
                _ => "a B-spline nose (kind = \"bspline\")",
            }
        )));
    }
    let problem = build(kind, variant, session, base, weights)?;
    let variables = problem.variables();
    let (point, mut detailed) = problem.score(session).map_err(ProblemError::Input)?;
    let constraint_names = problem.constraint_names();
    // The same checks as the optimiser's evaluations (non-finite values, constraint count).
    detailed.evaluation = check_evaluation(detailed.evaluation, constraint_names.len());
    Ok(Report {
        problem: problem.name(),
        reference_point: problem.reference_point(),
        variables,
        point,
        constraint_names,
        detailed,
    })
}
