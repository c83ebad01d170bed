//! An optimiser observed from outside: every iteration of every run of a multi-start or a
//! weight sweep reported to one shared observer (a progress bar, the workbench's live view),
//! and a stop flag that ends every run after its current iteration.

use crate::{IterationRecord, Observer, OptimError, OptimResult, Optimiser, Problem};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// An observer shared by every run of a multi-start or sweep.
pub type SharedObserver<'a> = Mutex<Box<dyn FnMut(&IterationRecord) + Send + 'a>>;

/// An [`Optimiser`] that also reports every iteration to a shared observer, so that
/// `multi_start` and `weight_sweep` (which run their starts without one) can drive a
/// progress bar. A new run starts where `record.iteration == 0`, and each run's records
/// arrive together: when `multi_start` runs starts in parallel, the first run to start reports
/// live and the others keep their records until they end (then report them in one go).
pub struct Observed<'a> {
    /// The method.
    pub inner: &'a dyn Optimiser,
    /// The observer every iteration goes to.
    pub observer: SharedObserver<'a>,
    /// When set, every run stops after its current iteration (a workbench's stop key).
    pub stop: Option<&'a AtomicBool>,
    /// Whether a run is reporting live now, and the records of runs that ended meanwhile.
    live: Mutex<Live>,
}

/// Who reports live, and what waits until that run ends.
#[derive(Default)]
struct Live {
    taken: bool,
    waiting: Vec<Vec<IterationRecord>>,
}

impl<'a> Observed<'a> {
    /// `inner` reporting to `observer`.
    pub fn new(
        inner: &'a dyn Optimiser,
        observer: impl FnMut(&IterationRecord) + Send + 'a,
    ) -> Self {
        Self {
            inner,
            observer: Mutex::new(Box::new(observer)),
            stop: None,
            live: Mutex::new(Live::default()),
        }
    }

    /// The same, stopping every run once `stop` is set.
    pub fn with_stop(mut self, stop: &'a AtomicBool) -> Self {
        self.stop = Some(stop);
        self
    }
}

impl Optimiser for Observed<'_> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn minimise(
        &self,
        problem: &dyn Problem,
        x0: &[f64],
        observer: &mut dyn Observer,
    ) -> Result<OptimResult, OptimError> {
        let lock = || self.live.lock().unwrap_or_else(|e| e.into_inner());
        let live = !std::mem::replace(&mut lock().taken, true);
        let mut both = Both {
            outer: observer,
            shared: &self.observer,
            live,
            kept: Vec::new(),
            stop: self.stop,
        };
        let r = self.inner.minimise(problem, x0, &mut both);
        let mut state = lock();
        if !live && state.taken {
            state.waiting.push(both.kept);
            return r;
        }
        let mut shared = self.observer.lock().unwrap_or_else(|e| e.into_inner());
        for rec in state.waiting.drain(..).flatten().chain(both.kept) {
            shared(&rec);
        }
        if live {
            state.taken = false;
        }
        r
    }
}

/// The run's own observer and the shared one (live, or kept until the run ends); stop
/// requests come from the run's own or the flag.
struct Both<'o, 's> {
    outer: &'o mut dyn Observer,
    shared: &'o SharedObserver<'s>,
    live: bool,
    kept: Vec<IterationRecord>,
    stop: Option<&'o AtomicBool>,
}

impl Observer for Both<'_, '_> {
    fn observe(&mut self, r: &IterationRecord) {
        self.outer.observe(r);
        if self.live {
            (self.shared.lock().unwrap_or_else(|e| e.into_inner()))(r);
        } else {
            self.kept.push(r.clone());
        }
    }
    fn stop_requested(&self) -> bool {
        self.outer.stop_requested() || self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
    }
}
