//! Two-objective problems, the weighted sum `w1 f1 + w2 f2` as a [`Problem`], weight sweeps and
//! the compromise (Pareto, non-dominated) set (Paper C 5, Figure C-18).

use super::{multi_start, DesignVariable, Evaluation, OptimError, Optimiser, Problem, Termination};
use serde::{Deserialize, Serialize};

/// The evaluation of a two-objective problem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BiEvaluation {
    /// The two objectives (normalised, e.g. `S/S*` and `W/W*`).
    pub objectives: [f64; 2],
    /// Constraints `g_j <= 1`.
    pub constraints: Vec<f64>,
    /// Why the evaluation failed.
    pub failed: Option<String>,
}

/// A problem with two objectives.
pub trait BiObjectiveProblem: Sync {
    /// Design variables.
    fn variables(&self) -> Vec<DesignVariable>;
    /// Constraint names.
    fn constraint_names(&self) -> Vec<String>;
    /// Evaluates both objectives and the constraints.
    fn evaluate2(&self, x: &[f64]) -> BiEvaluation;
}

/// `w1 f1 + w2 f2` of a [`BiObjectiveProblem`] as a single-objective [`Problem`].
pub struct WeightedSum<'a> {
    /// The two-objective problem.
    pub inner: &'a dyn BiObjectiveProblem,
    /// The weights `[w1, w2]`.
    pub weights: [f64; 2],
}

impl Problem for WeightedSum<'_> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let e = self.inner.evaluate2(x);
        match e.failed {
            Some(r) => Evaluation::failure(r),
            None => Evaluation::ok(
                self.weights[0] * e.objectives[0] + self.weights[1] * e.objectives[1],
                e.constraints,
            ),
        }
    }
    fn name(&self) -> String {
        format!("weighted [{}, {}]", self.weights[0], self.weights[1])
    }
}

/// The optimum found for one weight pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// The weights.
    pub weights: [f64; 2],
    /// The best design of the multi-start.
    pub x: Vec<f64>,
    /// Its two objectives (one extra evaluation of the best design).
    pub objectives: [f64; 2],
    /// The weighted objective.
    pub objective: f64,
    /// Whether it is feasible.
    pub feasible: bool,
    /// Evaluations spent on this weight pair.
    pub evaluations: usize,
}

/// The result of a weight sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WeightSweep {
    /// One point per weight pair, in the order given.
    pub points: Vec<SweepPoint>,
    /// Indices of the feasible, non-dominated points (the compromise set), sorted by `f1`.
    pub pareto: Vec<usize>,
}

/// Indices of the non-dominated points among `objectives` (all minimised): a point is dominated
/// when another is no worse in every objective and better in at least one. Duplicates keep the
/// first. Sorted by the first objective.
pub fn pareto_indices(objectives: &[Vec<f64>]) -> Vec<usize> {
    let dominates = |a: &[f64], b: &[f64]| {
        a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
    };
    let mut out: Vec<usize> = (0..objectives.len())
        .filter(|&i| {
            !objectives.iter().enumerate().any(|(j, o)| {
                j != i && (dominates(o, &objectives[i]) || (j < i && o == &objectives[i]))
            })
        })
        .collect();
    out.sort_by(|&a, &b| objectives[a][0].total_cmp(&objectives[b][0]));
    out
}

/// For every weight pair, a multi-start of `optimiser` on `w1 f1 + w2 f2` (`starts` starts,
/// `first` then seeded random points; the same seed for every pair), then the Pareto set of the
/// feasible optima. A pair whose multi-start was stopped ([`Termination::Stopped`]) is the last
/// one: the sweep then has fewer points than `weights`.
pub fn weight_sweep(
    optimiser: &dyn Optimiser,
    problem: &dyn BiObjectiveProblem,
    weights: &[[f64; 2]],
    first: Option<&[f64]>,
    starts: usize,
    seed: u64,
) -> Result<WeightSweep, OptimError> {
    let mut points = Vec::with_capacity(weights.len());
    for &w in weights {
        if !(w[0] >= 0.0 && w[1] >= 0.0 && w[0] + w[1] > 0.0) {
            return Err(OptimError::InvalidSettings(format!(
                "weights {w:?} must be >= 0, not both 0"
            )));
        }
        let ws = WeightedSum {
            inner: problem,
            weights: w,
        };
        let ms = multi_start(optimiser, &ws, first, starts, seed)?;
        let stopped = ms
            .runs
            .iter()
            .any(|r| r.termination == Termination::Stopped);
        let best = ms.best_run();
        let e = problem.evaluate2(&best.best_x);
        points.push(SweepPoint {
            weights: w,
            x: best.best_x.clone(),
            objectives: e.objectives,
            objective: best.best.objective,
            feasible: best.feasible && e.failed.is_none(),
            evaluations: ms.evaluations() + 1,
        });
        // Stopped (a stop key, an interrupt): the pairs done so far make the sweep.
        if stopped {
            break;
        }
    }
    let feasible: Vec<usize> = (0..points.len()).filter(|&i| points[i].feasible).collect();
    let objs: Vec<Vec<f64>> = feasible
        .iter()
        .map(|&i| points[i].objectives.to_vec())
        .collect();
    let pareto = pareto_indices(&objs)
        .into_iter()
        .map(|k| feasible[k])
        .collect();
    Ok(WeightSweep { points, pareto })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_filter() {
        let o = vec![
            vec![1.0, 5.0],
            vec![2.0, 3.0],
            vec![2.5, 3.5], // dominated by [2, 3]
            vec![4.0, 1.0],
            vec![2.0, 3.0], // duplicate
            vec![5.0, 1.0], // dominated by [4, 1]
        ];
        assert_eq!(pareto_indices(&o), vec![0, 1, 3]);
    }
}
