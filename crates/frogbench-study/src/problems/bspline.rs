//! Problem II (Paper E 5; thesis 5.5): the B-spline nose `[h, t, lambda]` (side limits Paper E
//! eq. 5) over two wheel profiles, nominal S1002 and the HIT stand-in, weighted `[0.25, 0.75]`
//! (Paper E 5.1.2), and three track alignments, ideal, irr_1 and irr_2 (Paper E eq. 11: j = 1
//! ideal, 2 irr_1, 3 irr_2). Six passages per design, run in parallel.
//!
//! - Objective: `sum_i alpha_i (w1 S_i/S_i* + w2 W_i/W_i*)` on the ideal alignment, with
//!   `[w1, w2] = [1, 0]` by default: Paper E minimises the contact pressure only ("the reduction
//!   of wear was excluded from the optimisation problem", thesis 5.5.4).
//! - Constraints (Paper E 5.1.3, eq. 11): `g_geo` (monotone height profile, convex sections,
//!   flangeway; no simulation), `g_iml` (impact 250-650 mm from TP) and `g_drm` (no contact in
//!   the danger zone, no derailment), the worst over every wheel and alignment.
//!
//! As a [`ScenarioProblem`], a scenario may restrict the passages: `wheel = "S1002"|"HIT"`
//! and/or `alignment = "ideal"|"irr_1"|"irr_2"` (the objective is then taken on that alignment).

use super::nose::{geometric, NoseDesign, NoseFamily, NoseProblem};
use super::passage::{dynamic, CaseResult, CaseSet, ReferenceValues, WheelCase};
use super::report::Detailed;
use super::ProblemError;
use crate::damage::Indices;
use crate::optim::{DesignVariable, Evaluation, Problem, Scenario, ScenarioProblem};
use crate::run::resolved::InputKey;
use crate::session::Session;
use std::path::Path;

/// The constraint names of problem II, in order.
pub const CONSTRAINTS: [&str; 3] = ["g_geo", "g_iml", "g_drm"];
/// The wheel weights `[alpha_1, alpha_2]` of S1002 and HIT (Paper E 5.1.2).
pub const WHEEL_WEIGHTS: [f64; 2] = [0.25, 0.75];
/// The track alignments (Paper E eq. 11); the first carries the objective.
pub const ALIGNMENTS: [&str; 3] = ["ideal", "irr_1", "irr_2"];
/// The default objective weights `[w1, w2]` of problem II: contact pressure only.
pub const DEFAULT_WEIGHTS: [f64; 2] = [1.0, 0.0];

/// Problem II on a session.
#[derive(Debug, Clone)]
pub struct BsplineProblem {
    nose: NoseDesign,
    cases: CaseSet,
}

impl BsplineProblem {
    /// Problem II for `session` (its vehicle, track and run settings; the wheels and
    /// alignments are the paper's): weights `weights` or [`DEFAULT_WEIGHTS`]. The reference
    /// design's six passages run here.
    pub fn new(
        session: &Session,
        base: &Path,
        weights: Option<[f64; 2]>,
    ) -> Result<Self, ProblemError> {
        Self::with_references(session, base, weights, None)
    }

    /// As [`Self::new`], with the reference design's indices `carried` (as
    /// [`CaseSet::carried`] gave them for the same inputs) taken instead of its six passages.
    pub fn with_references(
        session: &Session,
        base: &Path,
        weights: Option<[f64; 2]>,
        carried: Option<Vec<Indices>>,
    ) -> Result<Self, ProblemError> {
        let nose = NoseDesign::from_session(session, NoseFamily::BSpline)?;
        let wheels = vec![WheelCase::s1002()?, WheelCase::hit()?];
        let alignments: Vec<String> = ALIGNMENTS.iter().map(|s| s.to_string()).collect();
        let cases = CaseSet::new(
            session,
            base,
            wheels,
            &alignments,
            weights.unwrap_or(DEFAULT_WEIGHTS),
            &nose.design(&nose.reference_point())?,
            carried,
        )?;
        Ok(Self { nose, cases })
    }

