//! SVG plots of a crossing (plain string building, no dependency): cross-sections with the
//! wing rail in track coordinates, nose half-sections as in the thesis' Figure 5.12, and the
//! height profile with the wing top and VDBWN as in Figures 5.2 and 5.11. Axes in mm.
//!
//! The functions return the SVG text; writing it is the caller's business.

use super::{Crossing, CrossingGeometry, GAUGE_LINE_DEPTH};
use std::fmt::Write;

/// Line colours of successive series (colour-blind safe: Okabe-Ito).
pub(crate) const COLOURS: [&str; 6] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9",
];

/// A rectangle of the drawing mapped to a data range (mm).
pub(crate) struct Frame {
    pub(crate) left: f64,
    pub(crate) top: f64,
    pub(crate) width: f64,
    pub(crate) height: f64,
    pub(crate) x: (f64, f64),
    pub(crate) y: (f64, f64),
    pub(crate) id: usize,
    /// Top-left corner of the legend as fractions of the frame's width and height.
    pub(crate) legend_at: (f64, f64),
}

impl Frame {
    pub(crate) fn px(&self, x: f64, y: f64) -> (f64, f64) {
        (
            self.left + (x - self.x.0) / (self.x.1 - self.x.0) * self.width,
            self.top + (self.y.1 - y) / (self.y.1 - self.y.0) * self.height,
        )
    }

    /// Frame, grid, tick labels and axis labels; defines the clip path of the frame.
    pub(crate) fn axes(
        &self,
        out: &mut String,
        xlabel: &str,
        ylabel: &str,
        xstep: f64,
        ystep: f64,
    ) {
        let _ = write!(
            out,
            r#"<clipPath id="c{}"><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}"/></clipPath>"#,
            self.id, self.left, self.top, self.width, self.height
        );
        let mut v = (self.x.0 / xstep).ceil() * xstep;
        while v <= self.x.1 + 1e-9 {
            let (px, _) = self.px(v, 0.0);
            let _ = write!(
                out,
                r##"<line x1="{px:.1}" y1="{:.1}" x2="{px:.1}" y2="{:.1}" stroke="#ddd"/>"##,
                self.top,
                self.top + self.height
            );
            text(
                out,
                px,
                self.top + self.height + 14.0,
                &fmt_tick(v),
                11.0,
                "middle",
            );
            v += xstep;
        }
        let mut v = (self.y.0 / ystep).ceil() * ystep;
        while v <= self.y.1 + 1e-9 {
            let (_, py) = self.px(0.0, v);
            let _ = write!(
                out,
                r##"<line x1="{:.1}" y1="{py:.1}" x2="{:.1}" y2="{py:.1}" stroke="#ddd"/>"##,
                self.left,
                self.left + self.width
            );
            text(out, self.left - 5.0, py + 4.0, &fmt_tick(v), 11.0, "end");
            v += ystep;
        }
        let _ = write!(
            out,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#333"/>"##,
            self.left, self.top, self.width, self.height
        );
        text(
            out,
            self.left + 0.5 * self.width,
            self.top + self.height + 30.0,
            xlabel,
            12.0,
            "middle",
        );
        let (cx, cy) = (self.left - 38.0, self.top + 0.5 * self.height);
        let _ = write!(
            out,
            r#"<text x="{cx:.1}" y="{cy:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {cx:.1} {cy:.1})">{}</text>"#,
            escape(ylabel)
        );
    }

    /// A polyline through data points (mm), clipped to the frame.
    pub(crate) fn line(
        &self,
        out: &mut String,
        pts: &[[f64; 2]],
        colour: &str,
        width: f64,
        dash: &str,
    ) {
        if pts.len() < 2 {
            return;
        }
        let _ = write!(
            out,
            r#"<polyline clip-path="url(#c{})" fill="none" stroke="{colour}" stroke-width="{width}" stroke-linejoin="round""#,
            self.id
        );
        if !dash.is_empty() {
            let _ = write!(out, r#" stroke-dasharray="{dash}""#);
        }
        out.push_str(" points=\"");
        for p in pts {
            let (x, y) = self.px(p[0], p[1]);
            let _ = write!(out, "{x:.2},{y:.2} ");
        }
        out.push_str("\"/>\n");
    }

    /// A legend entry at row `row` in the frame's top-left corner.
    pub(crate) fn legend(
        &self,
        out: &mut String,
        row: usize,
        label: &str,
        colour: &str,
        dash: &str,
    ) {
        let y = self.top + self.legend_at.1 * self.height + 16.0 + 16.0 * row as f64;
        let x = self.left + self.legend_at.0 * self.width + 10.0;
        let _ = write!(
            out,
            r#"<line x1="{x:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="{colour}" stroke-width="2" stroke-dasharray="{dash}"/>"#,
            x + 28.0
        );
        text(out, x + 34.0, y + 4.0, label, 11.0, "start");
    }
}

pub(crate) fn text(out: &mut String, x: f64, y: f64, s: &str, size: f64, anchor: &str) {
    let _ = write!(
        out,
        r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}">{}</text>"#,
        escape(s)
    );
}

