//! Grinding templates as one SVG drawing at true scale: printed at 100 %, 1 mm of the drawing
//! is 1 mm of rail (the document's width and height are given in mm).
//!
//! A header block (design and its parameters, crossing type, date, datum, units, frogbench version, the reference
//! design's parameters), then one panel per section: the design's nose rail (and wing rail) solid, the
//! reference design's dashed, in track coordinates with axes in mm (equal scales), the datum
//! lines (nominal rail top `z = 0`, gauge line `z = -14 mm`, running edge `y = 0`), the section
//! label and a 10 mm scale bar.

use super::{one_line, Header, Template, VERSION};
use crate::geometry::BodyKind;
use crate::plot::colour::DATUM;
use crate::plot::{document_true_scale, legend_entry, text, Axis, Frame, Stroke, COLOURS};
use std::fmt::Write as _;

/// Drawing units (px of the view box) per mm of rail.
pub const PX_PER_MM: f64 = 8.0;
/// Length of the scale bar, mm.
const SCALE_BAR_MM: f64 = 10.0;
/// Left margin (tick labels, axis label), px.
const LEFT: f64 = 64.0;
/// Right margin (datum labels), px.
const RIGHT: f64 = 120.0;
/// Space above each panel (its label), px.
const LABEL_PX: f64 = 24.0;
/// Space below each panel (tick labels, axis label), px.
const GAP_PX: f64 = 58.0;

/// The colour of the rail `kind` in the drawing.
fn colour(kind: BodyKind) -> &'static str {
    match kind {
        BodyKind::NoseRail => COLOURS[0],
        _ => COLOURS[1],
    }
}

/// The data range (mm) of the panels showing `ts`: their extent with the datum lines, with a
/// margin, rounded out to 5 mm.
fn panel_range(ts: &[&Template]) -> ((f64, f64), (f64, f64)) {
    let (mut y, mut z) = ((0.0f64, 0.0f64), (-14.0f64, 0.0f64));
    for t in ts {
        let b = t.profile.bbox();
        y = (y.0.min(b.y_min * 1e3), y.1.max(b.y_max * 1e3));
        z = (z.0.min(b.z_min * 1e3), z.1.max(b.z_max * 1e3));
    }
    let out = |a: f64, b: f64| {
        (
            ((a - 3.0) / 5.0).floor() * 5.0,
            ((b + 3.0) / 5.0).ceil() * 5.0,
        )
    };
    (out(y.0, y.1), out(z.0, z.1))
}

/// The SVG text of `templates` with `reference` (the reference design's templates at the same
/// sections, may be empty) overlaid, and the header block of `h`. Every panel has the same
/// range, so that the sections compare at a glance.
pub fn svg_text(templates: &[Template], reference: &[Template], h: &Header) -> String {
    let mut xs: Vec<f64> = templates.iter().map(|t| t.x).collect();
    xs.dedup();
    let all: Vec<&Template> = templates.iter().chain(reference).collect();
    let (yr, zr) = panel_range(&all);
    let (fw, fh) = ((yr.1 - yr.0) * PX_PER_MM, (zr.1 - zr.0) * PX_PER_MM);
    let width = LEFT + fw + RIGHT;
    let mut body = String::new();
    let header = [
        format!("frogbench grinding templates: {}", h.design),
        format!("design parameters: {}", h.parameters),
        format!("crossing type: {}", h.crossing_type),
        format!(
            "date {}   units mm   true scale 1:1 when printed at 100 %   frogbench {VERSION}",
            h.date
        ),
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
    .collect::<Vec<_>>();
    for (i, line) in header.iter().enumerate() {
        let size = if i == 0 { 15.0 } else { 11.0 };
        text(
            &mut body,
            16.0,
            22.0 + 18.0 * i as f64,
            &one_line(line),
            size,
            "start",
        );
    }
    let mut keys: Vec<(String, &str, &str)> = Vec::new();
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
    for (i, (label, c, dash)) in keys.iter().enumerate() {
        let y = 22.0 + 18.0 * (header.len() + i) as f64 - 4.0;
        legend_entry(&mut body, 16.0, y, label, &Stroke::new(c, 1.8, dash));
    }
    let mut top = 22.0 + 18.0 * (header.len() + keys.len()) as f64 + LABEL_PX;
    for (i, &x) in xs.iter().enumerate() {
        let f = Frame::new(LEFT, top, (fw, fh), yr, zr).clipped(i);
        let own: Vec<&Template> = templates.iter().filter(|t| t.x == x).collect();
        let mut rails: Vec<&str> = own.iter().map(|t| super::kind_words(t.kind)).collect();
        rails.dedup();
        text(
            &mut body,
            f.left,
            f.top - 8.0,
            &format!("x = {} mm from TP: {}", super::fmt_mm(x), rails.join(", ")),
            13.0,
            "start",
        );
        f.axes(
            &mut body,
            Axis::step("y [mm]", 5.0),
            Axis::step("z [mm]", 5.0),
        );
        for (pts, dash) in [
            ([[yr.0, 0.0], [yr.1, 0.0]], Stroke::DOTTED),
            ([[yr.0, -14.0], [yr.1, -14.0]], "5 3"),
            ([[0.0, zr.0], [0.0, zr.1]], Stroke::DOTTED),
        ] {
            f.line(&mut body, &pts, &Stroke::new(DATUM, 1.0, dash));
        }
        for (z, what) in [(0.0, "rail top z = 0"), (-14.0, "gauge line z = -14")] {
            let (px, py) = f.px(yr.1, z);
            text(&mut body, px + 4.0, py + 4.0, what, 10.0, "start");
        }
        let (px, py) = f.px(0.0, zr.1);
        text(&mut body, px + 3.0, py + 12.0, "y = 0", 10.0, "start");
        let refs = reference.iter().filter(|t| t.x == x);
        let refs = refs.map(|t| (t, Stroke::DASHED));
        for (t, dash) in own.iter().map(|t| (*t, "")).chain(refs) {
            let stroke = Stroke::new(colour(t.kind), 1.8, dash);
            f.line(&mut body, &t.profile.points_mm(), &stroke);
        }
        scale_bar(&mut body, &f);
        top += fh + GAP_PX + LABEL_PX;
    }
    document_true_scale(width, top - LABEL_PX, PX_PER_MM, &body)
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
        10.0,
        "middle",
    );
}