    /// The design vector.
    pub fn nose(&self) -> &NoseDesign {
        &self.nose
    }

    /// The passages and their reference indices.
    pub fn cases(&self) -> &CaseSet {
        &self.cases
    }
}

impl ScenarioProblem for BsplineProblem {
    fn variables(&self) -> Vec<DesignVariable> {
        self.nose.variables()
    }

    fn constraint_names(&self) -> Vec<String> {
        CONSTRAINTS.iter().map(|s| s.to_string()).collect()
    }

    fn evaluate_scenario(&self, x: &[f64], scenario: &Scenario) -> Evaluation {
        self.judge(x, scenario, &mut |_, _| {})
    }
}

impl BsplineProblem {
    /// Evaluates `x` under `scenario`, handing every passage's result to `each` (the indices
    /// behind the evaluation, for `frogbench evaluate`).
    fn judge(
        &self,
        x: &[f64],
        scenario: &Scenario,
        each: &mut dyn FnMut(usize, &CaseResult),
    ) -> Evaluation {
        let design = match self.nose.design(x) {
            Ok(d) => d,
            Err(e) => return Evaluation::failure(e.to_string()),
        };
        let wheel = scenario.label("wheel");
        let alignment = scenario.label("alignment");
        let wheels = &self.cases.wheels;
        let keep = |c: &super::passage::Case| {
            wheel.is_none_or(|w| wheels[c.wheel].label == w)
                && alignment.is_none_or(|a| c.alignment == a)
        };
        let objective_alignment = alignment.unwrap_or(ALIGNMENTS[0]);
        let (_, g_geo) = geometric(&design);
        let (mut f, mut wsum) = (0.0, 0.0);
        let (mut g_iml, mut g_drm) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        let results = self.cases.run(&design, &keep);
        for (k, (c, r)) in self.cases.cases.iter().zip(results).enumerate() {
            let r = match r {
                None => continue,
                Some(Ok(r)) => r,
                Some(Err(e)) => {
                    return Evaluation::failure(format!(
                        "{} on {}: {e}",
                        wheels[c.wheel].label, c.alignment
                    ))
                }
            };
            each(k, &r);
            let o = &r.objectives;
            g_iml = g_iml.max(dynamic(o, "impact in the allowed zone"));
            g_drm = g_drm
                .max(dynamic(o, "no danger-zone contact"))
                .max(dynamic(o, "no derailment"));
            if c.alignment == objective_alignment {
                let a = WHEEL_WEIGHTS.get(c.wheel).copied().unwrap_or(1.0);
                f += a * o.objective;
                wsum += a;
            }
        }
        if wsum == 0.0 {
            return Evaluation::failure(format!(
                "scenario {:?} selects no passage",
                scenario.labels
            ));
        }
        Evaluation::ok(f / wsum, vec![g_geo, g_iml, g_drm])
    }
}

impl Problem for BsplineProblem {
    fn variables(&self) -> Vec<DesignVariable> {
        self.nose.variables()
    }

    fn constraint_names(&self) -> Vec<String> {
        ScenarioProblem::constraint_names(self)
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.evaluate_scenario(x, &Scenario::default())
    }

    fn name(&self) -> String {
        "bspline".into()
    }
}

impl NoseProblem for BsplineProblem {
    fn nose(&self) -> &NoseDesign {
        &self.nose
    }

    fn run_weights(&self) -> [f64; 2] {
        self.cases.weights()
    }

    fn detailed(&self, x: &[f64]) -> Detailed {
        let mut details = Vec::new();
        let evaluation = self.judge(x, &Scenario::default(), &mut |k, r| {
            details.push(self.cases.detail(k, r));
        });
        Detailed {
            evaluation,
            details,
        }
    }

    fn reference_values(&self) -> Option<(InputKey, ReferenceValues)> {
        Some((self.cases.inputs(), self.cases.carried()?))
    }
}
