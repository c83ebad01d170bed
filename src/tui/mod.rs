//! The terminal side of the workbench: owns the terminal, the event loop, the background
//! worker and the file watcher. Input -> Action -> `app::update` -> effects (run, save,
//! watch...) -> actions -> redraw, only when something changed.

mod fault;
mod file_jobs;
pub(crate) mod files;
mod input;
mod jobs;
pub mod lock;
mod loop_files;
pub mod recovery;
mod signals;
mod terminal;
mod watcher;

pub use files::sessions_dir;
pub use recovery::RECOVERY_DIR;
pub use terminal::{restore, TerminalGuard};

use crate::app::{action_for_key, update, Action, App, Effect, Level};
use crate::ui::{self, Theme};
use frogbench_jobs::worker::Worker;
use frogbench_models::track::fe::FeRunResult;
use frogbench_optim::{History, IterationRecord};
use frogbench_study::problems::{OptimiseRequest, Optimised, Progress};
use frogbench_study::run::fe::FePanel;
use frogbench_study::run::{ModelKind, Models, RunModel, RunResult};
use frogbench_study::session::Session;
use ratatui::crossterm::event::{self, Event};
use std::collections::{BTreeMap, VecDeque};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError, Sender};
use std::sync::Arc;
use std::time::{Duration, Instant};
use watcher::FileWatcher;

/// Quiet time after a file event before the file is read (editors write in several steps).
const DEBOUNCE: Duration = Duration::from_millis(150);

/// What arrives at the event loop.
#[derive(Debug)]
pub enum Msg {
    /// A terminal event.
    Term(Event),
    /// A background run finished.
    RunDone {
        /// Its generation.
        generation: u64,
        /// A reference run.
        reference: bool,
        /// The result or why it failed.
        result: Result<Arc<RunResult>, String>,
        /// Duration, ms.
        ms: u64,
    },
    /// A background FE track run finished.
    FeDone {
        /// Its generation.
        generation: u64,
        /// A reference run (the unedited case).
        reference: bool,
        /// The result or why it failed.
        result: Result<Arc<FeRunResult>, String>,
        /// Duration, ms.
        ms: u64,
    },
    /// The background optimisation built its problem (a history without iterations).
    OptimStarted(Box<History>),
    /// An iteration of the background optimisation finished.
    OptimProgress(Box<IterationRecord>),
    /// The background optimisation finished or failed.
    OptimDone(Result<Box<Optimised>, String>),
    /// A file read or export on its own thread finished: its action.
    FileDone(Box<Action>),
    /// A file read or export on its own thread failed unexpectedly (what it was doing).
    FileFailed(String),
    /// A watched file changed.
    FileChanged(PathBuf),
    /// The input thread stopped (terminal gone).
    InputClosed,
    /// SIGTERM, SIGHUP or SIGINT arrived (its number).
    Signal(i32),
}

/// How the workbench is started.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// The session file to open; the embedded default session when `None`.
    pub session: Option<PathBuf>,
    /// Mouse support (wheel selects, a click selects a table row or switches to a tab).
    pub mouse: bool,
}

/// Opens the workbench with both models behind the live re-runs (quasi-static first;
/// `FROGBENCH_MODEL=dynamic` starts with the moving-track passage; `m` switches). Standard
/// output must be a terminal (`crate::cli::workbench::open` prints a summary otherwise).
pub fn run(opts: Options) -> ExitCode {
    run_with(opts, fault::wrap(Box::new(Models::new())))
}

