//! The track model in SI units: a rail (beam sections by zone) on discrete supports, each
//! support a chain rail -pad- sleeper -[USP]- ballast top -ballast- ground.

use super::FeError;
use serde::{Deserialize, Serialize};

/// Largest number of rail elements (and of supports) a model may have: 20 km at 0.1 m.
pub const MAX_ELEMENTS: usize = 200_000;

/// Beam theory of the rail elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BeamTheory {
    /// Bending only, no shear deformation, no rotary inertia.
    EulerBernoulli,
    /// Shear deformation and rotary inertia (the default; see docs/track_fe.md).
    #[default]
    Timoshenko,
}

/// A rail cross-section (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailSection {
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Shear modulus, Pa.
    pub shear_modulus: f64,
    /// Density, kg/m3.
    pub density: f64,
    /// Cross-sectional area, m2.
    pub area: f64,
    /// Second moment of area about the horizontal axis, m4.
    pub inertia: f64,
    /// Timoshenko shear coefficient kappa (dimensionless).
    pub shear_coefficient: f64,
}

impl RailSection {
    /// The plain 54E1 (UIC54) rail: A = 69.77 cm2, I = 2346 cm4, E = 210 GPa, G = 81 GPa,
    /// 7850 kg/m3 (54.77 kg/m), kappa = 0.4 (EN 13674-1 vendor tables; kappa as commonly used
    /// for rail sections, e.g. Grassie et al. 1982 use 0.34-0.4).
    pub fn uic54() -> RailSection {
        RailSection {
            youngs_modulus: 210.0e9,
            shear_modulus: 81.0e9,
            density: 7850.0,
            area: 69.77e-4,
            inertia: 2346.0e-8,
            shear_coefficient: 0.4,
        }
    }

    /// Bending stiffness EI, N m2.
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.inertia
    }

    /// Mass per length rho A, kg/m.
    pub fn mass_per_length(&self) -> f64 {
        self.density * self.area
    }

    fn validate(&self, field: &str) -> Result<(), FeError> {
        positive(&format!("{field}.youngs_modulus"), self.youngs_modulus)?;
        positive(&format!("{field}.shear_modulus"), self.shear_modulus)?;
        positive(&format!("{field}.density"), self.density)?;
        positive(&format!("{field}.area"), self.area)?;
        positive(&format!("{field}.inertia"), self.inertia)?;
        positive(
            &format!("{field}.shear_coefficient"),
            self.shear_coefficient,
        )
    }
}

/// A rail section applied to the elements whose midpoints lie in `[x_from, x_to)` (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailZone {
    /// Start of the zone, m.
    pub x_from: f64,
    /// End of the zone, m.
    pub x_to: f64,
    /// The section in the zone.
    pub section: RailSection,
}

pub use crate::track::Kelvin;

impl Kelvin {
    fn validate(&self, field: &str) -> Result<(), FeError> {
        positive(&format!("{field}.stiffness"), self.stiffness)?;
        non_negative(&format!("{field}.damping"), self.damping)
    }
}

/// One discrete support (a rail seat on a sleeper), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Support {
    /// Position along the track, m (a node of the rail mesh is placed here).
    pub x: f64,
    /// Rail pad between rail and sleeper.
    pub pad: Kelvin,
    /// Sleeper mass carried by this rail seat (half a sleeper), kg.
    pub sleeper_mass: f64,
    /// Under-sleeper pad between sleeper and ballast top, if any.
    pub usp: Option<Kelvin>,
    /// Ballast between ballast top and ground.
    pub ballast: Kelvin,
    /// Ballast mass moving with the ballast top, kg (0: none). Without a USP the ballast top
    /// is the sleeper, so this mass moves with the sleeper.
    pub ballast_mass: f64,
    /// Bearing area of this rail seat (half the sleeper's), m2 (informative: USP and ballast
    /// values of a data file are moduli times this area).
    pub area: f64,
}

impl Support {
    /// Static stiffness of the support at the rail, N/m: pad, USP and ballast in series.
    pub fn static_stiffness(&self) -> f64 {
        let mut flex = 1.0 / self.pad.stiffness + 1.0 / self.ballast.stiffness;
        if let Some(u) = self.usp {
            flex += 1.0 / u.stiffness;
        }
        1.0 / flex
    }

