//! The passages a design is judged by: a set of cases (wheel profile x track alignment), each
//! one moving-track passage, with the reference design's damage indices per case computed once
//! by the same model (Paper C eq. 14: objectives normalised by the reference, never typed in).
//! The cases of one design run in parallel (rayon).

use super::report::{Detail, IndexValue};
use super::ProblemError;
use crate::damage::objective::{objectives, Objectives};
use crate::damage::{evaluate, Indices};
use crate::design::CrossingDesign;
use crate::profile::{Profile, ProfileKind};
use crate::profile_io::{parse_profile, ReadOptions};
use crate::run::inputs::{self, damage_settings, impact_zone, SimulatedCrossing};
use crate::run::resolved::{input_key, prepare_design, resolve_sharing, InputKey};
use crate::session::Session;
use crate::sim::{Passage, PreparedCrossing, SimError};
use crate::vehicle::VehicleData;
use frogbench_models::units::{to_kn, to_mm, to_mpa};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The measured wheel that stands in for the HIT re-profiled wheel of Papers D and E (the
/// thesis' HIT profile is not published). Of the measured wheels in `profiles/measured/`,
/// `Car7216_0001r.whl` has the flange measures closest to a new S1002 (Sh 27.7, Sd 33.1,
/// qR 11.7 mm against 28, 32.5, 10.8), as Paper D 7 says of HIT ("relatively similar to the
/// new s1002 profile"), and like HIT in Paper D its impact comes earlier than S1002's on the
/// reference crossing (353 against 377 mm from TP).
pub const WORN_WHEEL_FILE: &str = "profiles/measured/Car7216_0001r.whl";
const WORN_WHEEL_TEXT: &str = include_str!("../../../../profiles/measured/Car7216_0001r.whl");

/// A wheel profile of a case set, with the label it has in results and scenarios.
#[derive(Debug, Clone)]
pub struct WheelCase {
    /// Label ("S1002", "HIT").
    pub label: String,
    /// The profile (tape-circle convention, m).
    pub profile: Profile,
}

impl WheelCase {
    /// The session's own wheel profile, labelled `label`.
    pub fn of_session(s: &Session, base: &Path, label: &str) -> Result<Self, ProblemError> {
        let profile =
            inputs::wheel_profile(s, base).map_err(|e| ProblemError::Input(e.to_string()))?;
        Ok(Self {
            label: label.into(),
            profile,
        })
    }

    /// The nominal new S1002 wheel (library).
    pub fn s1002() -> Result<Self, ProblemError> {
        let profile = crate::profile::s1002::profile(0.2e-3)
            .map_err(|e| ProblemError::Reference(format!("S1002: {e}")))?;
        Ok(Self {
            label: "S1002".into(),
            profile,
        })
    }

    /// The measured stand-in for the HIT wheel ([`WORN_WHEEL_FILE`], compiled in), labelled
    /// "HIT".
    pub fn hit() -> Result<Self, ProblemError> {
        let opts = ReadOptions {
            kind: Some(ProfileKind::Wheel),
            ..ReadOptions::default()
        };
        let profile = parse_profile(WORN_WHEEL_TEXT, WORN_WHEEL_FILE, None, &opts)
            .map_err(|e| ProblemError::Reference(e.to_string()))?;
        Ok(Self {
            label: "HIT".into(),
            profile,
        })
    }
}

/// One case: a wheel (index into the wheels) on a track alignment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Case {
    /// Index of the wheel.
    pub wheel: usize,
    /// Track alignment name ("ideal", "irr_1", ...).
    pub alignment: String,
}

/// The result of one case of one design.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// The damage indices.
    pub indices: Indices,
    /// Objective (weights of the set) and dynamic constraints against the reference of the
    /// same case.
    pub objectives: Objectives,
}

