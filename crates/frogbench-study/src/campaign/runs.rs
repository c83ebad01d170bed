//! The run list: the product of the axes, designs fastest, then wheels, alignments, speeds,
//! static loads, friction, vehicles slowest. Run `index` has the positions
//! `index = d + D (w + W (a + A (s + S (l + L (f + F v)))))` and the id
//! `d<d>-w<w>-a<a>-s<s>-l<l>-f<f>-v<v>`; the runs of one case (every axis but the design) are
//! the `D` consecutive runs `case * D .. case * D + D`. Shard `i` of `k` is the contiguous
//! block `i n / k .. (i + 1) n / k` (integer division) of the `n` runs.

use super::file::Campaign;
use std::ops::Range;

/// The axes in run order (fastest first), as named in the campaign file.
pub const AXES: [&str; 7] = [
    "designs",
    "wheels",
    "alignments",
    "speeds_kmh",
    "static_loads_kn",
    "friction",
    "vehicles",
];

/// The letters of the axes in run ids.
const LETTERS: [char; 7] = ['d', 'w', 'a', 's', 'l', 'f', 'v'];

/// One run of the list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Run {
    /// Position in the run list.
    pub index: usize,
    /// Position on each axis, in [`AXES`] order.
    pub pos: [usize; 7],
}

impl Run {
    /// The stable id, e.g. `d2-w13-a1-s0-l0-f0-v0`.
    pub fn id(&self) -> String {
        let parts: Vec<String> = LETTERS
            .iter()
            .zip(self.pos)
            .map(|(c, p)| format!("{c}{p}"))
            .collect();
        parts.join("-")
    }

    /// The design's position.
    pub fn design(&self) -> usize {
        self.pos[0]
    }
}

impl Campaign {
    /// Number of values on each axis, in [`AXES`] order.
    pub fn axis_lengths(&self) -> [usize; 7] {
        [
            self.designs.len(),
            self.wheels.len(),
            self.alignments.len(),
            self.speeds_kmh.len(),
            self.static_loads_kn.len(),
            self.friction.len(),
            self.vehicles.len(),
        ]
    }

    /// Number of runs (saturating: a product too large for memory is refused by the caller).
    pub fn run_count(&self) -> usize {
        self.axis_lengths()
            .iter()
            .fold(1usize, |a, &n| a.saturating_mul(n))
    }

    /// Number of cases (runs per design).
    pub fn case_count(&self) -> usize {
        self.run_count() / self.designs.len().max(1)
    }

    /// Run `index` (`< run_count()`).
    pub fn run(&self, index: usize) -> Run {
        let mut pos = [0; 7];
        let mut rest = index;
        for (p, n) in pos.iter_mut().zip(self.axis_lengths()) {
            *p = rest % n.max(1);
            rest /= n.max(1);
        }
        Run { index, pos }
    }

    /// The case of a run: its index divided by the number of designs.
    pub fn case_of(&self, run: &Run) -> usize {
        run.index / self.designs.len().max(1)
    }

    /// The run index of design 0 (the reference) in the case of `run`.
    pub fn reference_of(&self, run: &Run) -> usize {
        self.case_of(run) * self.designs.len().max(1)
    }
}

/// The runs of shard `shard` of `of` over `n` runs (`shard < of`, `of > 0`): a contiguous
/// block; the shards together cover every run once.
pub fn shard_range(shard: usize, of: usize, n: usize) -> Range<usize> {
    let at = |i: usize| {
        // i <= of and n fit in u128 without overflow.
        let v = (i as u128 * n as u128) / of.max(1) as u128;
        usize::try_from(v).unwrap_or(n)
    };
    at(shard)..at(shard + 1)
}

/// The number of shards `campaign run` writes for `n` runs: each holds at most `per_shard`
/// runs (at least one shard).
pub fn local_shards(n: usize, per_shard: usize) -> usize {
    n.div_ceil(per_shard.max(1)).max(1)
}
