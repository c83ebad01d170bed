//! Grinding templates as one DXF R2000 (AC1015) ASCII drawing ([`dxf_text`], written by
//! `export_design`), in mm (`$INSUNITS` = 4), in track coordinates (a block's X is `y`, its Y
//! is `z`; see [`super::DATUM`]):
//!
//! - `HEADER`: `$ACADVER AC1015`, `$HANDSEED`, `$INSUNITS` 4 (mm), `$MEASUREMENT` 1 (metric),
//!   `$INSBASE`, `$EXTMIN`/`$EXTMAX` (the extents of the drawing), `$LTSCALE` 1;
//! - `CLASSES` (empty);
//! - `TABLES`: `VPORT`, `LTYPE` (ByBlock, ByLayer, Continuous and `DASHED`, 6 mm dash, 3 mm
//!   gap), `LAYER` (`0`, one layer per section and rail, e.g. `NOSE_X300`, `WING_X600`, parts
//!   of a split rail `NOSE_2_X300`; `.` in a position becomes `_`, a leading `-` becomes `M`;
//!   the reference design's on `REF_` layers drawn `DASHED`, e.g. `REF_NOSE_X300`; plus
//!   `DATUM` and `INFO`), `STYLE` (Standard), `VIEW`, `UCS`, `APPID` (ACAD), `DIMSTYLE`
//!   (Standard), `BLOCK_RECORD`;
//! - `BLOCKS`: `*Model_Space`, `*Paper_Space`, and one block per section (`SECTION_X300`) in
//!   track coordinates: per template an open `LWPOLYLINE` and a `TEXT` label on its own
//!   layer, the reference design's templates on their `REF_` layers (no labels), on `DATUM`
//!   the lines `z = 0` (nominal rail top), `z = -14 mm` (gauge line) and `y = 0` (running
//!   edge), each labelled, and the section's title;
//! - `ENTITIES`: the section blocks inserted side by side (`INSERT`, section k at
//!   `X = k * pitch`, the pitch the rails' width plus 30 mm), and on `INFO` the title block
//!   below them, right-aligned with the drawing: a frame of `LINE`s with one row per item of
//!   the provenance (the design, where its geometry comes from, its parameters, the crossing
//!   type, the session file, the reference design, the section positions, the datum, scale
//!   1:1, units mm, the date and the frogbench version), each row one `TEXT` "item: value";
//! - `OBJECTS`: the root dictionary with an empty `ACAD_GROUP`;
//! - `EOF`.
//!
//! Text is at least 2.5 mm high. [`read_dxf`] is a small reader of what this module writes
//! (and of R12 polylines in general), used to check that a drawing parses back to the same
//! points.

use super::{kind_tag, one_line, Header, Template, VERSION};
use frogbench_models::units::to_mm;
use std::fmt::Write as _;

/// Text height of the section labels and datum texts, mm (drawing practice: at least 2.5).
const LABEL_HEIGHT: f64 = 2.5;
/// Text height of the header texts and section titles, mm.
const INFO_HEIGHT: f64 = 3.5;
/// Space between two sections side by side, mm.
const SECTION_GAP: f64 = 30.0;
/// The reference design's line type.
pub const DASHED: &str = "DASHED";

/// The layer of template `t`: `NOSE_X300`, `WING_X312_5`, `NOSE_2_XM100` (part 2, -100 mm).
pub fn layer_name(t: &Template) -> String {
    let part = if t.parts > 1 {
        format!("_{}", t.part)
    } else {
        String::new()
    };
    format!(
        "{}{part}_X{}",
        kind_tag(t.kind).to_ascii_uppercase(),
        x_tag(t.x)
    )
}

/// A section position (m) for a name: mm, `.` as `_`, a leading `-` as `M`.
fn x_tag(x: f64) -> String {
    super::fmt_mm(x).replace('-', "M").replace('.', "_")
}

/// The block of the section at `x` (m): `SECTION_X300`.
pub fn block_name(x: f64) -> String {
    format!("SECTION_X{}", x_tag(x))
}

/// The layer of the reference design's template `t`: `REF_` and [`layer_name`].
pub fn reference_layer_name(t: &Template) -> String {
    format!("REF_{}", layer_name(t))
}

