//! Grinding templates as one DXF R12 (AC1009) ASCII drawing ([`dxf_text`], written by
//! `export_design`), in mm, in track coordinates (the drawing's X is `y`, its Y is `z`; see
//! [`super::DATUM`]):
//!
//! - `HEADER`: `$ACADVER AC1009`, `$INSBASE`, `$EXTMIN`/`$EXTMAX` (the extents of the drawing);
//! - `TABLES`: `LTYPE` (CONTINUOUS), `LAYER` (one layer per section and rail, e.g.
//!   `NOSE_X300`, `WING_X600`, parts of a split rail `NOSE_2_X300`; `.` in a position becomes
//!   `_`, a leading `-` becomes `M`; the reference design's on `REF_` layers, e.g.
//!   `REF_NOSE_X300`; plus `DATUM` and `INFO`), `STYLE` (STANDARD);
//! - `ENTITIES`: per template one open 2-D `POLYLINE` (its `VERTEX`es, `SEQEND`) and a `TEXT`
//!   label on its own layer; the reference design's templates as polylines on their `REF_`
//!   layers (grey, no labels); on `DATUM` the lines `z = 0` (nominal rail top), `z = -14 mm`
//!   (gauge line) and `y = 0` (running edge), each labelled; on `INFO` the header texts (design
//!   and its parameters, crossing type, date, datum, units, reference design and its
//!   parameters, frogbench version);
//! - `EOF`.
//!
//! [`read_dxf`] is a small reader of what this module writes (and of R12 polylines in
//! general), used to check that a drawing parses back to the same points.

use super::{kind_tag, one_line, Header, Template, VERSION};
use std::fmt::Write as _;

/// Text height of the section labels, mm.
const LABEL_HEIGHT: f64 = 1.5;
/// Text height of the header texts, mm.
const INFO_HEIGHT: f64 = 2.0;

/// The layer of template `t`: `NOSE_X300`, `WING_X312_5`, `NOSE_2_XM100` (part 2, -100 mm).
pub fn layer_name(t: &Template) -> String {
    let part = if t.parts > 1 {
        format!("_{}", t.part)
    } else {
        String::new()
    };
    let x = super::fmt_mm(t.x).replace('-', "M").replace('.', "_");
    format!("{}{part}_X{x}", kind_tag(t.kind).to_ascii_uppercase())
}

/// The layer of the reference design's template `t`: `REF_` and [`layer_name`].
pub fn reference_layer_name(t: &Template) -> String {
    format!("REF_{}", layer_name(t))
}

/// Appends one group (code, value) in the DXF layout: the code right-aligned in 3 columns.
fn group(s: &mut String, code: i32, value: impl std::fmt::Display) {
    let _ = write!(s, "{code:>3}\n{value}\n");
}

fn point(s: &mut String, p: [f64; 2]) {
    group(s, 10, format!("{:.6}", p[0]));
    group(s, 20, format!("{:.6}", p[1]));
    group(s, 30, "0.0");
}

fn line(s: &mut String, layer: &str, a: [f64; 2], b: [f64; 2]) {
    group(s, 0, "LINE");
    group(s, 8, layer);
    point(s, a);
    group(s, 11, format!("{:.6}", b[0]));
    group(s, 21, format!("{:.6}", b[1]));
    group(s, 31, "0.0");
}

fn text(s: &mut String, layer: &str, at: [f64; 2], height: f64, value: &str) {
    group(s, 0, "TEXT");
    group(s, 8, layer);
    point(s, at);
    group(s, 40, format!("{height:.3}"));
    // DXF text is one line of (here) ASCII; anything else becomes '?'.
    let v: String = one_line(value)
        .chars()
        .map(|c| if c.is_ascii() { c } else { '?' })
        .collect();
    group(s, 1, v);
}

/// One open 2-D polyline of `t`'s points (mm) on `layer`.
fn polyline(s: &mut String, layer: &str, t: &Template) {
    group(s, 0, "POLYLINE");
    group(s, 8, layer);
    group(s, 66, 1);
    point(s, [0.0, 0.0]);
    group(s, 70, 0);
    for p in t.profile.points() {
        group(s, 0, "VERTEX");
        group(s, 8, layer);
        point(s, [p[0] * 1e3, p[1] * 1e3]);
    }
    group(s, 0, "SEQEND");
    group(s, 8, layer);
}

