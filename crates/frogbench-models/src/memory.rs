//! The memory budget of one run: an estimate of the largest buffers a run would hold (series
//! samples times channels, an FE passage's stored time steps), checked before anything is
//! allocated, so that a run that fits the other limits but would still exhaust the machine is
//! refused with the figure instead of dying in the allocator; and the caps of what is read
//! from input files (bytes per file, bytes per streamed line, slices and points of a slice
//! set), so that no input file, whatever it holds, can fill the memory.

use crate::check::show;

/// Bytes in a GiB.
const GIB: f64 = 1024.0 * 1024.0 * 1024.0;

/// The most memory one run may ask for by the estimate, bytes (2 GiB: a tenth of a 16 GB
/// workstation, and some 30 times the reference FE passage).
pub const MEMORY_BUDGET_BYTES: f64 = 2.0 * GIB;

/// The most bytes read of one input file held in memory (64 MiB): sessions, data files,
/// tables, profiles and slice files, campaign files are some kB to a few MB; the cap keeps a
/// wrong path (a 1 GB log, a disk image) from filling the memory.
pub const MAX_INPUT_BYTES: u64 = 64 << 20;

/// The longest line of a streamed result file (a campaign shard's JSON line), bytes
/// (16 MiB): a result row is some hundred bytes, the header a few kB.
pub const MAX_RESULT_LINE_BYTES: usize = 16 << 20;

/// The most slices of one slice set (10,000): a measured crossing has some tens, an export
/// some hundred; each slice is a whole profile in memory.
pub const MAX_SLICES: usize = 10_000;

/// The most points of one slice's profile (100,000): a measured slice has some hundred.
pub const MAX_POINTS_PER_SLICE: usize = 100_000;

/// The most points of all the slices of a set together (5,000,000, some 0.5 GB with the
/// interpolation's working copies): the slice count and points per slice each within their
/// caps can still multiply to more than a machine holds.
pub const MAX_SET_POINTS: usize = 5_000_000;

/// `Err` with the figure when `bytes` (an estimate for `what`, e.g. "the FE passage's
/// series") exceeds [`MEMORY_BUDGET_BYTES`]: "`what` would need about 9.3 GiB, the budget is
/// 2 GiB: lower `lower`". NaN counts as over the budget.
pub fn within_budget(what: &str, bytes: f64, lower: &str) -> Result<(), String> {
    match over_budget(what, bytes) {
        None => Ok(()),
        Some(problem) => Err(format!("{problem}: lower {lower}")),
    }
}

/// The figure when `bytes` (an estimate for `what`) exceeds [`MEMORY_BUDGET_BYTES`], without
/// the remedy: "`what` would need about 9.3 GiB, the budget is 2 GiB"; `None` within the
/// budget. NaN counts as over the budget.
pub fn over_budget(what: &str, bytes: f64) -> Option<String> {
    if bytes <= MEMORY_BUDGET_BYTES {
        return None;
    }
    let gib = bytes / GIB;
    let figure = if gib.is_finite() && gib < 1e4 {
        show((gib * 10.0).round() / 10.0)
    } else {
        show(gib)
    };
    Some(format!(
        "{what} would need about {figure} GiB, the budget is {} GiB",
        show(MEMORY_BUDGET_BYTES / GIB)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_over_the_budget_are_refused_with_the_figure() {
        assert!(within_budget("x", 1e9, "y").is_ok());
        assert_eq!(
            within_budget("the run", 9.3 * GIB, "the duration").unwrap_err(),
            "the run would need about 9.3 GiB, the budget is 2 GiB: lower the duration"
        );
        let e = within_budget("the run", 1e300, "z").unwrap_err();
        assert!(e.contains("about 9.31323e290 GiB"), "{e}");
        assert!(within_budget("the run", f64::NAN, "z").is_err());
    }
}
