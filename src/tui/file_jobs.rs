//! The workbench's file reads and exports on their own threads, so that a slow file (a
//! measured crossing's slice set, an FE case with its tables, a template set being written)
//! never stalls the keys or the screen. Each job's answer comes back to the event loop as an
//! action; the app already drops an answer for a file it no longer shows (every read action
//! names its source). On exit the loop waits for the jobs under way, so that no export is
//! cut short.

use super::Msg;
use crate::app::Action;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// A job: reads or writes files and says what happened as an action.
type Job = Box<dyn FnOnce() -> Action + Send>;

/// The file jobs under way.
pub struct FileJobs {
    tx: Sender<Msg>,
    running: Vec<JoinHandle<()>>,
}

/// Takes the job out of its slot (once; `None` after).
fn take(slot: &Mutex<Option<Job>>) -> Option<Job> {
    slot.lock().ok().and_then(|mut j| j.take())
}

impl FileJobs {
    /// No jobs yet; answers go to `tx`.
    pub fn new(tx: Sender<Msg>) -> FileJobs {
        FileJobs {
            tx,
            running: Vec::new(),
        }
    }

    /// Runs `job` (named `what` in messages) on its own thread; its action arrives as
    /// [`Msg::FileDone`], a panic as [`Msg::FileFailed`]. When no thread can be started the
    /// job runs here and its action is returned.
    pub fn spawn(
        &mut self,
        what: &str,
        job: impl FnOnce() -> Action + Send + 'static,
    ) -> Option<Action> {
        self.running.retain(|h| !h.is_finished());
        let slot: Arc<Mutex<Option<Job>>> = Arc::new(Mutex::new(Some(Box::new(job))));
        let (theirs, tx, name) = (slot.clone(), self.tx.clone(), what.to_string());
        let started = std::thread::Builder::new()
            .name(format!("frogbench-file-{what}"))
            .spawn(move || {
                let Some(job) = take(&theirs) else { return };
                let msg = match catch_unwind(AssertUnwindSafe(job)) {
                    Ok(action) => Msg::FileDone(Box::new(action)),
                    Err(_) => Msg::FileFailed(format!("internal error while doing {name}")),
                };
                let _ = tx.send(msg);
            });
        match started {
            Ok(h) => {
                self.running.push(h);
                None
            }
            Err(_) => take(&slot).map(|job| job()),
        }
    }

    /// Waits for every job under way (their answers are no longer read).
    pub fn finish(&mut self) {
        for h in self.running.drain(..) {
            let _ = h.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::mpsc::channel;
    use std::time::Duration;

    #[test]
    fn a_job_answers_on_the_channel_and_a_panic_is_a_failure_not_a_crash() {
        let (tx, rx) = channel();
        let mut jobs = FileJobs::new(tx);
        assert!(jobs.spawn("reading", || Action::Tick(7.0)).is_none());
        match rx.recv_timeout(Duration::from_secs(30)).unwrap() {
            Msg::FileDone(a) => assert!(matches!(*a, Action::Tick(t) if t == 7.0)),
            other => panic!("{other:?}"),
        }
        assert!(jobs.spawn("exporting", || panic!("boom")).is_none());
        match rx.recv_timeout(Duration::from_secs(30)).unwrap() {
            Msg::FileFailed(why) => assert!(why.contains("exporting"), "{why}"),
            other => panic!("{other:?}"),
        }
        jobs.finish();
        assert!(jobs.running.is_empty());
    }

    #[test]
    fn finish_waits_for_the_jobs_under_way() {
        let (tx, rx) = channel();
        let mut jobs = FileJobs::new(tx);
        let done = Arc::new(Mutex::new(false));
        let d = done.clone();
        jobs.spawn("writing", move || {
            std::thread::sleep(Duration::from_millis(200));
            *d.lock().unwrap() = true;
            Action::Tick(0.0)
        });
        jobs.finish();
        assert!(*done.lock().unwrap());
        assert!(matches!(rx.try_recv(), Ok(Msg::FileDone(_))));
    }
}
