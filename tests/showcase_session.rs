//! The README's showcase session, `docs/screenshots/optimised_session.toml` (written by
//! `tools/showcase/regenerate.sh`), stores what `frogbench evaluate` computes today: its
//! problem II history's best objective is the evaluation of the session's design, and that
//! design is the history's best point. A change of the models that moves the objective fails
//! here until the showcase is regenerated.

mod common;
use common::json;
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::report::evaluate_session;
use frogbench_study::problems::ProblemKind;
use frogbench_study::session::Session;
use std::path::{Path, PathBuf};

/// Relative tolerance between the stored and the recomputed objective: the evaluation is
/// deterministic, so only the last bits of a sum in another order may differ.
const REL_TOL: f64 = 1e-9;

fn showcase() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/screenshots/optimised_session.toml")
}

/// The history of the problem II optimisation: (best objective, best point in SI).
fn bspline_history(s: &Session) -> (f64, Vec<f64>) {
    let h = s
        .history
        .iter()
        .find(|h| {
            h.get("kind").and_then(|v| v.as_str()) == Some("optimise")
                && h.get("problem").and_then(|v| v.as_str()) == Some("bspline")
        })
        .expect("a problem II (bspline) optimisation history in the showcase");
    let best = h["best_objective"].as_float().expect("best_objective");
    let x = h["best_x"]
        .as_array()
        .expect("best_x")
        .iter()
        .map(|v| v.as_float().expect("a number in best_x"))
        .collect();
    (best, x)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn the_showcase_stores_the_objective_evaluate_computes() {
    let path = showcase();
    let loaded = Session::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let session = loaded.session;
    let (stored, best_x) = bspline_history(&session);
    let base = path.parent().unwrap_or(Path::new("."));
    // The function `frogbench evaluate --problem bspline` runs, at full precision; its
    // default weights for problem II are 1, 0 (Paper E), as the optimisation's.
    let report = evaluate_session(
        ProblemKind::Bspline,
        ElasticityVariant::HomogeneousPads,
        &session,
        base,
        None,
    )
    .expect("the showcase's design is a point of problem II");
    let e = &report.detailed.evaluation;
    assert!(e.is_feasible(0.0), "{:?}", e.constraints);
    assert!(
        close(e.objective, stored, REL_TOL),
        "evaluate {} against stored {stored}: run tools/showcase/regenerate.sh",
        e.objective
    );
    let point = report.point.expect("a point of problem II");
    for (p, b) in point.iter().zip(&best_x) {
        assert!(
            close(*p, *b, 1e-12),
            "design {point:?} is not the best {best_x:?}"
        );
    }

    // The CLI prints the same objective, rounded to 9 decimals.
    let v = json(&[
        "evaluate",
        path.to_str().unwrap(),
        "--problem",
        "bspline",
        "--json",
    ]);
    let cli = v["objective"].as_f64().expect("an objective");
    assert!(
        (cli - stored).abs() <= 5e-10 + REL_TOL * stored,
        "{cli} vs {stored}"
    );
}
