//! The undeformed separation of wheel and rail around one contact candidate, in the contact
//! plane: the input of the non-Hertzian models ([`super::kp`], [`super::virail`]).
//!
//! The search ([`super::search`]) measures the gap vertically on the rail table's grid. Here
//! the gap is sampled on the same grid outward from the candidate's deepest point, in the
//! contact plane inclined by the candidate's contact angle `delta`: the lateral coordinate is
//! `s = (y - y_c) / cos(delta)` and the normal separation `f = (g - g_min) cos(delta)`, with
//! `y_c`, `g_min` the refined position and value of the minimum (first order in the slope
//! change across the patch, as the Hertz path). The normal approach is `-g_min cos(delta)`.
//!
//! Sampling stops on each side where the separation exceeds the approach (the undeformed
//! overlap ends), at a saddle (the separation falls again towards a neighbouring minimum,
//! which the search reports as a candidate of its own), or at the end of either table; the
//! side is then marked truncated. Between samples the separation is the parabola through the
//! three nearest samples, so that a patch narrower than one grid cell still has its curvature.

use super::search::{GeometricContact, NodeReader, SurfaceTable, WheelPlacement};
use super::ContactError;
use crate::num::{clamp_index, round_index};

/// Largest number of samples on each side of the deepest point (40 mm at the default grid).
pub const MAX_SIDE: usize = 200;

/// The separation around one candidate (module docs), SI.
#[derive(Debug, Clone)]
pub struct GapProfile {
    /// Lateral contact-plane position of sample 0 relative to the deepest point, m (<= 0).
    s0: f64,
    /// Sample spacing in the contact plane, m.
    ds: f64,
    /// Normal separation at the samples, m (0 at the deepest point, >= 0 nearby).
    f: Vec<f64>,
    /// Wheel rolling radius at the samples, m.
    r: Vec<f64>,
    /// Normal approach (undeformed overlap at the deepest point), m.
    pub approach: f64,
    /// Separation up to which the samples reach (unless truncated), m.
    pub reach: f64,
    /// Cosine of the contact angle.
    pub cos_angle: f64,
    /// Whether sampling stopped early on the low-`s` and high-`s` sides (saddle or table end).
    pub truncated: [bool; 2],
}

impl GapProfile {
    /// Samples the separation of `wheel` placed at `at` on `rail` around the candidate `c`
    /// (found by the search on this rail), with nominal wheel radius `r0` (m). `None` if the
    /// candidate does not penetrate or the surfaces are undefined at it.
    pub fn sample(
        wheel: &SurfaceTable,
        at: &WheelPlacement,
        rail: &SurfaceTable,
        c: &GeometricContact,
        r0: f64,
    ) -> Option<GapProfile> {
        GapProfile::sample_to(wheel, at, rail, c, r0, 0.0)
    }

