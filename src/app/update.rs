//! Actions, effects and the pure update of the workbench state.

pub use super::action::{Action, Effect, Loaded};
use super::{fe, fields, App, Level, Prompt, RunStatus, Target, View};
use frogbench_study::fsutil::resolve;
use frogbench_study::run::{RunRequest, RunResult};
use frogbench_study::session::Session;
use std::path::PathBuf;
use std::sync::Arc;

/// Most undo steps kept.
pub const MAX_UNDO: usize = 200;

/// First line of a recovery file; the session file's path follows it.
pub const RECOVERY_HEADER: &str = "# frogbench recovery file of: ";

/// The recovery file text for `app`: a header naming the session file, then the session.
pub fn recovery_text(app: &App) -> Option<String> {
    Some(recovery_text_of(app, &app.session.to_toml().ok()?))
}

/// [`recovery_text`] with the session's text `body` already made.
fn recovery_text_of(app: &App, body: &str) -> String {
    let of = app
        .path
        .as_ref()
        .map_or(String::new(), |p| p.display().to_string());
    format!("{RECOVERY_HEADER}{of}\n{body}")
}

/// Applies `action` to `app` and returns what the outside world must do. A text prompt that
/// opens (or changes kind) starts with its cursor at the end and its text selected.
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    let before = app.prompt.as_ref().map(std::mem::discriminant);
    // Back from the overwrite question: the save-as prompt's text and cursor as they were.
    let back = matches!(app.prompt, Some(Prompt::ConfirmOverwrite { .. }));
    let fx = apply_action(app, action);
    if !back {
        super::prompt::fresh_line_if_opened(app, before);
    }
    fx
}

