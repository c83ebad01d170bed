//! The campaign file (`docs/campaigns.md`): TOML read with serde, every error naming the file,
//! the line and the key; every file it names (base session, design sessions, wheel profiles,
//! vehicle files) read up front and hashed into the campaign's checksum.

use super::CampaignError;
use crate::design::CrossingDesign;
use crate::fsutil::resolve;
use crate::optim::DesignVariable;
use crate::problems::elasticity::ElasticityVariant;
use crate::problems::nose::{NoseDesign, NoseFamily};
use crate::problems::passage::{ReferenceValues, WheelCase};
use crate::problems::ProblemKind;
use crate::run::resolved::InputKey;
use crate::session::{key_line, line_at, physical_range, Session};
use crate::vehicle::{VehicleData, VehicleKind};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// What a run is.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    /// One moving-track passage per run, objectives with the base session's weights against
    /// the reference design's run of the same case.
    Passage {
        /// `[w1, w2]` of `w1 S/S* + w2 W/W*` (`run.objective_weights` of the base session).
        weights: [f64; 2],
    },
    /// One evaluation of a thesis problem per design (`[problem]`), built once per process.
    Problem {
        /// The problem.
        kind: ProblemKind,
        /// Problem IV's variables.
        variant: ElasticityVariant,
        /// `[w1, w2]`, or the problem's default.
        weights: Option<[f64; 2]>,
        /// The reference values computed by the process that wrote the campaign
        /// (`[problem.reference]`), if it carries them.
        reference: Option<Box<CarriedReference>>,
    },
}

/// The reference values a problem campaign carries (`[problem.reference]`: what the
/// optimiser's batches on Slurm are written with), so that its runs build the problem without
/// running the reference design; used only while `key` is the key of the campaign's problem
/// on its base session and files now ([`crate::problems::reference_key`]).
#[derive(Debug, Clone, PartialEq)]
pub struct CarriedReference {
    /// The key of what the values were computed from.
    pub key: InputKey,
    /// The values.
    pub values: ReferenceValues,
    /// 1-based line of `problem.reference.key` in the campaign file.
    pub line: usize,
}

/// The `[problem]` table of a campaign file as TOML text: problem `kind` (with `variant` for
/// problem IV), the `weights` when given, and the reference values `reference` with their key
/// when given (`[problem.reference]`; floats written so that they read back bit for bit).
pub fn problem_table(
    kind: ProblemKind,
    variant: ElasticityVariant,
    weights: Option<[f64; 2]>,
    reference: Option<(InputKey, &ReferenceValues)>,
) -> Result<String, String> {
    #[derive(Serialize)]
    struct Table<'a> {
        problem: Section<'a>,
    }
    #[derive(Serialize)]
    struct Section<'a> {
        name: &'static str,
        #[serde(skip_serializing_if = "Option::is_none")]
        variant: Option<String>,
        #[serde(skip_serializing_if = "Option::is_none")]
        weights: Option<[f64; 2]>,
        #[serde(skip_serializing_if = "Option::is_none")]
        reference: Option<RefSection<'a>>,
    }
    #[derive(Serialize)]
    struct RefSection<'a> {
        key: String,
        #[serde(skip_serializing_if = "Option::is_none")]
        robust_mean: Option<f64>,
        cases: &'a [crate::damage::Indices],
    }
    let t = Table {
        problem: Section {
            name: kind.name(),
            variant: (kind == ProblemKind::Elasticity).then(|| variant.to_string()),
            weights,
            reference: reference.map(|(key, r)| RefSection {
                key: format!("{:016x}", key.0),
                robust_mean: r.robust_mean,
                cases: &r.cases,
            }),
        },
    };
    toml::to_string(&t).map_err(|e| format!("[problem]: {e}"))
}

/// What a design of the designs axis is.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignKind {
    /// A crossing design (passage mode).
    Crossing(Box<CrossingDesign>),
    /// A point of the problem (problem mode), in the units `frogbench optimise` prints (mm for
    /// lengths); `None`: the problem's reference point.
    Point(Option<Vec<f64>>),
    /// A point of the problem (problem mode) in SI units (m for lengths), used exactly as
    /// given: `x = [...]` (what `optimise --executor slurm` writes) or a session design.
    Exact(Vec<f64>),
}