/// [`run`] with another model behind the live re-runs.
pub fn run_with(opts: Options, model: Box<dyn RunModel>) -> ExitCode {
    let (session, path, warning) = match &opts.session {
        None => (Session::default_session(), None, None),
        Some(p) => match Session::load(p) {
            Ok(l) => (l.session, Some(p.clone()), l.warnings.into_iter().next()),
            Err(e) => {
                eprintln!("frogbench: error: {e}");
                return ExitCode::from(2);
            }
        },
    };
    // Name the optimisation's pool threads (their panics are caught and shown as failures).
    let _ = rayon::ThreadPoolBuilder::new()
        .thread_name(|i| format!("frogbench-pool-{i}"))
        .build_global();
    let (lock, held_by) = match path.as_deref().map(lock::SessionLock::acquire) {
        Some(Ok(l)) => (Some(l), None),
        Some(Err(holder)) => (None, Some(holder)),
        None => (None, None),
    };
    let mut app = App::new(session, path, sessions_dir());
    app.disk = app.path.as_deref().and_then(files::stamp);
    update(&mut app, Action::Tick(unix_now()));
    if let Some(w) = warning {
        app.say(Level::Error, format!("warning: {w}"));
    }
    if let Ok(name) = std::env::var("FROGBENCH_MODEL") {
        match ModelKind::parse(&name) {
            Some(m) => app.model = m,
            None => app.say(
                Level::Error,
                format!("FROGBENCH_MODEL='{name}': expected 'quasi-static' or 'dynamic'"),
            ),
        }
    }
    match event_loop(app, opts.mouse, model, lock, held_by) {
        Ok(None) => ExitCode::SUCCESS,
        Ok(Some(sig)) => ExitCode::from((128 + sig).clamp(0, 255) as u8),
        Err(e) => {
            restore();
            eprintln!("frogbench: terminal error: {e}");
            ExitCode::from(1)
        }
    }
}

struct Loop {
    app: App,
    worker: Worker<frogbench_study::run::RunRequest>,
    fe_worker: Worker<frogbench_study::run::fe::FeRequest>,
    watcher: FileWatcher,
    pending: BTreeMap<PathBuf, Instant>,
    tx: Sender<Msg>,
    /// The stop flag of the running optimisation, if one runs.
    optim_stop: Option<Arc<AtomicBool>>,
    /// The lock of the session file (none: the embedded default, or read-only).
    lock: Option<lock::SessionLock>,
    /// This workbench's recovery file.
    recovery: recovery::Recovery,
    /// The signal that ended the workbench.
    signal: Option<i32>,
    /// The file reads and exports under way.
    files: file_jobs::FileJobs,
}

impl Loop {
    /// Applies an action and everything that follows from its effects.
    fn dispatch(&mut self, first: Action) {
        // The time first: messages said on the way carry it (the app reads no clock).
        let mut queue = VecDeque::from([Action::Tick(unix_now()), first]);
        while let Some(a) = queue.pop_front() {
            for e in update(&mut self.app, a) {
                queue.extend(self.execute(e));
            }
        }
    }

    fn execute(&mut self, e: Effect) -> Option<Action> {
        match e {
            Effect::Run(g, req) => self.worker.submit(g, *req, jobs::slot(false)),
            Effect::RunReference(g, req) => self.worker.submit(g, *req, jobs::slot(true)),
            Effect::RunFe(g, req) => self.fe_worker.submit(g, *req, jobs::slot(false)),
            Effect::RunFeReference(g, req) => self.fe_worker.submit(g, *req, jobs::slot(true)),
            Effect::ReadFeCase { session, base } => {
                return self.files.spawn("FE case", move || {
                    let fe_case = session.track.fe_case.clone();
                    let result = FePanel::of_session(&session, &base).map(Arc::new);
                    Action::FeCaseRead { fe_case, result }
                });
            }
            Effect::ReadGrindFrom { session, base } => {
                return self.files.spawn("grind source", move || {
                    crate::app::grind::read_action(&session, &base)
                });
            }
            Effect::ReadMeasuredCrossing { session, base } => {
                return self.files.spawn("measured crossing", move || {
                    crate::app::simulated::read_action(&session, &base)
                });
            }
            Effect::ReadHistory(path) => {
                return self.files.spawn("history", move || {
                    let result = frogbench_study::fsutil::read::read_text(
                        &path,
                        frogbench_study::fsutil::read::DATA_FILE,
                    )
                    .map_err(|e| e.to_string());
                    Action::HistoryRead { path, result }
                });
            }
            Effect::Save {
                path,
                session,
                expect,
                confirm,
            } => {
                if let Some(text) = confirm {
                    if files::exists_besides(&path, self.app.path.as_deref()) {
                        return Some(Action::SaveTargetExists { path, text });
                    }
                }
                return Some(self.save(path, std::sync::Arc::unwrap_or_clone(session), expect));
            }
            Effect::Reload(p) => return Some(Action::Reloaded(files::load(&p))),
            Effect::FindRecovery => return self.find_recovery(),
            Effect::DeleteRecoveryFile(p) => self.recovery.delete_other(&p),
            Effect::Export(req) => {
                return self
                    .files
                    .spawn("export", move || Action::Exported(files::export(*req)));
            }
            Effect::WriteRecovery(text) => {
                if let Err(e) = self.recovery.write(self.app.path.as_deref(), &text) {
                    self.app
                        .say(Level::Error, format!("cannot write the recovery file: {e}"));
                }
            }
            Effect::DeleteRecovery => self.recovery.delete(),
            Effect::ListSessions(d) => return Some(Action::SessionFiles(files::list_sessions(&d))),
            Effect::Open(p) => return Some(self.open(&p)),
            Effect::Watch(paths) => self.watcher.set(&paths),
            Effect::StartOptimisation(req) => self.start_optimisation(*req),
            Effect::StopOptimisation => {
                if let Some(f) = &self.optim_stop {
                    f.store(true, Ordering::Relaxed);
                }
            }
            Effect::Quit => {
                if let Some(f) = &self.optim_stop {
                    f.store(true, Ordering::Relaxed);
                }
            }
        }
        None
    }

