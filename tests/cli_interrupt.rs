//! SIGINT, SIGTERM and SIGHUP during `optimise`, `pareto` and `doe`: the first signal is
//! acknowledged at once on stderr, the run stops after the current iteration (evaluations not
//! yet begun are skipped) and reports the best point so far with termination `interrupted`,
//! exit status 130; `--save` then saves only a feasible point better than the reference. A
//! second signal exits at once (130). `--save` conflicts are refused before the run.

mod common;
use common::{bad_input, temp_dir};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_frogbench"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run frogbench")
}

fn signal(child: &Child, sig: &str) {
    let ok = Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .expect("kill")
        .success();
    assert!(ok, "kill {sig}");
}

/// A session whose passages are slow enough (the full vehicle over 415 m: a DOE of about 6 s
/// and pareto evaluations of about 0.4 s on an idle 2-core machine) that a signal 1.5 s after
/// the start finds the run going however fast the machine is.
fn slow_session(tag: &str) -> String {
    let d = temp_dir(tag);
    let text = include_str!("../sessions/default.toml")
        .replace("x_end_m = 30.0", "x_end_m = 400.0")
        .replace("model = \"wheelset\"", "model = \"vehicle\"");
    assert!(text.contains("x_end_m = 400.0") && text.contains("model = \"vehicle\""));
    let path = d.join("slow.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// Waits for the child (at most `limit`), returning (status code, stdout, stderr).
fn finish(child: Child, limit: Duration) -> (Option<i32>, String, String) {
    let t0 = Instant::now();
    let mut child = child;
    loop {
        if child.try_wait().expect("wait").is_some() {
            break;
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            panic!("no exit within {limit:?} of the signal");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let out = child.wait_with_output().expect("output");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn an_interrupted_optimise_saves_the_best_point_so_far() {
    let d = temp_dir("sigint-optimise");
    let save = d.join("out.toml");
    let save_s = save.display().to_string();
    // Three starts of problem II (12 passages per evaluation, about 0.5 s on a core; 40 or
    // more evaluations to converge): minutes without the signal, and no start can finish
    // before it. (Problem I on the thesis' construction converges in 9 iterations, under
    // 1.5 s, so a third start could begin before the signal.)
    let child = spawn(&[
        "optimise",
        "--problem",
        "bspline",
        "--starts",
        "3",
        "--json",
        "--save",
        &save_s,
    ]);
    std::thread::sleep(Duration::from_millis(1500));
    signal(&child, "-INT");
    let (code, out, err) = finish(child, Duration::from_secs(600));
    assert_eq!(code, Some(130), "{err}");
    assert!(err.contains(ACK), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["termination"], "interrupted", "{out}");
    if v["evaluations"] == 0 {
        // The signal came while the problem ran its reference design: nothing evaluated,
        // nothing saved.
        assert!(
            v["saved"].as_str().unwrap().contains("nothing saved"),
            "{out}"
        );
        assert!(!save.exists());
        return;
    }
    // The starts run in parallel: those begun before the signal (at most one per core) stop
    // after their current iteration; none begins after it.
    let runs = v["runs"].as_array().unwrap();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    assert!(
        !runs.is_empty() && runs.len() <= cores.min(3),
        "no start after the signal ({cores} cores): {out}"
    );
    assert!(v["best_objective"].as_f64().unwrap().is_finite());
    assert_interrupted_save(&v, &save);
}

/// What `--save` did after an interrupt: the best point saved only when it is feasible and
/// better than the reference (then the file holds the history), else no file and a report
/// saying why.
fn assert_interrupted_save(v: &serde_json::Value, save: &std::path::Path) {
    let saved = v["saved"].as_str().expect("a save report");
    let best = v["best_objective"].as_f64().unwrap();
    let better =
        v["feasible"] == true && v["reference_objective"].as_f64().is_some_and(|r| best < r);
    if better {
        assert!(saved.starts_with("saved "), "{v}");
        let s = frogbench_study::session::Session::load(save)
            .unwrap()
            .session;
        assert_eq!(s.history.len(), 1);
    } else {
        assert!(saved.contains("nothing saved"), "{v}");
        assert!(!save.exists(), "an interrupted run's worse point was saved");
    }
}

/// The acknowledgement of the first signal.
const ACK: &str = "stopping after this iteration; Ctrl-C again to abort";

#[test]
fn a_hangup_stops_an_optimise_like_ctrl_c_and_says_what_was_saved() {
    // A dropped SSH link: SIGHUP. One start of problem II, the human report.
    let d = temp_dir("sighup-optimise");
    let save = d.join("out.toml");
    let child = spawn(&[
        "optimise",
        "--problem",
        "bspline",
        "--save",
        &save.display().to_string(),
    ]);
    // Late enough that the first iteration's evaluations are usually running.
    std::thread::sleep(Duration::from_millis(6000));
    signal(&child, "-HUP");
    let (code, out, err) = finish(child, Duration::from_secs(600));
    assert_eq!(code, Some(130), "{err}");
    assert!(err.contains(ACK), "{err}");
    if out.contains("interrupted before any design was evaluated") {
        assert!(err.contains("nothing saved") && !save.exists(), "{err}");
        return;
    }
    assert!(out.contains("interrupted: the best point"), "{out}");
    // The legend of the abbreviated constraints.
    assert!(out.contains("g_iml: impact location"), "{out}");
    assert!(
        err.contains("nothing saved") || err.contains("saved ") && save.exists(),
        "{err}"
    );
    if err.contains("nothing saved") {
        assert!(!save.exists());
    }
}

#[test]
fn a_second_signal_exits_at_once() {
    let slow = slow_session("sigterm-twice");
    let child = spawn(&["pareto", &slow, "--steps", "6", "--json"]);
    std::thread::sleep(Duration::from_millis(1500));
    signal(&child, "-TERM");
    std::thread::sleep(Duration::from_millis(200));
    signal(&child, "-INT");
    let (code, out, err) = finish(child, Duration::from_secs(20));
    assert_eq!(code, Some(130));
    assert!(out.is_empty(), "{out}");
    assert!(err.contains(ACK), "{err}");
}

#[test]
fn an_interrupted_doe_reports_the_runs_done() {
    let slow = slow_session("sigterm-doe");
    let child = spawn(&["doe", &slow, "--json"]);
    std::thread::sleep(Duration::from_millis(1500));
    signal(&child, "-TERM");
    let (code, out, err) = finish(child, Duration::from_secs(600));
    assert_eq!(code, Some(130), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["termination"], "interrupted", "{out}");
    assert!(v["runs"].as_array().unwrap().len() < 16, "{out}");
}

#[test]
fn save_conflicts_are_refused_before_the_run() {
    let d = temp_dir("save-conflict");
    let input = d.join("in.toml");
    // A session that cannot even be loaded: the --save check comes first, so it is the error
    // (on main it came after the whole run, so the load error was reported instead).
    std::fs::write(&input, "schema = 1\nnot_a_key = 3\n").unwrap();
    let i = input.display().to_string();
    // The same file, a folder, a file in a folder that does not exist.
    for (save, why) in [
        (i.clone(), "input session"),
        (d.display().to_string(), "folder"),
        (
            d.join("nope/x.toml").display().to_string(),
            "does not exist",
        ),
    ] {
        bad_input(
            &["optimise", &i, "--problem", "semi-ellipse", "--save", &save],
            &["--save", why],
        );
        bad_input(&["pareto", &i, "--save", &save], &["--save", why]);
    }
}
