//! The workbench state and its pure update: `update(&mut App, Action) -> Vec<Effect>`.
//!
//! Nothing here touches the terminal, the file system or a thread: keys arrive as [`Key`]
//! values (converted by `tui`), file contents and run results arrive as actions, and whatever
//! must happen outside (start a run, write a file, watch a path) leaves as an [`Effect`]. The
//! `ui` draws a frame from `&App`.

mod action;
mod apply;
pub mod bounds;
pub mod export;
pub mod fe;
pub mod fields;
mod files;
pub mod grind;
pub mod inspect;
pub mod keys;
mod keytable;
pub mod line;
pub mod log;
pub mod num;
pub mod optim;
pub mod problem;
mod prompt;
pub mod recover;
mod select;
pub mod simulated;
mod update;
pub mod views;

pub use fe::{FeState, SleeperCell, SleeperColumn};
pub use fields::{Field, FieldGroup, FIELDS};
pub use grind::GrindState;
pub use keys::{action_for_key, Binding, Key, KeyCode};
pub use line::{Edit, LineEdit};
pub use log::LogEntry;
pub use optim::{HistoryEntry, OptimState, Running};
pub use recover::{FileStamp, Recovered};
pub use select::Target;
pub use simulated::SimulatedState;
pub use update::{recovery_text, update, Action, Effect, Loaded, MAX_UNDO, RECOVERY_HEADER};
pub use views::choice_label;

use frogbench_models::geometry::{Constraint, Crossing};
use frogbench_study::design::{constraints as design_constraints, CrossingDesign};
use frogbench_study::run::key::{design_run_key, session_key, text_key, InputKey};
use frogbench_study::run::{constraints, objectives, ModelKind, Objective, RunResult, XGrid};
use frogbench_study::session::Session;
use std::path::PathBuf;
use std::sync::Arc;

/// The views of the workbench.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Cross-sections, height profile, pressure along x, objectives and constraints.
    Design,
    /// Moving-track pad and ballast settings; the FE track model's per-sleeper table.
    Track,
    /// Optimisation history.
    Optimisation,
}

impl View {
    /// All views in tab order.
    pub const ALL: [View; 3] = [View::Design, View::Track, View::Optimisation];

    /// The tab title.
    pub fn title(self) -> &'static str {
        match self {
            View::Design => "1 Design",
            View::Track => "2 Track",
            View::Optimisation => "3 Optimisation",
        }
    }
}

/// State of the background run of the current design.
#[derive(Debug, Clone, PartialEq)]
pub enum RunStatus {
    /// Nothing asked yet.
    Idle,
    /// A run of `generation` is queued or running.
    Running {
        /// The generation asked for.
        generation: u64,
    },
    /// The last run finished.
    Done {
        /// Its duration, ms.
        ms: u64,
    },
    /// The last run failed, or the design is invalid and was not run.
    Failed {
        /// Why (the engine's error text).
        why: String,
    },
}

/// A modal prompt over the views.
#[derive(Debug, Clone, PartialEq)]
pub enum Prompt {
    /// Typing an exact value for a field or a sleeper cell.
    Value {
        /// What the value is for.
        target: Target,
        /// Text typed so far (pre-filled with the current value).
        text: String,
        /// The text is still the pre-filled value: the first character typed replaces it
        /// (Backspace edits it instead).
        fresh: bool,
    },
    /// Typing the cross-section distances, mm, separated by spaces.
    Sections {
        /// Text typed so far.
        text: String,
    },
    /// Typing the path of an optimisation history file (TOML) to open.
    HistoryFile {
        /// Text typed so far.
        text: String,
    },
    /// Typing the path to export the design's templates to (the extension is the format).
    Export {
        /// Text typed so far.
        text: String,
    },
    /// Typing a file name to save as (in the sessions folder).
    SaveAs {
        /// Text typed so far.
        text: String,
    },
    /// Choosing a session file to open.
    Open {
        /// The files offered.
        files: Vec<PathBuf>,
        /// The highlighted one.
        selected: usize,
    },
    /// Unsaved work was found in a recovery file: `y` restore, `n` discard, `Esc` later.
    Restore {
        /// The recovered work.
        found: Box<Recovered>,
        /// Further recovery files of this session, offered next.
        more: Vec<Recovered>,
    },
    /// The session file is held by another workbench: `y` read-only, `q` quit.
    Locked {
        /// Who holds it ("pid N on HOST").
        holder: String,
    },
    /// The session file changed on disk while there are unsaved edits: `k` keep mine, `r`
    /// reload the file's version, `Esc` decide when saving.
    ExternalConflict {
        /// The file's new version.
        session: Box<Session>,
        /// Its stamp.
        stamp: Option<FileStamp>,
    },
    /// The session file changed on disk since it was loaded: `o` overwrite, `r` reload, `a`
    /// save as.
    SaveConflict {
        /// The file.
        path: PathBuf,
        /// What changed.
        why: String,
    },
    /// Quit with unsaved changes?
    ConfirmQuit,
    /// The save-as file exists (and is not the session's own): `y` overwrites it, any other
    /// key goes back to the save-as prompt with the name typed.
    ConfirmOverwrite {
        /// The file.
        path: PathBuf,
        /// The name typed in the save-as prompt.
        text: String,
    },
    /// Open another session file with unsaved changes: `s` save then open, `d` discard them
    /// and open, `Esc` stay.
    ConfirmOpen {
        /// The file to open.
        path: PathBuf,
    },
}

