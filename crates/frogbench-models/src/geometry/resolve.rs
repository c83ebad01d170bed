//! A parametric crossing design in SI with every default filled in: what the crossing is built
//! from ([`super::Crossing::new`]) and its geometric constraints are checked on
//! ([`super::check`]). The study layer resolves it from the design its files hold.

use super::design::{Interpolation, RailName};

/// The nose cross-section parameters in SI (the heights are the design's `heights`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ResolvedSection {
    /// Semi-ellipse lateral semi-axes at sections II and III, m.
    SemiEllipse {
        /// At section II, m.
        a1: f64,
        /// At section III, m.
        a2: f64,
    },
    /// B-spline shape parameters.
    BSpline {
        /// `|P P3| / |P M|` (dimensionless).
        lambda: f64,
        /// Tangent of the inclination of P0-P2 (dimensionless).
        tan_gamma: f64,
    },
}

/// A design in SI units with every default filled in. Arrays over the control sections are in
/// the order of increasing x: I, II, III, V, IV.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedDesign {
    /// The design's name.
    pub name: String,
    /// Crossing angle 1:alpha.
    pub alpha: f64,
    /// The rail.
    pub rail: RailName,
    /// Rail inclination, rad (0 upright).
    pub inclination: f64,
    /// Flangeway, m.
    pub flangeway: f64,
    /// Knuckle position, m (negative).
    pub knuckle: f64,
    /// Construction along the track.
    pub interpolation: Interpolation,
    /// Spacing of the generated profiles of the thesis' construction, m (at most; each
    /// interval between control sections is divided into equal parts).
    pub profile_spacing: f64,
    /// Control-section positions I, II, III, V, IV, m from TP.
    pub x_sections: [f64; 5],
    /// Nose top above the gauge line at I, II, III, V, IV, m.
    pub heights: [f64; 5],
    /// Wing-rail raise at I, II, III, V, IV, m.
    pub wing_raise: [f64; 5],
    /// Cross-section parameters.
    pub section: ResolvedSection,
}

/// Names of the control sections in x order.
pub const SECTION_NAMES: [&str; 5] = ["I", "II", "III", "V", "IV"];
