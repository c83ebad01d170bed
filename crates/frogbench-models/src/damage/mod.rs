//! Damage indices of a passage (thesis eq. 2.4-2.5; Papers C 5, D 3, E 5), from the series of
//! the leading wheelset's crossing-side wheel (the opposite wheel for the danger zone and the
//! check rail):
//!
//! - the series of every rail body are low-pass filtered first ([`crate::signal::filter`],
//!   second order, 500 Hz, zero phase), as the thesis does; maxima, KS values and the impact location use the filtered
//!   series inside the crossing zone (`run.numerics.fine_zone_m`, -1 m to +1.5 m);
//! - S(t): the largest filtered peak pressure over the crossing-side bodies (pressure is an
//!   intensive quantity: the worst patch counts); W(t): the summed filtered T-gamma of the
//!   crossing-side bodies (dissipation adds up); F(t): the summed filtered normal force;
//! - impact location: the position of the largest filtered pressure on the nose rail;
//! - transition zone (Paper D 3): from the first contact on the nose rail to the last contact
//!   on the wing rail, read from the unfiltered series (a contact is a patch carrying more than
//!   [`CONTACT_FRACTION`] of the static load: filtering smears the start of a contact);
//! - danger zone (Paper C 5.4, thesis 5.4.3): a loaded contact 45 mm or more from the tape
//!   circle towards the flange back on either wheel (the check rail's flange-back contact
//!   excepted), unfiltered.

pub mod objective;

use crate::signal::filter::lowpass_zero_phase;
use crate::signal::ks;
use crate::sim::series::{Channel, Series};
use crate::sim::{Derailment, Passage};
use serde::{Deserialize, Serialize};

/// Order of the Butterworth low-pass applied to the series (Paper D 2).
pub const LOWPASS_ORDER: usize = 2;
/// Samples of odd reflection at each end of a series before it is filtered.
pub const LOWPASS_PAD: usize = 64;
/// A patch carries a contact when its load exceeds this fraction of the static wheel load.
pub const CONTACT_FRACTION: f64 = 0.01;
/// Start of the danger zone on the wheel: 45 mm from the tape circle towards the flange back,
/// m (the S coordinate is negative towards the flange).
pub const DANGER_ZONE: f64 = 0.045;

/// Settings of the evaluation (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamageSettings {
    /// Cut-off of the zero-phase low-pass, Hz.
    pub lowpass_hz: f64,
    /// Crossing zone, m from TP.
    pub zone: (f64, f64),
    /// KS parameter.
    pub rho: f64,
}

/// Filtered series of the crossing-side bodies (for plots), SI.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Filtered {
    /// Position of the leading wheelset, m.
    pub x: Vec<f64>,
    /// Per channel in the order of [`Channel::ALL`]: normal force (N), pressure (Pa),
    /// T-gamma (N).
    pub channels: Vec<[Vec<f64>; 3]>,
}

/// The damage indices of one passage (SI). Read back from a file (a problem's reference values
/// carried by a campaign), every field but the derailment is read: a file never holds one,
/// and indices with a derailment are not written to be read back.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Indices {
    /// Static wheel load, N.
    pub static_wheel_load: f64,
    /// Largest filtered normal force of the crossing-side wheel in the zone, N, and where (m).
    pub max_normal_force: (f64, f64),
    /// Largest filtered pressure S of the crossing-side wheel in the zone, Pa, and where (m).
    pub max_pressure: (f64, f64),
    /// Largest filtered T-gamma of the crossing-side wheel in the zone, N, and where (m).
    pub max_t_gamma: (f64, f64),
    /// Impact location: largest filtered pressure on the nose rail, m from TP (and its Pa).
    pub impact: Option<(f64, f64)>,
    /// First contact on the nose rail, m from TP.
    pub transition_start: Option<f64>,
    /// Last contact on the wing rail, m from TP.
    pub transition_end: Option<f64>,
    /// KS of S(t) in the zone, Pa.
    pub ks_pressure: f64,
    /// KS of W(t) in the zone, N.
    pub ks_t_gamma: f64,
    /// KS of F(t) in the zone, N.
    pub ks_normal_force: f64,
    /// Smallest S coordinate on the wheel of any loaded contact of either wheel over the
    /// passage (check rail excepted), m.
    pub s_wheel_min: f64,
    /// Whether any loaded contact reached the danger zone.
    pub danger_zone_contact: bool,
    /// Largest check-rail force, N.
    pub max_check_force: f64,
    /// The derailment, if any (never read from a file: `None` there).
    #[serde(skip_deserializing)]
    pub derailment: Option<Derailment>,
}

