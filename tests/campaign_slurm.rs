//! `frogbench campaign submit --slurm` on a real Slurm cluster: a small
//! campaign (2 designs x 2 wheels x 2 alignments) submitted as a job array of 4 tasks, waited
//! for, collected, and compared with `campaign run` of the same file: the same results table
//! bit for bit. `.ci/run` starts a single-node cluster (`.ci/slurm/start`) and sets
//! `FROGBENCH_REQUIRE_SLURM`, so in CI the test fails when Slurm is not there; elsewhere it is
//! skipped with a message when `sbatch` is absent or no cluster answers.

mod common;

use common::{bad_input, campaign_dir, frogbench, json};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const CAMPAIGN: &str = "base_session = \"short.toml\"\n\
    [axes]\n\
    designs = [{ problem = \"bspline\", values = [10, 2.5, 0.5] }]\n\
    wheels = [\"S1002\", \"w.whl\"]\n\
    alignments = [\"ideal\", \"irr_2\"]\n";

/// Whether a cluster answers; panics when CI requires one and it does not.
fn slurm_available() -> bool {
    let up = std::process::Command::new("sinfo")
        .args(["-h", "-o", "%T"])
        .output()
        .is_ok_and(|o| o.status.success() && !o.stdout.is_empty());
    if !up && std::env::var_os("FROGBENCH_REQUIRE_SLURM").is_some() {
        panic!("FROGBENCH_REQUIRE_SLURM is set but no Slurm cluster answers `sinfo`");
    }
    if !up {
        eprintln!("skipped: no Slurm cluster (sbatch/sinfo absent or not answering)");
    }
    up
}

fn setup(tag: &str) -> PathBuf {
    campaign_dir(tag, CAMPAIGN)
}

fn arg(p: &Path) -> String {
    p.display().to_string()
}

/// Polls `campaign status` until every run has a row (or the deadline).
fn wait_for(file: &str, deadline: Duration) -> serde_json::Value {
    let start = Instant::now();
    loop {
        let s = json(&["campaign", "status", file, "--json"]);
        if s["missing"].as_u64() == Some(0) {
            return s;
        }
        assert!(
            start.elapsed() < deadline,
            "the job array did not finish in {deadline:?}: {s}"
        );
        std::thread::sleep(Duration::from_millis(500));
    }
}

