use super::super::alignment::{Alignment, Direction, IrregularityKind, IrregularitySpec, RailSide};
use std::path::Path;

fn spec(kind: IrregularityKind, start_m: f64, end_m: f64) -> IrregularitySpec {
    IrregularitySpec {
        kind,
        rail: RailSide::Crossing,
        direction: Direction::Vertical,
        start_m,
        end_m,
        amplitude_mm: 2.0,
        wavelength_m: Some(3.0),
        file: None,
    }
}

/// Checks that `a` is constant from `x` to just before `end` (sampled every 1 mm, exact
/// equality: the offsets of a constant stretch are the same numbers).
fn constant_over(a: &Alignment, x: f64, end: f64) {
    let at = a.at(x);
    let mut u = x;
    while u < end {
        assert_eq!(a.at(u), at, "x = {x}: varies at {u} before {end}");
        u += 1e-3;
    }
}

/// As [`constant_over`], and `a` varies 1 mm after `end`.
fn constant_then_varies(a: &Alignment, x: f64, end: f64) {
    constant_over(a, x, end);
    assert_ne!(
        a.at(end + 1e-3),
        a.at(x),
        "x = {x}: {end} is not where it starts to vary"
    );
}

#[test]
fn every_shape_says_how_far_it_stays_constant() {
    // The shapes of the alignment module docs: a dip and a sine vary inside (start, end), a
    // ramp inside (start, end) and stays at its height after, a named case likewise.
    let base = Path::new(".");
    for kind in [
        IrregularityKind::Dip,
        IrregularityKind::Sine,
        IrregularityKind::Ramp,
    ] {
        let a = Alignment::new("ideal", &[spec(kind, -2.0, 1.0)], base).unwrap();
        assert_eq!(a.constant_until(-5.0), Some(-2.0), "{kind:?}");
        constant_then_varies(&a, -5.0, -2.0);
        assert_eq!(a.constant_until(-1.0), None, "{kind:?}");
        assert_eq!(a.constant_until(1.0), Some(f64::INFINITY), "{kind:?}");
        constant_over(&a, 1.0, 4.0);
    }
    assert_eq!(
        Alignment::new("ideal", &[], base)
            .unwrap()
            .constant_until(0.0),
        Some(f64::INFINITY)
    );
    // irr_3: two ramps; between them (-5..5 m) the gauge is constant.
    let c = Alignment::new("irr_3", &[], base).unwrap();
    assert_eq!(c.constant_until(-10.0), Some(-6.0));
    assert_eq!(c.constant_until(-5.5), None);
    assert_eq!(c.constant_until(0.0), Some(5.0));
    constant_then_varies(&c, 0.0, 5.0);
    assert_eq!(c.constant_until(7.0), Some(f64::INFINITY));
}

#[test]
fn a_measured_series_varies_over_its_samples() {
    let dir = std::env::temp_dir().join(format!("frogbench-hold-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("m.txt"), "-1.0 0.5\n0.0 -2.0\n2.0 1.0\n").unwrap();
    let s = IrregularitySpec {
        file: Some("m.txt".into()),
        ..spec(IrregularityKind::Measured, 0.0, 0.0)
    };
    let a = Alignment::new("ideal", &[s], &dir).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(a.constant_until(-3.0), Some(-1.0));
    assert_eq!(a.constant_until(-1.0), None);
    // The last sample (1 mm) is not zero: the series jumps to zero after it.
    assert_eq!(a.constant_until(2.0), None);
    assert_eq!(a.constant_until(2.001), Some(f64::INFINITY));
    constant_then_varies(&a, -3.0, -1.0);
}
