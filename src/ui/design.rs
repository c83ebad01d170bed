//! The design view: cross-sections and height profile on the left, the variables, the
//! grinding plan's totals (when the session has a measured crossing) and the objectives and
//! constraints on the right, contact pressure along x at the bottom.

use super::{along, grind, sections, Role, Theme};
use crate::app::{fields, App, Field};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Cell, Paragraph, Row, Table, TableState, Wrap};
use ratatui::Frame;

/// Below this many rows (of the view, without the tab and status lines) the design view takes
/// its compact layout (80x24): two sections and the variables on top, the objectives under the
/// variables, the height profile and the pressure under the sections.
const COMPACT_BELOW: u16 = 28;

/// Draws the design view into `area`.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    if area.height < COMPACT_BELOW {
        return draw_compact(frame, area, app, theme);
    }
    let bottom_h = if area.height >= 34 { 12 } else { 7 };
    let [top, bottom] =
        Layout::vertical([Constraint::Min(0), Constraint::Length(bottom_h)]).areas(area);
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(52), Constraint::Percentage(48)]).areas(top);
    let [secs, heights] =
        Layout::vertical([Constraint::Percentage(58), Constraint::Percentage(42)]).areas(left);
    sections::draw(frame, secs, app, theme);
    along::heights(frame, heights, app, theme);
    let n = app.fields().len() as u16 + 2;
    let [vars, plan, objs] = Layout::vertical([
        Constraint::Max(n.min(right.height * 2 / 5).max(4)),
        Constraint::Length(grind::totals_height(app, right.width)),
        Constraint::Min(0),
    ])
    .areas(right);
    fields_table(frame, vars, app, theme, VARIABLES_TITLE);
    grind::totals(frame, plan, app, theme);
    results_table(frame, objs, app, theme);
    contact_charts(frame, bottom, app, theme);
}

/// Titles of the variables table, longest first.
const VARIABLES_TITLE: &str = "Design variables (+/- fine, H/L coarse, Enter type)";

/// The compact layout: every variable and the objectives with the violated constraints in
/// the right half; two cross-sections, the height profile and the pressure in the left.
fn draw_compact(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(area);
    let n = (app.fields().len() as u16 + 2).min(right.height / 2);
    let [vars, plan, objs] = Layout::vertical([
        Constraint::Length(n),
        Constraint::Length(grind::totals_height(app, right.width)),
        Constraint::Min(0),
    ])
    .areas(right);
    fields_table(frame, vars, app, theme, VARIABLES_TITLE);
    grind::totals(frame, plan, app, theme);
    results_table(frame, objs, app, theme);
    // The grinding legend's row comes from the pressure chart.
    let legend = u16::from(app.grind.at_sections.iter().any(Option::is_some));
    let [secs, heights, bottom] = Layout::vertical([
        Constraint::Length(n.saturating_sub(2).max(7) + legend),
        Constraint::Length(6),
        Constraint::Min(0),
    ])
    .areas(left);
    sections::draw(frame, secs, app, theme);
    along::heights(frame, heights, app, theme);
    contact_charts(frame, bottom, app, theme);
}

/// S along x, and W beside it when the model gives it; the inspector's values above them.
fn contact_charts(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let rows = super::inspect::line_rows(app, area.width).min(area.height / 2);
    let [info, area] = Layout::vertical([Constraint::Length(rows), Constraint::Min(0)]).areas(area);
    super::inspect::line(frame, info, app, theme);
    if app.result.as_ref().is_some_and(|r| r.max_t_gamma.is_some()) {
        let [s, w] = Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
            .areas(area);
        along::contact(frame, s, app, theme, false);
        along::contact(frame, w, app, theme, true);
    } else {
        along::contact(frame, area, app, theme, false);
    }
}

/// Widths of the fields table's label, value and unit columns (the reference column takes
/// the rest).
const FIELD_WIDTHS: [u16; 3] = [17, 7, 5];