/// A DXF text being written: the groups and the next free handle.
struct Writer {
    s: String,
    next: u32,
}

impl Writer {
    /// Appends one group (code, value) in the DXF layout: the code right-aligned in 3 columns.
    fn group(&mut self, code: i32, value: impl std::fmt::Display) {
        let _ = write!(self.s, "{code:>3}\n{value}\n");
    }

    /// A new handle (hexadecimal).
    fn handle(&mut self) -> String {
        self.next += 1;
        format!("{:X}", self.next)
    }

    /// `0 kind`, a new handle and its owner; returns the handle.
    fn object(&mut self, kind: &str, owner: &str) -> String {
        let h = self.handle();
        self.group(0, kind);
        self.group(5, &h);
        self.group(330, owner);
        h
    }

    /// An entity's head: kind, handle, owner (a block record), layer, line type.
    fn entity(&mut self, kind: &str, owner: &str, layer: &str, linetype: Option<&str>) {
        self.object(kind, owner);
        self.group(100, "AcDbEntity");
        self.group(8, layer);
        if let Some(lt) = linetype {
            self.group(6, lt);
        }
    }

    fn point(&mut self, base: i32, p: [f64; 2]) {
        self.group(base, format!("{:.6}", p[0]));
        self.group(base + 10, format!("{:.6}", p[1]));
        self.group(base + 20, "0.0");
    }

    fn line(&mut self, owner: &str, layer: &str, a: [f64; 2], b: [f64; 2]) {
        self.entity("LINE", owner, layer, None);
        self.group(100, "AcDbLine");
        self.point(10, a);
        self.point(11, b);
    }

    fn text(&mut self, owner: &str, layer: &str, at: [f64; 2], height: f64, value: &str) {
        self.entity("TEXT", owner, layer, None);
        self.group(100, "AcDbText");
        self.point(10, at);
        self.group(40, format!("{height:.3}"));
        // DXF text is one line of (here) ASCII; anything else becomes '?'.
        let v: String = one_line(value)
            .chars()
            .map(|c| if c.is_ascii() { c } else { '?' })
            .collect();
        self.group(1, v);
        self.group(100, "AcDbText");
    }

    /// One open light-weight polyline of `t`'s points (mm) on `layer`.
    fn polyline(&mut self, owner: &str, layer: &str, t: &Template, linetype: Option<&str>) {
        self.entity("LWPOLYLINE", owner, layer, linetype);
        self.group(100, "AcDbPolyline");
        self.group(90, t.profile.points().len());
        self.group(70, 0);
        for p in t.profile.points() {
            self.group(10, format!("{:.6}", to_mm(p[0])));
            self.group(20, format!("{:.6}", to_mm(p[1])));
        }
    }

    /// A symbol table of `entries` (each written by `entry` with the table's handle).
    fn table(&mut self, name: &str, n: usize, entry: impl FnOnce(&mut Writer, &str)) {
        let h = self.object("TABLE", "0");
        self.group(2, name);
        self.group(100, "AcDbSymbolTable");
        self.group(70, n);
        entry(self, &h);
        self.group(0, "ENDTAB");
    }

    /// A table record's head: kind, handle, owner table, subclass, name, flags.
    fn record(&mut self, kind: &str, table: &str, class: &str, name: &str) -> String {
        let h = self.object(kind, table);
        self.group(100, "AcDbSymbolTableRecord");
        self.group(100, class);
        self.group(2, name);
        self.group(70, 0);
        h
    }
}

/// The extent (mm) of the points of `ts`, with the gauge line and the rail top: lower and
/// upper corner.
fn extent<'a>(ts: impl Iterator<Item = &'a Template>) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY, -14.0f64], [f64::NEG_INFINITY, 0.0f64]);
    for t in ts {
        for p in t.profile.points() {
            lo = [lo[0].min(to_mm(p[0])), lo[1].min(to_mm(p[1]))];
            hi = [hi[0].max(to_mm(p[0])), hi[1].max(to_mm(p[1]))];
        }
    }
    if !lo[0].is_finite() {
        (lo[0], hi[0]) = (0.0, 0.0);
    }
    (lo, hi)
}

