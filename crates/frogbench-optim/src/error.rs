//! Typed errors of the optimisation library.

/// Everything that can go wrong when setting up or running an optimisation. Failed evaluations
/// are not errors (they come back in [`crate::Evaluation::failed`]); an error means the
/// request itself cannot be carried out.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimError {
    /// The design variables are unusable (empty, bounds not finite or not ordered, names repeated).
    #[error("invalid design variables: {0}")]
    InvalidVariables(String),
    /// A point has the wrong number of coordinates.
    #[error("point has {got} coordinates, the problem has {expected} design variables")]
    DimensionMismatch {
        /// Number of design variables.
        expected: usize,
        /// Number of coordinates given.
        got: usize,
    },
    /// A coordinate of a start point lies outside its bounds or is not finite.
    #[error("{name} = {value} is outside its bounds [{lower}, {upper}]")]
    OutOfBounds {
        /// Name of the design variable.
        name: String,
        /// The offending value.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A setting is out of its valid range.
    #[error("invalid setting: {0}")]
    InvalidSettings(String),
    /// Every evaluation of the first plan failed: there is nothing to start from.
    #[error("no evaluation succeeded at the start of the optimisation: {0}")]
    NoSuccessfulEvaluation(String),
    /// The design of experiments or the variance set is not usable.
    #[error("invalid design of experiments: {0}")]
    InvalidDesign(String),
    /// A history could not be written or read.
    #[error("history serialisation: {0}")]
    Serialization(String),
    /// The robust wrapper could not evaluate the reference design.
    #[error("reference design: {0}")]
    Reference(String),
}
