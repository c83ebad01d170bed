//! A small SVG writer for data plots (plain string building, like `geometry::plot`, which is
//! specialised to crossing drawings): a frame with a linear y axis, tick labels, lines, bars and
//! text.

use std::fmt::Write;

/// Okabe-Ito colours (colour-blind safe).
pub(crate) const COLOURS: [&str; 6] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9",
];

/// A plot area mapping data (x in [x0, x1], y in [y0, y1]) to pixels.
pub(crate) struct Chart {
    pub out: String,
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: (f64, f64),
    y: (f64, f64),
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A "nice" tick step for a range.
fn tick_step(span: f64) -> f64 {
    let raw = span / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p)
}

impl Chart {
    /// A `w` x `h` pixel drawing with a title, y label and the data ranges (padded if empty).
    pub fn new(w: f64, h: f64, title: &str, ylabel: &str, x: (f64, f64), y: (f64, f64)) -> Self {
        let y = if y.1 - y.0 > 1e-12 {
            y
        } else {
            (y.0 - 0.5, y.1 + 0.5)
        };
        let mut out = String::new();
        let _ = write!(
            out,
            r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif"><rect width="{w}" height="{h}" fill="white"/>"##
        );
        let c = Self {
            out,
            left: 70.0,
            top: 40.0,
            width: w - 90.0,
            height: h - 90.0,
            x,
            y,
        };
        let mut c = c;
        c.text(w / 2.0, 22.0, title, 15.0, "middle");
        let (lx, ly) = (18.0, c.top + c.height / 2.0);
        let _ = write!(
            c.out,
            r#"<text x="{lx}" y="{ly}" font-size="12" text-anchor="middle" transform="rotate(-90 {lx} {ly})">{}</text>"#,
            esc(ylabel)
        );
        let step = tick_step(c.y.1 - c.y.0);
        let mut v = (c.y.0 / step).ceil() * step;
        while v <= c.y.1 + 1e-9 * step {
            let (_, py) = c.px(c.x.0, v);
            let _ = write!(
                c.out,
                r##"<line x1="{:.1}" y1="{py:.1}" x2="{:.1}" y2="{py:.1}" stroke="#ddd"/>"##,
                c.left,
                c.left + c.width
            );
            // As many decimals as the step needs; `+ 0.0` turns -0 into 0.
            let decimals = (-step.log10().floor()).max(0.0) as usize;
            let label = format!("{:.decimals$}", (v / step).round() * step + 0.0);
            c.text(c.left - 6.0, py + 4.0, &label, 11.0, "end");
            v += step;
        }
        let _ = write!(
            c.out,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#333"/>"##,
            c.left, c.top, c.width, c.height
        );
        c
    }

    /// Data to pixels.
    pub fn px(&self, x: f64, y: f64) -> (f64, f64) {
        (
            self.left + (x - self.x.0) / (self.x.1 - self.x.0) * self.width,
            self.top + (self.y.1 - y) / (self.y.1 - self.y.0) * self.height,
        )
    }

    /// Text at pixel position.
    pub fn text(&mut self, x: f64, y: f64, s: &str, size: f64, anchor: &str) {
        let _ = write!(
            self.out,
            r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}">{}</text>"#,
            esc(s)
        );
    }

    /// Text under the frame at data x.
    pub fn xlabel(&mut self, x: f64, s: &str, row: usize) {
        let (px, _) = self.px(x, self.y.0);
        let y = self.top + self.height + 16.0 + 15.0 * row as f64;
        self.text(px, y, s, 11.0, "middle");
    }

    /// A polyline through data points, with markers.
    pub fn line(&mut self, pts: &[(f64, f64)], colour: &str, dashed: bool, markers: bool) {
        let p: Vec<String> = pts
            .iter()
            .map(|(x, y)| {
                let (a, b) = self.px(*x, *y);
                format!("{a:.1},{b:.1}")
            })
            .collect();
        let dash = if dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let _ = write!(
            self.out,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>"#,
            p.join(" ")
        );
        if markers {
            for (x, y) in pts {
                let (a, b) = self.px(*x, *y);
                let _ = write!(
                    self.out,
                    r#"<circle cx="{a:.1}" cy="{b:.1}" r="3.5" fill="{colour}"/>"#
                );
            }
        }
    }

    /// A bar from y = 0 to `y` centred at data x with data width `w`.
    pub fn bar(&mut self, x: f64, w: f64, y: f64, colour: &str) {
        let (a, top) = self.px(x - w / 2.0, y.max(0.0));
        let (b, bottom) = self.px(x + w / 2.0, y.min(0.0));
        let _ = write!(
            self.out,
            r#"<rect x="{a:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="{colour}"/>"#,
            b - a,
            bottom - top
        );
    }

    /// Closes the drawing.
    pub fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }
}
