//! The headless command-line interface: each part of the engine as a subcommand with human
//! or JSON output. Exit codes: 0 success, 2 bad input (a one-line message; a command line that
//! clap refuses gets clap's whole message, usage line included), 1 internal failure.

mod bench_cmd;
mod campaign_cmd;
mod campaign_slurm;
mod contact_at_cmd;
mod contact_cmd;
mod doe_cmd;
mod evaluate_cmd;
mod executor;
mod export_cmd;
mod finite;
mod geometry_cmd;
mod grind_cmd;
mod interrupt;
mod optimise_cmd;
mod pareto_cmd;
mod profile_cmd;
mod progress;
mod shell_cmd;
mod simulate_cmd;
mod sweep_cmd;
mod track_cmd;
pub mod workbench;

use clap::{Parser, Subcommand};
use std::ffi::OsString;
use std::io::Write;
use std::process::ExitCode;

/// frogbench: design of railway crossing noses and of the track elasticity under them.
#[derive(Debug, Parser)]
#[command(name = "frogbench", version, about, long_about = None)]
pub struct Cli {
    /// What to do; without a subcommand the workbench opens on the default session.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Session file the workbench opens (default: the embedded default session).
    #[arg(long, value_name = "FILE")]
    pub session: Option<std::path::PathBuf>,
    /// Mouse support in the workbench (wheel selects, clicks on the tabs switch views).
    #[arg(long)]
    pub mouse: bool,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Profiles: show a wheel or rail profile (library name or file), its kinks and dimensions.
    #[command(subcommand)]
    Profile(profile_cmd::ProfileCommand),
    /// Crossing geometry of a session: rail bodies and derived quantities at x, sweeps along
    /// the crossing, geometric constraints.
    Geometry(geometry_cmd::GeometryArgs),
    /// Wheel-rail contact: Hertz and FASTSIM calculators, quasi-static contact sweeps.
    #[command(subcommand)]
    Contact(contact_cmd::ContactCommand),
    /// The 2-D finite-element track model: passage with per-sleeper pads and USPs, receptance,
    /// static deflection.
    #[command(subcommand)]
    Track(track_cmd::TrackCommand),
    /// One passage of the moving-track vehicle-turnout model: damage indices, objective,
    /// constraints.
    Simulate(simulate_cmd::SimulateArgs),
    /// Timings of the standard passage per vehicle configuration and the real-time factor.
    Bench(bench_cmd::BenchArgs),
    /// The thesis' optimisation problems: I-III on the moving-track model, IV (track
    /// elasticity) on the FE track model (MAM or COBYLA).
    Optimise(optimise_cmd::OptimiseArgs),
    /// The session's design scored against one of the thesis' problems without optimising:
    /// objective, every constraint and the indices behind them, normalised by the reference.
    Evaluate(evaluate_cmd::EvaluateArgs),
    /// Weight sweep of problem I and its compromise (Pareto) set.
    Pareto(pareto_cmd::ParetoArgs),
    /// Paper D 8 two-level full factorial design of experiments on the moving-track model.
    Doe(doe_cmd::DoeArgs),
    /// Campaigns: passages (or problem evaluations) over designs x wheels x alignments x
    /// speeds x loads x friction x vehicles, run locally or shard by shard, collected into one
    /// table and a summary per design (docs/campaigns.md).
    #[command(subcommand)]
    Campaign(campaign_cmd::CampaignCommand),
    /// Grinding templates of the nose (CSV, DXF, SVG) at chosen sections, or the whole
    /// crossing as .slcs slice sets.
    Export(export_cmd::ExportArgs),
    /// The grinding plan of the session's design against a measured crossing (removal and
    /// missing material per section, volumes, deepest points), and the fit of the design to it.
    Grind(grind_cmd::GrindArgs),
    /// The completion script for a shell (bash, zsh, fish, elvish, powershell) on standard
    /// output.
    Completions(shell_cmd::CompletionsArgs),
    /// The manual page (roff) on standard output, or one page per command into --out.
    Man(shell_cmd::ManArgs),
}

/// A failed command: bad input (exit 2), an internal failure (exit 1) or an interrupted run
/// (exit 130).
#[derive(Debug)]
pub enum CliError {
    /// The user's input is wrong: a file, an argument, a value.
    Input(String),
    /// Something failed that is not the user's fault.
    Internal(String),
    /// A signal interrupted the run: the report of the work done so far (printed on standard
    /// output; exit 130).
    Interrupted(String),
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Input(m) | CliError::Internal(m) | CliError::Interrupted(m) => f.write_str(m),
        }
    }
}

impl CliError {
    /// A bad-input error from anything displayable.
    pub fn input(e: impl std::fmt::Display) -> CliError {
        CliError::Input(e.to_string())
    }
}

/// Result of a command: the text to print on standard output.
pub type CmdResult = Result<String, CliError>;

