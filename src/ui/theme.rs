//! Colours and markers: 256-colour, 16-colour and no-colour modes, braille with a fallback
//! marker. Colour is never the only signal: every coloured state also has a word or a mark.

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;

/// How many colours the terminal shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorMode {
    /// 256-colour palette.
    Ansi256,
    /// The 16 basic colours.
    Ansi16,
    /// No colour at all (`NO_COLOR`): bold, dim and reverse only.
    None,
}

/// What the drawing uses for colours and plot markers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    /// Colour mode.
    pub colors: ColorMode,
    /// Marker of curves on canvases and charts (braille, or a fallback).
    pub marker: Marker,
}

/// The roles things are drawn in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The nose rail (current design).
    Nose,
    /// The wing rail.
    Wing,
    /// The reference design.
    Reference,
    /// Control points and axes.
    Control,
    /// The selected control point / variable.
    Selected,
    /// Good (feasible, done).
    Good,
    /// Bad (infeasible, failed, invalid).
    Bad,
    /// Stale or secondary text.
    Dim,
    /// Markers along x (transition zone, impact); the measured surface of a grinding plan.
    Mark,
    /// Material that grinding removes (the measured surface above the design).
    Removal,
    /// Material missing (the design above the measured surface: a weld repair).
    Missing,
}

impl Theme {
    /// The theme for this environment: `NO_COLOR` (any value) switches colour off;
    /// `COLORTERM` or a `TERM` with `256color` gives 256 colours, else 16; `FROGBENCH_MARKER`
    /// = `braille` | `halfblock` | `dot` chooses the marker (default braille, half blocks on
    /// the Linux console).
    pub fn from_env(get: impl Fn(&str) -> Option<String>) -> Theme {
        let term = get("TERM").unwrap_or_default();
        let colors = if get("NO_COLOR").is_some_and(|v| !v.is_empty()) {
            ColorMode::None
        } else if get("COLORTERM").is_some_and(|v| !v.is_empty()) || term.contains("256color") {
            ColorMode::Ansi256
        } else {
            ColorMode::Ansi16
        };
        let marker = match get("FROGBENCH_MARKER").as_deref() {
            Some("dot") => Marker::Dot,
            Some("halfblock") => Marker::HalfBlock,
            Some("braille") => Marker::Braille,
            _ if term == "linux" => Marker::HalfBlock,
            _ => Marker::Braille,
        };
        Theme { colors, marker }
    }

    /// The fixed theme of the snapshot tests: 16 colours, braille.
    pub fn test() -> Theme {
        Theme {
            colors: ColorMode::Ansi16,
            marker: Marker::Braille,
        }
    }

    /// The colour of a role (the terminal's default colour without colours).
    pub fn color(&self, role: Role) -> Color {
        let (c256, c16) = match role {
            Role::Nose => (Color::Indexed(214), Color::Yellow),
            Role::Wing => (Color::Indexed(45), Color::Cyan),
            Role::Reference => (Color::Indexed(244), Color::DarkGray),
            Role::Control => (Color::Indexed(141), Color::Magenta),
            Role::Selected => (Color::Indexed(196), Color::LightRed),
            Role::Good => (Color::Indexed(70), Color::Green),
            Role::Bad => (Color::Indexed(160), Color::Red),
            Role::Dim => (Color::Indexed(242), Color::DarkGray),
            Role::Mark => (Color::Indexed(250), Color::White),
            Role::Removal => (Color::Indexed(203), Color::LightRed),
            Role::Missing => (Color::Indexed(39), Color::LightBlue),
        };
        match self.colors {
            ColorMode::Ansi256 => c256,
            ColorMode::Ansi16 => c16,
            ColorMode::None => Color::Reset,
        }
    }

    /// A text style for a role: the colour, plus bold for bad and selected things and dim
    /// for stale ones (so that the state shows without colour as well).
    pub fn style(&self, role: Role) -> Style {
        let s = Style::default().fg(self.color(role));
        match role {
            Role::Bad | Role::Selected => s.add_modifier(Modifier::BOLD),
            Role::Dim | Role::Reference => s.add_modifier(Modifier::DIM),
            _ => s,
        }
    }

    /// The style of the selected row of a table.
    pub fn highlight(&self) -> Style {
        Style::default().add_modifier(Modifier::REVERSED)
    }
}
