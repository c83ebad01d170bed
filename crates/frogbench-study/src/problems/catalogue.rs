//! The ready-made problems by name, built from a session, and the entry an optimisation leaves
//! in the session's history: one place for the CLI (`frogbench optimise`) and the workbench's
//! optimisation view.

use super::elasticity::{ElasticityProblem, ElasticityVariant};
use super::grind_fit::{FitGoal, GrindFit};
use super::passage::ReferenceValues;
use super::start::{has_session_point, StartFrom};
use super::{
    BsplineProblem, ModelProblem, Observed, ProblemError, RobustBspline, SemiEllipseProblem,
};
use crate::optim::{
    multi_start, DesignVariable, History, IterationRecord, Mam, MamSettings, MultiStartResult,
    Optimiser, WeightSweep,
};
use crate::run::key::key_of;
use crate::run::resolved::InputKey;
use crate::session::Session;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use std::str::FromStr;
use std::sync::atomic::AtomicBool;

/// The thesis' problems.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProblemKind {
    /// Problem I (Paper C 5): semi-ellipse nose [a1, b1, a2, b2].
    SemiEllipse,
    /// Problem II (Paper E 5): B-spline nose [h, t, lambda], two wheels, three alignments.
    Bspline,
    /// Problem III (Paper E 6): the robust version of problem II.
    Robust,
    /// Problem IV (Paper B): rail-pad and USP elasticity of the crossing panel on the FE track
    /// model (variables by [`ElasticityVariant`]).
    Elasticity,
    /// The fit of the session's nose design to its measured crossing: least removal, grinding
    /// only ([`GrindFit`], docs/grind.md).
    GrindFit,
}

impl ProblemKind {
    /// All problems, in the thesis' order, then the grinding fit.
    pub const ALL: [ProblemKind; 5] = [
        ProblemKind::SemiEllipse,
        ProblemKind::Bspline,
        ProblemKind::Robust,
        ProblemKind::Elasticity,
        ProblemKind::GrindFit,
    ];

    /// The CLI name (`semi-ellipse`, `bspline`, `robust`, `elasticity`, `grind-fit`).
    pub fn name(self) -> &'static str {
        match self {
            ProblemKind::SemiEllipse => "semi-ellipse",
            ProblemKind::Bspline => "bspline",
            ProblemKind::Robust => "robust",
            ProblemKind::Elasticity => "elasticity",
            ProblemKind::GrindFit => "grind-fit",
        }
    }

    /// The objective weights `[w1, w2]` of `w1 S/S* + w2 W/W*` the problem runs with on
    /// session `s` when none are given: the session's `run.objective_weights` for problem I,
    /// Paper E's `[1, 0]` for II and III; `None` for the problems with other objectives.
    pub fn default_weights(self, s: &Session) -> Option<[f64; 2]> {
        match self {
            ProblemKind::SemiEllipse => Some(s.run.objective_weights),
            ProblemKind::Bspline | ProblemKind::Robust => Some(super::bspline::DEFAULT_WEIGHTS),
            ProblemKind::Elasticity | ProblemKind::GrindFit => None,
        }
    }

    /// Start points a run uses by default: problem IV's reference lies on a local optimum at
    /// the stiff-pad bound, so it gets two random starts besides the reference.
    pub fn default_starts(self) -> usize {
        match self {
            ProblemKind::Elasticity => 3,
            _ => 1,
        }
    }
}

impl fmt::Display for ProblemKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ProblemKind {
    type Err = String;

    /// Parses a CLI name; the error lists the accepted ones.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ProblemKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown problem `{s}`: expected semi-ellipse, bspline, robust, elasticity or grind-fit"
                )
            })
    }
}

