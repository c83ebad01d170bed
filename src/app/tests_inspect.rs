//! The chart inspector as pure functions: a cursor along the result's x samples, the values
//! under it, the table of every sample.

use super::tests::{app, key, result_of};
use super::*;
use frogbench_models::geometry::BodyKind;
use frogbench_study::run::BodySeries;

fn with_result(a: &mut App) {
    let n = 3;
    let mut nose = BodySeries::empty(BodyKind::NoseRail, n, true);
    nose.normal_force = vec![f64::NAN, 5e4, 9e4];
    nose.pressure = vec![f64::NAN, 1e9, 2e9];
    nose.t_gamma = Some(vec![f64::NAN, 40.0, 120.0]);
    nose.contact_y = vec![f64::NAN, 0.003, 0.004];
    let mut wing = BodySeries::empty(BodyKind::WingRail, n, true);
    wing.normal_force = vec![8e4, 4e4, f64::NAN];
    wing.pressure = vec![1.5e9, 0.5e9, f64::NAN];
    wing.t_gamma = Some(vec![30.0, 20.0, f64::NAN]);
    wing.contact_y = vec![0.06, 0.05, f64::NAN];
    a.result = Some(result_of(vec![0.2, 0.3, 0.4], vec![nose, wing]));
    a.result_generation = a.generation;
}

#[test]
fn the_inspector_reads_the_values_under_its_cursor_and_lists_every_sample() {
    let mut a = app();
    // Without a result it says so.
    key(&mut a, Key::ch('i'));
    assert!(a.inspect.is_none());
    assert!(a.message.clone().unwrap().1.contains("no result"));
    with_result(&mut a);
    key(&mut a, Key::ch('i'));
    // It opens at the impact (the largest pressure: x = 400 mm).
    assert_eq!(a.inspect.map(|i| i.index), Some(2));
    let s = inspect::sample(&a, 2).unwrap();
    assert_eq!(s.x_mm, 400.0);
    assert_eq!(s.bodies.len(), 1);
    assert_eq!(s.bodies[0].s_mpa, Some(2000.0));
    assert_eq!(s.bodies[0].force_kn, Some(90.0));
    assert_eq!(s.w_sum_n, Some(120.0));
    // Left moves the cursor (not the selected field's value), clamped at the ends.
    let h = a.session.crossing.clone();
    key(&mut a, Key::plain(KeyCode::Left));
    assert_eq!(a.session.crossing, h);
    let s = inspect::sample(&a, a.inspect.unwrap().index).unwrap();
    assert_eq!(s.x_mm, 300.0);
    assert_eq!(s.w_sum_n, Some(60.0), "W summed over nose and wing");
    let line = s.line();
    assert!(
        line.contains("x 300 mm")
            && line.contains("nose S 1000 MPa W 40 N F 50 kN y 3 mm")
            && line.contains("wing S 500 MPa")
            && line.contains("W sum 60 N")
            && line.contains("VDBWN"),
        "{line}"
    );
    key(&mut a, Key::ch('H'));
    assert_eq!(a.inspect.unwrap().index, 0);
    key(&mut a, Key::plain(KeyCode::End));
    assert_eq!(a.inspect.unwrap().index, 2);
    // Enter shows the numbers as a table, again hides it; Esc closes the inspector.
    key(&mut a, Key::plain(KeyCode::Enter));
    assert!(a.inspect.unwrap().table);
    key(&mut a, Key::plain(KeyCode::Enter));
    assert!(!a.inspect.unwrap().table);
    key(&mut a, Key::plain(KeyCode::Esc));
    assert!(a.inspect.is_none());
    // Back to editing: Left steps the field again.
    key(&mut a, Key::plain(KeyCode::Left));
    assert_ne!(a.session.crossing, h);
}
