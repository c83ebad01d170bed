//! The message log: every status message with the time it was said, the status line showing
//! the latest for [`STATUS_SECS`]. Time is what the `tui` last told the app
//! ([`super::Action::Tick`], seconds since the Unix epoch); the app never reads a clock.

use super::{App, Level};

/// How long the latest message stays on the status line, s.
pub const STATUS_SECS: f64 = 6.0;
/// Most messages the log keeps (the oldest go first).
pub const MAX_LOG: usize = 1000;

/// One message of the log.
#[derive(Debug, Clone, PartialEq)]
pub struct LogEntry {
    /// When it was said, s since the Unix epoch (as told by the last tick).
    pub at: f64,
    /// Its level.
    pub level: Level,
    /// Its full text.
    pub text: String,
}

impl LogEntry {
    /// The time of day, UTC, `HH:MM:SS`.
    pub fn clock(&self) -> String {
        let s = self.at.max(0.0) as u64 % 86_400;
        format!("{:02}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
    }
}

impl App {
    /// Sets the status message and keeps it in the log.
    pub fn say(&mut self, level: Level, text: String) {
        self.log.push(LogEntry {
            at: self.now,
            level,
            text: text.clone(),
        });
        if self.log.len() > MAX_LOG {
            self.log.remove(0);
        }
        self.message = Some((level, text));
    }

    /// The status message to show now: the latest, for [`STATUS_SECS`] after it was said.
    pub fn status_message(&self) -> Option<&(Level, String)> {
        let at = self.log.last().map_or(self.now, |e| e.at);
        self.message
            .as_ref()
            .filter(|_| self.now - at < STATUS_SECS)
    }

    /// Seconds until the status message clears (`None`: nothing to clear), so that the
    /// `tui` wakes up to redraw.
    pub fn status_clears_in(&self) -> Option<f64> {
        self.status_message()?;
        let at = self.log.last().map_or(self.now, |e| e.at);
        Some((at + STATUS_SECS - self.now).max(0.0))
    }
}

/// Replaces `app` by `new` (a session opened or restored) keeping the time and the message
/// log, so that the messages said next carry the time and the earlier ones stay readable.
pub(super) fn renew(app: &mut App, new: App) {
    let (now, log) = (app.now, std::mem::take(&mut app.log));
    *app = new;
    app.now = now;
    app.log = log;
}

/// The time, the log overlay and its scrolling ([`super::Action::Tick`],
/// [`super::Action::ToggleLog`], [`super::Action::LogScroll`]); other actions do nothing here.
pub(super) fn handle(app: &mut App, action: super::Action) {
    use super::Action;
    match action {
        Action::Tick(now) => app.now = now,
        Action::ToggleLog => {
            app.log_view = match app.log_view {
                Some(_) => None,
                None => Some(0),
            }
        }
        Action::LogScroll(by) => {
            if let Some(up) = app.log_view {
                let max = app.log.len().saturating_sub(1) as i64;
                app.log_view = Some((up as i64 + i64::from(by)).clamp(0, max) as usize);
            }
        }
        _ => {}
    }
}
