//! File sets: several index files whose data files belong together (a crossing's nose-rail and
//! wing-rail `.slcs` slice sets), written so that a reader never sees a mix of two writes
//! (docs/export.md, "How a slice set is switched").
//!
//! A set called `name` in folder `dir` is:
//! - `name.set.vN/`: the version folder of write `N`: every data file, a copy of every index
//!   file naming the data files relative to the folder, and the marker file [`MARKER_FILE`]
//!   that identifies the folder as frogbench's;
//! - `name.set`: the manifest, the one switch: it names the current version and its members;
//! - the members (index files) at the top of `dir`, naming the data files through the version
//!   folder (`name.set.vN/...`) and carrying the marker line of their version, for every
//!   program that reads them directly;
//! - `name.set.lock` while a write runs (process id and start time of the writer).
//!
//! The plan of a write: lock; fill a temporary folder (marker first); check it (the caller's
//! `verify`); rename it into `name.set.vN/`; replace the manifest (the switch); replace each
//! member at the top; remove the earlier version folders carrying the marker; unlock. A reader
//! that goes through [`member_to_read`] finds the manifest and reads the current version's
//! copy of a member whose marker is not the manifest's: killed at any step, the set reads as
//! the whole previous write or the whole new one.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use thiserror::Error;

/// The extension of a set's manifest (`<name>.set`).
pub const MANIFEST_EXT: &str = "set";

/// The file in every version folder that marks it as written by frogbench.
pub const MARKER_FILE: &str = ".frogbench-set";

/// How long a write waits for another writer of the same set to finish before it refuses.
pub const LOCK_WAIT: Duration = Duration::from_secs(5);

/// Largest manifest read, bytes (a manifest names a folder and a few files).
const MANIFEST_CAP: u64 = 64 * 1024;

/// An empty lock file older than this is taken for one of a writer killed between creating
/// and filling it.
const EMPTY_LOCK_AGE: Duration = Duration::from_secs(10);

/// One data file of a set: its path inside the version folder (`/`-separated) and content.
#[derive(Debug, Clone, PartialEq)]
pub struct SetFile {
    /// Path inside the version folder, e.g. `frog_nose/slice_001.txt`.
    pub path: String,
    /// The content.
    pub bytes: Vec<u8>,
}

/// The text of a member given the prefix of its data files' names (`""` in the version folder,
/// `"<name>.set.vN/"` at the top) and the marker line to put into a comment.
pub type MemberText<'a> = Box<dyn Fn(&str, &str) -> String + 'a>;

/// One index file of a set.
pub struct Member<'a> {
    /// Its file name in the set's folder, e.g. `frog_nose.slcs`.
    pub name: String,
    /// Its text.
    pub text: MemberText<'a>,
}

/// A set to write.
pub struct FileSet<'a> {
    /// The folder of the set (its links already followed, [`follow_links`]).
    pub dir: PathBuf,
    /// The set's name: `<name>.set`, `<name>.set.vN/`.
    pub name: String,
    /// The index files.
    pub members: Vec<Member<'a>>,
    /// The data files.
    pub files: Vec<SetFile>,
}

/// What a write left.
#[derive(Debug, Clone, PartialEq)]
pub struct WrittenSet {
    /// The version number.
    pub version: u64,
    /// The version folder.
    pub folder: PathBuf,
    /// The members at the top of the set's folder, in order.
    pub members: Vec<PathBuf>,
    /// The data files at their final paths, in order.
    pub files: Vec<PathBuf>,
}

/// Why a set was not written.
#[derive(Debug, Error)]
pub enum SetError {
    /// A file operation failed; the set is as it was (or, `committed`, the new one, whose
    /// members at the top may lag until the next write: frogbench reads them through the
    /// manifest).
    #[error("{}: {source}{}", path.display(), if *committed { " (the new set is in place; the files at the top are updated by the next export)" } else { "; nothing changed" })]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
        /// Whether the manifest had been switched to the new version.
        committed: bool,
    },
    /// Another write of the same set holds the lock.
    #[error(
        "{} is held by {holder}: another export writes this set; waited {} s, refused (remove \
         the lock file if no frogbench runs)",
        lock.display(),
        LOCK_WAIT.as_secs()
    )]
    Locked {
        /// The lock file.
        lock: PathBuf,
        /// Who holds it, from its content.
        holder: String,
    },
    /// The set is not acceptable (the caller's check of the filled folder, or a name clash).
    #[error("{0}")]
    Refused(String),
    /// Stopped after a given step (a simulated kill in tests): nothing cleaned up.
    #[error("stopped after step {0} (simulated kill)")]
    Stopped(usize),
}

