//! SIGINT, SIGTERM and SIGHUP for the long commands (`optimise`, `grind --fit`, `pareto`,
//! `doe`, `campaign run`): the first signal sets a flag the engine reads as its cancel flag
//! (the run stops after the current iteration, evaluation batch or shard) and is acknowledged
//! at once on stderr; a second signal exits at once with status 130. A command whose run was
//! interrupted still prints its report (the work done so far) and then exits with status 130
//! ([`Interrupt::finish`]), so that `campaign run && campaign collect` never collects an
//! incomplete set. The engine knows only the flag, never the signals.

use super::CliError;
use indicatif::ProgressBar;
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// What the first signal prints on stderr.
pub const ACKNOWLEDGEMENT: &str = "frogbench: stopping after this iteration; Ctrl-C again to abort";

/// The cancel flag of one command run, set by the first SIGINT, SIGTERM or SIGHUP.
#[derive(Debug, Clone)]
pub struct Interrupt {
    flag: Arc<AtomicBool>,
    bar: Arc<Mutex<Option<ProgressBar>>>,
}

/// Exit status of an interrupted command (128 + SIGINT, as a shell reports one).
pub const INTERRUPTED_EXIT: i32 = 130;

/// The signals that stop a run: Ctrl-C, `kill`, a dropped terminal or SSH link.
const SIGNALS: [i32; 3] = [
    signal_hook::consts::SIGINT,
    signal_hook::consts::SIGTERM,
    signal_hook::consts::SIGHUP,
];

impl Interrupt {
    /// Installs the handlers. Each signal first checks the flag (already set: a second signal,
    /// exit at once with 130), then sets it; a watcher thread prints the acknowledgement.
    pub fn install() -> Result<Interrupt, CliError> {
        use signal_hook::flag;
        let f = Arc::new(AtomicBool::new(false));
        let err = |e: std::io::Error| CliError::Internal(format!("signal handler: {e}"));
        for sig in SIGNALS {
            flag::register_conditional_shutdown(sig, INTERRUPTED_EXIT, Arc::clone(&f))
                .and_then(|_| flag::register(sig, Arc::clone(&f)))
                .map_err(err)?;
        }
        let me = Interrupt {
            flag: f,
            bar: Arc::new(Mutex::new(None)),
        };
        let mut signals = signal_hook::iterator::Signals::new(SIGNALS).map_err(err)?;
        let bar = Arc::clone(&me.bar);
        std::thread::Builder::new()
            .name("signals".into())
            .spawn(move || {
                if signals.forever().next().is_some() {
                    let b = bar.lock().unwrap_or_else(|e| e.into_inner()).clone();
                    say(b.as_ref(), ACKNOWLEDGEMENT);
                }
            })
            .map_err(err)?;
        Ok(me)
    }

    /// The progress bar the acknowledgement is printed above (instead of through it).
    pub fn attach(&self, bar: &ProgressBar) {
        *self.bar.lock().unwrap_or_else(|e| e.into_inner()) = Some(bar.clone());
    }

    /// The flag the engine polls.
    pub fn flag(&self) -> &AtomicBool {
        &self.flag
    }

    /// Whether a signal came.
    pub fn raised(&self) -> bool {
        self.flag.load(Ordering::Relaxed)
    }

    /// "interrupted" when a signal came, else `otherwise`.
    pub fn termination(&self, otherwise: &str) -> String {
        if self.raised() {
            "interrupted".into()
        } else {
            otherwise.into()
        }
    }

    /// The command's output: printed with exit status 0, or after a signal with status 130.
    pub fn finish(&self, out: Result<String, CliError>) -> Result<String, CliError> {
        match out {
            Ok(text) if self.raised() => Err(CliError::Interrupted(text)),
            other => other,
        }
    }
}

/// A line on stderr above the progress bar `bar` (if it is drawn); a closed stderr (a dropped
/// SSH link) is no reason to fail.
pub fn say(bar: Option<&ProgressBar>, line: &str) {
    let print = || {
        let _ = writeln!(std::io::stderr(), "{line}");
    };
    match bar {
        Some(b) if !b.is_hidden() => b.suspend(print),
        _ => print(),
    }
}
