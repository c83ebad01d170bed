//! Settings of the multipoint approximation method, every threshold and factor with its default.
//! `docs/optim.md` explains each one and where the papers are silent.

use super::OptimError;
use serde::{Deserialize, Serialize};

/// How the plan of experiments of an iteration is laid out in the sub-region.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum PlanKind {
    /// The centre plus at most N one-at-a-time points on the faces of the sub-region (each
    /// point moves one variable by the half-width, towards the last move). Directions already
    /// spanned by earlier points inside the sub-region are not sampled again.
    #[default]
    Star,
    /// The centre plus both points `+-half-width` of every variable (2N points); more points per
    /// iteration, better fits of noisy responses.
    StarBoth,
}

/// Every setting of [`crate::Mam`]. Sizes are fractions of each variable's range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MamSettings {
    /// Stop before the number of evaluations would exceed this (default 300).
    pub max_evaluations: usize,
    /// Stop after this many iterations (default 60).
    pub max_iterations: usize,
    /// Initial side of the sub-region as a fraction of each range (default 0.25).
    pub initial_size: f64,
    /// Largest side of the sub-region (default 1.0: the whole box).
    pub max_size: f64,
    /// "Small enough" for the published stop rule: stop when the approximations are good, no
    /// move limit is active and the side is at most this (default 0.01).
    pub small_size: f64,
    /// Stop in any case when the side has shrunk below this (default 1e-3): smaller sub-regions
    /// only fit noise.
    pub min_size: f64,
    /// Factor applied to the side when reducing the sub-region (rules 1, 2, 5; default 0.5).
    pub shrink_factor: f64,
    /// Factor applied to the side when enlarging it (rule 4; default 1.5).
    pub enlarge_factor: f64,
    /// Approximations are "good" when the relative error of the objective and of every checked
    /// constraint at the sub-problem's optimum is at most this (default 0.1).
    pub good_error: f64,
    /// The objective's error is taken relative to `max(|f|, error_floor * objective scale)`,
    /// where the scale is |f| at the start point (default 0.01).
    pub error_floor: f64,
    /// Constraints with both the true and the approximate value below this are far from active
    /// and not checked for accuracy (default 0.5).
    pub inactive_level: f64,
    /// A move limit on which the sub-problem's optimum lies is active when moving it by the
    /// half-width would lower the approximate objective by more than this fraction of the
    /// objective scale (first order, from the LP's dual; default 1e-4).
    pub active_gain: f64,
    /// Successive moves with a cosine below this are an oscillation (rule 5; default -0.3).
    pub oscillation_cos: f64,
    /// Successive moves with a cosine above this go "in the same direction" (rule 4; default 0.5).
    pub same_direction_cos: f64,
    /// Exponent of the objective weights `((f_best + s) / (f_p + s))^alpha` (default 1).
    pub objective_weight_exponent: f64,
    /// Rate of the constraint weights `exp(-beta |g_j(x_p) - 1|)`: points near the constraint
    /// boundary count more (default 1).
    pub constraint_weight_rate: f64,
    /// Weight factor of infeasible points in every fit (default 0.5).
    pub infeasible_weight: f64,
    /// Responses whose smallest value over the fit points is below `shift_fraction` times their
    /// spread are shifted up to that level before taking logarithms (default 0.1).
    pub shift_fraction: f64,
    /// Variables with a lower bound <= 0 are mapped to `[offset R, (1 + offset) R]` (R the range)
    /// before taking logarithms (default 1.0).
    pub positive_offset: f64,
    /// Layout of the plan of experiments (default `star`).
    pub plan: PlanKind,
    /// A plan direction is already covered when an earlier point in the sub-region spans it with
    /// at least this fraction of the half-width (default 0.5).
    pub plan_min_spread: f64,
    /// Ridge regularisation of the least-squares fits, relative to the sum of weights (default
    /// 1e-8): keeps a fit defined when the points do not span every direction.
    pub fit_ridge: f64,
    /// A design is feasible when every `g_j <= 1 + feasibility_tol` (default 1e-6).
    pub feasibility_tol: f64,
}

impl Default for MamSettings {
    fn default() -> Self {
        Self {
            max_evaluations: 300,
            max_iterations: 60,
            initial_size: 0.25,
            max_size: 1.0,
            small_size: 0.01,
            min_size: 1e-3,
            shrink_factor: 0.5,
            enlarge_factor: 1.5,
            good_error: 0.1,
            error_floor: 0.01,
            inactive_level: 0.5,
            active_gain: 1e-4,
            oscillation_cos: -0.3,
            same_direction_cos: 0.5,
            objective_weight_exponent: 1.0,
            constraint_weight_rate: 1.0,
            infeasible_weight: 0.5,
            shift_fraction: 0.1,
            positive_offset: 1.0,
            plan: PlanKind::Star,
            plan_min_spread: 0.5,
            fit_ridge: 1e-8,
            feasibility_tol: 1e-6,
        }
    }
}

impl MamSettings {
    /// Checks every setting's range.
    pub fn validate(&self) -> Result<(), OptimError> {
        let bad = |what: &str| Err(OptimError::InvalidSettings(what.to_string()));
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if self.max_evaluations < 2 || self.max_iterations < 1 {
            return bad("max_evaluations >= 2 and max_iterations >= 1");
        }
        if !(pos(self.min_size)
            && self.min_size <= self.small_size
            && self.small_size <= self.initial_size
            && self.initial_size <= self.max_size
            && self.max_size <= 1.0)
        {
            return bad("0 < min_size <= small_size <= initial_size <= max_size <= 1");
        }
        if !(pos(self.shrink_factor) && self.shrink_factor < 1.0) {
            return bad("0 < shrink_factor < 1");
        }
        if !(self.enlarge_factor.is_finite() && self.enlarge_factor >= 1.0) {
            return bad("enlarge_factor >= 1");
        }
        if !(pos(self.good_error) && pos(self.error_floor) && pos(self.active_gain)) {
            return bad("good_error, error_floor, active_gain > 0");
        }
        if !(self.oscillation_cos < self.same_direction_cos
            && self.oscillation_cos >= -1.0
            && self.same_direction_cos <= 1.0)
        {
            return bad("-1 <= oscillation_cos < same_direction_cos <= 1");
        }
        if !(self.objective_weight_exponent >= 0.0 && self.constraint_weight_rate >= 0.0) {
            return bad("weight exponent and rate >= 0");
        }
        if !(pos(self.infeasible_weight) && self.infeasible_weight <= 1.0) {
            return bad("0 < infeasible_weight <= 1");
        }
        if !(pos(self.shift_fraction) && pos(self.positive_offset)) {
            return bad("shift_fraction, positive_offset > 0");
        }
        if !(pos(self.plan_min_spread) && self.plan_min_spread <= 1.0) {
            return bad("0 < plan_min_spread <= 1");
        }
        if !(pos(self.fit_ridge) && self.feasibility_tol >= 0.0 && self.inactive_level.is_finite())
        {
            return bad("fit_ridge > 0, feasibility_tol >= 0");
        }
        Ok(())
    }
}
