//! `frogbench campaign submit FILE --slurm`: a campaign as a Slurm job array, one array task
//! per shard (`campaign run-shard FILE --shard i --of K`), only the shards with runs still
//! missing; and the Slurm half of `campaign status` (the recorded submissions' tasks from
//! `squeue`/`sacct`). docs/campaigns.md, "Slurm".

use super::campaign_cmd::{load_campaign, status_report, status_text, FileArgs, RUNS_PER_SHARD};
use super::{to_json, CliError, CmdResult};
use clap::Args;
use frogbench_jobs::slurm::{self, ArrayJob, TaskState};
use frogbench_models::fsutil::atomic_write;
use frogbench_study::campaign::runs::{local_shards, shard_range};
use frogbench_study::campaign::{pending, Campaign, Status};
use serde::{Deserialize, Serialize};
use std::fmt::Write;
use std::path::PathBuf;

/// The most array tasks of one submission (Slurm's default `MaxArraySize` is 1001).
pub const MAX_TASKS: usize = 1000;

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
/// slurm`).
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
    /// Checks the options' ranges (bad input names the flag).
    pub fn check(&self) -> Result<(), CliError> {
        if self.tasks == Some(0) || self.tasks.is_some_and(|k| k > MAX_TASKS) {
            return Err(CliError::Input(format!(
                "--tasks {}: expected 1..={MAX_TASKS} array tasks",
                self.tasks.unwrap_or(0)
            )));
        }
        if self.cpus_per_task == 0 || self.cpus_per_task > 1024 {
            return Err(CliError::Input(format!(
                "--cpus-per-task {}: expected 1..=1024",
                self.cpus_per_task
            )));
        }
        Ok(())
    }
}

/// What a submission did.
pub enum Submitted {
    /// Every run has a result: nothing went to the queue.
    Nothing,
    /// The job script only (`--dry-run`) and the shards it would run.
    Script(String, Vec<usize>),
    /// Submitted and recorded.
    Job(Submission),
}

/// Submits the shards of `c` (K from `opts`) with runs still missing, unless `dry_run`;
/// refuses result files of another or a changed campaign before anything is submitted.
pub fn submit_campaign(
    c: &Campaign,
    opts: &JobOptions,
    dry_run: bool,
) -> Result<(usize, Submitted), CliError> {
    opts.check()?;
    let n = c.run_count();
    let k = opts
        .tasks
        .unwrap_or_else(|| local_shards(n, RUNS_PER_SHARD).min(MAX_TASKS))
        .min(n.max(1));
    let shards = shards_to_run(c, n, k)?;
    if shards.is_empty() {
        return Ok((k, Submitted::Nothing));
    }
    let abs = |p: &std::path::Path| {
        std::path::absolute(p).map_err(|e| CliError::Internal(format!("{}: {e}", p.display())))
    };
    let dir = abs(&slurm_dir(c))?;
    let frogbench = match &opts.frogbench {
        Some(p) => p.clone(),
        None => std::env::current_exe()
            .map_err(|e| CliError::Internal(format!("the running binary: {e}")))?,
    };
    let job = ArrayJob {
        name: format!("frogbench-{}", c.name.trim_end_matches(".toml")),
        tasks: shards,
        of: k,
        partition: opts.partition.clone(),
        time: opts.time.clone(),
        cpus_per_task: opts.cpus_per_task,
        mem: opts.mem.clone(),
        log_dir: dir.clone(),
        frogbench,
        campaign: abs(&c.file)?,
    };
    let text = slurm::script(&job).map_err(CliError::Input)?;
    if dry_run {
        return Ok((k, Submitted::Script(text, job.tasks)));
    }
    std::fs::create_dir_all(&dir)
        .map_err(|e| CliError::Internal(format!("{}: {e}", dir.display())))?;
    let mut previous = submissions(c)?;
    let script = dir.join(format!("submit-{}.sh", previous.len() + 1));
    atomic_write(&script, text.as_bytes())
        .map_err(|e| CliError::Internal(format!("{}: {e}", script.display())))?;
    let id = slurm::submit(&script).map_err(|e| CliError::Input(e.to_string()))?;
    let sub = Submission {
        job: id,
        checksum: c.checksum.clone(),
        shards: job.tasks,
        of: k,
        script,
    };
    previous.push(sub.clone());
    write_record(c, &previous)?;
    Ok((k, Submitted::Job(sub)))
}

/// One submission, as recorded in `<results>/slurm/submissions.jsonl`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Submission {
    /// Slurm's job id of the array.
    pub job: String,
    /// The campaign's checksum when submitted.
    pub checksum: String,
    /// The shards submitted (array task indices).
    pub shards: Vec<usize>,
    /// The number of shards K.
    pub of: usize,
    /// The job script.
    pub script: PathBuf,
}

/// The folder of job scripts, task logs and the submission record.
fn slurm_dir(c: &Campaign) -> PathBuf {
    c.results_dir.join("slurm")
}

fn record_path(c: &Campaign) -> PathBuf {
    slurm_dir(c).join("submissions.jsonl")
}

