//! Tests of problems I-III on a coarse, fast configuration of the default session (passage
//! from 3 m before to 3 m after TP instead of -15..30 m: the crossing zone -1..1.5 m of the
//! damage indices is unchanged, the run-in is shorter).

use super::robust::variance_set;
use super::*;
use crate::optim::{multi_start, Mam, MamSettings, ScenarioProblem};
use std::path::Path;

fn fast_session() -> Session {
    let mut s = Session::default_session();
    s.run.x_start_m = -3.0;
    s.run.x_end_m = 3.0;
    s
}

#[test]
fn problem_i_reference_is_one_and_the_optimum_improves_it_reproducibly() {
    let s = fast_session();
    let p = SemiEllipseProblem::new(&s, Path::new("."), Some([0.5, 0.5])).unwrap();
    // The default session is a B-spline design: "auto" picks the semi-ellipse reference of
    // Paper C, x_ref = [4, 4, 9, 9] mm.
    let x0 = p.reference_point();
    assert_eq!(x0, vec![4e-3, 4e-3, 9e-3, 9e-3]); // mm / 1e3, exact
    let e0 = p.evaluate(&x0);
    assert!(e0.failed.is_none(), "{e0:?}");
    // Normalised by the reference computed by the same model: exactly 1 at the reference.
    assert!((e0.objective - 1.0).abs() < 1e-12, "{}", e0.objective);
    assert!(e0.is_feasible(1e-9), "reference infeasible: {e0:?}");
    let mam = Mam::new(MamSettings {
        max_evaluations: 16,
        ..MamSettings::default()
    });
    let run = || multi_start(&mam, &p, Some(&x0), 2, 11).unwrap();
    let a = run();
    let best = a.best_run();
    assert!(best.feasible, "{:?}", best.best);
    // Measured 0.9972 with this budget (16 evaluations, 2 starts) on the thesis'
    // construction: the reference of Paper C is close to a local optimum of problem I's
    // weights [0.5, 0.5] within a few evaluations (docs/thesis.md has the optimum).
    assert!(
        best.best.objective < 0.999,
        "no improvement of 0.1 %: {}",
        best.best.objective
    );
    // Reproducible from the seed: the same points and values (wall times aside).
    let b = run();
    let strip = |r: &crate::optim::MultiStartResult| -> Vec<Vec<crate::optim::PointRecord>> {
        r.runs
            .iter()
            .map(|o| o.history.points().cloned().collect())
            .collect()
    };
    assert_eq!(a.starts, b.starts);
    assert_eq!(strip(&a), strip(&b));
    // apply() writes the design back.
    let saved = p.apply(&s, &best.best_x).unwrap();
    match saved.crossing.nose {
        crate::design::NoseSection::SemiEllipse { a1_mm, b2_mm, .. } => {
            assert!((a1_mm - best.best_x[0] * 1e3).abs() < 1e-12);
            assert!((b2_mm - best.best_x[3] * 1e3).abs() < 1e-12);
        }
        other => panic!("not a semi-ellipse: {other:?}"),
    }
}

#[test]
fn problem_ii_reference_and_bad_points() {
    let s = fast_session();
    let p = BsplineProblem::new(&s, Path::new("."), None).unwrap();
    let x0 = p.reference_point();
    assert_eq!(x0, vec![9e-3, 2e-3, 1.0 / 3.0]);
    let e = p.evaluate(&x0);
    assert!((e.objective - 1.0).abs() < 1e-12, "{e:?}");
    assert_eq!(e.constraints.len(), 3);
    assert!(e.constraints[0] <= 1.0, "g_geo {e:?}");
    // One wheel on one alignment: the objective is that passage's pressure ratio, 1 here.
    let sc = crate::optim::Scenario {
        labels: vec![
            ("wheel".into(), "HIT".into()),
            ("alignment".into(), "irr_1".into()),
        ],
    };
    let one = p.evaluate_scenario(&x0, &sc);
    assert!((one.objective - 1.0).abs() < 1e-12, "{one:?}");
    assert!(one.constraints[1] <= e.constraints[1] + 1e-12);
    // A point of the wrong length and an unknown scenario come back as failures.
    assert!(p.evaluate(&[9e-3]).is_failed());
    let none = crate::optim::Scenario {
        labels: vec![("wheel".into(), "none".into())],
    };
    assert!(p.evaluate_scenario(&x0, &none).is_failed());
}

