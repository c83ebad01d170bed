//! The one conversion of each quantity between SI, which every model computes in, and the
//! units engineers read and type at the edges: millimetres for lengths, kilonewtons for
//! forces, megapascals for pressures, MN/m for pad stiffnesses, milliradians and
//! milliseconds on screens.
//!
//! Files, flags and screens name their unit in the field (`x_mm`, `load_kn`); the value
//! crosses into SI through `from_*` and out through `to_*` here, and nowhere else. Each
//! function multiplies by one exact power of ten (or by `180/pi`), so that a value converted
//! here is bit for bit the value the former inline `x * 1e3` gave.

/// Length: metres to millimetres.
#[inline]
pub fn to_mm(m: f64) -> f64 {
    m * 1e3
}

/// Length: millimetres to metres.
#[inline]
pub fn from_mm(mm: f64) -> f64 {
    mm * 1e-3
}

/// Area: square metres to square millimetres.
#[inline]
pub fn to_mm2(m2: f64) -> f64 {
    m2 * 1e6
}

/// Volume: cubic metres to cubic millimetres.
#[inline]
pub fn to_mm3(m3: f64) -> f64 {
    m3 * 1e9
}

/// Force: newtons to kilonewtons.
#[inline]
pub fn to_kn(n: f64) -> f64 {
    n * 1e-3
}

/// Force: kilonewtons to newtons.
#[inline]
pub fn from_kn(kn: f64) -> f64 {
    kn * 1e3
}

/// Moment: newton metres to kilonewton metres.
#[inline]
pub fn to_knm(nm: f64) -> f64 {
    nm * 1e-3
}

/// Moment: kilonewton metres to newton metres.
#[inline]
pub fn from_knm(knm: f64) -> f64 {
    knm * 1e3
}

/// Damping: kilonewton seconds per metre to newton seconds per metre.
#[inline]
pub fn from_kn_s_per_m(kn_s_per_m: f64) -> f64 {
    kn_s_per_m * 1e3
}

/// Moment: newton metres to newton millimetres.
#[inline]
pub fn to_nmm(nm: f64) -> f64 {
    nm * 1e3
}

/// Pressure or stress: pascals to megapascals.
#[inline]
pub fn to_mpa(pa: f64) -> f64 {
    pa * 1e-6
}

/// Pressure, stress or modulus: megapascals to pascals.
#[inline]
pub fn from_mpa(mpa: f64) -> f64 {
    mpa * 1e6
}

/// Modulus: gigapascals to pascals.
#[inline]
pub fn from_gpa(gpa: f64) -> f64 {
    gpa * 1e9
}

/// Bending stiffness `EI`: Young's modulus in gigapascals and second moment of area in cm^4
/// to newton square metres, `(E I) 1e-8` with `E` in pascals (the product first, in the order
/// the moving track has always computed it, so that its results keep their bits).
#[inline]
pub fn from_gpa_cm4(e_gpa: f64, inertia_cm4: f64) -> f64 {
    from_gpa(e_gpa) * inertia_cm4 * 1e-8
}

/// Stiffness: meganewtons per metre to newtons per metre (rail pads, ballast).
#[inline]
pub fn from_mn_per_m(mn_per_m: f64) -> f64 {
    mn_per_m * 1e6
}

/// Stiffness: newtons per metre to meganewtons per metre.
#[inline]
pub fn to_mn_per_m(n_per_m: f64) -> f64 {
    n_per_m * 1e-6
}

/// Foundation modulus: meganewtons per cubic metre to newtons per cubic metre (under-sleeper
/// pads).
#[inline]
pub fn from_mn_per_m3(mn_per_m3: f64) -> f64 {
    mn_per_m3 * 1e6
}

/// Foundation modulus: newtons per cubic metre to meganewtons per cubic metre.
#[inline]
pub fn to_mn_per_m3(n_per_m3: f64) -> f64 {
    n_per_m3 * 1e-6
}

/// Foundation damping: kilonewton seconds per cubic metre to newton seconds per cubic metre
/// (under-sleeper pads, ballast, per unit of support area).
#[inline]
pub fn from_kn_s_per_m3(kn_s_per_m3: f64) -> f64 {
    kn_s_per_m3 * 1e3
}

