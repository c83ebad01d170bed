//! Complete elliptic integrals of the first and second kind by the arithmetic-geometric mean.
//!
//! With modulus `k` (parameter `m = k^2`) and complementary modulus `k' = sqrt(1 - k^2)`:
//! `K(k) = int_0^{pi/2} (1 - k^2 sin^2 t)^(-1/2) dt`, `E(k) = int_0^{pi/2} (1 - k^2 sin^2 t)^(1/2) dt`.
//!
//! Method (Abramowitz & Stegun 17.6): `a0 = 1`, `b0 = k'`, `c0 = k`;
//! `a(n+1) = (a + b)/2`, `b(n+1) = sqrt(a b)`, `c(n+1) = c(n)^2 / (4 a(n+1))` (the last form
//! avoids the cancellation of `(a - b)/2`). Then `K = pi / (2 a_N)` and `E = K (1 - S)` with
//! `S = sum_n 2^(n-1) c_n^2`. Convergence is quadratic; the result is accurate to a few ulp.
//! The Hertz solver uses the crate-internal `agm_ks` directly, which returns `S / k^2` so that the differences
//! `K - E = K S` it needs are free of cancellation at both ends of the range.

use super::ContactError;
use std::f64::consts::FRAC_PI_2;

/// Core AGM: from the complementary modulus `kp` and `k2 = k^2 = 1 - kp^2` (both given, so
/// neither loses precision), returns `(K, S / k^2)` where `E = K (1 - S)`. For `k2 = 0` the
/// second value is its limit 1/2. Requires `0 < kp <= 1`.
pub(crate) fn agm_ks(kp: f64, k2: f64) -> (f64, f64) {
    let mut a = 1.0_f64;
    let mut b = kp;
    // s_rel accumulates S / k^2 = 1/2 + sum_{n>=1} 2^(n-1) c_n^2 / k^2.
    let mut s_rel = 0.5;
    let mut c2 = k2; // c_n^2, starting from c_0^2 = k^2
    let mut weight = 1.0; // 2^(n-1) for the c_n being added
    if k2 > 0.0 {
        for _ in 0..64 {
            let a1 = 0.5 * (a + b);
            let cn = c2 / (4.0 * a1);
            b = (a * b).sqrt();
            a = a1;
            c2 = cn * cn;
            let term = weight * (cn / k2) * cn;
            s_rel += term;
            if term <= 1e-17 * s_rel {
                break;
            }
            weight *= 2.0;
        }
    }
    // One more arithmetic step brings a and b together to rounding.
    let k = std::f64::consts::PI / (a + b);
    (k, s_rel)
}

/// [`agm_ks`] of `L` independent arguments at once (independent dependency chains), each
/// lane frozen once it has converged. The sum behind `S / k^2` is kept as `k^2 S / k^2 =
/// k^2/2 + sum 2^(n-1) c_n^2` and divided by `k^2` once at the end (one division fewer per
/// step): the results equal [`agm_ks`]'s to round-off. Every lane does every step and a
/// converged lane keeps its state by a bit mask ([`select`]), so that the step has no
/// branch per lane and the compiler can pair the lanes in vector registers; a lane's
/// result is the same whatever its neighbours. Never inlined: inlined into the strip
/// integrals of the Kik-Piotrowski solution its loop took some 18 % more instructions.
#[inline(never)]
pub(crate) fn agm_ks_lanes<const L: usize>(kp: [f64; L], k2: [f64; L]) -> ([f64; L], [f64; L]) {
    let mut a = [1.0_f64; L];
    let mut b = kp;
    let mut sum = k2.map(|k| 0.5 * k);
    let mut c2 = k2;
    let mut weight = [1.0; L];
    // All ones while the lane iterates.
    let mut active = k2.map(|k| mask(k > 0.0));
    for _ in 0..64 {
        if active.iter().fold(0, |m, &x| m | x) == 0 {
            break;
        }
        for l in 0..L {
            let a1 = 0.5 * (a[l] + b[l]);
            let cn = c2[l] / (4.0 * a1);
            let b1 = (a[l] * b[l]).sqrt();
            let c2n = cn * cn;
            let term = weight[l] * c2n;
            let s1 = sum[l] + term;
            let m = active[l];
            a[l] = select(m, a1, a[l]);
            b[l] = select(m, b1, b[l]);
            c2[l] = select(m, c2n, c2[l]);
            sum[l] = select(m, s1, sum[l]);
            // Unused once the lane has converged.
            weight[l] += weight[l];
            // Converged when term <= 1e-17 s1 (a NaN keeps iterating, as agm_ks).
            active[l] = m & !mask(term <= 1e-17 * s1);
        }
    }
    let k = std::array::from_fn(|l| std::f64::consts::PI / (a[l] + b[l]));
    let s_rel = std::array::from_fn(|l| if k2[l] > 0.0 { sum[l] / k2[l] } else { 0.5 });
    (k, s_rel)
}

