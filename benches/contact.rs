//! Timing of the contact kernels: Hertz from curvatures and load, the Kalker lookup, FASTSIM on
//! the default 20 x 20 grid, and the whole evaluation of one wheel (search, normal problem by
//! each model, creep forces) on one and on two patches. Run with `cargo bench --bench contact`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use frogbench_models::contact::{
    fastsim, kalker_coefficients, Creepage, Curvatures, FastsimOptions, Flexibilities, HertzPatch,
    MaterialPair, TractionBound,
};

fn bench(c: &mut Criterion) {
    let mat = MaterialPair::steel();
    // Wheel r = 0.46 m, flat laterally, on a 0.3 m rail crown, 80 kN.
    let curv = Curvatures::from_radii(0.46, f64::INFINITY, 0.3, f64::INFINITY).unwrap();
    c.bench_function("hertz_patch_from_curvatures", |b| {
        b.iter(|| HertzPatch::new(black_box(curv), &mat, black_box(8e4)).unwrap())
    });
    let flange = Curvatures::new(1.087, 40.0).unwrap();
    c.bench_function("hertz_patch_flange_root_b_over_a_37", |b| {
        b.iter(|| HertzPatch::new(black_box(flange), &mat, black_box(8e4)).unwrap())
    });
    let p = HertzPatch::new(curv, &mat, 8e4).unwrap();
    c.bench_function("kalker_coefficients", |b| {
        b.iter(|| kalker_coefficients(black_box(p.a / p.b), black_box(0.28)).unwrap())
    });
    let flex = Flexibilities::new(p.a, p.b, &mat).unwrap();
    let creep = Creepage::new(1e-3, -5e-4, 0.2).unwrap();
    for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
        let opts = FastsimOptions {
            bound,
            ..FastsimOptions::default()
        };
        c.bench_function(&format!("fastsim_20x20_{bound:?}"), |b| {
            b.iter(|| fastsim(p.a, p.b, p.load, 0.35, &flex, black_box(&creep), &opts).unwrap())
        });
    }
}

/// The whole evaluation of one wheel on the crossing in the transition zone, where the wheel
/// touches wing and nose at once: search on both bodies, Hertz and FASTSIM on each patch.
fn full_evaluation(c: &mut Criterion) {
    use frogbench_models::contact::model::ContactModel;
    use frogbench_models::contact::search::WheelPlacement;
    use frogbench_models::contact::search::{search, SearchSettings, SurfaceTable, DEFAULT_GRID};
    use frogbench_models::contact::wheel_rail::WheelRailContact;
    use frogbench_models::contact::WheelsetKinematics;
    use frogbench_study::session::Session;

    let s = Session::default_session();
    let base = std::path::Path::new(".");
    let wheel = SurfaceTable::from_profile(
        &frogbench_study::run::inputs::wheel_profile(&s, base).unwrap(),
        DEFAULT_GRID,
    );
    let geo = frogbench_study::run::inputs::crossing_geometry(&s, base).unwrap();
    let mut model = WheelRailContact::new(wheel, 0.46, 0.4, 0.7175);
    model.model = ContactModel::Hertz;
    let kin = WheelsetKinematics::straight(38.9, 0.46);
    // Find a position in the transition with two loaded patches (scan 250..450 mm).
    let mut found = None;
    for k in 0..200 {
        let x = 0.25 + k as f64 * 1e-3;
        let tables: Vec<SurfaceTable> = geo
            .bodies_at(x)
            .iter()
            .map(|b| SurfaceTable::from_profile(&b.profile, DEFAULT_GRID))
            .collect();
        let refs: Vec<&SurfaceTable> = tables.iter().collect();
        let at = WheelPlacement {
            y: 0.0325,
            z: 0.0,
            roll: 0.0,
        };
        let Ok(z) = model.height_for_load(at, &refs, 89e3) else {
            continue;
        };
        let (mut sc, mut out) = (Vec::new(), Vec::new());
        let at = WheelPlacement { z, ..at };
        model.evaluate(at, &refs, &kin, &mut sc, &mut out).unwrap();
        if out.len() == 2 {
            found = Some((tables, at));
            break;
        }
    }
    let (tables, at) = found.expect("a two-patch position in the transition");
    let refs: Vec<&SurfaceTable> = tables.iter().collect();
    let (mut sc, mut out) = (Vec::new(), Vec::new());
    c.bench_function("contact_search_two_bodies", |b| {
        b.iter(|| {
            search(
                &model.wheel,
                black_box(at),
                &refs,
                &SearchSettings::default(),
                &mut sc,
            );
            sc.len()
        })
    });
    let plain = [refs[1]];
    let at_plain = WheelPlacement {
        y: at.y,
        z: model.height_for_load(at, &plain, 89e3).unwrap(),
        roll: 0.0,
    };
    // Nominal rolling with a longitudinal creepage: FASTSIM runs on every patch.
    let kin = WheelsetKinematics {
        angular_speed: Some(38.9 / 0.46 * (1.0 - 2e-3)),
        ..kin
    };
    for m in ContactModel::ALL {
        model.model = m;
        c.bench_function(
            &format!(
                "contact_full_evaluation_two_bodies_two_patches_{}",
                m.name()
            ),
            |b| {
                b.iter(|| {
                    model
                        .evaluate(black_box(at), &refs, &kin, &mut sc, &mut out)
                        .unwrap();
                    out.len()
                })
            },
        );
        c.bench_function(
            &format!("contact_full_evaluation_one_body_one_patch_{}", m.name()),
            |b| {
                b.iter(|| {
                    model
                        .evaluate(black_box(at_plain), &plain, &kin, &mut sc, &mut out)
                        .unwrap();
                    out.len()
                })
            },
        );
    }
}

criterion_group!(benches, bench, full_evaluation);
criterion_main!(benches);
