//! The optimisation view: the stored histories (top), the best objective and the largest
//! constraint of the best point per iteration (chart, left), the iteration table (right) and
//! the selected iteration's best point (bottom).

use super::{Role, Theme};
use crate::app::optim::{best_max_constraint, evaluations, termination, LIVE};
use crate::app::App;
use frogbench_models::units;
use frogbench_optim::History;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{
    Axis, Block, Cell, Chart, Dataset, GraphType, Paragraph, Row, Table, TableState, Wrap,
};
use ratatui::Frame;

/// The optimisation view.
pub fn draw_optimisation(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let [run_line, area] =
        Layout::vertical([Constraint::Length(1), Constraint::Min(0)]).areas(area);
    frame.render_widget(run_status(app, theme, run_line.width), run_line);
    let o = &app.optim;
    if o.entries.is_empty() {
        let text = vec![
            Line::from("No optimisation history in this session."),
            Line::from(""),
            Line::from(
                "g runs the chosen problem here (p chooses); `frogbench optimise --save` \
                 stores its histories in the session ([[history]]); O opens a history file \
                 (TOML) by path.",
            ),
        ];
        frame.render_widget(
            Paragraph::new(text)
                .wrap(Wrap { trim: true })
                .block(Block::bordered().title("Optimisation histories")),
            area,
        );
        return;
    }
    let rows = history_rows(app, theme, area.width);
    // Borders and header, then the rows by their heights (a wrapped row is two lines), up to
    // a third of the view; always room for the selected row.
    let all: u16 = rows.iter().map(|r| r.1).sum();
    let selected_h = rows.get(o.selected).map_or(1, |r| r.1);
    let list_h = (all + 3).min(area.height / 3).max(selected_h + 3).max(4);
    let [list, mid, detail] = Layout::vertical([
        Constraint::Length(list_h),
        Constraint::Min(0),
        Constraint::Length(4),
    ])
    .areas(area);
    histories(frame, list, app, rows, theme);
    let Some(h) = o.history() else {
        let why = o
            .entries
            .get(o.selected)
            .and_then(|e| e.history.as_ref().err())
            .cloned()
            .unwrap_or_default();
        frame.render_widget(
            Paragraph::new(format!("UNREADABLE history: {why}"))
                .style(theme.style(Role::Bad))
                .wrap(Wrap { trim: true })
                .block(Block::bordered()),
            mid,
        );
        return;
    };
    match o.entries.get(o.selected).and_then(|e| e.sweep.as_ref()) {
        Some(rec) => super::sweep::draw_sweep(frame, mid, app, rec, theme),
        None => {
            let [chart, table] =
                Layout::horizontal([Constraint::Percentage(40), Constraint::Percentage(60)])
                    .areas(mid);
            progress_chart(frame, chart, app, h, theme);
            iterations(frame, table, app, h, theme);
        }
    }
    details(frame, detail, app, h, theme);
}

/// One line: the running optimisation's progress, or the problem the start key would run.
fn run_status(app: &App, theme: &Theme, width: u16) -> Paragraph<'static> {
    let o = &app.optim;
    match &o.running {
        Some(r) => {
            let best = r.best.map_or("-".to_string(), |(f, feasible)| {
                format!(
                    "{f:.4} {}",
                    if feasible { "feasible" } else { "INFEASIBLE" }
                )
            });
            let state = if r.stopping { "STOPPING" } else { "RUNNING" };
            Paragraph::new(format!(
                " {state} {} start {}/{}: {} it., {} evals, best {best}  g stops",
                r.problem,
                r.start.max(1),
                r.starts,
                r.iterations,
                r.evaluations
            ))
            .style(theme.style(Role::Mark))
        }
        None => {
            let text = format!(
                " Run: {}, MAM {}",
                crate::app::choice_label(o.problem, o.variant),
                crate::app::views::start_label(app)
            );
            // The keys when they fit (the help lists them anyway).
            let keys = "   g start, p problem, f start";
            let fits = text.chars().count() + keys.len() <= usize::from(width);
            Paragraph::new(if fits { text + keys } else { text }).style(theme.style(Role::Dim))
        }
    }
}

/// The rows of the histories table at the view's width `width`, each with its height in
/// lines (the problem and the source wrap, not cut, when narrow).
/// Widths of the history table's columns before "from" (method, problem, iterations,
/// evaluations, termination) in a table `width` wide: short headers when narrow.
fn fixed_widths(width: u16) -> [u16; 5] {
    let narrow = width < 100;
    [
        7,
        16,
        if narrow { 5 } else { 10 },
        if narrow { 6 } else { 11 },
        14,
    ]
}

