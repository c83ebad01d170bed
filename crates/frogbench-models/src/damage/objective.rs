//! The objective and the dynamic constraints of a design (Paper C 5.3-5.4,
//! Paper E 5.1.3), all written `g <= 1`, normalised by the reference design's indices computed
//! by the same model:
//!
//! - objective `w1 KS(S)/KS(S*) + w2 KS(W)/KS(W*)` (Paper C eq. 14);
//! - `normal force <= reference`: `KS(F)/KS(F*)` (Paper C eq. 16);
//! - `no danger-zone contact`: `-s_min / 45 mm`, the contact farthest towards the flange back
//!   over the 45 mm of the danger zone (Paper C 5.4; the thesis does not print its formula);
//! - `impact in the allowed zone` (Paper E: 250-650 mm from TP):
//!   `max(x_lo / x_impact, x_impact / x_hi)`, 2 where there is no impact on the nose;
//! - `nose width >= 15 mm at impact` (Paper C 5.4), from the geometry;
//! - `no derailment`: 0, or 2 after a derailment.

use super::Indices;
use crate::geometry::{impact_width, Constraint, CrossingGeometry};
use serde::Serialize;

/// Objective and constraints of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Objectives {
    /// The weighted objective (1 for the reference design).
    pub objective: f64,
    /// `KS(S) / KS(S*)`.
    pub pressure_ratio: f64,
    /// `KS(W) / KS(W*)`.
    pub t_gamma_ratio: f64,
    /// The dynamic constraints (module docs).
    pub constraints: Vec<Constraint>,
}

fn ratio(a: f64, b: f64) -> f64 {
    if b > 0.0 {
        a / b
    } else if a > 0.0 {
        f64::INFINITY
    } else {
        1.0
    }
}

/// Objective and dynamic constraints of `ind` against the reference `reference`, with weights
/// `[w1, w2]`, the allowed impact zone `zone` (m from TP) and the design's geometry.
pub fn objectives(
    ind: &Indices,
    reference: &Indices,
    weights: [f64; 2],
    zone: (f64, f64),
    geo: &dyn CrossingGeometry,
) -> Objectives {
    let ps = ratio(ind.ks_pressure, reference.ks_pressure);
    let pw = ratio(ind.ks_t_gamma, reference.ks_t_gamma);
    let wsum = weights[0] + weights[1];
    let objective = (weights[0] * ps + weights[1] * pw) / wsum;
    let mut c = vec![Constraint::new(
        "normal force <= reference",
        ratio(ind.ks_normal_force, reference.ks_normal_force),
    )];
    let s_min = if ind.s_wheel_min.is_finite() {
        ind.s_wheel_min
    } else {
        0.0
    };
    c.push(Constraint::new(
        "no danger-zone contact",
        (-s_min / super::DANGER_ZONE).max(0.0),
    ));
    let g_imp = match ind.impact {
        Some((x, _)) if x > 0.0 => f64::max(zone.0 / x, x / zone.1),
        _ => 2.0,
    };
    c.push(Constraint::new("impact in the allowed zone", g_imp));
    c.push(match ind.impact {
        Some((x, _)) => impact_width(geo, x),
        None => Constraint::new("nose width >= 15 mm at impact", 2.0),
    });
    c.push(Constraint::new(
        "no derailment",
        if ind.derailment.is_some() { 2.0 } else { 0.0 },
    ));
    Objectives {
        objective,
        pressure_ratio: ps,
        t_gamma_ratio: pw,
        constraints: c,
    }
}
