//! The problem panel (`P`): the definition behind the values on screen (which problem, its
//! objective with its weights, the passages, every constraint explained with its value).

use super::{Role, Theme};
use crate::app::problem::panel;
use crate::app::App;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};
use ratatui::Frame;

/// Widest the panel gets, columns.
const MAX_W: u16 = 100;

/// Draws the panel over `area`.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let p = panel(app);
    let d = &p.definition;
    let dim = theme.style(Role::Dim);
    let mut lines = vec![
        Line::from(Span::styled(d.title.clone(), theme.style(Role::Mark))),
        Line::from(vec![Span::styled("values of: ", dim), Span::raw(p.source)]),
        Line::from(vec![
            Span::styled("objective: ", dim),
            Span::raw(d.objective.clone()),
        ]),
        Line::from(vec![
            Span::styled("passages: ", dim),
            Span::raw(d.passages.clone()),
        ]),
    ];
    if let Some(f) = p.objective {
        lines.push(Line::from(format!(
            "objective value {f:.3} (1 = the reference design)"
        )));
    }
    lines.push(Line::styled(
        format!("constraints ({}), met when g <= 1:", d.constraints.len()),
        dim,
    ));
    for ((name, what), v) in d.constraints.iter().zip(&p.values) {
        let (value, role) = match v {
            Some(g) if *g <= 1.0 => (format!("{g:.2}"), Role::Good),
            Some(g) => (format!("{g:.2} VIOLATED"), Role::Bad),
            None => ("-".into(), Role::Dim),
        };
        lines.push(Line::from(vec![
            Span::raw(format!("  {name}: ")),
            Span::styled(value, theme.style(role)),
            Span::styled(format!("  {what}"), dim),
        ]));
    }
    if let Some(note) = p.note {
        lines.push(Line::styled(note, theme.style(Role::Mark)));
    }
    let w = MAX_W.min(area.width.saturating_sub(2));
    // Rows the wrapped lines take (an upper bound: word wrapping may take one more per line).
    let inner_w = usize::from(w.saturating_sub(2)).max(1);
    let rows: usize = lines.iter().map(|l| l.width() / inner_w + 1).sum();
    let r = super::overlay::centered(area, w, rows as u16 + 2);
    frame.render_widget(Clear, r);
    let block = Block::bordered()
        .title("Problem: whose objective and constraints (P or Esc closes)")
        .border_style(theme.style(Role::Mark));
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(block),
        r,
    );
}