/// Builds problem `kind` from session `s` (profile paths relative to `base`). `variant` is used
/// by problem IV only; `weights` `[w1, w2]` of `w1 S/S* + w2 W/W*` by problems I-III (default:
/// the session's for I, `[1, 0]` for II and III) and refused for IV, whose weights are Paper B's.
pub fn build(
    kind: ProblemKind,
    variant: ElasticityVariant,
    s: &Session,
    base: &Path,
    weights: Option<[f64; 2]>,
) -> Result<Box<dyn ModelProblem>, ProblemError> {
    build_carrying(kind, variant, s, base, weights, None)
}

/// As [`build`], with the reference values `carried` (what
/// [`ModelProblem::reference_values`] of the same problem on the same inputs gave; the caller
/// checks that with [`reference_key`]) taken instead of running the reference design: the same
/// problem, no passage run. An input error when `carried` does not fit the problem (a problem
/// with no passage reference, another number of cases, problem III without its mean).
pub fn build_carrying(
    kind: ProblemKind,
    variant: ElasticityVariant,
    s: &Session,
    base: &Path,
    weights: Option<[f64; 2]>,
    carried: Option<&ReferenceValues>,
) -> Result<Box<dyn ModelProblem>, ProblemError> {
    let given = weights;
    let weights = given.or(kind.default_weights(s));
    let cases = || carried.map(|r| r.cases.clone());
    if carried.is_some_and(|r| r.robust_mean.is_some()) && kind != ProblemKind::Robust {
        return Err(ProblemError::Input(format!(
            "reference.robust_mean: only problem robust has one, not problem {kind}"
        )));
    }
    Ok(match kind {
        ProblemKind::SemiEllipse => Box::new(SemiEllipseProblem::with_references(
            s,
            base,
            weights,
            cases(),
        )?),
        ProblemKind::Bspline => {
            Box::new(BsplineProblem::with_references(s, base, weights, cases())?)
        }
        ProblemKind::Robust => Box::new(RobustBspline::with_reference(
            s,
            base,
            weights,
            carried.cloned(),
        )?),
        _ if carried.is_some() => {
            return Err(ProblemError::Input(format!(
                "reference: problem {kind} has no passage reference to carry"
            )))
        }
        ProblemKind::Elasticity => {
            if given.is_some() {
                return Err(ProblemError::Input(
                    "weights: problem IV has Paper B's fixed weights 0.80 P1 + 0.15 Fbl + 0.05 Fsl"
                        .into(),
                ));
            }
            Box::new(ElasticityProblem::from_session(s, base, variant)?)
        }
        ProblemKind::GrindFit => {
            if given.is_some() {
                return Err(ProblemError::Input(
                    "weights: the grinding fit minimises the removed volume; it takes no weights"
                        .into(),
                ));
            }
            let (measured, _) = crate::run::inputs::grind_from(s, base)
                .map_err(|e| ProblemError::Input(e.to_string()))?;
            Box::new(GrindFit::new(
                s,
                std::sync::Arc::new(measured),
                crate::grinding::GrindSettings::default(),
                FitGoal::Removal,
            )?)
        }
    })
}

/// The content key of a problem's reference values: the program's version, the problem
/// `kind`, its variant (problem IV only: the others have none), the objective `weights` as
/// given (`None`: the problem's default, itself keyed by the session), and `inputs`, the key
/// of the session and the files it names ([`crate::run::resolved::input_key`]). Equal keys,
/// the same reference values (docs/campaigns.md, "The optimiser on Slurm").
pub fn reference_key(
    kind: ProblemKind,
    variant: ElasticityVariant,
    weights: Option<[f64; 2]>,
    inputs: InputKey,
) -> InputKey {
    #[derive(Debug, Serialize)]
    struct Keyed {
        program: &'static str,
        problem: &'static str,
        variant: Option<String>,
        weights: Option<[f64; 2]>,
        inputs: String,
    }
    key_of(&Keyed {
        program: env!("CARGO_PKG_VERSION"),
        problem: kind.name(),
        variant: (kind == ProblemKind::Elasticity).then(|| variant.to_string()),
        weights,
        inputs: format!("{:016x}", inputs.0),
    })
}