/// The values a problem normalises by, computed once from its reference design: the
/// reference's indices per case and, for problem III, its mean objective over the variances.
/// What a batch campaign carries to the array tasks that build the same problem again
/// (docs/campaigns.md, "The optimiser on Slurm"), so that they do not run the reference.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceValues {
    /// Problem III: the reference design's mean objective over the design variances.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust_mean: Option<f64>,
    /// The reference design's indices per case, in the case set's order.
    pub cases: Vec<Indices>,
}

/// How many passages a case set has run, its reference's included; shared by its clones (the
/// case set of a problem and of the problems built over it).
#[derive(Debug, Clone, Default)]
pub struct PassageCount(Arc<AtomicUsize>);

impl PassageCount {
    /// The passages run so far.
    pub fn get(&self) -> usize {
        self.0.load(Ordering::Relaxed)
    }

    fn add_one(&self) {
        self.0.fetch_add(1, Ordering::Relaxed);
    }
}

/// Cases with their reference indices.
#[derive(Debug, Clone)]
pub struct CaseSet {
    session: Session,
    base: PathBuf,
    vehicle: VehicleData,
    /// The wheels.
    pub wheels: Vec<WheelCase>,
    /// The cases, every wheel on every alignment, wheel slowest.
    pub cases: Vec<Case>,
    references: Vec<Indices>,
    weights: [f64; 2],
    inputs: InputKey,
    passages: PassageCount,
}

impl CaseSet {
    /// Every wheel on every alignment, with the passages of `session` (vehicle, track, run
    /// settings; its crossing is replaced per design), objective weights `[w1, w2]`, and the
    /// reference design `reference` run once per case, or, when `carried` is given, its
    /// indices per case taken from it (in case order, as [`Self::references`] of the same cases
    /// gave them): then no passage runs, and a number of them other than the number of cases is
    /// an input error.
    pub fn new(
        session: &Session,
        base: &Path,
        wheels: Vec<WheelCase>,
        alignments: &[String],
        weights: [f64; 2],
        reference: &CrossingDesign,
        carried: Option<Vec<Indices>>,
    ) -> Result<Self, ProblemError> {
        let mut set = Self::without_references(session, base, wheels, alignments, weights)?;
        set.references = match carried {
            Some(r) if r.len() != set.cases.len() => {
                return Err(ProblemError::Input(format!(
                    "reference.cases: expected the reference's indices of {} cases, found {}",
                    set.cases.len(),
                    r.len()
                )))
            }
            Some(r) => r,
            None => set.reference_indices(reference)?,
        };
        Ok(set)
    }

    /// The indices of `reference` in every case, each run once.
    fn reference_indices(&self, reference: &CrossingDesign) -> Result<Vec<Indices>, ProblemError> {
        let refs = self.run_all(reference, None);
        let mut references = Vec::with_capacity(refs.len());
        for (c, r) in self.cases.iter().zip(refs) {
            match r {
                Ok(r) => references.push(r.indices),
                Err(e) => {
                    let what = format!("{} on {}: {e}", self.wheels[c.wheel].label, c.alignment);
                    return Err(match e {
                        SimError::Input(_) => ProblemError::Input(what),
                        _ => ProblemError::Reference(what),
                    });
                }
            }
        }
        Ok(references)
    }

    /// The cases checked and the session cleaned for them; no reference yet.
    fn without_references(
        session: &Session,
        base: &Path,
        wheels: Vec<WheelCase>,
        alignments: &[String],
        weights: [f64; 2],
    ) -> Result<Self, ProblemError> {
        if !(weights.iter().all(|w| w.is_finite() && *w >= 0.0) && weights[0] + weights[1] > 0.0) {
            return Err(ProblemError::Input(format!(
                "weights {weights:?}: expected two numbers >= 0, not both 0"
            )));
        }
        if wheels.is_empty() || alignments.is_empty() {
            return Err(ProblemError::Input("no wheel or no alignment".into()));
        }
        // The key of the session as given, before any file is read for a passage.
        let inputs = input_key(session, base);
        let vehicle = inputs::vehicle_data(session, base)
            .map_err(|e| ProblemError::Input(format!("vehicle.file: {e}")))?;
        let mut s = session.clone();
        s.profiles.measured_crossing.clear();
        s.results = toml::Table::new();
        s.history.clear();
        let cases = (0..wheels.len())
            .flat_map(|w| {
                alignments.iter().map(move |a| Case {
                    wheel: w,
                    alignment: a.clone(),
                })
            })
            .collect();
        Ok(Self {
            session: s,
            base: base.to_path_buf(),
            vehicle,
            wheels,
            cases,
            references: Vec::new(),
            weights,
            inputs,
            passages: PassageCount::default(),
        })
    }

