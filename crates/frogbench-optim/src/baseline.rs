//! The derivative-free baseline behind the same [`Optimiser`] interface: COBYLA (Powell 1994,
//! linear approximations on a simplex with a trust region) from the `cobyla` crate (a pure-Rust
//! translation of NLopt's implementation), so that MAM's cost can be compared side by side; and
//! the comparison helper [`evaluations_to_accuracy`].

use super::{
    better, evaluate_checked, validate_point, validate_variables, Evaluation, History,
    IterationRecord, Observer, OptimError, OptimResult, Optimiser, PointRecord, Problem,
    Termination,
};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::collections::HashMap;
use std::time::Instant;

/// A constraint callback as COBYLA takes it.
type ConstraintFn<'a> = dyn Fn(&[f64], &mut ()) -> f64 + 'a;

/// Settings of the COBYLA baseline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CobylaSettings {
    /// Evaluation cap (default 300).
    pub max_evaluations: usize,
    /// Initial trust-region radius as a fraction of each range (default 0.25, like MAM's
    /// initial sub-region).
    pub rho_begin: f64,
    /// Stop when a step changes every variable by less than this fraction of its range
    /// (default 1e-4).
    pub x_tol: f64,
    /// Feasibility tolerance for ranking the points (default 1e-6).
    pub feasibility_tol: f64,
}

impl Default for CobylaSettings {
    fn default() -> Self {
        Self {
            max_evaluations: 300,
            rho_begin: 0.25,
            x_tol: 1e-4,
            feasibility_tol: 1e-6,
        }
    }
}

/// COBYLA with its settings. The constraints `g_j <= 1` are passed as `1 - g_j >= 0`; the bounds
/// as bounds. Each distinct point is evaluated once (COBYLA asks for the objective and every
/// constraint separately; a cache answers the repeats). A failed evaluation is reported to
/// COBYLA as a point worse than any seen (objective `f_worst + |f_worst| + 1`, every constraint
/// violated by 1), so the method steps away from it.
#[derive(Debug, Clone, Default)]
pub struct Cobyla {
    /// The settings.
    pub settings: CobylaSettings,
}

struct Run<'a> {
    problem: &'a dyn Problem,
    m: usize,
    cache: HashMap<Vec<u64>, Evaluation>,
    history: Vec<IterationRecord>,
    best: Option<(Vec<f64>, Evaluation)>,
    worst: f64,
    observer: &'a mut dyn Observer,
    tol: f64,
    start: Instant,
    eval_secs: f64,
    stopped: bool,
}

impl Run<'_> {
    fn get(&mut self, x: &[f64]) -> Evaluation {
        let key: Vec<u64> = x.iter().map(|v| v.to_bits()).collect();
        if let Some(e) = self.cache.get(&key) {
            return e.clone();
        }
        // COBYLA cannot be interrupted: after a stop request every further point is answered,
        // without evaluating or recording it, with the best evaluation so far, so that its
        // trust region collapses at once.
        self.stopped = self.stopped || self.observer.stop_requested();
        if self.stopped {
            if let Some((_, b)) = &self.best {
                return b.clone();
            }
        }
        let t = Instant::now();
        let e = evaluate_checked(self.problem, x, self.m);
        let dt = t.elapsed().as_secs_f64();
        self.eval_secs += dt;
        if !e.is_failed() {
            self.worst = self.worst.max(e.objective);
        }
        let improved = match &self.best {
            None => true,
            Some((_, b)) => better(&e, b, self.tol),
        };
        if improved {
            self.best = Some((x.to_vec(), e.clone()));
        }
        let (bx, be) = self.best.clone().unwrap_or_default();
        let total = self.start.elapsed().as_secs_f64();
        let rec = IterationRecord {
            iteration: self.history.len(),
            evaluations: self.history.len() + 1,
            points: vec![PointRecord::new(x, &e)],
            best_x: bx,
            best_objective: be.objective,
            best_violation: be.max_violation(),
            best_feasible: be.is_feasible(self.tol),
            evaluation_seconds: dt,
            optimiser_seconds: (total - self.eval_secs).max(0.0),
            ..Default::default()
        };
        self.start = Instant::now();
        self.eval_secs = 0.0;
        self.observer.observe(&rec);
        self.history.push(rec);
        self.cache.insert(key, e.clone());
        e
    }

    fn objective(&mut self, x: &[f64]) -> f64 {
        let e = self.get(x);
        if e.is_failed() {
            self.worst + self.worst.abs() + 1.0
        } else {
            e.objective
        }
    }

    fn constraint(&mut self, x: &[f64], j: usize) -> f64 {
        let e = self.get(x);
        if e.is_failed() {
            -1.0
        } else {
            1.0 - e.constraints[j]
        }
    }
}

