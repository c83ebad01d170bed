//! Nose cross-sections above the gauge line (semi-ellipse of Paper C 4, cubic B-spline of
//! Papers D 4 and E 4), the rail-head shape they are machined from and blend into, and the
//! rail-head flank that continues every nose section below the gauge line.
//!
//! A *half-section* is the curve from the top of the nose centre line (`r = 0`, `z = h`) to the
//! foot on the gauge line (`r = r_f`, `z = 0`), with `r` the lateral distance from the nose
//! centre line and `z` the height above the gauge line (14 mm below the nominal top), in m.
//! The nose is symmetric about its centre line (Paper E Figure E-6).

use super::head::HeadShape;

/// Knot vector of the nose B-spline (cubic, six control points; Paper D 4).
pub const BSPLINE_KNOTS: [f64; 10] = [0.0, 0.0, 0.0, 0.0, 0.2, 0.7, 1.0, 1.0, 1.0, 1.0];

/// Slope of the line P0-P: 1:25 (Paper D Figure D-5, Paper E Figure E-6).
const TOP_SLOPE: f64 = 1.0 / 25.0;
/// Slope of the line P5-P: 4 vertical to 1 horizontal ("1:4" in Figure D-5).
const FLANK_SLOPE: f64 = 4.0;

/// Points per half-section above the gauge line (plus one).
pub(crate) const N_HALF: usize = 60;

/// Control points P0..P5 of the B-spline half-section (Paper D 4, Figure D-5), as `(r, z)` in
/// m: `height` is the nose height above the gauge line, `half_width` the half width of the nose
/// on the gauge line (m), `lambda = |P P3| / |P M|`, `tan_gamma` the inclination of P0-P2.
///
/// - P0 = (0, h) and P5 = (r_f, 0) are fixed by the height profile and the width.
/// - P is the corner where the 1:25 line from P0 meets the 4:1 line from P5.
/// - P1 is on P0-P with |P0 P1| / |P0 P| = 1/4, lifted to the level of P0 (flat top).
/// - P4 is on P5-P with |P5 P4| / |P5 P| = 1/5.
/// - P2 has the lateral position `r2` of the point on P0-P at distance |P5 P| from P when
///   |P0 P| > |P5 P|, else that of P0 (`r2 = 0`); its height is `h - tan_gamma * r2`.
/// - Paper D exchanges P1 and P2 where P2 lies left of P1 (`r2 < r1`). Here the two inner
///   control points are `Q1 = (min(r1, r2), h)`, on P0's level, and
///   `Q2 = (max(r2, r1 + r2 / 3), h - tan_gamma * r2)`: Paper D's exchanged pair at `r2 = 0`
///   (a double point at the top centre P0, then P1), Paper D's P1, P2 wherever
///   `r2 >= 1.5 r1` (e.g. section V of the reference), and in between continuous, with the two
///   points at least `r2 / 3` apart, so the section neither jumps nor bends sharply where P2
///   passes P1 ([`Exchange`], docs/geometry.md section 4).
/// - M is the midpoint of P0-P5 (choice, see docs/geometry.md); P3 = P + lambda (M - P).
///
/// Degenerate sections keep P inside the quadrant: the top slope is reduced to
/// `h / (2 r_f)` when that is less than 1:25, and the flank slope raised to `2 h / r_f` when
/// that is more than 4; both limits only act on sections far from the reference shapes (a
/// nose less than 0.4 mm above the gauge line, or higher than four times its half width).
pub fn bspline_control_points(
    height: f64,
    half_width: f64,
    lambda: f64,
    tan_gamma: f64,
) -> [[f64; 2]; 6] {
    control_points_with(Exchange::Continuous, height, half_width, lambda, tan_gamma)
}

