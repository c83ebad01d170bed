//! Grinding templates as CSV tables: one file per section and rail, columns `y_mm,z_mm`
//! (track coordinates, mm, 6 decimals) after a `#` header block with the design, crossing
//! type, date, section position, datum, units, reference design and frogbench version.
//!
//! The files are plain tables (docs/geometry.md 14), so [`crate::profile::io::read_profile`] reads
//! them back (with [`Placement::AsInFile`](crate::profile::io::Placement) to keep the datum); the
//! `# kind:`, `# units:` and `# breaks:` lines are the ones that reader understands.

use super::{
    kind_tag, one_line, template_path, ExportError, Header, Template, Written, DATUM, VERSION,
};
use crate::profile::io::atomic_write;
use std::fmt::Write as _;
use std::path::Path;

/// The CSV text of template `t` with the header block of `h`.
pub fn csv_text(t: &Template, h: &Header) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# frogbench grinding template");
    header_lines(&mut s, h, "# ");
    let _ = writeln!(s, "# rail: {}_rail", kind_tag(t.kind));
    if t.parts > 1 {
        let _ = writeln!(s, "# rail_part: {} of {}", t.part, t.parts);
    }
    let _ = writeln!(s, "# section_x_mm: {}", super::fmt_mm(t.x));
    let _ = writeln!(s, "# kind: rail");
    let _ = writeln!(s, "# units: mm");
    if !t.profile.breaks().is_empty() {
        let b: Vec<String> = t.profile.breaks().iter().map(usize::to_string).collect();
        let _ = writeln!(s, "# breaks: {}", b.join(" "));
    }
    let _ = writeln!(s, "y_mm,z_mm");
    for p in t.profile.points() {
        let _ = writeln!(s, "{:.6},{:.6}", p[0] * 1e3, p[1] * 1e3);
    }
    s
}

/// The header lines every template format shares, each started by `prefix`: design, crossing
/// parameters, crossing type, date, datum, reference design and its parameters, frogbench
/// version.
pub(crate) fn header_lines(s: &mut String, h: &Header, prefix: &str) {
    let _ = writeln!(s, "{prefix}design: {}", one_line(&h.design));
    let _ = writeln!(s, "{prefix}design_parameters: {}", one_line(&h.parameters));
    let _ = writeln!(s, "{prefix}crossing_type: {}", one_line(&h.crossing_type));
    let _ = writeln!(s, "{prefix}date: {}", one_line(&h.date));
    let _ = writeln!(s, "{prefix}datum: {DATUM}");
    let _ = writeln!(
        s,
        "{prefix}reference_design: {}",
        h.reference.as_deref().map_or("none".into(), one_line)
    );
    if let Some(p) = &h.reference_parameters {
        let _ = writeln!(s, "{prefix}reference_parameters: {}", one_line(p));
    }
    let _ = writeln!(s, "{prefix}frogbench_version: {VERSION}");
}

/// Writes one CSV file per template ([`template_path`] beside `out`), atomically.
pub fn write(
    templates: &[Template],
    header: &Header,
    out: &Path,
) -> Result<Vec<Written>, ExportError> {
    let mut files = Vec::with_capacity(templates.len());
    for t in templates {
        let path = template_path(out, t);
        atomic_write(&path, csv_text(t, header).as_bytes())?;
        files.push(Written {
            path,
            x: Some(t.x),
            kind: Some(t.kind),
            points: t.profile.points().len(),
        });
    }
    Ok(files)
}
