//! `frogbench doe [SESSION]`: the two-level full factorial of Paper D 8 (Table D-4: nose shape
//! lambda, nose height, track alignment, wheel profile) on the moving-track model; the mean and
//! effects plots of Figures D-26 and D-27.

use super::interrupt::Interrupt;
use super::optimise_cmd::problem_error;
use super::progress;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::Args;
use frogbench_models::units::{self, to_mm, to_mpa};
use frogbench_optim::{DoeAnalysis, DoeFactor};
use frogbench_study::problems::doe::{paper_d_doe_until, DoeOutcome, DoeResponse};
use frogbench_study::problems::plots::{self, grid_svg};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `doe`.
#[derive(Debug, Args)]
pub struct DoeArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Plot the mean and effects plots of every response to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// One response in edge units.
#[derive(Debug, Serialize)]
pub struct ResponseReport {
    /// Name with its unit ("ks_pressure_mpa").
    pub name: String,
    /// One value per run.
    pub values: Vec<f64>,
    /// Mean, main effects, interactions (edge units; normalised effects dimensionless).
    pub analysis: DoeAnalysis,
}

/// The `doe --json` report.
#[derive(Debug, Serialize)]
pub struct DoeReport {
    /// The factors.
    pub factors: Vec<DoeFactor>,
    /// The runs: levels -1/+1 per factor, factor 1 fastest.
    pub runs: Vec<Vec<i8>>,
    /// The responses.
    pub responses: Vec<ResponseReport>,
}

/// The `doe --json` report of an interrupted DOE (SIGINT/SIGTERM): the runs done so far and
/// their responses, without the analysis (a full factorial needs every run).
#[derive(Debug, Serialize)]
pub struct InterruptedReport {
    /// "interrupted".
    pub termination: String,
    /// The factors.
    pub factors: Vec<DoeFactor>,
    /// The runs done: levels -1/+1 per factor.
    pub runs: Vec<Vec<i8>>,
    /// Per run done: `[ks_pressure_mpa, ks_t_gamma_n, impact_x_mm]`.
    pub values: Vec<[f64; 3]>,
}

fn interrupted(
    json: bool,
    design: &frogbench_optim::FullFactorial,
    runs: Vec<Vec<i8>>,
    values: &[[f64; 3]],
) -> CmdResult {
    let r = InterruptedReport {
        termination: "interrupted".into(),
        factors: design.factors.clone(),
        runs,
        values: values
            .iter()
            .map(|v| {
                [
                    round(to_mpa(v[0]), 6),
                    round(v[1], 6),
                    round(to_mm(v[2]), 6),
                ]
            })
            .collect(),
    };
    super::finite::check("doe", &r)?;
    if json {
        return to_json(&r);
    }
    let mut s = format!(
        "Paper D 8 DOE interrupted after {} of {} runs (no analysis):\n",
        r.runs.len(),
        design.runs().len()
    );
    for (run, v) in r.runs.iter().zip(&r.values) {
        let _ = writeln!(
            s,
            "  {run:?}  max elastic contact pressure S {:.0} MPa  T-gamma {:.1} N  impact {:.1} mm",
            v[0], v[1], v[2]
        );
    }
    Ok(s)
}

/// The analysis with every response value times `k` (normalised effects unchanged).
fn scaled(a: &DoeAnalysis, k: f64) -> DoeAnalysis {
    let mut a = a.clone();
    a.mean *= k;
    for f in &mut a.main {
        f.mean_low *= k;
        f.mean_high *= k;
        f.effect *= k;
    }
    for i in &mut a.interactions {
        i.effect *= k;
    }
    a
}

/// The response's name with its edge unit (`ks_pressure_mpa`) and the factor from SI to it.
fn edge(r: &DoeResponse) -> (String, f64) {
    match units::edge_unit(&r.unit) {
        (k, "") => (r.name.clone(), k),
        (k, unit) => (format!("{}_{}", r.name, unit.to_lowercase()), k),
    }
}

