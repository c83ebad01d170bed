//! The Kik-Piotrowski non-Hertzian normal contact of one patch (J. Piotrowski and W. Kik,
//! *A simplified model of wheel/rail contact mechanics for non-Hertzian problems and its
//! application in rail vehicle dynamic simulations*, Vehicle System Dynamics 46, 2008), with
//! its virtual penetration made consistent with Hertz; docs/contact.md explains the choice.
//!
//! From the separation `f(s)` of the undeformed surfaces in the contact plane ([`GapProfile`],
//! 0 at the deepest point, approach `delta`) and the wheel's longitudinal curvature
//! `A(s) = cos(angle) / (2 r(s))` (plus the rail's):
//!
//! 1. **Outline.** The patch is the virtual interpenetration region `f(s) < eps_y delta`,
//!    cut into [`STRIPS`] lateral strips; strip `j` has the half-length
//!    `x_j = sqrt((eps_x / eps_y) (eps_y delta - f(s_j)) / A(s_j))`. Original KP uses one
//!    factor, `eps_x = eps_y = 0.55`. Here `eps_x`, `eps_y` are those for which the region is
//!    exactly the Hertz ellipse when `f` is a parabola: `eps_x = A a^2 / delta`,
//!    `eps_y = B b^2 / delta` from Hertz's semi-axes at the curvature ratio `A / B`
//!    (tabulated once). For a general `f`, `B` is the equivalent curvature `eps_y delta /
//!    (w/2)^2` of the region's width `w`, found by fixed-point iteration (a parabola is a
//!    fixed point).
//! 2. **Pressure.** Semi-elliptic along `x` in every strip, `p(x, s) = C sqrt(x_j^2 - x^2)`,
//!    so that the amplitude follows the local interpenetration; `C` makes the elastic normal
//!    displacement at the deepest point equal the approach:
//!    `delta = 1/(pi E*) int int p / r dA`. The inner integral is closed-form,
//!    `int sqrt(h^2 - x^2) / sqrt(x^2 + s^2) dx = 2 sqrt(h^2 + s^2) (K(k) - E(k))`,
//!    `k = h / sqrt(h^2 + s^2)`; across strips near the deepest point its logarithmic
//!    singularity is removed by the substitution `s = L t^2`.
//! 3. **Results.** Load `N = C sum (pi/2) x_j^2 w_j`, peak pressure `C max x_j`, area
//!    `sum 2 x_j w_j`.
//!
//! For a parabolic separation the result is Hertz's (tested to 1 %), whatever the curvature
//! ratio; for flat tops, shoulders and kinks the outline and pressure follow the geometry.

use super::elliptic::agm_ks_lanes;
use super::gap::GapProfile;
use super::hertz::{Curvatures, HertzShape};
use super::ContactError;
use serde::Serialize;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Number of lateral strips of a patch.
pub const STRIPS: usize = 24;

/// One lateral strip of a non-Hertzian patch (contact plane, m).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Strip {
    /// Lateral position of the strip centre relative to the deepest point, m.
    pub s: f64,
    /// Strip width, m.
    pub width: f64,
    /// Half-length of the strip along the rolling direction, m.
    pub half_length: f64,
}

/// The Kik-Piotrowski solution of one patch (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KpPatch {
    /// Normal force, N.
    pub load: f64,
    /// Normal approach, m.
    pub approach: f64,
    /// Peak pressure, Pa.
    pub p_max: f64,
    /// Contact area, m^2.
    pub area: f64,
    /// Lateral extent `(lo, hi)` relative to the deepest point, m (contact plane).
    pub extent: (f64, f64),
    /// Pressure scale `C` in `p = C sqrt(x_j^2 - x^2)`, Pa/m.
    pub pressure_scale: f64,
    /// Virtual penetration `eps_y delta`, m.
    pub virtual_penetration: f64,
    /// The factors `(eps_x, eps_y)` used.
    pub eps: (f64, f64),
    /// The strips, from low to high `s`.
    pub strips: [Strip; STRIPS],
}

