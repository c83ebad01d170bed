//! Export of a crossing design for the grinding shop and for other packages (`docs/export.md`
//! describes the formats and shows examples):
//!
//! - grinding templates: the nose-rail (optionally also the wing-rail) cross-section at chosen
//!   distances from TP, as CSV ([`csv`], one file per section and rail), DXF R12 ([`dxf`], all
//!   sections in one drawing, one layer per section and rail) or SVG ([`svg`], one true-scale
//!   drawing, the reference design overlaid);
//! - the whole crossing as CONTACT `.slcs` slice sets ([`slcs`], nose rail and wing rail).
//!
//! Datum of every export: `x` from TP (the nose point) along the through route; `y` lateral from
//! the running edge (gauge point) of the through route, positive towards the field side of the
//! crossing-side rail; `z` up from the nominal rail top (the gauge line is at `z = -14 mm`).
//! The engine works in metres; the files are in millimetres. Every file is written atomically.
//! Nothing here prints.

pub mod csv;
mod date;
pub mod dxf;
mod session;
pub mod slcs;
pub mod svg;
mod template;

pub use date::{today_utc, utc_date};
pub use session::{export_session, ReferenceChoice, SessionExport};
pub use template::{
    default_sections, fmt_mm, kind_tag, kind_words, template_path, templates, Template,
};
pub(crate) use template::{
    fmt_num, one_line, reference_templates, round_mm, set_place, sibling, sorted_sections,
};

use crate::geometry::{BodyKind, Crossing, CrossingGeometry, ResolvedSection};
use crate::profile_io::IoError;
use frogbench_models::units::to_mm;
use std::path::PathBuf;
use thiserror::Error;

/// Default template sections, m from TP (docs/export.md: 300, 600, 900 mm); the design's control
/// sections are added to them.
pub const DEFAULT_SECTIONS: [f64; 3] = [0.3, 0.6, 0.9];

/// Default step between the slices of a `.slcs` export, m.
pub const DEFAULT_STEP: f64 = 0.01;

/// Smallest accepted slice step of a `.slcs` export, m.
pub const MIN_STEP: f64 = 1e-3;

/// Largest number of slices of one `.slcs` export.
pub const MAX_SLICES: usize = 20_000;

/// Tolerance on section positions at the ends of the crossing, m.
const X_TOL: f64 = 1e-9;

/// The file formats of an export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ExportFormat {
    /// Grinding templates as CSV tables (y_mm, z_mm), one file per section and rail.
    Csv,
    /// Grinding templates as one DXF R12 drawing (mm), one layer per section and rail.
    Dxf,
    /// Grinding templates as one true-scale SVG drawing (mm).
    Svg,
    /// The whole crossing as CONTACT `.slcs` slice sets (nose rail, wing rail).
    Slcs,
}

impl ExportFormat {
    /// The file extension (without the dot).
    pub fn extension(self) -> &'static str {
        match self {
            ExportFormat::Csv => "csv",
            ExportFormat::Dxf => "dxf",
            ExportFormat::Svg => "svg",
            ExportFormat::Slcs => "slcs",
        }
    }
}

/// Why an export failed.
#[derive(Debug, Error)]
pub enum ExportError {
    /// A template section cannot be exported: `why` says what is wrong there.
    #[error("section x = {x_mm} mm from TP: {why}")]
    Section {
        /// The section, mm from TP.
        x_mm: f64,
        /// What is wrong.
        why: String,
    },
    /// An option is not acceptable (named in the message).
    #[error("{0}")]
    Options(String),
    /// A file could not be written (the error names it).
    #[error(transparent)]
    Io(#[from] IoError),
    /// A `.slcs` file set could not be written or switched (the error names the file or lock).
    #[error(transparent)]
    Set(#[from] crate::fileset::SetError),
}

/// The design being exported: its geometry and what the file headers say about it.
#[derive(Clone)]
pub struct ExportDesign<'a> {
    /// The design's name.
    pub name: String,
    /// What kind of crossing it is (free text, e.g. from [`crossing_type`]).
    pub crossing_type: String,
    /// Its design variables and heights in words ([`design_parameters`]).
    pub parameters: String,
    /// Its geometry.
    pub geometry: &'a dyn CrossingGeometry,
    /// Its control sections, m from TP, added to the default template sections (empty for a
    /// measured crossing).
    pub control_sections: Vec<f64>,
    /// Where the geometry comes from, for the title block (the parametric design it was
    /// built from, or the measured slice sets).
    pub source: String,
}

impl<'a> ExportDesign<'a> {
    /// A parametric crossing: its name, [`crossing_type`] and control sections I..IV.
    pub fn parametric(c: &'a Crossing) -> ExportDesign<'a> {
        ExportDesign {
            name: c.design().name.clone(),
            crossing_type: crossing_type(c),
            parameters: design_parameters(c),
            geometry: c,
            control_sections: c.design().x_sections.to_vec(),
            source: format!("parametric [crossing] named '{}'", c.design().name),
        }
    }

    /// A measured (or any other) crossing geometry called `name`, without control sections.
    pub fn measured(name: &str, geometry: &'a dyn CrossingGeometry) -> ExportDesign<'a> {
        ExportDesign {
            name: name.to_string(),
            crossing_type: "measured crossing (slice sets interpolated along x)".into(),
            parameters: "measured: no design variables".into(),
            geometry,
            control_sections: Vec::new(),
            source: format!("measured crossing '{name}'"),
        }
    }
}

impl std::fmt::Debug for ExportDesign<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExportDesign")
            .field("name", &self.name)
            .field("crossing_type", &self.crossing_type)
            .field("parameters", &self.parameters)
            .field("control_sections", &self.control_sections)
            .finish_non_exhaustive()
    }
}

/// Options of an export.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportOptions {
    /// The format.
    pub format: ExportFormat,
    /// Where to write: the file for DXF and SVG; for CSV and `.slcs` the files are named after
    /// it ([`template_path`], [`slcs::slcs_path`]).
    pub out: PathBuf,
    /// Template sections, m from TP; empty: [`default_sections`]. Not used by `.slcs`.
    pub sections: Vec<f64>,
    /// Also export the wing rail at each template section.
    pub wing: bool,
    /// Step between slices of a `.slcs` export, m.
    pub step: f64,
    /// The date written into the headers (e.g. [`today_utc`]).
    pub date: String,
    /// The design's name in the headers (the session file's stem, as `frogbench export` and
    /// the workbench give it); `None`: the session's name, else the crossing's.
    pub design_name: Option<String>,
    /// The session file the design comes from, as the title block names it; `None`: not
    /// named (the embedded default session, or a caller that does not say).
    pub session_file: Option<String>,
}

