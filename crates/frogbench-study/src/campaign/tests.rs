//! Campaign files, run ids, shards, checksums, status and the collected statistics (against
//! hand-computed values), and that results do not depend on how runs are grouped.

use super::results::{json_line, shard_file_name, Named, ShardHeader};
use super::runs::{local_shards, shard_range};
use super::*;
use crate::session::DEFAULT_TOML;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fb-campaign-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(d: &Path, name: &str, text: &str) -> PathBuf {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A short passage (-3..3 m from TP) so that a run takes some 50 ms.
fn short_session(d: &Path) {
    let s = DEFAULT_TOML
        .replacen("x_start_m = -15.0", "x_start_m = -3.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 3.0", 1);
    assert_ne!(s, DEFAULT_TOML);
    write(d, "short.toml", &s);
}

fn input_error(e: CampaignError) -> (usize, String, String) {
    match e {
        CampaignError::Input { line, key, why, .. } => (line, key, why),
        e => panic!("not an input error: {e}"),
    }
}

fn load_err(d: &Path, text: &str) -> (usize, String, String) {
    let p = write(d, "bad.toml", text);
    input_error(Campaign::load(&p).unwrap_err())
}

#[test]
fn axes_make_the_run_list_designs_fastest_with_stable_ids() {
    let d = dir("axes");
    std::fs::copy(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../profiles/measured/Car7813_0001r.whl"
        ),
        d.join("w.whl"),
    )
    .unwrap();
    let p = write(
        &d,
        "c.toml",
        "[axes]\ndesigns = [{ problem = \"bspline\", values = [9, 2, 0.5] }]\n\
         wheels = [\"S1002\", \"w.whl\", \"HIT\"]\nalignments = [\"ideal\", \"irr_1\"]\n\
         speeds_kmh = [100, 140]\nfriction = [0.3]\nvehicles = [\"wheelset\", \"bogie\"]\n",
    );
    let c = Campaign::load(&p).unwrap();
    assert_eq!(c.axis_lengths(), [2, 3, 2, 2, 1, 1, 2]);
    assert_eq!(c.run_count(), 48);
    assert_eq!(c.case_count(), 24);
    assert_eq!(c.designs[0].label, "reference");
    assert_eq!(c.designs[1].label, "bspline[9, 2, 0.5]");
    assert_eq!(c.static_loads_kn, vec![89.0]);
    assert_eq!(c.results_dir, d.join("c.results"));
    // index = d + 2 (w + 3 (a + 2 (s + 2 (l + f + v)))).
    let r = c.run(1 + 2 * (2 + 3 * (1 + 2 * (1 + 2))));
    assert_eq!(r.id(), "d1-w2-a1-s1-l0-f0-v1");
    assert_eq!(c.run(0).id(), "d0-w0-a0-s0-l0-f0-v0");
    assert_eq!(c.run(1).id(), "d1-w0-a0-s0-l0-f0-v0");
    assert_eq!(c.run(2).id(), "d0-w1-a0-s0-l0-f0-v0");
    assert_eq!(
        (c.case_of(&c.run(47)), c.reference_of(&c.run(47))),
        (23, 46)
    );
    let i = RunInputs::of(&c, &r);
    assert_eq!(
        (
            i.wheel.as_str(),
            i.alignment.as_str(),
            i.speed_kmh,
            i.vehicle.as_str()
        ),
        ("HIT", "irr_1", 140.0, "bogie")
    );
    assert_eq!(i.design_values, Some(vec![9.0, 2.0, 0.5]));
    // Every id is distinct.
    let mut ids: Vec<String> = (0..48).map(|k| c.run(k).id()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), 48);
}

#[test]
fn shards_are_contiguous_blocks_covering_every_run_once() {
    for n in [0, 1, 7, 64, 1000] {
        for k in [1, 2, 3, 4, 16, 1001] {
            let mut next = 0;
            for i in 0..k {
                let r = shard_range(i, k, n);
                assert_eq!(r.start, next, "n {n} k {k} i {i}");
                next = r.end;
            }
            assert_eq!(next, n);
        }
    }
    assert_eq!(shard_range(1, 4, 10), 2..5);
    assert_eq!(
        (
            local_shards(0, 64),
            local_shards(64, 64),
            local_shards(65, 64)
        ),
        (1, 1, 2)
    );
}

