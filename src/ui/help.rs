//! The help overlay (`?`): the current view's keys first, under the view's name, then the
//! keys of every view, then, as far as they fit, the keys of the modes the view opens (its
//! inspector, the prompts): all read from the key table.

use super::{Role, Theme};
use crate::app::keys::{bindings_of, Mode, Scope};
use crate::app::View;
use ratatui::layout::{Constraint, Layout, Rect};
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

/// The help's lines as (keys, text) rows, `None` keys for a heading.
type Lines = Vec<(Option<String>, String)>;

fn lines_of(groups: &[Group]) -> Lines {
    groups
        .iter()
        .flat_map(|(title, rows)| {
            std::iter::once((None, title.clone()))
                .chain(rows.iter().map(|(k, h)| (Some(k.clone()), h.to_string())))
        })
        .collect()
}

/// The key column's width of each column of `lines` split into `cols` columns of `per` rows,
/// if every row fits `col_w` columns whole.
fn key_widths(lines: &Lines, per: usize, col_w: usize) -> Option<Vec<usize>> {
    lines
        .chunks(per.max(1))
        .map(|chunk| {
            let key_w = chunk
                .iter()
                .filter_map(|(k, _)| k.as_ref().map(|k| k.chars().count() + 1))
                .max()
                .unwrap_or(0);
            let fits = chunk.iter().all(|(k, h)| {
                let k = if k.is_some() { key_w } else { 0 };
                k + h.chars().count() <= col_w
            });
            fits.then_some(key_w)
        })
        .collect()
}

/// Draws the help of the current view in `area`, in as many columns as it needs (at most
/// three, each at least 38 wide); optional groups are added whole while every row still
/// fits whole.
pub fn draw(frame: &mut Frame, area: Rect, view: View, theme: &Theme) {
    let fit = usize::from(area.height.saturating_sub(2)).max(1);
    let inner_w = usize::from(area.width.saturating_sub(2));
    let max_cols = (inner_w / 38).clamp(1, 3);
    let (required, optional) = groups(view);
    // The most optional groups that fit, else the required ones alone.
    let layout = (0..=optional.len()).rev().find_map(|n| {
        let mut shown = required.clone();
        shown.extend(optional[..n].iter().cloned());
        let lines = lines_of(&shown);
        let cols = lines.len().div_ceil(fit).clamp(1, max_cols);
        let per = lines.len().div_ceil(cols);
        let fits_height = per <= fit || n == 0;
        let widths = key_widths(&lines, per, inner_w / cols)?;
        fits_height.then_some((lines, cols, per, widths))
    });
    let (lines, cols, per, widths) = layout.unwrap_or_else(|| {
        let lines = lines_of(&required);
        let per = lines.len().div_ceil(max_cols);
        (lines, max_cols, per, vec![12; max_cols])
    });
    let col_w = lines
        .chunks(per.max(1))
        .zip(&widths)
        .map(|(c, k)| {
            c.iter()
                .map(|(_, h)| k + h.chars().count())
                .max()
                .unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
        .max(36);
    let w = ((col_w * cols) as u16 + 2).min(area.width);
    let r = super::overlay::centered(area, w, per as u16 + 2);
    frame.render_widget(Clear, r);
    let block = Block::bordered()
        .title(format!("Keys: {} (? or Esc closes)", view_name(view)))
        .border_style(theme.style(Role::Mark));
    let inner = block.inner(r);
    frame.render_widget(block, r);
    let heading = theme.style(Role::Mark).add_modifier(Modifier::BOLD);
    let parts = Layout::horizontal(vec![Constraint::Ratio(1, cols as u32); cols]).split(inner);
    for ((chunk, a), &key_w) in lines.chunks(per.max(1)).zip(parts.iter()).zip(&widths) {
        let text: Vec<Line> = chunk
            .iter()
            .map(|(k, h)| match k {
                None => Line::styled(h.clone(), heading),
                Some(k) => Line::from(vec![
                    Span::raw(format!("{k:<key_w$}")),
                    Span::raw(h.clone()),
                ]),
            })
            .collect();
        frame.render_widget(Paragraph::new(text), *a);
    }
}