/// Test hooks of a write: stop (as if killed) or fail (as on a full disk) after a step.
#[doc(hidden)]
#[derive(Debug, Clone, Default)]
pub struct Plan {
    /// Stop after this many steps, leaving everything as a kill would.
    pub stop_after: Option<usize>,
    /// Fail with an I/O error after this many steps (the normal clean-up runs).
    pub fail_after: Option<usize>,
    /// Steps taken so far.
    pub steps: usize,
}

impl Plan {
    fn step(&mut self, path: &Path) -> Result<(), SetError> {
        self.steps += 1;
        if self.stop_after == Some(self.steps) {
            return Err(SetError::Stopped(self.steps));
        }
        if self.fail_after == Some(self.steps) {
            return Err(io_err(
                path,
                std::io::Error::other("no space left on device (simulated)"),
            ));
        }
        Ok(())
    }
}

fn io_err(path: &Path, source: std::io::Error) -> SetError {
    SetError::Io {
        path: path.to_path_buf(),
        source,
        committed: false,
    }
}

/// The marker of version `v` of set `name`: in the marker file, and in a comment of each
/// member at the top.
pub fn marker(name: &str, v: u64) -> String {
    format!("frogbench file set '{name}' version {v}")
}

/// `path` with its symbolic links followed: where a write through it goes
/// ([`crate::fsutil::follow_links`]).
pub use crate::fsutil::follow_links;

/// Writes `set` (see the module's plan); `verify` checks the filled version folder before
/// anything is switched (an error refuses the write, nothing changed).
pub fn write_set(
    set: &FileSet<'_>,
    verify: &dyn Fn(&Path) -> Result<(), String>,
) -> Result<WrittenSet, SetError> {
    write_set_planned(set, verify, &mut Plan::default())
}

/// As [`write_set`] with the test hooks of `plan`.
#[doc(hidden)]
pub fn write_set_planned(
    set: &FileSet<'_>,
    verify: &dyn Fn(&Path) -> Result<(), String>,
    plan: &mut Plan,
) -> Result<WrittenSet, SetError> {
    let dir = folder(&set.dir);
    let lock = Lock::take(&dir, &set.name)?;
    let mut state = Progress::default();
    let r = write_locked(set, &dir, verify, plan, &mut state);
    match &r {
        Err(SetError::Stopped(_)) => std::mem::forget(lock),
        Err(_) => {
            // Nothing of a write that failed before its switch stays.
            if let Some(t) = &state.temp {
                let _ = std::fs::remove_dir_all(t);
            }
            if let (Some(f), false) = (&state.folder, state.committed) {
                let _ = std::fs::remove_dir_all(f);
            }
        }
        Ok(_) => {}
    }
    r
}

/// What a write has made so far (for the clean-up of a failed one).
#[derive(Default)]
struct Progress {
    temp: Option<PathBuf>,
    folder: Option<PathBuf>,
    committed: bool,
}

fn folder(dir: &Path) -> PathBuf {
    if dir.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        dir.to_path_buf()
    }
}