/// How the two inner control points are placed where P2 comes near or left of P1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exchange {
    /// Paper D 4 taken literally: P1, P2 where P2 is right of P1, exchanged (P2, P1) where it
    /// is left of it. The exchanged P2 lies below P0's level, so the top centre falls at
    /// `tan_gamma` on both sides, and the section jumps where P2 passes P1 (74 micrometres at
    /// 467 mm on the 1:15 reference); just right of P1, P2 stands almost below it and the curve
    /// bends with a 2.5 mm radius. Kept to measure what [`Exchange::Continuous`] changes.
    PaperD,
    /// `Q1 = (min(r1, r2), h)`, `Q2 = (max(r2, r1 + r2 / 3), h - tan_gamma r2)`: equal to
    /// Paper D at `r2 = 0` (its exchanged pair, a double point at P0) and for `r2 >= 1.5 r1`
    /// (its unexchanged pair), continuous in between, a flat top, and the two points apart by
    /// at least `r2 / 3`: no double point away from P0.
    Continuous,
}

/// [`bspline_control_points`] with the exchange rule `exchange`; units as there.
pub fn control_points_with(
    exchange: Exchange,
    height: f64,
    half_width: f64,
    lambda: f64,
    tan_gamma: f64,
) -> [[f64; 2]; 6] {
    let (h, rf) = (height, half_width);
    let s_top = TOP_SLOPE.min(0.5 * h / rf);
    let s_flank = FLANK_SLOPE.max(2.0 * h / rf);
    let p0 = [0.0, h];
    let p5 = [rf, 0.0];
    let rp = (s_flank * rf - h) / (s_flank - s_top);
    let p = [rp, h - s_top * rp];
    let r1 = 0.25 * rp;
    let p4 = [rf + 0.2 * (p[0] - rf), 0.2 * p[1]];
    let l0 = (p[0] - p0[0]).hypot(p[1] - p0[1]);
    let l5 = (p[0] - p5[0]).hypot(p[1] - p5[1]);
    let r2 = if l0 > l5 { rp * (1.0 - l5 / l0) } else { 0.0 };
    // With the reference gamma (1:25) P2 stays on the line P0-P, also where s_top is reduced.
    let tan_g = tan_gamma * (s_top / TOP_SLOPE);
    let (p1, p2) = ([r1, h], [r2, h - tan_g * r2]);
    let (q1, q2) = match exchange {
        Exchange::PaperD if r2 >= r1 => (p1, p2),
        Exchange::PaperD => (p2, p1),
        Exchange::Continuous => ([r1.min(r2), h], [r2.max(r1 + r2 / 3.0), p2[1]]),
    };
    let m = [0.5 * rf, 0.5 * h];
    let p3 = [p[0] + lambda * (m[0] - p[0]), p[1] + lambda * (m[1] - p[1])];
    [p0, q1, q2, p3, p4, p5]
}

/// The point at parameter `t` (0..1) of the cubic B-spline with control points `ctrl` and the
/// knots [`BSPLINE_KNOTS`] (de Boor's algorithm); units those of `ctrl`.
pub fn bspline_point(ctrl: &[[f64; 2]; 6], t: f64) -> [f64; 2] {
    de_boor(ctrl, t)
}

/// de Boor's algorithm for [`bspline_point`] on control points of `N` coordinates: every
/// coordinate is computed alone, so a single coordinate has the bits of the point's.
#[inline]
fn de_boor<const N: usize>(ctrl: &[[f64; N]; 6], t: f64) -> [f64; N] {
    let u = &BSPLINE_KNOTS;
    let t = t.clamp(0.0, 1.0);
    // Span k with u[k] <= t < u[k+1], k in 3..=5 (3 also for NaN).
    if t >= u[6] || u[5] <= t {
        de_boor_on::<N, 5>(ctrl, t)
    } else if u[4] <= t {
        de_boor_on::<N, 4>(ctrl, t)
    } else {
        de_boor_on::<N, 3>(ctrl, t)
    }
}

/// [`de_boor`] on the knot span `K`: the knots are constants there, so their differences
/// are folded at compile time (the same values).
#[inline(always)]
fn de_boor_on<const N: usize, const K: usize>(ctrl: &[[f64; N]; 6], t: f64) -> [f64; N] {
    let (d2, d3, a) = de_boor_last::<N, K>(ctrl, t);
    lerp(d2, d3, a)
}

