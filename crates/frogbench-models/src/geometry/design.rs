//! The crossing design as it is kept in session TOML files (millimetres at this boundary, unit
//! suffixes in the field names), its validation into SI values, and the compiled-in reference
//! designs of `profiles/crossings/`.

use super::GeometryError;
use serde::{Deserialize, Serialize};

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
pub fn reference_design(name: &str) -> Result<CrossingDesign, GeometryError> {
    let (_, text) = REFERENCE_DESIGNS
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| GeometryError::UnknownReference(name.to_string()))?;
    CrossingDesign::from_toml_str(text)
}

/// The rail the crossing is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum RailName {
    /// EN 13674-1 54E1 (UIC54), head 70 mm wide.
    #[default]
    #[serde(rename = "54E1")]
    R54E1,
    /// EN 13674-1 60E1 (UIC60), head 72 mm wide.
    #[serde(rename = "60E1")]
    R60E1,
    /// EN 13674-1 56E1 (BS 113A, the UK flat-bottom rail), head 69.85 mm wide.
    #[serde(rename = "56E1")]
    R56E1,
}

impl RailName {
    /// The name in the rail library.
    pub fn as_str(self) -> &'static str {
        match self {
            RailName::R54E1 => "54E1",
            RailName::R60E1 => "60E1",
            RailName::R56E1 => "56E1",
        }
    }

    /// Nominal head width at the gauge-point line, mm (EN 13674-1).
    pub fn head_width_mm(self) -> f64 {
        match self {
            RailName::R54E1 => 70.0,
            RailName::R60E1 => 72.0,
            RailName::R56E1 => 69.85,
        }
    }
}

/// How the crossing is built between the control sections along the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// The thesis' construction (the default): heights and section parameters linear between
    /// control sections, the blend towards the rail head linear between V and IV, profiles
    /// generated every `profile_spacing_mm` (15 mm, Paper D Table D-1) and the surface between
    /// them a cubic interpolating spline through those profiles (Paper C 4, Paper A's VI-Rail
    /// model). C2 along x.
    #[default]
    Thesis,
    /// Piecewise linear between the control sections, sections built at every x (C0 along x:
    /// slope breaks at the control sections).
    Linear,
    /// Shape-preserving cubic (PCHIP, Fritsch-Carlson) between the control sections, sections
    /// built at every x; C1 along x, no overshoot. An engineering choice: it lifts the nose
    /// above the linear chord between control sections (docs/geometry.md section 3).
    Pchip,
}

impl Interpolation {
    /// The construction in words, e.g. `linear, profiles every 15 mm, cubic through them`;
    /// `spacing_mm` is the thesis' profile spacing (mm), used by [`Interpolation::Thesis`].
    pub fn describe(self, spacing_mm: f64) -> String {
        match self {
            Interpolation::Thesis => {
                format!("linear, profiles every {spacing_mm} mm, cubic through them")
            }
            Interpolation::Linear => "linear".into(),
            Interpolation::Pchip => "PCHIP".into(),
        }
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
    pub(crate) fn heights_set(&self) -> Vec<(usize, f64, &'static str)> {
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
    pub fn from_toml_str(text: &str) -> Result<CrossingDesign, GeometryError> {
        toml::from_str(text).map_err(|e| GeometryError::Toml(e.to_string()))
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

    /// How this design is built along the track, in words ([`Interpolation::describe`]).
    pub fn construction(&self) -> String {
        self.interpolation.describe(
            self.profile_spacing_mm
                .unwrap_or(super::resolve::DEFAULT_PROFILE_SPACING_MM),
        )
    }

    /// The design as TOML text.
    pub fn to_toml_string(&self) -> Result<String, GeometryError> {
        toml::to_string(self).map_err(|e| GeometryError::Toml(e.to_string()))
    }
}
