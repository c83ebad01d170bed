//! Recovery files: the unsaved work of each workbench, in frogbench's state folder
//! (`$XDG_STATE_HOME/frogbench/recovery/`, by default `~/.local/state/frogbench/recovery/`;
//! `<sessions>/.recovery/` when `FROGBENCH_SESSIONS_DIR` names the sessions folder), one file per
//! session file and workbench (`work-<hash of its canonical path>.<pid>-<start>.toml`;
//! `unnamed-...` for the embedded default), rewritten atomically after every change and
//! removed when the work is saved or quitting discards it. Each starts with the session file's
//! canonical path, its owner (pid and host) and the owner process's start time and boot id, so
//! that a workbench offers only the recovery files of the session it opens whose owner no
//! longer runs, and removes only its own (or one the user restored or discarded). A running
//! process with the owner's pid but another start time or boot is not the owner (pids are
//! reused, after a reboot within seconds): its file is offered. A file without the process
//! line (written by an older frogbench) is judged by its pid alone, as that version did: a
//! still running older workbench's work is not offered to another.

use super::lock::{host, owner_text, read_small, Owner};
use crate::app::{Recovered, RECOVERY_HEADER};
use frogbench_study::fsutil::{atomic_write, checksum};
use frogbench_study::session::Session;
use std::ffi::OsStr;
use std::path::{Path, PathBuf};

/// The folder of the recovery files inside a sessions folder named by [`SESSIONS_ENV`] (and
/// where a workbench started without it looked before the state folder).
pub const RECOVERY_DIR: &str = ".recovery";
/// The environment variable naming the sessions folder; when it is set, the recovery files
/// are kept in its [`RECOVERY_DIR`].
pub const SESSIONS_ENV: &str = "FROGBENCH_SESSIONS_DIR";
/// The folder of the recovery files inside frogbench's state folder.
const STATE_RECOVERY: &str = "frogbench/recovery";

/// `v` as a path when it is an absolute one.
fn absolute(v: Option<&OsStr>) -> Option<&Path> {
    v.map(Path::new).filter(|p| p.is_absolute())
}

/// The folder of the recovery files of a workbench with the sessions folder `sessions_dir`:
/// its [`RECOVERY_DIR`] when [`SESSIONS_ENV`] set it (`sessions_set`); else `frogbench/recovery`
/// in the state folder of the XDG base directories, `state_home` (`$XDG_STATE_HOME`, used only
/// when absolute, as the specification says) or `<home>/.local/state`; the sessions folder's
/// [`RECOVERY_DIR`] when neither is known.
pub fn recovery_dir(
    sessions_dir: &Path,
    sessions_set: bool,
    state_home: Option<&OsStr>,
    home: Option<&OsStr>,
) -> PathBuf {
    let state = absolute(state_home)
        .map(Path::to_path_buf)
        .or_else(|| absolute(home).map(|h| h.join(".local/state")));
    match state {
        Some(s) if !sessions_set => s.join(STATE_RECOVERY),
        _ => sessions_dir.join(RECOVERY_DIR),
    }
}
/// Second line of a recovery file; "pid N on HOST" follows.
const OWNER_HEADER: &str = "# owner: ";
/// Third line of a recovery file; "start T boot B" follows (the owner's start time in clock
/// ticks since boot and the boot id; each `-` where not known).
const PROCESS_HEADER: &str = "# process: ";

/// The process line's text of `o` (after [`PROCESS_HEADER`]).
fn process_text(o: &Owner) -> String {
    format!(
        "start {} boot {}",
        o.start.map_or_else(|| "-".into(), |s| s.to_string()),
        o.boot.as_deref().unwrap_or("-")
    )
}

/// The owner of pid `pid` with the start time and boot id of a process line's `text`.
fn parse_process(pid: u32, text: &str) -> Owner {
    let mut f = text.split_whitespace();
    let mut start = None;
    let mut boot = None;
    while let (Some(k), Some(v)) = (f.next(), f.next()) {
        match k {
            "start" => start = v.parse().ok(),
            "boot" if v != "-" => boot = Some(v.to_string()),
            _ => {}
        }
    }
    Owner { pid, start, boot }
}

