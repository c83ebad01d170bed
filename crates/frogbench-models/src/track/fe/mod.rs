//! 2-D finite-element model of a crossing (thesis 2.1; Papers A and B; docs/track_fe.md).
//!
//! The rail is a beam (Timoshenko by default, Euler-Bernoulli on request) of elements of about
//! 0.1 m over some 50 m, on discrete supports: rail pad, sleeper mass, optional under-sleeper
//! pad, ballast (optional ballast mass), each support's values set one by one, the rail section
//! varying along the crossing. A vehicle of masses and Kelvin elements rolls over it at constant
//! speed; each wheel touches the rail through a nonlinear Hertz spring at its moving contact
//! point, over the vertical rail geometry (the wheel trajectory) of the crossing. Time
//! integration is Newmark's average acceleration with the effective matrix factorised once
//! (faer sparse Cholesky) and the contact solved exactly per step by Newton's method on the
//! condensed contact compliance. See `docs/track_fe.md`.
//!
//! SI in and out: the case files that describe a track, a vehicle and a run are read by the
//! study layer (`frogbench_study::data::fe_case`) into these types.
//!
//! Entry points: [`static_response`], [`receptance`], [`simulate`], and [`Simulator`] to
//! reuse the factorisation when only support values change.

// Index loops mirror the matrix formulas of the finite-element method.
#![allow(clippy::needless_range_loop)]

mod assemble;
pub mod beam;
mod contact;
mod factor;
mod massdamping;
pub mod model;
mod monitor;
pub mod newmark;
pub mod outputs;
pub mod panel;
pub mod receptance;
pub mod settings;
pub mod static_;
pub use static_::{static_response, StaticResult};
pub mod trajectory;
pub mod vehicle;

#[cfg(test)]
mod limits_tests;
#[cfg(test)]
mod plain_track_tests;
#[cfg(any(test, feature = "test-designs"))]
#[doc(hidden)]
pub mod test_inputs;

pub use model::{BeamTheory, Kelvin, RailSection, RailZone, Support, TrackModel};
pub use newmark::{simulate, Newmark, SimSettings, Simulator};
pub use outputs::{Constraints, FeRunResult, FeSeries, Limits, SleeperPeaks};
pub use panel::USP_DAMPING_PER_AREA;
pub use receptance::{receptance, ReceptanceCurve, ReceptanceResult};
pub use trajectory::{Irregularity, Trajectory, TrajectoryBase, VdbwnTrajectory};
pub use vehicle::{FeVehicle, FullVehicle, OneWheel};

use thiserror::Error;

/// Standard gravity used for vehicle weights, m/s2.
pub const GRAVITY: f64 = 9.81;

/// Why an FE input or run was rejected.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FeError {
    /// A value is out of range; `field` names it as in the data (`supports[3].pad.stiffness`,
    /// `track.crossing.pad_stiffness_mn_per_m`).
    #[error("invalid `{field}`: {reason}")]
    Invalid {
        /// The offending field.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The linear solver failed (a matrix that is not positive definite).
    #[error("solver: {0}")]
    Solver(String),
}

impl From<crate::check::RangeError> for FeError {
    fn from(e: crate::check::RangeError) -> FeError {
        FeError::invalid(e.key.clone(), e.why())
    }
}

impl FeError {
    /// An [`FeError::Invalid`] for `field`.
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> FeError {
        FeError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }
}
