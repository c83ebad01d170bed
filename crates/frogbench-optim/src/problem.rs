//! The problem interface: named design variables with bounds and units, an evaluation of the
//! objective and the constraints `g_j(x) <= 1` at a point, and batch evaluation of a plan of
//! points in parallel (rayon).

use super::OptimError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// One design variable: its name, bounds (side limits `lower <= x <= upper`) and unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignVariable {
    /// Name as shown to the user (the thesis' name where it has one: `a1`, `h`, `lambda`).
    pub name: String,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Unit of the value ("mm", "MN/m", "" for dimensionless).
    pub unit: String,
}

impl DesignVariable {
    /// A variable `lower <= name <= upper` in `unit`.
    pub fn new(name: &str, lower: f64, upper: f64, unit: &str) -> Self {
        Self {
            name: name.to_string(),
            lower,
            upper,
            unit: unit.to_string(),
        }
    }

    /// `upper - lower`.
    pub fn range(&self) -> f64 {
        self.upper - self.lower
    }
}

/// The result of evaluating a design: the objective, the constraints written `g_j <= 1`, or the
/// reason the evaluation failed (a derailed run, a non-convex section). A failed evaluation's
/// numbers are meaningless.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Evaluation {
    /// Objective value (to be minimised).
    pub objective: f64,
    /// Constraint values; the design is feasible when every `g_j <= 1`.
    pub constraints: Vec<f64>,
    /// Why the evaluation failed, if it did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failed: Option<String>,
}

impl Evaluation {
    /// A successful evaluation.
    pub fn ok(objective: f64, constraints: Vec<f64>) -> Self {
        Self {
            objective,
            constraints,
            failed: None,
        }
    }

    /// A failed evaluation with its reason.
    pub fn failure(reason: impl Into<String>) -> Self {
        Self {
            objective: f64::NAN,
            constraints: Vec::new(),
            failed: Some(reason.into()),
        }
    }

    /// True when the evaluation failed.
    pub fn is_failed(&self) -> bool {
        self.failed.is_some()
    }

    /// The largest constraint violation `max_j max(g_j - 1, 0)` (infinite for a failure).
    pub fn max_violation(&self) -> f64 {
        if self.is_failed() {
            return f64::INFINITY;
        }
        self.constraints.iter().fold(0.0_f64, |m, g| m.max(g - 1.0))
    }

    /// The sum of constraint violations `sum_j max(g_j - 1, 0)` (Paper E eq. 20).
    pub fn sum_violation(&self) -> f64 {
        if self.is_failed() {
            return f64::INFINITY;
        }
        self.constraints.iter().map(|g| (g - 1.0).max(0.0)).sum()
    }

    /// True when the evaluation succeeded and every `g_j <= 1 + tol`.
    pub fn is_feasible(&self, tol: f64) -> bool {
        !self.is_failed() && self.max_violation() <= tol
    }
}

/// True when `a` is a better design than `b`: a success beats a failure, a feasible design
/// (within `tol`) beats an infeasible one, two feasible designs compare by objective and two
/// infeasible ones by their largest violation.
pub fn better(a: &Evaluation, b: &Evaluation, tol: f64) -> bool {
    match (a.is_failed(), b.is_failed()) {
        (true, _) => false,
        (false, true) => true,
        (false, false) => match (a.is_feasible(tol), b.is_feasible(tol)) {
            (true, false) => true,
            (false, true) => false,
            (true, true) => a.objective < b.objective,
            (false, false) => a.max_violation() < b.max_violation(),
        },
    }
}

/// An optimisation problem: design variables, constraint names and an evaluation.
///
/// `Sync` because a plan of points is evaluated in parallel; a problem that runs a simulation
/// keeps per-run state local to `evaluate`.
pub trait Problem: Sync {
    /// The design variables, in the order of the coordinates of `x`.
    fn variables(&self) -> Vec<DesignVariable>;

    /// Names of the constraints, in the order of [`Evaluation::constraints`].
    fn constraint_names(&self) -> Vec<String>;

    /// Evaluates the design `x` (inside the bounds). Failures are returned, not panicked.
    fn evaluate(&self, x: &[f64]) -> Evaluation;

    /// A short name for histories.
    fn name(&self) -> String {
        "problem".to_string()
    }

    /// Evaluates a batch of points somewhere else than on this process's thread pool (a
    /// Slurm job array), results in the order of `points`; `None` (the default) evaluates
    /// them here in parallel ([`evaluate_batch`]). The results are checked as
    /// [`evaluate_checked`]'s.
    fn evaluate_elsewhere(&self, _points: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        None
    }
}

/// A boxed problem is a problem (handy for lists of problems).
impl<P: Problem + ?Sized> Problem for Box<P> {
    fn variables(&self) -> Vec<DesignVariable> {
        (**self).variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        (**self).constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        (**self).evaluate(x)
    }
    fn name(&self) -> String {
        (**self).name()
    }
    fn evaluate_elsewhere(&self, points: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        (**self).evaluate_elsewhere(points)
    }
}

