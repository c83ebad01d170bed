//! Quasi-static (rigid) contact geometry of a wheelset: both wheels touching their rails at a
//! lateral shift, the rolling-radius difference, contact angles, and the equivalent conicity
//! by harmonic linearisation (an EN 15302-style evaluation of the Delta-r function).

use super::search::WheelPlacement;
use super::search::{search, touching_height, GeometricContact, SearchSettings, SurfaceTable};

/// Candidates within this gap of touching are reported as simultaneous contact points, m.
pub const TOUCH_TOLERANCE: f64 = 1.0e-6;

/// The wheelset geometry of a sweep (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetGeometry {
    /// Lateral position of the tape circle in each rail's frame for a centred wheelset, m
    /// (32.5 mm for gauge 1435 mm and flange-back distance 1360 mm).
    pub tape_y: f64,
    /// Half the lateral distance between the two tape circles, m (0.75 m).
    pub half_tape_distance: f64,
    /// Nominal rolling radius at the tape circle, m.
    pub r0: f64,
}

impl WheelsetGeometry {
    /// Geometry from the track gauge and the flange-back distance (m), tape circles 70 mm
    /// outside the flange backs, nominal radius `r0` (m).
    pub fn new(gauge: f64, flange_back_distance: f64, r0: f64) -> WheelsetGeometry {
        let half_tape = 0.5 * flange_back_distance + crate::profile::wheel::TAPE_FROM_BACK;
        WheelsetGeometry {
            tape_y: half_tape - 0.5 * gauge,
            half_tape_distance: half_tape,
            r0,
        }
    }
}

/// One wheel's contact state in a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelContact {
    /// Touching points (all candidates within [`TOUCH_TOLERANCE`]), deepest first.
    pub points: Vec<GeometricContact>,
    /// Rolling radius at the main (first) point, m.
    pub rolling_radius: f64,
}

/// The rigid contact state of the wheelset at one lateral shift.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// Lateral shift of the wheelset towards the crossing-side rail, m.
    pub shift: f64,
    /// Roll angle of the wheelset (crossing side up), rad.
    pub roll: f64,
    /// Crossing-side wheel.
    pub crossing_wheel: WheelContact,
    /// Opposite wheel (on its own plain rail, in its own mirrored frame).
    pub other_wheel: WheelContact,
    /// Rolling-radius difference (crossing side minus other side), m.
    pub delta_r: f64,
}

/// The rigid contact state at `shift` (m). `wheel` is the wheel table (same profile both
/// sides), `crossing_bodies` the rail bodies under the crossing-side wheel, `other_rail` the
/// opposite plain rail in its own frame. `None` if a wheel finds no rail under it.
pub fn contact_at_shift(
    g: &WheelsetGeometry,
    wheel: &SurfaceTable,
    crossing_bodies: &[&SurfaceTable],
    other_rail: &SurfaceTable,
    shift: f64,
) -> Option<SweepPoint> {
    let mut roll = 0.0;
    let (mut hc, mut ho) = (0.0, 0.0);
    let pc = |roll: f64| WheelPlacement {
        y: g.tape_y + shift,
        z: 0.0,
        roll,
    };
    let po = |roll: f64| WheelPlacement {
        y: g.tape_y - shift,
        z: 0.0,
        roll: -roll,
    };
    // Fixed point on the roll angle: both wheels touch their rails with a rigid axle.
    for _ in 0..6 {
        hc = touching_height(wheel, pc(roll), crossing_bodies)?;
        ho = touching_height(wheel, po(roll), &[other_rail])?;
        let next = (hc - ho) / (2.0 * g.half_tape_distance);
        let done = (next - roll).abs() < 1e-9;
        roll = next;
        if done {
            break;
        }
    }
    let st = SearchSettings {
        max_gap: TOUCH_TOLERANCE,
        ..SearchSettings::default()
    };
    let mut buf = Vec::new();
    let mut one = |at: WheelPlacement, bodies: &[&SurfaceTable]| {
        search(wheel, at, bodies, &st, &mut buf);
        let mut pts = buf.clone();
        pts.sort_by(|a, b| b.penetration.total_cmp(&a.penetration));
        let r = pts.first().map_or(g.r0, |c| g.r0 - wheel.z_at(c.s_wheel));
        WheelContact {
            points: pts,
            rolling_radius: r,
        }
    };
    let cw = one(WheelPlacement { z: hc, ..pc(roll) }, crossing_bodies);
    let ow = one(WheelPlacement { z: ho, ..po(roll) }, &[other_rail]);
    if cw.points.is_empty() || ow.points.is_empty() {
        return None;
    }
    Some(SweepPoint {
        shift,
        roll,
        delta_r: cw.rolling_radius - ow.rolling_radius,
        crossing_wheel: cw,
        other_wheel: ow,
    })
}