/// One design of the campaign (index 0: the implicit reference design).
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// Label in results ("reference", a session file name, `bspline[8, 2, 0.5]`).
    pub label: String,
    /// The design variables' values given, in edge units (mm for lengths), if any.
    pub values: Option<Vec<f64>>,
    /// The design.
    pub kind: DesignKind,
}

/// A vehicle of the vehicles axis.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleAxis {
    /// Label (the model name or the file as written).
    pub label: String,
    /// The configuration (`vehicle.model`).
    pub model: VehicleKind,
    /// The vehicle data.
    pub data: VehicleData,
}

/// What the result rows hold (`[outputs]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Outputs {
    /// Every damage index (passage mode).
    pub indices: bool,
    /// The objective and the constraints.
    pub objectives: bool,
    /// Each run's time series as CSV under `<results>/series/` (passage mode).
    pub series: bool,
}

impl Default for Outputs {
    fn default() -> Self {
        Self {
            indices: true,
            objectives: true,
            series: false,
        }
    }
}

/// A campaign read and checked.
#[derive(Debug, Clone)]
pub struct Campaign {
    /// The campaign file.
    pub file: PathBuf,
    /// Its file name (recorded in result files: results of another campaign are refused).
    pub name: String,
    /// `fsutil::checksum` over the campaign file's bytes and those of every file it names.
    pub checksum: String,
    /// The base session (results and history cleared; a session with a measured crossing is
    /// refused).
    pub session: Session,
    /// The folder the base session's relative paths start from.
    pub session_dir: PathBuf,
    /// The results folder.
    pub results_dir: PathBuf,
    /// Passage or problem mode.
    pub mode: Mode,
    /// The designs; `designs[0]` is the reference design.
    pub designs: Vec<Design>,
    /// The wheel profiles.
    pub wheels: Vec<WheelCase>,
    /// The track alignments.
    pub alignments: Vec<String>,
    /// Speeds, km/h.
    pub speeds_kmh: Vec<f64>,
    /// Static wheel loads, kN.
    pub static_loads_kn: Vec<f64>,
    /// Friction coefficients.
    pub friction: Vec<f64>,
    /// Vehicles.
    pub vehicles: Vec<VehicleAxis>,
    /// What rows hold.
    pub outputs: Outputs,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    base_session: Option<String>,
    results: Option<String>,
    #[serde(default)]
    axes: RawAxes,
    #[serde(default)]
    outputs: Outputs,
    problem: Option<RawProblem>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawAxes {
    designs: Option<Vec<RawDesign>>,
    wheels: Option<Vec<toml::Value>>,
    alignments: Option<Vec<String>>,
    speeds_kmh: Option<Vec<f64>>,
    static_loads_kn: Option<Vec<f64>>,
    friction: Option<Vec<f64>>,
    vehicles: Option<Vec<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDesign {
    pub(super) session: Option<String>,
    pub(super) problem: Option<String>,
    pub(super) values: Option<Vec<f64>>,
    pub(super) x: Option<Vec<f64>>,
    pub(super) label: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawProblem {
    name: String,
    weights: Option<Vec<f64>>,
    variant: Option<String>,
    reference: Option<RawReference>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawReference {
    key: String,
    robust_mean: Option<f64>,
    cases: Vec<crate::damage::Indices>,
}

/// The reading context: the file, its text and folder, the checksum of the bytes hashed so
/// far (streamed: no file's bytes are kept once hashed).
pub(super) struct Ctx<'a> {
    file: String,
    text: &'a str,
    dir: PathBuf,
    hashed: crate::fsutil::Fnv1a,
}

impl Ctx<'_> {
    pub(super) fn bad(&self, key: &str, why: impl std::fmt::Display) -> CampaignError {
        CampaignError::Input {
            file: self.file.clone(),
            line: key_line(self.text, key),
            key: key.to_string(),
            why: why.to_string(),
        }
    }

    /// Reads `rel` (relative to the campaign's folder) and hashes its name and bytes.
    pub(super) fn read(
        &mut self,
        key: &str,
        rel: &str,
    ) -> Result<(PathBuf, Vec<u8>), CampaignError> {
        let path = resolve(&self.dir, rel);
        let bytes = crate::fsutil::read::read_bytes(&path, crate::fsutil::read::CAMPAIGN_INPUT)
            .map_err(|e| self.bad(key, format!("{}: {e}", path.display())))?;
        self.hash(rel, &bytes);
        Ok((path, bytes))
    }

    /// Hashes `name`, a zero byte, `bytes` and a zero byte after what was hashed so far.
    pub(super) fn hash(&mut self, name: &str, bytes: &[u8]) {
        for part in [name.as_bytes(), &[0], bytes, &[0]] {
            self.hashed.update(part);
        }
    }

    pub(super) fn dir(&self) -> &Path {
        &self.dir
    }
}

fn text_of(ctx: &Ctx, key: &str, path: &Path, bytes: Vec<u8>) -> Result<String, CampaignError> {
    String::from_utf8(bytes)
        .map_err(|_| ctx.bad(key, format!("{}: not UTF-8 text", path.display())))
}

/// The factor from a design variable's SI value to the edge unit (mm for lengths).
pub fn edge_factor(v: &DesignVariable) -> f64 {
    frogbench_models::units::edge_unit(&v.unit).0
}

/// `values` (edge units) as SI values of `vars`, checked against their count and bounds;
/// errors say what was expected.
pub fn point_of(vars: &[DesignVariable], values: &[f64]) -> Result<Vec<f64>, String> {
    if values.len() != vars.len() {
        let names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        return Err(format!(
            "expected {} values [{}], found {}",
            vars.len(),
            names.join(", "),
            values.len()
        ));
    }
    vars.iter()
        .zip(values)
        .map(|(v, &e)| {
            let k = edge_factor(v);
            let x = e / k;
            if x.is_finite() && x >= v.lower && x <= v.upper {
                Ok(x)
            } else {
                let unit = frogbench_models::units::edge_unit(&v.unit).1;
                Err(format!(
                    "{} = {}: expected {}..={} {unit}",
                    v.name,
                    crate::check::show(e),
                    crate::check::show(v.lower * k),
                    crate::check::show(v.upper * k)
                ))
            }
        })
        .collect()
}

fn family_of(kind: ProblemKind) -> Option<NoseFamily> {
    match kind {
        ProblemKind::SemiEllipse => Some(NoseFamily::SemiEllipse),
        ProblemKind::Bspline | ProblemKind::Robust => Some(NoseFamily::BSpline),
        _ => None,
    }
}

impl Campaign {
    /// Reads and checks the campaign file `path` and every file it names.
    pub fn load(path: &Path) -> Result<Campaign, CampaignError> {
        let file = path.display().to_string();
        let bytes =
            crate::fsutil::read::read_bytes(path, crate::fsutil::read::CAMPAIGN).map_err(|e| {
                CampaignError::Input {
                    file: file.clone(),
                    line: 0,
                    key: "(file)".into(),
                    why: e.to_string(),
                }
            })?;
        let text = String::from_utf8(bytes).map_err(|_| CampaignError::Input {
            file: file.clone(),
            line: 0,
            key: "(file)".into(),
            why: "not UTF-8 text".into(),
        })?;
        let dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf();
        let mut ctx = Ctx {
            file,
            text: &text,
            dir,
            hashed: {
                let mut h = crate::fsutil::Fnv1a::new();
                h.update(text.as_bytes());
                h
            },
        };
        let raw = parse_raw(&ctx)?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "campaign".into());
        let results_dir = match &raw.results {
            Some(r) => resolve(&ctx.dir, r),
            None => ctx.dir.join(format!("{stem}.results")),
        };
        let (session, session_dir) = base_session(&mut ctx, raw.base_session.as_deref())?;
        let mode = mode_of(&ctx, raw.problem.as_ref(), &session)?;
        let axes = raw.axes;
        if matches!(mode, Mode::Problem { .. }) {
            let others = [
                ("wheels", axes.wheels.is_some()),
                ("alignments", axes.alignments.is_some()),
                ("speeds_kmh", axes.speeds_kmh.is_some()),
                ("static_loads_kn", axes.static_loads_kn.is_some()),
                ("friction", axes.friction.is_some()),
                ("vehicles", axes.vehicles.is_some()),
            ];
            if let Some((k, _)) = others.iter().find(|(_, given)| *given) {
                return Err(ctx.bad(
                    &format!("axes.{k}"),
                    "a [problem] campaign takes only the designs axis (the problem fixes its own cases)",
                ));
            }
        }
        let designs = super::axes::designs(&mut ctx, axes.designs, &session, &mode)?;
        let wheels = super::axes::wheels(&mut ctx, axes.wheels, &session, &session_dir)?;
        let alignments = super::axes::alignments(&ctx, axes.alignments, &session, &session_dir)?;
        let number = |key: &str, session_key: &str, v: Option<Vec<f64>>, own: f64| {
            let Some(v) = v else { return Ok(vec![own]) };
            let key = format!("axes.{key}");
            if v.is_empty() {
                return Err(ctx.bad(&key, "expected a non-empty list"));
            }
            let (lo, hi) = physical_range(session_key).unwrap_or((f64::MIN, f64::MAX));
            for (i, x) in v.iter().enumerate() {
                let k = format!("{key}[{i}]");
                crate::check::in_range(&k, *x, lo, hi).map_err(|e| ctx.bad(&k, e.why()))?;
            }
            Ok(v)
        };
        let speeds_kmh = number(
            "speeds_kmh",
            "run.speed_kmh",
            axes.speeds_kmh,
            session.run.speed_kmh,
        )?;
        let static_loads_kn = number(
            "static_loads_kn",
            "vehicle.static_wheel_load_kn",
            axes.static_loads_kn,
            session.vehicle.static_wheel_load_kn,
        )?;
        let friction = number(
            "friction",
            "run.friction",
            axes.friction,
            session.run.friction,
        )?;
        let vehicles = super::axes::vehicles(&mut ctx, axes.vehicles, &session, &session_dir)?;
        hash_session_files(&mut ctx, &session, &session_dir, &alignments);
        Ok(Campaign {
            file: path.to_path_buf(),
            name: path
                .file_name()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            checksum: ctx.hashed.finish(),
            session,
            session_dir,
            results_dir,
            mode,
            designs,
            wheels,
            alignments,
            speeds_kmh,
            static_loads_kn,
            friction,
            vehicles,
            outputs: raw.outputs,
        })
    }
}

fn parse_raw(ctx: &Ctx) -> Result<Raw, CampaignError> {
    let de = toml::Deserializer::new(ctx.text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let key = e.path().to_string();
        let inner = e.into_inner();
        let line = inner.span().map_or(0, |s| line_at(ctx.text, s.start));
        CampaignError::Input {
            file: ctx.file.clone(),
            line,
            key: if key == "." {
                "(top level)".into()
            } else {
                key
            },
            why: inner.message().trim().to_string(),
        }
    })
}

