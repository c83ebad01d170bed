//! Wheel profile measures (EN 15313 style: flange height Sh, flange thickness Sd, flange slope
//! qR) and the normalisation of measured wheels to the tape-circle convention.

use super::{Profile, ProfileKind};
use serde::Serialize;

/// Distance of the tape circle from the flange back face, m (UIC / EN 13715 wheels).
pub const TAPE_FROM_BACK: f64 = 0.070;
/// Height above the tape circle at which the flange thickness is measured, m.
pub const SD_HEIGHT: f64 = 0.010;
/// Depth below the flange tip of the upper qR measuring point, m.
pub const QR_DEPTH: f64 = 0.002;

/// Flange measures of a wheel profile in the tape-circle convention, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelMeasures {
    /// Flange height Sh: flange tip above the tape circle, m.
    pub flange_height: f64,
    /// Flange thickness Sd: from the flange back face to the flange flank, 10 mm above the
    /// tape circle, m.
    pub flange_thickness: f64,
    /// qR: lateral distance between the flank points 2 mm below the tip and at the Sd height, m.
    pub qr: f64,
    /// Lateral position of the flange tip, m.
    pub flange_tip_y: f64,
}

/// Flange measures of `p` (a wheel in the tape-circle convention); `None` if the profile has
/// no complete flange.
pub fn measures(p: &Profile) -> Option<WheelMeasures> {
    if p.kind() != ProfileKind::Wheel {
        return None;
    }
    let tape_z = p.z_at(0.0)?;
    let (tip_y, tip_z) = p
        .points()
        .iter()
        .filter(|q| q[0] < 0.0)
        .map(|q| (q[0], q[1]))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let flange_height = tape_z - tip_z;
    // The flange back face is at y = -70 mm by the convention; measured profiles need not
    // contain it (MBench_S1002_v3.prw ends just beyond the flange tip).
    let back = -TAPE_FROM_BACK;
    // Flank crossing: the first crossing at the given height on the tread side of the tip.
    let flank = |z: f64| {
        p.crossings_at_height(z)
            .into_iter()
            .find(|&y| y > tip_y && y < 0.0)
    };
    let y_sd = flank(tape_z - SD_HEIGHT)?;
    let y_qr = flank(tip_z + QR_DEPTH)?;
    Some(WheelMeasures {
        flange_height,
        flange_thickness: y_sd - back,
        qr: y_sd - y_qr,
        flange_tip_y: tip_y,
    })
}

/// Moves a measured wheel profile into the tape-circle convention: `y = 0` at 70 mm from the
/// flange back face (the smallest y) and `z = 0` on the tread there.
pub fn to_tape_circle(p: &Profile) -> Option<Profile> {
    let back = p.bbox().y_min;
    let y0 = back + TAPE_FROM_BACK;
    let z0 = p.z_at(y0)?;
    Some(p.translated(-y0, -z0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::s1002;

    #[test]
    fn s1002_nominal_flange_measures() {
        // EN 13715 S1002: Sh = 28 mm, Sd = 32.5 mm, qR = 10.8 mm (nominal, rounded to 0.1 mm;
        // the analytic profile gives qR = 10.79 mm).
        let p = s1002::profile(0.1e-3).unwrap();
        let m = measures(&p).unwrap();
        assert!((m.flange_height * 1e3 - 28.0).abs() < 1e-3, "{m:?}");
        assert!((m.flange_thickness * 1e3 - 32.5).abs() < 0.01, "{m:?}");
        assert!((m.qr * 1e3 - 10.8).abs() < 0.05, "{m:?}");
        assert!((m.flange_tip_y * 1e3 + 55.0).abs() < 0.1);
    }

    #[test]
    fn tape_circle_normalisation_undoes_a_shift() {
        let p = s1002::profile(0.2e-3).unwrap();
        let moved = p.translated(0.0325, 0.004);
        let back = to_tape_circle(&moved).unwrap();
        assert!(back.z_at(0.0).unwrap().abs() < 1e-12);
        assert!((back.bbox().y_min + 0.070).abs() < 1e-12);
    }
}
