//! Helpers shared by the CLI tests: run the built binary, parse its JSON.

#![allow(dead_code)]

use std::process::Command;

pub mod tmux;

/// Runs `frogbench` with `args` in the package folder: (exit code, stdout, stderr).
pub fn frogbench(args: &[&str]) -> (i32, String, String) {
    frogbench_in(std::path::Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// Runs `frogbench` with `args` in the folder `dir`: (exit code, stdout, stderr).
pub fn frogbench_in(dir: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_frogbench"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run frogbench");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `frogbench` expecting success and JSON on stdout.
pub fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = frogbench(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("valid JSON")
}

/// Asserts a bad-input failure: exit 2, nothing on stdout, one line on stderr containing
/// every `needle`.
pub fn bad_input(args: &[&str], needles: &[&str]) {
    let (code, out, err) = frogbench(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{out}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

/// A fresh temporary folder for one test.
pub fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("frogbench-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The default session with `[profiles] measured_crossing = [measured]` (`measured`: the TOML
/// inline tables of the slice sets), written as `m.toml` in `d`.
pub fn measured_session(d: &std::path::Path, measured: &str) -> std::path::PathBuf {
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "rail = { library = \"54E1\" }",
        &format!("rail = {{ library = \"54E1\" }}\nmeasured_crossing = [{measured}]"),
        1,
    );
    let s = d.join("m.toml");
    std::fs::write(&s, text).unwrap();
    s
}

/// The default session on a short passage (-3..3 m around TP): runs of tenths of a second.
pub fn short_session_toml() -> String {
    frogbench_study::session::DEFAULT_TOML
        .replacen("x_start_m = -15.0", "x_start_m = -3.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 3.0", 1)
}

/// A fresh folder for a campaign test: `short.toml` ([`short_session_toml`]), the measured
/// wheel `w.whl` (`profiles/measured/Car7813_0001r.whl`) and the campaign `c.toml`.
pub fn campaign_dir(tag: &str, campaign: &str) -> std::path::PathBuf {
    let d = temp_dir(tag);
    std::fs::write(d.join("short.toml"), short_session_toml()).unwrap();
    let wheel = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/profiles/measured/Car7813_0001r.whl"
    );
    std::fs::copy(wheel, d.join("w.whl")).unwrap();
    std::fs::write(d.join("c.toml"), campaign).unwrap();
    d
}

/// Asserts a command line that clap refuses: exit 2, nothing on stdout, clap's whole message
/// on stderr under the tool's prefix (`frogbench: error: ` on the first line, the pointer to
/// --help on the last), containing every `needle`.
pub fn bad_usage(args: &[&str], needles: &[&str]) -> String {
    let (code, out, err) = frogbench(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{out}");
    assert!(err.starts_with("frogbench: error: "), "{err}");
    assert_eq!(err.matches("error:").count(), 1, "{err}");
    assert!(
        err.trim_end()
            .ends_with("For more information, try '--help'."),
        "{err}"
    );
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
    err
}
