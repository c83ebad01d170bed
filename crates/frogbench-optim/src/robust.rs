//! Robust evaluation (Paper E 6): a design is evaluated under every variance of a full-factorial
//! set (design tolerances applied to x, and opaque scenario labels such as wheel profiles and
//! track alignments that the problem interprets). The robust problem is
//! `min mean(F0) / mean_ref(F0)` subject to the constraints at the worst variance and
//! `g_rsd = RSD / 0.05 <= 1`; a design that is infeasible already without variances gets the
//! RSD `0.05 + k_p sum_j max(g_j - 1, 0)` (eq. 20, k_p = 100). [`RobustProblem`] wraps a
//! [`ScenarioProblem`] into a [`Problem`], so MAM optimises it like any other.

use super::{validate_variables, DesignVariable, Evaluation, OptimError, Problem};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The scenario of one run: a level label for every scenario factor, e.g.
/// `[("wheel", "HIT"), ("track", "irr_1")]`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
pub struct Scenario {
    /// `(factor name, level label)` pairs, in factor order.
    pub labels: Vec<(String, String)>,
}

impl Scenario {
    /// The level of factor `name`, if it is part of the scenario.
    pub fn label(&self, name: &str) -> Option<&str> {
        self.labels
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, l)| l.as_str())
    }
}

/// A problem that can be evaluated under a scenario.
pub trait ScenarioProblem: Sync {
    /// Design variables.
    fn variables(&self) -> Vec<DesignVariable>;
    /// Constraint names (`g_j <= 1`).
    fn constraint_names(&self) -> Vec<String>;
    /// Evaluates design `x` under `scenario`.
    fn evaluate_scenario(&self, x: &[f64], scenario: &Scenario) -> Evaluation;
}

/// One factor of the variance set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VarianceFactor {
    /// A design tolerance: `offsets` (levels) added to design variable `variable`.
    Tolerance {
        /// Name of the design variable.
        variable: String,
        /// The levels, e.g. `[-0.5, 0.0, 0.5]` (mm).
        offsets: Vec<f64>,
    },
    /// Opaque scenario levels the problem interprets (wheel profiles, track alignments).
    Scenario {
        /// Factor name.
        name: String,
        /// Level labels.
        levels: Vec<String>,
    },
}

/// One variance: offsets for every design variable and a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variance {
    /// "v1", "v2", .. in factorial order.
    pub label: String,
    /// Offset added to each design variable.
    pub offsets: Vec<f64>,
    /// The scenario.
    pub scenario: Scenario,
}

/// The full-factorial variance set over the factors (the first factor varies slowest).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct VarianceSet {
    /// The factors.
    pub factors: Vec<VarianceFactor>,
}

impl VarianceSet {
    /// Every combination of the factors' levels for the variables `vars`.
    pub fn variances(&self, vars: &[DesignVariable]) -> Result<Vec<Variance>, OptimError> {
        let mut out = vec![(vec![0.0; vars.len()], Scenario::default())];
        for f in &self.factors {
            let mut next = Vec::new();
            match f {
                VarianceFactor::Tolerance { variable, offsets } => {
                    let i = vars
                        .iter()
                        .position(|v| &v.name == variable)
                        .ok_or_else(|| {
                            OptimError::InvalidDesign(format!("no design variable {variable}"))
                        })?;
                    if offsets.is_empty() || offsets.iter().any(|o| !o.is_finite()) {
                        return Err(OptimError::InvalidDesign(format!("{variable}: offsets")));
                    }
                    for (o, s) in &out {
                        for d in offsets {
                            let mut o = o.clone();
                            o[i] += d;
                            next.push((o, s.clone()));
                        }
                    }
                }
                VarianceFactor::Scenario { name, levels } => {
                    if levels.is_empty() {
                        return Err(OptimError::InvalidDesign(format!("{name}: no levels")));
                    }
                    for (o, s) in &out {
                        for l in levels {
                            let mut s = s.clone();
                            s.labels.push((name.clone(), l.clone()));
                            next.push((o.clone(), s));
                        }
                    }
                }
            }
            out = next;
        }
        Ok(out
            .into_iter()
            .enumerate()
            .map(|(k, (offsets, scenario))| Variance {
                label: format!("v{}", k + 1),
                offsets,
                scenario,
            })
            .collect())
    }
}

/// Mean, sample standard deviation and relative standard deviation of a set of values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    /// The mean.
    pub mean: f64,
    /// Sample standard deviation (n - 1); 0 for a single value.
    pub std_dev: f64,
    /// `std_dev / mean`.
    pub rsd: f64,
}

impl Spread {
    /// The spread of `values` (two passes: the mean, then the squared deviations from it).
    pub fn of(values: &[f64]) -> Spread {
        let mut sum = SpreadSum::default();
        values.iter().for_each(|&v| sum.add(v));
        let mut dev = SpreadDeviations::new(&sum);
        values.iter().for_each(|&v| dev.add(v));
        dev.spread()
    }
}

