//! Variable profiles along the track: a set of cross-section slices (as read from a CONTACT
//! `.slcs` file or built from a parametric crossing).

use super::Profile;

/// How a slice set is to be interpolated between slices (CONTACT's `U_INTPOL`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SliceInterpolation {
    /// 1: interpolating spline through the slices.
    Interpolate,
    /// 2: smoothing approximation.
    Approximate,
}

/// One slice: a profile at a longitudinal position.
#[derive(Debug, Clone, PartialEq)]
pub struct Slice {
    /// Position along the track, m (x from TP for a crossing).
    pub x: f64,
    /// The cross-section at `x`, m.
    pub profile: Profile,
    /// Summed chord length along the profile at each lateral feature, m; a negative value
    /// means the feature (and the part it bounds) is absent in this slice. Empty when the
    /// file has no features (the whole profile is one part).
    pub features: Vec<f64>,
}

/// A variable profile: slices at increasing positions.
#[derive(Debug, Clone, PartialEq)]
pub struct SliceSet {
    /// Name (the file stem).
    pub name: String,
    /// The slices, ordered by increasing `x`.
    pub slices: Vec<Slice>,
    /// Interpolation between slices.
    pub interpolation: SliceInterpolation,
    /// Part numbers (1-based, as in the file) after which the surface has a kink along the
    /// track.
    pub kinks: Vec<usize>,
    /// Part numbers (1-based) after which the surface has an acceleration (curvature jump).
    pub accelerations: Vec<usize>,
}
