//! `frogbench bench [SESSION]`: timings of the standard passage for each vehicle
//! configuration, and the real-time factor (simulated time / wall time), beside the machine's
//! load and core count (figures taken at a load of [`QUIET_LOAD`] or more are flagged: they
//! are not from a quiet machine).

use super::{load_session, round, to_json, CliError, CmdResult};
use clap::Args;
use frogbench_models::sim::SimError;
use frogbench_study::session::VehicleKind;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Session file (default: the embedded default session: 45 m at 140 km/h, 5 kHz output).
    pub session: Option<PathBuf>,
    /// Timed passages per configuration (the median is reported).
    #[arg(long, default_value_t = 5)]
    pub runs: u32,
    /// Configurations to time.
    #[arg(long, value_delimiter = ',', default_value = "wheelset,bogie,vehicle",
          value_parser = ["wheelset", "bogie", "vehicle"])]
    pub models: Vec<String>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// The 1-minute load average at or above which the machine is not quiet.
pub const QUIET_LOAD: f64 = 1.5;

/// The machine the figures were taken on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Machine {
    /// 1-minute load average before the first timing (`/proc/loadavg`; `None` where the
    /// system does not provide it).
    pub load_1min: Option<f64>,
    /// 1-minute load average after the last timing.
    pub load_1min_end: Option<f64>,
    /// Cores available to this process (`std::thread::available_parallelism`).
    pub cores: usize,
    /// Whether both load averages are known and below [`QUIET_LOAD`].
    pub quiet: bool,
}

/// The 1-minute load average from the text of `/proc/loadavg` (its first field).
pub fn parse_loadavg(text: &str) -> Option<f64> {
    text.split_whitespace()
        .next()?
        .parse::<f64>()
        .ok()
        .filter(|l| l.is_finite() && *l >= 0.0)
}

/// The machine's 1-minute load average now (`None` without `/proc/loadavg`).
fn load_now() -> Option<f64> {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|t| parse_loadavg(&t))
}

impl Machine {
    /// The machine with the load averages taken before and after the timings.
    fn new(load_1min: Option<f64>, load_1min_end: Option<f64>) -> Machine {
        let quiet = [load_1min, load_1min_end]
            .iter()
            .all(|l| l.is_some_and(|l| l < QUIET_LOAD));
        Machine {
            load_1min,
            load_1min_end,
            cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
            quiet,
        }
    }

    /// One line of text: the loads, the cores and, when not quiet, the warning.
    fn describe(&self) -> String {
        let show = |l: Option<f64>| l.map_or_else(|| "unknown".to_string(), |l| format!("{l:.2}"));
        let mut s = format!(
            "Machine: load average (1 min) {} at start, {} at end; {} cores\n",
            show(self.load_1min),
            show(self.load_1min_end),
            self.cores
        );
        if !self.quiet {
            let _ = writeln!(
                s,
                "warning: the load is {QUIET_LOAD} or more (or unknown): these figures are not \
                 from a quiet machine"
            );
        }
        s
    }
}

/// The whole output: the machine and the timings of each configuration (by name).
#[derive(Debug, Serialize)]
pub struct BenchOutput {
    /// The machine the figures were taken on.
    pub machine: Machine,
    /// Timings by configuration name.
    #[serde(flatten)]
    pub models: BTreeMap<String, BenchReport>,
}

/// Timings of one configuration.
#[derive(Debug, Serialize)]
pub struct BenchReport {
    /// Median wall time of one passage (prepared design), ms.
    pub passage_ms: f64,
    /// Fastest passage, ms.
    pub passage_min_ms: f64,
    /// Wall time of preparing the design (rail tables, model, static equilibrium), ms.
    pub prepare_ms: f64,
    /// Time steps of one passage.
    pub steps: u64,
    /// Of which in the crossing zone.
    pub fine_steps: u64,
    /// Wheelsets.
    pub wheelsets: usize,
    /// Simulated time, s.
    pub simulated_s: f64,
    /// Simulated time over the median wall time of a passage.
    pub real_time_factor: f64,
    /// Timed passages.
    pub runs: u32,
}

fn sim_error(e: SimError) -> CliError {
    match e {
        SimError::Input(m) => CliError::Input(m),
        other => CliError::Internal(other.to_string()),
    }
}

/// Runs `bench`.
pub fn run(a: BenchArgs) -> CmdResult {
    super::counts("bench", &[("--runs", Some(a.runs as usize))])?;
    let (session, base) = load_session(a.session.as_deref())?;
    let load_start = load_now();
    let mut out = BTreeMap::new();
    for model in &a.models {
        let mut s = session.clone();
        s.vehicle.model = model.parse().map_err(CliError::Input)?;
        let t = Instant::now();
        let p = frogbench_study::run::inputs::prepare(&s, &base).map_err(sim_error)?;
        let prepare_ms = t.elapsed().as_secs_f64() * 1e3;
        // One untimed warm-up passage.
        let first = p.run().map_err(sim_error)?;
        let mut times = Vec::new();
        for _ in 0..a.runs {
            let t = Instant::now();
            let r = p.run().map_err(sim_error)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(r);
        }
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        out.insert(
            model.clone(),
            BenchReport {
                passage_ms: round(median, 3),
                passage_min_ms: round(times[0], 3),
                prepare_ms: round(prepare_ms, 3),
                steps: first.stats.steps,
                fine_steps: first.stats.fine_steps,
                wheelsets: match s.vehicle.model {
                    VehicleKind::Wheelset => 1,
                    VehicleKind::Bogie => 2,
                    VehicleKind::Vehicle => 4,
                },
                simulated_s: round(first.duration, 6),
                real_time_factor: round(first.duration / (median * 1e-3), 2),
                runs: a.runs,
            },
        );
    }
    let machine = Machine::new(load_start, load_now());
    if a.json {
        return to_json(&BenchOutput {
            machine,
            models: out,
        });
    }
    let mut s = machine.describe();
    s.push_str("Standard passage (session run settings), one core, median of the timed runs:\n");
    let _ = writeln!(
        s,
        "  {:<9} {:>11} {:>11} {:>8} {:>8} {:>10}",
        "model", "passage ms", "prepare ms", "steps", "fine", "real-time"
    );
    for (m, r) in &out {
        let _ = writeln!(
            s,
            "  {:<9} {:>11.1} {:>11.1} {:>8} {:>8} {:>9.1}x",
            m, r.passage_ms, r.prepare_ms, r.steps, r.fine_steps, r.real_time_factor
        );
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_load_is_the_first_field_of_proc_loadavg() {
        assert_eq!(parse_loadavg("0.36 1.19 1.63 3/134 11478\n"), Some(0.36));
        assert_eq!(parse_loadavg(""), None);
        assert_eq!(parse_loadavg("high 1 1"), None);
        assert_eq!(parse_loadavg("-1 0 0"), None);
    }

    #[test]
    fn a_machine_is_quiet_only_below_the_threshold_at_both_ends() {
        assert!(Machine::new(Some(0.2), Some(1.49)).quiet);
        assert!(!Machine::new(Some(0.2), Some(QUIET_LOAD)).quiet);
        assert!(!Machine::new(Some(1.6), Some(0.1)).quiet);
        assert!(!Machine::new(None, Some(0.1)).quiet);
        let busy = Machine::new(Some(8.4), Some(8.3)).describe();
        assert!(
            busy.contains("8.40 at start") && busy.contains("warning"),
            "{busy}"
        );
        assert!(!Machine::new(Some(0.4), Some(0.5))
            .describe()
            .contains("warning"));
    }
}
