//! Multi-point contact search between a wheel and a set of rail bodies.
//!
//! Both running surfaces are tabulated once on a uniform lateral grid ([`SurfaceTable`]); the
//! wheel table is placed at the wheelset pose (lateral position, height, roll) and the gap
//! `g(y) = z_wheel(y) - z_rail(y)` is evaluated on the rail table's grid. Every local minimum of
//! the gap below a threshold is a candidate patch; its position is refined to sub-grid
//! accuracy and its relative lateral curvature comes from a least-squares parabola fitted to
//! the gap over a window around the minimum.
//!
//! Why a fitted parabola: profile curvature jumps at every arc joint of a rail head and every
//! section joint of a wheel, and measured profiles are noisy. The point curvature of either
//! surface would make the Hertz semi-axes jump as the contact point crosses a joint. The
//! parabola fitted to the *gap* over a window of [`CURVATURE_WINDOW`] (default 2 mm either
//! side) is the curvature of the surfaces as the contact patch "sees" them, and varies
//! continuously with the contact position (tested in this module).

use crate::num::{ceil_index, clamp_i64, clamp_index, floor_index};
use crate::profile::{Profile, ProfileKind};

/// Default grid step of surface tables, m.
pub const DEFAULT_GRID: f64 = 0.2e-3;
/// The most samples of a surface table (200 m at the default step; a wheel or rail is some
/// 150 mm wide).
pub const MAX_TABLE: usize = crate::num::MAX_GRID;
/// Half-width of the window of the curvature fit, m.
pub const CURVATURE_WINDOW: f64 = 2.0e-3;

/// A running surface tabulated on a uniform lateral grid: heights `z[i]` at
/// `y = y0 + i * dy` (m), with the surface slope; positions without surface hold NaN.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceTable {
    /// Lateral position of the first sample, m.
    pub y0: f64,
    /// Grid step, m.
    pub dy: f64,
    /// Surface heights, m (NaN where the profile has no surface).
    pub z: Vec<f64>,
}

impl SurfaceTable {
    /// Tabulates the running surface of `p` (the upper envelope of a rail, the lower one of
    /// a wheel) at step `dy` (m) over its lateral extent.
    pub fn from_profile(p: &Profile, dy: f64) -> SurfaceTable {
        let b = p.bbox();
        let n = floor_index((b.y_max - b.y_min) / dy, MAX_TABLE - 1) + 1;
        let z = p.envelope_on_grid(b.y_min, dy, n);
        SurfaceTable { y0: b.y_min, dy, z }
    }

    /// Lateral position of the last sample, m.
    pub fn y_end(&self) -> f64 {
        self.y0 + (self.z.len().saturating_sub(1)) as f64 * self.dy
    }

    /// Height at `y` by linear interpolation, m; NaN outside the table or where undefined.
    #[inline]
    pub fn z_at(&self, y: f64) -> f64 {
        let u = (y - self.y0) / self.dy;
        let Some(last) = self.z.len().checked_sub(1) else {
            return f64::NAN;
        };
        // NaN, before the first or beyond the last sample (also u = 1e300: no saturating cast).
        if !(u >= 0.0 && u <= last as f64) {
            return f64::NAN;
        }
        // 0 <= u <= last: the integer part is the floor (without a libm call).
        let i = clamp_index(u, last);
        if i == last {
            return self.z[i];
        }
        let f = u - i as f64;
        self.z[i] + f * (self.z[i + 1] - self.z[i])
    }

    /// Slope dz/dy at `y` by central differences of the table (dimensionless).
    pub fn slope_at(&self, y: f64) -> f64 {
        (self.z_at(y + self.dy) - self.z_at(y - self.dy)) / (2.0 * self.dy)
    }
}

/// A wheel table read at the nodes `i` of a rail grid (`y = rail_y0 + i dy`) for the wheel at
/// lateral position `at_y`, m: what [`SurfaceTable::z_at`] gives at `y - at_y`, without its
/// division per node when the two grids share their step (the interpolation weight is then
/// the same at every node and found once: equal to `z_at`'s to round-off).
#[derive(Debug, Clone, Copy)]
pub(crate) struct NodeReader<'a> {
    table: &'a SurfaceTable,
    rail_y0: f64,
    dy: f64,
    at_y: f64,
    /// Wheel index of rail node 0 and the interpolation weight, for a shared step.
    shift: Option<(isize, f64)>,
}

