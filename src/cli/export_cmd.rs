//! `frogbench export [SESSION]`: grinding templates (CSV, DXF, SVG) of the session's crossing
//! at chosen sections, or the whole crossing as `.slcs` slice sets (`docs/export.md`).

use super::{load_session, round, to_json, CliError, CmdResult};
use clap::{Args, ValueEnum};
use frogbench_models::geometry::BodyKind;
use frogbench_models::units::{from_mm, to_mm};
use frogbench_study::export::{
    export_session, ExportFormat, ExportOptions, ReferenceChoice, SessionExport,
};
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The formats on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// One CSV table (y_mm, z_mm) per section and rail, named after --out.
    Csv,
    /// One DXF R12 drawing with a layer per section and rail.
    Dxf,
    /// One true-scale SVG drawing, the reference design dashed.
    Svg,
    /// The whole crossing as .slcs slice sets (nose rail, wing rail), named after --out.
    Slcs,
}

/// Arguments of `export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Output format (default: from the extension of --out: .csv, .dxf, .svg or .slcs; a
    /// format that contradicts that extension is refused).
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Output file (DXF, SVG) or the name the files are made from (CSV: <stem>_nose_x300.csv;
    /// slcs: <stem>_nose.slcs, <stem>_wing.slcs and their slice folders). Missing folders
    /// of the path are created.
    #[arg(long, value_name = "PATH")]
    pub out: PathBuf,
    /// Template sections, mm from TP, comma-separated (default 300,600,900 and the design's
    /// control sections after TP, those that lie on the crossing). Not for slcs.
    #[arg(
        long,
        value_name = "MM,MM,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub sections: Vec<f64>,
    /// Also export the wing rail at each section (slcs: require it).
    #[arg(long)]
    pub wing: bool,
    /// Step between slices of the slcs export, mm (default 10). Only for slcs.
    #[arg(long, value_name = "N")]
    pub step_mm: Option<f64>,
    /// Reference design named in the headers and dashed in the SVG: a name of
    /// profiles/crossings/ or "none" (default: the session's run.reference_design).
    #[arg(long, value_name = "NAME")]
    pub reference: Option<String>,
    /// Date written into the headers, YYYY-MM-DD (default: today, UTC).
    #[arg(long, value_name = "YYYY-MM-DD")]
    pub date: Option<String>,
    /// Machine-readable report of what was written.
    #[arg(long)]
    pub json: bool,
}

/// One file in the `--json` report.
#[derive(Debug, Serialize)]
pub struct FileReport {
    /// The file.
    pub path: String,
    /// Section or slice position, mm from TP (absent for a file holding several).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x_mm: Option<f64>,
    /// The rail it holds (absent for a file holding several).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rail: Option<BodyKind>,
    /// Number of profile points in the file.
    pub points: usize,
}

/// One template in the `--json` report.
#[derive(Debug, Serialize)]
pub struct TemplateReport {
    /// Section, mm from TP.
    pub x_mm: f64,
    /// Which rail.
    pub rail: BodyKind,
    /// Number of points.
    pub points: usize,
}

/// The `--json` report.
#[derive(Debug, Serialize)]
pub struct Report {
    /// The format written.
    pub format: ExportFormat,
    /// The design exported.
    pub design: String,
    /// The reference design, if any.
    pub reference: Option<String>,
    /// Every file written.
    pub files: Vec<FileReport>,
    /// Template sections (or slice positions), mm from TP.
    pub sections_mm: Vec<f64>,
    /// The templates (empty for slcs).
    pub templates: Vec<TemplateReport>,
}

/// `Ok` when `d` is a real calendar date YYYY-MM-DD (Gregorian, years 1-9999: month 1-12, the
/// day within its month, 29 February only in a leap year).
fn check_date(d: &str) -> Result<(), CliError> {
    let b = d.as_bytes();
    let shape = b.len() == 10
        && b.iter().enumerate().all(|(i, c)| {
            if i == 4 || i == 7 {
                *c == b'-'
            } else {
                c.is_ascii_digit()
            }
        });
    let num = |r: std::ops::Range<usize>| d.get(r).and_then(|t| t.parse::<u32>().ok());
    let (y, m, day) = match (shape, num(0..4), num(5..7), num(8..10)) {
        (true, Some(y), Some(m), Some(day)) => (y, m, day),
        _ => {
            return Err(CliError::Input(format!(
                "--date: expected YYYY-MM-DD, found '{d}'"
            )))
        }
    };
    let leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    let days = match m {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        2 if leap => 29,
        2 => 28,
        _ => 0,
    };
    if y == 0 || days == 0 || day == 0 || day > days {
        let why = match days {
            0 if y != 0 => format!("month {m} is not 01..12"),
            _ if y == 0 => "year 0000 is not a calendar year".to_string(),
            _ => format!("day {day} is not 01..{days} of month {m:02} of {y:04}"),
        };
        return Err(CliError::Input(format!(
            "--date: expected a calendar date YYYY-MM-DD, found '{d}': {why}"
        )));
    }
    Ok(())
}

/// The format an output path names by its extension (case-insensitive), if any.
fn format_of_extension(out: &Path) -> Option<FormatArg> {
    let ext = out.extension()?.to_str()?.to_ascii_lowercase();
    FormatArg::value_variants()
        .iter()
        .copied()
        .find(|f| f.to_possible_value().is_some_and(|v| v.get_name() == ext))
}

/// The name of a format on the command line (`csv`, `dxf`, `svg`, `slcs`).
fn format_name(f: FormatArg) -> String {
    f.to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default()
}

