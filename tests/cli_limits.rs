//! The CLI refuses values that ask for unbounded memory or time, or that make no
//! physical sense, with exit 2 and a message naming the flag or the session key (and its line).

mod common;
use common::{bad_input, temp_dir};

/// The default session with `from` replaced by `to`, written to a fresh folder.
fn session_with(tag: &str, from: &str, to: &str) -> String {
    let text = frogbench_study::session::DEFAULT_TOML;
    assert!(text.contains(from), "test setup: {from}");
    let p = temp_dir(tag).join("s.toml");
    std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
    p.display().to_string()
}

#[test]
fn huge_session_values_are_refused_before_any_run() {
    // gauge 1e300 panicked in the contact search of every passage command.
    let s = session_with("gauge", "gauge_mm = 1435.0", "gauge_mm = 1e300");
    for cmd in [
        &["simulate", &s][..],
        &["contact", "sweep", &s],
        &["bench", &s],
    ] {
        bad_input(cmd, &["track.gauge_mm", "1e300", "s.toml:"]);
    }
    bad_input(
        &["optimise", &s, "--problem", "semi-ellipse"],
        &["track.gauge_mm"],
    );
    bad_input(&["pareto", &s], &["track.gauge_mm"]);
    bad_input(&["doe", &s], &["track.gauge_mm"]);
    // 1e300 m or an infinite rate took 5.8 GB before aborting.
    let s = session_with("xend", "x_end_m = 30.0", "x_end_m = 1e300");
    bad_input(&["simulate", &s], &["run.x_end_m", "1e300"]);
    let s = session_with("rate", "output_rate_hz = 5000.0", "output_rate_hz = inf");
    bad_input(&["simulate", &s], &["run.output_rate_hz", "inf"]);
    // 1e6 km/h gave exit 0 with 0 steps.
    let s = session_with("speed", "speed_kmh = 140.0", "speed_kmh = 1e6");
    bad_input(&["simulate", &s], &["run.speed_kmh", "1..=600"]);
    let s = session_with(
        "weights",
        "objective_weights = [0.5, 0.5]",
        "objective_weights = [0.5, 0.5, 0.5]",
    );
    bad_input(&["simulate", &s], &["run.objective_weights", "exactly two"]);
}

#[test]
fn a_passage_over_the_budget_is_refused_with_the_figure() {
    // Within every range, but 1 km at 1 km/h sampled at 1 MHz: 3.6e9 samples.
    let text = frogbench_study::session::DEFAULT_TOML
        .replacen("speed_kmh = 140.0", "speed_kmh = 1.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 1000.0", 1)
        .replacen("output_rate_hz = 5000.0", "output_rate_hz = 1e6", 1)
        .replacen("fine_step_us = 50.0", "fine_step_us = 1.0", 1)
        .replacen("far_step_us = 200.0", "far_step_us = 1.0", 1);
    let p = temp_dir("budget").join("s.toml");
    std::fs::write(&p, text).unwrap();
    bad_input(
        &["simulate", &p.display().to_string()],
        &["output samples", "budget of 1000000", "run.output_rate_hz"],
    );
}

