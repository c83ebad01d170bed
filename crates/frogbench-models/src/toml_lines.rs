//! Where a key is written in a TOML text: the line of a dotted key (`a.b[2].c`) for error
//! messages that name the line, since range checks run after deserialising, where the lines
//! are gone. The FE case reader uses it; the study layer's data files share it.

use toml_edit::{ImDocument, Item, TableLike};

/// `:line` of a message, or nothing for line 0 (unknown).
pub fn line_suffix(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(":{line}")
    }
}

/// 1-based line of byte offset `at` in `text` (offsets past the end: the last line).
pub fn line_at(text: &str, at: usize) -> usize {
    text.as_bytes()[..at.min(text.len())]
        .iter()
        .filter(|&&c| c == b'\n')
        .count()
        + 1
}

/// 1-based line where `key` is written in `text`; for a key left at its default, the line of
/// the nearest enclosing table that is written; 0 when not even that is found.
pub fn key_line(text: &str, key: &str) -> usize {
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
