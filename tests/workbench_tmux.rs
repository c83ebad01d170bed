//! End-to-end runs of the workbench binary in tmux: edit a control point and see the
//! objectives change, save and check the session file, edit an FE sleeper pad and see P1
//! change, reload after an external edit,
//! recover unsaved work after a killed process, the "too small" screen. Each test uses its
//! own tmux server (`-L`), and ends it. Without tmux the tests are skipped with a message,
//! except under CI (`CI` set), where `.ci/run` installs tmux and its absence is a failure.

mod common;

use common::tmux::{done, h_mm, recovery_files, tmux_missing, workspace, Tmux};
use frogbench_study::session::Session;
use std::process::Command;
use std::time::{Duration, Instant};

/// The "change" column of the "S max" objective row.
fn s_max_change(screen: &str) -> Option<String> {
    let line = screen.lines().find(|l| l.contains("S max MPa"))?;
    let tail = &line[line.find("S max MPa")?..];
    tail.split_whitespace().nth(5).map(str::to_string)
}

#[test]
fn edit_a_control_point_see_the_objectives_change_save_and_check_the_file() {
    if tmux_missing() {
        return;
    }
    let (dir, file) = workspace("tmux-edit");
    let t = Tmux::start("edit", &dir, &file);
    let s = t.wait("the first result", done);
    assert_eq!(s_max_change(&s).as_deref(), Some("+0.0"), "{s}");
    assert!(s.contains("work.toml"), "{s}");
    // The key bar: the design view's keys on the bottom line, `h/l` named as changing the value.
    let bar = s.lines().last().unwrap_or_default();
    assert!(
        bar.contains("h/l value") && bar.trim_end().ends_with("? help"),
        "{s}"
    );
    t.keys(&["L"]);
    let s = t.wait("the edited result", |s| {
        s.contains("[+] unsaved") && done(s) && s_max_change(s).is_some_and(|c| c != "+0.0")
    });
    assert!(s.contains("10.00") && s.contains("ref 9.00"), "{s}");
    assert_eq!(recovery_files(&dir).len(), 1);
    t.keys(&["s"]);
    t.wait_saved();
    let saved = Session::load(&file).unwrap().session;
    assert_eq!(h_mm(&saved), 10.0);
    assert!(recovery_files(&dir).is_empty());
    // Export the edited design's templates at the shown sections (the prompt's default path).
    t.keys(&["x"]);
    let s = t.wait("the export prompt", |s| s.contains("> exports/work.dxf"));
    // In a prompt the bar shows the prompt's keys instead.
    let bar = s.lines().last().unwrap_or_default();
    assert!(
        bar.contains("Enter accept") && !bar.contains("? help"),
        "{s}"
    );
    t.keys(&["Enter"]);
    t.wait("the export", |s| s.contains("exported exports/work.dxf"));
    let dxf = std::fs::read_to_string(dir.join("exports/work.dxf")).unwrap();
    assert!(
        dxf.contains("NOSE_X300") && dxf.contains("WING_X900"),
        "{dxf:.400}"
    );
    // Too small, then large again.
    t.tmux(&["resize-window", "-t", "wb", "-x", "60", "-y", "20"]);
    t.wait("the too-small screen", |s| s.contains("terminal too small"));
    t.tmux(&["resize-window", "-t", "wb", "-x", "100", "-y", "30"]);
    t.wait("the design view again", done);
    t.keys(&["q"]);
    let t0 = Instant::now();
    while t.alive() && t0.elapsed() < Duration::from_secs(10) {
        std::thread::sleep(Duration::from_millis(100));
    }
    assert!(!t.alive(), "q did not quit");
}

