//! "Fit the design to the crossing": the session's nose design of least removal (grinding only)
//! or of least missing material (weld build-up) against a measured crossing, meeting the
//! geometric constraints of the design, with the design's own variables (B-spline `[h, t,
//! lambda]` or semi-ellipse `[a1, b1, a2, b2]`, the side limits of [`NoseDesign`]).
//!
//! - `removal`: minimise the removed nose volume subject to `g_missing = (1 + max missing depth
//!   / tolerance) / 2 <= 1` (the optimiser's form `g <= 1`, kept positive for its fits): nowhere
//!   does the design lie above the measured surface by more than the tolerance, so the plan is
//!   grinding only.
//! - `missing`: minimise the missing nose volume; the removed volume enters with a weight of
//!   1 % so that, among designs with the same missing volume, the one that grinds least wins.
//!
//! Both objectives are normalised by the start design's removed plus missing volume and carry
//! an offset of 0.01 (the optimiser's fits want positive values; a constant moves no optimum).
//! The constraints are the geometric ones of problems I-II ([`geometric`]); the dynamic ones
//! (impact zone, danger zone) need passages and are checked afterwards with `simulate`.

use super::nose::{geometric, NoseDesign, NoseFamily};
use super::{ModelProblem, ProblemError};
use crate::geometry::{BodyKind, Crossing, MeasuredCrossing};
use crate::grinding::{grinding_plan, GrindPlan, GrindSettings};
use crate::optim::{
    Cobyla, DesignVariable, Evaluation, Mam, MamSettings, Observer, OptimResult, Termination,
};
use crate::optim::{Optimiser, Problem};
use crate::run::grind::{GrindError, GrindInputs};
use crate::session::Session;
use std::sync::Arc;

/// What the fit minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitGoal {
    /// The removed volume, with no missing material beyond the tolerance (grinding only).
    Removal,
    /// The missing volume (weld build-up), removal as a 1 % tie-breaker.
    Missing,
}

impl FitGoal {
    /// The name used on the command line and in histories.
    pub fn name(self) -> &'static str {
        match self {
            FitGoal::Removal => "removal",
            FitGoal::Missing => "missing",
        }
    }
}

/// Weight of the removed volume in the `missing` objective.
pub const REMOVAL_TIE_WEIGHT: f64 = 0.01;
/// Offset added to the normalised objectives.
const OFFSET: f64 = 0.01;
/// Smallest normalising volume, m^3 (1 mm^3).
const MIN_SCALE: f64 = 1e-9;

/// The fit problem.
#[derive(Debug, Clone)]
pub struct GrindFit {
    nose: NoseDesign,
    pairs: usize,
    measured: Arc<MeasuredCrossing>,
    settings: GrindSettings,
    goal: FitGoal,
    scale: f64,
    moves_measured: bool,
}

/// The removed and missing nose volumes and the deepest missing material of a design, m^3, m.
fn nose_figures(
    design: &Crossing,
    measured: &MeasuredCrossing,
    settings: &GrindSettings,
) -> Result<(f64, f64, f64), String> {
    let plan = grinding_plan(design, measured, settings).map_err(|e| e.to_string())?;
    let t = plan
        .totals_of(BodyKind::NoseRail)
        .ok_or("the design and the measured crossing share no nose rail section")?;
    Ok((t.removed_volume, t.missing_volume, t.max_missing.depth))
}

impl GrindFit {
    /// The fit of `session`'s design (its family, starting from it) to `measured`.
    pub fn new(
        session: &Session,
        measured: Arc<MeasuredCrossing>,
        settings: GrindSettings,
        goal: FitGoal,
    ) -> Result<Self, ProblemError> {
        settings
            .validate()
            .map_err(|e| ProblemError::Input(e.to_string()))?;
        if goal == FitGoal::Removal && settings.tolerance <= 0.0 {
            return Err(ProblemError::Input(
                "--tolerance-mm must be positive for --fit removal (the missing depth allowed)"
                    .into(),
            ));
        }
        // The design itself is the start: its own family, template and point.
        let mut own = session.clone();
        own.profiles.measured_crossing.clear();
        own.run.reference_design = "self".into();
        let family = NoseFamily::of(&session.crossing.nose);
        let nose = NoseDesign::from_session(&own, family)?;
        let pairs = geometric(&nose.reference).0.len();
        let start = nose
            .reference
            .crossing()
            .map_err(|e| ProblemError::Input(format!("crossing: {e}")))?;
        let (r, m, _) = nose_figures(&start, &measured, &settings).map_err(ProblemError::Input)?;
        Ok(Self {
            nose,
            pairs,
            measured,
            settings,
            goal,
            scale: (r + m).max(MIN_SCALE),
            moves_measured: session.profiles.grind_from.is_empty()
                && crate::run::inputs::simulates_measured(session),
        })
    }

    /// The design vector (its reference is the session's design).
    pub fn nose(&self) -> &NoseDesign {
        &self.nose
    }

