//! Why an FE case file was refused: the file, and the line or the field.

use crate::track::fe::FeError;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why an FE case file, or a table it names, was refused, or a value of the case it gives.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FeCaseError {
    /// A value refused by the models, not (yet) placed in a file: a session's edit of the
    /// case, or a check before [`FeCaseError::in_file`] names the file.
    #[error(transparent)]
    Model(#[from] FeError),
    /// A file could not be read.
    #[error("{}: {message}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// A data file does not parse; `field` is the dotted path where parsing failed.
    #[error("{}: at `{field}`: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// Dotted path of the field (empty at the top level).
        field: String,
        /// The parser's message.
        message: String,
    },
    /// A value in a data file is out of range.
    #[error("{}{}: {source}", path.display(), crate::data::file::line_suffix(*line))]
    InFile {
        /// The file.
        path: PathBuf,
        /// 1-based line of the field in the file (0: not known).
        line: usize,
        /// The models' validation error.
        source: FeError,
    },
    /// A CSV table is malformed.
    #[error("{}: line {line}: {message}", path.display())]
    Csv {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

impl FeCaseError {
    /// The same error attributed to the file `path`, at the line of its field in the file's
    /// TOML `text` (empty: no line); an error that names its file already is kept.
    pub fn in_file(self, path: &Path, text: &str) -> FeCaseError {
        match self {
            FeCaseError::Model(e) => FeCaseError::InFile {
                path: path.to_path_buf(),
                line: match &e {
                    FeError::Invalid { field, .. } if !text.is_empty() => {
                        crate::data::file::key_line(text, field)
                    }
                    _ => 0,
                },
                source: e,
            },
            e => e,
        }
    }
}
