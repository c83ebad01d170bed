//! Checked conversions of floats (and signed integers) to indices and counts.
//!
//! A float cast with `as usize` saturates: `1e300 as usize` is `usize::MAX`, NaN is 0, and the
//! next `+ 1` or index panics or asks for unbounded memory. Every conversion of a value that
//! can be derived from input goes through these helpers instead (the engine warns on bare
//! casts: `clippy::cast_possible_truncation` and `clippy::cast_sign_loss` in `lib.rs`).

/// The most samples of a grid derived from input (surface tables, stations along the
/// crossing, check grids): 200 m at 0.2 mm; a cap, far above any real profile or crossing.
pub const MAX_GRID: usize = 1_000_000;

/// `x` as an index in `0..=max`: NaN and values <= 0 give 0, values >= `max` give `max`,
/// others their integer part (pass `x.floor()`, `x.round()` or `x.ceil()` for the rounding).
#[inline]
pub fn clamp_index(x: f64, max: usize) -> usize {
    // NaN fails the comparison and gives 0.
    if x.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return 0;
    }
    // Exact for every `max` below 2^53; above, the comparison rounds `max` and the cast below
    // stays below it anyway.
    #[allow(clippy::cast_precision_loss)]
    let top = max as f64;
    if x >= top {
        return max;
    }
    // 0 < x < max: within usize, the fraction is dropped on purpose.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let i = x as usize;
    i.min(max)
}

/// `x.floor()` as an index in `0..=max` ([`clamp_index`]).
#[inline]
pub fn floor_index(x: f64, max: usize) -> usize {
    clamp_index(x.floor(), max)
}

/// `x.round()` as an index in `0..=max` ([`clamp_index`]).
#[inline]
pub fn round_index(x: f64, max: usize) -> usize {
    clamp_index(x.round(), max)
}

/// `x.ceil()` as an index in `0..=max` ([`clamp_index`]).
#[inline]
pub fn ceil_index(x: f64, max: usize) -> usize {
    clamp_index(x.ceil(), max)
}

/// `x` (already rounded as the caller wants) as a count when it is finite, >= 0 and at most
/// `max`; `None` otherwise, for the caller to refuse with the figure.
#[inline]
pub fn count(x: f64, max: usize) -> Option<usize> {
    #[allow(clippy::cast_precision_loss)]
    let top = max as f64;
    (x >= 0.0 && x <= top).then(|| clamp_index(x, max))
}

/// A signed index as `usize`: negative values give 0 (callers have checked the sign; this
/// keeps a wrong sign from wrapping to a huge index).
#[inline]
pub fn unsigned(i: i64) -> usize {
    usize::try_from(i).unwrap_or(0)
}

/// `x` (already rounded) as an `i64` clamped to +-2^53 (NaN gives 0): the integer range a
/// float holds exactly.
#[inline]
pub fn clamp_i64(x: f64) -> i64 {
    const LIMIT: f64 = 9_007_199_254_740_992.0;
    if x.is_nan() {
        return 0;
    }
    // |x| <= 2^53 after the clamp: exact in i64.
    #[allow(clippy::cast_possible_truncation)]
    let i = x.clamp(-LIMIT, LIMIT) as i64;
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_clamp_instead_of_saturating() {
        assert_eq!(floor_index(3.7, 10), 3);
        assert_eq!(round_index(3.5, 10), 4);
        assert_eq!(ceil_index(3.1, 10), 4);
        assert_eq!(floor_index(1e300, 10), 10);
        assert_eq!(floor_index(f64::INFINITY, 10), 10);
        assert_eq!(floor_index(f64::NAN, 10), 0);
        assert_eq!(floor_index(-5.0, 10), 0);
        assert_eq!(count(5.0, 10), Some(5));
        assert_eq!(count(11.0, 10), None);
        assert_eq!(count(f64::NAN, 10), None);
        assert_eq!(count(-1.0, 10), None);
        assert_eq!(count(1e300, usize::MAX), None);
        assert_eq!(unsigned(-3), 0);
        assert_eq!(unsigned(7), 7);
        assert_eq!(clamp_i64(1e300), 1 << 53);
        assert_eq!(clamp_i64(-2.0), -2);
        assert_eq!(clamp_i64(f64::NAN), 0);
    }
}