/// The DXF text of `templates` (all in one drawing) with the reference design's templates
/// `reference` (may be empty) on their own layers and the header texts of `h`.
pub fn dxf_text(templates: &[Template], reference: &[Template], h: &Header) -> String {
    let mm = |p: &[f64; 2]| [p[0] * 1e3, p[1] * 1e3];
    let (mut lo, mut hi) = ([0.0f64, -14.0f64], [0.0f64, 0.0f64]);
    for t in templates.iter().chain(reference) {
        for p in t.profile.points().iter().map(mm) {
            lo = [lo[0].min(p[0]), lo[1].min(p[1])];
            hi = [hi[0].max(p[0]), hi[1].max(p[1])];
        }
    }
    let (y0, y1) = (lo[0] - 5.0, hi[0] + 5.0);
    let label_top = hi[1] + 3.0 + 2.5 * templates.len() as f64;
    let info = [
        format!("frogbench grinding templates: {}", h.design),
        format!("design parameters: {}", h.parameters),
        format!("crossing type: {}", h.crossing_type),
        format!(
            "date: {}   units: mm   frogbench {VERSION}   reference design: {}",
            h.date,
            h.reference.as_deref().unwrap_or("none")
        ),
        format!(
            "reference parameters: {}",
            h.reference_parameters.as_deref().unwrap_or("none")
        ),
        "datum: X = y lateral from the running edge of the through route (+ field side), \
         Y = z up from the nominal rail top; sections x from TP"
            .to_string(),
    ];
    let info_top = label_top + 2.0 + 3.0 * info.len() as f64;
    let ext_lo = [y0, lo[1] - 2.0];
    let ext_hi = [y1.max(y0 + 150.0), info_top + INFO_HEIGHT];

    let mut s = String::new();
    group(&mut s, 0, "SECTION");
    group(&mut s, 2, "HEADER");
    group(&mut s, 9, "$ACADVER");
    group(&mut s, 1, "AC1009");
    group(&mut s, 9, "$INSBASE");
    point(&mut s, [0.0, 0.0]);
    group(&mut s, 9, "$EXTMIN");
    point(&mut s, ext_lo);
    group(&mut s, 9, "$EXTMAX");
    point(&mut s, ext_hi);
    group(&mut s, 0, "ENDSEC");

    let mut layers: Vec<(String, i32)> = templates
        .iter()
        .map(|t| {
            let colour = match t.kind {
                crate::geometry::BodyKind::NoseRail => 5,
                _ => 1,
            };
            (layer_name(t), colour)
        })
        .collect();
    layers.extend(reference.iter().map(|t| (reference_layer_name(t), 8)));
    layers.push(("DATUM".into(), 8));
    layers.push(("INFO".into(), 7));
    group(&mut s, 0, "SECTION");
    group(&mut s, 2, "TABLES");
    group(&mut s, 0, "TABLE");
    group(&mut s, 2, "LTYPE");
    group(&mut s, 70, 1);
    group(&mut s, 0, "LTYPE");
    group(&mut s, 2, "CONTINUOUS");
    group(&mut s, 70, 0);
    group(&mut s, 3, "Solid line");
    group(&mut s, 72, 65);
    group(&mut s, 73, 0);
    group(&mut s, 40, "0.0");
    group(&mut s, 0, "ENDTAB");
    group(&mut s, 0, "TABLE");
    group(&mut s, 2, "LAYER");
    group(&mut s, 70, layers.len());
    for (name, colour) in &layers {
        group(&mut s, 0, "LAYER");
        group(&mut s, 2, name);
        group(&mut s, 70, 0);
        group(&mut s, 62, colour);
        group(&mut s, 6, "CONTINUOUS");
    }
    group(&mut s, 0, "ENDTAB");
    group(&mut s, 0, "TABLE");
    group(&mut s, 2, "STYLE");
    group(&mut s, 70, 1);
    group(&mut s, 0, "STYLE");
    group(&mut s, 2, "STANDARD");
    group(&mut s, 70, 0);
    group(&mut s, 40, "0.0");
    group(&mut s, 41, "1.0");
    group(&mut s, 50, "0.0");
    group(&mut s, 71, 0);
    group(&mut s, 42, "2.5");
    group(&mut s, 3, "txt");
    group(&mut s, 4, "");
    group(&mut s, 0, "ENDTAB");
    group(&mut s, 0, "ENDSEC");

    group(&mut s, 0, "SECTION");
    group(&mut s, 2, "ENTITIES");
    for (k, t) in templates.iter().enumerate() {
        let layer = layer_name(t);
        polyline(&mut s, &layer, t);
        // The label above the drawing, stacked by section, with a leader to the rail's top.
        let top = t
            .profile
            .points()
            .iter()
            .map(mm)
            .fold(
                [0.0, f64::NEG_INFINITY],
                |a, p| if p[1] > a[1] { p } else { a },
            );
        let at = [top[0], hi[1] + 3.0 + 2.5 * k as f64];
        line(&mut s, &layer, top, [at[0], at[1] - 0.3]);
        text(&mut s, &layer, at, LABEL_HEIGHT, &t.label());
    }
    for t in reference {
        polyline(&mut s, &reference_layer_name(t), t);
    }
    for (z, what) in [
        (0.0, "nominal rail top z = 0"),
        (-14.0, "gauge line z = -14"),
    ] {
        line(&mut s, "DATUM", [y0, z], [y1, z]);
        text(&mut s, "DATUM", [y1 + 1.0, z - 0.5], LABEL_HEIGHT, what);
    }
    line(&mut s, "DATUM", [0.0, lo[1] - 2.0], [0.0, hi[1] + 2.0]);
    text(
        &mut s,
        "DATUM",
        [0.5, lo[1] - 1.5],
        LABEL_HEIGHT,
        "running edge y = 0",
    );
    for (i, v) in info.iter().enumerate() {
        let z = info_top - 3.0 * i as f64;
        text(&mut s, "INFO", [y0, z], INFO_HEIGHT, v);
    }
    group(&mut s, 0, "ENDSEC");
    group(&mut s, 0, "EOF");
    s
}