fn apply_action(app: &mut App, action: Action) -> Vec<Effect> {
    match action {
        a @ (Action::Tick(_) | Action::ToggleLog | Action::LogScroll(_)) => {
            super::log::handle(app, a);
            vec![]
        }
        a @ (Action::ToggleInspect | Action::InspectMove(_) | Action::InspectTable) => {
            super::inspect::handle(app, a);
            vec![]
        }
        Action::ToggleHelp => {
            app.help = !app.help;
            vec![]
        }
        Action::ToggleProblem => {
            super::problem::toggle(app);
            vec![]
        }
        Action::Quit if app.dirty => {
            app.prompt = Some(Prompt::ConfirmQuit);
            vec![]
        }
        Action::Quit => {
            app.quit = true;
            vec![Effect::DeleteRecovery, Effect::Quit]
        }
        Action::NextView => go_view(app, 1),
        Action::PrevView => go_view(app, View::ALL.len() as i32 - 1),
        Action::GoView(i) => {
            if let Some(&v) = View::ALL.get(i) {
                app.view = v;
                app.selected = 0;
                app.inspect = None;
            }
            vec![]
        }
        Action::SelectRow { view, rows, row } => {
            super::views::select_row(app, view, rows, row);
            vec![]
        }
        Action::Select(d) if app.view == View::Optimisation => {
            app.optim.step_iteration(d as i64);
            vec![]
        }
        Action::Select(d) => {
            let n = app.targets().len() as i32;
            if n > 0 {
                app.selected = (app.selected as i32 + d).rem_euclid(n) as usize;
            }
            vec![]
        }
        Action::Step { up, coarse } if app.view == View::Optimisation => {
            let by = if coarse { 10 } else { 1 };
            app.optim.step_iteration(if up { by } else { -by });
            vec![]
        }
        Action::Step { up, coarse } => match app.selected_target() {
            Some(Target::Field(k)) => {
                let Some(f) = fields::by_key(k) else {
                    return vec![];
                };
                let Some(v) = (f.get)(&app.session) else {
                    return vec![];
                };
                let step = if coarse { f.coarse } else { f.fine };
                let next = v + if up { step } else { -step };
                match super::bounds::stepped(f, v, (next * 1e9).round() / 1e9) {
                    Ok(next) => edit(app, |s| (f.set)(s, next)),
                    Err(why) => {
                        app.say(Level::Info, why);
                        vec![]
                    }
                }
            }
            Some(t @ Target::Sleeper(c)) => {
                let next = fe::stepped(app.value_of(t), c.column, up, coarse);
                set_sleeper(app, c, next)
            }
            None => vec![],
        },
        Action::StartTyping if app.view == View::Optimisation => super::apply::apply(app),
        Action::StartTyping => {
            if let Some(t) = app.selected_target() {
                let text = match t {
                    Target::Field(k) => fields::by_key(k)
                        .map(|f| fields::format_value(f, (f.get)(&app.session).unwrap_or(0.0)))
                        .unwrap_or_default(),
                    Target::Sleeper(_) => super::num::eng(app.value_of(t).unwrap_or(0.0)),
                };
                app.prompt = Some(Prompt::Value {
                    target: t,
                    text,
                    fresh: true,
                });
            }
            vec![]
        }
        a @ (Action::ApplyIteration
        | Action::ToggleModel
        | Action::StartOpenHistory
        | Action::ToggleOptimisation
        | Action::ToggleStart
        | Action::CycleProblem
        | Action::OptimisationStarted(_)
        | Action::OptimisationProgress(_)
        | Action::OptimisationFinished(_)
        | Action::HistoryRead { .. }
        | Action::FeRunFinished { .. }
        | Action::FeCaseRead { .. }) => super::views::handle(app, a),
        Action::GrindFromRead { source, result } => {
            super::grind::read(app, &source, result);
            vec![]
        }
        Action::MeasuredCrossingRead { source, result } => {
            super::simulated::read(app, &source, result);
            vec![]
        }
        Action::ToggleWheelInput => {
            use frogbench_study::session::FeWheelInput as W;
            let fx = edit(app, |s| {
                s.track.fe_wheel_input = match s.track.fe_wheel_input {
                    W::Case => W::Design,
                    W::Design => W::Case,
                }
            });
            let what = match app.session.track.fe_wheel_input {
                W::Case => "the FE case's own trajectory",
                W::Design => "the session's design via the crossing model",
            };
            app.say(
                Level::Info,
                format!("FE track wheel input: {what} (w switches)"),
            );
            fx
        }
        Action::Undo => undo_redo(app, true),
        Action::Redo => undo_redo(app, false),
        Action::ResetField => {
            if let Some(c) = app.selected_cell() {
                return set_sleeper(app, c, None);
            }
            let Some(f) = app.selected_field() else {
                return vec![];
            };
            match (f.get)(app.reference_session()) {
                Some(v) => edit(app, |s| (f.set)(s, v)),
                None => vec![],
            }
        }
        Action::ResetAll => {
            let reference = app.reference_input.clone();
            edit(app, |s| *s = (*reference).clone())
        }
        Action::EditSections => {
            let text = app.sections_mm.map(|x| format!("{x}")).join(" ");
            app.prompt = Some(Prompt::Sections { text });
            vec![]
        }
        Action::FocusSection(d) if app.view == View::Track => {
            let i = super::SleeperColumn::ALL
                .iter()
                .position(|&c| c == app.fe.column)
                .unwrap_or(0) as i32;
            let n = super::SleeperColumn::ALL.len() as i32;
            app.fe.column = super::SleeperColumn::ALL[(i + d).rem_euclid(n) as usize];
            vec![]
        }
        Action::FocusSection(d) if app.view == View::Optimisation => {
            app.optim.select_history(d);
            vec![]
        }
        Action::FocusSection(d) => {
            app.section_focus = (app.section_focus as i32 + d).rem_euclid(4) as usize;
            vec![]
        }
        Action::Save => match app.path.clone() {
            Some(path) => match super::recover::save_effect(app, path, None) {
                Ok(e) => vec![e],
                Err(why) => {
                    app.say(Level::Error, why);
                    vec![]
                }
            },
            None => apply_action(app, Action::StartSaveAs),
        },
        Action::StartSaveAs => {
            let text = app.path.as_ref().and_then(|p| p.file_name()).map_or_else(
                || format!("{}.toml", app.session.name),
                |n| n.to_string_lossy().into(),
            );
            app.prompt = Some(Prompt::SaveAs { text });
            vec![]
        }
        Action::StartOpen => vec![Effect::ListSessions(app.sessions_dir.clone())],
        Action::StartExport => {
            super::export::start(app);
            vec![]
        }
        Action::Exported(result) => {
            super::export::finished(app, result);
            vec![]
        }
        Action::PromptChar(_)
        | Action::PromptEdit(_)
        | Action::PromptPaste(_)
        | Action::PromptBackspace
        | Action::PromptAccept
        | Action::PromptCancel
        | Action::PromptMove(_) => super::prompt::handle(app, action),
        Action::Start => start(app, true),
        Action::RunFinished {
            generation,
            reference,
            result,
            ms,
        } => {
            finished(app, generation, reference, result, ms);
            vec![]
        }
        Action::SessionFiles(files) if files.is_empty() => {
            app.say(
                Level::Error,
                format!("no session files in {}", app.sessions_dir.display()),
            );
            vec![]
        }
        Action::SessionFiles(files) => {
            app.prompt = Some(Prompt::Open { files, selected: 0 });
            vec![]
        }
        Action::Opened(l) => super::files::opened(app, l),
        Action::ExternalEdit(l) => super::files::external_edit(app, l),
        Action::ProfileChanged(p) => {
            app.say(
                Level::Info,
                format!("{} changed on disk: re-running", p.display()),
            );
            changed_with(app, true)
        }
        Action::Saved {
            path,
            result,
            stamp,
        } => super::files::saved(app, path, result, stamp),
        Action::SaveTargetExists { path, text } => {
            app.say(
                Level::Error,
                format!("{} exists: overwrite? y/n", path.display()),
            );
            app.prompt = Some(Prompt::ConfirmOverwrite { path, text });
            vec![]
        }
        Action::RecoveryFound(list) => super::recover::found(app, list),
        Action::LockedBy(holder) => {
            super::recover::locked(app, holder);
            vec![]
        }
        Action::SaveConflict { path, why } => {
            super::recover::save_conflict(app, path, why);
            vec![]
        }
        Action::PromptChoose(c) => super::recover::choose(app, c),
        Action::Reloaded(l) => match l.result {
            Ok((session, _)) => super::recover::reload(app, session, l.stamp, true),
            Err(why) => {
                app.say(Level::Error, format!("cannot reload: {why}"));
                vec![]
            }
        },
    }
}