/// How important a status message is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Information.
    Info,
    /// Something went wrong (shown with "!" as well as in colour).
    Error,
}

/// The whole workbench state.
#[derive(Debug, Clone)]
pub struct App {
    /// The session being edited (shared with the undo stack and the runs asked: an edit
    /// clones it once, copy on write).
    pub session: Arc<Session>,
    /// The session the reference is read from: the session as loaded with its reference
    /// design ([`reference_for`]) and without FE sleeper edits. A reset goes back to it; the
    /// reference run simulates it ([`App::reference_run_session`]).
    pub reference_input: Arc<Session>,
    /// The reference design is another design than the loaded session's own (its
    /// `run.reference_design`): the reference run simulates that design, not the session's
    /// measured crossing.
    pub reference_is_other: bool,
    /// The file it is saved to; `None` for the embedded default until saved.
    pub path: Option<PathBuf>,
    /// Folder of session files (open, save-as, recovery file).
    pub sessions_dir: PathBuf,
    /// Folder that the session's relative profile paths start from.
    pub base: PathBuf,
    /// The reference design (see [`reference_for`]).
    pub reference: CrossingDesign,
    /// The key ([`session_key`]) of the session as it is in its file (as loaded or last
    /// saved): what "no unsaved changes" means; `None` when unknown (restored work of another
    /// file).
    pub saved_key: Option<InputKey>,
    /// Unsaved changes: the session's key differs from `saved_key`.
    pub dirty: bool,
    /// The view shown.
    pub view: View,
    /// Index of the selected field among the view's fields.
    pub selected: usize,
    /// Distances of the cross-sections shown, mm from TP.
    pub sections_mm: [f64; 4],
    /// The cross-section shown first when not all fit.
    pub section_focus: usize,
    /// Undo and redo stacks of session snapshots.
    pub undo: Vec<Arc<Session>>,
    /// See `undo`.
    pub redo: Vec<Arc<Session>>,
    /// Generation of the design on screen (increases with every change).
    pub generation: u64,
    /// Generation of the reference run asked for last.
    pub reference_generation: u64,
    /// The background run.
    pub run: RunStatus,
    /// The last good result (may be stale).
    pub result: Option<Arc<RunResult>>,
    /// The generation of the design state [`Self::result`] belongs to.
    pub result_generation: u64,
    /// The reference design's result.
    pub reference_result: Option<Arc<RunResult>>,
    /// `resolve()` error of the current design, if invalid.
    pub design_error: Option<String>,
    /// The current parametric design's geometry (drawn and edited), if valid. The crossing
    /// the runs simulate is [`App::simulated`]: this design, or the session's measured
    /// crossing.
    pub crossing: Option<Arc<Crossing>>,
    /// The reference design's geometry.
    pub reference_crossing: Option<Arc<Crossing>>,
    /// Constraints of the simulated crossing (with the last result): the parametric design's,
    /// or the measured crossing's for a session that simulates one.
    pub constraints: Vec<Constraint>,
    /// Constraints of the reference design (with its result).
    pub reference_constraints: Vec<Constraint>,
    /// Objectives of the last result against the reference.
    pub objectives: Vec<Objective>,
    /// Modal prompt, if any.
    pub prompt: Option<Prompt>,
    /// Help overlay shown.
    pub help: bool,
    /// Last status message (the status line shows it for `log::STATUS_SECS`).
    pub message: Option<(Level, String)>,
    /// Every message said, oldest first (the message log, `!`).
    pub log: Vec<LogEntry>,
    /// The message log overlay shown, scrolled up by this many messages from the latest.
    pub log_view: Option<usize>,
    /// The time as last told by the `tui` ([`Action::Tick`]), s since the Unix epoch.
    pub now: f64,
    /// The cursor and selection of the text prompt open.
    pub line: LineEdit,
    /// The chart inspector of the design view, when on (`i`).
    pub inspect: Option<inspect::Inspector>,
    /// Set when the workbench should end.
    pub quit: bool,
    /// The session file is held by another workbench (who: "pid N on HOST"): no saves to it.
    pub read_only: Option<String>,
    /// The session file as this workbench last read or wrote it (what a save expects to find).
    pub disk: Option<FileStamp>,
    /// Grid of the runs.
    pub grid: XGrid,
    /// The model of the design runs (a workbench setting, not saved in the session).
    pub model: ModelKind,
    /// The FE track model's sleepers, runs and results (track view).
    pub fe: FeState,
    /// The optimisation histories (optimisation view).
    pub optim: OptimState,
    /// The grinding plan against the session's measured crossing.
    pub grind: GrindState,
    /// The crossing the session simulates (the design, or its measured crossing).
    pub simulated: SimulatedState,
    /// The key of what the last design run was asked with ([`design_run_key`]: the session
    /// without the FE-only parts), to re-run the design only when it changed.
    pub design_key: Option<InputKey>,
    /// The session file to open once the save under way has succeeded (save, then open).
    pub pending_open: Option<PathBuf>,
    /// The problem panel shown (`P`, [`problem::panel`]).
    pub problem_panel: bool,
    /// The history point the design was last set to, if any ([`problem::Applied`]).
    pub applied: Option<problem::Applied>,
}

