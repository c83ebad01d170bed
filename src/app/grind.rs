//! The grinding plan in the workbench: the measured crossing the session grinds from
//! (`profiles.grind_from`, else `profiles.measured_crossing`), read by the outside world
//! ([`Effect::ReadGrindFrom`], answered by [`Action::GrindFromRead`]), and the plan of the
//! design on screen against it, recomputed on every design edit (pure computation, no files):
//! the totals for the results table and the comparison at the view's sections for the
//! cross-section overlay.

use super::{Action, App, Effect};
use frogbench_models::geometry::MeasuredCrossing;
use frogbench_models::units::from_mm;
use frogbench_study::grinding::{grinding_plan, section, GrindPlan, GrindSection, GrindSettings};
use frogbench_study::session::{ProfileRef, Session};
use std::sync::Arc;

/// The workbench's grinding state.
#[derive(Debug, Clone, Default)]
pub struct GrindState {
    /// The slice sets the plan is taken from (empty: the session has no measured crossing).
    pub source: Vec<ProfileRef>,
    /// The measured crossing, once read.
    pub measured: Option<Arc<MeasuredCrossing>>,
    /// Whether it is being read.
    pub reading: bool,
    /// Why the measured crossing or the plan could not be made.
    pub error: Option<String>,
    /// The plan of the design on screen (with [`settings`]).
    pub plan: Option<Arc<GrindPlan>>,
    /// The comparison at each of the design view's sections (`None` where no body is shared).
    pub at_sections: Vec<Option<GrindSection>>,
}

/// The plan's settings in the workbench: those of `frogbench grind` without options (sections
/// every 10 mm from TP, a 0.1 mm lateral grid, a 14 mm deep head, a 0.05 mm tolerance).
pub fn settings() -> GrindSettings {
    GrindSettings {
        tolerance: 0.05e-3,
        ..GrindSettings::default()
    }
}

/// The slice sets a session grinds from.
pub fn source(s: &Session) -> Vec<ProfileRef> {
    if s.profiles.grind_from.is_empty() {
        s.profiles.measured_crossing.clone()
    } else {
        s.profiles.grind_from.clone()
    }
}

/// After a change of the session: asks for the measured crossing to be read when the slice
/// sets changed (or `force`, at start).
pub(super) fn changed(app: &mut App, force: bool) -> Vec<Effect> {
    let now = source(&app.session);
    if now == app.grind.source && !force {
        return Vec::new();
    }
    app.grind = GrindState {
        reading: !now.is_empty(),
        source: now,
        ..GrindState::default()
    };
    if app.grind.source.is_empty() {
        return Vec::new();
    }
    vec![Effect::ReadGrindFrom {
        session: app.session.clone(),
        base: app.base.clone(),
    }]
}

/// The answer to [`Effect::ReadGrindFrom`] (the crossing and, per slice set, what was detected:
/// unit, z axis, datum, spacing, shown in the status line); an answer for other slice sets is
/// ignored.
pub(super) fn read(
    app: &mut App,
    source: &[ProfileRef],
    result: Result<(Arc<MeasuredCrossing>, Vec<String>), String>,
) {
    if source != app.grind.source {
        return;
    }
    app.grind.reading = false;
    match result {
        Ok((m, detected)) => {
            let repairs = m.warnings().len();
            app.grind.measured = Some(m);
            app.grind.error = None;
            let mut text = format!("measured crossing read: {}", detected.join("; "));
            if repairs > 0 {
                text.push_str(&format!("; {repairs} interval(s) repaired"));
            }
            app.say(super::Level::Info, text);
        }
        Err(e) => {
            app.grind.measured = None;
            app.grind.error = Some(e);
        }
    }
    replan(app);
}

/// Recomputes the plan and the sections' comparison for the design on screen.
pub(crate) fn replan(app: &mut App) {
    let g = &mut app.grind;
    g.plan = None;
    g.at_sections.clear();
    let (Some(design), Some(measured)) = (app.crossing.as_deref(), g.measured.as_deref()) else {
        return;
    };
    let settings = settings();
    match grinding_plan(design, measured, &settings) {
        Ok(p) => {
            g.plan = Some(Arc::new(p));
            g.error = None;
        }
        Err(e) => g.error = Some(e.to_string()),
    }
    g.at_sections = app
        .sections_mm
        .iter()
        .map(|&x| section(design, measured, from_mm(x), &settings).ok())
        .collect();
}

/// The action that answers a read of the slice sets of `session`.
pub fn read_action(session: &Session, base: &std::path::Path) -> Action {
    let result = frogbench_study::run::inputs::grind_from(session, base)
        .map(|(m, reports)| {
            let detected = reports
                .iter()
                .map(|r| format!("{} {} slices, {}", r.path, r.slices, r.read.summary()))
                .collect();
            (Arc::new(m), detected)
        })
        .map_err(|e| e.to_string());
    Action::GrindFromRead {
        source: source(session),
        result,
    }
}