    /// The content key of the session and the files it names the case set was built from
    /// ([`input_key`]), taken before its reference ran.
    pub fn inputs(&self) -> InputKey {
        self.inputs
    }

    /// The reference's indices as values to carry (no robust mean); `None` when a case's
    /// reference derailed (a derailment is not carried, [`Indices`]).
    pub fn carried(&self) -> Option<ReferenceValues> {
        self.references
            .iter()
            .all(|r| r.derailment.is_none())
            .then(|| ReferenceValues {
                robust_mean: None,
                cases: self.references.clone(),
            })
    }

    /// The passages this case set (and its clones) ran so far, the reference's included.
    pub fn passage_count(&self) -> &PassageCount {
        &self.passages
    }

    /// The reference design's indices per case.
    pub fn references(&self) -> &[Indices] {
        &self.references
    }

    /// The objective weights `[w1, w2]`.
    pub fn weights(&self) -> [f64; 2] {
        self.weights
    }

    /// Runs the cases selected by `keep` for `design` in parallel; results in case order
    /// (`None` where not selected).
    pub fn run(
        &self,
        design: &CrossingDesign,
        keep: &(dyn Fn(&Case) -> bool + Sync),
    ) -> Vec<Option<Result<CaseResult, SimError>>> {
        let shared = self
            .cases
            .iter()
            .any(keep)
            .then(|| self.shared(design))
            .flatten();
        self.cases
            .par_iter()
            .enumerate()
            .map(|(k, c)| {
                keep(c)
                    .then(|| self.run_case(shared.as_ref(), design, k, Some(&self.references[k])))
            })
            .collect()
    }

    fn run_all(
        &self,
        design: &CrossingDesign,
        reference: Option<&Indices>,
    ) -> Vec<Result<CaseResult, SimError>> {
        let shared = self.shared(design);
        (0..self.cases.len())
            .into_par_iter()
            .map(|k| self.run_case(shared.as_ref(), design, k, reference))
            .collect()
    }

    /// The crossing of `design` prepared once for all cases; `None` when it cannot be (each
    /// case then prepares its own and reports why it failed).
    fn shared(&self, design: &CrossingDesign) -> Option<SharedCrossing> {
        SharedCrossing::new(&self.session, &self.base, design).ok()
    }

    /// One passage of `design` in case `k` (on `shared`, `design`'s prepared crossing, when
    /// given), normalised by `reference` (by itself if `None`).
    fn run_case(
        &self,
        shared: Option<&SharedCrossing>,
        design: &CrossingDesign,
        k: usize,
        reference: Option<&Indices>,
    ) -> Result<CaseResult, SimError> {
        let c = &self.cases[k];
        let mut s = self.session.clone();
        s.crossing = design.clone();
        s.run.alignment = c.alignment.clone();
        let wheel = &self.wheels[c.wheel].profile;
        self.passages.add_one();
        run_passage(
            shared,
            &s,
            &self.base,
            wheel,
            &self.vehicle,
            reference,
            self.weights,
        )
        .map(|(r, _)| r)
    }
}

