//! The bounded form of the fault-case table (`tools/fault-cases/run.sh --quick`) against the
//! built binary: output and input primitives, job-script injection, ranges, signals and
//! what messages quote (docs/reliability.md, "Fault cases"). Skipped, saying so, only where
//! bash is missing.

use std::process::Command;

#[test]
fn the_quick_fault_cases_pass() {
    if Command::new("bash").arg("-c").arg("true").output().is_err() {
        eprintln!("SKIPPED: bash is not installed; tools/fault-cases did not run");
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tools/fault-cases/run.sh");
    let out = Command::new("bash")
        .args([script, "--quick", "--bin", env!("CARGO_BIN_EXE_frogbench")])
        .output()
        .expect("run the fault cases");
    let text = String::from_utf8_lossy(&out.stdout);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "fault cases failed:\n{text}\n{err}");
    // The summary names every class that has quick cases, each with no failure.
    for class in [
        "output",
        "input",
        "injection",
        "ranges",
        "signals",
        "quoting",
    ] {
        let row = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(class))
            .unwrap_or_else(|| panic!("no summary row for {class}:\n{text}"));
        let n: Vec<u32> = row
            .split_whitespace()
            .skip(1)
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(n[1], 0, "{row}");
        assert!(n[0] + n[2] > 0, "{row}");
    }
}