/// The first two rounds of [`de_boor_on`] on span `K`: the two points the curve's point at
/// `t` divides in the ratio `a` (returned), and whose difference is the curve's tangent there.
#[inline(always)]
fn de_boor_last<const N: usize, const K: usize>(
    ctrl: &[[f64; N]; 6],
    t: f64,
) -> ([f64; N], [f64; N], f64) {
    let u = &BSPLINE_KNOTS;
    let mut d = [ctrl[K - 3], ctrl[K - 2], ctrl[K - 1], ctrl[K]];
    for r in 1..=2 {
        for j in (r..=3).rev() {
            d[j] = lerp(d[j - 1], d[j], ratio(t, u[j + K - 3], u[j + 1 + K - r]));
        }
    }
    (d[2], d[3], ratio(t, u[K], u[K + 1]))
}

/// `(t - lo) / (hi - lo)`, 0 on an empty knot interval.
#[inline(always)]
fn ratio(t: f64, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        (t - lo) / (hi - lo)
    } else {
        0.0
    }
}

/// `(1 - a) p + a q`, coordinate by coordinate.
#[inline(always)]
fn lerp<const N: usize>(p: [f64; N], q: [f64; N], a: f64) -> [f64; N] {
    let mut out = q;
    for (x, p) in out.iter_mut().zip(p) {
        *x = (1.0 - a) * p + a * *x;
    }
    out
}

/// The lateral position (m) and its derivative along the spline parameter (m) at `t` of the
/// lateral control coordinates `lateral`, on span `K`: the derivative of a cubic B-spline is
/// three times the difference of de Boor's last two points over the span's length.
#[inline(always)]
fn lateral_and_slope<const K: usize>(lateral: &[[f64; 1]; 6], t: f64) -> (f64, f64) {
    let u = &BSPLINE_KNOTS;
    let (d2, d3, a) = de_boor_last::<1, K>(lateral, t);
    let x = lerp(d2, d3, a)[0];
    (x, 3.0 * (d3[0] - d2[0]) / (u[K + 1] - u[K]))
}

/// Residual at which the lateral position of [`NoseGraph::at_r`] counts as found, m.
const R_TOLERANCE: f64 = 1e-15;

/// A B-spline half-section as a graph over the lateral position: its control points and the
/// lateral positions at the knots that bound its three spans.
struct NoseGraph {
    ctrl: [[f64; 2]; 6],
    lateral: [[f64; 1]; 6],
    /// Lateral position at the knots 0, 0.2, 0.7 and 1, m.
    at_knots: [f64; 4],
}

impl NoseGraph {
    /// The graph of the half-section with control points `ctrl` (m).
    fn new(ctrl: [[f64; 2]; 6]) -> NoseGraph {
        let lateral = ctrl.map(|p| [p[0]]);
        let u = &BSPLINE_KNOTS;
        let at_knots = [
            ctrl[0][0],
            de_boor(&lateral, u[4])[0],
            de_boor(&lateral, u[5])[0],
            ctrl[5][0],
        ];
        NoseGraph {
            ctrl,
            lateral,
            at_knots,
        }
    }

    /// The point of the half-section (m) at lateral position `r` (m, between P0's and P5's):
    /// the control polygon is monotone in `r`, so the curve is a graph over `r`. The knot
    /// span holding `r` is chosen from the lateral positions at the knots; on it the lateral
    /// coordinate is one cubic in the spline parameter, solved by Newton's method from the
    /// chord's estimate, kept inside the span by bisection, to [`R_TOLERANCE`]. The point is
    /// evaluated once, at the solution.
    fn at_r(&self, r: f64) -> [f64; 2] {
        let (u, x) = (&BSPLINE_KNOTS, &self.at_knots);
        let t = if r < x[1] {
            self.solve::<3>(r, [u[3], u[4]], [x[0], x[1]])
        } else if r < x[2] {
            self.solve::<4>(r, [u[4], u[5]], [x[1], x[2]])
        } else {
            self.solve::<5>(r, [u[5], u[6]], [x[2], x[3]])
        };
        bspline_point(&self.ctrl, t)
    }

