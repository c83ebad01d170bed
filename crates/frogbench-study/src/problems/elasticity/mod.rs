//! Problem IV: the track elasticity of the crossing panel on the 2-D FE track model (Paper B 5-6;
//! thesis 6.2). Design variables are rail-pad stiffnesses (MN/m) and USP bedding moduli (MN/m3)
//! of the crossing sleepers, grouped by [`ElasticityVariant`]; the objective is Paper B eq. 5,
//! `0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl*` (weights from the case's `[objective]`),
//! normalised by the reference turnout run once by the same model; the constraints are Paper B's
//! track-response limits (`Ur`, `Usl`, `Dp`, `Mr`, `Shr`, each `response / limit <= 1`, Table
//! B-5 as the case file states it). See docs/optim.md, "Problem IV".

mod variant;
pub use variant::{
    ElasticityVariant, Group, Property, PAD_STIFFNESS_MAX_MN_PER_M, PAD_STIFFNESS_MIN_MN_PER_M,
    USP_MODULUS_MAX_MN_PER_M3, USP_MODULUS_MIN_MN_PER_M3,
};

use super::report::{Detail, Detailed, IndexValue};
use super::{ModelProblem, ProblemError};
use crate::data::fe_case::{self, FeCaseError};
use crate::data::fe_report::{FeReport, ObjectiveWeights, ReferenceForces};
use crate::optim::{DesignVariable, Evaluation, Problem};
use crate::run::inputs::fe_case;
use crate::session::{Session, SleeperEdit};
use crate::track::fe::{FeError, FeRunResult, FeVehicle, SimSettings, TrackModel, Trajectory};
use frogbench_models::units::{from_mn_per_m, from_mn_per_m3, to_mn_per_m, to_mn_per_m3, to_ms};
use std::path::{Path, PathBuf};

/// Names of the constraints, in the order of [`Evaluation::constraints`].
pub const CONSTRAINT_NAMES: [&str; 5] = ["Ur", "Usl", "Dp", "Mr", "Shr"];

/// Duration of a passage that covers only the leading bogie's two wheels crossing the zone, s:
/// in the Paper B case (140 km/h = 38.9 m/s, leading wheel from x = -4.5 m, second wheel 3.0 m
/// behind, crossing zone up to x = 4.2 m) the second wheel leaves the zone after 0.30 s, and
/// the trailing bogie (11.46 m behind) enters it after 0.35 s. A faster setting for tests and
/// benches (half the steps of the case's 0.61 s); measured against the full passage: P1 within
/// 0.3 % (a trailing wheel's peak can be that much higher), Fbl, Fsl and every constraint
/// within 0.1 % (test `leading_bogie_setting_stays_close_to_the_full_passage`).
pub const LEADING_BOGIE_DURATION_S: f64 = 0.32;

/// Options of [`ElasticityProblem::from_session_with`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElasticityOptions {
    /// Simulated time of every passage (the reference's too), s; `None` keeps the case's
    /// `run.duration_s`. See [`LEADING_BOGIE_DURATION_S`].
    pub duration_s: Option<f64>,
}

/// Problem IV built from a session: the session's FE case (`track.fe_case`, or the built-in
/// Paper B case) with its per-sleeper edits is the fixed part of the track, the variant's
/// variables overwrite pads and/or USPs of the crossing sleepers. The reference (P1*, Fbl*,
/// Fsl*) is the case without the session's edits: the reference turnout.
#[derive(Debug)]
pub struct ElasticityProblem {
    variant: ElasticityVariant,
    groups: Vec<Group>,
    /// The session's case model with its edits (the design's fixed part).
    base: TrackModel,
    /// Support indices of the crossing sleepers (1-based sleeper j is `panel[j - 1]`).
    panel: Vec<usize>,
    vehicle: FeVehicle,
    trajectory: Trajectory,
    settings: SimSettings,
    weights: ObjectiveWeights,
    reference: FeRunResult,
    reference_forces: ReferenceForces,
    reference_x: Vec<f64>,
}

fn input(e: FeCaseError) -> ProblemError {
    ProblemError::Input(e.to_string())
}

impl ElasticityProblem {
    /// Builds the problem of `variant` on the session's FE case (`base`: the session's folder,
    /// against which `track.fe_case` is resolved) and runs the reference turnout once.
    ///
    /// Errors: [`ProblemError::Input`] when the case cannot be read, lacks `[vehicle]`,
    /// `[trajectory]` or `[run]`, or its crossing panel does not fit the variant;
    /// [`ProblemError::Reference`] when the reference run fails.
    pub fn from_session(
        session: &Session,
        base: &Path,
        variant: ElasticityVariant,
    ) -> Result<ElasticityProblem, ProblemError> {
        Self::from_session_with(session, base, variant, &ElasticityOptions::default())
    }

