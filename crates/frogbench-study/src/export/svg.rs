//! Grinding templates as SVG pages at true scale: each page is an A4 portrait sheet (210 x
//! 297 mm) with 10 mm printer margins, and printed at 100 %, 1 mm of the drawing is 1 mm of
//! rail (the document's width and height are given in mm). Text is at least 2.5 mm high.
//!
//! The first page opens with a header block (design and its parameters, crossing type, date,
//! datum, units, frogbench version, the reference design's parameters, the legend); every page
//! names the design and its page number. Then one panel per section and rail: the design's
//! rail solid, the reference design's dashed, in track coordinates with axes in mm (equal
//! scales), the datum lines (nominal rail top `z = 0`, gauge line `z = -14 mm`, running edge
//! `y = 0`), the panel's label and a 10 mm scale bar. The panels of one rail share one range,
//! so that the sections compare at a glance; they flow down the page, side by side where two
//! fit, onto as many pages as they need. A panel larger than a page's printable area (a very
//! wide measured rail) gets a page of its own sized to it.

use super::{one_line, ExportError, Header, Template, Written, VERSION};
use crate::geometry::BodyKind;
use crate::plot::colour::DATUM;
use crate::plot::{document_true_scale, legend_entry, text, Axis, Frame, Stroke, COLOURS};
use frogbench_models::units::to_mm;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Drawing units (px of the view box) per mm of rail: the drawing's 10 px text is 2.5 mm.
pub const PX_PER_MM: f64 = 4.0;
/// The page, mm: A4 portrait.
pub const PAGE_MM: (f64, f64) = (210.0, 297.0);
/// The printer margin on every side, mm.
pub const MARGIN_MM: f64 = 10.0;
/// The smallest text of the drawing, px (2.5 mm at [`PX_PER_MM`]).
const SMALL: f64 = 10.0;
/// Length of the scale bar, mm.
const SCALE_BAR_MM: f64 = 10.0;
/// Tick spacing of the axes, mm.
const TICK_MM: f64 = 10.0;
/// Left margin of a panel (tick labels, axis label), px.
const LEFT: f64 = 64.0;
/// Right margin of a panel (datum labels), px.
const RIGHT: f64 = 104.0;
/// Space above each panel (its label), px.
const LABEL_PX: f64 = 24.0;
/// Space below each panel (tick labels, axis label), px.
const GAP_PX: f64 = 50.0;
/// Line spacing of the header block, px.
const LINE_PX: f64 = 18.0;

/// The colour of the rail `kind` in the drawing.
fn colour(kind: BodyKind) -> &'static str {
    match kind {
        BodyKind::NoseRail => COLOURS[0],
        _ => COLOURS[1],
    }
}

/// The data range (mm) of the panels showing `ts`: their extent with the gauge and rail-top
/// lines, with a margin, rounded out to 5 mm.
fn panel_range(ts: &[&Template]) -> ((f64, f64), (f64, f64)) {
    let (mut y, mut z) = ((f64::INFINITY, f64::NEG_INFINITY), (-14.0f64, 0.0f64));
    for t in ts {
        let b = t.profile.bbox();
        y = (y.0.min(to_mm(b.y_min)), y.1.max(to_mm(b.y_max)));
        z = (z.0.min(to_mm(b.z_min)), z.1.max(to_mm(b.z_max)));
    }
    if !y.0.is_finite() {
        y = (0.0, 0.0);
    }
    let out = |a: f64, b: f64| {
        (
            ((a - 3.0) / 5.0).floor() * 5.0,
            ((b + 3.0) / 5.0).ceil() * 5.0,
        )
    };
    (out(y.0, y.1), out(z.0, z.1))
}

/// One panel: a section's rail (the design's and the reference's templates there).
struct Panel<'a> {
    x: f64,
    kind: BodyKind,
    own: Vec<&'a Template>,
    refs: Vec<&'a Template>,
    range: ((f64, f64), (f64, f64)),
}

