//! The one way input files are read: regular files only, opened without blocking, read up to
//! a byte cap per kind of file (docs/reliability.md, "Reading input files").
//!
//! A device (`/dev/zero`), a FIFO, a directory or a socket is refused before it is opened, by
//! the type of the file a path leads to; the open itself is non-blocking on Unix, so a FIFO
//! swapped in between the check and the open cannot block, and the opened file's type is
//! checked again. A regular file is read through [`std::io::Read::take`] with one byte more
//! than its cap, so that a file that grows while it is read is still bounded. The errors
//! carry no path (the readers name the file) and never any of the file's content.

use super::not_a_regular_file;
use crate::memory::MAX_INPUT_BYTES;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// A kind of input file and the most bytes read of one: what it is, in words, for errors
/// ("a session file"), and its cap, bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputKind {
    /// What the file should be, with its article ("a session file").
    pub what: &'static str,
    /// The most bytes read of one file of the kind.
    pub max_bytes: u64,
}

impl InputKind {
    /// A kind named `what` with the common cap [`MAX_INPUT_BYTES`].
    pub const fn capped(what: &'static str) -> InputKind {
        InputKind {
            what,
            max_bytes: MAX_INPUT_BYTES,
        }
    }
}

/// Session files (and recovery files, campaign base and design sessions).
pub const SESSION: InputKind = InputKind::capped("a session file");
/// The models' TOML data files (vehicles, tracks, FE cases).
pub const DATA_FILE: InputKind = InputKind::capped("a data file");
/// Numeric tables (FE trajectories and pads files, VDBWN tables, irregularities).
pub const TABLE: InputKind = InputKind::capped("a numeric table");
/// Profile files, slice sets' indexes and their slice files.
pub const PROFILE: InputKind = InputKind::capped("a profile or slice file");
/// Campaign files.
pub const CAMPAIGN: InputKind = InputKind::capped("a campaign file");
/// The files a campaign names (its base and design sessions, wheels, data files).
pub const CAMPAIGN_INPUT: InputKind = InputKind::capped("a file a campaign names");

/// An error of kind `InvalidInput` with message `why`.
fn refused(why: String) -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::InvalidInput, why)
}

/// `Err` naming what `m` is when it is not a regular file.
fn check_regular(m: &std::fs::Metadata) -> std::io::Result<()> {
    match not_a_regular_file(m) {
        None => Ok(()),
        Some(kind) => Err(refused(format!(
            "it is {kind}, not a regular file: refused (give the path of a file)"
        ))),
    }
}

/// Opens `path` for reading, a regular file only (module documentation): the type of what
/// the path leads to is checked before the open, the open does not block (Unix), and the
/// opened file's type is checked again.
pub fn open_regular(path: &Path) -> std::io::Result<File> {
    // `metadata` follows symbolic links: the type of the file a read would reach.
    check_regular(&std::fs::metadata(path)?)?;
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        // A FIFO put in place after the check must not block the open (no writer); a
        // regular file reads the same with the flag.
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path)?;
    check_regular(&file.metadata()?)?;
    Ok(file)
}

/// The content of `path`, a regular file of `kind` (module documentation); more than
/// `kind.max_bytes` is an error naming the cap and the kind.
pub fn read_bytes(path: &Path, kind: InputKind) -> std::io::Result<Vec<u8>> {
    let file = open_regular(path)?;
    let mut bytes = Vec::new();
    file.take(kind.max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > kind.max_bytes {
        return Err(too_large(kind));
    }
    Ok(bytes)
}

/// The error of a file over the cap of `kind`.
fn too_large(kind: InputKind) -> std::io::Error {
    refused(format!(
        "larger than {}: not {} (the cap of the kind)",
        show_bytes(kind.max_bytes),
        kind.what
    ))
}

/// A byte count in MiB when whole, else in bytes.
fn show_bytes(n: u64) -> String {
    if n >= 1 << 20 && n.is_multiple_of(1 << 20) {
        format!("{} MiB", n >> 20)
    } else {
        format!("{n} bytes")
    }
}

/// As [`read_bytes`], as UTF-8 text (an error of kind `InvalidData` otherwise, as
/// [`std::fs::read_to_string`]).
pub fn read_text(path: &Path, kind: InputKind) -> std::io::Result<String> {
    String::from_utf8(read_bytes(path, kind)?).map_err(|e| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (invalid byte at offset {}): not {}",
                e.utf8_error().valid_up_to(),
                kind.what
            ),
        )
    })
}

/// A buffered reader of `path`, a regular file of `kind`, that ends with an error after
/// `kind.max_bytes` (for content streamed rather than held: checksums).
pub fn open_capped(path: &Path, kind: InputKind) -> std::io::Result<impl Read> {
    Ok(Capped {
        inner: open_regular(path)?.take(kind.max_bytes.saturating_add(1)),
        left: kind.max_bytes,
        kind,
    })
}

/// A reader that fails once more than `left` bytes came through.
struct Capped<R> {
    inner: R,
    left: u64,
    kind: InputKind,
}

impl<R: Read> Read for Capped<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        match self.left.checked_sub(n as u64) {
            Some(left) => {
                self.left = left;
                Ok(n)
            }
            None => Err(too_large(self.kind)),
        }
    }
}

/// The lines of `path`, a regular file, streamed (for files that may be larger than memory:
/// campaign result shards), each at most `max_line` bytes: a longer line is an error naming
/// its 1-based number and the cap. A line's ending (`\n`, `\r\n`) is removed.
pub fn lines_capped(
    path: &Path,
    max_line: usize,
) -> std::io::Result<impl Iterator<Item = std::io::Result<String>>> {
    Ok(CappedLines {
        reader: BufReader::new(open_regular(path)?),
        max_line,
        line: 0,
        done: false,
    })
}

/// The iterator of [`lines_capped`].
struct CappedLines<R> {
    reader: R,
    max_line: usize,
    line: usize,
    done: bool,
}

impl<R: BufRead> Iterator for CappedLines<R> {
    type Item = std::io::Result<String>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        self.line += 1;
        let mut buf = Vec::new();
        let cap = self.max_line as u64 + 2; // the line, "\r\n" and one byte more
        let read = (&mut self.reader).take(cap).read_until(b'\n', &mut buf);
        let n = match read {
            Ok(n) => n,
            Err(e) => {
                self.done = true;
                return Some(Err(e));
            }
        };
        if n == 0 {
            self.done = true;
            return None;
        }
        if buf.last() == Some(&b'\n') {
            buf.pop();
            if buf.last() == Some(&b'\r') {
                buf.pop();
            }
        }
        if buf.len() > self.max_line {
            self.done = true;
            return Some(Err(refused(format!(
                "line {} is longer than {} (the cap of a line)",
                self.line,
                show_bytes(self.max_line as u64)
            ))));
        }
        Some(String::from_utf8(buf).map_err(|_| {
            self.done = true;
            std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!("line {} is not UTF-8 text", self.line),
            )
        }))
    }
}

/// The [`super::checksum`] of the file `path` (a profile file), streamed through
/// [`open_capped`] with the cap of [`PROFILE`]: the file is never held in memory.
pub fn checksum_file(path: &Path) -> std::io::Result<String> {
    let mut r = open_capped(path, PROFILE)?;
    let mut h = super::Fnv1a::new();
    let mut buf = [0u8; 64 * 1024];
    loop {
        match r.read(&mut buf) {
            Ok(0) => return Ok(h.finish()),
            Ok(n) => h.update(&buf[..n]),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
}

#[cfg(test)]
#[path = "read_tests.rs"]
mod tests;
