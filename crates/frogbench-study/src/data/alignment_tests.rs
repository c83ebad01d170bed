//! Tests of the session's irregularities: they add to the named case, bad ones are named, and
//! measured files are read and interpolated.

use super::*;
use crate::sim::alignment::RailOffsets;

#[test]
fn user_components_add_and_bad_ones_are_named() {
    let spec = IrregularitySpec {
        kind: IrregularityKind::Ramp,
        rail: RailSide::Crossing,
        direction: Direction::Vertical,
        start_m: 0.0,
        end_m: 2.0,
        amplitude_mm: 3.0,
        wavelength_m: None,
        file: None,
    };
    let a = alignment("ideal", std::slice::from_ref(&spec), Path::new(".")).unwrap();
    assert!((a.at(1.0).crossing.1 - 1.5e-3).abs() < 1e-12);
    assert!((a.at(9.0).crossing.1 - 3e-3).abs() < 1e-12);
    let bad = IrregularitySpec {
        kind: IrregularityKind::Sine,
        ..spec
    };
    let e = alignment("ideal", &[bad], Path::new(".")).unwrap_err();
    assert!(
        e.contains("irregularities[0]") && e.contains("wavelength"),
        "{e}"
    );
}

#[test]
fn measured_file_is_read_and_interpolated() {
    let dir = std::env::temp_dir().join(format!("frogbench-align-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("dip.txt"),
        "# x_m value_mm\n-1.0 0\n0.0 -2.0\n1.0 0\n",
    )
    .unwrap();
    std::fs::write(dir.join("bad.txt"), "0 1\n0 2\n").unwrap();
    let spec = |file: &str| IrregularitySpec {
        kind: IrregularityKind::Measured,
        rail: RailSide::Both,
        direction: Direction::Vertical,
        start_m: 0.0,
        end_m: 0.0,
        amplitude_mm: 0.0,
        wavelength_m: None,
        file: Some(file.into()),
    };
    let a = alignment("ideal", &[spec("dip.txt")], &dir).unwrap();
    let o = a.at(-0.5);
    assert!((o.crossing.1 + 1e-3).abs() < 1e-12 && (o.opposite.1 + 1e-3).abs() < 1e-12);
    assert_eq!(a.at(2.0), RailOffsets::default());
    let e = alignment("ideal", &[spec("bad.txt")], &dir).unwrap_err();
    assert!(e.contains("bad.txt") && e.contains("increase"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
