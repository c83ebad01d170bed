//! The problem panel (`P`): whose objective, weights and constraints a set of values belongs
//! to. The design view's table is the session's own run (its weights, one wheel on its
//! alignment); a history's values are its problem's (problem II: two wheels, three
//! alignments, Paper E's weights). The panel names which, with every constraint explained,
//! so that an optimum is never read against the wrong definition.

use super::{App, View};
use frogbench_study::problems::definition::{
    of_problem, of_session_run, weighted, ProblemDefinition,
};
use frogbench_study::run::ModelKind;
use frogbench_study::session::Session;
use std::sync::Arc;

/// Where the design on screen came from: a history's iteration applied to it.
#[derive(Debug, Clone)]
pub struct Applied {
    /// The history's source as the optimisation view lists it ("session #1 start 1/1").
    pub source: String,
    /// The iteration applied.
    pub iteration: usize,
    /// The history's problem name.
    pub problem: String,
    /// The session right after applying: the design is still the history's while the
    /// session is this one (an undo back to it counts).
    pub session: Arc<Session>,
}

impl Applied {
    /// Whether the session on screen is still the one the history's point was applied to.
    pub fn is_current(&self, app: &App) -> bool {
        Arc::ptr_eq(&self.session, &app.session)
    }
}

/// What the panel shows: the definition, whose it is, and the values it has.
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemPanel {
    /// Whose values: "the design view's table" or "history session #1 start 1/1, iteration 2".
    pub source: String,
    /// The problem's definition.
    pub definition: ProblemDefinition,
    /// The objective of those values (1 is the reference design), when known.
    pub objective: Option<f64>,
    /// The value of each of the definition's constraints (`g <= 1` met), when known.
    pub values: Vec<Option<f64>>,
    /// How these values relate to the design view's table, when they are not its own.
    pub note: Option<String>,
}

/// Shows or hides the panel.
pub(super) fn toggle(app: &mut App) {
    app.problem_panel = !app.problem_panel;
}

/// The wheel profile's name: its library name or its file's name.
fn wheel_name(s: &Session) -> String {
    let w = &s.profiles.wheel;
    w.library.clone().unwrap_or_else(|| {
        w.path.as_deref().map_or("?".into(), |p| {
            std::path::Path::new(p)
                .file_name()
                .map_or(p.to_string(), |n| n.to_string_lossy().into())
        })
    })
}

/// The session's run as the design view shows it.
fn session_run(app: &App) -> ProblemPanel {
    let s = &app.session;
    let model = match app.model {
        ModelKind::QuasiStatic => "quasi-static (contact at each x)".to_string(),
        ModelKind::Dynamic => format!("dynamic moving-track ({})", s.vehicle.model.name()),
    };
    let weights = (app.model == ModelKind::Dynamic).then_some(s.run.objective_weights);
    let names: Vec<String> = app.constraints.iter().map(|c| c.name.clone()).collect();
    let definition = of_session_run(&model, weights, &wheel_name(s), &s.run.alignment, &names);
    ProblemPanel {
        source: "the design view's table".into(),
        definition,
        objective: app
            .objectives
            .iter()
            .find(|o| o.name == "objective")
            .and_then(|o| o.value),
        values: app.constraints.iter().map(|c| Some(c.value)).collect(),
        note: Some(
            "a history's problem: select it in the optimisation view (3) and press P".into(),
        ),
    }
}

/// The history at `entry`, iteration `iteration`, as a panel; `None` when it cannot be read.
fn history_panel(app: &App, entry: usize, iteration: usize) -> Option<ProblemPanel> {
    let e = app.optim.entries.get(entry)?;
    let h = e.history.as_ref().ok()?;
    let definition = of_problem(&h.problem, e.weights, &h.constraint_names);
    let it = iteration.min(h.iterations.len().saturating_sub(1));
    let rec = h.iterations.get(it);
    let best = super::optim::best_point(h, it);
    let values = (0..h.constraint_names.len())
        .map(|k| best.and_then(|p| p.constraints.get(k).copied()))
        .collect();
    let s = &app.session;
    let note = format!(
        "the design view's table is the session's own run ({} model, {}, wheel {} on {}), not \
         this problem's",
        app.model.label(),
        weighted(s.run.objective_weights),
        wheel_name(s),
        s.run.alignment
    );
    Some(ProblemPanel {
        source: format!(
            "history {}, iteration {}",
            e.source,
            rec.map_or(0, |r| r.iteration)
        ),
        definition,
        objective: rec.map(|r| r.best_objective),
        values,
        note: Some(note),
    })
}

/// The panel for the view on screen: in the optimisation view the selected history's
/// problem at the selected iteration; in the design view the problem of the history whose
/// point the design is (while it is), else the session's own run.
pub fn panel(app: &App) -> ProblemPanel {
    if app.view == View::Optimisation {
        if let Some(p) = history_panel(app, app.optim.selected, app.optim.iteration) {
            return p;
        }
    }
    let applied = app
        .applied
        .as_ref()
        .filter(|a| a.is_current(app))
        .and_then(|a| {
            let k = app
                .optim
                .entries
                .iter()
                .position(|e| e.source == a.source)?;
            history_panel(app, k, a.iteration)
        });
    applied.unwrap_or_else(|| session_run(app))
}

/// The design view's line saying where the design came from, while it is a history's point.
pub fn applied_caption(app: &App) -> Option<String> {
    let a = app.applied.as_ref().filter(|a| a.is_current(app))?;
    Some(format!(
        "design: {} it {} ({}); values: the session's run; P: its problem",
        a.source, a.iteration, a.problem
    ))
}
