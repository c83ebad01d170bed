//! Running runs. Passage mode: one moving-track passage per run
//! ([`crate::problems::passage::run_passage`], the passage of the problems' case sets; the
//! runs of one design share its crossing, built and tabulated once, [`SharedCrossing`]),
//! objectives against the reference design's run of the same case, computed once per case on
//! first need and kept in the [`Executor`]; the reference's own row is that run. Problem mode:
//! the problem is built once per executor (its reference runs once) and each design is one
//! [`evaluate_checked`]. Every result depends on its run alone, never on which runs share a
//! shard or a thread.

use super::file::CarriedReference;
use super::file::{point_of, Campaign, DesignKind, Mode};
use super::results::{Named, Outcome, Row, RunInputs};
use super::runs::Run;
use super::CampaignError;
use crate::damage::Indices;
use crate::optim::{evaluate_checked, Evaluation};
use crate::problems::passage::ReferenceValues;
use crate::problems::passage::{run_passage, CaseResult, SharedCrossing};
use crate::problems::{build_carrying, reference_key, ModelProblem, ProblemError};
use crate::run::resolved::input_key;
use rayon::prelude::*;
use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// What one run gives: its result row and, when `[outputs] series` is on, its time series as
/// CSV text.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The row.
    pub row: Row,
    /// The time series (CSV), passage mode with `series = true`.
    pub series: Option<String>,
}

/// The most designs whose prepared crossings (geometry and rail tables, a few MB each) a
/// passage campaign holds at once.
pub const MAX_SHARED_CROSSINGS: usize = 8;

/// A passage of one run: its result and series, or why it failed (`Err((outcome, reason))`).
type Passed = Result<(CaseResult, Option<String>), (Outcome, String)>;

struct ProblemRun {
    problem: Box<dyn ModelProblem>,
    names: Vec<String>,
    points: Vec<Vec<f64>>,
}

/// Runs the runs of one campaign; built once per process (or shard).
pub struct Executor<'a> {
    campaign: &'a Campaign,
    problem: Option<ProblemRun>,
    references: Mutex<HashMap<usize, Arc<Passed>>>,
}

fn panic_text(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The values `r` carries when its key is that of `campaign`'s problem on its base session and
/// files now; else an input error naming the campaign file and `problem.reference.key`. A
/// changed input is refused rather than the reference run again: the process that wrote the
/// campaign normalises by the carried values, and rows normalised by another reference must
/// not be read back as its evaluations.
fn checked_reference<'c>(
    campaign: &Campaign,
    r: &'c CarriedReference,
) -> Result<&'c ReferenceValues, CampaignError> {
    let Mode::Problem {
        kind,
        variant,
        weights,
        ..
    } = &campaign.mode
    else {
        return Ok(&r.values);
    };
    let inputs = input_key(&campaign.session, &campaign.session_dir);
    let now = reference_key(*kind, *variant, *weights, inputs);
    if now == r.key {
        return Ok(&r.values);
    }
    Err(CampaignError::Input {
        file: campaign.file.display().to_string(),
        line: r.line,
        key: "problem.reference.key".into(),
        why: format!(
            "the carried reference values were computed from inputs keyed {:016x}, and the \
             base session and its files now key {:016x}: the session or a data file changed \
             since the campaign was written; write it again (rerun the optimisation), or \
             delete [problem.reference] to run the reference design here",
            r.key.0, now.0
        ),
    })
}

impl<'a> Executor<'a> {
    /// The executor of `campaign`; in problem mode this builds the problem (running its
    /// reference, unless the campaign carries the reference values and their key is that of
    /// its inputs now: an input error when it is not) and checks every design's values
    /// against the problem's variables.
    pub fn new(campaign: &'a Campaign) -> Result<Self, CampaignError> {
        let bad = |key: &str, why: String| CampaignError::Input {
            file: campaign.file.display().to_string(),
            line: 0,
            key: key.into(),
            why,
        };
        let problem = match &campaign.mode {
            Mode::Passage { .. } => None,
            Mode::Problem {
                kind,
                variant,
                weights,
                reference,
            } => {
                let carried = match reference {
                    Some(r) => Some(checked_reference(campaign, r)?),
                    None => None,
                };
                let problem = build_carrying(
                    *kind,
                    *variant,
                    &campaign.session,
                    &campaign.session_dir,
                    *weights,
                    carried,
                )
                .map_err(|e| match e {
                    ProblemError::Input(m) => bad("problem", m),
                    ProblemError::Reference(m) => bad("problem", format!("reference design: {m}")),
                })?;
                let vars = problem.variables();
                let mut points = Vec::new();
                for (i, d) in campaign.designs.iter().enumerate() {
                    points.push(match &d.kind {
                        DesignKind::Point(Some(v)) => point_of(&vars, v)
                            .map_err(|e| bad(&format!("axes.designs[{}].values", i - 1), e))?,
                        DesignKind::Exact(x) => {
                            crate::optim::validate_point(&vars, x).map_err(|e| {
                                bad(&format!("axes.designs[{}]", i - 1), e.to_string())
                            })?;
                            x.clone()
                        }
                        _ => problem.reference_point(),
                    });
                }
                Some(ProblemRun {
                    names: problem.constraint_names(),
                    problem,
                    points,
                })
            }
        };
        Ok(Self {
            campaign,
            problem,
            references: Mutex::new(HashMap::new()),
        })
    }

