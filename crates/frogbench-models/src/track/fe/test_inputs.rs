//! The SI inputs of the FE model's tests: a plain support, the one-wheel vehicle, run
//! settings, a short plain track and a cosine dip. The models' own tests use them, and the
//! study layer's tests of the Paper B case file (feature `test-designs`).

use super::model::{Kelvin, RailSection, Support, TrackModel};
use super::newmark::{Newmark, SimSettings};
use super::outputs::Limits;
use super::trajectory::{Irregularity, Trajectory, TrajectoryBase};
use super::vehicle::{FeVehicle, OneWheel};

/// A plain support: pad 200 MN/m 28 kNs/m, sleeper 140 kg, ballast 40 MN/m 47 kNs/m
/// (railFE values quoted in parameters.md).
pub fn plain_support() -> Support {
    Support {
        x: 0.0,
        pad: Kelvin {
            stiffness: 200e6,
            damping: 28e3,
        },
        sleeper_mass: 140.0,
        usp: None,
        ballast: Kelvin {
            stiffness: 40e6,
            damping: 47e3,
        },
        ballast_mass: 0.0,
        area: 0.39,
    }
}

/// One wheel of 1000 kg unsprung mass under 82 kN, Hertz constant 9.3e10 N/m^1.5.
pub fn one_wheel() -> FeVehicle {
    FeVehicle::OneWheel(OneWheel {
        unsprung_mass: 1000.0,
        static_load: 82e3,
        hertz_constant: 9.3e10,
    })
}

/// Run settings at 140 km/h: time step `dt`, s, the leading wheel starting at `start`, m, for
/// `duration`, s; the limits of the Paper B case.
pub fn settings(dt: f64, start: f64, duration: f64) -> SimSettings {
    SimSettings {
        speed: 140.0 / 3.6,
        duration,
        leading_wheel_start_x: start,
        time_step: dt,
        newmark: Newmark::default(),
        output_rate: 5000.0,
        p2_cutoff: 100.0,
        accel_point_x: 0.3,
        accel_cutoff: 500.0,
        limits: Limits {
            ur: 2e-3,
            usl: 2e-3,
            dp: 1.4e-3,
            mr: 70e3,
            shr: 300e3,
        },
    }
}

/// A plain UIC54 track from -10 to 10 m on [`plain_support`]s 0.6 m apart, its crossing zone
/// -1.5..3 m.
pub fn short_track() -> TrackModel {
    let mut m = TrackModel::uniform(-10.0, 10.0, 0.6, RailSection::uic54(), plain_support());
    m.crossing_zone = Some((-1.5, 3.0));
    m
}

/// A level trajectory with a cosine dip of 1 mm over 0.6 m centred at 0.3 m.
pub fn dip() -> Trajectory {
    Trajectory {
        base: TrajectoryBase::Flat,
        irregularities: vec![Irregularity::Dip {
            centre_x: 0.3,
            length: 0.6,
            depth: 1e-3,
        }],
        smoothing_length: 0.0,
    }
}
