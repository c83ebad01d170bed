//! SVG plots of passages over the crossing, as the thesis shows them (Figures D-10, D-11, E-1):
//! along the distance from TP, the wing rail solid and the nose rail dashed, panels for the
//! normal force, the contact pressure S and the energy dissipation T-gamma (500 Hz zero-phase
//! filtered, as the damage indices use them), the contact position on the wheel (unfiltered)
//! and the vertical trajectory of the crossing-side wheel, drawn with the engine's SVG writer
//! (`crate::plot`). Returns the SVG text; writing it is the caller's business.

use super::assess::Assessment;
use crate::plot::{colour, document, text, Axis, Frame, Stroke};
use crate::sim::series::Channel;
use frogbench_models::units::{to_kn, to_mm, to_mpa};

/// One panel: y label, y range and step, and how to read a channel (`None`: the wheel
/// trajectory, drawn once per passage).
struct Panel {
    label: &'static str,
    y: (f64, f64),
    step: f64,
    read: fn(&Assessment, usize, usize) -> f64,
    per_channel: bool,
}

fn filtered(a: &Assessment, ci: usize, i: usize, k: usize) -> f64 {
    a.filtered.channels[ci][k][i]
}

fn panels() -> [Panel; 5] {
    [
        Panel {
            label: "normal force [kN]",
            y: (0.0, 250.0),
            step: 50.0,
            read: |a, ci, i| to_kn(filtered(a, ci, i, 0)),
            per_channel: true,
        },
        Panel {
            label: "max. elastic contact pressure S [MPa]",
            y: (0.0, 20000.0),
            step: 4000.0,
            read: |a, ci, i| to_mpa(filtered(a, ci, i, 1)),
            per_channel: true,
        },
        Panel {
            label: "T-gamma [N = J/m]",
            y: (0.0, 300.0),
            step: 50.0,
            read: |a, ci, i| filtered(a, ci, i, 2),
            per_channel: true,
        },
        Panel {
            label: "contact on wheel S [mm]",
            y: (-40.0, 70.0),
            step: 20.0,
            read: |a, ci, i| to_mm(a.passage.series.channels[ci].s_wheel[i]),
            per_channel: true,
        },
        Panel {
            label: "wheel height [mm]",
            y: (-5.0, 1.0),
            step: 1.0,
            read: |a, _, i| to_mm(a.passage.series.wheel_z[i]),
            per_channel: false,
        },
    ]
}