#[test]
fn bad_campaign_files_name_the_line_and_the_key() {
    let d = dir("bad");
    let (line, key, why) = load_err(&d, "[axes]\nwheels = [\"S1002\"]\nspeed = [100]\n");
    assert_eq!((line, key.as_str()), (3, "axes.speed"), "{why}");
    assert!(why.contains("unknown field `speed`"), "{why}");
    let (line, key, why) = load_err(&d, "[axes]\nwheels = []\n");
    assert_eq!((line, key.as_str()), (2, "axes.wheels"));
    assert!(why.contains("non-empty"), "{why}");
    let (line, key, why) = load_err(&d, "[axes]\n\nspeeds_kmh = [100, 0.5]\n");
    assert_eq!((line, key.as_str()), (3, "axes.speeds_kmh[1]"));
    assert!(why.contains("1..=600"), "{why}");
    let (_, key, why) = load_err(&d, "[axes]\nfriction = [1.5]\n");
    assert_eq!(key, "axes.friction[0]", "{why}");
    let (line, key, why) = load_err(
        &d,
        "[axes]\ndesigns = [\n  { problem = \"bspline\", values = [20, 2, 0.5] },\n]\n",
    );
    assert_eq!((line, key.as_str()), (3, "axes.designs[0].values"));
    assert!(why.contains("h = 20") && why.contains("5..=14 mm"), "{why}");
    let (_, key, _) = load_err(&d, "[axes]\nalignments = [\"bumpy\"]\n");
    assert_eq!(key, "axes.alignments[0]");
    let (_, key, _) = load_err(&d, "[axes]\nvehicles = [\"tram\"]\n");
    assert_eq!(key, "axes.vehicles[0]");
    let (line, key, why) = load_err(
        &d,
        "[problem]\nname = \"bspline\"\n[axes]\nwheels = [\"HIT\"]\n",
    );
    assert_eq!((line, key.as_str()), (4, "axes.wheels"));
    assert!(why.contains("only the designs axis"), "{why}");
    let (_, key, _) = load_err(&d, "[problem]\nname = \"grind-fit\"\n");
    assert_eq!(key, "problem.name");
    let (_, key, _) = load_err(&d, "base_session = \"missing.toml\"\n");
    assert_eq!(key, "base_session");
}

#[test]
fn a_wheel_folder_with_unreadable_files_lists_them_all() {
    let d = dir("folder");
    let w = d.join("wheels");
    std::fs::create_dir_all(&w).unwrap();
    std::fs::copy(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../profiles/measured/Car7813_0001r.whl"
        ),
        w.join("a.whl"),
    )
    .unwrap();
    write(&w, "b.whl", "not a profile\n");
    write(&w, "c.whl", "1 2\n");
    let (line, key, why) = load_err(&d, "[axes]\nwheels = [{ folder = \"wheels\" }]\n");
    assert_eq!((line, key.as_str()), (2, "axes.wheels[0].folder"));
    assert!(
        why.contains("2 unreadable") && why.contains("b.whl") && why.contains("c.whl"),
        "{why}"
    );
    assert!(!why.contains("a.whl"), "{why}");
    std::fs::remove_file(w.join("b.whl")).unwrap();
    std::fs::remove_file(w.join("c.whl")).unwrap();
    let c = Campaign::load(&write(
        &d,
        "ok.toml",
        "[axes]\nwheels = [{ folder = \"wheels\" }]\n",
    ))
    .unwrap();
    assert_eq!(c.wheels.len(), 1);
    assert_eq!(c.wheels[0].label, "wheels/a.whl");
}

