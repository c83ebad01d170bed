//! Multi-start: the same method from several start points (seeded, reproducible), keeping the
//! best result (thesis 4.2: "the optimisation should be solved with different initial points").

use super::{
    better, validate_variables, DesignVariable, NoObserver, OptimError, OptimResult, Optimiser,
    Problem, SplitMix64, Termination,
};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// All runs of a multi-start and the index of the best (feasible first, then objective).
#[derive(Debug, Clone, PartialEq)]
pub struct MultiStartResult {
    /// The start points, in run order.
    pub starts: Vec<Vec<f64>>,
    /// One result per start (a start whose run errs, e.g. every evaluation failed, is skipped
    /// and its error kept in `errors`).
    pub runs: Vec<OptimResult>,
    /// Errors of skipped starts, with their start index.
    pub errors: Vec<(usize, OptimError)>,
    /// Index into `runs` of the best result.
    pub best: usize,
}

impl MultiStartResult {
    /// The best run.
    pub fn best_run(&self) -> &OptimResult {
        &self.runs[self.best]
    }

    /// Total evaluations over all runs.
    pub fn evaluations(&self) -> usize {
        self.runs.iter().map(|r| r.evaluations).sum()
    }
}

/// A point drawn uniformly in the box of `vars`.
pub fn random_point(vars: &[DesignVariable], rng: &mut SplitMix64) -> Vec<f64> {
    vars.iter().map(|v| rng.uniform(v.lower, v.upper)).collect()
}

/// Runs `optimiser` from `starts` start points: `first` (if given) and then points drawn
/// uniformly in the box from a SplitMix64 seeded with `seed`. The starts run in parallel on
/// rayon's pool (each also evaluates its plans in parallel); every start is independent of the
/// others and the results are kept in start order, so the result depends only on the seed, not
/// on the number of threads. Once a run ends [`Termination::Stopped`] (its observer asked: a
/// stop key, an interrupt) no further start is begun; the runs that had begun stop after their
/// current iteration and are kept.
pub fn multi_start(
    optimiser: &dyn Optimiser,
    problem: &dyn Problem,
    first: Option<&[f64]>,
    starts: usize,
    seed: u64,
) -> Result<MultiStartResult, OptimError> {
    if starts == 0 {
        return Err(OptimError::InvalidSettings(
            "multi-start needs at least one start".into(),
        ));
    }
    let vars = problem.variables();
    validate_variables(&vars)?;
    let mut rng = SplitMix64::new(seed);
    let mut points = Vec::with_capacity(starts);
    if let Some(x) = first {
        points.push(x.to_vec());
    }
    while points.len() < starts {
        points.push(random_point(&vars, &mut rng));
    }
    let stopped = AtomicBool::new(false);
    let outcomes: Vec<Option<Result<OptimResult, OptimError>>> = points
        .par_iter()
        .map(|x0| {
            if stopped.load(Ordering::Acquire) {
                return None;
            }
            let r = optimiser.minimise(problem, x0, &mut NoObserver);
            if matches!(&r, Ok(r) if r.termination == Termination::Stopped) {
                stopped.store(true, Ordering::Release);
            }
            Some(r)
        })
        .collect();
    let mut runs: Vec<OptimResult> = Vec::new();
    let mut errors = Vec::new();
    for (i, outcome) in outcomes.into_iter().enumerate() {
        let Some(outcome) = outcome else { continue };
        match outcome {
            Ok(r) => runs.push(r),
            Err(e @ OptimError::NoSuccessfulEvaluation(_)) => errors.push((i, e)),
            Err(e) => return Err(e),
        }
    }
    let best = (0..runs.len())
        .reduce(|a, b| {
            if better(&runs[b].best, &runs[a].best, 1e-6) {
                b
            } else {
                a
            }
        })
        .ok_or_else(|| OptimError::NoSuccessfulEvaluation("no start succeeded".into()))?;
    Ok(MultiStartResult {
        starts: points,
        runs,
        errors,
        best,
    })
}
