use super::*;

#[test]
fn named_cases_have_the_printed_sizes() {
    // Paper D 6 / Figure D-22: irr_1 8 mm dip over 10 m, irr_2 5 mm lateral amplitude over
    // 12 m from -16 to -4 m, irr_3 gauge 1433 mm from -5 to 5 m. Tolerance 1e-12 m.
    let base = Path::new(".");
    let a = Alignment::new("irr_1", &[], base).unwrap();
    assert!((a.at(0.0).crossing.1 + 8e-3).abs() < 1e-12);
    assert_eq!(a.at(5.5), RailOffsets::default());
    let b = Alignment::new("irr_2", &[], base).unwrap();
    assert!((b.at(-13.0).opposite.0 - 5e-3).abs() < 1e-12);
    assert_eq!(b.at(-3.0), RailOffsets::default());
    let c = Alignment::new("irr_3", &[], base).unwrap();
    let o = c.at(0.0);
    assert!((o.crossing.0 + o.opposite.0 + 2e-3).abs() < 1e-12, "{o:?}");
    assert!(c.at(7.0).crossing.0.abs() < 1e-15);
    assert!(Alignment::new("irr_9", &[], base).is_err());
}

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
    let a = Alignment::new("ideal", std::slice::from_ref(&spec), Path::new(".")).unwrap();
    assert!((a.at(1.0).crossing.1 - 1.5e-3).abs() < 1e-12);
    assert!((a.at(9.0).crossing.1 - 3e-3).abs() < 1e-12);
    let bad = IrregularitySpec {
        kind: IrregularityKind::Sine,
        ..spec
    };
    let e = Alignment::new("ideal", &[bad], Path::new(".")).unwrap_err();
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
    let a = Alignment::new("ideal", &[spec("dip.txt")], &dir).unwrap();
    let o = a.at(-0.5);
    assert!((o.crossing.1 + 1e-3).abs() < 1e-12 && (o.opposite.1 + 1e-3).abs() < 1e-12);
    assert_eq!(a.at(2.0), RailOffsets::default());
    let e = Alignment::new("ideal", &[spec("bad.txt")], &dir).unwrap_err();
    assert!(e.contains("bad.txt") && e.contains("increase"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
