//! FASTSIM: Kalker's simplified theory of rolling contact on an elliptic patch (Kalker, *A fast
//! algorithm for the simplified theory of rolling contact*, Vehicle System Dynamics 11, 1982).
//!
//! The simplified theory replaces the elastic half-space by independent springs: the surface
//! displacement is `u = L p` with one flexibility per creepage, `L1 = 8a/(3 C11 G)`,
//! `L2 = 8a/(3 C22 G)`, `L3 = pi a sqrt(a/b) / (4 C23 G)` (docs/reference/kalker_hertz.txt section 2),
//! chosen so that the linear limit reproduces Kalker's linear theory for `Fx`, `Fy`.
//!
//! The patch is cut into `ny` lateral strips of equal width; each strip `|y| < b`, of half-length
//! `a_j = a sqrt(1 - y_j^2/b^2)`, is cut into `nx` equal elements. Material enters at the leading
//! edge `x = +a_j` with zero traction and moves towards `-a_j`; in adhesion
//! `dpx/dx = xi/L1 - phi y/L3` and `dpy/dx = eta/L2 + phi x/L3` (Kalker's sign convention, traction
//! on the wheel). Tractions are evaluated at element midpoints and integrated exactly in `x`
//! between them; where the trial traction exceeds the traction bound `g(x, y)` it is scaled back
//! onto the bound in its own direction (slip). Traction bounds ([`TractionBound`]):
//!
//! - `Parabolic` (Kalker's original FASTSIM): `g = mu 2N/(pi a b) (1 - x^2/a^2 - y^2/b^2)`,
//!   the pressure of the simplified theory;
//! - `Elliptic`: `g = mu p` with the Hertz pressure `p = 3N/(2 pi a b) sqrt(1 - x^2/a^2 - y^2/b^2)`.
//!
//! Both integrate to `mu N`. The solver stores no field: it needs no allocation and its cost is
//! about `nx ny` multiply-adds plus one square root per slipping (or, `Elliptic`, every) element.

use super::creep::Creepage;
use super::kalker::{kalker_coefficients, KalkerCoefficients};
use super::material::MaterialPair;
use super::ContactError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest number of elements per direction accepted by [`FastsimOptions::new`].
pub const MAX_GRID: usize = 1000;

/// Traction bound of FASTSIM (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TractionBound {
    /// Kalker's original parabolic bound.
    #[default]
    Parabolic,
    /// Friction times the Hertz (ellipsoidal) pressure.
    Elliptic,
}

/// Discretisation and variant of FASTSIM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct FastsimOptions {
    /// Elements per strip, along the rolling direction `x`.
    pub nx: usize,
    /// Number of strips, across `y`.
    pub ny: usize,
    /// Traction bound.
    pub bound: TractionBound,
}

impl Default for FastsimOptions {
    /// 20 strips of 20 elements, parabolic bound.
    fn default() -> Self {
        FastsimOptions {
            nx: 20,
            ny: 20,
            bound: TractionBound::Parabolic,
        }
    }
}

impl FastsimOptions {
    /// Options with `nx` elements per strip and `ny` strips, each in `1..=MAX_GRID`.
    pub fn new(nx: usize, ny: usize, bound: TractionBound) -> Result<Self, ContactError> {
        let o = FastsimOptions { nx, ny, bound };
        o.check()?;
        Ok(o)
    }

    pub(crate) fn check(&self) -> Result<(), ContactError> {
        if (1..=MAX_GRID).contains(&self.nx) && (1..=MAX_GRID).contains(&self.ny) {
            Ok(())
        } else {
            Err(ContactError::BadGrid {
                nx: self.nx,
                ny: self.ny,
            })
        }
    }
}

/// FASTSIM flexibilities, m/Pa.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Flexibilities {
    /// Longitudinal flexibility `L1`, m/Pa.
    pub l1: f64,
    /// Lateral flexibility `L2`, m/Pa.
    pub l2: f64,
    /// Spin flexibility `L3`, m/Pa.
    pub l3: f64,
}

impl Flexibilities {
    /// From the semi-axes `a` (rolling direction) and `b` (m), the combined shear modulus
    /// `g_mod` (Pa) and Kalker's coefficients: `L1 = 8a/(3 C11 G)`, `L2 = 8a/(3 C22 G)`,
    /// `L3 = pi a sqrt(a/b)/(4 C23 G)`.
    pub fn from_kalker(
        a: f64,
        b: f64,
        g_mod: f64,
        c: &KalkerCoefficients,
    ) -> Result<Flexibilities, ContactError> {
        check_axes(a, b)?;
        if !(g_mod.is_finite() && g_mod > 0.0) {
            return Err(ContactError::BadMaterial {
                e: g_mod,
                nu: f64::NAN,
            });
        }
        let f = Flexibilities {
            l1: 8.0 * a / (3.0 * c.c11 * g_mod),
            l2: 8.0 * a / (3.0 * c.c22 * g_mod),
            l3: PI * a * (a / b).sqrt() / (4.0 * c.c23 * g_mod),
        };
        f.check()?;
        Ok(f)
    }