/// One moving-track passage of session `s` (files relative to `base`) with the wheel profile
/// `wheel` and the vehicle data `vehicle` given, on `shared` when given (the crossing prepared
/// before for a session simulating the same design: the same passage without building and
/// tabulating the crossing again; another design is prepared afresh); its damage indices and
/// its objectives with weights `[w1, w2]` against `reference` (against itself if `None`); the
/// passage itself is returned too (its time series). The one passage of a case set and of a
/// campaign run.
pub fn run_passage(
    shared: Option<&SharedCrossing>,
    s: &Session,
    base: &Path,
    wheel: &Profile,
    vehicle: &VehicleData,
    reference: Option<&Indices>,
    weights: [f64; 2],
) -> Result<(CaseResult, Passage), SimError> {
    let prepared = match shared {
        Some(sh) => {
            resolve_sharing(s, base, &sh.crossing)?.prepare_on(&sh.tables, wheel, vehicle)?
        }
        None => inputs::prepare_with(s, base, wheel, vehicle)?,
    };
    let passage = prepared.run()?;
    let (indices, _) = evaluate(&passage, &damage_settings(s));
    let objectives = objectives(
        &indices,
        reference.unwrap_or(&indices),
        weights,
        impact_zone(s),
        prepared.geometry(),
    );
    Ok((
        CaseResult {
            indices,
            objectives,
        },
        passage,
    ))
}

/// What the passages over one parametric design share, prepared once: the design's crossing
/// (its geometry) and its rail bodies tabulated along the track. A passage run on it
/// ([`run_passage`]) is the passage it prepares from scratch, bit for bit.
#[derive(Clone)]
pub struct SharedCrossing {
    crossing: SimulatedCrossing,
    tables: PreparedCrossing,
}

impl SharedCrossing {
    /// The crossing of session `s` (files relative to `base`) with its design replaced by
    /// `design`, tabulated with `s`'s numerics ([`prepare_design`]).
    pub fn new(s: &Session, base: &Path, design: &CrossingDesign) -> Result<Self, SimError> {
        let (crossing, tables) = prepare_design(s, base, design)?;
        Ok(Self { crossing, tables })
    }
}

/// The value of the dynamic constraint `name` of `Objectives` (see `damage::objective`).
pub fn dynamic(o: &Objectives, name: &str) -> f64 {
    o.constraints
        .iter()
        .find(|c| c.name == name)
        .map_or(f64::INFINITY, |c| c.value)
}

impl CaseSet {
    /// The indices behind case `k`'s share of an evaluation (`frogbench evaluate`): the KS
    /// values the objective is made of beside the reference design's, the peaks, the impact
    /// and the dynamic constraints, labelled "wheel on alignment".
    pub fn detail(&self, k: usize, r: &CaseResult) -> Detail {
        let c = &self.cases[k];
        let (i, re) = (&r.indices, &self.references[k]);
        let mut values = vec![
            IndexValue::new(
                "KS S",
                "MPa",
                to_mpa(i.ks_pressure),
                Some(to_mpa(re.ks_pressure)),
            ),
            IndexValue::new("KS W", "N", i.ks_t_gamma, Some(re.ks_t_gamma)),
            IndexValue::new(
                "KS F",
                "kN",
                to_kn(i.ks_normal_force),
                Some(to_kn(re.ks_normal_force)),
            ),
            IndexValue::new(
                "max S",
                "MPa",
                to_mpa(i.max_pressure.0),
                Some(to_mpa(re.max_pressure.0)),
            ),
            IndexValue::new(
                "max F",
                "kN",
                to_kn(i.max_normal_force.0),
                Some(to_kn(re.max_normal_force.0)),
            ),
            IndexValue::new(
                "impact x",
                "mm",
                i.impact.map_or(f64::NAN, |p| to_mm(p.0)),
                Some(re.impact.map_or(f64::NAN, |p| to_mm(p.0))),
            ),
            IndexValue::new("S/S*", "", r.objectives.pressure_ratio, None),
            IndexValue::new("W/W*", "", r.objectives.t_gamma_ratio, None),
            IndexValue::new("objective", "", r.objectives.objective, Some(1.0)),
        ];
        values.extend(
            r.objectives
                .constraints
                .iter()
                .map(|g| IndexValue::new(&format!("g {}", g.name), "", g.value, None)),
        );
        Detail {
            case: format!("{} on {}", self.wheels[c.wheel].label, c.alignment),
            values,
        }
    }
}
