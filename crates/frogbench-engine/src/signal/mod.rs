//! Numeric helpers on sampled series shared by the models: the zero-phase Butterworth
//! low-pass ([`filter`]).

pub mod filter;
