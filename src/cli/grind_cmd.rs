//! `frogbench grind [SESSION] [--measured SET]`: the grinding plan of the session's design
//! against a measured crossing (removal depth per section and lateral position, removed and
//! missing areas, volumes, the deepest points, the spans where material is missing), as text,
//! JSON, CSV (every grid point) and SVG; with `--fit`, the design of least removal or least
//! missing material that meets the geometric constraints (MAM on the design's variables).

use super::contact_at_cmd::BodyArg;
use super::interrupt::{say, Interrupt};
use super::optimise_cmd::{refuse_input_session, save_session, save_verdict};
use super::progress;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::{Args, ValueEnum};
use frogbench_models::geometry::BodyKind;
use frogbench_models::units::{from_mm, to_mm, to_mm2, to_mm3};
use frogbench_optim::MamSettings;
use frogbench_study::grinding::{BodyTotals, Extreme, GrindSection, GrindSettings};
use frogbench_study::problems::grind_fit::{fit, FitError, FitGoal, Fitted};
use frogbench_study::run::grind::{plan_csv, plan_svg_text, GrindError, GrindInputs};
use frogbench_study::session::{DatumKind, ProfileRef, VerticalAxis};
use serde::de::IntoDeserializer;
use serde::{Deserialize, Serialize};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// What `--fit` minimises.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum FitArg {
    /// The removed volume, with no material missing beyond the tolerance (grinding only).
    Removal,
    /// The missing volume (weld build-up); removal breaks ties.
    Missing,
}