impl Panel<'_> {
    /// Its data size, px.
    fn frame_px(&self) -> (f64, f64) {
        let (yr, zr) = self.range;
        ((yr.1 - yr.0) * PX_PER_MM, (zr.1 - zr.0) * PX_PER_MM)
    }
    /// Its size with labels and margins, px.
    fn size_px(&self) -> (f64, f64) {
        let (fw, fh) = self.frame_px();
        (LEFT + fw + RIGHT, LABEL_PX + fh + GAP_PX)
    }
}

/// The panels of `templates`: one per section and rail kind, in section order, every panel of
/// a kind with the range of all that kind's templates (design and reference).
fn panels<'a>(templates: &'a [Template], reference: &'a [Template]) -> Vec<Panel<'a>> {
    let mut out: Vec<Panel<'a>> = Vec::new();
    for t in templates {
        match out.iter_mut().find(|p| p.x == t.x && p.kind == t.kind) {
            Some(p) => p.own.push(t),
            None => out.push(Panel {
                x: t.x,
                kind: t.kind,
                own: vec![t],
                refs: Vec::new(),
                range: ((0.0, 0.0), (0.0, 0.0)),
            }),
        }
    }
    for p in &mut out {
        p.refs = reference
            .iter()
            .filter(|r| r.x == p.x && r.kind == p.kind)
            .collect();
        let kind: Vec<&Template> = templates
            .iter()
            .chain(reference)
            .filter(|t| t.kind == p.kind)
            .collect();
        p.range = panel_range(&kind);
    }
    out
}

/// The header block's lines and legend entries (first page).
fn header_lines(h: &Header) -> Vec<String> {
    [
        format!("frogbench grinding templates: {}", h.design),
        format!("design parameters: {}", h.parameters),
        format!("crossing type: {}", h.crossing_type),
        format!("date {}   units mm   frogbench {VERSION}", h.date),
        "true scale 1:1 when printed at 100 % on A4 (no fit to page)".to_string(),
        "datum: y from the running edge of the through route (+ field side), z up from the \
         nominal rail top; x from TP"
            .to_string(),
    ]
    .into_iter()
    .chain(
        h.reference_parameters
            .as_ref()
            .map(|p| format!("reference parameters: {p}")),
    )
    .flat_map(|l| wrap(&l, WRAP_CHARS))
    .collect()
}

/// The most characters of a header line: the printable width at the small text size.
const WRAP_CHARS: usize = 120;

/// `line` broken at spaces into lines of at most `width` characters (a longer word stays
/// whole); the continuation lines indented.
fn wrap(line: &str, width: usize) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in line.split(' ') {
        if !cur.is_empty() && cur.chars().count() + 1 + word.chars().count() > width {
            out.push(std::mem::replace(&mut cur, "    ".into()));
        } else if !cur.is_empty() && !cur.trim().is_empty() {
            cur.push(' ');
        }
        cur.push_str(word);
    }
    out.push(cur);
    out
}

/// The legend: each rail of the design solid, of the reference dashed.
fn legend<'a>(
    templates: &[Template],
    reference: &[Template],
    h: &'a Header,
) -> Vec<(String, &'a str, &'a str)> {
    let mut keys = Vec::new();
    for kind in [BodyKind::NoseRail, BodyKind::WingRail] {
        let w = super::kind_words(kind);
        if templates.iter().any(|t| t.kind == kind) {
            keys.push((format!("{w}: {}", h.design), colour(kind), ""));
        }
        if let Some(r) = h.reference.as_deref() {
            if reference.iter().any(|t| t.kind == kind) {
                let label = format!("{w}: {r} (reference)");
                keys.push((label, colour(kind), Stroke::DASHED));
            }
        }
    }
    keys
}

/// One page being laid out: its body and where the next panel goes (px, page coordinates).
struct Page {
    body: String,
    x: f64,
    y: f64,
    row: f64,
    bottom: f64,
    right: f64,
    panels: usize,
    points: usize,
}

impl Page {
    fn new(top: f64) -> Page {
        let m = MARGIN_MM * PX_PER_MM;
        Page {
            body: String::new(),
            x: m,
            y: top,
            row: 0.0,
            bottom: top,
            right: m,
            panels: 0,
            points: 0,
        }
    }
}