#[test]
fn option_ranges_are_checked() {
    // 15.6 GB and SIGABRT before.
    bad_input(
        &["pareto", "--steps", "1000000000"],
        &["--steps", "2..=101"],
    );
    bad_input(
        &[
            "optimise",
            "--problem",
            "semi-ellipse",
            "--starts",
            "100000000",
        ],
        &["--starts", "1..=100"],
    );
    // a = 100 mm before.
    bad_input(
        &[
            "contact",
            "hertz",
            "--wheel-radius-mm",
            "-460",
            "--wheel-lateral-radius-mm",
            "inf",
            "--rail-lateral-radius-mm",
            "300",
            "--load-kn",
            "100",
        ],
        &["--wheel-radius-mm", "found -460"],
    );
    // "E = 0 Pa, nu = NaN" before.
    let fastsim = |xi: &str, extra: &[&str]| {
        let base = "contact fastsim --a-mm 6 --b-mm 4 --load-kn 100 --eta 0 --phi-per-mm 0";
        let mut v: Vec<String> = base.split(' ').map(String::from).collect();
        v.extend(["--mu", "0.4", "--xi", xi].map(String::from));
        v.extend(extra.iter().map(|a| a.to_string()));
        v
    };
    let a = fastsim("0.001", &["--shear-gpa", "0"]);
    bad_input(
        &a.iter().map(String::as_str).collect::<Vec<_>>(),
        &["--shear-gpa", "found 0"],
    );
    let a = fastsim("1e300", &[]);
    bad_input(
        &a.iter().map(String::as_str).collect::<Vec<_>>(),
        &["--xi", "found 1e300"],
    );
    bad_input(
        &["geometry", "--sweep", "1e300:1e300:1"],
        &["--sweep", "FROM:TO:STEP"],
    );
    bad_input(
        &["contact", "sweep", "--shift", "0:1e6:1e-6"],
        &["--shift", "at most 100000"],
    );
}

#[test]
fn a_kind_that_contradicts_the_file_is_refused() {
    bad_input(
        &[
            "profile",
            "show",
            "profiles/measured/MBench_UIC60_v3.prr",
            "--kind",
            "wheel",
        ],
        &["MBench_UIC60_v3.prr", "read as a wheel", "says rail"],
    );
}

#[test]
fn two_sets_of_the_same_body_are_refused() {
    let d = temp_dir("two-noses");
    let nose = std::fs::canonicalize("profiles/measured/cross_nose.slcs").unwrap();
    let n = nose.display();
    let s = common::measured_session(
        &d,
        &format!("{{ path = '{n}', body = 'nose_rail' }}, {{ path = '{n}', body = 'nose_rail' }}"),
    );
    bad_input(
        &["geometry", &s.display().to_string(), "--at", "0"],
        &[
            "profiles.measured_crossing[1].body",
            "profiles.measured_crossing[0] already",
        ],
    );
}

#[test]
fn missing_data_files_name_their_key() {
    let text = frogbench_study::session::DEFAULT_TOML;
    let vehicle = text.replacen(
        "model = \"wheelset\"\nfile = \"\"",
        "model = \"wheelset\"\nfile = \"nope.toml\"",
        1,
    );
    assert_ne!(vehicle, text, "test setup");
    let p = temp_dir("vehicle-file").join("s.toml");
    std::fs::write(&p, vehicle).unwrap();
    bad_input(
        &["simulate", &p.display().to_string()],
        &["vehicle.file", "nope.toml"],
    );
    let track = text
        .replacen("[track]", "[track]\nfile = \"nope.toml\"", 1)
        .replacen(
            "built-in profiles/tracks/ballasted_54e1.toml.\nfile = \"\"",
            "built-in profiles/tracks/ballasted_54e1.toml.",
            1,
        );
    let p = temp_dir("track-file").join("s.toml");
    std::fs::write(&p, track).unwrap();
    bad_input(
        &["simulate", &p.display().to_string()],
        &["track.file", "nope.toml"],
    );
}

