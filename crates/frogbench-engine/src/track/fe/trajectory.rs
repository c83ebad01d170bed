//! The vertical rail geometry of the 2-D model: the height `z(x)` (m, up, x from the nose
//! point TP) that the bottom of each wheel would follow on a rigid track, i.e. the wheel's
//! vertical trajectory over the crossing (thesis 2.1, Paper A Figure A-4), plus irregularities.

use super::model::{finite, positive};
use super::FeError;

/// Paper A Figure A-4: the trajectory from the measured vertical distance between the top of
/// the wing rail and the top of the nose (VDBWN). Zone a: the wheel follows the wing rail,
/// dropping at `wing_drop_slope` from `wing_drop_start_x` (the tread's conicity over the
/// diverging wing rail); zone b, the transition zone: linear; zone c: the nose,
/// `z = -VDBWN(x)` (linear between samples; the last value held after the last sample). With
/// no transition zone given, the wheel rides on the higher of wing line and nose.
#[derive(Debug, Clone, PartialEq)]
pub struct VdbwnTrajectory {
    /// Sample positions from TP, m, increasing.
    pub x: Vec<f64>,
    /// VDBWN at the samples, m (positive: nose below the wing rail top).
    pub vdbwn: Vec<f64>,
    /// Where the wheel starts to drop on the wing rail, m.
    pub wing_drop_start_x: f64,
    /// Drop of the wheel per unit length on the wing rail, m/m (about conicity / alpha).
    pub wing_drop_slope: f64,
    /// Transition zone `[start, end]`, m, inside the samples; `None`: the upper envelope.
    pub transition: Option<(f64, f64)>,
}

/// The base geometry of a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub enum TrajectoryBase {
    /// Level rail, z = 0.
    Flat,
    /// From measured VDBWN (Paper A Figure A-4).
    Vdbwn(VdbwnTrajectory),
    /// A table `(x, z)` (m) exported by another model (e.g. a moving-track wheel trajectory),
    /// linear between points, end values held outside.
    Tabulated {
        /// Positions, m, increasing.
        x: Vec<f64>,
        /// Heights, m.
        z: Vec<f64>,
    },
}

/// A user irregularity added to the base geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Irregularity {
    /// A cosine dip `-depth (1 + cos(2 pi (x - centre) / length)) / 2` over one `length`.
    Dip {
        /// Centre, m.
        centre_x: f64,
        /// Total length, m.
        length: f64,
        /// Depth (positive down), m.
        depth: f64,
    },
    /// `amplitude sin(2 pi (x - start_x) / wavelength)` for `start_x <= x <= end_x`.
    Sine {
        /// Start, m.
        start_x: f64,
        /// End, m.
        end_x: f64,
        /// Wavelength, m.
        wavelength: f64,
        /// Amplitude, m.
        amplitude: f64,
    },
}

/// The vertical rail geometry: a base and irregularities.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Base geometry.
    pub base: TrajectoryBase,
    /// Added irregularities.
    pub irregularities: Vec<Irregularity>,
}

impl Trajectory {
    /// Level rail without irregularities.
    pub fn flat() -> Trajectory {
        Trajectory {
            base: TrajectoryBase::Flat,
            irregularities: Vec::new(),
        }
    }

    /// Checks every value; the error names the field.
    pub fn validate(&self) -> Result<(), FeError> {
        match &self.base {
            TrajectoryBase::Flat => {}
            TrajectoryBase::Vdbwn(v) => {
                table("trajectory.vdbwn", &v.x, &v.vdbwn)?;
                finite("trajectory.vdbwn.wing_drop_start_x", v.wing_drop_start_x)?;
                finite("trajectory.vdbwn.wing_drop_slope", v.wing_drop_slope)?;
                if let Some((a, b)) = v.transition {
                    finite("trajectory.vdbwn.transition_start_x", a)?;
                    finite("trajectory.vdbwn.transition_end_x", b)?;
                    let (x0, x1) = (v.x[0], v.x[v.x.len() - 1]);
                    if !(a < b && a >= x0 && b <= x1) {
                        return Err(FeError::invalid(
                            "trajectory.vdbwn.transition_end_x",
                            "the transition zone must be a non-empty interval inside the VDBWN samples",
                        ));
                    }
                }
            }
            TrajectoryBase::Tabulated { x, z } => table("trajectory.tabulated", x, z)?,
        }
        for (i, irr) in self.irregularities.iter().enumerate() {
            let f = format!("trajectory.irregularities[{i}]");
            match *irr {
                Irregularity::Dip {
                    centre_x,
                    length,
                    depth,
                } => {
                    finite(&format!("{f}.dip.centre_x"), centre_x)?;
                    positive(&format!("{f}.dip.length"), length)?;
                    finite(&format!("{f}.dip.depth"), depth)?;
                }
                Irregularity::Sine {
                    start_x,
                    end_x,
                    wavelength,
                    amplitude,
                } => {
                    finite(&format!("{f}.sine.start_x"), start_x)?;
                    finite(&format!("{f}.sine.end_x"), end_x)?;
                    if end_x <= start_x {
                        return Err(FeError::invalid(
                            format!("{f}.sine.end_x"),
                            "must exceed start_x",
                        ));
                    }
                    positive(&format!("{f}.sine.wavelength"), wavelength)?;
                    finite(&format!("{f}.sine.amplitude"), amplitude)?;
                }
            }
        }
        Ok(())
    }

    /// Height of the rail geometry at `x`, m (up).
    pub fn height(&self, x: f64) -> f64 {
        let base = match &self.base {
            TrajectoryBase::Flat => 0.0,
            TrajectoryBase::Vdbwn(v) => v.height(x),
            TrajectoryBase::Tabulated { x: xs, z } => interp(xs, z, x),
        };
        base + self.irregularities.iter().map(|i| i.height(x)).sum::<f64>()
    }
}