    /// As [`GapProfile::sample`], sampling on each side until the separation exceeds `reach`
    /// (m) or the approach, whichever is larger: a profile that stays valid while the wheel
    /// moves down by `reach` minus the approach ([`GapProfile::set_approach`]).
    pub fn sample_to(
        wheel: &SurfaceTable,
        at: &WheelPlacement,
        rail: &SurfaceTable,
        c: &GeometricContact,
        r0: f64,
        reach: f64,
    ) -> Option<GapProfile> {
        let dy = rail.dy;
        let cos = c.contact_angle.cos();
        if !(dy > 0.0 && cos > 0.0 && c.y.is_finite()) {
            return None;
        }
        // The gap at rail node i and the wheel's height there (its rolling radius r0 - z).
        let reader = NodeReader::new(wheel, rail, at.y);
        let gap_and_wheel = |i: usize| reader.gap_and_z(rail, i, at.z, at.roll);
        let gap_at = |i: usize| gap_and_wheel(i).0;
        let u = (c.y - rail.y0) / dy;
        if !(u >= 0.0 && u < rail.z.len() as f64) {
            return None;
        }
        // The node nearest the refined minimum.
        let i_c = round_index(u, rail.z.len() - 1);
        let (g_c, zw_c) = gap_and_wheel(i_c);
        if !g_c.is_finite() {
            return None;
        }
        // The refined minimum: the parabola through the three nodes around i_c.
        let (y_min, g_min) = refine(i_c, &gap_at, rail);
        if g_min >= 0.0 {
            return None;
        }
        let approach = -g_min * cos;
        let reach = reach.max(approach);
        // Walk outward on each side.
        // A fall of the gap by more than this below its running peak is a saddle (ripples of
        // a measured profile are smaller), m.
        let saddle = (0.05 * approach / cos).max(0.5e-6);
        let (mut f, mut r) = (
            Vec::with_capacity(2 * MAX_SIDE + 1),
            Vec::with_capacity(2 * MAX_SIDE + 1),
        );
        let walk = Walk {
            reader,
            rail,
            z_shift: at.z,
            roll: at.roll,
            i_c,
            g_c,
            g_min,
            cos,
            reach,
            saddle,
            r0,
        };
        let t_lo = walk.side(-1, &mut f, &mut r);
        let first = i_c - f.len();
        f.reverse();
        r.reverse();
        f.push(normal_separation(g_c, g_min, cos));
        r.push(r0 - zw_c);
        let t_hi = walk.side(1, &mut f, &mut r);
        let ds = dy / cos;
        let y_first = rail.y0 + first as f64 * dy;
        Some(GapProfile {
            s0: (y_first - y_min) / cos,
            ds,
            f,
            r,
            approach,
            reach,
            cos_angle: cos,
            truncated: [t_lo, t_hi],
        })
    }

    /// Moves the wheel along the normal: the same separation with the approach `approach`
    /// (m). Returns `false`, and changes nothing, if the samples do not reach that deep
    /// ([`GapProfile::sample_to`]).
    pub fn set_approach(&mut self, approach: f64) -> bool {
        let ok = approach <= self.reach;
        if ok {
            self.approach = approach;
        }
        ok
    }

    /// A profile from given samples (for tests and synthetic geometry): separation `f` (m) at
    /// `s = s0 + k ds` (m) relative to the deepest point, rolling radius `r` (m) per sample.
    pub fn from_samples(s0: f64, ds: f64, f: Vec<f64>, r: Vec<f64>, approach: f64) -> GapProfile {
        GapProfile {
            s0,
            ds,
            f,
            r,
            approach,
            reach: f64::INFINITY,
            cos_angle: 1.0,
            truncated: [false; 2],
        }
    }

    /// The approach (m) after checking it and the combined modulus `e_star` (Pa) for a
    /// normal solution: both finite and positive.
    pub fn checked_approach(&self, e_star: f64) -> Result<f64, ContactError> {
        let delta = self.approach;
        if !(delta.is_finite() && delta > 0.0) {
            return Err(ContactError::BadApproach { value: delta });
        }
        if !(e_star.is_finite() && e_star > 0.0) {
            return Err(ContactError::BadMaterial {
                e: e_star,
                nu: f64::NAN,
            });
        }
        Ok(delta)
    }

    /// Relative curvature along the rolling direction at `s` (m), 1/m: the wheel's
    /// `cos(angle) / (2 r(s))` in the inclined normal plane plus the rail's
    /// `1 / (2 rail_long_radius)` (`rail_long_radius` m, infinite for straight rails).
    pub fn longitudinal_curvature(&self, s: f64, rail_long_radius: f64) -> f64 {
        self.curvature_at_radius(self.radius(s), rail_long_radius)
    }

    /// [`GapProfile::longitudinal_curvature`] where the wheel's rolling radius is `radius`
    /// (m), 1/m.
    #[inline]
    fn curvature_at_radius(&self, radius: f64, rail_long_radius: f64) -> f64 {
        0.5 * self.cos_angle / radius + 0.5 / rail_long_radius
    }

    /// Lateral range of the samples, m.
    pub fn s_range(&self) -> (f64, f64) {
        (
            self.s0,
            self.s0 + (self.f.len().saturating_sub(1)) as f64 * self.ds,
        )
    }