impl Optimiser for Cobyla {
    fn name(&self) -> &str {
        "cobyla"
    }

    fn minimise(
        &self,
        problem: &dyn Problem,
        x0: &[f64],
        observer: &mut dyn Observer,
    ) -> Result<OptimResult, OptimError> {
        let s = &self.settings;
        if s.max_evaluations < 2
            || !(s.rho_begin > 0.0 && s.rho_begin <= 1.0)
            || s.x_tol.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
        {
            return Err(OptimError::InvalidSettings(
                "cobyla: max_evaluations >= 2, 0 < rho_begin <= 1, x_tol > 0".into(),
            ));
        }
        let vars = problem.variables();
        validate_variables(&vars)?;
        validate_point(&vars, x0)?;
        let names = problem.constraint_names();
        let run = RefCell::new(Run {
            problem,
            m: names.len(),
            cache: HashMap::new(),
            history: Vec::new(),
            best: None,
            worst: f64::NEG_INFINITY,
            observer,
            tol: s.feasibility_tol,
            start: Instant::now(),
            eval_secs: 0.0,
            stopped: false,
        });
        let bounds: Vec<(f64, f64)> = vars.iter().map(|v| (v.lower, v.upper)).collect();
        let cons: Vec<Box<ConstraintFn<'_>>> = (0..names.len())
            .map(|j| {
                let run = &run;
                Box::new(move |x: &[f64], _: &mut ()| run.borrow_mut().constraint(x, j))
                    as Box<ConstraintFn<'_>>
            })
            .collect();
        let stop = cobyla::StopTols {
            xtol_abs: vars.iter().map(|v| s.x_tol * v.range()).collect(),
            ..Default::default()
        };
        let status = cobyla::minimize(
            |x: &[f64], _: &mut ()| run.borrow_mut().objective(x),
            x0,
            &bounds,
            &cons,
            (),
            s.max_evaluations,
            cobyla::RhoBeg::Set(vars.iter().map(|v| s.rho_begin * v.range()).collect()),
            Some(stop),
        );
        let status = match status {
            Ok((st, _, _)) => format!("{st:?}"),
            Err((st, _, _)) => format!("{st:?}"),
        };
        drop(cons);
        let run = run.into_inner();
        let (best_x, best) = run
            .best
            .ok_or_else(|| OptimError::NoSuccessfulEvaluation("cobyla evaluated nothing".into()))?;
        if best.is_failed() {
            return Err(OptimError::NoSuccessfulEvaluation(
                best.failed.unwrap_or_default(),
            ));
        }
        let termination = if run.stopped {
            Termination::Stopped
        } else {
            Termination::Baseline(status)
        };
        let n = run.history.len();
        Ok(OptimResult {
            method: self.name().into(),
            feasible: best.is_feasible(s.feasibility_tol),
            best_x,
            best,
            evaluations: n,
            iterations: n,
            termination: termination.clone(),
            history: History {
                method: self.name().into(),
                problem: problem.name(),
                variables: vars,
                constraint_names: names,
                settings: None,
                iterations: run.history,
                termination: Some(termination),
            },
        })
    }
}

/// The number of evaluations after which the history first holds a feasible point (within
/// `feasibility_tol`) whose objective is within `tol` of `f_star` (`f <= f_star + tol`), or
/// `None` if it never does.
pub fn evaluations_to_accuracy(
    history: &History,
    f_star: f64,
    tol: f64,
    feasibility_tol: f64,
) -> Option<usize> {
    history.points().enumerate().find_map(|(i, p)| {
        let e = p.evaluation();
        (e.is_feasible(feasibility_tol) && e.objective <= f_star + tol).then_some(i + 1)
    })
}
