//! The help overlay (`?`): the current view's keys first, under the view's name, then the
//! keys of every view, then, as far as they fit, the keys of the modes the view opens (its
//! inspector, the prompts): all read from the key table.

use super::{Role, Theme};
use crate::app::keys::{bindings_of, Mode, Scope};
use crate::app::View;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};
use ratatui::Frame;

/// The view's name as the help titles its keys.
pub fn view_name(v: View) -> &'static str {
    match v {
        View::Design => "Design view",
        View::Track => "Track view",
        View::Optimisation => "Optimisation view",
    }
}

/// A heading and its rows (keys, what they do).
type Group = (String, Vec<(String, &'static str)>);

fn group(title: String, scope: Scope) -> Group {
    let rows = bindings_of(&[scope])
        .map(|b| (b.keys_label(), b.help))
        .collect();
    (title, rows)
}

/// The groups of the help of view `v`: required (the view's, the global keys) and optional
/// ones, in this order.
pub fn groups(v: View) -> (Vec<Group>, Vec<Group>) {
    let required = vec![
        group(view_name(v).into(), Scope::View(v)),
        group("Every view".into(), Scope::Global),
    ];
    let mut modes = vec![Mode::Text, Mode::List];
    if v == View::Design {
        modes.insert(0, Mode::Inspect);
    }
    let optional = modes
        .into_iter()
        .map(|m| {
            let t = m.title();
            let mut title = t[..1].to_uppercase();
            title.push_str(&t[1..]);
            group(title, Scope::Mode(m))
        })
        .collect();
    (required, optional)
}

fn rows_of(g: &Group) -> usize {
    g.1.len() + 1
}

/// Draws the help of the current view in `area`, in as many columns as it needs (at most
/// three, each at least 38 wide); optional groups are added whole while they fit.
pub fn draw(frame: &mut Frame, area: Rect, view: View, theme: &Theme) {
    let fit = usize::from(area.height.saturating_sub(2)).max(1);
    let max_cols = (usize::from(area.width) / 38).clamp(1, 3);
    let (mut shown, optional) = groups(view);
    let mut total: usize = shown.iter().map(rows_of).sum();
    for g in optional {
        if total + rows_of(&g) <= fit * max_cols {
            total += rows_of(&g);
            shown.push(g);
        }
    }
    let cols = total.div_ceil(fit).clamp(1, max_cols);
    let per = total.div_ceil(cols);
    let key_w = shown
        .iter()
        .flat_map(|g| g.1.iter().map(|r| r.0.chars().count()))
        .max()
        .unwrap_or(0)
        .min(16)
        + 1;
    let col_w = key_w + 34;
    let w = ((col_w * cols) as u16 + 2).min(area.width);
    let [v] = Layout::vertical([Constraint::Length((per as u16 + 2).min(area.height))])
        .flex(Flex::Center)
        .areas(area);
    let [r] = Layout::horizontal([Constraint::Length(w)])
        .flex(Flex::Center)
        .areas(v);
    frame.render_widget(Clear, r);
    let block = Block::bordered()
        .title(format!("Keys: {} (? or Esc closes)", view_name(view)))
        .border_style(theme.style(Role::Mark));
    let inner = block.inner(r);
    frame.render_widget(block, r);
    let heading = theme.style(Role::Mark).add_modifier(Modifier::BOLD);
    let lines: Vec<Line> = shown
        .iter()
        .flat_map(|(title, rows)| {
            std::iter::once(Line::styled(title.clone(), heading)).chain(rows.iter().map(
                move |(k, h)| {
                    Line::from(vec![
                        Span::raw(format!("{k:<key_w$}")),
                        Span::raw(h.to_string()),
                    ])
                },
            ))
        })
        .collect();
    let parts = Layout::horizontal(vec![Constraint::Ratio(1, cols as u32); cols]).split(inner);
    for (chunk, a) in lines.chunks(per).zip(parts.iter()) {
        frame.render_widget(Paragraph::new(chunk.to_vec()), *a);
    }
}