/// Height of a title block row, mm.
const ROW_HEIGHT: f64 = 6.0;
/// Space between the section blocks and the title block, mm.
const TITLE_GAP: f64 = 12.0;
/// Width of a character of the Standard text style per unit of text height (an estimate for
/// the frame's width: the font's widest letters are about 0.8 of the height).
const CHAR_WIDTH: f64 = 0.8;
/// Narrowest title block, mm.
const TITLE_MIN_WIDTH: f64 = 120.0;

/// The title block's rows ("item: value") for the header `h` and the sections `xs` (m).
fn title_rows(h: &Header, xs: &[f64]) -> Vec<String> {
    let sections: Vec<String> = xs.iter().map(|&x| super::fmt_mm(x)).collect();
    let reference = h
        .reference
        .as_ref()
        .map_or_else(|| "none".into(), |r| format!("{r} (dashed)"));
    vec![
        format!("frogbench grinding templates: {}", h.design),
        format!("design source: {}", h.source),
        format!("design parameters: {}", h.parameters),
        format!("crossing type: {}", h.crossing_type),
        format!(
            "session file: {}",
            h.session_file.as_deref().unwrap_or("not named")
        ),
        format!("reference design: {reference}"),
        format!(
            "reference parameters: {}",
            h.reference_parameters.as_deref().unwrap_or("none")
        ),
        format!(
            "sections: x = {} mm from TP, left to right",
            sections.join(", ")
        ),
        "datum: per section block X = y from the running edge (+ field side), Y = z up from \
         the nominal rail top"
            .to_string(),
        "scale: 1:1   units: mm".to_string(),
        format!("date: {}   frogbench {VERSION}", h.date),
    ]
}

/// The title block's frame and rows at the top left corner `at` (mm), `width` wide, on
/// `INFO` in model space (`owner`); the first row (the drawing's title) in the larger text.
fn title_block(w: &mut Writer, owner: &str, at: [f64; 2], width: f64, rows: &[String]) {
    let [x0, top] = at;
    let x1 = x0 + width;
    let bottom = top - ROW_HEIGHT * rows.len() as f64;
    for (a, b) in [
        ([x0, top], [x1, top]),
        ([x1, top], [x1, bottom]),
        ([x1, bottom], [x0, bottom]),
        ([x0, bottom], [x0, top]),
    ] {
        w.line(owner, "INFO", a, b);
    }
    for (i, row) in rows.iter().enumerate() {
        let z = top - ROW_HEIGHT * (i + 1) as f64;
        if i > 0 {
            w.line(owner, "INFO", [x0, z + ROW_HEIGHT], [x1, z + ROW_HEIGHT]);
        }
        let height = if i == 0 { INFO_HEIGHT } else { LABEL_HEIGHT };
        w.text(
            owner,
            "INFO",
            [x0 + 2.0, z + 0.5 * (ROW_HEIGHT - height)],
            height,
            row,
        );
    }
}

/// The width (mm) of a title block holding `rows`.
fn title_width(rows: &[String]) -> f64 {
    let widest = rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let h = if i == 0 { INFO_HEIGHT } else { LABEL_HEIGHT };
            r.chars().count() as f64 * h * CHAR_WIDTH
        })
        .fold(0.0, f64::max);
    (widest + 4.0).max(TITLE_MIN_WIDTH)
}

/// The line types: name, description, dash pattern (mm; negative a gap).
const LINETYPES: [(&str, &str, &[f64]); 4] = [
    ("ByBlock", "", &[]),
    ("ByLayer", "", &[]),
    ("Continuous", "Solid line", &[]),
    (DASHED, "Dashed __ __ __", &[6.0, -3.0]),
];

