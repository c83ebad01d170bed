//! Slurm through its commands: the job-array script of a campaign (`sbatch`), its submission,
//! the state of its array tasks (`squeue`, and `sacct` where accounting is enabled) and its
//! cancellation (`scancel`). Only
//! the job layer runs these programs, each killed after a timeout; the engine knows nothing of
//! Slurm.

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A job array of `frogbench campaign run-shard` tasks.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayJob {
    /// The job's name (`--job-name`).
    pub name: String,
    /// The array task indices to run (shards of `of`), increasing.
    pub tasks: Vec<usize>,
    /// The number of shards the campaign is split into (`--of`).
    pub of: usize,
    /// The partition (`--partition`), or the cluster's default.
    pub partition: Option<String>,
    /// The time limit per task (`--time`, Slurm's formats: `MM`, `HH:MM:SS`, `D-HH`), or the
    /// partition's default.
    pub time: Option<String>,
    /// CPUs per task (`--cpus-per-task`): each task runs its shard on that many threads.
    pub cpus_per_task: usize,
    /// Memory per task (`--mem`, e.g. `2G`), or the partition's default.
    pub mem: Option<String>,
    /// Folder of the tasks' standard output and error (`%A_%a.out`).
    pub log_dir: PathBuf,
    /// The frogbench binary the tasks run (it must be reachable from the compute nodes).
    pub frogbench: PathBuf,
    /// The campaign file (absolute, on a file system the nodes share).
    pub campaign: PathBuf,
}

/// `s` quoted for a POSIX shell.
fn quote(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._-+=:,@%".contains(c))
    {
        return s.to_string();
    }
    format!("'{}'", s.replace('\'', r"'\''"))
}

fn quote_path(p: &Path) -> String {
    quote(&p.to_string_lossy())
}

/// The array specification of `tasks` (`0-3,5,7-9`).
pub fn array_spec(tasks: &[usize]) -> String {
    let mut out = Vec::new();
    let mut i = 0;
    while i < tasks.len() {
        let mut j = i;
        while j + 1 < tasks.len() && tasks[j + 1] == tasks[j] + 1 {
            j += 1;
        }
        out.push(if j > i {
            format!("{}-{}", tasks[i], tasks[j])
        } else {
            tasks[i].to_string()
        });
        i = j + 1;
    }
    out.join(",")
}

/// Refuses a value with a control character (a newline ends a `#SBATCH` comment line, so the
/// rest would run as a command on the compute node; quoting does not help inside a comment).
pub fn plain(what: &str, v: &str) -> Result<(), String> {
    match v.chars().find(|c| c.is_control()) {
        Some(c) => Err(format!(
            "{what}: {:?} holds the control character {:?}, which a job script cannot carry",
            v, c
        )),
        None => Ok(()),
    }
}

/// The `sbatch` script of `job`: array task `i` runs
/// `frogbench campaign run-shard CAMPAIGN --shard i --of K -j CPUS`; refused, naming the value,
/// when a value that reaches the script holds a control character.
pub fn script(job: &ArrayJob) -> Result<String, String> {
    plain("the job name (from the campaign file's name)", &job.name)?;
    for (what, v) in [
        ("--partition", &job.partition),
        ("--time", &job.time),
        ("--mem", &job.mem),
    ] {
        if let Some(v) = v {
            plain(what, v)?;
        }
    }
    for (what, p) in [
        ("the campaign's results folder", &job.log_dir),
        ("--frogbench", &job.frogbench),
        ("the campaign file", &job.campaign),
    ] {
        plain(what, &p.to_string_lossy())?;
    }
    let mut s = String::from("#!/bin/bash\n");
    let _ = writeln!(s, "# frogbench campaign job array (docs/campaigns.md).");
    let _ = writeln!(s, "#SBATCH --job-name={}", quote(&job.name));
    let _ = writeln!(s, "#SBATCH --array={}", array_spec(&job.tasks));
    let _ = writeln!(s, "#SBATCH --ntasks=1");
    let _ = writeln!(s, "#SBATCH --cpus-per-task={}", job.cpus_per_task);
    if let Some(p) = &job.partition {
        let _ = writeln!(s, "#SBATCH --partition={}", quote(p));
    }
    if let Some(t) = &job.time {
        let _ = writeln!(s, "#SBATCH --time={}", quote(t));
    }
    if let Some(m) = &job.mem {
        let _ = writeln!(s, "#SBATCH --mem={}", quote(m));
    }
    let log = job.log_dir.join("%A_%a.out");
    let _ = writeln!(s, "#SBATCH --output={}", quote_path(&log));
    s.push_str("set -euo pipefail\n");
    let _ = writeln!(
        s,
        "exec {} campaign run-shard {} --shard \"$SLURM_ARRAY_TASK_ID\" --of {} -j {}",
        quote_path(&job.frogbench),
        quote_path(&job.campaign),
        job.of,
        job.cpus_per_task
    );
    Ok(s)
}

