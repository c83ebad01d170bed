//! What can happen to the workbench ([`Action`]) and what the outside world must do after an
//! update ([`Effect`]).

use super::export::ExportRequest;
use super::recover::{FileStamp, Recovered};
use frogbench_models::track::fe::FeRunResult;
use frogbench_optim::{History, IterationRecord};
use frogbench_study::problems::{OptimiseRequest, Optimised};
use frogbench_study::run::fe::{FePanel, FeRequest};
use frogbench_study::run::{RunRequest, RunResult};
use frogbench_study::session::Session;
use std::path::PathBuf;
use std::sync::Arc;

/// A session file read by `tui`: the path and the session or why it could not be read.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The file.
    pub path: PathBuf,
    /// The session and its load warnings, or the error text.
    pub result: Result<(Session, Vec<String>), String>,
    /// The file's stamp when it was read.
    pub stamp: Option<FileStamp>,
    /// Another workbench holds the file (who), when it was opened.
    pub held_by: Option<String>,
}

/// Everything that can happen to the workbench: keys (through the bindings) and the answers
/// of the outside world.
#[derive(Debug, Clone)]
pub enum Action {
    /// Show or hide the help overlay.
    ToggleHelp,
    /// Show or hide the problem panel: whose objective, weights and constraints the values
    /// on screen are.
    ToggleProblem,
    /// Quit (asks first when there are unsaved changes).
    Quit,
    /// Next view.
    NextView,
    /// Previous view.
    PrevView,
    /// Go to the view with this index in [`View::ALL`].
    GoView(usize),
    /// Move the field selection by this many rows.
    Select(i32),
    /// A click selected row `row` of a table of `view` (ignored when another view or a
    /// prompt is shown by now).
    SelectRow {
        /// The view the table was drawn in.
        view: super::View,
        /// Which table.
        rows: super::views::Rows,
        /// The row, from 0.
        row: usize,
    },
    /// Step the selected field.
    Step {
        /// Increase (else decrease).
        up: bool,
        /// Coarse step (else fine).
        coarse: bool,
    },
    /// Open the prompt to type an exact value.
    StartTyping,
    /// Undo the last change.
    Undo,
    /// Redo.
    Redo,
    /// Reset the selected field to the reference.
    ResetField,
    /// Reset the design (and track settings) to the reference.
    ResetAll,
    /// Open the prompt for the cross-section distances.
    EditSections,
    /// Show the next (+1) or previous (-1) cross-section first.
    FocusSection(i32),
    /// Save to the session's file (save-as when it has none).
    Save,
    /// Open the save-as prompt.
    StartSaveAs,
    /// List the session files to open.
    StartOpen,
    /// A character typed into a prompt.
    PromptChar(char),
    /// Backspace in a prompt.
    PromptBackspace,
    /// A cursor movement or deletion in a prompt (readline keys).
    PromptEdit(super::line::Edit),
    /// Text pasted into a prompt (bracketed paste).
    PromptPaste(String),
    /// The time now, s since the Unix epoch (sent by the `tui` before every other action and
    /// while idle, so that status messages clear and log entries carry their time).
    Tick(f64),
    /// Show or hide the message log.
    ToggleLog,
    /// Switch the design view's chart inspector on or off.
    ToggleInspect,
    /// Move the inspector's cursor by this many samples.
    InspectMove(i64),
    /// Show or hide the inspector's numbers as a table.
    InspectTable,
    /// Scroll the message log by this many messages (positive: older).
    LogScroll(i32),
    /// Accept the prompt.
    PromptAccept,
    /// Cancel the prompt.
    PromptCancel,
    /// Move the selection in a list prompt.
    PromptMove(i32),
    /// A letter chosen in a dialog (restore, read-only, conflicts).
    PromptChoose(char),
    /// The workbench starts: run the reference and the design, watch the files.
    Start,
    /// A background run finished.
    RunFinished {
        /// The request's generation.
        generation: u64,
        /// A run of the reference design (else of the design on screen).
        reference: bool,
        /// The result or why it failed.
        result: Result<Arc<RunResult>, String>,
        /// Duration, ms.
        ms: u64,
    },
    /// Switch the design runs between the quasi-static and the dynamic model.
    ToggleModel,
    /// Switch the FE track's wheel input between the case's trajectory and the session's
    /// design (`track.fe_wheel_input`; one undo step).
    ToggleWheelInput,
    /// Apply the selected iteration's best point to the design (optimisation view).
    ApplyIteration,
    /// Open the prompt for the path of a history file (optimisation view).
    StartOpenHistory,
    /// Start the chosen optimisation in the background, or ask the running one to stop.
    ToggleOptimisation,
    /// Switch where the optimisation's first start is: the session's design or the reference.
    ToggleStart,
    /// Choose the next problem (and, for problem IV, variant) the start key runs.
    CycleProblem,
    /// The background optimisation built its problem: a history without iterations naming
    /// the problem, its variables and its constraints.
    OptimisationStarted(Box<History>),
    /// An iteration of the background optimisation finished.
    OptimisationProgress(Box<IterationRecord>),
    /// The background optimisation finished (its entry and the best session) or failed.
    OptimisationFinished(Result<Box<Optimised>, String>),
    /// A background FE track run finished.
    FeRunFinished {
        /// The request's generation.
        generation: u64,
        /// A run of the unedited case (the reference).
        reference: bool,
        /// The result or why it failed.
        result: Result<Arc<FeRunResult>, String>,
        /// Duration, ms.
        ms: u64,
    },
    /// The session's FE case file was read (answer to [`Effect::ReadFeCase`]).
    FeCaseRead {
        /// The `track.fe_case` that was read.
        fe_case: String,
        /// Its crossing panel (without the session's edits) or why it could not be read.
        result: Result<Arc<FePanel>, String>,
    },
    /// The measured crossing a grinding plan starts from was read (answer to
    /// [`Effect::ReadGrindFrom`]).
    GrindFromRead {
        /// The slice sets that were read.
        source: Vec<frogbench_study::session::ProfileRef>,
        /// The crossing with what was detected per slice set, or why it could not be read.
        result: Result<
            (
                Arc<frogbench_models::geometry::MeasuredCrossing>,
                Vec<String>,
            ),
            String,
        >,
    },
    /// The measured crossing the session simulates was read (answer to
    /// [`Effect::ReadMeasuredCrossing`]).
    MeasuredCrossingRead {
        /// The slice sets that were read.
        source: Vec<frogbench_study::session::ProfileRef>,
        /// The crossing, or why it could not be read.
        result: Result<Arc<frogbench_models::geometry::MeasuredCrossing>, String>,
    },
    /// A history file was read (answer to [`Effect::ReadHistory`]).
    HistoryRead {
        /// The file.
        path: PathBuf,
        /// Its text or why it could not be read.
        result: Result<String, String>,
    },
    /// The session files found in the sessions folder.
    SessionFiles(Vec<PathBuf>),
    /// A session file was opened.
    Opened(Loaded),
    /// The session file changed on disk and was read again.
    ExternalEdit(Loaded),
    /// A profile file named by the session changed on disk.
    ProfileChanged(PathBuf),
    /// Open the export prompt.
    StartExport,
    /// An export finished: what was written, or why not.
    Exported(Result<Box<super::export::ExportDone>, String>),
    /// A save finished.
    Saved {
        /// The file.
        path: PathBuf,
        /// The saved session (with refreshed checksums) or why saving failed.
        result: Result<Box<Session>, String>,
        /// The file's stamp after the save.
        stamp: Option<FileStamp>,
    },
    /// A save-as was not done: the file exists and is not the session's own (answer to an
    /// [`Effect::Save`] with `confirm`).
    SaveTargetExists {
        /// The file.
        path: PathBuf,
        /// The name typed in the save-as prompt.
        text: String,
    },
    /// Unsaved work of workbenches that ended without saving, for the session open now.
    RecoveryFound(Vec<Recovered>),
    /// The session file is held by another workbench (who).
    LockedBy(String),
    /// A save was not done: the file changed on disk since it was read.
    SaveConflict {
        /// The file.
        path: PathBuf,
        /// What changed.
        why: String,
    },
    /// The session file was read again on request (the reload of a conflict).
    Reloaded(Loaded),
}

