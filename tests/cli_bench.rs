//! CLI tests of the machine figures of `frogbench bench`: the load and core count beside the
//! timings, in JSON and in text (the timings themselves are not asserted: speed is for
//! benches, not tests).

mod common;
use common::{frogbench, json};

#[test]
fn bench_json_names_the_machine_it_ran_on() {
    let v = json(&["bench", "--json", "--runs", "1", "--models", "wheelset"]);
    let m = &v["machine"];
    let cores = m["cores"].as_u64().unwrap_or(0);
    let expected = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    assert_eq!(cores, expected, "{m}");
    let quiet = m["quiet"].as_bool().expect("quiet is a boolean");
    let loads: Vec<Option<f64>> = ["load_1min", "load_1min_end"]
        .iter()
        .map(|k| {
            assert!(m.get(k).is_some(), "{k} missing: {m}");
            m[k].as_f64()
        })
        .collect();
    if std::path::Path::new("/proc/loadavg").exists() {
        for l in &loads {
            let l = l.expect("a load average where /proc/loadavg exists");
            // A load average is non-negative and, on any machine this runs on, below 10000.
            assert!(l.is_finite() && (0.0..1e4).contains(&l), "{m}");
        }
    }
    let below = loads.iter().all(|l| l.is_some_and(|l| l < 1.5));
    assert_eq!(quiet, below, "{m}");
    // The configuration's figures stay where they were.
    assert!(v["wheelset"]["steps"].as_u64().unwrap() > 1000, "{v}");
    // The contact work: one evaluation per wheel and step (and one at the start), each
    // loaded patch solved once
    // (fresh or rescaled) and its creep forces once (FASTSIM or carried).
    let w = &v["wheelset"]["work"];
    let n = |k: &str| w[k].as_u64().unwrap_or_else(|| panic!("{k} missing: {w}"));
    let steps = v["wheelset"]["steps"].as_u64().unwrap();
    assert_eq!(n("evaluations"), 2 * (steps + 1), "{w}");
    assert_eq!(n("patches"), n("normal_solutions") + n("rescaled"), "{w}");
    assert_eq!(n("patches"), n("fastsim") + n("carried"), "{w}");
    assert!(n("searches") < n("evaluations") && n("samplings") <= n("normal_solutions"));
    // By zone: all but the evaluation at the start, the fine zone's at the fine steps.
    let z = &v["wheelset"]["work_by_zone"];
    let e = |k: &str| {
        z[k]["evaluations"]
            .as_u64()
            .unwrap_or_else(|| panic!("{k}: {z}"))
    };
    assert_eq!(
        e("before") + e("fine") + e("after"),
        n("evaluations") - 2,
        "{z}"
    );
    assert_eq!(
        e("fine"),
        2 * v["wheelset"]["fine_steps"].as_u64().unwrap(),
        "{z}"
    );
}

#[test]
fn bench_text_prints_the_load_and_cores_and_warns_when_busy() {
    let (code, out, err) = frogbench(&["bench", "--runs", "1", "--models", "wheelset"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Machine: load average (1 min)"), "{out}");
    assert!(out.contains(" cores"), "{out}");
    // A load of 1.5 or more at the start must warn (the end load may warn too, so a warning
    // at a quiet start is not an error).
    let warned = out.contains("not from a quiet machine");
    let first: f64 = out
        .split("load average (1 min) ")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .and_then(|w| w.parse().ok())
        .unwrap_or(f64::NAN);
    if first >= 1.5 {
        assert!(warned, "{out}");
    }
    assert!(out.contains("wheelset"), "{out}");
}
