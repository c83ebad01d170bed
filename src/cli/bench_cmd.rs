//! `frogbench bench [SESSION]`: timings of the standard passage for each vehicle
//! configuration, and the real-time factor (simulated time / wall time).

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
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub runs: u32,
    /// Configurations to time.
    #[arg(long, value_delimiter = ',', default_value = "wheelset,bogie,vehicle",
          value_parser = ["wheelset", "bogie", "vehicle"])]
    pub models: Vec<String>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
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
    let (session, base) = load_session(a.session.as_deref())?;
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
    if a.json {
        return to_json(&out);
    }
    let mut s = String::from(
        "Standard passage (session run settings), one core, median of the timed runs:\n",
    );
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