/// The first pass of a [`Spread`] over values that arrive one at a time (streamed): their
/// count and sum.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpreadSum {
    n: usize,
    sum: f64,
}

impl SpreadSum {
    /// Adds a value.
    pub fn add(&mut self, v: f64) {
        self.n += 1;
        self.sum += v;
    }

    /// Number of values added.
    pub fn count(&self) -> usize {
        self.n
    }

    /// The mean of the values added (NaN for none).
    pub fn mean(&self) -> f64 {
        self.sum / self.n as f64
    }
}

/// The second pass of a [`Spread`]: the squared deviations from the first pass' mean, the same
/// values again in the same order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpreadDeviations {
    n: usize,
    mean: f64,
    squares: f64,
}

impl SpreadDeviations {
    /// The second pass after the first pass `first`.
    pub fn new(first: &SpreadSum) -> Self {
        Self {
            n: first.n,
            mean: first.mean(),
            squares: 0.0,
        }
    }

    /// Adds a value (the same as the first pass had).
    pub fn add(&mut self, v: f64) {
        self.squares += (v - self.mean).powi(2);
    }

    /// The spread.
    pub fn spread(&self) -> Spread {
        let std_dev = if self.n > 1 {
            (self.squares / (self.n as f64 - 1.0)).sqrt()
        } else {
            0.0
        };
        Spread {
            mean: self.mean,
            std_dev,
            rsd: std_dev / self.mean,
        }
    }
}

/// Paper E eq. 20: whether the worst constraint values at the nominal design `g_nominal`
/// violate a constraint (`g > 1`), and the RSD the robust constraint `g_rsd` uses: `rsd` for a
/// feasible design, else `rsd_limit + k_p sum_j max(g_j - 1, 0)`.
pub fn penalised_rsd(rsd: f64, g_nominal: &[f64], settings: &RobustSettings) -> (bool, f64) {
    let violation: f64 = g_nominal.iter().map(|g| (g - 1.0).max(0.0)).sum();
    if violation > 0.0 {
        (
            true,
            settings.rsd_limit + settings.penalty_factor * violation,
        )
    } else {
        (false, rsd)
    }
}

/// Settings of the robust formulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobustSettings {
    /// Largest allowed relative standard deviation of the objective (default 0.05).
    pub rsd_limit: f64,
    /// Penalty factor k_p of eq. 20 (default 100).
    pub penalty_factor: f64,
    /// Constraints checked only at the nominal design, like g_geo (default none).
    pub nominal_only: Vec<String>,
}

impl Default for RobustSettings {
    fn default() -> Self {
        Self {
            rsd_limit: 0.05,
            penalty_factor: 100.0,
            nominal_only: Vec::new(),
        }
    }
}

/// Everything about one robust evaluation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobustEvaluation {
    /// The evaluation under each variance, in the set's order.
    pub variances: Vec<Evaluation>,
    /// The nominal design (no tolerance) under each distinct scenario.
    pub nominal: Vec<Evaluation>,
    /// Mean objective over the variances.
    pub mean: f64,
    /// Sample standard deviation (n - 1) over the variances; Paper E's Table E-3 RSD 0.2603 is
    /// reproduced with n - 1.
    pub std_dev: f64,
    /// `std_dev / mean`.
    pub rsd: f64,
    /// The design violates a constraint already at the nominal point.
    pub infeasible_nominal: bool,
    /// The RSD used in `g_rsd`: `rsd`, or the penalty of eq. 20.
    pub rsd_used: f64,
    /// The resulting evaluation of the robust problem (constraints, then `g_rsd` last).
    pub evaluation: Evaluation,
}

/// A [`ScenarioProblem`] turned into the robust [`Problem`] of Paper E 6.
pub struct RobustProblem<P> {
    inner: P,
    vars: Vec<DesignVariable>,
    set: Vec<Variance>,
    scenarios: Vec<Scenario>,
    nominal_only: Vec<bool>,
    reference_mean: f64,
    settings: RobustSettings,
}

impl<P: ScenarioProblem> RobustProblem<P> {
    /// The robust problem with the objective normalised by the mean of `reference` (evaluated
    /// here over the same variance set).
    pub fn new(
        inner: P,
        set: &VarianceSet,
        settings: RobustSettings,
        reference: &[f64],
    ) -> Result<Self, OptimError> {
        let mut p = Self::with_reference_mean(inner, set, settings, 1.0)?;
        let r = p.evaluate_detail(reference);
        if let Some(why) = r.evaluation.failed.clone().or_else(|| {
            r.variances
                .iter()
                .chain(&r.nominal)
                .find_map(|e| e.failed.clone())
        }) {
            return Err(OptimError::Reference(why));
        }
        if !(r.mean.is_finite() && r.mean > 0.0) {
            return Err(OptimError::Reference(format!(
                "mean objective {} must be > 0",
                r.mean
            )));
        }
        p.reference_mean = r.mean;
        Ok(p)
    }

