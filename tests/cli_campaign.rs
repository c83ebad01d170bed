//! `frogbench campaign`: a small campaign (2 designs, one of them problem values, x 2 wheels x
//! 2 alignments on a short passage) run locally and shard by shard in separate processes gives
//! the same results table bit for bit; a missing shard is reported and only it is run again; a
//! changed campaign and bad input are refused with exit 2.

mod common;

use common::{bad_input, campaign_dir, frogbench, json};
use std::path::{Path, PathBuf};

const CAMPAIGN: &str = "base_session = \"short.toml\"\n\
    [axes]\n\
    designs = [{ problem = \"bspline\", values = [9, 2, 0.5] }]\n\
    wheels = [\"S1002\", \"w.whl\"]\n\
    alignments = [\"ideal\", \"irr_1\"]\n";

/// A folder with the short-passage session, the wheel file and the campaign `c.toml`.
fn setup(tag: &str) -> PathBuf {
    campaign_dir(tag, CAMPAIGN)
}

fn arg(p: &Path) -> String {
    p.display().to_string()
}

#[test]
fn local_and_sharded_runs_give_the_same_table_and_missing_shards_are_rerun() {
    let a = setup("campaign-local");
    let fa = arg(&a.join("c.toml"));
    let plan = json(&["campaign", "plan", &fa, "--json", "--calibrate", "1"]);
    assert_eq!(
        (plan["runs"].as_u64(), plan["cases"].as_u64()),
        (Some(8), Some(4))
    );
    assert!(plan["calibration"]["bytes_per_row"].as_f64().unwrap() > 100.0);
    let r = json(&["campaign", "run", &fa, "-j", "2", "--json"]);
    assert_eq!(
        (r["ran"].as_u64(), r["status"]["ok"].as_u64()),
        (Some(8), Some(8)),
        "{r}"
    );
    json(&["campaign", "collect", &fa, "--json"]);
    let local = std::fs::read_to_string(a.join("c.results/results.csv")).unwrap();
    assert_eq!(local.lines().count(), 9);
    // The tables speak the tool's units with identifier-like names, and no cell is NaN.
    let summary_a = std::fs::read_to_string(a.join("c.results/summary.csv")).unwrap();
    for table in [&local, &summary_a] {
        let head: Vec<&str> = table.lines().next().unwrap().split(',').collect();
        let mut names = head.clone();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), head.len(), "a column name twice: {head:?}");
        assert!(
            head.iter().all(|h| h
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')),
            "{head:?}"
        );
        let bad = |c: &str| matches!(c.to_ascii_lowercase().as_str(), "nan" | "inf" | "-inf");
        assert!(
            !table.lines().flat_map(|l| l.split(',')).any(bad),
            "{table}"
        );
    }
    for col in [
        "max_normal_force_kn",
        "ks_pressure_mpa",
        "impact_x_mm",
        "g_no_derailment",
    ] {
        assert!(local.lines().next().unwrap().contains(col), "{col}");
    }
    assert!(summary_a
        .lines()
        .next()
        .unwrap()
        .contains("max_normal_force_kn_mean"));

    let b = setup("campaign-shards");
    let fb = arg(&b.join("c.toml"));
    for i in 0..4 {
        let r = json(&[
            "campaign",
            "run-shard",
            &fb,
            "--shard",
            &i.to_string(),
            "--of",
            "4",
            "--json",
        ]);
        assert_eq!(r["ran"].as_u64(), Some(2), "{r}");
    }
    json(&["campaign", "collect", &fb, "--json"]);
    let sharded = std::fs::read_to_string(b.join("c.results/results.csv")).unwrap();
    assert_eq!(sharded, local, "the same rows bit for bit");
    let summary = |d: &Path| std::fs::read_to_string(d.join("c.results/summary.csv")).unwrap();
    assert_eq!(summary(&b), summary(&a));

    // A lost shard: reported missing, and only its runs are run again.
    std::fs::remove_file(b.join("c.results/shard-2-of-4.jsonl")).unwrap();
    let s = json(&["campaign", "status", &fb, "--json"]);
    assert_eq!(
        (s["ok"].as_u64(), s["missing"].as_u64()),
        (Some(6), Some(2)),
        "{s}"
    );
    assert_eq!(s["missing_shards"], serde_json::json!([[4, [2]]]));
    assert_eq!(
        s["missing_runs"],
        serde_json::json!(["d0-w0-a1-s0-l0-f0-v0", "d1-w0-a1-s0-l0-f0-v0"])
    );
    let r = json(&["campaign", "run", &fb, "--json"]);
    assert_eq!(
        (r["ran"].as_u64(), r["skipped"].as_u64()),
        (Some(2), Some(6)),
        "{r}"
    );
    assert_eq!(r["status"]["missing"].as_u64(), Some(0));
    json(&["campaign", "collect", &fb, "--json"]);
    let again = std::fs::read_to_string(b.join("c.results/results.csv")).unwrap();
    assert_eq!(again, local);
    let (code, out, _) = frogbench(&["campaign", "status", &fb]);
    assert_eq!(code, 0);
    assert!(out.contains("ok 8, failed 0, error 0, missing 0"), "{out}");

    // The wheel file changed after the results were written: refused, naming the file.
    let wheel = std::fs::read_to_string(b.join("w.whl")).unwrap();
    std::fs::write(b.join("w.whl"), wheel + "\n").unwrap();
    bad_input(
        &["campaign", "status", &fb],
        &["shard-", ".jsonl", "checksum"],
    );
    bad_input(&["campaign", "run", &fb], &["checksum", "refused"]);
    // --overwrite discards them.
    let r = json(&[
        "campaign",
        "run-shard",
        &fb,
        "--shard",
        "0",
        "--of",
        "4",
        "--json",
        "--overwrite",
    ]);
    assert_eq!(
        (r["ran"].as_u64(), r["status"]["missing"].as_u64()),
        (Some(2), Some(6)),
        "{r}"
    );
}

