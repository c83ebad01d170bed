//! Latest-wins background workers: one thread per family of runs (the workbench's design runs,
//! its FE track runs), with one slot per kind of run. A job submitted while another of its kind
//! waits replaces it; the reference slot is served first. Each answer carries the tag the
//! caller gave its job (the workbench's generation of the state the job was built from), so
//! the caller can drop answers that no longer belong to what it shows.

use std::sync::{Arc, Condvar, Mutex};
use std::time::Instant;

/// Name of the worker threads (their panics are reported as failed runs, not printed).
pub const WORKER_THREAD: &str = "frogbench-worker";

/// Which slot a job waits in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// The design being edited.
    Design,
    /// The reference design it is compared with (served first).
    Reference,
}

/// A finished job: its tag and slot, the run's result (or why it failed) and how long it took.
#[derive(Debug)]
pub struct Done<R> {
    /// The tag the job was submitted with.
    pub tag: u64,
    /// The slot it waited in.
    pub slot: Slot,
    /// The run's result, or the reason it failed (a panic included).
    pub result: Result<Arc<R>, String>,
    /// Duration of the run, ms.
    pub ms: u64,
}

struct Slots<J> {
    design: Option<(u64, J)>,
    reference: Option<(u64, J)>,
    quit: bool,
}

/// The worker handle; dropping it stops the thread after its current run.
pub struct Worker<J> {
    shared: Arc<(Mutex<Slots<J>>, Condvar)>,
}

impl<J: Send + 'static> Worker<J> {
    /// Starts a worker thread answering each job with `run` and handing the answer to
    /// `reply`; the thread ends when `reply` returns `false` (nobody listens any more) or the
    /// handle is dropped. A panic of `run` is a failed run, not a dead worker.
    pub fn spawn<R: Send + Sync + 'static>(
        mut run: impl FnMut(&J) -> Result<R, String> + Send + 'static,
        mut reply: impl FnMut(Done<R>) -> bool + Send + 'static,
    ) -> std::io::Result<Worker<J>> {
        let w = Worker::idle();
        let s = Arc::clone(&w.shared);
        std::thread::Builder::new()
            .name(WORKER_THREAD.into())
            .spawn(move || {
                while let Some((tag, job, slot)) = next_job(&s) {
                    let t = Instant::now();
                    let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(&job)));
                    let result = match out {
                        Ok(r) => r.map(Arc::new),
                        Err(p) => Err(format!(
                            "the model panicked: {}",
                            crate::panic_message(p.as_ref())
                        )),
                    };
                    let ms = u64::try_from(t.elapsed().as_millis()).unwrap_or(u64::MAX);
                    if !reply(Done {
                        tag,
                        slot,
                        result,
                        ms,
                    }) {
                        return;
                    }
                }
            })?;
        Ok(w)
    }

    /// A worker without a thread (what is left when a thread cannot be started): jobs
    /// submitted to it are never run.
    pub fn idle() -> Worker<J> {
        let slots = Slots {
            design: None,
            reference: None,
            quit: false,
        };
        Worker {
            shared: Arc::new((Mutex::new(slots), Condvar::new())),
        }
    }

    /// Queues `job` with `tag` in `slot`, replacing a job waiting there (latest wins).
    pub fn submit(&self, tag: u64, job: J, slot: Slot) {
        let (lock, cv) = &*self.shared;
        if let Ok(mut slots) = lock.lock() {
            let entry = Some((tag, job));
            match slot {
                Slot::Reference => slots.reference = entry,
                Slot::Design => slots.design = entry,
            }
            cv.notify_one();
        }
    }
}

/// Waits for the next job (the reference slot first); `None` when the worker is to stop.
fn next_job<J>(shared: &(Mutex<Slots<J>>, Condvar)) -> Option<(u64, J, Slot)> {
    let (lock, cv) = shared;
    let mut slots = lock.lock().ok()?;
    loop {
        if slots.quit {
            return None;
        }
        if let Some((tag, j)) = slots.reference.take() {
            return Some((tag, j, Slot::Reference));
        }
        if let Some((tag, j)) = slots.design.take() {
            return Some((tag, j, Slot::Design));
        }
        slots = cv.wait(slots).ok()?;
    }
}

impl<J> Drop for Worker<J> {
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
    use std::sync::mpsc::{channel, Receiver};
    use std::time::Duration;

    /// A worker whose run sleeps 100 ms and answers the job's number; it panics on 99.
    fn slow() -> (Worker<u64>, Receiver<Done<u64>>) {
        let (tx, rx) = channel();
        let w = Worker::spawn(
            |j: &u64| {
                assert_ne!(*j, 99, "job 99");
                std::thread::sleep(Duration::from_millis(100));
                Ok(*j * 10)
            },
            move |d| tx.send(d).is_ok(),
        )
        .unwrap();
        (w, rx)
    }

    fn next(rx: &Receiver<Done<u64>>) -> Done<u64> {
        rx.recv_timeout(Duration::from_secs(10)).expect("an answer")
    }

    #[test]
    fn latest_wins_and_a_panicking_run_is_a_failed_run() {
        let (w, rx) = slow();
        w.submit(1, 1, Slot::Design);
        std::thread::sleep(Duration::from_millis(30));
        // 1 is running; 2 and 3 queue one after the other: 2 is replaced.
        w.submit(2, 2, Slot::Design);
        w.submit(3, 3, Slot::Design);
        let d = next(&rx);
        assert_eq!((d.tag, *d.result.unwrap()), (1, 10));
        assert_eq!(next(&rx).tag, 3);
        assert!(rx.recv_timeout(Duration::from_millis(300)).is_err());
        w.submit(99, 99, Slot::Design);
        let d = next(&rx);
        assert_eq!(d.tag, 99);
        let e = d.result.unwrap_err();
        assert!(
            e.starts_with("the model panicked: ") && e.contains("job 99"),
            "{e}"
        );
        // The worker still runs.
        w.submit(4, 4, Slot::Design);
        assert_eq!(next(&rx).tag, 4);
    }

    #[test]
    fn the_reference_slot_is_served_first() {
        let (w, rx) = slow();
        w.submit(1, 1, Slot::Design);
        std::thread::sleep(Duration::from_millis(30));
        w.submit(2, 2, Slot::Design);
        w.submit(5, 5, Slot::Reference);
        assert_eq!(next(&rx).tag, 1);
        let d = next(&rx);
        assert_eq!((d.tag, d.slot), (5, Slot::Reference));
        assert_eq!((next(&rx).tag), 2);
    }

    #[test]
    fn an_idle_worker_never_answers() {
        let w: Worker<u64> = Worker::idle();
        w.submit(1, 1, Slot::Design);
        drop(w);
    }
}