impl KpPatch {
    /// Largest strip half-length, m.
    pub fn half_length(&self) -> f64 {
        self.strips.iter().fold(0.0, |m, s| m.max(s.half_length))
    }

    /// Pressure at `(x, s)` (m, contact plane, relative to the deepest point), Pa.
    pub fn pressure(&self, x: f64, s: f64) -> f64 {
        let Some(st) = self
            .strips
            .iter()
            .find(|st| (s - st.s).abs() <= 0.5 * st.width)
        else {
            return 0.0;
        };
        self.pressure_scale * (st.half_length * st.half_length - x * x).max(0.0).sqrt()
    }
}

/// `(eps_x, eps_y)` of the module docs at the curvature ratio `q = A / B`: from a table of
/// Hertz solutions over `ln q` in [-12, 12], linear in `ln q`, clamped outside.
pub fn eps_of(q: f64) -> (f64, f64) {
    const N: usize = 241;
    const LO: f64 = -12.0;
    const STEP: f64 = 0.1;
    static TABLE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    let t = TABLE.get_or_init(|| {
        (0..N)
            .map(|i| {
                let q = (LO + i as f64 * STEP).exp();
                // E* cancels; the smallest ratio floor admits the whole range.
                let shape = HertzShape::with_min_ratio(Curvatures { a: q, b: 1.0 }, 1.0, 1e-12)
                    .expect("positive curvatures");
                let p = shape.from_penetration(1.0).expect("unit approach");
                (q * p.a * p.a, p.b * p.b)
            })
            .collect()
    });
    let u = ((q.ln() - LO) / STEP).clamp(0.0, (N - 1) as f64);
    let i = crate::num::floor_index(u, N - 2);
    let f = u - i as f64;
    let (a, b) = (t[i], t[i + 1]);
    (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
}

/// `cos(pi k / (2 STRIPS))` for `k = 0..=2 STRIPS`: strip edges at even `k`, centres at odd.
fn strip_cosines() -> &'static [f64; 2 * STRIPS + 1] {
    static C: OnceLock<[f64; 2 * STRIPS + 1]> = OnceLock::new();
    C.get_or_init(|| std::array::from_fn(|k| (PI * k as f64 / (2 * STRIPS) as f64).cos()))
}

/// `int_{-h}^{h} sqrt(h^2 - x^2) / sqrt(x^2 + s^2) dx`, m (module docs); `s != 0`.
#[cfg(test)]
fn inner(h: f64, s: f64) -> f64 {
    inner_lanes([h], [s])[0]
}

/// [`inner`] at `L` points `(h, s)` at once (independent dependency chains; the same value
/// as one at a time, [`agm_ks_lanes`]).
fn inner_lanes<const L: usize>(h: [f64; L], s: [f64; L]) -> [f64; L] {
    let r2: [f64; L] = std::array::from_fn(|l| h[l] * h[l] + s[l] * s[l]);
    let r = r2.map(f64::sqrt);
    let (k, s_rel) = agm_ks_lanes::<L>(
        std::array::from_fn(|l| s[l].abs() / r[l]),
        std::array::from_fn(|l| h[l] * h[l] / r2[l]),
    );
    // K - E = K S = K s_rel k^2, and 2 r k^2 = 2 h^2 / r.
    std::array::from_fn(|l| 2.0 * h[l] * h[l] / r[l] * k[l] * s_rel[l])
}

/// Gauss-Legendre nodes and weights on [0, 1], 6 points.
const GL6: [(f64, f64); 6] = [
    (0.033_765_242_898_423_99, 0.085_662_246_189_585_17),
    (0.169_395_306_766_867_74, 0.180_380_786_524_069_3),
    (0.380_690_406_958_401_6, 0.233_956_967_286_345_5),
    (0.619_309_593_041_598_4, 0.233_956_967_286_345_5),
    (0.830_604_693_233_132_3, 0.180_380_786_524_069_3),
    (0.966_234_757_101_576, 0.085_662_246_189_585_17),
];

