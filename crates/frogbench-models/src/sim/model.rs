//! The equations of motion: vehicle bodies, suspensions, wheel-rail contact of every wheel
//! and the moving track under it (thesis 2.2). The mass matrix is diagonal (small motions,
//! principal axes), so the model only assembles generalised forces.
//!
//! Wheel placement in the rail's own frame (lateral positive towards that rail's field side;
//! `s = +1` for the crossing-side wheel, `-1` for the opposite one), with the wheelset's `y`,
//! `z`, roll `phi`, the rail mass displacements `y_r`, `z_r` and the alignment `eta`, `zeta`:
//! `y = tape_y + s (y + r0 phi) - y_r - eta`, `z = z + s e phi - z_r - zeta`, roll `s phi`,
//! where `e` is half the tape-circle distance. The creepages use the wheel's velocity relative
//! to the rail mass, `s (y' + r0 phi') - y_r'`, and the yaw `s psi`: the alignment's own slope
//! cancels between the lateral velocity and the yaw (rolling along a curved rail is free).

use super::alignment::Alignment;
use super::assemble::{add_point_force, point_motion, Assembly, NQ};
use super::rails::{RailTables, RailView};
use super::wheel::{patch_forces, WheelContact};
use super::SimError;
use crate::contact::search::WheelPlacement;
use crate::contact::sweep::WheelsetGeometry;
use crate::contact::WheelsetKinematics;
use crate::track::moving::{CheckRailData, MovingTrack};
use crate::vehicle::GRAVITY;

/// Coordinates of the moving track under one wheel: rail z, sleeper z, rail y, sleeper y.
pub const NT: usize = 4;

/// The check rail in SI (see `profiles/tracks/`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckRail {
    start: f64,
    end: f64,
    flangeway: f64,
    flare_length: f64,
    flare: f64,
    constant: f64,
}

impl CheckRail {
    /// From the track data.
    pub fn new(d: &CheckRailData) -> CheckRail {
        CheckRail {
            start: d.start,
            end: d.end,
            flangeway: d.flangeway,
            flare_length: d.flare_length,
            flare: d.flare,
            constant: d.contact_constant,
        }
    }

    /// The check flangeway at `x` (m), `None` where there is no check rail.
    pub fn flangeway_at(&self, x: f64) -> Option<f64> {
        if x < self.start || x > self.end {
            return None;
        }
        let into = (x - self.start).min(self.end - x);
        let flare = if self.flare_length > 0.0 && into < self.flare_length {
            self.flare * (1.0 - into / self.flare_length)
        } else {
            0.0
        };
        Some(self.flangeway + flare)
    }

    /// Lateral force on the flange back (N, towards the rail's field side) for a wheel whose
    /// tape circle is at `y_place` in the stock rail's frame.
    pub fn force(&self, x: f64, y_place: f64) -> f64 {
        match self.flangeway_at(x) {
            Some(fw) => {
                let pen = crate::profile::wheel::TAPE_FROM_BACK - fw - y_place;
                if pen > 0.0 {
                    self.constant * pen * pen.sqrt()
                } else {
                    0.0
                }
            }
            None => 0.0,
        }
    }
}

/// One wheel of a wheelset.
#[derive(Debug, Clone)]
pub struct WheelSlot {
    /// +1 crossing side, -1 opposite side.
    pub side: f64,
    /// Its contact state.
    pub contact: WheelContact,
    /// The rail bodies under it (crossing side: refilled every step in the crossing).
    pub view: RailView,
    /// Index of its first track coordinate.
    pub track: usize,
    /// Placement of the last evaluation.
    pub placement: WheelPlacement,
    /// Check-rail force of the last evaluation, N.
    pub check_force: f64,
}

/// A wheelset and its two wheels.
#[derive(Debug, Clone)]
pub struct WheelsetSlot {
    /// Body index.
    pub body: usize,
    /// Position relative to the leading wheelset, m.
    pub offset: f64,
    /// Crossing-side wheel first.
    pub wheels: [WheelSlot; 2],
}

