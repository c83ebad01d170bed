//! Terminal events to workbench keys and actions (key presses only; mouse wheel and clicks
//! when mouse support is on, mapped through the last frame's hit-map).

use crate::app::{Action, Key, KeyCode};
use crate::ui::HitMap;
use ratatui::crossterm::event::{
    Event, KeyCode as CKey, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEventKind,
};

/// The workbench key for a crossterm key event; `None` for releases, repeats of other kinds
/// and keys the workbench does not use.
pub fn key(ev: &KeyEvent) -> Option<Key> {
    if ev.kind != KeyEventKind::Press {
        return None;
    }
    let code = match ev.code {
        CKey::Char(c) => KeyCode::Char(c),
        CKey::Enter => KeyCode::Enter,
        CKey::Esc => KeyCode::Esc,
        CKey::Backspace => KeyCode::Backspace,
        CKey::Tab if ev.modifiers.contains(KeyModifiers::SHIFT) => KeyCode::BackTab,
        CKey::Tab => KeyCode::Tab,
        CKey::BackTab => KeyCode::BackTab,
        CKey::Up => KeyCode::Up,
        CKey::Down => KeyCode::Down,
        CKey::Left => KeyCode::Left,
        CKey::Right => KeyCode::Right,
        CKey::PageUp => KeyCode::PageUp,
        CKey::PageDown => KeyCode::PageDown,
        CKey::Home => KeyCode::Home,
        CKey::End => KeyCode::End,
        CKey::Delete => KeyCode::Delete,
        _ => return None,
    };
    let ctrl = ev.modifiers.contains(KeyModifiers::CONTROL);
    let code = match code {
        KeyCode::Char(c) if ctrl => KeyCode::Char(c.to_ascii_lowercase()),
        c => c,
    };
    Some(Key { code, ctrl })
}

/// A bracketed paste as an action: into the prompt when one is open (else nothing).
pub fn paste(ev: &Event, prompt_open: bool) -> Option<Action> {
    match ev {
        Event::Paste(s) if prompt_open => Some(Action::PromptPaste(s.clone())),
        _ => None,
    }
}

/// Mouse events as actions: the wheel moves the selection; a left click on a tab or a table
/// row gives the action the last frame's hit-map has there (a tab switches views, a row is
/// selected).
pub fn mouse(ev: &Event, hits: &HitMap) -> Option<Action> {
    let Event::Mouse(m) = ev else { return None };
    match m.kind {
        MouseEventKind::ScrollDown => Some(Action::Select(1)),
        MouseEventKind::ScrollUp => Some(Action::Select(-1)),
        MouseEventKind::Down(MouseButton::Left) => hits.click(m.column, m.row),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::crossterm::event::KeyEventState;

    fn ev(code: CKey, modifiers: KeyModifiers, kind: KeyEventKind) -> KeyEvent {
        KeyEvent {
            code,
            modifiers,
            kind,
            state: KeyEventState::NONE,
        }
    }

    #[test]
    fn the_wheel_selects_and_a_left_click_gives_the_hit_maps_action() {
        use crate::app::views::Rows;
        use crate::app::View;
        use ratatui::crossterm::event::MouseEvent;
        use ratatui::layout::Rect;
        let m = |kind, column, row| {
            Event::Mouse(MouseEvent {
                kind,
                column,
                row,
                modifiers: KeyModifiers::NONE,
            })
        };
        let none = HitMap::default();
        assert!(matches!(
            mouse(&m(MouseEventKind::ScrollDown, 5, 5), &none),
            Some(Action::Select(1))
        ));
        assert!(matches!(
            mouse(&m(MouseEventKind::ScrollUp, 5, 5), &none),
            Some(Action::Select(-1))
        ));
        let row = Action::SelectRow {
            view: View::Track,
            rows: Rows::Targets,
            row: 4,
        };
        let hits = HitMap {
            areas: vec![
                (Rect::new(0, 0, 10, 1), Action::GoView(0)),
                (Rect::new(10, 0, 9, 1), Action::GoView(1)),
                (Rect::new(40, 7, 30, 1), row),
            ],
        };
        let left = MouseEventKind::Down(MouseButton::Left);
        assert!(matches!(
            mouse(&m(left, 14, 0), &hits),
            Some(Action::GoView(1))
        ));
        assert!(matches!(
            mouse(&m(left, 69, 7), &hits),
            Some(Action::SelectRow { row: 4, .. })
        ));
        assert!(mouse(&m(left, 70, 7), &hits).is_none());
        assert!(mouse(&m(left, 25, 0), &hits).is_none());
        let right = MouseEventKind::Down(MouseButton::Right);
        assert!(mouse(&m(right, 14, 0), &hits).is_none());
    }

    #[test]
    fn a_paste_goes_to_an_open_prompt_only_and_home_end_delete_are_keys() {
        let p = Event::Paste("x".repeat(10_000));
        assert!(matches!(paste(&p, true), Some(Action::PromptPaste(s)) if s.len() == 10_000));
        assert!(paste(&p, false).is_none());
        for (c, k) in [
            (CKey::Home, KeyCode::Home),
            (CKey::End, KeyCode::End),
            (CKey::Delete, KeyCode::Delete),
        ] {
            let got = key(&ev(c, KeyModifiers::NONE, KeyEventKind::Press));
            assert_eq!(got, Some(Key::plain(k)));
        }
    }

    #[test]
    fn presses_only_and_ctrl_letters_lower_case() {
        assert_eq!(
            key(&ev(
                CKey::Char('j'),
                KeyModifiers::NONE,
                KeyEventKind::Release
            )),
            None
        );
        assert_eq!(
            key(&ev(
                CKey::Char('S'),
                KeyModifiers::CONTROL,
                KeyEventKind::Press
            )),
            Some(Key::ctrl('s'))
        );
        assert_eq!(
            key(&ev(
                CKey::Char('H'),
                KeyModifiers::SHIFT,
                KeyEventKind::Press
            )),
            Some(Key::ch('H'))
        );
        assert_eq!(
            key(&ev(CKey::Tab, KeyModifiers::SHIFT, KeyEventKind::Press)),
            Some(Key::plain(KeyCode::BackTab))
        );
    }
}
