//! `frogbench campaign plan|run|run-shard|status|collect FILE` (docs/campaigns.md): campaigns
//! of passages or problem evaluations over the product of their axes, run locally in shards
//! (`run`: every missing run, rayon, progress bar) or one shard at a time (`run-shard`, for a
//! job array), their status and their collected results (`submit` and the Slurm half of
//! `status`: `campaign_slurm.rs` on the job layer). Timing (the plan's calibration)
//! happens here, never in the engine.

use super::interrupt::Interrupt;
use super::{to_json, CliError, CmdResult};
use clap::{Args, Subcommand};
use frogbench_study::campaign::runs::{local_shards, shard_range};
use frogbench_study::campaign::{
    collect, run_shard, scan, status, Campaign, CampaignError, Collected, Executor, Row, Status,
};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use std::fmt::Write;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// The campaign subcommands (`submit` and the Slurm half of `status`: `campaign_slurm.rs`).
#[derive(Debug, Subcommand)]
pub enum CampaignCommand {
    /// Number of runs and cases, estimated core-hours from a short calibration, output size.
    Plan(PlanArgs),
    /// Every missing run locally, in parallel, written as shard files.
    Run(RunArgs),
    /// Exactly shard I of K (0-based; a Slurm array task passes $SLURM_ARRAY_TASK_ID).
    RunShard(RunShardArgs),
    /// A Slurm job array, one task per shard with runs still missing (`--slurm`).
    Submit(super::campaign_slurm::SubmitArgs),
    /// Runs done, failed, in error and missing, and the shard files, from the result files;
    /// the recorded Slurm submissions' tasks from squeue/sacct.
    Status(FileArgs),
    /// The results table, the summary per design and the spread plot, from the shard files.
    Collect(FileArgs),
}

/// A campaign file and the output format.
#[derive(Debug, Args)]
pub struct FileArgs {
    /// Campaign file (TOML, docs/campaigns.md).
    pub file: PathBuf,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `campaign plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    #[command(flatten)]
    pub file: FileArgs,
    /// Runs timed in-process (one thread) for the estimate; 0: no calibration.
    #[arg(long, value_name = "N", default_value_t = 2)]
    pub calibrate: usize,
}

/// Arguments of `campaign run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub file: FileArgs,
    /// Threads (default: every core available to the process).
    #[arg(short = 'j', long = "jobs", value_name = "N")]
    pub jobs: Option<usize>,
    /// Delete result files of another campaign or of a changed campaign instead of refusing.
    #[arg(long)]
    pub overwrite: bool,
}

/// Arguments of `campaign run-shard`.
#[derive(Debug, Args)]
pub struct RunShardArgs {
    #[command(flatten)]
    pub run: RunArgs,
    /// The shard, 0-based (< --of).
    #[arg(long, value_name = "I")]
    pub shard: usize,
    /// Number of shards (> 0).
    #[arg(long, value_name = "K")]
    pub of: usize,
}

/// Runs per shard file of `campaign run` (a kill loses at most this many runs' work), as
/// the job layer's array tasks.
pub const RUNS_PER_SHARD: usize = frogbench_jobs::submission::RUNS_PER_SHARD;

/// The most runs a campaign may have (the status keeps a byte per run).
pub const MAX_RUNS: usize = 100_000_000;

/// The version written into result files.
const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Runs a campaign subcommand.
pub fn run(c: CampaignCommand) -> CmdResult {
    match c {
        CampaignCommand::Plan(a) => plan(a),
        CampaignCommand::Run(a) => run_local(a),
        CampaignCommand::RunShard(a) => run_one_shard(a),
        CampaignCommand::Submit(a) => super::campaign_slurm::submit(a),
        CampaignCommand::Status(a) => super::campaign_slurm::status(a),
        CampaignCommand::Collect(a) => collect_cmd(a),
    }
}

/// A campaign error as a CLI error: the user's input (exit 2) or internal (exit 1).
pub(super) fn campaign_error(e: CampaignError) -> CliError {
    if e.is_input() {
        CliError::Input(e.to_string())
    } else {
        CliError::Internal(e.to_string())
    }
}

