//! The multipoint approximation method as a state machine ([`MamSolver`]: `init`, `next_iter`)
//! and its executor ([`Mam`], an [`Optimiser`]). One iteration: the sub-region around the
//! current point, the plan of experiments (see `plan.rs`), weighted least-squares monomial fits
//! of the objective and every constraint over all successful points in the sub-region, the LP
//! sub-problem (see `subproblem.rs`), one evaluation of its optimum, the adequacy check, the
//! move-limit rules (see `moves.rs`) and the stop rules.

use super::approx::{Monomial, VariableMap};
use super::moves::{cosine, decide, resize, sub_region};
use super::subproblem::{solve, Linear};
use super::{
    better, evaluate_batch, validate_point, validate_variables, DesignVariable, Evaluation,
    IterationRecord, MamSettings, MoveDecision, MoveReason, OptimError, PointRecord, Problem,
    Termination,
};
use std::time::Instant;

/// What [`MamSolver::next_iter`] did.
#[derive(Debug, Clone, PartialEq)]
pub enum Step {
    /// An iteration ran; `stop` says whether it was the last.
    Iteration {
        /// Its record.
        record: Box<IterationRecord>,
        /// The stop reason, if the run ends here.
        stop: Option<Termination>,
    },
    /// Nothing ran: the run had already stopped (or the budget was spent).
    Stopped(Termination),
}

/// The MAM state between iterations.
#[derive(Debug, Clone)]
pub struct MamSolver {
    settings: MamSettings,
    pub(crate) vars: Vec<DesignVariable>,
    map: VariableMap,
    m: usize,
    points: Vec<(Vec<f64>, Vec<f64>, Evaluation)>,
    centre: Vec<f64>,
    centre_eval: Option<usize>,
    best: usize,
    candidate: Option<usize>,
    size: f64,
    last_move: Option<Vec<f64>>,
    pub(crate) iteration: usize,
    scale: f64,
    stopped: Option<Termination>,
}

impl MamSolver {
    /// Checks the settings, the problem's variables and `x0`, and sets up the first sub-region.
    pub fn init(
        problem: &dyn Problem,
        x0: &[f64],
        settings: MamSettings,
    ) -> Result<Self, OptimError> {
        settings.validate()?;
        let vars = problem.variables();
        validate_variables(&vars)?;
        validate_point(&vars, x0)?;
        Ok(Self {
            map: VariableMap::new(&vars, settings.positive_offset),
            m: problem.constraint_names().len(),
            size: settings.initial_size,
            settings,
            vars,
            points: Vec::new(),
            centre: x0.to_vec(),
            centre_eval: None,
            best: 0,
            candidate: None,
            last_move: None,
            iteration: 0,
            scale: 1.0,
            stopped: None,
        })
    }

    /// Number of evaluations so far.
    pub fn evaluations(&self) -> usize {
        self.points.len()
    }

    /// The best point so far and its evaluation, once anything was evaluated.
    pub fn best(&self) -> Option<(&[f64], &Evaluation)> {
        self.centre_eval
            .map(|_| (&self.points[self.best].0[..], &self.points[self.best].2))
    }

    fn evaluate(&mut self, problem: &dyn Problem, xs: Vec<Vec<f64>>, secs: &mut f64) -> Vec<usize> {
        let t = Instant::now();
        let evals = evaluate_batch(problem, &xs);
        *secs += t.elapsed().as_secs_f64();
        let start = self.points.len();
        for (x, e) in xs.into_iter().zip(evals) {
            let z = self.map.to_log(&x);
            self.points.push((x, z, e));
        }
        (start..self.points.len()).collect()
    }

    fn stop(&mut self, t: Termination) -> Step {
        self.stopped = Some(t.clone());
        Step::Stopped(t)
    }