    /// From the semi-axes (m) and the material pair: Kalker's coefficients at `a/b` and the
    /// pair's Poisson's ratio (which must lie in [0, 0.5]).
    pub fn new(a: f64, b: f64, material: &MaterialPair) -> Result<Flexibilities, ContactError> {
        check_axes(a, b)?;
        let c = kalker_coefficients(a / b, material.poisson_ratio())?;
        Flexibilities::from_kalker(a, b, material.shear_modulus(), &c)
    }

    fn check(&self) -> Result<(), ContactError> {
        if [self.l1, self.l2, self.l3]
            .iter()
            .all(|l| l.is_finite() && *l > 0.0)
        {
            Ok(())
        } else {
            Err(ContactError::BadFlexibility {
                l1: self.l1,
                l2: self.l2,
                l3: self.l3,
            })
        }
    }
}

/// Creep forces on the wheel (Kalker's sign convention) and the state of the patch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CreepForces {
    /// Longitudinal force, N.
    pub fx: f64,
    /// Lateral force, N.
    pub fy: f64,
    /// Spin moment about the contact normal, `sum (x py - y px) dA`, N m.
    pub mz: f64,
    /// Fraction of the (discretised) patch area in adhesion, in [0, 1].
    pub adhesion_fraction: f64,
    /// Fraction of the patch area in slip, `1 - adhesion_fraction`.
    pub slip_fraction: f64,
}

impl CreepForces {
    /// No force on an unloaded (point) patch: zero forces, the whole patch in slip.
    pub fn none() -> CreepForces {
        CreepForces {
            fx: 0.0,
            fy: 0.0,
            mz: 0.0,
            adhesion_fraction: 0.0,
            slip_fraction: 1.0,
        }
    }
}

fn check_axes(a: f64, b: f64) -> Result<(), ContactError> {
    if a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0 {
        Ok(())
    } else {
        Err(ContactError::BadSemiAxis { a, b })
    }
}

/// FASTSIM on the ellipse with semi-axes `a` (rolling direction) and `b` (m), normal load
/// `normal_load` (N, >= 0), friction coefficient `mu` (>= 0), flexibilities `flex` (m/Pa) and
/// creepages `creep` (xi, eta dimensionless; phi 1/m).
pub fn fastsim(
    a: f64,
    b: f64,
    normal_load: f64,
    mu: f64,
    flex: &Flexibilities,
    creep: &Creepage,
    opts: &FastsimOptions,
) -> Result<CreepForces, ContactError> {
    check_axes(a, b)?;
    if !(normal_load.is_finite() && normal_load >= 0.0) {
        return Err(ContactError::BadLoad { value: normal_load });
    }
    if !(mu.is_finite() && mu >= 0.0) {
        return Err(ContactError::BadFriction { mu });
    }
    creep.check()?;
    flex.check()?;
    opts.check()?;
    let inv = [1.0 / flex.l1, 1.0 / flex.l2, 1.0 / flex.l3];
    let elliptic = opts.bound == TractionBound::Elliptic;
    let gmax = if elliptic {
        mu * 3.0 * normal_load / (2.0 * PI * a * b)
    } else {
        mu * 2.0 * normal_load / (PI * a * b)
    };
    let dy = 2.0 * b / opts.ny as f64;
    // The bound in terms of a strip's half-length: 1 - x^2/a^2 - y^2/b^2 = (aj^2 - x^2)/a^2.
    let bound = StripBound {
        elliptic,
        amp: if elliptic { gmax / a } else { gmax / (a * a) },
    };
    // Strips j and ny-1-j (at -y and +y) share half-length, element size and bound; they are
    // summed in that order (for odd ny the middle strip once).
    let strips = (0..opts.ny.div_ceil(2)).flat_map(|j| {
        let y = -b + (j as f64 + 0.5) * dy;
        let aj = a * (1.0 - (y / b) * (y / b)).sqrt();
        let lanes = if 2 * j + 1 == opts.ny { 1 } else { 2 };
        [(y, aj, dy), (-y, aj, dy)].into_iter().take(lanes)
    });
    let total = march_all(strips, bound_shape(opts.nx, elliptic), creep, inv, bound);
    let StripSums {
        fx,
        fy,
        mz,
        adhesion,
        area,
    } = total;
    if !(fx.is_finite() && fy.is_finite() && mz.is_finite()) {
        // Only for absurd creepages (|xi| of order 1e290 and more): tractions overflow.
        return Err(ContactError::NonFiniteCreepage {
            xi: creep.xi,
            eta: creep.eta,
            phi: creep.phi,
        });
    }
    let adhesion_fraction = (adhesion / area).clamp(0.0, 1.0);
    Ok(CreepForces {
        fx,
        fy,
        mz,
        adhesion_fraction,
        slip_fraction: 1.0 - adhesion_fraction,
    })
}

