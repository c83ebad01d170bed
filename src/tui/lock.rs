//! Session file locks: while a workbench edits `work.toml` it holds `.work.toml.lock` next to
//! it, a small file with its pid, host, process start time and boot id. A second workbench
//! finds it, names the holder and opens the session read-only. A lock of a process that no
//! longer runs on this host (killed, crashed) is stale and taken over; a running process with
//! the lock's pid but another start time or boot (the pid reused, e.g. after a reboot) is not
//! its holder. A lock without start time and boot (written by an older frogbench) is judged by
//! its pid alone. A lock of another host cannot be checked and is left to its holder (remove
//! it by hand when that host is gone).

use frogbench_study::fsutil::atomic_write;
use frogbench_study::fsutil::read::{read_text, InputKind};
use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A lock held by this workbench; dropping it removes the lock file (when it is still ours).
#[derive(Debug)]
pub struct SessionLock {
    file: PathBuf,
}

/// The lock file of the session file `session`: `.<name>.lock` in the same folder.
pub fn lock_path(session: &Path) -> PathBuf {
    let name = session
        .file_name()
        .map_or_else(|| "session".into(), |n| n.to_string_lossy().into_owned());
    let dir = session.parent().unwrap_or(Path::new(""));
    dir.join(format!(".{name}.lock"))
}

/// This machine's name (for lock and recovery files): the kernel's host name, `$HOSTNAME`,
/// or "localhost".
pub fn host() -> String {
    Some(read_small(Path::new("/proc/sys/kernel/hostname")))
        .filter(|h| !h.trim().is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "localhost".into())
}

/// Lock and recovery files, as read (small text files; a FIFO or device in their place is
/// refused without blocking).
pub const OWNER_FILE: InputKind = InputKind {
    what: "a lock or recovery file",
    max_bytes: frogbench_models::memory::MAX_INPUT_BYTES,
};

/// The text of a small system or lock file, "" when it cannot be read.
pub(super) fn read_small(path: &Path) -> String {
    read_text(path, OWNER_FILE).unwrap_or_default()
}

/// When the process `pid` started, in clock ticks since boot (field 22 of `/proc/<pid>/stat`);
/// `None` where there is no `/proc` or the process does not run.
pub fn start_time(pid: u32) -> Option<u64> {
    let stat = read_small(Path::new(&format!("/proc/{pid}/stat")));
    // The command name (field 2) is in parentheses and may hold spaces: count from after it.
    let (_, rest) = stat.rsplit_once(')')?;
    rest.split_whitespace().nth(22 - 3)?.parse().ok()
}

/// This boot of the machine (`/proc/sys/kernel/random/boot_id`), `None` where not known.
pub fn boot_id() -> Option<String> {
    let id = read_small(Path::new("/proc/sys/kernel/random/boot_id"));
    let id = id.trim();
    (!id.is_empty()).then(|| id.to_string())
}

/// A process of this host as lock and recovery files record it: pid, start time (clock ticks
/// since boot) and boot id, the last two `None` where not known (an older file, no `/proc`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Owner {
    /// Process id.
    pub pid: u32,
    /// Start time of the process, clock ticks since boot.
    pub start: Option<u64>,
    /// Boot id of the machine when the process ran.
    pub boot: Option<String>,
}

impl Owner {
    /// This process.
    pub fn me() -> Owner {
        let pid = std::process::id();
        Owner {
            pid,
            start: start_time(pid),
            boot: boot_id(),
        }
    }

    /// Whether this owner still runs on this host: its pid runs, and its start time and boot
    /// id, where recorded, are those of the running process (else the pid was reused).
    pub fn alive(&self) -> bool {
        if !alive(self.pid) {
            return false;
        }
        let same_boot = match (&self.boot, boot_id()) {
            (Some(was), Some(now)) => *was == now,
            _ => true,
        };
        let same_start = match self.start {
            Some(was) => start_time(self.pid).is_none_or(|now| now == was),
            None => true,
        };
        same_boot && same_start
    }
}

/// Whether the process `pid` of this host still runs (a zombie does not).
pub fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    if Path::new("/proc/self").exists() {
        return match read_text(Path::new(&format!("/proc/{pid}/stat")), OWNER_FILE) {
            // The state follows the command name in parentheses: Z is a zombie, X dead.
            Ok(stat) => !stat
                .rsplit_once(')')
                .is_some_and(|(_, rest)| rest.trim_start().starts_with(['Z', 'X'])),
            Err(_) => false,
        };
    }
    std::process::Command::new("kill")
        .args(["-0", &pid.to_string()])
        .stderr(std::process::Stdio::null())
        .status()
        .map_or(true, |s| s.success())
}

/// The owner written in lock and recovery files: pid and host.
pub fn owner_text(pid: u32, host: &str) -> String {
    format!("pid {pid} on {host}")
}

fn lock_text() -> String {
    let me = Owner::me();
    let mut text = format!("pid = {}\nhost = \"{}\"\n", me.pid, host());
    if let Some(s) = me.start {
        text.push_str(&format!("start = {s}\n"));
    }
    if let Some(b) = me.boot {
        text.push_str(&format!("boot = \"{b}\"\n"));
    }
    text
}

/// The owner and host of a lock file's text (start and boot optional: older locks).
fn parse(text: &str) -> Option<(Owner, String)> {
    let t: toml::Table = text.parse().ok()?;
    let pid = u32::try_from(t.get("pid")?.as_integer()?).ok()?;
    let start = t
        .get("start")
        .and_then(toml::Value::as_integer)
        .and_then(|s| u64::try_from(s).ok());
    let boot = t.get("boot").and_then(|b| b.as_str()).map(str::to_string);
    let host = t.get("host")?.as_str()?.to_string();
    Some((Owner { pid, start, boot }, host))
}