    /// Runs one iteration.
    pub fn next_iter(&mut self, problem: &dyn Problem) -> Result<Step, OptimError> {
        if let Some(t) = &self.stopped {
            return Ok(Step::Stopped(t.clone()));
        }
        let s = self.settings.clone();
        if self.iteration >= s.max_iterations {
            return Ok(self.stop(Termination::IterationCap));
        }
        let budget = s.max_evaluations.saturating_sub(self.points.len());
        if budget == 0 {
            return Ok(self.stop(Termination::EvaluationCap));
        }
        let t0 = Instant::now();
        let mut eval_secs = 0.0;
        let n = self.vars.len();
        let (lo, hi) = sub_region(&self.vars, &self.centre, self.size);
        let tol: Vec<f64> = self.vars.iter().map(|v| 1e-12 * v.range()).collect();
        let inside = |x: &[f64]| (0..n).all(|i| x[i] >= lo[i] - tol[i] && x[i] <= hi[i] + tol[i]);
        // Plan of experiments.
        let existing: Vec<&[f64]> = self
            .points
            .iter()
            .rev()
            .filter(|(x, _, e)| !e.is_failed() && inside(x))
            .map(|(x, _, _)| &x[..])
            .collect();
        let mut new = Vec::new();
        if self.centre_eval.is_none() {
            new.push(self.centre.clone());
        }
        new.extend(super::plan::plan(
            &self.centre,
            &lo,
            &hi,
            &existing,
            self.last_move.as_deref(),
            &s,
        ));
        new.truncate(budget);
        let first_new = self.points.len();
        let idx = self.evaluate(problem, new, &mut eval_secs);
        if self.centre_eval.is_none() {
            let best = idx.iter().copied().reduce(|a, b| {
                if better(&self.points[b].2, &self.points[a].2, s.feasibility_tol) {
                    b
                } else {
                    a
                }
            });
            match best {
                Some(b) if !self.points[b].2.is_failed() => {
                    self.centre_eval = Some(b);
                    self.best = b;
                    self.centre = self.points[b].0.clone();
                    self.scale = match self.points[b].2.objective.abs() {
                        f if f > 0.0 => f,
                        _ => 1.0,
                    };
                }
                _ => {
                    let why = idx
                        .first()
                        .and_then(|&i| self.points[i].2.failed.clone())
                        .unwrap_or_default();
                    return Err(OptimError::NoSuccessfulEvaluation(why));
                }
            }
        }
        let mut rec = IterationRecord {
            iteration: self.iteration,
            size: self.size,
            lower: lo.clone(),
            upper: hi.clone(),
            centre: self.centre.clone(),
            ..Default::default()
        };
        self.candidate = None;
        let outcome = self.fit_and_solve(problem, &lo, &hi, &inside, &mut rec, &mut eval_secs);
        let centre_old = self.centre.clone();
        // Global best so far.
        for i in first_new..self.points.len() {
            if better(
                &self.points[i].2,
                &self.points[self.best].2,
                s.feasibility_tol,
            ) {
                self.best = i;
            }
        }
        // Next current point (published rule: the sub-problem's optimum), unless that one
        // failed or was poorly approximated and is no better: then the best point so far.
        let c = match (&outcome, self.candidate) {
            (Some((good, _, _)), Some(k))
                if !self.points[k].2.is_failed()
                    && (*good
                        || better(
                            &self.points[k].2,
                            &self.points[self.centre_eval.unwrap_or(k)].2,
                            s.feasibility_tol,
                        )) =>
            {
                k
            }
            _ => self.best,
        };
        self.centre_eval = Some(c);
        self.centre = self.points[c].0.clone();
        let (decision, reason, candidate_move) = match outcome {
            Some((good, active, x_star)) => {
                let d: Vec<f64> = x_star.iter().zip(&centre_old).map(|(a, b)| a - b).collect();
                let cos = self
                    .last_move
                    .as_deref()
                    .and_then(|p| cosine(&d, p, &self.vars));
                let (dec, why) = decide(good, active, cos, &s);
                (dec, why, Some(d))
            }
            None => (MoveDecision::Shrink, MoveReason::SubProblemFailed, None),
        };
        if let Some(d) = candidate_move {
            self.last_move = Some(d);
        }
        let size_before = self.size;
        self.size = resize(self.size, decision, &s);
        rec.decision = Some(decision);
        rec.reason = Some(reason);
        rec.points = self.points[first_new..]
            .iter()
            .map(|(x, _, e)| PointRecord::new(x, e))
            .collect();
        rec.evaluations = self.points.len();
        let best = &self.points[self.best];
        rec.best_x = best.0.clone();
        rec.best_objective = best.2.objective;
        rec.best_violation = best.2.max_violation();
        rec.best_feasible = best.2.is_feasible(s.feasibility_tol);
        self.iteration += 1;
        let stop = if rec.good && rec.active_move_limits.is_empty() && size_before <= s.small_size {
            Some(Termination::Converged)
        } else if self.size < s.min_size {
            Some(Termination::MinimumSize)
        } else if self.points.len() >= s.max_evaluations {
            Some(Termination::EvaluationCap)
        } else if self.iteration >= s.max_iterations {
            Some(Termination::IterationCap)
        } else {
            None
        };
        self.stopped = stop.clone();
        rec.evaluation_seconds = eval_secs;
        rec.optimiser_seconds = (t0.elapsed().as_secs_f64() - eval_secs).max(0.0);
        Ok(Step::Iteration {
            record: Box::new(rec),
            stop,
        })
    }