/// Width of the "from" column in a table `width` wide: what the borders (2), the highlight
/// symbol (1), the fixed columns and the spaces between the six columns (5) leave.
fn from_width(width: u16) -> u16 {
    let fixed: u16 = fixed_widths(width).iter().sum();
    width.saturating_sub(fixed + 2 + 1 + 5).max(8)
}

fn history_rows(app: &App, theme: &Theme, width: u16) -> Vec<(Row<'static>, u16)> {
    app.optim
        .entries
        .iter()
        .map(|e| match &e.history {
            Ok(h) => {
                // Wrapped, not cut: "semi-ellipse sweep", "session #1 start 1/1".
                let from_w = usize::from(from_width(width));
                let (problem, a) = super::fit::wrapped(&h.problem, 16);
                let (from, b) = super::fit::wrapped(&e.source, from_w.max(8));
                let lines = a.max(b);
                let row = Row::new(vec![
                    Cell::from(h.method.clone()),
                    Cell::from(problem),
                    Cell::from(h.iterations.len().to_string()),
                    Cell::from(evaluations(h).to_string()),
                    Cell::from(if e.source.starts_with(LIVE) {
                        "running".to_string()
                    } else if e.sweep.is_some() {
                        "weight sweep".to_string()
                    } else {
                        termination(h)
                    }),
                    Cell::from(from),
                ])
                .height(lines);
                (row, lines)
            }
            Err(_) => (
                Row::new(vec![
                    Cell::from("UNREADABLE").style(theme.style(Role::Bad)),
                    Cell::from(""),
                    Cell::from(""),
                    Cell::from(""),
                    Cell::from(""),
                    Cell::from(e.source.clone()),
                ]),
                1,
            ),
        })
        .collect()
}

fn histories(
    frame: &mut Frame,
    area: Rect,
    app: &App,
    rows: Vec<(Row<'static>, u16)>,
    theme: &Theme,
) {
    // Narrow (80 columns): short headers, so that the source ("session #1 start 2") fits.
    let narrow = area.width < 100;
    let (it, ev) = if narrow {
        ("iters", "evals")
    } else {
        ("iterations", "evaluations")
    };
    let header = Row::new(vec!["method", "problem", it, ev, "termination", "from"])
        .style(theme.style(Role::Dim));
    let heights: Vec<u16> = rows.iter().map(|r| r.1).collect();
    let rows = rows.into_iter().map(|r| r.0);
    let widths = fixed_widths(area.width)
        .into_iter()
        .map(Constraint::Length)
        .chain([Constraint::Min(from_width(area.width))]);
    let table = Table::new(rows, widths)
        .header(header)
        .block(Block::bordered().title("Optimisation histories ([ ] choose, O open a file)"))
        .row_highlight_style(theme.highlight())
        .highlight_symbol(">");
    let mut state = TableState::default().with_selected(Some(app.optim.selected));
    frame.render_stateful_widget(table, area, &mut state);
    super::hits::histories(area, state.offset(), &heights);
}

fn progress_chart(frame: &mut Frame, area: Rect, app: &App, h: &History, theme: &Theme) {
    let obj: Vec<(f64, f64)> = h
        .iterations
        .iter()
        .enumerate()
        .filter(|(_, r)| r.best_objective.is_finite())
        .map(|(i, r)| (i as f64, r.best_objective))
        .collect();
    let g: Vec<(f64, f64)> = (0..h.iterations.len())
        .filter_map(|i| best_max_constraint(h, i).map(|g| (i as f64, g)))
        .filter(|p| p.1.is_finite())
        .collect();
    let ys = obj.iter().chain(&g).map(|p| p.1);
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))
    } else if lo.is_finite() {
        (lo - 0.5, lo + 0.5)
    } else {
        (0.0, 1.0)
    };
    let sel = app.optim.iteration as f64;
    let cursor = [(sel, lo), (sel, hi)];
    let n = (h.iterations.len().max(2) - 1) as f64;
    let data = vec![
        Dataset::default()
            .name("best objective")
            .marker(theme.marker)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Nose))
            .data(&obj),
        Dataset::default()
            .name("max g of best")
            .marker(theme.marker)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Wing))
            .data(&g),
        Dataset::default()
            .marker(theme.marker)
            .graph_type(GraphType::Line)
            .style(theme.style(Role::Selected))
            .data(&cursor),
    ];
    let chart = Chart::new(data)
        .block(Block::bordered().title("best obj., max g; | selected"))
        .legend_position(Some(ratatui::widgets::LegendPosition::TopRight))
        .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)))
        .x_axis(
            Axis::default()
                .bounds([0.0, n])
                .labels(vec!["0".to_string(), format!("{n:.0}")]),
        )
        .y_axis(
            Axis::default()
                .bounds([lo, hi])
                .labels(vec![format!("{lo:.2}"), format!("{hi:.2}")]),
        );
    frame.render_widget(chart, area);
}

