//! Robust evaluation: mean, RSD, worst constraints and the eq. 20 penalty equal a direct
//! computation; Paper E's Table E-3 RSD is reproduced.

use super::*;

/// f = (1 + (x - 1)^2) * wheel factor (+0.2 on the irregular track); g = x / 2 (+0.3 irregular).
struct Toy;
impl ScenarioProblem for Toy {
    fn variables(&self) -> Vec<DesignVariable> {
        vec![DesignVariable::new("x", 0.0, 3.0, "mm")]
    }
    fn constraint_names(&self) -> Vec<String> {
        vec!["g_geo".into(), "g_drm".into()]
    }
    fn evaluate_scenario(&self, x: &[f64], s: &Scenario) -> Evaluation {
        let w = if s.label("wheel") == Some("HIT") {
            1.1
        } else {
            1.0
        };
        let irr = s.label("track") == Some("irr_1");
        let f = (1.0 + (x[0] - 1.0).powi(2)) * w + if irr { 0.2 } else { 0.0 };
        Evaluation::ok(
            f,
            vec![x[0] / 2.5, x[0] / 2.0 + if irr { 0.3 } else { 0.0 }],
        )
    }
}

fn set() -> VarianceSet {
    VarianceSet {
        factors: vec![
            VarianceFactor::Tolerance {
                variable: "x".into(),
                offsets: vec![-0.1, 0.1],
            },
            VarianceFactor::Scenario {
                name: "wheel".into(),
                levels: vec!["s1002".into(), "HIT".into()],
            },
            VarianceFactor::Scenario {
                name: "track".into(),
                levels: vec!["ideal".into(), "irr_1".into()],
            },
        ],
    }
}

#[test]
fn mean_and_rsd_equal_a_direct_computation() {
    let settings = RobustSettings {
        nominal_only: vec!["g_geo".into()],
        ..Default::default()
    };
    let p = RobustProblem::new(Toy, &set(), settings, &[2.0]).unwrap();
    assert_eq!(p.variances().len(), 8);
    let x = 1.3;
    // Direct: every combination by hand.
    let mut f = Vec::new();
    let mut g_drm: f64 = f64::NEG_INFINITY;
    for d in [-0.1, 0.1] {
        for w in [1.0, 1.1] {
            for irr in [0.0, 1.0] {
                let xv: f64 = x + d;
                f.push((1.0 + (xv - 1.0).powi(2)) * w + 0.2 * irr);
                g_drm = g_drm.max(xv / 2.0 + 0.3 * irr);
            }
        }
    }
    let mean = f.iter().sum::<f64>() / 8.0;
    let sd = (f.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 7.0).sqrt();
    let r = p.evaluate_detail(&[x]);
    assert!((r.mean - mean).abs() < 1e-12 && (r.std_dev - sd).abs() < 1e-12);
    assert!((r.rsd - sd / mean).abs() < 1e-12);
    assert!(!r.infeasible_nominal);
    // The nominal design has no zero-offset variance here: evaluated separately (4 scenarios).
    assert_eq!(r.nominal.len(), 4);
    let e = p.evaluate(&[x]);
    assert!((e.objective - mean / p.reference_mean()).abs() < 1e-12);
    assert!(
        (e.constraints[0] - x / 2.5).abs() < 1e-12,
        "g_geo at the nominal design only"
    );
    assert!(
        (e.constraints[1] - g_drm).abs() < 1e-12,
        "g_drm at the worst variance"
    );
    assert!((e.constraints[2] - sd / mean / 0.05).abs() < 1e-12);
    // Infeasible before variances: RSD = 0.05 + 100 * sum of violations (eq. 20).
    let xi = 2.0;
    let r = p.evaluate_detail(&[xi]);
    assert!(r.infeasible_nominal);
    let viol = (xi / 2.0 + 0.3 - 1.0).max(0.0);
    assert!((r.rsd_used - (0.05 + 100.0 * viol)).abs() < 1e-12);
    // The reference's own normalised mean is 1.
    assert!((p.evaluate(&[2.0]).objective - 1.0).abs() < 1e-12);
}

/// Paper E Table E-3: the deterministic optimum under its nine variances.
struct TableE3;
impl ScenarioProblem for TableE3 {
    fn variables(&self) -> Vec<DesignVariable> {
        vec![DesignVariable::new("h", 5.0, 14.0, "mm")]
    }
    fn constraint_names(&self) -> Vec<String> {
        vec![]
    }
    fn evaluate_scenario(&self, _x: &[f64], s: &Scenario) -> Evaluation {
        const F: [f64; 9] = [
            1.295, 0.792, 0.777, 1.294, 0.738, 0.780, 0.794, 0.740, 0.783,
        ];
        let k: usize = s.label("v").and_then(|l| l.parse().ok()).unwrap_or(1);
        Evaluation::ok(F[k - 1], vec![])
    }
}

#[test]
fn paper_e_table_e3_rsd() {
    let levels = (1..=9).map(|k| k.to_string()).collect();
    let set = VarianceSet {
        factors: vec![VarianceFactor::Scenario {
            name: "v".into(),
            levels,
        }],
    };
    let p =
        RobustProblem::with_reference_mean(TableE3, &set, RobustSettings::default(), 1.0).unwrap();
    let r = p.evaluate_detail(&[9.0]);
    // Table E-3 gives RSD 0.260306 from unrounded values; the rounded ones give 0.26043.
    assert!((r.rsd - 0.260306).abs() < 5e-4, "{}", r.rsd);
    assert!((r.mean - 0.888).abs() < 5e-4);
}

#[test]
fn mam_on_the_robust_problem() {
    // The toy's scenarios alone spread f by about 10 %: allow RSD 0.2 here.
    let rs = RobustSettings {
        rsd_limit: 0.2,
        ..Default::default()
    };
    let p = RobustProblem::new(Toy, &set(), rs, &[2.0]).unwrap();
    let r = Mam::default()
        .minimise(&p, &[0.5], &mut NoObserver)
        .unwrap();
    assert!(r.feasible);
    assert!(r.best.objective < 0.9);
    assert!(VarianceSet {
        factors: vec![VarianceFactor::Tolerance {
            variable: "y".into(),
            offsets: vec![0.1]
        }]
    }
    .variances(&Toy.variables())
    .is_err());
}
