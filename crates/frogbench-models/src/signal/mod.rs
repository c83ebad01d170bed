//! Numeric helpers on sampled series shared by the models: the zero-phase Butterworth
//! low-pass ([`filter`]) and the Kreisselmeier-Steinhauser smooth maximum ([`ks`]).

pub mod filter;
pub mod ks;
