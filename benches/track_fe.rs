//! The FE track model's reference passage (Paper B: 54E1 1:9 crossing, ICE-like locomotive at
//! 140 km/h, 0.61 s simulated over 50 m of track, dt = 1e-4 s) from scratch, and the re-run
//! after one pad edit on a kept `Simulator` (symbolic factorisation reused).

use criterion::{criterion_group, criterion_main, Criterion};
use frogbench_models::track::fe::{simulate, FeVehicle, OneWheel, Simulator};
use frogbench_study::data::fe_case::load_case;
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("profiles/tracks/fe_1in9_paper_b.toml");
    let case = load_case(&path).expect("reference case");
    let (model, vehicle, trajectory, settings) = (
        case.model.clone(),
        case.vehicle.expect("vehicle"),
        case.trajectory.expect("trajectory"),
        case.settings.expect("run settings"),
    );
    c.bench_function("fe_reference_passage", |b| {
        b.iter(|| black_box(simulate(&model, &vehicle, &trajectory, &settings).expect("run")))
    });
    let mut sim = Simulator::new(&model, settings.time_step, settings.newmark).expect("simulator");
    sim.run(&vehicle, &trajectory, &settings).expect("run");
    let k = model.nearest_support(0.3).expect("support");
    let mut edited = model.clone();
    let mut flip = false;
    c.bench_function("fe_rerun_after_pad_edit", |b| {
        b.iter(|| {
            flip = !flip;
            edited.supports[k].pad.stiffness = if flip { 150e6 } else { 3032e6 };
            sim.set_model(&edited).expect("edit");
            black_box(sim.run(&vehicle, &trajectory, &settings).expect("run"))
        })
    });
    let wheel = FeVehicle::OneWheel(OneWheel {
        unsprung_mass: 1000.0,
        static_load: 82e3,
        hertz_constant: 9.3e10,
    });
    let mut s1 = settings.clone();
    s1.leading_wheel_start_x = -5.0;
    s1.duration = 0.3;
    c.bench_function("fe_one_wheel_passage_0p3s", |b| {
        b.iter(|| black_box(simulate(&model, &wheel, &trajectory, &s1).expect("run")))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
