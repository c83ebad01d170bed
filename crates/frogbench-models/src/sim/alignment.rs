//! Track alignment: rigid offsets of the rails along the track (docs/simulation.md 1; Paper D 6,
//! Paper E 3.2). Offsets are in each rail's own frame: lateral positive towards that rail's
//! field side, vertical positive up, m.
//!
//! Named cases (Paper D Figure D-22; the shapes between the printed numbers are engineering
//! choices):
//! - `irr_1`: vertical dip of 8 mm over 10 m of the crossing-side rail, a full cosine from 5 m
//!   before to 5 m after TP (lowest point at TP);
//! - `irr_2`: lateral serpentine of the opposite (stock-rail side) rail, one sine wave of 12 m
//!   wavelength and 5 mm amplitude from 16 m to 4 m before TP;
//! - `irr_3`: gauge narrowed to 1433 mm from 5 m before to 5 m after TP, both rails moved 1 mm
//!   to the gauge side with 1 m cosine ramps outside that range.
//!
//! User-defined components (session `run.irregularities`) add to the named case: `dip`
//! (`amplitude (1 - cos(2 pi u)) / 2`, u from 0 at `start` to 1 at `end`), `sine`
//! (`amplitude sin(2 pi (x - start) / wavelength)` between `start` and `end`), `ramp`
//! (`amplitude (1 - cos(pi u)) / 2` from `start` to `end`, then `amplitude`), `measured` (a
//! two-column text file `x_m value_mm`, linear, zero outside).

use crate::csvfile::{self, Row, Table};
use crate::units::from_mm;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::Path;

/// Which rails an irregularity moves (session `rail`: "crossing", "opposite", "both").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RailSide {
    /// The crossing-side rail.
    Crossing,
    /// The opposite (stock-rail side) rail.
    Opposite,
    /// Both rails.
    Both,
}

/// Direction of an offset (session `direction`: "lateral", "vertical").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Lateral, positive towards the rail's field side.
    Lateral,
    /// Vertical, positive up.
    Vertical,
}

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

#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Dip,
    Sine { wavelength: f64 },
    Ramp,
    Measured { x: Vec<f64>, v: Vec<f64> },
}

/// One component of an alignment (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Which rails.
    pub rail: RailSide,
    /// Which direction.
    pub direction: Direction,
    start: f64,
    end: f64,
    amplitude: f64,
    shape: Shape,
}

impl Component {
    fn value(&self, x: f64) -> f64 {
        let span = self.end - self.start;
        match &self.shape {
            Shape::Dip if x > self.start && x < self.end => {
                let u = (x - self.start) / span;
                self.amplitude * 0.5 * (1.0 - (2.0 * PI * u).cos())
            }
            Shape::Sine { wavelength } if x > self.start && x < self.end => {
                self.amplitude * (2.0 * PI * (x - self.start) / wavelength).sin()
            }
            Shape::Ramp if x >= self.end => self.amplitude,
            Shape::Ramp if x > self.start => {
                let u = (x - self.start) / span;
                self.amplitude * 0.5 * (1.0 - (PI * u).cos())
            }
            Shape::Measured { x: xs, v } if !xs.is_empty() && x >= xs[0] => {
                let k = xs.partition_point(|&q| q <= x);
                if k >= xs.len() {
                    return if x == xs[xs.len() - 1] {
                        self.amplitude * v[v.len() - 1]
                    } else {
                        0.0
                    };
                }
                let (x0, x1) = (xs[k - 1], xs[k]);
                self.amplitude * (v[k - 1] + (v[k] - v[k - 1]) * (x - x0) / (x1 - x0))
            }
            _ => 0.0,
        }
    }
}

/// Offsets of both rails at one `x`, m (each in its own frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailOffsets {
    /// Crossing-side rail: (lateral, vertical).
    pub crossing: (f64, f64),
    /// Opposite rail: (lateral, vertical).
    pub opposite: (f64, f64),
}

/// A track alignment: the sum of its components.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Alignment {
    /// The components.
    pub components: Vec<Component>,
}

fn comp(rail: RailSide, d: Direction, start: f64, end: f64, amp: f64, shape: Shape) -> Component {
    Component {
        rail,
        direction: d,
        start,
        end,
        amplitude: amp,
        shape,
    }
}

impl Alignment {
    /// The named case `name` ("ideal", "irr_1", "irr_2", "irr_3") plus the user components
    /// (measured files relative to `base`). Errors name the problem in words.
    pub fn new(name: &str, extra: &[IrregularitySpec], base: &Path) -> Result<Alignment, String> {
        use Direction::*;
        use RailSide::*;
        let mut components = match name {
            "ideal" => Vec::new(),
            "irr_1" => vec![comp(Crossing, Vertical, -5.0, 5.0, -8e-3, Shape::Dip)],
            "irr_2" => vec![comp(
                Opposite,
                Lateral,
                -16.0,
                -4.0,
                5e-3,
                Shape::Sine { wavelength: 12.0 },
            )],
            "irr_3" => vec![
                comp(Both, Lateral, -6.0, -5.0, -1e-3, Shape::Ramp),
                comp(Both, Lateral, 5.0, 6.0, 1e-3, Shape::Ramp),
            ],
            other => {
                return Err(format!(
                    "unknown alignment {other:?}: expected \"ideal\", \"irr_1\", \"irr_2\" or \"irr_3\""
                ))
            }
        };
        for (i, s) in extra.iter().enumerate() {
            components.push(component(s, base).map_err(|e| format!("irregularities[{i}]: {e}"))?);
        }
        Ok(Alignment { components })
    }

    /// Offsets at `x` (m from TP).
    pub fn at(&self, x: f64) -> RailOffsets {
        let mut o = RailOffsets::default();
        for c in &self.components {
            let v = c.value(x);
            if v == 0.0 {
                continue;
            }
            for (side, target) in [
                (RailSide::Crossing, &mut o.crossing),
                (RailSide::Opposite, &mut o.opposite),
            ] {
                if c.rail == side || c.rail == RailSide::Both {
                    match c.direction {
                        Direction::Lateral => target.0 += v,
                        Direction::Vertical => target.1 += v,
                    }
                }
            }
        }
        o
    }
}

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
    Ok(comp(
        s.rail,
        s.direction,
        s.start_m,
        s.end_m,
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