/// Whether the owner line `owner` ("pid N on HOST") and the process line `process` (if the
/// file has one) name a workbench that runs now, other than this one (`me`).
fn owner_runs(owner: &str, process: Option<&str>, here: &str, me: u32) -> bool {
    let Some((pid, h)) = owner
        .strip_prefix("pid ")
        .and_then(|r| r.split_once(" on "))
    else {
        return false;
    };
    let Ok(pid) = pid.parse::<u32>() else {
        return false;
    };
    if h != here {
        return true; // another host's: cannot be checked
    }
    // Our own pid on a file that is not ours: an earlier process with this pid.
    if pid == me {
        return false;
    }
    match process {
        Some(p) => parse_process(pid, p).alive(),
        None => Owner {
            pid,
            start: None,
            boot: None,
        }
        .alive(),
    }
}

/// This workbench's recovery file and where the others are.
#[derive(Debug)]
pub struct Recovery {
    dir: PathBuf,
    /// The sessions folder's [`RECOVERY_DIR`] when the files are elsewhere: an older
    /// frogbench's unsaved work there is still offered.
    legacy: Option<PathBuf>,
    tag: String,
    current: Option<PathBuf>,
}

/// The canonical path of a session file (as written in recovery files), or "" for none.
fn canonical(path: Option<&Path>) -> String {
    path.map(|p| {
        std::fs::canonicalize(p)
            .or_else(|_| std::path::absolute(p))
            .unwrap_or_else(|_| p.to_path_buf())
            .display()
            .to_string()
    })
    .unwrap_or_default()
}

impl Recovery {
    /// The recovery files of this process, in [`recovery_dir`] of the sessions folder
    /// `sessions_dir` and this process's environment.
    pub fn new(sessions_dir: &Path) -> Recovery {
        let dir = recovery_dir(
            sessions_dir,
            std::env::var_os(SESSIONS_ENV).is_some(),
            std::env::var_os("XDG_STATE_HOME").as_deref(),
            std::env::var_os("HOME").as_deref(),
        );
        let legacy = Some(sessions_dir.join(RECOVERY_DIR)).filter(|l| *l != dir);
        Recovery {
            legacy,
            ..Recovery::at(dir)
        }
    }

