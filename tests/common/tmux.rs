//! The tmux harness of the end-to-end workbench tests: a tmux server per test running the
//! built workbench in a pane, its screen read back, keys sent, conditions polled with a time
//! limit.

use frogbench_study::session::Session;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// A tmux server of its own (`-L`) with one session "wb"; dropping it ends the server.
pub struct Tmux {
    /// The server's socket name.
    pub socket: String,
}

/// Whether tmux is missing (then the test is skipped, except under CI).
pub fn tmux_missing() -> bool {
    let ok = Command::new("tmux")
        .arg("-V")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os("CI").is_none(),
            "tmux is required under CI (.ci/run installs it)"
        );
        eprintln!("SKIPPED: tmux is not installed; the end-to-end workbench tests did not run");
    }
    !ok
}

impl Tmux {
    /// Runs a tmux command on this server, returning its output.
    pub fn tmux(&self, args: &[&str]) -> String {
        // CI may run without TERM; tmux itself does not need a terminal for detached use,
        // but the panes inherit it.
        let out = Command::new("tmux")
            .env("TERM", "xterm-256color")
            .arg("-L")
            .arg(&self.socket)
            .args(args)
            .output()
            .expect("tmux");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    /// Starts the workbench on `session` with `dir/sessions` as its sessions folder.
    pub fn start(tag: &str, dir: &Path, session: &Path) -> Tmux {
        Tmux::start_env(tag, dir, session, "")
    }

    /// [`Tmux::start`] with extra environment settings (`NAME=value ...`).
    #[allow(dead_code)] // not every test file uses it
    pub fn start_env(tag: &str, dir: &Path, session: &Path, extra: &str) -> Tmux {
        let t = Tmux {
            socket: format!("frogbench-test-{}-{tag}", std::process::id()),
        };
        t.launch_env(dir, session, extra);
        t
    }

    /// Starts the workbench (exec'd: the pane's pid is the workbench).
    pub fn launch(&self, dir: &Path, session: &Path) {
        self.launch_env(dir, session, "");
    }

    /// [`Tmux::launch`] with extra environment settings.
    fn launch_env(&self, dir: &Path, session: &Path, extra: &str) {
        let cmd = format!(
            "cd '{}' && exec env {extra} FROGBENCH_SESSIONS_DIR='{}' TERM=xterm-256color '{}' --session '{}'",
            dir.display(),
            dir.join("sessions").display(),
            env!("CARGO_BIN_EXE_frogbench"),
            session.display()
        );
        self.new_pane(&cmd);
    }

    /// Runs `cmd` in the session "wb", 100x30.
    fn new_pane(&self, cmd: &str) {
        self.tmux(&[
            "new-session",
            "-d",
            "-s",
            "wb",
            "-x",
            "100",
            "-y",
            "30",
            cmd,
        ]);
    }

    /// Waits for the status line's "saved" without unsaved changes.
    pub fn wait_saved(&self) -> String {
        self.wait("saved", |s| {
            s.contains("saved") && !s.contains("[+] unsaved")
        })
    }

    /// The screen's text.
    pub fn screen(&self) -> String {
        self.tmux(&["capture-pane", "-p", "-t", "wb"])
    }

    /// Sends keys, one at a time.
    pub fn keys(&self, keys: &[&str]) {
        for k in keys {
            self.tmux(&["send-keys", "-t", "wb", k]);
            std::thread::sleep(Duration::from_millis(60));
        }
    }

    /// Waits until the screen satisfies `ok`, failing with the last screen after 30 s.
    pub fn wait(&self, what: &str, ok: impl Fn(&str) -> bool) -> String {
        self.wait_for(what, 30, ok)
    }

    /// [`Tmux::wait`] with a limit of `secs` seconds (for optimisations).
    pub fn wait_for(&self, what: &str, secs: u64, ok: impl Fn(&str) -> bool) -> String {
        let t0 = Instant::now();
        loop {
            let s = self.screen();
            if ok(&s) {
                return s;
            }
            assert!(
                t0.elapsed() < Duration::from_secs(secs),
                "waited {secs} s for {what}; screen:\n{s}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// The pid of the pane's process.
    pub fn pane_pid(&self) -> Option<i32> {
        self.tmux(&["list-panes", "-t", "wb", "-F", "#{pane_pid}"])
            .trim()
            .parse()
            .ok()
    }

    /// Whether the pane still runs.
    pub fn alive(&self) -> bool {
        Command::new("tmux")
            .args(["-L", &self.socket, "has-session", "-t", "wb"])
            .output()
            .is_ok_and(|o| o.status.success())
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = Command::new("tmux")
            .args(["-L", &self.socket, "kill-server"])
            .output();
    }
}

/// A folder with `sessions/work.toml`, a copy of the default session.
pub fn workspace(tag: &str) -> (PathBuf, PathBuf) {
    let dir = super::temp_dir(tag);
    std::fs::create_dir_all(dir.join("sessions")).unwrap();
    let file = dir.join("sessions/work.toml");
    std::fs::write(&file, frogbench_study::session::DEFAULT_TOML).unwrap();
    (dir, file)
}

/// The B-spline nose's h of `s`, mm (NaN for another nose).
pub fn h_mm(s: &Session) -> f64 {
    match s.crossing.nose {
        frogbench_study::design::NoseSection::BSpline { h_mm, .. } => h_mm,
        _ => f64::NAN,
    }
}

/// Whether the design view shows a finished run with its objectives.
pub fn done(s: &str) -> bool {
    s.contains("done in") && s.contains("S max MPa")
}

/// The recovery files in `dir/sessions/.recovery`.
pub fn recovery_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir.join("sessions/.recovery"))
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

/// Polls `ok` every 50 ms, failing after 20 s naming `what`.
pub fn wait_until(what: &str, ok: impl Fn() -> bool) {
    let t0 = Instant::now();
    while !ok() {
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "waited 20 s for {what}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

impl Tmux {
    /// Starts the workbench under a shell that stays after it ends and prints `EXITED <code>`
    /// (to read the terminal state the workbench left).
    pub fn start_in_shell(tag: &str, dir: &Path, session: &Path) -> Tmux {
        let t = Tmux {
            socket: format!("frogbench-test-{}-{tag}", std::process::id()),
        };
        let cmd = format!(
            "cd '{}' && env FROGBENCH_SESSIONS_DIR='{}' TERM=xterm-256color '{}' --session '{}'; \
             echo EXITED $?; sleep 120",
            dir.display(),
            dir.join("sessions").display(),
            env!("CARGO_BIN_EXE_frogbench"),
            session.display()
        );
        t.new_pane(&cmd);
        t
    }

    /// A pane format variable (`alternate_on`, `cursor_flag`...).
    pub fn pane_var(&self, name: &str) -> String {
        self.tmux(&["display-message", "-p", "-t", "wb", &format!("#{{{name}}}")])
            .trim()
            .to_string()
    }

    /// Waits until the pane's process has ended (at most 10 s).
    pub fn wait_gone(&self) {
        wait_until("the workbench to end", || !self.alive());
    }
}
