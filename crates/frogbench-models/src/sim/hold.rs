//! The steady hold: the time steps in which nothing can change are skipped.
//!
//! The track is a moving-track model (its masses travel with the wheels), so on a stretch
//! where nothing along the track changes - the crossing-side wheel on the rail bodies that
//! [`RailTables::fill`](super::rails::RailTables::fill) gives unchanged outside
//! `RailTables::range()`, the alignment offsets constant
//! ([`Alignment::constant_until`](super::alignment::Alignment::constant_until)), no check
//! rail ([`CheckRail::extent`](super::model::CheckRail::extent)) - the equations of motion do
//! not depend on time, and a state at rest is a fixed point of them. At an output sample the
//! integrator then holds the state instead of integrating it:
//!
//! - **Where.** Every wheelset is on such a stretch, and the leading (recorded) wheelset is
//!   outside the crossing zone of the fine steps (the zone's start is one end of its stretch,
//!   so a hold never starts in the zone nor runs into it). The hold lasts to the last output
//!   sample at which every wheelset is still a margin of one output interval's travel
//!   (7.8 mm at 140 km/h and 5 kHz) before the end of its stretch, or to the end of the
//!   passage. The contact reads the rail tables only at the wheelset's own `x`: below the
//!   range the tables are the geometry's end bodies exactly, independent of any station, and
//!   the Catmull-Rom stencil of an `x` inside the range uses stations inside it only, so the
//!   geometry needs no margin beyond the strict bound; the margin keeps the first integrated
//!   interval after the hold on the stretch against the rounding of `x`.
//! - **When (at rest).** With `T` the time the hold would last, but at least
//!   [`REST_HORIZON`] (1 s), and `tol` the tolerance (`run.numerics.hold_tolerance_um`),
//!   every free coordinate's motion extrapolated over `T` stays below it: `|v| T + |a| T^2 / 2
//!   <= tol` (rotations in rad, as m at 1 m; a wheelset's spin angle is cyclic - no force
//!   depends on it - so for it only the change of its spin rate, `|a| T^2 / 2`); and this
//!   measure has not grown since the previous output sample (computed with the same `T`). The
//!   floor of 1 s keeps a short stretch (between an irregularity and the check rail) from
//!   holding a state that is still settling: whether a state is at rest does not depend on
//!   how long it is held. A small but moving state is therefore not held: an oscillation of
//!   amplitude `A` at angular frequency `w` gives `|v| T + |a| T^2/2 >= A w T` at any phase,
//!   so the kinematic mode (`w` about 30 1/s) is held only below `A = tol / 30`; a growing
//!   one is not held while it grows past that, and a hold that starts below it freezes it
//!   for the rest of the stretch (docs/simulation.md 2).
//! - **What.** `q`, `v` and `a` are kept as they are (not zeroed): `a` is the acceleration of
//!   the held `(q, v)` at any time of the stretch (the equations do not depend on time
//!   there), so the integration resumes exactly as from a hold of zero length, and a
//!   wheelset keeps its free-rolling spin rate (zeroing it would start a longitudinal creep
//!   transient). Every held output sample records the held state with the patches,
//!   placements and check-rail force of the last evaluation, and the derailment check reads
//!   them.

use super::assemble::NQ;
use super::integrate::Stepping;
use super::model::Model;

/// The shortest time over which a state must stay within the tolerance to be at rest, s
/// (module docs): a short hold does not make a moving state at rest.
pub const REST_HORIZON: f64 = 1.0;

#[cfg(test)]
#[path = "hold_tests.rs"]
mod tests;

/// The end of the stretch ahead of wheelset `si` at `x` (m from TP) on which nothing along
/// the track changes for it (module docs), `f64::INFINITY` when it lasts, `None` when
/// something changes at `x`. For the leading wheelset the start of `zone` (m) is an end too.
pub fn stretch_end(m: &Model, si: usize, x: f64, zone: (f64, f64)) -> Option<f64> {
    let ahead = |(lo, hi): (f64, f64)| {
        if x < lo {
            Some(lo)
        } else if x > hi {
            Some(f64::INFINITY)
        } else {
            None
        }
    };
    let mut end = ahead(m.rails.range())?;
    end = end.min(m.alignment.constant_until(x)?);
    end = end.min(ahead(m.check.extent())?);
    if si == 0 {
        end = end.min(ahead(zone)?);
    }
    Some(end)
}

/// How many output intervals after output sample `k` may be held: those at whose end every
/// wheelset is still one output interval's travel before the end of its stretch (module
/// docs), at most to the end of the passage; 0 when a wheelset is not on a stretch.
pub fn intervals_ahead(m: &Model, st: &Stepping, k: usize) -> usize {
    #[allow(clippy::cast_precision_loss)] // k is within the sample budget
    let t = k as f64 * st.period;
    let travel = m.speed * st.period;
    let mut room = f64::INFINITY;
    for si in 0..m.sets.len() {
        let x = m.x_of(si, t);
        let Some(end) = stretch_end(m, si, x, st.zone) else {
            return 0;
        };
        room = room.min(end - travel - x);
    }
    let remaining = st.intervals.saturating_sub(k);
    if room > 0.0 {
        crate::num::floor_index(room / travel, remaining)
    } else {
        0
    }
}

/// The motion of the state `(v, a)` extrapolated over `t` seconds, the largest over the
/// free coordinates of `|v| t + |a| t^2 / 2` (m or rad; a wheelset's spin angle only
/// `|a| t^2 / 2`; module docs).
pub fn motion(m: &Model, v: &[f64], a: &[f64], t: f64) -> f64 {
    let spin = |i: usize| i % NQ == 3 && m.asm.bodies.get(i / NQ).is_some_and(|b| b.is_wheelset);
    let mut worst: f64 = 0.0;
    for i in 0..m.n {
        if m.inv_mass[i] == 0.0 {
            continue;
        }
        let drift = 0.5 * a[i].abs() * t * t;
        let d = if spin(i) {
            drift
        } else {
            v[i].abs() * t + drift
        };
        worst = worst.max(d);
    }
    worst
}

/// The steady hold of one run: its tolerance and the velocities and accelerations of the
/// previous output sample.
#[derive(Debug, Clone)]
pub struct Hold {
    tol: f64,
    prev_v: Vec<f64>,
    prev_a: Vec<f64>,
    has_prev: bool,
}

impl Hold {
    /// A hold with tolerance `tol` (m; 0 = off) for a model of `n` coordinates.
    pub fn new(tol: f64, n: usize) -> Hold {
        Hold {
            tol,
            prev_v: vec![0.0; n],
            prev_a: vec![0.0; n],
            has_prev: false,
        }
    }

    /// The output intervals after sample `k` to hold for the state `(v, a)` (0: integrate;
    /// module docs); remembers `(v, a)` as the previous sample's.
    pub fn intervals(&mut self, m: &Model, st: &Stepping, k: usize, v: &[f64], a: &[f64]) -> usize {
        if self.tol <= 0.0 {
            return 0;
        }
        let ahead = intervals_ahead(m, st, k);
        let mut hold = 0;
        if ahead > 0 && self.has_prev {
            #[allow(clippy::cast_precision_loss)] // within the sample budget
            let t = (ahead as f64 * st.period).max(REST_HORIZON);
            let now = motion(m, v, a, t);
            if now <= self.tol && now <= motion(m, &self.prev_v, &self.prev_a, t) {
                hold = ahead;
            }
        }
        self.prev_v.copy_from_slice(v);
        self.prev_a.copy_from_slice(a);
        self.has_prev = true;
        hold
    }
}
