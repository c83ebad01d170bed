//! Tests of problem IV on the built-in Paper B case (one passage is ~0.1-0.2 s in release).

use super::*;
use crate::optim::{evaluate_batch, multi_start, Mam, MamSettings};
use crate::track::fe::simulate;
use crate::units::to_kn;

fn session() -> Session {
    Session::default_session()
}

/// Problem IV on the leading bogie's passage (the faster setting).
fn short_problem(v: ElasticityVariant) -> ElasticityProblem {
    let o = ElasticityOptions {
        duration_s: Some(LEADING_BOGIE_DURATION_S),
    };
    ElasticityProblem::from_session_with(&session(), Path::new("."), v, &o).expect("problem IV")
}

/// The faster setting against the case's full 0.61 s passage, at the reference, at the soft-pad
/// optimum and with soft pads on USPs (measured on the revised model: objective within
/// 1e-15, every constraint within 1e-4 except Shr with 60 MN/m pads on 50 MN/m3 USPs, where
/// the trailing bogie's rail shear is 0.7 % higher: g 0.3618 against 0.3593; tolerance 1e-2).
#[test]
fn leading_bogie_setting_stays_close_to_the_full_passage() {
    let v = ElasticityVariant::PadsAndUsps;
    let full = ElasticityProblem::from_session(&session(), Path::new("."), v).unwrap();
    let short = short_problem(v);
    let (rf, rs) = (full.reference_forces(), short.reference_forces());
    assert!(
        (to_kn(rs.p1) / to_kn(rf.p1) - 1.0).abs() < 3e-3,
        "{rf:?} {rs:?}"
    );
    assert!(
        (to_kn(rs.fbl) / to_kn(rf.fbl) - 1.0).abs() < 1e-3,
        "{rf:?} {rs:?}"
    );
    assert!(
        (to_kn(rs.fsl) / to_kn(rf.fsl) - 1.0).abs() < 1e-3,
        "{rf:?} {rs:?}"
    );
    let pts = vec![vec![114.0, 400.0], vec![60.0, 50.0]];
    let (ef, es) = (evaluate_batch(&full, &pts), evaluate_batch(&short, &pts));
    for (a, b) in ef.iter().zip(&es) {
        assert!(
            (a.objective / b.objective - 1.0).abs() < 3e-3,
            "{a:?} {b:?}"
        );
        for (ga, gb) in a.constraints.iter().zip(&b.constraints) {
            assert!((ga - gb).abs() < 1e-2, "{a:?} {b:?}");
        }
    }
    let bad = ElasticityOptions {
        duration_s: Some(-1.0),
    };
    let e = ElasticityProblem::from_session_with(&session(), Path::new("."), v, &bad);
    assert!(matches!(e, Err(ProblemError::Input(m)) if m.contains("duration_s")));
}

#[test]
fn variant_names_and_variables() {
    for v in ElasticityVariant::ALL {
        assert_eq!(v.to_string().parse::<ElasticityVariant>(), Ok(v));
    }
    let e = "usps".parse::<ElasticityVariant>().unwrap_err();
    assert!(e.contains("pads, pads-usps, zones or sleepers"), "{e}");
    // Paper B: 1 (pads), 2 (pads + USPs), 3 zones x 2, 11 sleepers x 2 (of its 44: no damping).
    let count = |v: ElasticityVariant| v.groups(11).unwrap().len();
    assert_eq!(count(ElasticityVariant::HomogeneousPads), 1);
    assert_eq!(count(ElasticityVariant::PadsAndUsps), 2);
    assert_eq!(count(ElasticityVariant::ThreeZones), 6);
    assert_eq!(count(ElasticityVariant::PerSleeper), 22);
    let z = ElasticityVariant::ThreeZones.groups(11).unwrap();
    assert_eq!(z[1].variable.name, "kp_M");
    assert_eq!(z[1].sleepers, vec![4, 5, 6]);
    assert_eq!(z[5].sleepers, (7..=11).collect::<Vec<_>>());
    assert_eq!(z[5].property, Property::UspModulus);
    let e = ElasticityVariant::ThreeZones.groups(5).unwrap_err();
    assert!(e.contains("at least 7"), "{e}");
    assert!(ElasticityVariant::HomogeneousPads.groups(0).is_err());
}

#[test]
fn bad_sessions_are_input_errors() {
    let mut s = session();
    s.track.fe_case = "no/such/case.toml".into();
    let e = ElasticityProblem::from_session(&s, Path::new("."), ElasticityVariant::HomogeneousPads)
        .unwrap_err();
    assert!(
        matches!(&e, ProblemError::Input(m) if m.contains("no/such/case.toml")),
        "{e}"
    );
    let mut s = session();
    s.track.fe_sleepers.push(SleeperEdit {
        sleeper: 12,
        pad_stiffness_mn_per_m: Some(100.0),
        usp_modulus_mn_per_m3: None,
    });
    let e = ElasticityProblem::from_session(&s, Path::new("."), ElasticityVariant::HomogeneousPads)
        .unwrap_err();
    assert!(
        matches!(&e, ProblemError::Input(m) if m.contains("track.fe_sleepers[0].sleeper")),
        "{e}"
    );
}

