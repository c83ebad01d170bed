//! Crossing geometry: the rail bodies under the crossing-side wheel of a fixed common crossing,
//! as a function of the distance `x` from the nose point TP.
//!
//! Conventions (`docs/geometry.md` explains every choice):
//!
//! - SI inside and out (m). The design a crossing is built from is [`ResolvedDesign`]; the
//!   design files in millimetres are the study layer's.
//! - `x` along the through route from TP (`x = 0`), main-facing move; `x < 0` is the throat and
//!   wing zone. `y` lateral, positive towards the field side of the crossing-side rail, `y = 0`
//!   the running edge (gauge point) of the through route. `z` up, `z = 0` the nominal rail top.
//! - A body is a [`Profile`] of kind [`ProfileKind::Rail`](crate::profile::ProfileKind) in those
//!   track coordinates.
//! - Zones (docs/geometry.md 1): `x < x_knuckle` closure rail; `x_knuckle <= x < 0` wing rail only;
//!   `0 <= x <= x_end` nose rail and wing rail; `x > x_end` plain rail.
//!
//! Two implementations of [`CrossingGeometry`]: the parametric [`Crossing`] built from a
//! [`ResolvedDesign`], and the [`MeasuredCrossing`] built from slice sets.

mod constraints;
mod crossing;
mod design;
mod head;
mod height;
mod interp;
mod measured;
mod measured_split;
pub mod plot;
mod resolve;
mod section;
mod smooth;
mod spline;
#[cfg(any(test, feature = "test-designs"))]
#[doc(hidden)]
pub mod test_designs;
#[cfg(test)]
pub(crate) use test_designs::{reference_design, with_bspline, with_semi_ellipse};

pub use constraints::{
    check, check_crossing, check_geometry, impact_width, Constraint, DENT_TOL, MIN_FLANGEWAY,
    MIN_IMPACT_WIDTH,
};
pub use crossing::{Crossing, Zone, RAIL_STEP};
pub use design::{Interpolation, RailName};
pub use interp::Interp1;
pub use measured::{MeasuredCrossing, MeasuredSource};
pub use measured_split::{groove, nose_and_wing, SliceBodies, Split, MIN_GROOVE_DEPTH};
pub use resolve::{ResolvedDesign, ResolvedSection, SECTION_NAMES};
pub use section::{
    bspline_control_points, bspline_point, control_points_with, Exchange, BSPLINE_KNOTS,
};
pub use smooth::{
    nose_sharpness, sharpest_section, SectionSharpness, CONTACT_BAND_DEPTH, MIN_SECTION_RADIUS,
    SHARPNESS_STEP,
};

use crate::profile::rail::RailError;
use crate::profile::{Profile, ProfileError};
use thiserror::Error;

/// Depth of the gauge-point line below the nominal rail top, m (Paper E 4). Nose heights are
/// measured from this line.
pub const GAUGE_LINE_DEPTH: f64 = 0.014;

/// What a rail body is, in the zone where it carries the crossing-side wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    /// The closure (running) rail before the knuckle, `x < x_knuckle`.
    ClosureRail,
    /// The wing rail, from the knuckle to the end of the nose.
    WingRail,
    /// The nose rail, from TP to the end of the nose.
    NoseRail,
    /// The plain rail after the nose, `x > x_end`.
    PlainRail,
}

impl BodyKind {
    /// The name sessions and JSON use (`"nose_rail"`, ...).
    pub fn key(self) -> &'static str {
        match self {
            BodyKind::ClosureRail => "closure_rail",
            BodyKind::WingRail => "wing_rail",
            BodyKind::NoseRail => "nose_rail",
            BodyKind::PlainRail => "plain_rail",
        }
    }
}

/// One rail body under the crossing-side wheel: what it is and its cross-section (m, track
/// coordinates).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Which rail this is.
    pub kind: BodyKind,
    /// Its cross-section in track coordinates, m.
    pub profile: Profile,
}