/// The whole model.
#[derive(Debug, Clone)]
pub struct Model {
    /// Bodies and suspensions.
    pub asm: Assembly,
    /// Wheelsets with their wheels.
    pub sets: Vec<WheelsetSlot>,
    /// Number of coordinates.
    pub n: usize,
    /// Inverse mass or inertia per coordinate (0 for coordinates held fixed).
    pub inv_mass: Vec<f64>,
    /// Estimate of the diagonal of the damping matrix `-dF/dv` at the last evaluation, N s/m
    /// (or N m s/rad), for the integrator's implicit damping correction.
    pub damp: Vec<f64>,
    /// The constant part of `damp`: suspension and track dampers.
    pub damp_fixed: Vec<f64>,
    /// Moving track under every wheel.
    pub track: MovingTrack,
    /// Wheelset geometry (tape positions, r0).
    pub geom: WheelsetGeometry,
    /// Half the track gauge, m.
    pub half_gauge: f64,
    /// Train speed, m/s.
    pub speed: f64,
    /// Position of the leading wheelset at t = 0, m from TP.
    pub x_start: f64,
    /// The crossing-side rail bodies.
    pub rails: std::sync::Arc<RailTables>,
    /// The opposite (stock) rail.
    pub stock: RailView,
    /// The check rail.
    pub check: CheckRail,
    /// Track alignment.
    pub alignment: Alignment,
}

impl Model {
    /// Position of wheelset `i` at time `t`, m from TP.
    pub fn x_of(&self, i: usize, t: f64) -> f64 {
        self.x_start + self.speed * t + self.sets[i].offset
    }

    /// Fills the inverse masses and the constant damping diagonal from the assembly and the
    /// track.
    pub fn init_masses(&mut self) {
        let mut d = vec![0.0; self.n];
        for e in &self.asm.elements {
            for (bi, b) in [
                (e.upper, &self.asm.bodies[e.upper]),
                (e.lower, &self.asm.bodies[e.lower]),
            ] {
                for k in 0..NQ {
                    let mut unit = [0.0; NQ];
                    unit[k] = 1.0;
                    let j = point_motion(b, &unit, &e.at);
                    d[bi * NQ + k] += (0..3).map(|c| e.c[c] * j[c] * j[c]).sum::<f64>();
                }
            }
        }
        let (tv, tl) = (self.track.vertical, self.track.lateral);
        for s in &self.sets {
            for w in &s.wheels {
                let t = w.track;
                d[t] += tv.pad.damping;
                d[t + 1] += tv.pad.damping + tv.ballast.damping;
                d[t + 2] += tl.pad.damping;
                d[t + 3] += tl.pad.damping + tl.ballast.damping;
            }
        }
        self.damp = d.clone();
        self.damp_fixed = d;
        let mut m = vec![0.0; self.n];
        for (i, b) in self.asm.bodies.iter().enumerate() {
            for k in 0..NQ {
                if b.free[k] {
                    m[i * NQ + k] = 1.0 / b.inertia_of(k);
                }
            }
        }
        let (v, l) = (self.track.vertical, self.track.lateral);
        for s in &self.sets {
            for w in &s.wheels {
                let t = w.track;
                m[t] = 1.0 / v.rail_mass;
                m[t + 1] = 1.0 / v.sleeper_mass;
                m[t + 2] = 1.0 / l.rail_mass;
                m[t + 3] = 1.0 / l.sleeper_mass;
            }
        }
        self.inv_mass = m;
    }

