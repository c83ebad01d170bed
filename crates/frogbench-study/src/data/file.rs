//! The shared steps of reading the small TOML data files (moving-track data in
//! `profiles/tracks/`, vehicle data in `profiles/vehicles/`): one error type that names the
//! file, the dotted key and what was expected; read, deserialise with the key path, range
//! checks, and the line of a key in the file's text.

use crate::check::{self, RangeError};
use serde::de::DeserializeOwned;
use std::path::Path;
use thiserror::Error;
use toml_edit::{ImDocument, Item, TableLike};

/// Why a data file could not be used.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DataFileError {
    /// The file could not be read.
    #[error("{path}: {why}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error text.
        why: String,
    },
    /// TOML syntax, an unknown key or a wrong type.
    #[error("{path}: {why}")]
    Parse {
        /// The file (or the built-in name).
        path: String,
        /// What was wrong, with the key path.
        why: String,
    },
    /// A value out of range.
    #[error("{path}{}: {key} = {}: {why}", line_suffix(*line), crate::check::show(*value))]
    Invalid {
        /// The file (or the built-in name).
        path: String,
        /// 1-based line of the key in the file (0: not known).
        line: usize,
        /// Dotted key.
        key: String,
        /// The value.
        value: f64,
        /// What was expected.
        why: String,
    },
}

/// Reads the text of `path` through the input primitive ([`crate::fsutil::read`]: a regular
/// file of at most 64 MiB, opened without blocking).
pub fn read(path: &Path) -> Result<String, DataFileError> {
    crate::fsutil::read::read_text(path, crate::fsutil::read::DATA_FILE).map_err(|e| {
        DataFileError::Io {
            path: path.display().to_string(),
            why: e.to_string(),
        }
    })
}

/// Deserialises TOML `text`; `origin` names the source in errors, which carry the key path.
pub fn parse<T: DeserializeOwned>(text: &str, origin: &str) -> Result<T, DataFileError> {
    let de = toml::Deserializer::new(text);
    serde_path_to_error::deserialize(de).map_err(|e| DataFileError::Parse {
        path: origin.to_string(),
        why: format!("{}: {}", e.path(), e.inner().message().trim()),
    })
}

/// An [`DataFileError::Invalid`] for `key = value` of `origin`.
pub fn invalid(origin: &str, key: &str, value: f64, why: impl Into<String>) -> DataFileError {
    DataFileError::Invalid {
        path: origin.to_string(),
        line: 0,
        key: key.to_string(),
        value,
        why: why.into(),
    }
}

/// Checks that every `(key, value)` of `positive` is finite and > 0 and every one of
/// `non_negative` finite and >= 0; the first failure names its key.
pub fn check_ranges(
    origin: &str,
    positive: &[(&str, f64)],
    non_negative: &[(&str, f64)],
) -> Result<(), DataFileError> {
    check::ranges(positive, non_negative).map_err(|e: RangeError| {
        invalid(origin, &e.key, e.value, format!("expected {}", e.expected))
    })
}

/// Checks that every `(key, value, lowest, highest)` of `limits` is finite and in
/// `lowest..=highest`; the first failure names its key.
pub fn check_within(origin: &str, limits: &[(&str, f64, f64, f64)]) -> Result<(), DataFileError> {
    check::within(limits).map_err(|e: RangeError| {
        invalid(origin, &e.key, e.value, format!("expected {}", e.expected))
    })
}

impl DataFileError {
    /// The error with the line of its key in the file's TOML `text` (range checks run after
    /// deserialising, where the lines are gone).
    pub fn with_line(self, text: &str) -> DataFileError {
        match self {
            DataFileError::Invalid {
                path,
                line: 0,
                key,
                value,
                why,
            } => DataFileError::Invalid {
                line: key_line(text, &key),
                path,
                key,
                value,
                why,
            },
            e => e,
        }
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Demo {
        a: f64,
    }

    #[test]
    fn errors_name_the_file_and_the_key() {
        let e = parse::<Demo>("a = \"x\"", "demo.toml").unwrap_err();
        assert!(e.to_string().starts_with("demo.toml: a"), "{e}");
        let e = check_ranges("demo.toml", &[("a", 1.0), ("b.c", 0.0)], &[]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "demo.toml: b.c = 0: expected a positive number"
        );
        let e = check_ranges("d", &[], &[("x", -1.0)]).unwrap_err();
        assert!(
            e.to_string().contains("x = -1: expected a number >= 0"),
            "{e}"
        );
        let e = check_ranges("d", &[("y", 1e300)], &[("x", f64::NAN)]).unwrap_err();
        assert_eq!(e.to_string(), "d: x = NaN: expected a number >= 0");
        let e = read(Path::new("/nonexistent/frogbench.toml")).unwrap_err();
        assert!(matches!(e, DataFileError::Io { .. }));
    }
}
