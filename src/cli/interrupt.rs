//! SIGINT/SIGTERM for the long commands (`optimise`, `pareto`, `doe`): the first signal sets
//! a flag the engine's optimiser reads as its cancel flag (it stops after the current
//! evaluation batch, and the command prints and saves the best point so far with termination
//! `interrupted`); a second signal exits at once with status 130. The engine knows only the
//! flag, never the signals.

use super::CliError;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// The cancel flag of one command run, set by the first SIGINT or SIGTERM.
#[derive(Debug, Clone)]
pub struct Interrupt {
    flag: Arc<AtomicBool>,
}

/// Exit status of a second signal (128 + SIGINT, as a shell reports an interrupted command).
const SECOND_SIGNAL_EXIT: i32 = 130;

impl Interrupt {
    /// Installs the handlers. Each signal first checks the flag (already set: a second signal,
    /// exit at once), then sets it.
    pub fn install() -> Result<Interrupt, CliError> {
        use signal_hook::consts::{SIGINT, SIGTERM};
        use signal_hook::flag;
        let f = Arc::new(AtomicBool::new(false));
        for sig in [SIGINT, SIGTERM] {
            flag::register_conditional_shutdown(sig, SECOND_SIGNAL_EXIT, Arc::clone(&f))
                .and_then(|_| flag::register(sig, Arc::clone(&f)))
                .map_err(|e| CliError::Internal(format!("signal handler: {e}")))?;
        }
        Ok(Interrupt { flag: f })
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
}
