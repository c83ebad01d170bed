//! The one SVG writer of the engine (plain string building, no dependency), used by every plot
//! (`geometry::plot`, `sim::plot`; the study layer's `problems::plots`) and by the grinding
//! template export (`export::svg`).
//!
//! - [`document`]: escaping, text, the `<svg>` document (px or true scale) and a grid of
//!   documents;
//! - [`colour`]: the colour table of successive series and the greys of grids and frames;
//! - [`axes`]: a [`Frame`] mapping a data range to a rectangle of the drawing, its axes with
//!   ticks;
//! - [`marks`]: polylines, markers, bars, legend entries and notes drawn into a frame.
//!
//! Positions in the drawing are SVG user units (px); data are in whatever units the caller's
//! axes show (mm in the crossing drawings). The functions append to a `String` body; the
//! caller wraps the body into a document.

pub mod axes;
pub mod colour;
pub mod document;
pub mod marks;
#[cfg(test)]
pub(crate) mod tests;

pub use axes::{Axis, Frame};
pub use colour::{colour, COLOURS};
pub use document::{document, document_true_scale, grid, text, well_formed};
pub use marks::{legend_entry, marker, Marker, Shape, Stroke};
