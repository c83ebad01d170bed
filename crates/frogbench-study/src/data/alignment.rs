//! The user-defined irregularities of a session's track alignment (`[[run.irregularities]]`:
//! `dip`, `sine`, `ramp`, and `measured` two-column files `x_m value_mm`, linear, zero
//! outside) in the units their keys name, and [`alignment`], which adds them to a named case
//! as the models' SI [`Alignment`] components (the shapes: `sim::alignment`).

use crate::csvfile::{self, Row, Table};
use crate::sim::alignment::{Alignment, Component, Direction, RailSide, Shape};
use frogbench_models::units::from_mm;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Shape of a user-defined irregularity (session `kind`; module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IrregularityKind {
    /// A full cosine dip from `start_m` to `end_m`.
    Dip,
    /// A sine of `wavelength_m` between `start_m` and `end_m`.
    Sine,
    /// A half-cosine ramp from `start_m` to `end_m`, then constant.
    Ramp,
    /// A measured file `x_m value_mm`.
    Measured,
}

/// A user-defined irregularity of the track alignment (session `[[run.irregularities]]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrregularitySpec {
    /// The shape.
    pub kind: IrregularityKind,
    /// Which rails.
    pub rail: RailSide,
    /// Lateral (positive towards the rail's field side) or vertical (positive up).
    pub direction: Direction,
    /// Start, m from TP.
    #[serde(default)]
    pub start_m: f64,
    /// End, m from TP.
    #[serde(default)]
    pub end_m: f64,
    /// Amplitude (dip depth with its sign, sine amplitude, ramp height), mm.
    #[serde(default)]
    pub amplitude_mm: f64,
    /// Wavelength of a sine, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_m: Option<f64>,
    /// Measured file (`x_m value_mm` per line), relative to the session folder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
}

/// The named case `name` ("ideal", "irr_1", "irr_2", "irr_3") plus the user irregularities
/// `extra` (measured files relative to `base`); errors name the irregularity
/// (`irregularities[1]: ...`) and the problem in words.
pub fn alignment(name: &str, extra: &[IrregularitySpec], base: &Path) -> Result<Alignment, String> {
    let mut a = Alignment::named(name)?;
    for (i, s) in extra.iter().enumerate() {
        let c = component(s, base).map_err(|e| format!("irregularities[{i}]: {e}"))?;
        a.components.push(c);
    }
    Ok(a)
}

/// The component of one irregularity (a measured file relative to `base`).
fn component(s: &IrregularitySpec, base: &Path) -> Result<Component, String> {
    let shape = match s.kind {
        IrregularityKind::Dip => Shape::Dip,
        IrregularityKind::Ramp => Shape::Ramp,
        IrregularityKind::Sine => match s.wavelength_m {
            Some(w) if w.is_finite() && w > 0.0 => Shape::Sine { wavelength: w },
            _ => return Err("a sine needs wavelength_m > 0".into()),
        },
        IrregularityKind::Measured => {
            let Some(f) = &s.file else {
                return Err("a measured irregularity needs `file`".into());
            };
            let (x, v) = read_two_columns(&crate::fsutil::resolve(base, f))?;
            Shape::Measured { x, v }
        }
    };
    let measured = matches!(shape, Shape::Measured { .. });
    let span_ok = s.start_m.is_finite() && s.end_m.is_finite() && s.end_m > s.start_m;
    if !(measured || span_ok) {
        return Err(format!(
            "end_m {} must be beyond start_m {}",
            s.end_m, s.start_m
        ));
    }
    if !s.amplitude_mm.is_finite() {
        return Err("amplitude_mm must be finite".into());
    }
    let amplitude = if measured {
        1e-3
    } else {
        from_mm(s.amplitude_mm)
    };
    Ok(Component::new(
        s.rail,
        s.direction,
        (s.start_m, s.end_m),
        amplitude,
        shape,
    ))
}

/// The layout of a measured series along the track (an alignment or irregularity file):
/// `x_m value_mm` lines, at least two.
pub const SERIES_TABLE: Table<'static> = Table::loose(&["x_m", "value_mm"], 2);

/// Reads `x_m value_mm` lines (separated by white space, commas or semicolons; '#' comments
/// and blank lines skipped), x strictly increasing, at least two points.
fn read_two_columns(path: &Path) -> Result<(Vec<f64>, Vec<f64>), String> {
    let rows: Vec<Row<(f64, f64)>> =
        csvfile::read(path, &SERIES_TABLE).map_err(|e| e.to_string())?;
    if let Some(w) = rows.windows(2).find(|w| w[1].value.0 <= w[0].value.0) {
        return Err(format!("{}:{}: x must increase", path.display(), w[1].line));
    }
    Ok(rows.iter().map(|r| r.value).unzip())
}

#[cfg(test)]
#[path = "alignment_tests.rs"]
mod tests;