#[test]
fn bad_campaigns_and_flags_exit_2_naming_file_and_key() {
    let d = setup("campaign-bad");
    let f = arg(&d.join("c.toml"));
    bad_input(
        &["campaign", "run-shard", &f, "--shard", "4", "--of", "4"],
        &["--shard 4", "0-based"],
    );
    bad_input(
        &["campaign", "run-shard", &f, "--shard", "0", "--of", "0"],
        &["--of 0"],
    );
    // More shards than the campaign's 8 runs: refused before a file no status would accept.
    bad_input(
        &["campaign", "run-shard", &f, "--shard", "0", "--of", "9"],
        &["--of 9", "8 runs"],
    );
    std::fs::write(
        d.join("u.toml"),
        "[axes]\nwheels = [\"S1002\"]\nspeed = [100]\n",
    )
    .unwrap();
    bad_input(
        &["campaign", "plan", &arg(&d.join("u.toml"))],
        &["u.toml:3: axes.speed", "unknown field"],
    );
    std::fs::write(d.join("e.toml"), "[axes]\nalignments = []\n").unwrap();
    bad_input(
        &["campaign", "run", &arg(&d.join("e.toml"))],
        &["e.toml:2: axes.alignments", "non-empty"],
    );
    std::fs::create_dir_all(d.join("fleet")).unwrap();
    std::fs::write(d.join("fleet/x.whl"), "garbage\n").unwrap();
    std::fs::write(d.join("fleet/y.whl"), "1\n").unwrap();
    std::fs::write(
        d.join("f.toml"),
        "[axes]\nwheels = [{ folder = \"fleet\" }]\n",
    )
    .unwrap();
    bad_input(
        &["campaign", "plan", &arg(&d.join("f.toml"))],
        &["f.toml:2: axes.wheels[0].folder", "x.whl", "y.whl"],
    );
    // Results of another campaign in the folder.
    std::fs::write(
        d.join("other.toml"),
        format!("results = \"c.results\"\n{CAMPAIGN}"),
    )
    .unwrap();
    json(&[
        "campaign",
        "run-shard",
        &f,
        "--shard",
        "0",
        "--of",
        "8",
        "--json",
    ]);
    bad_input(
        &["campaign", "status", &arg(&d.join("other.toml"))],
        &["shard-0-of-8.jsonl", "c.toml"],
    );
}

#[test]
fn an_interrupted_run_keeps_whole_shard_files_and_reports_the_rest_missing() {
    let d = setup("campaign-sigint");
    // 200 runs (2 designs x 2 wheels x 2 alignments x 25 speeds): some 5 s on 2 idle cores.
    let speeds: Vec<String> = (0..25).map(|i| (100 + 2 * i).to_string()).collect();
    let text =
        CAMPAIGN.replace("w.whl", "HIT") + &format!("speeds_kmh = [{}]\n", speeds.join(", "));
    std::fs::write(d.join("c.toml"), text).unwrap();
    let f = arg(&d.join("c.toml"));
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_frogbench"))
        .args(["campaign", "run", &f, "-j", "2", "--json"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let first = d.join("c.results/shard-0-of-4.jsonl");
    let t0 = std::time::Instant::now();
    while !first.exists() {
        assert!(t0.elapsed().as_secs() < 120, "no shard file within 120 s");
        assert!(child.try_wait().unwrap().is_none(), "ended before a signal");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let sent = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    // Exit 130, so that `campaign run && campaign collect` does not collect an incomplete set.
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(
        err.contains("stopping after this iteration; Ctrl-C again to abort"),
        "{err}"
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let s = &r["status"];
    let (ok, missing) = (s["ok"].as_u64().unwrap(), s["missing"].as_u64().unwrap());
    // 150 runs were left when the first shard file appeared: seconds of work.
    assert_eq!(r["interrupted"], serde_json::json!(true), "{r}");
    assert!(missing > 0 && ok >= 50, "{r}");
    assert_eq!(ok + missing, 200, "{r}");
    // Every file is whole: the status reads them all again.
    let again = json(&["campaign", "status", &f, "--json"]);
    assert_eq!(again["ok"].as_u64(), Some(ok));
}
