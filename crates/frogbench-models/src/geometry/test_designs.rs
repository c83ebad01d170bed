//! The reference designs of `profiles/crossings/` in SI, for the models' own tests (the study
//! layer reads and resolves those files). Each value is the file's millimetre value times
//! `1e-3`, as the study layer converts it, and every default the one it fills in. The study
//! layer's tests (feature `test-designs`) check that each equals its file's resolution, and
//! its tests of the models on measured slices read from files use [`chord_lengths`].

use super::design::{Interpolation, RailName};
use super::resolve::{ResolvedDesign, ResolvedSection};
use super::GeometryError;
use crate::profile::rail::inclination_one_in;

/// The B-spline reference section `[h, t, lambda] = [9, 2, 1/3]` (Paper E), gamma by default.
const BSPLINE: ResolvedSection = ResolvedSection::BSpline {
    lambda: 0.333_333_333_333_333_3,
    tan_gamma: 1.0 / 25.0,
};

/// A design in SI from its file's numbers in mm: `x_mm` the control sections II, III, V, IV,
/// `h_mm` the nose heights I-IV, `raise_mm` the wing raise, `knuckle_mm` the knuckle.
#[allow(clippy::too_many_arguments)]
fn design(
    name: &str,
    alpha: f64,
    rail: RailName,
    one_in: f64,
    flangeway_mm: f64,
    knuckle_mm: Option<f64>,
    x_mm: [f64; 4],
    h_mm: [f64; 5],
    raise_mm: [f64; 5],
    section: ResolvedSection,
) -> ResolvedDesign {
    let xs = [0.0, x_mm[0], x_mm[1], x_mm[2], x_mm[3]];
    ResolvedDesign {
        name: name.into(),
        alpha,
        rail,
        inclination: inclination_one_in(one_in),
        flangeway: flangeway_mm * 1e-3,
        knuckle: knuckle_mm.unwrap_or(-alpha * flangeway_mm) * 1e-3,
        interpolation: Interpolation::Thesis,
        profile_spacing: 15.0 * 1e-3,
        x_sections: xs.map(|v| v * 1e-3),
        heights: h_mm.map(|v| v * 1e-3),
        wing_raise: raise_mm.map(|v| v * 1e-3),
        section,
    }
}

/// The reference design `name` of `profiles/crossings/` in SI.
pub fn reference_design(name: &str) -> Result<ResolvedDesign, GeometryError> {
    let flat = [0.0; 5];
    let heights = [-14.0, 4.0, 9.0, 11.0, 14.0];
    Ok(match name {
        "ref_1in15_bspline" => design(
            name,
            15.0,
            RailName::R54E1,
            0.0,
            42.0,
            None,
            [150.0, 300.0, 600.0, 1050.0],
            heights,
            flat,
            BSPLINE,
        ),
        "ref_1in15_semi_ellipse" => design(
            name,
            15.0,
            RailName::R54E1,
            0.0,
            42.0,
            None,
            [150.0, 300.0, 600.0, 1050.0],
            heights,
            flat,
            ResolvedSection::SemiEllipse {
                a1: 4.0 * 1e-3,
                a2: 9.0 * 1e-3,
            },
        ),
        "ref_1in9_bspline" => design(
            name,
            9.0,
            RailName::R54E1,
            0.0,
            42.0,
            None,
            [90.0, 180.0, 360.0, 630.0],
            heights,
            flat,
            BSPLINE,
        ),
        "ref_1in12_60e1_bspline" => design(
            name,
            12.0,
            RailName::R60E1,
            40.0,
            42.0,
            None,
            [120.0, 240.0, 480.0, 864.0],
            heights,
            flat,
            BSPLINE,
        ),
        "ref_1in9_25_56e1_bspline" => design(
            name,
            9.223,
            RailName::R56E1,
            0.0,
            41.41,
            Some(-470.8),
            [92.23, 184.46, 368.92, 648.2],
            heights,
            [3.16, 3.35, 3.35, 3.35, 3.30],
            BSPLINE,
        ),
        _ => {
            return Err(GeometryError::Invalid {
                variable: name.into(),
                value: f64::NAN,
                why: "not a reference design of the models' tests".into(),
            })
        }
    })
}

/// `d` with the B-spline section `[h, t, lambda]` (mm, mm, -): the heights at III and V are
/// `h` and `h + t`, gamma its default.
pub fn with_bspline(mut d: ResolvedDesign, h_mm: f64, t_mm: f64, lambda: f64) -> ResolvedDesign {
    d.heights[2] = h_mm * 1e-3;
    d.heights[3] = (h_mm + t_mm) * 1e-3;
    d.section = ResolvedSection::BSpline {
        lambda,
        tan_gamma: 1.0 / 25.0,
    };
    d
}

/// `d` with the semi-ellipse section `[a1, b1, a2, b2]` (mm): the heights at II and III are
/// `b1` and `b2`, the one at V on the straight line from III to IV.
#[cfg(test)]
pub(crate) fn with_semi_ellipse(
    mut d: ResolvedDesign,
    [a1, b1, a2, b2]: [f64; 4],
) -> ResolvedDesign {
    let (x, h) = (d.x_sections.map(|v| v * 1e3), d.heights.map(|v| v * 1e3));
    d.heights[1] = b1 * 1e-3;
    d.heights[2] = b2 * 1e-3;
    d.heights[3] = (b2 + (h[4] - b2) * (x[3] - x[2]) / (x[4] - x[2])) * 1e-3;
    d.section = ResolvedSection::SemiEllipse {
        a1: a1 * 1e-3,
        a2: a2 * 1e-3,
    };
    d
}

/// Summed chord length at each point of a polyline, m: the measure along a slice's curve in
/// which slice features are given, for the study layer's tests of the split of measured
/// slices read from files.
pub fn chord_lengths(pts: &[[f64; 2]]) -> Vec<f64> {
    super::measured::chord_lengths(pts)
}
