//! `frogbench optimise [SESSION] --problem semi-ellipse|bspline|robust|elasticity`: the
//! thesis' optimisation problems I-III on the moving-track model and IV on the FE track model
//! (`problems`), multi-started
//! with MAM or COBYLA, a progress bar on stderr, the history into the session (`--save`).

use super::campaign_slurm::JobOptions;
use super::executor::{BatchSpec, ExecutorKind, SlurmProblem};
use super::interrupt::{say, Interrupt};
use super::progress;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::{Args, ValueEnum};
use frogbench_models::units;
use frogbench_optim::{
    multi_start, Cobyla, CobylaSettings, DesignVariable, History, Mam, MamSettings,
    MultiStartResult, OptimError, Optimiser, PointRecord, Problem,
};
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::{build, plots, HistoryEntry, Observed, ProblemError, ProblemKind};
use frogbench_study::session::Session;
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The optimisation methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// The multipoint approximation method (thesis 4).
    Mam,
    /// The derivative-free baseline COBYLA.
    Cobyla,
}

/// Search options shared by `optimise` and `pareto`.
#[derive(Debug, Args)]
pub struct SearchArgs {
    /// Number of start points: the reference design, then points drawn uniformly in the box
    /// (default 1; 3 for `--problem elasticity`, whose reference lies on a local optimum at the
    /// stiff-pad bound).
    #[arg(long)]
    pub starts: Option<usize>,
    /// Seed of the random start points.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Evaluation cap of each start (default: the method's, 300).
    #[arg(long, value_name = "N")]
    pub max_evaluations: Option<usize>,
    /// Optimisation method.
    #[arg(long, value_enum, default_value = "mam")]
    pub method: Method,
}

/// The problem of `optimise` and `evaluate`.
#[derive(Debug, Args)]
pub struct ProblemArgs {
    /// Which problem: semi-ellipse (I), bspline (II), robust (III), elasticity (IV).
    #[arg(long)]
    pub problem: ProblemKind,
    /// Variables of problem IV (elasticity; no other problem takes one): `pads` (one
    /// homogeneous pad stiffness, the default), `pads-usps`, `zones` (front/middle/rear pads
    /// and USPs), `sleepers` (every crossing sleeper's pad and USP).
    #[arg(long = "variant", value_name = "VARIANT")]
    pub variant_given: Option<ElasticityVariant>,
    /// Objective weights `w1,w2` of `w1 S/S* + w2 W/W*` (default: the session's for problem
    /// I; 1,0 for II and III, as Paper E; not used by problem IV, whose weights are Paper B's).
    #[arg(long, value_name = "W1,W2")]
    pub weights: Option<String>,
}

impl ProblemArgs {
    /// The weights given, parsed.
    pub fn weights(&self) -> Result<Option<[f64; 2]>, CliError> {
        self.weights.as_deref().map(parse_weights).transpose()
    }

    /// The variant of problem IV (`pads` unless given); `Err` when one is given to a problem
    /// that takes none.
    pub fn variant(&self) -> Result<ElasticityVariant, CliError> {
        match self.variant_given {
            Some(v) if self.problem != ProblemKind::Elasticity => Err(CliError::Input(format!(
                "--variant {}: only --problem elasticity (IV) takes a variant; --problem {} has \
                 none",
                v.name(),
                self.problem
            ))),
            v => Ok(v.unwrap_or(ElasticityVariant::HomogeneousPads)),
        }
    }
}

/// Arguments of `optimise`.
#[derive(Debug, Args)]
pub struct OptimiseArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    #[command(flatten)]
    pub which: ProblemArgs,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Machine-readable output (no progress bar).
    #[arg(long)]
    pub json: bool,
    /// Write the session with the best design and the history appended to this file.
    #[arg(long, value_name = "FILE")]
    pub save: Option<PathBuf>,
    /// Plot the best run's history (objective, constraints, design path) to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Where each batch of design points is evaluated: on this machine's threads (`local`)
    /// or as a Slurm job array per batch (`slurm`; docs/campaigns.md).
    #[arg(long, value_enum, default_value = "local")]
    pub executor: ExecutorKind,
    /// The folder of the batch campaigns and their results (`--executor slurm`; default
    /// `<session stem>.optimise-<problem>/` beside the session, or in the working folder for
    /// the embedded default session).
    #[arg(long, value_name = "DIR")]
    pub executor_dir: Option<PathBuf>,
    #[command(flatten)]
    pub job: JobOptions,
}