    fn validate(&self, field: &str) -> Result<(), FeError> {
        finite(&format!("{field}.x"), self.x)?;
        self.pad.validate(&format!("{field}.pad"))?;
        positive(&format!("{field}.sleeper_mass"), self.sleeper_mass)?;
        if let Some(u) = &self.usp {
            u.validate(&format!("{field}.usp"))?;
        }
        self.ballast.validate(&format!("{field}.ballast"))?;
        non_negative(&format!("{field}.ballast_mass"), self.ballast_mass)?;
        non_negative(&format!("{field}.area"), self.area)
    }
}

/// The 2-D track model: a rail over `[x_start, x_end]` (m) on discrete supports.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackModel {
    /// Start of the rail, m (x = 0 is the nose point TP).
    pub x_start: f64,
    /// End of the rail, m.
    pub x_end: f64,
    /// Largest rail element length, m (elements are shortened to fit between supports and
    /// zone boundaries).
    pub element_length: f64,
    /// Largest rail element length away from the crossing, m: elements whose interval lies
    /// more than [`FINE_MARGIN`] outside the crossing zone are at most this long (`None`: the
    /// whole rail at `element_length`). The crossing outputs are taken in the fine part; the
    /// coarse part carries the wheels to and from it.
    pub far_element_length: Option<f64>,
    /// Beam theory of the rail elements.
    pub beam: BeamTheory,
    /// Rail section outside every zone.
    pub rail: RailSection,
    /// Rail sections by zone (the crossing), non-overlapping.
    pub rail_zones: Vec<RailZone>,
    /// Supports, by increasing `x`.
    pub supports: Vec<Support>,
    /// The crossing zone `[from, to]` (m) over which the run outputs are taken; the whole rail
    /// when `None`.
    pub crossing_zone: Option<(f64, f64)>,
}

/// Distance outside the crossing zone within which the rail keeps `element_length`, m (three
/// sleeper spacings: the impact's near field and the wheels' approach).
pub const FINE_MARGIN: f64 = 1.8;

impl TrackModel {
    /// Largest element length for the interval `[a, b]` (m) of the mesh.
    pub fn element_length_for(&self, a: f64, b: f64) -> f64 {
        match (self.far_element_length, self.crossing_zone) {
            (Some(f), Some((za, zb))) if b <= za - FINE_MARGIN || a >= zb + FINE_MARGIN => f,
            _ => self.element_length,
        }
    }

    /// A uniform track over `[x_start, x_end]` (m) with `support` repeated at `spacing` (m),
    /// the first support half a spacing from the start; no zones, no crossing zone.
    pub fn uniform(
        x_start: f64,
        x_end: f64,
        spacing: f64,
        rail: RailSection,
        support: Support,
    ) -> TrackModel {
        let mut supports = Vec::new();
        if spacing > 0.0 && spacing.is_finite() {
            let mut x = x_start + 0.5 * spacing;
            while x <= x_end - 0.5 * spacing + 1e-9 {
                supports.push(Support { x, ..support });
                x += spacing;
            }
        }
        TrackModel {
            x_start,
            x_end,
            element_length: 0.1,
            far_element_length: None,
            beam: BeamTheory::Timoshenko,
            rail,
            rail_zones: Vec::new(),
            supports,
            crossing_zone: None,
        }
    }

