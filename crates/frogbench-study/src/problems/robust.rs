//! Problem III (Paper E 6; thesis 5.6): the robust version of problem II through
//! [`RobustProblem`]. Objective `mean(F0) / mean_ref(F0)` over the design variances (eq. 17),
//! constraints g_iml and g_drm at the worst variance, g_geo at the nominal design only, and
//! `g_rsd = RSD / 0.05 <= 1` with the `k_p = 100` penalty for designs infeasible without
//! variance (eq. 18-20).
//!
//! The variance set: Paper E 6 varies the design vector (xi "is the variation of the design
//! vector"); every design variance is judged, like problem II, over both wheel profiles and the
//! three alignments (Table E-5 groups A1-C2). Its Tables E-3 and E-5 list nine variances; the
//! table of levels (thesis Table 5.1) is not legible in our copy, so the set is an engineering
//! choice that gives nine: h and t each at `-0.5, 0, +0.5` mm ([`TOLERANCE_MM`], a grinding
//! tolerance of the nose height), full factorial, h slowest.

use super::bspline::BsplineProblem;
use super::nose::{NoseDesign, NoseProblem};
use super::passage::{PassageCount, ReferenceValues};
use super::report::{Detail, Detailed, IndexValue};
use super::ProblemError;
use crate::optim::{
    DesignVariable, Evaluation, Problem, RobustEvaluation, RobustProblem, RobustSettings,
    VarianceFactor, VarianceSet,
};
use crate::run::resolved::InputKey;
use crate::session::Session;
use frogbench_models::units::{self, from_mm};
use std::path::Path;

/// The design tolerance of h and t, mm (engineering choice, module docs).
pub const TOLERANCE_MM: f64 = 0.5;

/// The variance set of problem III: h and t at `-tol, 0, +tol` (tolerance in m).
pub fn variance_set(tolerance_m: f64) -> VarianceSet {
    let levels = vec![-tolerance_m, 0.0, tolerance_m];
    VarianceSet {
        factors: ["h", "t"]
            .iter()
            .map(|v| VarianceFactor::Tolerance {
                variable: v.to_string(),
                offsets: levels.clone(),
            })
            .collect(),
    }
}

/// Problem III on a session.
pub struct RobustBspline {
    nose: NoseDesign,
    inner: RobustProblem<BsplineProblem>,
    /// Problem II's objective weights `[w1, w2]`.
    weights: [f64; 2],
    /// Problem II's reference values (no robust mean) and their inputs' key, taken before
    /// problem II became the robust problem's.
    cases: Option<(InputKey, ReferenceValues)>,
    passages: PassageCount,
}

impl RobustBspline {
    /// Problem III for `session` with objective weights as in [`BsplineProblem::new`] and the
    /// variance set [`variance_set`]`(TOLERANCE_MM)`; the reference design is run under every
    /// variance here (9 x 6 passages).
    pub fn new(
        session: &Session,
        base: &Path,
        weights: Option<[f64; 2]>,
    ) -> Result<Self, ProblemError> {
        Self::with_reference(session, base, weights, None)
    }

    /// As [`Self::new`], with the reference values `carried` (as
    /// [`ModelProblem::reference_values`](super::ModelProblem::reference_values) gave them for
    /// the same inputs: problem II's indices per case and the mean objective over the
    /// variances) taken instead of the reference's passages; an input error when the mean is
    /// not given or not > 0.
    pub fn with_reference(
        session: &Session,
        base: &Path,
        weights: Option<[f64; 2]>,
        carried: Option<ReferenceValues>,
    ) -> Result<Self, ProblemError> {
        let set = variance_set(from_mm(TOLERANCE_MM));
        let Some(r) = carried else {
            return Self::with_set(BsplineProblem::new(session, base, weights)?, &set);
        };
        let mean = r
            .robust_mean
            .filter(|m| m.is_finite() && *m > 0.0)
            .ok_or_else(|| {
                ProblemError::Input(format!(
                    "reference.robust_mean: expected the reference's mean objective over the \
                 variances (> 0), found {:?}",
                    r.robust_mean
                ))
            })?;
        let inner = BsplineProblem::with_references(session, base, weights, Some(r.cases))?;
        Self::over(inner, &set, Some(mean))
    }

