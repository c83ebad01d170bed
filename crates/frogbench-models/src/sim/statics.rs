//! The initial state: static equilibrium of every wheelset on its rails at the start position,
//! so that a passage on plain track starts without a transient (tested).
//!
//! Per wheel: the quasi-static contact height for the static load (`height_for_load`), then
//! Newton steps on the height so that the vertical force including the creep forces equals the
//! load exactly; the track deflects statically under the contact forces (vertically and
//! laterally), which moves the rail, so this is repeated until it settles. The wheelset's
//! height and roll follow from the two wheels; its spin is free rolling on the mean rolling
//! radius. Every other body is lifted by the mean wheelset height: the suspensions carry their
//! preloads exactly.

use super::assemble::NQ;
use super::model::Model;
use super::wheel::patch_forces;
use super::SimError;
use crate::contact::search::WheelPlacement;
use crate::contact::WheelsetKinematics;

/// The equilibrium coordinates and velocities for a static wheel load `q_load` (N).
pub fn equilibrium(m: &mut Model, q_load: f64) -> Result<(Vec<f64>, Vec<f64>), SimError> {
    let mut q = vec![0.0; m.n];
    let mut v = vec![0.0; m.n];
    let r0 = m.geom.r0;
    let e = m.geom.half_tape_distance;
    let mut z_sum = 0.0;
    for si in 0..m.sets.len() {
        let x = m.x_of(si, 0.0);
        let off = m.alignment.at(x);
        let b = m.sets[si].body * NQ;
        let mut roll = 0.0;
        let mut spin_radius = r0;
        let mut heights = [0.0; 2];
        for _ in 0..4 {
            let mut radii = [r0; 2];
            for wi in 0..2 {
                let slot = &mut m.sets[si].wheels[wi];
                let s = slot.side;
                let tr = slot.track;
                let (eta, zeta) = if wi == 0 { off.crossing } else { off.opposite };
                if wi == 0 {
                    m.rails.fill(x, &mut slot.view);
                } else {
                    slot.view = m.stock.clone();
                }
                let mut at = WheelPlacement {
                    y: m.geom.tape_y + s * r0 * roll - q[tr + 2] - eta,
                    z: 0.0,
                    roll: s * roll,
                };
                let refs: Vec<&_> = slot.view.tables.iter().collect();
                let no_rail = |_| {
                    SimError::Input(format!(
                        "no rail under the {} wheel of wheelset {} at x = {x:.3} m",
                        if wi == 0 { "crossing-side" } else { "opposite" },
                        si + 1
                    ))
                };
                at.z = slot
                    .contact
                    .model
                    .height_for_load(at, &refs, q_load)
                    .map_err(no_rail)?;
                let kin = WheelsetKinematics {
                    angular_speed: Some(m.speed / spin_radius),
                    ..WheelsetKinematics::straight(m.speed, r0)
                };
                let vertical = |c: &mut super::wheel::WheelContact, z: f64| {
                    let p = WheelPlacement { z, ..at };
                    c.evaluate(p, &slot.view, &kin)
                        .map_err(|source| SimError::Contact { x_m: x, source })?;
                    Ok::<f64, SimError>(c.patches.iter().map(|p| patch_forces(p).2).sum())
                };
                for _ in 0..3 {
                    let f0 = vertical(&mut slot.contact, at.z)?;
                    let f1 = vertical(&mut slot.contact, at.z - 1e-7)?;
                    let k = (f1 - f0) / 1e-7;
                    if k > 0.0 {
                        at.z += (f0 - q_load) / k;
                    }
                }
                vertical(&mut slot.contact, at.z)?;
                let (mut fy, mut fz) = (0.0, 0.0);
                let mut best = (0.0, r0);
                for p in &slot.contact.patches {
                    let (_, py, pz) = patch_forces(p);
                    fy += py;
                    fz += pz;
                    if p.normal.load > best.0 {
                        best = (p.normal.load, p.rolling_radius);
                    }
                }
                radii[wi] = best.1;
                let (zr, zs) = m.track.vertical.static_displacement(-fz);
                let (yr, ys) = m.track.lateral.static_displacement(-fy);
                q[tr] = zr;
                q[tr + 1] = zs;
                q[tr + 2] = yr;
                q[tr + 3] = ys;
                heights[wi] = at.z + zr + zeta;
            }
            roll = (heights[0] - heights[1]) / (2.0 * e);
            spin_radius = 0.5 * (radii[0] + radii[1]);
        }
        q[b + 1] = 0.5 * (heights[0] + heights[1]);
        q[b + 2] = roll;
        v[b + 3] = m.speed / spin_radius - m.speed / r0;
        z_sum += q[b + 1];
    }
    let z_mean = z_sum / m.sets.len() as f64;
    for (i, body) in m.asm.bodies.iter().enumerate() {
        if !body.is_wheelset {
            q[i * NQ + 1] = z_mean;
        }
    }
    for s in &mut m.sets {
        for w in &mut s.wheels {
            let caching = w.contact.caching;
            w.contact = super::wheel::WheelContact::new(w.contact.model.clone());
            w.contact.caching = caching;
        }
    }
    Ok((q, v))
}