/// Loads and checks the campaign `path` (every file it names read, the result files already
/// there checked against it): the campaign, its number of runs and its checksum.
pub(super) fn load_campaign(path: &Path) -> Result<(Campaign, usize, String), CliError> {
    let c = Campaign::load(path).map_err(campaign_error)?;
    let n = c.run_count();
    if n > MAX_RUNS {
        return Err(CliError::Input(format!(
            "{}: axes: {n} runs; at most {MAX_RUNS} per campaign (split it)",
            path.display()
        )));
    }
    let sum = c.checksum.clone();
    Ok((c, n, sum))
}

/// `Err` naming `-j/--jobs` and its range when the thread count is outside the range table's.
fn jobs_in_range(jobs: Option<usize>) -> Result<(), CliError> {
    super::counts("campaign run", &[("--jobs", jobs)])
}

/// A pool of `jobs` threads (checked by [`jobs_in_range`] before anything is loaded).
fn pool(jobs: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Internal(format!("thread pool: {e}")))
}

fn bar(hidden: bool, total: u64) -> ProgressBar {
    if hidden || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} {elapsed_precise} [{bar:30}] {pos}/{len} runs {msg} (eta {eta})",
    ) {
        b.set_style(style.progress_chars("=> "));
    }
    b.enable_steady_tick(std::time::Duration::from_millis(200));
    b
}

/// What `run` and `run-shard` report.
#[derive(Debug, Serialize)]
struct RunReport {
    campaign: String,
    checksum: String,
    runs: usize,
    ran: usize,
    skipped: usize,
    failed_now: usize,
    files: Vec<PathBuf>,
    interrupted: bool,
    status: Status,
}

/// Runs `shards` (`(i, k)` pairs) of the campaign `c` of `n` runs, one after the other.
fn execute(a: &RunArgs, c: &Campaign, n: usize, shards: &[(usize, usize)]) -> CmdResult {
    if a.overwrite {
        scan(c, true).map_err(campaign_error)?;
    }
    let before = status_report(c)?;
    let interrupt = Interrupt::install()?;
    let pool = pool(a.jobs)?;
    let todo = shards
        .iter()
        .map(|&(i, k)| shard_range(i, k, n).len())
        .sum::<usize>()
        .min(before.missing + before.error);
    let bar = bar(a.file.json, todo as u64);
    interrupt.attach(&bar);
    let failed = std::sync::atomic::AtomicUsize::new(0);
    let done = |r: &Row| {
        if r.outcome != frogbench_study::campaign::Outcome::Ok {
            failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        bar.inc(1);
    };
    let (mut ran, mut skipped, mut files) = (0, 0, Vec::new());
    pool.install(|| -> Result<(), CliError> {
        let exec = Executor::new(c).map_err(campaign_error)?;
        for &(i, k) in shards {
            if interrupt.raised() {
                break;
            }
            let stop: &AtomicBool = interrupt.flag();
            let o = run_shard(c, &exec, i, k, VERSION, stop, &done).map_err(campaign_error)?;
            ran += o.ran;
            skipped += o.skipped;
            files.extend(o.written);
        }
        Ok(())
    })?;
    bar.finish_and_clear();
    let report = RunReport {
        campaign: c.file.display().to_string(),
        checksum: c.checksum.clone(),
        runs: n,
        ran,
        skipped,
        failed_now: failed.into_inner(),
        files,
        interrupted: interrupt.raised(),
        status: status_report(c)?,
    };
    if a.file.json {
        return interrupt.finish(to_json(&report));
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} runs; ran {} now ({} failed), {} had results{}",
        report.campaign,
        n,
        ran,
        report.failed_now,
        skipped,
        if report.interrupted {
            "; interrupted: the finished runs are kept, run again to continue"
        } else {
            ""
        }
    );
    for f in &report.files {
        let _ = writeln!(out, "wrote {}", f.display());
    }
    out.push_str(&status_text(&report.status));
    interrupt.finish(Ok(out))
}

