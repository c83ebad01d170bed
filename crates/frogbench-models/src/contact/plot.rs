//! The lateral pressure profile of contact patches as an SVG line chart: the largest pressure
//! across the rolling direction at each lateral position, one curve per model or solver, for
//! comparisons such as docs/plots/contact_nose_x450.svg. Returns the SVG text; writing it is
//! the caller's business.

use super::model::NormalPatch;
use crate::plot::{colour, document, Axis, Frame, Stroke};
use crate::units::{to_mm, to_mpa};

/// The pressure along the lateral line through the patch, `(s_mm, p_mpa)` from the deepest
/// point, sampled at `n` points across the lateral extent (plus zero at both ends).
pub fn lateral_profile(p: &NormalPatch, n: usize) -> Vec<[f64; 2]> {
    let (lo, hi) = (p.centre - p.b, p.centre + p.b);
    let mut v = vec![[to_mm(lo), 0.0]];
    for k in 0..n {
        let s = lo + (k as f64 + 0.5) / n as f64 * (hi - lo);
        v.push([to_mm(s), to_mpa(p.pressure(0.0, s))]);
    }
    v.push([to_mm(hi), 0.0]);
    v
}

/// A chart of lateral pressure profiles `curves` (`(label, points (mm, MPa))`), the first
/// solid, the others dashed, with the lateral axis labelled `x_label`.
pub fn lateral_pressure_svg(
    title: &str,
    x_label: &str,
    curves: &[(&str, Vec<[f64; 2]>)],
) -> String {
    let pts = curves.iter().flat_map(|(_, c)| c.iter());
    let (mut x0, mut x1, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for p in pts {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    if x0.is_nan() || x1.is_nan() || x0 >= x1 {
        (x0, x1) = (-1.0, 1.0);
    }
    let pad = 0.05 * (x1 - x0);
    let (w, h) = (760.0, 420.0);
    let f = Frame::new(
        80.0,
        40.0,
        (w - 110.0, h - 100.0),
        (x0 - pad, x1 + pad),
        (0.0, 1.1 * y1.max(1.0)),
    )
    .with_legend_at(0.62, 0.0);
    let mut body = String::new();
    f.axes(
        &mut body,
        Axis::nice(x_label, (x0 - pad, x1 + pad)),
        Axis::nice("pressure [MPa]", (0.0, 1.1 * y1.max(1.0))),
    );
    for (i, (label, c)) in curves.iter().enumerate() {
        let stroke = Stroke::new(colour(i), 1.6, if i == 0 { "" } else { Stroke::DASHED });
        f.line(&mut body, c, &stroke);
        f.legend(&mut body, i, label, &stroke);
    }
    document(w, h, title, &body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{Curvatures, HertzShape};

    #[test]
    fn a_hertz_profile_is_the_semi_ellipse_and_the_chart_is_well_formed() {
        let shape = HertzShape::new(Curvatures { a: 1.087, b: 20.0 }, 1.15e11).unwrap();
        let p = NormalPatch::hertz(&shape, 1e-4).unwrap();
        let v = lateral_profile(&p, 40);
        let peak = v.iter().fold(0.0f64, |m, q| m.max(q[1]));
        // Midpoints of 40 cells: the largest sits 1/80 of the width from the centre.
        assert!(
            (peak - p.p_max * 1e-6).abs() < 1e-3 * p.p_max * 1e-6,
            "{peak}"
        );
        let svg = lateral_pressure_svg("t", "s [mm]", &[("Hertz", v)]);
        crate::plot::well_formed(&svg).unwrap();
    }
}