/// The editable fields of the view with their values and the reference values.
pub fn fields_table(frame: &mut Frame, area: Rect, app: &App, theme: &Theme, title: &str) {
    let reference = app.reference_session();
    let fs = app.fields();
    let refs: Vec<Option<String>> = fs
        .iter()
        .map(|f| {
            let v = (f.get)(&app.session).unwrap_or(f64::NAN);
            let r = (f.get)(reference).unwrap_or(f64::NAN);
            ((v - r).abs() > 1e-12).then(|| format!("ref {}", fields::format_value(f, r)))
        })
        .collect();
    // The reference column whole or not at all: a number cut short reads as another value.
    // Room: what the borders (2), the highlight (1), the label, value and unit columns and the
    // three spaces between the four columns leave.
    let fixed: u16 = FIELD_WIDTHS.iter().sum();
    let room = usize::from(area.width.saturating_sub(fixed + 2 + 1 + 3));
    let show_ref = refs.iter().flatten().all(|r| r.chars().count() <= room);
    let rows: Vec<Row> = fs
        .iter()
        .zip(&refs)
        .map(|(f, r): (&&Field, &Option<String>)| {
            let v = (f.get)(&app.session).unwrap_or(f64::NAN);
            let changed = r.is_some();
            Row::new(vec![
                Cell::from(f.label),
                Cell::from(fields::format_value(f, v)).style(if changed {
                    theme.style(Role::Nose)
                } else {
                    Default::default()
                }),
                Cell::from(f.unit),
                Cell::from(r.clone().filter(|_| show_ref).unwrap_or_default())
                    .style(theme.style(Role::Dim)),
            ])
        })
        .collect();
    let widths = FIELD_WIDTHS
        .into_iter()
        .map(Constraint::Length)
        .chain([Constraint::Min(0)]);
    let table = Table::new(rows, widths)
        .block(Block::bordered().title(super::fit::first_fitting(
            &[
                title.to_string(),
                title.replace(" (+/- fine, H/L coarse, Enter type)", " (+/- H/L Enter)"),
                title.split(" (").next().unwrap_or(title).to_string(),
            ],
            area.width.saturating_sub(2),
        )))
        .row_highlight_style(theme.highlight())
        .highlight_symbol(">")
        .highlight_spacing(ratatui::widgets::HighlightSpacing::Always);
    // Marked only when the selection is one of these fields (in the track view it may be a
    // sleeper of the other table).
    let mut state =
        TableState::default().with_selected((app.selected < fs.len()).then_some(app.selected));
    frame.render_stateful_widget(table, area, &mut state);
    super::hits::targets(area, 0, state.offset(), fs.len(), 0, app.view);
}

/// A value in its unit: 3 decimals for dimensionless ones (the objective), else 1.
fn fmt(v: Option<f64>, scale: f64, unit: &str) -> String {
    let d = if unit.is_empty() { 3 } else { 1 };
    v.map_or("-".into(), |v| format!("{:.d$}", v * scale))
}