/// Why a crossing could not be built or read.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GeometryError {
    /// A value is not acceptable (a generated profile, a grinding setting).
    #[error("{variable} = {}: {why}", crate::check::show(*.value))]
    Invalid {
        /// What the value is.
        variable: String,
        /// The value given.
        value: f64,
        /// What is wrong.
        why: String,
    },
    /// The rail library failed.
    #[error(transparent)]
    Rail(#[from] RailError),
    /// A body's cross-section was not a valid profile.
    #[error("the {what} cross-section at x = {x_mm:.1} mm is not a valid profile: {source}")]
    Profile {
        /// Which body.
        what: &'static str,
        /// Where, mm from TP.
        x_mm: f64,
        /// The profile error.
        source: ProfileError,
    },
    /// A slice set cannot be used as a measured crossing.
    #[error("slice set '{name}': {why}")]
    Slices {
        /// Name of the slice set.
        name: String,
        /// What is wrong.
        why: String,
    },
}

/// A crossing geometry: the rail bodies under the crossing-side wheel at each `x`, and the
/// derived quantities of the crossing. All lengths in m; `x` from TP.
///
/// The derived quantities have default implementations that measure the bodies returned by
/// [`bodies_at`](CrossingGeometry::bodies_at) at the gauge-point line (`z = -14 mm`); the
/// parametric [`Crossing`] overrides them with exact values of the design.
pub trait CrossingGeometry: Send + Sync {
    /// The rail bodies under the crossing-side wheel at `x` (m from TP), gauge side first.
    fn bodies_at(&self, x: f64) -> Vec<Body>;

    /// The longitudinal range (m) outside which the geometry is plain rail (or the end slices
    /// continued).
    fn x_range(&self) -> (f64, f64);

    /// Width of the nose at the gauge-point line, m; `None` where there is no nose.
    fn nose_width(&self, x: f64) -> Option<f64> {
        let b = self.bodies_at(x);
        let nose = b.iter().find(|b| b.kind == BodyKind::NoseRail)?;
        nose.profile.width_at_height(-GAUGE_LINE_DEPTH)
    }

    /// Height of the nose top above the nominal rail top (negative below it), m.
    fn nose_top(&self, x: f64) -> Option<f64> {
        top_of(&self.bodies_at(x), BodyKind::NoseRail)
    }

    /// Height of the wing-rail top above the nominal rail top, m.
    fn wing_top(&self, x: f64) -> Option<f64> {
        top_of(&self.bodies_at(x), BodyKind::WingRail)
    }

    /// Flangeway: lateral gap at the gauge-point line between the field-side running edge of
    /// the nose and the running edge of the wing rail, m; `None` where either is missing.
    fn flangeway(&self, x: f64) -> Option<f64> {
        let b = self.bodies_at(x);
        let nose = b.iter().find(|b| b.kind == BodyKind::NoseRail)?;
        let wing = b.iter().find(|b| b.kind == BodyKind::WingRail)?;
        let n = nose.profile.crossings_at_height(-GAUGE_LINE_DEPTH);
        let w = wing.profile.crossings_at_height(-GAUGE_LINE_DEPTH);
        Some(w.first()? - n.last()?)
    }

    /// Lateral position of the through route's running edge (the gauge-side edge of the rail
    /// that guides the wheel, at the gauge-point line), m: positive means the gauge is wider
    /// than nominal. `None` in the throat, where no rail runs on the gauge line.
    fn gauge_change(&self, x: f64) -> Option<f64> {
        let b = self.bodies_at(x);
        let guide = b.iter().find(|b| {
            matches!(
                b.kind,
                BodyKind::NoseRail | BodyKind::ClosureRail | BodyKind::PlainRail
            )
        })?;
        guide
            .profile
            .crossings_at_height(-GAUGE_LINE_DEPTH)
            .first()
            .copied()
    }

    /// VDBWN: vertical distance between the top of the wing rail and the top of the nose rail,
    /// m (thesis 7.3.1, Paper D 5.4); positive while the nose is below the wing.
    fn vdbwn(&self, x: f64) -> Option<f64> {
        Some(self.wing_top(x)? - self.nose_top(x)?)
    }

    /// The sharpest point of the nose's running surface in the contact band at `x` (m): its
    /// smallest convex radius of curvature, m, and where it is; `None` without a nose or where
    /// the nose is below the gauge-point line.
    fn nose_sharpness(&self, x: f64) -> Option<SectionSharpness> {
        nose_sharpness(&self.bodies_at(x))
    }
}

fn top_of(bodies: &[Body], kind: BodyKind) -> Option<f64> {
    bodies
        .iter()
        .filter(|b| b.kind == kind)
        .map(|b| b.profile.bbox().z_max)
        .reduce(f64::max)
}

#[cfg(test)]
mod tests;