#[test]
fn problem_iii_mean_and_rsd_equal_a_direct_computation() {
    let s = fast_session();
    let inner = BsplineProblem::new(&s, Path::new("."), None).unwrap();
    let direct_inner = inner.clone();
    let tol = 0.5e-3;
    let p = RobustBspline::with_set(inner, &variance_set(tol)).unwrap();
    let x = vec![9.6e-3, 1.7e-3, 0.4];
    let d = p.evaluate_detail(&x);
    assert_eq!(d.variances.len(), 9);
    // Direct: the nine designs (h slowest) evaluated one by one as problem II.
    let levels = [-tol, 0.0, tol];
    let mut f = Vec::new();
    for dh in levels {
        for dt in levels {
            f.push(
                direct_inner
                    .evaluate(&[x[0] + dh, x[1] + dt, x[2]])
                    .objective,
            );
        }
    }
    let n = f.len() as f64;
    let mean = f.iter().sum::<f64>() / n;
    let sd = (f.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    // The passages are deterministic: equal to round-off of the summation order.
    assert!((d.mean - mean).abs() < 1e-12, "{} {}", d.mean, mean);
    assert!((d.rsd - sd / mean).abs() < 1e-12, "{} {}", d.rsd, sd / mean);
    let mut f_ref = 0.0;
    let r = direct_inner.reference_point();
    for dh in levels {
        for dt in levels {
            f_ref += direct_inner
                .evaluate(&[r[0] + dh, r[1] + dt, r[2]])
                .objective
                / n;
        }
    }
    assert!((p.robust().reference_mean() - f_ref).abs() < 1e-12);
    let e = p.evaluate(&x);
    assert!((e.objective - mean / f_ref).abs() < 1e-12);
    assert_eq!(p.constraint_names(), vec!["g_geo", "g_iml", "g_drm", "rsd"]);
    if !d.infeasible_nominal {
        assert!((e.constraints[3] - d.rsd / 0.05).abs() < 1e-12);
    }
}

#[test]
fn the_session_point_is_the_sessions_own_design_not_the_reference() {
    use crate::design::NoseSection;
    let mut s = fast_session();
    if let NoseSection::BSpline { h_mm, t_mm, .. } = &mut s.crossing.nose {
        (*h_mm, *t_mm) = (8.5, 1.5);
    }
    let nose = nose::NoseDesign::from_session(&s, nose::NoseFamily::BSpline).unwrap();
    assert_eq!(nose.reference_point()[..2], [9e-3, 2e-3]);
    let x = nose.session_point(&s).unwrap();
    assert!(
        (x[0] - 8.5e-3).abs() < 1e-15 && (x[1] - 1.5e-3).abs() < 1e-15,
        "{x:?}"
    );
    // Of another family there is no such point; problem IV starts from the unedited case.
    let other = nose::NoseDesign::from_session(&s, nose::NoseFamily::SemiEllipse).unwrap();
    assert_eq!(other.session_point(&s), None);
    assert!(has_session_point(ProblemKind::Bspline, &s));
    assert!(!has_session_point(ProblemKind::SemiEllipse, &s));
    assert!(!has_session_point(ProblemKind::Elasticity, &s));
    let base = Path::new(".");
    let variant = elasticity::ElasticityVariant::HomogeneousPads;
    let mut req = OptimiseRequest::new(ProblemKind::Bspline, variant, s.clone(), base);
    assert!(
        !req.starts_from_design(),
        "the default start is the reference"
    );
    req.start_from = StartFrom::Design;
    assert!(req.starts_from_design());
}

/// `evaluate_session` is the optimiser's own evaluation of the session's point (bitwise), and
/// the robust problem's details are its variances and statistics (Paper E 6).
#[test]
fn scoring_a_session_is_the_optimisers_evaluation_of_its_point() {
    use super::report::evaluate_session;
    use super::{build, ProblemKind};
    let mut s = fast_session();
    if let crate::design::NoseSection::BSpline { h_mm, .. } = &mut s.crossing.nose {
        *h_mm = 10.0;
    }
    let base = std::path::Path::new(".");
    let variant = super::elasticity::ElasticityVariant::HomogeneousPads;
    let r = evaluate_session(ProblemKind::Robust, variant, &s, base, None).unwrap();
    let p = build(ProblemKind::Robust, variant, &s, base, None).unwrap();
    assert_eq!(r.point, p.session_point(&s));
    assert_eq!(
        r.detailed.evaluation,
        p.evaluate(r.point.as_deref().unwrap())
    );
    // Nine variances (h, t at -0.5, 0, +0.5 mm) and the statistics row.
    assert_eq!(r.detailed.details.len(), 10);
    let stats = &r.detailed.details[9].values;
    let objectives: Vec<f64> = r.detailed.details[..9]
        .iter()
        .map(|d| d.values[0].value)
        .collect();
    let mean = objectives.iter().sum::<f64>() / 9.0;
    assert!(
        (stats[0].value - mean).abs() < 1e-12,
        "{} against {mean}",
        stats[0].value
    );
    assert!(
        r.detailed.details[4].case.contains("nominal"),
        "{}",
        r.detailed.details[4].case
    );
}

#[test]
fn the_problems_reference_is_built_like_the_sessions_design() {
    // A session that builds its crossing with PCHIP along x is normalised by the shipped
    // reference built with PCHIP too, and the design of a point is built so as well: like is
    // compared with like (for the B-spline of the session and the semi-ellipse of "auto").
    use crate::geometry::Interpolation;
    let mut s = fast_session();
    s.crossing.interpolation = Interpolation::Pchip;
    s.crossing.profile_spacing_mm = Some(20.0);
    for family in [nose::NoseFamily::BSpline, nose::NoseFamily::SemiEllipse] {
        let nose = nose::NoseDesign::from_session(&s, family).unwrap();
        assert_eq!(nose.reference.interpolation, Interpolation::Pchip);
        assert_eq!(nose.reference.profile_spacing_mm, Some(20.0));
        let d = nose.design(&nose.reference_point()).unwrap();
        assert_eq!(d.interpolation, Interpolation::Pchip);
    }
}
