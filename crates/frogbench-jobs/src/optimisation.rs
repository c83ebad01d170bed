//! An optimisation of one of the thesis' problems on its own thread (the workbench's `O`
//! key): its progress and its end reported through callbacks, stopped by a flag after the
//! current iteration.

use frogbench_study::problems::{optimise, OptimiseRequest, Optimised, Progress};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// Starts `req` on a thread of its own. `progress` gets the problem once built and every
/// iteration; `done` gets the result (a panic of the problem is a failed optimisation); both
/// run on that thread. Setting the returned flag ends every start after its current iteration.
/// A thread that cannot be started is reported to `done` at once.
pub fn start(
    req: OptimiseRequest,
    mut progress: impl FnMut(Progress) + Send + 'static,
    done: impl FnOnce(Result<Optimised, String>) + Send + 'static,
) -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    // `done` is needed by the thread and, should it not start, here: shared through a slot.
    let done = Arc::new(std::sync::Mutex::new(Some(done)));
    let finish = Arc::clone(&done);
    let spawned = std::thread::Builder::new()
        .name(crate::worker::WORKER_THREAD.into())
        .spawn(move || {
            let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                optimise(&req, &flag, &mut progress)
            }));
            let result = out.unwrap_or_else(|p| {
                Err(format!(
                    "the optimisation panicked: {}",
                    crate::panic_message(p.as_ref())
                ))
            });
            if let Some(f) = finish.lock().ok().and_then(|mut d| d.take()) {
                f(result);
            }
        });
    if let Err(e) = spawned {
        if let Some(f) = done.lock().ok().and_then(|mut d| d.take()) {
            f(Err(format!("cannot start a thread: {e}")));
        }
    }
    stop
}