    /// Index of the sample interval containing `s`, clamped, and the local parameter.
    fn locate(&self, s: f64) -> (usize, f64) {
        let u = ((s - self.s0) / self.ds).clamp(0.0, (self.f.len() - 1) as f64);
        // Nearest sample: u >= 0, so truncating u + 1/2 rounds (without a libm call).
        let k = clamp_index(u + 0.5, usize::MAX).clamp(1, self.f.len().saturating_sub(2).max(1));
        (k, u - k as f64)
    }

    /// Separation at `s` (m): the parabola through the three nearest samples, m.
    pub fn separation(&self, s: f64) -> f64 {
        quad(&self.f, self.locate(s))
    }

    /// [`GapProfile::separation`] and [`GapProfile::longitudinal_curvature`] at one `s` (m),
    /// the sample interval located once: (m, 1/m).
    pub fn separation_and_curvature(&self, s: f64, rail_long_radius: f64) -> (f64, f64) {
        let at = self.locate(s);
        (
            quad(&self.f, at),
            self.curvature_at_radius(quad(&self.r, at), rail_long_radius),
        )
    }

    /// Wheel rolling radius at `s`, m.
    pub fn radius(&self, s: f64) -> f64 {
        quad(&self.r, self.locate(s))
    }

    /// The lateral extent `(lo, hi)` (m) of the connected region around the deepest point
    /// where the separation is below `level` (m, > 0), with the crossings located on the
    /// interpolating parabola; a truncated side ends at its last sample.
    pub fn extent(&self, level: f64) -> (f64, f64) {
        (self.edge(level, -1), self.edge(level, 1))
    }

    /// The edge of [`GapProfile::extent`] on the side `dir` (-1 or 1), m.
    fn edge(&self, level: f64, dir: i8) -> f64 {
        let n = self.f.len();
        let s_of = |k: usize| self.s0 + k as f64 * self.ds;
        // The first sample strictly on this side of the deepest point.
        let u0 = -self.s0 / self.ds;
        let mut k = if dir > 0 {
            clamp_index(u0.floor() + 1.0, n)
        } else {
            match u0.ceil() - 1.0 {
                u if u < 0.0 => return self.s0,
                u => clamp_index(u, n),
            }
        };
        let mut inside = 0.0;
        loop {
            if k >= n {
                return self.s_range().1;
            }
            let sk = s_of(k);
            if self.f[k] >= level {
                return self.crossing(inside, sk, level);
            }
            inside = sk;
            if dir > 0 {
                k += 1;
            } else if k == 0 {
                return self.s0;
            } else {
                k -= 1;
            }
        }
    }

    /// Where the interpolated separation crosses `level` between `inside` (below it) and
    /// `outside` (at or above it), m: the first root, from `inside`, of the piecewise
    /// parabola ([`GapProfile::separation`]; its pieces change at the midpoints between
    /// samples), solved in closed form piece by piece.
    fn crossing(&self, inside: f64, outside: f64, level: f64) -> f64 {
        if self.separation(inside) >= level {
            return inside;
        }
        let n = self.f.len();
        if n < 3 {
            return self.bisect(inside, outside, level);
        }
        let u_of = |s: f64| ((s - self.s0) / self.ds).clamp(0.0, (n - 1) as f64);
        let (mut u, u_end) = (u_of(inside), u_of(outside));
        let dir = if u_end >= u { 1.0 } else { -1.0 };
        loop {
            // The piece from u towards u_end: the parabola centred on sample k, up to the
            // next midpoint between samples (the interpolant may jump there).
            let kf = if dir > 0.0 {
                (u + 0.5).floor()
            } else {
                (u - 0.5).ceil()
            };
            let k = clamp_index(kf, n).clamp(1, n - 2);
            let last = if (k == 1 && dir < 0.0) || (k + 2 == n && dir > 0.0) {
                u_end
            } else if dir > 0.0 {
                (k as f64 + 0.5).min(u_end)
            } else {
                (k as f64 - 0.5).max(u_end)
            };
            let (a, b, c) = (self.f[k - 1], self.f[k], self.f[k + 1]);
            let (qa, qb, qc) = (0.5 * (a - 2.0 * b + c), 0.5 * (c - a), b - level);
            let q = |t: f64| (qa * t + qb) * t + qc;
            let (t0, t1) = (u - k as f64, last - k as f64);
            if q(t0) >= 0.0 {
                return self.s0 + u * self.ds;
            }
            if q(t1) >= 0.0 || last == u_end {
                return self.s0 + (k as f64 + quadratic_root(qa, qb, qc, t0, t1)) * self.ds;
            }
            u = last;
        }
    }

