//! SIGTERM, SIGHUP (a dropped SSH connection) and SIGINT: the first one asks the event loop to
//! end (the terminal restored by its exit path, the lock released, the recovery file left in
//! place); a second one, when the loop does not answer, restores the terminal and exits.

use super::Msg;
use std::sync::mpsc::Sender;

/// Name of the thread that waits for the signals.
pub const SIGNAL_THREAD: &str = "frogbench-signals";

/// Starts the thread that turns the signals into [`Msg::Signal`] on `tx`.
#[cfg(unix)]
pub fn spawn(tx: Sender<Msg>) -> Result<(), String> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGTERM, SIGHUP, SIGINT])
        .map_err(|e| e.to_string())?;
    std::thread::Builder::new()
        .name(SIGNAL_THREAD.into())
        .spawn(move || {
            let mut first = true;
            for sig in signals.forever() {
                if first {
                    first = false;
                    let _ = tx.send(Msg::Signal(sig));
                } else {
                    super::terminal::restore();
                    std::process::exit(128 + sig);
                }
            }
        })
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// Without Unix signals there is nothing to wait for.
#[cfg(not(unix))]
pub fn spawn(_tx: Sender<Msg>) -> Result<(), String> {
    Ok(())
}
