//! Editing the text of a prompt, readline style: a cursor (in characters), the pre-filled
//! text selected until the first key (typing or pasting replaces it; Backspace and the
//! movement keys keep it and edit it), and the kill keys `C-u`, `C-w`, `C-k`.

/// Most characters a prompt keeps (a 10 000-character paste fits; more is cut there).
pub const MAX_INPUT: usize = 65_536;

/// The cursor of the prompt being typed into.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LineEdit {
    /// Cursor position, characters from the start (0..=len).
    pub cursor: usize,
    /// The whole text is selected (pre-filled, nothing typed yet).
    pub selected: bool,
}

/// A cursor movement or deletion in a prompt.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edit {
    /// To the start (`Home`, `C-a`).
    Home,
    /// To the end (`End`, `C-e`).
    End,
    /// One character left.
    Left,
    /// One character right.
    Right,
    /// Delete the character before the cursor (`Backspace`).
    Backspace,
    /// Delete the character under the cursor (`Delete`).
    Delete,
    /// Delete from the start to the cursor (`C-u`).
    KillToStart,
    /// Delete the word before the cursor (`C-w`).
    KillWord,
    /// Delete from the cursor to the end (`C-k`).
    KillToEnd,
}

/// Byte index of character `i` of `s` (the end for `i >= len`).
fn byte(s: &str, i: usize) -> usize {
    s.char_indices().nth(i).map_or(s.len(), |(b, _)| b)
}

impl LineEdit {
    /// A prompt just opened on `text`: the cursor at its end, all of it selected.
    pub fn fresh(text: &str) -> LineEdit {
        LineEdit {
            cursor: text.chars().count(),
            selected: true,
        }
    }

    /// Inserts `s` at the cursor (replacing the text while it is selected). Line breaks and
    /// tabs become spaces (a trailing line break of a paste is dropped), other control
    /// characters are left out; at most [`MAX_INPUT`] characters are kept.
    pub fn insert(&mut self, text: &mut String, s: &str) {
        if self.selected {
            text.clear();
            self.cursor = 0;
            self.selected = false;
        }
        let s = s.trim_end_matches(['\r', '\n']);
        let room = MAX_INPUT.saturating_sub(text.chars().count());
        let clean: String = s
            .chars()
            .filter_map(|c| match c {
                '\n' | '\r' | '\t' => Some(' '),
                c if c.is_control() => None,
                c => Some(c),
            })
            .take(room)
            .collect();
        let at = byte(text, self.cursor.min(text.chars().count()));
        text.insert_str(at, &clean);
        self.cursor += clean.chars().count();
    }

    /// Applies `e` to `text`. A selection is dropped first (the text is kept and edited).
    pub fn edit(&mut self, text: &mut String, e: Edit) {
        self.selected = false;
        let len = text.chars().count();
        let c = self.cursor.min(len);
        let cut = |text: &mut String, a: usize, b: usize| {
            let (a, b) = (byte(text, a), byte(text, b));
            text.replace_range(a..b, "");
        };
        self.cursor = match e {
            Edit::Home => 0,
            Edit::End => len,
            Edit::Left => c.saturating_sub(1),
            Edit::Right => (c + 1).min(len),
            Edit::Backspace if c > 0 => {
                cut(text, c - 1, c);
                c - 1
            }
            Edit::Backspace => c,
            Edit::Delete => {
                if c < len {
                    cut(text, c, c + 1);
                }
                c
            }
            Edit::KillToStart => {
                cut(text, 0, c);
                0
            }
            Edit::KillWord => {
                let chars: Vec<char> = text.chars().collect();
                let mut a = c;
                while a > 0 && chars[a - 1].is_whitespace() {
                    a -= 1;
                }
                while a > 0 && !chars[a - 1].is_whitespace() {
                    a -= 1;
                }
                cut(text, a, c);
                a
            }
            Edit::KillToEnd => {
                cut(text, c, len);
                c
            }
        };
    }

    /// The part of `text` shown in `width` columns: `(first character shown, the shown
    /// text)`, scrolled so that the cursor (drawn after the text at the end) is visible.
    pub fn window(&self, text: &str, width: usize) -> (usize, String) {
        let width = width.max(2);
        let len = text.chars().count();
        let c = self.cursor.min(len);
        let start = (c + 1).saturating_sub(width);
        (start, text.chars().skip(start).take(width).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(text: &str, cursor: usize, e: Edit) -> (String, usize) {
        let mut t = text.to_string();
        let mut l = LineEdit {
            cursor,
            selected: false,
        };
        l.edit(&mut t, e);
        (t, l.cursor)
    }

    #[test]
    fn readline_keys_move_and_delete_at_the_cursor() {
        assert_eq!(run("abc def", 7, Edit::KillWord), ("abc ".into(), 4));
        assert_eq!(run("abc def  ", 9, Edit::KillWord), ("abc ".into(), 4));
        assert_eq!(run("abc def", 4, Edit::KillToStart), ("def".into(), 0));
        assert_eq!(run("abc def", 3, Edit::KillToEnd), ("abc".into(), 3));
        assert_eq!(run("abc", 1, Edit::Delete), ("ac".into(), 1));
        assert_eq!(run("abc", 1, Edit::Backspace), ("bc".into(), 0));
        assert_eq!(run("abc", 0, Edit::Backspace), ("abc".into(), 0));
        assert_eq!(run("abc", 3, Edit::Delete), ("abc".into(), 3));
        assert_eq!(run("äbc", 3, Edit::Home), ("äbc".into(), 0));
        assert_eq!(run("äbc", 0, Edit::End), ("äbc".into(), 3));
        assert_eq!(run("äbc", 0, Edit::Left), ("äbc".into(), 0));
        assert_eq!(run("äbc", 3, Edit::Right), ("äbc".into(), 3));
        assert_eq!(run("äbc", 1, Edit::Backspace), ("bc".into(), 0));
    }

    #[test]
    fn selected_text_is_replaced_by_typing_and_kept_by_editing() {
        let mut t = "default.toml".to_string();
        let mut l = LineEdit::fresh(&t);
        assert_eq!(l.cursor, 12);
        l.insert(&mut t, "m");
        assert_eq!((t.as_str(), l.cursor, l.selected), ("m", 1, false));
        let mut t = "9.00".to_string();
        let mut l = LineEdit::fresh(&t);
        l.edit(&mut t, Edit::Left);
        l.insert(&mut t, "5");
        assert_eq!(t, "9.050");
    }

    #[test]
    fn a_long_paste_is_kept_whole_and_its_end_is_visible() {
        let mut t = String::new();
        let mut l = LineEdit::fresh(&t);
        let long: String = (0..10_000)
            .map(|i| char::from(b'a' + (i % 26) as u8))
            .collect();
        l.insert(&mut t, &format!("{long}\n"));
        assert_eq!(t, long);
        assert_eq!(l.cursor, 10_000);
        let (start, shown) = l.window(&t, 60);
        assert_eq!(start, 10_000 - 59);
        assert!(long.ends_with(&shown) && shown.len() == 59, "{shown}");
        // Line breaks inside a paste become spaces; nothing beyond MAX_INPUT is kept.
        let mut t = String::new();
        let mut l = LineEdit::default();
        l.insert(&mut t, "a\nb\tc\u{7}");
        assert_eq!(t, "a b c");
        let mut t = String::new();
        l = LineEdit::default();
        l.insert(&mut t, &"x".repeat(MAX_INPUT + 10));
        assert_eq!(t.chars().count(), MAX_INPUT);
    }
}