/// All ones if `c`, else zero: a lane mask for [`select`].
#[inline(always)]
fn mask(c: bool) -> u64 {
    if c {
        u64::MAX
    } else {
        0
    }
}

/// `x` where `m` is all ones, `y` where it is zero (bit for bit).
#[inline(always)]
fn select(m: u64, x: f64, y: f64) -> f64 {
    f64::from_bits((x.to_bits() & m) | (y.to_bits() & !m))
}

fn check_unit(value: f64) -> Result<(), ContactError> {
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(ContactError::BadModulus { value })
    }
}

/// `(K(k), E(k))` for the modulus `k` in `[0, 1]` (dimensionless); `K(1) = +inf`, `E(1) = 1`.
/// Near `k = 1` prefer [`complete_elliptic_complementary`], which takes `k'` exactly.
pub fn complete_elliptic(k: f64) -> Result<(f64, f64), ContactError> {
    check_unit(k)?;
    complete_from(((1.0 - k) * (1.0 + k)).sqrt(), k * k)
}

/// `(K, E)` for the complementary modulus `k' = sqrt(1 - k^2)` in `[0, 1]` (dimensionless);
/// `k' = 0` gives `(+inf, 1)`. Accurate for `k' -> 0`, where `K ~ ln(4 / k')`.
pub fn complete_elliptic_complementary(kp: f64) -> Result<(f64, f64), ContactError> {
    check_unit(kp)?;
    complete_from(kp, (1.0 - kp) * (1.0 + kp))
}