fn base_session(ctx: &mut Ctx, rel: Option<&str>) -> Result<(Session, PathBuf), CampaignError> {
    let (mut s, dir) = match rel {
        None => (Session::default_session(), ctx.dir.clone()),
        Some(rel) => {
            let (path, bytes) = ctx.read("base_session", rel)?;
            let text = text_of(ctx, "base_session", &path, bytes)?;
            let s = Session::parse(&text, &path.display().to_string())
                .map_err(|e| ctx.bad("base_session", e))?;
            let dir = path
                .parent()
                .filter(|d| !d.as_os_str().is_empty())
                .unwrap_or(Path::new("."))
                .to_path_buf();
            (s, dir)
        }
    };
    // Every run of a campaign is a parametric design built on the base session's crossing: a
    // measured crossing there would not be what the campaign runs.
    if crate::run::inputs::simulates_measured(&s) {
        return Err(ctx.bad(
            "base_session",
            "the session simulates a measured crossing (profiles.measured_crossing), and a \
             campaign runs parametric designs: remove it (or name it in profiles.grind_from)",
        ));
    }
    s.results = toml::Table::new();
    s.history.clear();
    Ok((s, dir))
}

fn mode_of(ctx: &Ctx, p: Option<&RawProblem>, s: &Session) -> Result<Mode, CampaignError> {
    let Some(p) = p else {
        return Ok(Mode::Passage {
            weights: s.run.objective_weights,
        });
    };
    let kind: ProblemKind = p.name.parse().map_err(|e| ctx.bad("problem.name", e))?;
    if kind == ProblemKind::GrindFit {
        return Err(ctx.bad(
            "problem.name",
            "expected semi-ellipse, bspline, robust or elasticity (the grinding fit is no campaign)",
        ));
    }
    let variant = match &p.variant {
        None => ElasticityVariant::HomogeneousPads,
        Some(v) if kind == ProblemKind::Elasticity => {
            v.parse().map_err(|e| ctx.bad("problem.variant", e))?
        }
        Some(_) => return Err(ctx.bad("problem.variant", "only problem elasticity has variants")),
    };
    let weights = match p.weights.as_deref() {
        None => None,
        Some(&[a, b]) if a.is_finite() && b.is_finite() && a >= 0.0 && b >= 0.0 && a + b > 0.0 => {
            if kind == ProblemKind::Elasticity {
                return Err(ctx.bad("problem.weights", "problem IV has Paper B's fixed weights"));
            }
            Some([a, b])
        }
        Some(_) => {
            return Err(ctx.bad(
                "problem.weights",
                "expected two numbers [w1, w2] >= 0, not both 0",
            ))
        }
    };
    let reference = match &p.reference {
        None => None,
        Some(r) => Some(Box::new(carried(ctx, kind, r)?)),
    };
    Ok(Mode::Problem {
        kind,
        variant,
        weights,
        reference,
    })
}

