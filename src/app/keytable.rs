//! The key table: every binding of the workbench with where it applies, its keys, its
//! action, its key-bar label and its help text. The key handler ([`super::keys`]), the key
//! bar and the help overlay all read it.

use super::keys::{Binding, Does, Key, KeyCode as K, Keys, Mode, Scope};
use super::line::Edit;
use super::update::Action;
use super::View;

const G: Scope = Scope::Global;
const D: Scope = Scope::View(View::Design);
const T: Scope = Scope::View(View::Track);
const O: Scope = Scope::View(View::Optimisation);

const fn m(mode: Mode) -> Scope {
    Scope::Mode(mode)
}

/// A binding of listed keys to an action; `bar`: how the key bar shows it.
const fn b(
    scope: Scope,
    keys: &'static [Key],
    action: Action,
    bar: Option<(&'static str, &'static str)>,
    help: &'static str,
) -> Binding {
    Binding {
        scope,
        keys: Keys::List(keys),
        does: Does::Act(action),
        bar,
        help,
    }
}

const fn step(up: bool, coarse: bool) -> Action {
    Action::Step { up, coarse }
}

const fn edit(e: Edit) -> Action {
    Action::PromptEdit(e)
}

const UP: &[Key] = &[Key::plain(K::Up), Key::ch('k')];
const DOWN: &[Key] = &[Key::plain(K::Down), Key::ch('j')];
const FINE_UP: &[Key] = &[Key::plain(K::Right), Key::ch('l'), Key::ch('+')];
const FINE_DOWN: &[Key] = &[Key::plain(K::Left), Key::ch('h'), Key::ch('-')];
const COARSE_UP: &[Key] = &[Key::ch('L'), Key::ch('>'), Key::plain(K::PageUp)];
const COARSE_DOWN: &[Key] = &[Key::ch('H'), Key::ch('<'), Key::plain(K::PageDown)];
const TYPE: &[Key] = &[Key::plain(K::Enter), Key::ch('=')];
const CANCEL: &[Key] = &[Key::plain(K::Esc), Key::ctrl('c')];

/// `j`/`k` (and the arrows) select the next and the previous row of a view's table; `bar`
/// names the row on the key bar.
const fn select_rows(
    scope: Scope,
    bar: &'static str,
    next: &'static str,
    previous: &'static str,
) -> [Binding; 2] {
    [
        b(scope, DOWN, Action::Select(1), Some(("j/k", bar)), next),
        b(scope, UP, Action::Select(-1), None, previous),
    ]
}

/// The keys that change the selected value, alike in the views that edit values (design and
/// track): a fine and a coarse step up and down, and typing the value.
const fn value_rows(scope: Scope) -> [Binding; 5] {
    [
        b(
            scope,
            FINE_UP,
            step(true, false),
            Some(("h/l", "value")),
            "value up, fine step",
        ),
        b(
            scope,
            FINE_DOWN,
            step(false, false),
            None,
            "value down, fine step",
        ),
        b(
            scope,
            COARSE_UP,
            step(true, true),
            Some(("H/L", "coarse")),
            "value up, coarse step",
        ),
        b(
            scope,
            COARSE_DOWN,
            step(false, true),
            None,
            "value down, coarse step",
        ),
        b(
            scope,
            TYPE,
            Action::StartTyping,
            Some(("Enter", "type")),
            "type the value",
        ),
    ]
}