/// The DXF text of `templates` (one block per section, inserted side by side) with the
/// reference design's templates `reference` (may be empty) on their own dashed layers and the
/// header texts of `h`.
pub fn dxf_text(templates: &[Template], reference: &[Template], h: &Header) -> String {
    let mut xs: Vec<f64> = templates.iter().map(|t| t.x).collect();
    xs.dedup();
    let (lo, hi) = extent(templates.iter().chain(reference));
    let (y0, y1) = (lo[0] - 5.0, hi[0] + 5.0);
    let pitch = (y1 - y0) + SECTION_GAP;
    let per_section = xs
        .iter()
        .map(|x| templates.iter().filter(|t| t.x == *x).count())
        .max()
        .unwrap_or(0);
    let title_z = hi[1] + 4.0 + 4.0 * per_section as f64;
    let rows = title_rows(h, &xs);
    let width = title_width(&rows);
    let right = y0 + pitch * xs.len().max(1) as f64 - SECTION_GAP;
    // Below the sections, its right edge on the drawing's (left-aligned when wider).
    let title_at = [(right - width).max(y0), lo[1] - 6.0 - TITLE_GAP];
    let ext_lo = [y0, title_at[1] - ROW_HEIGHT * rows.len() as f64];
    let ext_hi = [right.max(title_at[0] + width), title_z + INFO_HEIGHT];

    let mut layers: Vec<(String, i32, &str)> = vec![("0".into(), 7, "Continuous")];
    for t in templates {
        let colour = match t.kind {
            crate::geometry::BodyKind::NoseRail => 5,
            _ => 1,
        };
        layers.push((layer_name(t), colour, "Continuous"));
    }
    layers.extend(
        reference
            .iter()
            .map(|t| (reference_layer_name(t), 8, DASHED)),
    );
    layers.push(("DATUM".into(), 8, "Continuous"));
    layers.push(("INFO".into(), 7, "Continuous"));

    let mut w = Writer {
        s: String::new(),
        next: 0x1F,
    };
    w.group(0, "SECTION");
    w.group(2, "CLASSES");
    w.group(0, "ENDSEC");
    w.group(0, "SECTION");
    w.group(2, "TABLES");
    w.table("VPORT", 1, |w, t| {
        w.record("VPORT", t, "AcDbViewportTableRecord", "*Active");
        w.group(10, "0.0");
        w.group(20, "0.0");
        w.group(11, "1.0");
        w.group(21, "1.0");
        w.group(12, format!("{:.3}", 0.5 * (ext_lo[0] + ext_hi[0])));
        w.group(22, format!("{:.3}", 0.5 * (ext_lo[1] + ext_hi[1])));
        w.group(40, format!("{:.3}", ext_hi[1] - ext_lo[1] + 20.0));
        w.group(
            41,
            format!("{:.3}", (ext_hi[0] - ext_lo[0]) / (ext_hi[1] - ext_lo[1])),
        );
    });
    w.table("LTYPE", LINETYPES.len(), |w, t| {
        for (name, what, dashes) in LINETYPES {
            w.record("LTYPE", t, "AcDbLinetypeTableRecord", name);
            w.group(3, what);
            w.group(72, 65);
            w.group(73, dashes.len());
            w.group(
                40,
                format!("{:.1}", dashes.iter().map(|d| d.abs()).sum::<f64>()),
            );
            for d in dashes {
                w.group(49, format!("{d:.1}"));
                w.group(74, 0);
            }
        }
    });
    w.table("LAYER", layers.len(), |w, t| {
        for (name, colour, linetype) in &layers {
            w.record("LAYER", t, "AcDbLayerTableRecord", name);
            w.group(62, colour);
            w.group(6, linetype);
        }
    });
    w.table("STYLE", 1, |w, t| {
        w.record("STYLE", t, "AcDbTextStyleTableRecord", "Standard");
        w.group(40, "0.0");
        w.group(41, "1.0");
        w.group(50, "0.0");
        w.group(71, 0);
        w.group(42, format!("{LABEL_HEIGHT:.1}"));
        w.group(3, "txt");
        w.group(4, "");
    });
    w.table("VIEW", 0, |_, _| {});
    w.table("UCS", 0, |_, _| {});
    w.table("APPID", 1, |w, t| {
        w.record("APPID", t, "AcDbRegAppTableRecord", "ACAD");
    });
    w.table("DIMSTYLE", 1, |w, t| {
        // A dimension style's handle has group code 105.
        let h = w.handle();
        w.group(0, "DIMSTYLE");
        w.group(105, h);
        w.group(330, t);
        w.group(100, "AcDbSymbolTableRecord");
        w.group(100, "AcDbDimStyleTableRecord");
        w.group(2, "Standard");
        w.group(70, 0);
    });
    let names: Vec<String> = ["*Model_Space".to_string(), "*Paper_Space".to_string()]
        .into_iter()
        .chain(xs.iter().map(|&x| block_name(x)))
        .collect();
    let mut records = Vec::new();
    w.table("BLOCK_RECORD", names.len(), |w, t| {
        for n in &names {
            let h = w.object("BLOCK_RECORD", t);
            w.group(100, "AcDbSymbolTableRecord");
            w.group(100, "AcDbBlockTableRecord");
            w.group(2, n);
            records.push(h);
        }
    });
    w.group(0, "ENDSEC");

    w.group(0, "SECTION");
    w.group(2, "BLOCKS");
    for (k, (name, record)) in names.iter().zip(&records).enumerate() {
        w.entity("BLOCK", record, "0", None);
        w.group(100, "AcDbBlockBegin");
        w.group(2, name);
        w.group(70, 0);
        w.point(10, [0.0, 0.0]);
        w.group(3, name);
        w.group(1, "");
        if let Some(&x) = k.checked_sub(2).and_then(|i| xs.get(i)) {
            section_block(&mut w, record, x, templates, reference, (y0, y1), (lo, hi));
            w.text(
                record,
                "INFO",
                [y0, title_z],
                INFO_HEIGHT,
                &format!("x = {} mm from TP", super::fmt_mm(x)),
            );
        }
        w.entity("ENDBLK", record, "0", None);
        w.group(100, "AcDbBlockEnd");
    }
    w.group(0, "ENDSEC");

    w.group(0, "SECTION");
    w.group(2, "ENTITIES");
    let model = records[0].clone();
    for (k, name) in names.iter().skip(2).enumerate() {
        w.entity("INSERT", &model, "0", None);
        w.group(100, "AcDbBlockReference");
        w.group(2, name);
        w.point(10, [pitch * k as f64, 0.0]);
    }
    title_block(&mut w, &model, title_at, width, &rows);
    w.group(0, "ENDSEC");

    w.group(0, "SECTION");
    w.group(2, "OBJECTS");
    let root = w.object("DICTIONARY", "0");
    w.group(100, "AcDbDictionary");
    w.group(281, 1);
    w.group(3, "ACAD_GROUP");
    let group = format!("{:X}", w.next + 1);
    w.group(350, &group);
    w.object("DICTIONARY", &root);
    w.group(100, "AcDbDictionary");
    w.group(281, 1);
    w.group(0, "ENDSEC");
    w.group(0, "EOF");

    let mut head = Writer {
        s: String::new(),
        next: 0,
    };
    head.group(0, "SECTION");
    head.group(2, "HEADER");
    head.group(9, "$ACADVER");
    head.group(1, "AC1015");
    head.group(9, "$HANDSEED");
    head.group(5, format!("{:X}", w.next + 1));
    head.group(9, "$INSUNITS");
    head.group(70, 4);
    head.group(9, "$MEASUREMENT");
    head.group(70, 1);
    head.group(9, "$LTSCALE");
    head.group(40, "1.0");
    head.group(9, "$INSBASE");
    head.point(10, [0.0, 0.0]);
    head.group(9, "$EXTMIN");
    head.point(10, ext_lo);
    head.group(9, "$EXTMAX");
    head.point(10, ext_hi);
    head.group(0, "ENDSEC");
    head.s + &w.s
}

