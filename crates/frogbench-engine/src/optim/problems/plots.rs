//! SVG plots of the problems' results: an optimisation history (objective and constraints per
//! iteration, the design path), a weight sweep's compromise set (Paper C Figure C-18), and a
//! grid that puts several plots in one file.

use crate::optim::svg::{Chart, COLOURS};
use crate::optim::{History, WeightSweep};
use std::fmt::Write;

fn colour(i: usize) -> &'static str {
    COLOURS[i % COLOURS.len()]
}

/// A legend entry drawn at pixel `(x, y)` in `c`.
fn legend(c: &mut Chart, x: f64, y: f64, text: &str, col: &str) {
    // A white backing so that the entry stays readable over the data lines.
    let _ = write!(
        c.out,
        r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="16" fill="white" fill-opacity="0.85"/>"#,
        x - 3.0,
        y - 12.0,
        24.0 + 6.5 * text.chars().count() as f64
    );
    let _ = write!(
        c.out,
        r#"<rect x="{x:.1}" y="{:.1}" width="14" height="4" fill="{col}"/><text x="{:.1}" y="{y:.1}" font-size="11" fill="{col}">{}</text>"#,
        y - 5.0,
        x + 18.0,
        text.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    );
}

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

fn iteration_ticks(c: &mut Chart, n: usize) {
    c.xlabel(-1.0, "start", 0);
    let step = (n / 10).max(1);
    for i in (0..n).step_by(step) {
        c.xlabel(i as f64, &i.to_string(), 0);
    }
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
            h.iterations[k as usize].points.last()
        }
    };
    let ks = || -1..h.iterations.len() as i64;
    // Objective panel.
    let cand_f: Vec<(f64, f64)> = ks()
        .filter_map(|k| {
            candidate(k)
                .and_then(|p| p.objective)
                .map(|f| (k as f64, f))
        })
        .collect();
    let best_f: Vec<(f64, f64)> = h
        .iterations
        .iter()
        .enumerate()
        .filter(|(_, r)| r.best_objective.is_finite())
        .map(|(k, r)| (k as f64, r.best_objective))
        .collect();
    let yr = range(cand_f.iter().chain(&best_f).map(|p| p.1));
    let mut a = Chart::new(
        760.0,
        300.0,
        &format!("{title}: objective"),
        "Objective",
        xr,
        yr,
    );
    a.line(&cand_f, colour(0), false, true);
    a.line(&best_f, colour(1), true, false);
    iteration_ticks(&mut a, n);
    legend(&mut a, 90.0, 58.0, "candidate of the iteration", colour(0));
    legend(
        &mut a,
        90.0,
        74.0,
        "best so far (feasible first)",
        colour(1),
    );
    // Constraint panel.
    let m = h.constraint_names.len();
    let series: Vec<Vec<(f64, f64)>> = (0..m)
        .map(|j| {
            ks().filter_map(|k| {
                candidate(k)
                    .and_then(|p| p.constraints.get(j))
                    .map(|g| (k as f64, *g))
            })
            .collect()
        })
        .collect();
    let yr = range(series.iter().flatten().map(|p| p.1).chain([1.0]));
    let mut b = Chart::new(
        760.0,
        300.0,
        &format!("{title}: constraints (g <= 1)"),
        "g",
        xr,
        yr,
    );
    b.line(&[(xr.0, 1.0), (xr.1, 1.0)], "#333", true, false);
    for (j, s) in series.iter().enumerate() {
        b.line(s, colour(j + 2), false, true);
        legend(
            &mut b,
            90.0 + 150.0 * j as f64,
            58.0,
            &h.constraint_names[j],
            colour(j + 2),
        );
    }
    iteration_ticks(&mut b, n);
    // Design path panel.
    let mut c = Chart::new(
        760.0,
        300.0,
        &format!("{title}: design path (fraction of each range)"),
        "(x - lower) / (upper - lower)",
        xr,
        (-0.05, 1.05),
    );
    for (i, v) in h.variables.iter().enumerate() {
        let frac = |x: f64| (x - v.lower) / v.range();
        let centre: Vec<(f64, f64)> = h
            .iterations
            .iter()
            .enumerate()
            .filter_map(|(k, r)| r.centre.get(i).map(|x| (k as f64, frac(*x))))
            .collect();
        c.line(&centre, colour(i), false, true);
        for upper in [false, true] {
            let band: Vec<(f64, f64)> = h
                .iterations
                .iter()
                .enumerate()
                .filter_map(|(k, r)| {
                    let b = if upper { &r.upper } else { &r.lower };
                    b.get(i).map(|x| (k as f64, frac(*x)))
                })
                .collect();
            if band.len() > 1 {
                c.line(&band, colour(i), true, false);
            }
        }
        legend(&mut c, 90.0 + 110.0 * i as f64, 58.0, &v.name, colour(i));
    }
    iteration_ticks(&mut c, n);
    grid_svg(&[a.finish(), b.finish(), c.finish()], 1)
}