/// `x` (a whole number below 1e15 in magnitude) as an `isize`.
fn clamp_isize(x: f64) -> isize {
    isize::try_from(clamp_i64(x)).unwrap_or(0)
}

impl<'a> NodeReader<'a> {
    /// The reader of `wheel` on the grid of `rail` for the wheel at `at_y` (m).
    pub(crate) fn new(wheel: &'a SurfaceTable, rail: &SurfaceTable, at_y: f64) -> Self {
        let u0 = (rail.y0 - at_y - wheel.y0) / wheel.dy;
        let shift = (wheel.dy == rail.dy && u0.is_finite() && u0.abs() < 1e15).then(|| {
            let j0 = u0.floor();
            (clamp_isize(j0), u0 - j0)
        });
        NodeReader {
            table: wheel,
            rail_y0: rail.y0,
            dy: rail.dy,
            at_y,
            shift,
        }
    }

    /// Lateral position of rail node `i` in the wheel's frame, m.
    #[inline]
    pub(crate) fn y_wheel(&self, i: usize) -> f64 {
        self.rail_y0 + i as f64 * self.dy - self.at_y
    }

    /// The gaps `z_wheel + z_shift + roll y_wheel - z_rail` (m) at the rail nodes `i0..=i1`
    /// into `out` (cleared first), for the wheel raised by `z_shift` (m) and rolled by `roll`
    /// (rad): what [`NodeReader::z`] gives node by node, in one pass over the tables.
    pub(crate) fn gaps_into(
        &self,
        rail: &SurfaceTable,
        (i0, i1): (usize, usize),
        z_shift: f64,
        roll: f64,
        out: &mut Vec<f64>,
    ) {
        let gap = |i: usize, zw: f64| zw + z_shift + roll * self.y_wheel(i) - rail.z[i];
        out.clear();
        out.extend((i0..=i1).map(|_| f64::NAN));
        // The nodes whose wheel interval lies inside the wheel table, by the shared weight.
        let (lo, hi) = match self.shift {
            Some((j0, f)) => {
                let z = &self.table.z;
                let lo = i0.max((-j0).max(0).cast_unsigned());
                let hi = (i1 + 1).min(z.len().saturating_sub(1).saturating_add_signed(-j0));
                if lo < hi {
                    // j0 + lo >= 0 by the choice of lo.
                    let w = &z[lo.saturating_add_signed(j0)..];
                    for (k, (o, w)) in out[lo - i0..hi - i0]
                        .iter_mut()
                        .zip(w.windows(2))
                        .enumerate()
                    {
                        *o = gap(lo + k, w[0] + f * (w[1] - w[0]));
                    }
                    (lo, hi)
                } else {
                    (i0, i0)
                }
            }
            None => (i0, i0),
        };
        for i in (i0..lo).chain(hi.max(lo)..=i1) {
            out[i - i0] = gap(i, self.z(i));
        }
    }

    /// The gap `z_wheel + z_shift + roll y_wheel - z_rail` (m) at rail node `i` and the
    /// wheel height there (m): one node of [`NodeReader::gaps_into`].
    #[inline(always)]
    pub(crate) fn gap_and_z(
        &self,
        rail: &SurfaceTable,
        i: usize,
        z_shift: f64,
        roll: f64,
    ) -> (f64, f64) {
        let yw = self.y_wheel(i);
        let zw = self.z(i);
        (zw + z_shift + roll * yw - rail.z[i], zw)
    }

    /// Wheel height at rail node `i`, m (NaN outside the wheel table or where undefined).
    #[inline(always)]
    pub(crate) fn z(&self, i: usize) -> f64 {
        let Some((j0, f)) = self.shift else {
            return self.z_interpolated(i);
        };
        let z = &self.table.z;
        let Some(j) = i.checked_add_signed(j0) else {
            return f64::NAN;
        };
        if j + 1 < z.len() {
            z[j] + f * (z[j + 1] - z[j])
        } else if j + 1 == z.len() && f == 0.0 {
            z[j]
        } else {
            f64::NAN
        }
    }

    /// [`NodeReader::z`] for grids of different steps (kept out of line: the shared step is
    /// the common case).
    #[inline(never)]
    fn z_interpolated(&self, i: usize) -> f64 {
        self.table.z_at(self.y_wheel(i))
    }
}

