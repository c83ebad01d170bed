//! The actions of the model switch, the optimisation view and the FE runs.

use super::optim::Running;
use super::update::{Action, Effect};
use super::{fe, App, Level, Prompt, View};
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::{
    has_session_point, OptimiseRequest, Optimised, ProblemKind, StartFrom,
};

/// The problems (and problem IV's variants) the start key can run, in the order `p` cycles.
const CHOICES: [(ProblemKind, ElasticityVariant); 8] = [
    (ProblemKind::SemiEllipse, ElasticityVariant::HomogeneousPads),
    (ProblemKind::Bspline, ElasticityVariant::HomogeneousPads),
    (ProblemKind::Robust, ElasticityVariant::HomogeneousPads),
    (ProblemKind::Elasticity, ElasticityVariant::HomogeneousPads),
    (ProblemKind::Elasticity, ElasticityVariant::PadsAndUsps),
    (ProblemKind::Elasticity, ElasticityVariant::ThreeZones),
    (ProblemKind::Elasticity, ElasticityVariant::PerSleeper),
    (ProblemKind::GrindFit, ElasticityVariant::HomogeneousPads),
];

/// The chosen problem as the view names it.
pub fn choice_label(kind: ProblemKind, variant: ElasticityVariant) -> String {
    match kind {
        ProblemKind::Elasticity => format!("{kind} {variant}"),
        _ => kind.to_string(),
    }
}

fn cycle_problem(app: &mut App) {
    if app.optim.running.is_some() {
        app.say(
            Level::Error,
            "an optimisation is running: g stops it".into(),
        );
        return;
    }
    let o = &mut app.optim;
    let now = CHOICES
        .iter()
        .position(|&(k, v)| k == o.problem && (k != ProblemKind::Elasticity || v == o.variant))
        .unwrap_or(0);
    (o.problem, o.variant) = CHOICES[(now + 1) % CHOICES.len()];
    let label = choice_label(o.problem, o.variant);
    app.say(Level::Info, format!("problem: {label} (g starts it)"));
}

/// Where the start key's first start is, in words: "from the session's design (h 8.5 mm,
/// ...)" or "from the reference <name>" (also when the chosen problem has no point for the
/// session's design, e.g. problem IV or another nose family).
pub fn start_label(app: &App) -> String {
    let o = &app.optim;
    if o.start_from == StartFrom::Design && has_session_point(o.problem, &app.session) {
        let vars: Vec<String> = app
            .session
            .crossing
            .nose
            .design_vector()
            .into_iter()
            .filter(|(f, ..)| *f != "nose.gamma_deg")
            .map(|(f, v, ..)| {
                let name = f.trim_start_matches("nose.");
                let v = format!("{v:.3}");
                let v = v.trim_end_matches('0').trim_end_matches('.');
                format!("{} {v}", name.strip_suffix("_mm").unwrap_or(name))
            })
            .collect();
        format!("from the session's design: {}", vars.join(" "))
    } else if o.problem == ProblemKind::Elasticity {
        "from the unedited FE case (reference)".into()
    } else {
        format!("from the reference {}", app.reference.name)
    }
}

fn toggle_start(app: &mut App) {
    app.optim.start_from = match app.optim.start_from {
        StartFrom::Design => StartFrom::Reference,
        StartFrom::Reference => StartFrom::Design,
    };
    let label = start_label(app);
    app.say(Level::Info, format!("optimisation starts {label}"));
}

fn toggle_optimisation(app: &mut App) -> Vec<Effect> {
    if let Some(run) = &mut app.optim.running {
        run.stopping = true;
        app.say(
            Level::Info,
            "stopping after the current iteration...".into(),
        );
        return vec![Effect::StopOptimisation];
    }
    let (kind, variant) = (app.optim.problem, app.optim.variant);
    let mut req = OptimiseRequest::new(kind, variant, (*app.session).clone(), &app.base);
    req.start_from = app.optim.start_from;
    let weights = kind.default_weights(&req.session);
    app.optim
        .run_started(Running::new(kind, req.starts, weights));
    app.view = View::Optimisation;
    app.say(
        Level::Info,
        format!(
            "optimising {} ({} start(s), MAM {}); g stops",
            choice_label(kind, variant),
            req.starts,
            start_label(app)
        ),
    );
    vec![Effect::StartOptimisation(Box::new(req))]
}

