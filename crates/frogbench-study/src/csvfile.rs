//! Reading the small numeric tables of the models (VDBWN and trajectory tables of FE cases,
//! pads files, measured irregularities) with the `csv` crate, one row deserialised per line
//! into a serde type (e.g. `(f64, f64)` or `(f64, f64, Option<f64>)`).
//!
//! Every table accepts `#` comments (to the end of the line) and blank lines; fields are
//! trimmed. Errors name the file, the 1-based line and what was expected, the column by name,
//! and never quote the file's content (a table named by a case or session may be any file,
//! e.g. a wrong path to a system file). Files are read through [`crate::fsutil::read`].

use serde::de::DeserializeOwned;
use std::path::Path;
use thiserror::Error;

/// Why a table could not be read.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("{path}:{line}: {why}")]
pub struct CsvError {
    /// The file (or the built-in name).
    pub path: String,
    /// 1-based line (0 when the file could not be read).
    pub line: usize,
    /// What was expected.
    pub why: String,
}

/// How the fields of a line are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Separator {
    /// Commas (`x_mm,vdbwn_mm`).
    Comma,
    /// Any run of white space, commas or semicolons (`-1.0 0`, `-1.0;0`).
    Loose,
}

/// The layout of a table.
#[derive(Debug, Clone, Copy)]
pub struct Table<'a> {
    /// Column names, in order; shown in errors.
    pub columns: &'a [&'a str],
    /// How many leading columns every row must have (the rest are optional).
    pub required: usize,
    /// Whether the first line (after comments) is a header naming the columns: its first
    /// `required` names must be those of `columns`, further names the optional ones in order.
    pub header: bool,
    /// How the fields are separated.
    pub separator: Separator,
    /// Fewest data rows accepted.
    pub min_rows: usize,
}

impl<'a> Table<'a> {
    /// A comma-separated table whose first line names the `columns`, the first `required` of
    /// them in every row, at least `min_rows` rows.
    pub const fn with_header(columns: &'a [&'a str], required: usize, min_rows: usize) -> Self {
        Table {
            columns,
            required,
            header: true,
            separator: Separator::Comma,
            min_rows,
        }
    }

    /// A table without a header, every column in every row, fields separated by
    /// [`Separator::Loose`], at least `min_rows` rows.
    pub const fn loose(columns: &'a [&'a str], min_rows: usize) -> Self {
        Table {
            columns,
            required: columns.len(),
            header: false,
            separator: Separator::Loose,
            min_rows,
        }
    }
}

/// One data row and its 1-based line.
#[derive(Debug, Clone, PartialEq)]
pub struct Row<T> {
    /// 1-based line in the file.
    pub line: usize,
    /// The deserialised row.
    pub value: T,
}

/// Reads the table `path` (layout [`Table`]).
pub fn read<T: DeserializeOwned>(path: &Path, t: &Table) -> Result<Vec<Row<T>>, CsvError> {
    let origin = path.display().to_string();
    let text =
        crate::fsutil::read::read_text(path, crate::fsutil::read::TABLE).map_err(|e| CsvError {
            path: origin.clone(),
            line: 0,
            why: e.to_string(),
        })?;
    parse(&text, &origin, t)
}

/// As [`read`], on text already read; `origin` names it in errors.
pub fn parse<T: DeserializeOwned>(
    text: &str,
    origin: &str,
    t: &Table,
) -> Result<Vec<Row<T>>, CsvError> {
    let err = |line: usize, why: String| CsvError {
        path: origin.to_string(),
        line,
        why,
    };
    // The reader sees the non-blank lines without comments; `lines[k]` is the file's line
    // of its line `k + 1`.
    let (lines, kept): (Vec<usize>, Vec<String>) = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, clean_line(l, t.separator)))
        .filter(|(_, l)| !l.is_empty())
        .unzip();
    let joined = kept.join("\n");
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(joined.as_bytes());
    let line_of = |p: Option<&csv::Position>| {
        p.and_then(|p| lines.get(usize::try_from(p.line()).unwrap_or(0).wrapping_sub(1)))
            .copied()
            .unwrap_or(0)
    };
    let mut header = t.header;
    let mut rows = Vec::new();
    for rec in reader.records() {
        let rec = rec.map_err(|e| err(line_of(e.position()), e.to_string()))?;
        let line = line_of(rec.position());
        if header {
            check_header(&rec, t).map_err(|why| err(line, why))?;
            header = false;
            continue;
        }
        rows.push(Row {
            line,
            value: row(&rec, t).map_err(|why| err(line, why))?,
        });
    }
    if rows.len() < t.min_rows {
        return Err(err(
            text.lines().count().max(1),
            format!(
                "expected at least {} data rows, found {}",
                t.min_rows,
                rows.len()
            ),
        ));
    }
    Ok(rows)
}

/// The line without its comment, trimmed, with the fields comma-separated.
fn clean_line(raw: &str, sep: Separator) -> String {
    let line = raw.split('#').next().unwrap_or("").trim();
    match sep {
        Separator::Comma => line.to_string(),
        Separator::Loose => line
            .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
            .filter(|s| !s.is_empty())
            .collect::<Vec<_>>()
            .join(","),
    }
}

fn check_header(rec: &csv::StringRecord, t: &Table) -> Result<(), String> {
    let names: Vec<&str> = rec.iter().collect();
    let ok = names.len() >= t.required
        && names.len() <= t.columns.len()
        && names.iter().zip(t.columns).all(|(a, b)| a == b);
    if ok {
        return Ok(());
    }
    let (req, opt) = t.columns.split_at(t.required.min(t.columns.len()));
    let optional: String = opt.iter().map(|c| format!("[,{c}]")).collect();
    Err(format!(
        "expected the header `{}{optional}`, found a line of {} field{} that is not it (the \
         line is not shown)",
        req.join(","),
        names.len(),
        if names.len() == 1 { "" } else { "s" }
    ))
}

fn row<T: DeserializeOwned>(rec: &csv::StringRecord, t: &Table) -> Result<T, String> {
    let name = |k: usize| t.columns.get(k).copied().unwrap_or("?");
    if rec.len() < t.required || rec.len() > t.columns.len() {
        let want = if t.required == t.columns.len() {
            format!("{}", t.required)
        } else {
            format!("{} to {}", t.required, t.columns.len())
        };
        return Err(format!(
            "expected {want} columns ({}), found {}",
            t.columns.join(","),
            rec.len()
        ));
    }
    for (k, f) in rec.iter().enumerate() {
        if f.is_empty() && k < t.required {
            return Err(format!("{} is missing", name(k)));
        }
        if f.parse::<f64>().is_ok_and(|v| !v.is_finite()) {
            return Err(format!(
                "column {}: expected a finite number, found NaN or infinity",
                name(k)
            ));
        }
    }
    // Absent optional columns are empty fields (`None` for an `Option`).
    let mut full = rec.clone();
    while full.len() < t.columns.len() {
        full.push_field("");
    }
    full.deserialize(None).map_err(|e| match e.kind() {
        csv::ErrorKind::Deserialize { err, .. } => {
            let k = usize::try_from(err.field().unwrap_or(0)).unwrap_or(usize::MAX);
            match err.kind() {
                csv::DeserializeErrorKind::ParseFloat(_)
                | csv::DeserializeErrorKind::ParseInt(_) => {
                    format!(
                        "column {}: expected a number (the field is not shown)",
                        name(k)
                    )
                }
                other => format!("{} ({other})", name(k)),
            }
        }
        _ => e.to_string(),
    })
}

#[cfg(test)]
#[path = "csvfile_tests.rs"]
mod tests;