#[test]
fn a_job_array_gives_the_same_results_as_a_local_run() {
    if !slurm_available() {
        return;
    }
    let a = setup("slurm-array");
    let fa = arg(&a.join("c.toml"));
    let dry = frogbench(&[
        "campaign",
        "submit",
        &fa,
        "--slurm",
        "--tasks",
        "4",
        "--dry-run",
    ]);
    assert_eq!(dry.0, 0, "{}", dry.2);
    assert!(dry.1.contains("#SBATCH --array=0-3"), "{}", dry.1);
    assert!(!a
        .join("c.results")
        .join("slurm")
        .join("submissions.jsonl")
        .exists());

    let sub = json(&[
        "campaign", "submit", &fa, "--slurm", "--tasks", "4", "--json",
    ]);
    assert_eq!(sub["shards"].as_array().map(Vec::len), Some(4), "{sub}");
    let status = wait_for(&fa, Duration::from_secs(600));
    assert_eq!(status["ok"].as_u64(), Some(8), "{status}");
    // Every shard's file is there, written by its array task.
    for i in 0..4 {
        assert!(a.join(format!("c.results/shard-{i}-of-4.jsonl")).exists());
    }
    // Slurm's view of the tasks is in the status (squeue keeps ended tasks for MinJobAge).
    let tasks = status["slurm"][0]["tasks"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    assert!(tasks.len() <= 4, "{status}");
    json(&["campaign", "collect", &fa, "--json"]);

    let b = setup("slurm-local");
    let fb = arg(&b.join("c.toml"));
    json(&["campaign", "run", &fb, "-j", "2", "--json"]);
    json(&["campaign", "collect", &fb, "--json"]);
    let table = |d: &Path| std::fs::read_to_string(d.join("c.results/results.csv")).unwrap();
    assert_eq!(table(&a), table(&b), "Slurm and local results bit for bit");

    // Nothing is missing: submitting again has nothing to run.
    let again = frogbench(&["campaign", "submit", &fa, "--slurm", "--tasks", "4"]);
    assert_eq!(again.0, 0, "{}", again.2);
    assert!(again.1.contains("nothing to submit"), "{}", again.1);
}

/// Runs frogbench with `PATH` = `path` only (a fake or no `sbatch`).
fn with_path(path: &Path, args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_frogbench"))
        .args(args)
        .env("PATH", path)
        .output()
        .expect("run frogbench");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_missing_or_failing_sbatch_is_named_and_nothing_is_recorded() {
    let a = setup("slurm-bad");
    let fa = arg(&a.join("c.toml"));
    let empty = a.join("empty-bin");
    std::fs::create_dir_all(&empty).unwrap();
    let (code, out, err) = with_path(&empty, &["campaign", "submit", &fa, "--slurm"]);
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    assert!(err.contains("sbatch not found"), "{err}");

    // An sbatch that refuses (as a cluster does for an unknown partition): its message shown.
    let fake = a.join("fake-bin");
    std::fs::create_dir_all(&fake).unwrap();
    let sbatch = fake.join("sbatch");
    std::fs::write(
        &sbatch,
        "#!/bin/sh\necho 'sbatch: error: invalid partition specified: nosuch' >&2\nexit 1\n",
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).unwrap();
    let path = format!("{}:/usr/bin:/bin", fake.display());
    let (code, _, err) = with_path(
        Path::new(&path),
        &[
            "campaign",
            "submit",
            &fa,
            "--slurm",
            "--partition",
            "nosuch",
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("invalid partition specified: nosuch"), "{err}");
    assert!(!a.join("c.results/slurm/submissions.jsonl").exists());

    // Without --slurm, with --tasks 0: refused before anything.
    bad_input(&["campaign", "submit", &fa], &["--slurm"]);
    bad_input(
        &["campaign", "submit", &fa, "--slurm", "--tasks", "0"],
        &["--tasks: expected 1..=1000, found 0"],
    );
}

#[test]
fn an_sbatch_that_never_answers_is_killed_at_the_timeout_and_nothing_is_recorded() {
    // A controller that does not answer: the fake sbatch sleeps far past the timeout, which
    // the test shortens to 1 s (FROGBENCH_SLURM_TIMEOUT_S; the default is 60 s).
    let a = setup("slurm-hang");
    let fa = arg(&a.join("c.toml"));
    let fake = a.join("fake-bin");
    std::fs::create_dir_all(&fake).unwrap();
    let sbatch = fake.join("sbatch");
    std::fs::write(&sbatch, "#!/bin/sh\nsleep 30\necho 12\n").unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).unwrap();
    let path = format!("{}:/usr/bin:/bin", fake.display());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_frogbench"))
        .args(["campaign", "submit", &fa, "--slurm"])
        .env("PATH", &path)
        .env("FROGBENCH_SLURM_TIMEOUT_S", "1")
        .output()
        .expect("run frogbench");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("did not end within 1 s and was killed"),
        "{err}"
    );
    assert!(err.contains("sbatch --parsable"), "{err}");
    assert!(!a.join("c.results/slurm/submissions.jsonl").exists());
}

#[test]
fn a_campaign_changed_after_its_shards_ran_is_not_submitted() {
    let a = setup("slurm-changed");
    let fa = arg(&a.join("c.toml"));
    json(&[
        "campaign",
        "run-shard",
        &fa,
        "--shard",
        "0",
        "--of",
        "4",
        "--json",
    ]);
    // The wheel file changes: the campaign's checksum with it.
    let mut w = std::fs::read_to_string(a.join("w.whl")).unwrap();
    w.push('\n');
    std::fs::write(a.join("w.whl"), w).unwrap();
    bad_input(
        &["campaign", "submit", &fa, "--slurm", "--dry-run"],
        &["checksum"],
    );
}

#[test]
fn the_dry_run_lists_only_shards_with_missing_runs() {
    let a = setup("slurm-partial");
    let fa = arg(&a.join("c.toml"));
    for i in [0, 2] {
        json(&[
            "campaign",
            "run-shard",
            &fa,
            "--shard",
            &i.to_string(),
            "--of",
            "4",
            "--json",
        ]);
    }
    let (code, out, err) = frogbench(&[
        "campaign",
        "submit",
        &fa,
        "--slurm",
        "--tasks",
        "4",
        "--dry-run",
        "--time",
        "00:10:00",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("#SBATCH --array=1,3"), "{out}");
    assert!(out.contains("#SBATCH --time=00:10:00"), "{out}");
}

#[test]
fn the_robust_optimisation_on_slurm_takes_the_same_path_as_on_this_machine() {
    if !slurm_available() {
        return;
    }
    let d = setup("slurm-optimise");
    let s = arg(&d.join("short.toml"));
    let dir = arg(&d.join("batches"));
    let base = [
        "optimise",
        &s,
        "--problem",
        "robust",
        "--max-evaluations",
        "6",
        "--json",
    ];
    let local = json(&base);
    let mut slurm_args = base.to_vec();
    slurm_args.extend([
        "--executor",
        "slurm",
        "--tasks",
        "2",
        "--executor-dir",
        &dir,
    ]);
    let remote = json(&slurm_args);
    // A second optimisation in the same folder gets a folder of its own and the same path.
    let again = json(&slurm_args);
    assert_eq!(again["history"], remote["history"]);
    for key in [
        "best_x",
        "best_objective",
        "constraints",
        "evaluations",
        "history",
    ] {
        assert_eq!(local[key], remote[key], "{key}");
    }
    // Every batch MAM asked for was one campaign (a job array): its designs add up to the
    // evaluations, and the first (MAM's plan) holds several.
    let mut designs = Vec::new();
    for e in std::fs::read_dir(d.join("batches/run-001"))
        .unwrap()
        .filter_map(|e| e.ok())
    {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with("batch-") && name.ends_with(".toml") {
            let text = std::fs::read_to_string(e.path()).unwrap();
            designs.push((name, text.matches("{ x = [").count()));
        }
    }
    designs.sort();
    let total: usize = designs.iter().map(|d| d.1).sum();
    assert_eq!(
        Some(total as u64),
        local["evaluations"].as_u64(),
        "{designs:?}"
    );
    assert!(designs[0].1 > 1, "{designs:?}");
}

#[test]
fn the_slurm_options_need_the_slurm_executor() {
    bad_input(
        &["optimise", "--problem", "robust", "--tasks", "4"],
        &["--tasks: only with --executor slurm"],
    );
}
