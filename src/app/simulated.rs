//! The crossing the session simulates, in the workbench: the parametric design on screen, or,
//! when the session names a measured crossing (`profiles.measured_crossing`; the rule is the
//! engine's [`simulates_measured`]), that measured crossing, read by the outside world
//! ([`Effect::ReadMeasuredCrossing`], answered by [`Action::MeasuredCrossingRead`]). The
//! geometric constraints the design view shows, and the nose width at a run's impact, are the
//! simulated crossing's ([`SimulatedCrossing::constraints`]), the same as `frogbench geometry
//! --check` and `simulate` report. The parametric design of a measured session is still edited
//! and drawn (it is what grinding aims at); editing it says that the simulated crossing stays.

use super::{Action, App, Effect, Level};
use frogbench_models::geometry::{Constraint, CrossingGeometry, MeasuredCrossing};
use frogbench_study::run::inputs::{measured_crossing, simulates_measured, SimulatedCrossing};
use frogbench_study::session::{ProfileRef, Session};
use std::sync::Arc;

/// The workbench's simulated crossing.
#[derive(Debug, Clone, Default)]
pub struct SimulatedState {
    /// The slice sets of `profiles.measured_crossing` the crossing is read from; empty: the
    /// session simulates its parametric design.
    pub source: Vec<ProfileRef>,
    /// The crossing simulated: the design on screen, or the measured crossing once read.
    pub crossing: Option<SimulatedCrossing>,
    /// The measured crossing is being read.
    pub reading: bool,
    /// Why the measured crossing could not be read.
    pub error: Option<String>,
}

impl SimulatedState {
    /// The geometry simulated (SI), when there is one (a parametric design that cannot be
    /// built, or a measured crossing not read, has none).
    pub fn geometry(&self) -> Option<Arc<dyn CrossingGeometry>> {
        self.crossing.as_ref().and_then(|c| c.geometry().ok())
    }

    /// Whether the session simulates a measured crossing.
    pub fn is_measured(&self) -> bool {
        !self.source.is_empty()
    }

    /// The geometric constraints of the simulated crossing; for a measured crossing that
    /// could not be read, one infeasible `geometry (measured crossing: why)`; none while it
    /// is being read.
    pub fn constraints(&self) -> Vec<Constraint> {
        match (&self.crossing, &self.error) {
            (Some(c), _) => c.constraints(),
            (None, Some(why)) => vec![Constraint::new(
                format!("geometry (measured crossing: {why})"),
                2.0,
            )],
            (None, None) => Vec::new(),
        }
    }
}

/// The slice sets the session's simulated crossing is read from (empty: parametric).
pub fn source(s: &Session) -> Vec<ProfileRef> {
    if simulates_measured(s) {
        s.profiles.measured_crossing.clone()
    } else {
        Vec::new()
    }
}

/// After the design changed: the parametric design on screen is the simulated crossing of a
/// parametric session (a measured one keeps its measured crossing).
pub(crate) fn refresh(app: &mut App) {
    if app.simulated.is_measured() {
        return;
    }
    app.simulated.crossing = Some(SimulatedCrossing::Parametric {
        design: Box::new(app.session.crossing.clone()),
        crossing: match (&app.crossing, &app.design_error) {
            (Some(c), _) => Ok(c.clone()),
            (None, why) => Err(why.clone().unwrap_or_default()),
        },
    });
}

/// After a change of the session: asks for the measured crossing to be read when its slice
/// sets changed (or `force`: at start, or a file changed on disk); back to the parametric
/// design when the session no longer names one.
pub(super) fn changed(app: &mut App, force: bool) -> Vec<Effect> {
    let now = source(&app.session);
    if now == app.simulated.source && !force {
        return Vec::new();
    }
    app.simulated = SimulatedState {
        reading: !now.is_empty(),
        source: now,
        ..SimulatedState::default()
    };
    refresh(app);
    app.refresh_results();
    if !app.simulated.is_measured() {
        return Vec::new();
    }
    vec![Effect::ReadMeasuredCrossing {
        session: app.session.clone(),
        base: app.base.clone(),
    }]
}

/// The answer to [`Effect::ReadMeasuredCrossing`]; an answer for other slice sets is ignored.
pub(super) fn read(
    app: &mut App,
    source: &[ProfileRef],
    result: Result<Arc<MeasuredCrossing>, String>,
) {
    if source != app.simulated.source {
        return;
    }
    app.simulated.reading = false;
    match result {
        Ok(m) => {
            app.simulated.crossing = Some(SimulatedCrossing::Measured(m));
            app.simulated.error = None;
        }
        Err(e) => {
            app.say(Level::Error, format!("measured crossing: {e}"));
            app.simulated.crossing = None;
            app.simulated.error = Some(e);
        }
    }
    app.refresh_results();
}

/// The action that answers a read of the measured crossing of `session`.
pub fn read_action(session: &Session, base: &std::path::Path) -> Action {
    let result = measured_crossing(session, base)
        .map(|(m, _)| Arc::new(m))
        .map_err(|e| e.to_string());
    Action::MeasuredCrossingRead {
        source: source(session),
        result,
    }
}

/// After an edit of the parametric design: for a session that simulates its measured crossing,
/// says that the edit leaves the simulated crossing as it is.
pub(super) fn say_design_edit(app: &mut App) {
    if app.simulated.is_measured() {
        app.say(
            Level::Info,
            "edited the parametric design only: the session simulates its measured crossing \
             (profiles.measured_crossing); the design is what grinding aims at"
                .into(),
        );
    }
}
