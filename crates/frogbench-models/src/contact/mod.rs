//! Wheel-rail contact: the normal problem (Kik-Piotrowski on the actual separation, Hertz, or
//! the thesis-like index of Paper C 3; [`model`]) and the tangential problem (Kalker's linear
//! theory and FASTSIM, on ellipses or strip by strip), as in Papers C 3 and D 2;
//! docs/contact.md.
//!
//! Conventions:
//! - SI units throughout: m, N, Pa, rad; curvatures in 1/m, spin creepage in 1/m.
//! - Contact frame: `x` in the rolling direction, `y` lateral in the tangent plane, `z` the
//!   normal pointing into the wheel (body 1). The semi-axis `a` lies along `x`, `b` along `y`.
//! - Creepages and forces follow Kalker: creepages are the rigid slip velocity of the wheel
//!   relative to the rail divided by the rolling speed, and forces act on the wheel, so in the
//!   linear limit `Fx = -G c^2 C11 xi`, `Fy = -G c^2 C22 eta - G c^3 C23 phi`, `c = sqrt(a b)`.
//!
//! Sources: K. L. Johnson, *Contact Mechanics* (1985), ch. 4 (Hertz); J. J. Kalker, *Three-
//! dimensional elastic bodies in rolling contact* (1990), Table E.3, as transcribed in
//! `eve70a/CONTACT` (`m_hertz.f90`, Apache-2.0); J. J. Kalker, *A fast algorithm for the
//! simplified theory of rolling contact*, Vehicle System Dynamics 11 (1982) (FASTSIM). The test
//! values are in `docs/reference/kalker_hertz.txt`.

pub mod creep;
pub mod elliptic;
pub mod fastsim;
pub mod gap;
pub mod hertz;
pub mod kalker;
pub mod kp;
pub mod material;
pub mod model;
pub mod plot;
pub mod search;
pub mod sweep;
pub mod virail;
pub mod wheel_rail;

pub use creep::{energy_dissipation, ContactPoint, Creepage, WheelsetKinematics};
pub use elliptic::{complete_elliptic, complete_elliptic_complementary};
pub use fastsim::{fastsim, CreepForces, FastsimOptions, Flexibilities, TractionBound};
pub use hertz::{Curvatures, HertzPatch, HertzShape, MIN_CURVATURE_RATIO};
pub use kalker::{kalker_coefficients, KalkerCoefficients};
pub use material::{Material, MaterialPair};

use thiserror::Error;

/// Why a contact computation was refused. Every variant carries the offending value(s) in SI.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ContactError {
    /// The normal load is negative, NaN or infinite, N.
    #[error("normal load {value} N is not a finite non-negative number")]
    BadLoad {
        /// The load given, N.
        value: f64,
    },
    /// The approach (penetration) is negative, NaN or infinite, m.
    #[error("approach {value} m is not a finite non-negative number")]
    BadApproach {
        /// The approach given, m.
        value: f64,
    },
    /// A semi-axis is zero, negative or not finite, m.
    #[error("semi-axes a = {a} m, b = {b} m must be finite and positive")]
    BadSemiAxis {
        /// Semi-axis in the rolling direction, m.
        a: f64,
        /// Lateral semi-axis, m.
        b: f64,
    },
    /// The ratio a/b of the semi-axes is zero, negative or not finite.
    #[error("semi-axis ratio a/b = {value} must be finite and positive")]
    BadAspectRatio {
        /// The ratio given (dimensionless).
        value: f64,
    },
    /// The friction coefficient is negative or not finite.
    #[error("friction coefficient {mu} must be finite and non-negative")]
    BadFriction {
        /// The coefficient given (dimensionless).
        mu: f64,
    },
    /// A creepage is NaN or infinite.
    #[error("creepages xi = {xi}, eta = {eta}, phi = {phi} 1/m must be finite")]
    NonFiniteCreepage {
        /// Longitudinal creepage (dimensionless).
        xi: f64,
        /// Lateral creepage (dimensionless).
        eta: f64,
        /// Spin creepage, 1/m.
        phi: f64,
    },
    /// Young's modulus not finite and positive, or Poisson's ratio outside (-1, 0.5); for the
    /// Kalker coefficients, Poisson's ratio outside [0, 0.5].
    #[error("material E = {e} Pa, nu = {nu} is not admissible")]
    BadMaterial {
        /// Young's (or combined) modulus, Pa.
        e: f64,
        /// Poisson's ratio (dimensionless).
        nu: f64,
    },
    /// Both principal relative curvatures are <= 0: the surfaces do not touch at a point.
    #[error("relative curvatures A = {a} 1/m, B = {b} 1/m: no convex contact")]
    NonConvex {
        /// Relative curvature in the rolling direction, 1/m.
        a: f64,
        /// Lateral relative curvature, 1/m.
        b: f64,
    },
    /// A curvature is NaN or infinite, 1/m.
    #[error("curvature {value} 1/m is not finite")]
    BadCurvature {
        /// The curvature, 1/m.
        value: f64,
    },
    /// A radius of curvature is zero or NaN, m (infinite radii are allowed: flat).
    #[error("radius {value} m must be non-zero and not NaN")]
    BadRadius {
        /// The radius, m.
        value: f64,
    },
    /// The modulus of an elliptic integral is outside [0, 1].
    #[error("elliptic modulus {value} is outside [0, 1]")]
    BadModulus {
        /// The modulus given (dimensionless).
        value: f64,
    },
    /// A FASTSIM grid with zero elements or more than [`fastsim::MAX_GRID`] in a direction.
    #[error("FASTSIM grid {nx} x {ny} is outside 1..={max} per direction", max = fastsim::MAX_GRID)]
    BadGrid {
        /// Elements per strip (rolling direction).
        nx: usize,
        /// Number of strips (lateral direction).
        ny: usize,
    },
    /// A kinematic input (speed, radius, angle, rate) is not admissible.
    #[error("kinematic input `{name}` = {value} is not admissible")]
    BadKinematics {
        /// Which input.
        name: &'static str,
        /// Its value, SI.
        value: f64,
    },
    /// A FASTSIM flexibility is not finite and positive, m/Pa.
    #[error(
        "FASTSIM flexibilities L1 = {l1}, L2 = {l2}, L3 = {l3} m/Pa must be finite and positive"
    )]
    BadFlexibility {
        /// Longitudinal flexibility, m/Pa.
        l1: f64,
        /// Lateral flexibility, m/Pa.
        l2: f64,
        /// Spin flexibility, m/Pa.
        l3: f64,
    },
    /// A non-Hertzian patch could not be formed from the separation of the surfaces.
    #[error("contact patch: {reason} ({value})")]
    BadPatch {
        /// What was wrong.
        reason: &'static str,
        /// The offending value, SI.
        value: f64,
    },
    /// The built-in coefficient table failed to parse (a packaging error).
    #[error("coefficient table, line {line}: {reason}")]
    Table {
        /// 1-based line number in the table file.
        line: usize,
        /// What was wrong.
        reason: &'static str,
    },
}
