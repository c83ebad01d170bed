//! The export key: a prompt for the output path (its extension chooses the format), the
//! request for the `tui` to write (the templates at the design view's sections and, when there
//! is one, the grinding plan beside them), and the report of what was written.

use super::update::Effect;
use super::{App, Level, Prompt};
use frogbench_study::export::{fmt_mm, ExportFormat, SessionExport};
use frogbench_study::grinding::GrindPlan;
use frogbench_study::session::Session;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The grinding plan written beside the templates: its CSV and SVG exactly as
/// `frogbench grind --csv/--svg` writes them (`frogbench_study::run::grind::plan_csv`,
/// `plan_svg_text`).
#[derive(Debug, Clone, PartialEq)]
pub struct GrindExport {
    /// The plan of the design on screen against the measured crossing.
    pub plan: Arc<GrindPlan>,
    /// The design's name in the SVG's title: the crossing's name, as `frogbench grind` gives it.
    pub design: String,
}

/// Where the grinding plan of an export to `out` goes: `<stem>_grind.csv` and
/// `<stem>_grind.svg` in the same folder.
pub fn grind_paths(out: &Path) -> (PathBuf, PathBuf) {
    let stem = out
        .file_stem()
        .map_or_else(|| "export".into(), |s| s.to_string_lossy().into_owned());
    (
        out.with_file_name(format!("{stem}_grind.csv")),
        out.with_file_name(format!("{stem}_grind.svg")),
    )
}

/// What an export wrote: the templates and the grinding plan's files (none without a plan).
#[derive(Debug, Clone, PartialEq)]
pub struct ExportDone {
    /// The templates (or slices) written.
    pub templates: SessionExport,
    /// The grinding plan's CSV and SVG, when a plan was exported.
    pub plan_files: Vec<PathBuf>,
}

/// An export for the `tui` to write: the session's design at the design view's sections,
/// nose and wing rail, against the session's reference design; and the grinding plan.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportRequest {
    /// The session whose design is exported.
    pub session: std::sync::Arc<Session>,
    /// Folder that the session's relative profile paths start from.
    pub base: PathBuf,
    /// The format (from the path's extension).
    pub format: ExportFormat,
    /// The output file (DXF, SVG) or the name the files are made from (CSV, `.slcs`).
    pub out: PathBuf,
    /// Template sections, mm from TP: the design view's sections (chosen with `c`); empty:
    /// the engine's default sections (`frogbench_study::export::default_sections`). Not used
    /// by `.slcs`, which samples the whole crossing.
    pub sections_mm: Vec<f64>,
    /// The design's name in the file headers: the session file's stem (or the session's name).
    pub design_name: String,
    /// The session file, as the title block's provenance names it (`None`: the embedded
    /// default, not saved yet).
    pub session_file: Option<PathBuf>,
    /// The grinding plan to write beside the templates ([`grind_paths`]), when there is one.
    pub grind: Option<GrindExport>,
}

/// The design's own name: the session file's stem, else the session's name.
pub fn design_name(app: &App) -> String {
    app.path
        .as_ref()
        .and_then(|p| p.file_stem())
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| app.session.name.clone())
}

/// The format an output path asks for by its extension.
pub fn format_of(path: &Path) -> Result<ExportFormat, String> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "csv" => Ok(ExportFormat::Csv),
        "dxf" => Ok(ExportFormat::Dxf),
        "svg" => Ok(ExportFormat::Svg),
        "slcs" => Ok(ExportFormat::Slcs),
        _ => Err(format!(
            "'{}': end the path with .csv, .dxf, .svg or .slcs (the format)",
            path.display()
        )),
    }
}

/// Opens the export prompt, pre-filled with `exports/<session file or name>.dxf`.
pub(super) fn start(app: &mut App) {
    let stem: String = design_name(app)
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    app.prompt = Some(Prompt::Export {
        text: format!("exports/{stem}.dxf"),
    });
}

/// Accepts the typed path: the export request, or the prompt again with the reason.
pub(super) fn accept(app: &mut App, text: String) -> Vec<Effect> {
    let out = PathBuf::from(text.trim());
    match format_of(&out) {
        Ok(format) => vec![Effect::Export(Box::new(ExportRequest {
            session: app.session.clone(),
            base: app.base.clone(),
            format,
            out,
            sections_mm: app.sections_mm.to_vec(),
            design_name: design_name(app),
            session_file: app.path.clone(),
            grind: app.grind.plan.clone().map(|plan| GrindExport {
                plan,
                design: app.session.crossing.name.clone(),
            }),
        }))],
        Err(why) => {
            app.say(Level::Error, format!("export: {why}"));
            app.prompt = Some(Prompt::Export { text });
            vec![]
        }
    }
}

/// Reports a finished export on the status line and in the message log: the templates' files
/// and sections, and the grinding plan's files.
pub(super) fn finished(app: &mut App, result: Result<Box<ExportDone>, String>) {
    match result {
        Ok(done) => {
            let e = &done.templates;
            let files = &e.report.files;
            let shown = files
                .iter()
                .find(|f| f.path.extension().is_none_or(|x| x != "txt"))
                .or(files.first())
                .map_or_else(String::new, |f| f.path.display().to_string());
            let more = if files.len() > 1 {
                format!(" and {} more", files.len() - 1)
            } else {
                String::new()
            };
            let reference = e.reference.as_deref().unwrap_or("none");
            let at: Vec<String> = e.report.sections.iter().map(|&x| fmt_mm(x)).collect();
            let at = if e.report.templates.is_empty() {
                String::new()
            } else {
                format!(" at {} mm", at.join(", "))
            };
            let plan = if done.plan_files.is_empty() {
                String::new()
            } else {
                let names: Vec<String> = done
                    .plan_files
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect();
                format!("; grinding plan {}", names.join(", "))
            };
            app.say(
                Level::Info,
                format!(
                    "exported {shown}{more}{at} (design {}, reference {reference}){plan}",
                    e.design
                ),
            );
        }
        Err(why) => app.say(Level::Error, format!("export FAILED: {why}")),
    }
}
