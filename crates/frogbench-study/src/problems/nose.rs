//! The nose design vector of problems I-III: which reference design a session means, the
//! design variables (SI: lengths in m) with the side limits of the papers, the crossing
//! design at a point, and the geometric constraints.

use super::passage::ReferenceValues;
use super::report::Detailed;
use super::{ModelProblem, ProblemError};
use crate::design::constraints;
use crate::design::{reference_design, CrossingDesign, NoseSection, REFERENCE_DESIGNS};
use crate::optim::{DesignVariable, Problem};
use crate::run::inputs::simulates_measured;
use crate::run::resolved::InputKey;
use crate::session::Session;
use frogbench_models::units::to_mm;

/// The nose parametrisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoseFamily {
    /// Paper C 4: semi-ellipses `[a1, b1, a2, b2]`.
    SemiEllipse,
    /// Papers D 4, E 4: B-spline `[h, t, lambda]`.
    BSpline,
}

impl NoseFamily {
    /// The family of a nose section.
    pub fn of(n: &NoseSection) -> Self {
        match n {
            NoseSection::SemiEllipse { .. } => Self::SemiEllipse,
            NoseSection::BSpline { .. } => Self::BSpline,
        }
    }

    /// The family's name ("semi-ellipse", "B-spline").
    pub fn name(self) -> &'static str {
        match self {
            Self::SemiEllipse => "semi-ellipse",
            Self::BSpline => "B-spline",
        }
    }
}

/// The design vector of one nose family on a template crossing, and its reference design.
#[derive(Debug, Clone)]
pub struct NoseDesign {
    family: NoseFamily,
    template: CrossingDesign,
    /// The reference design: where the thesis starts and what objectives are normalised by.
    pub reference: CrossingDesign,
}

fn same_frame(a: &CrossingDesign, b: &CrossingDesign) -> bool {
    a.alpha == b.alpha && a.rail == b.rail && a.inclination_one_in == b.inclination_one_in
}

impl NoseDesign {
    /// The design vector of `family` for `session`. The reference is `run.reference_design`
    /// when it names a design (which must be of the family); for "auto" the shipped reference
    /// of the family with the session's crossing angle, rail and inclination, else the
    /// session's own design if it is of the family; for "self" the session's design (of the
    /// family). The template (everything but the design vector) is the session's crossing if
    /// it is of the family, else the reference.
    pub fn from_session(s: &Session, family: NoseFamily) -> Result<Self, ProblemError> {
        let own = (NoseFamily::of(&s.crossing.nose) == family && !simulates_measured(s))
            .then(|| s.crossing.clone());
        let name = s.run.reference_design.as_str();
        let reference = match name {
            "self" => own.clone().ok_or_else(|| {
                ProblemError::Input(format!(
                    "run.reference_design = \"self\": the session's crossing is not a parametric {} nose",
                    family.name()
                ))
            })?,
            "auto" => REFERENCE_DESIGNS
                .iter()
                .filter_map(|(n, _)| reference_design(n).ok())
                .find(|d| NoseFamily::of(&d.nose) == family && same_frame(d, &s.crossing))
                .or_else(|| own.clone())
                .ok_or_else(|| {
                    ProblemError::Input(format!(
                        "run.reference_design = \"auto\": no {} reference design for 1:{} {} in profiles/crossings/; name one",
                        family.name(),
                        s.crossing.alpha,
                        s.crossing.rail.as_str()
                    ))
                })?,
            n => {
                let d = reference_design(n)
                    .map_err(|e| ProblemError::Input(format!("run.reference_design: {e}")))?;
                if NoseFamily::of(&d.nose) != family {
                    return Err(ProblemError::Input(format!(
                        "run.reference_design = {n:?} is not a {} design",
                        family.name()
                    )));
                }
                d
            }
        };
        // Reference and template are built by the session's construction rules
        // (interpolation along the track, profile spacing), also where the session's crossing
        // is of another family: like is compared with like.
        let template = own.unwrap_or_else(|| reference.built_like(&s.crossing));
        Ok(Self {
            family,
            reference: reference.built_like(&template),
            template,
        })
    }

    /// The family.
    pub fn family(&self) -> NoseFamily {
        self.family
    }

    /// The design variables, lengths in m, with the side limits of
    /// [`NoseSection::design_vector`] (Paper C eq. 7: a1 2-13, b1 2-14, a2 2-18, b2 2-14 mm;
    /// Paper E eq. 5: h 5-14 mm, t 0-6 mm, lambda -1/5-1). The B-spline's gamma is not a
    /// variable (Paper E keeps it).
    pub fn variables(&self) -> Vec<DesignVariable> {
        self.reference
            .nose
            .design_vector()
            .into_iter()
            .filter(|(f, ..)| *f != "nose.gamma_deg")
            .map(|(field, _, lo, hi)| {
                let name = field.trim_start_matches("nose.");
                match name.strip_suffix("_mm") {
                    Some(n) => DesignVariable::new(n, lo / 1e3, hi / 1e3, "m"),
                    None => DesignVariable::new(name, lo, hi, ""),
                }
            })
            .collect()
    }

    /// The reference design's variables (SI).
    pub fn reference_point(&self) -> Vec<f64> {
        self.point_of(&self.reference.nose)
    }

