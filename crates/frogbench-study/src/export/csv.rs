//! Grinding templates as CSV tables: one file per section and rail, columns `y_mm,z_mm`
//! (track coordinates, mm, 6 decimals) after a `#` header block with the design, crossing
//! type, date, section position, datum, units, reference design and frogbench version.
//!
//! The files are plain tables (docs/geometry.md 14), so [`crate::profile_io::read_profile`] reads
//! them back (with [`Placement::AsInFile`](crate::profile_io::Placement) to keep the datum); the
//! `# kind:`, `# units:` and `# breaks:` lines are the ones that reader understands.

use super::{
    kind_tag, one_line, set_place, template_path, ExportError, Header, Template, Written, DATUM,
    VERSION,
};
use crate::fileset::{FileSet, Member, Plan};
use frogbench_models::units::to_mm;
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
        let _ = writeln!(s, "{:.6},{:.6}", to_mm(p[0]), to_mm(p[1]));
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

/// Writes one CSV file per template ([`template_path`] beside `out`) as one file set
/// ([`crate::fileset`]) named after `out`'s file name: `frog.csv` -> the manifest
/// `frog.csv.set` naming the version folder `frog.csv.set.vN/` that holds every template of
/// the export; each file carries the set's marker in a `#` line. A kill leaves the whole
/// previous export or the whole new one in the version folder the manifest names; the
/// templates of an earlier export that this one no longer has are removed when they carry the
/// set's marker (a CSV file frogbench did not write is left). A symbolic link at `out` is
/// followed (the files go beside its target); a template path that a rename cannot replace (a
/// device, a folder, a hard-linked file) is refused before anything is written.
pub fn write(
    templates: &[Template],
    header: &Header,
    out: &Path,
) -> Result<Vec<Written>, ExportError> {
    write_planned(templates, header, out, &mut Plan::default())
}

/// As [`write`] with the file set's test hooks (a simulated kill or full disk after a step).
#[doc(hidden)]
pub fn write_planned(
    templates: &[Template],
    header: &Header,
    out: &Path,
    plan: &mut Plan,
) -> Result<Vec<Written>, ExportError> {
    let (dir, name) = set_place(out)?;
    let texts: Vec<(String, String)> = templates
        .iter()
        .map(|t| {
            let file = template_path(Path::new(&name), t);
            (file.to_string_lossy().into_owned(), csv_text(t, header))
        })
        .collect();
    let members = texts
        .iter()
        .map(|(file, text)| Member {
            name: file.clone(),
            text: Box::new(move |_: &str, mark: &str| with_marker(text, mark)),
        })
        .collect();
    let set = FileSet {
        dir: dir.clone(),
        name,
        members,
        files: Vec::new(),
    };
    crate::fileset::write_set_planned(&set, &|_| Ok(()), plan)?;
    Ok(templates
        .iter()
        .zip(&texts)
        .map(|(t, (file, _))| Written {
            path: dir.join(file),
            x: Some(t.x),
            kind: Some(t.kind),
            points: t.profile.points().len(),
        })
        .collect())
}

/// `text` (a template, its first line the title) with the comment line `# mark` after its
/// first line, where a reader of its first kilobytes finds it.
fn with_marker(text: &str, mark: &str) -> String {
    let at = text.find('\n').map_or(text.len(), |i| i + 1);
    format!("{}# {mark}\n{}", &text[..at], &text[at..])
}
