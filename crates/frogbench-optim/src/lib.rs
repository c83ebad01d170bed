//! Optimisation library: the multipoint approximation method (MAM) of the thesis (chapter 4,
//! Paper B 5.3), multi-start and weight sweeps (Paper C 5), robust evaluation (Paper E 6),
//! two-level full-factorial design of experiments (Paper D 8) and a derivative-free baseline
//! (COBYLA) behind the same interface.
//!
//! The structure follows argmin: the problem is a trait ([`Problem`]), the solver a state
//! machine ([`MamSolver`]: `init`, `next_iter`, termination) and an executor
//! ([`Optimiser::minimise`]) feeds every iteration to an [`Observer`] and keeps a complete
//! [`History`]. Evaluation failures (a derailed run) come back as [`Evaluation::failed`], never
//! as panics. Nothing here prints. See `docs/optim.md` for the method and every setting.

mod approx;
mod baseline;
mod doe;
mod error;
mod executor;
mod lsq;
mod mam;
mod moves;
mod multistart;
mod observed;
mod observer;
mod pareto;
mod plan;
mod problem;
mod rng;
mod robust;
mod settings;
mod subproblem;
pub mod testproblems;

pub use approx::{Monomial, VariableMap};
pub use baseline::{evaluations_to_accuracy, Cobyla, CobylaSettings};
pub use doe::{
    combined_response, DoeAnalysis, DoeFactor, FactorEffect, FullFactorial, Interaction,
};
pub use error::OptimError;
pub use executor::Mam;
pub use mam::{MamSolver, Step};
pub use moves::{MoveDecision, MoveReason};
pub use multistart::{multi_start, random_point, MultiStartResult};
pub use observed::{Observed, SharedObserver};
pub use observer::{
    History, IterationRecord, NoObserver, Observer, OptimResult, PointRecord, Termination,
};
pub use pareto::{
    pareto_indices, weight_sweep, BiEvaluation, BiObjectiveProblem, SweepPoint, WeightSweep,
    WeightedSum,
};
pub use problem::{
    better, check_evaluation, evaluate_batch, evaluate_checked, validate_point, validate_variables,
    DesignVariable, Evaluation, Problem,
};
pub use rng::SplitMix64;
pub use robust::{
    penalised_rsd, RobustEvaluation, RobustProblem, RobustSettings, Scenario, ScenarioProblem,
    Spread, SpreadDeviations, SpreadSum, Variance, VarianceFactor, VarianceSet,
};
pub use settings::{MamSettings, PlanKind};

/// A method that minimises a [`Problem`] from a start point, reporting each iteration to an
/// observer: implemented by [`Mam`] and by the baseline [`Cobyla`], so that both can be
/// compared side by side (and multi-started, swept) through the same calls.
pub trait Optimiser: Sync {
    /// A short name of the method ("mam", "cobyla"), stored in the history.
    fn name(&self) -> &str;

    /// Minimises `problem` from `x0` (inside the bounds). Each iteration goes to `observer`.
    fn minimise(
        &self,
        problem: &dyn Problem,
        x0: &[f64],
        observer: &mut dyn Observer,
    ) -> Result<OptimResult, OptimError>;
}
#[cfg(test)]
mod mam_tests;
#[cfg(test)]
mod robust_tests;
