//! Kalker's linear-theory creepage coefficients C11, C22, C23 (= C32) for elliptic patches.
//!
//! Data: `profiles/tables/kalker_coefficients.txt` (Kalker 1990, Table E.3, via eve70a/CONTACT
//! `m_hertz.f90`, Apache-2.0), parsed once. Interpolation as in CONTACT's `linrol`, with
//! `g = a/b` for `a <= b` and `g = b/a` for `a > b` (`a` along the rolling direction):
//!
//! - `0.1 <= g <= 1`: linear in `g` between the two neighbouring rows, then in Poisson's ratio
//!   a parabola through nu = 0, 0.25, 0.5 on `1/C`;
//! - `g < 0.1`: Kalker's asymptotes for `g -> 0` (formulas in `docs/reference/kalker_hertz.txt`),
//!   plus a correction `(g / 0.1) (C_table(0.1) - C_asym(0.1))` that makes the coefficient
//!   continuous at `g = 0.1` and vanishes as `g -> 0`. CONTACT switches at `g = 0.101` without
//!   that correction, so its coefficients jump there by up to 6 % (C23 for a<b, nu = 0.5:
//!   0.687 from the asymptote vs 0.731 in the table); for `g >= 0.101` the two agree.
//!
//! Linear theory (Kalker's sign convention, forces on the wheel): `Fx = -G c^2 C11 xi`,
//! `Fy = -G c^2 C22 eta - G c^3 C23 phi`, `c = sqrt(a b)`. C33 is not provided (not in the
//! source table and not needed by FASTSIM).

use super::ContactError;
use serde::Serialize;
use std::f64::consts::PI;
use std::sync::OnceLock;

const TABLE_TEXT: &str = include_str!("../../../../profiles/tables/kalker_coefficients.txt");

/// Kalker's linear creepage coefficients (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KalkerCoefficients {
    /// Longitudinal coefficient C11.
    pub c11: f64,
    /// Lateral coefficient C22.
    pub c22: f64,
    /// Lateral-spin coupling coefficient C23 = C32.
    pub c23: f64,
}

/// `[case][row][coefficient][nu]`; case 0: a<b, 1: a>b; rows g = 0.1 .. 1.0; nu = 0, .25, .5.
type Table = [[[[f64; 3]; 3]; 10]; 2];

static TABLE: OnceLock<Result<Table, ContactError>> = OnceLock::new();

fn table() -> Result<&'static Table, ContactError> {
    TABLE
        .get_or_init(|| parse_table(TABLE_TEXT))
        .as_ref()
        .map_err(Clone::clone)
}

fn parse_table(text: &str) -> Result<Table, ContactError> {
    let mut t: Table = [[[[0.0; 3]; 3]; 10]; 2];
    let mut count = [0usize; 2];
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let s = raw.trim();
        if s.is_empty() || s.starts_with('#') {
            continue;
        }
        let err = |reason| ContactError::Table { line, reason };
        let tok: Vec<&str> = s.split_whitespace().collect();
        if tok.len() != 11 {
            return Err(err("expected case, g and 9 coefficients"));
        }
        let case = match tok[0] {
            "a<b" => 0,
            "a>b" => 1,
            _ => return Err(err("case must be `a<b` or `a>b`")),
        };
        let num = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0);
        let row = count[case];
        let g = num(tok[1]).ok_or_else(|| err("g is not a positive number"))?;
        if row >= 10 || (g - 0.1 * (row + 1) as f64).abs() > 1e-9 {
            return Err(err("rows must be g = 0.1, 0.2, ..., 1.0 in order"));
        }
        for (k, s) in tok[2..].iter().enumerate() {
            t[case][row][k / 3][k % 3] =
                num(s).ok_or_else(|| err("coefficient is not a positive number"))?;
        }
        count[case] += 1;
    }
    if count != [10, 10] {
        return Err(ContactError::Table {
            line: text.lines().count(),
            reason: "each case needs 10 rows",
        });
    }
    Ok(t)
}

/// Parabola in nu through the values at nu = 0, 0.25, 0.5, applied to 1/C (CONTACT `linrol`).
fn in_nu(c: [f64; 3], nu: f64) -> f64 {
    let inv = (nu - 0.25) * (nu - 0.5) * 8.0 / c[0] - (nu - 0.5) * nu * 16.0 / c[1]
        + nu * (nu - 0.25) * 8.0 / c[2];
    1.0 / inv
}

