//! Key handling as a pure function: a [`Key`] and the state give an [`Action`]. The key
//! bindings are data ([`BINDINGS`]); the help overlay is generated from the same table.

use super::line::Edit;
use super::update::Action;
use super::{App, Prompt};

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

/// One key binding: the keys, what they do, and the help text.
#[derive(Debug, Clone)]
pub struct Binding {
    /// Keys that trigger it.
    pub keys: &'static [Key],
    /// The action.
    pub action: Action,
    /// What it does, for the help overlay.
    pub help: &'static str,
}

use KeyCode as K;

/// The key bindings of the views (prompts and the help overlay have their own fixed keys,
/// listed in the help as well).
pub const BINDINGS: &[Binding] = &[
    Binding {
        keys: &[Key::ch('?')],
        action: Action::ToggleHelp,
        help: "show / hide this help",
    },
    Binding {
        keys: &[Key::ch('!')],
        action: Action::ToggleLog,
        help: "message log (full text)",
    },
    Binding {
        keys: &[Key::ch('q'), Key::ctrl('c')],
        action: Action::Quit,
        help: "quit (asks if unsaved)",
    },
    Binding {
        keys: &[Key::plain(K::Tab)],
        action: Action::NextView,
        help: "next view",
    },
    Binding {
        keys: &[Key::plain(K::BackTab)],
        action: Action::PrevView,
        help: "previous view",
    },
    Binding {
        keys: &[Key::ch('1')],
        action: Action::GoView(0),
        help: "design view",
    },
    Binding {
        keys: &[Key::ch('2')],
        action: Action::GoView(1),
        help: "track view",
    },
    Binding {
        keys: &[Key::ch('3')],
        action: Action::GoView(2),
        help: "optimisation view",
    },
    Binding {
        keys: &[Key::plain(K::Down), Key::ch('j')],
        action: Action::Select(1),
        help: "next field/sleeper/iter.",
    },
    Binding {
        keys: &[Key::plain(K::Up), Key::ch('k')],
        action: Action::Select(-1),
        help: "prev. field/sleeper/iter.",
    },
    Binding {
        keys: &[Key::plain(K::Right), Key::ch('l'), Key::ch('+')],
        action: Action::Step {
            up: true,
            coarse: false,
        },
        help: "increase, fine step",
    },
    Binding {
        keys: &[Key::plain(K::Left), Key::ch('h'), Key::ch('-')],
        action: Action::Step {
            up: false,
            coarse: false,
        },
        help: "decrease, fine step",
    },
    Binding {
        keys: &[Key::ch('L'), Key::ch('>'), Key::plain(K::PageUp)],
        action: Action::Step {
            up: true,
            coarse: true,
        },
        help: "increase, coarse step",
    },
    Binding {
        keys: &[Key::ch('H'), Key::ch('<'), Key::plain(K::PageDown)],
        action: Action::Step {
            up: false,
            coarse: true,
        },
        help: "decrease, coarse step",
    },
    Binding {
        keys: &[Key::plain(K::Enter), Key::ch('=')],
        action: Action::StartTyping,
        help: "type value; optim.: apply",
    },
    Binding {
        keys: &[Key::ch('u'), Key::ctrl('z')],
        action: Action::Undo,
        help: "undo",
    },
    Binding {
        keys: &[Key::ch('U'), Key::ctrl('r'), Key::ctrl('y')],
        action: Action::Redo,
        help: "redo",
    },
    Binding {
        keys: &[Key::ch('r')],
        action: Action::ResetField,
        help: "variable to reference",
    },
    Binding {
        keys: &[Key::ch('R')],
        action: Action::ResetAll,
        help: "design to reference",
    },
    Binding {
        keys: &[Key::ch('i')],
        action: Action::ToggleInspect,
        help: "inspect the charts along x",
    },
    Binding {
        keys: &[Key::ch('c')],
        action: Action::EditSections,
        help: "cross-section distances",
    },
    Binding {
        keys: &[Key::ch(']')],
        action: Action::FocusSection(1),
        help: "next section/column/hist.",
    },
    Binding {
        keys: &[Key::ch('[')],
        action: Action::FocusSection(-1),
        help: "prev. section/column/hist.",
    },
    Binding {
        keys: &[Key::ch('m')],
        action: Action::ToggleModel,
        help: "model quasi-static/dynamic",
    },
    Binding {
        keys: &[Key::ch('w')],
        action: Action::ToggleWheelInput,
        help: "FE wheel: case / design",
    },
    Binding {
        keys: &[Key::ch('a')],
        action: Action::ApplyIteration,
        help: "optim.: best x to design",
    },
    Binding {
        keys: &[Key::ch('O')],
        action: Action::StartOpenHistory,
        help: "optim.: open history file",
    },
    Binding {
        keys: &[Key::ch('g')],
        action: Action::ToggleOptimisation,
        help: "optim.: start / stop run",
    },
    Binding {
        keys: &[Key::ch('p')],
        action: Action::CycleProblem,
        help: "optim.: next problem",
    },
    Binding {
        keys: &[Key::ch('f')],
        action: Action::ToggleStart,
        help: "optim.: start design/ref.",
    },
    Binding {
        keys: &[Key::ch('x')],
        action: Action::StartExport,
        help: "export (csv dxf svg slcs)",
    },
    Binding {
        keys: &[Key::ch('s'), Key::ctrl('s')],
        action: Action::Save,
        help: "save the session",
    },
    Binding {
        keys: &[Key::ch('S')],
        action: Action::StartSaveAs,
        help: "save as (in sessions/)",
    },
    Binding {
        keys: &[Key::ch('o')],
        action: Action::StartOpen,
        help: "open (from sessions/)",
    },
];

