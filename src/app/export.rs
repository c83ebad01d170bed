//! The export key: a prompt for the output path (its extension chooses the format), the
//! request for the `tui` to write, and the report of what was written.

use super::update::Effect;
use super::{App, Level, Prompt};
use frogbench_engine::export::{fmt_mm, ExportFormat, SessionExport};
use frogbench_engine::session::Session;
use std::path::{Path, PathBuf};

/// An export for the `tui` to write: the session's design at the design view's sections,
/// nose and wing rail, against the session's reference design.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportRequest {
    /// The session whose design is exported.
    pub session: Session,
    /// Folder that the session's relative profile paths start from.
    pub base: PathBuf,
    /// The format (from the path's extension).
    pub format: ExportFormat,
    /// The output file (DXF, SVG) or the name the files are made from (CSV, `.slcs`).
    pub out: PathBuf,
    /// Template sections, mm from TP; empty: the engine's default sections
    /// (`frogbench_engine::export::default_sections`, as `frogbench export` uses). Not used by
    /// `.slcs`, which samples the whole crossing.
    pub sections_mm: Vec<f64>,
    /// The design's name in the file headers: the session file's stem (or the session's name).
    pub design_name: String,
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
            // The same default sections as `frogbench export` (not the view's sections).
            sections_mm: Vec::new(),
            design_name: design_name(app),
        }))],
        Err(why) => {
            app.say(Level::Error, format!("export: {why}"));
            app.prompt = Some(Prompt::Export { text });
            vec![]
        }
    }
}

/// Reports a finished export on the status line.
pub(super) fn finished(app: &mut App, result: Result<Box<SessionExport>, String>) {
    match result {
        Ok(e) => {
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
            app.say(
                Level::Info,
                format!(
                    "exported {shown}{more}{at} (design {}, reference {reference})",
                    e.design
                ),
            );
        }
        Err(why) => app.say(Level::Error, format!("export FAILED: {why}")),
    }
}