#[test]
fn unsaved_work_is_recovered_after_a_killed_process() {
    if tmux_missing() {
        return;
    }
    let (dir, file) = workspace("tmux-recover");
    let t = Tmux::start("recover", &dir, &file);
    t.wait("the first result", done);
    t.keys(&["L", "L"]);
    t.wait("two edits", |s| {
        s.contains("11.00") && s.contains("[+] unsaved")
    });
    common::tmux::wait_until("the recovery file", || {
        recovery_files(&dir)
            .iter()
            .any(|f| std::fs::read_to_string(f).is_ok_and(|s| s.contains("h_mm = 11.0")))
    });
    let pid = t.pane_pid().expect("pane pid");
    // The workbench process itself (exec'd by the pane's shell), killed without warning.
    let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
    let t0 = Instant::now();
    while t.alive() && t0.elapsed() < Duration::from_secs(10) {
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(h_mm(&Session::load(&file).unwrap().session), 9.0);
    t.launch(&dir, &file);
    t.wait("the restore offer", |s| s.contains("Unsaved work found"));
    t.keys(&["y"]);
    let s = t.wait("the restored design", |s| s.contains("restored") && done(s));
    assert!(s.contains("11.00") && s.contains("[+] unsaved"), "{s}");
    t.keys(&["s"]);
    t.wait_saved();
    assert_eq!(h_mm(&Session::load(&file).unwrap().session), 11.0);
}

#[test]
fn an_external_edit_reloads_and_an_invalid_one_is_rejected() {
    if tmux_missing() {
        return;
    }
    let (dir, file) = workspace("tmux-watch");
    let t = Tmux::start("watch", &dir, &file);
    t.wait("the first result", done);
    let text = std::fs::read_to_string(&file).unwrap();
    let edited = text.replace("h_mm = 9.0", "h_mm = 12.0");
    assert_ne!(edited, text);
    frogbench_study::fsutil::atomic_write(&file, edited.as_bytes()).unwrap();
    let s = t.wait("the reload", |s| {
        s.contains("reloaded") && s.contains("12.00")
    });
    assert!(!s.contains("[+] unsaved"), "{s}");
    std::fs::write(&file, edited.replace("h_mm = 12.0", "h_mm = \"twelve\"")).unwrap();
    let s = t.wait("the rejection", |s| s.contains("external edit rejected"));
    assert!(s.contains("12.00"), "{s}");
}

#[test]
fn without_a_terminal_the_summary_is_printed() {
    let (code, out, _) = common::frogbench(&[]);
    assert_eq!(code, 0);
    assert!(out.contains("standard output is not a terminal"), "{out}");
    assert!(out.contains("VDBWN"), "{out}");
}

/// The value column of the FE "P1 kN" row.
fn p1_kn(screen: &str) -> Option<f64> {
    let line = screen.lines().find(|l| l.contains("P1 kN"))?;
    let tail = &line[line.find("P1 kN")? + 5..];
    tail.split_whitespace().next()?.parse().ok()
}

#[test]
fn edit_a_sleeper_pad_and_see_p1_change() {
    if tmux_missing() {
        return;
    }
    let (dir, file) = workspace("tmux-sleeper");
    let t = Tmux::start("sleeper", &dir, &file);
    t.wait("the first result", done);
    t.keys(&["2"]);
    let s = t.wait("the FE result", |s| {
        s.contains("FE track: done in") && p1_kn(s).is_some()
    });
    let before = p1_kn(&s).unwrap();
    // Past the 5 moving-track fields to sleeper 5 (under the nose), then type its pad.
    for _ in 0..9 {
        t.keys(&["j"]);
    }
    t.keys(&["Enter", "1", "0", "0", "Enter"]);
    let s = t.wait("the edited FE result", |s| {
        s.contains("100*")
            && s.contains("FE track: done in")
            && !s.contains("STALE")
            && p1_kn(s).is_some_and(|p| p != before)
    });
    // Paper B 6.2: a softer pad under the nose lowers the impact force.
    assert!(p1_kn(&s).unwrap() < before, "{s}");
    t.keys(&["s"]);
    t.wait_saved();
    let saved = Session::load(&file).unwrap().session;
    assert_eq!(saved.track.fe_sleepers.len(), 1);
    assert_eq!(saved.track.fe_sleepers[0].sleeper, 5);
    assert_eq!(
        saved.track.fe_sleepers[0].pad_stiffness_mn_per_m,
        Some(100.0)
    );
}

#[test]
fn run_an_optimisation_in_the_view_store_it_apply_it_and_stop_another() {
    if tmux_missing() {
        return;
    }
    let (dir, file) = workspace("tmux-optimise");
    let t = Tmux::start("optimise", &dir, &file);
    t.wait("the first result", done);
    // Problem II -> III -> IV homogeneous pads, then start it.
    t.keys(&["3", "p", "p"]);
    t.wait("problem IV chosen", |s| s.contains("Run: elasticity pads"));
    t.keys(&["g"]);
    t.wait("the live run", |s| s.contains("RUNNING elasticity"));
    let s = t.wait_for("the finished run", 240, |s| s.contains("done: best"));
    assert!(s.contains("(best)") && s.contains("elasticity-pads"), "{s}");
    assert!(s.contains("[+] unsaved"), "{s}");
    // Apply the best pads: the track view shows the edited sleepers.
    t.keys(&["a"]);
    t.wait("the applied pads", |s| {
        s.contains("applied the best pads") && s.contains("Sleepers")
    });
    t.keys(&["s"]);
    t.wait_saved();
    let saved = Session::load(&file).unwrap().session;
    assert_eq!(saved.history.len(), 1);
    let entry = frogbench_study::problems::HistoryEntry::from_table(&saved.history[0]).unwrap();
    assert_eq!(
        (entry.problem.as_str(), entry.starts),
        ("elasticity-pads", 3)
    );
    assert!(entry.best_objective < 1.0, "{entry:?}");
    let pads: Vec<f64> = saved
        .track
        .fe_sleepers
        .iter()
        .filter_map(|e| e.pad_stiffness_mn_per_m)
        .collect();
    assert!(!pads.is_empty() && pads.iter().all(|&k| (k - entry.best_x[0]).abs() < 1e-9));
    // Problem II stopped after its first iteration ends as a stored, stopped history (from IV
    // pads: pads-usps, zones, sleepers, the grinding fit, I, II).
    t.keys(&["3", "p", "p", "p", "p", "p", "p"]);
    t.wait("problem II chosen", |s| s.contains("Run: bspline"));
    t.keys(&["g"]);
    t.wait_for("the first iteration", 120, |s| {
        s.contains("RUNNING bspline start 1/1: 1 it.")
    });
    t.keys(&["g"]);
    let s = t.wait_for("the stopped run", 120, |s| s.contains("done: best"));
    assert!(s.contains("stopped"), "{s}");
}
