//! Session file locks: while a workbench edits `work.toml` it holds `.work.toml.lock` next to
//! it, a small file with its pid and host. A second workbench finds it, names the holder and
//! opens the session read-only. A lock of a process that no longer runs on this host (killed,
//! crashed) is stale and taken over; a lock of another host cannot be checked and is left to
//! its holder (remove it by hand when that host is gone).

use frogbench_models::fsutil::atomic_write;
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
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "localhost".into())
}

/// Whether the process `pid` of this host still runs (a zombie does not).
pub fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    if Path::new("/proc/self").exists() {
        return match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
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
    format!("pid = {}\nhost = \"{}\"\n", std::process::id(), host())
}

/// The pid and host of a lock file's text.
fn parse(text: &str) -> Option<(u32, String)> {
    let t: toml::Table = text.parse().ok()?;
    let pid = u32::try_from(t.get("pid")?.as_integer()?).ok()?;
    Some((pid, t.get("host")?.as_str()?.to_string()))
}

impl SessionLock {
    /// Takes the lock of `session`, taking over a stale one; `Err` names the live holder
    /// ("pid N on HOST"). A folder where no lock can be written gives an unlocked session
    /// (`Ok`, nothing to remove).
    pub fn acquire(session: &Path) -> Result<SessionLock, String> {
        let file = lock_path(session);
        let (me, here) = (std::process::id(), host());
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
            let text = std::fs::read_to_string(&file).unwrap_or_default();
            match parse(&text) {
                Some((pid, h)) if pid == me && h == here => return Ok(SessionLock { file }),
                Some((pid, h)) if h != here || alive(pid) => return Err(owner_text(pid, &h)),
                // Stale (or unreadable): take it over, then check that no other workbench
                // took it over at the same moment.
                _ => {
                    if atomic_write(&file, lock_text().as_bytes()).is_err() {
                        return Ok(SessionLock {
                            file: PathBuf::new(),
                        });
                    }
                    let back = std::fs::read_to_string(&file).unwrap_or_default();
                    if parse(&back) == Some((me, here.clone())) {
                        return Ok(SessionLock { file });
                    }
                }
            }
        }
        let text = std::fs::read_to_string(&file).unwrap_or_default();
        Err(parse(&text).map_or_else(|| "another workbench".into(), |(p, h)| owner_text(p, &h)))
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
        let text = std::fs::read_to_string(&self.file).unwrap_or_default();
        if parse(&text) == Some((std::process::id(), host())) {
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
}