/// Objectives (value, reference, change) and constraints (g, reference g, status), the
/// violated constraints first and marked "VIOLATED".
fn results_table(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let stale = app.result_is_stale() || app.design_error.is_some();
    let violated = app.constraints.iter().filter(|c| !c.feasible).count();
    let model = app.result.as_ref().map_or("quasi-static", |r| r.model);
    // The states first, so that a narrow title still shows them.
    let mut title = Vec::new();
    if stale && app.result.is_some() {
        title.push(Span::styled("STALE ", theme.style(Role::Bad)));
    }
    if violated > 0 {
        title.push(Span::styled(
            format!("{violated} VIOLATED "),
            theme.style(Role::Bad),
        ));
    }
    let used: usize = title.iter().map(|s| s.content.chars().count()).sum();
    let room = area.width.saturating_sub(2 + used as u16);
    // The constraints are those of the crossing simulated: say so when it is not the design.
    let of = if app.simulated.is_measured() {
        " of the measured crossing"
    } else {
        ""
    };
    // Whose values: the session's own run, with its weights when the model has an objective.
    let w = app
        .objectives
        .first()
        .filter(|o| o.name == "objective" && o.value.is_some())
        .map_or(String::new(), |_| {
            let w = app.session.run.objective_weights;
            format!(", w {:.2}/{:.2}", w[0], w[1])
        });
    let mut titles = vec![
        format!("Session run ({model}{w}) vs reference, constraints{of}"),
        format!("Session run ({model}{w}) vs reference, constraints"),
        format!("Session run ({model}{w}) vs ref."),
    ];
    if !w.is_empty() {
        titles.push(format!("Session run ({}) vs ref.", &w[2..]));
    }
    titles.extend(["Session run vs ref.".into(), "Session run".into()]);
    title.push(Span::raw(super::fit::first_fitting(&titles, room)));
    let block = Block::bordered().title(Line::from(title));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let mut area = inner;
    if let Some(from) = crate::app::problem::applied_caption(app) {
        let (text, h) = super::fit::wrapped(&from, usize::from(area.width.max(1)));
        let [c, rest] =
            Layout::vertical([Constraint::Length(h.min(3)), Constraint::Min(0)]).areas(area);
        frame.render_widget(Paragraph::new(text).style(theme.style(Role::Dim)), c);
        area = rest;
    }
    if let Some(why) = &app.design_error {
        let lines = (why.len() as u16 + 9) / area.width.max(1) + 1;
        let [e, rest] =
            Layout::vertical([Constraint::Length(lines.min(4)), Constraint::Min(0)]).areas(area);
        frame.render_widget(
            Paragraph::new(format!("INVALID: {why}"))
                .style(theme.style(Role::Bad))
                .wrap(Wrap { trim: true }),
            e,
        );
        area = rest;
    }
    let dim = |s: ratatui::style::Style| if stale { theme.style(Role::Dim) } else { s };
    // Narrow (80x24): no reference column (the change is against it), labels wrapped.
    let narrow = area.width < 44;
    let label_w = if narrow {
        area.width.saturating_sub(17).max(8)
    } else {
        area.width.saturating_sub(25).max(8)
    };
    let fit_row = |cells: Vec<Cell<'static>>, label: String| {
        let (text, h) = super::fit::wrapped(&label, usize::from(label_w));
        let mut cells = cells;
        if narrow {
            cells.remove(1);
        }
        let mut all = vec![Cell::from(text)];
        all.extend(cells);
        Row::new(all).height(h)
    };
    let header = fit_row(
        vec![Cell::from("value"), Cell::from("ref"), Cell::from("change")],
        String::new(),
    )
    .style(theme.style(Role::Dim));
    let objectives = app
        .objectives
        .iter()
        .filter(|o| o.value.is_some() || o.reference.is_some())
        .map(|o| {
            fit_row(
                vec![
                    Cell::from(fmt(o.value, o.scale, o.unit)),
                    Cell::from(fmt(o.reference, o.scale, o.unit)),
                    Cell::from(o.change().map_or("-".into(), |c| {
                        let d = if o.unit.is_empty() { 3 } else { 1 };
                        format!("{c:+.d$}")
                    })),
                ],
                format!("{} {}", o.name, o.unit),
            )
            .style(dim(Default::default()))
        });
    let refs = &app.reference_constraints;
    let mut cons: Vec<_> = app.constraints.iter().collect();
    cons.sort_by(|a, b| {
        a.feasible
            .cmp(&b.feasible)
            .then(b.value.total_cmp(&a.value))
    });
    let row = |c: &frogbench_models::geometry::Constraint| {
        let r = refs.iter().find(|r| r.name == c.name).map(|r| r.value);
        let (status, role) = if c.feasible {
            ("ok", Role::Good)
        } else {
            ("VIOLATED", Role::Bad)
        };
        let name = c.name.strip_prefix("crossing.").unwrap_or(&c.name);
        fit_row(
            vec![
                Cell::from(format!("{:.2}", c.value)),
                Cell::from(r.map_or("-".into(), |r| format!("{r:.2}"))),
                Cell::from(status).style(theme.style(role)),
            ],
            format!("g {name}"),
        )
    };
    // Violated constraints first (on a small screen they matter most), then the model's
    // weighted objective and its own constraints (the dynamic ones), the other objectives,
    // then the satisfied geometric constraints.
    let (bad, good): (Vec<_>, Vec<_>) = cons.into_iter().partition(|c| !c.feasible);
    let of_model = |c: &&frogbench_models::geometry::Constraint| {
        app.result
            .as_ref()
            .is_some_and(|r| r.model_constraints.iter().any(|m| m.name == c.name))
    };
    let (model_good, geo_good): (Vec<_>, Vec<_>) = good.into_iter().partition(of_model);
    let mut objectives: Vec<Row> = objectives.collect();
    let weighted = app
        .objectives
        .first()
        .filter(|o| o.name == "objective" && o.value.is_some())
        .map(|_| objectives.remove(0));
    // Narrow: the objectives before the model's satisfied constraints (fewer rows fit).
    let (model_first, model_after) = if narrow {
        (Vec::new(), model_good)
    } else {
        (model_good, Vec::new())
    };
    let rows: Vec<Row> = std::iter::once(header)
        .chain(bad.into_iter().map(row))
        .chain(weighted)
        .chain(model_first.into_iter().map(row))
        .chain(objectives)
        .chain(model_after.into_iter().map(row))
        .chain(geo_good.into_iter().map(row))
        .collect();
    let widths: &[Constraint] = if narrow {
        &[
            Constraint::Length(label_w),
            Constraint::Length(7),
            Constraint::Length(8),
        ]
    } else {
        &[
            Constraint::Length(label_w),
            Constraint::Length(7),
            Constraint::Length(7),
            Constraint::Length(8),
        ]
    };
    let table = Table::new(rows, widths.to_vec()).column_spacing(1);
    frame.render_widget(table, area);
}