    /// [`Self::from_session`] with options (a shorter passage).
    pub fn from_session_with(
        session: &Session,
        base: &Path,
        variant: ElasticityVariant,
        options: &ElasticityOptions,
    ) -> Result<ElasticityProblem, ProblemError> {
        let case = fe_case(session, base).map_err(input)?;
        let mut unedited = session.clone();
        unedited.track.fe_sleepers.clear();
        let reference_model = fe_case(&unedited, base).map_err(input)?.model;
        let case_name = if session.track.fe_case.is_empty() {
            PathBuf::from("<built-in Paper B case>")
        } else {
            PathBuf::from(&session.track.fe_case)
        };
        let missing = |what: &str| {
            ProblemError::Input(format!(
                "track.fe_case ({}): the FE case has no [{what}] section",
                case_name.display()
            ))
        };
        let vehicle = case.vehicle.ok_or_else(|| missing("vehicle"))?;
        let trajectory = case.trajectory.ok_or_else(|| missing("trajectory"))?;
        let mut settings = case.settings.ok_or_else(|| missing("run"))?;
        if let Some(d) = options.duration_s {
            if !(d.is_finite() && d > 0.0) {
                return Err(ProblemError::Input(format!(
                    "duration_s: expected a positive duration in s, found {d}"
                )));
            }
            settings.duration = d;
        }
        let panel = case.model.crossing_supports();
        let groups = variant
            .groups(panel.len())
            .map_err(|m| ProblemError::Input(format!("track.fe_case: {m}")))?;
        let reference = fe_case::simulate(&reference_model, &vehicle, &trajectory, &settings)
            .map_err(|e| ProblemError::Reference(e.to_string()))?;
        let reference_forces = ReferenceForces::of(&reference);
        if !reference_forces.is_positive() {
            let rf = reference_forces.report();
            return Err(ProblemError::Reference(format!(
                "the reference forces must be positive to normalise the objective, found P1* \
                 {} kN, Fbl* {} kN, Fsl* {} kN",
                rf.p1_kn, rf.fbl_kn, rf.fsl_kn
            )));
        }
        let reference_x = groups
            .iter()
            .map(|g| reference_value(&reference_model, &panel, g))
            .collect();
        Ok(ElasticityProblem {
            variant,
            groups,
            base: case.model,
            panel,
            vehicle,
            trajectory,
            weights: case.weights,
            settings,
            reference,
            reference_forces,
            reference_x,
        })
    }

    /// The variant.
    pub fn variant(&self) -> ElasticityVariant {
        self.variant
    }

    /// The variables with the crossing sleepers each one sets.
    pub fn groups(&self) -> &[Group] {
        &self.groups
    }

    /// The reference turnout's run (P1*, Fbl*, Fsl* and every other response).
    pub fn reference_run(&self) -> &FeRunResult {
        &self.reference
    }

    /// The forces that normalise the objective.
    pub fn reference_forces(&self) -> ReferenceForces {
        self.reference_forces
    }

    /// The objective's weights (the case's `[objective]`).
    pub fn weights(&self) -> ObjectiveWeights {
        self.weights
    }

    /// The track model of design `x` (pads in MN/m, USPs in MN/m3 as the variables), the
    /// model [`Problem::evaluate`] runs.
    pub fn model_at(&self, x: &[f64]) -> Result<TrackModel, ProblemError> {
        self.check(x)?;
        let mut m = self.base.clone();
        for (g, &v) in self.groups.iter().zip(x) {
            for &j in &g.sleepers {
                let i = self.panel[j - 1];
                match g.property {
                    Property::PadStiffness => m.set_pad_stiffness(i, from_mn_per_m(v)),
                    Property::UspModulus => m.set_usp_modulus(i, Some(from_mn_per_m3(v))),
                }
            }
        }
        Ok(m)
    }

    /// One passage over the design `x`, with every response (its objective is
    /// [`ReferenceForces::objective`] of [`Self::reference_forces`]). Errors: a bad `x`
    /// (input) or a failed run (reference).
    pub fn run(&self, x: &[f64]) -> Result<FeRunResult, ProblemError> {
        let model = self.model_at(x)?;
        self.passage(&model)
            .map_err(|e| ProblemError::Reference(format!("design run: {e}")))
    }

