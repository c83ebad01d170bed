//! Charts along the crossing: the longitudinal height profile of nose and wing (with VDBWN),
//! and the contact pressure S (and T-gamma W when the model gives it) per body, with the
//! transition zone and the impact location marked. The axes end at the true extremes of
//! what is drawn and are labelled with them.

use super::{Role, Theme};
use crate::app::App;
use frogbench_models::geometry::{BodyKind, CrossingGeometry};
use frogbench_models::units::{from_mm, to_mm, to_mpa};
use frogbench_study::run::RunResult;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Paragraph};
use ratatui::Frame;

/// Samples of a geometric quantity along `xs_mm`, in mm (missing values left out).
fn along(xs_mm: &[f64], f: impl Fn(f64) -> Option<f64>) -> Vec<(f64, f64)> {
    xs_mm
        .iter()
        .filter_map(|&x| f(from_mm(x)).map(|v| (x, to_mm(v))))
        .collect()
}

/// The x axis over the run's grid, mm from TP: its ends and its middle (ratatui spaces the
/// labels evenly, so the middle label is the true middle, not TP).
fn x_axis(app: &App, show_labels: bool, width: u16) -> Axis<'static> {
    let (a, b) = (to_mm(app.grid.start), to_mm(app.grid.end));
    let unit = if width < 60 { "mm" } else { "mm from TP" };
    let labels = if show_labels && width < 30 {
        vec![format!("{a:.0}"), format!("{b:.0}")]
    } else if show_labels {
        vec![
            format!("{a:.0}"),
            format!("{:.0}", 0.5 * (a + b)),
            format!("{b:.0} {unit}"),
        ]
    } else {
        vec![]
    };
    Axis::default().bounds([a, b]).labels(labels)
}

/// The longitudinal height profile: nose and wing top (mm above the nominal top), the
/// reference nose dim; VDBWN at the chosen sections in the title.
pub fn heights(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let xs: Vec<f64> = (0..=150)
        .map(|i| to_mm(app.grid.start) + i as f64 * 10.0)
        .collect();
    let Some(c) = app
        .crossing
        .as_deref()
        .or(app.reference_crossing.as_deref())
    else {
        frame.render_widget(Paragraph::new("no geometry").block(Block::bordered()), area);
        return;
    };
    let nose = along(&xs, |x| c.nose_top(x));
    let wing = along(&xs, |x| c.wing_top(x));
    let reference = app
        .reference_crossing
        .as_deref()
        .map(|r| along(&xs, |x| r.nose_top(x)))
        .unwrap_or_default();
    let vd: Vec<String> = app
        .sections_mm
        .iter()
        .map(|&x| {
            c.vdbwn(from_mm(x))
                .map_or("-".into(), |v| format!("{:.1}", to_mm(v)))
        })
        .collect();
    // The parametric design is drawn; a session may simulate its measured crossing instead.
    let of = if app.simulated.is_measured() {
        " of the design"
    } else {
        ""
    };
    let title = super::fit::first_fitting(
        &[
            format!("Height profile{of}, VDBWN {} mm", vd.join("/")),
            format!("Height profile, VDBWN {} mm", vd.join("/")),
            format!("Heights, VDBWN {} mm", vd.join("/")),
            format!("VDBWN {} mm", vd.join("/")),
        ],
        area.width.saturating_sub(2),
    );
    let data = vec![
        Dataset::default()
            .name("ref")
            .marker(Marker::Dot)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Reference))
            .data(&reference),
        Dataset::default()
            .name("wing")
            .marker(Marker::Dot)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Wing))
            .data(&wing),
        Dataset::default()
            .name("nose")
            .marker(theme.marker)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Nose))
            .data(&nose),
    ];
    // The true extremes of what is drawn, mm above the nominal rail top.
    let (lo, hi) = [&nose, &wing, &reference]
        .iter()
        .flat_map(|s| s.iter())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
    let (lo, hi) = if lo < hi { (lo, hi) } else { (-30.0, 4.0) };
    let cursor = super::inspect::cursor_x_mm(app)
        .map(|x| vec![(x, lo), (x, hi)])
        .unwrap_or_default();
    let mut data = data;
    data.push(vline(&cursor, theme.style(Role::Selected)));
    let chart = Chart::new(data)
        .block(Block::bordered().title(title))
        .x_axis(x_axis(app, area.height > 8, area.width))
        .y_axis(
            Axis::default()
                .bounds([lo, hi])
                .labels(vec![format!("{lo:.1}"), format!("{hi:.1}mm")]),
        )
        .legend_position(Some(ratatui::widgets::LegendPosition::BottomRight));
    frame.render_widget(chart, area);
}

