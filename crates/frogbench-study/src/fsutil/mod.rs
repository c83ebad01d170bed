//! File helpers: atomic writes, the input primitive every reader uses ([`read`]), content
//! checksums, and paths relative to a folder.

pub mod read;

use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `bytes` to `path` atomically: into a new temporary file in the same folder
/// (`.<name>.<pid>.<n>.tmp`, created exclusively), flushed to disk, then renamed over `path`,
/// so that `path` always holds either its old content or all of the new one. The temporary
/// file is removed on failure, and the temporary files of earlier runs that were killed
/// (their process is gone) are removed on the next write of the same file. A symbolic link is
/// followed: its target is replaced (the link stays), and an existing file keeps its
/// permissions. A file with other names (hard links) is refused with
/// [`std::io::ErrorKind::InvalidInput`], nothing written: the rename would give `path` a new
/// file and leave the other names with the old content, and writing into the shared file in
/// place could leave it half-written (docs/reliability.md).
pub fn atomic_write(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    atomic_write_with(path, |w| w.write_all(bytes))
}

/// What a path that exists and is not a regular file is, in words (`None` for a regular file).
fn not_a_regular_file(m: &std::fs::Metadata) -> Option<&'static str> {
    let t = m.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() || t.is_block_device() {
            return Some("a device");
        }
        if t.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

/// Whether the file of metadata `meta` (links followed; `None`: it does not exist) may be
/// replaced by a rename: an error when it is a device, FIFO, socket or directory, or has other
/// names (hard links). The check of [`atomic_write`], also made before a file set is written.
pub(crate) fn check_replaceable(meta: Option<&std::fs::Metadata>) -> std::io::Result<()> {
    if let Some(kind) = meta.and_then(not_a_regular_file) {
        // A rename would replace the device, FIFO or socket (as root, e.g. /dev/full) with a
        // regular file, or fail on a directory after the content was written.
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("it is {kind}, not a regular file: refused, write to a file path"),
        ));
    }
    if let Some(others) = meta.map(other_names).filter(|&n| n > 0) {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "the file has {others} other name{} (hard links): replacing it would leave \
                 {} with the old content, and writing into it in place is not atomic; \
                 refused: write to another path, or remove the other links first",
                if others == 1 { "" } else { "s" },
                if others == 1 {
                    "that name"
                } else {
                    "those names"
                },
            ),
        ));
    }
    Ok(())
}

/// As [`atomic_write`], the content written by `fill` into a buffered writer of the temporary
/// file (for files too large to hold in memory: streamed result tables); an error of `fill`
/// leaves `path` as it was.
pub fn atomic_write_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let target = follow_links(path)?;
    let path = target.as_path();
    let meta = std::fs::metadata(path).ok();
    check_replaceable(meta.as_ref())?;
    let keep = meta.map(|m| m.permissions());
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::InvalidInput, "no file name"))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    remove_stale_temps(&dir, &name.to_string_lossy());
    let mut attempt = 0;
    let (tmp, mut file) = loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let tmp = dir.join(format!(
            ".{}.{}.{n}.tmp",
            name.to_string_lossy(),
            std::process::id()
        ));
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 100 => {
                attempt += 1;
            }
            Err(e) => return Err(e),
        }
    };
    let mut buffered = std::io::BufWriter::new(&mut file);
    let filled = fill(&mut buffered).and_then(|_| buffered.flush());
    drop(buffered);
    let written = filled
        .and_then(|_| match &keep {
            Some(p) => file.set_permissions(p.clone()),
            None => Ok(()),
        })
        .and_then(|_| file.sync_all())
        .and_then(|_| {
            drop(file);
            std::fs::rename(&tmp, path)
        });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    // Make the rename itself durable where the platform allows it (best effort).
    if let Ok(d) = std::fs::File::open(&dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// How many other names (hard links) the file of `m` has (0 where the platform does not say).
fn other_names(m: &std::fs::Metadata) -> u64 {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        m.nlink().saturating_sub(1)
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        0
    }
}

/// `path` with its symbolic links followed (up to 40, as the kernel does): the file a write
/// through `path` must replace. A link to a missing file gives that file's path.
pub fn follow_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(d) if to.is_relative() => d.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other(format!(
        "{}: too many levels of symbolic links",
        path.display()
    )))
}

/// Removes `.<name>.<pid>.<n>.tmp` files in `dir` left by an [`atomic_write`] whose process
/// is gone (killed midway); best effort, files of live processes are kept.
fn remove_stale_temps(dir: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let prefix = format!(".{name}.");
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(rest) = file
            .to_str()
            .and_then(|f| f.strip_prefix(&prefix))
            .and_then(|r| r.strip_suffix(".tmp"))
        else {
            continue;
        };
        let Some(pid) = rest.split('.').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != std::process::id() && !process_alive(pid) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// Whether process `pid` runs (Linux: its `/proc` entry; elsewhere assumed alive, so nothing
/// of another process is removed).
fn process_alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        true
    }
}

