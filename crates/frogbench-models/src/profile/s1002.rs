//! The analytic S1002 wheel profile (UIC 510-2 / EN 13715), sections A-H, with the
//! coefficients of the DLR polynomial (H. Netter) as listed in the project's reference data
//! (`docs/reference/s1002.txt`, copied into `profiles/wheels/NOTICE.md`).
//!
//! `S` is the lateral coordinate in mm (0 at the tape circle, flange at `S < 0`, flange back at
//! `S = -70`), `F(S)` the radial height above the tape circle in mm (flange tip `F(-55) = 28`).

use super::{Profile, ProfileError, ProfileKind};
use crate::units::to_mm;

/// Section joints, mm: `[-70, H|G, G|F, F|E, E|D, D|C, C|B, B|A, 60]`.
pub const JOINTS_MM: [f64; 9] = [
    -70.0,
    -62.764705882,
    -49.662510381,
    -39.764473993,
    -38.426669071,
    -35.0,
    -26.0,
    32.15796,
    60.0,
];

/// Radial height `F(S)` (mm) and slope `dF/dS` of the S1002 profile at `s_mm` (mm), for
/// `-70 <= s_mm <= 60`; outside that range the end sections are extended.
pub fn f_s1002(s_mm: f64) -> (f64, f64) {
    let s = s_mm;
    let circle = |a: f64, r: f64, c: f64, sign: f64| {
        let q = (r * r - (s + c) * (s + c)).max(0.0).sqrt();
        let d = if q > 0.0 { -(s + c) / q } else { f64::INFINITY };
        (a + sign * q, sign * d)
    };
    if s < JOINTS_MM[1] {
        circle(9.519259302, 20.5, 49.5, 1.0) // H
    } else if s < JOINTS_MM[2] {
        circle(16.0, 12.0, 55.0, 1.0) // G
    } else if s < JOINTS_MM[3] {
        circle(8.834924130, 20.0, 58.558326413, 1.0) // F
    } else if s < JOINTS_MM[4] {
        (-93.576667419 - 2.747477419 * s, -2.747477419) // E
    } else if s < JOINTS_MM[5] {
        circle(16.446, 13.0, 26.210665, -1.0) // D
    } else if s < JOINTS_MM[6] {
        // C: F = -(AC + BC S + ... + HC S^7)
        let c = [
            4.320221063e+03,
            1.038384026e+03,
            1.065501873e+02,
            6.051367875,
            2.054332446e-01,
            4.169739389e-03,
            4.687195829e-05,
            2.252755540e-07,
        ];
        let (v, d) = poly(&c, s);
        (-v, -d)
    } else if s < JOINTS_MM[7] {
        // B: F = AB - BB S + CB S^2 - DB S^3 + EB S^4 - FB S^5 + GB S^6 - HB S^7 + IB S^8
        let c = [
            0.0,
            -3.358537058e-02,
            1.565681624e-03,
            -2.810427944e-05,
            5.844240864e-08,
            -1.562379023e-08,
            5.309217349e-15,
            -5.957839843e-12,
            2.646656573e-13,
        ];
        poly(&c, s)
    } else {
        (1.364323640 - 0.066666667 * s, -0.066666667) // A
    }
}

/// Value and derivative of `sum c[k] s^k` (Horner).
fn poly(c: &[f64], s: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &ck in c.iter().rev() {
        d = d * s + v;
        v = v * s + ck;
    }
    (v, d)
}

/// The S1002 wheel as a profile in the tape-circle convention (`y = S`, `z = -F(S)`, m),
/// sampled every `ds` m of arc length, with the eight section joints as break points.
pub fn profile(ds: f64) -> Result<Profile, ProfileError> {
    let ds_mm = to_mm(ds);
    let mut pts_mm: Vec<[f64; 2]> = Vec::new();
    let mut breaks = Vec::new();
    for w in JOINTS_MM.windows(2) {
        let (s0, s1) = (w[0], w[1]);
        if !pts_mm.is_empty() {
            breaks.push(pts_mm.len() - 1);
        }
        // Step in S so that the arc-length step is about ds (slope from the section's ends
        // and middle; the vertical end of section H is sampled by a finer step there).
        let mut s = s0;
        if pts_mm.is_empty() {
            pts_mm.push([s, -f_s1002(s).0]);
        }
        while s < s1 - 1e-9 {
            let slope = f_s1002((s + 1e-6).min(s1)).1.abs().min(1e3);
            let step = (ds_mm / (1.0 + slope * slope).sqrt()).max(1e-4);
            s = (s + step).min(s1);
            // At a joint the section on the right is evaluated, as the reference code does
            // (its published C0 steps are at most 1.2e-4 mm).
            pts_mm.push([s, -f_s1002(s).0]);
        }
    }
    Profile::from_mm("S1002", ProfileKind::Wheel, &pts_mm, &breaks)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values of `docs/reference/s1002.txt` ("REFERENCE VALUES (for unit tests)").
    const REF: [(f64, f64); 19] = [
        (-70.0, 9.51926),
        (-60.0, 26.90871),
        (-55.0, 28.00000),
        (-50.0, 26.90871),
        (-45.0, 23.53771),
        (-40.0, 16.29070),
        (-35.0, 6.86739),
        (-30.0, 3.92157),
        (-26.0, 2.74104),
        (-20.0, 1.59656),
        (-10.0, 0.52276),
        (0.0, 0.0),
        (10.0, -0.20840),
        (20.0, -0.31176),
        (30.0, -0.64623),
        (32.158, -0.77954),
        (40.0, -1.30234),
        (50.0, -1.96901),
        (60.0, -2.63568),
    ];

    #[test]
    fn analytic_function_matches_reference_values() {
        // Tolerance 1e-4 mm plus the 5e-6 rounding of the printed values.
        for (s, f) in REF {
            let v = f_s1002(s).0;
            assert!((v - f).abs() < 1e-4 + 5e-6, "F({s}) = {v}, expected {f}");
        }
    }

    #[test]
    fn sampled_profile_matches_reference_values() {
        let p = profile(0.1e-3).unwrap();
        for (s, f) in REF {
            if s <= -69.9 {
                continue; // the flange back face is vertical: z(y) is not a function there
            }
            let z = p.z_at(s * 1e-3).unwrap() * 1e3;
            assert!((z + f).abs() < 1e-4 + 5e-6, "z({s}) = {z}, expected {}", -f);
        }
    }

    #[test]
    fn joints_are_continuous_to_published_accuracy() {
        // docs/reference/s1002.txt: jumps of at most 1.2e-4 mm at S = -35 and 3.6e-5 mm at S = -26.
        for &s in &JOINTS_MM[1..8] {
            let a = f_s1002(s - 1e-9).0;
            let b = f_s1002(s + 1e-9).0;
            assert!((a - b).abs() < 1.3e-4, "jump at {s}: {}", a - b);
        }
    }

    #[test]
    fn slope_is_the_derivative() {
        for s in [-65.0, -52.0, -45.0, -39.0, -36.0, -30.0, 0.0, 20.0, 45.0] {
            let h = 1e-6;
            let fd = (f_s1002(s + h).0 - f_s1002(s - h).0) / (2.0 * h);
            assert!(
                (fd - f_s1002(s).1).abs() < 1e-5,
                "S={s}: {fd} vs {}",
                f_s1002(s).1
            );
        }
    }
}