fn fmt_tick(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    if r == 0.0 {
        "0".into()
    } else {
        format!("{r}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

pub(crate) fn document(width: f64, height: f64, title: &str, body: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{:.1}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{}</text>\n{body}</svg>\n",
        0.5 * width,
        escape(title)
    )
}

fn mm(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    pts.iter().map(|p| [p[0] * 1e3, p[1] * 1e3]).collect()
}

/// Cross-sections of one or more crossings at the positions `xs` (m from TP), one panel per
/// position, in track coordinates (mm; equal scales): nose and wing rail of each crossing,
/// the first solid, the others dashed. `series` are `(label, crossing)`.
pub fn sections_svg(title: &str, series: &[(&str, &Crossing)], xs: &[f64]) -> String {
    let (yr, zr) = ((-15.0, 125.0), (-32.0, 4.0));
    let width = 980.0;
    let fw = width - 90.0;
    let fh = fw * (zr.1 - zr.0) / (yr.1 - yr.0);
    let mut body = String::new();
    for (i, &x) in xs.iter().enumerate() {
        let f = Frame {
            left: 70.0,
            top: 40.0 + i as f64 * (fh + 55.0),
            width: fw,
            height: fh,
            x: yr,
            y: zr,
            id: i,
            legend_at: (0.0, 0.0),
        };
        f.axes(&mut body, "y [mm]", "z [mm]", 10.0, 5.0);
        text(
            &mut body,
            f.left + f.width - 8.0,
            f.top + 16.0,
            &format!("x = {:.0} mm from TP", x * 1e3),
            12.0,
            "end",
        );
        f.line(
            &mut body,
            &[
                [yr.0, -GAUGE_LINE_DEPTH * 1e3],
                [yr.1, -GAUGE_LINE_DEPTH * 1e3],
            ],
            "#999",
            1.0,
            "2 3",
        );
        for (k, (label, c)) in series.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let dash = if k == 0 { "" } else { "6 3" };
            for b in c.bodies_at(x) {
                f.line(&mut body, &mm(b.profile.points()), colour, 1.6, dash);
            }
            if i == 0 {
                f.legend(&mut body, k, label, colour, dash);
            }
        }
        if i == 0 {
            f.legend(
                &mut body,
                series.len(),
                "gauge line (14 mm below top)",
                "#999",
                "2 3",
            );
        }
    }
    let height = 40.0 + xs.len() as f64 * (fh + 55.0) + 10.0;
    document(width, height, title, &body)
}

/// Nose half-sections against the distance from the nose centre line (mm) with the height
/// above the gauge line (mm), as in the thesis' Figure 5.12, at the positions `xs` (m).
pub fn half_sections_svg(title: &str, series: &[(&str, &Crossing)], xs: &[f64]) -> String {
    let f = Frame {
        left: 70.0,
        top: 40.0,
        width: 700.0,
        height: 300.0,
        x: (0.0, 36.0),
        y: (0.0, 15.0),
        id: 0,
        legend_at: (0.62, 0.0),
    };
    let mut body = String::new();
    f.axes(
        &mut body,
        "distance from nose rail centre [mm]",
        "height above gauge line [mm]",
        5.0,
        2.0,
    );
    for (k, (label, c)) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let dash = if k == 0 { "" } else { "6 3" };
        for &x in xs {
            if let Some(h) = c.nose_half_section(x) {
                f.line(&mut body, &mm(&h), colour, 1.6, dash);
                let top = h[0];
                let (px, py) = f.px(1.0, top[1] * 1e3);
                if k == 0 {
                    text(
                        &mut body,
                        px,
                        py - 4.0,
                        &format!("{:.0}", x * 1e3),
                        10.0,
                        "start",
                    );
                }
            }
        }
        f.legend(&mut body, k, label, colour, dash);
    }
    document(860.0, 400.0, title, &body)
}

