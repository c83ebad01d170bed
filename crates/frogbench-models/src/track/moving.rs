//! The "moving track" of the vehicle-turnout model (thesis 2.2; Papers C 3, D 2):
//! under each wheel a rigid rail mass and a sleeper mass travelling with the wheel, connected
//! by linear spring-dampers rail-sleeper (rail pad) and sleeper-ground (ballast), vertically and
//! laterally. Uniform along the track by definition.
//!
//! How the masses relate to a beam on discrete supports (the issue asks to say how): a rail of
//! bending stiffness `EI` and mass `m'` per metre on supports of pad stiffness `k_pad` and
//! ballast stiffness `k_bal` (in series, `k_s`) at spacing `a` is, smeared out, a Winkler beam on
//! a foundation of modulus `k = k_s / a` (docs/parameters.md, closed forms). Its static point
//! stiffness is `K = 2 k / beta` with `beta = (k / (4 EI))^(1/4)`, i.e. the foundation under an
//! effective length `L = 2 / beta`. The moving track takes every per-metre quantity of the
//! two-layer support over that length: rail mass `m' L`, sleeper mass `(m_s / a) L`, pad and
//! ballast stiffness and damping `(k / a) L`, `(c / a) L`. Then
//!
//! - the static stiffness of the moving track equals the Winkler point stiffness `2 k / beta`;
//! - its two natural frequencies equal the cut-on frequencies of the continuously supported
//!   two-layer track (rail and sleepers in phase on the ballast: the "full-track resonance";
//!   rail on the pads: the "pad resonance"), which is what the point receptance of the beam on
//!   discrete supports shows below the pinned-pinned frequency (about 1 kHz for 54E1 at 0.6 m),
//!   the range of the thesis' 500 Hz filter. The tests compare both with a beam on discrete
//!   supports (Euler-Bernoulli elements, every support modelled).
//!
//! The same construction is applied laterally with the lateral bending stiffness of the rail and
//! the lateral pad and ballast values, so the vertical and lateral chains have different
//! equivalent masses. Rail roll is not modelled.

use crate::check::X_LIMIT_M;
use crate::datafile;
use crate::units::{from_gpa, from_kn_s_per_m, from_mn_per_m};
use serde::Deserialize;
use std::path::Path;

/// The built-in track data file (`profiles/tracks/ballasted_54e1.toml`).
pub const DEFAULT_TRACK_TOML: &str =
    include_str!("../../../../profiles/tracks/ballasted_54e1.toml");
/// Name of the built-in track data.
pub const DEFAULT_TRACK_NAME: &str = "ballasted_54e1";

/// Why track data could not be read (file, key and what was expected).
pub type TrackError = crate::datafile::DataFileError;

/// Rail section data of a track file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RailData {
    /// Mass per metre, kg/m.
    pub mass_kg_per_m: f64,
    /// Young's modulus, GPa.
    pub youngs_modulus_gpa: f64,
    /// Second moment of area for vertical bending, cm^4.
    pub vertical_inertia_cm4: f64,
    /// Second moment of area for lateral bending, cm^4.
    pub lateral_inertia_cm4: f64,
}

/// Sleeper data of a track file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SleeperData {
    /// Sleeper spacing, m.
    pub spacing_m: f64,
    /// Sleeper mass per rail seat (half a sleeper), kg.
    pub mass_per_rail_seat_kg: f64,
}

/// Lateral supports of a track file (per rail seat).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralData {
    /// Lateral pad (fastening) stiffness, MN/m.
    pub pad_stiffness_mn_per_m: f64,
    /// Lateral pad damping, kN s/m.
    pub pad_damping_kns_per_m: f64,
    /// Lateral ballast stiffness, MN/m.
    pub ballast_stiffness_mn_per_m: f64,
    /// Lateral ballast damping, kN s/m.
    pub ballast_damping_kns_per_m: f64,
}

/// The check rail on the opposite side of the crossing.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckRailData {
    /// Start of the check rail, m from TP (negative: before).
    pub start_m: f64,
    /// End of the check rail, m from TP.
    pub end_m: f64,
    /// Check flangeway: gauge point of the stock rail to the check rail's face, mm.
    pub flangeway_mm: f64,
    /// Length of the flared ends, m.
    pub flare_length_m: f64,
    /// Extra flangeway at the very ends of the flares, mm.
    pub flare_mm: f64,
    /// Contact constant `C` of `F = C d^1.5`, GN/m^1.5.
    pub contact_constant_gn_per_m1_5: f64,
}

/// A track data file (`profiles/tracks/*.toml`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackData {
    /// Short name.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Rail section.
    pub rail: RailData,
    /// Sleepers.
    pub sleeper: SleeperData,
    /// Lateral supports.
    pub lateral: LateralData,
    /// Check rail.
    pub check_rail: CheckRailData,
}