#[test]
fn every_command_flag_has_a_range_named_in_its_own_unit() {
    // `contact at`: 1e300 friction was accepted; -1 kN said `load = -1000 N`.
    let at = |extra: &[&str]| {
        let mut v = vec!["contact", "at", "--x-mm", "300", "--load-kn", "50"];
        v.extend_from_slice(extra);
        v.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let run = |args: Vec<String>, needles: &[&str]| {
        bad_input(
            &args.iter().map(String::as_str).collect::<Vec<_>>(),
            needles,
        )
    };
    run(at(&["--mu", "1e300"]), &["--mu", "0..=1", "found 1e300"]);
    run(at(&["--xi", "nan"]), &["--xi", "-1..=1", "found NaN"]);
    run(
        at(&["--lateral-mm", "60"]),
        &["--lateral-mm", "-50..=50", "found 60"],
    );
    run(
        vec!["contact", "at", "--x-mm", "300", "--load-kn", "-1"]
            .into_iter()
            .map(String::from)
            .collect(),
        &["--load-kn", "(0, 2000]", "found -1"],
    );
    let (_, _, err) = common::frogbench(&["contact", "at", "--x-mm", "300", "--load-kn", "-1"]);
    assert!(!err.contains(" N:") && !err.contains("-1000"), "{err}");
    bad_input(
        &["contact", "at", "--x-mm", "300", "--approach-mm", "5"],
        &["--approach-mm", "(0, 2]", "found 5"],
    );
    bad_input(
        &["contact", "at", "--x-mm", "1e300", "--load-kn", "50"],
        &["--x-mm", "found 1e300"],
    );
    // `contact sweep`: a NaN shift printed an empty table with exit 0.
    bad_input(
        &[
            "contact",
            "sweep",
            "--x-sweep",
            "100:500:100",
            "--fixed-shift-mm",
            "NaN",
        ],
        &["--fixed-shift-mm", "-50..=50", "found NaN"],
    );
    bad_input(
        &["contact", "sweep", "--amplitude-mm", "1e300"],
        &["--amplitude-mm", "found 1e300"],
    );
    bad_input(&["contact", "sweep", "--at", "inf"], &["--at", "found inf"]);
    // `track static`: the load in kN, the position on the rail.
    bad_input(
        &["track", "static", "--load-kn", "1e300"],
        &["--load-kn", "(0, 1000]", "found 1e300"],
    );
    bad_input(
        &["track", "static", "--load-kn", "100", "--x-m", "1e300"],
        &["--x-m", "-1000..=1000", "found 1e300"],
    );
    // `profile show`: 1:1e-300 was accepted.
    bad_input(
        &["profile", "show", "60E1", "--inclination", "1e-300"],
        &["--inclination", "5..=1000", "found 1e-300", "0 = upright"],
    );
    // `geometry --at` and `export --sections` print numbers short.
    bad_input(&["geometry", "--at", "1e300"], &["--at", "found 1e300"]);
    let d = temp_dir("export-sections");
    let out = d.join("a.dxf").display().to_string();
    bad_input(
        &["export", "--out", &out, "--sections", "300,1e300"],
        &["--sections", "found 1e300"],
    );
    // `grind`: positions and offsets before the session is read.
    bad_input(
        &["grind", "--from-mm", "1e300"],
        &["--from-mm", "found 1e300"],
    );
}

#[test]
fn an_export_date_must_be_a_calendar_date() {
    let d = temp_dir("export-date");
    let out = d.join("a.dxf").display().to_string();
    for (date, why) in [
        ("2025-13-45", "month 13"),
        ("2025-02-29", "day 29"),
        ("2024-04-31", "day 31"),
        ("2025-00-10", "month 0"),
        ("0000-01-01", "year 0000"),
        ("2025-1-01", "YYYY-MM-DD"),
    ] {
        bad_input(
            &["export", "--out", &out, "--date", date],
            &["--date", date, why],
        );
    }
    assert!(!d.join("a.dxf").exists());
    let (code, _, err) = common::frogbench(&["export", "--out", &out, "--date", "2024-02-29"]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_variant_is_refused_for_a_problem_that_takes_none() {
    bad_input(
        &["optimise", "--problem", "bspline", "--variant", "zones"],
        &["--variant zones", "--problem elasticity", "bspline"],
    );
    bad_input(
        &[
            "evaluate",
            "--problem",
            "semi-ellipse",
            "--variant",
            "sleepers",
        ],
        &["--variant sleepers", "--problem elasticity"],
    );
}