/// The samples of one body as contiguous runs (a line is not drawn across gaps), display
/// units.
fn series(r: &RunResult, kinds: &[BodyKind], scale: f64, tg: bool) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    for b in kinds.iter().filter_map(|&k| r.body(k)) {
        let v = if tg {
            b.t_gamma.as_deref()
        } else {
            Some(&b.pressure[..])
        };
        let mut run: Vec<(f64, f64)> = Vec::new();
        for (x, v) in r.x.iter().zip(v.into_iter().flatten()) {
            if v.is_finite() {
                run.push((to_mm(*x), v * scale));
            } else if !run.is_empty() {
                runs.push(std::mem::take(&mut run));
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
    }
    runs
}

/// T-gamma summed over the bodies in contact at each x (N), as the objectives' W max and
/// KS(W) take it.
fn t_gamma_total(r: &RunResult) -> Vec<(f64, f64)> {
    (0..r.x.len())
        .filter_map(|i| {
            let w: Vec<f64> = r
                .bodies
                .iter()
                .filter_map(|b| b.t_gamma.as_ref().map(|w| w[i]))
                .filter(|w| w.is_finite())
                .collect();
            (!w.is_empty()).then(|| (to_mm(r.x[i]), w.iter().sum()))
        })
        .collect()
}

/// An unnamed dotted line through `pts` (a vertical mark: transition zone, cursor).
fn vline(pts: &[(f64, f64)], style: Style) -> Dataset<'_> {
    Dataset::default()
        .marker(Marker::Dot)
        .graph_type(GraphType::Line)
        .style(style)
        .data(pts)
}

/// One dataset per run, the first named.
fn datasets<'a>(
    runs: &'a [Vec<(f64, f64)>],
    name: String,
    marker: Marker,
    style: Style,
) -> Vec<Dataset<'a>> {
    runs.iter()
        .enumerate()
        .map(|(i, run)| {
            let d = Dataset::default()
                .marker(marker)
                .graph_type(GraphType::Line)
                .style(style)
                .data(run);
            if i == 0 {
                d.name(name.clone())
            } else {
                d
            }
        })
        .collect()
}