/// Everywhere (not in a prompt, dialog or overlay).
const EVERY_VIEW: &[Binding] = &[
    b(
        G,
        &[Key::ch('?')],
        Action::ToggleHelp,
        Some(("?", "help")),
        "show / hide this help",
    ),
    b(
        G,
        &[Key::ch('!')],
        Action::ToggleLog,
        Some(("!", "log")),
        "message log (full text)",
    ),
    b(
        G,
        &[Key::ch('q'), Key::ctrl('c')],
        Action::Quit,
        Some(("q", "quit")),
        "quit (asks if unsaved)",
    ),
    b(
        G,
        &[Key::plain(K::Tab)],
        Action::NextView,
        Some(("Tab", "view")),
        "next view",
    ),
    b(
        G,
        &[Key::plain(K::BackTab)],
        Action::PrevView,
        None,
        "previous view",
    ),
    b(G, &[Key::ch('1')], Action::GoView(0), None, "design view"),
    b(G, &[Key::ch('2')], Action::GoView(1), None, "track view"),
    b(
        G,
        &[Key::ch('3')],
        Action::GoView(2),
        None,
        "optimisation view",
    ),
    b(
        G,
        &[Key::ch('u'), Key::ctrl('z')],
        Action::Undo,
        Some(("u", "undo")),
        "undo",
    ),
    b(
        G,
        &[Key::ch('U'), Key::ctrl('r'), Key::ctrl('y')],
        Action::Redo,
        Some(("U", "redo")),
        "redo",
    ),
    b(
        G,
        &[Key::ch('s'), Key::ctrl('s')],
        Action::Save,
        Some(("s", "save")),
        "save the session",
    ),
    b(
        G,
        &[Key::ch('S')],
        Action::StartSaveAs,
        Some(("S", "save as")),
        "save as (in sessions/)",
    ),
    b(
        G,
        &[Key::ch('o')],
        Action::StartOpen,
        Some(("o", "open")),
        "open (from sessions/)",
    ),
    b(
        G,
        &[Key::ch('x')],
        Action::StartExport,
        Some(("x", "export")),
        "export (csv dxf svg slcs)",
    ),
];

/// The design view, after its row and value keys.
const DESIGN_VIEW: &[Binding] = &[
    b(
        D,
        &[Key::ch('r')],
        Action::ResetField,
        Some(("r", "reset")),
        "variable to reference",
    ),
    b(
        D,
        &[Key::ch('R')],
        Action::ResetAll,
        Some(("R", "reset all")),
        "design to reference",
    ),
    b(
        D,
        &[Key::ch('i')],
        Action::ToggleInspect,
        Some(("i", "inspect")),
        "inspect the charts along x",
    ),
    b(
        D,
        &[Key::ch('c')],
        Action::EditSections,
        Some(("c", "sections")),
        "cross-section distances",
    ),
    b(
        D,
        &[Key::ch(']')],
        Action::FocusSection(1),
        Some(("[/]", "section")),
        "next section first",
    ),
    b(
        D,
        &[Key::ch('[')],
        Action::FocusSection(-1),
        None,
        "previous section first",
    ),
    b(
        D,
        &[Key::ch('m')],
        Action::ToggleModel,
        Some(("m", "model")),
        "model quasi-static/dynamic",
    ),
    b(
        D,
        &[Key::ch('P')],
        Action::ToggleProblem,
        None,
        "whose objective, constraints",
    ),
];

/// The track view, after its row and value keys.
const TRACK_VIEW: &[Binding] = &[
    b(
        T,
        &[Key::ch('r')],
        Action::ResetField,
        Some(("r", "reset")),
        "field or sleeper to the case",
    ),
    b(
        T,
        &[Key::ch('R')],
        Action::ResetAll,
        Some(("R", "reset all")),
        "design and track to reference",
    ),
    b(
        T,
        &[Key::ch(']')],
        Action::FocusSection(1),
        Some(("[/]", "pad/USP")),
        "next sleeper column",
    ),
    b(
        T,
        &[Key::ch('[')],
        Action::FocusSection(-1),
        None,
        "previous sleeper column",
    ),
    b(
        T,
        &[Key::ch('w')],
        Action::ToggleWheelInput,
        Some(("w", "wheel")),
        "FE wheel: case / design",
    ),
];