/// Runs `doe`.
pub fn run(a: DoeArgs) -> CmdResult {
    let (session, base) = load_session(a.session.as_deref())?;
    let interrupt = Interrupt::install()?;
    let bar = progress::spinner(a.json, "Paper D 8 DOE: 16 passages");
    interrupt.attach(&bar);
    let outcome = paper_d_doe_until(&session, &base, interrupt.flag()).map_err(problem_error);
    bar.finish_and_clear();
    let doe = match outcome? {
        DoeOutcome::Complete(d) => d,
        DoeOutcome::Interrupted {
            design,
            runs,
            values,
        } => return interrupt.finish(interrupted(a.json, &design, runs, &values)),
    };
    let responses: Vec<ResponseReport> = doe
        .responses
        .iter()
        .map(|r| {
            let (name, k) = edge(r);
            ResponseReport {
                name,
                values: r.values.iter().map(|v| round(v * k, 6)).collect(),
                analysis: scaled(&r.analysis, k),
            }
        })
        .collect();
    if let Some(path) = &a.plot {
        let panels: Vec<String> = responses
            .iter()
            .flat_map(|r| {
                [
                    plots::doe_mean_plot_svg(&r.analysis, &format!("DOE mean plot: {}", r.name)),
                    plots::doe_effects_plot_svg(&r.analysis, &format!("Effects: {}", r.name)),
                ]
            })
            .collect();
        frogbench_study::fsutil::atomic_write(path, grid_svg(&panels, 2).as_bytes())
            .map_err(|e| CliError::Input(format!("--plot {}: {e}", path.display())))?;
    }
    let report = DoeReport {
        factors: doe.design.factors.clone(),
        runs: doe.runs.clone(),
        responses,
    };
    super::finite::check("doe", &report)?;
    let out = if a.json {
        to_json(&report)
    } else {
        Ok(text(&report))
    };
    interrupt.finish(out)
}

/// `v` rounded to what a response in this unit means: MPa to 1 MPa, N and mm to 0.1, a ratio
/// to 4 significant digits.
fn shown(name: &str, v: f64) -> String {
    if name.ends_with("_mpa") {
        format!("{v:.0}")
    } else if name.ends_with("_n") || name.ends_with("_mm") {
        format!("{v:.1}")
    } else {
        significant(v, 4)
    }
}

/// `v` to `digits` significant digits, in plain notation.
fn significant(v: f64, digits: i32) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0);
    format!("{v:.*}", decimals as usize)
}

/// The DOE as text: the factors, then per response its mean and main effects.
fn text(report: &DoeReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Paper D 8 two-level full factorial, {} runs",
        report.runs.len()
    );
    for f in &report.factors {
        let _ = writeln!(s, "  {}: - {} / + {}", f.name, f.low, f.high);
    }
    for r in &report.responses {
        let n = &r.name;
        let _ = writeln!(s, "{n} (mean {}):", shown(n, r.analysis.mean));
        for e in &r.analysis.main {
            let _ = writeln!(
                s,
                "  {}  - {:>10}  + {:>10}  effect {:7.1} %",
                e.name,
                shown(n, e.mean_low),
                shown(n, e.mean_high),
                100.0 * e.normalised_effect
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_report_with_a_response_of_mean_zero_is_refused_naming_the_effect() {
        // A response that is 0 in every run has no normalised effect (its mean divides): the
        // analysis gives NaN, the report is refused before printing, naming the field.
        let f = |n: &str| DoeFactor {
            name: n.into(),
            low: "-".into(),
            high: "+".into(),
        };
        let design = frogbench_optim::FullFactorial::new(vec![f("x1"), f("x2")]).unwrap();
        let report = |values: Vec<f64>| DoeReport {
            factors: design.factors.clone(),
            runs: design.runs(),
            responses: vec![ResponseReport {
                name: "impact_x_mm".into(),
                analysis: design.analyse(&values).unwrap(),
                values,
            }],
        };
        assert!(crate::cli::finite::check("doe", &report(vec![1.0, 2.0, 3.0, 4.0])).is_ok());
        let e = crate::cli::finite::check("doe", &report(vec![0.0; 4]))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("doe: ")
                && e.contains("responses[0].analysis.main[0].normalised_effect = NaN"),
            "{e}"
        );
    }

    #[test]
    fn responses_are_rounded_to_what_they_mean() {
        assert_eq!(shown("ks_pressure_mpa", 1843.4567), "1843");
        assert_eq!(shown("ks_t_gamma_n", 152.345), "152.3");
        assert_eq!(shown("impact_x_mm", 412.36), "412.4");
        assert_eq!(shown("combined", 0.987654), "0.9877");
        assert_eq!(shown("combined", 1.23456), "1.235");
        assert_eq!(shown("combined", 0.0), "0");
    }
}
