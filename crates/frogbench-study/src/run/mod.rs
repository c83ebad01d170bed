//! Runs of a model over the crossing: what a run is asked ([`RunRequest`]), what it returns
//! ([`RunResult`]: series along `x` per rail body, transition zone, impact location, maxima)
//! and the models that can answer ([`RunModel`]).
//!
//! The workbench only knows these types. Two models implement [`RunModel`]: the fast
//! quasi-static evaluator ([`quasi_static::QuasiStatic`]) and the moving-track passage
//! ([`dynamic::MovingTrack`]); [`Models`] holds both and answers each request with the one it
//! names ([`ModelKind`]). The FE track model has its own request and runner ([`fe`]), for the
//! track view. Everything is SI inside; series that a model does not compute (e.g. T-gamma in
//! a quasi-static run) are `None`, never zeros.

pub mod assess;
pub mod contact_at;
pub mod dynamic;
pub mod fe;
pub mod fe_case;
pub mod fe_sleepers;
mod files;
pub mod grind;
pub mod inputs;
pub mod key;
mod objectives;
pub mod plot;
pub mod quasi_static;
pub mod resolved;
pub use resolved::session_key;
mod slice_keys;
pub mod wheel_input;

pub use objectives::{constraints, objectives, Objective};

use crate::geometry::{BodyKind, Constraint};
use crate::session::Session;
use std::path::PathBuf;
use thiserror::Error;

/// The positions along the crossing at which a run reports, m from TP.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct XGrid {
    /// First position, m.
    pub start: f64,
    /// Last position (included when the step divides the span), m.
    pub end: f64,
    /// Step, m (> 0).
    pub step: f64,
}

/// The most positions of an [`XGrid`] (1 km every mm); [`XGrid::check`] refuses more.
pub const MAX_POINTS: usize = 1_000_000;

impl XGrid {
    /// `Err` (naming the figure) when the grid has more than [`MAX_POINTS`] positions or a
    /// step or end that is not finite; the keys are the CLI's `--from`, `--to`, `--step`.
    pub fn check(&self) -> Result<(), String> {
        let n = (self.end - self.start) / self.step;
        match crate::num::count(n.floor(), MAX_POINTS) {
            Some(_) if self.step > 0.0 && self.start.is_finite() => Ok(()),
            _ => Err(format!(
                "a sweep from {} to {} m every {} m has {} positions: expected a positive \
                 step and at most {MAX_POINTS}",
                crate::check::show(self.start),
                crate::check::show(self.end),
                crate::check::show(self.step),
                crate::check::show(n.floor() + 1.0)
            )),
        }
    }

    /// The workbench's fast grid: every 5 mm from 300 mm before TP to 1200 mm after it.
    pub fn fast() -> XGrid {
        XGrid {
            start: -0.3,
            end: 1.2,
            step: 5e-3,
        }
    }

    /// The positions, m (empty for a non-positive step or an empty span).
    pub fn points(&self) -> Vec<f64> {
        if !(self.step > 0.0 && self.end >= self.start) {
            return Vec::new();
        }
        // Bounded: a grid [`XGrid::check`] refuses is cut at MAX_POINTS positions.
        let n = crate::num::floor_index((self.end - self.start) / self.step + 1e-9, MAX_POINTS);
        (0..=n).map(|i| self.start + i as f64 * self.step).collect()
    }
}

/// What a run is asked: a snapshot of the session and the grid to report on. (Which state of
/// the caller it belongs to travels beside it, as the job layer's tag.)
#[derive(Debug, Clone, PartialEq)]
pub struct RunRequest {
    /// The session as it was when the request was made (shared with the caller's state).
    pub session: std::sync::Arc<Session>,
    /// Folder that relative profile paths start from.
    pub base: PathBuf,
    /// Where to report.
    pub grid: XGrid,
    /// The model asked for (a single model, e.g. a test's, may ignore it).
    pub model: ModelKind,
}