/// A constraint is reported active when `g >= 1 - ACTIVE_BAND` (at or within 2 % of its limit,
/// or violated).
pub const ACTIVE_BAND: f64 = 0.02;

pub(super) fn problem_error(e: ProblemError) -> CliError {
    match e {
        ProblemError::Input(m) => CliError::Input(m),
        ProblemError::Reference(m) => CliError::Internal(format!("reference design: {m}")),
    }
}

pub(super) fn optim_error(e: OptimError) -> CliError {
    match e {
        OptimError::InvalidSettings(_) | OptimError::InvalidVariables(_) => {
            CliError::Input(e.to_string())
        }
        other => CliError::Internal(other.to_string()),
    }
}

/// `w1,w2` as two numbers >= 0, not both 0.
pub(super) fn parse_weights(text: &str) -> Result<[f64; 2], CliError> {
    let bad = || {
        CliError::Input(format!(
            "--weights {text:?}: expected two numbers w1,w2 >= 0, not both 0"
        ))
    };
    let v: Vec<f64> = text
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    match v[..] {
        [a, b] if a.is_finite() && b.is_finite() && a >= 0.0 && b >= 0.0 && a + b > 0.0 => {
            Ok([a, b])
        }
        _ => Err(bad()),
    }
}

/// The method with its evaluation cap.
pub(super) fn optimiser(a: &SearchArgs) -> Result<Box<dyn Optimiser>, CliError> {
    super::counts(
        "optimise",
        &[
            ("--starts", a.starts),
            ("--max-evaluations", a.max_evaluations),
        ],
    )?;
    Ok(match a.method {
        Method::Mam => {
            let mut s = MamSettings::default();
            s.max_evaluations = a.max_evaluations.unwrap_or(s.max_evaluations);
            Box::new(Mam::new(s))
        }
        Method::Cobyla => {
            let mut s = CobylaSettings::default();
            s.max_evaluations = a.max_evaluations.unwrap_or(s.max_evaluations);
            Box::new(Cobyla { settings: s })
        }
    })
}

/// A design variable's value at the edge: lengths in mm.
#[derive(Debug, Serialize)]
pub struct NamedValue {
    /// Variable name.
    pub name: String,
    /// Value in `unit`.
    pub value: f64,
    /// "mm" for lengths, "" for dimensionless.
    pub unit: String,
}

/// The factor to the edge unit and the unit's name.
fn edge_unit(v: &DesignVariable) -> (f64, String) {
    let (k, unit) = units::edge_unit(&v.unit);
    (k, unit.to_string())
}

/// `x` (SI) in edge units.
pub(super) fn edge_x(vars: &[DesignVariable], x: &[f64]) -> Vec<f64> {
    vars.iter()
        .zip(x)
        .map(|(v, xi)| round(xi * edge_unit(v).0, 6))
        .collect()
}

/// `x` (SI) as named values in edge units.
pub(super) fn named(vars: &[DesignVariable], x: &[f64]) -> Vec<NamedValue> {
    vars.iter()
        .zip(x)
        .map(|(v, xi)| {
            let (k, unit) = edge_unit(v);
            NamedValue {
                name: v.name.clone(),
                value: round(xi * k, 6),
                unit,
            }
        })
        .collect()
}

/// A constraint of the best design.
#[derive(Debug, Serialize)]
pub struct ConstraintValue {
    /// Name.
    pub name: String,
    /// `g` (feasible when <= 1).
    pub value: f64,
    /// `g >= 1 - ACTIVE_BAND`.
    pub active: bool,
}

/// One evaluated point in the JSON history (x in edge units).
#[derive(Debug, Serialize)]
pub struct PointReport {
    /// The design, edge units.
    pub x: Vec<f64>,
    /// Objective (absent for a failure).
    pub objective: Option<f64>,
    /// Constraint values.
    pub constraints: Vec<f64>,
    /// Why the evaluation failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failed: Option<String>,
}