/// How [`strip_integrals`] integrates one strip `[a, b]` of half-length `h`.
#[derive(Debug, Clone, Copy, Default)]
enum Rule {
    /// Empty strip (`h <= 0`).
    #[default]
    Empty,
    /// Away from the singularity at `s = 0`: 2-point Gauss over the strip.
    Gauss2,
    /// Across or next to it: `int_0^|b| - int_0^|a|` (with signs), each by 6-point
    /// Gauss-Legendre in `s = L t^2` (removes the log singularity at 0).
    FromZero,
}

/// Largest number of evaluation points of [`strip_integrals`].
const MAX_POINTS: usize = 12 * STRIPS;
/// Points evaluated together.
const POINT_LANES: usize = 4;

/// The evaluation points `(h, s)` (m) of [`strip_integrals`] and their values (m), kept by
/// each thread between patches: a patch neither allocates nor clears buffers of the largest
/// size ([`MAX_POINTS`]).
struct Points {
    h: Vec<f64>,
    s: Vec<f64>,
    v: Vec<f64>,
}

thread_local! {
    static POINTS: std::cell::RefCell<Points> = const {
        std::cell::RefCell::new(Points { h: Vec::new(), s: Vec::new(), v: Vec::new() })
    };
}

/// `int_{a_j}^{b_j} inner(h_j, s) ds` (m^2) for every strip `(h_j, a_j, b_j)`, `a_j < b_j`:
/// the evaluation points of all strips first (at most [`MAX_POINTS`]), then [`inner_lanes`]
/// over them.
fn strip_integrals(strips: &[(f64, f64, f64); STRIPS]) -> [f64; STRIPS] {
    POINTS.with_borrow_mut(|p| strip_integrals_in(strips, p))
}

/// [`strip_integrals`] with the buffers `p`.
fn strip_integrals_in(strips: &[(f64, f64, f64); STRIPS], p: &mut Points) -> [f64; STRIPS] {
    let mut rules = [Rule::Empty; STRIPS];
    let (ph, ps) = (&mut p.h, &mut p.s);
    ph.clear();
    ps.clear();
    // The first patch of a thread sizes the buffers for every later one.
    ph.reserve(MAX_POINTS);
    ps.reserve(MAX_POINTS);
    let mut push = |h: f64, s: f64| {
        ph.push(h);
        ps.push(s);
    };
    for (rule, &(h, a, b)) in rules.iter_mut().zip(strips) {
        if h <= 0.0 {
            continue;
        }
        let w = b - a;
        if a > 0.5 * w || b < -0.5 * w {
            *rule = Rule::Gauss2;
            let (m, d) = (0.5 * (a + b), 0.5 * w / 3f64.sqrt());
            push(h, m - d);
            push(h, m + d);
        } else {
            *rule = Rule::FromZero;
            for l in [b.abs(), a.abs()] {
                if l > 0.0 {
                    for &(t, _) in &GL6 {
                        push(h, l * t * t);
                    }
                }
            }
        }
    }
    // Whole lanes: the padding points (h = s = 1 m) are evaluated and not used.
    let pad = ph.len().next_multiple_of(POINT_LANES) - ph.len();
    ph.extend(std::iter::repeat_n(1.0, pad));
    ps.extend(std::iter::repeat_n(1.0, pad));
    let v = &mut p.v;
    v.clear();
    for (hc, sc) in ph
        .chunks_exact(POINT_LANES)
        .zip(ps.chunks_exact(POINT_LANES))
    {
        let h: [f64; POINT_LANES] = hc.try_into().expect("lane-sized chunk");
        let s: [f64; POINT_LANES] = sc.try_into().expect("lane-sized chunk");
        v.extend_from_slice(&inner_lanes(h, s));
    }
    // Combine in the order the points were pushed.
    let mut k = 0;
    // int_0^|x| (times the sign of x) from the next six values.
    let side = |k: &mut usize, x: f64| -> f64 {
        let l = x.abs();
        if l <= 0.0 {
            return 0.0;
        }
        let sum: f64 = GL6
            .iter()
            .zip(&v[*k..*k + GL6.len()])
            .map(|(&(t, w), &vi)| w * 2.0 * l * t * vi)
            .sum();
        *k += GL6.len();
        sum * x.signum()
    };
    let mut out = [0.0; STRIPS];
    for (o, (&(_, a, b), rule)) in out.iter_mut().zip(strips.iter().zip(&rules)) {
        *o = match rule {
            Rule::Empty => 0.0,
            Rule::Gauss2 => {
                let (v0, v1) = (v[k], v[k + 1]);
                k += 2;
                0.5 * (b - a) * (v0 + v1)
            }
            // inner is even in s.
            Rule::FromZero => side(&mut k, b) - side(&mut k, a),
        };
    }
    out
}

