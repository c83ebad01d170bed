//! What is drawn into a frame: polylines, markers, bars, legend entries and notes.

use super::axes::Frame;
use super::document::text;
use std::fmt::Write;

/// The look of a line: colour, width (px) and `stroke-dasharray` (px; empty: solid).
#[derive(Debug, Clone, Copy)]
pub struct Stroke<'a> {
    /// SVG colour.
    pub colour: &'a str,
    /// Width, px.
    pub width: f64,
    /// Dash pattern, px ("" solid, "6 3" dashed, "1 3" dotted).
    pub dash: &'a str,
}

impl<'a> Stroke<'a> {
    /// Dashes of a dashed line, px.
    pub const DASHED: &'static str = "6 3";
    /// Dashes of a dotted line, px.
    pub const DOTTED: &'static str = "1 3";

    /// A line of `colour`, `width` px wide, with the dash pattern `dash` (px).
    pub fn new(colour: &'a str, width: f64, dash: &'a str) -> Self {
        Self {
            colour,
            width,
            dash,
        }
    }

    /// The data-line look of the charts: 2 px, solid or [`Stroke::DASHED`].
    pub fn data(colour: &'a str, dashed: bool) -> Self {
        Self::new(colour, 2.0, if dashed { Self::DASHED } else { "" })
    }

    /// The stroke attributes.
    fn attrs(&self) -> String {
        let mut s = format!(r#"stroke="{}" stroke-width="{}""#, self.colour, self.width);
        if !self.dash.is_empty() {
            let _ = write!(s, r#" stroke-dasharray="{}""#, self.dash);
        }
        s
    }
}

/// The shape of a marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// A circle.
    Circle,
    /// A square.
    Square,
}

/// A marker: its shape, size (radius or half side, px), fill and outline colour (empty: none).
#[derive(Debug, Clone, Copy)]
pub struct Marker<'a> {
    /// Shape.
    pub shape: Shape,
    /// Radius of the circle or half side of the square, px.
    pub size: f64,
    /// Fill colour.
    pub fill: &'a str,
    /// Outline colour ("": no outline).
    pub stroke: &'a str,
}

impl<'a> Marker<'a> {
    /// A filled dot of `colour`, radius 3.5 px, the markers of the charts' lines.
    pub fn dot(colour: &'a str) -> Self {
        Self {
            shape: Shape::Circle,
            size: 3.5,
            fill: colour,
            stroke: "",
        }
    }
}

/// Appends the marker `m` centred at `(x, y)` px (nothing if not finite).
pub fn marker(out: &mut String, x: f64, y: f64, m: &Marker) {
    if !(x.is_finite() && y.is_finite()) {
        return;
    }
    let (r, fill) = (m.size, m.fill);
    let _ = match m.shape {
        Shape::Circle => write!(
            out,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r}" fill="{fill}""#
        ),
        Shape::Square => write!(
            out,
            r#"<rect x="{:.1}" y="{:.1}" width="{}" height="{}" fill="{fill}""#,
            x - r,
            y - r,
            2.0 * r,
            2.0 * r
        ),
    };
    if !m.stroke.is_empty() {
        let _ = write!(out, r#" stroke="{}""#, m.stroke);
    }
    out.push_str("/>");
}

/// Appends a legend entry at `(x, y)` px (the left end of its line sample; the text's baseline
/// is 4 px lower): a white backing, a line sample in `stroke` and `label`, 11 px.
pub fn legend_entry(out: &mut String, x: f64, y: f64, label: &str, stroke: &Stroke) {
    let w = 31.0 + 6.2 * label.chars().count() as f64;
    let _ = write!(
        out,
        r#"<g><rect x="{:.1}" y="{:.1}" width="{w:.1}" height="16" fill="white" fill-opacity="0.85"/><line x1="{x:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="{}" stroke-width="2" stroke-dasharray="{}"/>"#,
        x - 3.0,
        y - 8.0,
        x + 20.0,
        stroke.colour,
        stroke.dash
    );
    text(out, x + 25.0, y + 4.0, label, 11.0, "start");
    out.push_str("</g>\n");
}

impl Frame {
    /// A polyline through `pts` (data units) in `stroke`, clipped to the frame if it has a clip
    /// path; nothing for fewer than two points.
    pub fn line(&self, out: &mut String, pts: &[[f64; 2]], stroke: &Stroke) {
        if pts.len() < 2 {
            return;
        }
        out.push_str("<polyline");
        if let Some(id) = self.clip {
            let _ = write!(out, r#" clip-path="url(#c{id})""#);
        }
        let _ = write!(
            out,
            r#" fill="none" {} stroke-linejoin="round" points=""#,
            stroke.attrs()
        );
        for p in pts {
            let (x, y) = self.px(p[0], p[1]);
            let _ = write!(out, "{x:.2},{y:.2} ");
        }
        out.push_str("\"/>\n");
    }

    /// A filled polygon through `pts` (data units) in `fill` with `opacity` (0-1), no outline,
    /// clipped to the frame if it has a clip path; nothing for fewer than three points.
    pub fn area(&self, out: &mut String, pts: &[[f64; 2]], fill: &str, opacity: f64) {
        if pts.len() < 3 {
            return;
        }
        out.push_str("<polygon");
        if let Some(id) = self.clip {
            let _ = write!(out, r#" clip-path="url(#c{id})""#);
        }
        let _ = write!(
            out,
            r#" fill="{fill}" fill-opacity="{opacity:.2}" stroke="none" points=""#
        );
        for p in pts {
            let (x, y) = self.px(p[0], p[1]);
            let _ = write!(out, "{x:.2},{y:.2} ");
        }
        out.push_str("\"/>\n");
    }

    /// The marker `m` at every point of `pts` (data units; not clipped).
    pub fn markers(&self, out: &mut String, pts: &[[f64; 2]], m: &Marker) {
        for p in pts {
            let (x, y) = self.px(p[0], p[1]);
            marker(out, x, y, m);
        }
    }

    /// A bar of `colour` from 0 to `y`, centred at `x` and `w` wide (data units).
    pub fn bar(&self, out: &mut String, x: f64, w: f64, y: f64, colour: &str) {
        let (a, top) = self.px(x - w / 2.0, y.max(0.0));
        let (b, bottom) = self.px(x + w / 2.0, y.min(0.0));
        let _ = write!(
            out,
            r#"<rect x="{a:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="{colour}"/>"#,
            b - a,
            bottom - top
        );
    }

    /// Legend entry number `row` (0 on top, 16 px apart) at the frame's legend corner.
    pub fn legend(&self, out: &mut String, row: usize, label: &str, stroke: &Stroke) {
        let x = self.left + self.legend_at.0 * self.width + 10.0;
        let y = self.top + self.legend_at.1 * self.height + 16.0 + 16.0 * row as f64;
        legend_entry(out, x, y, label, stroke);
    }

    /// `s` below the frame at data `x` (data units), in text row `row` (0 first, 15 px apart),
    /// 11 px: the category labels of the charts.
    pub fn below(&self, out: &mut String, x: f64, s: &str, row: usize) {
        let (px, _) = self.px(x, self.y.0);
        let y = self.top + self.height + 16.0 + 15.0 * row as f64;
        text(out, px, y, s, 11.0, "middle");
    }
}