impl TrackData {
    /// Parses and checks track data; `origin` names the source in errors.
    pub fn parse(text: &str, origin: &str) -> Result<TrackData, TrackError> {
        let d: TrackData = datafile::parse(text, origin)?;
        // Physical ranges, far wider than any track (the built-in 54E1 data sit well inside):
        // rails of 30-80 kg/m with E = 200-210 GPa and I = 500-4 000 cm^4 (EN 13674-1; 60E1
        // 3 038 cm^4), crossings up to some 1e4 cm^4; sleepers 0.5-0.75 m apart with
        // 100-200 kg per rail seat, long bearers heavier; lateral pads and ballast of 5-200
        // MN/m and 0-100 kN s/m; flangeways of 38-45 mm, flares of some 20 mm over 0.3 m;
        // the check rail's contact constant of Hertz order 10-100 GN/m^1.5 (Esveld, Modern
        // Railway Track, 2001, ch. 6, 14; docs/parameters.md).
        let (r, s, l, c) = (&d.rail, &d.sleeper, &d.lateral, &d.check_rail);
        let limits = [
            ("rail.mass_kg_per_m", r.mass_kg_per_m, 10.0, 500.0),
            ("rail.youngs_modulus_gpa", r.youngs_modulus_gpa, 50.0, 400.0),
            (
                "rail.vertical_inertia_cm4",
                r.vertical_inertia_cm4,
                10.0,
                1e5,
            ),
            ("rail.lateral_inertia_cm4", r.lateral_inertia_cm4, 10.0, 1e5),
            ("sleeper.spacing_m", s.spacing_m, 0.2, 2.0),
            (
                "sleeper.mass_per_rail_seat_kg",
                s.mass_per_rail_seat_kg,
                10.0,
                2000.0,
            ),
            (
                "lateral.pad_stiffness_mn_per_m",
                l.pad_stiffness_mn_per_m,
                0.1,
                1e5,
            ),
            (
                "lateral.ballast_stiffness_mn_per_m",
                l.ballast_stiffness_mn_per_m,
                0.1,
                1e5,
            ),
            (
                "lateral.pad_damping_kns_per_m",
                l.pad_damping_kns_per_m,
                0.0,
                1e5,
            ),
            (
                "lateral.ballast_damping_kns_per_m",
                l.ballast_damping_kns_per_m,
                0.0,
                1e5,
            ),
            ("check_rail.start_m", c.start_m, -X_LIMIT_M, X_LIMIT_M),
            ("check_rail.end_m", c.end_m, -X_LIMIT_M, X_LIMIT_M),
            ("check_rail.flangeway_mm", c.flangeway_mm, 10.0, 200.0),
            ("check_rail.flare_length_m", c.flare_length_m, 0.0, 10.0),
            ("check_rail.flare_mm", c.flare_mm, 0.0, 200.0),
            (
                "check_rail.contact_constant_gn_per_m1_5",
                c.contact_constant_gn_per_m1_5,
                0.1,
                1e4,
            ),
        ];
        datafile::check_within(origin, &limits).map_err(|e| e.with_line(text))?;
        let c = &d.check_rail;
        if !(c.start_m.is_finite() && c.end_m.is_finite() && c.end_m > c.start_m) {
            return Err(datafile::invalid(
                origin,
                "check_rail.end_m",
                c.end_m,
                "must be beyond start_m",
            )
            .with_line(text));
        }
        Ok(d)
    }

    /// The built-in track data.
    pub fn builtin() -> TrackData {
        // Checked by a unit test; a failure here is a packaging defect.
        TrackData::parse(DEFAULT_TRACK_TOML, DEFAULT_TRACK_NAME).expect("built-in track data")
    }

    /// Track data by session reference: empty or the built-in name gives the built-in data,
    /// anything else is a file path relative to `base`.
    pub fn load(file: &str, base: &Path) -> Result<TrackData, TrackError> {
        if file.is_empty() || file == DEFAULT_TRACK_NAME {
            return Ok(TrackData::builtin());
        }
        let path = crate::fsutil::resolve(base, file);
        TrackData::parse(&datafile::read(&path)?, &path.display().to_string())
    }
}

/// The spring-damper element of the supports (the one of both track models).
pub use super::Kelvin;

/// A rail on discrete supports, in one direction (vertical or lateral), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamOnSupports {
    /// Bending stiffness `EI`, N m^2.
    pub ei: f64,
    /// Rail mass per metre, kg/m.
    pub rail_mass_per_m: f64,
    /// Support spacing, m.
    pub spacing: f64,
    /// Sleeper mass per support (rail seat), kg.
    pub sleeper_mass: f64,
    /// Pad per support.
    pub pad: Kelvin,
    /// Ballast per support.
    pub ballast: Kelvin,
}

impl BeamOnSupports {
    /// Winkler foundation modulus `k = k_s / a` with `k_s` pad and ballast in series, N/m^2.
    pub fn winkler_modulus(&self) -> f64 {
        series(self.pad.stiffness, self.ballast.stiffness) / self.spacing
    }

    /// `beta = (k / (4 EI))^(1/4)`, 1/m.
    pub fn beta(&self) -> f64 {
        (self.winkler_modulus() / (4.0 * self.ei)).powf(0.25)
    }

    /// Static point stiffness of the Winkler beam `2 k / beta`, N/m.
    pub fn point_stiffness(&self) -> f64 {
        2.0 * self.winkler_modulus() / self.beta()
    }

