//! Tests of the FE track's wheel input from the crossing model (`track.fe_wheel_input`).

use super::wheel_input::{describe, design_base, KinematicSetup, STEP_M};
use crate::design::{reference_design, NoseSection};
use crate::run::fe::{FeRequest, FeRunner};
use crate::run::inputs::fe_case;
use crate::session::{FeWheelInput, Session};
use crate::track::fe::{simulate, TrajectoryBase};
use crate::units::to_kn;
use std::path::Path;

/// The default session with the 1:9 B-spline design of the built-in FE case.
fn session_1in9(input: FeWheelInput) -> Session {
    let mut s = Session::default_session();
    s.crossing = reference_design("ref_1in9_bspline").unwrap();
    s.track.fe_wheel_input = input;
    s
}

fn tabulated(b: &TrajectoryBase) -> (&[f64], &[f64]) {
    match b {
        TrajectoryBase::Tabulated { x, z } => (x, z),
        other => panic!("expected a tabulated trajectory, got {other:?}"),
    }
}

#[test]
fn the_reference_case_file_is_the_design_input_of_its_1in9_design() {
    // profiles/tracks/wheel_1in9_bspline_kinematic.csv was written by `contact sweep
    // --x-sweep=-2000:2500:5` on this design with 5 decimals in mm, minus the plain value also
    // rounded to 5 decimals: the design input computed now must give the same heights at every
    // row within those two roundings (1e-8 m, with a margin 1.2e-8 m). A change of
    // the 1:9 design or of the contact search that is not carried into the file fails here.
    let s = session_1in9(FeWheelInput::Design);
    let b = design_base(&s, Path::new(".")).unwrap();
    let (x, z) = tabulated(&b);
    let file = include_str!("../../../../profiles/tracks/wheel_1in9_bspline_kinematic.csv");
    // The file's zero is the wheel on the closure rail at -2 m, the design input's the wheel
    // on the plain rail's own table: the two differ by the tables' discretisation only
    // (measured 4.1e-8 m), far below anything the FE track resolves.
    let index = |xm: f64| crate::num::round_index(((xm - x[0]) / STEP_M).round(), x.len() - 1);
    let offset = z[index(-2.0)];
    assert!(offset.abs() < 1e-7, "{offset}");
    let mut rows = 0;
    for line in file.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let (xm, zm) = line.split_once(',').unwrap();
        let (xf, zf) = (
            xm.parse::<f64>().unwrap() * 1e-3,
            zm.parse::<f64>().unwrap() * 1e-3,
        );
        let k = index(xf);
        assert!((x[k] - xf).abs() < 1e-12, "{} {}", x[k], xf);
        assert!(
            (z[k] - offset - zf).abs() < 1.2e-8,
            "x {xf} m: {} against {zf} m",
            z[k]
        );
        rows += 1;
    }
    assert_eq!(rows, 901);
    // Plain track before the crossing is the zero (to the offset above); the lowest point is in the transition
    // zone (docs/track_fe.md: 2.89 mm at 0.230 m).
    assert!(z[0].abs() < 1e-7, "{}", z[0]);
    let (i, zmin) = z.iter().enumerate().fold(
        (0, f64::INFINITY),
        |a, (i, &v)| if v < a.1 { (i, v) } else { a },
    );
    assert!((zmin + 2.891e-3).abs() < 1e-5, "{zmin}");
    assert!((x[i] - 0.230).abs() < 1e-9, "{}", x[i]);
}