fn iterations(frame: &mut Frame, area: Rect, app: &App, h: &History, theme: &Theme) {
    let header = Row::new(vec![
        "it",
        "evals",
        "best obj",
        "feasible",
        "size",
        // "at bound": the variables at a side limit (h+ upper, t- lower).
        if area.width < 60 {
            "at bound"
        } else {
            "active limits"
        },
    ])
    .style(theme.style(Role::Dim));
    let rows: Vec<Row> = h
        .iterations
        .iter()
        .map(|r| {
            Row::new(vec![
                Cell::from(r.iteration.to_string()),
                Cell::from(r.evaluations.to_string()),
                Cell::from(format!("{:.4}", r.best_objective)),
                feasible_cell(r.best_feasible, theme),
                Cell::from(format!("{:.3}", r.size)),
                Cell::from(if r.active_move_limits.is_empty() {
                    "-".to_string()
                } else {
                    r.active_move_limits.join(" ")
                }),
            ])
        })
        .collect();
    let table = Table::new(
        rows,
        [
            Constraint::Length(3),
            Constraint::Length(5),
            Constraint::Length(8),
            Constraint::Length(8),
            Constraint::Length(5),
            Constraint::Min(6),
        ],
    )
    .header(header)
    .block(Block::bordered().title("Iterations (Up/Down, H/L by 10)"))
    .row_highlight_style(theme.highlight())
    .highlight_symbol(">");
    let mut state = TableState::default().with_selected(Some(app.optim.iteration));
    frame.render_stateful_widget(table, area, &mut state);
    super::hits::iterations(area, state.offset(), h.iterations.len());
}

fn details(frame: &mut Frame, area: Rect, app: &App, h: &History, theme: &Theme) {
    let Some(r) = app.optim.record() else {
        frame.render_widget(
            Paragraph::new("no iterations").block(Block::bordered()),
            area,
        );
        return;
    };
    let x: Vec<String> = h
        .variables
        .iter()
        .zip(&r.best_x)
        .map(|(v, x)| match units::edge_unit(&v.unit) {
            (_, "") => format!("{} {x:.3}", v.name),
            // Lengths are kept in m; engineers read them in mm.
            (k, u) => format!("{} {:.3} {u}", v.name, x * k),
        })
        .collect();
    let g = best_max_constraint(h, app.optim.iteration).map_or("-".into(), |g| format!("{g:.3}"));
    let decision = r.decision.as_ref().map_or("-".into(), |d| format!("{d:?}"));
    let text = vec![
        Line::from(format!("best x: {}", x.join(", "))),
        Line::styled(
            format!(
                "max g {g}, violation {:.3}, decision {decision}; a: apply it, P: its problem",
                r.best_violation
            ),
            Style::default(),
        ),
    ];
    frame.render_widget(
        Paragraph::new(text)
            .wrap(Wrap { trim: true })
            .block(
                Block::bordered().title(match h.problem.strip_suffix(" sweep") {
                    Some(p) => format!("Weight pair {} of the {p} sweep", r.iteration + 1),
                    None => format!("Iteration {} of {}", r.iteration, h.problem),
                }),
            )
            .style(if r.best_feasible {
                Style::default()
            } else {
                theme.style(Role::Bad)
            }),
        area,
    );
}

/// "yes" (good) or "NO" (bad): a point's feasibility in a table.
pub(super) fn feasible_cell(feasible: bool, theme: &Theme) -> Cell<'static> {
    let (text, role) = if feasible {
        ("yes", Role::Good)
    } else {
        ("NO", Role::Bad)
    };
    Cell::from(text).style(theme.style(role))
}