/// An optimisation to run: problem, session and search settings (MAM).
#[derive(Debug, Clone, PartialEq)]
pub struct OptimiseRequest {
    /// The problem.
    pub kind: ProblemKind,
    /// Problem IV's variables.
    pub variant: ElasticityVariant,
    /// The session the problem is built from.
    pub session: Session,
    /// The session's folder (relative paths).
    pub base: std::path::PathBuf,
    /// Start points (the reference first, then seeded random points).
    pub starts: usize,
    /// Seed of the random starts.
    pub seed: u64,
    /// Evaluation cap of each start.
    pub max_evaluations: usize,
    /// Who asks ("workbench", "optimise"), kept in the history entry.
    pub origin: String,
    /// Where the first start is.
    pub start_from: StartFrom,
}

impl OptimiseRequest {
    /// Problem `kind` on `session` with the problem's default starts, seed 1 and MAM's default
    /// evaluation cap.
    pub fn new(
        kind: ProblemKind,
        variant: ElasticityVariant,
        session: Session,
        base: &Path,
    ) -> Self {
        OptimiseRequest {
            kind,
            variant,
            session,
            base: base.to_path_buf(),
            starts: kind.default_starts(),
            seed: 1,
            max_evaluations: MamSettings::default().max_evaluations,
            origin: "workbench".into(),
            start_from: StartFrom::Reference,
        }
    }

    /// Whether the first start is the session's own design (else the reference point).
    pub fn starts_from_design(&self) -> bool {
        self.start_from == StartFrom::Design && has_session_point(self.kind, &self.session)
    }
}

/// The finished optimisation: its history entry and the session with the best design applied.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimised {
    /// The entry for the session's history.
    pub entry: HistoryEntry,
    /// The request's session with the best design (or track) written in.
    pub best_session: Session,
}

/// What [`optimise`] reports while it runs.
#[derive(Debug, Clone, Copy)]
pub enum Progress<'a> {
    /// The problem is built: a history without iterations naming it, its variables and its
    /// constraints (once, before the first evaluation).
    Started(&'a History),
    /// An iteration of the current start finished (iteration 0 begins a new start).
    Iteration(&'a IterationRecord),
}

/// Runs `req` by MAM from [`OptimiseRequest::start_from`], reporting the problem and every iteration to `progress`; once `stop` is set every start
/// ends after its current iteration (the entry then says `stopped`). Errors are texts naming
/// what went wrong (a bad session, a reference that cannot be evaluated, no successful
/// evaluation).
pub fn optimise(
    req: &OptimiseRequest,
    stop: &AtomicBool,
    mut progress: impl FnMut(Progress) + Send,
) -> Result<Optimised, String> {
    let problem =
        build(req.kind, req.variant, &req.session, &req.base, None).map_err(|e| e.to_string())?;
    progress(Progress::Started(&History {
        method: "mam".into(),
        problem: problem.name(),
        variables: problem.variables(),
        constraint_names: problem.constraint_names(),
        ..History::default()
    }));
    let settings = MamSettings {
        max_evaluations: req.max_evaluations,
        ..MamSettings::default()
    };
    let mam = Mam::new(settings);
    let observed =
        Observed::new(&mam, |r: &IterationRecord| progress(Progress::Iteration(r))).with_stop(stop);
    let x0 = match req.start_from {
        StartFrom::Design => problem.session_point(&req.session),
        StartFrom::Reference => None,
    }
    .unwrap_or_else(|| problem.reference_point());
    let p: &dyn crate::optim::Problem = problem.as_ref();
    let ms =
        multi_start(&observed, p, Some(&x0), req.starts, req.seed).map_err(|e| e.to_string())?;
    let best = ms.best_run();
    let best_session = problem
        .apply(&req.session, &best.best_x)
        .map_err(|e| e.to_string())?;
    Ok(Optimised {
        entry: HistoryEntry::of_multi_start(
            &req.origin,
            &p.name(),
            mam.name(),
            req.seed,
            req.starts,
            &ms,
        )
        .with_weights(problem.objective_weights()),
        best_session,
    })
}

/// The session's history entry of one optimisation (`Session::history`, one TOML table each).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryEntry {
    /// What made it: "optimise" (the CLI) or "workbench".
    pub kind: String,
    /// Problem name (`Problem::name`).
    pub problem: String,
    /// Method ("mam", "cobyla").
    pub method: String,
    /// Seed of the random starts.
    pub seed: u64,
    /// Number of starts.
    pub starts: usize,
    /// Index into `runs` of the best run.
    pub best_run: usize,
    /// Objective of the best design.
    pub best_objective: f64,
    /// Whether the best design is feasible.
    pub feasible: bool,
    /// The objective weights `[w1, w2]` of `w1 S/S* + w2 W/W*` the problem ran with (problems
    /// I-III); absent for other objectives and in entries written before they were kept.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weights: Option<[f64; 2]>,
    /// The best design, SI, in the order of each run's `variables`.
    pub best_x: Vec<f64>,
    /// Every start's complete history (empty for a weight sweep).
    pub runs: Vec<History>,
    /// The weight sweep, when the entry is one (`frogbench pareto --save`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<SweepRecord>,
}

