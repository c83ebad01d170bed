//! The crossing design as the study's files keep it (sessions, `profiles/crossings/`):
//! millimetres at this boundary, unit suffixes in the field names; its resolution into the
//! models' SI design ([`crate::geometry::ResolvedDesign`], module `resolve`), the constraints
//! on its design vector (module `constraints`), and the compiled-in reference designs of
//! `profiles/crossings/`.

mod constraints;
mod resolve;

pub use constraints::{constraints, constraints_on};
pub use resolve::DEFAULT_PROFILE_SPACING_MM;

use crate::geometry::{Crossing, GeometryError, Interpolation, RailName};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The reference designs shipped in `profiles/crossings/`: `(name, TOML text)`.
pub const REFERENCE_DESIGNS: [(&str, &str); 5] = [
    (
        "ref_1in15_semi_ellipse",
        include_str!("../../../../profiles/crossings/ref_1in15_semi_ellipse.toml"),
    ),
    (
        "ref_1in15_bspline",
        include_str!("../../../../profiles/crossings/ref_1in15_bspline.toml"),
    ),
    (
        "ref_1in9_bspline",
        include_str!("../../../../profiles/crossings/ref_1in9_bspline.toml"),
    ),
    (
        "ref_1in12_60e1_bspline",
        include_str!("../../../../profiles/crossings/ref_1in12_60e1_bspline.toml"),
    ),
    (
        "ref_1in9_25_56e1_bspline",
        include_str!("../../../../profiles/crossings/ref_1in9_25_56e1_bspline.toml"),
    ),
];

/// The reference design called `name` (see [`REFERENCE_DESIGNS`]).
pub fn reference_design(name: &str) -> Result<CrossingDesign, DesignError> {
    let (_, text) = REFERENCE_DESIGNS
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| DesignError::UnknownReference(name.to_string()))?;
    CrossingDesign::from_toml_str(text)
}

/// Why a crossing design could not be read, resolved or built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DesignError {
    /// A design variable or parameter is outside its bounds. `variable` is the name used in the
    /// design file (with its unit, e.g. `nose.a1_mm`); `value`, `lower`, `upper` in that unit.
    #[error(
        "{variable} = {} is outside its bounds [{}, {}]",
        crate::check::show(*.value),
        crate::check::show(*.lower),
        crate::check::show(*.upper)
    )]
    OutOfBounds {
        /// Field name as in the design file, with its unit suffix.
        variable: String,
        /// The value given.
        value: f64,
        /// Lower bound (same unit).
        lower: f64,
        /// Upper bound (same unit).
        upper: f64,
    },
    /// A parameter is not acceptable for another reason.
    #[error("{variable} = {}: {why}", crate::check::show(*.value))]
    Invalid {
        /// Field name as in the design file.
        variable: String,
        /// The value given.
        value: f64,
        /// What is wrong.
        why: String,
    },
    /// The nose height at a control section is given twice with different values: in the
    /// height table and by the nose design vector.
    #[error(
        "the nose height at section {section} is set twice: nose_height_mm.{key} = {table} and \
         {by} = {design}; remove nose_height_mm.{key}"
    )]
    HeightConflict {
        /// Control section (I, II, III, V, IV).
        section: &'static str,
        /// Key in the `nose_height_mm` table.
        key: &'static str,
        /// Value in the table, mm.
        table: f64,
        /// The design-vector field that sets it.
        by: &'static str,
        /// Value set by the design vector, mm.
        design: f64,
    },
    /// The design file could not be parsed.
    #[error("cannot read the crossing design: {0}")]
    Toml(String),
    /// A reference design name that does not exist.
    #[error("unknown reference design '{0}'")]
    UnknownReference(String),
    /// The resolved design's crossing could not be built.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
}

/// Nominal head width of `rail` at the gauge-point line, mm (EN 13674-1): the default end of
/// the nose is this times alpha from TP.
pub fn head_width_mm(rail: RailName) -> f64 {
    match rail {
        RailName::R54E1 => 70.0,
        RailName::R60E1 => 72.0,
        RailName::R56E1 => 69.85,
    }
}

/// The construction `interpolation` in words, e.g. `linear, profiles every 15 mm, cubic
/// through them`; `spacing_mm` is the thesis' profile spacing (mm), used by
/// [`Interpolation::Thesis`].
pub fn describe(interpolation: Interpolation, spacing_mm: f64) -> String {
    match interpolation {
        Interpolation::Thesis => {
            format!("linear, profiles every {spacing_mm} mm, cubic through them")
        }
        Interpolation::Linear => "linear".into(),
        Interpolation::Pchip => "PCHIP".into(),
    }
}

