//! Cost of the crossing geometry: building a crossing from its design, and `bodies_at` in
//! each zone (it is called for every time step of a simulation).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use frogbench_engine::geometry::{reference_design, Crossing, CrossingGeometry};

fn build(c: &mut Criterion) {
    for name in ["ref_1in15_bspline", "ref_1in15_semi_ellipse"] {
        let d = reference_design(name).unwrap();
        c.bench_function(&format!("Crossing::new {name}"), |b| {
            b.iter(|| Crossing::new(black_box(&d)).unwrap())
        });
    }
}

fn bodies(c: &mut Criterion) {
    for name in ["ref_1in15_bspline", "ref_1in15_semi_ellipse"] {
        let cr = Crossing::new(&reference_design(name).unwrap()).unwrap();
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

criterion_group!(benches, build, bodies);
criterion_main!(benches);
