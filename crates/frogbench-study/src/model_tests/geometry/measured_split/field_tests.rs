//! The S&C benchmark crossing as the field delivers it (`profiles/measured/uk_crossing.slcs`,
//! CONTACT's testbank: 56E1 1:9.25, metres, z down, y = 0 on the rail centre, one polyline per
//! slice, no features): read, split into bodies and interpolated between slices.

use crate::geometry::{nose_and_wing, BodyKind, SliceBodies, Split};
use crate::geometry::{CrossingGeometry, MeasuredCrossing};
use crate::profile_io::measured::{read_slice_set, LateralDatum, SliceReadOptions};
use crate::profile_io::LengthUnit;

type Read = crate::profile_io::measured::SliceReadReport;

/// The benchmark as a session without `body` reads it: the crossing, its split, what was
/// detected, and the slice positions (m).
fn benchmark() -> (MeasuredCrossing, Split, Read, Vec<f64>) {
    let p = std::path::Path::new(crate::REPO_ROOT).join("profiles/measured/uk_crossing.slcs");
    let opts = SliceReadOptions {
        datum: LateralDatum::Detect,
        whole_crossing: true,
        ..SliceReadOptions::default()
    };
    let (set, read) = read_slice_set(&p, &opts).unwrap_or_else(|e| panic!("{e}"));
    let xs = set.slices.iter().map(|s| s.x).collect();
    let (src, split) = nose_and_wing(set).unwrap_or_else(|e| panic!("{e}"));
    let m = MeasuredCrossing::new(vec![src]).unwrap_or_else(|e| panic!("{e}"));
    (m, split, read, xs)
}

#[test]
fn the_benchmark_crossing_loads_as_it_is() {
    let (m, split, read, _) = benchmark();
    // Unit, vertical axis and datum detected; the datum from the plain rail at both ends, whose
    // gauge point lies 35.0 mm to the gauge side of the files' y = 0 (the rail centre).
    assert_eq!(read.unit, LengthUnit::Metre);
    assert!(read.unit_detected && read.z_down && read.z_detected && read.datum_detected);
    assert!(
        matches!(read.datum, LateralDatum::RailCentre { .. }),
        "{:?}",
        read.datum
    );
    assert!((read.y_shift - 0.035).abs() < 0.1e-3, "{}", read.y_shift);
    assert_eq!(read.warning, None);
    // The wing rail alone up to the nose tip, both rails from x = 118.9 mm, the nose alone from
    // where the wing rail ends (x = 1098.1 mm): slice numbers as in the file.
    let runs: Vec<(usize, usize, SliceBodies)> =
        split.runs.iter().map(|r| (r.0 + 1, r.1 + 1, r.4)).collect();
    assert_eq!(
        runs,
        [
            (1, 47, SliceBodies::Wing),
            (48, 95, SliceBodies::Both),
            (96, 148, SliceBodies::Nose)
        ]
    );
    assert!(split.warnings.is_empty(), "{:?}", split.warnings);
    // Every interval interpolates to a valid profile: no repair.
    assert!(m.warnings().is_empty(), "{:?}", m.warnings());
    // The geometry changes from slice 4 (-994.74 mm) to slice 145 (2257.64 mm); copies of one
    // plain rail slice continue it 75 m before and 50 m after.
    let (a, b) = m.x_range();
    assert!(
        (a + 0.99474).abs() < 1e-9 && (b - 2.25764).abs() < 1e-9,
        "{a} {b}"
    );
    use BodyKind::{NoseRail as N, WingRail as W};
    let kinds = |x: f64| m.bodies_at(x).iter().map(|b| b.kind).collect::<Vec<_>>();
    assert_eq!(kinds(-1.0), [W]);
    assert_eq!(kinds(0.0), [W]);
    assert_eq!(kinds(0.5), [N, W]);
    assert_eq!(kinds(1.5), [N]);
    assert_eq!(kinds(3.0), [N]);
    // At full size the nose's gauge face carries the through route's gauge point (y = 0
    // within 1 mm, as the plain rail's at the ends), the flangeway beside it is 41 mm wide.
    let g = m.gauge_change(1.0).unwrap();
    assert!(g.abs() < 1e-3, "{g}");
    let f = m.flangeway(0.3).unwrap();
    assert!((f - 0.0412).abs() < 0.5e-3, "{f}");
}