/// Positions of the control sections II, III, V, IV, mm from TP (section I is TP, x = 0).
/// Defaults: 10, 20, 40 and (head width) times alpha: 150, 300, 600, 1050 mm for 54E1 1:15.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ControlPositionsMm {
    /// Section II, mm (default 10 alpha).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ii: Option<f64>,
    /// Section III, mm (default 20 alpha).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iii: Option<f64>,
    /// Section V, mm (default 40 alpha; Paper E).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v: Option<f64>,
    /// Section IV, the end of the nose, mm (default head width times alpha: 70 alpha for 54E1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iv: Option<f64>,
}

/// Nose top heights at the control sections, mm above the line 14 mm below the nominal rail
/// top (so the nominal top is 14). Heights set by the nose design vector (semi-ellipse: II =
/// b1, III = b2; B-spline: III = h, V = h + t) must be left out. Defaults: I -14, II 4, III 9,
/// V on the straight line III-IV, IV 14 (fixed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct NoseHeightsMm {
    /// Section I (TP), mm; at most 0 (the nose has no width at the gauge line at TP).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub i: Option<f64>,
    /// Section II, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ii: Option<f64>,
    /// Section III, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iii: Option<f64>,
    /// Section V, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v: Option<f64>,
    /// Section IV, mm: the full rail head, fixed at 14.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iv: Option<f64>,
}

/// Raise `d` of the wing-rail top above the nominal rail top at the control sections, mm
/// (Paper D 5.3; 0 at the knuckle, where the wing rail leaves the closure rail). Default 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct WingRaiseMm {
    /// At section I (TP), mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub i: Option<f64>,
    /// At section II, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ii: Option<f64>,
    /// At section III, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iii: Option<f64>,
    /// At section V, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v: Option<f64>,
    /// At section IV, mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iv: Option<f64>,
}

/// The nose cross-section above the gauge line, with its design vector.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", deny_unknown_fields)]
pub enum NoseSection {
    /// Paper C 4: semi-ellipses with lateral semi-axis `a` and vertical semi-axis `b` at the
    /// control sections II (B, 10 alpha) and III (C, 20 alpha); design vector
    /// `[a1, b1, a2, b2]`, reference `[4, 4, 9, 9]` mm.
    #[serde(rename = "semi_ellipse")]
    SemiEllipse {
        /// Lateral semi-axis at section II, mm (2..13).
        a1_mm: f64,
        /// Vertical semi-axis (nose height) at section II, mm (2..14).
        b1_mm: f64,
        /// Lateral semi-axis at section III, mm (2..18).
        a2_mm: f64,
        /// Vertical semi-axis (nose height) at section III, mm (2..14).
        b2_mm: f64,
    },
    /// Papers D 4 and E 4: cubic B-spline with six control points, symmetric about the nose
    /// centre line; design vector `[h, t, lambda]`, reference `[9, 2, 1/3]`.
    #[serde(rename = "bspline")]
    BSpline {
        /// Nose height at section III, mm (5..14).
        h_mm: f64,
        /// Height increase from III to V (height at V is h + t), mm (0..6).
        t_mm: f64,
        /// Position of P3 on P-M, `|P P3| / |P M|` (-1/5..1).
        lambda: f64,
        /// Inclination of P0-P2, degrees (0..10); default atan(1/25) = 2.29 degrees, which puts
        /// P2 on the 1:25 line P0-P (Paper D Table D-2 base value 1/25).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        gamma_deg: Option<f64>,
    },
}

