//! The self-intersection check of a profile's points.
//!
//! Two segments that cross properly share a point, so their lateral ranges overlap. A chain of
//! segments along which `y` strictly increases (or decreases) has no crossing inside it: its
//! segments that are not neighbours cover disjoint lateral ranges. A rail or nose section is a
//! few such chains (the flanks, the top, the undercuts of the head), so comparing the chains'
//! segments pair by pair where their lateral ranges overlap decides most profiles in one pass
//! over each pair of chains; the segment grid of [`check_self_intersection`] decides the rest
//! and names the first crossing.

use super::ProfileError;

/// The most laterally monotone chains [`monotone_chains_cross`] compares pair by pair (their
/// pairs grow with the square of their number; a noisy measured profile has many).
const MAX_CHAINS: usize = 16;

/// A run of consecutive segments `first..end` along which `y` strictly increases
/// (`rising`) or strictly decreases, or a single vertical segment.
#[derive(Debug, Clone, Copy)]
struct Chain {
    first: usize,
    end: usize,
    rising: bool,
}

impl Chain {
    /// Number of segments.
    fn len(self) -> usize {
        self.end - self.first
    }

    /// The segment at position `p` (0..len) in order of increasing lateral position.
    #[inline]
    fn by_y(self, p: usize) -> usize {
        if self.rising {
            self.first + p
        } else {
            self.end - 1 - p
        }
    }

    /// The chain's lateral range `[lo, hi]` (m) on `pts`.
    fn y_span(self, pts: &[[f64; 2]]) -> (f64, f64) {
        let (a, b) = (pts[self.first][0], pts[self.end][0]);
        (a.min(b), a.max(b))
    }
}

/// The lateral range `[lo, hi]` of segment `i` of `pts` (m).
#[inline]
fn y_range(pts: &[[f64; 2]], i: usize) -> (f64, f64) {
    let (a, b) = (pts[i][0], pts[i + 1][0]);
    (a.min(b), a.max(b))
}

/// The curve's laterally monotone chains, or `None` if it has more than [`MAX_CHAINS`].
fn chains(pts: &[[f64; 2]]) -> Option<Vec<Chain>> {
    let mut out: Vec<Chain> = Vec::new();
    for i in 0..pts.len() - 1 {
        let dy = pts[i + 1][0] - pts[i][0];
        // A vertical segment is a chain of its own.
        let extends = out
            .last()
            .is_some_and(|c| dy != 0.0 && (dy > 0.0) == c.rising && !vertical(pts, *c));
        if let (true, Some(c)) = (extends, out.last_mut()) {
            c.end = i + 1;
        } else if out.len() == MAX_CHAINS {
            return None;
        } else {
            out.push(Chain {
                first: i,
                end: i + 1,
                rising: dy > 0.0,
            });
        }
    }
    Some(out)
}

/// Whether chain `c` is a single vertical segment of `pts`.
fn vertical(pts: &[[f64; 2]], c: Chain) -> bool {
    pts[c.first][0] == pts[c.end][0]
}

/// Whether two segments of the curve `pts` (m) that are not neighbours cross (`Some(false)`:
/// none do), comparing the segments of every two of its laterally monotone chains whose
/// lateral ranges overlap; `None` where the curve has more than [`MAX_CHAINS`] chains.
fn monotone_chains_cross(pts: &[[f64; 2]]) -> Option<bool> {
    let chains = chains(pts)?;
    for (k, &a) in chains.iter().enumerate() {
        let (alo, ahi) = a.y_span(pts);
        for &b in &chains[k + 1..] {
            let (blo, bhi) = b.y_span(pts);
            if blo <= ahi && alo <= bhi && pair_crosses(pts, a, b) {
                return Some(true);
            }
        }
    }
    Some(false)
}

/// Whether a segment of chain `a` crosses one of chain `b` (not its neighbour): for each
/// segment of `a` by increasing lateral position, the segments of `b` whose lateral ranges
/// overlap its own, found from one position in `b` that only moves forward (in that order
/// both ends of the ranges increase along either chain).
fn pair_crosses(pts: &[[f64; 2]], a: Chain, b: Chain) -> bool {
    let mut q = 0;
    for p in 0..a.len() {
        let i = a.by_y(p);
        let (lo, hi) = y_range(pts, i);
        while q < b.len() && y_range(pts, b.by_y(q)).1 < lo {
            q += 1;
        }
        for r in q..b.len() {
            let j = b.by_y(r);
            if y_range(pts, j).0 > hi {
                break;
            }
            if i.abs_diff(j) != 1 && segments_cross(pts[i], pts[i + 1], pts[j], pts[j + 1]) {
                return true;
            }
        }
    }
    false
}

/// Whether the segments `a`-`b` and `c`-`d` (m) cross properly (each has the other's ends
/// strictly on its two sides).
fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    o1 * o2 < 0.0 && o3 * o4 < 0.0
}

/// Whether the curve `pts` (m, in order) has no two segments that cross, else the first
/// crossing pair in point order: proven on the curve's laterally monotone chains where it has
/// few ([`monotone_chains_cross`]), else (and to name a crossing) by the segment grid below.
pub(super) fn check_self_intersection(pts: &[[f64; 2]]) -> Result<(), ProfileError> {
    if pts.len() < 4 || !monotone_chains_cross(pts).unwrap_or(true) {
        return Ok(());
    }
    match first_crossing(pts) {
        Some((first, second)) => Err(ProfileError::SelfIntersection { first, second }),
        None => Ok(()),
    }
}