/// Table value for `case`, `0.1 <= g <= 1`, Poisson's ratio `nu`: `[C11, C22, C23]`.
fn from_table(t: &Table, case: usize, g: f64, nu: f64) -> [f64; 3] {
    let s = 10.0 * g;
    let lower = s.floor().clamp(1.0, 9.0);
    let fac = s - lower;
    let i = crate::num::clamp_index(lower, 9);
    let (r0, r1) = (&t[case][i - 1], &t[case][i]);
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let row = |n: usize| (1.0 - fac) * r0[k][n] + fac * r1[k][n];
        let c = [row(0), row(1), row(2)];
        *o = in_nu(c, nu);
    }
    out
}

/// Kalker's asymptotes for `g -> 0` (Kalker 1990 via CONTACT `linrol`): `[C11, C22, C23]`.
fn asymptote(case: usize, g: f64, nu: f64) -> [f64; 3] {
    if case == 0 {
        // a << b
        [
            PI * PI / (4.0 * (1.0 - nu)),
            PI * PI / 4.0,
            PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
        ]
    } else {
        // a >> b
        let al = (16.0 / (g * g)).ln();
        let l4 = 3.0 - 4.0_f64.ln();
        let d = (1.0 - nu) * al + 2.0 * nu;
        [
            2.0 * PI / ((al - 2.0 * nu) * g) * (1.0 + l4 / (al - 2.0 * nu)),
            2.0 * PI / g * (1.0 + (1.0 - nu) * l4 / d) / d,
            2.0 * PI / (3.0 * g.powf(1.5) * ((1.0 - nu) * al - 2.0 + 4.0 * nu)),
        ]
    }
}

