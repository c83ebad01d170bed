//! Observers (a callback per iteration, for live views) and the complete history of a run
//! (serde: a session stores it as TOML, a workbench replays it).

use super::{
    DesignVariable, Evaluation, MamSettings, Monomial, MoveDecision, MoveReason, OptimError,
};
use serde::{Deserialize, Serialize};

/// One evaluated point as stored in the history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointRecord {
    /// The design.
    pub x: Vec<f64>,
    /// The objective (absent for a failed evaluation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<f64>,
    /// The constraint values (empty for a failed evaluation).
    #[serde(default)]
    pub constraints: Vec<f64>,
    /// Why the evaluation failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failed: Option<String>,
}

impl PointRecord {
    /// The record of `x` evaluated as `e`.
    pub fn new(x: &[f64], e: &Evaluation) -> Self {
        Self {
            x: x.to_vec(),
            objective: (!e.is_failed()).then_some(e.objective),
            constraints: if e.is_failed() {
                Vec::new()
            } else {
                e.constraints.clone()
            },
            failed: e.failed.clone(),
        }
    }

    /// Back to an [`Evaluation`].
    pub fn evaluation(&self) -> Evaluation {
        match &self.failed {
            Some(r) => Evaluation::failure(r.clone()),
            None => Evaluation::ok(self.objective.unwrap_or(f64::NAN), self.constraints.clone()),
        }
    }
}

/// Everything that happened in one iteration: what an observer sees and the history keeps.
/// A baseline method without sub-regions leaves those fields empty.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct IterationRecord {
    /// Iteration number, from 0.
    pub iteration: usize,
    /// Evaluations so far, including this iteration's.
    pub evaluations: usize,
    /// Side of the sub-region as a fraction of the ranges.
    pub size: f64,
    /// Lower corner of the sub-region (the move limits A_i).
    pub lower: Vec<f64>,
    /// Upper corner of the sub-region (the move limits B_i).
    pub upper: Vec<f64>,
    /// The current point the sub-region was built around.
    pub centre: Vec<f64>,
    /// Points evaluated in this iteration (plan of experiments, then the candidate).
    pub points: Vec<PointRecord>,
    /// Number of points the approximations were fitted to (new and earlier ones).
    pub fit_points: usize,
    /// The approximations: objective first, then each constraint.
    pub approximations: Vec<Monomial>,
    /// Objective predicted by the approximation at the candidate.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predicted_objective: Option<f64>,
    /// Constraints predicted at the candidate.
    pub predicted_constraints: Vec<f64>,
    /// Relative error of the objective's approximation at the candidate.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub objective_error: Option<f64>,
    /// Relative error of each constraint's approximation (0 for unchecked, far-inactive ones).
    pub constraint_errors: Vec<f64>,
    /// The approximations were adequate.
    pub good: bool,
    /// Active move limits, as `name+` (upper) or `name-` (lower).
    pub active_move_limits: Vec<String>,
    /// The approximate constraints could not be met in the sub-region (least violation taken).
    pub relaxed: bool,
    /// Move-limit decision.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub decision: Option<MoveDecision>,
    /// The rule behind the decision.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<MoveReason>,
    /// Best design so far.
    pub best_x: Vec<f64>,
    /// Its objective.
    pub best_objective: f64,
    /// Its largest constraint violation `max(g_j - 1, 0)`.
    pub best_violation: f64,
    /// Whether it is feasible.
    pub best_feasible: bool,
    /// Wall time spent in the optimiser itself (fits, sub-problem, bookkeeping), seconds.
    pub optimiser_seconds: f64,
    /// Wall time spent in evaluations, seconds.
    pub evaluation_seconds: f64,
}

/// Why a run stopped.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// The published rule: good approximations, no move limit active, small sub-region.
    Converged,
    /// The sub-region shrank below `min_size`.
    MinimumSize,
    /// The evaluation cap was reached.
    EvaluationCap,
    /// The iteration cap was reached.
    IterationCap,
    /// The baseline method's own status.
    Baseline(String),
    /// The observer asked to stop ([`Observer::stop_requested`]).
    Stopped,
}

/// The complete record of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct History {
    /// Method name ("mam", "cobyla").
    pub method: String,
    /// Problem name.
    pub problem: String,
    /// The design variables.
    pub variables: Vec<DesignVariable>,
    /// The constraint names.
    pub constraint_names: Vec<String>,
    /// MAM's settings (absent for other methods).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub settings: Option<MamSettings>,
    /// Every iteration, in order.
    pub iterations: Vec<IterationRecord>,
    /// Why the run stopped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub termination: Option<Termination>,
}

impl History {
    /// All evaluated points in evaluation order.
    pub fn points(&self) -> impl Iterator<Item = &PointRecord> {
        self.iterations.iter().flat_map(|r| r.points.iter())
    }

    /// The history as TOML text.
    pub fn to_toml(&self) -> Result<String, OptimError> {
        toml::to_string(self).map_err(|e| OptimError::Serialization(e.to_string()))
    }

    /// A history from TOML text.
    pub fn from_toml(text: &str) -> Result<Self, OptimError> {
        toml::from_str(text).map_err(|e| OptimError::Serialization(e.to_string()))
    }
}

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OptimResult {
    /// Method name.
    pub method: String,
    /// Best design found (feasible ones first, see [`crate::better`]).
    pub best_x: Vec<f64>,
    /// Its evaluation.
    pub best: Evaluation,
    /// Whether it is feasible.
    pub feasible: bool,
    /// Number of evaluations used.
    pub evaluations: usize,
    /// Number of iterations.
    pub iterations: usize,
    /// Why the run stopped.
    pub termination: Termination,
    /// The complete history.
    pub history: History,
}

/// Receives every iteration as it completes (a progress bar, a live plot).
pub trait Observer {
    /// Called once per iteration, after its move-limit decision.
    fn observe(&mut self, record: &IterationRecord);

    /// Asked after every iteration (MAM) or evaluation (the baseline): `true` ends the run
    /// with [`Termination::Stopped`], keeping the best point so far (a workbench's stop key).
    fn stop_requested(&self) -> bool {
        false
    }
}

impl<F: FnMut(&IterationRecord)> Observer for F {
    fn observe(&mut self, record: &IterationRecord) {
        self(record)
    }
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoObserver;

impl Observer for NoObserver {
    fn observe(&mut self, _record: &IterationRecord) {}
}