/// `[problem.reference]` read: its key of 16 hex digits, the values as written.
fn carried(
    ctx: &Ctx,
    kind: ProblemKind,
    r: &RawReference,
) -> Result<CarriedReference, CampaignError> {
    if family_of(kind).is_none() {
        return Err(ctx.bad(
            "problem.reference",
            format!("problem {kind} has no passage reference to carry"),
        ));
    }
    let key = "problem.reference.key";
    let hex = r.key.len() == 16 && r.key.bytes().all(|b| b.is_ascii_hexdigit());
    let k = u64::from_str_radix(&r.key, 16)
        .ok()
        .filter(|_| hex)
        .ok_or_else(|| ctx.bad(key, format!("{:?}: expected 16 hex digits", r.key)))?;
    Ok(CarriedReference {
        key: InputKey(k),
        values: ReferenceValues {
            robust_mean: r.robust_mean,
            cases: r.cases.clone(),
        },
        line: key_line(ctx.text, key),
    })
}

/// The nose family of a problem kind, if it is one of the nose problems (I-III).
pub(super) fn nose_family(kind: ProblemKind) -> Option<NoseFamily> {
    family_of(kind)
}

/// The reference design's nose vector of the base session in `family`.
pub(super) fn nose_design(
    ctx: &Ctx,
    s: &Session,
    family: NoseFamily,
    key: &str,
) -> Result<NoseDesign, CampaignError> {
    NoseDesign::from_session(s, family).map_err(|e| ctx.bad(key, e))
}

