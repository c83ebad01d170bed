//! The optimisation view of a weight sweep: the optimum of every weight pair in the plane of
//! the two objectives with the compromise (Pareto) set joined, and the table of the pairs.

use super::{Role, Theme};
use crate::app::App;
use frogbench_study::problems::SweepRecord;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::{Axis, Block, Cell, Chart, Dataset, GraphType, Row, Table, TableState};
use ratatui::Frame;

/// Draws the sweep `rec` into `area`: chart left, pairs right; the selected pair (the view's
/// iteration) is highlighted in both.
pub fn draw_sweep(frame: &mut Frame, area: Rect, app: &App, rec: &SweepRecord, theme: &Theme) {
    let [chart, table] =
        Layout::horizontal([Constraint::Percentage(40), Constraint::Percentage(60)]).areas(area);
    plane(frame, chart, app, rec, theme);
    pairs(frame, table, app, rec, theme);
}

fn plane(frame: &mut Frame, area: Rect, app: &App, rec: &SweepRecord, theme: &Theme) {
    let pts = &rec.sweep.points;
    let at = |i: usize| (pts[i].objectives[0], pts[i].objectives[1]);
    let all: Vec<(f64, f64)> = (0..pts.len())
        .map(at)
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let set: Vec<(f64, f64)> = rec.sweep.pareto.iter().map(|&i| at(i)).collect();
    let selected: Vec<(f64, f64)> = pts
        .get(app.optim.iteration)
        .map(|_| at(app.optim.iteration))
        .into_iter()
        .collect();
    // The reference design is (1, 1) in both objectives.
    let reference = [(1.0, 1.0)];
    let range = |f: &dyn Fn(&(f64, f64)) -> f64| {
        let (lo, hi) = all
            .iter()
            .chain(&reference)
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        let pad = 0.05 * (hi - lo).max(1e-6);
        [lo - pad, hi + pad]
    };
    let (xr, yr) = (range(&|p| p.0), range(&|p| p.1));
    let data = vec![
        Dataset::default()
            .name("compromise set")
            .marker(theme.marker)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Nose))
            .data(&set),
        Dataset::default()
            .name("optimum per weight")
            .marker(ratatui::symbols::Marker::Dot)
            .graph_type(GraphType::Scatter)
            .style(theme.style(Role::Wing))
            .data(&all),
        Dataset::default()
            .name("reference")
            .marker(ratatui::symbols::Marker::Dot)
            .graph_type(GraphType::Scatter)
            .style(theme.style(Role::Reference))
            .data(&reference),
        Dataset::default()
            .marker(ratatui::symbols::Marker::Block)
            .graph_type(GraphType::Scatter)
            .style(theme.style(Role::Selected))
            .data(&selected),
    ];
    let [xn, yn] = &rec.objectives;
    let chart = Chart::new(data)
        .block(Block::bordered().title(format!("{yn} over {xn}; block: selected")))
        .legend_position(Some(ratatui::widgets::LegendPosition::TopRight))
        .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)))
        .x_axis(
            Axis::default()
                .bounds(xr)
                .labels(vec![format!("{:.2}", xr[0]), format!("{xn} {:.2}", xr[1])]),
        )
        .y_axis(
            Axis::default()
                .bounds(yr)
                .labels(vec![format!("{:.2}", yr[0]), format!("{:.2}", yr[1])]),
        );
    frame.render_widget(chart, area);
}

fn pairs(frame: &mut Frame, area: Rect, app: &App, rec: &SweepRecord, theme: &Theme) {
    let [xn, yn] = &rec.objectives;
    // Narrow (80x24): short headers ("f" the weighted objective) and columns.
    let narrow = area.width < 60;
    let (f, feasible) = if narrow {
        ("f", "feas")
    } else {
        ("weighted", "feasible")
    };
    let header = Row::new(vec![
        "w1".to_string(),
        "w2".to_string(),
        xn.clone(),
        yn.clone(),
        f.to_string(),
        feasible.to_string(),
        "set".to_string(),
    ])
    .style(theme.style(Role::Dim));
    let rows: Vec<Row> = rec
        .sweep
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            Row::new(vec![
                Cell::from(format!("{:.2}", p.weights[0])),
                Cell::from(format!("{:.2}", p.weights[1])),
                Cell::from(format!("{:.4}", p.objectives[0])),
                Cell::from(format!("{:.4}", p.objectives[1])),
                Cell::from(format!("{:.4}", p.objective)),
                super::optim::feasible_cell(p.feasible, theme),
                Cell::from(if rec.sweep.pareto.contains(&i) {
                    "Pareto"
                } else {
                    "-"
                }),
            ])
        })
        .collect();
    let table = Table::new(
        rows,
        [
            Constraint::Length(4),
            Constraint::Length(4),
            Constraint::Length(if narrow { 6 } else { 7 }),
            Constraint::Length(if narrow { 6 } else { 7 }),
            Constraint::Length(if narrow { 6 } else { 8 }),
            Constraint::Length(if narrow { 4 } else { 8 }),
            Constraint::Min(3),
        ],
    )
    .header(header)
    .block(Block::bordered().title("Weight pairs (Up/Down; a applies)"))
    .row_highlight_style(theme.highlight())
    .highlight_symbol(">");
    let mut state = TableState::default().with_selected(Some(app.optim.iteration));
    frame.render_stateful_widget(table, area, &mut state);
}