/// A weight sweep kept in the session: the optimum of every weight pair and the compromise
/// (Pareto) set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRecord {
    /// Names of the two objectives (e.g. `S/S*`, `W/W*`).
    pub objectives: [String; 2],
    /// The design variables, SI.
    pub variables: Vec<DesignVariable>,
    /// The sweep.
    pub sweep: WeightSweep,
}

impl SweepRecord {
    /// The sweep as a history with one record per weight pair (record `k`: pair `k`'s best
    /// design, weighted objective and feasibility; evaluations counted up over the pairs), so
    /// that a viewer of histories can step through the pairs.
    pub fn as_history(&self, method: &str, problem: &str) -> History {
        let mut evaluations = 0;
        let iterations = self
            .sweep
            .points
            .iter()
            .enumerate()
            .map(|(k, p)| {
                evaluations += p.evaluations;
                IterationRecord {
                    iteration: k,
                    evaluations,
                    best_x: p.x.clone(),
                    best_objective: p.objective,
                    best_feasible: p.feasible,
                    ..IterationRecord::default()
                }
            })
            .collect();
        History {
            method: method.into(),
            problem: format!("{problem} sweep"),
            variables: self.variables.clone(),
            iterations,
            ..History::default()
        }
    }
}

impl HistoryEntry {
    /// The entry of multi-start `ms` of `problem` by `method`, made by `kind`.
    pub fn of_multi_start(
        kind: &str,
        problem: &str,
        method: &str,
        seed: u64,
        starts: usize,
        ms: &MultiStartResult,
    ) -> HistoryEntry {
        let best = ms.best_run();
        HistoryEntry {
            kind: kind.into(),
            problem: problem.into(),
            method: method.into(),
            seed,
            starts,
            best_run: ms.best,
            best_objective: best.best.objective,
            feasible: best.feasible,
            weights: None,
            best_x: best.best_x.clone(),
            runs: ms.runs.iter().map(|r| r.history.clone()).collect(),
            sweep: None,
        }
    }

    /// The entry with the objective weights its problem ran with.
    pub fn with_weights(self, weights: Option<[f64; 2]>) -> HistoryEntry {
        HistoryEntry { weights, ..self }
    }

    /// The entry as the TOML table the session keeps.
    pub fn to_table(&self) -> Result<toml::Table, String> {
        toml::Table::try_from(self).map_err(|e| format!("history entry: {e}"))
    }