/// Reads a design session `rel` (relative to the campaign's folder).
pub(super) fn design_session(
    ctx: &mut Ctx,
    key: &str,
    rel: &str,
) -> Result<Session, CampaignError> {
    let (path, bytes) = ctx.read(key, rel)?;
    let text = text_of(ctx, key, &path, bytes)?;
    Session::parse(&text, &path.display().to_string()).map_err(|e| ctx.bad(key, e))
}

/// Hashes the data files the base session names (wheel and rail profiles, vehicle, track and
/// FE case files) and alignment files, so that a change to any of them changes the checksum;
/// built-in names (`virm`, a library profile, `ideal`) are not files and hash nothing. Files
/// that cannot be read here are the passages' errors to report.
fn hash_session_files(ctx: &mut Ctx, s: &Session, dir: &Path, alignments: &[String]) {
    let p = &s.profiles;
    let named = [p.wheel.path.as_deref(), p.rail.path.as_deref()]
        .into_iter()
        .flatten()
        .chain([
            s.vehicle.file.as_str(),
            s.track.file.as_str(),
            s.track.fe_case.as_str(),
        ])
        .chain(alignments.iter().map(String::as_str));
    for rel in named.filter(|r| !r.is_empty()) {
        let path = resolve(dir, rel);
        if path.is_file() {
            if let Ok(bytes) =
                crate::fsutil::read::read_bytes(&path, crate::fsutil::read::CAMPAIGN_INPUT)
            {
                ctx.hash(rel, &bytes);
            }
        }
    }
}

/// Reads a text file `rel` (relative to the campaign's folder), hashed.
pub(super) fn read_text(
    ctx: &mut Ctx,
    key: &str,
    rel: &str,
) -> Result<(PathBuf, String), CampaignError> {
    let (path, bytes) = ctx.read(key, rel)?;
    let text = text_of(ctx, key, &path, bytes)?;
    Ok((path, text))
}
