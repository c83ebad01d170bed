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
//! Further components ([`Component::new`]; the study layer's `[[run.irregularities]]`) add to
//! the named case ([`Shape`]): a dip (`amplitude (1 - cos(2 pi u)) / 2`, u from 0 at `start`
//! to 1 at `end`), a sine (`amplitude sin(2 pi (x - start) / wavelength)` between `start` and
//! `end`), a ramp (`amplitude (1 - cos(pi u)) / 2` from `start` to `end`, then `amplitude`), a
//! measured series (`amplitude` times the series, linear, zero outside).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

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

/// The shape of a component (module docs).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A full cosine dip from `start` to `end`.
    Dip,
    /// A sine between `start` and `end`.
    Sine {
        /// Wavelength, m.
        wavelength: f64,
    },
    /// A half-cosine ramp from `start` to `end`, then constant.
    Ramp,
    /// A measured series, linear between its points, zero outside.
    Measured {
        /// Positions, m from TP, strictly increasing.
        x: Vec<f64>,
        /// Values at `x`, scaled by the component's amplitude.
        v: Vec<f64>,
    },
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
    /// A component on `rail` in `direction` from `start` to `end` (m from TP) of `amplitude`
    /// (m; a measured series' factor from its values to metres).
    pub fn new(
        rail: RailSide,
        direction: Direction,
        (start, end): (f64, f64),
        amplitude: f64,
        shape: Shape,
    ) -> Component {
        Component {
            rail,
            direction,
            start,
            end,
            amplitude,
            shape,
        }
    }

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
    Component::new(rail, d, (start, end), amp, shape)
}

impl Alignment {
    /// The named case `name` ("ideal", "irr_1", "irr_2", "irr_3"); further components are
    /// pushed onto [`Alignment::components`]. An unknown name is refused in words.
    pub fn named(name: &str) -> Result<Alignment, String> {
        use Direction::*;
        use RailSide::*;
        let components = match name {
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

#[cfg(test)]
#[path = "alignment_tests.rs"]
mod tests;
