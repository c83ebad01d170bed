//! All geometric constraints of a crossing design, written `g <= 1` (Paper C 5.1 and 5.4,
//! Paper E 5.1.3): the side limits of its design vector and the semi-ellipse's `a1 <= a2` and
//! `b1 <= b2`, in the design file's units, then the constraints of its geometry in SI
//! ([`crate::geometry::check`]: monotone heights, convex sections, the flangeway).

use super::{CrossingDesign, NoseSection};
use crate::geometry::{check, check_crossing, Constraint, Crossing};

/// All geometric constraints of `design`. Designs outside their side limits are still
/// evaluated (the side-limit constraints say by how much); a design whose geometry cannot be
/// built at all gives one infeasible constraint `geometry` with the reason in its name.
pub fn constraints(design: &CrossingDesign) -> Vec<Constraint> {
    constraints_on(design, None)
}

/// [`constraints`] of `design` with its crossing `built` from it ([`CrossingDesign::crossing`])
/// when at hand, so that it is not built again (the same constraints: a design that builds
/// is within its side limits, where its bounded and unbounded resolutions agree).
pub fn constraints_on(design: &CrossingDesign, built: Option<&Crossing>) -> Vec<Constraint> {
    let mut out = Vec::new();
    for (name, v, lo, hi) in design.nose.design_vector() {
        let span = hi - lo;
        out.push(Constraint::new(
            format!("{name} <= {hi}"),
            1.0 + (v - hi) / span,
        ));
        out.push(Constraint::new(
            format!("{name} >= {lo}"),
            1.0 + (lo - v) / span,
        ));
    }
    if let NoseSection::SemiEllipse {
        a1_mm,
        b1_mm,
        a2_mm,
        b2_mm,
    } = design.nose
    {
        out.push(Constraint::new("a1 <= a2", a1_mm / a2_mm));
        out.push(Constraint::new("b1 <= b2", b1_mm / b2_mm));
    }
    if let Some(c) = built {
        out.extend(check_crossing(c));
        return out;
    }
    match design.resolve_unbounded() {
        Ok(d) => out.extend(check(&d)),
        Err(e) => out.push(Constraint {
            name: format!("geometry ({e})"),
            value: 2.0,
            feasible: false,
        }),
    }
    out
}