    /// Runs the optimisation on its own thread: every iteration and the end come back as
    /// messages; a panic is a failed optimisation.
    fn start_optimisation(&mut self, req: OptimiseRequest) {
        let (progress_tx, done_tx) = (self.tx.clone(), self.tx.clone());
        let stop = frogbench_jobs::optimisation::start(
            req,
            move |p| {
                let _ = progress_tx.send(match p {
                    Progress::Started(h) => Msg::OptimStarted(Box::new(h.clone())),
                    Progress::Iteration(r) => Msg::OptimProgress(Box::new(r.clone())),
                });
            },
            move |result| {
                let _ = done_tx.send(Msg::OptimDone(result.map(Box::new)));
            },
        );
        self.optim_stop = Some(stop);
    }

    /// Reads the files whose events have been quiet for [`DEBOUNCE`].
    fn settle(&mut self) {
        let now = Instant::now();
        let due: Vec<PathBuf> = self
            .pending
            .iter()
            .filter(|(_, t)| now.duration_since(**t) >= DEBOUNCE)
            .map(|(p, _)| p.clone())
            .collect();
        for p in due {
            self.pending.remove(&p);
            let is_session = self
                .app
                .path
                .as_ref()
                .is_some_and(|s| FileWatcher::same(s, &p));
            let action = if is_session {
                let mut l = files::load(&p);
                l.path = self.app.path.clone().unwrap_or(p);
                Action::ExternalEdit(l)
            } else {
                Action::ProfileChanged(p)
            };
            self.dispatch(action);
        }
    }

    fn next_timeout(&self) -> Duration {
        let now = Instant::now();
        // Wake up when the status message is due to clear, as well.
        let clears = self
            .app
            .status_clears_in()
            .map(|s| Duration::from_secs_f64(s + 0.05));
        self.pending
            .values()
            .map(|t| (*t + DEBOUNCE).saturating_duration_since(now))
            .chain(clears)
            .min()
            .unwrap_or(Duration::from_secs(3600))
    }
}

/// Seconds since the Unix epoch (0 if the clock is before it).
fn unix_now() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

fn spawn_input(tx: Sender<Msg>) {
    let _ = std::thread::Builder::new()
        .name("frogbench-input".into())
        .spawn(move || loop {
            match event::read() {
                Ok(ev) => {
                    if tx.send(Msg::Term(ev)).is_err() {
                        return;
                    }
                }
                Err(_) => {
                    let _ = tx.send(Msg::InputClosed);
                    return;
                }
            }
        });
}

