//! What the workbench says about what it does: where an optimisation starts, what an export
//! names.

use super::tests::{app, key};
use super::*;
use frogbench_study::design::NoseSection;
use frogbench_study::problems::{ProblemKind, StartFrom};

fn set_h_t(a: &mut App, h: f64, t: f64) {
    if let NoseSection::BSpline { h_mm, t_mm, .. } = &mut a.session_mut().crossing.nose {
        (*h_mm, *t_mm) = (h, t);
    }
}

fn started(fx: &[Effect]) -> &frogbench_study::problems::OptimiseRequest {
    fx.iter()
        .find_map(|e| match e {
            Effect::StartOptimisation(r) => Some(r.as_ref()),
            _ => None,
        })
        .expect("a start effect")
}

#[test]
fn the_optimisation_starts_from_the_sessions_design_and_f_switches_to_the_reference() {
    let mut a = app();
    set_h_t(&mut a, 8.5, 1.5);
    assert_eq!(a.optim.start_from, StartFrom::Design);
    let label = views::start_label(&a);
    assert!(
        label.starts_with("from the session's design: h 8.5 t 1.5 lambda 0.333"),
        "{label}"
    );
    key(&mut a, Key::ch('3'));
    key(&mut a, Key::ch('f'));
    assert_eq!(a.optim.start_from, StartFrom::Reference);
    assert_eq!(
        views::start_label(&a),
        "from the reference ref_1in15_bspline"
    );
    let (_, said) = a.message.clone().unwrap();
    assert!(
        said.contains("from the reference ref_1in15_bspline"),
        "{said}"
    );
    let fx = key(&mut a, Key::ch('g'));
    let req = started(&fx);
    assert_eq!(req.start_from, StartFrom::Reference);
    assert!(!req.starts_from_design());
    key(&mut a, Key::ch('g')); // stop
    update(&mut a, Action::OptimisationFinished(Err("stopped".into())));
    key(&mut a, Key::ch('f'));
    let fx = key(&mut a, Key::ch('g'));
    let req = started(&fx);
    assert!(req.starts_from_design(), "{:?}", req.start_from);
    // Problem IV has no point for the nose: it says where it really starts.
    a.optim.running = None;
    a.optim.problem = ProblemKind::Elasticity;
    assert_eq!(
        views::start_label(&a),
        "from the unedited FE case (reference)"
    );
}
