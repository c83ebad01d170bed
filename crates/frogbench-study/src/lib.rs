//! frogbench-study: the study layer of frogbench. The session format and the data files it
//! names (read into the models' SI types: `data`; the crossing design's schema and its
//! resolution into SI: `design`; the profile and slice-set readers and writers:
//! `profile_io`), the file primitives under them (atomic writes and bounded reads: `fsutil`;
//! versioned sets of files: `fileset`; delimited tables: `csvfile`), the runs of the models a session describes (`run`), the
//! thesis' optimisation problems I-IV on the models (`problems`), campaigns over designs,
//! wheels, alignments, speeds, loads and friction (`campaign`), and the exports (grinding
//! templates, slice sets).
//!
//! It sits on the models (`frogbench-models`, SI in and out) and the generic optimisation
//! library (`frogbench-optim`); the job layer and the binary sit on it. Nothing here prints or
//! touches a terminal. See `docs/architecture.md`.

#![warn(clippy::cast_possible_truncation, clippy::cast_sign_loss)]

// The models' modules, named at this crate's root so that the study code reads
// `crate::geometry` as the models' geometry.
pub(crate) use frogbench_models::{
    check, contact, damage, geometry, memory, num, plot, profile, signal, sim, track, units,
    vehicle,
};
pub(crate) use frogbench_optim as optim;

pub mod campaign;
pub mod csvfile;
pub mod data;
pub mod design;
pub mod export;
pub mod fileset;
pub mod fsutil;
pub mod grinding;
#[cfg(test)]
mod model_tests;
pub mod problems;
pub mod profile_io;
pub mod ranges;
pub mod run;
pub mod session;
pub mod session_layout;

/// The repository's top folder (profiles, sessions, docs), for the study layer's tests.
#[cfg(test)]
pub(crate) const REPO_ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