    /// Runs `runs` in parallel (the current rayon pool); results in the order of `runs`.
    /// Once `stop` is set no further run starts (`None` for those). `done` is called with
    /// every finished row. Passage mode runs the runs of each design together on the design's
    /// crossing prepared once ([`SharedCrossing`]), at most [`MAX_SHARED_CROSSINGS`] designs
    /// at a time: the same rows as [`Self::run_one`] gives run by run.
    pub fn run_all(
        &self,
        runs: &[Run],
        stop: &AtomicBool,
        done: &(dyn Fn(&Row) + Sync),
    ) -> Vec<Option<RunOutput>> {
        let one = |r: &Run, shared: Option<&SharedCrossing>| {
            if stop.load(Ordering::Relaxed) {
                return None;
            }
            let out = self.run_on(r, shared);
            done(&out.row);
            Some(out)
        };
        if self.problem.is_some() {
            return runs.par_iter().map(|r| one(r, None)).collect();
        }
        self.prepare_references(runs, stop);
        let mut designs: Vec<usize> = runs.iter().map(Run::design).collect();
        designs.sort_unstable();
        designs.dedup();
        let mut out: Vec<Option<RunOutput>> = vec![None; runs.len()];
        for group in designs.chunks(MAX_SHARED_CROSSINGS) {
            if stop.load(Ordering::Relaxed) {
                break;
            }
            let shared: Vec<(usize, Option<SharedCrossing>)> =
                group.par_iter().map(|&d| (d, self.shared(d))).collect();
            let of = |d: usize| {
                shared
                    .iter()
                    .find(|(k, _)| *k == d)
                    .and_then(|(_, s)| s.as_ref())
            };
            let picked: Vec<usize> = (0..runs.len())
                .filter(|&i| group.contains(&runs[i].design()))
                .collect();
            let results: Vec<(usize, Option<RunOutput>)> = picked
                .par_iter()
                .map(|&i| (i, one(&runs[i], of(runs[i].design()))))
                .collect();
            for (i, r) in results {
                out[i] = r;
            }
        }
        out
    }

    /// The crossing of design `d` prepared for every run over it; `None` when it cannot be
    /// (each run then prepares its own and reports why it failed).
    fn shared(&self, d: usize) -> Option<SharedCrossing> {
        let DesignKind::Crossing(design) = &self.campaign.designs.get(d)?.kind else {
            return None;
        };
        let c = self.campaign;
        SharedCrossing::new(&c.session, &c.session_dir, design).ok()
    }

    /// Runs one run (its case's reference first if it is not known yet), preparing its
    /// passage from scratch.
    pub fn run_one(&self, run: &Run) -> RunOutput {
        self.run_on(run, None)
    }

    /// As [`Self::run_one`] on `shared`, the run's design's crossing prepared before.
    fn run_on(&self, run: &Run, shared: Option<&SharedCrossing>) -> RunOutput {
        let inputs = RunInputs::of(self.campaign, run);
        if let Some(p) = &self.problem {
            let x = &p.points[run.design()];
            let e = evaluate_checked(p.problem.as_ref(), x, p.names.len());
            return RunOutput {
                row: Row::of_evaluation(run, inputs, &e, &p.names),
                series: None,
            };
        }
        let reference = self.reference(run);
        let passed = if run.design() == 0 {
            (*reference).clone()
        } else {
            match reference.as_ref() {
                Ok((r, _)) => self.passage(run, shared, Some(&r.indices)),
                Err((_, why)) => Err((
                    Outcome::Failed,
                    format!("the reference design failed in this case: {why}"),
                )),
            }
        };
        let outputs = &self.campaign.outputs;
        match passed {
            Ok((r, series)) => RunOutput {
                row: Row::of_case(run, inputs, &r, outputs),
                series,
            },
            Err((outcome, why)) => RunOutput {
                row: Row::failure(run, inputs, outcome, why),
                series: None,
            },
        }
    }