/// The entities of the block of section `x` (owned by block record `owner`): the templates
/// there with their labels, the reference's, the datum lines across `y` (mm) and their
/// labels; `lo`, `hi` are the drawing's corners (mm).
fn section_block(
    w: &mut Writer,
    owner: &str,
    x: f64,
    templates: &[Template],
    reference: &[Template],
    (y0, y1): (f64, f64),
    (lo, hi): ([f64; 2], [f64; 2]),
) {
    for (k, t) in templates.iter().filter(|t| t.x == x).enumerate() {
        let layer = layer_name(t);
        w.polyline(owner, &layer, t, None);
        // The label above the rails, stacked, with a leader to the rail's top.
        let top = t
            .profile
            .points()
            .iter()
            .map(|p| [to_mm(p[0]), to_mm(p[1])])
            .fold(
                [0.0, f64::NEG_INFINITY],
                |a, p| if p[1] > a[1] { p } else { a },
            );
        let at = [top[0], hi[1] + 4.0 + 4.0 * k as f64];
        w.line(owner, &layer, top, [at[0], at[1] - 0.5]);
        w.text(owner, &layer, at, LABEL_HEIGHT, &t.label());
    }
    for t in reference.iter().filter(|t| t.x == x) {
        w.polyline(owner, &reference_layer_name(t), t, Some(DASHED));
    }
    for (z, what) in [(0.0, "rail top z = 0"), (-14.0, "gauge line z = -14")] {
        w.line(owner, "DATUM", [y0, z], [y1, z]);
        w.text(owner, "DATUM", [y0, z + 0.8], LABEL_HEIGHT, what);
    }
    w.line(owner, "DATUM", [0.0, lo[1] - 3.0], [0.0, hi[1] + 2.0]);
    w.text(
        owner,
        "DATUM",
        [0.8, lo[1] - 6.0],
        LABEL_HEIGHT,
        "running edge y = 0",
    );
}