/// Contact pressure S along x per body (nose and wing distinguishable by marker and name as
/// well as colour), T-gamma when present, transition zone and impact marked.
pub fn contact(frame: &mut Frame, area: Rect, app: &App, theme: &Theme, tg: bool) {
    let Some(r) = app.result.as_deref() else {
        let (text, _) = super::run_text(app);
        frame.render_widget(
            Paragraph::new(text)
                .block(Block::bordered().title("Max. elastic contact pressure S along x")),
            area,
        );
        return;
    };
    let stale = app.result_is_stale();
    let (scale, q) = if tg { (1.0, "W") } else { (to_mpa(1.0), "S") };
    let nose = series(r, &[BodyKind::NoseRail], scale, tg);
    let wing = series(r, &[BodyKind::WingRail], scale, tg);
    let rail = series(r, &[BodyKind::ClosureRail, BodyKind::PlainRail], scale, tg);
    // W max of the table is W summed over the bodies at each x: drawn as its own line.
    let total: Vec<Vec<(f64, f64)>> = if tg { vec![t_gamma_total(r)] } else { vec![] };
    let table_max = if tg { r.max_t_gamma } else { None };
    let top = [&nose, &wing, &rail, &total]
        .iter()
        .flat_map(|s| s.iter().flatten())
        .map(|p| p.1)
        .chain(table_max)
        .fold(f64::NEG_INFINITY, f64::max);
    // The axis ends at the true maximum, labelled as the objectives table shows it.
    let top = if top.is_finite() && top > 0.0 {
        top
    } else {
        1.0
    };
    let mut marks = Vec::new();
    if let Some((a, b)) = r.transition_zone {
        marks.push(vec![(to_mm(a), 0.0), (to_mm(a), top)]);
        marks.push(vec![(to_mm(b), 0.0), (to_mm(b), top)]);
    }
    let impact = r
        .impact
        .filter(|_| !tg)
        .map(|i| vec![(to_mm(i.x), to_mpa(i.pressure))])
        .unwrap_or_default();
    let role = |r: Role| {
        if stale {
            theme.style(Role::Dim)
        } else {
            theme.style(r)
        }
    };
    let mut data = datasets(
        &rail,
        format!("{q} rail"),
        Marker::Dot,
        role(Role::Reference),
    );
    data.extend(datasets(
        &wing,
        format!("{q} wing"),
        Marker::Dot,
        role(Role::Wing),
    ));
    data.extend(datasets(
        &nose,
        format!("{q} nose"),
        theme.marker,
        role(Role::Nose),
    ));
    data.extend(datasets(
        &total,
        "W sum".into(),
        Marker::Dot,
        role(Role::Mark),
    ));
    for m in &marks {
        data.push(vline(m, theme.style(Role::Mark)));
    }
    let cursor = super::inspect::cursor_x_mm(app)
        .map(|x| vec![(x, 0.0), (x, top)])
        .unwrap_or_default();
    data.push(vline(&cursor, theme.style(Role::Selected)));
    data.push(
        Dataset::default()
            .name("impact")
            .marker(Marker::Block)
            .graph_type(GraphType::Scatter)
            .style(theme.style(Role::Selected))
            .data(&impact),
    );
    let tz = r.transition_zone.map_or("no transition".into(), |(a, b)| {
        format!("transition {:.0}..{:.0} mm", to_mm(a), to_mm(b))
    });
    let imp = r
        .impact
        .map_or(String::new(), |i| format!(", impact {:.0} mm", to_mm(i.x)));
    let unit = if tg { "N" } else { "MPa" };
    let no_w = if !tg && r.max_t_gamma.is_none() {
        ", W needs the dynamic model"
    } else {
        ""
    };
    let stale_mark = if stale { "STALE " } else { "" };
    let room = area.width.saturating_sub(2 + stale_mark.len() as u16);
    let contact_model = app.session.run.numerics.contact_model.name();
    let title = vec![
        Span::styled(stale_mark, theme.style(Role::Bad)),
        Span::raw(super::fit::first_fitting(
            &[
                format!(
                    "{q} [{unit}] ({}, {contact_model} contact) {tz}{imp}{no_w}",
                    r.model
                ),
                format!(
                    "{q} [{unit}] ({}, {contact_model} contact) {tz}{imp}",
                    r.model
                ),
                format!("{q} [{unit}] {tz}{imp}"),
                format!("{q} [{unit}]{imp}"),
                format!("{q} [{unit}] along x, mm"),
                format!("{q} [{unit}]"),
            ],
            room,
        )),
    ];
    let chart = Chart::new(data)
        .block(Block::bordered().title(ratatui::text::Line::from(title)))
        .x_axis(x_axis(app, area.height > 6, area.width))
        .y_axis(Axis::default().bounds([0.0, top]).labels(vec![
            "0".to_string(),
            // One decimal as the table; none in a narrow chart.
            if area.width < 30 {
                format!("{top:.0}")
            } else {
                format!("{top:.1}")
            },
        ]))
        .style(Style::default())
        .legend_position(Some(ratatui::widgets::LegendPosition::TopLeft));
    frame.render_widget(chart, area);
}