/// The optimisation view, after its row keys.
const OPTIMISATION_VIEW: &[Binding] = &[
    b(O, FINE_UP, step(true, false), None, "next iteration"),
    b(O, FINE_DOWN, step(false, false), None, "previous iteration"),
    b(
        O,
        COARSE_UP,
        step(true, true),
        Some(("H/L", "10 iter.")),
        "10 iterations on",
    ),
    b(
        O,
        COARSE_DOWN,
        step(false, true),
        None,
        "10 iterations back",
    ),
    b(
        O,
        &[Key::ch('a'), Key::plain(K::Enter), Key::ch('=')],
        Action::ApplyIteration,
        Some(("a", "apply")),
        "iteration's best x to design",
    ),
    b(
        O,
        &[Key::ch(']')],
        Action::FocusSection(1),
        Some(("[/]", "history")),
        "next history",
    ),
    b(
        O,
        &[Key::ch('[')],
        Action::FocusSection(-1),
        None,
        "previous history",
    ),
    b(
        O,
        &[Key::ch('O')],
        Action::StartOpenHistory,
        Some(("O", "open hist.")),
        "open a history file",
    ),
    b(
        O,
        &[Key::ch('g')],
        Action::ToggleOptimisation,
        Some(("g", "run/stop")),
        "start / stop an optimisation",
    ),
    b(
        O,
        &[Key::ch('p')],
        Action::CycleProblem,
        Some(("p", "problem")),
        "next problem",
    ),
    b(
        O,
        &[Key::ch('f')],
        Action::ToggleStart,
        Some(("f", "start from")),
        "start from design / reference",
    ),
    b(
        O,
        &[Key::ch('P')],
        Action::ToggleProblem,
        None,
        "the history's problem",
    ),
];