    /// Problem III over problem II `inner` with the variance set `set`.
    pub fn with_set(inner: BsplineProblem, set: &VarianceSet) -> Result<Self, ProblemError> {
        Self::over(inner, set, None)
    }

    /// Problem III over `inner` and `set`, normalised by `mean` when given (else by the
    /// reference's mean, evaluated here).
    fn over(
        inner: BsplineProblem,
        set: &VarianceSet,
        mean: Option<f64>,
    ) -> Result<Self, ProblemError> {
        let nose = inner.nose().clone();
        let weights = inner.cases().weights();
        let cases = NoseProblem::reference_values(&inner);
        let passages = inner.cases().passage_count().clone();
        let x_ref = nose.reference_point();
        let settings = RobustSettings {
            nominal_only: vec!["g_geo".into()],
            ..RobustSettings::default()
        };
        let inner = match mean {
            Some(m) => RobustProblem::with_reference_mean(inner, set, settings, m),
            None => RobustProblem::new(inner, set, settings, &x_ref),
        }
        .map_err(|e| ProblemError::Reference(e.to_string()))?;
        Ok(Self {
            nose,
            inner,
            weights,
            cases,
            passages,
        })
    }

    /// The passages run so far by problem II under every variance, the reference's included.
    pub fn passage_count(&self) -> &PassageCount {
        &self.passages
    }

    /// Everything about the robust evaluation of `x`: every variance, mean, SD, RSD.
    pub fn evaluate_detail(&self, x: &[f64]) -> RobustEvaluation {
        self.inner.evaluate_detail(x)
    }

    /// The robust problem.
    pub fn robust(&self) -> &RobustProblem<BsplineProblem> {
        &self.inner
    }
}

impl Problem for RobustBspline {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }

    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.inner.evaluate(x)
    }

    fn name(&self) -> String {
        "robust".into()
    }
}

impl NoseProblem for RobustBspline {
    fn nose(&self) -> &NoseDesign {
        &self.nose
    }

    fn run_weights(&self) -> [f64; 2] {
        self.weights
    }

    /// Every variance's objective and constraints (each over both wheels and the three
    /// alignments), then the statistics the robust objective is made of.
    fn detailed(&self, x: &[f64]) -> Detailed {
        let r = self.evaluate_detail(x);
        let vars = self.inner.variables();
        let names = self.inner.constraint_names();
        let mut details: Vec<Detail> = self
            .inner
            .variances()
            .iter()
            .zip(&r.variances)
            .map(|(v, e)| {
                let offsets: Vec<String> = vars
                    .iter()
                    .zip(&v.offsets)
                    .filter(|(_, o)| **o != 0.0)
                    .map(|(d, o)| {
                        let (k, unit) = units::edge_unit(&d.unit);
                        format!("{} {:+} {unit}", d.name, o * k)
                    })
                    .collect();
                let mut values = vec![IndexValue::new("objective", "", e.objective, None)];
                values.extend(
                    names
                        .iter()
                        .zip(&e.constraints)
                        .map(|(n, g)| IndexValue::new(&format!("g {n}"), "", *g, None)),
                );
                Detail {
                    case: format!(
                        "{} ({}){}",
                        v.label,
                        if offsets.is_empty() {
                            "nominal".to_string()
                        } else {
                            offsets.join(", ")
                        },
                        e.failed
                            .as_ref()
                            .map_or(String::new(), |f| format!(": {f}"))
                    ),
                    values,
                }
            })
            .collect();
        details.push(Detail {
            case: "over the variances".into(),
            values: vec![
                IndexValue::new(
                    "mean objective",
                    "",
                    r.mean,
                    Some(self.inner.reference_mean()),
                ),
                IndexValue::new("SD", "", r.std_dev, None),
                IndexValue::new("RSD", "", r.rsd, None),
                IndexValue::new("RSD used in g_rsd", "", r.rsd_used, None),
            ],
        });
        Detailed {
            evaluation: r.evaluation,
            details,
        }
    }

    fn reference_values(&self) -> Option<(InputKey, ReferenceValues)> {
        let (inputs, cases) = self.cases.clone()?;
        Some((
            inputs,
            ReferenceValues {
                robust_mean: Some(self.inner.reference_mean()),
                ..cases
            },
        ))
    }
}