/// The reference design of a session, drawn dashed and run beside the design: the study
/// layer's one rule ([`frogbench_study::run::assess::compared_design`]: the session's
/// `run.reference_design` built by its construction rules, else the design as loaded).
pub fn reference_for(session: &Session) -> CrossingDesign {
    frogbench_study::run::assess::compared_design(session)
}

impl App {
    /// A workbench on `session` (loaded from `path`, if any).
    pub fn new(session: Session, path: Option<PathBuf>, sessions_dir: PathBuf) -> App {
        let base = path
            .as_ref()
            .and_then(|p| p.parent())
            .filter(|d| !d.as_os_str().is_empty())
            .map_or_else(|| PathBuf::from("."), |d| d.to_path_buf());
        let reference = reference_for(&session);
        let reference_is_other = frogbench_study::run::assess::reference_of(&session)
            .ok()
            .flatten()
            .is_some();
        let mut reference_input = session.clone();
        reference_input.crossing = reference.clone();
        reference_input.track.fe_sleepers.clear();
        let fe = FeState::new(&session);
        let mut optim = OptimState::default();
        optim.refresh(&session.history);
        let mut app = App {
            fe,
            optim,
            grind: GrindState::default(),
            simulated: SimulatedState {
                reading: frogbench_study::run::inputs::simulates_measured(&session),
                source: simulated::source(&session),
                ..SimulatedState::default()
            },
            model: ModelKind::QuasiStatic,
            design_key: None,
            pending_open: None,
            problem_panel: false,
            applied: None,
            reference_crossing: reference.crossing().ok().map(Arc::new),
            reference,
            reference_input: Arc::new(reference_input),
            reference_is_other,
            saved_key: Some(session_key(&session)),
            session: Arc::new(session),
            path,
            sessions_dir,
            base,
            dirty: false,
            view: View::Design,
            selected: 0,
            sections_mm: [150.0, 300.0, 600.0, 900.0],
            section_focus: 0,
            undo: Vec::new(),
            redo: Vec::new(),
            generation: 0,
            reference_generation: 0,
            run: RunStatus::Idle,
            result: None,
            result_generation: 0,
            reference_result: None,
            design_error: None,
            crossing: None,
            constraints: Vec::new(),
            reference_constraints: Vec::new(),
            objectives: Vec::new(),
            prompt: None,
            help: false,
            message: None,
            log: Vec::new(),
            log_view: None,
            now: 0.0,
            line: LineEdit::default(),
            inspect: None,
            quit: false,
            read_only: None,
            disk: None,
            grid: XGrid::fast(),
        };
        app.refresh_design();
        app.refresh_reference();
        app
    }