fn write_locked(
    set: &FileSet<'_>,
    dir: &Path,
    verify: &dyn Fn(&Path) -> Result<(), String>,
    plan: &mut Plan,
    state: &mut Progress,
) -> Result<WrittenSet, SetError> {
    // A member at the top that a rename cannot replace (a device, a FIFO, a folder, a file
    // with other names) is refused before anything is written, not after the switch.
    for m in &set.members {
        let p = dir.join(&m.name);
        crate::fsutil::check_replaceable(std::fs::metadata(&p).ok().as_ref())
            .map_err(|e| SetError::Refused(format!("{}: {e}; nothing changed", p.display())))?;
    }
    plan.step(dir)?;
    let manifest_path = dir.join(format!("{}.{MANIFEST_EXT}", set.name));
    let previous = match std::fs::symlink_metadata(&manifest_path) {
        Err(_) => None,
        Ok(_) => Some(Manifest::read(&manifest_path).map_err(|why| {
            SetError::Refused(format!(
                "{}: {why}; it is not a frogbench file-set manifest: refused, move it away",
                manifest_path.display()
            ))
        })?),
    };
    let version = next_version(dir, &set.name, previous.as_ref());
    let vname = format!("{}.set.v{version}", set.name);
    let temp = dir.join(format!(".{vname}.{}.tmp", std::process::id()));
    std::fs::create_dir(&temp).map_err(|e| io_err(&temp, e))?;
    state.temp = Some(temp.clone());
    let mark = marker(&set.name, version);
    put(&temp.join(MARKER_FILE), format!("{mark}\n").as_bytes())?;
    plan.step(&temp)?;
    for f in &set.files {
        let p = temp.join(&f.path);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).map_err(|e| io_err(parent, e))?;
        }
        put(&p, &f.bytes)?;
        plan.step(&p)?;
    }
    for m in &set.members {
        let p = temp.join(&m.name);
        put(&p, (m.text)("", &mark).as_bytes())?;
        plan.step(&p)?;
    }
    sync_tree(&temp);
    verify(&temp).map_err(SetError::Refused)?;
    let final_dir = dir.join(&vname);
    std::fs::rename(&temp, &final_dir).map_err(|e| io_err(&final_dir, e))?;
    state.temp = None;
    state.folder = Some(final_dir.clone());
    sync_dir(dir);
    plan.step(&final_dir)?;
    // The switch.
    let manifest = Manifest {
        set: set.name.clone(),
        version,
        folder: vname.clone(),
        members: set.members.iter().map(|m| m.name.clone()).collect(),
    };
    crate::fsutil::atomic_write(&manifest_path, manifest.text().as_bytes())
        .map_err(|e| io_err(&manifest_path, e))?;
    state.committed = true;
    plan.step(&manifest_path)?;
    let committed = |e: SetError| match e {
        SetError::Io { path, source, .. } => SetError::Io {
            path,
            source,
            committed: true,
        },
        e => e,
    };
    let mut members = Vec::new();
    for m in &set.members {
        let p = dir.join(&m.name);
        crate::fsutil::atomic_write(&p, (m.text)(&format!("{vname}/"), &mark).as_bytes())
            .map_err(|e| committed(io_err(&p, e)))?;
        plan.step(&p).map_err(committed)?;
        members.push(p);
    }
    // Members of earlier writes that this one no longer has, where they are frogbench's: the
    // previous manifest's, and those of every earlier version folder still here (a write
    // killed after its switch left its predecessor's folder, whose members the manifest it
    // switched to no longer names).
    let folders = own_folders(dir, &set.name);
    let mut stale: Vec<String> = previous.iter().flat_map(|p| p.members.clone()).collect();
    for f in folders.iter().filter(|f| **f != final_dir) {
        stale.extend(top_files(f).into_iter().filter(|n| n != MARKER_FILE));
    }
    stale.sort();
    stale.dedup();
    for old in &stale {
        if !manifest.members.contains(old) {
            let p = dir.join(old);
            if read_head(&p)
                .is_some_and(|t| t.contains(&format!("frogbench file set '{}' ", set.name)))
            {
                let _ = std::fs::remove_file(&p);
            }
            plan.step(&p).map_err(committed)?;
        }
    }
    for old in folders {
        if old != final_dir {
            let _ = std::fs::remove_dir_all(&old);
            plan.step(&old).map_err(committed)?;
        }
    }
    Ok(WrittenSet {
        version,
        folder: final_dir.clone(),
        members,
        files: set.files.iter().map(|f| final_dir.join(&f.path)).collect(),
    })
}

/// The names of the regular files at the top of folder `dir` (a version folder's members and
/// marker).
fn top_files(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
        .filter_map(|e| e.file_name().into_string().ok())
        .collect()
}

/// Writes `bytes` to the new file `p` (created exclusively) and flushes it to disk.
fn put(p: &Path, bytes: &[u8]) -> Result<(), SetError> {
    let mut f = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(p)
        .map_err(|e| io_err(p, e))?;
    f.write_all(bytes)
        .and_then(|_| f.sync_all())
        .map_err(|e| io_err(p, e))
}

/// Flushes the folders of the tree under `dir` (their entries; best effort).
fn sync_tree(dir: &Path) {
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        if e.file_type().is_ok_and(|t| t.is_dir()) {
            sync_dir(&e.path());
        }
    }
    sync_dir(dir);
}

