//! A frame: a rectangle of the drawing (px) mapped to a data range, with its axes (grid lines
//! and labels at ticks, the axis labels, the border) and the one tick algorithm.

use super::colour::{FRAME, GRID};
use super::document::{escape, text};
use std::fmt::Write;

/// A "nice" tick step (1, 2 or 5 times a power of ten, data units): the smallest that divides
/// `span` (data units) into at most five intervals; 1 for an empty or non-finite span.
pub fn nice_step(span: f64) -> f64 {
    let raw = span.abs() / 5.0;
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= raw * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// The multiples of `step` in `range` (data units), both ends included up to rounding.
pub fn ticks(range: (f64, f64), step: f64) -> Vec<f64> {
    if !(step > 0.0 && range.0.is_finite() && range.1.is_finite()) {
        return Vec::new();
    }
    let first = crate::num::clamp_i64((range.0 / step - 1e-9).ceil());
    let last = crate::num::clamp_i64((range.1 / step + 1e-9).floor());
    // An axis has a handful of ticks; a step far too small for its range gives none.
    if last.saturating_sub(first) > 10_000 {
        return Vec::new();
    }
    (first..=last).map(|k| k as f64 * step).collect()
}

/// The label of tick `v` on an axis with ticks `step` apart: as many decimals as the step
/// needs, no "-0".
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = crate::num::clamp_index(-(step.log10() + 1e-9).floor(), 17);
    format!("{:.decimals$}", (v / step).round() * step + 0.0)
}

/// How an axis is drawn: its label and its tick step (data units; `None`: no ticks).
#[derive(Debug, Clone, Copy)]
pub struct Axis<'a> {
    /// The axis label (empty: none).
    pub label: &'a str,
    /// Spacing of the ticks, data units.
    pub step: Option<f64>,
}

impl<'a> Axis<'a> {
    /// An axis labelled `label` with ticks `step` (data units) apart.
    pub fn step(label: &'a str, step: f64) -> Self {
        Self {
            label,
            step: Some(step),
        }
    }

    /// An axis labelled `label` with [`nice_step`] ticks over `range` (data units).
    pub fn nice(label: &'a str, range: (f64, f64)) -> Self {
        Self::step(label, nice_step(range.1 - range.0))
    }

    /// An axis labelled `label` without ticks (the caller labels positions itself).
    pub fn bare(label: &'a str) -> Self {
        Self { label, step: None }
    }
}

/// A rectangle of the drawing (px) mapped to a data range (data units, y up).
#[derive(Debug, Clone)]
pub struct Frame {
    /// Left edge, px.
    pub left: f64,
    /// Top edge, px.
    pub top: f64,
    /// Width, px.
    pub width: f64,
    /// Height, px.
    pub height: f64,
    /// Data range shown across, data units.
    pub x: (f64, f64),
    /// Data range shown up, data units.
    pub y: (f64, f64),
    /// Id of the clip path of the frame (unique in its document), or `None`: lines not clipped.
    pub clip: Option<usize>,
    /// Top-left corner of the legend as fractions of the frame's width and height.
    pub legend_at: (f64, f64),
}

/// `r` widened by 0.5 on both sides if it is empty (data units).
fn padded(r: (f64, f64)) -> (f64, f64) {
    if r.1 - r.0 > 1e-12 {
        r
    } else {
        (r.0 - 0.5, r.1 + 0.5)
    }
}

impl Frame {
    /// The frame at `(left, top)` px of `size` (width, height) px showing the data ranges `x`
    /// and `y`; unclipped, legend in the top-left corner.
    pub fn new(left: f64, top: f64, size: (f64, f64), x: (f64, f64), y: (f64, f64)) -> Self {
        Self {
            left,
            top,
            width: size.0,
            height: size.1,
            x,
            y,
            clip: None,
            legend_at: (0.0, 0.0),
        }
    }

    /// The plot area of a `w` x `h` px document with a title (70 px left, 40 px top, 20 px right
    /// and 50 px bottom margins), for the data ranges `x` and `y` (padded if empty).
    pub fn chart(w: f64, h: f64, x: (f64, f64), y: (f64, f64)) -> Self {
        Self::new(70.0, 40.0, (w - 90.0, h - 90.0), padded(x), padded(y))
    }

    /// The frame with its lines clipped to it by the clip path `id` (unique in the document).
    pub fn clipped(mut self, id: usize) -> Self {
        self.clip = Some(id);
        self
    }

    /// The frame with its legend at `(fx, fy)`, fractions of its width and height.
    pub fn with_legend_at(mut self, fx: f64, fy: f64) -> Self {
        self.legend_at = (fx, fy);
        self
    }

    /// Data `(x, y)` (data units) to px.
    pub fn px(&self, x: f64, y: f64) -> (f64, f64) {
        (
            self.left + (x - self.x.0) / (self.x.1 - self.x.0) * self.width,
            self.top + (self.y.1 - y) / (self.y.1 - self.y.0) * self.height,
        )
    }

    /// Grid lines and labels at the ticks of `x` and `y`, the border, the axis labels (x below,
    /// y rotated on the left); defines the clip path of the frame if it has one.
    pub fn axes(&self, out: &mut String, x: Axis, y: Axis) {
        let (l, t, w, h) = (self.left, self.top, self.width, self.height);
        if let Some(id) = self.clip {
            let _ = write!(
                out,
                r#"<clipPath id="c{id}"><rect x="{l:.1}" y="{t:.1}" width="{w:.1}" height="{h:.1}"/></clipPath>"#
            );
        }
        if let Some(step) = x.step {
            for v in ticks(self.x, step) {
                let (px, _) = self.px(v, 0.0);
                let _ = write!(
                    out,
                    r#"<line x1="{px:.1}" y1="{t:.1}" x2="{px:.1}" y2="{:.1}" stroke="{GRID}"/>"#,
                    t + h
                );
                text(out, px, t + h + 14.0, &tick_label(v, step), 11.0, "middle");
            }
        }
        if let Some(step) = y.step {
            for v in ticks(self.y, step) {
                let (_, py) = self.px(0.0, v);
                let _ = write!(
                    out,
                    r#"<line x1="{l:.1}" y1="{py:.1}" x2="{:.1}" y2="{py:.1}" stroke="{GRID}"/>"#,
                    l + w
                );
                text(out, l - 5.0, py + 4.0, &tick_label(v, step), 11.0, "end");
            }
        }
        let _ = write!(
            out,
            r#"<rect x="{l:.1}" y="{t:.1}" width="{w:.1}" height="{h:.1}" fill="none" stroke="{FRAME}"/>"#
        );
        if !x.label.is_empty() {
            text(out, l + 0.5 * w, t + h + 30.0, x.label, 12.0, "middle");
        }
        if !y.label.is_empty() {
            let (cx, cy) = (l - 52.0, t + 0.5 * h);
            let _ = write!(
                out,
                r#"<text x="{cx:.1}" y="{cy:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {cx:.1} {cy:.1})">{}</text>"#,
                escape(y.label)
            );
        }
        out.push('\n');
    }
}
