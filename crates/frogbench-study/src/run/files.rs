//! Whether input files changed: a key of their bytes ([`InputKey`]), asked of their metadata
//! first.
//!
//! A [`Stamp`] (size, modification and change times, device and inode) per file is taken
//! before its bytes are keyed. While every stamp is the one kept the bytes are not read; a
//! changed stamp reads them and compares their key, so a file touched with its content
//! unchanged keeps what was read from it and a changed one is read again. A stamp taken less
//! than [`SETTLE`] after its file's modification is not trusted (a write in the same tick of
//! the file system's clock would leave it unchanged): the bytes are keyed again until the file
//! has settled.

use super::key::{Fnv, InputKey};
use crate::fsutil::read::{read_bytes, InputKind};
use std::hash::Hash;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

/// How long after its modification a file's stamp is trusted to show its next change, s.
/// A file system keeps modification times to a tick `g` (nanoseconds on ext4, XFS and btrfs,
/// 1 s on ext3 and some NFS servers, 2 s on FAT): a write after a stamp taken `SETTLE >= g`
/// after the kept modification time gets a later one, so the stamp changes. 2 s covers FAT.
pub(crate) const SETTLE: Duration = Duration::from_secs(2);

/// What a file's metadata says of its content without reading it; equal stamps of a settled
/// file, the same bytes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Stamp {
    /// Size, bytes.
    len: u64,
    /// Modification time.
    modified: Option<SystemTime>,
    /// Device, inode and change time (s, ns) where the platform has them: a file replaced by
    /// another, or written and its modification time set back, has another.
    #[cfg(unix)]
    place: (u64, u64, i64, i64),
}

impl Stamp {
    /// The stamp of `path`, `None` when its metadata cannot be read.
    fn of(path: &Path) -> Option<Stamp> {
        let m = std::fs::metadata(path).ok()?;
        #[cfg(unix)]
        let place = {
            use std::os::unix::fs::MetadataExt;
            (m.dev(), m.ino(), m.ctime(), m.ctime_nsec())
        };
        Some(Stamp {
            len: m.len(),
            modified: m.modified().ok(),
            #[cfg(unix)]
            place,
        })
    }

    /// Whether the file was last modified at least [`SETTLE`] before `now`.
    fn settled(&self, now: SystemTime) -> bool {
        self.modified
            .and_then(|t| now.duration_since(t).ok())
            .is_some_and(|d| d >= SETTLE)
    }
}

/// The stamps of `files` and whether all of them settled (a file without a stamp never
/// does).
pub(crate) fn stamps<'a>(files: impl Iterator<Item = &'a Path>) -> (Vec<Option<Stamp>>, bool) {
    let now = SystemTime::now();
    let stamps: Vec<Option<Stamp>> = files.map(Stamp::of).collect();
    let settled = stamps
        .iter()
        .all(|s| s.as_ref().is_some_and(|s| s.settled(now)));
    (stamps, settled)
}

/// Adds the bytes of `file` to `h` (or, when it cannot be read, why), and gives the bytes.
/// Read through the input primitive: a device or a FIFO is refused, never waited on.
pub(crate) fn hash_bytes(h: &mut Fnv, file: &Path, kind: InputKind) -> Option<Vec<u8>> {
    match read_bytes(file, kind) {
        Ok(bytes) => {
            bytes.hash(h);
            Some(bytes)
        }
        Err(e) => {
            e.kind().to_string().hash(h);
            None
        }
    }
}

/// The key of the paths and bytes of `files`.
pub(crate) fn files_key<'a>(files: impl Iterator<Item = &'a Path>, kind: InputKind) -> InputKey {
    let mut h = Fnv::new();
    for f in files {
        f.hash(&mut h);
        hash_bytes(&mut h, f, kind);
    }
    h.key()
}

/// A content key of some files with their stamps when their bytes were keyed.
#[derive(Debug, Clone)]
pub(crate) struct Keyed {
    /// The files, in the order they were keyed.
    pub files: Vec<PathBuf>,
    /// The key of their bytes.
    pub key: InputKey,
    /// Their stamps before their bytes were read (a write between them changes the stamp).
    stamps: Vec<Option<Stamp>>,
    /// Whether every stamp settled before it was taken ([`SETTLE`]).
    settled: bool,
}

impl Keyed {
    /// `files` keyed by `key`, with `stamps` taken (by [`stamps`]) before their bytes were
    /// read.
    pub(crate) fn new(
        files: Vec<PathBuf>,
        key: InputKey,
        (stamps, settled): (Vec<Option<Stamp>>, bool),
    ) -> Keyed {
        Keyed {
            files,
            key,
            stamps,
            settled,
        }
    }

    /// Whether every file's stamp is the one kept and settled: then its bytes are the ones
    /// keyed and need not be read.
    pub(crate) fn stamps_unchanged(&self) -> bool {
        self.settled && stamps(self.files.iter().map(PathBuf::as_path)).0 == self.stamps
    }

    /// Whether the files' content is unchanged, by their stamps or, when a stamp changed or
    /// had not settled, by their bytes' key (`kind` caps the reads); `bytes_read` counts the
    /// times the bytes were read. The stamps kept follow the files when the key is the same.
    pub(crate) fn unchanged(&mut self, kind: InputKind, bytes_read: &mut usize) -> bool {
        let (now, settled) = stamps(self.files.iter().map(PathBuf::as_path));
        if self.settled && now == self.stamps {
            return true;
        }
        *bytes_read += 1;
        if files_key(self.files.iter().map(PathBuf::as_path), kind) != self.key {
            return false;
        }
        self.stamps = now;
        self.settled = settled;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stamp is trusted only [`SETTLE`] (2 s, FAT's tick) after its file's modification.
    #[test]
    fn a_stamp_settles_two_seconds_after_the_modification() {
        let at = |ago_ms: u64| Stamp {
            len: 0,
            modified: SystemTime::now().checked_sub(Duration::from_millis(ago_ms)),
            #[cfg(unix)]
            place: (0, 0, 0, 0),
        };
        let now = SystemTime::now();
        assert!(!at(1500).settled(now), "1.5 s: within FAT's 2 s tick");
        assert!(at(2500).settled(now));
        let unknown = Stamp {
            modified: None,
            ..at(0)
        };
        assert!(!unknown.settled(now), "no modification time: never settled");
    }
}