/// How long `sbatch` may take to accept a job array before it is killed, s: slurmctld answers
/// a submission within seconds; a minute covers a loaded controller.
pub const SBATCH_TIMEOUT_S: u64 = 60;

/// How long `squeue`, `sacct` or `scancel` may take to answer before it is killed, s.
pub const QUERY_TIMEOUT_S: u64 = 20;

/// The environment variable that replaces every timeout (whole seconds, at least 1): for
/// tests with a fake Slurm command that never answers.
pub const TIMEOUT_ENV: &str = "FROGBENCH_SLURM_TIMEOUT_S";

/// Why a Slurm command failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SlurmError {
    /// The program is not installed (not on `PATH`).
    Missing(String),
    /// It ran and failed: its name, exit status and what it printed.
    Failed(String),
    /// It did not end within the timeout and was killed: the command line and the timeout, s.
    TimedOut(String, u64),
}

impl std::fmt::Display for SlurmError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SlurmError::Missing(p) => write!(
                f,
                "{p} not found: Slurm's client commands are needed (Debian: slurm-client; see \
                 docs/campaigns.md)"
            ),
            SlurmError::Failed(m) => f.write_str(m),
            SlurmError::TimedOut(cmd, s) => write!(
                f,
                "{cmd} did not end within {s} s and was killed: is slurmctld reachable \
                 (`scontrol ping`)? Nothing was recorded; try again when Slurm answers"
            ),
        }
    }
}

impl std::error::Error for SlurmError {}

/// The timeout of `program`, s: [`SBATCH_TIMEOUT_S`] for `sbatch`, [`QUERY_TIMEOUT_S`] for the
/// queries and `scancel`, or the whole seconds of [`TIMEOUT_ENV`] when it is set.
fn timeout_s(program: &str) -> u64 {
    let given = std::env::var(TIMEOUT_ENV)
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .filter(|&s| s >= 1);
    given.unwrap_or(if program == "sbatch" {
        SBATCH_TIMEOUT_S
    } else {
        QUERY_TIMEOUT_S
    })
}

/// Runs `program args` and returns its standard output; killed after [`timeout_s`].
fn run(program: &str, args: &[&str]) -> Result<String, SlurmError> {
    run_within(
        program,
        args,
        std::time::Duration::from_secs(timeout_s(program)),
    )
}

/// As [`run`] with the timeout `limit`: the child is killed when it has not ended by then. Its
/// output is read by two threads (a full pipe would block it); after a kill they are left to
/// end on their own, since a grandchild (a shell script's `sleep`) may hold the pipes open.
fn run_within(
    program: &str,
    args: &[&str],
    limit: std::time::Duration,
) -> Result<String, SlurmError> {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = Command::new(program)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                SlurmError::Missing(program.into())
            } else {
                SlurmError::Failed(format!("{program}: {e}"))
            }
        })?;
    let reader = |pipe: Option<Box<dyn Read + Send>>| {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut buf = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut buf);
            }
            let _ = tx.send(buf);
        });
        rx
    };
    let stdout = reader(child.stdout.take().map(|p| Box::new(p) as _));
    let stderr = reader(child.stderr.take().map(|p| Box::new(p) as _));
    let start = std::time::Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(st)) => break st,
            Ok(None) if start.elapsed() < limit => {
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
            Ok(None) => {
                let _ = child.kill();
                let _ = child.wait();
                let line = std::iter::once(program).chain(args.iter().copied());
                return Err(SlurmError::TimedOut(
                    line.collect::<Vec<_>>().join(" "),
                    limit.as_secs().max(1),
                ));
            }
            Err(e) => return Err(SlurmError::Failed(format!("{program}: {e}"))),
        }
    };
    // The child has ended; its pipes close unless a grandchild still holds them.
    let grace = std::time::Duration::from_secs(2);
    let out = stdout.recv_timeout(grace).unwrap_or_default();
    let err = stderr.recv_timeout(grace).unwrap_or_default();
    if !status.success() {
        let err = String::from_utf8_lossy(&err);
        let said = err.trim();
        return Err(SlurmError::Failed(format!(
            "{program} {} failed ({}){}",
            args.join(" "),
            status,
            if said.is_empty() {
                String::new()
            } else {
                format!(": {said}")
            }
        )));
    }
    Ok(String::from_utf8_lossy(&out).into_owned())
}

