//! Overlays: the help generated from the key-binding table, and the prompts.

use super::{Role, Theme};
use crate::app::keys::PROMPT_HELP;
use crate::app::{App, Prompt, BINDINGS};
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Row, Table, Wrap};
use ratatui::Frame;

fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let [v] = Layout::vertical([Constraint::Length(h.min(area.height))])
        .flex(Flex::Center)
        .areas(area);
    let [r] = Layout::horizontal([Constraint::Length(w.min(area.width))])
        .flex(Flex::Center)
        .areas(v);
    r
}

/// The help overlay: every binding of [`BINDINGS`] and the prompt keys, in two columns when
/// one does not fit.
pub fn help(frame: &mut Frame, area: Rect, theme: &Theme) {
    let mut rows: Vec<(String, &str)> = BINDINGS
        .iter()
        .map(|b| {
            let keys: Vec<String> = b.keys.iter().map(|k| k.label()).collect();
            (keys.join(" "), b.help)
        })
        .collect();
    rows.extend(PROMPT_HELP.iter().map(|(k, h)| (k.to_string(), *h)));
    let fit = area.height.saturating_sub(2) as usize;
    let cols = if rows.len() <= fit { 1 } else { 2 };
    let per = rows.len().div_ceil(cols);
    let w = if cols == 1 { 76 } else { area.width };
    let r = centered(area, w, per as u16 + 2);
    frame.render_widget(Clear, r);
    let block = Block::bordered()
        .title("Keys (? or Esc closes)")
        .border_style(theme.style(Role::Mark));
    let inner = block.inner(r);
    frame.render_widget(block, r);
    let parts = Layout::horizontal(vec![Constraint::Ratio(1, cols as u32); cols]).split(inner);
    for (chunk, a) in rows.chunks(per).zip(parts.iter()) {
        let key_w = if cols == 1 { 18 } else { 11 };
        let t = Table::new(
            chunk
                .iter()
                .map(|(k, h)| Row::new(vec![k.clone(), h.to_string()])),
            [Constraint::Length(key_w), Constraint::Min(0)],
        );
        frame.render_widget(t, *a);
    }
}

/// The prompt overlay.
pub fn prompt(frame: &mut Frame, area: Rect, p: &Prompt, app: &App, theme: &Theme) {
    let (title, lines): (String, Vec<Line>) = match p {
        Prompt::Value { target, text, .. } => (
            format!("Value of {}", target.name()),
            vec![Line::from(format!("> {text}_ {}", target.unit()))],
        ),
        Prompt::HistoryFile { text } => (
            "Open an optimisation history (TOML file path)".into(),
            vec![Line::from(format!("> {text}_"))],
        ),
        Prompt::Sections { text } => (
            "Cross-sections, mm from TP (4 numbers)".into(),
            vec![Line::from(format!("> {text}_"))],
        ),
        Prompt::Export { text } => (
            "Export templates: path ending .csv .dxf .svg or .slcs (Enter writes)".into(),
            vec![
                Line::from(format!("> {text}_")),
                Line::from(format!(
                    "nose and wing rail at x = {} mm from TP (c changes them); .slcs: the whole \
                     crossing",
                    app.sections_mm.map(|x| format!("{x}")).join(" ")
                )),
            ],
        ),
        Prompt::SaveAs { text } => (
            format!("Save as (in {})", app.sessions_dir.display()),
            vec![Line::from(format!("> {text}_"))],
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
        Prompt::ConfirmQuit => (
            "Quit".into(),
            vec![Line::from(
                "There are unsaved changes. Quit anyway? y = quit, n = stay",
            )],
        ),
    };
    // Rows of the wrapped lines inside the 70-column box.
    let inner = 70u16.min(area.width).saturating_sub(2).max(1) as usize;
    let rows: usize = lines.iter().map(|l| l.width().div_ceil(inner).max(1)).sum();
    let h = rows as u16 + 2;
    let r = centered(area, 70, h.min(area.height.saturating_sub(2)));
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