fn argmax(v: &[f64], keep: &[bool], x: &[f64]) -> (f64, f64) {
    let mut best = (0.0, f64::NAN);
    for i in 0..v.len() {
        if keep[i] && v[i] > best.0 {
            best = (v[i], x[i]);
        }
    }
    best
}

/// Evaluates a passage (module docs).
pub fn evaluate(p: &Passage, st: &DamageSettings) -> (Indices, Filtered) {
    let s: &Series = &p.series;
    let n = s.len();
    let fs = s.rate;
    let zone: Vec<bool> =
        s.x.iter()
            .map(|&x| x >= st.zone.0 && x <= st.zone.1)
            .collect();
    let lp = |v: &[f64]| lowpass_zero_phase(v, fs, st.lowpass_hz, LOWPASS_ORDER, LOWPASS_PAD);
    let channels: Vec<[Vec<f64>; 3]> = s
        .channels
        .iter()
        .map(|c| [lp(&c.normal_force), lp(&c.pressure), lp(&c.t_gamma)])
        .collect();
    let (mut f, mut sp, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for (ci, c) in Channel::ALL.iter().enumerate() {
        if !c.crossing_side() {
            continue;
        }
        for i in 0..n {
            f[i] += channels[ci][0][i];
            sp[i] = f64::max(sp[i], channels[ci][1][i]);
            w[i] += channels[ci][2][i];
        }
    }
    let inside = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .zip(&zone)
            .filter(|(_, &z)| z)
            .map(|(a, _)| *a)
            .collect()
    };
    let threshold = CONTACT_FRACTION * p.static_wheel_load;
    let nose = s.channel(Channel::NoseRail);
    let wing = s.channel(Channel::WingRail);
    let transition_start = (0..n)
        .find(|&i| nose.normal_force[i] > threshold)
        .map(|i| s.x[i]);
    let transition_end = (0..n)
        .rev()
        .find(|&i| wing.normal_force[i] > threshold)
        .map(|i| s.x[i]);
    let ni = Channel::ALL
        .iter()
        .position(|&c| c == Channel::NoseRail)
        .unwrap_or(0);
    let imp = argmax(&channels[ni][1], &zone, &s.x);
    let mut s_min = f64::INFINITY;
    for c in Channel::ALL {
        if c == Channel::CheckRail {
            continue;
        }
        let ch = s.channel(c);
        for i in 0..n {
            if ch.normal_force[i] > threshold && ch.s_wheel_min[i] < s_min {
                s_min = ch.s_wheel_min[i];
            }
        }
    }
    let check = s.channel(Channel::CheckRail);
    let indices = Indices {
        static_wheel_load: p.static_wheel_load,
        max_normal_force: argmax(&f, &zone, &s.x),
        max_pressure: argmax(&sp, &zone, &s.x),
        max_t_gamma: argmax(&w, &zone, &s.x),
        impact: (imp.0 > 0.0).then_some((imp.1, imp.0)),
        transition_start,
        transition_end,
        ks_pressure: ks::ks(&inside(&sp), st.rho).unwrap_or(0.0),
        ks_t_gamma: ks::ks(&inside(&w), st.rho).unwrap_or(0.0),
        ks_normal_force: ks::ks(&inside(&f), st.rho).unwrap_or(0.0),
        s_wheel_min: s_min,
        danger_zone_contact: s_min <= -DANGER_ZONE,
        max_check_force: check.normal_force.iter().copied().fold(0.0, f64::max),
        derailment: p.derailment,
    };
    (
        indices,
        Filtered {
            x: s.x.clone(),
            channels,
        },
    )
}
