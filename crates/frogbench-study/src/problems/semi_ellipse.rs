//! Problem I (Paper C 5; thesis 5.4): the nose shape by semi-ellipses `[a1, b1, a2, b2]` on
//! the moving-track model, objective `w1 S/S* + w2 W/W*` (KS values against the reference
//! design, Paper C eq. 14), side limits of Paper C eq. 7 and the constraints of Paper C 5.4:
//! `a1 <= a2`, `b1 <= b2`, the other geometric constraints (g_geo), the normal force not above
//! the reference (eq. 16), no contact in the danger zone, nose width >= 15 mm at the impact,
//! and no derailment. One passage per evaluation: the session's wheel on the session's
//! alignment (Paper C ran irr_1 in its optimisation, Paper E 5.2 notes; the default session
//! runs "ideal").

use super::nose::{geometric, NoseDesign, NoseFamily, NoseProblem};
use super::passage::{dynamic, CaseResult, CaseSet, ReferenceValues, WheelCase};
use super::report::Detailed;
use super::ProblemError;
use crate::damage::Indices;
use crate::optim::{BiEvaluation, BiObjectiveProblem, DesignVariable, Evaluation, Problem};
use crate::run::resolved::InputKey;
use crate::session::Session;
use std::path::Path;

/// The constraint names of problem I, in order.
pub const CONSTRAINTS: [&str; 7] = [
    "a1 <= a2",
    "b1 <= b2",
    "g_geo",
    "normal force <= reference",
    "no danger-zone contact",
    "nose width >= 15 mm at impact",
    "no derailment",
];

/// Problem I on a session.
#[derive(Debug, Clone)]
pub struct SemiEllipseProblem {
    nose: NoseDesign,
    cases: CaseSet,
    weights: [f64; 2],
}

impl SemiEllipseProblem {
    /// Problem I for `session` (folder `base`): weights `weights` or the session's
    /// `run.objective_weights`; the reference design is run once here.
    pub fn new(
        session: &Session,
        base: &Path,
        weights: Option<[f64; 2]>,
    ) -> Result<Self, ProblemError> {
        Self::with_references(session, base, weights, None)
    }

    /// As [`Self::new`], with the reference design's indices `carried` (as
    /// [`CaseSet::carried`] gave them for the same inputs) taken instead of its passage.
    pub fn with_references(
        session: &Session,
        base: &Path,
        weights: Option<[f64; 2]>,
        carried: Option<Vec<Indices>>,
    ) -> Result<Self, ProblemError> {
        let nose = NoseDesign::from_session(session, NoseFamily::SemiEllipse)?;
        let weights = weights.unwrap_or(session.run.objective_weights);
        let wheel = WheelCase::of_session(session, base, "session")?;
        let cases = CaseSet::new(
            session,
            base,
            vec![wheel],
            std::slice::from_ref(&session.run.alignment),
            weights,
            &nose.design(&nose.reference_point())?,
            carried,
        )?;
        Ok(Self {
            nose,
            cases,
            weights,
        })
    }

    /// The weights `[w1, w2]`.
    pub fn weights(&self) -> [f64; 2] {
        self.weights
    }

    /// The design vector.
    pub fn nose(&self) -> &NoseDesign {
        &self.nose
    }
}

impl BiObjectiveProblem for SemiEllipseProblem {
    fn variables(&self) -> Vec<DesignVariable> {
        self.nose.variables()
    }

    fn constraint_names(&self) -> Vec<String> {
        CONSTRAINTS.iter().map(|s| s.to_string()).collect()
    }

    /// Objectives `[S/S*, W/W*]` and the constraints of [`CONSTRAINTS`].
    fn evaluate2(&self, x: &[f64]) -> BiEvaluation {
        self.judge(x, &mut |_| {})
    }
}

impl SemiEllipseProblem {
    /// [`BiObjectiveProblem::evaluate2`], handing the passage's result to `each` (the indices
    /// behind the evaluation, for `frogbench evaluate`).
    fn judge(&self, x: &[f64], each: &mut dyn FnMut(&CaseResult)) -> BiEvaluation {
        let failed = |why: String| BiEvaluation {
            objectives: [f64::NAN; 2],
            constraints: Vec::new(),
            failed: Some(why),
        };
        let design = match self.nose.design(x) {
            Ok(d) => d,
            Err(e) => return failed(e.to_string()),
        };
        let (pairs, g_geo) = geometric(&design);
        let r = match self.cases.run(&design, &|_| true).pop().flatten() {
            Some(Ok(r)) => r,
            Some(Err(e)) => return failed(e.to_string()),
            None => return failed("no passage ran".into()),
        };
        each(&r);
        let o = &r.objectives;
        let mut g = pairs;
        g.push(g_geo);
        for name in &CONSTRAINTS[3..] {
            g.push(dynamic(o, name));
        }
        BiEvaluation {
            objectives: [o.pressure_ratio, o.t_gamma_ratio],
            constraints: g,
            failed: None,
        }
    }
}

impl Problem for SemiEllipseProblem {
    fn variables(&self) -> Vec<DesignVariable> {
        self.nose.variables()
    }

    fn constraint_names(&self) -> Vec<String> {
        BiObjectiveProblem::constraint_names(self)
    }

    /// `(w1 S/S* + w2 W/W*) / (w1 + w2)` (1 at the reference) and the constraints.
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.weighted(self.evaluate2(x))
    }

    fn name(&self) -> String {
        "semi-ellipse".into()
    }
}

impl SemiEllipseProblem {
    /// The single objective of a bi-objective evaluation: `(w1 S/S* + w2 W/W*) / (w1 + w2)`.
    fn weighted(&self, e: BiEvaluation) -> Evaluation {
        if let Some(why) = e.failed {
            return Evaluation::failure(why);
        }
        let w = self.weights;
        let f = (w[0] * e.objectives[0] + w[1] * e.objectives[1]) / (w[0] + w[1]);
        Evaluation::ok(f, e.constraints)
    }
}

impl NoseProblem for SemiEllipseProblem {
    fn nose(&self) -> &NoseDesign {
        &self.nose
    }

    fn run_weights(&self) -> [f64; 2] {
        self.weights
    }

    fn detailed(&self, x: &[f64]) -> Detailed {
        let mut details = Vec::new();
        let e = self.judge(x, &mut |r| details.push(self.cases.detail(0, r)));
        Detailed {
            evaluation: self.weighted(e),
            details,
        }
    }

    fn reference_values(&self) -> Option<(InputKey, ReferenceValues)> {
        Some((self.cases.inputs(), self.cases.carried()?))
    }
}
