//! Time integration: velocity Verlet with a predicted velocity for the velocity-dependent
//! forces (dampers, creep) and a diagonally implicit correction of them; one force evaluation
//! per step, second order:
//!
//! ```text
//! q1 = q0 + h v0 + h^2/2 a0;   v* = v0 + h a0;   a* = a(q1, v*);   kappa = c / m
//! v1 = (v0 + h/2 (a0 + a* + kappa v*)) / (1 + h/2 kappa);   a1 = a* + kappa (v* - v1)
//! ```
//!
//! `c` is an estimate of the diagonal of the damping matrix `-dF/dv` (suspension and track
//! dampers exactly, creep by Kalker's linear coefficients `G a b C11 / V`, `G a b C22 / V`):
//! with it the velocity-dependent part is integrated by the trapezoidal rule, which is stable
//! for any damping. Without the correction (`kappa = 0`, plain velocity Verlet with a predicted
//! velocity) the scheme is stable only for `c h / m < 1`, and the lateral creep damping of a
//! wheel on the light lateral rail mass (`f22 / (V m_r)` about 4000 1/s) would set the step.
//!
//! Explicit, so the step must resolve the stiffest mode: the rail mass between the Hertz
//! spring and the pad (about 0.75 kHz for the defaults; stable for `omega h < 2`). The step is
//! `fine_step` while the leading wheelset - the one whose series is recorded and scored - is
//! inside the crossing zone during an output interval and `far_step` otherwise; both divide
//! the output period, so every output sample falls on a step. The trailing wheelsets of a
//! bogie or vehicle cross the zone at the far step once the leading one has left it (with
//! the 2.56 m wheelbase of the vehicle files they reach it 60 mm after): the leading
//! wheelset's series in the zone is computed as before, and only what follows it changes,
//! by the step refinement's amount (docs/simulation.md 5). From [`SETTLE_AFTER_ZONE`] past the
//! zone every wheel reuses its search within the settling tolerances (`wheel.rs`). Derailment
//! (flange climb, run-off, wheel lift, loss of contact) stops the run and is reported.

use super::assemble::NQ;
use super::model::Model;
use super::series::{Channel, Series};
use super::wheel::{patch_forces, WorkCounts};
use super::{Derailment, DerailmentReason, SimError};

/// Lateral move of a wheel relative to its rail beyond which it has climbed over, m.
pub const CLIMB_LATERAL: f64 = 0.020;
/// Lift of a wheel's tape circle above the rail top beyond which it climbs, m.
pub const CLIMB_LIFT: f64 = 0.015;
/// Travel without any contact on a wheel after which it has left the track, m.
pub const FLIGHT_LIMIT: f64 = 1.0;
/// Distance of the leading wheelset past the crossing zone from which the wheels' searches
/// are reused within the settling tolerances, m: at the default 500 Hz low-pass of the damage
/// indices, the backward pass of the zero-phase filter brings a change there back into the
/// zone attenuated by e^-13 or more up to 300 km/h (docs/simulation.md 2).
pub const SETTLE_AFTER_ZONE: f64 = 0.5;

/// Time-stepping settings (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepping {
    /// Output period, s.
    pub period: f64,
    /// Steps per output period in the crossing zone.
    pub fine_sub: usize,
    /// Steps per output period elsewhere.
    pub far_sub: usize,
    /// Crossing zone, m from TP.
    pub zone: (f64, f64),
    /// Whether every wheel's search is reused within the settling tolerances
    /// ([`super::wheel::WheelContact::settling`]) once the leading wheelset is
    /// [`SETTLE_AFTER_ZONE`] past the zone (on by default).
    pub settling: bool,
    /// Number of output intervals.
    pub intervals: usize,
}

/// What a run did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunStats {
    /// Time steps taken.
    pub steps: u64,
    /// Steps taken with the fine step.
    pub fine_steps: u64,
    /// The contact work of all wheels in the output intervals before the leading wheelset
    /// reaches the crossing zone, while it is in it (the fine steps) and after it (the
    /// evaluation at the start, before the first step, is in none).
    pub work_by_zone: ZoneWork,
}

/// Contact work by where the leading wheelset is ([`RunStats::work_by_zone`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct ZoneWork {
    /// Before the crossing zone.
    pub before: WorkCounts,
    /// In the crossing zone (the fine steps).
    pub fine: WorkCounts,
    /// After the crossing zone.
    pub after: WorkCounts,
}

/// The contact work of every wheel of `m` so far.
pub(super) fn work_so_far(m: &Model) -> WorkCounts {
    m.sets
        .iter()
        .flat_map(|s| s.wheels.iter())
        .fold(WorkCounts::default(), |w, wheel| w.plus(wheel.contact.work))
}