/// The event loop until quit; `Some(signal)` when a signal ended it.
fn event_loop(
    app: App,
    mouse: bool,
    model: Box<dyn RunModel>,
    lock: Option<lock::SessionLock>,
    held_by: Option<String>,
) -> std::io::Result<Option<i32>> {
    let theme = Theme::from_env(|k| std::env::var(k).ok());
    let (tx, rx) = channel();
    let (watcher, watch_error) = FileWatcher::new(tx.clone());
    let app_dir = app.sessions_dir.clone();
    let mut lp = Loop {
        worker: jobs::design_worker(model, tx.clone()),
        fe_worker: jobs::fe_worker(tx.clone()),
        app,
        watcher,
        pending: BTreeMap::new(),
        tx: tx.clone(),
        optim_stop: None,
        lock,
        recovery: recovery::Recovery::new(&app_dir),
        signal: None,
        files: file_jobs::FileJobs::new(tx.clone()),
    };
    let mut guard = TerminalGuard::enter(mouse)?;
    spawn_input(tx.clone());
    lp.dispatch(Action::Start);
    if let Some(w) = watch_error {
        lp.app.say(Level::Error, w);
    }
    if let Err(e) = signals::spawn(tx.clone()) {
        lp.app
            .say(Level::Error, format!("signals are not handled: {e}"));
    }
    match held_by {
        Some(holder) => lp.dispatch(Action::LockedBy(holder)),
        None => {
            if let Some(found) = lp.find_recovery() {
                lp.dispatch(found);
            }
        }
    }
    let mut redraw = true;
    // Where the last frame drew its tabs and rows (mouse clicks are mapped through it).
    let mut hits = ui::HitMap::default();
    while !lp.app.quit {
        if redraw {
            guard
                .terminal
                .draw(|f| hits = ui::draw_mapped(f, &lp.app, &theme))?;
            redraw = false;
        }
        let msg = match rx.recv_timeout(lp.next_timeout()) {
            Ok(m) => m,
            Err(RecvTimeoutError::Timeout) => {
                lp.settle();
                update(&mut lp.app, Action::Tick(unix_now()));
                redraw = true;
                continue;
            }
            Err(RecvTimeoutError::Disconnected) => break,
        };
        match msg {
            Msg::Term(Event::Key(k)) => {
                if let Some(a) = input::key(&k).and_then(|k| action_for_key(&lp.app, k)) {
                    lp.dispatch(a);
                    redraw = true;
                }
            }
            Msg::Term(Event::Resize(..)) => {
                guard.terminal.autoresize()?;
                redraw = true;
            }
            Msg::Term(ev) => {
                let paste = input::paste(&ev, lp.app.prompt.is_some());
                if let Some(a) = paste.or_else(|| input::mouse(&ev, &hits)) {
                    lp.dispatch(a);
                    redraw = true;
                }
            }
            Msg::RunDone {
                generation,
                reference,
                result,
                ms,
            } => {
                lp.dispatch(Action::RunFinished {
                    generation,
                    reference,
                    result,
                    ms,
                });
                redraw = true;
            }
            Msg::FeDone {
                generation,
                reference,
                result,
                ms,
            } => {
                lp.dispatch(Action::FeRunFinished {
                    generation,
                    reference,
                    result,
                    ms,
                });
                redraw = true;
            }
            Msg::OptimStarted(h) => {
                lp.dispatch(Action::OptimisationStarted(h));
                redraw = true;
            }
            Msg::OptimProgress(r) => {
                lp.dispatch(Action::OptimisationProgress(r));
                redraw = true;
            }
            Msg::OptimDone(result) => {
                lp.optim_stop = None;
                lp.dispatch(Action::OptimisationFinished(result));
                redraw = true;
            }
            Msg::FileDone(a) => {
                lp.dispatch(*a);
                redraw = true;
            }
            Msg::FileFailed(why) => {
                lp.app.say(Level::Error, why);
                redraw = true;
            }
            Msg::FileChanged(p) => {
                lp.pending.insert(p, Instant::now());
            }
            Msg::InputClosed => break,
            Msg::Signal(sig) => {
                // The recovery file stays: the work is not saved.
                lp.signal = Some(sig);
                break;
            }
        }
    }
    if let Some(f) = &lp.optim_stop {
        f.store(true, Ordering::Relaxed);
    }
    // An export under way finishes (its file set is switched whole or not at all).
    lp.files.finish();
    drop(guard);
    Ok(lp.signal)
}