    /// The session's own design as a point (SI, clamped into the side limits), when the
    /// session's crossing is a parametric nose of this family (not a measured crossing).
    pub fn session_point(&self, s: &Session) -> Option<Vec<f64>> {
        self.exact_session_point(s).map(|x| {
            x.iter()
                .zip(self.variables())
                .map(|(&v, d)| v.clamp(d.lower, d.upper))
                .collect()
        })
    }

    /// [`Self::session_point`] as the session says it, not clamped (for scoring it).
    pub fn exact_session_point(&self, s: &Session) -> Option<Vec<f64>> {
        (NoseFamily::of(&s.crossing.nose) == self.family && !simulates_measured(s))
            .then(|| self.point_of(&s.crossing.nose))
    }

    fn point_of(&self, n: &NoseSection) -> Vec<f64> {
        n.design_vector()
            .into_iter()
            .filter(|(f, ..)| *f != "nose.gamma_deg")
            .map(|(f, v, ..)| if f.ends_with("_mm") { v / 1e3 } else { v })
            .collect()
    }

    /// The crossing design at `x` (SI): the template with the design vector set.
    pub fn design(&self, x: &[f64]) -> Result<CrossingDesign, ProblemError> {
        let n = self.variables().len();
        if x.len() != n {
            return Err(ProblemError::Input(format!(
                "{} design variables expected, {} given",
                n,
                x.len()
            )));
        }
        let mut d = self.template.clone();
        d.nose = match (self.family, d.nose) {
            (NoseFamily::SemiEllipse, _) => NoseSection::SemiEllipse {
                a1_mm: to_mm(x[0]),
                b1_mm: to_mm(x[1]),
                a2_mm: to_mm(x[2]),
                b2_mm: to_mm(x[3]),
            },
            (NoseFamily::BSpline, NoseSection::BSpline { gamma_deg, .. }) => NoseSection::BSpline {
                h_mm: to_mm(x[0]),
                t_mm: to_mm(x[1]),
                lambda: x[2],
                gamma_deg,
            },
            (NoseFamily::BSpline, _) => NoseSection::BSpline {
                h_mm: to_mm(x[0]),
                t_mm: to_mm(x[1]),
                lambda: x[2],
                gamma_deg: None,
            },
        };
        if d.name.is_empty() || d.name == self.reference.name {
            d.name = format!("{} (optimised)", self.reference.name);
        }
        Ok(d)
    }

    /// `session` with its crossing set to the design at `x` (a measured crossing is dropped,
    /// results cleared: they belong to the old design).
    pub fn apply(&self, session: &Session, x: &[f64]) -> Result<Session, ProblemError> {
        let mut s = session.clone();
        s.crossing = self.design(x)?;
        s.profiles.measured_crossing.clear();
        s.results = toml::Table::new();
        Ok(s)
    }
}

/// A problem whose design variables are a nose's ([`NoseDesign`]: problems I-III): its
/// reference point, the session's point and a point written back into a session are the
/// nose's. Every such problem is a [`ModelProblem`].
pub trait NoseProblem: Problem + Send {
    /// The nose the variables describe.
    fn nose(&self) -> &NoseDesign;
    /// The objective weights `[w1, w2]` of `w1 S/S* + w2 W/W*` the problem runs with.
    fn run_weights(&self) -> [f64; 2];
    /// The evaluation of `x` with the values behind it ([`ModelProblem::evaluate_detailed`]).
    fn detailed(&self, x: &[f64]) -> Detailed;
    /// [`ModelProblem::reference_values`].
    fn reference_values(&self) -> Option<(InputKey, ReferenceValues)>;
}

impl<P: NoseProblem> ModelProblem for P {
    fn objective_weights(&self) -> Option<[f64; 2]> {
        Some(self.run_weights())
    }

    fn reference_point(&self) -> Vec<f64> {
        self.nose().reference_point()
    }

    fn session_point(&self, session: &Session) -> Option<Vec<f64>> {
        self.nose().session_point(session)
    }

    fn exact_session_point(&self, session: &Session) -> Option<Vec<f64>> {
        self.nose().exact_session_point(session)
    }

    fn apply(&self, session: &Session, x: &[f64]) -> Result<Session, ProblemError> {
        self.nose().apply(session, x)
    }

    fn evaluate_detailed(&self, x: &[f64]) -> Detailed {
        self.detailed(x)
    }

    fn reference_values(&self) -> Option<(InputKey, ReferenceValues)> {
        NoseProblem::reference_values(self)
    }
}

/// The geometric constraints of a design ([`constraints`]) without the side limits (the
/// optimiser keeps those as bounds): `pairs` are `a1 <= a2` and `b1 <= b2` (semi-ellipse only,
/// kept apart: they are monomials that MAM fits exactly), `g_geo` the largest of the others
/// (monotone height profile, convex sections, flangeway >= 34 mm; 2 when the geometry cannot
/// be built), as Paper E's single g_geo.
pub fn geometric(design: &CrossingDesign) -> (Vec<f64>, f64) {
    let mut pairs = Vec::new();
    let mut g_geo = f64::NEG_INFINITY;
    for c in constraints(design) {
        if c.name.starts_with("nose.") {
            continue;
        }
        if c.name == "a1 <= a2" || c.name == "b1 <= b2" {
            pairs.push(c.value);
        } else {
            g_geo = g_geo.max(c.value);
        }
    }
    (pairs, g_geo)
}
