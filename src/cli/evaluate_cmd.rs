//! `frogbench evaluate [SESSION] --problem semi-ellipse|bspline|robust|elasticity`: the
//! session's own design scored against one of the thesis' problems without optimising (the
//! objective, every constraint and the indices behind them, normalised by the reference design
//! as the optimiser does; `problems::report`).

use super::optimise_cmd::{
    named, named_text, problem_error, ConstraintValue, NamedValue, ProblemArgs, ACTIVE_BAND,
};
use super::{load_session, round, to_json, CmdResult};
use clap::Args;
use frogbench_study::problems::report::{evaluate_session, Detail, Report};
use frogbench_study::problems::ProblemKind;
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// The problem (`--variant`: the session's sleeper edits need not be a point of it; they
    /// are scored as they are).
    #[command(flatten)]
    pub which: ProblemArgs,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// The `evaluate --json` report.
#[derive(Debug, Serialize)]
pub struct EvaluateReport {
    /// Problem name.
    pub problem: String,
    /// The session's design, edge units (mm for lengths); null when it is not a point of the
    /// problem (problem IV's sleeper edits under a coarse `--variant`) but was scored as it is.
    pub x: Option<Vec<NamedValue>>,
    /// The reference design's variables, edge units.
    pub reference_x: Vec<NamedValue>,
    /// How the reference (and every design of the problem) is built along the track: by the
    /// session's construction rules; `null` for problem IV (the FE track).
    pub reference_construction: Option<String>,
    /// The objective (1 for the reference design); absent when the evaluation failed.
    pub objective: Option<f64>,
    /// Whether every constraint holds (`g <= 1`).
    pub feasible: bool,
    /// Every constraint.
    pub constraints: Vec<ConstraintValue>,
    /// Why the evaluation failed (a derailment, a non-convex section).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failed: Option<String>,
    /// The values behind the objective and constraints, case by case.
    pub cases: Vec<Detail>,
}

impl EvaluateReport {
    fn of(r: &Report) -> Self {
        let e = &r.detailed.evaluation;
        EvaluateReport {
            problem: r.problem.clone(),
            x: r.point.as_ref().map(|p| named(&r.variables, p)),
            reference_x: named(&r.variables, &r.reference_point),
            reference_construction: None,
            objective: (!e.is_failed()).then_some(round(e.objective, 9)),
            feasible: e.is_feasible(0.0),
            constraints: r
                .constraint_names
                .iter()
                .zip(&e.constraints)
                .map(|(n, g)| ConstraintValue {
                    name: n.clone(),
                    value: round(*g, 9),
                    active: *g >= 1.0 - ACTIVE_BAND,
                })
                .collect(),
            failed: e.failed.clone(),
            cases: r.detailed.details.clone(),
        }
    }
}

/// Runs `evaluate`: exit 0 whether or not the design is feasible (the report says).
pub fn run(a: EvaluateArgs) -> CmdResult {
    let (session, base) = load_session(a.session.as_deref())?;
    let weights = a.which.weights()?;
    let (kind, variant) = (a.which.problem, a.which.variant()?);
    let report =
        evaluate_session(kind, variant, &session, &base, weights).map_err(problem_error)?;
    let mut out = EvaluateReport::of(&report);
    if kind != ProblemKind::Elasticity {
        out.reference_construction = Some(session.crossing.construction());
    }
    super::finite::check("evaluate", &out)?;
    if a.json {
        return to_json(&out);
    }
    Ok(text(&out))
}

fn text(r: &EvaluateReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "problem {}", r.problem);
    match &r.x {
        Some(x) => {
            let _ = writeln!(s, "design     {}", named_text(x));
        }
        None => {
            let _ = writeln!(
                s,
                "design     the session's sleeper edits (not a point of this --variant)"
            );
        }
    }
    let _ = writeln!(s, "reference  {}", named_text(&r.reference_x));
    if let Some(c) = &r.reference_construction {
        let _ = writeln!(s, "           built like the design: {c}");
    }
    match (&r.objective, &r.failed) {
        (_, Some(why)) => {
            let _ = writeln!(s, "evaluation failed: {why}");
        }
        (Some(f), None) => {
            let _ = writeln!(s, "objective  {f:.6} (reference design 1)");
        }
        (None, None) => {}
    }
    for c in &r.constraints {
        let state = if c.value > 1.0 {
            "VIOLATED"
        } else if c.active {
            "active"
        } else {
            "ok"
        };
        let _ = writeln!(s, "  {:<32} g = {:>10.6}  {state}", c.name, c.value);
    }
    if r.failed.is_none() {
        let _ = writeln!(s, "{}", if r.feasible { "feasible" } else { "infeasible" });
    }
    for d in &r.cases {
        let _ = writeln!(s, "\n{}", d.case);
        for v in &d.values {
            let reference = v
                .reference
                .map_or(String::new(), |x| format!("  (reference {})", short(x)));
            let _ = writeln!(
                s,
                "  {:<34} {:>12} {}{reference}",
                v.name,
                short(v.value),
                v.unit
            );
        }
    }
    s
}

/// A value with 6 significant digits, `-` for NaN (an index that does not exist).
fn short(v: f64) -> String {
    if v.is_nan() {
        "-".into()
    } else {
        frogbench_models::check::show(v)
    }
}
