//! `frogbench bench [SESSION]`: timings of the standard passage for each vehicle
//! configuration, and the real-time factor (simulated time / wall time), beside the machine's
//! load and core count (figures taken at a load of [`QUIET_LOAD`] or more are flagged: they
//! are not from a quiet machine).

use super::sim_error;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::Args;
use frogbench_models::sim::integrate::ZoneWork;
use frogbench_models::sim::wheel::WorkCounts;
use frogbench_models::units;
use frogbench_models::units::from_ms;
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
    #[arg(long, conflicts_with = "markdown")]
    pub json: bool,
    /// The speed table of docs/simulation.md section 5 (dated, with the load and cores), to
    /// paste there as its newest table.
    #[arg(long)]
    pub markdown: bool,
}

/// The passage targets of the speed table, by configuration: the wall time of one passage on
/// one core of a quiet machine, ms.
pub const PASSAGE_TARGET_MS: [(&str, f64); 3] =
    [("wheelset", 8.0), ("bogie", 25.0), ("vehicle", 50.0)];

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

/// A load average as the figures print it (two decimals, `unknown` where none was read).
fn show_load(l: Option<f64>) -> String {
    l.map_or_else(|| "unknown".to_string(), |l| format!("{l:.2}"))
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
        let mut s = format!(
            "Machine: load average (1 min) {} at start, {} at end; {} cores\n",
            show_load(self.load_1min),
            show_load(self.load_1min_end),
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
    /// The contact work of one passage, summed over the wheels (searches, normal solutions,
    /// FASTSIM runs and what the caches reused instead).
    pub work: WorkCounts,
    /// The same by where the leading wheelset is: before, in and after the crossing zone.
    pub work_by_zone: ZoneWork,
}

/// `secs` seconds after 1970-01-01 00:00 UTC as `YYYY-MM-DD HH:MM` (UTC; the date as the
/// export headers write it).
pub fn utc_minute(secs: u64) -> String {
    let date = frogbench_study::export::utc_date(i64::try_from(secs).unwrap_or(i64::MAX));
    format!("{date} {:02}:{:02}", secs % 86_400 / 3600, secs % 3600 / 60)
}

/// The timings as the speed table of docs/simulation.md section 5: a dated heading with the
/// load and the cores, then one row per configuration in the order asked for.
fn markdown(
    machine: &Machine,
    runs: u32,
    now_secs: u64,
    models: &[String],
    out: &BTreeMap<String, BenchReport>,
) -> String {
    let quiet = if machine.quiet { "" } else { ", not quiet" };
    let mut s = format!(
        "### Measured {} UTC (load average {} at start, {} at end; {} cores{quiet}; \
         `frogbench bench --runs {runs}`)\n\n",
        utc_minute(now_secs),
        show_load(machine.load_1min),
        show_load(machine.load_1min_end),
        machine.cores
    );
    s.push_str("| configuration | passage | prepare | steps (fine) | real-time factor | target (passage) |\n");
    s.push_str("|---|---|---|---|---|---|\n");
    for m in models {
        let Some(r) = out.get(m) else { continue };
        let target = PASSAGE_TARGET_MS
            .iter()
            .find(|(n, _)| n == m)
            .map_or("-".to_string(), |(_, t)| format!("{t} ms"));
        let _ = writeln!(
            s,
            "| {m} | {:.1} ms | {:.1} ms | {} ({}) | {:.1}x | {target} |",
            r.passage_ms, r.prepare_ms, r.steps, r.fine_steps, r.real_time_factor
        );
    }
    s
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
        let prepare_ms = units::to_ms(t.elapsed().as_secs_f64());
        // One untimed warm-up passage.
        let first = p.run().map_err(sim_error)?;
        let mut times = Vec::new();
        for _ in 0..a.runs {
            let t = Instant::now();
            let r = p.run().map_err(sim_error)?;
            times.push(units::to_ms(t.elapsed().as_secs_f64()));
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
                real_time_factor: round(first.duration / from_ms(median), 2),
                runs: a.runs,
                work: first.work,
                work_by_zone: first.stats.work_by_zone,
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
    if a.markdown {
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        return Ok(markdown(&machine, a.runs, now, &a.models, &out));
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

    /// Unix times of known UTC minutes (Python's `datetime(...).timestamp()`), a leap day
    /// and the epoch included.
    #[test]
    fn utc_minutes_of_known_times() {
        assert_eq!(utc_minute(0), "1970-01-01 00:00");
        assert_eq!(utc_minute(951_868_740), "2000-02-29 23:59");
        assert_eq!(utc_minute(1_798_177_200), "2026-12-25 05:40");
    }

    /// The markdown table has the docs' columns, one row per configuration in the order
    /// asked for, the target beside each, and says when the machine was not quiet.
    #[test]
    fn the_markdown_table_has_the_docs_columns() {
        let report = |ms: f64| BenchReport {
            passage_ms: ms,
            passage_min_ms: ms,
            prepare_ms: 19.46,
            steps: 6751,
            fine_steps: 1288,
            wheelsets: 1,
            simulated_s: 1.157,
            real_time_factor: 1.157 / (ms * 1e-3),
            runs: 9,
            work: WorkCounts::default(),
            work_by_zone: ZoneWork::default(),
        };
        let out = BTreeMap::from([
            ("bogie".to_string(), report(69.7)),
            ("wheelset".to_string(), report(22.5)),
        ]);
        let models = ["wheelset".to_string(), "bogie".to_string()];
        let quiet = Machine::new(Some(0.79), Some(0.86));
        let s = markdown(&quiet, 9, 1_798_177_200, &models, &out);
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(
            lines[0],
            "### Measured 2026-12-25 05:40 UTC (load average 0.79 at start, 0.86 at end; \
             {} cores; `frogbench bench --runs 9`)"
                .replace("{}", &quiet.cores.to_string())
        );
        assert_eq!(lines[2], "| configuration | passage | prepare | steps (fine) | real-time factor | target (passage) |");
        assert_eq!(
            lines[4],
            "| wheelset | 22.5 ms | 19.5 ms | 6751 (1288) | 51.4x | 8 ms |"
        );
        assert_eq!(
            lines[5],
            "| bogie | 69.7 ms | 19.5 ms | 6751 (1288) | 16.6x | 25 ms |"
        );
        let busy = markdown(&Machine::new(Some(3.0), Some(3.1)), 9, 0, &models, &out);
        assert!(busy.lines().next().unwrap().contains("not quiet"), "{busy}");
    }
}
