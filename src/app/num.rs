//! One number format for the screen: engineering notation that fits a narrow column.

/// `v` in at most 4 significant digits without trailing zeros (`0.5`, `28.4`, `3032`), in
/// exponent form from 1e5 up and below 1e-3 (`1e7`, `2.5e-4`); `-` when not finite.
pub fn eng(v: f64) -> String {
    if !v.is_finite() {
        return "-".into();
    }
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.2e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{e}", trim(m));
    }
    let decimals = (3 - a.log10().floor() as i32).clamp(0, 3) as usize;
    trim(&format!("{v:.decimals$}"))
}

/// `s` without trailing decimal zeros (and without a trailing point).
fn trim(s: &str) -> String {
    let t = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    };
    if t == "-0" {
        "0".into()
    } else {
        t.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::eng;

    #[test]
    fn engineering_format_of_small_large_and_ordinary_values() {
        assert_eq!(eng(0.5), "0.5");
        assert_eq!(eng(1e7), "1e7");
        assert_eq!(eng(2.5e7), "2.5e7");
        assert_eq!(eng(1_000_000.0), "1e6");
        assert_eq!(eng(3032.0), "3032");
        assert_eq!(eng(28.44), "28.44");
        assert_eq!(eng(200.0), "200");
        assert_eq!(eng(0.0), "0");
        assert_eq!(eng(-0.25), "-0.25");
        assert_eq!(eng(2.5e-4), "2.5e-4");
        assert_eq!(eng(f64::NAN), "-");
    }
}