fn go_view(app: &mut App, by: i32) -> Vec<Effect> {
    let i = View::ALL.iter().position(|&v| v == app.view).unwrap_or(0) as i32;
    update(
        app,
        Action::GoView(((i + by) % View::ALL.len() as i32) as usize),
    )
}

/// Applies an edit of the session as one undo step.
pub(super) fn edit(app: &mut App, f: impl FnOnce(&mut Session)) -> Vec<Effect> {
    let before = app.session.clone();
    f(Arc::make_mut(&mut app.session));
    if app.session == before {
        return vec![];
    }
    let design_edited = before.crossing != app.session.crossing;
    app.undo.push(before);
    if app.undo.len() > MAX_UNDO {
        app.undo.remove(0);
    }
    app.redo.clear();
    let fx = changed(app);
    if design_edited {
        super::simulated::say_design_edit(app);
    }
    fx
}

/// Sets a sleeper cell (one undo step); `None`: the case's pad, or no USP.
fn set_sleeper(app: &mut App, c: super::SleeperCell, v: Option<f64>) -> Vec<Effect> {
    let Ok(panel) = app.fe.panel.clone() else {
        app.say(
            Level::Error,
            "the FE case cannot be read: no sleepers to edit".into(),
        );
        return vec![];
    };
    edit(app, |s| fe::set_cell(s, &panel, c, v))
}

fn undo_redo(app: &mut App, undo: bool) -> Vec<Effect> {
    let (from, to) = if undo {
        (&mut app.undo, &mut app.redo)
    } else {
        (&mut app.redo, &mut app.undo)
    };
    let Some(s) = from.pop() else {
        app.say(
            Level::Info,
            format!("nothing to {}", if undo { "undo" } else { "redo" }),
        );
        return vec![];
    };
    to.push(std::mem::replace(&mut app.session, s));
    changed(app)
}

/// The session changed: the recovery file; when the design model's inputs changed, a new
/// generation, derived state and a run (or why not); when the FE inputs changed, an FE run.
pub(super) fn changed(app: &mut App) -> Vec<Effect> {
    changed_with(app, false)
}

