//! The workbench's background jobs on the job layer (`frogbench_jobs`): the design runs' and
//! the FE track runs' latest-wins workers and the optimisation thread, their answers turned
//! into the event loop's messages.

use super::Msg;
use frogbench_jobs::worker::{Done, Slot, Worker};
use frogbench_models::track::fe::FeRunResult;
use frogbench_study::run::fe::{FeRequest, FeRunner};
use frogbench_study::run::{RunModel, RunRequest, RunResult};
use std::sync::mpsc::Sender;

/// A worker answering each job with `run` and sending `msg` of the answer on `tx`; a worker
/// that cannot start reports so as a failed run and never runs anything.
fn spawn<J: Send + 'static, R: Send + Sync + 'static>(
    run: impl FnMut(&J) -> Result<R, String> + Send + 'static,
    msg: fn(Done<R>) -> Msg,
    tx: Sender<Msg>,
) -> Worker<J> {
    let fail = tx.clone();
    Worker::spawn(run, move |d| tx.send(msg(d)).is_ok()).unwrap_or_else(|e| {
        let _ = fail.send(msg(Done {
            tag: 0,
            slot: Slot::Design,
            result: Err(format!("cannot start the worker thread: {e}")),
            ms: 0,
        }));
        Worker::idle()
    })
}

/// The worker of the design runs with `model`.
pub fn design_worker(model: Box<dyn RunModel>, tx: Sender<Msg>) -> Worker<RunRequest> {
    spawn(
        move |r: &RunRequest| model.run(r).map_err(|e| e.to_string()),
        |d: Done<RunResult>| Msg::RunDone {
            generation: d.tag,
            reference: d.slot == Slot::Reference,
            result: d.result,
            ms: d.ms,
        },
        tx,
    )
}

/// The worker of the FE track runs: one [`FeRunner`], reusing its factorised track.
pub fn fe_worker(tx: Sender<Msg>) -> Worker<FeRequest> {
    let mut runner = FeRunner::default();
    spawn(
        move |r: &FeRequest| runner.run(r),
        |d: Done<FeRunResult>| Msg::FeDone {
            generation: d.tag,
            reference: d.slot == Slot::Reference,
            result: d.result,
            ms: d.ms,
        },
        tx,
    )
}

/// The slot of a reference run or a design run.
pub fn slot(reference: bool) -> Slot {
    if reference {
        Slot::Reference
    } else {
        Slot::Design
    }
}
