//! End-to-end runs of the workbench in tmux for the work that must not be lost: two killed
//! workbenches on two sessions both recovered (and `Esc` keeping a recovery file for later),
//! the session lock (a second workbench told who holds it, read-only), SIGTERM, SIGHUP and
//! SIGINT restoring the terminal and keeping the recovery file, the conflicts of an external
//! edit and of a save over a changed file. Each test has its own tmux servers; without tmux
//! they are skipped (a failure under CI), as in `workbench_tmux.rs`.

mod common;

use common::tmux::{done, h_mm, recovery_files, tmux_missing, wait_until, workspace, Tmux};
use frogbench_study::session::{Session, DEFAULT_TOML};
use std::path::{Path, PathBuf};
use std::process::Command;

fn h_of(file: &Path) -> f64 {
    h_mm(&Session::load(file).unwrap().session)
}

/// The recovery file whose session has `h_mm = h`.
fn recovery_with(dir: &Path, h: &str) -> Option<PathBuf> {
    recovery_files(dir)
        .into_iter()
        .find(|f| std::fs::read_to_string(f).is_ok_and(|s| s.contains(&format!("h_mm = {h}"))))
}

/// The pid in the lock file of `session`.
fn lock_pid(session: &Path) -> u32 {
    let lock = session.with_file_name(format!(
        ".{}.lock",
        session.file_name().unwrap().to_string_lossy()
    ));
    let text = std::fs::read_to_string(&lock).expect("a lock file");
    let t: toml::Table = text.parse().unwrap();
    t["pid"].as_integer().unwrap() as u32
}

fn lock_exists(session: &Path) -> bool {
    session
        .with_file_name(format!(
            ".{}.lock",
            session.file_name().unwrap().to_string_lossy()
        ))
        .exists()
}

fn kill(sig: &str, pid: u32) {
    let _ = Command::new("kill")
        .args([&format!("-{sig}"), &pid.to_string()])
        .status();
}

fn comment_lines(text: &str) -> usize {
    text.lines()
        .filter(|l| l.trim_start().starts_with('#'))
        .count()
}

#[test]
fn two_killed_workbenches_on_two_sessions_are_both_recovered() {
    if tmux_missing() {
        return;
    }
    let (dir, work) = workspace("rec-two");
    let other = dir.join("sessions/other.toml");
    std::fs::write(&other, DEFAULT_TOML).unwrap();
    let a = Tmux::start("rec-two-a", &dir, &work);
    let b = Tmux::start("rec-two-b", &dir, &other);
    a.wait("a's first result", done);
    b.wait("b's first result", done);
    a.keys(&["L"]);
    b.keys(&["L", "L"]);
    wait_until("both recovery files", || {
        recovery_with(&dir, "10.0").is_some() && recovery_with(&dir, "11.0").is_some()
    });
    let (ra, rb) = (
        recovery_with(&dir, "10.0").unwrap(),
        recovery_with(&dir, "11.0").unwrap(),
    );
    for t in [&a, &b] {
        kill("9", t.pane_pid().expect("pane pid") as u32);
        t.wait_gone();
    }
    // The killed workbenches' locks are stale: taken over by the next ones.
    assert!(lock_exists(&work) && lock_exists(&other));
    a.launch(&dir, &work);
    let s = a.wait("a's restore offer", |s| s.contains("Unsaved work found"));
    assert!(
        s.contains("y = restore") && s.contains("n = discard") && s.contains("Esc = decide later"),
        "{s}"
    );
    a.keys(&["y"]);
    let s = a.wait("a restored", |s| s.contains("restored") && done(s));
    assert!(s.contains("10.00") && s.contains("[+] unsaved"), "{s}");
    wait_until("a's old recovery file removed", || !ra.exists());
    // b: Esc keeps the file for later; the next start offers it again.
    b.launch(&dir, &other);
    b.wait("b's restore offer", |s| s.contains("Unsaved work found"));
    b.keys(&["Escape"]);
    b.wait("b kept for later", |s| s.contains("offered again"));
    assert!(rb.exists());
    b.keys(&["q"]);
    b.wait_gone();
    assert!(rb.exists() && !lock_exists(&other));
    b.launch(&dir, &other);
    b.wait("b's restore offer again", |s| {
        s.contains("Unsaved work found")
    });
    b.keys(&["y"]);
    let s = b.wait("b restored", |s| s.contains("restored") && done(s));
    assert!(s.contains("11.00"), "{s}");
    b.keys(&["s"]);
    b.wait_saved();
    assert_eq!(h_of(&other), 11.0);
    assert_eq!(h_of(&work), 9.0);
}

