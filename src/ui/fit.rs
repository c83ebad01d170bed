//! Text that fits: the first of several titles that fits a width, and table labels wrapped
//! onto more lines instead of cut (the 80x24 layouts).

use ratatui::text::Text;

/// The first of `candidates` that fits in `width` columns (the last one when none does).
pub fn first_fitting(candidates: &[String], width: u16) -> String {
    candidates
        .iter()
        .find(|c| c.chars().count() <= usize::from(width))
        .or(candidates.last())
        .cloned()
        .unwrap_or_default()
}

/// `s` wrapped at spaces into lines of at most `width` characters (a word longer than that
/// is split): the text and its number of lines.
pub fn wrapped(s: &str, width: usize) -> (Text<'static>, u16) {
    let width = width.max(1);
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in s.split(' ') {
        let mut word: Vec<char> = word.chars().collect();
        while word.len() > width {
            if !line.is_empty() {
                lines.push(std::mem::take(&mut line));
            }
            lines.push(word.drain(..width).collect());
        }
        let word: String = word.into_iter().collect();
        let need = line.chars().count() + usize::from(!line.is_empty()) + word.chars().count();
        if need > width && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(&word);
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    let n = lines.len() as u16;
    (Text::from(lines.join("\n")), n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn titles_and_labels_fit_their_width() {
        let c = ["a long title".to_string(), "short".into()];
        assert_eq!(first_fitting(&c, 12), "a long title");
        assert_eq!(first_fitting(&c, 8), "short");
        assert_eq!(first_fitting(&c, 2), "short");
        let (t, n) = wrapped("g nose width >= 15 mm at impact", 21);
        assert_eq!(n, 2);
        assert_eq!(t.lines[0].to_string(), "g nose width >= 15 mm");
        assert_eq!(t.lines[1].to_string(), "at impact");
        assert_eq!(wrapped("S max MPa", 21).1, 1);
        assert_eq!(wrapped("abcdefgh", 3).1, 3);
    }
}
