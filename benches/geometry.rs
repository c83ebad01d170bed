//! Cost of the crossing geometry: building a crossing from its design (resolved and built), and `bodies_at` in
//! each zone (it is called for every time step of a simulation); loading a 150-slice measured
//! crossing (target <= 200 ms) and `bodies_at` on it.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use frogbench_models::geometry::{
    nose_and_wing, BodyKind, CrossingGeometry, MeasuredCrossing, MeasuredSource,
};
use frogbench_study::design::reference_design;
use frogbench_study::profile_io::measured::{read_slice_set, LateralDatum, SliceReadOptions};
use frogbench_study::profile_io::{read_slcs, ReadOptions};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn build(c: &mut Criterion) {
    for name in ["ref_1in15_bspline", "ref_1in15_semi_ellipse"] {
        let d = reference_design(name).unwrap();
        c.bench_function(&format!("Crossing::new {name}"), |b| {
            b.iter(|| black_box(&d).crossing().unwrap())
        });
    }
}

fn bodies(c: &mut Criterion) {
    for name in ["ref_1in15_bspline", "ref_1in15_semi_ellipse"] {
        let cr = reference_design(name).unwrap().crossing().unwrap();
        for (zone, x) in [
            ("closure", -1.0),
            ("throat", -0.3),
            ("nose tip", 0.05),
            ("nose", 0.45),
            ("nose blend", 0.9),
            ("plain", 1.5),
        ] {
            c.bench_function(&format!("bodies_at {name} {zone}"), |b| {
                b.iter(|| cr.bodies_at(black_box(x)))
            });
        }
        // A passage from before the knuckle to beyond the nose, a section every 0.25 mm.
        c.bench_function(&format!("bodies_at {name} sweep 2 m / 0.25 mm"), |b| {
            b.iter(|| {
                let mut n = 0;
                for i in 0..8000 {
                    n += cr.bodies_at(-0.8 + i as f64 * 0.25e-3).len();
                }
                n
            })
        });
    }
}

/// Writes a 150-slice folder set (metres, z down, y = 0 at a rail centre 36 mm outside the
/// gauge point, no features) made from the testbank's cross+wing.slcs: 20 slices 1 m apart
/// from -20 m, 100 slices 10 mm apart from TP, 30 slices 1 m apart from 1 m.
fn measured_folder() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let set = read_slcs(
        root.join("profiles/measured/cross+wing.slcs"),
        &ReadOptions::default(),
    )
    .unwrap();
    let whole = MeasuredCrossing::new(vec![MeasuredSource {
        kind: BodyKind::NoseRail,
        part_kinds: vec![],
        anchored: false,
        set,
    }])
    .unwrap();
    let xs: Vec<f64> = (0..20)
        .map(|i| -20.0 + i as f64)
        .chain((0..100).map(|i| i as f64 * 0.01))
        .chain((0..30).map(|i| 1.0 + i as f64))
        .collect();
    let dir = std::env::temp_dir().join(format!("frogbench-bench-measured-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rows = String::from("x_mm,file\n");
    for (k, &x) in xs.iter().enumerate() {
        let b = whole.bodies_at(x);
        let mut t = String::new();
        for p in b[0].profile.points() {
            let _ = writeln!(t, "{:.9} {:.9}", p[0] - 0.036, -p[1]);
        }
        let name = format!("s{k:03}.txt");
        std::fs::write(dir.join(&name), t).unwrap();
        let _ = writeln!(rows, "{:.3},{name}", x * 1e3);
    }
    std::fs::write(dir.join("positions.csv"), rows).unwrap();
    dir
}

fn measured(c: &mut Criterion) {
    let dir = measured_folder();
    let opts = SliceReadOptions {
        datum: LateralDatum::RailCentre { half_width: 0.036 },
        whole_crossing: true,
        ..SliceReadOptions::default()
    };
    let load = || {
        let (set, _) = read_slice_set(&dir, &opts).unwrap();
        MeasuredCrossing::new(vec![nose_and_wing(set).unwrap().0]).unwrap()
    };
    c.bench_function("measured 150 slices: read, split, build", |b| b.iter(load));
    let m = load();
    c.bench_function("measured bodies_at nose 0.305 m", |b| {
        b.iter(|| m.bodies_at(black_box(0.305)))
    });
    let _ = std::fs::remove_dir_all(&dir);
    // The S&C benchmark crossing as the field delivers it (148 slices, m, z down, one-head
    // slices, datum detected): read, split and build.
    let uk = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("profiles/measured/uk_crossing.slcs");
    let detect = SliceReadOptions {
        datum: LateralDatum::Detect,
        whole_crossing: true,
        ..SliceReadOptions::default()
    };
    c.bench_function("benchmark crossing 148 slices: read, split, build", |b| {
        b.iter(|| {
            let (set, _) = read_slice_set(&uk, &detect).unwrap();
            MeasuredCrossing::new(vec![nose_and_wing(set).unwrap().0]).unwrap()
        })
    });
}

/// The grinding plan (target <= 20 ms, live in the workbench): the reference design
/// against its own slice export every 20 mm (read as a measured crossing), default settings
/// (sections every 10 mm over 0-1050 mm, lateral grid 0.1 mm), and the same after a design edit
/// (a new crossing and its plan: what the workbench does on a key press).
fn grind(c: &mut Criterion) {
    use frogbench_study::export::slcs::as_measured;
    use frogbench_study::grinding::{grinding_plan, GrindSettings};
    let d = reference_design("ref_1in15_bspline").unwrap();
    let cr = d.crossing().unwrap();
    let xs: Vec<f64> = (-31..=60).map(|k| k as f64 * 0.02).collect();
    let m = as_measured(&cr, &xs).unwrap();
    let s = GrindSettings::default();
    c.bench_function("grinding_plan default settings", |b| {
        b.iter(|| grinding_plan(black_box(&cr), &m, &s).unwrap())
    });
    c.bench_function("grinding_plan after a design edit", |b| {
        b.iter(|| {
            let c2 = black_box(&d).crossing().unwrap();
            grinding_plan(&c2, &m, &s).unwrap()
        })
    });
}

criterion_group!(benches, build, bodies, measured, grind);
criterion_main!(benches);