/// Largest amount (m) by which the running top at the middle of each slice interval leaves the
/// band between the two slices' tops at the same y (the steep flanks, slope above 1:4, left
/// out: there a lateral move of the face is no change of height), over each body.
fn worst_departure(m: &MeasuredCrossing, xs: &[f64]) -> (f64, f64, f64) {
    let mut worst = (0.0, 0.0, 0.0);
    for w in xs.windows(2) {
        let mid = 0.5 * (w[0] + w[1]);
        let (a, b, c) = (m.bodies_at(w[0]), m.bodies_at(w[1]), m.bodies_at(mid));
        for body in &c {
            let same = |v: &[crate::geometry::Body]| {
                v.iter()
                    .find(|q| q.kind == body.kind)
                    .map(|q| q.profile.clone())
            };
            let (Some(pa), Some(pb)) = (same(&a), same(&b)) else {
                continue;
            };
            let top = pa.bbox().z_max.max(pb.bbox().z_max);
            let y0 = pa.bbox().y_min.max(pb.bbox().y_min);
            let y1 = pa.bbox().y_max.min(pb.bbox().y_max);
            let n = crate::num::ceil_index((y1 - y0) / 0.25e-3, 100_000);
            for i in 0..=n {
                let y = y0 + (y1 - y0) * i as f64 / n.max(1) as f64;
                let (Some(sa), Some(sb), Some(sm)) = (
                    pa.surface_at(y),
                    pb.surface_at(y),
                    body.profile.surface_at(y),
                ) else {
                    continue;
                };
                if sa.slope.abs() > 0.25 || sb.slope.abs() > 0.25 || sa.z.min(sb.z) < top - 0.014 {
                    continue;
                }
                let d = (sm.z - sa.z.max(sb.z)).max(sa.z.min(sb.z) - sm.z);
                if d > worst.0 {
                    worst = (d, mid, y);
                }
            }
        }
    }
    worst
}

#[test]
fn the_surface_between_the_benchmark_slices_follows_them() {
    let (m, _, _, xs) = benchmark();
    let xs: Vec<f64> = xs
        .into_iter()
        .filter(|&x| (-1.0..2.3).contains(&x))
        .collect();
    // Where CONTACT's spline surface lifts the wheel by 2-6 mm (a body appearing at 0-170 mm,
    // the wing rail ending at 1.05-1.15 m, the nose's second leg ending at 1.71-1.73 m), and
    // everywhere else but one stretch, the running top half-way between two slices stays
    // between the two slices' tops at the same y within 0.04 mm (measured 0.039 mm at 643 mm).
    let outside: Vec<(f64, f64, f64)> = xs
        .windows(2)
        .filter(|w| w[1] <= -0.45 || w[0] >= -0.09)
        .map(|w| worst_departure(&m, w))
        .collect();
    let (d, x, y) = outside
        .iter()
        .copied()
        .fold((0.0, 0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    assert!(
        d < 0.04e-3,
        "{:.4} mm at x = {:.1} mm, y = {:.1} mm",
        d * 1e3,
        x * 1e3,
        y * 1e3
    );
    // From -0.45 to -0.09 m the wing's gauge face flares at 1:9.25 while a kink of its top,
    // 34 mm from the rail centre (y = 69 mm), keeps its place: the points, corresponding by
    // chord length from the gauge point, slide 3.3 mm past it per slice and cut it by up to
    // 0.18 mm half-way between slices (measured 0.177 mm at -135 mm; docs/geometry.md 10).
    let (d, x, y) = worst_departure(&m, &xs);
    assert!(
        d < 0.18e-3,
        "{:.4} mm at x = {:.1} mm, y = {:.1} mm",
        d * 1e3,
        x * 1e3,
        y * 1e3
    );
    assert!(
        (-0.45..-0.09).contains(&x) && (0.066..0.071).contains(&y),
        "{x} {y}"
    );
}

fn benchmark_set(datum: LateralDatum) -> (crate::profile::slices::SliceSet, Read) {
    let p = std::path::Path::new(crate::REPO_ROOT).join("profiles/measured/uk_crossing.slcs");
    let opts = SliceReadOptions {
        datum,
        whole_crossing: true,
        ..SliceReadOptions::default()
    };
    read_slice_set(&p, &opts).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_misplaced_slice_or_a_set_of_one_rail_is_refused_and_a_wrong_datum_warned() {
    // Slice 30 (wing rail alone) moved 200 mm to the field side: beside every body of its
    // neighbour; named with its position and file.
    let (mut set, _) = benchmark_set(LateralDatum::Detect);
    let s = &mut set.slices[29];
    s.profile = s.profile.translated(0.2, 0.0);
    let e = nose_and_wing(set).unwrap_err().to_string();
    assert!(
        e.contains("uk_crossing")
            && e.contains("slice 30 (x = -431.430 mm, 'Crossing_30')")
            && e.contains("lies beside every body of its neighbour"),
        "{e}"
    );
    // A set of one rail head (the benchmark's slices before the nose tip: the wing rail alone,
    // as a check rail's or a stock rail's set would be): no slice holds both rails.
    let (set, _) = benchmark_set(LateralDatum::Detect);
    let mut one = set.clone();
    one.slices.retain(|s| s.x < 0.1);
    let e = nose_and_wing(one).unwrap_err().to_string();
    assert!(
        e.contains("no slice holds both the nose and the wing rail") && e.contains("`body`"),
        "{e}"
    );
    // The files' own frame given as the datum: the plain end slices' gauge point is then
    // 35.0 mm off y = 0, which the report says.
    let (_, read) = benchmark_set(LateralDatum::AsInFile);
    let w = read.warning.expect("a warning");
    assert!(
        w.contains("slice 1 (x = -75000.000 mm, 'uk_crossing/Crossing_1.txt')")
            && w.contains("-35.0 mm instead of 0"),
        "{w}"
    );
}