fn optimisation_finished(app: &mut App, result: Result<Box<Optimised>, String>) -> Vec<Effect> {
    let label = app
        .optim
        .run_ended()
        .map(|r| r.problem.to_string())
        .unwrap_or_default();
    let o = match result {
        Ok(o) => o,
        Err(why) => {
            app.say(Level::Error, format!("optimisation {label} FAILED: {why}"));
            return vec![];
        }
    };
    let table = match o.entry.to_table() {
        Ok(t) => t,
        Err(why) => {
            app.say(Level::Error, why);
            return vec![];
        }
    };
    let fx = super::update::edit(app, |s| s.history.push(table));
    // Select the new entry's best start at its last iteration.
    app.optim.refresh(&app.session.history);
    if let Some(i) = app
        .optim
        .entries
        .iter()
        .rposition(|e| e.source.ends_with("(best)"))
    {
        app.optim.selected = i;
        app.optim.step_iteration(i64::MAX / 2);
    }
    app.say(
        Level::Info,
        format!(
            "{label} done: best {:.4} {}; a applies it, u undoes the entry",
            o.entry.best_objective,
            if o.entry.feasible {
                "feasible"
            } else {
                "INFEASIBLE"
            }
        ),
    );
    fx
}

/// The tables whose rows a click selects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rows {
    /// The view's fields, then (track view) its sleepers: [`App::targets`].
    Targets,
    /// The optimisation histories.
    Histories,
    /// The iterations of the selected history.
    Iterations,
}

/// Selects row `row` of the table `rows` of `view` (a click): nothing when `view` is not
/// shown, a mode takes the keys, or the row does not exist.
pub(super) fn select_row(app: &mut App, view: View, rows: Rows, row: usize) {
    if app.view != view || super::keys::mode(app).is_some() {
        return;
    }
    match rows {
        Rows::Targets if row < app.targets().len() => app.selected = row,
        Rows::Histories if row < app.optim.entries.len() && row != app.optim.selected => app
            .optim
            .select_history(row as i32 - app.optim.selected as i32),
        // Clamped to the history's iterations.
        Rows::Iterations => app
            .optim
            .step_iteration(row as i64 - app.optim.iteration as i64),
        _ => {}
    }
}

/// Applies one of the actions above; other actions do nothing here.
pub(super) fn handle(app: &mut App, action: Action) -> Vec<Effect> {
    match action {
        Action::ApplyIteration => super::apply::apply(app),
        Action::ToggleModel => {
            app.model = app.model.toggled();
            app.generation += 1;
            app.refresh_results();
            app.say(
                Level::Info,
                format!("model: {} (m switches)", app.model.label()),
            );
            super::update::run_design_and_reference(app)
        }
        Action::StartOpenHistory => {
            app.prompt = Some(Prompt::HistoryFile {
                text: String::new(),
            });
            vec![]
        }
        Action::HistoryRead { path, result } => {
            use super::optim::{file_histories, FileHistories};
            let read = result
                .map_err(|why| format!("cannot read history {}: {why}", path.display()))
                .and_then(|t| file_histories(&path, &t));
            match read {
                Ok(found) => {
                    let what = match &found {
                        FileHistories::Bare(_) => "history".to_string(),
                        FileHistories::Tables(t) if t.len() == 1 => "1 history table".into(),
                        FileHistories::Tables(t) => format!("{} history tables", t.len()),
                    };
                    app.say(Level::Info, format!("opened {what} of {}", path.display()));
                    app.optim.add_file(path, found);
                }
                Err(why) => app.say(Level::Error, why),
            }
            vec![]
        }
        Action::ToggleOptimisation => toggle_optimisation(app),
        Action::ToggleStart => {
            toggle_start(app);
            vec![]
        }
        Action::CycleProblem => {
            cycle_problem(app);
            vec![]
        }
        Action::OptimisationStarted(skeleton) => {
            app.optim.update_run(|run| run.started(*skeleton));
            vec![]
        }
        Action::OptimisationProgress(r) => {
            app.optim.update_run(|run| run.record(&r));
            vec![]
        }
        Action::OptimisationFinished(result) => optimisation_finished(app, result),
        Action::FeRunFinished {
            generation,
            reference,
            result,
            ms,
        } => {
            fe::finished(app, generation, reference, result, ms);
            vec![]
        }
        Action::FeCaseRead { fe_case, result } => {
            fe::case_read(app, &fe_case, result);
            vec![]
        }
        _ => vec![],
    }
}