    /// An entry read back from a session's table.
    pub fn from_table(t: &toml::Table) -> Result<HistoryEntry, String> {
        t.clone()
            .try_into()
            .map_err(|e| format!("history entry: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optim::testproblems::quadratic3;
    use crate::optim::{Mam, NoObserver, Optimiser};

    #[test]
    fn the_reference_key_follows_problem_weights_and_inputs_and_ignores_other_variants() {
        use ElasticityVariant::{HomogeneousPads, ThreeZones as Zones};
        let k = |kind, variant, weights, inputs| {
            reference_key(kind, variant, weights, InputKey(inputs))
        };
        let base = k(ProblemKind::Robust, HomogeneousPads, None, 7);
        assert_eq!(base, k(ProblemKind::Robust, HomogeneousPads, None, 7));
        assert_eq!(
            base,
            k(ProblemKind::Robust, Zones, None, 7),
            "no variant of III"
        );
        for other in [
            k(ProblemKind::Bspline, HomogeneousPads, None, 7),
            k(ProblemKind::Robust, HomogeneousPads, Some([1.0, 0.0]), 7),
            k(ProblemKind::Robust, HomogeneousPads, None, 8),
            k(ProblemKind::Robust, HomogeneousPads, None, u64::MAX),
        ] {
            assert_ne!(other, base);
        }
        assert_ne!(
            k(ProblemKind::Elasticity, HomogeneousPads, None, 7),
            k(ProblemKind::Elasticity, Zones, None, 7)
        );
    }

    #[test]
    fn names_round_trip_and_bad_names_list_the_choices() {
        for k in ProblemKind::ALL {
            assert_eq!(k.name().parse::<ProblemKind>(), Ok(k));
        }
        let e = "ellipse".parse::<ProblemKind>().unwrap_err();
        assert!(
            e.contains("semi-ellipse, bspline, robust, elasticity or grind-fit"),
            "{e}"
        );
    }

    #[test]
    fn a_history_entry_survives_the_session_table() {
        let p = quadratic3();
        let r = Mam::default().minimise(&p, &p.x0, &mut NoObserver).unwrap();
        let e = HistoryEntry {
            kind: "workbench".into(),
            problem: "quadratic3".into(),
            method: "mam".into(),
            seed: 1,
            starts: 1,
            best_run: 0,
            best_objective: r.best.objective,
            feasible: r.feasible,
            weights: Some([0.25, 0.75]),
            best_x: r.best_x.clone(),
            runs: vec![r.history.clone()],
            sweep: None,
        };
        let back = HistoryEntry::from_table(&e.to_table().unwrap()).unwrap();
        assert_eq!(back, e);
        // A weight sweep entry too; its history has one record per pair.
        let sweep = crate::optim::WeightSweep {
            points: vec![crate::optim::SweepPoint {
                weights: [0.25, 0.75],
                x: r.best_x.clone(),
                objectives: [0.9, 1.1],
                objective: 1.05,
                feasible: true,
                evaluations: 7,
            }],
            pareto: vec![0],
        };
        // An entry without weights (written before they were kept) reads back without.
        let s = HistoryEntry {
            weights: None,
            runs: vec![],
            sweep: Some(SweepRecord {
                objectives: ["f1".into(), "f2".into()],
                variables: r.history.variables.clone(),
                sweep,
            }),
            ..e.clone()
        };
        let back = HistoryEntry::from_table(&s.to_table().unwrap()).unwrap();
        assert_eq!(back, s);
        let h = back.sweep.unwrap().as_history("mam", "quadratic3");
        assert_eq!(h.problem, "quadratic3 sweep");
        assert_eq!(h.iterations.len(), 1);
        assert_eq!(h.iterations[0].best_x, r.best_x);
        assert_eq!(
            (h.iterations[0].evaluations, h.iterations[0].best_objective),
            (7, 1.05)
        );
        let mut bad = e.to_table().unwrap();
        bad.remove("runs");
        assert!(HistoryEntry::from_table(&bad).unwrap_err().contains("runs"));
    }
}