/// Runs the CLI on `args` (including the program name) and returns the process exit code.
/// `workbench` is called when no subcommand is given.
pub fn run<I, T>(args: I, workbench: impl FnOnce(crate::tui::Options) -> ExitCode) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                let _ = e.print();
                return ExitCode::from(2);
            }
            eprint!("{}", usage_error(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    let Some(command) = cli.command else {
        return workbench(crate::tui::Options {
            session: cli.session,
            mouse: cli.mouse,
        });
    };
    let result = match command {
        Command::Profile(c) => profile_cmd::run(c),
        Command::Geometry(a) => geometry_cmd::run(a),
        Command::Contact(c) => contact_cmd::run(c),
        Command::Track(c) => track_cmd::run(c),
        Command::Simulate(a) => simulate_cmd::run(a),
        Command::Bench(a) => bench_cmd::run(a),
        Command::Optimise(a) => optimise_cmd::run(a),
        Command::Evaluate(a) => evaluate_cmd::run(a),
        Command::Pareto(a) => pareto_cmd::run(a),
        Command::Doe(a) => doe_cmd::run(a),
        Command::Campaign(c) => campaign_cmd::run(c),
        Command::Export(a) => export_cmd::run(a),
        Command::Grind(a) => grind_cmd::run(a),
        Command::Completions(a) => shell_cmd::completions(a),
        Command::Man(a) => shell_cmd::man(a),
    };
    match result {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            // A closed pipe (e.g. `| head`) is not an error worth reporting.
            let _ = stdout.write_all(out.as_bytes());
            ExitCode::SUCCESS
        }
        Err(CliError::Input(msg)) => {
            eprintln!("frogbench: error: {}", one_line(&msg));
            ExitCode::from(2)
        }
        Err(CliError::Internal(msg)) => {
            eprintln!("frogbench: internal error: {}", one_line(&msg));
            ExitCode::from(1)
        }
        Err(CliError::Interrupted(out)) => {
            let _ = std::io::stdout().lock().write_all(out.as_bytes());
            ExitCode::from(interrupt::INTERRUPTED_EXIT as u8)
        }
    }
}

/// The CLI help text (for the workbench placeholder and the README).
pub fn help_text() -> String {
    use clap::CommandFactory;
    Cli::command().render_help().to_string()
}

/// clap's whole message for a command line it refused (what was wrong, the missing
/// argument's name, the possible values, a similar subcommand, the usage line and the pointer
/// to --help), its first line under the tool's own prefix `frogbench: error: `.
fn usage_error(clap_text: &str) -> String {
    let body = clap_text.trim_end();
    let body = body.strip_prefix("error: ").unwrap_or(body);
    format!("frogbench: error: {body}\n")
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Loads the session at `path` (or the embedded default) and the folder its relative paths
/// start from; load warnings go to standard error.
fn load_session(
    path: Option<&std::path::Path>,
) -> Result<(frogbench_study::session::Session, std::path::PathBuf), CliError> {
    match path {
        None => Ok((
            frogbench_study::session::Session::default_session(),
            std::path::PathBuf::from("."),
        )),
        Some(p) => {
            let loaded = frogbench_study::session::Session::load(p).map_err(CliError::input)?;
            for w in &loaded.warnings {
                eprintln!("frogbench: warning: {w}");
            }
            let base = p
                .parent()
                .filter(|d| !d.as_os_str().is_empty())
                .unwrap_or(std::path::Path::new("."))
                .to_path_buf();
            Ok((loaded.session, base))
        }
    }
}

/// `Err` (bad input naming the flag and its range, in the flag's unit) for the first
/// `(flag, value)` of `command` outside its range in the models' range table.
fn flags(command: &'static str, values: &[(&str, f64)]) -> Result<(), CliError> {
    for &(flag, v) in values {
        frogbench_study::ranges::check_flag(command, flag, v).map_err(CliError::input)?;
    }
    Ok(())
}

/// `Err` (bad input naming the flag and its range) for the first count `(flag, value)` of
/// `command` given (`Some`) and outside its range in the models' range table.
fn counts(command: &'static str, values: &[(&str, Option<usize>)]) -> Result<(), CliError> {
    for &(flag, v) in values {
        if let Some(v) = v {
            frogbench_study::ranges::check_count(command, flag, v as u64)
                .map_err(CliError::input)?;
        }
    }
    Ok(())
}

/// A simulation's error as the CLI reports it: bad input (exit 2), with a budget refusal
/// naming the session keys to change, or an internal failure.
fn sim_error(e: frogbench_models::sim::SimError) -> CliError {
    use frogbench_models::sim::SimError;
    match e {
        SimError::Input(m) => CliError::Input(m),
        SimError::Budget(b) => CliError::Input(b.render(frogbench_study::run::session_key)),
        other => CliError::Internal(other.to_string()),
    }
}

/// Pretty JSON of a serialisable value, newline-terminated.
fn to_json<T: serde::Serialize>(v: &T) -> CmdResult {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| CliError::Internal(e.to_string()))
}

/// Rounds to `digits` decimals for output (keeps JSON readable; 1e-6 mm is far below any
/// measurement).
fn round(v: f64, digits: i32) -> f64 {
    let f = 10f64.powi(digits);
    (v * f).round() / f
}

/// Points in mm rounded to 1e-6 mm.
fn points_mm(p: &frogbench_models::profile::Profile) -> Vec<[f64; 2]> {
    p.points_mm()
        .into_iter()
        .map(|q| [round(q[0], 6), round(q[1], 6)])
        .collect()
}