/// The models the workbench can run the design with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ModelKind {
    /// The quasi-static evaluator: static wheel load, no dynamics, no T-gamma.
    #[default]
    QuasiStatic,
    /// The moving-track passage in its fast configuration ([`dynamic`]).
    Dynamic,
}

impl ModelKind {
    /// The label its results carry.
    pub fn label(self) -> &'static str {
        match self {
            ModelKind::QuasiStatic => "quasi-static",
            ModelKind::Dynamic => "dynamic",
        }
    }

    /// The other model.
    pub fn toggled(self) -> ModelKind {
        match self {
            ModelKind::QuasiStatic => ModelKind::Dynamic,
            ModelKind::Dynamic => ModelKind::QuasiStatic,
        }
    }

    /// The model named `name` ("quasi-static"/"qs" or "dynamic"), for `FROGBENCH_MODEL`.
    pub fn parse(name: &str) -> Option<ModelKind> {
        match name.trim() {
            "quasi-static" | "qs" => Some(ModelKind::QuasiStatic),
            "dynamic" => Some(ModelKind::Dynamic),
            _ => None,
        }
    }
}

/// The series of one rail body along `x` (same length as [`RunResult::x`]); `NaN` where the
/// body carries no contact.
#[derive(Debug, Clone, PartialEq)]
pub struct BodySeries {
    /// Which body.
    pub kind: BodyKind,
    /// Normal contact force, N.
    pub normal_force: Vec<f64>,
    /// Contact pressure S (Hertz peak pressure), Pa.
    pub pressure: Vec<f64>,
    /// Energy dissipation T-gamma W, N; `None` when the model does not compute it.
    pub t_gamma: Option<Vec<f64>>,
    /// Lateral contact position on the rail, m (track frame).
    pub contact_y: Vec<f64>,
    /// Contact position on the wheel from the tape circle (S), m.
    pub s_wheel: Vec<f64>,
}

impl BodySeries {
    /// An empty series of `n` samples (all `NaN`).
    pub fn empty(kind: BodyKind, n: usize, with_t_gamma: bool) -> BodySeries {
        let nan = vec![f64::NAN; n];
        BodySeries {
            kind,
            normal_force: nan.clone(),
            pressure: nan.clone(),
            t_gamma: with_t_gamma.then(|| nan.clone()),
            contact_y: nan.clone(),
            s_wheel: nan,
        }
    }

    /// Whether the body carries contact at sample `i`.
    pub fn in_contact(&self, i: usize) -> bool {
        self.normal_force.get(i).is_some_and(|f| *f > 0.0)
    }
}

/// Where the largest contact pressure occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impact {
    /// Position, m from TP.
    pub x: f64,
    /// The pressure there, Pa.
    pub pressure: f64,
    /// The body carrying it.
    pub body: BodyKind,
}

/// What a run returns.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Short label of the model that produced it, shown on screen (e.g. "quasi-static").
    pub model: &'static str,
    /// Positions, m from TP.
    pub x: Vec<f64>,
    /// Height of the wheel's tape-circle point (vertical wheel trajectory), m.
    pub wheel_z: Vec<f64>,
    /// One series per rail body met along the run, in the order closure, wing, nose, plain.
    pub bodies: Vec<BodySeries>,
    /// Transition zone: first `x` with contact on the nose .. last `x` with contact on the
    /// wing, m; `None` if the wheel never touches both.
    pub transition_zone: Option<(f64, f64)>,
    /// Impact location: the maximum pressure along the run ([`RunResult::finish`]); the
    /// dynamic model uses the thesis' definition instead, the largest filtered pressure on the
    /// nose rail (`crate::damage`).
    pub impact: Option<Impact>,
    /// Largest normal force on any body, N.
    pub max_force: f64,
    /// Largest T-gamma on any body, N; `None` when not computed.
    pub max_t_gamma: Option<f64>,
    /// The model's weighted objective against the reference design run by the same model
    /// (1 for the reference); `None` when the model does not compute one.
    pub objective: Option<f64>,
    /// Constraints computed by the model (`g <= 1`; e.g. the dynamic ones of
    /// `crate::damage::objective`); empty when it computes none.
    pub model_constraints: Vec<Constraint>,
}