/// FNV-1a 64-bit hash of `bytes`, as `fnv1a64:` followed by 16 hex digits: the checksum
/// sessions keep for the profile files they use (detects a changed file, not tampering).
/// [`read::checksum_file`] gives the same of a file, streamed.
pub fn checksum(bytes: &[u8]) -> String {
    let mut h = Fnv1a::new();
    h.update(bytes);
    h.finish()
}

/// The running state of an FNV-1a 64-bit hash: [`checksum`] of bytes given piece by piece
/// (`update` of `a` then of `b` is the checksum of `a` followed by `b`).
#[derive(Debug, Clone)]
pub struct Fnv1a(u64);

impl Default for Fnv1a {
    fn default() -> Fnv1a {
        Fnv1a::new()
    }
}

impl Fnv1a {
    /// The state before any byte.
    pub fn new() -> Fnv1a {
        Fnv1a(0xcbf2_9ce4_8422_2325)
    }

    /// Hashes `bytes` after those given so far.
    pub fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// The checksum of the bytes given so far, as [`checksum`] writes it.
    pub fn finish(&self) -> String {
        format!("fnv1a64:{:016x}", self.0)
    }
}

/// The file `p` names, relative to the folder `base` unless `p` is absolute (how sessions and
/// data files name the files they refer to).
pub fn resolve(base: &Path, p: &str) -> PathBuf {
    let q = Path::new(p);
    if q.is_absolute() {
        q.to_path_buf()
    } else {
        base.join(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_known_values() {
        // Published FNV-1a 64 test vectors (Fowler/Noll/Vo): "" and "a".
        assert_eq!(checksum(b""), "fnv1a64:cbf29ce484222325");
        assert_eq!(checksum(b"a"), "fnv1a64:af63dc4c8601ec8c");
    }

    #[test]
    fn atomic_write_replaces_and_leaves_no_temp() {
        let dir = std::env::temp_dir().join(format!("frogbench-aw-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("x.txt");
        atomic_write(&p, b"one").unwrap();
        atomic_write(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert_eq!(left.len(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn atomic_write_refuses_directories_and_fifos_and_leaves_them_as_they_are() {
        // A rename would put a regular file where the FIFO (or a device) was.
        use std::os::unix::fs::FileTypeExt;
        let dir = std::env::temp_dir().join(format!("frogbench-aw-kind-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        let fifo = dir.join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        let e = atomic_write(&dir.join("sub"), b"x").unwrap_err();
        assert!(
            e.to_string().contains("a directory, not a regular file"),
            "{e}"
        );
        if made.is_ok_and(|s| s.success()) {
            let e = atomic_write(&fifo, b"x").unwrap_err();
            assert!(e.to_string().contains("a FIFO"), "{e}");
            assert!(std::fs::symlink_metadata(&fifo)
                .unwrap()
                .file_type()
                .is_fifo());
        }
        // Nothing else was created.
        assert!(std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .all(|e| !e.file_name().to_string_lossy().ends_with(".tmp")));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn atomic_write_refuses_a_hard_linked_file_and_keeps_both_names() {
        let dir = std::env::temp_dir().join(format!("frogbench-aw-hard-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b) = (dir.join("a.toml"), dir.join("b.toml"));
        std::fs::write(&a, b"old").unwrap();
        std::fs::hard_link(&a, &b).unwrap();
        let e = atomic_write(&b, b"new").unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput);
        assert!(e.to_string().contains("1 other name (hard links)"), "{e}");
        // Nothing written, no temporary left: both names keep the old content.
        assert_eq!(std::fs::read(&a).unwrap(), b"old");
        assert_eq!(std::fs::read(&b).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
        // With the other name gone, the write goes through.
        std::fs::remove_file(&a).unwrap();
        atomic_write(&b, b"new").unwrap();
        assert_eq!(std::fs::read(&b).unwrap(), b"new");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn atomic_write_follows_symlinks_keeps_permissions_and_cleans_stale_temps() {
        use std::os::unix::fs::PermissionsExt;
        let dir = std::env::temp_dir().join(format!("frogbench-aw-link-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("real")).unwrap();
        let target = dir.join("real/t.txt");
        std::fs::write(&target, b"old").unwrap();
        std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
        let link = dir.join("link.txt");
        std::os::unix::fs::symlink("real/t.txt", &link).unwrap();
        // A temporary file of a killed run (no such process) and one of this process.
        let stale = dir.join("real/.t.txt.4000000000.0.tmp");
        std::fs::write(&stale, b"half").unwrap();
        atomic_write(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o600);
        assert!(!stale.exists(), "stale temporary file left");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn atomic_write_into_missing_dir_fails_cleanly() {
        let p = std::env::temp_dir()
            .join("frogbench-no-such-dir-xyz")
            .join("f.txt");
        assert!(atomic_write(&p, b"x").is_err());
    }
}