/// Integrates from `(q, v)` at t = 0, recording the leading wheelset into `series`.
pub fn run(
    m: &mut Model,
    mut q: Vec<f64>,
    mut v: Vec<f64>,
    st: &Stepping,
    series: &mut Series,
) -> Result<(RunStats, Option<Derailment>), SimError> {
    let n = m.n;
    let mut f = vec![0.0; n];
    let mut a = vec![0.0; n];
    let mut qn = vec![0.0; n];
    let mut vp = vec![0.0; n];
    m.forces(0.0, &q, &v, &mut f)?;
    for i in 0..n {
        a[i] = f[i] * m.inv_mass[i];
    }
    record(m, 0.0, &q, series);
    let mut stats = RunStats::default();
    let mut airborne: Vec<Option<f64>> = vec![None; 2 * m.sets.len()];
    for k in 1..=st.intervals {
        let t0 = (k - 1) as f64 * st.period;
        // The recorded (leading) wheelset in the zone during this interval (module docs).
        let fine = m.x_of(0, t0 + st.period) >= st.zone.0 && m.x_of(0, t0) <= st.zone.1;
        let sub = if fine { st.fine_sub } else { st.far_sub };
        set_settling(
            m,
            st.settling && m.x_of(0, t0) >= st.zone.1 + SETTLE_AFTER_ZONE,
        );
        let h = st.period / sub as f64;
        let work_before = work_so_far(m);
        for j in 0..sub {
            let t = t0 + j as f64 * h;
            for i in 0..n {
                qn[i] = q[i] + h * v[i] + 0.5 * h * h * a[i];
                vp[i] = v[i] + h * a[i];
            }
            m.forces(t + h, &qn, &vp, &mut f)?;
            for i in 0..n {
                let an = f[i] * m.inv_mass[i];
                let kappa = m.damp[i] * m.inv_mass[i];
                let vn = (v[i] + 0.5 * h * (a[i] + an + kappa * vp[i])) / (1.0 + 0.5 * h * kappa);
                a[i] = an + kappa * (vp[i] - vn);
                v[i] = vn;
            }
            std::mem::swap(&mut q, &mut qn);
        }
        stats.steps += sub as u64;
        let done = work_so_far(m).since(work_before);
        let zw = &mut stats.work_by_zone;
        let bucket = if fine {
            stats.fine_steps += sub as u64;
            &mut zw.fine
        } else if m.x_of(0, t0) < st.zone.0 {
            &mut zw.before
        } else {
            &mut zw.after
        };
        *bucket = bucket.plus(done);
        let t = k as f64 * st.period;
        if !q.iter().chain(v.iter()).all(|x| x.is_finite()) {
            return Err(SimError::Diverged { x_m: m.x_of(0, t) });
        }
        record(m, t, &q, series);
        if let Some(d) = derailment(m, t, &mut airborne) {
            return Ok((stats, Some(d)));
        }
    }
    Ok((stats, None))
}

/// Sets whether every wheel's search is reused within the settling tolerances.
fn set_settling(m: &mut Model, on: bool) {
    for s in &mut m.sets {
        for w in &mut s.wheels {
            w.contact.settling = on;
        }
    }
}

/// Records the leading wheelset's state and patches at time `t`.
fn record(m: &Model, t: f64, q: &[f64], series: &mut Series) {
    let set = &m.sets[0];
    let b = set.body * NQ;
    let (e, r0) = (m.geom.half_tape_distance, m.geom.r0);
    let [cw, ow] = &set.wheels;
    let load = |w: &super::model::WheelSlot| -> f64 {
        w.contact.patches.iter().map(|p| patch_forces(p).2).sum()
    };
    series.push(
        t,
        m.x_of(0, t),
        [
            q[b + 1] + e * q[b + 2],
            q[b] + r0 * q[b + 2],
            q[b + 4],
            q[cw.track],
            load(cw),
            load(ow),
        ],
    );
    for p in &cw.contact.patches {
        let kind = cw
            .view
            .kinds
            .get(p.body)
            .copied()
            .unwrap_or(crate::geometry::BodyKind::PlainRail);
        series.channel_mut(Channel::of(kind)).add(
            p.normal.load,
            p.normal.p_max,
            p.t_gamma,
            p.y,
            p.s_wheel,
        );
    }
    for p in &ow.contact.patches {
        series.channel_mut(Channel::StockRail).add(
            p.normal.load,
            p.normal.p_max,
            p.t_gamma,
            p.y,
            p.s_wheel,
        );
    }
    if ow.check_force > 0.0 {
        let fw = m.check.flangeway_at(m.x_of(0, t)).unwrap_or(0.0);
        series.channel_mut(Channel::CheckRail).add(
            ow.check_force,
            0.0,
            0.0,
            -fw,
            -crate::profile::wheel::TAPE_FROM_BACK,
        );
    }
}

/// Derailment of any wheel at time `t` (module docs); `airborne` keeps where each wheel lost
/// contact.
fn derailment(m: &Model, t: f64, airborne: &mut [Option<f64>]) -> Option<Derailment> {
    for (si, set) in m.sets.iter().enumerate() {
        let x = m.x_of(si, t);
        for (wi, w) in set.wheels.iter().enumerate() {
            let shift = w.placement.y - m.geom.tape_y;
            let reason = if shift > CLIMB_LATERAL {
                Some(DerailmentReason::FlangeClimb)
            } else if shift < -CLIMB_LATERAL {
                Some(DerailmentReason::RailRunOff)
            } else if w.placement.z > CLIMB_LIFT {
                Some(DerailmentReason::WheelLift)
            } else {
                let slot = &mut airborne[2 * si + wi];
                if w.contact.patches.is_empty() && w.check_force == 0.0 {
                    let since = *slot.get_or_insert(x);
                    (x - since > FLIGHT_LIMIT).then_some(DerailmentReason::LossOfContact)
                } else {
                    *slot = None;
                    None
                }
            };
            if let Some(reason) = reason {
                return Some(Derailment {
                    x,
                    wheelset: si,
                    crossing_side: wi == 0,
                    reason,
                });
            }
        }
    }
    None
}
