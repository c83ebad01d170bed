//! SVG plots of a crossing (plain string building, no dependency): cross-sections with the
//! wing rail in track coordinates, nose half-sections as in the thesis' Figure 5.12, and the
//! height profile with the wing top and VDBWN as in Figures 5.2 and 5.11. Axes in mm.
//!
//! The functions return the SVG text; writing it is the caller's business.

use super::{Crossing, CrossingGeometry, GAUGE_LINE_DEPTH};
use crate::plot::colour::DATUM;
use crate::plot::{colour, document, text, Axis, Frame, Stroke, COLOURS};
use crate::units::to_mm;

/// Points in m to points in mm.
fn mm(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    pts.iter().map(|p| [to_mm(p[0]), to_mm(p[1])]).collect()
}

/// The dash pattern of crossing number `k` of a plot: the first solid, the others dashed.
fn dash(k: usize) -> &'static str {
    if k == 0 {
        ""
    } else {
        Stroke::DASHED
    }
}

/// The line of crossing number `k` of a plot: 1.6 px in its colour, dashed after the first.
fn series_stroke(k: usize) -> Stroke<'static> {
    Stroke::new(colour(k), 1.6, dash(k))
}

/// Cross-sections of one or more crossings at the positions `xs` (m from TP), one panel per
/// position, in track coordinates (mm; equal scales): nose and wing rail of each crossing,
/// the first solid, the others dashed. `series` are `(label, crossing)`.
pub fn sections_svg(title: &str, series: &[(&str, &Crossing)], xs: &[f64]) -> String {
    let (yr, zr) = ((-15.0, 125.0), (-32.0, 4.0));
    let width = 980.0;
    let fw = width - 90.0;
    let fh = fw * (zr.1 - zr.0) / (yr.1 - yr.0);
    let gauge = Stroke::new(DATUM, 1.0, "2 3");
    let mut body = String::new();
    for (i, &x) in xs.iter().enumerate() {
        let f = Frame::new(70.0, 40.0 + i as f64 * (fh + 55.0), (fw, fh), yr, zr).clipped(i);
        f.axes(
            &mut body,
            Axis::step("y [mm]", 10.0),
            Axis::step("z [mm]", 5.0),
        );
        text(
            &mut body,
            f.left + f.width - 8.0,
            f.top + 16.0,
            &format!("x = {:.0} mm from TP", to_mm(x)),
            12.0,
            "end",
        );
        let gz = to_mm(-GAUGE_LINE_DEPTH);
        f.line(&mut body, &[[yr.0, gz], [yr.1, gz]], &gauge);
        for (k, (label, c)) in series.iter().enumerate() {
            for b in c.bodies_at(x) {
                f.line(&mut body, &mm(b.profile.points()), &series_stroke(k));
            }
            if i == 0 {
                f.legend(&mut body, k, label, &series_stroke(k));
            }
        }
        if i == 0 {
            f.legend(
                &mut body,
                series.len(),
                "gauge line (14 mm below top)",
                &gauge,
            );
        }
    }
    let height = 40.0 + xs.len() as f64 * (fh + 55.0) + 10.0;
    document(width, height, title, &body)
}

/// Nose half-sections against the distance from the nose centre line (mm) with the height
/// above the gauge line (mm), as in the thesis' Figure 5.12, at the positions `xs` (m).
pub fn half_sections_svg(title: &str, series: &[(&str, &Crossing)], xs: &[f64]) -> String {
    let f = Frame::new(70.0, 40.0, (700.0, 300.0), (0.0, 36.0), (0.0, 15.0))
        .clipped(0)
        .with_legend_at(0.62, 0.0);
    let mut body = String::new();
    f.axes(
        &mut body,
        Axis::step("distance from nose rail centre [mm]", 5.0),
        Axis::step("height above gauge line [mm]", 2.0),
    );
    for (k, (label, c)) in series.iter().enumerate() {
        for &x in xs {
            if let Some(h) = c.nose_half_section(x) {
                f.line(&mut body, &mm(&h), &series_stroke(k));
                let (px, py) = f.px(1.0, to_mm(h[0][1]));
                if k == 0 {
                    let label = format!("{:.0}", to_mm(x));
                    text(&mut body, px, py - 4.0, &label, 10.0, "start");
                }
            }
        }
        f.legend(&mut body, k, label, &series_stroke(k));
    }
    document(860.0, 400.0, title, &body)
}

