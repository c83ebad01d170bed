//! The optimiser on Slurm: every batch of design points an optimiser asks for (MAM's plan,
//! each iteration's points) evaluated as a problem-mode campaign submitted as a Slurm job
//! array, polled until every shard has reported; the results come back as the problem's own
//! evaluations (docs/campaigns.md, "The optimiser on Slurm"). Every batch carries the
//! reference values of the problem this process built, keyed by what they were computed from,
//! so that its array tasks build the problem without running the reference design.

use crate::slurm;
use crate::submission::{absolute, slurm_dir, submit_campaign, JobError, JobOptions, Submitted};
use frogbench_optim::{DesignVariable, Evaluation, Problem};
use frogbench_study::campaign::{problem_table, results, status, Campaign};
use frogbench_study::fsutil::atomic_write;
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::passage::ReferenceValues;
use frogbench_study::problems::{reference_key, ModelProblem, ProblemKind};
use frogbench_study::run::resolved::InputKey;
use std::fmt::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

/// What the batch campaigns are made of.
#[derive(Debug, Clone)]
pub struct BatchSpec {
    /// The problem.
    pub kind: ProblemKind,
    /// Problem IV's variables.
    pub variant: ElasticityVariant,
    /// The objective weights given to the optimiser, if any.
    pub weights: Option<[f64; 2]>,
    /// The session file the problem is built from (each array task builds it again, from the
    /// reference values its batch carries).
    pub session: PathBuf,
    /// The folder of the batch campaigns and their results.
    pub dir: PathBuf,
    /// How the array tasks are asked for.
    pub job: JobOptions,
}

/// A problem whose batches are evaluated as Slurm job arrays.
pub struct SlurmProblem<'a> {
    inner: &'a dyn ModelProblem,
    spec: BatchSpec,
    poll: Duration,
    stop: &'a AtomicBool,
    batches: AtomicUsize,
    /// `inner`'s reference values with their key ([`reference_key`]), carried by every batch.
    carried: Option<(InputKey, ReferenceValues)>,
}

/// The most optimisations one folder of batches holds (`run-001` ...).
const MAX_RUNS: usize = 100_000;

impl<'a> SlurmProblem<'a> {
    /// `inner` (the problem `spec` describes, built from `spec.session`; `spec.job` is checked
    /// by every submission) with its batches as campaigns in a new folder `run-NNN` of
    /// `spec.dir` (created); `stop` (a signal) cancels the job of the batch under way. Every
    /// batch carries `inner`'s reference values (`[problem.reference]`, when it has them), so
    /// that the array tasks build the problem without running its reference.
    pub fn new(
        inner: &'a dyn ModelProblem,
        mut spec: BatchSpec,
        stop: &'a AtomicBool,
    ) -> Result<Self, JobError> {
        std::fs::create_dir_all(&spec.dir).map_err(|e| JobError::io(&spec.dir, e))?;
        spec.session = absolute(&spec.session)?;
        // Each optimisation in a folder of its own (`run-001`, `run-002`, ...): a batch file of
        // an earlier run must not meet the results of another's.
        let top = absolute(&spec.dir)?;
        let run = (1..=MAX_RUNS)
            .map(|i| top.join(format!("run-{i:03}")))
            .find(|d| !d.exists())
            .ok_or_else(|| {
                JobError::Input(format!("{}: {MAX_RUNS} runs already", top.display()))
            })?;
        std::fs::create_dir(&run).map_err(|e| JobError::io(&run, e))?;
        spec.dir = run;
        let carried = inner.reference_values().map(|(inputs, values)| {
            let key = reference_key(spec.kind, spec.variant, spec.weights, inputs);
            (key, values)
        });
        Ok(Self {
            inner,
            spec,
            poll: Duration::from_millis(500),
            stop,
            batches: AtomicUsize::new(0),
            carried,
        })
    }

    /// The folder of this optimisation's batches (`run-NNN`).
    pub fn dir(&self) -> &std::path::Path {
        &self.spec.dir
    }

