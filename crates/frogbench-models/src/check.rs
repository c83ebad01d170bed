//! Range checks of input values shared by the readers of sessions, data files and FE cases:
//! each names the key of the value, and the caller's error adds the file (and the line where
//! it knows one).

use thiserror::Error;

/// The largest |x| of a passage's start and end, of the crossing zone and of the track data
/// (an FE rail's ends, a check rail), m from TP (a turnout is some 50 m long; the passage
/// budget of `sim::MAX_OUTPUT_SAMPLES` bounds the rest).
pub const X_LIMIT_M: f64 = 1000.0;

/// A value outside its range.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{key}: {}", self.why())]
pub struct RangeError {
    /// Dotted key of the value, e.g. `run.speed_kmh`.
    pub key: String,
    /// The value found (in the unit of the key).
    pub value: f64,
    /// What was expected, e.g. "a positive number".
    pub expected: String,
}

impl RangeError {
    /// `expected ..., found ...`, the value with [`show`].
    pub fn why(&self) -> String {
        format!("expected {}, found {}", self.expected, show(self.value))
    }
}

/// `value` printed short: as Rust prints it when that is short, else with 6 significant
/// digits, in scientific notation outside `1e-3..1e7` (1e300 is `1e300`, not 301 digits).
pub fn show(value: f64) -> String {
    let plain = format!("{value}");
    if plain.len() <= 12 {
        return plain;
    }
    let trim = |m: &str| match m.contains('.') {
        true => m.trim_end_matches('0').trim_end_matches('.').to_string(),
        false => m.to_string(),
    };
    let a = value.abs();
    if (1e-3..1e7).contains(&a) {
        let decimals = crate::num::clamp_index(5.0 - a.log10().floor(), 5);
        return trim(&format!("{value:.decimals$}"));
    }
    let sci = format!("{value:.5e}");
    match sci.split_once('e') {
        Some((m, e)) => format!("{}e{e}", trim(m)),
        None => sci,
    }
}

fn check(key: &str, value: f64, ok: bool, expected: impl Into<String>) -> Result<(), RangeError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(RangeError {
            key: key.to_string(),
            value,
            expected: expected.into(),
        })
    }
}

/// `Err` unless `value` is finite.
pub fn finite(key: &str, value: f64) -> Result<(), RangeError> {
    check(key, value, true, "a finite number")
}

/// `Err` unless `value` is finite and > 0.
pub fn positive(key: &str, value: f64) -> Result<(), RangeError> {
    check(key, value, value > 0.0, "a positive number")
}

/// `Err` unless `value` is finite and >= 0.
pub fn non_negative(key: &str, value: f64) -> Result<(), RangeError> {
    check(key, value, value >= 0.0, "a number >= 0")
}

/// `Err` unless `value` is finite, > 0 and <= `hi`.
pub fn positive_at_most(key: &str, value: f64, hi: f64) -> Result<(), RangeError> {
    let ok = value > 0.0 && value <= hi;
    check(key, value, ok, format!("a number in (0, {}]", show(hi)))
}

/// `Err` unless `value` is finite and in `lo..=hi`.
pub fn in_range(key: &str, value: f64, lo: f64, hi: f64) -> Result<(), RangeError> {
    let ok = value >= lo && value <= hi;
    check(key, value, ok, format!("{}..={}", show(lo), show(hi)))
}

/// `Err` for the first value of `positive` that is not [`positive`] or of `non_negative` that
/// is not [`non_negative`] (pairs of key and value).
pub fn ranges(positive: &[(&str, f64)], non_negative: &[(&str, f64)]) -> Result<(), RangeError> {
    for &(k, v) in positive {
        self::positive(k, v)?;
    }
    for &(k, v) in non_negative {
        self::non_negative(k, v)?;
    }
    Ok(())
}

/// `Err` for the first of `(key, value, lo, hi)` whose value is not finite in `lo..=hi`.
pub fn within(limits: &[(&str, f64, f64, f64)]) -> Result<(), RangeError> {
    for &(k, v, lo, hi) in limits {
        in_range(k, v, lo, hi)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_key_and_print_values_short() {
        assert!(positive("a", 1.0).is_ok() && non_negative("a", 0.0).is_ok());
        assert!(in_range("a", 0.5, 0.5, 50.0).is_ok() && finite("a", -3.0).is_ok());
        let e = positive("run.speed_kmh", 0.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "run.speed_kmh: expected a positive number, found 0"
        );
        let e = non_negative("x", f64::NAN).unwrap_err();
        assert_eq!(e.why(), "expected a number >= 0, found NaN");
        let e = in_range("t", 1e300, 0.5, 50.0).unwrap_err();
        assert_eq!(e.why(), "expected 0.5..=50, found 1e300");
        assert_eq!(
            finite("f", f64::INFINITY).unwrap_err().why(),
            "expected a finite number, found inf"
        );
        assert!(positive_at_most("w", 1.0, 1.0).is_ok());
        let e = positive_at_most("w", 0.0, 1.0).unwrap_err();
        assert_eq!(e.why(), "expected a number in (0, 1], found 0");
        assert!(positive_at_most("w", f64::NAN, 1.0).is_err());
        assert!(positive_at_most("w", 1e300, 1.0).is_err());
        assert_eq!(show(-1.2345678e-20), "-1.23457e-20");
        assert_eq!(show(0.1 + 0.2), "0.3");
        assert_eq!(show(1234.56789012), "1234.57");
        assert_eq!(show(1.5e300), "1.5e300");
        assert_eq!(show(-65.0), "-65");
        // The first bad value of the lists, positive ones first.
        assert!(ranges(&[("a", 1.0)], &[("b", 0.0)]).is_ok());
        assert_eq!(ranges(&[("a", 1.0)], &[("b", -1.0)]).unwrap_err().key, "b");
        assert_eq!(ranges(&[("a", 0.0)], &[("b", -1.0)]).unwrap_err().key, "a");
    }
}
