//! Objectives and constraints of a run, compared with the reference design's run (Paper B eq. 5,
//! Paper C eq. 14: objectives are normalised by the reference design's values computed by the same
//! model, never typed in).

use super::RunResult;
use crate::geometry::{impact_width, BodyKind, Constraint, CrossingGeometry};

use crate::signal::ks::{ks, RHO as KS_RHO};

/// One objective: its value and the reference design's value (SI), with the unit it is shown
/// in.
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// What it is (stable, shown on screen).
    pub name: &'static str,
    /// The value, SI; `None` when the run does not give it (e.g. no transition).
    pub value: Option<f64>,
    /// The reference design's value, SI; `None` without a reference run.
    pub reference: Option<f64>,
    /// Unit shown on screen.
    pub unit: &'static str,
    /// Factor from SI to the unit shown (e.g. 1e-6 for Pa -> MPa).
    pub scale: f64,
}

impl Objective {
    /// `value / reference` when both exist and the reference is not zero.
    pub fn normalised(&self) -> Option<f64> {
        match (self.value, self.reference) {
            (Some(v), Some(r)) if r != 0.0 => Some(v / r),
            _ => None,
        }
    }

    /// `value - reference` in the unit shown.
    pub fn change(&self) -> Option<f64> {
        Some((self.value? - self.reference?) * self.scale)
    }
}

/// The pressure envelope over the bodies at each sample, Pa (`NaN` where nothing touches).
fn pressure_envelope(r: &RunResult) -> Vec<f64> {
    (0..r.x.len())
        .map(|i| {
            r.bodies
                .iter()
                .map(|b| b.pressure[i])
                .filter(|p| p.is_finite())
                .fold(f64::NAN, f64::max)
        })
        .collect()
}

fn values(r: &RunResult) -> Vec<(&'static str, Option<f64>, &'static str, f64)> {
    let nose_p = r
        .body(BodyKind::NoseRail)
        .map(|b| {
            b.pressure
                .iter()
                .copied()
                .filter(|p| p.is_finite())
                .fold(f64::NAN, f64::max)
        })
        .filter(|p| p.is_finite());
    let t_gamma_envelope: Vec<f64> = (0..r.x.len())
        .map(|i| {
            r.bodies
                .iter()
                .filter_map(|b| b.t_gamma.as_ref().map(|w| w[i]))
                .filter(|w| w.is_finite())
                .fold(f64::NAN, |a, w| if a.is_nan() { w } else { a + w })
        })
        .collect();
    vec![
        ("objective", r.objective, "", 1.0),
        (
            "S max",
            Some(pressure_envelope(r).into_iter().fold(f64::NAN, f64::max))
                .filter(|p| p.is_finite()),
            "MPa",
            1e-6,
        ),
        ("S max on nose", nose_p, "MPa", 1e-6),
        ("KS(S)", ks(&pressure_envelope(r), KS_RHO), "MPa", 1e-6),
        ("W max", r.max_t_gamma, "N", 1.0),
        ("KS(W)", ks(&t_gamma_envelope, KS_RHO), "N", 1.0),
        ("F max", Some(r.max_force), "kN", 1e-3),
        ("impact x", r.impact.map(|i| i.x), "mm", 1e3),
        (
            "transition start",
            r.transition_zone.map(|t| t.0),
            "mm",
            1e3,
        ),
        ("transition end", r.transition_zone.map(|t| t.1), "mm", 1e3),
    ]
}

/// The objectives of `result`, each beside the reference run's value.
pub fn objectives(result: &RunResult, reference: Option<&RunResult>) -> Vec<Objective> {
    let refs = reference.map(values);
    values(result)
        .into_iter()
        .enumerate()
        .map(|(k, (name, value, unit, scale))| Objective {
            name,
            value,
            reference: refs.as_ref().and_then(|r| r[k].1),
            unit,
            scale,
        })
        .collect()
}

/// The constraints of a crossing with a run of it: its geometric constraints `geometric`
/// (those of [`super::inputs::SimulatedCrossing::constraints`]), the nose width of `geometry`
/// at the impact location (when the impact is on the nose, Paper C 5.4), and the constraints
/// the model computed itself ([`RunResult::model_constraints`]: the dynamic model's contact
/// force against the reference's, danger-zone contact, impact zone, derailment; a
/// quasi-static run has none, and none are made up for it). A model constraint of the same
/// name replaces the one derived here.
pub fn constraints(
    geometric: Vec<Constraint>,
    geometry: Option<&dyn CrossingGeometry>,
    result: Option<&RunResult>,
) -> Vec<Constraint> {
    let mut out = geometric;
    let model = result.map_or(&[][..], |r| &r.model_constraints[..]);
    if let (Some(g), Some(imp)) = (geometry, result.and_then(|r| r.impact)) {
        if imp.body == BodyKind::NoseRail {
            out.push(impact_width(g, imp.x));
        }
    }
    out.retain(|c| !model.iter().any(|m| m.name == c.name));
    out.extend(model.iter().cloned());
    out
}