/// One iteration in the JSON history.
#[derive(Debug, Serialize)]
pub struct IterationReport {
    /// Iteration number from 0.
    pub iteration: usize,
    /// Evaluations so far in this run.
    pub evaluations: usize,
    /// Points evaluated in the iteration.
    pub points: Vec<PointReport>,
    /// Best objective so far.
    pub best_objective: f64,
    /// Whether the best point is feasible.
    pub best_feasible: bool,
    /// Move limits: lower corner of the sub-region, edge units (empty for COBYLA).
    pub move_limits_lower: Vec<f64>,
    /// Upper corner, edge units.
    pub move_limits_upper: Vec<f64>,
    /// Active move limits (`name+`, `name-`).
    pub active_move_limits: Vec<String>,
}

/// One start of the multi-start.
#[derive(Debug, Serialize)]
pub struct RunSummary {
    /// Start point, edge units.
    pub start_x: Vec<f64>,
    /// Best objective of the run.
    pub best_objective: f64,
    /// Feasible.
    pub feasible: bool,
    /// Evaluations.
    pub evaluations: usize,
    /// Iterations.
    pub iterations: usize,
    /// Why it stopped.
    pub termination: String,
}

/// The `optimise --json` report.
#[derive(Debug, Serialize)]
pub struct OptimiseReport {
    /// Problem name.
    pub problem: String,
    /// Method.
    pub method: String,
    /// Seed of the random starts.
    pub seed: u64,
    /// The reference design's variables.
    pub reference_x: Vec<NamedValue>,
    /// The reference design's objective (first evaluation of the first start).
    pub reference_objective: Option<f64>,
    /// Best objective found.
    pub best_objective: f64,
    /// The best design.
    pub best_x: Vec<NamedValue>,
    /// Whether it is feasible.
    pub feasible: bool,
    /// Its constraints.
    pub constraints: Vec<ConstraintValue>,
    /// Evaluations over all starts.
    pub evaluations: usize,
    /// Iterations over all starts.
    pub iterations: usize,
    /// Wall time, s.
    pub seconds: f64,
    /// "complete", or "interrupted" (SIGINT, SIGTERM or SIGHUP: the best point of the
    /// evaluations done; exit status 130).
    pub termination: String,
    /// With `--save`: "saved FILE", or why nothing was saved (after an interrupt, only a
    /// feasible point better than the reference is saved).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub saved: Option<String>,
    /// Every start.
    pub runs: Vec<RunSummary>,
    /// The best run's iterations.
    pub history: Vec<IterationReport>,
}

pub(super) fn point_report(vars: &[DesignVariable], p: &PointRecord) -> PointReport {
    PointReport {
        x: edge_x(vars, &p.x),
        objective: p.objective,
        constraints: p.constraints.clone(),
        failed: p.failed.clone(),
    }
}

fn history_report(h: &History) -> Vec<IterationReport> {
    let v = &h.variables;
    h.iterations
        .iter()
        .map(|r| IterationReport {
            iteration: r.iteration,
            evaluations: r.evaluations,
            points: r.points.iter().map(|p| point_report(v, p)).collect(),
            best_objective: r.best_objective,
            best_feasible: r.best_feasible,
            move_limits_lower: edge_x(v, &r.lower),
            move_limits_upper: edge_x(v, &r.upper),
            active_move_limits: r.active_move_limits.clone(),
        })
        .collect()
}

/// `--save PATH` refused when it is the input session (checked before a run, and again when
/// saving).
pub(super) fn refuse_input_session(input: Option<&Path>, path: &Path) -> Result<(), CliError> {
    if let Some(inp) = input {
        let same = match (inp.canonicalize(), path.canonicalize()) {
            (Ok(a), Ok(b)) => a == b,
            _ => inp == path,
        };
        if same {
            return Err(CliError::Input(format!(
                "--save {}: that is the input session; give another file",
                path.display()
            )));
        }
    }
    Ok(())
}

/// The checks of `--save PATH` made before a run, so that a long run is not lost at its end:
/// not the input session, not a folder, in a folder that exists.
pub(super) fn check_save(input: Option<&Path>, save: Option<&Path>) -> Result<(), CliError> {
    let Some(path) = save else {
        return Ok(());
    };
    refuse_input_session(input, path)?;
    if path.is_dir() {
        return Err(CliError::Input(format!(
            "--save {}: that is a folder; give a session file",
            path.display()
        )));
    }
    let folder = path.parent().filter(|d| !d.as_os_str().is_empty());
    if folder.is_some_and(|d| !d.is_dir()) {
        return Err(CliError::Input(format!(
            "--save {}: its folder does not exist",
            path.display()
        )));
    }
    Ok(())
}