impl ExportOptions {
    /// Options for `format` into `out` with the defaults: default sections, no wing rail,
    /// [`DEFAULT_STEP`], today's date.
    pub fn new(format: ExportFormat, out: impl Into<PathBuf>) -> ExportOptions {
        ExportOptions {
            format,
            out: out.into(),
            sections: Vec::new(),
            wing: false,
            step: DEFAULT_STEP,
            date: today_utc(),
            design_name: None,
            session_file: None,
        }
    }
}

/// One file written by an export.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Written {
    /// The file.
    pub path: PathBuf,
    /// The section (or slice) position, m from TP; `None` for a file holding several.
    pub x: Option<f64>,
    /// The rail it holds, if one.
    pub kind: Option<BodyKind>,
    /// Number of profile points in the file.
    pub points: usize,
}

/// What an export wrote.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ExportReport {
    /// Every file written, in order (for `.slcs`: the slice files before their `.slcs` file).
    pub files: Vec<Written>,
    /// The template sections (or slice positions), m from TP, ascending.
    pub sections: Vec<f64>,
    /// The templates exported (empty for `.slcs`).
    pub templates: Vec<TemplateSummary>,
}

/// A template in the report: where, which rail, how many points.
#[derive(Debug, Clone, PartialEq)]
pub struct TemplateSummary {
    /// The section, m from TP.
    pub x: f64,
    /// Which rail.
    pub kind: BodyKind,
    /// Number of points.
    pub points: usize,
}

/// What the file headers say: the design, the reference design, the date.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    /// The design's name.
    pub design: String,
    /// What kind of crossing it is.
    pub crossing_type: String,
    /// The design's variables and heights in words ([`design_parameters`]).
    pub parameters: String,
    /// The reference design shown for comparison, if any.
    pub reference: Option<String>,
    /// The reference design's variables and heights in words, if there is one.
    pub reference_parameters: Option<String>,
    /// Date of the export (YYYY-MM-DD).
    pub date: String,
    /// Where the design's geometry comes from ([`ExportDesign::source`]).
    pub source: String,
    /// The session file it was exported from, if named ([`ExportOptions::session_file`]).
    pub session_file: Option<String>,
}

/// The datum of every export, in words (for the file headers).
pub const DATUM: &str = "x from TP (nose point) along the through route; y lateral from the \
running edge (gauge point) of the through route, positive to the field side; z up from the \
nominal rail top (gauge line at z = -14 mm)";