/// The format to write: `--format` when given (refused when the extension of `--out` names
/// another format; an extension that names none is the user's choice), else the one the
/// extension of `--out` names.
fn choose_format(given: Option<FormatArg>, out: &Path) -> Result<FormatArg, CliError> {
    let known: Vec<String> = FormatArg::value_variants()
        .iter()
        .map(|&f| format_name(f))
        .collect();
    match (given, format_of_extension(out)) {
        (Some(f), Some(e)) if f != e => Err(CliError::Input(format!(
            "--format {} contradicts --out '{}' (a .{} name): give a matching --format, or an \
             --out ending in .{}",
            format_name(f),
            out.display(),
            format_name(e),
            format_name(f)
        ))),
        (Some(f), _) => Ok(f),
        (None, Some(e)) => Ok(e),
        (None, None) => Err(CliError::Input(format!(
            "--out '{}': cannot tell the format from its extension; expected a name ending in \
             .{}, or --format <{}>",
            out.display(),
            known.join(", ."),
            known.join("|")
        ))),
    }
}

/// Creates the missing folders of `out` (the files in them are then written atomically,
/// each through a temporary file beside it).
fn create_parent(out: &Path) -> Result<(), CliError> {
    match out.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(d) if !d.is_dir() => std::fs::create_dir_all(d).map_err(|e| {
            CliError::Input(format!(
                "--out '{}': cannot create the folder '{}': {e}",
                out.display(),
                d.display()
            ))
        }),
        _ => Ok(()),
    }
}

/// Runs `export`.
pub fn run(a: ExportArgs) -> CmdResult {
    let chosen = choose_format(a.format, &a.out)?;
    let (session, base) = load_session(a.session.as_deref())?;
    let format = match chosen {
        FormatArg::Csv => ExportFormat::Csv,
        FormatArg::Dxf => ExportFormat::Dxf,
        FormatArg::Svg => ExportFormat::Svg,
        FormatArg::Slcs => ExportFormat::Slcs,
    };
    let mut opts = ExportOptions::new(format, a.out.clone());
    // The design by the session file's name (the embedded default: the session's name).
    opts.design_name = a
        .session
        .as_deref()
        .and_then(|p| p.file_stem())
        .map(|s| s.to_string_lossy().into_owned());
    opts.session_file = a.session.as_ref().map(|p| p.display().to_string());
    if let Some(d) = &a.date {
        check_date(d)?;
        opts.date = d.clone();
    }
    opts.wing = a.wing;
    for &x in &a.sections {
        super::flags("export", &[("--sections", x)])?;
    }
    opts.sections = a.sections.iter().map(|&x| from_mm(x)).collect();
    match (a.step_mm, format) {
        (Some(s), ExportFormat::Slcs) => opts.step = from_mm(s),
        (Some(_), _) => {
            return Err(CliError::Input(
                "--step-mm applies to --format slcs only".into(),
            ))
        }
        _ => {}
    }
    if format == ExportFormat::Slcs && !a.sections.is_empty() {
        return Err(CliError::Input(
            "--sections does not apply to --format slcs (it samples the whole crossing every \
             --step-mm)"
                .into(),
        ));
    }
    let reference = match a.reference.as_deref() {
        Some("none") => ReferenceChoice::None,
        Some(name) => ReferenceChoice::Named(name.to_string()),
        None => ReferenceChoice::Session,
    };
    create_parent(&a.out)?;
    let r = export_session(&session, &base, &reference, &opts).map_err(|e| match a.reference {
        Some(_) if e.to_string().starts_with("reference:") => CliError::Input(format!("--{e}")),
        _ => CliError::input(e),
    })?;
    let report = report(format, &r);
    if a.json {
        to_json(&report)
    } else {
        Ok(text(&report))
    }
}

fn report(format: ExportFormat, e: &SessionExport) -> Report {
    let r = &e.report;
    let mm = |x: f64| round(to_mm(x), 6);
    Report {
        format,
        design: e.design.clone(),
        reference: e.reference.clone(),
        files: r
            .files
            .iter()
            .map(|f| FileReport {
                path: f.path.display().to_string(),
                x_mm: f.x.map(mm),
                rail: f.kind,
                points: f.points,
            })
            .collect(),
        sections_mm: r.sections.iter().map(|&x| mm(x)).collect(),
        templates: r
            .templates
            .iter()
            .map(|t| TemplateReport {
                x_mm: mm(t.x),
                rail: t.kind,
                points: t.points,
            })
            .collect(),
    }
}

fn text(r: &Report) -> String {
    let mut s = String::new();
    let fmt = serde_json::to_value(r.format)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "Exported '{}' as {fmt} (reference: {}), {} file(s):",
        r.design,
        r.reference.as_deref().unwrap_or("none"),
        r.files.len()
    );
    // Slice files are counted, not listed (there may be hundreds; --json lists them).
    let slices = r.files.iter().filter(|f| f.path.ends_with(".txt")).count();
    for f in r.files.iter().filter(|f| !f.path.ends_with(".txt")) {
        let _ = writeln!(s, "  {} ({} points)", f.path, f.points);
    }
    if slices > 0 {
        let _ = writeln!(s, "  and {slices} slice files beside them");
    }
    let secs: Vec<String> = r.sections_mm.iter().map(|x| format!("{x}")).collect();
    if r.templates.is_empty() {
        let _ = writeln!(
            s,
            "slices at {} positions from {} to {} mm",
            secs.len(),
            secs.first().map_or("-", String::as_str),
            secs.last().map_or("-", String::as_str)
        );
    } else {
        let _ = writeln!(s, "sections (mm from TP): {}", secs.join(", "));
    }
    s
}
