//! Multi-start: the same method from several start points (seeded, reproducible), keeping the
//! best result (thesis 4.2: "the optimisation should be solved with different initial points").

use super::{
    better, validate_variables, DesignVariable, NoObserver, OptimError, OptimResult, Optimiser,
    Problem, SplitMix64, Termination,
};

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
/// uniformly in the box from a SplitMix64 seeded with `seed`. The runs go one after the other
/// (each one evaluates its plans in parallel), so the result depends only on the seed. A run
/// that ends [`Termination::Stopped`] (its observer asked) is the last one.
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
    let mut runs: Vec<OptimResult> = Vec::new();
    let mut errors = Vec::new();
    for (i, x0) in points.iter().enumerate() {
        match optimiser.minimise(problem, x0, &mut NoObserver) {
            // A run stopped by its observer (a stop key, an interrupt) ends the multi-start:
            // the remaining starts are not begun, the best so far is kept.
            Ok(r) if r.termination == Termination::Stopped => {
                runs.push(r);
                break;
            }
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
