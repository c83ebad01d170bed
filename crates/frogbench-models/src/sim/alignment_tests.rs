use super::*;

#[test]
fn named_cases_have_the_printed_sizes() {
    // Paper D 6 / Figure D-22: irr_1 8 mm dip over 10 m, irr_2 5 mm lateral amplitude over
    // 12 m from -16 to -4 m, irr_3 gauge 1433 mm from -5 to 5 m. Tolerance 1e-12 m.
    let a = Alignment::named("irr_1").unwrap();
    assert!((a.at(0.0).crossing.1 + 8e-3).abs() < 1e-12);
    assert_eq!(a.at(5.5), RailOffsets::default());
    let b = Alignment::named("irr_2").unwrap();
    assert!((b.at(-13.0).opposite.0 - 5e-3).abs() < 1e-12);
    assert_eq!(b.at(-3.0), RailOffsets::default());
    let c = Alignment::named("irr_3").unwrap();
    let o = c.at(0.0);
    assert!((o.crossing.0 + o.opposite.0 + 2e-3).abs() < 1e-12, "{o:?}");
    assert!(c.at(7.0).crossing.0.abs() < 1e-15);
    assert!(Alignment::named("irr_9").is_err());
}