    /// Checks every value; the error names the offending field (`supports[3].pad.stiffness`).
    pub fn validate(&self) -> Result<(), FeError> {
        finite("x_start", self.x_start)?;
        finite("x_end", self.x_end)?;
        if self.x_end <= self.x_start {
            return Err(FeError::invalid("x_end", "must be larger than x_start"));
        }
        positive("element_length", self.element_length)?;
        if let Some(f) = self.far_element_length {
            positive("far_element_length", f)?;
            if f < self.element_length || f > 1.0 {
                return Err(FeError::invalid(
                    "far_element_length",
                    format!(
                        "must lie between element_length ({} m) and 1 m, got {}",
                        crate::check::show(self.element_length),
                        crate::check::show(f)
                    ),
                ));
            }
        }
        if self.element_length > 1.0 {
            return Err(FeError::invalid("element_length", "must be at most 1 m"));
        }
        if (self.x_end - self.x_start) / self.element_length > MAX_ELEMENTS as f64 {
            return Err(FeError::invalid(
                "element_length",
                format!("more than {MAX_ELEMENTS} rail elements"),
            ));
        }
        if self.supports.len() > MAX_ELEMENTS {
            return Err(FeError::invalid(
                "supports",
                format!("more than {MAX_ELEMENTS} supports"),
            ));
        }
        self.rail.validate("rail")?;
        for (i, z) in self.rail_zones.iter().enumerate() {
            let f = format!("rail_zones[{i}]");
            finite(&format!("{f}.x_from"), z.x_from)?;
            finite(&format!("{f}.x_to"), z.x_to)?;
            if z.x_to <= z.x_from {
                return Err(FeError::invalid(
                    format!("{f}.x_to"),
                    "must be larger than x_from",
                ));
            }
            z.section.validate(&format!("{f}.section"))?;
        }
        if self.supports.len() < 2 {
            return Err(FeError::invalid(
                "supports",
                "at least 2 supports are needed",
            ));
        }
        for (i, s) in self.supports.iter().enumerate() {
            let f = format!("supports[{i}]");
            s.validate(&f)?;
            if s.x < self.x_start || s.x > self.x_end {
                return Err(FeError::invalid(format!("{f}.x"), "outside the rail"));
            }
            if i > 0 && s.x <= self.supports[i - 1].x + 1e-6 {
                return Err(FeError::invalid(
                    format!("{f}.x"),
                    "supports must be in increasing x, at least 1 micrometre apart",
                ));
            }
        }
        if let Some((a, b)) = self.crossing_zone {
            finite("crossing_zone.0", a)?;
            finite("crossing_zone.1", b)?;
            if b <= a {
                return Err(FeError::invalid("crossing_zone", "end must be after start"));
            }
        }
        Ok(())
    }

    /// Rail section of an element whose midpoint is at `x` (m).
    pub fn section_at(&self, x: f64) -> &RailSection {
        self.rail_zones
            .iter()
            .find(|z| x >= z.x_from && x < z.x_to)
            .map(|z| &z.section)
            .unwrap_or(&self.rail)
    }

    /// The crossing zone (m), or the whole rail.
    pub fn output_zone(&self) -> (f64, f64) {
        self.crossing_zone.unwrap_or((self.x_start, self.x_end))
    }

    /// Index of the support nearest to `x` (m); `None` without supports.
    pub fn nearest_support(&self, x: f64) -> Option<usize> {
        (0..self.supports.len()).min_by(|&a, &b| {
            let da = (self.supports[a].x - x).abs();
            let db = (self.supports[b].x - x).abs();
            da.total_cmp(&db)
        })
    }

    /// Local support spacing at support `i`, m: the mean of its distances to its neighbours.
    pub fn spacing_at(&self, i: usize) -> f64 {
        let s = &self.supports;
        match (i.checked_sub(1).and_then(|j| s.get(j)), s.get(i + 1)) {
            (Some(a), Some(b)) => 0.5 * (b.x - a.x),
            (Some(a), None) => s[i].x - a.x,
            (None, Some(b)) => b.x - s[i].x,
            (None, None) => 0.0,
        }
    }
}

/// `Err` unless `v` is finite ([`crate::check::finite`]).
pub(crate) fn finite(field: &str, v: f64) -> Result<(), FeError> {
    Ok(crate::check::finite(field, v)?)
}

/// `Err` unless `v` is finite and > 0 ([`crate::check::positive`]).
pub(crate) fn positive(field: &str, v: f64) -> Result<(), FeError> {
    Ok(crate::check::positive(field, v)?)
}

/// `Err` unless `v` is finite and >= 0 ([`crate::check::non_negative`]).
pub(crate) fn non_negative(field: &str, v: f64) -> Result<(), FeError> {
    Ok(crate::check::non_negative(field, v)?)
}

#[cfg(test)]
mod tests {
    use super::super::test_inputs::plain_support;
    use super::*;

    #[test]
    fn validation_names_fields() {
        let mut m = TrackModel::uniform(-5.0, 5.0, 0.6, RailSection::uic54(), plain_support());
        assert!(m.validate().is_ok());
        m.supports[3].pad.stiffness = -1.0;
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("supports[3].pad.stiffness"), "{e}");
        m.supports[3].pad.stiffness = 1e8;
        m.supports[2].sleeper_mass = 0.0;
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("supports[2].sleeper_mass"), "{e}");
        m.supports[2].sleeper_mass = 140.0;
        m.element_length = 1e-7;
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("element_length"), "{e}");
    }

    #[test]
    fn series_stiffness() {
        let s = plain_support();
        let k = s.static_stiffness();
        assert!((k - 1.0 / (1.0 / 200e6 + 1.0 / 40e6)).abs() < 1e-6);
    }
}