/// A parametric fixed common crossing, as written in a session or `profiles/crossings/` file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingDesign {
    /// A name for the design (free text).
    #[serde(default)]
    pub name: String,
    /// Crossing angle 1:alpha (9, 12, 15 in common use; 5..30 accepted).
    pub alpha: f64,
    /// The rail.
    #[serde(default)]
    pub rail: RailName,
    /// Rail inclination 1:n; 0 means upright (turnouts are often laid without inclination).
    #[serde(default)]
    pub inclination_one_in: f64,
    /// Flangeway between the nose and the wing rail at the gauge line, mm (20..80).
    pub flangeway_mm: f64,
    /// Knuckle (throat) position, mm from TP, negative: where the wing rail leaves the gauge
    /// line of the through route. Default `-alpha * flangeway_mm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knuckle_mm: Option<f64>,
    /// Construction of the crossing between control sections.
    #[serde(default)]
    pub interpolation: Interpolation,
    /// Spacing of the generated profiles of the thesis' construction, mm (default 15, Paper D
    /// Table D-1; 5..100). Each interval between control sections is divided into equal parts
    /// no longer than this; unused by `linear` and `pchip`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_spacing_mm: Option<f64>,
    /// Positions of the control sections, mm.
    #[serde(default)]
    pub control_x_mm: ControlPositionsMm,
    /// Nose heights at the control sections, mm above the gauge line.
    #[serde(default)]
    pub nose_height_mm: NoseHeightsMm,
    /// Wing-rail raise at the control sections, mm.
    #[serde(default)]
    pub wing_raise_mm: WingRaiseMm,
    /// The nose cross-section and its design vector.
    pub nose: NoseSection,
}

impl NoseSection {
    /// The design vector with its side limits: `(field name, value, lower, upper)`, in the
    /// field's unit (Paper C eq. 7; Paper E eq. 5).
    pub fn design_vector(&self) -> Vec<(&'static str, f64, f64, f64)> {
        // The side limits are the crossing's rows of the range table.
        let bounded = |name: &'static str, v: f64| {
            let (lo, hi) = crate::ranges::crossing_bounds(name);
            (name, v, lo, hi)
        };
        match *self {
            NoseSection::SemiEllipse {
                a1_mm,
                b1_mm,
                a2_mm,
                b2_mm,
            } => vec![
                bounded("nose.a1_mm", a1_mm),
                bounded("nose.b1_mm", b1_mm),
                bounded("nose.a2_mm", a2_mm),
                bounded("nose.b2_mm", b2_mm),
            ],
            NoseSection::BSpline {
                h_mm,
                t_mm,
                lambda,
                gamma_deg,
            } => {
                let mut v = vec![
                    bounded("nose.h_mm", h_mm),
                    bounded("nose.t_mm", t_mm),
                    bounded("nose.lambda", lambda),
                ];
                if let Some(g) = gamma_deg {
                    v.push(bounded("nose.gamma_deg", g));
                }
                v
            }
        }
    }

    /// Heights (mm) this design vector sets, as `(section index in x order, value, field)`.
    fn heights_set(&self) -> Vec<(usize, f64, &'static str)> {
        match *self {
            NoseSection::SemiEllipse { b1_mm, b2_mm, .. } => {
                vec![(1, b1_mm, "nose.b1_mm"), (2, b2_mm, "nose.b2_mm")]
            }
            NoseSection::BSpline { h_mm, t_mm, .. } => {
                vec![
                    (2, h_mm, "nose.h_mm"),
                    (3, h_mm + t_mm, "nose.h_mm + nose.t_mm"),
                ]
            }
        }
    }
}

impl CrossingDesign {
    /// Parses a design from TOML text (no validation; see [`CrossingDesign::resolve`]).
    pub fn from_toml_str(text: &str) -> Result<CrossingDesign, DesignError> {
        toml::from_str(text).map_err(|e| DesignError::Toml(e.to_string()))
    }

    /// The design as TOML text.
    pub fn to_toml_string(&self) -> Result<String, DesignError> {
        toml::to_string(self).map_err(|e| DesignError::Toml(e.to_string()))
    }

    /// This design built by the construction rules of `other` (its interpolation along the
    /// track and profile spacing): a reference compared with `other` must be built as it is,
    /// or the objective measures the construction instead of the design.
    pub fn built_like(&self, other: &CrossingDesign) -> CrossingDesign {
        CrossingDesign {
            interpolation: other.interpolation,
            profile_spacing_mm: other.profile_spacing_mm,
            ..self.clone()
        }
    }

    /// How this design is built along the track, in words ([`describe`]).
    pub fn construction(&self) -> String {
        describe(
            self.interpolation,
            self.profile_spacing_mm
                .unwrap_or(DEFAULT_PROFILE_SPACING_MM),
        )
    }

    /// The crossing of this design: resolved (side limits included) and built.
    pub fn crossing(&self) -> Result<Crossing, DesignError> {
        Ok(Crossing::from_resolved(self.resolve()?)?)
    }
}

#[cfg(test)]
mod tests;