#[test]
fn design_input_of_the_1in9_design_reproduces_the_reference_passage() {
    // The built-in case drives the wheel with the file above; "design" computes the same
    // trajectory live, so the passage agrees to the file's rounding (P1 383.6 kN;
    // `frogbench track simulate`, 2026-12-24: 383.627 live against 383.626 kN from the file).
    let base = Path::new(".");
    let run = |s: &Session| {
        let c = fe_case(s, base).unwrap();
        simulate(
            &c.model,
            c.vehicle.as_ref().unwrap(),
            c.trajectory.as_ref().unwrap(),
            c.settings.as_ref().unwrap(),
        )
        .unwrap()
    };
    let case = run(&session_1in9(FeWheelInput::Case));
    let design = run(&session_1in9(FeWheelInput::Design));
    assert!(
        (to_kn(case.p1) - to_kn(design.p1)).abs() < 1e-3 * to_kn(case.p1),
        "{} {}",
        to_kn(case.p1),
        to_kn(design.p1)
    );
    assert!((to_kn(case.fbl) - to_kn(design.fbl)).abs() < 1e-3 * to_kn(case.fbl));
    assert!((case.contact_loss - design.contact_loss).abs() < 1e-3);
}

#[test]
fn the_runner_follows_the_design_and_says_which_wheel_it_uses() {
    // The default 1:15 session with "design": a higher nose at III (h 9 -> 12 mm) moves the
    // wheel's transfer and so the FE forces; the case input ignores the design.
    let mut s = Session::default_session();
    s.track.fe_wheel_input = FeWheelInput::Design;
    let req = |s: &Session, _generation: u64| FeRequest {
        session: s.clone().into(),
        base: ".".into(),
    };
    let mut runner = FeRunner::default();
    let before = runner.run(&req(&s, 1)).unwrap();
    let mut higher = s.clone();
    match &mut higher.crossing.nose {
        NoseSection::BSpline { h_mm, .. } => *h_mm = 12.0,
        other => panic!("the default session has a B-spline nose, got {other:?}"),
    }
    let after = runner.run(&req(&higher, 2)).unwrap();
    assert!(
        (to_kn(after.p1) - to_kn(before.p1)).abs() > 1.0,
        "{} {}",
        to_kn(after.p1),
        to_kn(before.p1)
    );
    let mut case_input = higher.clone();
    case_input.track.fe_wheel_input = FeWheelInput::Case;
    let case = runner.run(&req(&case_input, 3)).unwrap();
    let reference = FeRunner::default()
        .run(&req(&Session::default_session(), 4))
        .unwrap();
    assert_eq!(to_kn(case.p1), to_kn(reference.p1));
    let c = fe_case(&s, Path::new(".")).unwrap();
    let said = describe(&s, c.trajectory.as_ref());
    assert!(
        said.starts_with("design 'ref_1in15_bspline' via the crossing model"),
        "{said}"
    );
    assert!(said.ends_with("averaged over 15 mm"), "{said}");
    let said = describe(&case_input, c.trajectory.as_ref());
    assert!(
        said.starts_with("the FE case's trajectory (tabulated)"),
        "{said}"
    );
}

#[test]
fn a_wheel_input_the_session_cannot_give_names_the_key() {
    // A rail profile file that does not exist: the design trajectory cannot be computed and
    // the error names the key of the wheel input and the failing profile key.
    let mut s = Session::default_session();
    s.track.fe_wheel_input = FeWheelInput::Design;
    s.profiles.rail.library = None;
    s.profiles.rail.path = Some("no_such_rail.txt".into());
    let e = fe_case(&s, Path::new(".")).unwrap_err().to_string();
    assert!(e.contains("track.fe_wheel_input"), "{e}");
    assert!(e.contains("profiles.rail"), "{e}");
    // The wheel sweep works for the setup of a session directly as well.
    let ok = KinematicSetup::of_session(&Session::default_session(), Path::new(".")).unwrap();
    assert!(ok.plain_height(0.0).is_some());
    // An unknown value of the key is refused by the session reader, naming it.
    let text = Session::default_session()
        .to_toml()
        .unwrap()
        .replace("fe_wheel_input = \"case\"", "fe_wheel_input = \"wing\"");
    assert!(text.contains("\"wing\""));
    let e = Session::parse(&text, "s.toml").unwrap_err().to_string();
    assert!(e.contains("fe_wheel_input"), "{e}");
}