    /// Generalised forces `f` at time `t` for coordinates `q` and velocities `v`.
    pub fn forces(&mut self, t: f64, q: &[f64], v: &[f64], f: &mut [f64]) -> Result<(), SimError> {
        f.iter_mut().for_each(|x| *x = 0.0);
        self.damp.copy_from_slice(&self.damp_fixed);
        for (i, b) in self.asm.bodies.iter().enumerate() {
            if b.free[1] {
                f[i * NQ + 1] -= b.mass * GRAVITY;
            }
        }
        for e in &self.asm.elements {
            let (bu, bl) = (&self.asm.bodies[e.upper], &self.asm.bodies[e.lower]);
            let (iu, il) = (e.upper * NQ, e.lower * NQ);
            let du = point_motion(bu, &q[iu..iu + NQ], &e.at);
            let dl = point_motion(bl, &q[il..il + NQ], &e.at);
            let vu = point_motion(bu, &v[iu..iu + NQ], &e.at);
            let vl = point_motion(bl, &v[il..il + NQ], &e.at);
            let mut force = [0.0; 3];
            for k in 0..3 {
                force[k] = e.k[k] * (du[k] - dl[k]) + e.c[k] * (vu[k] - vl[k]);
            }
            force[2] -= e.preload;
            add_point_force(bu, &e.at, force.map(|x| -x), &mut f[iu..iu + NQ]);
            add_point_force(bl, &e.at, force, &mut f[il..il + NQ]);
        }
        let (vc, lc) = (self.track.vertical, self.track.lateral);
        let r0 = self.geom.r0;
        let e = self.geom.half_tape_distance;
        for si in 0..self.sets.len() {
            let x = self.x_of(si, t);
            let off = self.alignment.at(x);
            let b = self.sets[si].body * NQ;
            let (y, z, phi, psi) = (q[b], q[b + 1], q[b + 2], q[b + 4]);
            let (yd, phid, spin, psid) = (v[b], v[b + 2], v[b + 3], v[b + 4]);
            for wi in 0..2 {
                let slot = &mut self.sets[si].wheels[wi];
                let s = slot.side;
                let tr = slot.track;
                let (eta, zeta) = if wi == 0 { off.crossing } else { off.opposite };
                let at = WheelPlacement {
                    y: self.geom.tape_y + s * (y + r0 * phi) - q[tr + 2] - eta,
                    z: z + s * e * phi - q[tr] - zeta,
                    roll: s * phi,
                };
                if wi == 0 {
                    self.rails.fill(x, &mut slot.view);
                }
                let kin = WheelsetKinematics {
                    forward_speed: self.speed,
                    lateral_velocity: s * (yd + r0 * phid) - v[tr + 2],
                    yaw: s * psi,
                    yaw_rate: s * psid,
                    nominal_radius: r0,
                    angular_speed: Some(self.speed / r0 + spin),
                };
                slot.contact
                    .evaluate(at, &slot.view, &kin)
                    .map_err(|source| SimError::Contact { x_m: x, source })?;
                slot.placement = at;
                let (mut rail_y, mut rail_z) = (0.0, 0.0);
                for (p, lin) in slot.contact.patches.iter().zip(&slot.contact.linear) {
                    let (fx, fy, fz) = patch_forces(p);
                    let yc = s * (self.half_gauge + p.y);
                    let fy_g = s * fy;
                    let r = p.rolling_radius;
                    f[b] += fy_g;
                    f[b + 1] += fz;
                    f[b + 2] += yc * fz + r * fy_g;
                    f[b + 3] -= r * fx;
                    f[b + 4] += -yc * fx + s * p.forces.mz * p.contact_angle.cos();
                    rail_y -= fy;
                    rail_z -= fz;
                    // Linear creep damping of this patch (Kalker), for the implicit correction.
                    let (f11, f22) = (lin.f11 / self.speed, lin.f22 / self.speed);
                    let l = self.half_gauge + p.y;
                    self.damp[b] += f22;
                    self.damp[b + 2] += f22 * r * r0;
                    self.damp[b + 3] += f11 * r * r;
                    self.damp[b + 4] += f11 * l * l;
                    self.damp[tr + 2] += f22;
                }
                slot.check_force = if wi == 1 {
                    self.check.force(x, at.y)
                } else {
                    0.0
                };
                if slot.check_force > 0.0 {
                    let fc = slot.check_force;
                    f[b] += s * fc;
                    f[b + 2] += r0 * s * fc;
                    rail_y -= fc;
                }
                let (fr, fs) = vc.forces(q[tr], q[tr + 1], v[tr], v[tr + 1]);
                f[tr] += fr + rail_z;
                f[tr + 1] += fs;
                let (fr, fs) = lc.forces(q[tr + 2], q[tr + 3], v[tr + 2], v[tr + 3]);
                f[tr + 2] += fr + rail_y;
                f[tr + 3] += fs;
            }
        }
        Ok(())
    }
}