fn complete_from(kp: f64, k2: f64) -> Result<(f64, f64), ContactError> {
    if kp == 0.0 {
        return Ok((f64::INFINITY, 1.0));
    }
    if k2 == 0.0 {
        return Ok((FRAC_PI_2, FRAC_PI_2));
    }
    let (kk, s_rel) = agm_ks(kp, k2);
    Ok((kk, kk * (1.0 - s_rel * k2)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_equal_the_scalar_agm_to_round_off() {
        // The lane version must give agm_ks's results to a few units of round-off (4e-16
        // relative measured) whatever the mix of convergence speeds in one call (k' from 1e-9
        // to 1, and k^2 = 0).
        let kps = [1e-9, 3e-5, 0.01, 0.2, 0.5, 0.77, 0.999, 1.0];
        for shift in 0..kps.len() {
            let kp: [f64; 4] = std::array::from_fn(|l| kps[(l + shift) % kps.len()]);
            let k2 = kp.map(|x| if x == 1.0 { 0.0 } else { (1.0 - x) * (1.0 + x) });
            let (k, s) = agm_ks_lanes(kp, k2);
            for l in 0..4 {
                let (k0, s0) = agm_ks(kp[l], k2[l]);
                assert!(
                    rel(k[l], k0) < 2e-15 && rel(s[l], s0) < 2e-15,
                    "k' {}",
                    kp[l]
                );
            }
        }
    }

    #[test]
    fn a_lane_does_not_depend_on_its_neighbours() {
        // Converged lanes are held by masks while the others iterate: each lane of a call
        // must equal, bit for bit, the same argument alone (k' from 1e-12 to 1, k^2 = 0).
        let kps = [1e-12, 4e-7, 0.003, 0.1, 0.45, 0.9, 0.999_999, 1.0];
        let k2_of = |x: f64| if x == 1.0 { 0.0 } else { (1.0 - x) * (1.0 + x) };
        for shift in 0..kps.len() {
            let kp: [f64; 4] = std::array::from_fn(|l| kps[(3 * l + shift) % kps.len()]);
            let (k, s) = agm_ks_lanes(kp, kp.map(k2_of));
            for l in 0..4 {
                let (k1, s1) = agm_ks_lanes([kp[l]], [k2_of(kp[l])]);
                assert_eq!(
                    (k[l].to_bits(), s[l].to_bits()),
                    (k1[0].to_bits(), s1[0].to_bits()),
                    "k' {}",
                    kp[l]
                );
            }
        }
    }

    fn rel(x: f64, y: f64) -> f64 {
        ((x - y) / y).abs()
    }

    #[test]
    fn k_zero_is_half_pi() {
        // Exact values K(0) = E(0) = pi/2 (A&S 17.3.11); tolerance 1e-15.
        let (k, e) = complete_elliptic(0.0).unwrap();
        assert!(rel(k, FRAC_PI_2) < 1e-15 && rel(e, FRAC_PI_2) < 1e-15);
        let (k, e) = complete_elliptic(1e-9).unwrap();
        assert!(rel(k, FRAC_PI_2) < 1e-15 && rel(e, FRAC_PI_2) < 1e-15);
    }

    #[test]
    fn k_squared_one_half() {
        // A&S Table 17.1 / DLMF 19.6: m = 0.5, K = 1.854074677301372, E = 1.350643881047675;
        // tolerance 1e-14 relative.
        let (k, e) = complete_elliptic(0.5_f64.sqrt()).unwrap();
        assert!(rel(k, 1.854_074_677_301_372) < 1e-14, "K {k}");
        assert!(rel(e, 1.350_643_881_047_675) < 1e-14, "E {e}");
        let (k2, e2) = complete_elliptic_complementary(0.5_f64.sqrt()).unwrap();
        assert!(rel(k2, k) < 1e-15 && rel(e2, e) < 1e-15);
    }

    #[test]
    fn other_tabulated_values() {
        // DLMF 19.6 / A&S Table 17.1: m = 0.1: K = 1.612441348720219, E = 1.530757636897763;
        // m = 0.9: K = 2.578092113348173, E = 1.104774732704073. Tolerance 1e-14 relative.
        let (k, e) = complete_elliptic(0.1_f64.sqrt()).unwrap();
        assert!(rel(k, 1.612_441_348_720_219) < 1e-14, "K {k}");
        assert!(rel(e, 1.530_757_636_897_763) < 1e-14, "E {e}");
        let (k, e) = complete_elliptic(0.9_f64.sqrt()).unwrap();
        assert!(rel(k, 2.578_092_113_348_173) < 1e-14, "K {k}");
        assert!(rel(e, 1.104_774_732_704_073) < 1e-14, "E {e}");
    }

    #[test]
    fn legendre_relation() {
        // Legendre: E K' + E' K - K K' = pi/2 (A&S 17.3.13); tolerance 1e-14.
        for k in [0.05_f64, 0.3, 0.6, 0.8, 0.95, 0.999] {
            let kp = ((1.0 - k) * (1.0 + k)).sqrt();
            let (kk, ee) = complete_elliptic(k).unwrap();
            let (kkp, eep) = complete_elliptic(kp).unwrap();
            let l = ee * kkp + eep * kk - kk * kkp;
            assert!(rel(l, FRAC_PI_2) < 1e-14, "k {k}: {l}");
        }
    }

    #[test]
    fn logarithmic_limit_near_one() {
        // A&S 17.3.26: K = L + (k'^2/4)(L - 1) + O(k'^4 L), L = ln(4/k');
        // E = 1 + (k'^2/2)(L - 1/2) + O(k'^4 L). Tolerance 1e-13 relative.
        for kp in [1e-4, 1e-6, 1e-9] {
            let (k, e) = complete_elliptic_complementary(kp).unwrap();
            let l = (4.0 / kp).ln();
            let k_ref = l + 0.25 * kp * kp * (l - 1.0);
            let e_ref = 1.0 + 0.5 * kp * kp * (l - 0.5);
            assert!(rel(k, k_ref) < 1e-13, "kp {kp}: K {k} vs {k_ref}");
            assert!(rel(e, e_ref) < 1e-13, "kp {kp}: E {e} vs {e_ref}");
        }
        assert_eq!(complete_elliptic(1.0).unwrap(), (f64::INFINITY, 1.0));
    }

    #[test]
    fn bad_modulus_is_an_error() {
        for v in [-0.1, 1.5, f64::NAN] {
            assert!(matches!(
                complete_elliptic(v),
                Err(ContactError::BadModulus { .. })
            ));
        }
    }
}