impl RunResult {
    /// The series of body `kind`, if the run met it.
    pub fn body(&self, kind: BodyKind) -> Option<&BodySeries> {
        self.bodies.iter().find(|b| b.kind == kind)
    }

    /// Fills the derived fields (transition zone, impact, maxima) from the series.
    pub fn finish(&mut self) {
        let first_nose = self
            .body(BodyKind::NoseRail)
            .and_then(|b| (0..self.x.len()).find(|&i| b.in_contact(i)));
        let last_wing = self
            .body(BodyKind::WingRail)
            .and_then(|b| (0..self.x.len()).rev().find(|&i| b.in_contact(i)));
        self.transition_zone = match (first_nose, last_wing) {
            (Some(a), Some(b)) => Some((self.x[a], self.x[b])),
            _ => None,
        };
        let mut impact: Option<Impact> = None;
        let mut max_force: f64 = 0.0;
        let mut max_tg: Option<f64> = None;
        for b in &self.bodies {
            for (i, &p) in b.pressure.iter().enumerate() {
                if p.is_finite() && impact.is_none_or(|m| p > m.pressure) {
                    impact = Some(Impact {
                        x: self.x[i],
                        pressure: p,
                        body: b.kind,
                    });
                }
            }
            max_force = b
                .normal_force
                .iter()
                .filter(|f| f.is_finite())
                .fold(max_force, |m, &f| m.max(f));
            if let Some(tg) = &b.t_gamma {
                let m = tg
                    .iter()
                    .filter(|v| v.is_finite())
                    .fold(0.0, |m, &v| f64::max(m, v));
                max_tg = Some(max_tg.map_or(m, |o: f64| o.max(m)));
            }
        }
        self.impact = impact;
        self.max_force = max_force;
        self.max_t_gamma = max_tg;
    }
}

/// Why a run failed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RunError {
    /// The session cannot be turned into a model (invalid design, missing profile file...).
    #[error("{0}")]
    Setup(String),
    /// The model failed at a position.
    #[error("at x = {x_mm:.0} mm: {why}")]
    At {
        /// Where, mm from TP.
        x_mm: f64,
        /// What failed.
        why: String,
    },
}

/// A model that can run a request.
pub trait RunModel: Send + Sync {
    /// Short label shown on screen with its results.
    fn label(&self) -> &'static str;
    /// Runs `req` to completion.
    fn run(&self, req: &RunRequest) -> Result<RunResult, RunError>;
}

/// Both models; each request is answered by the one it names.
#[derive(Debug, Default)]
pub struct Models {
    /// The quasi-static evaluator.
    pub quasi_static: quasi_static::QuasiStatic,
    /// The moving-track passage (fast configuration).
    pub dynamic: dynamic::MovingTrack,
}

impl Models {
    /// Both models, the moving track in its fast configuration.
    pub fn new() -> Models {
        Models {
            quasi_static: quasi_static::QuasiStatic::default(),
            dynamic: dynamic::MovingTrack::new(true),
        }
    }
}

impl RunModel for Models {
    fn label(&self) -> &'static str {
        "quasi-static / dynamic"
    }

    fn run(&self, req: &RunRequest) -> Result<RunResult, RunError> {
        match req.model {
            ModelKind::QuasiStatic => self.quasi_static.run(req),
            ModelKind::Dynamic => self.dynamic.run(req),
        }
    }
}

/// The message of a panic payload (`panic!("...")` gives a `&str` or a `String`), or
/// "(no message)".
pub fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}

#[cfg(test)]
mod passage_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod wheel_input_tests;