#[test]
fn a_second_workbench_on_a_held_session_is_told_who_holds_it_and_is_read_only() {
    if tmux_missing() {
        return;
    }
    let (dir, work) = workspace("rec-lock");
    let first = Tmux::start("rec-lock-1", &dir, &work);
    first.wait("the first result", done);
    first.keys(&["L"]);
    wait_until("the first's recovery file", || {
        recovery_with(&dir, "10.0").is_some()
    });
    let mine = recovery_with(&dir, "10.0").unwrap();
    let pid = lock_pid(&work);
    let second = Tmux::start("rec-lock-2", &dir, &work);
    let s = second.wait("the lock dialog", |s| s.contains("Session in use"));
    assert!(s.contains(&format!("pid {pid} on")), "{s}");
    assert!(!s.contains("Unsaved work found"), "{s}");
    second.keys(&["y"]);
    let s = second.wait("read-only", |s| s.contains("READ-ONLY") && done(s));
    assert!(!s.contains("Unsaved work found"), "{s}");
    second.keys(&["L", "L", "s"]);
    second.wait("the refused save", |s| s.contains("read-only:"));
    assert_eq!(h_of(&work), 9.0);
    // Quitting the second removes neither the first's lock nor its recovery file.
    second.keys(&["q"]);
    second.wait("the quit question", |s| s.contains("Quit anyway"));
    second.keys(&["y"]);
    second.wait_gone();
    assert!(mine.exists() && lock_pid(&work) == pid);
    first.keys(&["s"]);
    first.wait_saved();
    assert_eq!(h_of(&work), 10.0);
}

#[test]
fn sigterm_sighup_and_sigint_restore_the_terminal_and_keep_the_recovery_file() {
    if tmux_missing() {
        return;
    }
    for (sig, code) in [("TERM", 143), ("HUP", 129), ("INT", 130)] {
        let (dir, work) = workspace(&format!("rec-sig-{sig}"));
        let t = Tmux::start_in_shell(&format!("rec-sig-{sig}"), &dir, &work);
        t.wait("the first result", done);
        assert_eq!(t.pane_var("alternate_on"), "1");
        t.keys(&["L"]);
        wait_until("the recovery file", || {
            recovery_with(&dir, "10.0").is_some()
        });
        kill(sig, lock_pid(&work));
        let s = t.wait("the end", |s| s.contains("EXITED"));
        assert!(s.contains(&format!("EXITED {code}")), "SIG{sig}: {s}");
        assert_eq!(
            t.pane_var("alternate_on"),
            "0",
            "SIG{sig}: still on the alternate screen"
        );
        assert_eq!(
            t.pane_var("cursor_flag"),
            "1",
            "SIG{sig}: the cursor is hidden"
        );
        assert!(
            recovery_with(&dir, "10.0").is_some(),
            "SIG{sig}: recovery file gone"
        );
        assert!(!lock_exists(&work), "SIG{sig}: the lock stayed");
        assert_eq!(h_of(&work), 9.0);
    }
}

#[test]
fn external_edits_and_saves_over_a_changed_file_ask_and_keep_the_edits() {
    if tmux_missing() {
        return;
    }
    let (dir, work) = workspace("rec-conflict");
    let t = Tmux::start("rec-conflict", &dir, &work);
    t.wait("the first result", done);
    let edit_file = |from: &str, to: &str| {
        let text = std::fs::read_to_string(&work).unwrap();
        assert!(text.contains(from), "{from} not in the file");
        frogbench_study::fsutil::atomic_write(&work, text.replace(from, to).as_bytes()).unwrap();
    };
    // An external edit while h is edited: asked; k keeps the edit, s then overwrites.
    t.keys(&["L"]);
    t.wait("the edit", |s| {
        s.contains("10.00") && s.contains("[+] unsaved")
    });
    edit_file("h_mm = 9.0", "h_mm = 12.0");
    t.wait("the external-edit dialog", |s| {
        s.contains("changed by another program")
    });
    t.keys(&["k"]);
    let s = t.wait("kept", |s| s.contains("kept your edits"));
    assert!(s.contains("10.00") && !s.contains("12.00"), "{s}");
    assert!(recovery_with(&dir, "10.0").is_some());
    t.keys(&["s"]);
    t.wait_saved();
    assert_eq!(h_of(&work), 10.0);
    // The save kept the file's comments.
    let saved = std::fs::read_to_string(&work).unwrap();
    assert_eq!(comment_lines(&saved), comment_lines(DEFAULT_TOML));
    // Esc in the dialog, then s: the save finds the changed file and asks; o overwrites.
    t.keys(&["L"]);
    t.wait("the second edit", |s| {
        s.contains("11.00") && s.contains("[+] unsaved")
    });
    edit_file("h_mm = 10.0", "h_mm = 13.0");
    t.wait("the external-edit dialog", |s| {
        s.contains("changed by another program")
    });
    t.keys(&["Escape"]);
    t.wait("decided later", |s| s.contains("saving will ask"));
    t.keys(&["s"]);
    let s = t.wait("the save conflict", |s| {
        s.contains("Not saved: the file changed")
    });
    assert!(
        s.contains("o = overwrite") && s.contains("a = save as"),
        "{s}"
    );
    assert_eq!(h_of(&work), 13.0);
    t.keys(&["o"]);
    t.wait_saved();
    assert_eq!(h_of(&work), 11.0);
    // r reloads the file's version; the recovery file of the edit stays.
    t.keys(&["L"]);
    t.wait("the third edit", |s| {
        s.contains("12.00") && s.contains("[+] unsaved")
    });
    wait_until("the recovery file", || {
        recovery_with(&dir, "12.0").is_some()
    });
    edit_file("h_mm = 11.0", "h_mm = 6.0");
    t.wait("the external-edit dialog", |s| {
        s.contains("changed by another program")
    });
    t.keys(&["r"]);
    let s = t.wait("reloaded", |s| s.contains("reloaded") && s.contains("6.00"));
    assert!(!s.contains("[+] unsaved"), "{s}");
    assert!(recovery_with(&dir, "12.0").is_some());
}