    /// Evaluates `points` as one job array; an error when the batch could not be run.
    fn batch(&self, points: &[Vec<f64>]) -> Result<Vec<Evaluation>, String> {
        let n = self.batches.fetch_add(1, Ordering::Relaxed) + 1;
        let file = self.spec.dir.join(format!("batch-{n:04}.toml"));
        let text = batch_text(&self.spec, n, self.carried.as_ref(), points)?;
        atomic_write(&file, text.as_bytes()).map_err(|e| format!("{}: {e}", file.display()))?;
        let c = Campaign::load(&file).map_err(|e| e.to_string())?;
        let job = match submit_campaign(&c, &self.spec.job, false).map_err(|e| e.to_string())? {
            (_, Submitted::Job(sub)) => Some(sub.job),
            _ => None,
        };
        loop {
            let st = status(&c).map_err(|e| e.to_string())?;
            if st.missing == 0 && st.error == 0 {
                break;
            }
            if self.stop.load(Ordering::Relaxed) {
                return Err(match job.as_deref().map(slurm::cancel) {
                    Some(Err(e)) => format!("interrupted; cancelling the job failed: {e}"),
                    _ => "interrupted".into(),
                });
            }
            if let Some(id) = &job {
                let tasks = slurm::queue(id).map_err(|e| e.to_string())?;
                if !tasks.iter().any(|t| !t.ended()) {
                    // Ended without every result: read the status once more (a file may
                    // have been renamed into place just now), then give up.
                    let again = status(&c).map_err(|e| e.to_string())?;
                    if again.missing == 0 && again.error == 0 {
                        break;
                    }
                    return Err(format!(
                        "job {id} ended with {} runs missing and {} in error (logs in {})",
                        again.missing,
                        again.error,
                        slurm_dir(&c).display()
                    ));
                }
            }
            std::thread::sleep(self.poll);
        }
        read(&c, points.len())
    }
}

/// The campaign file of batch `n` of `spec` over `points` (SI, written exactly), carrying the
/// reference values `carried` with their key when given.
fn batch_text(
    spec: &BatchSpec,
    n: usize,
    carried: Option<&(InputKey, ReferenceValues)>,
    points: &[Vec<f64>],
) -> Result<String, String> {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Batch {n} of `frogbench optimise --problem {} --executor slurm`.",
        spec.kind
    );
    let session = toml::Value::String(spec.session.display().to_string());
    let _ = writeln!(s, "base_session = {session}");
    let _ = writeln!(s, "results = \"batch-{n:04}.results\"");
    let reference = carried.map(|(key, values)| (*key, values));
    s.push_str(&problem_table(
        spec.kind,
        spec.variant,
        spec.weights,
        reference,
    )?);
    s.push_str("[axes]\ndesigns = [\n");
    for x in points {
        let xs: Vec<String> = x.iter().map(|v| format!("{v:?}")).collect();
        let _ = writeln!(s, "    {{ x = [{}] }},", xs.join(", "));
    }
    s.push_str("]\n");
    Ok(s)
}

/// The evaluations of designs 1..=count of batch campaign `c` (design 0 is the campaign's
/// reference).
fn read(c: &Campaign, count: usize) -> Result<Vec<Evaluation>, String> {
    let mut out: Vec<Option<Evaluation>> = vec![None; count];
    for f in results::scan(c, false).map_err(|e| e.to_string())? {
        for row in results::rows(c, &f).map_err(|e| e.to_string())? {
            let row = row.map_err(|e| e.to_string())?;
            let d = c.run(row.index).design();
            let Some(slot) = d.checked_sub(1).and_then(|i| out.get_mut(i)) else {
                continue;
            };
            *slot = Some(row.evaluation());
        }
    }
    out.into_iter()
        .enumerate()
        .map(|(i, e)| e.ok_or_else(|| format!("design {} of the batch has no result", i + 1)))
        .collect()
}

impl Problem for SlurmProblem<'_> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let points = [x.to_vec()];
        self.evaluate_elsewhere(&points)
            .and_then(|mut v| v.pop())
            .unwrap_or_else(|| Evaluation::failure("no result"))
    }
    fn name(&self) -> String {
        self.inner.name()
    }
    fn evaluate_elsewhere(&self, points: &[Vec<f64>]) -> Option<Vec<Evaluation>> {
        Some(self.batch(points).unwrap_or_else(|why| {
            vec![Evaluation::failure(format!("slurm executor: {why}")); points.len()]
        }))
    }
}

#[cfg(test)]
mod tests;