#[test]
fn the_checksum_covers_the_campaign_and_every_file_it_names() {
    let d = dir("sum");
    let w = d.join("w.whl");
    let whl = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../profiles/measured/Car7813_0001r.whl"
    ))
    .unwrap();
    std::fs::write(&w, &whl).unwrap();
    short_session(&d);
    let p = write(
        &d,
        "c.toml",
        "base_session = \"short.toml\"\n[axes]\nwheels = [\"w.whl\"]\n",
    );
    let a = Campaign::load(&p).unwrap().checksum;
    assert_eq!(Campaign::load(&p).unwrap().checksum, a);
    assert!(a.starts_with("fnv1a64:"));
    // A changed wheel file, base session or campaign file changes it.
    std::fs::write(&w, whl.replacen('1', "2", 1)).unwrap();
    let b = Campaign::load(&p).unwrap().checksum;
    assert_ne!(a, b);
    let s = std::fs::read_to_string(d.join("short.toml")).unwrap();
    std::fs::write(d.join("short.toml"), s + "\n").unwrap();
    let c = Campaign::load(&p).unwrap().checksum;
    assert_ne!(b, c);
    write(
        &d,
        "c.toml",
        "base_session = \"short.toml\"\n[axes]\nwheels = [\"w.whl\"]\n\n",
    );
    assert_ne!(Campaign::load(&p).unwrap().checksum, c);
}

#[test]
fn the_checksum_covers_the_data_files_the_base_session_names() {
    let d = dir("sum-data");
    let track = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../profiles/tracks/ballasted_54e1.toml"
    ))
    .unwrap();
    std::fs::write(d.join("track.toml"), &track).unwrap();
    let s = crate::session::DEFAULT_TOML
        .replacen("x_start_m = -15.0", "x_start_m = -3.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 3.0", 1)
        .replacen("[track]\n", "[track]\nfile = \"track.toml\"\n", 1);
    let s = s.replacen("\nfile = \"\"\n# Moving-track", "\n# Moving-track", 1);
    std::fs::write(d.join("short.toml"), s).unwrap();
    let p = write(&d, "c.toml", "base_session = \"short.toml\"\n");
    let a = Campaign::load(&p).unwrap().checksum;
    // The track data file changes, the session does not: the checksum must.
    std::fs::write(d.join("track.toml"), track + "\n# edited\n").unwrap();
    assert_ne!(Campaign::load(&p).unwrap().checksum, a);
}

/// A passage campaign of 2 designs x 2 wheels x 2 alignments whose rows are written by hand.
fn fabricated(d: &Path) -> Campaign {
    short_session(d);
    let p = write(
        d,
        "f.toml",
        "base_session = \"short.toml\"\n[axes]\n\
         designs = [{ problem = \"bspline\", values = [9, 2, 0.5], label = \"b\" }]\n\
         wheels = [\"S1002\", \"HIT\"]\nalignments = [\"ideal\", \"irr_1\"]\n",
    );
    Campaign::load(&p).unwrap()
}

fn row(c: &Campaign, index: usize, outcome: Outcome, objective: f64, g: f64) -> Row {
    let run = c.run(index);
    let mut r = Row::failure(&run, RunInputs::of(c, &run), outcome, "why".into());
    if outcome != Outcome::Error {
        r.reason = None;
        r.objective = Some(objective);
        r.constraints = vec![Named::new("g1", g)];
        r.values = vec![
            Named::new("ks_pressure_pa", 1e9 * objective),
            Named::new("s_wheel_min_m", -0.01 * objective),
        ];
    }
    r
}

fn shard_file(c: &Campaign, shard: usize, of: usize, rows: &[Row], checksum: &str) {
    let h = ShardHeader {
        frogbench: "test".into(),
        campaign: c.name.clone(),
        checksum: checksum.into(),
        shard,
        of,
        runs: shard_range(shard, of, c.run_count())
            .map(|i| c.run(i).id())
            .collect(),
    };
    let mut text = json_line(&h);
    for r in rows {
        text.push_str(&json_line(r));
    }
    std::fs::create_dir_all(&c.results_dir).unwrap();
    std::fs::write(c.results_dir.join(shard_file_name(shard, of)), text).unwrap();
}

