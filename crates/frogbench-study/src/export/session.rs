//! The export of a session's design: the parametric crossing (or the measured one the
//! session names) against the chosen reference design, as `frogbench export` and the
//! workbench's export key both do it.

use super::{export_design, ExportDesign, ExportError, ExportOptions, ExportReport};
use crate::design::reference_design;
use crate::session::Session;
use std::path::Path;

/// The reference design named in the headers and dashed in the SVG.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum ReferenceChoice {
    /// The session's `run.reference_design` (the shipped design of the same family for
    /// "auto", none for "self" or a measured crossing).
    #[default]
    Session,
    /// No reference.
    None,
    /// A design of `profiles/crossings/` by name.
    Named(String),
}

/// Names of the design and of its reference in an export of a session.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionExport {
    /// What was written.
    pub report: ExportReport,
    /// The design's name in the headers.
    pub design: String,
    /// The reference design's name, if one was used.
    pub reference: Option<String>,
}

/// Exports `session`'s design (relative profile paths from `base`) with `opts`, named
/// `opts.design_name`, else the session's name, else the crossing's. Errors name
/// what is wrong: the crossing, the reference design, a section, a file.
pub fn export_session(
    session: &Session,
    base: &Path,
    reference: &ReferenceChoice,
    opts: &ExportOptions,
) -> Result<SessionExport, ExportError> {
    let bad = |what: &str, e: &dyn std::fmt::Display| ExportError::Options(format!("{what}: {e}"));
    let parametric;
    let measured;
    let mut design = if !crate::run::inputs::simulates_measured(session) {
        parametric = session
            .crossing
            .crossing()
            .map_err(|e| bad("crossing", &e))?;
        ExportDesign::parametric(&parametric)
    } else {
        measured = crate::run::inputs::crossing_geometry(session, base)
            .map_err(|e| bad("measured crossing", &e))?;
        let mut d = ExportDesign::measured(&session.name, measured.as_ref());
        d.source = measured_source(session);
        d
    };
    // The design by its own name (the session file's or the session's), not the crossing's:
    // a design edited from a reference still carries the reference's crossing name.
    design.name = [opts.design_name.as_deref(), Some(session.name.as_str())]
        .into_iter()
        .flatten()
        .map(str::trim)
        .find(|n| !n.is_empty())
        .map_or_else(|| design.name.clone(), str::to_string);
    let reference_design_of = match reference {
        ReferenceChoice::None => None,
        ReferenceChoice::Named(name) => Some(
            reference_design(name).map_err(|e| bad("reference", &format!("{e} (or 'none')")))?,
        ),
        ReferenceChoice::Session => crate::run::assess::reference_of(session)
            .map_err(|e| bad("run.reference_design", &e))?,
    };
    let reference_crossing = match &reference_design_of {
        Some(d) => Some(d.crossing().map_err(|e| bad("reference design", &e))?),
        None => None,
    };
    let reference = reference_crossing.as_ref().map(ExportDesign::parametric);
    let report = export_design(&design, reference.as_ref(), opts)?;
    Ok(SessionExport {
        report,
        design: design.name.clone(),
        reference: reference.map(|r| r.name.clone()),
    })
}

/// The measured crossing's slice sets, as the title block names them.
fn measured_source(session: &Session) -> String {
    let sets: Vec<&str> = session
        .profiles
        .measured_crossing
        .iter()
        .filter_map(|r| r.path.as_deref().or(r.library.as_deref()))
        .collect();
    format!("measured crossing, slice sets {}", sets.join(", "))
}