    /// The reference run of the case of `run`, computed on first need.
    fn reference(&self, run: &Run) -> Arc<Passed> {
        let case = self.campaign.case_of(run);
        if let Some(r) = self.cached(case) {
            return r;
        }
        let r = self.campaign.run(self.campaign.reference_of(run));
        let r = Arc::new(self.passage(&r, None, None));
        let mut m = self.references.lock().unwrap_or_else(|e| e.into_inner());
        Arc::clone(m.entry(case).or_insert(r))
    }

    fn cached(&self, case: usize) -> Option<Arc<Passed>> {
        let m = self.references.lock().unwrap_or_else(|e| e.into_inner());
        m.get(&case).cloned()
    }

    /// Computes, in parallel, the references of the cases of `runs` not known yet, so that
    /// the runs that follow do not wait for one another.
    fn prepare_references(&self, runs: &[Run], stop: &AtomicBool) {
        let mut cases: Vec<usize> = runs.iter().map(|r| self.campaign.case_of(r)).collect();
        cases.dedup();
        cases.retain(|c| self.cached(*c).is_none());
        if cases.is_empty() {
            return;
        }
        let d = self.campaign.designs.len();
        let shared = self.shared(0);
        let computed: Vec<(usize, Passed)> = cases
            .par_iter()
            .filter(|_| !stop.load(Ordering::Relaxed))
            .map(|&c| {
                let run = self.campaign.run(c * d);
                (c, self.passage(&run, shared.as_ref(), None))
            })
            .collect();
        let mut m = self.references.lock().unwrap_or_else(|e| e.into_inner());
        for (c, r) in computed {
            m.entry(c).or_insert_with(|| Arc::new(r));
        }
    }

    /// One passage of `run` (on `shared`, its design's prepared crossing, when given),
    /// normalised by `reference` (by itself when `None`); a panic is caught and becomes an
    /// `error` outcome.
    fn passage(
        &self,
        run: &Run,
        shared: Option<&SharedCrossing>,
        reference: Option<&Indices>,
    ) -> Passed {
        let c = self.campaign;
        let Mode::Passage { weights } = c.mode else {
            return Err((Outcome::Error, "not a passage campaign".into()));
        };
        let DesignKind::Crossing(design) = &c.designs[run.design()].kind else {
            return Err((Outcome::Error, "design is not a crossing".into()));
        };
        let [_, w, a, s, l, f, v] = run.pos;
        let mut session = c.session.clone();
        session.crossing = (**design).clone();
        session.run.alignment = c.alignments[a].clone();
        session.run.speed_kmh = c.speeds_kmh[s];
        session.vehicle.static_wheel_load_kn = c.static_loads_kn[l];
        session.run.friction = c.friction[f];
        session.vehicle.model = c.vehicles[v].model;
        let (base, wheel, vehicle) = (&c.session_dir, &c.wheels[w].profile, &c.vehicles[v].data);
        let result = catch_unwind(AssertUnwindSafe(|| {
            run_passage(shared, &session, base, wheel, vehicle, reference, weights)
        }));
        match result {
            Err(p) => Err((Outcome::Error, format!("panic: {}", panic_text(p)))),
            Ok(Err(e)) => Err((Outcome::Failed, e.to_string())),
            Ok(Ok((r, passage))) => {
                let series = c.outputs.series.then(|| passage.series.to_csv());
                Ok((r, series))
            }
        }
    }
}

impl Row {
    /// The row as the problem's evaluation (problem mode; what an optimiser reads back from a
    /// shard file): `ok` rows their objective and constraint values in row order (`null` as
    /// NaN), other rows a failure with their reason.
    pub fn evaluation(&self) -> Evaluation {
        if self.outcome != Outcome::Ok {
            return Evaluation::failure(self.reason.clone().unwrap_or_else(|| "failed".into()));
        }
        Evaluation::ok(
            self.objective.unwrap_or(f64::NAN),
            self.constraints
                .iter()
                .map(|c| c.value.unwrap_or(f64::NAN))
                .collect(),
        )
    }

    /// The row of a problem evaluation: objective, every constraint by name, or why it failed
    /// (a panic caught by `evaluate_checked` is an `error`).
    pub fn of_evaluation(run: &Run, inputs: RunInputs, e: &Evaluation, names: &[String]) -> Row {
        if let Some(why) = &e.failed {
            let outcome = if why.starts_with("evaluation panicked") {
                Outcome::Error
            } else {
                Outcome::Failed
            };
            return Row::failure(run, inputs, outcome, why.clone());
        }
        let mut row = Row::failure(run, inputs, Outcome::Ok, String::new());
        row.reason = None;
        row.objective = Named::finite(e.objective);
        row.constraints = names
            .iter()
            .zip(&e.constraints)
            .map(|(n, g)| Named::new(n, *g))
            .collect();
        row
    }
}
