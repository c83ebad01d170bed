//! The content key of a measured crossing's slice sets: the bytes of each set's index (its
//! `.slcs` file, or a folder's positions table) and of every slice file the index names, read
//! once; kept with the files' stamps, so that while no stamp changed nothing is read again
//! (module `files`).

use super::files::{hash_bytes, stamps, Keyed};
use super::key::{Fnv, InputKey};
use crate::fileset::member_to_read;
use crate::fsutil::read::PROFILE;
use crate::fsutil::resolve as in_folder;
use crate::profile_io::measured::{slice_files, POSITIONS_FILE};
use crate::session::ProfileRef;
use std::hash::Hash;
use std::path::{Path, PathBuf};

/// The content keys of slice sets, kept with their files' stamps.
#[derive(Debug, Default)]
pub(crate) struct SliceKeys {
    /// The sets keyed last: the path a session names (from its folder) and its files' key.
    kept: Vec<(PathBuf, Keyed)>,
    /// Times the bytes of a slice set were read to key them (a set first keyed, or one whose
    /// stamps changed or had not settled).
    pub(crate) bytes_read: usize,
}

impl SliceKeys {
    /// The content key of each slice set of `refs` (paths relative to `base`; `None` for an
    /// entry without a path). A set whose files' stamps are all the ones kept and settled is
    /// not read; any other is read once and keyed again.
    pub(crate) fn keys(&mut self, base: &Path, refs: &[ProfileRef]) -> Vec<Option<InputKey>> {
        let mut kept = Vec::with_capacity(refs.len());
        let mut out = Vec::with_capacity(refs.len());
        for r in refs {
            let Some(p) = r.path.as_deref() else {
                out.push(None);
                continue;
            };
            let path = in_folder(base, p);
            let (index, table) = index_of(&path);
            let same = self.kept.iter().find(|(q, k)| {
                *q == path && k.files.first() == Some(&index) && k.stamps_unchanged()
            });
            let keyed = match same {
                Some((_, k)) => k.clone(),
                None => {
                    self.bytes_read += 1;
                    key_set(&index, table)
                }
            };
            out.push(Some(keyed.key));
            kept.push((path, keyed));
        }
        self.kept = kept;
        out
    }
}

/// The index file of the slice set at `path`: the `.slcs` file (a file set's member as its
/// manifest says, docs/export.md), or a folder's positions table (then `true`).
fn index_of(path: &Path) -> (PathBuf, bool) {
    let p = member_to_read(path);
    if p.is_dir() {
        (p.join(POSITIONS_FILE), true)
    } else {
        (p, false)
    }
}

/// The key of the slice set indexed by `index`: its bytes and those of every slice file it
/// names (relative to its folder), each read once, with the stamps taken before the bytes;
/// `table`: the index is a folder's positions table.
fn key_set(index: &Path, table: bool) -> Keyed {
    let mut h = Fnv::new();
    let (mut stamped, mut settled) = stamps(std::iter::once(index));
    let text = hash_bytes(&mut h, index, PROFILE)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let dir = index.parent().unwrap_or(Path::new(""));
    // The reader's own list; an index that does not parse keys by its own bytes (the set
    // cannot be read until it changes).
    let names = slice_files(index, &text, table).unwrap_or_default();
    let files: Vec<PathBuf> = names.iter().map(|n| dir.join(n)).collect();
    let (more, more_settled) = stamps(files.iter().map(PathBuf::as_path));
    stamped.extend(more);
    settled &= more_settled;
    for (n, f) in names.iter().zip(&files) {
        n.hash(&mut h);
        hash_bytes(&mut h, f, PROFILE);
    }
    let all = std::iter::once(index.to_path_buf()).chain(files).collect();
    Keyed::new(all, h.key(), (stamped, settled))
}
