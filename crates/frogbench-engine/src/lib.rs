//! frogbench-engine: the computations of frogbench, the workbench for the design of railway
//! crossing noses and of the track elasticity under them (C. Wan, "Optimisation of
//! vehicle-track interaction at railway crossings", PhD thesis, TU Delft, 2016).
//!
//! Profiles, crossing geometry, wheel-rail contact, the vehicle, the moving-track and FE track
//! models, damage indices, optimisation and exports. The engine never prints and never touches
//! a terminal; it depends on no UI, terminal, progress-bar, file-watching or CLI crate. The
//! command line and the workbench (the `frogbench` package) sit on top of it. SI units inside;
//! millimetres and kilonewtons only at the edges, where names say so (`x_mm`). See
//! `docs/architecture.md` for the modules and the data flow.

// Float casts saturate (`1e300 as usize` is usize::MAX): conversions of values that can come
// from input go through `num`'s checked helpers.
#![warn(clippy::cast_possible_truncation, clippy::cast_sign_loss)]

pub mod campaign;
pub mod check;
pub mod contact;
pub mod csvfile;
pub mod damage;
pub mod datafile;
pub mod export;
pub mod fileset;
pub mod fsutil;
pub mod geometry;
mod linalg;
pub mod memory;
pub mod num;
pub mod optim;
pub(crate) mod plot;
pub mod profile;
pub mod run;
pub mod session;
pub mod session_layout;
pub mod signal;
pub mod sim;
pub mod track;
pub mod vehicle;

/// The repository's top folder (profiles, sessions, docs), for the engine's tests.
#[cfg(test)]
mod datafile_ranges_tests;
#[cfg(test)]
pub(crate) const REPO_ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