/// The weight sweep in the plane of the two objectives (Paper C Figure C-18): every optimum
/// (feasible filled, infeasible hollow), the compromise (Pareto) set joined, the reference at
/// (1, 1), each point labelled with its weights.
pub fn sweep_svg(sweep: &WeightSweep, names: [&str; 2]) -> String {
    let xr = range(sweep.points.iter().map(|p| p.objectives[0]).chain([1.0]));
    let yr = range(sweep.points.iter().map(|p| p.objectives[1]).chain([1.0]));
    let mut c = Chart::new(
        640.0,
        480.0,
        "Weight sweep: compromise set",
        names[1],
        xr,
        yr,
    );
    let front: Vec<(f64, f64)> = sweep
        .pareto
        .iter()
        .map(|&i| (sweep.points[i].objectives[0], sweep.points[i].objectives[1]))
        .collect();
    c.line(&front, colour(0), false, false);
    for p in &sweep.points {
        let (x, y) = c.px(p.objectives[0], p.objectives[1]);
        if !(x.is_finite() && y.is_finite()) {
            continue;
        }
        let fill = if p.feasible { colour(0) } else { "white" };
        let _ = write!(
            c.out,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="4.5" fill="{fill}" stroke="{}"/>"#,
            colour(0)
        );
        c.text(
            x + 7.0,
            y - 6.0,
            &format!("[{:.1}, {:.1}]", p.weights[0], p.weights[1]),
            10.0,
            "start",
        );
    }
    let (x, y) = c.px(1.0, 1.0);
    let _ = write!(
        c.out,
        r#"<rect x="{:.1}" y="{:.1}" width="9" height="9" fill="{}"/>"#,
        x - 4.5,
        y - 4.5,
        colour(1)
    );
    c.text(x + 8.0, y + 14.0, "reference", 11.0, "start");
    let (lo, _) = c.px(xr.0, yr.0);
    let (hi, bottom) = c.px(xr.1, yr.0);
    for k in 0..=4 {
        let v = xr.0 + (xr.1 - xr.0) * k as f64 / 4.0;
        c.xlabel(v, &format!("{v:.3}"), 0);
    }
    c.text(0.5 * (lo + hi), bottom + 34.0, names[0], 12.0, "middle");
    c.finish()
}

fn size_of(svg: &str) -> (f64, f64) {
    let attr = |name: &str| {
        svg.find(&format!("{name}=\""))
            .and_then(|i| {
                let rest = &svg[i + name.len() + 2..];
                rest.find('"').and_then(|j| rest[..j].parse::<f64>().ok())
            })
            .unwrap_or(400.0)
    };
    (attr("width"), attr("height"))
}

/// Several SVG documents (as written by these plots) in one, `cols` per row.
pub fn grid_svg(panels: &[String], cols: usize) -> String {
    let cols = cols.max(1);
    let sizes: Vec<(f64, f64)> = panels.iter().map(|p| size_of(p)).collect();
    let cell_w = sizes.iter().map(|s| s.0).fold(0.0, f64::max);
    let cell_h = sizes.iter().map(|s| s.1).fold(0.0, f64::max);
    let rows = panels.len().div_ceil(cols);
    let (w, h) = (cell_w * cols as f64, cell_h * rows as f64);
    let mut out = format!(
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}"><rect width="{w}" height="{h}" fill="white"/>"##
    );
    for (k, p) in panels.iter().enumerate() {
        let (x, y) = ((k % cols) as f64 * cell_w, (k / cols) as f64 * cell_h);
        let body = p.trim_end();
        let inner = body.strip_prefix("<svg ").unwrap_or(body);
        let _ = write!(out, r#"<svg x="{x}" y="{y}" {inner}"#);
    }
    out.push_str("</svg>\n");
    out
}
