//! The vertical rail geometry of the 2-D model: the height `z(x)` (m, up, x from the nose
//! point TP) that the bottom of each wheel would follow on a rigid track, i.e. the wheel's
//! vertical trajectory over the crossing (thesis 2.1, Paper A Figure A-4), plus irregularities.

use super::model::{finite, positive};
use super::FeError;
use crate::check::show;
use crate::num::{ceil_index, count, floor_index, MAX_GRID};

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

/// The vertical rail geometry: a base and irregularities, seen by the wheel through its
/// contact patch.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Base geometry.
    pub base: TrajectoryBase,
    /// Added irregularities.
    pub irregularities: Vec<Irregularity>,
    /// Length of the moving average the wheel applies to the geometry, m (0: none): the
    /// wheel cannot follow a slope change shorter than the length over which it is in contact
    /// with the rail, so a kink of the geometry becomes a parabolic arc of this length and the
    /// vertical velocity changes over `smoothing_length / speed` instead of in one instant
    /// (docs/track_fe.md, "Wheel input").
    pub smoothing_length: f64,
}

impl Trajectory {
    /// Level rail without irregularities.
    pub fn flat() -> Trajectory {
        Trajectory {
            base: TrajectoryBase::Flat,
            irregularities: Vec::new(),
            smoothing_length: 0.0,
        }
    }

    /// Checks every value; the error names the field.
    pub fn validate(&self) -> Result<(), FeError> {
        let l = self.smoothing_length;
        if !(l.is_finite() && (0.0..=MAX_SMOOTHING_LENGTH).contains(&l)) {
            return Err(FeError::invalid(
                "trajectory.smoothing_length",
                format!(
                    "must be a length in 0..={} m (0: no smoothing; a wheel's contact is some \
                     0.01-0.02 m long), got {} m",
                    show(MAX_SMOOTHING_LENGTH),
                    show(l)
                ),
            ));
        }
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

    /// Height of the geometry as the wheel sees it at `x`, m (up): [`Trajectory::raw_height`]
    /// averaged over `smoothing_length` centred on `x` (trapezoidal rule on 0.5 mm; the
    /// time loop uses [`Trajectory::sampled`] instead).
    pub fn height(&self, x: f64) -> f64 {
        let l = self.smoothing_length;
        if l <= 0.0 {
            return self.raw_height(x);
        }
        // `validate` bounds the length to MAX_SMOOTHING_LENGTH (2 000 samples).
        let n = ceil_index(l / SAMPLE_STEP, MAX_GRID).max(2);
        let h = l / n as f64;
        let ends = 0.5 * (self.raw_height(x - 0.5 * l) + self.raw_height(x + 0.5 * l));
        let inner: f64 = (1..n)
            .map(|k| self.raw_height(x - 0.5 * l + k as f64 * h))
            .sum();
        (ends + inner) * h / l
    }

    /// The smoothed height sampled every [`SAMPLE_STEP`] over `[lo, hi]` (m), for fast
    /// look-ups: the moving average by running sums of the trapezoidal rule, equal to
    /// [`Trajectory::height`] at the samples to round-off.
    /// Refused when the span needs more than [`MAX_GRID`] samples (500 m).
    pub(crate) fn sampled(&self, lo: f64, hi: f64) -> Result<SampledTrajectory, FeError> {
        let l = self.smoothing_length;
        // `validate` bounds the length to MAX_SMOOTHING_LENGTH (1 000 samples each side).
        let m = ceil_index(0.5 * l / SAMPLE_STEP, MAX_GRID);
        let half = if l > 0.0 { m.max(1) } else { 0 };
        let n = count(((hi - lo) / SAMPLE_STEP).ceil(), MAX_GRID).ok_or_else(|| {
            FeError::invalid(
                "settings.duration",
                format!(
                    "the wheels travel {} m, more than the {} m the wheel's geometry is \
                     tabulated over (every {} m): shorten the duration",
                    show(hi - lo),
                    show(MAX_GRID as f64 * SAMPLE_STEP),
                    show(SAMPLE_STEP)
                ),
            )
        })? + 1;
        let x0 = lo - half as f64 * SAMPLE_STEP;
        let raw: Vec<f64> = (0..n + 2 * half)
            .map(|i| self.raw_height(x0 + i as f64 * SAMPLE_STEP))
            .collect();
        let z = if half == 0 {
            raw
        } else {
            // Window of 2 half + 1 samples (the length rounded to whole steps).
            let mut cum = vec![0.0; raw.len()];
            for i in 1..raw.len() {
                cum[i] = cum[i - 1] + 0.5 * (raw[i - 1] + raw[i]);
            }
            (0..n)
                .map(|i| (cum[i + 2 * half] - cum[i]) / (2 * half) as f64)
                .collect()
        };
        Ok(SampledTrajectory {
            x0: lo,
            inv_dx: 1.0 / SAMPLE_STEP,
            z,
        })
    }

    /// Height of the rail geometry at `x` before the wheel's averaging, m (up).
    pub fn raw_height(&self, x: f64) -> f64 {
        let base = match &self.base {
            TrajectoryBase::Flat => 0.0,
            TrajectoryBase::Vdbwn(v) => v.height(x),
            TrajectoryBase::Tabulated { x: xs, z } => interp(xs, z, x),
        };
        base + self.irregularities.iter().map(|i| i.height(x)).sum::<f64>()
    }
}

/// The longest smoothing length of a trajectory, m (1 m: fifty times a wheel's contact length,
/// which is some 10-20 mm, Wan 2016, Paper B; the bound keeps the averaging grid small).
pub const MAX_SMOOTHING_LENGTH: f64 = 1.0;

/// Sample step of [`Trajectory::sampled`] and of the averaging in [`Trajectory::height`], m.
pub const SAMPLE_STEP: f64 = 0.5e-3;

/// The wheel's geometry on a uniform grid (see [`Trajectory::sampled`]).
#[derive(Debug, Clone)]
pub(crate) struct SampledTrajectory {
    x0: f64,
    inv_dx: f64,
    z: Vec<f64>,
}

impl SampledTrajectory {
    /// Height at `x`, m: linear between samples, end values held.
    pub fn height(&self, x: f64) -> f64 {
        let s = ((x - self.x0) * self.inv_dx).max(0.0);
        let i = floor_index(s, self.z.len() - 2);
        let t = (s - i as f64).min(1.0);
        self.z[i] + t * (self.z[i + 1] - self.z[i])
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
            smoothing_length: 0.0,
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
            smoothing_length: 0.0,
        };
        let mid = t2.height(0.25);
        assert!((mid - 0.5 * (t2.height(0.2) + t2.height(0.3))).abs() < 1e-15);
    }