/// Submits the script at `path` with `sbatch --parsable`; returns the array's job id.
pub fn submit(path: &Path) -> Result<String, SlurmError> {
    let out = run("sbatch", &["--parsable", &path.to_string_lossy()])?;
    // `--parsable` prints `jobid` or `jobid;cluster`.
    let id = out.trim().split(';').next().unwrap_or("").to_string();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        return Err(SlurmError::Failed(format!(
            "sbatch printed no job id: {:?}",
            out.trim()
        )));
    }
    Ok(id)
}

/// Cancels job `id` (every task of the array) with `scancel`, killed after the timeout like
/// the other Slurm commands.
pub fn cancel(id: &str) -> Result<(), SlurmError> {
    run("scancel", &[id]).map(|_| ())
}

/// One array task's state as Slurm reports it.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct TaskState {
    /// The array task index (the shard).
    pub task: usize,
    /// Slurm's state (`PENDING`, `RUNNING`, `COMPLETED`, `FAILED`, `TIMEOUT`, ...).
    pub state: String,
}

impl TaskState {
    /// Whether Slurm reports the task as ended (not pending, running or about to run again).
    pub fn ended(&self) -> bool {
        !matches!(
            self.state.as_str(),
            "PENDING"
                | "RUNNING"
                | "CONFIGURING"
                | "COMPLETING"
                | "REQUEUED"
                | "RESIZING"
                | "SUSPENDED"
        )
    }
}

/// Parses `task|state` lines; lines of a pending range (`0-3|PENDING`, `[4-7]|PENDING`) give
/// one entry per task.
fn parse_states(text: &str) -> Vec<TaskState> {
    let mut out = Vec::new();
    for line in text.lines() {
        let Some((task, state)) = line.trim().split_once('|') else {
            continue;
        };
        let state = state.split('|').next().unwrap_or("").trim();
        let state = state.split_whitespace().next().unwrap_or("").to_string();
        let task = task.trim().trim_start_matches('[').trim_end_matches(']');
        let task = task.split('%').next().unwrap_or("");
        for part in task.split(',') {
            let range = match part.split_once('-') {
                Some((a, b)) => a.parse::<usize>().ok().zip(b.parse::<usize>().ok()),
                None => part.parse::<usize>().ok().map(|a| (a, a)),
            };
            if let Some((a, b)) = range {
                out.extend((a..=b.min(a + 100_000)).map(|t| TaskState {
                    task: t,
                    state: state.clone(),
                }));
            }
        }
    }
    out.sort_by_key(|t| t.task);
    out
}

/// The array tasks of job `id` that slurmctld still knows (`squeue -t all`: pending,
/// running, and ended ones for `MinJobAge`); an empty list once the job is gone.
pub fn queue(id: &str) -> Result<Vec<TaskState>, SlurmError> {
    match run(
        "squeue",
        &["-h", "-r", "-t", "all", "-j", id, "-o", "%K|%T"],
    ) {
        Ok(out) => Ok(parse_states(&out)),
        Err(SlurmError::Failed(m)) if m.contains("Invalid job id") => Ok(Vec::new()),
        Err(e) => Err(e),
    }
}

