//! Self-consistency of a profile's points along the curve: a curve that turns back
//! on itself (a row out of order, a spike in z) is not a measured profile, whatever the
//! reader. The repeated-point fold-back is found in `mod.rs`; this is the local reversal.

/// The shortest segment whose direction counts, m (0.25 mm: above the zig-zag of measured
/// points on steep faces, up to 0.08 mm in `profiles/measured/avg_low2.ban`, so that scatter
/// on closely spaced points never counts; a spike or a misplaced row of a profile sampled
/// every 0.25-1 mm does).
pub(super) const MIN_SEGMENT: f64 = 0.25e-3;

/// The largest turn of the curve at one point, degrees: a real profile turns by at most some
/// 90 degrees at the sharpest corner of its outline (a rail's gauge corner, a wheel's flange
/// tip, measured every 0.1-0.5 mm); beyond 150 degrees a segment points back nearly the way
/// it came (a 10 mm spike between points 1 mm apart turns by 169 degrees).
pub(super) const MAX_TURN_DEG: f64 = 150.0;

/// The first point (index into `pts`) where the curve turns back by more than
/// [`MAX_TURN_DEG`] between two segments of at least [`MIN_SEGMENT`], with the turn in degrees.
pub(super) fn reversal(pts: &[[f64; 2]]) -> Option<(usize, f64)> {
    let cos_max = MAX_TURN_DEG.to_radians().cos();
    pts.windows(3).enumerate().find_map(|(i, w)| {
        let a = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
        let b = [w[2][0] - w[1][0], w[2][1] - w[1][1]];
        let (la, lb) = (a[0].hypot(a[1]), b[0].hypot(b[1]));
        if la < MIN_SEGMENT || lb < MIN_SEGMENT {
            return None;
        }
        let cos = (a[0] * b[0] + a[1] * b[1]) / (la * lb);
        (cos < cos_max).then(|| (i + 1, cos.clamp(-1.0, 1.0).acos().to_degrees()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_pointing_back_is_found_and_corners_are_not() {
        // A right-angle corner (gauge face) and a 135-degree bend pass.
        let corner = [[0.0, 0.0], [1e-3, 0.0], [1e-3, -1e-3]];
        assert_eq!(reversal(&corner), None);
        let bend = [[0.0, 0.0], [1e-3, 0.0], [0.0, 1e-3]];
        assert_eq!(reversal(&bend), None);
        // Rows out of order: 0, 2, 1, 3 mm along y.
        let swapped = [[0.0, 0.0], [2e-3, 0.0], [1e-3, 0.0], [3e-3, 0.0]];
        let (i, turn) = reversal(&swapped).unwrap();
        assert!(i == 1 && (turn - 180.0).abs() < 1e-9, "{i} {turn}");
        // A 10 mm spike in z on points 0.5 mm apart.
        let spike = [[0.0, 0.0], [0.5e-3, 10e-3], [1e-3, 0.0]];
        assert_eq!(reversal(&spike).map(|r| r.0), Some(1));
        // Scatter below 0.25 mm is not a reversal (the 0.08 mm zig-zag of avg_low2.ban).
        let noise = [[0.0, 0.0], [1e-3, 0.0], [0.92e-3, 0.0], [2e-3, 0.0]];
        assert_eq!(reversal(&noise), None);
    }
}
