//! Overlays: the prompts and dialogs, and the message log (the help overlay is in `help`).

use super::{Role, Theme};
use crate::app::{App, Prompt};
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};
use ratatui::Frame;

/// The rectangle `w` x `h` (cut to `area`) in the middle of `area`.
pub(super) fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let [v] = Layout::vertical([Constraint::Length(h.min(area.height))])
        .flex(Flex::Center)
        .areas(area);
    let [r] = Layout::horizontal([Constraint::Length(w.min(area.width))])
        .flex(Flex::Center)
        .areas(v);
    r
}

/// Width of the prompt box, columns.
const PROMPT_W: u16 = 70;

/// The input line of a text prompt: `> ` and the part of the text around the cursor
/// (scrolled so that the cursor shows; `<` when the start is hidden), the cursor as a reversed
/// cell, the pre-filled text underlined while it is selected, then `suffix` (a unit).
fn input_line<'a>(text: &str, app: &App, width: u16, suffix: &str, theme: &Theme) -> Line<'a> {
    let l = &app.line;
    let room = usize::from(width).saturating_sub(4 + suffix.chars().count());
    let (start, shown) = l.window(text, room);
    let head = if start > 0 { "<" } else { ">" };
    let cursor = l.cursor.min(text.chars().count()) - start;
    let before: String = shown.chars().take(cursor).collect();
    let at: String = shown.chars().skip(cursor).take(1).collect();
    let after: String = shown.chars().skip(cursor + 1).collect();
    let rev = ratatui::style::Style::default().add_modifier(ratatui::style::Modifier::REVERSED);
    let sel = if l.selected {
        theme
            .style(Role::Selected)
            .add_modifier(ratatui::style::Modifier::UNDERLINED)
    } else {
        ratatui::style::Style::default()
    };
    Line::from(vec![
        Span::raw(format!("{head} ")),
        Span::styled(before, sel),
        Span::styled(if at.is_empty() { " ".into() } else { at }, rev),
        Span::styled(after, sel),
        Span::raw(format!(" {suffix}")),
    ])
}

/// The prompt overlay.
pub fn prompt(frame: &mut Frame, area: Rect, p: &Prompt, app: &App, theme: &Theme) {
    let w = PROMPT_W.min(area.width).saturating_sub(2);
    let input = |text: &str, suffix: &str| input_line(text, app, w, suffix, theme);
    let (title, lines): (String, Vec<Line>) = match p {
        Prompt::Value { target, text, .. } => (
            format!("Value of {}", target.name()),
            vec![input(text, target.unit())],
        ),
        Prompt::HistoryFile { text } => (
            "Open optimisation histories (path of a session or history file)".into(),
            vec![input(text, "")],
        ),
        Prompt::Sections { text } => (
            "Cross-sections, mm from TP (4 numbers)".into(),
            vec![input(text, "")],
        ),
        Prompt::Export { text } => (
            "Export templates: path ending .csv .dxf .svg or .slcs (Enter writes)".into(),
            vec![
                input(text, ""),
                Line::from(
                    "nose and wing rail at the default sections (300, 600, 900 mm and the \
                     control sections after TP), as frogbench export; .slcs: the whole crossing",
                ),
            ],
        ),
        Prompt::SaveAs { text } => (
            format!("Save as (in {})", app.sessions_dir.display()),
            vec![input(text, "")],
        ),
        Prompt::Open { files, selected } => {
            let lines = files
                .iter()
                .enumerate()
                .map(|(i, f)| {
                    let name = f
                        .file_name()
                        .map_or_else(|| f.display().to_string(), |n| n.to_string_lossy().into());
                    if i == *selected {
                        Line::styled(format!("> {name}"), theme.highlight())
                    } else {
                        Line::from(format!("  {name}"))
                    }
                })
                .collect();
            ("Open session (Enter opens, Esc cancels)".into(), lines)
        }
        p @ (Prompt::Restore { .. }
        | Prompt::Locked { .. }
        | Prompt::ExternalConflict { .. }
        | Prompt::SaveConflict { .. }) => super::dialogs::lines(p, app),
        Prompt::ConfirmOverwrite { path, .. } => (
            "Overwrite?".into(),
            vec![Line::from(format!(
                "{} exists: overwrite? y/n (n or any other key: back to the name)",
                path.display()
            ))],
        ),
        Prompt::ConfirmOpen { path } => (
            "Open another session".into(),
            vec![
                Line::from(format!(
                    "There are unsaved changes. Open {}?",
                    path.file_name().map_or_else(
                        || path.display().to_string(),
                        |n| n.to_string_lossy().into()
                    )
                )),
                Line::from("s = save them, then open   d = discard them and open"),
                Line::from("Esc = stay (nothing is lost)"),
            ],
        ),
        Prompt::ConfirmQuit => (
            "Quit".into(),
            vec![Line::from(
                "There are unsaved changes. Quit anyway? y = quit, n = stay",
            )],
        ),
    };
    // Rows of the wrapped lines inside the box.
    let inner = PROMPT_W.min(area.width).saturating_sub(2).max(1) as usize;
    let rows: usize = lines.iter().map(|l| l.width().div_ceil(inner).max(1)).sum();
    let h = rows as u16 + 2;
    let r = centered(area, PROMPT_W, h.min(area.height.saturating_sub(2)));
    frame.render_widget(Clear, r);
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: false }).block(
            Block::bordered()
                .title(title)
                .border_style(theme.style(Role::Selected)),
        ),
        r,
    );
}

/// The message log: every message with its time (UTC), newest at the bottom, in full
/// (wrapped); Up/Down scroll.
pub fn log(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let r = centered(
        area,
        area.width.saturating_sub(4),
        area.height.saturating_sub(2),
    );
    frame.render_widget(Clear, r);
    let up = app.log_view.unwrap_or(0);
    let block = Block::bordered()
        .title(format!(
            "Message log: {} message(s), times UTC (Up/Down scroll, ! or Esc closes)",
            app.log.len()
        ))
        .border_style(theme.style(Role::Mark));
    let inner = block.inner(r);
    frame.render_widget(block, r);
    if app.log.is_empty() {
        frame.render_widget(Paragraph::new("no messages yet"), inner);
        return;
    }
    // The newest message shown is `up` messages before the last; older ones fill upwards.
    let last = app.log.len() - up.min(app.log.len() - 1);
    let width = usize::from(inner.width.max(1));
    let mut lines: Vec<Line> = Vec::new();
    for e in app.log[..last].iter().rev() {
        let (mark, role) = match e.level {
            crate::app::Level::Info => ("", Role::Mark),
            crate::app::Level::Error => ("! ", Role::Bad),
        };
        let text = format!("{} {mark}{}", e.clock(), e.text);
        // Wrapped by hand, so that the newest message's last line is at the bottom.
        let chars: Vec<char> = text.chars().collect();
        let mut own: Vec<Line> = chars
            .chunks(width)
            .map(|c| Line::styled(c.iter().collect::<String>(), theme.style(role)))
            .collect();
        own.append(&mut lines);
        lines = own;
        if lines.len() >= usize::from(inner.height) {
            break;
        }
    }
    let skip = lines.len().saturating_sub(usize::from(inner.height));
    frame.render_widget(Paragraph::new(lines.split_off(skip)), inner);
}