#[test]
fn status_and_collect_from_hand_written_shards() {
    let d = dir("collect");
    let c = fabricated(&d);
    assert_eq!(c.run_count(), 8);
    // Design 1's objectives over the 4 cases: 1.1, 0.9, 1.3, 1.0; the reference's all 1.
    let f1 = [1.1, 0.9, 1.3, 1.0];
    let rows: Vec<Row> = (0..8)
        .map(|i| {
            let f = if i % 2 == 0 { 1.0 } else { f1[i / 2] };
            row(&c, i, Outcome::Ok, f, 0.5 + 0.1 * (i % 2) as f64)
        })
        .collect();
    let sum = c.checksum.clone();
    shard_file(&c, 0, 2, &rows[..4], &sum);
    let s = status(&c).unwrap();
    assert_eq!((s.ok, s.failed, s.error, s.missing), (4, 0, 0, 4));
    assert_eq!(s.missing_runs[0], "d0-w0-a1-s0-l0-f0-v0");
    assert_eq!(s.missing_shards, vec![(2, vec![1])]);
    // Run 7 is an error in shard 1 of 2 and ok in an older file of another shard count: the
    // ok row counts, once.
    let mut second = rows[4..].to_vec();
    second[3] = row(&c, 7, Outcome::Error, 0.0, 0.0);
    shard_file(&c, 1, 2, &second, &sum);
    assert_eq!(status(&c).unwrap().error, 1);
    shard_file(&c, 0, 1, &rows[7..], &sum);
    let s = status(&c).unwrap();
    assert_eq!((s.ok, s.error, s.missing, s.files.len()), (8, 0, 0, 3));
    let r = collect(&c).unwrap();
    assert_eq!((r.rows, r.missing), (8, 0));
    let b = &r.designs[1];
    let sp = b.objective.spread.unwrap();
    let mean = 1.075;
    let sd = (0.0875f64 / 3.0).sqrt(); // squares of 0.025, -0.175, 0.225, -0.075
    assert!((sp.mean - mean).abs() < 1e-12, "{sp:?}");
    assert!((sp.std_dev - sd).abs() < 1e-12, "{sp:?}");
    assert!((sp.rsd - sd / mean).abs() < 1e-12);
    assert_eq!(b.objective.range, Some((0.9, 1.3)));
    assert_eq!(b.objective.worst, Some(1.3));
    assert_eq!(b.constraints, vec![("g1".to_string(), 0.6)]);
    // The smallest S on the wheel is its worst case.
    let s_min = b.values.iter().find(|v| v.name == "s_wheel_min_m").unwrap();
    assert_eq!(s_min.worst, Some(-0.01 * 1.3));
    let rob = b.robust.as_ref().unwrap();
    assert!((rob.objective - mean).abs() < 1e-12 && !rob.infeasible);
    assert!((rob.g_rsd - sd / mean / 0.05).abs() < 1e-9);
    assert_eq!(r.designs[0].objective.spread.unwrap().std_dev, 0.0);
    let csv = std::fs::read_to_string(c.results_dir.join("results.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 9);
    assert!(lines[0].starts_with("run,index,design,"), "{}", lines[0]);
    assert!(
        lines[8].starts_with("d1-w1-a1-s0-l0-f0-v0,7,b,9 2 0.5,HIT,irr_1,"),
        "{}",
        lines[8]
    );
    assert!(lines[8].contains(",ok,,1,0.6,"), "{}", lines[8]);
    let jsonl = std::fs::read_to_string(c.results_dir.join("results.jsonl")).unwrap();
    assert_eq!(jsonl.lines().count(), 8);
    let svg = std::fs::read_to_string(c.results_dir.join("spread.svg")).unwrap();
    crate::plot::well_formed(&svg).unwrap();
    let summary = std::fs::read_to_string(c.results_dir.join("summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 3);
    // A failed run is no ok run: no robust objective for its design.
    shard_file(&c, 0, 1, &[row(&c, 7, Outcome::Failed, 5.0, 2.0)], &sum);
    let r = collect(&c).unwrap();
    assert_eq!((r.designs[1].ok, r.designs[1].failed), (3, 1));
    assert!(r.designs[1].robust.is_none());
}

#[test]
fn result_files_of_another_checksum_or_campaign_are_refused() {
    let d = dir("mix");
    let c = fabricated(&d);
    shard_file(&c, 0, 2, &[], "fnv1a64:0000000000000000");
    let e = status(&c).unwrap_err();
    assert!(matches!(e, CampaignError::Results { .. }));
    let text = e.to_string();
    assert!(
        text.contains("shard-0-of-2.jsonl") && text.contains("checksum"),
        "{text}"
    );
    let mut other = c.clone();
    other.name = "other.toml".into();
    shard_file(&other, 1, 2, &[], &c.checksum);
    scan(&c, true).unwrap();
    assert!(
        scan(&c, false).unwrap().is_empty(),
        "overwrite removes both"
    );
    shard_file(&other, 1, 2, &[], &c.checksum);
    let text = status(&c).unwrap_err().to_string();
    assert!(
        text.contains("other.toml") && text.contains("shard-1-of-2.jsonl"),
        "{text}"
    );
}

#[test]
fn a_shard_count_beyond_the_runs_is_refused_not_allocated() {
    let d = dir("huge-of");
    let c = fabricated(&d);
    // A file named and headed shard 0 of usize::MAX (the status used to size its shard table
    // by it: an abort).
    shard_file(&c, 0, usize::MAX, &[], &c.checksum);
    let text = status(&c).unwrap_err().to_string();
    assert!(text.contains("shards for a campaign of 8 runs"), "{text}");
}

#[test]
fn passages_do_not_depend_on_the_shards_and_skip_what_is_done() {
    let d = dir("shards");
    let c = fabricated(&d);
    let stop = AtomicBool::new(false);
    let exec = Executor::new(&c).unwrap();
    let all: Vec<Row> = (0..8).map(|i| exec.run_one(&c.run(i)).row).collect();
    assert!(all.iter().all(|r| r.outcome == Outcome::Ok), "{all:?}");
    assert_eq!(all[0].objective, Some(1.0));
    assert!(all[1].objective.unwrap() != 1.0);
    // Shards 1 and 2 of 3, each in its own executor (its own reference cache).
    for k in [1, 2] {
        let e = Executor::new(&c).unwrap();
        let o = run_shard(&c, &e, k, 3, "t", &stop, &|_| {}).unwrap();
        assert_eq!(o.ran, shard_range(k, 3, 8).len());
    }
    let e = Executor::new(&c).unwrap();
    let o = run_shard(&c, &e, 0, 1, "t", &stop, &|_| {}).unwrap();
    let first = shard_range(0, 3, 8).len();
    assert_eq!(
        (o.ran, o.skipped),
        (first, 8 - first),
        "only shard 0 of 3's runs were missing"
    );
    let r = collect(&c).unwrap();
    assert_eq!(r.rows, 8);
    let jsonl = std::fs::read_to_string(c.results_dir.join("results.jsonl")).unwrap();
    let back: Vec<Row> = jsonl
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(back, all, "bitwise the same rows, whatever the grouping");
    // Nothing is missing: a further run runs nothing and writes nothing.
    let o = run_shard(&c, &e, 0, 1, "t", &stop, &|_| {}).unwrap();
    assert_eq!((o.ran, o.written), (0, None));
    assert!(run_shard(&c, &e, 1, 1, "t", &stop, &|_| {}).is_err());
}

#[test]
fn problem_mode_rows_are_the_problems_evaluations() {
    let d = dir("problem");
    short_session(&d);
    let p = write(
        &d,
        "p.toml",
        "base_session = \"short.toml\"\n[problem]\nname = \"semi-ellipse\"\n\
         [axes]\ndesigns = [{ values = [6, 7, 10, 8] }]\n",
    );
    let c = Campaign::load(&p).unwrap();
    assert_eq!(c.run_count(), 2);
    let exec = Executor::new(&c).unwrap();
    let row = exec.run_one(&c.run(1)).row;
    let problem = crate::problems::build(
        crate::problems::ProblemKind::SemiEllipse,
        crate::problems::elasticity::ElasticityVariant::HomogeneousPads,
        &c.session,
        &c.session_dir,
        None,
    )
    .unwrap();
    let names = problem.constraint_names();
    let e =
        crate::optim::evaluate_checked(problem.as_ref(), &[6e-3, 7e-3, 10e-3, 8e-3], names.len());
    assert_eq!(row.objective, Named::finite(e.objective), "{row:?}");
    let g: Vec<Option<f64>> = row.constraints.iter().map(|c| c.value).collect();
    let want: Vec<Option<f64>> = e.constraints.iter().map(|&v| Named::finite(v)).collect();
    assert_eq!(g, want);
    assert_eq!(row.constraints[0].name, names[0]);
    assert_eq!(row.evaluation(), e, "read back as the same evaluation");
    let reference = exec.run_one(&c.run(0)).row;
    assert_eq!(reference.objective, Some(1.0));
}

#[test]
fn series_are_written_per_run_and_outputs_select_the_row_fields() {
    let d = dir("series");
    short_session(&d);
    let p = write(
        &d,
        "s.toml",
        "base_session = \"short.toml\"\n[axes]\nalignments = [\"ideal\", \"irr_1\"]\n\
         [outputs]\nindices = false\nseries = true\n",
    );
    let c = Campaign::load(&p).unwrap();
    assert_eq!(c.run_count(), 2);
    let exec = Executor::new(&c).unwrap();
    let o = run_shard(&c, &exec, 0, 1, "t", &AtomicBool::new(false), &|_| {}).unwrap();
    assert_eq!(o.ran, 2);
    for i in 0..2 {
        let id = c.run(i).id();
        let csv = std::fs::read_to_string(c.results_dir.join(format!("series/{id}.csv"))).unwrap();
        assert!(csv.lines().count() > 10, "{id}");
    }
    let rows: Vec<Row> = std::fs::read_to_string(c.results_dir.join("shard-0-of-1.jsonl"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let names: Vec<&str> = rows[1].values.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["pressure_ratio", "t_gamma_ratio"], "no indices");
    assert_eq!(rows[1].objective, Some(1.0), "the reference against itself");
    assert_eq!(rows[1].inputs.alignment, "irr_1");
}

#[test]
fn runs_grouped_by_design_give_the_rows_of_runs_prepared_one_by_one() {
    // Three designs x two wheels x two speeds x two friction values: `run_all` prepares each
    // design's crossing once for its eight runs; `run_one` prepares every run from scratch.
    let d = dir("grouped");
    short_session(&d);
    let p = write(
        &d,
        "g.toml",
        "base_session = \"short.toml\"\n[axes]\n\
         designs = [{ problem = \"bspline\", values = [9, 2, 0.5] },\n\
                    { problem = \"bspline\", values = [10, 2, 0.3333333333333333] }]\n\
         wheels = [\"S1002\", \"HIT\"]\nspeeds_kmh = [100, 140]\nfriction = [0.3, 0.5]\n",
    );
    let c = Campaign::load(&p).unwrap();
    let n = c.run_count();
    assert_eq!(n, 24);
    let runs: Vec<Run> = (0..n).map(|i| c.run(i)).collect();
    let stop = AtomicBool::new(false);
    let grouped: Vec<String> = Executor::new(&c)
        .unwrap()
        .run_all(&runs, &stop, &|_| {})
        .into_iter()
        .map(|o| json_line(&o.expect("every run ran").row))
        .collect();
    let one = Executor::new(&c).unwrap();
    let single: Vec<String> = runs
        .iter()
        .map(|r| json_line(&one.run_one(r).row))
        .collect();
    assert!(
        grouped.iter().all(|r| r.contains("\"outcome\":\"ok\"")),
        "{grouped:?}"
    );
    assert_eq!(grouped, single, "bitwise the same rows");
    // The designs' rows differ (the grouping did not hand one design's crossing to another).
    assert_ne!(grouped[1], grouped[2]);
}

#[test]
fn a_passage_on_another_designs_crossing_is_prepared_afresh() {
    use crate::problems::passage::{run_passage, SharedCrossing, WheelCase};
    let d = dir("afresh");
    short_session(&d);
    let s = crate::session::Session::load(&d.join("short.toml"))
        .unwrap()
        .session;
    let wheel = WheelCase::s1002().unwrap().profile;
    let vehicle = crate::run::inputs::vehicle_data(&s, &d).unwrap();
    let mut other = s.crossing.clone();
    other.flangeway_mm += 1.0;
    let shared = SharedCrossing::new(&s, &d, &other).unwrap();
    let w = s.run.objective_weights;
    let (a, pa) = run_passage(Some(&shared), &s, &d, &wheel, &vehicle, None, w).unwrap();
    let (b, pb) = run_passage(None, &s, &d, &wheel, &vehicle, None, w).unwrap();
    assert_eq!(pa.series.x, pb.series.x);
    assert_eq!(
        pa.series.channels[0].normal_force,
        pb.series.channels[0].normal_force
    );
    assert_eq!(
        a.indices.ks_pressure.to_bits(),
        b.indices.ks_pressure.to_bits()
    );
    // On its own design's crossing the passage is the same too, and differs from the other's.
    let own = SharedCrossing::new(&s, &d, &s.crossing).unwrap();
    let (c, _) = run_passage(Some(&own), &s, &d, &wheel, &vehicle, None, w).unwrap();
    assert_eq!(
        c.indices.ks_pressure.to_bits(),
        b.indices.ks_pressure.to_bits()
    );
    let mut t = s.clone();
    t.crossing = other;
    let (e, _) = run_passage(Some(&shared), &t, &d, &wheel, &vehicle, None, w).unwrap();
    assert_ne!(
        e.indices.ks_pressure.to_bits(),
        b.indices.ks_pressure.to_bits()
    );
}

#[test]
fn the_streamed_checksum_is_that_of_every_name_and_file_in_one_buffer() {
    // The checksum is FNV-1a over the campaign's text, then for every file it names that
    // file's name, a zero byte, its bytes and a zero byte, in reading order: computed here
    // over one buffer, as it was before it was streamed, and compared with the loader's.
    let d = dir("sum-stream");
    let whl = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../profiles/measured/Car7813_0001r.whl"
    ))
    .unwrap();
    std::fs::write(d.join("w.whl"), &whl).unwrap();
    short_session(&d);
    let text = "base_session = \"short.toml\"\n[axes]\nwheels = [\"w.whl\"]\n";
    let p = write(&d, "c.toml", text);
    let mut buffer = text.as_bytes().to_vec();
    for (name, bytes) in [
        ("short.toml", std::fs::read(d.join("short.toml")).unwrap()),
        ("w.whl", whl),
    ] {
        buffer.extend_from_slice(name.as_bytes());
        buffer.push(0);
        buffer.extend_from_slice(&bytes);
        buffer.push(0);
    }
    assert_eq!(
        Campaign::load(&p).unwrap().checksum,
        crate::fsutil::checksum(&buffer)
    );
}

/// Every float of `v` (a serialised value, read in memory: no text in between) as its bits, in
/// order; `None` where an option is absent.
fn float_bits<T: serde::Serialize>(v: &T) -> Vec<Option<u64>> {
    fn walk(v: &toml::Value, out: &mut Vec<Option<u64>>) {
        match v {
            toml::Value::Float(f) => out.push(Some(f.to_bits())),
            toml::Value::Integer(i) => out.push(Some(i.cast_unsigned())),
            toml::Value::Boolean(b) => out.push(Some(u64::from(*b))),
            toml::Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
            toml::Value::Table(t) => t.iter().for_each(|(k, x)| {
                out.push(Some(k.len() as u64));
                walk(x, out)
            }),
            _ => out.push(None),
        }
    }
    let mut out = Vec::new();
    walk(&toml::Value::try_from(v).unwrap(), &mut out);
    out
}

/// Reference indices whose floats are hard to write: a subnormal, -0, the largest finite
/// value, NaN where a passage leaves one (no maximum found), shortest-digit and full-digit
/// fractions, and pseudo-random bit patterns.
fn awkward_indices(seed: u64) -> crate::damage::Indices {
    let mut x = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        // A finite value of any exponent.
        let f = f64::from_bits(x & !(0x7ff << 52) | ((x % 2046 + 1) << 52));
        if f.is_finite() {
            f
        } else {
            1.0 / 3.0
        }
    };
    crate::damage::Indices {
        static_wheel_load: 89_000.0,
        max_normal_force: (next(), next()),
        max_pressure: (f64::MIN_POSITIVE / 3.0, f64::NAN),
        max_t_gamma: (-0.0, f64::MAX),
        impact: seed.is_multiple_of(2).then(|| (next(), 0.1 + 0.2)),
        transition_start: Some(next()),
        transition_end: None,
        ks_pressure: next(),
        ks_t_gamma: 1.0 / 3.0,
        ks_normal_force: next(),
        s_wheel_min: -next(),
        danger_zone_contact: seed.is_multiple_of(3),
        max_check_force: 0.0,
        derailment: None,
    }
}

#[test]
fn carried_reference_values_read_back_bit_for_bit() {
    use crate::problems::elasticity::ElasticityVariant;
    use crate::problems::passage::ReferenceValues;
    use crate::problems::ProblemKind;
    use crate::run::resolved::InputKey;
    let d = dir("carried");
    short_session(&d);
    let values = ReferenceValues {
        robust_mean: Some(0.1 + 0.7),
        cases: (0..6).map(awkward_indices).collect(),
    };
    let key = InputKey(0xfedc_ba98_7654_3210);
    let table = problem_table(
        ProblemKind::Robust,
        ElasticityVariant::HomogeneousPads,
        Some([0.25, 1.0 / 3.0]),
        Some((key, &values)),
    )
    .unwrap();
    let text = format!(
        "base_session = \"short.toml\"\n{table}[axes]\ndesigns = [{{ values = [10, 2.5, 0.5] }}]\n"
    );
    let c = Campaign::load(&write(&d, "c.toml", &text)).unwrap();
    let Mode::Problem {
        kind,
        weights,
        reference: Some(r),
        ..
    } = &c.mode
    else {
        panic!("no carried reference: {:?}", c.mode);
    };
    assert_eq!(
        (*kind, *weights),
        (ProblemKind::Robust, Some([0.25, 1.0 / 3.0]))
    );
    assert_eq!(r.key, key);
    assert_eq!(float_bits(&r.values), float_bits(&values), "{text}");
    assert!(r.values.cases[0].max_pressure.1.is_nan());
    assert_eq!(r.line, key_line_of(&text, "key = "), "{text}");
    // Without the section, a campaign carries nothing (the files written before it).
    let plain = problem_table(
        ProblemKind::Robust,
        ElasticityVariant::HomogeneousPads,
        None,
        None,
    )
    .unwrap();
    assert_eq!(plain, "[problem]\nname = \"robust\"\n");
}

fn key_line_of(text: &str, start: &str) -> usize {
    text.lines().position(|l| l.starts_with(start)).unwrap() + 1
}

#[test]
fn a_carried_reference_of_the_wrong_shape_names_its_field() {
    let d = dir("carried-bad");
    let head = "[problem]\nname = \"bspline\"\n[problem.reference]\n";
    let (line, key, why) = load_err(&d, &format!("{head}key = \"12\"\ncases = []\n"));
    assert_eq!((line, key.as_str()), (4, "problem.reference.key"), "{why}");
    assert!(why.contains("16 hex digits"), "{why}");
    let (_, key, why) = load_err(
        &d,
        &format!(
            "{head}key = \"0123456789abcdef\"\n[[problem.reference.cases]]\nks_pressure = 1.0\n"
        ),
    );
    assert!(key.starts_with("problem.reference.cases"), "{key}: {why}");
    let (_, key, why) = load_err(
        &d,
        "[problem]\nname = \"elasticity\"\n[problem.reference]\nkey = \"0123456789abcdef\"\ncases = []\n",
    );
    assert_eq!(key, "problem.reference", "{why}");
    assert!(why.contains("no passage reference"), "{why}");
}