    /// Fits, solves the sub-problem, evaluates its optimum and judges the approximations.
    /// Returns `(good, any move limit active, candidate)`, or `None` when no candidate came out.
    fn fit_and_solve(
        &mut self,
        problem: &dyn Problem,
        lo: &[f64],
        hi: &[f64],
        inside: &dyn Fn(&[f64]) -> bool,
        rec: &mut IterationRecord,
        eval_secs: &mut f64,
    ) -> Option<(bool, bool, Vec<f64>)> {
        let s = &self.settings.clone();
        let n = self.vars.len();
        let zlo = self.map.to_log(lo);
        let zhi = self.map.to_log(hi);
        let zm: Vec<f64> = zlo.iter().zip(&zhi).map(|(a, b)| 0.5 * (a + b)).collect();
        let hz: Vec<f64> = zlo
            .iter()
            .zip(&zhi)
            .map(|(a, b)| (0.5 * (b - a)).max(1e-300))
            .collect();
        let fit: Vec<usize> = (0..self.points.len())
            .filter(|&i| !self.points[i].2.is_failed() && inside(&self.points[i].0))
            .collect();
        rec.fit_points = fit.len();
        let evals: Vec<&Evaluation> = fit.iter().map(|&i| &self.points[i].2).collect();
        let w = super::plan::weights(&evals, self.m, s);
        let zs: Vec<Vec<f64>> = fit.iter().map(|&i| self.points[i].1.clone()).collect();
        let mut approx: Vec<Monomial> = Vec::with_capacity(self.m + 1);
        for (j, wj) in w.iter().enumerate() {
            let v: Vec<f64> = evals
                .iter()
                .map(|e| {
                    if j == 0 {
                        e.objective
                    } else {
                        e.constraints[j - 1]
                    }
                })
                .collect();
            approx.push(Monomial::fit(
                &zs,
                &v,
                wj,
                &zm,
                &hz,
                s.shift_fraction,
                s.fit_ridge,
            )?);
        }
        let linear = |a: &Monomial| Linear {
            c: a.ln_a0 + a.exponents.iter().zip(&zm).map(|(e, m)| e * m).sum::<f64>(),
            b: a.exponents.iter().zip(&hz).map(|(e, h)| e * h).collect(),
        };
        let cons: Vec<(Linear, f64)> = approx[1..]
            .iter()
            .map(|a| (linear(a), (1.0 + a.shift).ln()))
            .collect();
        rec.approximations = approx.clone();
        let sol = solve(&linear(&approx[0]), &cons, n)?;
        rec.relaxed = sol.relaxed;
        let z: Vec<f64> = (0..n).map(|i| zm[i] + hz[i] * sol.u[i]).collect();
        let x: Vec<f64> = self
            .map
            .from_log(&z)
            .iter()
            .enumerate()
            .map(|(i, v)| v.clamp(lo[i], hi[i]))
            .collect();
        let f_pred = approx[0].value_log(&z);
        rec.predicted_objective = Some(f_pred);
        rec.predicted_constraints = approx[1..].iter().map(|a| a.value_log(&z)).collect();
        // Active move limits: on a sub-region face that is not a side limit, with a first-order
        // gain of the approximate objective above active_gain * scale.
        let f_shifted = approx[0].ln_value_log(&z).exp();
        for (i, v) in self.vars.iter().enumerate() {
            let eps = 1e-9 * v.range();
            for (at, face, bound, dual, tag) in [
                (
                    sol.u[i] >= 1.0 - 1e-6,
                    hi[i],
                    v.upper,
                    sol.dual_upper[i],
                    '+',
                ),
                (
                    sol.u[i] <= -1.0 + 1e-6,
                    lo[i],
                    v.lower,
                    sol.dual_lower[i],
                    '-',
                ),
            ] {
                let gain = f_shifted * (1.0 - (-dual.max(0.0)).exp());
                if at
                    && (face - bound).abs() > eps
                    && (sol.relaxed || gain > s.active_gain * self.scale)
                {
                    rec.active_move_limits.push(format!("{}{}", v.name, tag));
                }
            }
        }
        // Evaluate the candidate unless it coincides with a known point.
        let known = self.points.iter().position(|(p, _, _)| {
            p.iter()
                .zip(&x)
                .zip(&self.vars)
                .all(|((a, b), v)| (a - b).abs() <= 1e-9 * v.range())
        });
        let k = match known {
            Some(k) => k,
            None if self.points.len() < s.max_evaluations => {
                self.evaluate(problem, vec![x.clone()], eval_secs)[0]
            }
            None => return None,
        };
        self.candidate = Some(k);
        let e = self.points[k].2.clone();
        if e.is_failed() {
            return Some((false, !rec.active_move_limits.is_empty(), x));
        }
        let e0 = (f_pred - e.objective).abs() / e.objective.abs().max(s.error_floor * self.scale);
        rec.objective_error = Some(e0);
        rec.constraint_errors = rec
            .predicted_constraints
            .iter()
            .zip(&e.constraints)
            .map(|(p, g)| {
                if p.max(*g) < s.inactive_level {
                    0.0
                } else {
                    (p - g).abs() / g.abs().max(1.0)
                }
            })
            .collect();
        rec.good = e0 <= s.good_error && rec.constraint_errors.iter().all(|c| *c <= s.good_error);
        Some((rec.good, !rec.active_move_limits.is_empty(), x))
    }
}
