//! Tests of the groove finder of one-polyline slices. (The tests of the split on the CONTACT
//! testbank's `cross+wing.slcs`, which read the file, are in the study layer:
//! `frogbench_study::model_tests::geometry::measured_split::tests`.)

use super::*;

#[test]
fn groove_of_a_v() {
    // Two tops at 0 and -2 mm around a bottom at -40 mm: depth 38 mm below the lower top.
    let pts = [
        [0.0, -0.05],
        [0.01, 0.0],
        [0.03, -0.04],
        [0.05, -0.002],
        [0.06, -0.03],
    ];
    let (g, d) = groove(&pts).unwrap();
    assert_eq!(g, 2);
    assert!((d - 0.038).abs() < 1e-12);
}
