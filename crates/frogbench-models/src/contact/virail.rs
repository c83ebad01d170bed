//! The thesis-like pressure index: Hertz theory for the ellipse of the undeformed penetration,
//! our reading of how the thesis' multibody code (VI-Rail's general contact element, Paper C
//! 3) describes its normal contact: "the contact patches are calculated based on the
//! undeformed penetration of the wheel/rail profiles ... segmenting the contact area into
//! stripes ... The normal force in the contact area is computed using the Hertz theory for a
//! given ellipse with undeformed penetration". The code itself is not public; docs/contact.md
//! sets this index beside the exact solution and the Kik-Piotrowski model.
//!
//! From the separation `f(s)` ([`GapProfile`], approach `delta`):
//! - the patch is the undeformed overlap `f(s) < delta`, its strips of half-length
//!   `sqrt((delta - f(s)) / A(s))` (no reduction of the penetration);
//! - the ellipse has the overlap's half-width `b_u` and its largest strip half-length `a_u`;
//! - Hertz for that given ellipse and central approach `delta`:
//!   `p0 = delta E* / (short K(e))`, `e^2 = 1 - (short/long)^2`, `N = (2/3) pi a_u b_u p0`.
//!
//! On a Hertzian geometry the overlap ellipse has semi-axes `sqrt(delta/A)`, `sqrt(delta/B)`,
//! about 1.4 times Hertz's, so for a given load the index is well below the Hertz and exact
//! peak pressure (tested: 0.55-0.75 of Hertz's over curvature ratios 0.01-1).

use super::elliptic::complete_elliptic_complementary;
use super::gap::GapProfile;
use super::ContactError;
use serde::Serialize;
use std::f64::consts::PI;

/// Samples across the overlap for its largest half-length.
const SAMPLES: usize = 48;

/// The thesis-like solution of one patch (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VirailPatch {
    /// Normal force, N.
    pub load: f64,
    /// Normal approach, m.
    pub approach: f64,
    /// Hertz peak pressure of the given ellipse, Pa.
    pub p0: f64,
    /// Semi-axis along the rolling direction (largest overlap half-length), m.
    pub a: f64,
    /// Lateral semi-axis (half the overlap's lateral extent), m.
    pub b: f64,
    /// Lateral extent `(lo, hi)` of the overlap relative to the deepest point, m.
    pub extent: (f64, f64),
}

/// Solves the patch described by `gap` (module docs) with the combined modulus `e_star`
/// (Pa) and the rail's longitudinal radius `rail_long_radius` (m, infinite if straight).
pub fn solve(
    gap: &GapProfile,
    e_star: f64,
    rail_long_radius: f64,
) -> Result<VirailPatch, ContactError> {
    let delta = gap.checked_approach(e_star)?;
    let (lo, hi) = gap.extent(delta);
    let b = 0.5 * (hi - lo);
    let mut a = 0.0f64;
    for k in 0..SAMPLES {
        let s = lo + (k as f64 + 0.5) / SAMPLES as f64 * (hi - lo);
        let long = gap.longitudinal_curvature(s, rail_long_radius);
        a = a.max(((delta - gap.separation(s)).max(0.0) / long).sqrt());
    }
    if !(a > 0.0 && b > 0.0 && a.is_finite()) {
        return Err(ContactError::BadPatch {
            reason: "the undeformed overlap is empty",
            value: a.min(b),
        });
    }
    let (short, long) = (a.min(b), a.max(b));
    let (k, _) = complete_elliptic_complementary(short / long)?;
    let p0 = delta * e_star / (short * k);
    Ok(VirailPatch {
        load: 2.0 / 3.0 * PI * a * b * p0,
        approach: delta,
        p0,
        a,
        b,
        extent: (lo, hi),
    })
}