/// Force, moment and area sums of marched strips, SI (N, N m, m^2).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StripSums {
    /// Longitudinal force, N.
    pub fx: f64,
    /// Lateral force, N.
    pub fy: f64,
    /// Spin moment about the reference point, N m.
    pub mz: f64,
    /// Area in adhesion, m^2.
    pub adhesion: f64,
    /// Area marched, m^2.
    pub area: f64,
}

impl StripSums {
    pub(crate) fn add(&mut self, s: &StripSums) {
        self.fx += s.fx;
        self.fy += s.fy;
        self.mz += s.mz;
        self.adhesion += s.adhesion;
        self.area += s.area;
    }
}

/// The traction bound along a strip of half-length `h`: `amp sqrt(h^2 - x^2)` (`elliptic`) or
/// `amp (h^2 - x^2)` (parabolic), Pa.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StripBound {
    /// Elliptic (square-root) shape, else parabolic.
    pub elliptic: bool,
    /// Amplitude: Pa/m (elliptic) or Pa/m^2 (parabolic).
    pub amp: f64,
}

/// The normalised bound at the `nx` element midpoints of a strip, `t_i = 1 - (2i + 1)/nx`:
/// `sqrt(1 - t_i^2)` (elliptic) or `1 - t_i^2`, computed once per grid size and shape (a
/// lock-free table: the first call for a size fills it).
pub(crate) fn bound_shape(nx: usize, elliptic: bool) -> &'static [f64] {
    use std::sync::OnceLock;
    static SHAPES: [[OnceLock<Box<[f64]>>; 2]; MAX_GRID + 1] =
        [const { [const { OnceLock::new() }, const { OnceLock::new() }] }; MAX_GRID + 1];
    let make = || -> Box<[f64]> {
        (0..nx)
            .map(|i| {
                let t = 1.0 - (2 * i + 1) as f64 / nx as f64;
                let q = (1.0 - t * t).max(0.0);
                if elliptic {
                    q.sqrt()
                } else {
                    q
                }
            })
            .collect()
    };
    match SHAPES.get(nx) {
        Some(cells) => cells[elliptic as usize].get_or_init(make),
        // Beyond the accepted grid (never from checked options): computed, not kept.
        None => Box::leak(make()),
    }
}

/// Strips marched together by [`march_all`]: independent dependency chains (the slip branch
/// has a square root and a division on each chain's critical path). Eight lanes were
/// measured slower (2026-12-24: 26 % more samples in `march`; the lanes' state no longer
/// fits the registers).
const LANES: usize = 4;

/// FASTSIM on every strip `(y, h, w)` of `strips` (lateral position from the point where the
/// creepages hold, half-length, width; m), [`LANES`] at a time; the sums are added in the
/// order of `strips`. Arguments as [`march`].
pub(crate) fn march_all(
    strips: impl IntoIterator<Item = (f64, f64, f64)>,
    shape: &[f64],
    creep: &Creepage,
    inv: [f64; 3],
    bound: StripBound,
) -> StripSums {
    let mut total = StripSums::default();
    let mut it = strips.into_iter().peekable();
    while it.peek().is_some() {
        let (mut ys, mut hs, mut ws) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        let mut used = 0;
        for (k, (y, h, w)) in it.by_ref().take(LANES).enumerate() {
            (ys[k], hs[k], ws[k]) = (y, h, w);
            used = k + 1;
        }
        let sums = march(ys, hs, ws, shape, creep, inv, bound);
        for s in &sums[..used] {
            total.add(s);
        }
    }
    total
}

