//! The progress of the long commands on stderr: a bar that ticks (elapsed time and a spinner)
//! from the first second, also while a problem runs its reference design or one evaluation
//! takes many passages; its position counts evaluations ([`Counted`]), its message the
//! optimiser's iterations. Hidden with `--json` and when stderr is not a terminal.

use frogbench_optim::{DesignVariable, Evaluation, IterationRecord, Observer, Problem};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

/// How often the spinner and the elapsed time are redrawn.
const TICK: Duration = Duration::from_millis(200);

/// A ticking bar of `len` steps on stderr, `unit` after its count (hidden when `hidden` or
/// stderr is not a terminal), showing `first` until the first step.
pub(super) fn bar(hidden: bool, len: u64, unit: &str, first: &str) -> ProgressBar {
    if hidden || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    let template =
        format!("{{spinner}} {{elapsed_precise}} [{{bar:24}}] {{pos}}/{{len}} {unit} {{msg}}");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        b.set_style(style.progress_chars("=> "));
    }
    b.set_message(first.to_string());
    b.enable_steady_tick(TICK);
    b
}

/// A ticking spinner on stderr with `msg` and the elapsed time, for a run that reports no
/// steps (hidden when `hidden` or stderr is not a terminal).
pub(super) fn spinner(hidden: bool, msg: &str) -> ProgressBar {
    if hidden || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{spinner} {elapsed_precise} {msg}") {
        b.set_style(style);
    }
    b.set_message(msg.to_string());
    b.enable_steady_tick(TICK);
    b
}

/// The message of an iteration: run, iteration, best objective, feasibility.
pub(super) fn iteration_message(run: usize, runs: usize, r: &IterationRecord) -> String {
    format!(
        "run {run}/{runs} iteration {} best {:.5} {}",
        r.iteration,
        r.best_objective,
        if r.best_feasible {
            "feasible"
        } else {
            "infeasible"
        }
    )
}

/// The observer of `runs` runs on `bar`: each iteration's message (a run starts at iteration
/// 0); with `count`, the bar's position is the evaluations of the runs' records (for a problem
/// not [`Counted`]).
pub(super) fn iterations(
    bar: &ProgressBar,
    runs: usize,
    count: bool,
) -> impl FnMut(&IterationRecord) + Send {
    let b = bar.clone();
    let (mut run, mut before) = (0usize, 0u64);
    move |r: &IterationRecord| {
        if r.iteration == 0 {
            run = (run + 1).min(runs);
            before = b.position();
        }
        if count {
            b.set_position(before + r.evaluations as u64);
        }
        b.set_message(iteration_message(run, runs, r));
    }
}

/// An observer that reports to `inner` and asks the run to stop once `stop` is set.
pub(super) struct Stoppable<'a, F> {
    /// Receives every iteration.
    pub inner: F,
    /// The cancel flag.
    pub stop: &'a AtomicBool,
}

impl<F: FnMut(&IterationRecord)> Observer for Stoppable<'_, F> {
    fn observe(&mut self, record: &IterationRecord) {
        (self.inner)(record)
    }
    fn stop_requested(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// Why an evaluation was not made: the run was interrupted before it began.
pub(super) const SKIPPED: &str = "not evaluated: interrupted";

/// `inner` with every finished evaluation counted on a progress bar; once `stop` is set, the
/// evaluations of the batch not yet begun fail as [`SKIPPED`] (so that an interrupt ends the
/// iteration after the evaluations running now, not after the whole batch).
pub(super) struct Counted<'a> {
    inner: &'a dyn Problem,
    bar: ProgressBar,
    done: AtomicUsize,
    stop: &'a AtomicBool,
    first_failure: std::sync::Mutex<Option<String>>,
}

impl<'a> Counted<'a> {
    /// `inner` counted on `bar`, stopped by `stop`.
    pub(super) fn new(inner: &'a dyn Problem, bar: &ProgressBar, stop: &'a AtomicBool) -> Self {
        Self {
            inner,
            bar: bar.clone(),
            done: AtomicUsize::new(0),
            stop,
            first_failure: std::sync::Mutex::new(None),
        }
    }

    /// Why the first evaluation that failed (not one skipped after an interrupt) failed: what
    /// a run none of whose evaluations succeeded tells the user (a Slurm job refused by
    /// `sbatch`, a passage that derails).
    pub(super) fn first_failure(&self) -> Option<String> {
        self.first_failure.lock().ok().and_then(|f| f.clone())
    }

    fn note(&self, e: &Evaluation) {
        if let (Some(why), Ok(mut first)) = (&e.failed, self.first_failure.lock()) {
            if first.is_none() && why != SKIPPED {
                *first = Some(why.clone());
            }
        }
    }

    fn count(&self, n: usize) {
        let done = self.done.fetch_add(n, Ordering::Relaxed) + n;
        self.bar.set_position(done as u64);
    }
}

impl Problem for Counted<'_> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if self.stop.load(Ordering::Relaxed) {
            return Evaluation::failure(SKIPPED);
        }
        let e = self.inner.evaluate(x);
        self.note(&e);
        self.count(1);
        e
    }
    fn name(&self) -> String {
        self.inner.name()
    }
    fn evaluate_elsewhere(&self, points: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        let evals = self.inner.evaluate_elsewhere(points)?;
        evals.iter().for_each(|e| self.note(e));
        self.count(evals.len());
        Some(evals)
    }
}