fn sync_dir(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

/// 1 + the largest version of set `name` in `dir`: the manifest's, the version folders' and
/// the temporary folders' (any of them, frogbench's or not, so that no name is reused).
fn next_version(dir: &Path, name: &str, manifest: Option<&Manifest>) -> u64 {
    let prefix = format!("{name}.set.v");
    let found = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let f = e.file_name().into_string().ok()?;
            let f = f.strip_prefix('.').unwrap_or(&f).to_string();
            let rest = f.strip_prefix(&prefix)?;
            rest.split('.').next()?.parse::<u64>().ok()
        })
        .max();
    found
        .into_iter()
        .chain(manifest.map(|m| m.version))
        .max()
        .unwrap_or(0)
        + 1
}

/// The folders of set `name` in `dir` that frogbench wrote: version folders `name.set.vN/` and
/// temporary folders `.name.set.vN.<pid>.tmp/` holding the marker of their own version. Called
/// under the lock, so a temporary folder is one of a write that was killed.
fn own_folders(dir: &Path, name: &str) -> Vec<PathBuf> {
    let prefix = format!("{name}.set.v");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let f = e.file_name().into_string().ok()?;
            let (inner, temp) = match f.strip_prefix('.').and_then(|t| t.strip_suffix(".tmp")) {
                Some(t) => (t.to_string(), true),
                None => (f.clone(), false),
            };
            let rest = inner.strip_prefix(&prefix)?;
            let mut parts = rest.split('.');
            let n = parts.next()?.parse::<u64>().ok()?;
            let tail: Vec<&str> = parts.collect();
            let shape_ok = if temp {
                tail.len() == 1 && tail[0].parse::<u32>().is_ok()
            } else {
                tail.is_empty()
            };
            if !shape_ok || !e.file_type().ok()?.is_dir() {
                return None;
            }
            if temp {
                // Killed between making it and its marker: empty, removing it loses nothing.
                let _ = std::fs::remove_dir(e.path());
            }
            let m = read_head(&e.path().join(MARKER_FILE))?;
            (m.trim_end() == marker(name, n)).then(|| e.path())
        })
        .collect();
    v.sort();
    v
}

/// The first 4 KiB of the regular file `p`, as text (`None` when it is not one or unreadable).
fn read_head(p: &Path) -> Option<String> {
    let m = std::fs::symlink_metadata(p).ok()?;
    if !m.file_type().is_file() {
        return None;
    }
    let mut buf = Vec::new();
    std::fs::File::open(p)
        .ok()?
        .take(4096)
        .read_to_end(&mut buf)
        .ok()?;
    Some(String::from_utf8_lossy(&buf).into_owned())
}

/// A set's manifest: which version is current and which members it has.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The set's name.
    pub set: String,
    /// The current version.
    pub version: u64,
    /// The current version folder, relative to the manifest's folder.
    pub folder: String,
    /// The members' file names.
    pub members: Vec<String>,
}

impl Manifest {
    /// The manifest's text (TOML, with a comment saying what it is).
    pub fn text(&self) -> String {
        let body = toml::to_string(self).unwrap_or_default();
        format!(
            "# frogbench file set: the current version of '{}' (docs/export.md). Written by \
             frogbench; a reader of the members goes through it.\n{body}",
            self.set
        )
    }

    /// Reads the manifest at `path`: a regular file of at most 64 KiB whose folder is a plain
    /// name (`<set>.set.vN`).
    pub fn read(path: &Path) -> Result<Manifest, String> {
        let m = std::fs::symlink_metadata(path).map_err(|e| e.to_string())?;
        if !m.file_type().is_file() || m.len() > MANIFEST_CAP {
            return Err("not a regular file of at most 64 KiB".into());
        }
        let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
        let m: Manifest = toml::from_str(&text).map_err(|e| e.message().to_string())?;
        if m.folder != format!("{}.set.v{}", m.set, m.version) {
            return Err(format!(
                "its folder '{}' is not the version folder {}.set.v{}",
                m.folder, m.set, m.version
            ));
        }
        Ok(m)
    }
}

/// The file a reader of the member `path` should read: `path` itself, unless a manifest in the
/// folder of its link target names it as a member of a set, then the target (its data files
/// are named relative to the target's folder) if it carries the manifest's version marker,
/// else the manifest's version folder's copy (the top was not yet, or no longer, switched).
pub fn member_to_read(path: &Path) -> PathBuf {
    let Ok(target) = follow_links(path) else {
        return path.to_path_buf();
    };
    let (Some(dir), Some(file)) = (target.parent(), target.file_name()) else {
        return path.to_path_buf();
    };
    let file = file.to_string_lossy().into_owned();
    let Some(m) = manifest_of(&folder(dir), &file) else {
        return path.to_path_buf();
    };
    let mark = marker(&m.set, m.version);
    let current = read_head(&target).is_some_and(|t| {
        t.lines().take(20).any(|l| {
            l.find(&mark).is_some_and(|i| {
                !l[i + mark.len()..]
                    .chars()
                    .next()
                    .is_some_and(|c| c.is_ascii_digit())
            })
        })
    });
    let copy = dir.join(&m.folder).join(&file);
    if !current && copy.is_file() {
        copy
    } else {
        target
    }
}

