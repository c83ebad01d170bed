//! The spread of the objective per design (`spread.svg`): a whisker from the smallest to the
//! largest value over the design's ok runs, a box of mean +- one standard deviation, the mean
//! as a dot, and the reference level 1 dashed (objectives are normalised by the reference).

use super::collect::DesignSummary;
use crate::plot::{colour, document, Axis, Frame, Marker, Stroke};

/// The SVG document of the spread of `designs`, titled by `title`.
pub fn spread_svg(title: &str, designs: &[DesignSummary]) -> String {
    let k = designs.len().max(1) as f64;
    let (mut lo, mut hi) = (1.0f64, 1.0f64);
    for d in designs {
        if let Some((a, b)) = d.objective.range {
            lo = lo.min(a);
            hi = hi.max(b);
        }
        if let Some(s) = d.objective.spread {
            lo = lo.min(s.mean - s.std_dev);
            hi = hi.max(s.mean + s.std_dev);
        }
    }
    let pad = 0.05 * (hi - lo).max(1e-3);
    let (w, h) = (160.0 + 70.0 * k, 380.0);
    let f = Frame::chart(w, h, (0.0, k), (lo - pad, hi + pad));
    let mut body = String::new();
    f.axes(
        &mut body,
        Axis::bare(""),
        Axis::nice("Objective (reference = 1)", f.y),
    );
    f.line(
        &mut body,
        &[[0.0, 1.0], [k, 1.0]],
        &Stroke::new(crate::plot::colour::DATUM, 1.0, Stroke::DASHED),
    );
    for (i, d) in designs.iter().enumerate() {
        let x = i as f64 + 0.5;
        let c = colour(i);
        if let Some((a, b)) = d.objective.range {
            f.line(&mut body, &[[x, a], [x, b]], &Stroke::new(c, 1.5, ""));
            for y in [a, b] {
                f.line(
                    &mut body,
                    &[[x - 0.15, y], [x + 0.15, y]],
                    &Stroke::new(c, 1.5, ""),
                );
            }
        }
        if let Some(s) = d.objective.spread {
            let (y0, y1) = (s.mean - s.std_dev, s.mean + s.std_dev);
            let corners = [
                [x - 0.25, y0],
                [x + 0.25, y0],
                [x + 0.25, y1],
                [x - 0.25, y1],
            ];
            if s.std_dev > 0.0 {
                f.area(&mut body, &corners, c, 0.35);
            }
            f.markers(&mut body, &[[x, s.mean]], &Marker::dot(c));
        }
        f.below(&mut body, x, &d.label, i % 2);
    }
    document(w, h, title, &body)
}