/// Kalker coefficients for the semi-axis ratio `a_over_b` (a along the rolling direction;
/// finite, > 0) and the combined Poisson's ratio `nu` in [0, 0.5].
pub fn kalker_coefficients(a_over_b: f64, nu: f64) -> Result<KalkerCoefficients, ContactError> {
    if !(a_over_b.is_finite() && a_over_b > 0.0) {
        return Err(ContactError::BadAspectRatio { value: a_over_b });
    }
    if !(0.0..=0.5).contains(&nu) {
        return Err(ContactError::BadMaterial { e: f64::NAN, nu });
    }
    let t = table()?;
    let (case, g) = if a_over_b <= 1.0 {
        (0, a_over_b)
    } else {
        (1, 1.0 / a_over_b)
    };
    let c = if g >= 0.1 {
        from_table(t, case, g, nu)
    } else {
        let edge = from_table(t, case, 0.1, nu);
        let asym_edge = asymptote(case, 0.1, nu);
        let asym = asymptote(case, g, nu);
        let w = g / 0.1;
        [0, 1, 2].map(|k| asym[k] + w * (edge[k] - asym_edge[k]))
    };
    if c.iter().any(|v| !v.is_finite()) {
        return Err(ContactError::BadAspectRatio { value: a_over_b });
    }
    Ok(KalkerCoefficients {
        c11: c[0],
        c22: c[1],
        c23: c[2],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_parses_and_rejects_garbage() {
        assert!(table().is_ok());
        let e = parse_table("a<b 0.1 1 2 3\n").unwrap_err();
        assert!(matches!(e, ContactError::Table { line: 1, .. }));
        let e = parse_table("a<b 0.2 1 1 1 1 1 1 1 1 1\n").unwrap_err();
        assert!(matches!(e, ContactError::Table { line: 1, .. }));
        let e = parse_table("# only a comment\n").unwrap_err();
        assert!(matches!(e, ContactError::Table { .. }));
    }

    #[test]
    fn every_table_node_is_reproduced() {
        // Source: Kalker 1990 Table E.3 (docs/reference/kalker_hertz.txt section 1); at the nodes the
        // interpolation must return the table value; tolerance 1e-12 relative.
        let t = table().unwrap();
        for (case, rows) in t.iter().enumerate() {
            for (row, coefs) in rows.iter().enumerate() {
                let g = 0.1 * (row + 1) as f64;
                let ratio = if case == 0 { g } else { 1.0 / g };
                for (n, nu) in [0.0, 0.25, 0.5].into_iter().enumerate() {
                    let c = kalker_coefficients(ratio, nu).unwrap();
                    for (k, v) in [c.c11, c.c22, c.c23].into_iter().enumerate() {
                        let want = coefs[k][n];
                        assert!(((v - want) / want).abs() < 1e-12, "{case} {g} {nu} {k}");
                    }
                }
            }
        }
    }

    #[test]
    fn interpolated_values_match_the_reference_lists() {
        // Source: docs/reference/kalker_hertz.txt section 1, "Values interpolated this way", printed
        // to 4 decimals; tolerance 1e-4 absolute.
        #[rustfmt::skip]
        let cases: [(f64, f64, [f64; 3]); 21] = [
            (0.25, 0.20, [3.3700, 2.6300, 0.6030]), (0.25, 0.50, [3.6200, 3.0100, 0.9290]),
            (0.25, 0.80, [3.9100, 3.4100, 1.2500]), (0.25, 1.00, [4.1200, 3.6700, 1.4700]),
            (0.25, 1.25, [4.3600, 3.9900, 1.7500]), (0.25, 2.00, [5.1000, 4.9000, 2.6200]),
            (0.25, 5.00, [7.7800, 8.1400, 6.6300]),
            (0.28, 0.20, [3.4959, 2.6341, 0.6218]), (0.28, 0.50, [3.7335, 3.0256, 0.9435]),
            (0.28, 0.80, [4.0189, 3.4377, 1.2662]), (0.28, 1.00, [4.2262, 3.7049, 1.4881]),
            (0.28, 1.25, [4.4645, 4.0345, 1.7717]), (0.28, 2.00, [5.2037, 4.9715, 2.6566]),
            (0.28, 5.00, [7.8916, 8.3085, 6.7593]),
            (0.30, 0.20, [3.5852, 2.6368, 0.6350]), (0.30, 0.50, [3.8130, 3.0360, 0.9535]),
            (0.30, 0.80, [4.0949, 3.4563, 1.2773]), (0.30, 1.00, [4.3000, 3.7285, 1.5003]),
            (0.30, 1.25, [4.5371, 4.0647, 1.7864]), (0.30, 2.00, [5.2751, 5.0202, 2.6816]),
            (0.30, 5.00, [7.9678, 8.4247, 6.8484]),
        ];
        for (nu, ab, want) in cases {
            let c = kalker_coefficients(ab, nu).unwrap();
            for (got, w) in [c.c11, c.c22, c.c23].into_iter().zip(want) {
                assert!((got - w).abs() < 1e-4, "nu {nu} a/b {ab}: {got} vs {w}");
            }
        }
    }

    #[test]
    fn typo_cell_c23_at_0_8() {
        // docs/reference/kalker_hertz.txt: C23(a/b = 0.8, nu = 0.25) = 1.25, not the 1.15 typo.
        let c = kalker_coefficients(0.8, 0.25).unwrap();
        assert!((c.c23 - 1.25).abs() < 1e-12);
    }

    #[test]
    fn continuous_at_g_one_tenth_and_at_a_over_b_one() {
        // Design property (module docs); tolerance 1e-6 relative across a 2e-9 step.
        for nu in [0.0, 0.25, 0.3, 0.5] {
            for (lo, hi) in [
                (0.1 - 1e-10, 0.1 + 1e-10),
                (10.0 - 1e-9, 10.0 + 1e-9),
                (1.0 - 1e-10, 1.0 + 1e-10),
            ] {
                let a = kalker_coefficients(lo, nu).unwrap();
                let b = kalker_coefficients(hi, nu).unwrap();
                for (x, y) in [(a.c11, b.c11), (a.c22, b.c22), (a.c23, b.c23)] {
                    assert!(((x - y) / y).abs() < 1e-6, "nu {nu} at {lo}: {x} vs {y}");
                }
            }
        }
    }

    #[test]
    fn tends_to_the_asymptotes() {
        // Kalker's g -> 0 asymptotes (docs/reference/kalker_hertz.txt section 1); at g = 1e-6 the
        // continuity correction is 1e-5 of the table-asymptote gap; tolerance 1e-3 relative.
        for nu in [0.0, 0.3] {
            for (case, ratio) in [(0, 1e-6), (1, 1e6)] {
                let c = kalker_coefficients(ratio, nu).unwrap();
                let a = asymptote(case, 1e-6, nu);
                for (x, y) in [(c.c11, a[0]), (c.c22, a[1]), (c.c23, a[2])] {
                    assert!(
                        ((x - y) / y).abs() < 1e-3,
                        "case {case} nu {nu}: {x} vs {y}"
                    );
                }
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                kalker_coefficients(r, 0.3),
                Err(ContactError::BadAspectRatio { .. })
            ));
        }
        for nu in [-0.1, 0.6, f64::NAN] {
            assert!(matches!(
                kalker_coefficients(1.0, nu),
                Err(ContactError::BadMaterial { .. })
            ));
        }
    }
}