    /// What is minimised.
    pub fn goal(&self) -> FitGoal {
        self.goal
    }
}

impl Problem for GrindFit {
    fn variables(&self) -> Vec<DesignVariable> {
        self.nose.variables()
    }

    fn constraint_names(&self) -> Vec<String> {
        let mut v: Vec<String> = ["a1 <= a2", "b1 <= b2"][..self.pairs]
            .iter()
            .map(|s| s.to_string())
            .collect();
        v.push("g_geo".into());
        if self.goal == FitGoal::Removal {
            v.push("g_missing".into());
        }
        v
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let design = match self.nose.design(x) {
            Ok(d) => d,
            Err(e) => return Evaluation::failure(e.to_string()),
        };
        let (mut g, g_geo) = geometric(&design);
        g.push(g_geo);
        let crossing = match design.crossing() {
            Ok(c) => c,
            Err(e) => return Evaluation::failure(e.to_string()),
        };
        let (removed, missing, deepest) =
            match nose_figures(&crossing, &self.measured, &self.settings) {
                Ok(v) => v,
                Err(e) => return Evaluation::failure(e),
            };
        let f = match self.goal {
            FitGoal::Removal => {
                g.push(0.5 * (1.0 + deepest / self.settings.tolerance));
                removed
            }
            FitGoal::Missing => missing + REMOVAL_TIE_WEIGHT * removed,
        };
        Evaluation::ok(OFFSET + f / self.scale, g)
    }

    fn name(&self) -> String {
        format!("grind-fit-{}", self.goal.name())
    }
}

impl ModelProblem for GrindFit {
    fn reference_point(&self) -> Vec<f64> {
        self.nose.reference_point()
    }

    /// The grinding fit's reference is the session's own design ("self"): the same point.
    fn session_point(&self, _session: &Session) -> Option<Vec<f64>> {
        Some(self.nose.reference_point())
    }

    /// `session` with the fitted design; a measured crossing the plan was taken from
    /// (`profiles.measured_crossing`) moves to `profiles.grind_from`, so that the session
    /// simulates the design and still grinds from the measured crossing.
    fn apply(&self, session: &Session, x: &[f64]) -> Result<Session, ProblemError> {
        let mut s = session.clone();
        s.crossing = self.nose.design(x)?;
        if self.moves_measured {
            s.profiles.grind_from = std::mem::take(&mut s.profiles.measured_crossing);
        }
        s.results = toml::Table::new();
        Ok(s)
    }
}

/// Why a fit could not be made: bad input, except [`FitError::Optimiser`].
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    /// The session, its design, its measured crossing or the plan's settings.
    #[error(transparent)]
    Grind(#[from] GrindError),
    /// The fit problem could not be set up from the session.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// The optimiser failed (not the user's input).
    #[error("the fit's optimiser failed: {0}")]
    Optimiser(String),
}

/// The outcome of a fit: the optimiser's result, the session with the fitted design, and the
/// fitted design's plan.
#[derive(Debug, Clone)]
pub struct Fitted {
    /// What the optimiser returned.
    pub result: OptimResult,
    /// The session with the fitted design (see [`GrindFit`]'s `apply`).
    pub session: Session,
    /// The plan of the fitted design.
    pub after: GrindPlan,
}

/// Fits the session's design to its measured crossing (MAM with its default settings, from the
/// session's design), reporting every iteration to `observer`.
pub fn fit(
    s: &Session,
    inputs: &GrindInputs,
    settings: &GrindSettings,
    goal: FitGoal,
    observer: &mut dyn Observer,
) -> Result<Fitted, FitError> {
    let problem = GrindFit::new(s, Arc::new(inputs.measured.clone()), *settings, goal)?;
    let x0 = problem.reference_point();
    let mam = Mam::new(MamSettings::default())
        .minimise(&problem, &x0, observer)
        .map_err(|e| FitError::Optimiser(e.to_string()))?;
    // The removal and the deepest missing material switch where on the nose they are taken as
    // the design moves, so MAM's response surfaces can shrink its sub-region to the minimum
    // in the valley along which grinding trades height at III against height at V (on the
    // thesis' linear height profile). COBYLA, started from MAM's best, follows that valley.
    let result = if mam.termination == Termination::MinimumSize && !observer.stop_requested() {
        let polish = Cobyla::default()
            .minimise(&problem, &mam.best_x, observer)
            .map_err(|e| FitError::Optimiser(e.to_string()))?;
        let better = crate::optim::better(&polish.best, &mam.best, 1e-6);
        let mut r = if better { polish } else { mam.clone() };
        r.evaluations = mam.evaluations + if better { r.evaluations } else { 0 };
        r
    } else {
        mam
    };
    let session = problem.apply(s, &result.best_x)?;
    let design = crate::run::inputs::design_crossing(&session).map_err(GrindError::from)?;
    let after = grinding_plan(&design, &inputs.measured, settings).map_err(GrindError::from)?;
    Ok(Fitted {
        result,
        session,
        after,
    })
}
