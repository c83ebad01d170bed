//! The line of a dotted key (`run.numerics.fine_step_us`, `run.irregularities[1].kind`) in a
//! session's TOML text, for the messages of range errors found after deserialising.

use super::SessionError;
use toml_edit::{ImDocument, Item, TableLike};

/// `:line` of a message, or nothing for line 0 (unknown).
pub(crate) fn line_suffix(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(":{line}")
    }
}

impl SessionError {
    /// The error with the line of its key in the session's TOML `text` (range errors are found
    /// after deserialising, where the lines are gone).
    pub(super) fn with_line(self, text: &str) -> SessionError {
        match self {
            SessionError::Invalid {
                path,
                line: 0,
                key,
                why,
            } => SessionError::Invalid {
                path,
                line: key_line(text, &key),
                key,
                why,
            },
            e => e,
        }
    }
}

/// 1-based line where `key` is written in `text`; for a key left at its default, the line of
/// the nearest enclosing table that is written; 0 when not even that is found.
pub(crate) fn key_line(text: &str, key: &str) -> usize {
    let Ok(doc) = ImDocument::parse(text) else {
        return 0;
    };
    let mut table: Option<&dyn TableLike> = Some(doc.as_table());
    let mut span = None;
    for segment in key.split('.') {
        let mut parts = segment.split('[');
        let name = parts.next().unwrap_or("");
        let Some((k, item)) = table.and_then(|t| t.get_key_value(name)) else {
            break;
        };
        span = k.span().or_else(|| item.span()).or(span);
        table = item.as_table_like();
        let mut item = Some(item);
        for index in parts {
            let i: usize = index.trim_end_matches(']').parse().unwrap_or(usize::MAX);
            (table, span) = match item {
                Some(Item::ArrayOfTables(a)) => match a.get(i) {
                    Some(t) => (Some(t as &dyn TableLike), t.span().or(span)),
                    None => (None, span),
                },
                Some(Item::Value(v)) => match v.as_array().and_then(|a| a.get(i)) {
                    Some(e) => (
                        e.as_inline_table().map(|t| t as &dyn TableLike),
                        e.span().or(span),
                    ),
                    None => (None, span),
                },
                _ => (None, span),
            };
            item = None;
        }
    }
    span.map_or(0, |s| line_at(text, s.start))
}

/// 1-based line of byte offset `at` in `text` (offsets past the end: the last line).
pub(crate) fn line_at(text: &str, at: usize) -> usize {
    text.as_bytes()[..at.min(text.len())]
        .iter()
        .filter(|&&c| c == b'\n')
        .count()
        + 1
}

#[cfg(test)]
mod tests {
    use super::key_line;

    #[test]
    fn keys_are_found_in_tables_arrays_and_dotted_keys() {
        let text = "schema = 1\n\n[run]\nspeed_kmh = 0\nnumerics.fine_step_us = 3\n\n\
                    [[run.irregularities]]\nkind = \"dip\"\n\n[[run.irregularities]]\n\
                    kind = \"x\"\nw = [1, 2]\n";
        assert_eq!(key_line(text, "schema"), 1);
        assert_eq!(key_line(text, "run.speed_kmh"), 4);
        assert_eq!(key_line(text, "run.numerics.fine_step_us"), 5);
        assert_eq!(key_line(text, "run.irregularities[1].kind"), 11);
        assert_eq!(key_line(text, "run.irregularities[1].w"), 12);
        // A key left at its default: the line of its table.
        assert_eq!(key_line(text, "run.friction"), 3);
        assert_eq!(key_line(text, "vehicle.model"), 0);
    }
}
