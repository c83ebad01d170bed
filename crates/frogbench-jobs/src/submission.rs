//! A campaign as a Slurm job array: one array task per shard (`campaign run-shard FILE
//! --shard i --of K`), only the shards with runs still missing; the record of the submissions
//! (`<results>/slurm/submissions.jsonl`) and Slurm's view of each (`squeue`, `sacct`).
//! docs/campaigns.md, "Slurm". Nothing here prints: the CLI turns the values into its text.

use crate::slurm::{self, ArrayJob, SlurmError, TaskState};
use frogbench_study::campaign::runs::{local_shards, shard_range};
use frogbench_study::campaign::{pending, Campaign, CampaignError, Status};
use frogbench_study::fsutil::atomic_write;
use frogbench_study::fsutil::read::{read_text, DATA_FILE};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The most array tasks of one submission: the range table's
/// [`frogbench_study::ranges::SLURM_MAX_TASKS`].
pub const MAX_TASKS: usize = frogbench_study::ranges::SLURM_MAX_TASKS;

/// Runs per shard: of `campaign run`'s shard files, and of an array task when the number of
/// tasks is not given (a kill loses at most this many runs' work).
pub const RUNS_PER_SHARD: usize = 64;

/// Why a job could not be submitted or followed.
#[derive(Debug, Error)]
pub enum JobError {
    /// A value given is out of its range or cannot reach a job script (bad input); the text
    /// names the flag or the value.
    #[error("{0}")]
    Input(String),
    /// A Slurm command failed, was missing or timed out.
    #[error(transparent)]
    Slurm(#[from] SlurmError),
    /// The campaign or its result files.
    #[error(transparent)]
    Campaign(#[from] CampaignError),
    /// A file or folder of the job could not be read or written (not the user's input).
    #[error("{path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl JobError {
    /// Whether the error is the user's input or Slurm's answer to it (CLI exit 2) rather than
    /// an internal failure.
    pub fn is_input(&self) -> bool {
        match self {
            JobError::Input(_) | JobError::Slurm(_) => true,
            JobError::Campaign(e) => e.is_input(),
            JobError::Io { .. } => false,
        }
    }

    /// The I/O error `source` on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> JobError {
        JobError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// `p` made absolute (the compute nodes start elsewhere).
pub(crate) fn absolute(p: &Path) -> Result<PathBuf, JobError> {
    std::path::absolute(p).map_err(|e| JobError::io(p, e))
}

/// How the array tasks are asked for (`campaign submit`, `optimise --executor slurm`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct JobOptions {
    /// Partition (queue) of the tasks, or the cluster's default.
    pub partition: Option<String>,
    /// Wall-time limit per task in Slurm's format (`30`, `01:00:00`, `1-00`), or the
    /// partition's default.
    pub time: Option<String>,
    /// Number of shards K = array tasks, or one per [`RUNS_PER_SHARD`] runs (at most
    /// [`MAX_TASKS`]).
    pub tasks: Option<usize>,
    /// CPUs per task; each task runs its shard on that many threads (1..=1024).
    pub cpus_per_task: usize,
    /// Memory per task in Slurm's format (`2G`), or the partition's default.
    pub mem: Option<String>,
    /// The frogbench binary the compute nodes run, or the running one.
    pub frogbench: Option<PathBuf>,
}

impl JobOptions {
    /// Checks the options' ranges (bad input names the flag).
    pub fn check(&self) -> Result<(), JobError> {
        // The counts' ranges are the range table's (`slurm` flags).
        let count = |flag: &str, v: usize| {
            frogbench_study::ranges::check_count("slurm", flag, v as u64)
                .map_err(|e| JobError::Input(e.to_string()))
        };
        if let Some(k) = self.tasks {
            count("--tasks", k)?;
        }
        count("--cpus-per-task", self.cpus_per_task)?;
        // Every value that reaches a job script, refused before anything is written or run.
        let texts = [
            ("--partition", self.partition.clone()),
            ("--time", self.time.clone()),
            ("--mem", self.mem.clone()),
            (
                "--frogbench",
                self.frogbench
                    .as_ref()
                    .map(|p| p.to_string_lossy().into_owned()),
            ),
        ];
        for (flag, v) in texts {
            if let Some(v) = v {
                crate::slurm::plain(flag, &v).map_err(JobError::Input)?;
            }
        }
        Ok(())
    }
}

/// What a submission did.
#[derive(Debug, Clone, PartialEq)]
pub enum Submitted {
    /// Every run has a result: nothing went to the queue.
    Nothing,
    /// The job script only (a dry run) and the shards it would run.
    Script(String, Vec<usize>),
    /// Submitted and recorded.
    Job(Submission),
}

/// Submits the shards of `c` (K from `opts`) with runs still missing, unless `dry_run`;
/// refuses result files of another or a changed campaign before anything is submitted.
/// Returns K and what was done.
pub fn submit_campaign(
    c: &Campaign,
    opts: &JobOptions,
    dry_run: bool,
) -> Result<(usize, Submitted), JobError> {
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
    let dir = absolute(&slurm_dir(c))?;
    let frogbench = match &opts.frogbench {
        Some(p) => p.clone(),
        None => {
            std::env::current_exe().map_err(|e| JobError::io(Path::new("the running binary"), e))?
        }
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
        campaign: absolute(&c.file)?,
    };
    let text = slurm::script(&job).map_err(JobError::Input)?;
    if dry_run {
        return Ok((k, Submitted::Script(text, job.tasks)));
    }
    std::fs::create_dir_all(&dir).map_err(|e| JobError::io(&dir, e))?;
    let mut previous = submissions(c)?;
    let script = dir.join(format!("submit-{}.sh", previous.len() + 1));
    atomic_write(&script, text.as_bytes()).map_err(|e| JobError::io(&script, e))?;
    let id = slurm::submit(&script)?;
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

/// The folder of job scripts, task logs and the submission record of `c`.
pub fn slurm_dir(c: &Campaign) -> PathBuf {
    c.results_dir.join("slurm")
}

fn record_path(c: &Campaign) -> PathBuf {
    slurm_dir(c).join("submissions.jsonl")
}

/// The submissions recorded for `c` (none when there is no record); a malformed line is
/// refused naming the record and the line.
pub fn submissions(c: &Campaign) -> Result<Vec<Submission>, JobError> {
    let path = record_path(c);
    let text = match read_text(&path, DATA_FILE) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(JobError::io(&path, e)),
    };
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            serde_json::from_str(l)
                .map_err(|e| JobError::Input(format!("{}, line {}: {e}", path.display(), i + 1)))
        })
        .collect()
}