/// What [`read_dxf`] found in a drawing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DxfDrawing {
    /// `$ACADVER` of the header.
    pub version: String,
    /// Names of the sections in order (`HEADER`, `CLASSES`, `TABLES`, `BLOCKS`, `ENTITIES`,
    /// `OBJECTS`).
    pub sections: Vec<String>,
    /// `$INSUNITS` of the header (4: mm), if given.
    pub insunits: Option<i64>,
    /// Line types of the `LTYPE` table.
    pub linetypes: Vec<String>,
    /// Layers of the `LAYER` table.
    pub layers: Vec<String>,
    /// Each layer's line type, as the `LAYER` table gives it.
    pub layer_linetypes: Vec<(String, String)>,
    /// Polylines (`POLYLINE` with its `VERTEX`es, or `LWPOLYLINE`), in blocks or entities:
    /// layer and vertices (X, Y) in drawing units.
    pub polylines: Vec<(String, Vec<[f64; 2]>)>,
    /// Block insertions: block name and insertion point (X, Y).
    pub inserts: Vec<(String, [f64; 2])>,
    /// Texts: layer and string.
    pub texts: Vec<(String, String)>,
}

/// Reads the group pairs of an ASCII DXF file: the sections, `$INSUNITS`, the line-type and
/// layer tables, the `POLYLINE`s with their vertices, the `LWPOLYLINE`s, the `INSERT`s and
/// the `TEXT`s. An error names the 1-based line and what is wrong:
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
    let mut table = String::new();
    let mut poly: Option<(String, Vec<[f64; 2]>)> = None;
    let mut light: Option<(String, Vec<[f64; 2]>)> = None;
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
                d.polylines.extend(light.take());
                match entity.as_str() {
                    "LWPOLYLINE" => light = Some((String::new(), Vec::new())),
                    "INSERT" => d.inserts.push((String::new(), [f64::NAN; 2])),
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
                    "ENDTAB" => table.clear(),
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
            2 if entity == "TABLE" => table = value.trim().to_string(),
            2 if entity == "LAYER" && table == "LAYER" => d.layers.push(value.trim().to_string()),
            2 if entity == "LTYPE" && table == "LTYPE" => {
                d.linetypes.push(value.trim().to_string())
            }
            2 if entity == "INSERT" => {
                if let Some(i) = d.inserts.last_mut() {
                    i.0 = value.trim().to_string();
                }
            }
            6 if entity == "LAYER" && table == "LAYER" => {
                if let Some(l) = d.layers.last() {
                    d.layer_linetypes
                        .push((l.clone(), value.trim().to_string()));
                }
            }
            70 if pending_var == "$INSUNITS" && entity == "SECTION" => {
                d.insunits = value.trim().parse().ok();
                pending_var.clear();
            }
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
                "LWPOLYLINE" => {
                    if let Some(p) = light.as_mut() {
                        p.0 = value.trim().to_string();
                    }
                }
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
            10 if entity == "LWPOLYLINE" => {
                let v = num()?;
                if let Some(p) = light.as_mut() {
                    p.1.push([v, f64::NAN]);
                }
            }
            20 if entity == "LWPOLYLINE" => {
                let v = num()?;
                if let Some(q) = light.as_mut().and_then(|p| p.1.last_mut()) {
                    q[1] = v;
                }
            }
            10 | 20 if entity == "INSERT" => {
                let v = num()?;
                if let Some(i) = d.inserts.last_mut() {
                    i.1[if code == 10 { 0 } else { 1 }] = v;
                }
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::reference_design;
    use crate::export::{reference_templates, templates, Header};

    fn header(session_file: Option<&str>) -> Header {
        Header {
            design: "frog".into(),
            crossing_type: "fixed common crossing 1:15".into(),
            parameters: "B-spline h 9 mm".into(),
            reference: Some("ref_1in15_semi_ellipse".into()),
            reference_parameters: Some("semi-ellipse a1 4 mm".into()),
            date: "2024-02-29".into(),
            source: "parametric design 'ref_1in15_bspline'".into(),
            session_file: session_file.map(str::to_string),
        }
    }

    /// The value of the group `code` after the header variable `var`.
    fn header_point(text: &str, var: &str) -> [f64; 2] {
        let lines: Vec<&str> = text.lines().map(str::trim).collect();
        let i = lines.iter().position(|l| *l == var).unwrap();
        [lines[i + 2].parse().unwrap(), lines[i + 4].parse().unwrap()]
    }

    #[test]
    fn the_title_block_names_the_provenance_below_the_sections_inside_the_extents() {
        let c = reference_design("ref_1in15_bspline")
            .unwrap()
            .crossing()
            .unwrap();
        let e = reference_design("ref_1in15_semi_ellipse")
            .unwrap()
            .crossing()
            .unwrap();
        let xs = [0.3, 0.45, 0.6];
        let t = templates(&c, &xs, true).unwrap();
        let r = reference_templates(&e, &xs, true);
        let text = dxf_text(&t, &r, &header(Some("sessions/frog.toml")));
        let d = read_dxf(&text).unwrap();
        let info: Vec<&str> = d
            .texts
            .iter()
            .filter(|(l, _)| l == "INFO")
            .map(|(_, s)| s.as_str())
            .collect();
        for row in [
            "frogbench grinding templates: frog",
            "design source: parametric design 'ref_1in15_bspline'",
            "session file: sessions/frog.toml",
            "reference design: ref_1in15_semi_ellipse (dashed)",
            "reference parameters: semi-ellipse a1 4 mm",
            "sections: x = 300, 450, 600 mm from TP, left to right",
            "scale: 1:1   units: mm",
            &format!("date: 2024-02-29   frogbench {VERSION}"),
        ] {
            assert!(info.contains(&row), "{row} not in {info:?}");
        }
        // Eleven rows, each with its frame line: 4 sides and 10 row lines on INFO in model
        // space, after the inserts.
        let entities = &text[text.find("ENTITIES").unwrap()..];
        assert_eq!(entities.matches("\n  8\nINFO\n").count(), 11 + 4 + 10);
        // The block lies below the sections (their lowest text is 6 mm under the rails)
        // and inside the drawing's extents.
        let lo = header_point(&text, "$EXTMIN");
        let hi = header_point(&text, "$EXTMAX");
        let rails_lo = t
            .iter()
            .chain(&r)
            .flat_map(|t| t.profile.points())
            .map(|p| p[1] * 1e3)
            .fold(-14.0, f64::min);
        assert!(
            (lo[1] - (rails_lo - 6.0 - TITLE_GAP - ROW_HEIGHT * 11.0)).abs() < 1e-6,
            "{lo:?}"
        );
        assert!(hi[0] > lo[0] + TITLE_MIN_WIDTH, "{lo:?} {hi:?}");
        // Without a session file the row says so rather than naming one.
        let none = dxf_text(&t, &r, &header(None));
        assert!(none.contains("session file: not named"));
    }
}