impl VdbwnTrajectory {
    fn wing(&self, x: f64) -> f64 {
        -self.wing_drop_slope * (x - self.wing_drop_start_x).max(0.0)
    }

    fn nose(&self, x: f64) -> f64 {
        -interp(&self.x, &self.vdbwn, x)
    }

    /// Height at `x`, m.
    pub fn height(&self, x: f64) -> f64 {
        match self.transition {
            Some((a, b)) => {
                if x <= a {
                    self.wing(x)
                } else if x >= b {
                    self.nose(x)
                } else {
                    let t = (x - a) / (b - a);
                    (1.0 - t) * self.wing(a) + t * self.nose(b)
                }
            }
            None => {
                if x < self.x[0] {
                    self.wing(x)
                } else {
                    self.wing(x).max(self.nose(x))
                }
            }
        }
    }
}

impl Irregularity {
    /// Height of the irregularity at `x`, m.
    pub fn height(&self, x: f64) -> f64 {
        use std::f64::consts::PI;
        match *self {
            Irregularity::Dip {
                centre_x,
                length,
                depth,
            } => {
                let s = x - centre_x;
                if s.abs() >= 0.5 * length {
                    0.0
                } else {
                    -0.5 * depth * (1.0 + (2.0 * PI * s / length).cos())
                }
            }
            Irregularity::Sine {
                start_x,
                end_x,
                wavelength,
                amplitude,
            } => {
                if x < start_x || x > end_x {
                    0.0
                } else {
                    amplitude * (2.0 * PI * (x - start_x) / wavelength).sin()
                }
            }
        }
    }
}

fn table(field: &str, x: &[f64], z: &[f64]) -> Result<(), FeError> {
    if x.len() != z.len() {
        return Err(FeError::invalid(
            field,
            format!("{} positions but {} values", x.len(), z.len()),
        ));
    }
    if x.len() < 2 {
        return Err(FeError::invalid(field, "needs at least 2 points"));
    }
    for (i, (a, b)) in x.iter().zip(z).enumerate() {
        finite(&format!("{field}.x[{i}]"), *a)?;
        finite(&format!("{field}.z[{i}]"), *b)?;
        if i > 0 && *a <= x[i - 1] {
            return Err(FeError::invalid(
                format!("{field}.x[{i}]"),
                "positions must increase",
            ));
        }
    }
    Ok(())
}

/// Linear interpolation in an increasing table, end values held.
pub(crate) fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if n == 0 {
        return 0.0;
    }
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let i = xs.partition_point(|&v| v <= x) - 1;
    let t = (x - xs[i]) / (xs[i + 1] - xs[i]);
    ys[i] + t * (ys[i + 1] - ys[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vdbwn(transition: Option<(f64, f64)>) -> VdbwnTrajectory {
        VdbwnTrajectory {
            x: vec![0.0, 0.18, 0.36, 0.63],
            vdbwn: vec![23e-3, 5e-3, 3e-3, 0.0],
            wing_drop_start_x: -0.4,
            wing_drop_slope: 1.0 / 180.0,
            transition,
        }
    }

    #[test]
    fn figure_a4_procedure() {
        // Upper envelope: the wheel leaves the wing line where the nose rises above it,
        // between 0.18 m and 0.36 m here (lines -(x+0.4)/180 and -(5 - 2 (x-0.18)/0.18) mm).
        let v = vdbwn(None);
        let t = Trajectory {
            base: TrajectoryBase::Vdbwn(v.clone()),
            irregularities: vec![],
        };
        t.validate().unwrap();
        assert_eq!(t.height(-1.0), 0.0);
        assert!((t.height(0.0) + 0.4 / 180.0).abs() < 1e-15);
        // Far after the nose: nominal.
        assert!(t.height(2.0).abs() < 1e-15);
        // Lowest point is the transfer point on the wing line.
        let xs: Vec<f64> = (0..2000).map(|i| -0.5 + i as f64 * 1e-3).collect();
        let (imin, _) = xs
            .iter()
            .enumerate()
            .map(|(i, &x)| (i, t.height(x)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        let x_low = xs[imin];
        assert!(x_low > 0.18 && x_low < 0.36, "{x_low}");
        // With a transition zone the middle part is linear.
        let t2 = Trajectory {
            base: TrajectoryBase::Vdbwn(vdbwn(Some((0.2, 0.3)))),
            irregularities: vec![],
        };
        let mid = t2.height(0.25);
        assert!((mid - 0.5 * (t2.height(0.2) + t2.height(0.3))).abs() < 1e-15);
    }

    #[test]
    fn dip_and_sine() {
        let d = Irregularity::Dip {
            centre_x: 0.0,
            length: 10.0,
            depth: 8e-3,
        };
        assert!((d.height(0.0) + 8e-3).abs() < 1e-15);
        assert_eq!(d.height(5.0), 0.0);
        let s = Irregularity::Sine {
            start_x: 0.0,
            end_x: 12.0,
            wavelength: 12.0,
            amplitude: 5e-3,
        };
        assert!((s.height(3.0) - 5e-3).abs() < 1e-15);
    }

    #[test]
    fn bad_tables_are_rejected_with_field_names() {
        let mut v = vdbwn(None);
        v.vdbwn.pop();
        let t = Trajectory {
            base: TrajectoryBase::Vdbwn(v),
            irregularities: vec![],
        };
        let e = t.validate().unwrap_err().to_string();
        assert!(e.contains("trajectory.vdbwn"), "{e}");
    }
}
