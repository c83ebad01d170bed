//! Fault injection for the end-to-end tests of the workbench's panic handling: with
//! `FROGBENCH_FAULT=panic-dynamic` the first two dynamic (moving-track) runs (the switch to
//! the dynamic model runs the reference design and the session's design) panic inside their
//! worker, as a model defect would; later runs are the model's. No input can make the models panic any more (the loader's
//! ranges), so the tests need this to see a panicking model reported as a failed
//! run while the workbench keeps its screen. Without the variable nothing changes.

use frogbench_study::run::{ModelKind, RunError, RunModel, RunRequest, RunResult};
use std::sync::atomic::{AtomicU32, Ordering};

/// The model behind the live runs, made to panic when `FROGBENCH_FAULT` asks.
pub fn wrap(model: Box<dyn RunModel>) -> Box<dyn RunModel> {
    match std::env::var("FROGBENCH_FAULT").as_deref() {
        Ok("panic-dynamic") => Box::new(PanicFirst {
            inner: model,
            left: AtomicU32::new(2),
        }),
        _ => model,
    }
}

struct PanicFirst {
    inner: Box<dyn RunModel>,
    /// Dynamic runs still to panic.
    left: AtomicU32,
}

impl RunModel for PanicFirst {
    fn label(&self) -> &'static str {
        self.inner.label()
    }

    fn run(&self, req: &RunRequest) -> Result<RunResult, RunError> {
        let armed = || {
            self.left
                .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| n.checked_sub(1))
                .is_ok()
        };
        if req.model == ModelKind::Dynamic && armed() {
            panic!("injected fault (FROGBENCH_FAULT=panic-dynamic)");
        }
        self.inner.run(req)
    }
}
