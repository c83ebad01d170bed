//! The "moving track" of the vehicle-turnout model (thesis 2.2; Papers C 3, D 2):
//! under each wheel a rigid rail mass and a sleeper mass travelling with the wheel, connected
//! by linear spring-dampers rail-sleeper (rail pad) and sleeper-ground (ballast), vertically and
//! laterally. Uniform along the track by definition.
//!
//! How the masses relate to a beam on discrete supports: a rail of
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

/// The rail of the moving track.
#[derive(Debug, Clone, PartialEq)]
pub struct RailData {
    /// Mass per metre, kg/m.
    pub mass_per_m: f64,
    /// Bending stiffness `EI` in the vertical plane, N m^2.
    pub vertical_bending_stiffness: f64,
    /// Bending stiffness `EI` in the lateral plane, N m^2.
    pub lateral_bending_stiffness: f64,
}

/// The sleepers of the moving track.
#[derive(Debug, Clone, PartialEq)]
pub struct SleeperData {
    /// Sleeper spacing, m.
    pub spacing: f64,
    /// Sleeper mass per rail seat (half a sleeper), kg.
    pub mass_per_rail_seat: f64,
}

/// The lateral supports per rail seat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralData {
    /// Lateral pad (fastening).
    pub pad: Kelvin,
    /// Lateral ballast.
    pub ballast: Kelvin,
}

/// The check rail on the opposite side of the crossing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckRailData {
    /// Start of the check rail, m from TP (negative: before).
    pub start: f64,
    /// End of the check rail, m from TP.
    pub end: f64,
    /// Check flangeway: gauge point of the stock rail to the check rail's face, m.
    pub flangeway: f64,
    /// Length of the flared ends, m.
    pub flare_length: f64,
    /// Extra flangeway at the very ends of the flares, m.
    pub flare: f64,
    /// Contact constant `C` of `F = C d^1.5`, N/m^1.5.
    pub contact_constant: f64,
}

/// The track under the moving track model: rail, sleepers, lateral supports and check rail
/// (the vertical pad and ballast come with each passage's settings).
#[derive(Debug, Clone, PartialEq)]
pub struct TrackData {
    /// Short name.
    pub name: String,
    /// Rail section.
    pub rail: RailData,
    /// Sleepers.
    pub sleeper: SleeperData,
    /// Lateral supports.
    pub lateral: LateralData,
    /// Check rail.
    pub check_rail: CheckRailData,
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
        let beam = |ei: f64, pad: Kelvin, ballast: Kelvin| BeamOnSupports {
            ei,
            rail_mass_per_m: data.rail.mass_per_m,
            spacing: data.sleeper.spacing,
            sleeper_mass: data.sleeper.mass_per_rail_seat,
            pad,
            ballast,
        };
        let vertical_beam = beam(data.rail.vertical_bending_stiffness, pad, ballast);
        let lateral_beam = beam(
            data.rail.lateral_bending_stiffness,
            data.lateral.pad,
            data.lateral.ballast,
        );
        MovingTrack {
            vertical: vertical_beam.equivalent(),
            lateral: lateral_beam.equivalent(),
            vertical_beam,
            lateral_beam,
        }
    }
}

/// The built-in ballasted 54E1 track (`profiles/tracks/ballasted_54e1.toml`) in SI, for the
/// models' tests; the study layer's tests check that the file reads to exactly this.
#[cfg(any(test, feature = "test-designs"))]
pub fn ballasted_54e1() -> TrackData {
    use crate::units::{from_gn_per_m1_5, from_gpa_cm4, from_mm};
    TrackData {
        name: "ballasted_54e1".into(),
        rail: RailData {
            mass_per_m: 54.77,
            vertical_bending_stiffness: from_gpa_cm4(210.0, 2346.0),
            lateral_bending_stiffness: from_gpa_cm4(210.0, 419.0),
        },
        sleeper: SleeperData {
            spacing: 0.6,
            mass_per_rail_seat: 140.0,
        },
        lateral: LateralData {
            pad: Kelvin::from_mn_per_m(40.0, 50.0),
            ballast: Kelvin::from_mn_per_m(25.0, 40.0),
        },
        check_rail: CheckRailData {
            start: -3.0,
            end: 2.0,
            flangeway: from_mm(41.0),
            flare_length: 0.3,
            flare: from_mm(20.0),
            contact_constant: from_gn_per_m1_5(50.0),
        },
    }
}

#[cfg(test)]
#[path = "moving_tests.rs"]
mod tests;
