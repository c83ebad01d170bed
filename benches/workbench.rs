//! From key press to updated objectives: an edit action through `app::update`, the runs it
//! asks for, and the results fed back until the objectives are updated (default session).
//!
//! - `key_to_objectives/one_thread`, `/all_cores`: the quasi-static model on the fast grid
//!   (every 5 mm from -300 to 1200 mm). Target: < 150 ms.
//! - `key_to_objectives/dynamic_fast`: the moving-track passage in the workbench's fast
//!   configuration (`run::dynamic`: the wheelset from 3 m before the crossing zone to 1.5 m
//!   after it), with its damage indices and dynamic constraints. Target: < 150 ms.
//! - `key_to_objectives/dynamic_fast_vehicle`: the same with the full vehicle (two bogies,
//!   four wheelsets; `vehicle.model = "vehicle"`). Target (speed issue of the live re-run):
//!   <= 50 ms.
//! - `key_to_objectives/dynamic_full`: the same over the session's whole passage (-15 m to
//!   +30 m), for comparison.
//! - `key_to_objectives/fe_sleeper`: a pad edit of one FE sleeper and the FE track passage
//!   (the factorised track reused), up to the FE objective.
//!
//! Run with `cargo bench --bench workbench`.

use criterion::{criterion_group, criterion_main, Criterion};
use frogbench::app::{update, Action, App, Effect};
use frogbench_study::run::dynamic::MovingTrack;
use frogbench_study::run::fe::FeRunner;
use frogbench_study::run::quasi_static::QuasiStatic;
use frogbench_study::run::{Models, RunModel};
use frogbench_study::session::Session;
use std::path::PathBuf;
use std::sync::Arc;

/// Applies `action` and runs whatever it asks for, like the workers would.
fn press(app: &mut App, model: &dyn RunModel, fe: &mut FeRunner, action: Action) {
    let mut fx = update(app, action);
    while let Some(e) = fx.pop() {
        let design =
            |generation, r: &frogbench_study::run::RunRequest, reference| Action::RunFinished {
                generation,
                reference,
                result: model.run(r).map(Arc::new).map_err(|e| e.to_string()),
                ms: 0,
            };
        let a = match e {
            Effect::Run(g, r) => design(g, &r, false),
            Effect::RunReference(g, r) => design(g, &r, true),
            Effect::RunFe(g, r) => fe_done(fe, g, &r, false),
            Effect::RunFeReference(g, r) => fe_done(fe, g, &r, true),
            _ => continue,
        };
        fx.extend(update(app, a));
    }
}

/// One fine step of the selected value, alternately up and down, with the runs it asks for.
fn step(app: &mut App, model: &dyn RunModel, fe: &mut FeRunner, up: &mut bool) {
    press(
        app,
        model,
        fe,
        Action::Step {
            up: *up,
            coarse: false,
        },
    );
    *up = !*up;
}

fn fe_done(
    fe: &mut FeRunner,
    generation: u64,
    r: &frogbench_study::run::fe::FeRequest,
    reference: bool,
) -> Action {
    Action::FeRunFinished {
        generation,
        reference,
        result: fe.run(r).map(Arc::new),
        ms: 0,
    }
}

fn ready(model: &dyn RunModel, fe: &mut FeRunner, dynamic: bool) -> App {
    ready_on(Session::default_session(), model, fe, dynamic)
}

fn ready_on(session: Session, model: &dyn RunModel, fe: &mut FeRunner, dynamic: bool) -> App {
    let mut app = App::new(session, None, PathBuf::from("target/bench"));
    press(&mut app, model, fe, Action::Start);
    if dynamic {
        press(&mut app, model, fe, Action::ToggleModel);
    }
    app
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("key_to_objectives");
    g.sample_size(20);
    let mut fe = FeRunner::default();
    for threads in [1, 0] {
        let model = QuasiStatic::with_threads(threads);
        let mut app = ready(&model, &mut fe, false);
        let mut up = true;
        let name = if threads == 1 {
            "one_thread"
        } else {
            "all_cores"
        };
        g.bench_function(name, |b| {
            b.iter(|| {
                step(&mut app, &model, &mut fe, &mut up);
                assert!(!app.result_is_stale() && !app.objectives.is_empty());
            })
        });
    }
    let models = Models {
        quasi_static: QuasiStatic::default(),
        dynamic: MovingTrack::new(true),
    };
    let mut app = ready(&models, &mut fe, true);
    let mut up = true;
    g.bench_function("dynamic_fast", |b| {
        b.iter(|| {
            step(&mut app, &models, &mut fe, &mut up);
            assert!(!app.result_is_stale());
            assert_eq!(app.result.as_ref().map(|r| r.model), Some("dynamic"));
        })
    });
    let mut vehicle = Session::default_session();
    vehicle.vehicle.model = frogbench_models::vehicle::VehicleKind::Vehicle;
    let mut app = ready_on(vehicle, &models, &mut fe, true);
    g.bench_function("dynamic_fast_vehicle", |b| {
        b.iter(|| {
            step(&mut app, &models, &mut fe, &mut up);
            assert!(!app.result_is_stale());
            assert_eq!(app.result.as_ref().map(|r| r.model), Some("dynamic"));
        })
    });
    // The measured S&C benchmark crossing (sessions/uk_crossing.toml, 148 slices): the
    // quasi-static re-run of a session that simulates a measured crossing.
    let path = PathBuf::from("sessions/uk_crossing.toml");
    let uk = frogbench_study::session::Session::load(&path)
        .expect("sessions/uk_crossing.toml")
        .session;
    let model = QuasiStatic::with_threads(1);
    let mut app = App::new(uk, Some(path), PathBuf::from("target/bench"));
    press(&mut app, &model, &mut fe, Action::Start);
    g.bench_function("benchmark_crossing_one_thread", |b| {
        b.iter(|| {
            step(&mut app, &model, &mut fe, &mut up);
            assert!(!app.result_is_stale() && !app.objectives.is_empty());
        })
    });
    // The same with the whole passage of the session (x_start .. x_end), for comparison.
    let full = Models {
        quasi_static: QuasiStatic::default(),
        dynamic: MovingTrack::new(false),
    };
    let mut app = ready(&full, &mut fe, true);
    g.bench_function("dynamic_full", |b| {
        b.iter(|| {
            step(&mut app, &full, &mut fe, &mut up);
            assert!(!app.result_is_stale());
        })
    });
    // The FE sleeper table: sleeper 5's pad, fine steps.
    let mut app = ready(&models, &mut fe, false);
    press(&mut app, &models, &mut fe, Action::GoView(1));
    app.selected = app.fields().len() + 4;
    g.bench_function("fe_sleeper", |b| {
        b.iter(|| {
            step(&mut app, &models, &mut fe, &mut up);
            assert!(!app.fe.is_stale() && app.fe.objective().is_some());
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