    #[test]
    fn contact_length_average_rounds_a_kink() {
        // A kink z = s max(0, x) averaged over L: exactly s L / 8 at the kink, unchanged beyond
        // L / 2, a parabola between (closed form (x + L/2)^2 s / (2 L)); the sampled table used
        // by the time loop agrees with the direct average within the linear interpolation error of the 0.5 mm grid
        // (kappa h^2 / 8 = 6e-9 m here).
        let (s, l) = (8e-3, 0.04);
        let t = Trajectory {
            base: TrajectoryBase::Tabulated {
                x: vec![-1.0, 0.0, 1.0],
                z: vec![0.0, 0.0, s],
            },
            irregularities: vec![],
            smoothing_length: l,
        };
        t.validate().unwrap();
        assert!(
            (t.height(0.0) - s * l / 8.0).abs() < 1e-12,
            "{}",
            t.height(0.0)
        );
        assert!((t.height(0.03) - s * 0.03).abs() < 1e-12);
        assert!(t.height(-0.03).abs() < 1e-15);
        let x = -0.01;
        let e = (x + 0.5 * l) * (x + 0.5 * l) * s / (2.0 * l);
        assert!((t.height(x) - e).abs() < 1e-12, "{} {e}", t.height(x));
        let table = t.sampled(-0.5, 0.5).unwrap();
        for x in [-0.015, -0.004, 0.0, 0.0071, 0.02] {
            assert!((table.height(x) - t.height(x)).abs() < 1e-8, "{x}");
        }
        // Without averaging the table is the raw geometry.
        let raw = Trajectory {
            smoothing_length: 0.0,
            ..t.clone()
        };
        assert!((raw.sampled(-0.5, 0.5).unwrap().height(0.3) - 0.3 * s).abs() < 1e-12);
        // A negative or non-finite length is refused, naming the field.
        for bad in [-1e-3, f64::NAN] {
            let e = Trajectory {
                smoothing_length: bad,
                ..t.clone()
            }
            .validate()
            .unwrap_err()
            .to_string();
            assert!(e.contains("trajectory.smoothing_length"), "{e}");
        }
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
            smoothing_length: 0.0,
        };
        let e = t.validate().unwrap_err().to_string();
        assert!(e.contains("trajectory.vdbwn"), "{e}");
    }
}
