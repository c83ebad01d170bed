//! Smoothness of a nose cross-section where the wheel lands: the smallest radius of curvature
//! of the running surface in the contact band (docs/geometry.md section 4, "Smoothness").
//!
//! The thesis asks the B-spline nose to be "a smooth convex curve" (Paper D 4). A section that
//! bends sharply where the wheel lands concentrates the elastic pressure: a knee of 0.6-1.8 mm
//! radius on the top of the nose gives 10-14 GPa where the smooth sections of Paper D's rule
//! give 4.8-6.3 GPa (CONTACT's exact solutions, docs/contact.md). The radius is measured on the
//! body's profile as the contact model sees it (the profile's cubic splines through the section
//! points), so it applies to parametric and measured crossings alike.

use super::{Body, BodyKind, CrossingGeometry, GAUGE_LINE_DEPTH};

/// Depth of the contact band below the nose top, m: the wheel's tread meets the nose top in
/// it (on the reference designs its contact points lie within 2 mm of the top).
pub const CONTACT_BAND_DEPTH: f64 = 5e-3;

/// Lateral step at which the band is sampled, m.
const STEP: f64 = 0.02e-3;

/// Half width of the top centre left out of the band, m. Paper D's double control point at P0
/// (P2 "at the location of P0", Paper D 4) makes the curvature of the narrow sections
/// singular at the centre line itself: the top falls as `r^1.5`, a cusp of curvature narrower
/// than any contact patch (1.5-2.5 mm wide on the nose) resolves.
const CENTRE_GAP: f64 = 0.5e-3;

/// Smallest convex radius of curvature below which a section is reported as sharp, m (3 mm;
/// docs/geometry.md section 4 gives the evidence: the sections of the continuous exchange are
/// 4.3 mm or more on the 1:15 reference, with Kik-Piotrowski peaks of 4.3-5.7 GPa where the
/// wheel lands; Paper D's literal exchange bends with 2.5 mm where P2 passes P1; the knee of P2
/// placed on P1 was 0.6-1.8 mm, with 10-14 GPa in CONTACT).
pub const MIN_SECTION_RADIUS: f64 = 3e-3;

/// The sharpest point of the nose's running surface in the contact band: on the gauge side of
/// the nose top, from its highest point (less the centre's 0.5 mm) down to
/// [`CONTACT_BAND_DEPTH`] below it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionSharpness {
    /// Smallest convex radius of curvature there, m (`f64::INFINITY` where the band is flat).
    pub radius: f64,
    /// Lateral position of that point, m (track coordinates).
    pub y: f64,
}

/// The sharpest point of the nose body among `bodies` (`None` without a nose, or where its top
/// is below the gauge-point line and no wheel reaches it).
pub fn nose_sharpness(bodies: &[Body]) -> Option<SectionSharpness> {
    let nose = bodies.iter().find(|b| b.kind == BodyKind::NoseRail)?;
    let p = &nose.profile;
    let bb = p.bbox();
    if bb.z_max <= -GAUGE_LINE_DEPTH {
        return None;
    }
    // The highest point of the top, then the band from the gauge-side edge of the band to it.
    let y_top = p
        .points()
        .iter()
        .fold((f64::NEG_INFINITY, 0.0), |(z, y), q| {
            if q[1] > z {
                (q[1], q[0])
            } else {
                (z, y)
            }
        })
        .1;
    let z_lo = bb.z_max - CONTACT_BAND_DEPTH;
    let y_lo = p
        .crossings_at_height(z_lo.max(-GAUGE_LINE_DEPTH))
        .first()
        .copied()
        .unwrap_or(bb.y_min);
    let n = crate::num::ceil_index((y_top - CENTRE_GAP - y_lo) / STEP, crate::num::MAX_GRID);
    let mut best = SectionSharpness {
        radius: f64::INFINITY,
        y: y_top,
    };
    for (i, s) in p.surface_on_grid(y_lo, STEP, n + 1).into_iter().enumerate() {
        let y = y_lo + i as f64 * STEP;
        let Some(s) = s.filter(|_| y <= y_top - CENTRE_GAP) else {
            continue;
        };
        // Rail crowns have negative curvature seen from above: convex.
        if s.curvature < 0.0 && -1.0 / s.curvature < best.radius {
            best = SectionSharpness {
                radius: -1.0 / s.curvature,
                y,
            };
        }
    }
    Some(best)
}

/// Longitudinal step of [`sharpest_section`], m.
pub const SHARPNESS_STEP: f64 = 5e-3;

/// The sharpest nose section of `g` where the nose can carry the wheel (its top within
/// [`CONTACT_BAND_DEPTH`] of the wing top, or no wing rail beside it), every
/// [`SHARPNESS_STEP`] from TP to the end of the crossing: `(x in m, sharpness)`; `None` when
/// no such section has a convex band.
pub fn sharpest_section(g: &dyn CrossingGeometry) -> Option<(f64, SectionSharpness)> {
    let end = g.x_range().1.max(0.0);
    let n = crate::num::ceil_index(end / SHARPNESS_STEP, crate::num::MAX_GRID);
    (0..=n)
        .map(|i| (i as f64 * SHARPNESS_STEP).min(end))
        .filter(|&x| g.vdbwn(x).is_none_or(|v| v <= CONTACT_BAND_DEPTH))
        .filter_map(|x| Some((x, g.nose_sharpness(x)?)))
        .filter(|(_, s)| s.radius.is_finite())
        .min_by(|a, b| a.1.radius.total_cmp(&b.1.radius))
}