/// Checks a variable list: not empty, finite bounds with `lower < upper`, distinct names.
pub fn validate_variables(vars: &[DesignVariable]) -> Result<(), OptimError> {
    if vars.is_empty() {
        return Err(OptimError::InvalidVariables("no design variables".into()));
    }
    for (i, v) in vars.iter().enumerate() {
        if !(v.lower.is_finite() && v.upper.is_finite() && v.lower < v.upper) {
            return Err(OptimError::InvalidVariables(format!(
                "{}: bounds [{}, {}] must be finite with lower < upper",
                v.name, v.lower, v.upper
            )));
        }
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(OptimError::InvalidVariables(format!(
                "name {} used twice",
                v.name
            )));
        }
    }
    Ok(())
}

/// Checks that `x` has one finite coordinate per variable, inside the bounds.
pub fn validate_point(vars: &[DesignVariable], x: &[f64]) -> Result<(), OptimError> {
    if x.len() != vars.len() {
        return Err(OptimError::DimensionMismatch {
            expected: vars.len(),
            got: x.len(),
        });
    }
    for (v, &xi) in vars.iter().zip(x) {
        if !(xi.is_finite() && xi >= v.lower && xi <= v.upper) {
            return Err(OptimError::OutOfBounds {
                name: v.name.clone(),
                value: xi,
                lower: v.lower,
                upper: v.upper,
            });
        }
    }
    Ok(())
}

/// Evaluates one point and turns every misbehaviour into a failed evaluation: a panic inside
/// `evaluate` (caught), a non-finite objective or constraint, or a wrong number of constraints.
pub fn evaluate_checked(
    problem: &(impl Problem + ?Sized),
    x: &[f64],
    n_constraints: usize,
) -> Evaluation {
    let e = match catch_unwind(AssertUnwindSafe(|| problem.evaluate(x))) {
        Ok(e) => e,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            return Evaluation::failure(format!("evaluation panicked: {msg}"));
        }
    };
    check_evaluation(e, n_constraints)
}

/// `e` as [`evaluate_checked`] returns it: a failure when it has a non-finite objective or
/// constraint value or not `n_constraints` constraints.
pub fn check_evaluation(e: Evaluation, n_constraints: usize) -> Evaluation {
    if e.is_failed() {
        return e;
    }
    if e.constraints.len() != n_constraints {
        return Evaluation::failure(format!(
            "{} constraint values returned, {} declared",
            e.constraints.len(),
            n_constraints
        ));
    }
    if !e.objective.is_finite() || e.constraints.iter().any(|g| !g.is_finite()) {
        return Evaluation::failure("non-finite objective or constraint value");
    }
    e
}

/// Evaluates a plan of points in parallel (rayon's global pool), or where the problem sends
/// them ([`Problem::evaluate_elsewhere`]); the results are in the order of `points`. Each
/// result is checked as in [`evaluate_checked`].
pub fn evaluate_batch(problem: &(impl Problem + ?Sized), points: &[Vec<f64>]) -> Vec<Evaluation> {
    let m = problem.constraint_names().len();
    if let Some(evals) = problem.evaluate_elsewhere(points) {
        if evals.len() != points.len() {
            let why = format!("{} results for {} points", evals.len(), points.len());
            return vec![Evaluation::failure(why); points.len()];
        }
        return evals.into_iter().map(|e| check_evaluation(e, m)).collect();
    }
    points
        .par_iter()
        .map(|x| evaluate_checked(problem, x, m))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Faulty;
    impl Problem for Faulty {
        fn variables(&self) -> Vec<DesignVariable> {
            vec![DesignVariable::new("x", -1.0, 1.0, "")]
        }
        fn constraint_names(&self) -> Vec<String> {
            vec!["g".into()]
        }
        fn evaluate(&self, x: &[f64]) -> Evaluation {
            if x[0] > 0.5 {
                panic!("derailed");
            }
            if x[0] < -0.5 {
                return Evaluation::failure("non-convex section");
            }
            if x[0] == 0.0 {
                return Evaluation::ok(f64::NAN, vec![0.0]);
            }
            Evaluation::ok(x[0], vec![x[0] + 1.0])
        }
    }

    #[test]
    fn failures_come_back_as_results() {
        let pts = vec![vec![0.9], vec![-0.9], vec![0.0], vec![0.25]];
        let e = evaluate_batch(&Faulty, &pts);
        assert!(e[0].failed.as_deref().unwrap().contains("derailed"));
        assert_eq!(e[1].failed.as_deref(), Some("non-convex section"));
        assert!(e[2].is_failed());
        assert!(!e[3].is_failed());
        assert!(!e[3].is_feasible(0.0));
        assert!((e[3].max_violation() - 0.25).abs() < 1e-15);
        assert!(better(&e[3], &e[0], 0.0));
    }

    #[test]
    fn validation() {
        let v = Faulty.variables();
        assert!(validate_point(&v, &[2.0]).is_err());
        assert!(validate_point(&v, &[0.0, 1.0]).is_err());
        assert!(validate_point(&v, &[0.3]).is_ok());
        let bad = vec![DesignVariable::new("a", 1.0, 1.0, "")];
        assert!(validate_variables(&bad).is_err());
    }
}