fn run_local(a: RunArgs) -> CmdResult {
    jobs_in_range(a.jobs)?;
    let (c, n, _) = load_campaign(&a.file.file)?;
    let k = local_shards(n, RUNS_PER_SHARD);
    let shards: Vec<(usize, usize)> = (0..k).map(|i| (i, k)).collect();
    execute(&a, &c, n, &shards)
}

fn run_one_shard(a: RunShardArgs) -> CmdResult {
    jobs_in_range(a.run.jobs)?;
    if a.of == 0 {
        return Err(CliError::Input(
            "--of 0: expected at least one shard".into(),
        ));
    }
    if a.shard >= a.of {
        return Err(CliError::Input(format!(
            "--shard {}: expected 0..={} (shards are 0-based, < --of {})",
            a.shard,
            a.of - 1,
            a.of
        )));
    }
    let (c, n, _) = load_campaign(&a.run.file.file)?;
    if a.of > n.max(1) {
        return Err(CliError::Input(format!(
            "--of {}: at most the campaign's {n} runs (one run per shard)",
            a.of
        )));
    }
    execute(&a.run, &c, n, &[(a.shard, a.of)])
}

/// The status of `c` from its result files: the part of `campaign status` that reads the
/// results folder (the Slurm queue is asked elsewhere).
fn status_report(c: &Campaign) -> Result<Status, CliError> {
    status(c).map_err(campaign_error)
}

/// `status` as text.
pub(super) fn status_text(s: &Status) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "runs {}: ok {}, failed {}, error {}, missing {}",
        s.runs, s.ok, s.failed, s.error, s.missing
    );
    if !s.missing_runs.is_empty() {
        let more = if s.missing > s.missing_runs.len() {
            " ..."
        } else {
            ""
        };
        let _ = writeln!(out, "missing: {}{more}", s.missing_runs.join(" "));
    }
    let _ = writeln!(out, "shard files: {}", s.files.len());
    for (of, missing) in &s.missing_shards {
        if !missing.is_empty() {
            let list: Vec<String> = missing.iter().map(|i| i.to_string()).collect();
            let _ = writeln!(out, "shards of {of} without a file: {}", list.join(" "));
        }
    }
    out
}

fn show(v: Option<f64>) -> String {
    v.map_or("-".into(), |x| format!("{x:.4}"))
}

fn collect_text(r: &Collected) -> String {
    let mut out = String::new();
    for f in &r.files {
        let _ = writeln!(out, "wrote {}", f.display());
    }
    let _ = writeln!(out, "{} rows, {} runs missing", r.rows, r.missing);
    let _ = writeln!(
        out,
        "{:<28} {:>5} {:>6} {:>5} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7}",
        "design",
        "ok",
        "failed",
        "error",
        "missing",
        "mean",
        "sd",
        "rsd",
        "worst",
        "robust",
        "g_rsd"
    );
    for d in &r.designs {
        let s = d.objective.spread;
        let label: String = d.label.chars().take(28).collect();
        let _ = writeln!(
            out,
            "{label:<28} {:>5} {:>6} {:>5} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7}",
            d.ok,
            d.failed,
            d.error,
            d.missing,
            show(s.map(|s| s.mean)),
            show(s.map(|s| s.std_dev)),
            show(s.map(|s| s.rsd)),
            show(d.objective.range.map(|r| r.1)),
            show(d.robust.as_ref().map(|r| r.objective)),
            show(d.robust.as_ref().map(|r| r.g_rsd)),
        );
    }
    out
}

fn collect_cmd(a: FileArgs) -> CmdResult {
    let (c, _, _) = load_campaign(&a.file)?;
    let r = collect(&c).map_err(campaign_error)?;
    if a.json {
        return to_json(&r);
    }
    Ok(collect_text(&r))
}

