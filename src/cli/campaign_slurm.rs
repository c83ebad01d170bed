//! `frogbench campaign submit FILE --slurm` and the Slurm half of `campaign status`: the
//! arguments, the messages and the reports; the submission, its record and Slurm's view of it
//! are the job layer's (`frogbench_jobs::submission`). docs/campaigns.md, "Slurm".

use super::campaign_cmd::{load_campaign, status_text, FileArgs};
use super::{to_json, CliError, CmdResult};
use clap::Args;
use frogbench_jobs::submission::{
    self, full_status, slurm_dir, submit_campaign, JobError, SubmissionState, Submitted,
};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `campaign submit`.
#[derive(Debug, Args)]
pub struct SubmitArgs {
    #[command(flatten)]
    pub file: FileArgs,
    /// Submit to Slurm (`sbatch`), the scheduler frogbench supports.
    #[arg(long)]
    pub slurm: bool,
    #[command(flatten)]
    pub job: JobOptions,
    /// Print the job script and submit nothing.
    #[arg(long)]
    pub dry_run: bool,
}

/// How the array tasks are asked for (shared by `campaign submit` and `optimise --executor
/// slurm`): the flags of the job layer's `JobOptions`.
#[derive(Debug, Clone, Args)]
pub struct JobOptions {
    /// Partition (queue) of the tasks (default: the cluster's default partition).
    #[arg(long, value_name = "P")]
    pub partition: Option<String>,
    /// Wall-time limit per task in Slurm's format (`30`, `01:00:00`, `1-00`).
    #[arg(long, value_name = "T")]
    pub time: Option<String>,
    /// Number of shards K = array tasks (default: one per 64 runs, at most 1000).
    #[arg(long, value_name = "K")]
    pub tasks: Option<usize>,
    /// CPUs per task; each task runs its shard on that many threads.
    #[arg(long, value_name = "C", default_value_t = 1)]
    pub cpus_per_task: usize,
    /// Memory per task in Slurm's format (`2G`); default: the partition's.
    #[arg(long, value_name = "M")]
    pub mem: Option<String>,
    /// The frogbench binary the compute nodes run (default: this one).
    #[arg(long, value_name = "PATH")]
    pub frogbench: Option<PathBuf>,
}

impl JobOptions {
    /// The job layer's options.
    pub fn options(&self) -> submission::JobOptions {
        submission::JobOptions {
            partition: self.partition.clone(),
            time: self.time.clone(),
            tasks: self.tasks,
            cpus_per_task: self.cpus_per_task,
            mem: self.mem.clone(),
            frogbench: self.frogbench.clone(),
        }
    }

    /// Checks the options' ranges (bad input names the flag).
    pub fn check(&self) -> Result<(), CliError> {
        Ok(self.options().check()?)
    }
}

/// A job layer error as a CLI error: the user's input or Slurm's answer (exit 2), or internal
/// (exit 1).
impl From<JobError> for CliError {
    fn from(e: JobError) -> CliError {
        if e.is_input() {
            CliError::Input(e.to_string())
        } else {
            CliError::Internal(e.to_string())
        }
    }
}

/// The JSON report of `submit`.
#[derive(Debug, Serialize)]
struct SubmitReport {
    campaign: String,
    runs: usize,
    of: usize,
    shards: Vec<usize>,
    job: Option<String>,
    script: Option<PathBuf>,
    dry_run: bool,
}

/// Runs `campaign submit`.
pub fn submit(a: SubmitArgs) -> CmdResult {
    if !a.slurm {
        return Err(CliError::Input(
            "campaign submit: name the scheduler with --slurm (the one frogbench submits to); \
             `campaign run` runs the campaign on this machine"
                .into(),
        ));
    }
    let (c, n, _) = load_campaign(&a.file.file)?;
    let (k, done) = submit_campaign(&c, &a.job.options(), a.dry_run)?;
    let mut report = SubmitReport {
        campaign: c.file.display().to_string(),
        runs: n,
        of: k,
        shards: Vec::new(),
        job: None,
        script: None,
        dry_run: a.dry_run,
    };
    let text = match done {
        Submitted::Nothing => "nothing to submit: every run has a result\n".to_string(),
        Submitted::Script(text, shards) => {
            report.shards = shards;
            text
        }
        Submitted::Job(sub) => {
            let said = format!(
                "submitted job {}: {} array tasks of {k} shards ({n} runs), script {}\n\
                 follow it with `frogbench campaign status {}`\n",
                sub.job,
                sub.shards.len(),
                sub.script.display(),
                a.file.file.display()
            );
            report.shards = sub.shards;
            report.job = Some(sub.job);
            report.script = Some(sub.script);
            said
        }
    };
    if a.file.json {
        to_json(&report)
    } else {
        Ok(text)
    }
}

/// The tasks of `s` counted by state, as `2 running, 1 completed`, in the order first seen.
fn state_counts(s: &SubmissionState) -> String {
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for t in s.known_tasks() {
        match counts.iter_mut().find(|(st, _)| *st == t.state) {
            Some((_, k)) => *k += 1,
            None => counts.push((&t.state, 1)),
        }
    }
    if counts.is_empty() {
        return "no longer in the queue".into();
    }
    let said: Vec<String> = counts
        .iter()
        .map(|(st, k)| format!("{k} {}", st.to_lowercase()))
        .collect();
    said.join(", ")
}

/// Runs `campaign status`: the result files, and Slurm's state of the recorded submissions.
pub fn status(a: FileArgs) -> CmdResult {
    let (c, _, _) = load_campaign(&a.file)?;
    let full = full_status(&c)?;
    if a.json {
        return to_json(&full);
    }
    let mut out = status_text(&full.files);
    for s in &full.slurm {
        let _ = write!(
            out,
            "slurm job {}: {} shards of {}{}",
            s.job,
            s.shards.len(),
            s.of,
            if s.current {
                ""
            } else {
                " (for an earlier version of the campaign)"
            }
        );
        match &s.unavailable {
            Some(why) => {
                let _ = writeln!(out, "; Slurm not asked: {why}");
            }
            None => {
                let _ = writeln!(out, ": {}", state_counts(s));
            }
        }
        if !s.lost.is_empty() {
            let _ = writeln!(
                out,
                "  ended without a result file: shards {:?} (logs {}/{}_<shard>.out); \
                 `campaign submit` again runs them",
                s.lost,
                slurm_dir(&c).display(),
                s.job
            );
        }
    }
    Ok(out)
}
