//! Geometric constraints of a crossing design, written `g <= 1` (Paper C 5.1
//! and 5.4, Paper E 5.1.3): convex nose cross-sections (no zig-zag), a monotone
//! non-decreasing height profile and a flangeway of at least 34 mm, on the design in SI. They
//! need no simulation. (The constraints on the design vector itself, its side limits and the
//! semi-ellipse's `a1 <= a2` and `b1 <= b2`, are the study layer's, where the vector is.)
//!
//! Convexity (the formula of Paper E 5.1.3 is not legible in the thesis text) is measured as
//! the depth of the deepest dent of a half-section below its upper convex hull, divided by
//! [`DENT_TOL`]: 0 for a convex section, above 1 for a visible zig-zag.

use super::crossing::Crossing;
use super::resolve::{ResolvedDesign, SECTION_NAMES};
use super::{BodyKind, CrossingGeometry};

/// Tolerance on `g <= 1` for round-off, dimensionless.
const G_TOL: f64 = 1e-9;
/// Minimum flangeway: the wheel flange width (Paper C 5.1), m.
pub const MIN_FLANGEWAY: f64 = 0.034;
/// The geometric constraints that a crossing geometry without design variables (a measured
/// crossing) can be held to, on a 15 mm grid over its x range where it has a nose and a wing
/// rail beside it (the zone of the transfer: a measured nose continues into plain rail, whose
/// end ramp and second leg are not the nose's height profile and sections):
/// "height profile monotone" (`1 + largest drop of the nose top between grid points / 1 mm`),
/// "convex sections" (the deepest dent of the nose body above the gauge line below its upper
/// convex hull / [`DENT_TOL`]) and "flangeway >= 34 mm". With no nose in its range, one
/// infeasible constraint `geometry (no nose rail)`.
pub fn check_geometry(g: &dyn CrossingGeometry) -> Vec<Constraint> {
    let (lo, hi) = g.x_range();
    let xs: Vec<f64> = grid(lo, hi)
        .into_iter()
        .filter(|&x| g.nose_top(x).is_some() && g.wing_top(x).is_some())
        .collect();
    if xs.is_empty() {
        return vec![Constraint {
            name: "geometry (no nose rail)".into(),
            value: 2.0,
            feasible: false,
        }];
    }
    let tops: Vec<f64> = xs.iter().filter_map(|&x| g.nose_top(x)).collect();
    let drop = tops.windows(2).map(|w| w[0] - w[1]).fold(0.0, f64::max);
    let dent = xs
        .iter()
        .flat_map(|&x| g.bodies_at(x))
        .filter(|b| b.kind == BodyKind::NoseRail)
        .map(|b| {
            let cap: Vec<[f64; 2]> = b
                .profile
                .points()
                .iter()
                .copied()
                .filter(|p| p[1] >= -super::GAUGE_LINE_DEPTH)
                .collect();
            if cap.len() >= 3 {
                dent_depth(&cap)
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max);
    let fmin = xs
        .iter()
        .filter_map(|&x| g.flangeway(x))
        .fold(f64::INFINITY, f64::min);
    vec![
        Constraint::new("height profile monotone", 1.0 + drop / DROP_SCALE),
        Constraint::new("convex sections", dent / DENT_TOL),
        Constraint::new("flangeway >= 34 mm", MIN_FLANGEWAY / fmin),
    ]
}

/// The scale of the monotone-height constraint, m: a drop of the height profile between
/// consecutive control sections of this size makes the constraint 2 (1 mm).
const DROP_SCALE: f64 = 1e-3;

/// Minimum nose width at the impact location (Paper C 5.4), m.
pub const MIN_IMPACT_WIDTH: f64 = 0.015;
/// Spacing of the sections checked between the control sections: the 15 mm of the thesis'
/// rail profiles along the nose (Paper D Table D-1), m.
const GRID_STEP: f64 = 0.015;
/// A dent in a cross-section deeper than this is a zig-zag, m (0.01 mm: far below grinding
/// tolerances, far above round-off).
pub const DENT_TOL: f64 = 1e-5;

/// One constraint value: feasible when `value <= 1`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Constraint {
    /// What is constrained (stable, machine-readable).
    pub name: String,
    /// `g`, dimensionless; the constraint holds when `g <= 1`.
    pub value: f64,
    /// `value <= 1` (within round-off).
    pub feasible: bool,
}

impl Constraint {
    /// A constraint named `name` with value `g`.
    pub fn new(name: impl Into<String>, value: f64) -> Constraint {
        Constraint {
            name: name.into(),
            value,
            feasible: value <= 1.0 + G_TOL,
        }
    }
}

/// The geometric constraints of `design` (SI; resolved without its side limits, so that a
/// design outside them is evaluated too): "height profile monotone" (`1 + largest drop of the
/// nose top between control sections / 1 mm`), "convex section II", "III", "V" and "convex
/// sections II-IV" (the deepest dent below the convex hull / [`DENT_TOL`]) and "flangeway >=
/// 34 mm". A design whose geometry cannot be built gives one infeasible constraint
/// `geometry` with the reason in its name.
pub fn check(design: &ResolvedDesign) -> Vec<Constraint> {
    match Crossing::new(design) {
        Ok(c) => check_crossing(&c),
        Err(e) => vec![Constraint {
            name: format!("geometry ({e})"),
            value: 2.0,
            feasible: false,
        }],
    }
}

/// The constraints of [`check`] on the crossing `c` already built from its design (the
/// same values: [`check`] builds it and checks it here).
pub fn check_crossing(c: &Crossing) -> Vec<Constraint> {
    let mut out = Vec::new();
    let d = c.design();
    // Height profile: the largest drop between consecutive control sections, per mm.
    // Linear and PCHIP interpolation are monotone wherever the data are.
    let drop = d
        .heights
        .windows(2)
        .map(|w| w[0] - w[1])
        .fold(f64::NEG_INFINITY, f64::max);
    out.push(Constraint::new(
        "height profile monotone",
        1.0 + drop / DROP_SCALE,
    ));
    // Convexity of the cross-sections: the deepest dent below the convex hull, per 0.01 mm.
    for (k, &x) in d.x_sections.iter().enumerate().take(4).skip(1) {
        let g = c.nose_half_section(x).map_or(0.0, |s| dent_depth(&s));
        out.push(Constraint::new(
            format!("convex section {}", SECTION_NAMES[k]),
            g / DENT_TOL,
        ));
    }
    let sections = grid(d.x_sections[1], c.x_end());
    let g = sections
        .iter()
        .filter_map(|&x| c.nose_half_section(x))
        .map(|s| dent_depth(&s))
        .fold(0.0, f64::max);
    out.push(Constraint::new("convex sections II-IV", g / DENT_TOL));
    let fmin = grid(0.0, c.x_end())
        .iter()
        .filter_map(|&x| c.flangeway(x))
        .fold(f64::INFINITY, f64::min);
    out.push(Constraint::new("flangeway >= 34 mm", MIN_FLANGEWAY / fmin));
    out
}

/// The nose-width constraint at an impact location `x_impact` (m from TP; Paper C 5.4): the
/// nose must be at least 15 mm wide there. Infeasible (value 2) where there is no nose.
pub fn impact_width(crossing: &dyn CrossingGeometry, x_impact: f64) -> Constraint {
    let v = match crossing.nose_width(x_impact) {
        Some(w) if w > 0.0 => MIN_IMPACT_WIDTH / w,
        _ => 2.0,
    };
    Constraint::new("nose width >= 15 mm at impact", v)
}

/// Positions from `a` to `b` every [`GRID_STEP`], both ends included.
fn grid(a: f64, b: f64) -> Vec<f64> {
    let n = crate::num::ceil_index((b - a) / GRID_STEP, crate::num::MAX_GRID).max(1);
    (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).collect()
}

/// Depth of the deepest dent of a half-section below its upper convex hull, m (0 for a
/// convex section; positive where the curve zig-zags). Measured vertically at every point.
pub(crate) fn dent_depth(half: &[[f64; 2]]) -> f64 {
    let mut pts: Vec<[f64; 2]> = half.to_vec();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(b[1].total_cmp(&a[1])));
    // Upper hull by Andrew's monotone chain, left to right.
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(pts.len());
    for p in &pts {
        while hull.len() >= 2 {
            let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(*p);
    }
    let mut depth: f64 = 0.0;
    for p in half {
        let k = hull.partition_point(|q| q[0] < p[0]);
        let z = if k == 0 {
            hull[0][1]
        } else if k >= hull.len() {
            hull[hull.len() - 1][1]
        } else {
            let (a, b) = (hull[k - 1], hull[k]);
            if b[0] > a[0] {
                a[1] + (b[1] - a[1]) * (p[0] - a[0]) / (b[0] - a[0])
            } else {
                a[1].max(b[1])
            }
        };
        depth = depth.max(z - p[1]);
    }
    depth
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{reference_design, with_bspline, with_semi_ellipse, Crossing};

    #[test]
    fn reference_designs_are_feasible() {
        for name in [
            "ref_1in15_semi_ellipse",
            "ref_1in15_bspline",
            "ref_1in9_bspline",
            "ref_1in12_60e1_bspline",
            "ref_1in9_25_56e1_bspline",
        ] {
            let cs = check(&reference_design(name).unwrap());
            for c in &cs {
                assert!(c.feasible, "{name}: {} = {}", c.name, c.value);
            }
            assert!(cs.iter().any(|c| c.name == "flangeway >= 34 mm"));
            assert_eq!(cs.len(), 6, "{name}: {cs:?}");
        }
    }

    #[test]
    fn a_bad_semi_ellipse_design_is_infeasible() {
        // Higher at B than at C and wide at C: the height falls from II to III, and at C the
        // flangeway is 62 - 10 - 19 = 33 mm < 34 (Paper C 5.1).
        let d = with_semi_ellipse(
            reference_design("ref_1in15_semi_ellipse").unwrap(),
            [12.0, 12.0, 19.0, 6.0],
        );
        let cs = check(&d);
        let bad: Vec<&str> = cs
            .iter()
            .filter(|c| !c.feasible)
            .map(|c| c.name.as_str())
            .collect();
        for n in ["height profile monotone", "flangeway >= 34 mm"] {
            assert!(bad.contains(&n), "{n} not in {bad:?}");
        }
        // 12 mm at II above 6 mm at III: a drop of 6 mm, g = 1 + 6 mm / 1 mm.
        let m = cs
            .iter()
            .find(|c| c.name == "height profile monotone")
            .unwrap();
        assert!((m.value - 7.0).abs() < 1e-9, "{}", m.value);
    }

    #[test]
    fn a_zig_zag_bspline_section_is_infeasible() {
        let r = reference_design("ref_1in15_bspline").unwrap();
        // lambda = 1 pulls P3 onto the chord P0-P5: the section gets a dent.
        let cs = check(&with_bspline(r.clone(), 9.0, 2.0, 1.0));
        let convex = cs.iter().find(|c| c.name == "convex section V").unwrap();
        assert!(!convex.feasible, "{}", convex.value);
        // t = 6 and h = 14: V at 20 mm above IV's 14: the height profile falls.
        let cs = check(&with_bspline(r, 14.0, 6.0, 0.3));
        let m = cs
            .iter()
            .find(|c| c.name == "height profile monotone")
            .unwrap();
        assert!(!m.feasible && (m.value - 7.0).abs() < 1e-9, "{}", m.value);
    }

    #[test]
    fn a_design_that_cannot_be_built_is_one_infeasible_constraint() {
        let mut d = reference_design("ref_1in15_bspline").unwrap();
        d.heights[2] = f64::NAN;
        let cs = check(&d);
        assert_eq!(cs.len(), 1, "{cs:?}");
        assert!(
            cs[0].name.starts_with("geometry (") && !cs[0].feasible,
            "{cs:?}"
        );
    }

    #[test]
    fn impact_width_constraint() {
        let c = Crossing::new(&reference_design("ref_1in15_bspline").unwrap()).unwrap();
        // At 500 mm the B-spline nose is 500/15 = 33.3 mm wide.
        let g = impact_width(&c, 0.5);
        assert!(g.feasible && (g.value - 0.015 / (0.5 / 15.0)).abs() < 1e-12);
        assert!(!impact_width(&c, 0.1).feasible);
        assert!(!impact_width(&c, -0.1).feasible);
    }
}
