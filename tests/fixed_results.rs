//! Results that a change of structure must not move: the JSON of a fixed set of commands
//! (geometry, a passage of each vehicle model, one contact state, the FE track, problems I-IV,
//! a measured crossing, a small campaign, a template export) compared with the values stored
//! in `tests/fixed_results/`. A refactoring keeps them bit for bit; a change of the physics
//! records them again on purpose with `FROGBENCH_RECORD=1 cargo test --release --test
//! fixed_results` and says in its commit message which figures moved and why.
//!
//! Timings (`ms`, `seconds`, ...) are not results and are left out; files of the test's
//! temporary folder are compared by name.

mod common;

use common::{campaign_dir, frogbench, frogbench_in};
use serde_json::Value;
use std::path::Path;

/// The stored results' folder.
const STORE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixed_results");

/// Keys whose values are timings or machine-dependent, removed before comparing.
const VOLATILE: &[&str] = &[
    "ms",
    "elapsed_s",
    "seconds",
    "wall_s",
    "cpu_s",
    "time_s_wall",
    "prepare_ms",
    "passage_ms",
    "run_ms",
];

fn strip(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.retain(|k, _| !VOLATILE.contains(&k.as_str()) && !k.ends_with("_ms_wall"));
            m.values_mut().for_each(strip);
        }
        Value::Array(a) => a.iter_mut().for_each(strip),
        Value::String(t) if t.contains(&std::env::temp_dir().display().to_string()) => {
            // A file of the test's temporary folder: its name only.
            *t = t.rsplit('/').next().unwrap_or_default().to_string();
        }
        _ => {}
    }
}

/// Compares `got` with the stored `name.json`, or stores it when recording.
fn check(name: &str, mut got: Value) {
    strip(&mut got);
    let file = Path::new(STORE).join(format!("{name}.json"));
    let text = serde_json::to_string_pretty(&got).unwrap() + "\n";
    if std::env::var_os("FROGBENCH_RECORD").is_some_and(|v| !v.is_empty()) {
        std::fs::create_dir_all(STORE).unwrap();
        std::fs::write(&file, text).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&file)
        .unwrap_or_else(|e| panic!("{}: {e} (record with FROGBENCH_RECORD=1)", file.display()));
    assert!(
        text == want,
        "{name}: the results moved; compare {} with:\n{text}",
        file.display()
    );
}

fn run_json(dir: &Path, args: &[&str]) -> Value {
    let (code, out, err) = frogbench_in(dir, args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}: {out}"))
}

fn top() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn geometry_contact_and_fe_track_results_are_the_stored_ones() {
    let cases: &[(&str, &[&str])] = &[
        ("geometry_at_300", &["geometry", "--at", "300", "--json"]),
        ("geometry_check", &["geometry", "--check", "--json"]),
        (
            "geometry_sweep",
            &["geometry", "--sweep", "-200:1200:100", "--json"],
        ),
        (
            "geometry_measured",
            &[
                "geometry",
                "sessions/uk_crossing.toml",
                "--at",
                "300",
                "--json",
            ],
        ),
        (
            "contact_at_300",
            &[
                "contact",
                "at",
                "--x-mm",
                "300",
                "--load-kn",
                "90",
                "--json",
            ],
        ),
        (
            "contact_at_wing",
            &[
                "contact",
                "at",
                "--x-mm",
                "100",
                "--load-kn",
                "90",
                "--body",
                "wing",
                "--strips",
                "--json",
            ],
        ),
        ("track_simulate", &["track", "simulate", "--json"]),
    ];
    for (name, args) in cases {
        check(name, run_json(top(), args));
    }
}

#[test]
fn passages_of_each_vehicle_model_are_the_stored_ones() {
    for model in ["wheelset", "bogie", "vehicle"] {
        let v = run_json(top(), &["simulate", "--model", model, "--json"]);
        check(&format!("simulate_{model}"), v);
    }
    let v = run_json(top(), &["simulate", "--alignment", "irr_2", "--json"]);
    check("simulate_irr_2", v);
    let v = run_json(top(), &["simulate", "sessions/uk_crossing.toml", "--json"]);
    check("simulate_measured", v);
    let v = run_json(
        top(),
        &["simulate", "sessions/thesis/paper_c.toml", "--json"],
    );
    check("simulate_paper_c", v);
}

#[test]
fn problem_evaluations_are_the_stored_ones() {
    let cases: &[(&str, &[&str])] = &[
        (
            "evaluate_semi_ellipse",
            &[
                "evaluate",
                "sessions/thesis/paper_c.toml",
                "--problem",
                "semi-ellipse",
                "--json",
            ],
        ),
        (
            "evaluate_bspline",
            &["evaluate", "--problem", "bspline", "--json"],
        ),
        (
            "evaluate_robust",
            &["evaluate", "--problem", "robust", "--json"],
        ),
        (
            "evaluate_elasticity",
            &["evaluate", "--problem", "elasticity", "--json"],
        ),
        (
            "evaluate_elasticity_zones",
            &[
                "evaluate",
                "--problem",
                "elasticity",
                "--variant",
                "zones",
                "--json",
            ],
        ),
    ];
    for (name, args) in cases {
        check(name, run_json(top(), args));
    }
}

#[test]
fn a_small_campaign_and_a_template_export_are_the_stored_ones() {
    let d = campaign_dir(
        "fixed-campaign",
        "base_session = \"short.toml\"\n[axes]\n\
         designs = [{ problem = \"bspline\", values = [9, 2, 0.5] }]\n\
         wheels = [\"S1002\", \"w.whl\"]\nalignments = [\"ideal\", \"irr_1\"]\n",
    );
    let c = d.join("c.toml").display().to_string();
    run_json(&d, &["campaign", "run", &c, "-j", "2", "--json"]);
    check(
        "campaign_collect",
        run_json(&d, &["campaign", "collect", &c, "--json"]),
    );
    let table = std::fs::read_to_string(d.join("c.results/results.csv")).unwrap();
    check("campaign_results_csv", Value::String(table));

    let out = d.join("t.csv").display().to_string();
    let (code, _, err) = frogbench(&[
        "export",
        "--format",
        "csv",
        "--out",
        &out,
        "--sections",
        "150,300,450",
        "--wing",
        "--date",
        "2026-01-01",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut names: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("t") && n.ends_with(".csv"))
        .collect();
    names.sort();
    let files: serde_json::Map<String, Value> = names
        .iter()
        .map(|n| {
            let text = std::fs::read_to_string(d.join(n)).unwrap();
            (n.clone(), Value::String(text))
        })
        .collect();
    assert!(!files.is_empty(), "no template written");
    check("export_csv", Value::Object(files));
}
