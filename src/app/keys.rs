//! Key handling as a pure function: a [`Key`] and the state give an [`Action`]. Every key
//! binding is data ([`all_bindings`], the table in `keytable.rs`): where it applies
//! (everywhere, in one view, or in a mode such as a prompt or a dialog), its keys, its action,
//! its label on the key bar and its help text. The handler looks keys up in that table only,
//! and the key bar and the help overlay are drawn from it, so that what is shown is what is
//! handled.

use super::update::Action;
use super::{App, Prompt, View};

use super::keytable::BINDINGS;

/// A key, independent of the terminal library.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyCode {
    /// A printable character (shifted letters arrive upper-case).
    Char(char),
    /// Enter / Return.
    Enter,
    /// Escape.
    Esc,
    /// Backspace.
    Backspace,
    /// Tab.
    Tab,
    /// Shift-Tab.
    BackTab,
    /// Arrow up.
    Up,
    /// Arrow down.
    Down,
    /// Arrow left.
    Left,
    /// Arrow right.
    Right,
    /// Page up.
    PageUp,
    /// Page down.
    PageDown,
    /// Home.
    Home,
    /// End.
    End,
    /// Delete (forward).
    Delete,
}

/// A key press with the Ctrl modifier (Shift is in the character).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// The key.
    pub code: KeyCode,
    /// Ctrl held.
    pub ctrl: bool,
}

impl Key {
    /// A key without modifiers.
    pub const fn plain(code: KeyCode) -> Key {
        Key { code, ctrl: false }
    }

    /// A character key.
    pub const fn ch(c: char) -> Key {
        Key::plain(KeyCode::Char(c))
    }

    /// Ctrl + a character.
    pub const fn ctrl(c: char) -> Key {
        Key {
            code: KeyCode::Char(c),
            ctrl: true,
        }
    }

    /// How the key is written in the help.
    pub fn label(&self) -> String {
        let base = match self.code {
            KeyCode::Char(' ') => "Space".to_string(),
            KeyCode::Char(c) => c.to_string(),
            KeyCode::Enter => "Enter".into(),
            KeyCode::Esc => "Esc".into(),
            KeyCode::Backspace => "Bksp".into(),
            KeyCode::Tab => "Tab".into(),
            KeyCode::BackTab => "S-Tab".into(),
            KeyCode::Up => "Up".into(),
            KeyCode::Down => "Down".into(),
            KeyCode::Left => "Left".into(),
            KeyCode::Right => "Right".into(),
            KeyCode::PageUp => "PgUp".into(),
            KeyCode::PageDown => "PgDn".into(),
            KeyCode::Home => "Home".into(),
            KeyCode::End => "End".into(),
            KeyCode::Delete => "Del".into(),
        };
        if self.ctrl {
            format!("C-{base}")
        } else {
            base
        }
    }
}

/// A state that takes the keys instead of the views: an overlay, the inspector, a prompt or
/// a dialog.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// The help overlay.
    Help,
    /// The message log overlay.
    Log,
    /// The problem panel: whose objective, weights and constraints the values are.
    Problem,
    /// The chart inspector of the design view.
    Inspect,
    /// A text prompt: a value, cross-sections, a file name or path.
    Text,
    /// The list of session files to open.
    List,
    /// Unsaved work found in a recovery file.
    Restore,
    /// The session file is held by another workbench.
    Locked,
    /// The session file changed on disk while there are unsaved edits.
    ExternalConflict,
    /// A save found the file changed on disk.
    SaveConflict,
    /// Quit with unsaved changes.
    ConfirmQuit,
    /// Save as to another existing file.
    ConfirmOverwrite,
    /// Open another session with unsaved changes.
    ConfirmOpen,
}

impl Mode {
    /// Every mode, in the order the help lists them.
    pub const ALL: [Mode; 13] = [
        Mode::Help,
        Mode::Log,
        Mode::Problem,
        Mode::Inspect,
        Mode::Text,
        Mode::List,
        Mode::Restore,
        Mode::Locked,
        Mode::ExternalConflict,
        Mode::SaveConflict,
        Mode::ConfirmQuit,
        Mode::ConfirmOverwrite,
        Mode::ConfirmOpen,
    ];

    /// The mode's name, as the help titles its keys.
    pub fn title(self) -> &'static str {
        match self {
            Mode::Help => "help",
            Mode::Log => "message log",
            Mode::Problem => "problem panel",
            Mode::Inspect => "inspector",
            Mode::Text => "typing (values, names, paths)",
            Mode::List => "open list",
            Mode::Restore => "restore dialog",
            Mode::Locked => "read-only dialog",
            Mode::ExternalConflict => "file changed dialog",
            Mode::SaveConflict => "save conflict dialog",
            Mode::ConfirmQuit => "quit dialog",
            Mode::ConfirmOverwrite => "overwrite dialog",
            Mode::ConfirmOpen => "open dialog",
        }
    }

    /// Whether the mode's letters are answers taken in either case (`Y` as `y`).
    pub fn any_case(self) -> bool {
        matches!(
            self,
            Mode::Restore
                | Mode::Locked
                | Mode::ExternalConflict
                | Mode::SaveConflict
                | Mode::ConfirmQuit
                | Mode::ConfirmOverwrite
                | Mode::ConfirmOpen
        )
    }

    /// The mode of a prompt.
    pub fn of_prompt(p: &Prompt) -> Mode {
        match p {
            Prompt::Value { .. }
            | Prompt::Sections { .. }
            | Prompt::HistoryFile { .. }
            | Prompt::Export { .. }
            | Prompt::SaveAs { .. } => Mode::Text,
            Prompt::Open { .. } => Mode::List,
            Prompt::Restore { .. } => Mode::Restore,
            Prompt::Locked { .. } => Mode::Locked,
            Prompt::ExternalConflict { .. } => Mode::ExternalConflict,
            Prompt::SaveConflict { .. } => Mode::SaveConflict,
            Prompt::ConfirmQuit => Mode::ConfirmQuit,
            Prompt::ConfirmOverwrite { .. } => Mode::ConfirmOverwrite,
            Prompt::ConfirmOpen { .. } => Mode::ConfirmOpen,
        }
    }
}