/// Solves the normal problem of the patch described by `gap` (module docs) with the combined
/// modulus `e_star` (Pa) and the rail's longitudinal radius `rail_long_radius` (m, infinite
/// for straight rails).
pub fn solve(
    gap: &GapProfile,
    e_star: f64,
    rail_long_radius: f64,
) -> Result<KpPatch, ContactError> {
    let delta = gap.checked_approach(e_star)?;
    let long_curv = |s: f64| gap.longitudinal_curvature(s, rail_long_radius);
    let a0 = long_curv(0.0);
    if !(a0.is_finite() && a0 > 0.0) {
        return Err(ContactError::BadCurvature { value: a0 });
    }
    // Equivalent lateral curvature: start from the width at half the approach.
    let (lo, hi) = gap.extent(0.5 * delta);
    let mut b = 0.5 * delta / (0.25 * (hi - lo) * (hi - lo)).max(1e-300);
    let mut eps = eps_of(a0 / b);
    let mut ext = (lo, hi);
    for _ in 0..6 {
        ext = gap.extent(eps.1 * delta);
        let half = 0.5 * (ext.1 - ext.0);
        if half.is_nan() || half <= 0.0 {
            return Err(ContactError::BadPatch {
                reason: "the overlap has no lateral extent",
                value: half,
            });
        }
        let b_new = eps.1 * delta / (half * half);
        let eps_new = eps_of(a0 / b_new);
        // eps varies slowly with B (about 0.1 per decade of A/B): 1e-3 of B is ample.
        let done = (b_new - b).abs() <= 1e-3 * b;
        (b, eps) = (b_new, eps_new);
        if done {
            break;
        }
    }
    let cut = eps.1 * delta;
    let ratio = eps.0 / eps.1;
    // Cosine-spaced strip edges: dense at the sides, where the half-length falls to zero.
    let (lo, hi) = ext;
    let (c, r) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let cosines = strip_cosines();
    let edge = |j: usize| c - r * cosines[2 * j];
    let mut strips = [Strip::default(); STRIPS];
    let mut spans = [(0.0, 0.0, 0.0); STRIPS];
    let (mut load, mut area, mut h_max) = (0.0, 0.0, 0.0f64);
    for (j, (st, span)) in strips.iter_mut().zip(&mut spans).enumerate() {
        let (ea, eb) = (edge(j), edge(j + 1));
        let s = c - r * cosines[2 * j + 1];
        let (sep, curv) = gap.separation_and_curvature(s, rail_long_radius);
        let depth = (cut - sep).max(0.0);
        let h = (ratio * depth / curv).sqrt();
        *st = Strip {
            s,
            width: eb - ea,
            half_length: h,
        };
        *span = (h, ea, eb);
        load += 0.5 * PI * h * h * st.width;
        area += 2.0 * h * st.width;
        h_max = h_max.max(h);
    }
    let j_int: f64 = strip_integrals(&spans).iter().fold(0.0, |acc, v| acc + v);
    if !(j_int.is_finite() && j_int > 0.0 && area > 0.0) {
        return Err(ContactError::BadPatch {
            reason: "the virtual interpenetration region is empty",
            value: j_int,
        });
    }
    let scale = PI * e_star * delta / j_int;
    Ok(KpPatch {
        load: scale * load,
        approach: delta,
        p_max: scale * h_max,
        area,
        extent: ext,
        pressure_scale: scale,
        virtual_penetration: cut,
        eps,
        strips,
    })
}

#[cfg(test)]
#[path = "kp_tests.rs"]
mod tests;