    /// The recovery files of this process in the folder `dir`.
    pub fn at(dir: PathBuf) -> Recovery {
        let ms = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_millis());
        Recovery {
            dir,
            legacy: None,
            tag: format!("{}-{ms}", std::process::id()),
            current: None,
        }
    }

    /// This workbench's recovery file for the session file `path`.
    pub fn file_for(&self, path: Option<&Path>) -> PathBuf {
        let name = match path {
            None => format!("unnamed.{}.toml", self.tag),
            Some(p) => {
                let stem = p
                    .file_stem()
                    .map_or_else(|| "session".into(), |s| s.to_string_lossy().into_owned());
                let sum = checksum(canonical(Some(p)).as_bytes());
                let hash = sum.rsplit(':').next().unwrap_or("").get(..8).unwrap_or("");
                format!("{stem}-{hash}.{}.toml", self.tag)
            }
        };
        self.dir.join(name)
    }

    /// Writes `text` (a recovery text of `crate::app::recovery_text`: its first line is
    /// replaced by the canonical path and the owner) as the recovery file of `path`,
    /// atomically; the file of an earlier path of this workbench is removed.
    pub fn write(&mut self, path: Option<&Path>, text: &str) -> std::io::Result<()> {
        let body = text.split_once('\n').map_or("", |(_, b)| b);
        let me = Owner::me();
        let full = format!(
            "{RECOVERY_HEADER}{}\n{OWNER_HEADER}{}\n{PROCESS_HEADER}{}\n{body}",
            canonical(path),
            owner_text(me.pid, &host()),
            process_text(&me)
        );
        std::fs::create_dir_all(&self.dir)?;
        let file = self.file_for(path);
        atomic_write(&file, full.as_bytes())?;
        if let Some(old) = self.current.replace(file.clone()).filter(|o| *o != file) {
            let _ = std::fs::remove_file(old);
        }
        Ok(())
    }

    /// Removes this workbench's recovery file (a missing one is fine).
    pub fn delete(&mut self) {
        if let Some(f) = self.current.take() {
            let _ = std::fs::remove_file(f);
        }
    }

    /// Removes the recovery file `file` of another workbench (only inside the folder, or the
    /// older one).
    pub fn delete_other(&self, file: &Path) {
        let ours = |d: &Path| file.parent() == Some(d);
        let inside = ours(&self.dir) || self.legacy.as_deref().is_some_and(ours);
        if inside && Some(file) != self.current.as_deref() {
            let _ = std::fs::remove_file(file);
        }
    }

    /// The recovery files of the session file `path` (`None`: the embedded default) whose
    /// owner no longer runs on this host, newest first; and why others of it were skipped.
    pub fn find(&self, path: Option<&Path>) -> (Vec<Recovered>, Vec<String>) {
        let of = canonical(path);
        let (here, me) = (host(), std::process::id());
        let mut found: Vec<(std::time::SystemTime, Recovered)> = Vec::new();
        let mut skipped = Vec::new();
        let dirs = std::iter::once(&self.dir).chain(self.legacy.as_ref());
        let entries = dirs.flat_map(|d| std::fs::read_dir(d).into_iter().flatten().flatten());
        for file in entries.map(|e| e.path()) {
            if file.extension().is_none_or(|e| e != "toml") || Some(&file) == self.current.as_ref()
            {
                continue;
            }
            let text = read_small(&file);
            let mut lines = text.splitn(3, '\n');
            let (Some(first), Some(second)) = (lines.next(), lines.next()) else {
                continue;
            };
            if first.strip_prefix(RECOVERY_HEADER).map(str::trim) != Some(of.as_str()) {
                continue; // another session's
            }
            let owner = second.strip_prefix(OWNER_HEADER).unwrap_or("").trim();
            let rest = lines.next().unwrap_or("");
            let process = rest
                .strip_prefix(PROCESS_HEADER)
                .map(|r| r.split('\n').next().unwrap_or(""));
            if owner_runs(owner, process, &here, me) {
                continue; // a running workbench's work, not ours to offer
            }
            match Session::parse(rest, &file.display().to_string()) {
                Ok(session) => {
                    let t = std::fs::metadata(&file)
                        .and_then(|m| m.modified())
                        .unwrap_or(std::time::UNIX_EPOCH);
                    found.push((
                        t,
                        Recovered {
                            session: Box::new(session),
                            path: path.map(Path::to_path_buf),
                            file,
                            owner: if owner.is_empty() {
                                "an unknown workbench".into()
                            } else {
                                owner.to_string()
                            },
                        },
                    ));
                }
                Err(e) => skipped.push(format!("recovery file ignored: {e}")),
            }
        }
        found.sort_by_key(|f| std::cmp::Reverse(f.0));
        (found.into_iter().map(|(_, r)| r).collect(), skipped)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(h: f64) -> String {
        let body =
            frogbench_study::session::DEFAULT_TOML.replace("h_mm = 9.0", &format!("h_mm = {h}"));
        format!("{RECOVERY_HEADER}whatever\n{body}")
    }

    #[test]
    fn each_session_has_its_own_file_and_only_dead_owners_files_are_offered() {
        let dir = std::env::temp_dir().join(format!("fb-recovery-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b) = (dir.join("a.toml"), dir.join("b.toml"));
        for p in [&a, &b] {
            std::fs::write(p, frogbench_study::session::DEFAULT_TOML).unwrap();
        }
        let mut mine = Recovery::at(dir.join(RECOVERY_DIR));
        mine.write(Some(&a), &text(10.0)).unwrap();
        mine.write(None, &text(11.0)).unwrap();
        // Moving to the default session removed a's file.
        assert_eq!(
            std::fs::read_dir(dir.join(RECOVERY_DIR)).unwrap().count(),
            1
        );
        mine.write(Some(&a), &text(10.0)).unwrap();
        // A dead workbench's file of b, a live one's (pid 1) of b.
        let dead = dir.join(RECOVERY_DIR).join("b-x.4000000-1.toml");
        let body = text(12.0);
        let body = body.split_once('\n').unwrap().1;
        let b_canon = std::fs::canonicalize(&b).unwrap().display().to_string();
        let head = |pid: u32| {
            format!(
                "{RECOVERY_HEADER}{b_canon}\n{OWNER_HEADER}pid {pid} on {}\n",
                host()
            )
        };
        std::fs::write(&dead, format!("{}{body}", head(4_000_000))).unwrap();
        std::fs::write(
            dir.join(RECOVERY_DIR).join("b-x.1-1.toml"),
            format!("{}{body}", head(1)),
        )
        .unwrap();
        let other = Recovery::at(dir.join(RECOVERY_DIR));
        let (found, skipped) = other.find(Some(&b));
        assert!(skipped.is_empty(), "{skipped:?}");
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].file, dead);
        assert_eq!(found[0].owner, format!("pid 4000000 on {}", host()));
        // A workbench never offers its own file; a file with its pid that is not its own is
        // an earlier process's (pids are reused), and offered.
        assert!(mine.find(Some(&a)).0.is_empty());
        assert_eq!(other.find(Some(&a)).0.len(), 1);
        other.delete_other(&dead);
        assert!(!dead.exists());
        mine.delete();
        assert!(!mine.file_for(Some(&a)).exists());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_live_pid_with_another_start_time_or_boot_is_not_the_owner() {
        use super::super::lock::{boot_id, start_time};
        // pid 1 runs on every Linux host; its start time and the boot id come from /proc.
        let (Some(start), Some(boot)) = (start_time(1), boot_id()) else {
            return; // no /proc: ownership is by pid alone
        };
        let dir = std::env::temp_dir().join(format!("fb-recovery-own-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join(RECOVERY_DIR)).unwrap();
        let s = dir.join("s.toml");
        std::fs::write(&s, frogbench_study::session::DEFAULT_TOML).unwrap();
        let canon = std::fs::canonicalize(&s).unwrap().display().to_string();
        let body = text(13.0);
        let body = body.split_once('\n').unwrap().1;
        let file = dir.join(RECOVERY_DIR).join("s-x.1-1.toml");
        let offered = |process: &str| {
            let head = format!(
                "{RECOVERY_HEADER}{canon}\n{OWNER_HEADER}pid 1 on {}\n",
                host()
            );
            std::fs::write(&file, format!("{head}{process}{body}")).unwrap();
            Recovery::at(dir.join(RECOVERY_DIR)).find(Some(&s)).0.len() == 1
        };
        // The running pid 1 itself: its work is not offered.
        assert!(!offered(&format!(
            "{PROCESS_HEADER}start {start} boot {boot}\n"
        )));
        // The pid reused by another process (another start time), or after a reboot.
        assert!(offered(&format!(
            "{PROCESS_HEADER}start {} boot {boot}\n",
            start + 1
        )));
        assert!(offered(&format!(
            "{PROCESS_HEADER}start {start} boot 00000000-0000-0000-0000-000000000000\n"
        )));
        // A file of an older frogbench (no process line): judged by the pid, which runs.
        assert!(!offered(""));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn recovery_files_go_to_the_state_folder_unless_the_sessions_folder_is_set() {
        let os = |s: &'static str| Some(OsStr::new(s));
        let sessions = Path::new("/w/sessions");
        let at = |set, state, home| recovery_dir(sessions, set, state, home);
        assert_eq!(
            at(false, os("/s"), os("/h")),
            Path::new("/s/frogbench/recovery")
        );
        assert_eq!(
            at(false, None, os("/h")),
            Path::new("/h/.local/state/frogbench/recovery")
        );
        // A relative XDG_STATE_HOME is ignored (XDG base directory specification).
        assert_eq!(
            at(false, os("rel"), os("/h")),
            Path::new("/h/.local/state/frogbench/recovery")
        );
        // FROGBENCH_SESSIONS_DIR keeps them in its folder, as before; so does an unknown home.
        assert_eq!(at(true, os("/s"), os("/h")), sessions.join(RECOVERY_DIR));
        assert_eq!(at(false, None, None), sessions.join(RECOVERY_DIR));
    }

    #[test]
    fn an_older_workbench_s_file_in_the_sessions_folder_is_still_offered() {
        let dir = std::env::temp_dir().join(format!("fb-recovery-old-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join(RECOVERY_DIR)).unwrap();
        let s = dir.join("s.toml");
        std::fs::write(&s, frogbench_study::session::DEFAULT_TOML).unwrap();
        let canon = std::fs::canonicalize(&s).unwrap().display().to_string();
        let body = text(14.0);
        let body = body.split_once('\n').unwrap().1;
        let old = dir.join(RECOVERY_DIR).join("s-x.4000000-1.toml");
        let head = format!(
            "{RECOVERY_HEADER}{canon}\n{OWNER_HEADER}pid 4000000 on {}\n",
            host()
        );
        std::fs::write(&old, format!("{head}{body}")).unwrap();
        let state = Recovery {
            legacy: Some(dir.join(RECOVERY_DIR)),
            ..Recovery::at(dir.join("state"))
        };
        let found = state.find(Some(&s)).0;
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].file, old);
        state.delete_other(&old);
        assert!(!old.exists());
        // Without the older folder, nothing is offered.
        std::fs::write(&old, format!("{head}{body}")).unwrap();
        assert!(Recovery::at(dir.join("state")).find(Some(&s)).0.is_empty());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