#[test]
fn a_panicking_model_is_a_failed_run_on_a_working_screen_and_the_next_run_is_clean() {
    if tmux_missing() {
        return;
    }
    let (dir, work) = workspace("rec-panic");
    // A session value that made the dynamic run panic (`gauge_mm = 1e300`) is refused by the
    // loader now,
    // so the first dynamic run is made to panic by the fault-injection hook (src/tui/fault.rs).
    std::fs::write(&work, DEFAULT_TOML).unwrap();
    let t = Tmux::start_env("rec-panic", &dir, &work, "FROGBENCH_FAULT=panic-dynamic");
    t.wait("the first run", |s| {
        s.contains("quasi-static: done in") || s.contains("FAILED")
    });
    t.keys(&["m"]);
    let s = t.wait_for("the failed dynamic run", 120, |s| {
        s.contains("dynamic: FAILED: the model panicked")
    });
    assert!(!s.contains("poisoned"), "{s}");
    // The workbench still owns the terminal and answers keys.
    assert_eq!(t.pane_var("alternate_on"), "1");
    assert!(t.alive());
    // The next dynamic run (an edit re-runs it) starts clean.
    t.keys(&["+"]);
    let s = t.wait_for("the next dynamic run", 120, |s| {
        s.contains("dynamic: done in")
    });
    assert!(!s.contains("poisoned") && !s.contains("FAILED"), "{s}");
}

/// The `.toml` files in `dir`.
fn toml_files(dir: &Path) -> Vec<PathBuf> {
    let entries = std::fs::read_dir(dir).into_iter().flatten().flatten();
    let files = entries.map(|e| e.path());
    files
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect()
}

#[test]
fn without_a_sessions_folder_set_recovery_files_go_to_the_xdg_state_folder() {
    if tmux_missing() {
        return;
    }
    let (dir, work) = workspace("rec-xdg");
    let state = dir.join("state");
    let recovery = state.join("frogbench/recovery");
    // Started in the workspace without FROGBENCH_SESSIONS_DIR (the harness always sets it).
    let t = Tmux {
        socket: format!("frogbench-test-{}-rec-xdg", std::process::id()),
    };
    let start = |t: &Tmux| {
        let cmd = format!(
            "cd '{}' && exec env -u FROGBENCH_SESSIONS_DIR XDG_STATE_HOME='{}' \
             TERM=xterm-256color '{}' --session '{}'",
            dir.display(),
            state.display(),
            env!("CARGO_BIN_EXE_frogbench"),
            work.display()
        );
        let args = [
            "new-session",
            "-d",
            "-s",
            "wb",
            "-x",
            "100",
            "-y",
            "30",
            &cmd,
        ];
        t.tmux(&args);
    };
    start(&t);
    t.wait("the first result", done);
    t.keys(&["L"]);
    wait_until("a recovery file in the state folder", || {
        toml_files(&recovery).len() == 1
    });
    assert!(recovery_files(&dir).is_empty(), "sessions/.recovery used");
    assert!(!dir.join("sessions/.recovery").exists());
    // Killed, the next workbench started there offers it from the state folder.
    kill("9", t.pane_pid().expect("pane pid") as u32);
    t.wait_gone();
    start(&t);
    t.wait("the restore offer", |s| s.contains("Unsaved work found"));
    t.keys(&["y"]);
    let s = t.wait("restored", |s| s.contains("restored") && done(s));
    assert!(s.contains("10.00") && s.contains("[+] unsaved"), "{s}");
    let _ = std::fs::remove_dir_all(&dir);
}
