//! `frogbench pareto [SESSION]`: the weight sweep of problem I (Paper C 6, Figure C-18): for
//! each weight pair `[w1, 1 - w1]` a multi-start of `w1 S/S* + w2 W/W*`, then the feasible
//! non-dominated (compromise) set.

use super::interrupt::Interrupt;
use super::optimise_cmd::{
    check_save, named, named_text, optim_error, optimiser, problem_error, save_session, NamedValue,
    SearchArgs,
};
use super::progress;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::Args;
use frogbench_optim::{weight_sweep, BiObjectiveProblem, DesignVariable};
use frogbench_study::problems::{
    plots, HistoryEntry, ModelProblem, Observed, SemiEllipseProblem, SweepRecord,
};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `pareto`.
#[derive(Debug, Args)]
pub struct ParetoArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Number of weight pairs: w1 = 0, 1/(N-1), .., 1 and w2 = 1 - w1.
    #[arg(long, default_value_t = 6)]
    pub steps: usize,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Plot the sweep (S/S* against W/W*, the compromise set joined) to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Write the session with the sweep appended to its histories (`[[history]]`, the
    /// workbench's optimisation view shows it) to this file; the design is not changed.
    #[arg(long, value_name = "FILE.toml")]
    pub save: Option<PathBuf>,
}

/// One weight pair's optimum.
#[derive(Debug, Serialize)]
pub struct SweepReport {
    /// `[w1, w2]`.
    pub weights: [f64; 2],
    /// The best design.
    pub x: Vec<NamedValue>,
    /// `S/S*`; `None` when the pair's best point could not be evaluated.
    pub pressure_ratio: Option<f64>,
    /// `W/W*`; `None` as `pressure_ratio`.
    pub t_gamma_ratio: Option<f64>,
    /// `w1 S/S* + w2 W/W*`; `None` when no evaluation of the pair succeeded.
    pub objective: Option<f64>,
    /// Whether it is feasible.
    pub feasible: bool,
    /// Evaluations spent on this pair.
    pub evaluations: usize,
}

/// The `pareto --json` report.
#[derive(Debug, Serialize)]
pub struct ParetoReport {
    /// One entry per weight pair.
    pub points: Vec<SweepReport>,
    /// Indices into `points` of the compromise set, by increasing `S/S*`.
    pub pareto: Vec<usize>,
    /// Evaluations over the sweep.
    pub evaluations: usize,
    /// "complete", or "interrupted" (SIGINT/SIGTERM: the pairs done so far, the last one's
    /// best point of the evaluations done).
    pub termination: String,
}

/// Runs `pareto`.
pub fn run(a: ParetoArgs) -> CmdResult {
    super::counts("pareto", &[("--steps", Some(a.steps))])?;
    let method = optimiser(&a.search)?;
    check_save(a.session.as_deref(), a.save.as_deref())?;
    let (session, base) = load_session(a.session.as_deref())?;
    let interrupt = Interrupt::install()?;
    let runs = a.steps * a.search.starts.unwrap_or(1);
    let cap = a.search.max_evaluations.unwrap_or(300);
    let bar = progress::bar(
        a.json,
        (runs * cap) as u64,
        "evaluations",
        "problem I: running the reference design",
    );
    interrupt.attach(&bar);
    let problem = SemiEllipseProblem::new(&session, &base, None).map_err(problem_error)?;
    let weights: Vec<[f64; 2]> = (0..a.steps)
        .map(|k| {
            let w1 = k as f64 / (a.steps - 1) as f64;
            [w1, 1.0 - w1]
        })
        .collect();
    let observed = Observed::new(method.as_ref(), progress::iterations(&bar, runs, true))
        .with_stop(interrupt.flag());
    let x_ref = problem.reference_point();
    let sweep = weight_sweep(
        &observed,
        &problem,
        &weights,
        Some(&x_ref),
        a.search.starts.unwrap_or(1),
        a.search.seed,
    )
    .map_err(optim_error)?;
    bar.finish_and_clear();
    let vars = BiObjectiveProblem::variables(&problem);
    let report = ParetoReport {
        points: sweep
            .points
            .iter()
            .map(|p| point_report(p, &vars))
            .collect(),
        pareto: sweep.pareto.clone(),
        evaluations: sweep.points.iter().map(|p| p.evaluations).sum(),
        termination: interrupt.termination("complete"),
    };
    super::finite::check("pareto", &report)?;
    if let Some(path) = &a.plot {
        let svg = plots::sweep_svg(&sweep, ["S/S*", "W/W*"]);
        frogbench_study::fsutil::atomic_write(path, svg.as_bytes())
            .map_err(|e| CliError::Input(format!("--plot {}: {e}", path.display())))?;
    }
    if let Some(path) = &a.save {
        let best = sweep.pareto.first().map_or(0, |&i| i);
        let b = sweep.points.get(best);
        let entry = HistoryEntry {
            kind: "pareto".into(),
            problem: frogbench_optim::Problem::name(&problem),
            method: method.name().into(),
            seed: a.search.seed,
            starts: a.search.starts.unwrap_or(1),
            best_run: best,
            best_objective: b.map_or(f64::NAN, |p| p.objective),
            feasible: b.is_some_and(|p| p.feasible),
            weights: None,
            best_x: b.map_or_else(Vec::new, |p| p.x.clone()),
            runs: Vec::new(),
            sweep: Some(SweepRecord {
                objectives: ["S/S*".into(), "W/W*".into()],
                variables: vars.clone(),
                sweep: sweep.clone(),
            }),
        };
        let mut s = session.clone();
        s.history
            .push(entry.to_table().map_err(CliError::Internal)?);
        save_session(s, a.session.as_deref(), &base, path)?;
    }
    let out = if a.json {
        to_json(&report)
    } else {
        Ok(text(&report, a.steps))
    };
    interrupt.finish(out)
}