    /// The parameter on span `K` (between the knots `span`, with lateral positions `ends`, m)
    /// at which the lateral position is `r` (m).
    fn solve<const K: usize>(&self, r: f64, span: [f64; 2], ends: [f64; 2]) -> f64 {
        let [mut lo, mut hi] = span;
        let mut t = if ends[1] > ends[0] {
            (lo + (r - ends[0]) / (ends[1] - ends[0]) * (hi - lo)).clamp(lo, hi)
        } else {
            0.5 * (lo + hi)
        };
        for _ in 0..60 {
            let (x, slope) = lateral_and_slope::<K>(&self.lateral, t);
            let f = x - r;
            if f.abs() < R_TOLERANCE {
                break;
            }
            if f < 0.0 {
                lo = t;
            } else {
                hi = t;
            }
            let newton = t - f / slope;
            let next = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if next == t {
                break;
            }
            t = next;
        }
        t
    }
}

/// The lateral positions of the B-spline half-section's points as fractions of its half
/// width, `u_k = 1 - (1 - k / N_HALF)^1.5` for `k = 0..=N_HALF` (see [`half_section`]),
/// computed once.
static HALF_FRACTIONS: std::sync::LazyLock<[f64; N_HALF + 1]> = std::sync::LazyLock::new(|| {
    std::array::from_fn(|k| 1.0 - (1.0 - k as f64 / N_HALF as f64).powf(1.5))
});

/// The shape family of the nose above the gauge line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Shape {
    SemiEllipse,
    BSpline { lambda: f64, tan_gamma: f64 },
}