/// The first pair of segments `(i, j)`, `i < j`, of the curve `pts` (m, at least 4 points)
/// that cross, in point order.
fn first_crossing(pts: &[[f64; 2]]) -> Option<(usize, usize)> {
    let n = pts.len();
    // Segments bucketed on a square grid of about twice their mean length: each is compared
    // only with those sharing a cell (O(n) for curves of steps of one size, whatever their
    // direction: vertical faces and flat tops alike). The first crossing in point order is
    // reported.
    let total: f64 = pts
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    let (lo, hi) = pts.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    // At most 256 cells across the curve's extent: a few long segments among many short ones
    // cover a bounded number of cells.
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let h = (2.0 * total / (n - 1) as f64).max(extent / 256.0).max(1e-9);
    let (y0, z0) = (lo[0], lo[1]);
    // `v >= o` (the extent's low corner): the cast's truncation is the floor.
    let cell = |v: f64, o: f64| crate::num::unsigned(crate::num::clamp_i64((v - o) / h));
    // (cell, segment) packed in one key, `(cy * nz + cz) << shift | segment` (at most 257
    // cells a side), for every cell a segment's bounding box covers, sorted: each cell's
    // segments are then one run, in increasing segment order.
    let nz = cell(hi[1], z0) + 1;
    let shift = usize::BITS - (n - 1).leading_zeros();
    let segment_mask = (1usize << shift) - 1;
    let mut entries: Vec<usize> = Vec::with_capacity(2 * n);
    for i in 0..n - 1 {
        let (a, b) = (pts[i], pts[i + 1]);
        for cy in cell(a[0].min(b[0]), y0)..=cell(a[0].max(b[0]), y0) {
            for cz in cell(a[1].min(b[1]), z0)..=cell(a[1].max(b[1]), z0) {
                entries.push(((cy * nz + cz) << shift) | i);
            }
        }
    }
    // The keys are unique, so the stable sort's order is the unstable one's; it takes the
    // runs the walk along the curve leaves in order as they are.
    entries.sort();
    let mut first: Option<(usize, usize)> = None;
    for run in entries.chunk_by(|p, q| p >> shift == q >> shift) {
        for (k, &ki) in run.iter().enumerate() {
            let i = ki & segment_mask;
            for &kj in &run[k + 1..] {
                let j = kj & segment_mask;
                if j == i + 1 || first.is_some_and(|f| f <= (i, j)) {
                    continue;
                }
                if segments_cross(pts[i], pts[i + 1], pts[j], pts[j + 1]) {
                    first = Some((i, j));
                }
            }
        }
    }
    first
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pseudo-random curve of `n` points (m): a walk whose direction turns by up to
    /// `turn` rad per step (xorshift from `seed`), so small turns give smooth curves and large
    /// ones tangles.
    fn walk(seed: u64, n: usize, turn: f64) -> Vec<[f64; 2]> {
        let mut x = seed | 1;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut p, mut a) = ([0.0, 0.0], 0.0_f64);
        (0..n)
            .map(|_| {
                a += turn * (2.0 * next() - 1.0);
                let step = 1e-3 * (0.2 + next());
                p = [p[0] + step * a.cos(), p[1] + step * a.sin()];
                p
            })
            .collect()
    }

    #[test]
    fn the_chains_decide_as_the_segment_grid_does() {
        // Every curve the chains clear has no crossing on the grid, and every curve with a
        // crossing on the grid is not cleared: over smooth, winding and tangled walks.
        let (mut cleared, mut crossing) = (0, 0);
        for k in 1..=600_usize {
            for turn in [0.05, 0.4, 1.5, 3.0] {
                let seed = k as u64;
                let pts = walk(seed * 7919, 8 + k % 60, turn);
                let chains = monotone_chains_cross(&pts);
                let grid = first_crossing(&pts);
                if chains == Some(false) {
                    cleared += 1;
                    assert_eq!(grid, None, "seed {seed}, turn {turn}");
                }
                if grid.is_some() {
                    crossing += 1;
                    assert_ne!(chains, Some(false), "seed {seed}, turn {turn}");
                }
            }
        }
        // Both outcomes are exercised.
        assert!(
            cleared > 300 && crossing > 100,
            "{cleared} cleared, {crossing} crossing"
        );
    }

    #[test]
    fn a_vertical_face_and_a_loop_back_are_chains_of_their_own() {
        // Up a vertical face, across a top, down and back under the top: four chains, and
        // the return under the top crosses nothing.
        let pts = [
            [0.0, 0.0],
            [0.0, 1.0],
            [1.0, 1.2],
            [2.0, 1.0],
            [2.0, 0.5],
            [1.0, 0.6],
        ];
        let c = chains(&pts).unwrap();
        let runs: Vec<(usize, usize)> = c.iter().map(|c| (c.first, c.end)).collect();
        assert_eq!(runs, vec![(0, 1), (1, 3), (3, 4), (4, 5)]);
        assert_eq!(monotone_chains_cross(&pts), Some(false));
        // Back across the face: segment 4 crosses segment 0.
        let pts = [[0.0, 0.0], [0.0, 1.0], [1.0, 1.2], [1.0, 0.5], [-1.0, 0.5]];
        assert_eq!(monotone_chains_cross(&pts), Some(true));
        assert_eq!(first_crossing(&pts), Some((0, 3)));
    }

    #[test]
    fn many_chains_are_left_to_the_grid() {
        let zigzag: Vec<[f64; 2]> = (0..40).map(|i| [f64::from(i % 2), f64::from(i)]).collect();
        assert_eq!(monotone_chains_cross(&zigzag), None);
        assert!(check_self_intersection(&zigzag).is_ok());
    }
}