/// What [`read_dxf`] found in a drawing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DxfDrawing {
    /// `$ACADVER` of the header.
    pub version: String,
    /// Names of the section blocks in order (`HEADER`, `TABLES`, `ENTITIES`).
    pub sections: Vec<String>,
    /// Layers of the `LAYER` table.
    pub layers: Vec<String>,
    /// Polylines: layer and vertices (X, Y) in drawing units.
    pub polylines: Vec<(String, Vec<[f64; 2]>)>,
    /// Texts: layer and string.
    pub texts: Vec<(String, String)>,
}

/// Reads the group pairs of an ASCII DXF file: the sections, the layer table, the `POLYLINE`s
/// with their vertices and the `TEXT`s. An error names the 1-based line and what is wrong:
/// an odd number of lines, an unreadable group code or coordinate, a missing `EOF`, a vertex
/// outside a polyline, a polyline without `SEQEND`.
pub fn read_dxf(text: &str) -> Result<DxfDrawing, String> {
    let lines: Vec<&str> = text.lines().collect();
    if !lines.len().is_multiple_of(2) {
        return Err(format!(
            "{} lines: a DXF file is (group code, value) pairs",
            lines.len()
        ));
    }
    let mut d = DxfDrawing::default();
    let mut entity = String::new();
    let mut section_next = false;
    let mut in_layer_table = false;
    let mut poly: Option<(String, Vec<[f64; 2]>)> = None;
    let mut pending_var = String::new();
    let mut eof = false;
    for (k, pair) in lines.chunks(2).enumerate() {
        let ln = 2 * k + 1;
        let code: i32 = pair[0]
            .trim()
            .parse()
            .map_err(|_| format!("line {ln}: group code '{}' is not a number", pair[0].trim()))?;
        let value = pair[1].trim_end_matches('\r');
        let num = || {
            value
                .trim()
                .parse::<f64>()
                .map_err(|_| format!("line {}: '{}' is not a number", ln + 1, value.trim()))
        };
        if eof {
            return Err(format!("line {ln}: data after EOF"));
        }
        match code {
            0 => {
                entity = value.trim().to_string();
                match entity.as_str() {
                    "SECTION" => section_next = true,
                    "EOF" => eof = true,
                    "POLYLINE" => {
                        if poly.is_some() {
                            return Err(format!("line {}: POLYLINE inside a POLYLINE", ln + 1));
                        }
                        poly = Some((String::new(), Vec::new()));
                    }
                    "VERTEX" => {
                        let Some((_, v)) = poly.as_mut() else {
                            return Err(format!("line {}: VERTEX outside a POLYLINE", ln + 1));
                        };
                        v.push([f64::NAN, f64::NAN]);
                    }
                    "SEQEND" => {
                        let Some(p) = poly.take() else {
                            return Err(format!("line {}: SEQEND outside a POLYLINE", ln + 1));
                        };
                        d.polylines.push(p);
                    }
                    "TEXT" => d.texts.push((String::new(), String::new())),
                    "ENDTAB" => in_layer_table = false,
                    _ => {}
                }
                if poly.is_some() && !matches!(entity.as_str(), "POLYLINE" | "VERTEX") {
                    return Err(format!("line {}: {entity} inside a POLYLINE", ln + 1));
                }
            }
            2 if section_next => {
                d.sections.push(value.trim().to_string());
                section_next = false;
            }
            2 if entity == "TABLE" => in_layer_table = value.trim() == "LAYER",
            2 if entity == "LAYER" && in_layer_table => d.layers.push(value.trim().to_string()),
            9 => pending_var = value.trim().to_string(),
            1 if pending_var == "$ACADVER" && entity == "SECTION" => {
                d.version = value.trim().to_string();
            }
            1 if entity == "TEXT" => {
                if let Some(t) = d.texts.last_mut() {
                    t.1 = value.to_string();
                }
            }
            8 => match entity.as_str() {
                "POLYLINE" => {
                    if let Some(p) = poly.as_mut() {
                        p.0 = value.trim().to_string();
                    }
                }
                "TEXT" => {
                    if let Some(t) = d.texts.last_mut() {
                        t.0 = value.trim().to_string();
                    }
                }
                _ => {}
            },
            10 | 20 if entity == "VERTEX" => {
                let v = num()?;
                if let Some(q) = poly.as_mut().and_then(|p| p.1.last_mut()) {
                    q[if code == 10 { 0 } else { 1 }] = v;
                }
            }
            _ => {}
        }
    }
    if poly.is_some() {
        return Err("a POLYLINE has no SEQEND".into());
    }
    if !eof {
        return Err("no EOF".into());
    }
    if let Some((layer, _)) = d
        .polylines
        .iter()
        .find(|(_, v)| v.iter().any(|p| !p[0].is_finite() || !p[1].is_finite()))
    {
        return Err(format!("a vertex on layer {layer} lacks a coordinate"));
    }
    Ok(d)
}
