//! The inspector's drawing: the line of values under the cursor above the pressure chart, the
//! cursor as a vertical line on the charts along x, and the numbers of every sample as a
//! table (`Enter`).

use super::{Role, Theme};
use crate::app::inspect::{body_name, sample, samples, Sample};
use crate::app::num::eng;
use crate::app::App;
use frogbench_models::geometry::BodyKind;
use frogbench_models::units::to_mm;
use ratatui::layout::{Constraint, Rect};
use ratatui::widgets::{Block, Clear, Paragraph, Row, Table, TableState, Wrap};
use ratatui::Frame;

/// The cursor's position, mm from TP, when the inspector is on.
pub fn cursor_x_mm(app: &App) -> Option<f64> {
    let i = app.inspect?;
    app.result.as_ref()?.x.get(i.index).map(|&x| to_mm(x))
}

/// Rows the inspector line needs at `width` (0 when the inspector is off).
pub fn line_rows(app: &App, width: u16) -> u16 {
    match app.inspect.and_then(|i| sample(app, i.index)) {
        Some(s) => (s.line().chars().count() as u16 + 2) / width.max(1) + 1,
        None => 0,
    }
}

/// The values under the cursor, wrapped over `area`.
pub fn line(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(s) = app.inspect.and_then(|i| sample(app, i.index)) else {
        return;
    };
    let n = samples(app);
    let at = app.inspect.map_or(0, |i| i.index + 1);
    frame.render_widget(
        Paragraph::new(format!("[{at}/{n}] {}", s.line()))
            .style(theme.style(Role::Selected))
            .wrap(Wrap { trim: true }),
        area,
    );
}

fn cell(v: Option<f64>) -> String {
    v.map_or("-".into(), eng)
}

fn of(s: &Sample, kind: BodyKind) -> Option<&crate::app::inspect::BodyValues> {
    s.bodies.iter().find(|b| b.kind == kind)
}

/// The numbers of every sample as a table over the screen, the cursor's row selected (Up/Down
/// move it; Enter or Esc closes).
pub fn table(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(ins) = app.inspect.filter(|i| i.table) else {
        return;
    };
    let rows: Vec<Row> = (0..samples(app))
        .filter_map(|i| sample(app, i))
        .map(|s| {
            let (n, w) = (of(&s, BodyKind::NoseRail), of(&s, BodyKind::WingRail));
            Row::new(vec![
                eng(s.x_mm),
                cell(n.and_then(|b| b.s_mpa)),
                cell(w.and_then(|b| b.s_mpa)),
                cell(n.and_then(|b| b.force_kn)),
                cell(w.and_then(|b| b.force_kn)),
                cell(s.w_sum_n),
                cell(n.and_then(|b| b.y_mm)),
                cell(s.vdbwn_mm),
                s.bodies
                    .iter()
                    .map(|b| body_name(b.kind))
                    .collect::<Vec<_>>()
                    .join(" "),
            ])
        })
        .collect();
    let header = Row::new(vec![
        "x mm", "S nose", "S wing", "F nose", "F wing", "W sum N", "y nose", "VDBWN", "contact",
    ])
    .style(theme.style(Role::Dim));
    let r = Rect {
        x: area.x + 1,
        y: area.y + 1,
        width: area.width.saturating_sub(2),
        height: area.height.saturating_sub(2),
    };
    frame.render_widget(Clear, r);
    let table = Table::new(
        rows,
        [
            Constraint::Length(6),
            Constraint::Length(7),
            Constraint::Length(7),
            Constraint::Length(6),
            Constraint::Length(6),
            Constraint::Length(7),
            Constraint::Length(6),
            Constraint::Length(6),
            Constraint::Min(4),
        ],
    )
    .header(header)
    .block(
        Block::bordered()
            .title("Numbers along x: S MPa, F kN, y and VDBWN mm (Up/Down, Enter closes)")
            .border_style(theme.style(Role::Mark)),
    )
    .row_highlight_style(theme.highlight())
    .highlight_symbol(">");
    let mut state = TableState::default().with_selected(Some(ins.index));
    frame.render_stateful_widget(table, r, &mut state);
}