/// Hertz contact constant: GN/m^1.5 to N/m^1.5 (the check rail's penalty spring).
#[inline]
pub fn from_gn_per_m1_5(gn: f64) -> f64 {
    gn * 1e9
}

/// Angle: radians to milliradians.
#[inline]
pub fn to_mrad(rad: f64) -> f64 {
    rad * 1e3
}

/// Angle: radians to degrees.
#[inline]
pub fn to_deg(rad: f64) -> f64 {
    rad * (180.0 / std::f64::consts::PI)
}

/// Time: seconds to milliseconds.
#[inline]
pub fn to_ms(s: f64) -> f64 {
    s * 1e3
}

/// Time: seconds to microseconds (integration steps).
#[inline]
pub fn to_us(s: f64) -> f64 {
    s * 1e6
}

/// Time: microseconds to seconds.
#[inline]
pub fn from_us(us: f64) -> f64 {
    us * 1e-6
}

/// Time: milliseconds to seconds.
#[inline]
pub fn from_ms(ms: f64) -> f64 {
    ms * 1e-3
}

/// Spin creepage: per millimetre to per metre.
#[inline]
pub fn from_per_mm(per_mm: f64) -> f64 {
    per_mm * 1e3
}

/// The unit a quantity of SI unit `si` is shown and typed in at the edges, and the factor
/// from SI to it: metres as millimetres, pascals as megapascals, N/m as MN/m; any other unit
/// (dimensionless, N, rad) as it is, factor 1.
pub fn edge_unit(si: &str) -> (f64, &str) {
    match si {
        "m" => (to_mm(1.0), "mm"),
        "Pa" => (to_mpa(1.0), "MPa"),
        "N/m" => (to_mn_per_m(1.0), "MN/m"),
        other => (1.0, other),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each conversion and its inverse return the value (exact powers of ten: to within one
    /// rounding, 1e-15 relative).
    #[test]
    fn conversions_invert_each_other() {
        for v in [0.0, 1.0, -2.5e-3, 89_000.0, 1.0e9] {
            let close = |a: f64| (a - v).abs() <= 1e-15 * v.abs();
            assert!(close(from_mm(to_mm(v))));
            assert!(close(from_kn(to_kn(v))));
            assert!(close(from_mpa(to_mpa(v))));
            assert!(close(from_mn_per_m(to_mn_per_m(v))));
            assert!(close(from_mn_per_m3(to_mn_per_m3(v))));
            assert!(close(from_ms(to_ms(v))));
            assert!(close(from_us(to_us(v))));
            assert!(close(from_knm(to_knm(v))));
        }
    }

    /// The factors are the SI definitions: 1 mm = 1e-3 m, 1 kN = 1e3 N, 1 MPa = 1e6 Pa,
    /// 1 GPa = 1e9 Pa, 1 mm^2 = 1e-6 m^2, 1 mm^3 = 1e-9 m^3, 180 deg = pi rad.
    #[test]
    fn factors_are_the_si_definitions() {
        assert_eq!(to_mm(0.5), 500.0);
        assert_eq!(from_mm(760.0), 0.76);
        assert_eq!(to_kn(89_000.0), 89.0);
        assert_eq!(from_kn(89.0), 89_000.0);
        assert_eq!(to_mpa(1.2e9), 1200.0);
        assert_eq!(from_gpa(210.0), 2.1e11);
        assert_eq!(to_mm2(1e-6), 1.0);
        assert_eq!(to_mm3(2e-9), 2.0);
        assert_eq!(from_kn_s_per_m3(40.0), 40_000.0);
        assert_eq!(from_ms(250.0), 0.25);
        assert_eq!(to_us(2e-4), 200.0);
        assert_eq!(from_gn_per_m1_5(0.5), 5e8);
        // 54E1, EN 13674-1: E = 210 GPa, I = 2346 cm^4 give EI = 4.9266 MN m^2, to one rounding.
        assert!((from_gpa_cm4(210.0, 2346.0) - 4.9266e6).abs() < 1e-15 * 4.9266e6 * 4.0);
        assert_eq!(to_deg(std::f64::consts::PI), 180.0);
        assert_eq!(edge_unit("m"), (1e3, "mm"));
        assert_eq!(edge_unit("Pa"), (1e-6, "MPa"));
        assert_eq!(edge_unit(""), (1.0, ""));
    }
}