    /// One passage of `model` with the problem's vehicle, trajectory and settings. Each
    /// evaluation builds its own simulator (state local to the call, so evaluations run in
    /// parallel). A pool of simulators re-using their symbolic factorisation
    /// (`Simulator::set_model`) was measured not to pay: 79.6 against 82.2 ms of CPU per
    /// passage (-3 %; the time loop dominates), not worth a lock and kept state.
    fn passage(&self, model: &TrackModel) -> Result<FeRunResult, FeError> {
        fe_case::simulate(model, &self.vehicle, &self.trajectory, &self.settings)
    }

    /// The evaluation of `model` and its FE run (None when there is none).
    fn evaluate_model(
        &self,
        model: Result<TrackModel, ProblemError>,
    ) -> (Evaluation, Option<FeRunResult>) {
        let model = match model {
            Ok(m) => m,
            Err(e) => return (Evaluation::failure(e.to_string()), None),
        };
        match self.passage(&model) {
            Ok(r) => {
                let c = r.constraints;
                let e = Evaluation::ok(
                    self.reference_forces.objective(&r, &self.weights),
                    vec![c.ur, c.usl, c.dp, c.mr, c.shr],
                );
                (e, Some(r))
            }
            Err(e) => (Evaluation::failure(format!("FE passage: {e}")), None),
        }
    }

    fn check(&self, x: &[f64]) -> Result<(), ProblemError> {
        if x.len() != self.groups.len() {
            return Err(ProblemError::Input(format!(
                "{} values given, problem IV ({}) has {} design variables",
                x.len(),
                self.variant,
                self.groups.len()
            )));
        }
        for (g, &v) in self.groups.iter().zip(x) {
            if !(v.is_finite() && v > 0.0) {
                return Err(ProblemError::Input(format!(
                    "{} = {v} {}: expected a positive value",
                    g.variable.name, g.variable.unit
                )));
            }
        }
        Ok(())
    }
}

/// The reference model's value of a group's property (mean over its sleepers, MN/m or MN/m3),
/// inside the variable's bounds; a USP variable over sleepers without USPs starts at its upper
/// bound (the hardest USP, nearest to none).
fn reference_value(model: &TrackModel, panel: &[usize], g: &Group) -> f64 {
    let vals: Option<Vec<f64>> = g
        .sleepers
        .iter()
        .map(|&j| {
            let i = panel[j - 1];
            match g.property {
                Property::PadStiffness => Some(to_mn_per_m(model.supports[i].pad.stiffness)),
                Property::UspModulus => model.usp_modulus(i).map(to_mn_per_m3),
            }
        })
        .collect();
    let v = &g.variable;
    match vals {
        Some(vals) if !vals.is_empty() => {
            (vals.iter().sum::<f64>() / vals.len() as f64).clamp(v.lower, v.upper)
        }
        _ => v.upper,
    }
}

impl Problem for ElasticityProblem {
    fn variables(&self) -> Vec<DesignVariable> {
        self.groups.iter().map(|g| g.variable.clone()).collect()
    }

    fn constraint_names(&self) -> Vec<String> {
        CONSTRAINT_NAMES.iter().map(|s| s.to_string()).collect()
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.evaluate_model(self.model_at(x)).0
    }

    fn name(&self) -> String {
        format!("elasticity-{}", self.variant)
    }
}

impl ModelProblem for ElasticityProblem {
    fn reference_point(&self) -> Vec<f64> {
        self.reference_x.clone()
    }

    /// Writes the design into `track.fe_sleepers`: one edit per crossing sleeper the variables
    /// cover, merging what the session's edits already said about that sleeper (a USP edit
    /// stays when only pads are variables).
    fn apply(&self, session: &Session, x: &[f64]) -> Result<Session, ProblemError> {
        self.check(x)?;
        Ok(apply_groups(&self.groups, session, x))
    }

    /// The FE track of the session the problem was built from, with all its sleeper edits
    /// (whatever the variant); its point when every group's sleepers share one value (and a
    /// USP group has USPs), else None.
    fn score(&self, _session: &Session) -> Result<(Option<Vec<f64>>, Detailed), String> {
        let point: Option<Vec<f64>> = self
            .groups
            .iter()
            .map(|g| {
                let mut vals = g.sleepers.iter().map(|&j| {
                    let i = self.panel[j - 1];
                    match g.property {
                        Property::PadStiffness => {
                            Some(to_mn_per_m(self.base.supports[i].pad.stiffness))
                        }
                        Property::UspModulus => self.base.usp_modulus(i).map(to_mn_per_m3),
                    }
                });
                let first = vals.next().flatten()?;
                vals.all(|v| v == Some(first)).then_some(first)
            })
            .collect();
        Ok((point, self.detailed_run(Ok(self.base.clone()))))
    }