/// Where the wheel is, in the rail body's frame (m, rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPlacement {
    /// Lateral position of the wheel's tape circle (its `y = 0`), m.
    pub y: f64,
    /// Height of the wheel's tape-circle point (its `z = 0`), m.
    pub z: f64,
    /// Roll angle of the wheel about the longitudinal axis through its tape-circle point, rad,
    /// positive when the wheel rises on its field side (first order: the surface is tilted,
    /// its shape is kept). The height change of the tape circle caused by a wheelset roll
    /// about the axle centre belongs in `z`.
    pub roll: f64,
}

/// One contact candidate found by the geometric search (m, rad, 1/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeometricContact {
    /// Index of the rail body in the slice given to [`search`].
    pub body: usize,
    /// Lateral contact position on the rail, m (track frame).
    pub y: f64,
    /// Height of the contact point, m.
    pub z: f64,
    /// Position on the wheel in its own profile coordinate (S), m.
    pub s_wheel: f64,
    /// Penetration (positive = overlap), m; negative values are gaps.
    pub penetration: f64,
    /// Contact angle (rail surface inclination, positive when the rail rises towards the
    /// gauge side, i.e. flange contact has a large positive angle), rad.
    pub contact_angle: f64,
    /// Second derivative of the gap across the patch (relative lateral curvature of the two
    /// surfaces, 1/m), from the fitted parabola; see the module notes.
    pub gap_curvature: f64,
    /// Unit normal of the rail surface at the contact, `(y, z)`, pointing out of the rail
    /// into the wheel: `(-sin(angle), cos(angle))`.
    pub normal: [f64; 2],
}

/// Search settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchSettings {
    /// Candidates with a gap larger than this (m) are dropped; 0 keeps only penetrations.
    pub max_gap: f64,
    /// Half-width of the curvature fit window, m.
    pub curvature_window: f64,
}

impl Default for SearchSettings {
    fn default() -> Self {
        SearchSettings {
            max_gap: 0.0,
            curvature_window: CURVATURE_WINDOW,
        }
    }
}

/// Finds every local minimum of the wheel-rail gap on every body (appended to `out`, which is
/// cleared first). `wheel` is the wheel's surface table in its own frame; `bodies` the rail
/// tables or references to them.
pub fn search<B: std::borrow::Borrow<SurfaceTable>>(
    wheel: &SurfaceTable,
    at: WheelPlacement,
    bodies: &[B],
    settings: &SearchSettings,
    out: &mut Vec<GeometricContact>,
) {
    out.clear();
    for (bi, rail) in bodies.iter().enumerate() {
        search_body(wheel, at, rail.borrow(), bi, settings, out);
    }
}

/// Gap at rail grid index `i` (NaN where either surface is missing).
#[inline]
fn gap(wheel: &SurfaceTable, at: &WheelPlacement, y: f64, zr: f64) -> f64 {
    let yw = y - at.y;
    let zw = wheel.z_at(yw) + at.z + at.roll * yw;
    zw - zr
}

fn search_body(
    wheel: &SurfaceTable,
    at: WheelPlacement,
    rail: &SurfaceTable,
    bi: usize,
    st: &SearchSettings,
    out: &mut Vec<GeometricContact>,
) {
    // Overlap of the two tables in the rail's grid.
    let lo = (wheel.y0 + at.y).max(rail.y0);
    let hi = (wheel.y_end() + at.y).min(rail.y_end());
    if hi <= lo {
        return;
    }
    let i0 = ceil_index((lo - rail.y0) / rail.dy, rail.z.len() - 1);
    let i1 = floor_index((hi - rail.y0) / rail.dy, rail.z.len() - 1);
    if i1 < i0 + 2 {
        return;
    }
    // The gap on the grid, once, into this thread's buffer (kept between calls: neither an
    // allocation nor a clearing per search).
    thread_local! {
        static GAPS: std::cell::RefCell<Vec<f64>> = const { std::cell::RefCell::new(Vec::new()) };
    }
    GAPS.with_borrow_mut(|buf| {
        NodeReader::new(wheel, rail, at.y).gaps_into(rail, (i0, i1), at.z, at.roll, buf);
        runs(buf, wheel, &at, rail, bi, i0, st, out);
    });
}