/// The SVG pages of `templates` with `reference` (the reference design's templates at the
/// same sections, may be empty) overlaid and the header block of `h` (module docs): one
/// document per A4 page.
pub fn svg_pages(templates: &[Template], reference: &[Template], h: &Header) -> Vec<String> {
    layout(templates, reference, h)
        .into_iter()
        .map(|(text, _)| text)
        .collect()
}

/// The file of page `k` (from 1): `out` itself for the first page, else
/// `<stem>_page<k>.<extension of out>` beside it (`frog.svg` -> `frog_page2.svg`).
pub fn page_path(out: &Path, k: usize) -> PathBuf {
    if k == 1 {
        return out.to_path_buf();
    }
    let ext = out
        .extension()
        .map_or("svg".into(), |e| e.to_string_lossy().into_owned());
    super::sibling(out, &format!("_page{k}"), &ext)
}

/// Writes the pages of [`svg_pages`] to `out` ([`page_path`]) as one file set
/// ([`crate::fileset`]) named after `out`'s file name: `frog.svg` -> the manifest
/// `frog.svg.set` naming the current version folder `frog.svg.set.vN/`, which holds every page
/// of the export; each page carries the set's marker in an XML comment. A symbolic link at
/// `out` is followed (the pages go beside its target). The pages of an earlier, longer export
/// of the same name are removed after the switch when they carry the set's marker (a page
/// frogbench did not write, or wrote before the file set, is left). A page path that a rename
/// cannot replace (a device, a folder, a hard-linked file) is refused before anything is
/// written.
pub(crate) fn write_pages(
    out: &Path,
    templates: &[Template],
    reference: &[Template],
    h: &Header,
) -> Result<Vec<Written>, ExportError> {
    let pages = layout(templates, reference, h);
    let (dir, name) = super::set_place(out)?;
    let page_names: Vec<String> = (1..=pages.len())
        .map(|k| {
            page_path(Path::new(&name), k)
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    let members = pages
        .iter()
        .zip(&page_names)
        .map(|((text, _), page)| crate::fileset::Member {
            name: page.clone(),
            text: Box::new(move |_: &str, mark: &str| with_marker(text, mark)),
        })
        .collect();
    let set = crate::fileset::FileSet {
        dir: dir.clone(),
        name,
        members,
        files: Vec::new(),
    };
    crate::fileset::write_set(&set, &|_| Ok(()))?;
    Ok(page_names
        .iter()
        .zip(&pages)
        .map(|(page, (_, points))| Written {
            path: dir.join(page),
            x: None,
            kind: None,
            points: *points,
        })
        .collect())
}

/// `page` (an SVG document) with the comment `<!-- mark -->` after its opening `<svg ...>`
/// tag, where a reader of its first kilobytes finds it.
fn with_marker(page: &str, mark: &str) -> String {
    let at = page.find('>').map_or(0, |i| i + 1);
    format!("{}\n<!-- {mark} -->{}", &page[..at], &page[at..])
}

/// The pages' SVG texts and the number of profile points each holds.
fn layout(templates: &[Template], reference: &[Template], h: &Header) -> Vec<(String, usize)> {
    let m = MARGIN_MM * PX_PER_MM;
    let (page_w, page_h) = (PAGE_MM.0 * PX_PER_MM, PAGE_MM.1 * PX_PER_MM);
    let (limit_x, limit_y) = (page_w - m, page_h - m);
    let mut pages: Vec<Page> = Vec::new();
    let mut page = Page::new(m + 2.0 * LINE_PX);
    let lines = header_lines(h);
    for (i, line) in lines.iter().enumerate() {
        let size = if i == 0 { 14.0 } else { SMALL };
        let y = page.y + LINE_PX * i as f64;
        text(&mut page.body, m, y, &one_line(line), size, "start");
    }
    let keys = legend(templates, reference, h);
    for (i, (label, c, dash)) in keys.iter().enumerate() {
        let y = page.y + LINE_PX * (lines.len() + i) as f64 - 4.0;
        legend_entry(&mut page.body, m, y, label, &Stroke::new(c, 1.8, dash));
    }
    page.y += LINE_PX * (lines.len() + keys.len()) as f64;
    page.bottom = page.y;
    for (i, p) in panels(templates, reference).iter().enumerate() {
        let (w, hgt) = p.size_px();
        if page.x + w > limit_x && page.x > m {
            page.x = m;
            page.y += page.row;
            page.row = 0.0;
        }
        if page.y + hgt > limit_y && page.panels > 0 {
            pages.push(page);
            page = Page::new(m + 2.0 * LINE_PX);
        }
        draw_panel(&mut page.body, p, page.x, page.y, i);
        page.x += w;
        page.row = page.row.max(hgt);
        page.right = page.right.max(page.x);
        page.bottom = page.bottom.max(page.y + hgt);
        page.panels += 1;
        page.points += p
            .own
            .iter()
            .map(|t| t.profile.points().len())
            .sum::<usize>();
    }
    pages.push(page);
    let n = pages.len();
    pages
        .into_iter()
        .enumerate()
        .map(|(k, p)| {
            let (w, hgt) = (page_w.max(p.right + m), page_h.max(p.bottom + m));
            let mut body = String::new();
            let title = format!(
                "{}: grinding templates, page {} of {n}, 1:1 at 100 %",
                h.design,
                k + 1
            );
            text(
                &mut body,
                m,
                m + LINE_PX * 0.5,
                &one_line(&title),
                SMALL,
                "start",
            );
            body.push_str(&p.body);
            (document_true_scale(w, hgt, PX_PER_MM, &body), p.points)
        })
        .collect()
}

/// Draws panel `p` with its top-left corner (label included) at `(left, top)` px; `i` names
/// its clip path.
fn draw_panel(body: &mut String, p: &Panel, left: f64, top: f64, i: usize) {
    let (yr, zr) = p.range;
    let f = Frame::new(left + LEFT, top + LABEL_PX, p.frame_px(), yr, zr).clipped(i);
    let label = format!(
        "x = {} mm from TP: {}",
        super::fmt_mm(p.x),
        super::kind_words(p.kind)
    );
    text(body, f.left, f.top - 8.0, &label, 13.0, "start");
    f.axes(
        body,
        Axis::step("y [mm]", TICK_MM),
        Axis::step("z [mm]", TICK_MM),
    );
    for (pts, dash) in [
        ([[yr.0, 0.0], [yr.1, 0.0]], Stroke::DOTTED),
        ([[yr.0, -14.0], [yr.1, -14.0]], "5 3"),
    ] {
        f.line(body, &pts, &Stroke::new(DATUM, 1.0, dash));
    }
    for (z, what) in [(0.0, "rail top z = 0"), (-14.0, "gauge z = -14")] {
        let (px, py) = f.px(yr.1, z);
        text(body, px + 4.0, py + 4.0, what, SMALL, "start");
    }
    // The running edge where the panel reaches it (a wing rail's panel may not).
    if yr.0 <= 0.0 && yr.1 >= 0.0 {
        let edge = [[0.0, zr.0], [0.0, zr.1]];
        f.line(body, &edge, &Stroke::new(DATUM, 1.0, Stroke::DOTTED));
        let (px, py) = f.px(0.0, zr.1);
        text(body, px + 3.0, py + 12.0, "y = 0", SMALL, "start");
    }
    let own = p.own.iter().map(|t| (*t, ""));
    for (t, dash) in own.chain(p.refs.iter().map(|t| (*t, Stroke::DASHED))) {
        let stroke = Stroke::new(colour(t.kind), 1.8, dash);
        f.line(body, &t.profile.points_mm(), &stroke);
    }
    scale_bar(body, &f);
}

/// A [`SCALE_BAR_MM`] bar with end ticks and its length, in the bottom-left corner of `f`.
fn scale_bar(out: &mut String, f: &Frame) {
    let x0 = f.left + 12.0;
    let y = f.top + f.height - 14.0;
    let x1 = x0 + SCALE_BAR_MM * PX_PER_MM;
    let _ = write!(
        out,
        r##"<path d="M{x0:.1},{:.1} V{y:.1} H{x1:.1} V{:.1}" fill="none" stroke="#000" stroke-width="2"/>"##,
        y - 5.0,
        y - 5.0
    );
    text(
        out,
        0.5 * (x0 + x1),
        y - 6.0,
        &format!("{SCALE_BAR_MM} mm"),
        SMALL,
        "middle",
    );
}
