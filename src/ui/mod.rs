//! Drawing: one frame from an immutable [`App`]. No state is kept here and nothing but the
//! frame is touched, so the same `App` always gives the same screen (snapshot-tested on
//! ratatui's `TestBackend`).

mod along;
mod design;
mod dialogs;
mod fit;
mod grind;
mod help;
pub mod hits;
mod inspect;
mod keybar;
mod optim;
mod overlay;
mod problem;
mod sections;
mod sweep;
pub mod theme;
mod track;

pub use hits::HitMap;
pub use theme::{ColorMode, Role, Theme};

use crate::app::{App, Level, RunStatus, View};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Tabs, Wrap};
use ratatui::Frame;

/// Smallest terminal the workbench draws in, columns.
pub const MIN_WIDTH: u16 = 80;
/// Smallest terminal the workbench draws in, rows.
pub const MIN_HEIGHT: u16 = 24;

/// Draws the whole workbench.
pub fn draw(frame: &mut Frame, app: &App, theme: &Theme) {
    let area = frame.area();
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area);
        return;
    }
    let [main, keys] = Layout::vertical([Constraint::Min(0), Constraint::Length(1)]).areas(area);
    let [tabs, body, status] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(0),
        Constraint::Length(1),
    ])
    .areas(main);
    draw_tabs(frame, tabs, app, theme);
    match app.view {
        View::Design => design::draw(frame, body, app, theme),
        View::Track => track::draw_track(frame, body, app, theme),
        View::Optimisation => optim::draw_optimisation(frame, body, app, theme),
    }
    draw_status(frame, status, app, theme);
    if let Some(p) = &app.prompt {
        overlay::prompt(frame, main, p, app, theme);
    }
    inspect::table(frame, body, app, theme);
    if app.problem_panel {
        problem::draw(frame, main, app, theme);
    }
    if app.log_view.is_some() {
        overlay::log(frame, main, app, theme);
    }
    if app.help {
        help::draw(frame, main, app.view, theme);
    }
    keybar::draw(frame, keys, app, theme);
}

/// [`draw`], and the frame's hit-map: the tabs and the table rows a click selects (none
/// while a prompt, a dialog or an overlay takes the keys).
pub fn draw_mapped(frame: &mut Frame, app: &App, theme: &Theme) -> HitMap {
    hits::begin();
    draw(frame, app, theme);
    let map = hits::take();
    if crate::app::keys::mode(app).is_some() {
        return HitMap::default();
    }
    map
}

fn too_small(frame: &mut Frame, area: Rect) {
    let text = vec![
        Line::from("frogbench: terminal too small"),
        Line::from(format!(
            "{}x{} now, at least {MIN_WIDTH}x{MIN_HEIGHT} needed",
            area.width, area.height
        )),
        Line::from("enlarge the window, or q to quit"),
    ];
    frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), area);
}

fn draw_tabs(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let titles: Vec<&str> = View::ALL.iter().map(|v| v.title()).collect();
    let selected = View::ALL.iter().position(|&v| v == app.view).unwrap_or(0);
    let tabs = Tabs::new(titles.clone())
        .select(selected)
        .highlight_style(theme.highlight().add_modifier(Modifier::BOLD))
        .divider("|");
    let [left, right] =
        Layout::horizontal([Constraint::Min(0), Constraint::Length(22)]).areas(area);
    frame.render_widget(tabs, left);
    // Each title has one column of padding either side and a divider after it.
    let mut x = left.x;
    for (i, t) in titles.iter().enumerate() {
        let w = t.chars().count() as u16 + 2;
        let r = Rect {
            x,
            width: w,
            ..left
        }
        .intersection(left);
        hits::area(r, crate::app::Action::GoView(i));
        x += w + 1;
    }
    let right_text = match &app.read_only {
        Some(_) => "READ-ONLY   ? help",
        None => "frogbench   ? help",
    };
    frame.render_widget(Paragraph::new(right_text).right_aligned(), right);
}

/// The run state as text: "running", "done in N ms", "FAILED: why", after the model's name
/// (the FE track model's state in the track view).
pub fn run_text(app: &App) -> (String, Role) {
    if app.view == View::Track {
        return track::fe_run_text(app);
    }
    let model = app.model.label();
    match &app.run {
        RunStatus::Idle => (format!("{model}: not run yet"), Role::Dim),
        RunStatus::Running { .. } => (format!("{model}: running..."), Role::Mark),
        RunStatus::Done { ms } => (format!("{model}: done in {ms} ms"), Role::Good),
        RunStatus::Failed { why } => (format!("{model}: FAILED: {why}"), Role::Bad),
    }
}

fn draw_status(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let mark = match (app.dirty, app.read_only.is_some()) {
        (true, true) => " [+] unsaved READ-ONLY",
        (false, true) => " READ-ONLY",
        (true, false) => " [+] unsaved",
        (false, false) => "",
    };
    let (run, role) = run_text(app);
    let mut spans = vec![
        Span::styled(
            format!(" {} ({}){mark} ", app.session.name, app.file_name()),
            theme.highlight(),
        ),
        Span::raw(" "),
        Span::styled(run, theme.style(role)),
    ];
    if let Some(r) = app
        .optim
        .running
        .as_ref()
        .filter(|_| app.view != View::Optimisation)
    {
        spans.push(Span::raw(" | "));
        spans.push(Span::styled(
            format!("optimising {}: {} evaluations", r.problem, r.evaluations),
            theme.style(Role::Mark),
        ));
    }
    if let Some((level, text)) = app.status_message() {
        let (prefix, role) = match level {
            Level::Info => ("", Role::Mark),
            Level::Error => ("! ", Role::Bad),
        };
        spans.push(Span::raw(" | "));
        // A message longer than the line ends in "... (! log)": the log has it in full.
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        let room = usize::from(area.width).saturating_sub(used);
        let full = format!("{prefix}{text}");
        let shown = if full.chars().count() > room {
            let tail = "... (! log)";
            let keep = room.saturating_sub(tail.len());
            full.chars().take(keep).collect::<String>() + tail
        } else {
            full
        };
        spans.push(Span::styled(shown, theme.style(role)));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_grind;
#[cfg(test)]
mod tests_keys;
#[cfg(test)]
mod tests_more;
#[cfg(test)]
mod tests_problem;