/// Refuses to write over the input session; relative profile and slice-set paths are made
/// absolute when the file goes to another folder.
pub(super) fn save_session(
    mut s: Session,
    input: Option<&Path>,
    base: &Path,
    path: &Path,
) -> Result<(), CliError> {
    refuse_input_session(input, path)?;
    let folder = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if folder.canonicalize().ok() != base.canonicalize().ok() {
        let p = &mut s.profiles;
        let refs = [&mut p.wheel, &mut p.rail]
            .into_iter()
            .chain(p.measured_crossing.iter_mut())
            .chain(p.grind_from.iter_mut());
        for r in refs {
            if let Some(p) = &r.path {
                if Path::new(p).is_relative() {
                    let abs = std::path::absolute(base.join(p)).unwrap_or(base.join(p));
                    r.path = Some(abs.display().to_string());
                }
            }
        }
    }
    s.save(path).map_err(CliError::input)
}

fn run_summary(vars: &[DesignVariable], ms: &MultiStartResult) -> Vec<RunSummary> {
    ms.runs
        .iter()
        .map(|r| RunSummary {
            start_x: edge_x(vars, r.history.points().next().map_or(&[][..], |p| &p.x)),
            best_objective: r.best.objective,
            feasible: r.feasible,
            evaluations: r.evaluations,
            iterations: r.iterations,
            termination: format!("{:?}", r.termination),
        })
        .collect()
}

/// The batch campaigns of `--executor slurm`: the session file (the embedded default session
/// written into the folder when none is given) and the folder.
fn batch_spec(
    a: &OptimiseArgs,
    session: &Session,
    weights: Option<[f64; 2]>,
) -> Result<BatchSpec, CliError> {
    let stem = a
        .session
        .as_deref()
        .and_then(|p| p.file_stem())
        .map_or("default".into(), |s| s.to_string_lossy().into_owned());
    let dir = a.executor_dir.clone().unwrap_or_else(|| {
        let name = format!("{stem}.optimise-{}", a.which.problem);
        match a.session.as_deref().and_then(|p| p.parent()) {
            Some(d) if !d.as_os_str().is_empty() => d.join(name),
            _ => PathBuf::from(name),
        }
    });
    let file = match &a.session {
        Some(p) => p.clone(),
        None => {
            std::fs::create_dir_all(&dir)
                .map_err(|e| CliError::Internal(format!("{}: {e}", dir.display())))?;
            let p = dir.join("session.toml");
            session.clone().save(&p).map_err(CliError::input)?;
            p
        }
    };
    Ok(BatchSpec {
        kind: a.which.problem,
        variant: a.which.variant()?,
        weights,
        session: file,
        dir,
        job: a.job.options(),
    })
}

/// Refuses the Slurm options without `--executor slurm`.
fn check_executor(a: &OptimiseArgs) -> Result<(), CliError> {
    if a.executor == ExecutorKind::Slurm {
        return a.job.check();
    }
    let j = &a.job;
    let given = [
        ("--partition", j.partition.is_some()),
        ("--time", j.time.is_some()),
        ("--tasks", j.tasks.is_some()),
        ("--cpus-per-task", j.cpus_per_task != 1),
        ("--mem", j.mem.is_some()),
        ("--frogbench", j.frogbench.is_some()),
        ("--executor-dir", a.executor_dir.is_some()),
    ];
    match given.iter().find(|(_, set)| *set) {
        Some((flag, _)) => Err(CliError::Input(format!(
            "{flag}: only with --executor slurm"
        ))),
        None => Ok(()),
    }
}