/// `apply` writes edits that `run::inputs::fe_case` turns into exactly the model `evaluate` runs, keeps
/// what the session said about properties that are not variables, and the evaluation equals a
/// passage of that model.
#[test]
fn apply_round_trips_through_the_session() {
    let mut s = session();
    // A USP edit on sleeper 2 and a pad edit on sleeper 9, before the design is applied.
    s.track.fe_sleepers = vec![
        SleeperEdit {
            sleeper: 2,
            pad_stiffness_mn_per_m: None,
            usp_modulus_mn_per_m3: Some(150.0),
        },
        SleeperEdit {
            sleeper: 9,
            pad_stiffness_mn_per_m: Some(500.0),
            usp_modulus_mn_per_m3: None,
        },
    ];
    let base = Path::new(".");
    let p = ElasticityProblem::from_session(&s, base, ElasticityVariant::PerSleeper).unwrap();
    let x: Vec<f64> = (0..22)
        .map(|i| {
            if i < 11 {
                60.0 + 90.0 * i as f64
            } else {
                55.0 + 30.0 * (i - 11) as f64
            }
        })
        .collect();
    let applied = p.apply(&s, &x).unwrap();
    assert_eq!(applied.track.fe_sleepers.len(), 11);
    let from_session = crate::run::inputs::fe_case(&applied, base).unwrap().model;
    assert_eq!(from_session, p.model_at(&x).unwrap());
    // Homogeneous pads keep the session's USP on sleeper 2.
    let h = ElasticityProblem::from_session(&s, base, ElasticityVariant::HomogeneousPads).unwrap();
    let applied = h.apply(&s, &[120.0]).unwrap();
    let e2 = applied
        .track
        .fe_sleepers
        .iter()
        .find(|e| e.sleeper == 2)
        .unwrap();
    assert_eq!(e2.usp_modulus_mn_per_m3, Some(150.0));
    assert_eq!(e2.pad_stiffness_mn_per_m, Some(120.0));
    let model = crate::run::inputs::fe_case(&applied, base).unwrap().model;
    assert_eq!(model, h.model_at(&[120.0]).unwrap());
    // The problem's evaluation equals a passage of that model.
    let case = crate::data::fe_case::reference_case().unwrap();
    let (v, t, st) = (
        case.vehicle.unwrap(),
        case.trajectory.unwrap(),
        case.settings.unwrap(),
    );
    let direct = simulate(&model, &v, &t, &st).unwrap();
    let e = h.evaluate(&[120.0]);
    let rf = h.reference_forces();
    assert_eq!(e.objective, rf.objective(&direct, &h.weights()));
    assert_eq!(e.constraints[0], direct.constraints.ur);
    assert_eq!(e.constraints[2], direct.constraints.dp);
    assert!(h.apply(&s, &[1.0, 2.0]).is_err());
    assert!(h.evaluate(&[-1.0]).is_failed());
}

/// Paper B v01/v02 on our model (leading-bogie passage): MAM from the reference pads (3032
/// MN/m) and from two seeded random starts finds softer pads that lower the objective and
/// satisfy every limit; a second multi-start gives the same result. The reference itself is a
/// local optimum on its bound (softening a little raises P1; docs/optim.md), hence the starts
/// (Paper B 5.3: "the optimisation should be solved with different initial points").
#[test]
fn homogeneous_pads_optimum_improves_the_reference_and_is_reproducible() {
    let p = short_problem(ElasticityVariant::HomogeneousPads);
    let x0 = p.reference_point();
    assert_eq!(x0, vec![3032.0]);
    let mam = Mam::new(MamSettings {
        max_evaluations: 40,
        ..MamSettings::default()
    });
    let a = multi_start(&mam, &p, Some(&x0), 3, 7).unwrap();
    // The reference point is the reference turnout: its objective is the sum of the weights.
    let first = a.runs[0].history.points().next().unwrap().evaluation();
    assert!((first.objective - 1.0).abs() < 1e-12, "{}", first.objective);
    assert!(first.is_feasible(1e-6));
    let best = a.best_run();
    assert!(best.feasible, "{:?}", best.best);
    // Improvement (the pad sweep in docs/optim.md: 0.906 near 115 MN/m with Ur active).
    assert!(best.best.objective < 0.92, "{}", best.best.objective);
    // Paper B trend: softer pads than the reference, lower P1; the rail deflection limits them.
    assert!(best.best_x[0] < 300.0, "{:?}", best.best_x);
    assert!(
        best.best.constraints[0] > 0.98,
        "{:?}",
        best.best.constraints
    );
    let r = p.run(&best.best_x).unwrap();
    assert!(to_kn(r.p1) < to_kn(p.reference_run().p1));
    let b = multi_start(&mam, &p, Some(&x0), 3, 7).unwrap();
    assert_eq!(a.starts, b.starts);
    for (ra, rb) in a.runs.iter().zip(&b.runs) {
        assert_eq!(ra.best_x, rb.best_x);
        assert_eq!(ra.best, rb.best);
        assert_eq!(ra.evaluations, rb.evaluations);
    }
}