/// The frogbench version written into the headers.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Writes the export of `design` described by `opts` (with `reference` overlaid in SVG and
/// named in the headers) and reports what was written.
pub fn export_design(
    design: &ExportDesign<'_>,
    reference: Option<&ExportDesign<'_>>,
    opts: &ExportOptions,
) -> Result<ExportReport, ExportError> {
    let header = Header {
        design: design.name.clone(),
        crossing_type: design.crossing_type.clone(),
        parameters: design.parameters.clone(),
        reference: reference.map(|r| r.name.clone()),
        reference_parameters: reference.map(|r| r.parameters.clone()),
        date: opts.date.clone(),
        source: design.source.clone(),
        session_file: opts.session_file.clone(),
    };
    if opts.out.is_dir() {
        return Err(ExportError::Options(format!(
            "{} is a folder: give the output a file name (e.g. {})",
            opts.out.display(),
            opts.out
                .join(format!("frog.{}", opts.format.extension()))
                .display()
        )));
    }
    if opts.format == ExportFormat::Slcs {
        if !opts.sections.is_empty() {
            return Err(ExportError::Options(
                "sections do not apply to a .slcs export (it samples the whole crossing at \
                 the slice step)"
                    .into(),
            ));
        }
        return slcs::export(design.geometry, &header, opts);
    }
    let sections = if opts.sections.is_empty() {
        // The defaults that lie on the crossing (a measured one may be shorter than 900 mm).
        let (lo, hi) = design.geometry.x_range();
        let all = default_sections(&design.control_sections);
        let inside: Vec<f64> = all
            .iter()
            .copied()
            .filter(|&x| x >= lo - X_TOL && x <= hi + X_TOL)
            .collect();
        if inside.is_empty() {
            let mm: Vec<String> = all.iter().map(|x| format!("{:.0}", to_mm(*x))).collect();
            return Err(ExportError::Options(format!(
                "none of the default sections ({} mm) lies on the crossing, which runs from \
                 {:.0} to {:.0} mm: give the sections",
                mm.join(", "),
                to_mm(lo),
                to_mm(hi)
            )));
        }
        inside
    } else {
        sorted_sections(&opts.sections)?
    };
    let t = templates(design.geometry, &sections, opts.wing)?;
    let r = match reference {
        Some(r) => reference_templates(r.geometry, &sections, opts.wing),
        None => Vec::new(),
    };
    let files = match opts.format {
        ExportFormat::Csv => csv::write(&t, &header, &opts.out)?,
        // One drawing each, the reference on its own layers (DXF) or dashed (SVG).
        ExportFormat::Dxf => vec![write_drawing(
            &opts.out,
            &dxf::dxf_text(&t, &r, &header),
            &t,
        )?],
        // One file per A4 page.
        ExportFormat::Svg => svg::write_pages(&opts.out, &t, &r, &header)?,
        ExportFormat::Slcs => unreachable!("handled above"),
    };
    Ok(ExportReport {
        files,
        sections,
        templates: t
            .iter()
            .map(|t| TemplateSummary {
                x: t.x,
                kind: t.kind,
                points: t.profile.points().len(),
            })
            .collect(),
    })
}

/// The kind of crossing of a parametric design, in words: e.g. `fixed common crossing 1:15,
/// 54E1 rail, upright, B-spline nose (PCHIP along x)`.
pub fn crossing_type(c: &Crossing) -> String {
    let d = c.design();
    let incl = if d.inclination == 0.0 {
        "upright".to_string()
    } else {
        format!("inclined 1:{}", fmt_num(1.0 / d.inclination.tan(), 1))
    };
    let nose = match d.section {
        ResolvedSection::SemiEllipse { .. } => "semi-ellipse nose",
        ResolvedSection::BSpline { .. } => "B-spline nose",
    };
    let interp = crate::design::describe(d.interpolation, round_mm(d.profile_spacing));
    format!(
        "fixed common crossing 1:{}, {} rail, {incl}, {nose} ({interp} along x)",
        fmt_num(d.alpha, 3),
        d.rail.as_str()
    )
}

/// Writes one drawing (DXF, SVG) of `templates` with the text `text` to `out`, atomically.
pub(crate) fn write_drawing(
    out: &std::path::Path,
    text: &str,
    templates: &[Template],
) -> Result<Written, ExportError> {
    crate::profile_io::atomic_write(out, text.as_bytes())?;
    Ok(Written {
        path: out.to_path_buf(),
        x: None,
        kind: None,
        points: templates.iter().map(|t| t.profile.points().len()).sum(),
    })
}

/// The design variables and the nose heights of a parametric design, in words (mm): e.g.
/// `B-spline h 9 mm, t 2 mm, lambda 0.3333, gamma 2.29 deg; nose heights above the gauge line
/// I -14, II 4, III 9, V 11, IV 14 mm`. B-spline: `h` is the height at III, `t` the rise from
/// III to V (Paper E 4, eq. 4); semi-ellipse: `a1, b1` at II, `a2, b2` at III (Paper C 3).
pub fn design_parameters(c: &Crossing) -> String {
    let d = c.design();
    let mm = |v: f64| fmt_num(to_mm(v), 3);
    let vars = match d.section {
        ResolvedSection::SemiEllipse { a1, a2 } => format!(
            "semi-ellipse a1 {} mm, b1 {} mm, a2 {} mm, b2 {} mm",
            mm(a1),
            mm(d.heights[1]),
            mm(a2),
            mm(d.heights[2])
        ),
        ResolvedSection::BSpline { lambda, tan_gamma } => format!(
            "B-spline h {} mm, t {} mm, lambda {}, gamma {} deg",
            mm(d.heights[2]),
            mm(d.heights[3] - d.heights[2]),
            fmt_num(lambda, 4),
            fmt_num(tan_gamma.atan().to_degrees(), 2)
        ),
    };
    let heights: Vec<String> = crate::geometry::SECTION_NAMES
        .iter()
        .zip(d.heights)
        .map(|(n, h)| format!("{n} {}", mm(h)))
        .collect();
    format!(
        "{vars}; nose heights above the gauge line {} mm",
        heights.join(", ")
    )
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_pages;
#[cfg(test)]
mod tests_session;
#[cfg(test)]
mod tests_slcs_set;