/// Where a binding applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// In every view (not in a mode).
    Global,
    /// In this view (not in a mode).
    View(View),
    /// In this mode only.
    Mode(Mode),
}

/// The keys of a binding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keys {
    /// These keys.
    List(&'static [Key]),
    /// Any printable character without Ctrl that no other binding of the scope takes.
    Typing,
    /// Any key that no other binding of the scope takes.
    Other,
}

/// What a binding does.
// The table is a `const` (no box possible there) and is never moved: the size of `Action`
// costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Does {
    /// This action.
    Act(Action),
    /// Types the key's character into the prompt ([`Action::PromptChar`]).
    Type,
}

/// One key binding: where it applies, its keys, what it does, how the key bar shows it and
/// its help text.
#[derive(Debug, Clone)]
pub struct Binding {
    /// Where it applies.
    pub scope: Scope,
    /// The keys.
    pub keys: Keys,
    /// The action.
    pub does: Does,
    /// On the key bar: the keys as written there and a short label (`("h/l", "value")`);
    /// `None` for a binding the bar shows with its pair.
    pub bar: Option<(&'static str, &'static str)>,
    /// What it does, for the help overlay.
    pub help: &'static str,
}

impl Binding {
    /// The keys as the help writes them ("Down j", "typing", "any other key").
    pub fn keys_label(&self) -> String {
        match self.keys {
            Keys::List(ks) => ks.iter().map(Key::label).collect::<Vec<_>>().join(" "),
            Keys::Typing => "typing".into(),
            Keys::Other => "any other key".into(),
        }
    }

    /// The action for `key` when this binding takes it.
    fn action(&self, key: Key) -> Option<Action> {
        match (&self.does, key.code) {
            (Does::Act(a), _) => Some(a.clone()),
            (Does::Type, KeyCode::Char(c)) => Some(Action::PromptChar(c)),
            (Does::Type, _) => None,
        }
    }
}

/// The mode taking the keys now, if any (the help, then a prompt, then the log, then the
/// inspector).
pub fn mode(app: &App) -> Option<Mode> {
    if app.help {
        Some(Mode::Help)
    } else if let Some(p) = &app.prompt {
        Some(Mode::of_prompt(p))
    } else if app.log_view.is_some() {
        Some(Mode::Log)
    } else if app.problem_panel {
        Some(Mode::Problem)
    } else if app.inspect.is_some() {
        Some(Mode::Inspect)
    } else {
        None
    }
}

/// The scopes whose bindings apply now: the mode's, else the view's and the global ones.
pub fn active_scopes(app: &App) -> Vec<Scope> {
    match mode(app) {
        Some(m) => vec![Scope::Mode(m)],
        None => vec![Scope::View(app.view), Scope::Global],
    }
}

/// The bindings of these scopes, in the table's order.
pub fn bindings_of(scopes: &[Scope]) -> impl Iterator<Item = &'static Binding> + '_ {
    all_bindings().filter(move |b| scopes.contains(&b.scope))
}

/// Every binding of the table, in its order.
pub fn all_bindings() -> impl Iterator<Item = &'static Binding> {
    BINDINGS.iter().flat_map(|block| block.iter())
}

/// The binding and action for `key` among the bindings of `scopes`: a listed key first, then
/// typing, then "any other key". Answers of dialogs are taken in either case.
pub fn lookup(scopes: &[Scope], key: Key) -> Option<(&'static Binding, Action)> {
    let any_case = scopes
        .iter()
        .any(|s| matches!(s, Scope::Mode(m) if m.any_case()));
    let key = match key.code {
        KeyCode::Char(c) if any_case && !key.ctrl => Key::ch(c.to_ascii_lowercase()),
        _ => key,
    };
    let listed =
        bindings_of(scopes).find(|b| matches!(b.keys, Keys::List(ks) if ks.contains(&key)));
    let typing = || {
        bindings_of(scopes)
            .find(|b| b.keys == Keys::Typing)
            .filter(|_| !key.ctrl && matches!(key.code, KeyCode::Char(_)))
    };
    let other = || bindings_of(scopes).find(|b| b.keys == Keys::Other);
    let b = listed.or_else(typing).or_else(other)?;
    b.action(key).map(|a| (b, a))
}

/// The action for `key` in state `app` (`None`: the key does nothing here).
pub fn action_for_key(app: &App, key: Key) -> Option<Action> {
    lookup(&active_scopes(app), key).map(|(_, a)| a)
}

#[cfg(test)]
#[path = "tests_keys.rs"]
mod tests;