/// Whether a lock file's text is this process's lock.
fn is_mine(text: &str) -> bool {
    parse(text).is_some_and(|(o, h)| o == Owner::me() && h == host())
}

impl SessionLock {
    /// Takes the lock of `session`, taking over a stale one; `Err` names the live holder
    /// ("pid N on HOST"). A folder where no lock can be written gives an unlocked session
    /// (`Ok`, nothing to remove).
    pub fn acquire(session: &Path) -> Result<SessionLock, String> {
        let file = lock_path(session);
        let (me, here) = (Owner::me(), host());
        for _ in 0..3 {
            match OpenOptions::new().write(true).create_new(true).open(&file) {
                Ok(mut f) => {
                    let _ = f.write_all(lock_text().as_bytes());
                    return Ok(SessionLock { file });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
                Err(_) => {
                    return Ok(SessionLock {
                        file: PathBuf::new(),
                    })
                }
            }
            let text = read_small(&file);
            match parse(&text) {
                Some((o, h)) if o == me && h == here => return Ok(SessionLock { file }),
                Some((o, h)) if h != here || o.alive() => return Err(owner_text(o.pid, &h)),
                // Stale (or unreadable): take it over, then check that no other workbench
                // took it over at the same moment.
                _ => {
                    if atomic_write(&file, lock_text().as_bytes()).is_err() {
                        return Ok(SessionLock {
                            file: PathBuf::new(),
                        });
                    }
                    if is_mine(&read_small(&file)) {
                        return Ok(SessionLock { file });
                    }
                }
            }
        }
        let text = read_small(&file);
        Err(parse(&text).map_or_else(
            || "another workbench".into(),
            |(o, h)| owner_text(o.pid, &h),
        ))
    }

    /// Whether this is the lock of `session`.
    pub fn is_of(&self, session: &Path) -> bool {
        !self.file.as_os_str().is_empty()
            && std::path::absolute(&self.file).ok() == std::path::absolute(lock_path(session)).ok()
    }
}

impl Drop for SessionLock {
    fn drop(&mut self) {
        if self.file.as_os_str().is_empty() {
            return;
        }
        if is_mine(&read_small(&self.file)) {
            let _ = std::fs::remove_file(&self.file);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_live_holder_is_named_a_dead_one_is_taken_over_and_the_lock_goes_with_its_owner() {
        let dir = std::env::temp_dir().join(format!("fb-lock-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let s = dir.join("work.toml");
        let lp = lock_path(&s);
        assert_eq!(lp, dir.join(".work.toml.lock"));
        // pid 1 runs on every Unix host (init), so it is a live holder.
        std::fs::write(&lp, format!("pid = 1\nhost = \"{}\"\n", host())).unwrap();
        assert_eq!(
            SessionLock::acquire(&s).unwrap_err(),
            format!("pid 1 on {}", host())
        );
        // Another host's lock cannot be checked: it is held.
        std::fs::write(&lp, "pid = 4000000\nhost = \"elsewhere\"\n").unwrap();
        assert!(SessionLock::acquire(&s).unwrap_err().contains("elsewhere"));
        // A pid that does not run here: stale, taken over.
        std::fs::write(&lp, format!("pid = 4000000\nhost = \"{}\"\n", host())).unwrap();
        let l = SessionLock::acquire(&s).expect("stale lock taken over");
        assert!(l.is_of(&s));
        assert!(std::fs::read_to_string(&lp)
            .unwrap()
            .contains(&format!("pid = {}", std::process::id())));
        drop(l);
        assert!(!lp.exists());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_lock_of_a_live_pid_with_another_start_time_or_boot_is_stale() {
        let (Some(start), Some(boot)) = (start_time(1), boot_id()) else {
            return; // no /proc: locks are judged by pid alone
        };
        let dir = std::env::temp_dir().join(format!("fb-lock-own-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let s = dir.join("work.toml");
        let lp = lock_path(&s);
        let h = host();
        // pid 1 as it runs: held.
        std::fs::write(
            &lp,
            format!("pid = 1\nhost = \"{h}\"\nstart = {start}\nboot = \"{boot}\"\n"),
        )
        .unwrap();
        assert!(SessionLock::acquire(&s).is_err());
        // pid 1 started at another time: the pid was reused, the lock is stale.
        std::fs::write(
            &lp,
            format!(
                "pid = 1\nhost = \"{h}\"\nstart = {}\nboot = \"{boot}\"\n",
                start + 7
            ),
        )
        .unwrap();
        drop(SessionLock::acquire(&s).expect("a reused pid's lock is taken over"));
        // pid 1 of another boot: stale.
        std::fs::write(
            &lp,
            format!("pid = 1\nhost = \"{h}\"\nstart = {start}\nboot = \"other-boot\"\n"),
        )
        .unwrap();
        let l = SessionLock::acquire(&s).expect("another boot's lock is taken over");
        let text = std::fs::read_to_string(&lp).unwrap();
        assert!(text.contains(&format!("boot = \"{boot}\"")), "{text}");
        assert!(text.contains("start = "), "{text}");
        drop(l);
        assert!(!lp.exists());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_start_time_is_field_22_of_the_stat_line() {
        // This process runs: its start time is known where /proc is, and stays the same.
        if Path::new("/proc/self/stat").exists() {
            let me = std::process::id();
            assert!(start_time(me).is_some());
            assert_eq!(start_time(me), start_time(me));
            assert!(start_time(4_000_000).is_none());
        }
    }
}