/// The runs of grid gaps `buf` (from rail node `i0`) below the threshold and their
/// candidates (see [`search_body`]).
#[allow(clippy::too_many_arguments)]
fn runs(
    buf: &[f64],
    wheel: &SurfaceTable,
    at: &WheelPlacement,
    rail: &SurfaceTable,
    bi: usize,
    i0: usize,
    st: &SearchSettings,
    out: &mut Vec<GeometricContact>,
) {
    let n = buf.len();
    let g = |k: usize| buf[k];
    // Runs of grid points where the gap is below the threshold; each run holds one patch
    // unless it has minima separated by a prominent saddle.
    let mut k = 0;
    while k < n {
        let gk = g(k);
        if gk.is_nan() || gk > st.max_gap {
            k += 1;
            continue;
        }
        let a = k;
        while k + 1 < n && g(k + 1) <= st.max_gap {
            k += 1;
        }
        split_run(&g, a, k, st.max_gap, &mut |m| {
            if let Some(c) = refine(wheel, at, rail, bi, i0 + m, st) {
                out.push(c);
            }
        });
        k += 1;
    }
}

/// Smallest rise of the gap between two minima for them to be separate patches, m: half the
/// shallower minimum's depth below the threshold, at least 1 micrometre.
fn prominence(g_min: f64, threshold: f64) -> f64 {
    (0.5 * (threshold - g_min)).max(1e-6)
}

/// Reports the deepest grid point of the run `[a, b]` and, on either side, further minima
/// that are separated from it by a prominent saddle (see [`prominence`]).
fn split_run(
    g: &impl Fn(usize) -> f64,
    a: usize,
    b: usize,
    thr: f64,
    emit: &mut impl FnMut(usize),
) {
    let argmin = |lo: usize, hi: usize| {
        (lo..=hi).fold((lo, f64::INFINITY), |(k, v), j| {
            let gj = g(j);
            if gj < v {
                (j, gj)
            } else {
                (k, v)
            }
        })
    };
    let (m, _) = argmin(a, b);
    emit(m);
    // Right side: the deepest point beyond m and the highest saddle on the way to it.
    if m < b {
        let (q, gq) = argmin(m + 1, b);
        let (s, gs) = (m..=q).fold((m, f64::NEG_INFINITY), |(k, v), j| {
            let gj = g(j);
            if gj > v {
                (j, gj)
            } else {
                (k, v)
            }
        });
        if q > s && gs - gq > prominence(gq, thr) {
            split_run(g, s + 1, b, thr, emit);
        }
    }
    if m > a {
        let (q, gq) = argmin(a, m - 1);
        let (s, gs) = (q..=m).fold((m, f64::NEG_INFINITY), |(k, v), j| {
            let gj = g(j);
            if gj > v {
                (j, gj)
            } else {
                (k, v)
            }
        });
        if q < s && gs - gq > prominence(gq, thr) {
            split_run(g, a, s - 1, thr, emit);
        }
    }
}

/// Refines a grid minimum at rail index `i`: parabola through the three grid gaps for the
/// position, least-squares parabola over the window for the curvature.
fn refine(
    wheel: &SurfaceTable,
    at: &WheelPlacement,
    rail: &SurfaceTable,
    bi: usize,
    i: usize,
    st: &SearchSettings,
) -> Option<GeometricContact> {
    let dy = rail.dy;
    let gap_y = |y: f64| gap(wheel, at, y, rail.z_at(y));
    let y_i = rail.y0 + i as f64 * dy;
    let (gm, g0, gp) = (gap_y(y_i - dy), gap_y(y_i), gap_y(y_i + dy));
    let mut y = y_i;
    let mut gmin = g0;
    if gm.is_finite() && gp.is_finite() {
        let den = gm - 2.0 * g0 + gp;
        if den > 0.0 {
            let off = (0.5 * (gm - gp) / den).clamp(-1.0, 1.0);
            y = y_i + off * dy;
            gmin = g0 - 0.125 * (gm - gp) * (gm - gp) / den;
        }
    }
    // Least-squares parabola g = c0 + c1 u + c2 u^2 over the window (u = y' - y).
    let half = clamp_i64((st.curvature_window / dy).round().clamp(2.0, 1e4));
    let (mut s0, mut s1, mut s2, mut s3, mut s4) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut t0, mut t1, mut t2) = (0.0, 0.0, 0.0);
    for k in -half..=half {
        let u = k as f64 * dy;
        let gk = gap_y(y + u);
        if !gk.is_finite() {
            continue;
        }
        let (u2, u3, u4) = (u * u, u * u * u, u * u * u * u);
        s0 += 1.0;
        s1 += u;
        s2 += u2;
        s3 += u3;
        s4 += u4;
        t0 += gk;
        t1 += u * gk;
        t2 += u2 * gk;
    }
    if s0 < 5.0 {
        return None;
    }
    // Solve the 3x3 normal equations by Cramer's rule.
    let det = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let m = [[s0, s1, s2], [s1, s2, s3], [s2, s3, s4]];
    let d = det(m);
    let c2 = if d.abs() > 0.0 {
        det([[s0, s1, t0], [s1, s2, t1], [s2, s3, t2]]) / d
    } else {
        0.0
    };
    let zr = rail.z_at(y);
    let slope = rail.slope_at(y);
    Some(GeometricContact {
        body: bi,
        y,
        z: zr,
        s_wheel: y - at.y,
        penetration: -gmin,
        contact_angle: slope.atan(),
        normal: {
            let a = slope.atan();
            [-a.sin(), a.cos()]
        },
        gap_curvature: 2.0 * c2,
    })
}