/// What `campaign plan` reports.
#[derive(Debug, Serialize)]
struct Plan {
    campaign: String,
    checksum: String,
    mode: String,
    axes: Vec<(String, usize)>,
    runs: usize,
    cases: usize,
    shards_of_run: usize,
    results: PathBuf,
    calibration: Option<Calibration>,
}

/// The calibration of `campaign plan`: wall times of runs on one thread.
#[derive(Debug, Serialize)]
struct Calibration {
    runs: usize,
    setup_seconds: f64,
    seconds_per_run: f64,
    estimated_core_hours: f64,
    bytes_per_row: f64,
    bytes_per_series: f64,
    estimated_output_bytes: f64,
}

fn calibrate(c: &Campaign, n: usize, count: usize) -> Result<Calibration, CliError> {
    let one = pool(Some(1))?;
    one.install(|| {
        let t0 = Instant::now();
        let exec = Executor::new(c).map_err(campaign_error)?;
        let setup = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let (mut row_bytes, mut series_bytes) = (0usize, 0usize);
        let k = count.min(n);
        for i in 0..k {
            let out = exec.run_one(&c.run(i));
            row_bytes += serde_json::to_string(&out.row).map_or(0, |s| s.len() + 1);
            series_bytes += out.series.map_or(0, |s| s.len());
        }
        let per_run = t1.elapsed().as_secs_f64() / k.max(1) as f64;
        let per_row = row_bytes as f64 / k.max(1) as f64;
        let per_series = series_bytes as f64 / k.max(1) as f64;
        Ok(Calibration {
            runs: k,
            setup_seconds: setup,
            seconds_per_run: per_run,
            estimated_core_hours: per_run * n as f64 / 3600.0,
            bytes_per_row: per_row,
            bytes_per_series: per_series,
            estimated_output_bytes: (per_row + per_series) * n as f64,
        })
    })
}

fn plan(a: PlanArgs) -> CmdResult {
    super::counts("campaign plan", &[("--calibrate", Some(a.calibrate))])?;
    let (c, n, sum) = load_campaign(&a.file.file)?;
    let calibration = (a.calibrate > 0)
        .then(|| calibrate(&c, n, a.calibrate))
        .transpose()?;
    let mode = match &c.mode {
        frogbench_study::campaign::Mode::Passage { .. } => "passage".to_string(),
        frogbench_study::campaign::Mode::Problem { kind, .. } => format!("problem {kind}"),
    };
    let p = Plan {
        campaign: c.file.display().to_string(),
        checksum: sum,
        mode,
        axes: frogbench_study::campaign::AXES
            .iter()
            .zip(c.axis_lengths())
            .map(|(a, n)| (a.to_string(), n))
            .collect(),
        runs: n,
        cases: c.case_count(),
        shards_of_run: local_shards(n, RUNS_PER_SHARD),
        results: c.results_dir.clone(),
        calibration,
    };
    if a.file.json {
        return to_json(&p);
    }
    let mut out = String::new();
    let _ = writeln!(out, "{} ({}), checksum {}", p.campaign, p.mode, p.checksum);
    let axes: Vec<String> = p.axes.iter().map(|(a, n)| format!("{a} {n}")).collect();
    let _ = writeln!(out, "axes: {}", axes.join(", "));
    let _ = writeln!(
        out,
        "{} runs, {} cases; `campaign run` writes {} shard files to {}",
        p.runs,
        p.cases,
        p.shards_of_run,
        p.results.display()
    );
    if let Some(k) = &p.calibration {
        let _ = writeln!(
            out,
            "calibration: {} runs on one thread, {:.3} s per run (setup {:.2} s): about {:.3} core-hours",
            k.runs, k.seconds_per_run, k.setup_seconds, k.estimated_core_hours
        );
        let _ = writeln!(
            out,
            "output: {:.0} bytes per row{}, about {:.1} MB",
            k.bytes_per_row,
            if k.bytes_per_series > 0.0 {
                format!(" + {:.0} bytes of series", k.bytes_per_series)
            } else {
                String::new()
            },
            k.estimated_output_bytes / 1e6
        );
    }
    Ok(out)
}