/// Arguments of `grind`.
#[derive(Debug, Args)]
pub struct GrindArgs {
    /// Session file whose `[crossing]` is the design (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// The measured crossing: a `.slcs` file or a folder with positions.csv (default: the
    /// session's `profiles.grind_from`, else its `profiles.measured_crossing`).
    #[arg(long, value_name = "SET")]
    pub measured: Option<PathBuf>,
    /// With --measured: the length unit of its files (mm, cm, m, in); default detected.
    #[arg(long, requires = "measured")]
    pub unit: Option<String>,
    /// With --measured: the direction of its vertical numbers (up, down); default detected.
    #[arg(long, requires = "measured")]
    pub z_axis: Option<String>,
    /// With --measured: its lateral datum (file, gauge_point, rail_centre, offset).
    #[arg(long, requires = "measured")]
    pub datum: Option<String>,
    /// With --datum offset: the files' y of the gauge point, mm.
    #[arg(long, requires = "measured", allow_hyphen_values = true)]
    pub datum_offset_mm: Option<f64>,
    /// With --measured: the files' x of the crossing's theoretical point TP, mm (default 0:
    /// the files' x is from TP).
    #[arg(long, requires = "measured", allow_hyphen_values = true)]
    pub x_tp_mm: Option<f64>,
    /// With --measured: the one rail body the set holds (default: nose, flangeway and wing in
    /// each slice, split at the groove).
    #[arg(long, value_enum, requires = "measured")]
    pub body: Option<BodyArg>,
    /// First section, mm from TP (default: the start of both crossings' overlap, not before TP).
    #[arg(long, allow_hyphen_values = true)]
    pub from_mm: Option<f64>,
    /// Last section, mm from TP (default: the end of the overlap).
    #[arg(long, allow_hyphen_values = true)]
    pub to_mm: Option<f64>,
    /// Spacing of the sections, mm.
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    pub step_mm: f64,
    /// Spacing of the lateral grid, mm.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub dy_mm: f64,
    /// Depth of the compared head below the lower top, mm.
    #[arg(long, default_value_t = 14.0, allow_hyphen_values = true)]
    pub window_mm: f64,
    /// Depths below this count as zero (flags, --fit removal's allowed missing depth), mm.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    pub tolerance_mm: f64,
    /// Fit the design to the measured crossing (MAM on the design's variables).
    #[arg(long, value_enum)]
    pub fit: Option<FitArg>,
    /// With --fit: write the session with the fitted design to this file.
    #[arg(long, requires = "fit")]
    pub save: Option<PathBuf>,
    /// Write every grid point (x, body, y, both surfaces, depth; mm) as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the plan as SVG (areas along x; sections at 200, 300 and 500 mm).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// A depth and where it is, mm.
#[derive(Debug, Serialize)]
pub struct ExtremeMm {
    /// Depth, mm.
    pub depth_mm: f64,
    /// Section, mm from TP.
    pub x_mm: f64,
    /// Lateral position, mm.
    pub y_mm: f64,
}

fn extreme(e: &Extreme) -> ExtremeMm {
    ExtremeMm {
        depth_mm: round(to_mm(e.depth), 4),
        x_mm: round(to_mm(e.x), 3),
        y_mm: round(to_mm(e.y), 3),
    }
}

/// The totals of one body, mm.
#[derive(Debug, Serialize)]
pub struct TotalsMm {
    /// Which rail.
    pub body: BodyKind,
    /// Removed volume, mm^3.
    pub removed_volume_mm3: f64,
    /// Missing volume, mm^3.
    pub missing_volume_mm3: f64,
    /// Deepest removal.
    pub max_removal: ExtremeMm,
    /// Deepest missing material.
    pub max_missing: ExtremeMm,
    /// Sections compared.
    pub sections: usize,
    /// Sections with missing material beyond the tolerance.
    pub sections_missing: usize,
}

fn totals(t: &BodyTotals) -> TotalsMm {
    TotalsMm {
        body: t.kind,
        removed_volume_mm3: round(to_mm3(t.removed_volume), 3),
        missing_volume_mm3: round(to_mm3(t.missing_volume), 3),
        max_removal: extreme(&t.max_removal),
        max_missing: extreme(&t.max_missing),
        sections: t.sections,
        sections_missing: t.sections_missing,
    }
}

/// A span of missing material, mm.
#[derive(Debug, Serialize)]
pub struct SpanMm {
    /// From, mm.
    pub y_from_mm: f64,
    /// To, mm.
    pub y_to_mm: f64,
    /// Deepest missing, mm.
    pub depth_mm: f64,
}

/// One body at one section, mm.
#[derive(Debug, Serialize)]
pub struct SectionBodyMm {
    /// Which rail.
    pub body: BodyKind,
    /// Removed area, mm^2.
    pub removed_area_mm2: f64,
    /// Missing area, mm^2.
    pub missing_area_mm2: f64,
    /// Deepest removal, mm.
    pub max_removal_mm: f64,
    /// Deepest missing material, mm.
    pub max_missing_mm: f64,
    /// Spans of missing material.
    pub missing: Vec<SpanMm>,
}

/// One section, mm.
#[derive(Debug, Serialize)]
pub struct SectionMm {
    /// Position, mm from TP.
    pub x_mm: f64,
    /// Bodies compared.
    pub bodies: Vec<SectionBodyMm>,
    /// Bodies in one crossing only: `(body, in the measured one)`.
    pub unmatched: Vec<(BodyKind, bool)>,
}

fn section(s: &GrindSection) -> SectionMm {
    SectionMm {
        x_mm: round(to_mm(s.x), 3),
        bodies: s
            .bodies
            .iter()
            .map(|b| SectionBodyMm {
                body: b.kind,
                removed_area_mm2: round(to_mm2(b.removed_area), 4),
                missing_area_mm2: round(to_mm2(b.missing_area), 4),
                max_removal_mm: round(to_mm(b.max_removal.depth), 4),
                max_missing_mm: round(to_mm(b.max_missing.depth), 4),
                missing: b
                    .missing
                    .iter()
                    .map(|m| SpanMm {
                        y_from_mm: round(to_mm(m.y_from), 3),
                        y_to_mm: round(to_mm(m.y_to), 3),
                        depth_mm: round(to_mm(m.depth), 4),
                    })
                    .collect(),
            })
            .collect(),
        unmatched: s.unmatched.clone(),
    }
}

/// The fit in the report.
#[derive(Debug, Serialize)]
pub struct FitMm {
    /// What was minimised.
    pub goal: &'static str,
    /// The fitted design's variables (lengths in mm).
    pub variables: Vec<(String, f64)>,
    /// Whether the fitted design meets every constraint.
    pub feasible: bool,
    /// The constraint values at the fitted design (<= 1 met).
    pub constraints: Vec<(String, f64)>,
    /// Evaluations used.
    pub evaluations: usize,
    /// MAM iterations.
    pub iterations: usize,
    /// Why MAM stopped.
    pub termination: String,
    /// The fitted design's plan totals.
    pub totals: Vec<TotalsMm>,
}

/// The report of `grind`.
#[derive(Debug, Serialize)]
pub struct GrindReport {
    /// The design's name.
    pub design: String,
    /// The measured crossing's slice sets with what was detected.
    pub measured: Vec<String>,
    /// Repairs made while interpolating the measured crossing.
    pub warnings: Vec<String>,
    /// The plan's settings: from, to, step, dy, window, tolerance (mm).
    pub settings_mm: [f64; 6],
    /// The totals per body.
    pub totals: Vec<TotalsMm>,
    /// Every section.
    pub sections: Vec<SectionMm>,
    /// The fit, with `--fit`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit: Option<FitMm>,
}

fn parse_enum<'de, T: Deserialize<'de>>(flag: &str, v: &'de str) -> Result<T, CliError> {
    T::deserialize(v.into_deserializer())
        .map_err(|e: serde::de::value::Error| CliError::Input(format!("{flag} {v:?}: {e}")))
}

/// The session with `--measured` as its `profiles.grind_from`.
fn with_measured(
    mut s: frogbench_study::session::Session,
    a: &GrindArgs,
) -> Result<frogbench_study::session::Session, CliError> {
    let Some(m) = &a.measured else {
        return Ok(s);
    };
    let path = std::path::absolute(m).unwrap_or_else(|_| m.clone());
    let r = ProfileRef {
        path: Some(path.display().to_string()),
        unit: a.unit.clone(),
        z_axis: a
            .z_axis
            .as_deref()
            .map(|v| parse_enum::<VerticalAxis>("--z-axis", v))
            .transpose()?,
        datum: a
            .datum
            .as_deref()
            .map(|v| parse_enum::<DatumKind>("--datum", v))
            .transpose()?,
        datum_offset_mm: a.datum_offset_mm,
        x_tp_mm: a.x_tp_mm,
        body: a.body.map(BodyKind::from),
        ..ProfileRef::default()
    };
    s.profiles.grind_from = vec![r];
    s.validate("--measured").map_err(CliError::input)?;
    Ok(s)
}

fn settings(a: &GrindArgs) -> GrindSettings {
    GrindSettings {
        from: a.from_mm.map(from_mm),
        to: a.to_mm.map(from_mm),
        step: from_mm(a.step_mm),
        dy: from_mm(a.dy_mm),
        window: from_mm(a.window_mm),
        tolerance: from_mm(a.tolerance_mm),
    }
}

fn grind_error(e: GrindError) -> CliError {
    CliError::Input(e.to_string())
}

fn fit_error(e: FitError) -> CliError {
    match e {
        FitError::Optimiser(m) => CliError::Internal(m),
        e => CliError::Input(e.to_string()),
    }
}

/// Checks the positions and offsets given against their ranges (the range table's `grind`
/// flags; the steps and depths are checked with the settings).
fn check_flags(a: &GrindArgs) -> Result<(), CliError> {
    let given = [
        ("--from-mm", a.from_mm),
        ("--to-mm", a.to_mm),
        ("--x-tp-mm", a.x_tp_mm),
        ("--datum-offset-mm", a.datum_offset_mm),
    ];
    let given: Vec<(&str, f64)> = given
        .iter()
        .filter_map(|&(f, v)| v.map(|v| (f, v)))
        .collect();
    super::flags("grind", &given)
}

/// Runs `grind`.
pub fn run(a: GrindArgs) -> CmdResult {
    check_flags(&a)?;
    let (s, base) = load_session(a.session.as_deref())?;
    let s = with_measured(s, &a)?;
    if let Some(save) = &a.save {
        refuse_input_session(a.session.as_deref(), save)?;
    }
    let settings = settings(&a);
    let inputs = GrindInputs::load(&s, &base).map_err(grind_error)?;
    let plan = inputs.plan(&settings).map_err(grind_error)?;
    // Only a fit is a long run that stops early; a plan alone ends at the first signal.
    let (interrupt, fitted) = match a.fit {
        None => (None, None),
        Some(goal) => {
            let goal = match goal {
                FitArg::Removal => FitGoal::Removal,
                FitArg::Missing => FitGoal::Missing,
            };
            let interrupt = Interrupt::install()?;
            let f = run_fit(&s, &inputs, &settings, goal, a.json, &interrupt)?;
            (Some(interrupt), Some((goal, f)))
        }
    };
    // Everything is computed, and checked to be numbers, before anything is written.
    let shown = fitted.as_ref().map_or(&plan, |(_, f)| &f.after);
    let shown_mm: (Vec<TotalsMm>, Vec<SectionMm>) = (
        shown.totals.iter().map(totals).collect(),
        shown.sections.iter().map(section).collect(),
    );
    super::finite::check("grind", &shown_mm)?;
    let csv = a.csv.as_ref().map(|_| plan_csv(shown));
    let svg = a
        .svg
        .as_ref()
        .map(|_| plan_svg_text(shown, &design_name(&s, fitted.as_ref())));
    for (path, text) in [(&a.csv, &csv), (&a.svg, &svg)] {
        if let (Some(p), Some(t)) = (path, text) {
            frogbench_study::fsutil::atomic_write(p, t.as_bytes())
                .map_err(|e| CliError::Input(format!("{}: {e}", p.display())))?;
        }
    }
    if let (Some(path), Some((_, f))) = (&a.save, &fitted) {
        let r = &f.result;
        let reference = r.history.points().next().and_then(|p| p.objective);
        let stopped = interrupt.as_ref().is_some_and(Interrupt::raised);
        match save_verdict(stopped, r.feasible, r.best.objective, reference) {
            Ok(()) => save_session(f.session.clone(), a.session.as_deref(), &base, path)?,
            Err(why) => say(
                None,
                &format!("frogbench: --save {}: nothing saved: {why}", path.display()),
            ),
        }
    }
    let report = GrindReport {
        design: s.crossing.name.clone(),
        measured: inputs
            .reports
            .iter()
            .map(|r| {
                format!(
                    "{} = {}: {} slices, {}",
                    r.key,
                    r.path,
                    r.slices,
                    r.read.summary()
                )
            })
            .collect(),
        warnings: inputs.measured.warnings().to_vec(),
        settings_mm: [
            plan.sections.first().map_or(0.0, |s| to_mm(s.x)),
            plan.sections.last().map_or(0.0, |s| to_mm(s.x)),
            a.step_mm,
            a.dy_mm,
            a.window_mm,
            a.tolerance_mm,
        ],
        totals: plan.totals.iter().map(totals).collect(),
        sections: plan.sections.iter().map(section).collect(),
        fit: fitted.as_ref().map(|(goal, f)| fit_report(*goal, f)),
    };
    super::finite::check("grind --fit", &report.fit)?;
    let out = if a.json {
        to_json(&report)
    } else {
        Ok(text_report(&report, &a))
    };
    match &interrupt {
        Some(i) => i.finish(out),
        None => out,
    }
}

/// The fit of `goal` with a progress bar on stderr (hidden with `json`), stopped by `interrupt`.
fn run_fit(
    s: &frogbench_study::session::Session,
    inputs: &GrindInputs,
    settings: &GrindSettings,
    goal: FitGoal,
    json: bool,
    interrupt: &Interrupt,
) -> Result<Fitted, CliError> {
    let cap = MamSettings::default().max_evaluations as u64;
    let bar = progress::bar(json, cap, "evaluations", "fitting the design");
    interrupt.attach(&bar);
    let mut observe = progress::Stoppable {
        inner: progress::iterations(&bar, 1, true),
        stop: interrupt.flag(),
    };
    let f = fit(s, inputs, settings, goal, &mut observe).map_err(fit_error);
    bar.finish_and_clear();
    f
}

fn design_name(s: &frogbench_study::session::Session, f: Option<&(FitGoal, Fitted)>) -> String {
    match f {
        Some((_, f)) => f.session.crossing.name.clone(),
        None => s.crossing.name.clone(),
    }
}

fn fit_report(goal: FitGoal, f: &Fitted) -> FitMm {
    let r = &f.result;
    let vars = f.session.crossing.nose.design_vector();
    FitMm {
        goal: goal.name(),
        variables: vars
            .iter()
            .filter(|(n, ..)| *n != "nose.gamma_deg")
            .map(|(n, v, ..)| (n.trim_start_matches("nose.").to_string(), round(*v, 4)))
            .collect(),
        feasible: r.feasible,
        constraints: r
            .history
            .constraint_names
            .iter()
            .cloned()
            .zip(r.best.constraints.iter().map(|g| round(*g, 4)))
            .collect(),
        evaluations: r.evaluations,
        iterations: r.iterations,
        termination: format!("{:?}", r.termination).to_lowercase(),
        totals: f.after.totals.iter().map(totals).collect(),
    }
}

fn totals_lines(out: &mut String, ts: &[TotalsMm]) {
    for t in ts {
        let _ = writeln!(
            out,
            "  {:<10} removed {:>10.1} mm3, deepest {:.3} mm at x {:.0} y {:.1} mm; missing {:>10.1} mm3, deepest {:.3} mm at x {:.0} y {:.1} mm; {} of {} sections need material",
            format!("{:?}", t.body),
            t.removed_volume_mm3,
            t.max_removal.depth_mm,
            t.max_removal.x_mm,
            t.max_removal.y_mm,
            t.missing_volume_mm3,
            t.max_missing.depth_mm,
            t.max_missing.x_mm,
            t.max_missing.y_mm,
            t.sections_missing,
            t.sections
        );
    }
}

fn text_report(r: &GrindReport, a: &GrindArgs) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "Grinding plan of design {}", r.design);
    for m in &r.measured {
        let _ = writeln!(out, "  measured: {m}");
    }
    for w in &r.warnings {
        let _ = writeln!(out, "  warning: {w}");
    }
    let [from, to, step, dy, window, tol] = r.settings_mm;
    let _ = writeln!(
        out,
        "Sections {from:.0}..{to:.0} mm every {step} mm, lateral grid {dy} mm, head {window} mm deep, tolerance {tol} mm"
    );
    totals_lines(&mut out, &r.totals);
    let _ = writeln!(
        out,
        "  x [mm]  body        removed [mm2]  missing [mm2]  deepest removal / missing [mm]"
    );
    for s in &r.sections {
        for b in &s.bodies {
            let _ = writeln!(
                out,
                "  {:>6.0}  {:<10}  {:>13.3}  {:>13.3}  {:.3} / {:.3}",
                s.x_mm,
                format!("{:?}", b.body),
                b.removed_area_mm2,
                b.missing_area_mm2,
                b.max_removal_mm,
                b.max_missing_mm
            );
        }
    }
    if let Some(f) = &r.fit {
        let _ = writeln!(
            out,
            "Fit ({}): {} after {} evaluations, {} iterations ({})",
            f.goal,
            if f.feasible {
                "feasible"
            } else {
                "NOT feasible"
            },
            f.evaluations,
            f.iterations,
            f.termination
        );
        for (n, v) in &f.variables {
            let _ = writeln!(out, "  {n} = {v}");
        }
        for (n, g) in &f.constraints {
            let _ = writeln!(
                out,
                "  {n} = {g} {}",
                if *g <= 1.0 { "(met)" } else { "(VIOLATED)" }
            );
        }
        totals_lines(&mut out, &f.totals);
    }
    for (flag, p) in [("csv", &a.csv), ("svg", &a.svg), ("session", &a.save)] {
        if let Some(p) = p {
            let _ = writeln!(out, "Wrote {flag} {}", Path::new(p).display());
        }
    }
    out
}