/// [`changed`]; `force`: re-run the design even if the session's design inputs are the same
/// (a profile file changed on disk).
fn changed_with(app: &mut App, force: bool) -> Vec<Effect> {
    let text = app.refresh_dirty();
    let mut fx = Vec::new();
    if app.dirty {
        fx.extend(text.map(|t| Effect::WriteRecovery(recovery_text_of(app, &t))));
    } else {
        fx.push(Effect::DeleteRecovery);
    }
    if force || app.design_inputs_changed() {
        app.generation += 1;
        app.refresh_design();
        fx.extend(run_current(app));
    }
    fx.extend(fe::changed(app, false));
    fx.extend(super::grind::changed(app, false));
    fx.extend(super::simulated::changed(app, force));
    app.optim.refresh(&app.session.history);
    fx
}

fn run_current(app: &mut App) -> Option<Effect> {
    app.design_key = Some(frogbench_study::run::key::design_run_key(&app.session));
    if let Some(why) = &app.design_error {
        app.run = RunStatus::Failed {
            why: format!("not run, invalid design: {why}"),
        };
        return None;
    }
    app.run = RunStatus::Running {
        generation: app.generation,
    };
    Some(Effect::Run(
        app.generation,
        Box::new(RunRequest {
            session: app.session.clone(),
            base: app.base.clone(),
            grid: app.grid,
            model: app.model,
        }),
    ))
}

/// Runs the reference and the design and watches the files.
pub(super) fn start(app: &mut App, with_reference: bool) -> Vec<Effect> {
    let mut fx = if with_reference {
        run_design_and_reference(app)
    } else {
        run_current(app).into_iter().collect()
    };
    if with_reference {
        fx.extend(fe::changed(app, true));
        fx.extend(super::grind::changed(app, true));
        fx.extend(super::simulated::changed(app, true));
    }
    fx.push(Effect::Watch(app.watched_files()));
    fx
}

/// Runs the reference design and the design with the current model (not the FE model).
pub(super) fn run_design_and_reference(app: &mut App) -> Vec<Effect> {
    app.reference_generation += 1;
    let session = app.reference_run_session();
    let mut fx = vec![Effect::RunReference(
        app.reference_generation,
        Box::new(RunRequest {
            session,
            base: app.base.clone(),
            grid: app.grid,
            model: app.model,
        }),
    )];
    fx.extend(run_current(app));
    fx
}

fn finished(
    app: &mut App,
    generation: u64,
    reference: bool,
    result: Result<Arc<RunResult>, String>,
    ms: u64,
) {
    if reference {
        if generation != app.reference_generation {
            return;
        }
        match result {
            Ok(r) => {
                app.reference_result = Some(r);
                app.refresh_reference();
            }
            Err(why) => app.say(Level::Error, format!("reference run failed: {why}")),
        }
    } else {
        if generation != app.generation {
            return; // an older design: the latest request is on its way
        }
        match result {
            Ok(r) => {
                app.result = Some(r);
                app.result_generation = generation;
                app.run = RunStatus::Done { ms };
            }
            Err(why) => app.run = RunStatus::Failed { why },
        }
    }
    app.refresh_results();
}

impl App {
    /// The session with the reference design (and the track and vehicle settings as loaded;
    /// the FE case without per-sleeper edits, the FE model's reference).
    pub fn reference_session(&self) -> &Session {
        &self.reference_input
    }

    /// The session the reference run simulates, as `run::assess` runs it (one rule,
    /// [`frogbench_study::run::assess::reference_session`]): the session's reference design,
    /// or the session as loaded when it is its own reference (its measured crossing included).
    pub fn reference_run_session(&self) -> Arc<Session> {
        if self.reference_is_other {
            let mut s = (*self.reference_input).clone();
            s.profiles.measured_crossing.clear();
            Arc::new(s)
        } else {
            self.reference_input.clone()
        }
    }

    /// The files to watch: the session file and the profile files it names.
    pub fn watched_files(&self) -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> = self.path.iter().cloned().collect();
        for (_, r) in self.session.profile_refs() {
            if let Some(p) = &r.path {
                v.push(resolve(&self.base, p));
            }
        }
        v
    }
}