/// Nose top and wing top (mm above the gauge line, as in the thesis' Figures 5.2 and 5.11)
/// and VDBWN (mm) along the crossing, for each of `series`, with the control sections of the
/// first marked.
pub fn height_svg(title: &str, series: &[(&str, &Crossing)], x_range: (f64, f64)) -> String {
    let f = Frame {
        left: 70.0,
        top: 40.0,
        width: 820.0,
        height: 420.0,
        x: (x_range.0 * 1e3, x_range.1 * 1e3),
        y: (-16.0, 30.0),
        id: 0,
        legend_at: (0.48, 0.6),
    };
    let mut body = String::new();
    f.axes(
        &mut body,
        "distance from TP [mm]",
        "height above gauge line / VDBWN [mm]",
        100.0,
        2.0,
    );
    if let Some((_, c)) = series.first() {
        let names = ["I", "II", "III", "V", "IV"];
        for (k, &xs) in c.design().x_sections.iter().enumerate() {
            f.line(
                &mut body,
                &[[xs * 1e3, f.y.0], [xs * 1e3, f.y.1]],
                "#888",
                0.8,
                "1 3",
            );
            let (px, py) = f.px(xs * 1e3, f.y.1);
            text(&mut body, px + 3.0, py + 12.0, names[k], 11.0, "start");
        }
        let (px, py) = f.px(c.x_knuckle() * 1e3, f.y.1);
        text(&mut body, px + 3.0, py + 12.0, "knuckle", 11.0, "start");
    }
    let n = 600;
    let mut row = 0;
    for (k, (label, c)) in series.iter().enumerate() {
        let dash = if k == 0 { "" } else { "6 3" };
        let mut xs: Vec<f64> = (0..=n)
            .map(|i| x_range.0 + (x_range.1 - x_range.0) * i as f64 / n as f64)
            .collect();
        xs.extend_from_slice(&c.design().x_sections);
        xs.extend_from_slice(&[c.x_knuckle(), c.x_end() + 1e-9]);
        xs.sort_by(f64::total_cmp);
        let g = GAUGE_LINE_DEPTH;
        let curve = |q: &dyn Fn(f64) -> Option<f64>| -> Vec<[f64; 2]> {
            xs.iter()
                .filter_map(|&x| Some([x * 1e3, q(x)? * 1e3]))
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
            f.line(&mut body, &pts, colour, 1.6, dash);
            f.legend(&mut body, row, &format!("{what}: {label}"), colour, dash);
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
        let s = height_svg("t & <x>", &[("B-spline", &b)], (-0.2, 1.2));
        assert!(s.contains("t &amp; &lt;x&gt;"));
        assert!(s.contains("VDBWN"));
        let s = half_sections_svg("t", &[("ref", &b)], &[0.3, 0.6, 0.9]);
        assert_eq!(s.matches("<polyline").count(), 3);
    }

    /// Writes the reference plots into `docs/plots/` (run with `--ignored`).
    #[test]
    #[ignore]
    fn write_reference_plots() {
        let (b, e) = refs();
        let dir = std::path::Path::new(crate::REPO_ROOT).join("docs/plots");
        std::fs::create_dir_all(&dir).unwrap();
        let series = [
            ("B-spline reference [9, 2, 1/3] (Paper E)", &b),
            ("semi-ellipse reference [4, 4, 9, 9] (Paper C)", &e),
        ];
        let s = sections_svg(
            "54E1 1:15 reference crossings: nose and wing rail at 150, 300, 600, 900 mm",
            &series,
            &[0.15, 0.3, 0.6, 0.9],
        );
        std::fs::write(dir.join("ref_1in15_sections.svg"), s).unwrap();
        let mut d = reference_design("ref_1in15_bspline").unwrap();
        d.nose = crate::geometry::NoseSection::BSpline {
            h_mm: 7.030,
            t_mm: 3.186,
            lambda: 0.155,
            gamma_deg: None,
        };
        let opt = Crossing::new(&d).unwrap();
        let s = half_sections_svg(
            "Nose half-sections at 300, 600, 900 mm from TP (cf. thesis Figure 5.12)",
            &[
                series[0],
                series[1],
                ("B-spline optimum [7.030, 3.186, 0.155] (Paper E)", &opt),
            ],
            &[0.3, 0.6, 0.9],
        );
        std::fs::write(dir.join("ref_1in15_half_sections.svg"), s).unwrap();
        let s = height_svg(
            "54E1 1:15 references: nose and wing top above the gauge line, VDBWN",
            &series,
            (-0.7, 1.2),
        );
        std::fs::write(dir.join("ref_1in15_height.svg"), s).unwrap();
    }
}