    /// The FE passage's forces beside the unedited case's and its responses.
    fn evaluate_detailed(&self, x: &[f64]) -> Detailed {
        self.detailed_run(self.model_at(x))
    }
}

impl ElasticityProblem {
    /// [`ModelProblem::evaluate_detailed`] of a model (or the reason there is none).
    fn detailed_run(&self, model: Result<TrackModel, ProblemError>) -> Detailed {
        let (evaluation, run) = match self.evaluate_model(model) {
            (e, Some(r)) => (e, r),
            (e, None) => {
                return Detailed {
                    evaluation: e,
                    details: Vec::new(),
                }
            }
        };
        let rf = FeReport::new(&self.reference, None);
        let run = FeReport::new(&run, None);
        let v = IndexValue::new;
        let c = run.constraints;
        let values = vec![
            v("P1", "kN", run.p1_kn, Some(rf.p1_kn)),
            v("P2", "kN", run.p2_kn, Some(rf.p2_kn)),
            v("Fbl", "kN", run.fbl_kn, Some(rf.fbl_kn)),
            v("Fsl", "kN", run.fsl_kn, Some(rf.fsl_kn)),
            v("Ur", "mm", run.ur_mm, Some(rf.ur_mm)),
            v("Usl", "mm", run.usl_mm, Some(rf.usl_mm)),
            v("Dp", "mm", run.dp_mm, Some(rf.dp_mm)),
            v("Mr", "kNm", run.mr_knm, Some(rf.mr_knm)),
            v("Shr", "kN", run.shr_kn, Some(rf.shr_kn)),
            v(
                "contact loss",
                "ms",
                to_ms(run.contact_loss_s),
                Some(to_ms(rf.contact_loss_s)),
            ),
            v("g Ur", "", c.ur, None),
            v("g Usl", "", c.usl, None),
            v("g Dp", "", c.dp, None),
            v("g Mr", "", c.mr, None),
            v("g Shr", "", c.shr, None),
        ];
        Detailed {
            evaluation,
            details: vec![Detail {
                case: "FE passage".into(),
                values,
            }],
        }
    }
}

/// `session` with the values `x` (MN/m, MN/m3, one per group) written into the per-sleeper
/// edits the groups cover, merging what the session's edits already said about those sleepers
/// (a USP edit stays when only pads are variables). `x` must have one value per group.
pub fn apply_groups(groups: &[Group], session: &Session, x: &[f64]) -> Session {
    let mut s = session.clone();
    let mut covered: Vec<SleeperEdit> = Vec::new();
    for (g, &v) in groups.iter().zip(x) {
        for &j in &g.sleepers {
            let k = match covered.iter().position(|e| e.sleeper == j) {
                Some(k) => k,
                None => {
                    covered.push(merged_edit(&s.track.fe_sleepers, j));
                    covered.len() - 1
                }
            };
            match g.property {
                Property::PadStiffness => covered[k].pad_stiffness_mn_per_m = Some(v),
                Property::UspModulus => covered[k].usp_modulus_mn_per_m3 = Some(v),
            }
        }
    }
    s.track
        .fe_sleepers
        .retain(|e| !covered.iter().any(|c| c.sleeper == e.sleeper));
    s.track.fe_sleepers.extend(covered);
    s.track.fe_sleepers.sort_by_key(|e| e.sleeper);
    s
}

/// What `edits` say about sleeper `j`, later edits overriding earlier ones (as
/// `apply_sleeper_edits` applies them).
fn merged_edit(edits: &[SleeperEdit], j: usize) -> SleeperEdit {
    let mut m = SleeperEdit {
        sleeper: j,
        pad_stiffness_mn_per_m: None,
        usp_modulus_mn_per_m3: None,
    };
    for e in edits.iter().filter(|e| e.sleeper == j) {
        m.pad_stiffness_mn_per_m = e.pad_stiffness_mn_per_m.or(m.pad_stiffness_mn_per_m);
        m.usp_modulus_mn_per_m3 = e.usp_modulus_mn_per_m3.or(m.usp_modulus_mn_per_m3);
    }
    m
}

#[cfg(test)]
mod tests;
