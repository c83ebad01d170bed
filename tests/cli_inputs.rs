//! CLI tests of the input primitive: devices, FIFOs, directories and files over the cap are
//! refused at once with one line naming the file, wherever the program reads a file; and no
//! error quotes the content of a file that is not of the expected kind.

mod common;
use common::temp_dir;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Runs `frogbench` in `dir`; a run that has not ended after 60 s (a blocking open) is killed
/// and fails the test: (exit code, stdout, stderr).
fn run(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_frogbench"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run frogbench");
    let start = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{args:?} blocked");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let out = child.wait_with_output().expect("output");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Asserts a refusal: exit 2, nothing on stdout, one line on stderr holding every needle.
fn refused(dir: &Path, args: &[&str], needles: &[&str]) {
    let (code, out, err) = run(dir, args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{out}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

/// A FIFO `name` in `dir` with no writer (`None` where `mkfifo` is missing).
fn fifo(dir: &Path, name: &str) -> Option<PathBuf> {
    let p = dir.join(name);
    let ok = Command::new("mkfifo").arg(&p).status();
    ok.is_ok_and(|s| s.success()).then_some(p)
}

/// The default session with `from` replaced by `to`, written as `name` in `dir`.
fn session_with(dir: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    let text = frogbench_study::session::DEFAULT_TOML.replacen(from, to, 1);
    assert_ne!(text, frogbench_study::session::DEFAULT_TOML, "{from}");
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_device_a_directory_a_fifo_or_an_over_cap_file_as_session_is_refused_at_once() {
    let d = temp_dir("inputs-session");
    refused(&d, &["simulate", "/dev/zero"], &["/dev/zero", "a device"]);
    refused(&d, &["simulate", "."], &["a directory"]);
    if let Some(p) = fifo(&d, "s.toml") {
        refused(
            &d,
            &["simulate", p.to_str().unwrap()],
            &["s.toml", "a FIFO"],
        );
    }
    let big = d.join("big.toml");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(frogbench_models::memory::MAX_INPUT_BYTES + 1)
        .unwrap();
    refused(
        &d,
        &["simulate", "big.toml"],
        &["big.toml", "larger than 64 MiB"],
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_fifo_as_vehicle_file_or_fe_trajectory_is_refused_at_once() {
    let d = temp_dir("inputs-fifo");
    let Some(pipe) = fifo(&d, "pipe") else {
        return;
    };
    let p = pipe.display().to_string();
    session_with(
        &d,
        "v.toml",
        "model = \"wheelset\"\nfile = \"\"",
        &format!("model = \"wheelset\"\nfile = \"{p}\""),
    );
    refused(&d, &["simulate", "v.toml"], &["pipe", "a FIFO"]);
    let case = fe_case_with_trajectory(&d, &p);
    session_with(
        &d,
        "fe.toml",
        "fe_case = \"\"",
        &format!("fe_case = \"{}\"", case.display()),
    );
    refused(&d, &["track", "simulate", "fe.toml"], &["pipe", "a FIFO"]);
    let _ = std::fs::remove_dir_all(&d);
}

/// A copy of the Paper B FE case in `dir` whose trajectory table is `file`.
fn fe_case_with_trajectory(dir: &Path, file: &str) -> PathBuf {
    let tracks = Path::new(env!("CARGO_MANIFEST_DIR")).join("profiles/tracks");
    let text = std::fs::read_to_string(tracks.join("fe_1in9_paper_b.toml")).unwrap();
    let from = "file = \"wheel_1in9_bspline_kinematic.csv\"";
    assert!(text.contains(from));
    let text = text
        .replacen(from, &format!("file = \"{file}\""), 1)
        .replace(
            "\"vdbwn_1in9_engineering.csv\"",
            &format!(
                "\"{}\"",
                tracks.join("vdbwn_1in9_engineering.csv").display()
            ),
        );
    let p = dir.join("case.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// The first line of a password file, with a recognisable secret.
const SECRET: &str = "root:$6$SECRETSALT$SECRETHASHVALUE:19000:0:99999:7:::";

#[test]
fn no_error_quotes_a_line_of_a_file_of_another_kind() {
    let d = temp_dir("inputs-secret");
    let secret = d.join("shadow");
    std::fs::write(&secret, format!("{SECRET}\nbin:*:19000:0:99999:7:::\n")).unwrap();
    let s = secret.display().to_string();
    let no_secret = |args: &[&str]| {
        let (code, out, err) = run(&d, args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            !err.contains("SECRET") && !out.contains("SECRET"),
            "{args:?}: {err}"
        );
        assert!(err.contains("shadow"), "{args:?}: the file is named: {err}");
    };
    // The session itself, a vehicle and a track data file.
    no_secret(&["simulate", &s]);
    session_with(
        &d,
        "v.toml",
        "model = \"wheelset\"\nfile = \"\"",
        &format!("model = \"wheelset\"\nfile = \"{s}\""),
    );
    no_secret(&["simulate", "v.toml"]);
    session_with(
        &d,
        "t.toml",
        "ballasted_54e1.toml.\nfile = \"\"",
        &format!("ballasted_54e1.toml.\nfile = \"{s}\""),
    );
    no_secret(&["simulate", "t.toml"]);
    // An FE case's trajectory and a pads file.
    let case = fe_case_with_trajectory(&d, &s);
    session_with(
        &d,
        "fe.toml",
        "fe_case = \"\"",
        &format!("fe_case = \"{}\"", case.display()),
    );
    no_secret(&["track", "simulate", "fe.toml"]);
    no_secret(&["track", "simulate", "--pads", &s]);
    // A profile, by the name of a plain table and with no extension.
    let plain = d.join("shadow.txt");
    std::fs::copy(&secret, &plain).unwrap();
    no_secret(&["profile", "show", plain.to_str().unwrap()]);
    no_secret(&["profile", "show", &s]);
    let _ = std::fs::remove_dir_all(&d);
}