/// What the outside world must do after an update.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Run the design on screen in the background (replaces any queued request): the
    /// generation of the design state it was built from, and the request.
    Run(u64, Box<RunRequest>),
    /// Run the reference design in the background (its generation, the request).
    RunReference(u64, Box<RunRequest>),
    /// Run the FE track model on the session's sleepers in the background (latest wins): the
    /// generation of the FE inputs, and the request.
    RunFe(u64, Box<FeRequest>),
    /// Run the FE track model on the unedited case (the reference; its generation, the
    /// request).
    RunFeReference(u64, Box<FeRequest>),
    /// Read the FE case file of this session (answered by [`Action::FeCaseRead`]).
    ReadFeCase {
        /// The session (its `track.fe_case`).
        session: Arc<Session>,
        /// Folder a relative `track.fe_case` starts from.
        base: PathBuf,
    },
    /// Read the measured crossing this session grinds from (answered by
    /// [`Action::GrindFromRead`]).
    ReadGrindFrom {
        /// The session (its `profiles.grind_from` or `profiles.measured_crossing`).
        session: Arc<Session>,
        /// Folder relative slice-set paths start from.
        base: PathBuf,
    },
    /// Read the measured crossing this session simulates (answered by
    /// [`Action::MeasuredCrossingRead`]).
    ReadMeasuredCrossing {
        /// The session (its `profiles.measured_crossing`).
        session: Arc<Session>,
        /// Folder relative slice-set paths start from.
        base: PathBuf,
    },
    /// Read this history file (answered by [`Action::HistoryRead`]).
    ReadHistory(PathBuf),
    /// Write this export (answered by [`Action::Exported`]).
    Export(Box<ExportRequest>),
    /// Run this optimisation in the background (answered by [`Action::OptimisationStarted`], [`Action::OptimisationProgress`]
    /// and [`Action::OptimisationFinished`]).
    StartOptimisation(Box<OptimiseRequest>),
    /// Ask the background optimisation to stop after its current iteration.
    StopOptimisation,
    /// Save the session atomically to the file (keeping the file's comments and layout).
    Save {
        /// The file.
        path: PathBuf,
        /// What to save.
        session: Arc<Session>,
        /// The stamp the file must still have (else [`Action::SaveConflict`]); `None`: write
        /// whatever is there.
        expect: Option<FileStamp>,
        /// A save-as to another file than the session's own: when the file exists, do not
        /// write it but answer [`Action::SaveTargetExists`] with this text (the name typed,
        /// given back to the save-as prompt); `None`: write it.
        confirm: Option<String>,
    },
    /// Remove this recovery file of another (ended) workbench: restored or discarded.
    DeleteRecoveryFile(PathBuf),
    /// Read the session file again (answered by [`Action::Reloaded`]).
    Reload(PathBuf),
    /// Look for recovery files of the session open now (answered by
    /// [`Action::RecoveryFound`]).
    FindRecovery,
    /// Write the recovery file (atomically) with this text.
    WriteRecovery(String),
    /// Remove this workbench's recovery file.
    DeleteRecovery,
    /// List the session files of this folder (answered by [`Action::SessionFiles`]).
    ListSessions(PathBuf),
    /// Read this session file (answered by [`Action::Opened`]).
    Open(PathBuf),
    /// Watch exactly these files from now on.
    Watch(Vec<PathBuf>),
    /// End the event loop.
    Quit,
}
