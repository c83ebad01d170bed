//! frogbench-models: the models of frogbench, the workbench for the design of railway
//! crossing noses and of the track elasticity under them (C. Wan, "Optimisation of
//! vehicle-track interaction at railway crossings", PhD thesis, TU Delft, 2016).
//!
//! Profiles, crossing geometry, wheel-rail contact, the vehicle, the moving-track and FE track
//! models, the passage simulation and the damage indices, with the small helpers they share
//! (range checks, numeric tables, the SVG writer, linear algebra). SI units in and out; no
//! session, no UI, no file formats and no file system. The study layer (`frogbench-study`)
//! reads the session, the profile files and the data files it names (vehicles, tracks, FE
//! cases, irregularities) and turns them into these models' inputs. See
//! `docs/architecture.md` for the layers and the data flow.

// Float casts saturate (`1e300 as usize` is usize::MAX): conversions of values that can come
// from input go through `num`'s checked helpers.
#![warn(clippy::cast_possible_truncation, clippy::cast_sign_loss)]

pub mod check;
pub mod contact;
pub mod damage;
pub mod geometry;
mod linalg;
pub mod memory;
pub mod num;
pub mod plot;
pub mod profile;
pub mod signal;
pub mod sim;
pub mod track;
pub mod units;
pub mod vehicle;
