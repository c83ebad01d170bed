//! SVG plots of the problems' results: an optimisation history (objective and constraints per
//! iteration, the design path), a weight sweep's compromise set (Paper C Figure C-18), and a
//! grid that puts several plots in one file.

use crate::optim::{DoeAnalysis, History, WeightSweep};
use crate::plot::{
    colour, document, legend_entry, marker, text, Axis, Frame, Marker, Shape, Stroke,
};

/// Size of the history's panels and the sweep plot, px.
const PANEL: (f64, f64) = (760.0, 300.0);

/// A legend entry for a 2 px line of `col`, at pixel `(x, y)`.
fn legend(out: &mut String, x: f64, y: f64, label: &str, col: &str) {
    legend_entry(out, x, y, label, &Stroke::data(col, false));
}

/// A 2 px line of `col` through `pts` (data units), dashed or solid, with dots or without.
fn series(f: &Frame, out: &mut String, pts: &[[f64; 2]], col: &str, dashed: bool, dots: bool) {
    f.line(out, pts, &Stroke::data(col, dashed));
    if dots {
        f.markers(out, pts, &Marker::dot(col));
    }
}

/// The range of the finite values of `v`, padded by 8 % ((0, 1) if there are none).
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if lo > hi {
        return (0.0, 1.0);
    }
    let pad = 0.08 * (hi - lo).max(1e-9 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// A history panel with the data ranges `xr` and `yr` and the y label `ylabel`: its frame and
/// its body with the axes, the iterations `0..n` (at most about ten) and "start" labelled below.
fn history_panel(xr: (f64, f64), yr: (f64, f64), ylabel: &str, n: usize) -> (Frame, String) {
    let f = Frame::chart(PANEL.0, PANEL.1, xr, yr);
    let mut out = String::new();
    f.axes(&mut out, Axis::bare(""), Axis::nice(ylabel, f.y));
    f.below(&mut out, -1.0, "start", 0);
    for i in (0..n).step_by((n / 10).max(1)) {
        f.below(&mut out, i as f64, &i.to_string(), 0);
    }
    (f, out)
}

/// The history of one run in three panels, one above the other: the objective of the start
/// point and of each iteration's candidate (the last point it evaluated) and of the best point
/// so far; the constraints of the start point and of each candidate with the limit 1; and the design path, the current point of
/// every iteration with each variable as a fraction of its range (the band of the move
/// limits dashed).
pub fn history_svg(h: &History, title: &str) -> String {
    let n = h.iterations.len().max(1);
    let xr = (-1.5, n as f64 - 0.5);
    // Position -1 is the start point (the first point the first iteration evaluated), then
    // each iteration's candidate.
    let start = h.iterations.first().and_then(|r| r.points.first());
    let candidate = |k: i64| {
        if k < 0 {
            start
        } else {
            h.iterations.get(crate::num::unsigned(k))?.points.last()
        }
    };
    let ks = || -1..h.iterations.len() as i64;
    let doc =
        |what: &str, body: &str| document(PANEL.0, PANEL.1, &format!("{title}: {what}"), body);
    // Objective panel.
    let cand_f: Vec<[f64; 2]> = ks()
        .filter_map(|k| {
            candidate(k)
                .and_then(|p| p.objective)
                .map(|f| [k as f64, f])
        })
        .collect();
    let best_f: Vec<[f64; 2]> = h
        .iterations
        .iter()
        .enumerate()
        .filter(|(_, r)| r.best_objective.is_finite())
        .map(|(k, r)| [k as f64, r.best_objective])
        .collect();
    let yr = range(cand_f.iter().chain(&best_f).map(|p| p[1]));
    let (f, mut a) = history_panel(xr, yr, "Objective", n);
    series(&f, &mut a, &cand_f, colour(0), false, true);
    series(&f, &mut a, &best_f, colour(1), true, false);
    legend(&mut a, 90.0, 58.0, "candidate of the iteration", colour(0));
    let best = "best so far (feasible first)";
    legend_entry(&mut a, 90.0, 74.0, best, &Stroke::data(colour(1), true));
    // Constraint panel.
    let m = h.constraint_names.len();
    let gs: Vec<Vec<[f64; 2]>> = (0..m)
        .map(|j| {
            ks().filter_map(|k| {
                candidate(k)
                    .and_then(|p| p.constraints.get(j))
                    .map(|g| [k as f64, *g])
            })
            .collect()
        })
        .collect();
    let yr = range(gs.iter().flatten().map(|p| p[1]).chain([1.0]));
    let (f, mut b) = history_panel(xr, yr, "g", n);
    series(&f, &mut b, &[[xr.0, 1.0], [xr.1, 1.0]], "#333", true, false);
    for (j, g) in gs.iter().enumerate() {
        series(&f, &mut b, g, colour(j + 2), false, true);
        let name = &h.constraint_names[j];
        legend(&mut b, 90.0 + 150.0 * j as f64, 58.0, name, colour(j + 2));
    }
    // Design path panel.
    let ylabel = "(x - lower) / (upper - lower)";
    let (f, mut c) = history_panel(xr, (-0.05, 1.05), ylabel, n);
    for (i, v) in h.variables.iter().enumerate() {
        let frac = |x: f64| (x - v.lower) / v.range();
        let centre: Vec<[f64; 2]> = h
            .iterations
            .iter()
            .enumerate()
            .filter_map(|(k, r)| r.centre.get(i).map(|x| [k as f64, frac(*x)]))
            .collect();
        series(&f, &mut c, &centre, colour(i), false, true);
        for upper in [false, true] {
            let band: Vec<[f64; 2]> = h
                .iterations
                .iter()
                .enumerate()
                .filter_map(|(k, r)| {
                    let b = if upper { &r.upper } else { &r.lower };
                    b.get(i).map(|x| [k as f64, frac(*x)])
                })
                .collect();
            series(&f, &mut c, &band, colour(i), true, false);
        }
        legend(&mut c, 90.0 + 110.0 * i as f64, 58.0, &v.name, colour(i));
    }
    grid_svg(
        &[
            doc("objective", &a),
            doc("constraints (g <= 1)", &b),
            doc("design path (fraction of each range)", &c),
        ],
        1,
    )
}

/// The weight sweep in the plane of the two objectives (Paper C Figure C-18): every optimum
/// (feasible filled, infeasible hollow), the compromise (Pareto) set joined, the reference at
/// (1, 1), each point labelled with its weights.
pub fn sweep_svg(sweep: &WeightSweep, names: [&str; 2]) -> String {
    let xr = range(sweep.points.iter().map(|p| p.objectives[0]).chain([1.0]));
    let yr = range(sweep.points.iter().map(|p| p.objectives[1]).chain([1.0]));
    let (w, h) = (640.0, 480.0);
    let f = Frame::chart(w, h, xr, yr);
    let mut out = String::new();
    f.axes(
        &mut out,
        Axis::nice(names[0], f.x),
        Axis::nice(names[1], f.y),
    );
    let front: Vec<[f64; 2]> = sweep
        .pareto
        .iter()
        .map(|&i| sweep.points[i].objectives)
        .collect();
    series(&f, &mut out, &front, colour(0), false, false);
    for p in &sweep.points {
        let (x, y) = f.px(p.objectives[0], p.objectives[1]);
        if !(x.is_finite() && y.is_finite()) {
            continue;
        }
        let fill = if p.feasible { colour(0) } else { "white" };
        let m = Marker {
            shape: Shape::Circle,
            size: 4.5,
            fill,
            stroke: colour(0),
        };
        marker(&mut out, x, y, &m);
        let label = format!("[{:.1}, {:.1}]", p.weights[0], p.weights[1]);
        text(&mut out, x + 7.0, y - 6.0, &label, 10.0, "start");
    }
    let (x, y) = f.px(1.0, 1.0);
    let m = Marker {
        shape: Shape::Square,
        size: 4.5,
        fill: colour(1),
        stroke: "",
    };
    marker(&mut out, x, y, &m);
    text(&mut out, x + 8.0, y + 14.0, "reference", 11.0, "start");
    document(w, h, "Weight sweep: compromise set", &out)
}

/// Several SVG documents (as written by these plots) in one, `cols` per row.
pub fn grid_svg(panels: &[String], cols: usize) -> String {
    crate::plot::grid(panels, cols)
}
/// The DOE mean plot (Paper D Figure D-26 left): per factor the average response at "-" and
/// "+", joined, with the overall mean dashed.
pub fn doe_mean_plot_svg(a: &DoeAnalysis, title: &str) -> String {
    let k = a.main.len() as f64;
    let lo = a
        .main
        .iter()
        .map(|f| f.mean_low.min(f.mean_high))
        .fold(a.mean, f64::min);
    let hi = a
        .main
        .iter()
        .map(|f| f.mean_low.max(f.mean_high))
        .fold(a.mean, f64::max);
    let pad = 0.1 * (hi - lo).max(1e-12);
    let (w, h) = (160.0 + 110.0 * k, 380.0);
    let f = Frame::chart(w, h, (0.0, 3.0 * k), (lo - pad, hi + pad));
    let mut body = String::new();
    f.axes(
        &mut body,
        Axis::bare(""),
        Axis::nice("Average response", f.y),
    );
    for (i, e) in a.main.iter().enumerate() {
        let x0 = 3.0 * i as f64 + 1.0;
        let pts = [[x0, e.mean_low], [x0 + 1.0, e.mean_high]];
        f.line(&mut body, &pts, &Stroke::data(colour(0), false));
        f.markers(&mut body, &pts, &Marker::dot(colour(0)));
        f.below(&mut body, x0, "-", 0);
        f.below(&mut body, x0 + 1.0, "+", 0);
        f.below(&mut body, x0 + 0.5, &e.name, 1);
    }
    let mean = [[0.0, a.mean], [3.0 * k, a.mean]];
    f.line(&mut body, &mean, &Stroke::data(colour(1), true));
    let (px, py) = f.px(3.0 * k, a.mean);
    text(&mut body, px - 4.0, py - 5.0, "mean", 11.0, "end");
    document(w, h, title, &body)
}

/// The effects plot (Paper D Figure D-26 right): |normalised effect| of every factor in %.
pub fn doe_effects_plot_svg(a: &DoeAnalysis, title: &str) -> String {
    let k = a.main.len() as f64;
    let e: Vec<f64> = a
        .main
        .iter()
        .map(|f| 100.0 * f.normalised_effect.abs())
        .collect();
    let top = e
        .iter()
        .cloned()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
        .max(1e-9)
        * 1.1;
    let (w, h) = (160.0 + 80.0 * k, 380.0);
    let f = Frame::chart(w, h, (0.0, k), (0.0, top));
    let mut body = String::new();
    f.axes(&mut body, Axis::bare(""), Axis::nice("Effect [%]", f.y));
    for (i, (fe, v)) in a.main.iter().zip(&e).enumerate() {
        let x = i as f64 + 0.5;
        let v = if v.is_finite() { *v } else { 0.0 };
        f.bar(&mut body, x, 0.6, v, colour(i));
        f.below(&mut body, x, &fe.name, 0);
    }
    document(w, h, title, &body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optim::{DoeFactor, FullFactorial};

    #[test]
    fn doe_plots_are_well_formed_svg_naming_every_factor() {
        let factors = (1..=4)
            .map(|i| DoeFactor {
                name: format!("x{i}"),
                low: "-".into(),
                high: "+".into(),
            })
            .collect();
        let d = FullFactorial::new(factors).unwrap();
        let y = d.evaluate(|r| 10.0 + 2.0 * f64::from(r[0]) - 3.0 * f64::from(r[1]));
        let a = d.analyse(&y).unwrap();
        let svg = doe_mean_plot_svg(&a, "mean plot");
        assert!(svg.starts_with("<svg") && svg.contains("x4"));
        crate::plot::well_formed(&svg).unwrap();
        assert!(doe_effects_plot_svg(&a, "effects").contains("<rect"));
    }
}