/// The array tasks of job `id` from the accounting database (`sacct`), or None when sacct is
/// missing or accounting is disabled (as on the CI's single-node cluster).
pub fn accounting(id: &str) -> Option<Vec<TaskState>> {
    let out = run(
        "sacct",
        &["-n", "-P", "-X", "-j", id, "--format=JobID,State"],
    )
    .ok()?;
    // JobID is `<array job>_<task>`.
    let lines: String = out
        .lines()
        .filter_map(|l| {
            let (job, state) = l.split_once('|')?;
            let (_, task) = job.split_once('_')?;
            Some(format!("{task}|{state}\n"))
        })
        .collect();
    Some(parse_states(&lines))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_specs_compress_runs_of_tasks() {
        assert_eq!(array_spec(&[0, 1, 2, 3]), "0-3");
        assert_eq!(array_spec(&[0, 1, 2, 3, 5, 7, 8, 9]), "0-3,5,7-9");
        assert_eq!(array_spec(&[4]), "4");
    }

    #[test]
    fn the_script_runs_one_shard_per_array_task_with_quoted_paths() {
        let job = ArrayJob {
            name: "fb-study".into(),
            tasks: vec![0, 1, 3],
            of: 4,
            partition: Some("short".into()),
            time: Some("00:30:00".into()),
            cpus_per_task: 2,
            mem: None,
            log_dir: PathBuf::from("/data/my study.results/slurm"),
            frogbench: PathBuf::from("/opt/frogbench/bin/frogbench"),
            campaign: PathBuf::from("/data/it's.toml"),
        };
        let s = script(&job).unwrap();
        assert!(s.starts_with("#!/bin/bash\n"), "{s}");
        for line in [
            "#SBATCH --array=0-1,3",
            "#SBATCH --cpus-per-task=2",
            "#SBATCH --partition=short",
            "#SBATCH --time=00:30:00",
            "#SBATCH --output='/data/my study.results/slurm/%A_%a.out'",
            "exec /opt/frogbench/bin/frogbench campaign run-shard '/data/it'\\''s.toml' \
             --shard \"$SLURM_ARRAY_TASK_ID\" --of 4 -j 2",
        ] {
            assert!(s.lines().any(|l| l == line), "no `{line}` in:\n{s}");
        }
        assert!(!s.contains("--mem"), "{s}");
    }

    #[test]
    fn values_with_control_characters_never_reach_the_script() {
        // A newline would end the #SBATCH comment line and run the rest on the node.
        let base = ArrayJob {
            name: "frogbench-study".into(),
            tasks: vec![0],
            of: 1,
            partition: None,
            time: None,
            cpus_per_task: 1,
            mem: None,
            log_dir: "/data/r/slurm".into(),
            frogbench: "/opt/frogbench".into(),
            campaign: "/data/c.toml".into(),
        };
        assert!(script(&base).is_ok());
        let bad = "short\nrm -rf ~";
        let cases = [
            ArrayJob {
                name: bad.into(),
                ..base.clone()
            },
            ArrayJob {
                partition: Some(bad.into()),
                ..base.clone()
            },
            ArrayJob {
                time: Some(bad.into()),
                ..base.clone()
            },
            ArrayJob {
                mem: Some(bad.into()),
                ..base.clone()
            },
            ArrayJob {
                log_dir: format!("/data/{bad}").into(),
                ..base.clone()
            },
            ArrayJob {
                frogbench: format!("/opt/{bad}").into(),
                ..base.clone()
            },
            ArrayJob {
                campaign: format!("/data/{bad}.toml").into(),
                ..base.clone()
            },
        ];
        for job in cases {
            let e = script(&job).unwrap_err();
            assert!(e.contains("control character"), "{e}");
        }
    }

    #[test]
    fn task_states_parse_single_tasks_and_pending_ranges() {
        let text = "2|RUNNING\n[4-6%2]|PENDING\n0|COMPLETED\n1|FAILED\nnoise\n";
        let s = parse_states(text);
        let got: Vec<(usize, &str)> = s.iter().map(|t| (t.task, t.state.as_str())).collect();
        assert_eq!(
            got,
            [
                (0, "COMPLETED"),
                (1, "FAILED"),
                (2, "RUNNING"),
                (4, "PENDING"),
                (5, "PENDING"),
                (6, "PENDING")
            ]
        );
        // sacct's "CANCELLED by 0" keeps the state word.
        assert_eq!(parse_states("3|CANCELLED by 0")[0].state, "CANCELLED");
    }

    #[test]
    fn pending_and_running_tasks_have_not_ended() {
        let t = |s: &str| TaskState {
            task: 0,
            state: s.into(),
        };
        for s in ["PENDING", "RUNNING", "COMPLETING", "REQUEUED"] {
            assert!(!t(s).ended(), "{s}");
        }
        for s in [
            "COMPLETED",
            "FAILED",
            "TIMEOUT",
            "CANCELLED",
            "OUT_OF_MEMORY",
        ] {
            assert!(t(s).ended(), "{s}");
        }
    }

    #[test]
    fn scancel_has_the_queries_timeout() {
        assert_eq!(timeout_s("scancel"), timeout_s("squeue"));
        if std::env::var_os(TIMEOUT_ENV).is_none() {
            assert_eq!(timeout_s("scancel"), QUERY_TIMEOUT_S);
            assert_ne!(timeout_s("scancel"), timeout_s("sbatch"));
        }
    }

    #[test]
    fn a_missing_program_is_named() {
        let e = run("frogbench-no-such-sbatch", &[]).unwrap_err();
        assert_eq!(e, SlurmError::Missing("frogbench-no-such-sbatch".into()));
        assert!(e.to_string().contains("not found"), "{e}");
    }

    #[test]
    fn a_command_that_does_not_end_is_killed_at_the_timeout() {
        let limit = std::time::Duration::from_secs(1);
        let e = run_within("sleep", &["30"], limit).unwrap_err();
        assert_eq!(e, SlurmError::TimedOut("sleep 30".into(), 1));
        assert!(e.to_string().contains("did not end within 1 s"), "{e}");
        // One that ends in time gives its output.
        assert_eq!(run_within("echo", &["12"], limit).unwrap(), "12\n");
    }
}