    /// Bisection of [`GapProfile::crossing`] for profiles of fewer than three samples (the
    /// interpolant is linear): 40 halvings, m.
    fn bisect(&self, inside: f64, outside: f64, level: f64) -> f64 {
        let (mut a, mut b) = (inside, outside);
        for _ in 0..40 {
            let m = 0.5 * (a + b);
            if self.separation(m) < level {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    }
}

/// The root of `a t^2 + b t + c` between `t0` (negative there) and `t1` (not negative there;
/// either order), clamped into that interval: the one root a sign change on an interval
/// brackets, by the cancellation-free form of the quadratic formula.
fn quadratic_root(a: f64, b: f64, c: f64, t0: f64, t1: f64) -> f64 {
    let (lo, hi) = (t0.min(t1), t0.max(t1));
    let q = |t: f64| (a * t + b) * t + c;
    let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
    let w = -0.5 * (b + disc.copysign(b));
    let mut roots = [f64::NAN; 2];
    if w != 0.0 {
        roots = [c / w, if a != 0.0 { w / a } else { f64::NAN }];
    } else if a != 0.0 {
        roots = [-b / (2.0 * a), f64::NAN];
    }
    // The root inside the interval (with a little slack for rounding), else the secant.
    let slack = 1e-9 * (hi - lo).max(1e-12);
    match roots
        .into_iter()
        .filter(|r| *r >= lo - slack && *r <= hi + slack)
        .min_by(|x, y| (x - t0).abs().total_cmp(&(y - t0).abs()))
    {
        Some(r) => r.clamp(lo, hi),
        None => {
            let (f0, f1) = (q(t0), q(t1));
            if f1 > f0 {
                t0 + (t1 - t0) * (-f0 / (f1 - f0))
            } else {
                0.5 * (t0 + t1)
            }
        }
    }
}

/// The outward walk of [`GapProfile::sample_to`] from the node `i_c` nearest the deepest
/// point (gap `g_c`, refined minimum `g_min`, m), with the wheel raised by `z_shift` (m) and
/// rolled by `roll` (rad); `cos` the cosine of the contact angle, `reach` and `saddle` (m)
/// where a side ends, `r0` the nominal wheel radius (m).
#[derive(Clone, Copy)]
struct Walk<'a> {
    reader: NodeReader<'a>,
    rail: &'a SurfaceTable,
    z_shift: f64,
    roll: f64,
    i_c: usize,
    g_c: f64,
    g_min: f64,
    cos: f64,
    reach: f64,
    saddle: f64,
    r0: f64,
}

impl Walk<'_> {
    /// Walks the side `step` (-1 or 1), appending its nodes' separation to `f` and rolling
    /// radius to `r` (m); whether it stopped early (saddle, undefined gap, table end or
    /// [`MAX_SIDE`] samples). The nodes go to arrays on the stack first: the loop has no
    /// call that could grow a `Vec`, and keeps its scalars in registers.
    fn side(&self, step: isize, f: &mut Vec<f64>, r: &mut Vec<f64>) -> bool {
        let Walk {
            reader,
            rail,
            z_shift,
            roll,
            i_c,
            g_c,
            g_min,
            cos,
            reach,
            saddle,
            r0,
        } = *self;
        let (mut fs, mut rs) = ([0.0; MAX_SIDE], [0.0; MAX_SIDE]);
        let mut n = 0;
        let (mut peak, mut at_peak) = (g_c, 0);
        let mut i = i_c;
        let early = loop {
            i = match i.checked_add_signed(step) {
                Some(j) if j < rail.z.len() && n < MAX_SIDE => j,
                _ => break true,
            };
            let (g, zw) = reader.gap_and_z(rail, i, z_shift, roll);
            if !g.is_finite() {
                break true;
            }
            if g < peak - saddle {
                // A saddle inside the overlap: the next minimum is another candidate.
                n = at_peak;
                break true;
            }
            fs[n] = normal_separation(g, g_min, cos);
            rs[n] = r0 - zw;
            n += 1;
            if g >= peak {
                (peak, at_peak) = (g, n);
            }
            if (g - g_min) * cos > reach {
                break false;
            }
        };
        f.extend_from_slice(&fs[..n]);
        r.extend_from_slice(&rs[..n]);
        early
    }
}