    /// The robust problem with a given reference mean.
    pub fn with_reference_mean(
        inner: P,
        set: &VarianceSet,
        settings: RobustSettings,
        mean: f64,
    ) -> Result<Self, OptimError> {
        let vars = inner.variables();
        validate_variables(&vars)?;
        let variances = set.variances(&vars)?;
        let names = inner.constraint_names();
        for n in &settings.nominal_only {
            if !names.contains(n) {
                return Err(OptimError::InvalidDesign(format!("no constraint {n}")));
            }
        }
        if !(settings.rsd_limit > 0.0 && settings.penalty_factor >= 0.0 && mean > 0.0) {
            return Err(OptimError::InvalidSettings(
                "rsd_limit > 0, penalty_factor >= 0, mean > 0".into(),
            ));
        }
        let mut scenarios: Vec<Scenario> = Vec::new();
        for v in &variances {
            if !scenarios.contains(&v.scenario) {
                scenarios.push(v.scenario.clone());
            }
        }
        Ok(Self {
            nominal_only: names
                .iter()
                .map(|n| settings.nominal_only.contains(n))
                .collect(),
            inner,
            vars,
            set: variances,
            scenarios,
            reference_mean: mean,
            settings,
        })
    }

    /// The variances.
    pub fn variances(&self) -> &[Variance] {
        &self.set
    }

    /// The reference mean the objective is divided by.
    pub fn reference_mean(&self) -> f64 {
        self.reference_mean
    }

    /// Evaluates `x` under every variance (in parallel) and the nominal design under every
    /// scenario (reusing a variance with zero offsets where there is one).
    pub fn evaluate_detail(&self, x: &[f64]) -> RobustEvaluation {
        let shifted = |o: &[f64]| -> Vec<f64> { x.iter().zip(o).map(|(a, b)| a + b).collect() };
        let mut jobs: Vec<(Vec<f64>, Scenario)> = self
            .set
            .iter()
            .map(|v| (shifted(&v.offsets), v.scenario.clone()))
            .collect();
        let mut nominal_idx = Vec::new();
        for s in &self.scenarios {
            match self
                .set
                .iter()
                .position(|v| &v.scenario == s && v.offsets.iter().all(|o| *o == 0.0))
            {
                Some(k) => nominal_idx.push(k),
                None => {
                    nominal_idx.push(jobs.len());
                    jobs.push((x.to_vec(), s.clone()));
                }
            }
        }
        let m = self.inner.constraint_names().len();
        let all: Vec<Evaluation> = jobs
            .par_iter()
            .map(|(x, s)| {
                let e = self.inner.evaluate_scenario(x, s);
                if !e.is_failed() && (e.constraints.len() != m || !e.objective.is_finite()) {
                    Evaluation::failure("wrong number of constraints or non-finite objective")
                } else {
                    e
                }
            })
            .collect();
        let variances = all[..self.set.len()].to_vec();
        let nominal: Vec<Evaluation> = nominal_idx.iter().map(|&k| all[k].clone()).collect();
        let f: Vec<f64> = variances.iter().map(|e| e.objective).collect();
        let Spread { mean, std_dev, rsd } = Spread::of(&f);
        let worst = |evals: &[Evaluation], j: usize| {
            evals
                .iter()
                .map(|e| e.constraints[j])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let failure = variances
            .iter()
            .zip(&self.set)
            .map(|(e, v)| (e, v.label.clone()))
            .chain(nominal.iter().map(|e| (e, "nominal".to_string())))
            .find_map(|(e, l)| e.failed.as_ref().map(|w| format!("{l}: {w}")));
        let (infeasible_nominal, rsd_used, evaluation) = match failure {
            Some(why) => (false, f64::NAN, Evaluation::failure(why)),
            None => {
                let g_nom: Vec<f64> = (0..m).map(|j| worst(&nominal, j)).collect();
                let (infeasible, rsd_used) = penalised_rsd(rsd, &g_nom, &self.settings);
                let mut g: Vec<f64> = (0..m)
                    .map(|j| {
                        if self.nominal_only[j] {
                            g_nom[j]
                        } else {
                            worst(&variances, j)
                        }
                    })
                    .collect();
                g.push(rsd_used / self.settings.rsd_limit);
                (
                    infeasible,
                    rsd_used,
                    Evaluation::ok(mean / self.reference_mean, g),
                )
            }
        };
        RobustEvaluation {
            variances,
            nominal,
            mean,
            std_dev,
            rsd,
            infeasible_nominal,
            rsd_used,
            evaluation,
        }
    }
}

impl<P: ScenarioProblem> Problem for RobustProblem<P> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.vars.clone()
    }
    fn constraint_names(&self) -> Vec<String> {
        let mut n = self.inner.constraint_names();
        n.push("rsd".into());
        n
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.evaluate_detail(x).evaluation
    }
    fn name(&self) -> String {
        "robust".into()
    }
}