/// The sweep as text: one line per weight pair with its named design.
fn text(report: &ParetoReport, steps: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Weight sweep of problem I: {} pairs, {} evaluations",
        report.points.len(),
        report.evaluations
    );
    if report.termination == "interrupted" {
        let _ = writeln!(
            s,
            "  interrupted after {} of {} pairs: the best points so far",
            report.points.len(),
            steps
        );
    }
    for (i, p) in report.points.iter().enumerate() {
        let _ = writeln!(
            s,
            "  [{:.2}, {:.2}] S/S* {} W/W* {}  {}{}{}",
            p.weights[0],
            p.weights[1],
            shown(p.pressure_ratio),
            shown(p.t_gamma_ratio),
            named_text(&p.x),
            match (p.feasible, p.objective) {
                (_, None) => " EVALUATION FAILED",
                (false, _) => " INFEASIBLE",
                (true, _) => "",
            },
            if report.pareto.contains(&i) {
                " (compromise set)"
            } else {
                ""
            }
        );
    }
    let _ = writeln!(
        s,
        "  S/S*: maximum contact pressure, W/W*: T-gamma wear number, each against the reference"
    );
    s
}

/// Value `v` rounded to 6 decimals, `None` when it is not a number (a failed evaluation: the
/// pair is kept in the report, its values empty, never `NaN`).
fn ratio(v: f64) -> Option<f64> {
    v.is_finite().then(|| round(v, 6))
}

/// One weight pair's optimum `p` as reported, its design named by `vars`.
fn point_report(p: &frogbench_optim::SweepPoint, vars: &[DesignVariable]) -> SweepReport {
    SweepReport {
        weights: p.weights,
        x: named(vars, &p.x),
        pressure_ratio: ratio(p.objectives[0]),
        t_gamma_ratio: ratio(p.objectives[1]),
        objective: ratio(p.objective),
        feasible: p.feasible,
        evaluations: p.evaluations,
    }
}

/// A ratio for the text report: 4 decimals, or `-` when the evaluation failed.
fn shown(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.4}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pair_whose_evaluation_failed_keeps_its_row_with_empty_values() {
        let vars = vec![DesignVariable::new("h", 0.005, 0.014, "m")];
        let point = |objectives: [f64; 2], objective: f64| frogbench_optim::SweepPoint {
            weights: [0.5, 0.5],
            x: vec![0.009],
            objectives,
            objective,
            feasible: objective.is_finite(),
            evaluations: 3,
        };
        let ok = point_report(&point([0.9, 1.1], 1.0), &vars);
        assert_eq!(ok.pressure_ratio, Some(0.9));
        let failed = point_report(&point([f64::NAN, f64::NAN], f64::NAN), &vars);
        assert_eq!(
            (
                failed.pressure_ratio,
                failed.t_gamma_ratio,
                failed.objective
            ),
            (None, None, None)
        );
        let r = ParetoReport {
            points: vec![ok, failed],
            pareto: vec![0],
            evaluations: 6,
            termination: "complete".into(),
        };
        // No NaN reaches the report: it passes the check, the other pair kept.
        assert!(crate::cli::finite::check("pareto", &r).is_ok());
        let text = text(&r, 2);
        assert!(
            text.contains("S/S* - W/W* -") && text.contains("EVALUATION FAILED"),
            "{text}"
        );
        assert!(text.contains("S/S* 0.9000"), "{text}");
    }
}