/// The normal separation (m) of a node of gap `g` (m) from the minimum `g_min` (m) in the
/// contact plane of cosine `cos`.
#[inline(always)]
fn normal_separation(g: f64, g_min: f64, cos: f64) -> f64 {
    ((g - g_min) * cos).max(0.0)
}

/// The parabola through samples `k - 1, k, k + 1` at offset `t` (in samples) from `k`.
#[inline]
fn quad(v: &[f64], (k, t): (usize, f64)) -> f64 {
    match v.len() {
        0 => f64::NAN,
        1 => v[0],
        2 => v[0] + (v[1] - v[0]) * (t + k as f64).clamp(0.0, 1.0),
        _ => {
            let (a, b, c) = (v[k - 1], v[k], v[k + 1]);
            b + 0.5 * t * (c - a) + 0.5 * t * t * (a - 2.0 * b + c)
        }
    }
}

/// The minimum of the parabola through the gap at nodes `i - 1, i, i + 1`: `(y, g)`, m.
fn refine(i: usize, gap_at: &impl Fn(usize) -> f64, rail: &SurfaceTable) -> (f64, f64) {
    let y_i = rail.y0 + i as f64 * rail.dy;
    let g0 = gap_at(i);
    if i == 0 || i + 1 >= rail.z.len() {
        return (y_i, g0);
    }
    let (gm, gp) = (gap_at(i - 1), gap_at(i + 1));
    let den = gm - 2.0 * g0 + gp;
    if gm.is_finite() && gp.is_finite() && den > 0.0 {
        let off = (0.5 * (gm - gp) / den).clamp(-1.0, 1.0);
        (
            y_i + off * rail.dy,
            g0 - 0.125 * (gm - gp) * (gm - gp) / den,
        )
    } else {
        (y_i, g0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parabola(b: f64, n: usize, ds: f64, delta: f64) -> GapProfile {
        let s0 = -(n as f64) * ds;
        let f = (0..=2 * n)
            .map(|k| b * (s0 + k as f64 * ds).powi(2))
            .collect();
        GapProfile::from_samples(s0, ds, f, vec![0.46; 2 * n + 1], delta)
    }

    #[test]
    fn a_parabola_is_reproduced_between_samples() {
        // f = B s^2 is exactly a parabola through any three samples: interpolation and the
        // extent at a level L (half-width sqrt(L/B)) are exact to round-off.
        let p = parabola(50.0, 40, 0.2e-3, 1e-4);
        for s in [-3.13e-3, -1e-4, 0.0, 0.07e-3, 2.9e-3] {
            assert!((p.separation(s) - 50.0 * s * s).abs() < 1e-15, "{s}");
        }
        let (lo, hi) = p.extent(5e-5);
        let w = (5e-5f64 / 50.0).sqrt();
        assert!((hi - w).abs() < 1e-9 && (lo + w).abs() < 1e-9, "{lo} {hi}");
        // A patch narrower than one sample cell.
        let (lo, hi) = p.extent(1e-7);
        let w = (1e-7f64 / 50.0).sqrt();
        assert!(w < 0.2e-3 && (hi - w).abs() < 1e-9 && (lo + w).abs() < 1e-9);
    }
}
