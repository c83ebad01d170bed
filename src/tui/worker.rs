//! The background runs: one worker thread per model family (design runs, FE track runs), each
//! with a latest-wins slot per kind of run (design, reference). A new request
//! replaces the queued one; the finished result goes back over the event channel with its
//! generation, and the app shows it only if it still matches the design on screen.

use super::Msg;
use frogbench_engine::run::fe::{FeRequest, FeRunner};
use frogbench_engine::run::{RunModel, RunRequest};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Condvar, Mutex};
use std::time::Instant;

struct Slots<J> {
    design: Option<J>,
    reference: Option<J>,
    quit: bool,
}

/// Name of the worker threads (their panics are reported as failed runs, not printed).
pub const WORKER_THREAD: &str = "frogbench-worker";

pub(crate) use frogbench_engine::run::panic_message as panic_text;

/// A job of a worker: it knows the generation it belongs to.
pub trait Job: Send + 'static {
    /// The generation of the state the job was built from.
    fn generation(&self) -> u64;
}

impl Job for RunRequest {
    fn generation(&self) -> u64 {
        self.generation
    }
}

impl Job for FeRequest {
    fn generation(&self) -> u64 {
        self.generation
    }
}

/// How a worker's answer becomes a message: generation, reference, result, duration in ms.
pub type Reply<R> = fn(u64, bool, Result<Arc<R>, String>, u64) -> Msg;

/// The worker handle; dropping it stops the thread after its current run.
pub struct Worker<J: Job> {
    shared: Arc<(Mutex<Slots<J>>, Condvar)>,
}

impl Worker<RunRequest> {
    /// Starts the worker thread of the design runs with `model`, answering on `tx`.
    pub fn spawn(model: Box<dyn RunModel>, tx: Sender<Msg>) -> Worker<RunRequest> {
        Worker::spawn_with(
            move |r: &RunRequest| model.run(r).map_err(|e| e.to_string()),
            |generation, reference, result, ms| Msg::RunDone {
                generation,
                reference,
                result,
                ms,
            },
            tx,
        )
    }
}

impl Worker<FeRequest> {
    /// Starts the worker thread of the FE track runs (one [`FeRunner`], reusing its
    /// factorised track), answering on `tx`.
    pub fn spawn_fe(tx: Sender<Msg>) -> Worker<FeRequest> {
        let mut runner = FeRunner::default();
        Worker::spawn_with(
            move |r: &FeRequest| runner.run(r),
            |generation, reference, result, ms| Msg::FeDone {
                generation,
                reference,
                result,
                ms,
            },
            tx,
        )
    }
}

impl<J: Job> Worker<J> {
    /// Starts a worker thread answering each job with `run` and sending `reply` on `tx`; the
    /// reference slot is served first; a panic of `run` is a failed run.
    pub fn spawn_with<R: Send + Sync + 'static>(
        mut run: impl FnMut(&J) -> Result<R, String> + Send + 'static,
        reply: Reply<R>,
        tx: Sender<Msg>,
    ) -> Worker<J> {
        let shared = Arc::new((
            Mutex::new(Slots {
                design: None,
                reference: None,
                quit: false,
            }),
            Condvar::new(),
        ));
        let s = Arc::clone(&shared);
        let fail = tx.clone();
        let spawned = std::thread::Builder::new()
            .name(WORKER_THREAD.into())
            .spawn(move || loop {
                let (job, reference) = {
                    let (lock, cv) = &*s;
                    let Ok(mut slots) = lock.lock() else { return };
                    loop {
                        if slots.quit {
                            return;
                        }
                        if let Some(r) = slots.reference.take() {
                            break (r, true);
                        }
                        if let Some(r) = slots.design.take() {
                            break (r, false);
                        }
                        slots = match cv.wait(slots) {
                            Ok(g) => g,
                            Err(_) => return,
                        };
                    }
                };
                let t = Instant::now();
                // A panicking model is a failed run, not a dead worker.
                let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(&job)));
                let result = match out {
                    Ok(r) => r.map(Arc::new),
                    Err(p) => Err(format!("the model panicked: {}", panic_text(&p))),
                };
                let msg = reply(
                    job.generation(),
                    reference,
                    result,
                    t.elapsed().as_millis() as u64,
                );
                if tx.send(msg).is_err() {
                    return;
                }
            });
        if let Err(e) = spawned {
            let _ = fail.send(reply(
                0,
                false,
                Err(format!("cannot start the worker thread: {e}")),
                0,
            ));
        }
        Worker { shared }
    }

    /// Queues `job`, replacing a queued job of the same kind (latest wins).
    pub fn submit(&self, job: J, reference: bool) {
        let (lock, cv) = &*self.shared;
        if let Ok(mut slots) = lock.lock() {
            if reference {
                slots.reference = Some(job);
            } else {
                slots.design = Some(job);
            }
            cv.notify_one();
        }
    }
}

impl<J: Job> Drop for Worker<J> {
    fn drop(&mut self) {
        let (lock, cv) = &*self.shared;
        if let Ok(mut slots) = lock.lock() {
            slots.quit = true;
            cv.notify_one();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use frogbench_engine::run::{RunError, RunResult, XGrid};
    use std::sync::mpsc::channel;
    use std::time::Duration;

    /// Sleeps, then returns an empty result of the request's generation; panics on
    /// generation 99.
    struct Slow;

    impl RunModel for Slow {
        fn label(&self) -> &'static str {
            "slow"
        }
        fn run(&self, req: &RunRequest) -> Result<RunResult, RunError> {
            assert_ne!(req.generation, 99, "generation 99");
            std::thread::sleep(Duration::from_millis(100));
            Ok(RunResult {
                generation: req.generation,
                model: "slow",
                x: vec![],
                wheel_z: vec![],
                bodies: vec![],
                transition_zone: None,
                impact: None,
                max_force: 0.0,
                max_t_gamma: None,
                objective: None,
                model_constraints: Vec::new(),
            })
        }
    }

    fn req(generation: u64) -> RunRequest {
        RunRequest {
            generation,
            session: frogbench_engine::session::Session::default_session(),
            base: ".".into(),
            grid: XGrid::fast(),
            model: Default::default(),
        }
    }

    fn next(rx: &std::sync::mpsc::Receiver<Msg>) -> (u64, Result<Arc<RunResult>, String>) {
        match rx.recv_timeout(Duration::from_secs(10)).expect("a result") {
            Msg::RunDone {
                generation, result, ..
            } => (generation, result),
            m => panic!("{m:?}"),
        }
    }

    #[test]
    fn latest_wins_and_a_panicking_model_is_a_failed_run() {
        let (tx, rx) = channel();
        let w = Worker::spawn(Box::new(Slow), tx);
        w.submit(req(1), false);
        std::thread::sleep(Duration::from_millis(30));
        // 1 is running; 2 and 3 queue one after the other: 2 is replaced.
        w.submit(req(2), false);
        w.submit(req(3), false);
        assert_eq!(next(&rx).0, 1);
        assert_eq!(next(&rx).0, 3);
        assert!(rx.recv_timeout(Duration::from_millis(300)).is_err());
        w.submit(req(99), false);
        let (g, r) = next(&rx);
        assert_eq!(g, 99);
        assert!(r.unwrap_err().contains("the model panicked"));
        // The worker still runs.
        w.submit(req(4), false);
        assert_eq!(next(&rx).0, 4);
    }
}
