//! The kinds of a parametric crossing design that are not numbers: the rail it is made of and
//! its construction along the track. The design's numbers, in SI, are [`ResolvedDesign`]
//! (module `resolve`); the study layer reads them from its files and resolves them.
//!
//! [`ResolvedDesign`]: super::ResolvedDesign

use serde::{Deserialize, Serialize};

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
}

/// How the crossing is built between the control sections along the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// The thesis' construction (the default): heights and section parameters linear between
    /// control sections, the blend towards the rail head linear between V and IV, profiles
    /// generated every profile spacing (15 mm, Paper D Table D-1) and the surface between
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
