//! The key bar: one line at the bottom with the keys of what takes them now (the view, or a
//! mode: a prompt, a dialog, the inspector, an overlay), read from the key table. Entries go
//! shortest first; one that does not fit the width is left out, never wrapped or cut. In a
//! view `? help` always shows, at the right end.

use super::{Role, Theme};
use crate::app::keys::{active_scopes, bindings_of, Scope};
use crate::app::{Action, App};
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use ratatui::Frame;

/// Columns between two entries.
const GAP: usize = 2;

/// One entry: the keys as written on the bar and the short label.
type Entry = (&'static str, &'static str);

fn width(e: &Entry) -> usize {
    e.0.chars().count() + 1 + e.1.chars().count()
}

/// The entries that apply now, in groups (the view's or mode's, then the global ones), and
/// the entry kept at the right end (`? help` in a view).
fn groups(app: &App) -> (Vec<Vec<Entry>>, Option<Entry>) {
    let mut pinned = None;
    let groups = active_scopes(app)
        .iter()
        .map(|s| {
            bindings_of(std::slice::from_ref(s))
                .filter_map(|b| {
                    let e = b.bar?;
                    let help = *s == Scope::Global
                        && matches!(b.does, crate::app::keys::Does::Act(Action::ToggleHelp));
                    if help {
                        pinned = Some(e);
                        return None;
                    }
                    Some(e)
                })
                .collect()
        })
        .collect();
    (groups, pinned)
}

/// The entries shown in `width` columns: each group shortest first (the table's order among
/// equals), those that do not fit left out; and the pinned entry.
pub fn shown(app: &App, width: usize) -> (Vec<Entry>, Option<Entry>) {
    let (groups, pinned) = groups(app);
    let mut room = width.saturating_sub(1); // the leading space
    if let Some(p) = &pinned {
        room = room.saturating_sub(self::width(p) + GAP);
    }
    let mut out = Vec::new();
    for mut g in groups {
        g.sort_by_key(self::width);
        for e in g {
            let need = self::width(&e) + if out.is_empty() { 0 } else { GAP };
            if need <= room {
                room -= need;
                out.push(e);
            }
        }
    }
    (out, pinned)
}

/// Draws the key bar in `area` (one line).
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let (entries, pinned) = shown(app, usize::from(area.width));
    let (key, label) = (theme.style(Role::Mark), theme.style(Role::Dim));
    let mut spans = vec![Span::raw(" ")];
    let mut used = 1;
    for (i, e) in entries.iter().enumerate() {
        if i > 0 {
            spans.push(Span::raw(" ".repeat(GAP)));
            used += GAP;
        }
        spans.push(Span::styled(e.0, key));
        spans.push(Span::styled(format!(" {}", e.1), label));
        used += width(e);
    }
    if let Some(p) = pinned {
        let pad = usize::from(area.width).saturating_sub(used + width(&p));
        spans.push(Span::raw(" ".repeat(pad)));
        spans.push(Span::styled(p.0, key));
        spans.push(Span::styled(format!(" {}", p.1), label));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}