/// Nose top and wing top (mm above the gauge line, as in the thesis' Figures 5.2 and 5.11)
/// and VDBWN (mm) along the crossing, for each of `series`, with the control sections of the
/// first marked.
pub fn height_svg(title: &str, series: &[(&str, &Crossing)], x_range: (f64, f64)) -> String {
    let xr = (to_mm(x_range.0), to_mm(x_range.1));
    let f = Frame::new(70.0, 40.0, (820.0, 420.0), xr, (-16.0, 30.0))
        .clipped(0)
        .with_legend_at(0.48, 0.6);
    let mut body = String::new();
    f.axes(
        &mut body,
        Axis::step("distance from TP [mm]", 100.0),
        Axis::step("height above gauge line / VDBWN [mm]", 2.0),
    );
    if let Some((_, c)) = series.first() {
        let names = ["I", "II", "III", "V", "IV"];
        let section = Stroke::new(DATUM, 0.8, Stroke::DOTTED);
        let mut marks: Vec<(f64, &str)> =
            c.design().x_sections.iter().copied().zip(names).collect();
        for &(xs, _) in &marks {
            f.line(
                &mut body,
                &[[to_mm(xs), f.y.0], [to_mm(xs), f.y.1]],
                &section,
            );
        }
        marks.push((c.x_knuckle(), "knuckle"));
        for (xs, name) in marks {
            let (px, py) = f.px(to_mm(xs), f.y.1);
            text(&mut body, px + 3.0, py + 12.0, name, 11.0, "start");
        }
    }
    let n = 600;
    let mut row = 0;
    for (k, (label, c)) in series.iter().enumerate() {
        let mut xs: Vec<f64> = (0..=n)
            .map(|i| x_range.0 + (x_range.1 - x_range.0) * i as f64 / n as f64)
            .collect();
        xs.extend_from_slice(&c.design().x_sections);
        xs.extend_from_slice(&[c.x_knuckle(), c.x_end() + 1e-9]);
        xs.sort_by(f64::total_cmp);
        let g = GAUGE_LINE_DEPTH;
        let curve = |q: &dyn Fn(f64) -> Option<f64>| -> Vec<[f64; 2]> {
            xs.iter()
                .filter_map(|&x| Some([to_mm(x), to_mm(q(x)?)]))
                .collect()
        };
        let nose = curve(&|x| Some(c.nose_top(x)? + g));
        let wing = curve(&|x| Some(c.wing_top(x)? + g));
        let vdbwn = curve(&|x| c.vdbwn(x));
        for (pts, what, colour) in [
            (nose, "nose top", COLOURS[0]),
            (wing, "wing top", COLOURS[1]),
            (vdbwn, "VDBWN", COLOURS[2]),
        ] {
            let stroke = Stroke::new(colour, 1.6, dash(k));
            f.line(&mut body, &pts, &stroke);
            f.legend(&mut body, row, &format!("{what}: {label}"), &stroke);
            row += 1;
        }
    }
    document(960.0, 520.0, title, &body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::reference_design;

    fn refs() -> (Crossing, Crossing) {
        let b = Crossing::new(&reference_design("ref_1in15_bspline").unwrap()).unwrap();
        let e = Crossing::new(&reference_design("ref_1in15_semi_ellipse").unwrap()).unwrap();
        (b, e)
    }

    #[test]
    fn plots_are_svg_documents() {
        let (b, e) = refs();
        let s = sections_svg("t", &[("B-spline", &b), ("ellipse", &e)], &[0.15, 0.3]);
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert!(s.matches("<polyline").count() >= 8);
        crate::plot::well_formed(&s).unwrap();
        let s = height_svg("t & <x>", &[("B-spline", &b)], (-0.2, 1.2));
        assert!(s.contains("t &amp; &lt;x&gt;"));
        assert!(s.contains("VDBWN"));
        let s = half_sections_svg("t", &[("ref", &b)], &[0.3, 0.6, 0.9]);
        assert_eq!(s.matches("<polyline").count(), 3);
        crate::plot::well_formed(&s).unwrap();
    }
}