/// Writes the half-section at nose height `h` (> 0) and foot half-width `rf` (> 0) into `out`
/// (m, from the centre line to the foot), blended towards the rail head by `beta` (0..1).
///
/// The blend is vertical at equal relative lateral position `u = r / r_f`:
/// `z = (1 - beta) z_design + beta h v_head(u)`, with `v_head` the head crown scaled to unit
/// height and half width. Both curves are concave graphs over `0 <= u <= 1` with the same top
/// and foot, so the blend is too, and its top stays at `h`.
pub(crate) fn half_section(
    shape: Shape,
    head: &HeadShape,
    h: f64,
    rf: f64,
    beta: f64,
    out: &mut Vec<[f64; 2]>,
) {
    out.clear();
    match shape {
        Shape::SemiEllipse => {
            for k in 0..=N_HALF {
                let phi = std::f64::consts::FRAC_PI_2 * k as f64 / N_HALF as f64;
                let z = if k == N_HALF { 0.0 } else { h * phi.cos() };
                out.push([rf * phi.sin(), z]);
            }
        }
        Shape::BSpline { lambda, tan_gamma } => {
            // At fixed fractions of the half width, `u = 1 - (1 - k/N)^1.5` (HALF_FRACTIONS):
            // the points keep their lateral order when the thesis' surface interpolates them
            // along x (uniform in the spline parameter they crowd at the double point P0, where
            // an interpolation along x could carry one across the centre line). Steps of
            // `1.5 r_f / N` at the top, where the wheel lands, finer on the steep flank towards
            // the foot.
            let graph = NoseGraph::new(bspline_control_points(h, rf, lambda, tan_gamma));
            out.push(graph.ctrl[0]);
            for &u in &HALF_FRACTIONS[1..N_HALF] {
                out.push(graph.at_r(rf * u));
            }
            out.push(graph.ctrl[5]);
        }
    }
    if beta > 0.0 {
        for p in out.iter_mut() {
            let v = head.crown_v(p[0] / rf);
            p[1] = (1.0 - beta) * p[1] + beta * h * v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::rail::head;

    fn ctrl_ref() -> [[f64; 2]; 6] {
        // Section V of the reference: h + t = 11 mm, nose 40 mm wide.
        bspline_control_points(11e-3, 20e-3, 1.0 / 3.0, 1.0 / 25.0)
    }

    #[test]
    fn one_coordinate_of_de_boor_has_the_bits_of_the_point() {
        // The Newton iteration of NoseGraph::at_r works on the lateral coordinate alone: it must
        // be the point's to the bit on every knot span and at the knots.
        let c = ctrl_ref();
        let lateral = c.map(|p| [p[0]]);
        for i in 0..=200 {
            let t = f64::from(i) / 200.0;
            let p = bspline_point(&c, t);
            assert_eq!(de_boor(&lateral, t)[0].to_bits(), p[0].to_bits(), "t = {t}");
        }
    }

    #[test]
    fn the_lateral_slope_is_the_derivative_of_the_lateral_position() {
        // Central differences of step 1e-6 on each span (truncation error of order 1e-12 of
        // the slope, some 0.05 m).
        let lateral = ctrl_ref().map(|p| [p[0]]);
        let fd = |t: f64| (de_boor(&lateral, t + 1e-6)[0] - de_boor(&lateral, t - 1e-6)[0]) / 2e-6;
        for t in [0.05, 0.15, 0.3, 0.6, 0.75, 0.95] {
            let (x, d) = match t {
                t if t < 0.2 => lateral_and_slope::<3>(&lateral, t),
                t if t < 0.7 => lateral_and_slope::<4>(&lateral, t),
                t => lateral_and_slope::<5>(&lateral, t),
            };
            assert_eq!(x.to_bits(), de_boor(&lateral, t)[0].to_bits(), "t = {t}");
            assert!((d - fd(t)).abs() < 1e-8, "t = {t}: {d} against {}", fd(t));
        }
    }

    #[test]
    fn the_graph_finds_every_lateral_position_to_its_tolerance() {
        // Across the sections of the reference (II to V, and a low narrow one), the exchange
        // cases included: the point found lies on the curve, at the lateral position asked
        // within R_TOLERANCE, and its height is that of a bisection on the whole parameter
        // range (to 1e-15 m in r, slope below 4: 4e-15 m in z, 1e-14 allowed).
        for (h, rf) in [
            (11e-3, 20e-3),
            (9e-3, 10e-3),
            (4e-3, 5e-3),
            (1e-3, 2e-3),
            (6e-3, 2e-3),
        ] {
            let ctrl = bspline_control_points(h, rf, 1.0 / 3.0, 1.0 / 25.0);
            let graph = NoseGraph::new(ctrl);
            for i in 1..200 {
                let r = rf * f64::from(i) / 200.0;
                let p = graph.at_r(r);
                assert!(
                    (p[0] - r).abs() < R_TOLERANCE,
                    "h {h} rf {rf} r {r}: {}",
                    p[0]
                );
                let (mut a, mut b) = (0.0, 1.0);
                for _ in 0..200 {
                    let m = 0.5 * (a + b);
                    if bspline_point(&ctrl, m)[0] < r {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                let z = bspline_point(&ctrl, 0.5 * (a + b))[1];
                assert!(
                    (p[1] - z).abs() < 1e-14,
                    "h {h} rf {rf} r {r}: {} against {z}",
                    p[1]
                );
            }
        }
    }

    #[test]
    fn bspline_interpolates_its_end_points_with_the_end_tangents() {
        let c = ctrl_ref();
        let a = bspline_point(&c, 0.0);
        let b = bspline_point(&c, 1.0);
        assert!((a[0] - c[0][0]).abs() < 1e-15 && (a[1] - c[0][1]).abs() < 1e-15);
        assert!((b[0] - c[5][0]).abs() < 1e-15 && (b[1] - c[5][1]).abs() < 1e-15);
        // Horizontal tangent at the top (P1 at the level of P0): symmetric, no ridge.
        let e = bspline_point(&c, 1e-6);
        assert!(((e[1] - a[1]) / (e[0] - a[0])).abs() < 1e-5);
        // Tangent at the foot along P5-P4, the 4:1 flank line.
        let f = bspline_point(&c, 1.0 - 1e-6);
        let s = (f[1] - b[1]) / (f[0] - b[0]);
        assert!((s + 4.0).abs() < 1e-4, "{s}");
    }

    #[test]
    fn bspline_control_points_follow_figure_d5() {
        let [p0, p1, p2, p3, p4, p5] = ctrl_ref();
        assert_eq!(p0, [0.0, 11e-3]);
        assert_eq!(p5, [20e-3, 0.0]);
        // P on 1:25 from P0 and 4:1 from P5: r = (80 - 11) / 3.96 mm.
        let rp = 69.0 / 3.96 * 1e-3;
        let zp = 11e-3 - rp / 25.0;
        assert!((p4[0] - (20e-3 + 0.2 * (rp - 20e-3))).abs() < 1e-15);
        assert!((p4[1] - 0.2 * zp).abs() < 1e-15);
        assert!((p1[1] - 11e-3).abs() < 1e-15 && (p1[0] - rp / 4.0).abs() < 1e-15);
        // P2 on the 1:25 line (reference gamma), |P2 P| = |P5 P|.
        let l5 = (rp - 20e-3).hypot(zp);
        let l2 = (rp - p2[0]).hypot(zp - p2[1]);
        assert!((l2 - l5).abs() < 1e-12);
        // P3 a third of the way from P to the midpoint of P0-P5.
        assert!((p3[0] - (rp + (10e-3 - rp) / 3.0)).abs() < 1e-15);
        assert!((p3[1] - (zp + (5.5e-3 - zp) / 3.0)).abs() < 1e-15);
        // The reference polygon is convex: slopes decrease monotonically.
        let c = ctrl_ref();
        let slopes: Vec<f64> = c
            .windows(2)
            .map(|w| (w[1][1] - w[0][1]) / (w[1][0] - w[0][0]))
            .collect();
        assert!(slopes.windows(2).all(|s| s[1] <= s[0]), "{slopes:?}");
    }

    #[test]
    fn degenerate_sections_stay_inside_the_quadrant() {
        for (h, rf) in [(0.1e-3, 5e-3), (5e-3, 0.2e-3), (1e-6, 1e-3)] {
            let c = bspline_control_points(h, rf, 1.0 / 3.0, 1.0 / 25.0);
            for p in c {
                assert!(p[0] >= 0.0 && p[0] <= rf + 1e-15, "{h} {rf} {c:?}");
                assert!(p[1] >= 0.0 && p[1] <= h + 1e-15, "{h} {rf} {c:?}");
            }
        }
    }

    #[test]
    fn semi_ellipse_half_section_reproduces_its_axes() {
        let hs = HeadShape::new(head("54E1").unwrap(), 0.014);
        let mut out = Vec::new();
        half_section(Shape::SemiEllipse, &hs, 4e-3, 5e-3, 0.0, &mut out);
        assert_eq!(out[0], [0.0, 4e-3]);
        assert!((out[N_HALF][0] - 5e-3).abs() < 1e-15 && out[N_HALF][1] == 0.0);
        for p in &out {
            let e = (p[0] / 5e-3).powi(2) + (p[1] / 4e-3).powi(2);
            assert!((e - 1.0).abs() < 1e-12);
        }
        // Fully blended, the section is the head crown scaled to (h, r_f).
        half_section(Shape::SemiEllipse, &hs, 14e-3, hs.half_width, 1.0, &mut out);
        for p in &out {
            assert!((p[1] - hs.crown_z(p[0])).abs() < 1e-12);
        }
    }

    /// The 1:15 reference along x with the thesis' linear heights: `(h, r_f)` in m at `x` m
    /// between III (300 mm, 9 mm) and V (600 mm, 11 mm).
    fn reference_at(x: f64) -> (f64, f64) {
        (9e-3 + 2e-3 * (x - 0.3) / 0.3, x / 30.0)
    }

    fn inner_r(h: f64, rf: f64) -> (f64, f64) {
        // r1 and r2 of Paper D from the literal rule's points.
        let c = control_points_with(Exchange::PaperD, h, rf, 1.0 / 3.0, 1.0 / 25.0);
        let (a, b) = (c[1], c[2]);
        if a[1] == h {
            (a[0], b[0])
        } else {
            (b[0], a[0])
        }
    }

    #[test]
    fn the_continuous_exchange_is_paper_ds_rule_where_that_is_unambiguous() {
        // Section III (P2 at P0: Paper D's exchanged pair, a double point at the top centre)
        // and section V (P2 right of P1 by more than half |P0 P1|, e.g. Figure D-5).
        for (h, rf) in [(9e-3, 10e-3), (11e-3, 20e-3), (14e-3, 35e-3)] {
            let lit = control_points_with(Exchange::PaperD, h, rf, 1.0 / 3.0, 1.0 / 25.0);
            let cont = bspline_control_points(h, rf, 1.0 / 3.0, 1.0 / 25.0);
            let (r1, r2) = inner_r(h, rf);
            assert!(r2 == 0.0 || r2 >= 1.5 * r1, "{h} {rf}: {r1} {r2}");
            if r2 == 0.0 {
                assert_eq!(lit[1], lit[0], "P2 at P0");
                assert_eq!(cont[1], [0.0, h]);
                assert_eq!(cont[2], [r1, h]);
            } else {
                assert_eq!(lit, cont);
            }
        }
    }

    #[test]
    fn the_section_is_continuous_where_paper_ds_exchange_jumps() {
        // Bisect for the x where P2 passes P1 on the reference (Paper D's r2 = r1).
        let (mut lo, mut hi) = (0.40, 0.55);
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            let (h, rf) = reference_at(m);
            let (r1, r2) = inner_r(h, rf);
            if r2 < r1 {
                lo = m;
            } else {
                hi = m;
            }
        }
        assert!((lo - 0.4668).abs() < 1e-3, "exchange at {lo}");
        let dz = |e: Exchange| {
            let (a, b) = (reference_at(lo - 1e-9), reference_at(hi + 1e-9));
            let ca = control_points_with(e, a.0, a.1, 1.0 / 3.0, 1.0 / 25.0);
            let cb = control_points_with(e, b.0, b.1, 1.0 / 3.0, 1.0 / 25.0);
            (0..=200)
                .map(|k| {
                    let t = k as f64 / 200.0;
                    let (p, q) = (bspline_point(&ca, t), bspline_point(&cb, t));
                    (p[0] - q[0]).hypot(p[1] - q[1])
                })
                .fold(0.0, f64::max)
        };
        // Paper D's literal exchange: a step of about 74 micrometres (docs/geometry.md 4);
        // the continuous one: round-off.
        let jump = dz(Exchange::PaperD);
        assert!(jump > 50e-6 && jump < 100e-6, "{jump}");
        assert!(
            dz(Exchange::Continuous) < 1e-9,
            "{}",
            dz(Exchange::Continuous)
        );
    }

    #[test]
    fn no_two_control_points_meet_away_from_the_top_centre() {
        for i in 0..=60 {
            for l in [-0.2, 1.0 / 3.0, 1.0] {
                let x = 0.15 + 0.75 * i as f64 / 60.0;
                let (h, rf) = (4e-3 + 10e-3 * (x - 0.15) / 0.9, x / 30.0);
                let c = bspline_control_points(h, rf, l, 1.0 / 25.0);
                for w in c.windows(2) {
                    let d = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
                    assert!(d > 1e-7 || w[0] == c[0], "x {x}: {c:?}");
                }
                // The top stays flat: the first inner point is on P0's level.
                assert_eq!(c[1][1], h);
            }
        }
    }
}
