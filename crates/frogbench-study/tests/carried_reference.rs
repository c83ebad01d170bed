//! Problem III built from carried reference values runs no passage for its reference (counted
//! by the case set), and then evaluates a design exactly as the problem that ran its reference.

use frogbench_optim::Problem;
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::{
    build_carrying, ModelProblem, ProblemError, ProblemKind, RobustBspline,
};
use frogbench_study::session::{Session, DEFAULT_TOML};
use std::path::Path;

/// The default session with a short passage (-3..3 m from TP).
fn short() -> Session {
    let text = DEFAULT_TOML
        .replacen("x_start_m = -15.0", "x_start_m = -3.0", 1)
        .replacen("x_end_m = 30.0", "x_end_m = 3.0", 1);
    assert_ne!(text, DEFAULT_TOML);
    Session::parse(&text, "short.toml").unwrap()
}

#[test]
fn problem_iii_on_carried_values_runs_no_reference_passage_and_evaluates_the_same() {
    let s = short();
    let base = Path::new(".");
    let computed = RobustBspline::new(&s, base, None).unwrap();
    // Problem II's reference (2 wheels x 3 alignments), then the reference under each of the
    // 9 variances (each 6 passages).
    assert_eq!(computed.passage_count().get(), 6 + 9 * 6);
    let (_, values) = ModelProblem::reference_values(&computed).unwrap();
    assert_eq!(values.cases.len(), 6);
    let carried = RobustBspline::with_reference(&s, base, None, Some(values.clone())).unwrap();
    assert_eq!(carried.passage_count().get(), 0, "no reference passage");
    let (_, again) = ModelProblem::reference_values(&carried).unwrap();
    assert_eq!(format!("{again:?}"), format!("{values:?}"));

    let x: Vec<f64> = computed
        .variables()
        .iter()
        .zip(computed.reference_point())
        .map(|(v, r)| r + 0.2 * (v.upper - r))
        .collect();
    let (a, b) = (computed.evaluate(&x), carried.evaluate(&x));
    assert!(a.failed.is_none(), "{a:?}");
    assert_eq!(a.objective.to_bits(), b.objective.to_bits());
    let bits = |v: &[f64]| v.iter().map(|g| g.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.constraints), bits(&b.constraints));
    assert_eq!(
        carried.passage_count().get(),
        9 * 6,
        "the design's passages only"
    );

    // Values that do not fit the problem are refused, naming the field.
    let build = |kind, v: &frogbench_study::problems::passage::ReferenceValues| {
        build_carrying(
            kind,
            ElasticityVariant::HomogeneousPads,
            &s,
            base,
            None,
            Some(v),
        )
        .err()
        .expect("refused")
    };
    let mut short_of_cases = values.clone();
    short_of_cases.cases.pop();
    let no_mean = frogbench_study::problems::passage::ReferenceValues {
        robust_mean: None,
        ..values.clone()
    };
    for (kind, v, field) in [
        (ProblemKind::Robust, &short_of_cases, "reference.cases"),
        (ProblemKind::Robust, &no_mean, "reference.robust_mean"),
        (ProblemKind::Bspline, &values, "reference.robust_mean"),
        (ProblemKind::Elasticity, &no_mean, "no passage reference"),
    ] {
        match build(kind, v) {
            ProblemError::Input(m) => assert!(m.contains(field), "{kind}: {m}"),
            e => panic!("{kind}: not an input error: {e}"),
        }
    }
}