/// The shards of K with at least one run still to do; reading the result files refuses
/// those of another or a changed campaign (`pending` scans them as `status` does).
fn shards_to_run(c: &Campaign, n: usize, k: usize) -> Result<Vec<usize>, JobError> {
    let todo = pending(c)?;
    Ok((0..k)
        .filter(|&i| shard_range(i, k, n).any(|r| todo[r]))
        .collect())
}

/// Writes the record of `all` as one unit.
fn write_record(c: &Campaign, all: &[Submission]) -> Result<(), JobError> {
    let mut text = String::new();
    for s in all {
        let line = serde_json::to_string(s)
            .map_err(|e| JobError::io(&record_path(c), std::io::Error::other(e)))?;
        text.push_str(&line);
        text.push('\n');
    }
    let path = record_path(c);
    atomic_write(&path, text.as_bytes()).map_err(|e| JobError::io(&path, e))
}

/// Slurm's view of one submission.
#[derive(Debug, Clone, Serialize)]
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

impl SubmissionState {
    /// The tasks as best known: from accounting when enabled, else from the queue.
    pub fn known_tasks(&self) -> &[TaskState] {
        self.accounting.as_deref().unwrap_or(&self.tasks)
    }
}

/// Slurm's state of submission `s` of campaign `c` whose result files are `files`; a Slurm
/// that cannot be asked is reported in the state (`unavailable`), not as an error.
pub fn submission_state(c: &Campaign, files: &Status, s: &Submission) -> SubmissionState {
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
        .filter(|&i| !has_file(i) && known.iter().any(|t| t.task == i && t.ended()))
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

/// `campaign status` with Slurm: the result files and every recorded submission.
#[derive(Debug, Clone, Serialize)]
pub struct FullStatus {
    /// From the result files.
    #[serde(flatten)]
    pub files: Status,
    /// The recorded submissions, newest last.
    pub slurm: Vec<SubmissionState>,
}

/// The status of `c`: its result files and Slurm's state of every recorded submission.
pub fn full_status(c: &Campaign) -> Result<FullStatus, JobError> {
    let files = frogbench_study::campaign::status(c)?;
    let slurm = submissions(c)?
        .iter()
        .map(|s| submission_state(c, &files, s))
        .collect();
    Ok(FullStatus { files, slurm })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn job_options_out_of_range_name_the_flag() {
        let ok = JobOptions {
            cpus_per_task: 1,
            ..JobOptions::default()
        };
        assert!(ok.check().is_ok());
        for (opts, flag) in [
            (
                JobOptions {
                    tasks: Some(0),
                    ..ok.clone()
                },
                "--tasks: expected 1..=1000, found 0",
            ),
            (
                JobOptions {
                    tasks: Some(MAX_TASKS + 1),
                    ..ok.clone()
                },
                "--tasks: expected 1..=1000, found 1001",
            ),
            (
                JobOptions {
                    cpus_per_task: 0,
                    ..ok.clone()
                },
                "--cpus-per-task: expected 1..=1024, found 0",
            ),
        ] {
            let e = opts.check().unwrap_err();
            assert!(e.is_input(), "{e}");
            assert!(e.to_string().starts_with(flag), "{e}");
        }
    }
}