/// The overlays, prompts and dialogs, each in its mode.
const MODES: &[Binding] = &[
    // The help overlay.
    b(
        m(Mode::Help),
        &[
            Key::plain(K::Esc),
            Key::ch('?'),
            Key::ch('q'),
            Key::plain(K::Enter),
        ],
        Action::ToggleHelp,
        Some(("Esc", "close")),
        "close the help",
    ),
    // The message log.
    b(
        m(Mode::Log),
        &[
            Key::plain(K::Esc),
            Key::ch('!'),
            Key::ch('q'),
            Key::plain(K::Enter),
        ],
        Action::ToggleLog,
        Some(("Esc", "close")),
        "close the log",
    ),
    b(
        m(Mode::Log),
        UP,
        Action::LogScroll(1),
        Some(("j/k", "scroll")),
        "one message older",
    ),
    b(
        m(Mode::Log),
        DOWN,
        Action::LogScroll(-1),
        None,
        "one message newer",
    ),
    b(
        m(Mode::Log),
        &[Key::plain(K::PageUp)],
        Action::LogScroll(10),
        Some(("PgUp/PgDn", "page")),
        "ten messages older",
    ),
    b(
        m(Mode::Log),
        &[Key::plain(K::PageDown)],
        Action::LogScroll(-10),
        None,
        "ten messages newer",
    ),
    b(
        m(Mode::Log),
        &[Key::plain(K::Home)],
        Action::LogScroll(i32::MAX),
        Some(("Home/End", "ends")),
        "the oldest message",
    ),
    b(
        m(Mode::Log),
        &[Key::plain(K::End)],
        Action::LogScroll(i32::MIN),
        None,
        "the newest message",
    ),
    // The problem panel.
    b(
        m(Mode::Problem),
        &[
            Key::plain(K::Esc),
            Key::ch('P'),
            Key::ch('q'),
            Key::plain(K::Enter),
        ],
        Action::ToggleProblem,
        Some(("Esc", "close")),
        "close the problem panel",
    ),
    b(
        m(Mode::Problem),
        &[Key::ch('!')],
        Action::ToggleLog,
        Some(("!", "log")),
        "message log",
    ),
    // The inspector.
    b(
        m(Mode::Inspect),
        &[Key::plain(K::Esc), Key::ch('i'), Key::ch('q')],
        Action::ToggleInspect,
        Some(("Esc", "close")),
        "close the inspector",
    ),
    b(
        m(Mode::Inspect),
        &[
            Key::plain(K::Left),
            Key::ch('h'),
            Key::plain(K::Up),
            Key::ch('k'),
        ],
        Action::InspectMove(-1),
        Some(("h/l", "move")),
        "one sample back",
    ),
    b(
        m(Mode::Inspect),
        &[
            Key::plain(K::Right),
            Key::ch('l'),
            Key::plain(K::Down),
            Key::ch('j'),
        ],
        Action::InspectMove(1),
        None,
        "one sample on",
    ),
    b(
        m(Mode::Inspect),
        &[Key::ch('H'), Key::plain(K::PageUp)],
        Action::InspectMove(-10),
        Some(("H/L", "by 10")),
        "ten samples back",
    ),
    b(
        m(Mode::Inspect),
        &[Key::ch('L'), Key::plain(K::PageDown)],
        Action::InspectMove(10),
        None,
        "ten samples on",
    ),
    b(
        m(Mode::Inspect),
        &[Key::plain(K::Home)],
        Action::InspectMove(i64::MIN / 2),
        Some(("Home/End", "ends")),
        "the first sample",
    ),
    b(
        m(Mode::Inspect),
        &[Key::plain(K::End)],
        Action::InspectMove(i64::MAX / 2),
        None,
        "the last sample",
    ),
    b(
        m(Mode::Inspect),
        &[Key::plain(K::Enter)],
        Action::InspectTable,
        Some(("Enter", "table")),
        "the numbers as a table",
    ),
    b(
        m(Mode::Inspect),
        &[Key::ch('!')],
        Action::ToggleLog,
        Some(("!", "log")),
        "message log",
    ),
    // Text prompts.
    b(
        m(Mode::Text),
        &[Key::plain(K::Enter)],
        Action::PromptAccept,
        Some(("Enter", "accept")),
        "accept",
    ),
    b(
        m(Mode::Text),
        CANCEL,
        Action::PromptCancel,
        Some(("Esc", "cancel")),
        "cancel",
    ),
    Binding {
        scope: m(Mode::Text),
        keys: Keys::Typing,
        does: Does::Type,
        bar: Some(("typing", "replaces")),
        help: "types; replaces the pre-fill",
    },
    b(
        m(Mode::Text),
        &[Key::plain(K::Backspace)],
        Action::PromptBackspace,
        Some(("Bksp/Del", "delete")),
        "delete before the cursor",
    ),
    b(
        m(Mode::Text),
        &[Key::plain(K::Delete)],
        edit(Edit::Delete),
        None,
        "delete at the cursor",
    ),
    b(
        m(Mode::Text),
        &[Key::plain(K::Left)],
        edit(Edit::Left),
        Some(("Left/Right", "cursor")),
        "cursor left",
    ),
    b(
        m(Mode::Text),
        &[Key::plain(K::Right)],
        edit(Edit::Right),
        None,
        "cursor right",
    ),
    b(
        m(Mode::Text),
        &[Key::ctrl('a'), Key::plain(K::Home)],
        edit(Edit::Home),
        Some(("C-a/C-e", "start/end")),
        "cursor to the start",
    ),
    b(
        m(Mode::Text),
        &[Key::ctrl('e'), Key::plain(K::End)],
        edit(Edit::End),
        None,
        "cursor to the end",
    ),
    b(
        m(Mode::Text),
        &[Key::ctrl('u')],
        edit(Edit::KillToStart),
        Some(("C-u/C-w/C-k", "kill")),
        "delete to the start",
    ),
    b(
        m(Mode::Text),
        &[Key::ctrl('w')],
        edit(Edit::KillWord),
        None,
        "delete the word before",
    ),
    b(
        m(Mode::Text),
        &[Key::ctrl('k')],
        edit(Edit::KillToEnd),
        None,
        "delete to the end",
    ),
    // The open list.
    b(
        m(Mode::List),
        UP,
        Action::PromptMove(-1),
        Some(("j/k", "choose")),
        "previous file",
    ),
    b(
        m(Mode::List),
        DOWN,
        Action::PromptMove(1),
        None,
        "next file",
    ),
    b(
        m(Mode::List),
        &[Key::plain(K::Enter)],
        Action::PromptAccept,
        Some(("Enter", "open")),
        "open the file",
    ),
    b(
        m(Mode::List),
        CANCEL,
        Action::PromptCancel,
        Some(("Esc", "cancel")),
        "cancel",
    ),
    // Dialogs (letters in either case).
    b(
        m(Mode::Restore),
        &[Key::ch('y')],
        Action::PromptChoose('y'),
        Some(("y", "restore")),
        "restore the unsaved work",
    ),
    b(
        m(Mode::Restore),
        &[Key::ch('n')],
        Action::PromptChoose('n'),
        Some(("n", "discard")),
        "discard it (deletes the file)",
    ),
    b(
        m(Mode::Restore),
        CANCEL,
        Action::PromptCancel,
        Some(("Esc", "later")),
        "decide at the next start",
    ),
    b(
        m(Mode::Locked),
        &[Key::ch('y'), Key::ch('r'), Key::plain(K::Esc)],
        Action::PromptChoose('y'),
        Some(("y", "read-only")),
        "open it read-only",
    ),
    b(
        m(Mode::Locked),
        &[Key::ch('q'), Key::ch('n')],
        Action::PromptChoose('q'),
        Some(("q", "quit")),
        "quit",
    ),
    b(
        m(Mode::ExternalConflict),
        &[Key::ch('k')],
        Action::PromptChoose('k'),
        Some(("k", "keep mine")),
        "keep my edits",
    ),
    b(
        m(Mode::ExternalConflict),
        &[Key::ch('r')],
        Action::PromptChoose('r'),
        Some(("r", "reload")),
        "reload the file's version",
    ),
    b(
        m(Mode::ExternalConflict),
        CANCEL,
        Action::PromptCancel,
        Some(("Esc", "later")),
        "keep my edits for now",
    ),
    b(
        m(Mode::SaveConflict),
        &[Key::ch('o')],
        Action::PromptChoose('o'),
        Some(("o", "overwrite")),
        "overwrite with my version",
    ),
    b(
        m(Mode::SaveConflict),
        &[Key::ch('r')],
        Action::PromptChoose('r'),
        Some(("r", "reload")),
        "reload the file's version",
    ),
    b(
        m(Mode::SaveConflict),
        &[Key::ch('a')],
        Action::PromptChoose('a'),
        Some(("a", "save as")),
        "save as another file",
    ),
    b(
        m(Mode::SaveConflict),
        CANCEL,
        Action::PromptCancel,
        Some(("Esc", "cancel")),
        "not saved",
    ),
    b(
        m(Mode::ConfirmQuit),
        &[Key::ch('y'), Key::plain(K::Enter)],
        Action::PromptAccept,
        Some(("y", "quit")),
        "quit without saving",
    ),
    b(
        m(Mode::ConfirmQuit),
        &[Key::ch('n'), Key::plain(K::Esc), Key::ctrl('c')],
        Action::PromptCancel,
        Some(("n", "stay")),
        "stay",
    ),
    b(
        m(Mode::ConfirmOverwrite),
        &[Key::ch('y')],
        Action::PromptAccept,
        Some(("y", "overwrite")),
        "overwrite the file",
    ),
    Binding {
        scope: m(Mode::ConfirmOverwrite),
        keys: Keys::Other,
        does: Does::Act(Action::PromptCancel),
        bar: Some(("other", "back")),
        help: "back to the name",
    },
    b(
        m(Mode::ConfirmOpen),
        &[Key::ch('s')],
        Action::PromptChoose('s'),
        Some(("s", "save, open")),
        "save, then open",
    ),
    b(
        m(Mode::ConfirmOpen),
        &[Key::ch('d')],
        Action::PromptChoose('d'),
        Some(("d", "discard, open")),
        "discard my edits and open",
    ),
    b(
        m(Mode::ConfirmOpen),
        CANCEL,
        Action::PromptCancel,
        Some(("Esc", "cancel")),
        "stay (nothing lost)",
    ),
];

/// Every key binding, block by block; the table's order is the order of the help and of the
/// key bar. Within the scopes that apply at a time no key is bound twice (tested).
pub const BINDINGS: &[&[Binding]] = &[
    EVERY_VIEW,
    &select_rows(D, "field", "next field", "previous field"),
    &value_rows(D),
    DESIGN_VIEW,
    &select_rows(
        T,
        "row",
        "next field or sleeper",
        "previous field or sleeper",
    ),
    &value_rows(T),
    TRACK_VIEW,
    &select_rows(O, "iteration", "next iteration", "previous iteration"),
    OPTIMISATION_VIEW,
    MODES,
];
