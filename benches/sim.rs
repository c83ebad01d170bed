//! Speed of the moving-track simulation: the standard passage (45 m at 140 km/h, 5 kHz output,
//! full contact) per vehicle configuration on a prepared design, and the preparation of a
//! design (rail tables, model, static equilibrium). Run with `cargo bench --bench sim`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use frogbench_study::session::{Session, VehicleKind};
use std::path::Path;
use std::time::Duration;

fn passage(c: &mut Criterion) {
    let mut g = c.benchmark_group("standard passage");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    for model in VehicleKind::ALL {
        let mut s = Session::default_session();
        s.vehicle.model = model;
        let p = frogbench_study::run::inputs::prepare(&s, Path::new(".")).unwrap();
        g.bench_function(model.name(), |b| b.iter(|| black_box(p.run().unwrap())));
    }
    g.finish();
}

fn prepare(c: &mut Criterion) {
    let mut g = c.benchmark_group("prepare design");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    let s = Session::default_session();
    g.bench_function("wheelset", |b| {
        b.iter(|| frogbench_study::run::inputs::prepare(black_box(&s), Path::new(".")).unwrap())
    });
    g.finish();
}

criterion_group!(benches, passage, prepare);
criterion_main!(benches);