/// Runs `optimise`.
pub fn run(a: OptimiseArgs) -> CmdResult {
    check_executor(&a)?;
    let weights = a.which.weights()?;
    let method = optimiser(&a.search)?;
    check_save(a.session.as_deref(), a.save.as_deref())?;
    let (session, base) = load_session(a.session.as_deref())?;
    let interrupt = Interrupt::install()?;
    let t0 = Instant::now();
    let (kind, variant) = (a.which.problem, a.which.variant()?);
    let starts = a.search.starts.unwrap_or(kind.default_starts());
    let cap = a.search.max_evaluations.unwrap_or(300);
    let bar = progress::bar(
        a.json,
        (starts * cap) as u64,
        "evaluations",
        &format!("problem {kind}: running the reference design"),
    );
    interrupt.attach(&bar);
    let problem = build(kind, variant, &session, &base, weights).map_err(|e| match e {
        ProblemError::Input(m) if m.starts_with("weights") => CliError::Input(format!("--{m}")),
        e => problem_error(e),
    })?;
    let x_ref = problem.reference_point();
    bar.set_message("starting");
    let observed = Observed::new(method.as_ref(), progress::iterations(&bar, starts, false))
        .with_stop(interrupt.flag());
    let remote = match a.executor {
        ExecutorKind::Local => None,
        ExecutorKind::Slurm => Some(SlurmProblem::new(
            problem.as_ref(),
            batch_spec(&a, &session, weights)?,
            interrupt.flag(),
        )?),
    };
    let p: &dyn Problem = match &remote {
        Some(r) => r,
        None => problem.as_ref(),
    };
    let counted = progress::Counted::new(p, &bar, interrupt.flag());
    let outcome = multi_start(&observed, &counted, Some(&x_ref), starts, a.search.seed);
    bar.finish_and_clear();
    let ms = match outcome {
        Ok(ms) => ms,
        Err(OptimError::NoSuccessfulEvaluation(_)) if interrupt.raised() => {
            let out = nothing_evaluated(a.json, &p.name(), a.save.as_deref())?;
            return Err(CliError::Interrupted(out));
        }
        // No evaluation succeeded: the first one's reason is the user's answer.
        Err(e @ OptimError::NoSuccessfulEvaluation(_)) => match counted.first_failure() {
            Some(why) => return Err(CliError::Input(format!("{e}: the first failed: {why}"))),
            None => return Err(optim_error(e)),
        },
        Err(e) => return Err(optim_error(e)),
    };
    let best = ms.best_run();
    let vars = p.variables();
    let reference_objective = ms
        .runs
        .first()
        .and_then(|r| r.history.points().find(|q| q.x == x_ref))
        .and_then(|q| q.objective);
    let mut report = OptimiseReport {
        problem: p.name(),
        method: method.name().into(),
        seed: a.search.seed,
        reference_x: named(&vars, &x_ref),
        reference_objective,
        best_objective: best.best.objective,
        best_x: named(&vars, &best.best_x),
        feasible: best.feasible,
        constraints: p
            .constraint_names()
            .into_iter()
            .zip(&best.best.constraints)
            .map(|(name, &g)| ConstraintValue {
                name,
                value: round(g, 6),
                active: g >= 1.0 - ACTIVE_BAND,
            })
            .collect(),
        evaluations: ms.evaluations(),
        iterations: ms.runs.iter().map(|r| r.iterations).sum(),
        seconds: round(t0.elapsed().as_secs_f64(), 3),
        termination: interrupt.termination("complete"),
        saved: None,
        runs: run_summary(&vars, &ms),
        history: history_report(&best.history),
    };
    super::finite::check("optimise", &report)?;
    if let Some(path) = &a.plot {
        let svg = plots::history_svg(&best.history, &format!("Problem {}", p.name()));
        frogbench_study::fsutil::atomic_write(path, svg.as_bytes())
            .map_err(|e| CliError::Input(format!("--plot {}: {e}", path.display())))?;
    }
    if let Some(path) = &a.save {
        let verdict = save_verdict(
            interrupt.raised(),
            best.feasible,
            best.best.objective,
            reference_objective,
        );
        if verdict.is_ok() {
            let mut s = problem
                .apply(&session, &best.best_x)
                .map_err(problem_error)?;
            let entry = HistoryEntry::of_multi_start(
                "optimise",
                &report.problem,
                &report.method,
                a.search.seed,
                starts,
                &ms,
            )
            .with_weights(problem.objective_weights());
            let table = entry.to_table().map_err(CliError::Internal)?;
            s.history.push(table);
            save_session(s, a.session.as_deref(), &base, path)?;
        }
        let note = match verdict {
            Ok(()) => format!("saved {}", path.display()),
            Err(why) => format!("--save {}: nothing saved: {why}", path.display()),
        };
        if !a.json {
            say(None, &format!("frogbench: {note}"));
        }
        report.saved = Some(note);
    }
    let out = if a.json {
        to_json(&report)
    } else {
        Ok(human(&report))
    };
    interrupt.finish(out)
}