/// The submissions recorded for `c` (none when there is no record).
pub fn submissions(c: &Campaign) -> Result<Vec<Submission>, CliError> {
    let path = record_path(c);
    let text = match frogbench_models::fsutil::read::read_text(
        &path,
        frogbench_models::fsutil::read::DATA_FILE,
    ) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(CliError::Internal(format!("{}: {e}", path.display()))),
    };
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            serde_json::from_str(l)
                .map_err(|e| CliError::Input(format!("{}, line {}: {e}", path.display(), i + 1)))
        })
        .collect()
}

/// The shards of K with at least one run still to do; reading the result files refuses
/// those of another or a changed campaign (`pending` scans them as `status` does).
fn shards_to_run(c: &Campaign, n: usize, k: usize) -> Result<Vec<usize>, CliError> {
    let todo = pending(c).map_err(super::campaign_cmd::campaign_error)?;
    Ok((0..k)
        .filter(|&i| shard_range(i, k, n).any(|r| todo[r]))
        .collect())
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
    let (k, done) = submit_campaign(&c, &a.job, a.dry_run)?;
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
    finish(&a, &report, text)
}

fn finish(a: &SubmitArgs, report: &SubmitReport, text: String) -> CmdResult {
    if a.file.json {
        to_json(report)
    } else {
        Ok(text)
    }
}

fn write_record(c: &Campaign, all: &[Submission]) -> Result<(), CliError> {
    let mut text = String::new();
    for s in all {
        let line = serde_json::to_string(s).map_err(|e| CliError::Internal(e.to_string()))?;
        text.push_str(&line);
        text.push('\n');
    }
    let path = record_path(c);
    atomic_write(&path, text.as_bytes())
        .map_err(|e| CliError::Internal(format!("{}: {e}", path.display())))
}

/// Slurm's view of one submission.
#[derive(Debug, Serialize)]
pub struct SubmissionState {
    /// Job id.
    pub job: String,
    /// Shards submitted, of K.
    pub shards: Vec<usize>,
    /// K.
    pub of: usize,
    /// Whether it was submitted for the campaign as it is now (same checksum).
    pub current: bool,
    /// The tasks slurmctld still knows (`squeue -t all`).
    pub tasks: Vec<TaskState>,
    /// The tasks from accounting (`sacct`), when enabled.
    pub accounting: Option<Vec<TaskState>>,
    /// Submitted shards that Slurm reports ended (not pending or running) without a result
    /// file: failed, timed out, cancelled or killed.
    pub lost: Vec<usize>,
    /// Why Slurm could not be asked, if it could not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unavailable: Option<String>,
}

/// `campaign status` with Slurm: the result files and every recorded submission.
#[derive(Debug, Serialize)]
pub struct FullStatus {
    /// From the result files.
    #[serde(flatten)]
    pub files: Status,
    /// The recorded submissions, newest last.
    pub slurm: Vec<SubmissionState>,
}

/// Whether Slurm reports the task as ended.
pub(super) fn ended(state: &str) -> bool {
    !matches!(
        state,
        "PENDING"
            | "RUNNING"
            | "CONFIGURING"
            | "COMPLETING"
            | "REQUEUED"
            | "RESIZING"
            | "SUSPENDED"
    )
}

fn submission_state(c: &Campaign, files: &Status, s: &Submission) -> SubmissionState {
    let (tasks, unavailable) = match slurm::queue(&s.job) {
        Ok(t) => (t, None),
        Err(e) => (Vec::new(), Some(e.to_string())),
    };
    let accounting = slurm::accounting(&s.job);
    let has_file = |i: usize| {
        files
            .missing_shards
            .iter()
            .any(|(of, missing)| *of == s.of && !missing.contains(&i))
    };
    let known = accounting.as_ref().unwrap_or(&tasks);
    let lost = s
        .shards
        .iter()
        .copied()
        .filter(|&i| !has_file(i) && known.iter().any(|t| t.task == i && ended(&t.state)))
        .collect();
    SubmissionState {
        job: s.job.clone(),
        shards: s.shards.clone(),
        of: s.of,
        current: s.checksum == c.checksum,
        tasks,
        accounting,
        lost,
        unavailable,
    }
}

/// Runs `campaign status`: the result files, and Slurm's state of the recorded submissions.
pub fn status(a: FileArgs) -> CmdResult {
    let (c, _, _) = load_campaign(&a.file)?;
    let files = status_report(&c)?;
    let slurm = submissions(&c)?
        .iter()
        .map(|s| submission_state(&c, &files, s))
        .collect();
    let full = FullStatus { files, slurm };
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
                let mut counts: Vec<(String, usize)> = Vec::new();
                for t in s.accounting.as_ref().unwrap_or(&s.tasks) {
                    match counts.iter_mut().find(|(st, _)| *st == t.state) {
                        Some((_, k)) => *k += 1,
                        None => counts.push((t.state.clone(), 1)),
                    }
                }
                let said: Vec<String> = counts
                    .iter()
                    .map(|(st, k)| format!("{k} {}", st.to_lowercase()))
                    .collect();
                let _ = writeln!(
                    out,
                    ": {}",
                    if said.is_empty() {
                        "no longer in the queue".to_string()
                    } else {
                        said.join(", ")
                    }
                );
            }
        }
        if !s.lost.is_empty() {
            let logs = slurm_dir(&c);
            let _ = writeln!(
                out,
                "  ended without a result file: shards {:?} (logs {}/{}_<shard>.out); \
                 `campaign submit` again runs them",
                s.lost,
                logs.display(),
                s.job
            );
        }
    }
    Ok(out)
}
