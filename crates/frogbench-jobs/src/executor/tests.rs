//! The batches' carried reference: an array task that builds the problem from the values the
//! optimising process computed gives the rows of one that runs the reference itself, bit for
//! bit; the values it uses are the carried ones; a changed session or data file fails the
//! task with an error naming the batch file and the field.

use super::*;
use frogbench_study::campaign::{run_shard, CampaignError, Executor, Mode};
use frogbench_study::problems::build;
use frogbench_study::session::{Session, DEFAULT_TOML};
use std::path::Path;

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fb-jobs-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The default session with a short passage (-3..3 m from TP), with the extra `[profiles]`
/// line `wheel` when given, written as `short.toml` in `d`.
fn short_session(d: &Path, wheel: Option<&str>) -> PathBuf {
    let mut s = DEFAULT_TOML
        .replacen("x_start_m = -15.0", "x_start_m = -3.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 3.0", 1);
    if let Some(w) = wheel {
        s = s.replacen("wheel = { library = \"S1002\" }", w, 1);
    }
    assert!(s.contains("x_start_m = -3.0") && wheel.is_none_or(|w| s.contains(w)));
    let p = d.join("short.toml");
    std::fs::write(&p, s).unwrap();
    p
}

fn spec(kind: ProblemKind, session: &Path, dir: &Path) -> BatchSpec {
    BatchSpec {
        kind,
        variant: ElasticityVariant::HomogeneousPads,
        weights: None,
        session: session.to_path_buf(),
        dir: dir.to_path_buf(),
        job: JobOptions::default(),
    }
}

/// Problem `kind` built as `optimise` builds it from the session file `session`.
fn lead(kind: ProblemKind, session: &Path) -> Box<dyn ModelProblem> {
    let s = Session::load(session).unwrap().session;
    let base = session.parent().unwrap();
    build(kind, ElasticityVariant::HomogeneousPads, &s, base, None).unwrap()
}

/// A point a tenth of the way from the reference point to the upper bounds.
fn off_reference(p: &dyn ModelProblem) -> Vec<f64> {
    p.variables()
        .iter()
        .zip(p.reference_point())
        .map(|(v, r)| r + 0.1 * (v.upper - r))
        .collect()
}

/// Writes `text` as `<d>/<name>/batch.toml` and runs the array task of design 1 (shard 1 of 2):
/// its row as JSON (floats written to round-trip exactly).
fn task_row(d: &Path, name: &str, text: &str) -> String {
    let sub = d.join(name);
    std::fs::create_dir_all(&sub).unwrap();
    let file = sub.join("batch.toml");
    std::fs::write(&file, text).unwrap();
    let c = Campaign::load(&file).unwrap();
    let exec = Executor::new(&c).unwrap();
    let stop = AtomicBool::new(false);
    run_shard(&c, &exec, 1, 2, "test", &stop, &|_| {}).unwrap();
    let files = results::scan(&c, false).unwrap();
    let rows: Vec<String> = files
        .iter()
        .flat_map(|f| results::rows(&c, f).unwrap())
        .map(|r| serde_json::to_string(&r.unwrap()).unwrap())
        .collect();
    assert_eq!(rows.len(), 1, "{rows:?}");
    rows.into_iter().next().unwrap()
}

/// The objective of a row written by [`task_row`].
fn objective(row: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(row).unwrap();
    v["objective"].as_f64().unwrap()
}