/// Splits a curve at NaN values into drawable runs.
fn runs(pts: Vec<[f64; 2]>) -> Vec<Vec<[f64; 2]>> {
    let mut out = vec![Vec::new()];
    for p in pts {
        if p[1].is_finite() {
            out.last_mut().expect("non-empty").push(p);
        } else if !out.last().expect("non-empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out
}

/// The passages `series` (`(label, assessment)`) from `x_range` (mm from TP), five panels.
pub fn passage_svg(title: &str, series: &[(&str, &Assessment)], x_range: (f64, f64)) -> String {
    let ps = panels();
    let (w, h, gap) = (900.0, 150.0, 46.0);
    let mut body = String::new();
    let channels = [
        (Channel::WingRail, "wing", ""),
        (Channel::NoseRail, "nose", Stroke::DASHED),
        (Channel::PlainRail, "plain", Stroke::DOTTED),
    ];
    for (pi, p) in ps.iter().enumerate() {
        let top = 40.0 + pi as f64 * (h + gap);
        let f = Frame::new(80.0, top, (w - 110.0, h), x_range, p.y)
            .clipped(100 + pi)
            .with_legend_at(0.78, 0.0);
        let xlabel = if pi + 1 == ps.len() {
            "distance from TP [mm]"
        } else {
            ""
        };
        f.axes(
            &mut body,
            Axis::step(xlabel, 100.0),
            Axis::step(p.label, p.step),
        );
        let mut row = 0;
        for (si, (label, a)) in series.iter().enumerate() {
            let colour = colour(si);
            let ser = &a.passage.series;
            let inside = |x: f64| x >= x_range.0 - 50.0 && x <= x_range.1 + 50.0;
            let curves: Vec<(Option<usize>, &str, &str)> = if p.per_channel {
                channels
                    .iter()
                    .map(|(c, name, dash)| {
                        let ci = Channel::ALL.iter().position(|q| q == c).unwrap_or(0);
                        (Some(ci), *name, *dash)
                    })
                    .collect()
            } else {
                vec![(None, "crossing-side wheel", "")]
            };
            for (ci, name, dash) in curves {
                let pts: Vec<[f64; 2]> = (0..ser.len())
                    .filter(|&i| inside(to_mm(ser.x[i])))
                    .map(|i| [to_mm(ser.x[i]), (p.read)(a, ci.unwrap_or(0), i)])
                    .collect();
                let stroke = Stroke::new(colour, 1.4, dash);
                for r in runs(pts) {
                    f.line(&mut body, &r, &stroke);
                }
                if pi == 0 && series.len() == 1 {
                    f.legend(&mut body, row, name, &stroke);
                    row += 1;
                }
            }
            if pi == 0 && series.len() > 1 {
                f.legend(&mut body, row, label, &Stroke::new(colour, 1.4, ""));
                row += 1;
            }
        }
        if pi == 0 {
            let (px, py) = f.px(x_range.0, p.y.1);
            text(
                &mut body,
                px + 4.0,
                py + 14.0,
                "solid: wing rail, dashed: nose rail, dotted: plain rail",
                11.0,
                "start",
            );
        }
    }
    let height = 40.0 + ps.len() as f64 * (h + gap) + 10.0;
    document(w, height, title, &body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::NoseSection;
    use crate::run::assess::ReferenceCache;
    use crate::session::Session;
    use std::path::Path;

    #[test]
    fn a_passage_plot_is_well_formed() {
        let s = Session::default_session();
        let a = ReferenceCache::default()
            .assess(&s, Path::new("."))
            .unwrap();
        let svg = passage_svg("t", &[("ref", &a)], (-200.0, 1200.0));
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<clipPath").count(), 5);
        assert!(svg.contains("polyline"));
    }

    /// `cargo test --release --lib run::plot -- --ignored` rewrites the passage plots of
    /// `docs/plots/`.
    #[test]
    #[ignore]
    fn write_passage_plots() {
        let dir = Path::new(crate::REPO_ROOT).join("docs/plots");
        std::fs::create_dir_all(&dir).unwrap();
        let mut cache = ReferenceCache::default();
        let s = Session::default_session();
        let a = cache.assess(&s, Path::new(".")).unwrap();
        let svg = passage_svg(
            "Reference 54E1 1:15 crossing [9, 2, 1/3], S1002, 89 kN, 140 km/h (moving track)",
            &[("reference", &a)],
            (-200.0, 1200.0),
        );
        std::fs::write(dir.join("passage_reference.svg"), svg).unwrap();
        let mut runs = Vec::new();
        for dh in [-1.0, 0.0, 1.0] {
            let mut s = Session::default_session();
            if let NoseSection::BSpline { ref mut h_mm, .. } = s.crossing.nose {
                *h_mm += dh;
            }
            runs.push((
                format!("h = {} mm", 9.0 + dh),
                cache.assess(&s, Path::new(".")).unwrap(),
            ));
        }
        let refs: Vec<(&str, &Assessment)> = runs.iter().map(|(l, a)| (l.as_str(), a)).collect();
        let svg = passage_svg(
            "Nose height h of [h, t, lambda] = [h, 2, 1/3]: the transition moves (cf. Figure D-13)",
            &refs,
            (-200.0, 1200.0),
        );
        std::fs::write(dir.join("passage_nose_height.svg"), svg).unwrap();
    }
}