/// The manifest in `dir` that names `file` as a member (at most 16 manifests are looked at).
fn manifest_of(dir: &Path, file: &str) -> Option<Manifest> {
    std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .filter(|e| {
            Path::new(&e.file_name())
                .extension()
                .is_some_and(|x| x == MANIFEST_EXT)
        })
        .take(16)
        .filter_map(|e| Manifest::read(&e.path()).ok())
        .find(|m| m.members.iter().any(|n| n == file))
}

/// The lock of a set's write: `<name>.set.lock`, created exclusively, holding the writer's
/// process id and start time; removed when dropped.
struct Lock {
    path: PathBuf,
}

impl Drop for Lock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

impl Lock {
    /// Takes the lock of set `name` in `dir`: waits up to [`LOCK_WAIT`] for a live holder,
    /// takes over the lock of a writer that is gone.
    fn take(dir: &Path, name: &str) -> Result<Lock, SetError> {
        let path = dir.join(format!("{name}.{MANIFEST_EXT}.lock"));
        let me = format!("pid {} start {}\n", std::process::id(), start_of("self"));
        let start = Instant::now();
        loop {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    let lock = Lock { path: path.clone() };
                    f.write_all(me.as_bytes())
                        .and_then(|_| f.sync_all())
                        .map_err(|e| io_err(&path, e))?;
                    return Ok(lock);
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let held = std::fs::read_to_string(&path).unwrap_or_default();
                    if holder_gone(&path, &held) {
                        take_over(&path, &held);
                        continue;
                    }
                    if start.elapsed() >= LOCK_WAIT {
                        let holder = match held.trim() {
                            "" => "a writer that has not yet said who it is".to_string(),
                            h => format!("process {h}"),
                        };
                        return Err(SetError::Locked { lock: path, holder });
                    }
                    std::thread::sleep(Duration::from_millis(50));
                }
                Err(e) => return Err(io_err(&path, e)),
            }
        }
    }
}

/// Whether the writer named by the lock content `held` is gone: its process does not run, or
/// a process of that id started at another time (the id reused). An empty lock counts as gone
/// once it is older than [`EMPTY_LOCK_AGE`]. Where the platform does not tell, never.
fn holder_gone(path: &Path, held: &str) -> bool {
    let mut w = held.split_whitespace();
    let (Some("pid"), Some(pid), Some("start"), Some(start)) =
        (w.next(), w.next(), w.next(), w.next())
    else {
        let old = std::fs::metadata(path)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age > EMPTY_LOCK_AGE);
        return held.trim().is_empty() && old;
    };
    if !cfg!(target_os = "linux") {
        return false;
    }
    let Ok(pid) = pid.parse::<u32>() else {
        return false;
    };
    let now = start_of(&pid.to_string());
    now.is_empty() || now != start
}

/// Takes over the lock at `path` of a writer that is gone (content `held`): moved aside by a
/// rename (one writer wins it), and put back if what was moved is not what was judged gone (a
/// live writer took it in between).
fn take_over(path: &Path, held: &str) {
    static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let aside = path.with_extension(format!("lock.{}.{n}.gone", std::process::id()));
    if std::fs::rename(path, &aside).is_err() {
        return;
    }
    if std::fs::read_to_string(&aside).unwrap_or_default() != held {
        let _ = std::fs::hard_link(&aside, path);
    }
    let _ = std::fs::remove_file(&aside);
}

/// The start time of process `pid` (`self` or a number) in clock ticks since boot, from
/// `/proc/<pid>/stat` (field 22); empty where unknown.
fn start_of(pid: &str) -> String {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
    // The command name (field 2) is in parentheses and may hold spaces.
    stat.rsplit_once(')')
        .and_then(|(_, rest)| rest.split_whitespace().nth(19))
        .unwrap_or("")
        .to_string()
}

#[cfg(test)]
#[path = "fileset_tests.rs"]
pub(crate) mod tests;