/// Equivalent conicity at amplitude `amplitude` (m) by harmonic linearisation of the
/// Delta-r function: `lambda_e = 1/(2 y) * (1/pi) * integral_0^2pi dr(y sin t) sin t dt`,
/// with `delta_r(shift)` evaluated by the caller (m -> m). Exact for a linear Delta-r
/// (`dr = 2 lambda y` gives `lambda`).
pub fn equivalent_conicity(amplitude: f64, mut delta_r: impl FnMut(f64) -> f64) -> f64 {
    let n = 256;
    let mut sum = 0.0;
    for k in 0..n {
        let t = std::f64::consts::TAU * (k as f64 + 0.5) / n as f64;
        sum += delta_r(amplitude * t.sin()) * t.sin();
    }
    let integral = sum * std::f64::consts::TAU / n as f64;
    integral / (2.0 * amplitude * std::f64::consts::PI)
}

/// Linear interpolation in a sorted table `(x, v)`; clamps at the ends.
pub fn interpolate(table: &[(f64, f64)], x: f64) -> f64 {
    match table.iter().position(|&(xi, _)| xi >= x) {
        None => table.last().map_or(f64::NAN, |t| t.1),
        Some(0) => table[0].1,
        Some(i) => {
            let (x0, v0) = table[i - 1];
            let (x1, v1) = table[i];
            v0 + (v1 - v0) * (x - x0) / (x1 - x0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::search::DEFAULT_GRID;
    use crate::profile::{rail, s1002};

    #[test]
    fn harmonic_linearisation_is_exact_for_a_cone() {
        let l = equivalent_conicity(3e-3, |y| 2.0 * 0.2 * y);
        assert!((l - 0.2).abs() < 1e-12);
    }

    #[test]
    fn s1002_on_60e1_1in40_conicity_in_the_published_range() {
        // Published: new S1002 on UIC60 (60E1) at 1:40, gauge 1435 mm, flange-back distance
        // 1360 mm has an equivalent conicity of about 0.1-0.25 at 3 mm amplitude (e.g. UIC
        // 518 / EN 15302 example ranges; Polach, Wear 258 (2005) reports ~0.15-0.2). The
        // Delta-r function is odd (symmetric wheelset on symmetric track) and grows with shift.
        let g = WheelsetGeometry::new(1.435, 1.360, 0.46);
        let w = SurfaceTable::from_profile(&s1002::profile(0.2e-3).unwrap(), DEFAULT_GRID);
        let r = rail::head("60E1")
            .unwrap()
            .track_profile(rail::inclination_one_in(40.0), rail::DEFAULT_STEP)
            .unwrap();
        let r = SurfaceTable::from_profile(&r, DEFAULT_GRID);
        let table: Vec<(f64, f64)> = (-40..=40)
            .map(|k| {
                let s = k as f64 * 0.1e-3;
                let p = contact_at_shift(&g, &w, &[&r], &r, s).unwrap();
                (s, p.delta_r)
            })
            .collect();
        let at = |s: f64| interpolate(&table, s);
        assert!(
            (at(2e-3) + at(-2e-3)).abs() < 2e-5,
            "odd: {} {}",
            at(2e-3),
            at(-2e-3)
        );
        assert!(at(3e-3) > at(1e-3));
        let l = equivalent_conicity(3e-3, at);
        assert!(l > 0.1 && l < 0.25, "conicity {l}");
    }
}