/// Lowest wheel height (m) at which the wheel just touches any body, with the wheel otherwise
/// placed at `at`: the rigid (kinematic) contact height. `None` if the surfaces do not
/// overlap laterally.
pub fn touching_height(
    wheel: &SurfaceTable,
    at: WheelPlacement,
    bodies: &[&SurfaceTable],
) -> Option<f64> {
    let probe = WheelPlacement { z: 0.0, ..at };
    let mut min_gap = f64::INFINITY;
    for rail in bodies {
        for (i, &zr) in rail.z.iter().enumerate() {
            let y = rail.y0 + i as f64 * rail.dy;
            let g = gap(wheel, &probe, y, zr);
            if g < min_gap {
                min_gap = g;
            }
        }
    }
    min_gap.is_finite().then_some(-min_gap)
}

/// Checks that a profile is of the expected kind (for callers building tables).
pub fn expect_kind(p: &Profile, kind: ProfileKind) -> bool {
    p.kind() == kind
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::{rail, s1002};

    /// S1002 on 54E1 (1:40), wheel tape circle 32.5 mm field-side of the gauge point for a
    /// centred wheelset (gauge 1435 mm, flange-back distance 1360 mm: 750 - 717.5 mm).
    fn setup() -> (SurfaceTable, SurfaceTable) {
        let w = s1002::profile(0.2e-3).unwrap();
        let r = rail::head("54E1")
            .unwrap()
            .track_profile(rail::inclination_one_in(40.0), rail::DEFAULT_STEP)
            .unwrap();
        (
            SurfaceTable::from_profile(&w, DEFAULT_GRID),
            SurfaceTable::from_profile(&r, DEFAULT_GRID),
        )
    }

    const TAPE_Y: f64 = 0.0325;

    fn rigid_contacts(w: &SurfaceTable, r: &SurfaceTable, shift: f64) -> Vec<GeometricContact> {
        let at = WheelPlacement {
            y: TAPE_Y + shift,
            z: 0.0,
            roll: 0.0,
        };
        let z = touching_height(w, at, &[r]).unwrap();
        let mut out = Vec::new();
        let st = SearchSettings {
            max_gap: 1e-6,
            ..SearchSettings::default()
        };
        search(w, WheelPlacement { z, ..at }, &[r], &st, &mut out);
        out
    }

    #[test]
    fn centred_wheel_touches_the_tread_near_the_tape_circle() {
        let (w, r) = setup();
        let c = rigid_contacts(&w, &r, 0.0);
        assert_eq!(c.len(), 1, "{c:?}");
        // Within 10 mm of the tape circle on the wheel, on the tread (contact angle below 5
        // degrees). S1002 on a 1:40 rail is nearly conformal here (the gap varies by a few
        // micrometres over 10 mm), so the point is not sharply defined.
        assert!(c[0].s_wheel.abs() < 0.010, "{:?}", c[0]);
        assert!(c[0].contact_angle.abs() < 5f64.to_radians(), "{:?}", c[0]);
        let n = c[0].normal;
        assert!((n[0].hypot(n[1]) - 1.0).abs() < 1e-12 && n[1] > 0.99);
        assert!(c[0].penetration.abs() < 1e-6);
    }

    #[test]
    fn contact_moves_to_the_flange_with_shift() {
        // Expected from the gauge (1435 mm) and flange-back distance (1360 mm): the flange
        // flank at F = 14 mm (S = -39.16 mm, section E of S1002) reaches the rail's gauge point
        // (14 mm below the top) at a shift of 39.16 - 32.5 = 6.66 mm. Flange contact (angle
        // above 45 degrees) must appear within 0.6 mm of that (the tread rides a few tenths
        // of a millimetre off the nominal top and the gauge corner is rounded).
        let (w, r) = setup();
        let mut first_flange = None;
        let mut last_s = f64::INFINITY;
        for k in 0..=80 {
            // The wheelset moves towards this rail: the flange approaches its gauge face.
            let shift = k as f64 * 0.1e-3;
            let c = rigid_contacts(&w, &r, shift);
            let deepest = c
                .iter()
                .max_by(|a, b| a.penetration.total_cmp(&b.penetration))
                .unwrap();
            assert!(
                deepest.s_wheel <= last_s + 0.5e-3,
                "contact moves back at {shift}"
            );
            last_s = deepest.s_wheel;
            if first_flange.is_none() && c.iter().any(|c| c.contact_angle > 45f64.to_radians()) {
                first_flange = Some(shift);
            }
        }
        let f = first_flange.expect("flange contact within 8 mm");
        assert!((f - 6.66e-3).abs() < 0.6e-3, "flange contact at {f}");
    }

    #[test]
    fn gap_curvature_of_a_wheel_tread_on_the_crown() {
        // Near the tape circle the S1002 tread is nearly straight (1:40 cone plus polynomial)
        // and the 54E1 crown is R300: the gap curvature is close to 1/0.3 m.
        let (w, r) = setup();
        let c = rigid_contacts(&w, &r, 0.0);
        let k = c[0].gap_curvature;
        assert!(k > 1.0 / 0.5 && k < 1.0 / 0.15, "gap curvature {k}");
    }

    fn table(f: impl Fn(f64) -> f64, y0: f64, y1: f64) -> SurfaceTable {
        let n = crate::num::round_index((y1 - y0) / DEFAULT_GRID, MAX_TABLE) + 1;
        SurfaceTable {
            y0,
            dy: DEFAULT_GRID,
            z: (0..n).map(|i| f(y0 + i as f64 * DEFAULT_GRID)).collect(),
        }
    }

    #[test]
    fn two_separate_penetrations_on_one_body_are_two_patches() {
        // A flat wheel pressed 0.1 mm into a rail with two R100 crowns 20 mm apart (a tread
        // and a flange contact on one body in miniature): two patches, each at its crown,
        // each with the crown's curvature 1/R = 10 1/m.
        let crown = |y: f64, c: f64| -(y - c).powi(2) / (2.0 * 0.1);
        let rail = table(|y| crown(y, -0.01).max(crown(y, 0.01)), -0.03, 0.03);
        let wheel = table(|_| 0.0, -0.05, 0.05);
        let at = WheelPlacement {
            y: 0.0,
            z: -1e-4,
            roll: 0.0,
        };
        let mut out = Vec::new();
        search(&wheel, at, &[&rail], &SearchSettings::default(), &mut out);
        assert_eq!(out.len(), 2, "{out:?}");
        for (c, y) in out.iter().zip([-0.01, 0.01]) {
            assert!((c.y - y).abs() < 1e-4, "{c:?}");
            assert!((c.penetration - 1e-4).abs() < 1e-7, "{c:?}");
            assert!((c.gap_curvature - 10.0).abs() < 0.1, "{c:?}");
        }
    }

    #[test]
    fn ripples_in_one_penetration_do_not_split_the_patch() {
        // Measurement-like ripples of 0.2 micrometre on an R300 crown: one patch, not one per
        // ripple (minima must be separated by a saddle of at least half their depth).
        let rail = table(|y| -y * y / 0.6 + 2e-7 * (y * 3.0e3).sin(), -0.03, 0.03);
        let wheel = table(|_| 0.0, -0.05, 0.05);
        let at = WheelPlacement {
            y: 0.0,
            z: -1e-4,
            roll: 0.0,
        };
        let mut out = Vec::new();
        search(&wheel, at, &[&rail], &SearchSettings::default(), &mut out);
        assert_eq!(out.len(), 1, "{out:?}");
        assert!(out[0].y.abs() < 1e-3);
    }

    #[test]
    fn curvature_is_continuous_across_joints() {
        // Sweep the contact across rail arc joints: the fitted curvature changes smoothly
        // (no jumps larger than 20 % between 0.1 mm shift steps).
        let (w, r) = setup();
        let mut last: Option<f64> = None;
        for k in 0..40 {
            let shift = k as f64 * 0.1e-3;
            let c = rigid_contacts(&w, &r, shift);
            if c.len() != 1 {
                break;
            }
            let g = c[0].gap_curvature;
            if let Some(l) = last {
                assert!(
                    (g - l).abs() <= 0.2 * l.abs().max(1.0),
                    "jump {l} -> {g} at {shift}"
                );
            }
            last = Some(g);
        }
    }
}