#[test]
fn a_task_on_the_carried_reference_gives_the_rows_of_one_that_runs_it_and_uses_those_values() {
    for kind in [ProblemKind::SemiEllipse, ProblemKind::Robust] {
        let d = dir(&format!("carried-{kind}"));
        let session = short_session(&d, None);
        let inner = lead(kind, &session);
        let stop = AtomicBool::new(false);
        let sp = SlurmProblem::new(inner.as_ref(), spec(kind, &session, &d), &stop).unwrap();
        let (key, values) = sp
            .carried
            .clone()
            .expect("problems I-III carry their reference");
        let points = [off_reference(inner.as_ref())];
        let carried = batch_text(&sp.spec, 1, sp.carried.as_ref(), &points).unwrap();
        let plain = batch_text(&sp.spec, 1, None, &points).unwrap();
        assert!(carried.contains("[problem.reference]") && !plain.contains("reference"));

        // The batch file holds the values bit for bit, under the key of what they came from.
        let c = Campaign::load(&{
            let f = d.join("read.toml");
            std::fs::write(&f, &carried).unwrap();
            f
        })
        .unwrap();
        let Mode::Problem {
            reference: Some(r), ..
        } = &c.mode
        else {
            panic!("{kind}: no reference read back");
        };
        assert_eq!(r.key, key);
        // (`Debug` writes every f64 in the shortest digits that read back to its bits.)
        assert_eq!(format!("{:?}", r.values), format!("{values:?}"), "{kind}");
        assert_eq!(
            r.values.robust_mean.map(f64::to_bits),
            values.robust_mean.map(f64::to_bits)
        );
        assert_eq!(
            values.cases.len(),
            if kind == ProblemKind::Robust { 6 } else { 1 }
        );

        // The task on the carried values gives the row of the task that runs the reference.
        let computed = task_row(&d, "plain", &plain);
        assert_eq!(task_row(&d, "carried", &carried), computed, "{kind}");

        // And it does normalise by the carried values: halved references (problem I: every
        // KS value; problem III: the mean over the variances) double the objective exactly.
        let mut halved = values.clone();
        match halved.robust_mean.as_mut() {
            Some(m) => *m *= 0.5,
            None => halved.cases.iter_mut().for_each(|i| {
                i.ks_pressure *= 0.5;
                i.ks_t_gamma *= 0.5;
            }),
        }
        let text = batch_text(&sp.spec, 1, Some(&(key, halved)), &points).unwrap();
        let doubled = objective(&task_row(&d, "halved", &text));
        assert_eq!(
            doubled.to_bits(),
            (2.0 * objective(&computed)).to_bits(),
            "{kind}"
        );
    }
}

fn key_error(file: &Path) -> (String, usize, String, String) {
    let c = Campaign::load(file).unwrap();
    match Executor::new(&c)
        .err()
        .expect("a changed input must fail the task")
    {
        CampaignError::Input {
            file,
            line,
            key,
            why,
        } => (file, line, key, why),
        e => panic!("not an input error: {e}"),
    }
}

#[test]
fn a_session_or_data_file_changed_since_the_batch_fails_the_task_naming_the_field() {
    let d = dir("carried-changed");
    std::fs::copy(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../profiles/measured/Car7813_0001r.whl"
        ),
        d.join("w.whl"),
    )
    .unwrap();
    let session = short_session(&d, Some("wheel = { path = \"w.whl\" }"));
    let kind = ProblemKind::SemiEllipse;
    let inner = lead(kind, &session);
    let stop = AtomicBool::new(false);
    let sp = SlurmProblem::new(inner.as_ref(), spec(kind, &session, &d), &stop).unwrap();
    let points = [off_reference(inner.as_ref())];
    let file = d.join("batch.toml");
    std::fs::write(
        &file,
        batch_text(&sp.spec, 1, sp.carried.as_ref(), &points).unwrap(),
    )
    .unwrap();
    let ok = Campaign::load(&file).unwrap();
    assert!(
        Executor::new(&ok).is_ok(),
        "unchanged inputs: the task runs"
    );

    let text = std::fs::read_to_string(&session).unwrap();
    let edits: [(&str, &dyn Fn()); 2] = [
        ("the session", &|| {
            let t = text.replacen("friction = 0.4", "friction = 0.35", 1);
            assert_ne!(t, text);
            std::fs::write(&session, t).unwrap();
        }),
        ("the wheel file", &|| {
            let mut w = std::fs::read_to_string(d.join("w.whl")).unwrap();
            w.push('\n');
            std::fs::write(d.join("w.whl"), w).unwrap();
            std::fs::write(&session, &text).unwrap();
        }),
    ];
    for (what, edit) in edits {
        edit();
        let (f, line, key, why) = key_error(&file);
        assert_eq!(f, file.display().to_string(), "{what}");
        assert_eq!(key, "problem.reference.key", "{what}");
        let written = std::fs::read_to_string(&file).unwrap();
        let want = written
            .lines()
            .position(|l| l.starts_with("key = "))
            .unwrap()
            + 1;
        assert_eq!(line, want, "{what}");
        assert!(
            why.contains("changed since the campaign was written"),
            "{what}: {why}"
        );
    }
    // Nothing ran: no result file.
    assert!(results::scan(&ok, false).unwrap().is_empty());
}