    /// Effective length `2 / beta` of the moving track, m (module docs).
    pub fn effective_length(&self) -> f64 {
        2.0 / self.beta()
    }

    /// The equivalent moving-track chain (module docs).
    pub fn equivalent(&self) -> SupportChain {
        let f = self.effective_length() / self.spacing;
        SupportChain {
            rail_mass: self.rail_mass_per_m * self.effective_length(),
            sleeper_mass: self.sleeper_mass * f,
            pad: Kelvin {
                stiffness: self.pad.stiffness * f,
                damping: self.pad.damping * f,
            },
            ballast: Kelvin {
                stiffness: self.ballast.stiffness * f,
                damping: self.ballast.damping * f,
            },
        }
    }
}

/// Two springs in series, N/m.
fn series(a: f64, b: f64) -> f64 {
    a * b / (a + b)
}

/// One direction of the moving track under one wheel: rail mass on the pad, sleeper mass on the
/// ballast (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportChain {
    /// Rail mass, kg.
    pub rail_mass: f64,
    /// Sleeper mass, kg.
    pub sleeper_mass: f64,
    /// Rail pad (rail-sleeper).
    pub pad: Kelvin,
    /// Ballast (sleeper-ground).
    pub ballast: Kelvin,
}

impl SupportChain {
    /// Static stiffness at the rail, N/m.
    pub fn static_stiffness(&self) -> f64 {
        series(self.pad.stiffness, self.ballast.stiffness)
    }

    /// Undamped natural frequencies (low, high), Hz.
    pub fn natural_frequencies(&self) -> [f64; 2] {
        let (mr, ms, kp, kb) = (
            self.rail_mass,
            self.sleeper_mass,
            self.pad.stiffness,
            self.ballast.stiffness,
        );
        // mr ms w^4 - (mr (kp + kb) + ms kp) w^2 + kp kb = 0
        let b = mr * (kp + kb) + ms * kp;
        let d = (b * b - 4.0 * mr * ms * kp * kb).max(0.0).sqrt();
        let w2 = [(b - d) / (2.0 * mr * ms), (b + d) / (2.0 * mr * ms)];
        w2.map(|w| w.sqrt() / (2.0 * std::f64::consts::PI))
    }

    /// Internal forces (N) on the rail and on the sleeper for rail and sleeper displacements
    /// `u_r`, `u_s` (m) and velocities `v_r`, `v_s` (m/s): pad and ballast only.
    #[inline]
    pub fn forces(&self, u_r: f64, u_s: f64, v_r: f64, v_s: f64) -> (f64, f64) {
        let pad = self.pad.stiffness * (u_r - u_s) + self.pad.damping * (v_r - v_s);
        let bal = self.ballast.stiffness * u_s + self.ballast.damping * v_s;
        (-pad, pad - bal)
    }

    /// Static displacements (rail, sleeper) under a force `f` (N) on the rail, m.
    pub fn static_displacement(&self, f: f64) -> (f64, f64) {
        let us = f / self.ballast.stiffness;
        (us + f / self.pad.stiffness, us)
    }
}

/// The moving track under one wheel: vertical and lateral chains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingTrack {
    /// Vertical chain (displacements positive up).
    pub vertical: SupportChain,
    /// Lateral chain (displacements positive towards the rail's field side).
    pub lateral: SupportChain,
    /// The vertical beam it was derived from.
    pub vertical_beam: BeamOnSupports,
    /// The lateral beam it was derived from.
    pub lateral_beam: BeamOnSupports,
}

impl MovingTrack {
    /// The moving track of `data` with the vertical pad and ballast of the session (SI).
    pub fn new(data: &TrackData, pad: Kelvin, ballast: Kelvin) -> MovingTrack {
        let e = from_gpa(data.rail.youngs_modulus_gpa);
        let beam = |inertia_cm4: f64, pad: Kelvin, ballast: Kelvin| BeamOnSupports {
            ei: e * inertia_cm4 * 1e-8,
            rail_mass_per_m: data.rail.mass_kg_per_m,
            spacing: data.sleeper.spacing_m,
            sleeper_mass: data.sleeper.mass_per_rail_seat_kg,
            pad,
            ballast,
        };
        let l = &data.lateral;
        let vertical_beam = beam(data.rail.vertical_inertia_cm4, pad, ballast);
        let lateral_beam = beam(
            data.rail.lateral_inertia_cm4,
            Kelvin {
                stiffness: from_mn_per_m(l.pad_stiffness_mn_per_m),
                damping: from_kn_s_per_m(l.pad_damping_kns_per_m),
            },
            Kelvin {
                stiffness: from_mn_per_m(l.ballast_stiffness_mn_per_m),
                damping: from_kn_s_per_m(l.ballast_damping_kns_per_m),
            },
        );
        MovingTrack {
            vertical: vertical_beam.equivalent(),
            lateral: lateral_beam.equivalent(),
            vertical_beam,
            lateral_beam,
        }
    }
}

#[cfg(test)]
#[path = "moving_tests.rs"]
mod tests;
