//! The template sections and the rail cross-sections there, and the names exports give them
//! (file names, layer names, labels).

use super::{ExportError, DEFAULT_SECTIONS, X_TOL};
use crate::geometry::{BodyKind, CrossingGeometry};
use crate::profile::Profile;
use frogbench_models::units::to_mm;
use std::path::{Path, PathBuf};

/// One rail cross-section of a template.
#[derive(Debug, Clone, PartialEq)]
pub struct Template {
    /// The section, m from TP.
    pub x: f64,
    /// Which rail.
    pub kind: BodyKind,
    /// 1-based number of this body among the bodies of the same kind at `x` (a measured
    /// crossing may split a rail into pieces); 1 for the parametric crossing.
    pub part: usize,
    /// Number of bodies of this kind at `x`.
    pub parts: usize,
    /// The cross-section in track coordinates, m.
    pub profile: Profile,
}

impl Template {
    /// A short label: `nose rail, x = 300 mm` (with `part 2 of 3` when split).
    pub fn label(&self) -> String {
        let mut s = format!("{}, x = {} mm", kind_words(self.kind), fmt_mm(self.x));
        if self.parts > 1 {
            s.push_str(&format!(" (part {} of {})", self.part, self.parts));
        }
        s
    }
}

/// The default template sections: [`DEFAULT_SECTIONS`] and the control sections after TP
/// (`control`, m; section I at TP is left out: the nose is a point there), ascending, without
/// duplicates.
pub fn default_sections(control: &[f64]) -> Vec<f64> {
    let mut v: Vec<f64> = DEFAULT_SECTIONS
        .iter()
        .chain(control.iter().filter(|&&x| x > X_TOL))
        .copied()
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    v
}

/// `sections` (m) ascending without duplicates; an error for a value that is not finite.
pub(crate) fn sorted_sections(sections: &[f64]) -> Result<Vec<f64>, ExportError> {
    if let Some(x) = sections.iter().find(|x| !x.is_finite()) {
        return Err(ExportError::Options(format!(
            "sections: {x} is not a distance from TP"
        )));
    }
    let mut v = sections.to_vec();
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    Ok(v)
}

/// The templates at `sections` (m from TP): the nose rail, and with `wing` the wing rail, at
/// each. An error names the first section that lies outside the crossing or has no such rail.
pub fn templates(
    geometry: &dyn CrossingGeometry,
    sections: &[f64],
    wing: bool,
) -> Result<Vec<Template>, ExportError> {
    let (lo, hi) = geometry.x_range();
    let mut out = Vec::new();
    for &x in sections {
        let err = |why: String| ExportError::Section {
            x_mm: round_mm(x),
            why,
        };
        if !x.is_finite() || x < lo - X_TOL || x > hi + X_TOL {
            return Err(err(format!(
                "outside the crossing, which runs from {} to {} mm",
                fmt_mm(lo),
                fmt_mm(hi)
            )));
        }
        let bodies = geometry.bodies_at(x);
        let kinds: &[BodyKind] = if wing {
            &[BodyKind::NoseRail, BodyKind::WingRail]
        } else {
            &[BodyKind::NoseRail]
        };
        for &kind in kinds {
            let of_kind: Vec<&Profile> = bodies
                .iter()
                .filter(|b| b.kind == kind)
                .map(|b| &b.profile)
                .collect();
            if of_kind.is_empty() {
                let there: Vec<&str> = bodies.iter().map(|b| kind_words(b.kind)).collect();
                let mut why = format!(
                    "no {} there (rails there: {})",
                    kind_words(kind),
                    if there.is_empty() {
                        "none".to_string()
                    } else {
                        there.join(", ")
                    }
                );
                if kind == BodyKind::NoseRail && x < 0.0 {
                    why.push_str("; the nose starts at TP, x = 0");
                }
                return Err(err(why));
            }
            let parts = of_kind.len();
            for (i, p) in of_kind.into_iter().enumerate() {
                out.push(Template {
                    x,
                    kind,
                    part: i + 1,
                    parts,
                    profile: p.clone(),
                });
            }
        }
    }
    Ok(out)
}

/// The reference design's templates at `sections`, skipping sections where it has no such
/// rail (the overlay is for comparison only).
pub(crate) fn reference_templates(
    geometry: &dyn CrossingGeometry,
    sections: &[f64],
    wing: bool,
) -> Vec<Template> {
    sections
        .iter()
        .flat_map(|&x| templates(geometry, &[x], wing).unwrap_or_default())
        .collect()
}

/// The name of a rail kind in words (`nose rail`).
pub fn kind_words(kind: BodyKind) -> &'static str {
    match kind {
        BodyKind::ClosureRail => "closure rail",
        BodyKind::WingRail => "wing rail",
        BodyKind::NoseRail => "nose rail",
        BodyKind::PlainRail => "plain rail",
    }
}

/// A short tag of a rail kind for file and layer names (`nose`, `wing`, ...).
pub fn kind_tag(kind: BodyKind) -> &'static str {
    match kind {
        BodyKind::ClosureRail => "closure",
        BodyKind::WingRail => "wing",
        BodyKind::NoseRail => "nose",
        BodyKind::PlainRail => "plain",
    }
}

/// `x` (m) in mm rounded to 1 micrometre.
pub(crate) fn round_mm(x: f64) -> f64 {
    (x * 1e6).round() / 1e3
}

/// `x` (m) as mm with at most 3 decimals and no trailing zeros (`300`, `312.5`, `-100`).
pub fn fmt_mm(x: f64) -> String {
    fmt_num(to_mm(x), 3)
}

/// `v` with at most `digits` decimals and no trailing zeros.
pub(crate) fn fmt_num(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// The file of a CSV template: `<stem>_<rail>[_<part>]_x<mm>.csv` beside `out` (e.g.
/// `frog.csv` -> `frog_nose_x300.csv`).
pub fn template_path(out: &Path, t: &Template) -> PathBuf {
    let part = if t.parts > 1 {
        format!("_{}", t.part)
    } else {
        String::new()
    };
    sibling(
        out,
        &format!("_{}{part}_x{}", kind_tag(t.kind), fmt_mm(t.x)),
        "csv",
    )
}

/// Where the file set named after `out` goes: `out`'s links followed, its folder and its file
/// name (`frog.csv` -> the set `frog.csv`, manifest `frog.csv.set`).
pub(crate) fn set_place(out: &Path) -> Result<(PathBuf, String), ExportError> {
    let target = crate::fileset::follow_links(out)
        .map_err(|e| ExportError::Options(format!("{}: {e}", out.display())))?;
    let name = target
        .file_name()
        .and_then(|f| f.to_str())
        .ok_or_else(|| ExportError::Options(format!("{}: no file name", out.display())))?
        .to_string();
    let dir = target.parent().map(Path::to_path_buf).unwrap_or_default();
    Ok((dir, name))
}

/// `out` with `suffix` added to its stem and the extension `ext`.
pub(crate) fn sibling(out: &Path, suffix: &str, ext: &str) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "export".into());
    out.with_file_name(format!("{stem}{suffix}.{ext}"))
}

/// Text safe for one header line: control characters (newlines) become spaces.
pub(crate) fn one_line(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}