/// FASTSIM along `L` independent strips (marched together: independent dependency chains)
/// of half-lengths `hs` and widths `ws` (m) at lateral positions `ys` (m, from the point
/// where the creepages hold), with `nx = shape.len()` elements each ([`bound_shape`]) and
/// the bound amplitude of `bound`; `inv` holds `1/L1, 1/L2, 1/L3` (Pa/m). Material enters at
/// `x = +h` with zero traction (module docs). Returns the sums per strip.
pub(crate) fn march<const L: usize>(
    ys: [f64; L],
    hs: [f64; L],
    ws: [f64; L],
    shape: &[f64],
    creep: &Creepage,
    inv: [f64; 3],
    bound: StripBound,
) -> [StripSums; L] {
    let nx = shape.len();
    let Creepage { xi, eta, phi } = *creep;
    let [inv_l1, inv_l2, inv_l3] = inv;
    let dx = hs.map(|h| 2.0 * h / nx as f64);
    let dpx: [f64; L] = std::array::from_fn(|l| (xi * inv_l1 - phi * ys[l] * inv_l3) * dx[l]);
    // The bound at the element midpoints x_i = h (1 - (2i + 1)/nx): `amp h shape_i` with
    // `shape_i = sqrt(1 - t_i^2)` (elliptic) or `amp h^2 (1 - t_i^2)` (parabolic).
    let amp_h = hs.map(|h| {
        if bound.elliptic {
            bound.amp * h
        } else {
            bound.amp * h * h
        }
    });
    // A traction never exceeds the bound after an element, so the trial traction stays below
    // the largest bound plus one increment: if that is far from overflow, |p|^2 cannot
    // overflow and the plain square root serves (else hypot, for absurd creepages).
    let step = (0..L).fold(0.0f64, |m, l| {
        let dpy = (eta.abs() * inv_l2 + phi.abs() * hs[l] * inv_l3) * dx[l];
        m.max(amp_h[l].abs() + dpx[l].abs() + dpy)
    });
    if step < 1e150 {
        march_lanes::<L, false>([ys, hs, ws], shape, creep, inv, [dx, dpx, amp_h])
    } else {
        march_lanes::<L, true>([ys, hs, ws], shape, creep, inv, [dx, dpx, amp_h])
    }
}

/// The element loop of [`march`] on the strips `[ys, hs, ws]` with the element length, the
/// longitudinal traction increment and the bound amplitude per strip `[dx, dpx, amp_h]`;
/// `HUGE`: tractions may overflow when squared (the magnitude by hypot).
#[inline(always)]
fn march_lanes<const L: usize, const HUGE: bool>(
    [ys, hs, ws]: [[f64; L]; 3],
    shape: &[f64],
    creep: &Creepage,
    inv: [f64; 3],
    [dx, dpx, amp_h]: [[f64; L]; 3],
) -> [StripSums; L] {
    let nx = shape.len();
    let Creepage { eta, phi, .. } = *creep;
    let [_, inv_l2, inv_l3] = inv;
    // First midpoint, half an element behind the leading edge.
    let mut x: [f64; L] = std::array::from_fn(|l| hs[l] - 0.5 * dx[l]);
    let mut px = dpx.map(|d| -0.5 * d);
    let mut py: [f64; L] = std::array::from_fn(|l| {
        -(eta * inv_l2 + phi * (hs[l] - 0.25 * dx[l]) * inv_l3) * (0.5 * dx[l])
    });
    let (mut sx, mut sy, mut sxy) = ([0.0; L], [0.0; L], [0.0; L]);
    let mut n_adh = [0u32; L];
    for (i, &sh) in shape.iter().enumerate() {
        if i > 0 {
            for l in 0..L {
                px[l] -= dpx[l];
                py[l] -= (eta * inv_l2 + phi * (x[l] + 0.5 * dx[l]) * inv_l3) * dx[l];
            }
        }
        let mut p2 = [0.0; L];
        let mut g = [0.0; L];
        let mut slip = [false; L];
        for l in 0..L {
            g[l] = amp_h[l] * sh;
            p2[l] = px[l] * px[l] + py[l] * py[l];
            slip[l] = p2[l] > g[l] * g[l];
        }
        if slip.iter().any(|&s| s) {
            for l in 0..L {
                let m = if HUGE && !p2[l].is_finite() {
                    px[l].hypot(py[l])
                } else {
                    p2[l].sqrt()
                };
                // In adhesion the traction stays (times 1, exactly).
                let s = if slip[l] { g[l] / m } else { 1.0 };
                px[l] *= s;
                py[l] *= s;
            }
        }
        for l in 0..L {
            n_adh[l] += u32::from(!slip[l]);
            sx[l] += px[l];
            sy[l] += py[l];
            sxy[l] += x[l] * py[l];
            x[l] -= dx[l];
        }
    }
    std::array::from_fn(|l| {
        let da = dx[l] * ws[l];
        StripSums {
            fx: sx[l] * da,
            fy: sy[l] * da,
            mz: (sxy[l] - ys[l] * sx[l]) * da,
            adhesion: n_adh[l] as f64 * da,
            area: nx as f64 * da,
        }
    })
}

#[cfg(test)]
#[path = "fastsim_tests.rs"]
mod tests;