    /// Takes `saved` as the session in its file: "unsaved" compares with it from now on.
    pub(crate) fn mark_saved(&mut self, saved: &Session) {
        self.saved_key = Some(session_key(saved));
        self.refresh_dirty();
    }

    /// Recomputes [`App::dirty`]: the session differs from the one in its file.
    /// Returns the session's text (`Session::to_toml`) the key was taken of, for the recovery
    /// file: the session is serialised once per change.
    pub(crate) fn refresh_dirty(&mut self) -> Option<String> {
        let text = self.session.to_toml().ok();
        let key = text
            .as_deref()
            .map_or_else(|| session_key(&self.session), text_key);
        self.dirty = self.saved_key != Some(key);
        text
    }

    /// Whether the design run's inputs differ from those of the last run asked.
    pub(crate) fn design_inputs_changed(&self) -> bool {
        self.design_key != Some(design_run_key(&self.session))
    }

    /// The session to change in place (cloned first when the undo stack or a run shares it:
    /// copy on write). A change through it is no undo step and asks for no run: edits go
    /// through the update's `edit`.
    pub fn session_mut(&mut self) -> &mut Session {
        Arc::make_mut(&mut self.session)
    }

    /// Display name of the session file (or "embedded default").
    pub fn file_name(&self) -> String {
        self.path
            .as_ref()
            .and_then(|p| p.file_name())
            .map_or_else(|| "embedded default".into(), |n| n.to_string_lossy().into())
    }

    /// The fields of the current view that apply to the session.
    pub fn fields(&self) -> Vec<&'static Field> {
        match self.view {
            View::Design => {
                fields::applicable(&self.session, &[FieldGroup::Nose, FieldGroup::Crossing])
            }
            View::Track => fields::applicable(&self.session, &[FieldGroup::Track]),
            View::Optimisation => Vec::new(),
        }
    }

    /// Whether the result on screen belongs to an older design.
    pub fn result_is_stale(&self) -> bool {
        self.result
            .as_ref()
            .is_some_and(|_| self.result_generation != self.generation)
    }

    /// Recomputes what derives from the design: validity, geometry, constraints, objectives.
    pub(crate) fn refresh_design(&mut self) {
        match self.session.crossing.crossing() {
            Ok(c) => {
                self.crossing = Some(Arc::new(c));
                self.design_error = None;
            }
            Err(e) => {
                self.crossing = None;
                self.design_error = Some(e.to_string());
            }
        }
        grind::replan(self);
        simulated::refresh(self);
        self.refresh_results();
    }

    /// Recomputes the reference design's constraints (with its result, when there is one).
    pub(crate) fn refresh_reference(&mut self) {
        let geo = self
            .reference_crossing
            .as_deref()
            .map(|c| c as &dyn frogbench_models::geometry::CrossingGeometry);
        let r = self.reference_result.as_deref();
        self.reference_constraints = constraints(design_constraints(&self.reference), geo, r);
    }

    /// Recomputes objectives and constraints from the results held.
    pub(crate) fn refresh_results(&mut self) {
        let fresh = self
            .result
            .as_deref()
            .filter(|_| self.result_generation == self.generation);
        let geo = self.simulated.geometry();
        self.constraints = constraints(self.simulated.constraints(), geo.as_deref(), fresh);
        // Compare only with the reference run of the same model.
        let reference = self
            .reference_result
            .as_deref()
            .filter(|r| Some(r.model) == self.result.as_deref().map(|r| r.model));
        self.objectives = self
            .result
            .as_deref()
            .map(|r| objectives(r, reference))
            .unwrap_or_default();
    }
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_export;
#[cfg(test)]
mod tests_files;
#[cfg(test)]
mod tests_grind;
#[cfg(test)]
mod tests_inspect;
#[cfg(test)]
mod tests_labels;
#[cfg(test)]
mod tests_problem;
#[cfg(test)]
mod tests_prompt;
#[cfg(test)]
mod tests_recover;
#[cfg(test)]
mod tests_run;
#[cfg(test)]
mod tests_simulated;
#[cfg(test)]
mod tests_views;