/// Whether an optimisation's best point may become the saved session's design: always after a
/// complete run; after an interrupt only a feasible point better than the reference (an
/// interrupted run's best may be an infeasible point worse than the design it started from).
/// `Err` says why not.
pub(super) fn save_verdict(
    interrupted: bool,
    feasible: bool,
    objective: f64,
    reference: Option<f64>,
) -> Result<(), String> {
    if !interrupted {
        return Ok(());
    }
    if !feasible {
        return Err("the run was interrupted before it found a feasible point".into());
    }
    match reference {
        Some(r) if objective < r => Ok(()),
        Some(r) => Err(format!(
            "the run was interrupted before it found a feasible point better than the \
             reference (objective {r:.5})"
        )),
        None => Err("the run was interrupted before the reference design was evaluated".into()),
    }
}

/// The report of a run interrupted before any evaluation began (text, or JSON with `json`).
fn nothing_evaluated(json: bool, problem: &str, save: Option<&Path>) -> CmdResult {
    let saved = save.map(|p| {
        format!(
            "--save {}: nothing saved: the run was interrupted before any design was evaluated",
            p.display()
        )
    });
    if let Some(note) = &saved {
        if !json {
            say(None, &format!("frogbench: {note}"));
        }
    }
    if json {
        return to_json(&serde_json::json!({
            "problem": problem,
            "termination": "interrupted",
            "evaluations": 0,
            "saved": saved,
        }));
    }
    Ok(format!(
        "Problem {problem}: interrupted before any design was evaluated\n"
    ))
}

/// Named values as text: `h = 9 mm, t = 2 mm, lambda = 0.3333` (lengths to 1 um, others to
/// 4 decimals).
pub(super) fn named_text(v: &[NamedValue]) -> String {
    v.iter()
        .map(|n| {
            let digits = if n.unit == "mm" { 3 } else { 4 };
            format!("{} = {} {}", n.name, round(n.value, digits), n.unit)
                .trim_end()
                .to_string()
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn human(r: &OptimiseReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Problem {} by {}: {} starts, {} evaluations, {} iterations, {:.1} s",
        r.problem,
        r.method,
        r.runs.len(),
        r.evaluations,
        r.iterations,
        r.seconds
    );
    if r.termination == "interrupted" {
        let _ = writeln!(
            s,
            "  interrupted: the best point of the evaluations done so far"
        );
    }
    let _ = writeln!(
        s,
        "  reference  {}: objective {}",
        named_text(&r.reference_x),
        r.reference_objective
            .map_or("-".to_string(), |f| format!("{f:.5}"))
    );
    let _ = writeln!(
        s,
        "  best       {}: objective {:.5} ({})",
        named_text(&r.best_x),
        r.best_objective,
        if r.feasible { "feasible" } else { "INFEASIBLE" }
    );
    for c in &r.constraints {
        let flag = if c.value > 1.0 + 1e-6 {
            "VIOLATED"
        } else if c.active {
            "active"
        } else {
            ""
        };
        let _ = writeln!(s, "  {:<32} {:10.4}  {flag}", c.name, c.value);
    }
    let names: Vec<&str> = r.constraints.iter().map(|c| c.name.as_str()).collect();
    for line in frogbench_study::problems::definition::constraint_legend(&names) {
        let _ = writeln!(s, "  {line}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::save_verdict;

    #[test]
    fn an_interrupted_run_saves_only_a_feasible_point_better_than_the_reference() {
        // A complete run saves its best as before.
        assert!(save_verdict(false, false, 1.3, Some(1.0)).is_ok());
        // Interrupted: an infeasible point, or a feasible one no better than the reference,
        // or no reference evaluated, is not saved; a feasible better point is.
        let no = save_verdict(true, false, 0.5, Some(1.0)).unwrap_err();
        assert!(no.contains("feasible"), "{no}");
        let worse = save_verdict(true, true, 1.288, Some(1.0)).unwrap_err();
        assert!(worse.contains("reference (objective 1.00000)"), "{worse}");
        assert!(save_verdict(true, true, 1.0, Some(1.0)).is_err());
        assert!(save_verdict(true, true, 0.9, None).is_err());
        assert!(save_verdict(true, true, 0.9, Some(1.0)).is_ok());
    }
}