/// Keys of prompts and dialogs, for the help overlay.
pub const PROMPT_HELP: &[(&str, &str)] = &[
    ("Enter Esc", "prompt: accept / cancel"),
    ("typing", "prompt: replaces pre-fill"),
    ("C-a C-e", "prompt: start/end, Home End"),
    ("Left Right", "prompt: move the cursor"),
    ("Bksp Del", "prompt: delete at cursor"),
    ("C-u C-w C-k", "prompt: kill start/word/end"),
    ("Left Right", "inspect: move, H L by 10"),
    ("Enter", "inspect: numbers as a table"),
    ("y / n", "answer restore / quit"),
    ("Up Down", "open: choose; log: scroll"),
];

/// The action for `key` in state `app` (`None`: the key does nothing here).
pub fn action_for_key(app: &App, key: Key) -> Option<Action> {
    if app.help {
        return matches!(key.code, K::Esc | K::Char('?') | K::Char('q') | K::Enter)
            .then_some(Action::ToggleHelp);
    }
    if let Some(p) = &app.prompt {
        return prompt_key(p, key);
    }
    if app.inspect.is_some() && app.prompt.is_none() && app.log_view.is_none() {
        return match key.code {
            K::Esc | K::Char('i') | K::Char('q') => Some(Action::ToggleInspect),
            K::Left | K::Char('h') | K::Up | K::Char('k') => Some(Action::InspectMove(-1)),
            K::Right | K::Char('l') | K::Down | K::Char('j') => Some(Action::InspectMove(1)),
            K::Char('H') | K::PageUp => Some(Action::InspectMove(-10)),
            K::Char('L') | K::PageDown => Some(Action::InspectMove(10)),
            K::Home => Some(Action::InspectMove(i64::MIN / 2)),
            K::End => Some(Action::InspectMove(i64::MAX / 2)),
            K::Enter => Some(Action::InspectTable),
            K::Char('!') => Some(Action::ToggleLog),
            _ => None,
        };
    }
    if app.log_view.is_some() {
        return match key.code {
            K::Esc | K::Char('!') | K::Char('q') | K::Enter => Some(Action::ToggleLog),
            K::Up | K::Char('k') => Some(Action::LogScroll(1)),
            K::Down | K::Char('j') => Some(Action::LogScroll(-1)),
            K::PageUp => Some(Action::LogScroll(10)),
            K::PageDown => Some(Action::LogScroll(-10)),
            K::Home => Some(Action::LogScroll(i32::MAX)),
            K::End => Some(Action::LogScroll(i32::MIN)),
            _ => None,
        };
    }
    BINDINGS
        .iter()
        .find(|b| b.keys.contains(&key))
        .map(|b| b.action.clone())
}

fn prompt_key(p: &Prompt, key: Key) -> Option<Action> {
    if let Some(a) = super::recover::dialog_key(p, key) {
        return a;
    }
    if let Prompt::ConfirmOverwrite { .. } = p {
        // Only `y` overwrites; any other key goes back to the name.
        let yes = !key.ctrl && matches!(key.code, K::Char('y' | 'Y'));
        return Some(if yes {
            Action::PromptAccept
        } else {
            Action::PromptCancel
        });
    }
    let text = !matches!(
        p,
        Prompt::Open { .. }
            | Prompt::Restore { .. }
            | Prompt::ConfirmQuit
            | Prompt::ConfirmOverwrite { .. }
    );
    if key.ctrl {
        let edit = match key.code {
            K::Char('c') => return Some(Action::PromptCancel),
            K::Char('a') => Edit::Home,
            K::Char('e') => Edit::End,
            K::Char('u') => Edit::KillToStart,
            K::Char('w') => Edit::KillWord,
            K::Char('k') => Edit::KillToEnd,
            _ => return None,
        };
        return text.then_some(Action::PromptEdit(edit));
    }
    if text {
        let edit = match key.code {
            K::Home => Some(Edit::Home),
            K::End => Some(Edit::End),
            K::Left => Some(Edit::Left),
            K::Right => Some(Edit::Right),
            K::Delete => Some(Edit::Delete),
            _ => None,
        };
        if let Some(e) = edit {
            return Some(Action::PromptEdit(e));
        }
    }
    match (p, key.code) {
        (_, K::Esc) => Some(Action::PromptCancel),
        (Prompt::Restore { .. } | Prompt::ConfirmQuit, K::Char('y' | 'Y') | K::Enter) => {
            Some(Action::PromptAccept)
        }
        (Prompt::Restore { .. } | Prompt::ConfirmQuit, K::Char('n' | 'N')) => {
            Some(Action::PromptCancel)
        }
        (Prompt::Restore { .. } | Prompt::ConfirmQuit, _) => None,
        (_, K::Enter) => Some(Action::PromptAccept),
        (Prompt::Open { .. }, K::Up | K::Char('k')) => Some(Action::PromptMove(-1)),
        (Prompt::Open { .. }, K::Down | K::Char('j')) => Some(Action::PromptMove(1)),
        (Prompt::Open { .. }, _) => None,
        (_, K::Backspace) => Some(Action::PromptBackspace),
        (_, K::Char(c)) => Some(Action::PromptChar(c)),
        _ => None,
    }
}
