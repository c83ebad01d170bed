//! Physics tests of the moving-track simulation of a session's design, through the adapter
//! (sources and tolerances in each test).

use super::inputs::{damage_settings, prepare, prepare_with, simulate};
use crate::contact::model::ContactModel;
use crate::damage::{evaluate, Indices};
use crate::design::{reference_design, NoseSection};
use crate::geometry::BodyKind;
use crate::profile::{Profile, ProfileKind};
use crate::session::{
    Direction, FrameKind, IrregularityKind, IrregularitySpec, RailSide, Session, VehicleKind,
};
use crate::sim::series::Channel;
use crate::sim::wheel::SETTLING_TOL_Y;
use crate::sim::{DerailmentReason, Passage};
use std::path::Path;

fn base() -> &'static Path {
    Path::new(".")
}

fn plain(model: VehicleKind, frame: FrameKind) -> Session {
    let mut s = Session::default_session();
    s.vehicle.model = model;
    s.vehicle.frame = frame;
    s.run.x_start_m = -45.0;
    s.run.x_end_m = -40.0;
    s
}

fn indices(s: &Session) -> (Passage, Indices) {
    let p = simulate(s, base()).unwrap();
    let (i, _) = evaluate(&p, &damage_settings(s));
    (p, i)
}

#[test]
fn static_equilibrium_wheel_load_equals_the_static_load() {
    // The start state is the static equilibrium (statics.rs), so on plain track the vertical
    // wheel-rail force of both wheels equals the static load at the start and stays there.
    // Tolerance 0.01 % of 89 kN (8.9 N; measured 0.09 N): the Newton iteration on the contact
    // height converges far below that.
    for (model, frame) in [
        (VehicleKind::Wheelset, FrameKind::Fixed),
        (VehicleKind::Wheelset, FrameKind::Sprung),
        (VehicleKind::Bogie, FrameKind::Fixed),
        (VehicleKind::Vehicle, FrameKind::Fixed),
    ] {
        let s = plain(model, frame);
        let p = simulate(&s, base()).unwrap();
        let q = p.static_wheel_load;
        assert_eq!(q, 89e3);
        for (k, w) in [&p.series.wheel_load, &p.series.opposite_load]
            .iter()
            .enumerate()
        {
            let worst = w.iter().map(|v| (v - q).abs()).fold(0.0, f64::max);
            assert!(worst < 1e-4 * q, "{model:?}/{frame:?} wheel {k}: {worst} N");
        }
    }
}

#[test]
fn plain_track_ideal_alignment_has_no_impact_and_steady_forces() {
    // Ideal plain track: the normal force, the pressure and the lateral position stay constant
    // (within 0.05 %, 1 MPa, 1 micrometre) and only the running rails carry the wheels.
    let s = plain(VehicleKind::Wheelset, FrameKind::Fixed);
    let p = simulate(&s, base()).unwrap();
    let ser = &p.series;
    let c = ser.channel(Channel::ClosureRail);
    let n0 = c.normal_force[0];
    assert!(c.normal_force.iter().all(|n| (n - n0).abs() < 5e-4 * n0));
    let p0 = c.pressure[0];
    assert!(c.pressure.iter().all(|v| (v - p0).abs() < 1e6));
    assert!(ser.wheel_y.iter().all(|y| y.abs() < 1e-6));
    for ch in [Channel::WingRail, Channel::NoseRail, Channel::CheckRail] {
        assert!(
            ser.channel(ch).normal_force.iter().all(|&n| n == 0.0),
            "{ch:?}"
        );
    }
    assert!(p.derailment.is_none());
}

/// A cone of slope `lambda` (no flange), tape-circle convention, 130 mm wide.
fn cone(lambda: f64) -> Profile {
    let pts = (0..=130)
        .map(|i| {
            let y = (i as f64 - 65.0) * 1e-3;
            [y, lambda * y]
        })
        .collect();
    Profile::new("cone", ProfileKind::Wheel, pts, &[]).unwrap()
}

#[test]
fn free_conical_wheelset_runs_with_klingels_wavelength() {
    // Klingel: L = 2 pi sqrt(r0 e0 / lambda) (docs/parameters.md), for a free wheelset (no
    // lateral or yaw suspension) with conical wheels at low speed (36 km/h, where creep
    // dominates inertia). The track shifts 2 mm sideways over 1 m; the wheelset then oscillates
    // about the new centre line. r0 and e0 are read at the simulated contact (the cone touches
    // the rail head where its slope equals the cone's). Measured 16.37 m against 16.42 m;
    // tolerance 1 %.
    let lambda = 0.05;
    let mut s = Session::default_session();
    s.run.x_start_m = -100.0;
    s.run.x_end_m = -45.0;
    s.run.speed_kmh = 36.0;
    let ramp = |rail: RailSide, amplitude_mm: f64| IrregularitySpec {
        kind: IrregularityKind::Ramp,
        rail,
        direction: Direction::Lateral,
        start_m: -97.0,
        end_m: -96.0,
        amplitude_mm,
        wavelength_m: None,
        file: None,
    };
    s.run.irregularities = vec![
        ramp(RailSide::Crossing, 2.0),
        ramp(RailSide::Opposite, -2.0),
    ];
    let mut v = crate::data::vehicle::builtin("virm").unwrap();
    // No longitudinal or lateral primary stiffness or damping.
    v.primary.stiffness[..2].fill(0.0);
    v.primary.damping[..2].fill(0.0);
    let p = prepare_with(&s, base(), &cone(lambda), &v)
        .unwrap()
        .run()
        .unwrap();
    let ser = &p.series;
    let c = ser.channel(Channel::ClosureRail);
    let i0 = ser.len() / 2;
    let e0 = s.track.gauge_mm * 0.5e-3 + c.y_rail[i0];
    let r0 = s.vehicle.wheel_radius_mm * 1e-3 - lambda * c.s_wheel[i0];
    let expected = 2.0 * std::f64::consts::PI * (r0 * e0 / lambda).sqrt();
    // Zero crossings of y - 2 mm after the ramp.
    let mut crossings = Vec::new();
    for i in 1..ser.len() {
        let (a, b) = (ser.wheel_y[i - 1] - 2e-3, ser.wheel_y[i] - 2e-3);
        if ser.x[i] > -93.0 && a * b < 0.0 {
            crossings.push(ser.x[i - 1] + (ser.x[i] - ser.x[i - 1]) * a / (a - b));
        }
    }
    assert!(crossings.len() >= 5, "{crossings:?}");
    let n = crossings.len() - 1;
    let measured = 2.0 * (crossings[n] - crossings[0]) / n as f64;
    let err = (measured / expected - 1.0).abs();
    assert!(err < 0.01, "L = {measured} m, Klingel {expected} m");
}

fn with_steps(fine_us: f64, far_us: f64) -> Indices {
    let mut s = Session::default_session();
    s.run.numerics.fine_step_us = fine_us;
    s.run.numerics.far_step_us = far_us;
    indices(&s).1
}

#[test]
fn step_refinement_changes_the_peak_force_by_less_than_the_tolerance() {
    // Halving both steps twice (50/200 -> 25/100 -> 12.5/50 us): the peak filtered normal
    // force, the KS pressure and the KS T-gamma of the reference passage change by less than
    // 0.2 % (measured: below 0.01 %); the impact location stays on the same output sample.
    let a = with_steps(50.0, 200.0);
    let b = with_steps(25.0, 100.0);
    let c = with_steps(12.5, 50.0);
    for (x, y) in [(&a, &b), (&b, &c)] {
        let rel = |u: f64, v: f64| ((u - v) / v).abs();
        assert!(rel(x.max_normal_force.0, y.max_normal_force.0) < 2e-3);
        assert!(rel(x.ks_pressure, y.ks_pressure) < 2e-3);
        assert!(rel(x.ks_t_gamma, y.ks_t_gamma) < 2e-3);
        assert_eq!(x.impact.map(|i| i.0), y.impact.map(|i| i.0));
    }
}

#[test]
fn caches_do_not_change_the_result() {
    // The contact caches (wheel.rs) against full evaluation at every step: the indices agree
    // within 0.1 % (the caches' stated errors are 1e-5 relative and about 1 N).
    let s = Session::default_session();
    let mut p = prepare(&s, base()).unwrap();
    let cached = p.run().unwrap();
    p.set_caching(false);
    let full = p.run().unwrap();
    let st = damage_settings(&s);
    let (a, _) = evaluate(&cached, &st);
    let (b, _) = evaluate(&full, &st);
    let rel = |u: f64, v: f64| ((u - v) / v).abs();
    assert!(rel(a.max_normal_force.0, b.max_normal_force.0) < 1e-3);
    assert!(rel(a.ks_pressure, b.ks_pressure) < 1e-3);
    assert!(rel(a.ks_t_gamma, b.ks_t_gamma) < 1e-3);
    assert!(cached.work.searches < full.work.searches / 3);
}

#[test]
fn reference_crossing_transfers_wing_to_nose_with_an_impact() {
    // 54E1 1:15 reference, S1002, 140 km/h (Papers D, E): the wheel leaves the wing rail and
    // lands on the nose inside the nose zone (TP .. section IV = 1050 mm), the transition
    // lying 250-650 mm from TP (Paper E's allowed zone; Paper C measured impacts at 0.4-0.6 m);
    // the peak normal force exceeds the static load clearly: 1.3 to 2.5 times (the thesis
    // reports impacts up to about twice the static load).
    let (p, i) = indices(&Session::default_session());
    let start = i.transition_start.unwrap();
    let end = i.transition_end.unwrap();
    assert!(start > 0.25 && start < 0.65, "transition starts at {start}");
    assert!(
        end >= start - 0.05 && end < 1.05,
        "transition ends at {end}"
    );
    let ratio = i.max_normal_force.0 / p.static_wheel_load;
    assert!(ratio > 1.3 && ratio < 2.5, "peak / static = {ratio}");
    assert!(!i.danger_zone_contact && i.derailment.is_none());
    // The nose carries the wheel after the transition, the wing before it.
    let ser = &p.series;
    let at = |x: f64| ser.x.iter().position(|&v| v >= x).unwrap();
    assert!(ser.channel(Channel::WingRail).normal_force[at(0.1)] > 0.5 * p.static_wheel_load);
    assert!(ser.channel(Channel::NoseRail).normal_force[at(0.8)] > 0.5 * p.static_wheel_load);
    assert_eq!(ser.channel(Channel::NoseRail).normal_force[at(0.1)], 0.0);
}

fn bspline(dh: f64) -> Session {
    let mut s = Session::default_session();
    if let NoseSection::BSpline { ref mut h_mm, .. } = s.crossing.nose {
        *h_mm += dh;
    }
    s
}

#[test]
fn raising_the_nose_moves_the_transition_towards_tp() {
    // Paper D 5.2 (Figure D-13): "by lifting the nose rail, the wheel contacts the nose rail
    // earlier ... The earlier transition of the contact to the nose rail causes both higher
    // contact pressure and higher energy dissipation." h of [h, t, lambda] from 8 to 10 mm (t
    // fixed, as Paper D eq. 5 shifts both III and V). Strict ordering of the transition and of
    // the energy dissipation KS(W) (measured, virail / Hertz / Kik-Piotrowski: 140 / 190 / 254,
    // 139 / 179 / 242, 121 / 179 / 250 N), for every contact model.
    //
    // The pressure does not follow the thesis here (measured KS(S), same order: 3486 / 3132 /
    // 3038, 4763 / 5796 / 5712, 16988 / 7037 / 6910 MPa): on Paper D's sections the narrow
    // nose where the raised nose takes the wheel (transfer at 291 mm for h = 10) is round, its
    // double point at P0 giving radii of 9-11 mm at 300-400 mm, while the sharpest sections
    // lie where P2 passes P1 (4.3 mm at 465 mm); the virail and Kik-Piotrowski peaks of all
    // three heights stay in 445-535 mm (Hertz's of h = 10 is at the transfer, 307 mm). The
    // higher impact force of the earlier transfer (201 against 168 kN with virail) meets the
    // rounder section. docs/thesis.md has the evidence; the Kik-Piotrowski peak of h = 8 mm is
    // the wheel's chamfer on the wing rail (next test).
    for model in [ContactModel::Virail, ContactModel::Hertz, ContactModel::Kp] {
        let x: Vec<(f64, f64)> = [-1.0, 0.0, 1.0]
            .iter()
            .map(|&dh| {
                let mut s = bspline(dh);
                s.run.numerics.contact_model = model;
                let (_, i) = indices(&s);
                (i.transition_start.unwrap(), i.ks_t_gamma)
            })
            .collect();
        assert!(x[0].0 > x[1].0 && x[1].0 > x[2].0, "{model:?} {x:?}");
        assert!(x[0].1 < x[1].1 && x[1].1 < x[2].1, "{model:?} {x:?}");
    }
}

#[test]
fn the_kp_peak_of_a_low_nose_is_the_wheel_edge_on_the_wing() {
    // Why Kik-Piotrowski's KS(S) of h = 8 mm is so high (previous test): at x = 485.6 mm (its
    // peak-pressure position), 90 kN static, the nose carries almost everything (90.5 kN,
    // 4740 MPa) at a lower pressure than the reference nose at its own peak position
    // (462.2 mm, 6162 MPa); a 0.6 kN patch at the end of the wheel profile (S about 60 mm, the
    // start of the outer chamfer, a corner) on the wing rail has the highest pressure
    // (16.9 GPa).
    use super::contact_at::{contact_at, ContactQuery, Loading};
    let q = |x: f64| ContactQuery {
        x,
        lateral_shift: 0.0,
        loading: Loading::Load(90e3),
        model: Some(ContactModel::Kp),
        creepage: Default::default(),
        mu: None,
        only: None,
    };
    let low = contact_at(&bspline(-1.0), base(), &q(0.4856)).unwrap();
    let reference = contact_at(&bspline(0.0), base(), &q(0.4622)).unwrap();
    let on = |st: &super::contact_at::ContactState, kind: BodyKind| {
        st.patches.iter().find(|p| p.body == kind).copied().unwrap()
    };
    let (nose, wing) = (on(&low, BodyKind::NoseRail), on(&low, BodyKind::WingRail));
    assert!(
        wing.normal.normal.load < 3e3 && wing.s_wheel > 0.058,
        "{wing:?}"
    );
    assert!(wing.normal.normal.p_max > nose.normal.normal.p_max);
    let ref_nose = on(&reference, BodyKind::NoseRail);
    assert!(
        nose.normal.normal.p_max < ref_nose.normal.normal.p_max,
        "{nose:?}"
    );
}

#[test]
fn increasing_vdbwn_raises_the_impact() {
    // Paper C 6 (Figure C-22): a smaller vertical distance between wing and nose tops gives a
    // smaller dip and a smaller impact force; thesis 7.3.1: VDBWN is the main factor. VDBWN
    // raised by 1 mm three ways - nose 1 mm lower (h - 1), wing rail 1 mm higher (Paper D 5.3,
    // d = +1 at every section), semi-ellipse b2 1 mm lower (Paper C) - each raises the peak
    // normal force by more than 5 % over its reference. (Lowering VDBWN by 1 mm also raises
    // it in this model: the transition then falls on the steep height profile between II and
    // III; see docs/simulation.md.) Threshold 5 %: after the contact search began merging
    // minima of one penetration run (one patch unless split by a prominent saddle) the nose
    // case gives +8 %, the others more.
    let (_, r) = indices(&Session::default_session());
    let (_, lower_nose) = indices(&bspline(-1.0));
    let mut wing = Session::default_session();
    let w = &mut wing.crossing.wing_raise_mm;
    (w.i, w.ii, w.iii, w.v, w.iv) = (Some(1.0), Some(1.0), Some(1.0), Some(1.0), Some(1.0));
    let (_, raised_wing) = indices(&wing);
    let semi = |b2: f64| {
        let mut s = Session::default_session();
        s.crossing = reference_design("ref_1in15_semi_ellipse").unwrap();
        if let NoseSection::SemiEllipse { ref mut b2_mm, .. } = s.crossing.nose {
            *b2_mm = b2;
        }
        indices(&s).1
    };
    let (e9, e8) = (semi(9.0), semi(8.0));
    for (name, hi, lo) in [
        ("nose lowered", &lower_nose, &r),
        ("wing raised", &raised_wing, &r),
        ("b2 lowered", &e8, &e9),
    ] {
        let ratio = hi.max_normal_force.0 / lo.max_normal_force.0;
        assert!(ratio > 1.05, "{name}: {ratio}");
    }
}

#[test]
fn lateral_semi_axis_a2_trades_pressure_against_t_gamma() {
    // Paper C 4 (Figure C-15): with the lateral semi-axis a2 of section C increasing from 7 to
    // 11 mm, the contact pressure decreases and the wear index increases. Strict ordering of
    // the KS values over a2 = 7, 9, 11 mm.
    let v: Vec<(f64, f64)> = [7.0, 9.0, 11.0]
        .iter()
        .map(|&a2| {
            let mut s = Session::default_session();
            s.crossing = reference_design("ref_1in15_semi_ellipse").unwrap();
            if let NoseSection::SemiEllipse { ref mut a2_mm, .. } = s.crossing.nose {
                *a2_mm = a2;
            }
            let (_, i) = indices(&s);
            (i.ks_pressure, i.ks_t_gamma)
        })
        .collect();
    assert!(v[0].0 > v[1].0 && v[1].0 > v[2].0, "pressure {v:?}");
    assert!(v[0].1 < v[1].1 && v[1].1 < v[2].1, "T-gamma {v:?}");
}

#[test]
fn derailment_is_a_result_not_an_error() {
    // The crossing-side rail moves 30 mm to its field side over 1 m while the wheelset is held
    // by its suspension: the wheel runs off the rail head. The run stops and says so.
    let mut s = plain(VehicleKind::Wheelset, FrameKind::Fixed);
    s.run.irregularities = vec![IrregularitySpec {
        kind: IrregularityKind::Ramp,
        rail: RailSide::Crossing,
        direction: Direction::Lateral,
        start_m: -44.0,
        end_m: -43.0,
        amplitude_mm: 30.0,
        wavelength_m: None,
        file: None,
    }];
    let (p, i) = indices(&s);
    let d = p.derailment.expect("derailment");
    assert!(d.crossing_side && d.x > -44.0 && d.x < -42.0, "{d:?}");
    assert_eq!(d.reason, DerailmentReason::RailRunOff);
    assert!(i.derailment.is_some());
    assert!(p.series.x.last().copied().unwrap() < -41.0);
}

#[test]
fn table_step_refinement() {
    // Rail bodies tabulated every 5 mm (default) against 2.5 mm: the peak force, KS pressure
    // and KS T-gamma agree within 0.5 % (measured with the Kik-Piotrowski contact: 0.24 % on
    // the KS pressure; 10 mm was 1.9 % off, docs/simulation.md).
    let run = |mm: f64| {
        let mut s = Session::default_session();
        s.run.numerics.table_step_mm = mm;
        indices(&s).1
    };
    let (a, b) = (run(5.0), run(2.5));
    let rel = |u: f64, v: f64| ((u - v) / v).abs();
    assert!(rel(a.max_normal_force.0, b.max_normal_force.0) < 5e-3);
    assert!(rel(a.ks_pressure, b.ks_pressure) < 5e-3);
    assert!(rel(a.ks_t_gamma, b.ks_t_gamma) < 5e-3);
}

#[test]
fn the_settling_reuse_after_the_zone_leaves_the_indices_and_bounds_the_series() {
    // After the crossing zone (0.5 m past it, where the damage indices no longer read the
    // series) the wheels reuse their search within 5 um and 5e-5 rad instead of 1 um and
    // 1e-5 rad, and carry their creep forces within 1e-3 (relative) and 1e-5 (creepage)
    // instead of 1e-5 and 1e-7 (wheel.rs, docs/simulation.md 2). Every index, the zone's and
    // the whole passage's (smallest contact position on the wheel, check-rail force), stays
    // the same bit for bit for every vehicle model; the leading wheel's load after the zone
    // moves by less than halving the far step moves it (the discretisation error the series
    // has anyway), its lateral position by less than the search tolerance plus that step
    // error (the reused geometry moves it by up to the tolerance, the carried creep forces by
    // less than the step error), and the searches and FASTSIM runs after the zone fall.
    for model in [
        VehicleKind::Wheelset,
        VehicleKind::Bogie,
        VehicleKind::Vehicle,
    ] {
        let mut s = Session::default_session();
        s.vehicle.model = model;
        let mut p = prepare(&s, base()).unwrap();
        let settling = p.run().unwrap();
        p.set_settling(false);
        let tight = p.run().unwrap();
        s.run.numerics.far_step_us /= 2.0;
        let mut p = prepare(&s, base()).unwrap();
        p.set_settling(false);
        let finer = p.run().unwrap();
        let st = damage_settings(&s);
        let (a, _) = evaluate(&settling, &st);
        let (b, _) = evaluate(&tight, &st);
        assert_eq!(
            serde_json::to_string(&a).unwrap(),
            serde_json::to_string(&b).unwrap(),
            "{model:?}"
        );
        // Where the settling begins: the zone ends 1.5 m past TP.
        let after = |u: &Passage, w: &Passage, v: fn(&Passage) -> &[f64]| {
            (0..u.series.x.len())
                .filter(|&i| u.series.x[i] > 2.0)
                .map(|i| (v(u)[i] - v(w)[i]).abs())
                .fold(0.0, f64::max)
        };
        let load = after(&settling, &tight, |p| &p.series.wheel_load);
        let step_error = after(&finer, &tight, |p| &p.series.wheel_load);
        assert!(
            load > 0.0 && load < step_error,
            "{model:?}: the wheel load moved by {load} N against {step_error} N"
        );
        // The lateral position follows the reused geometry: it moves by about the tolerance
        // itself (5.42 um in the bogie, where halving the far step moves it by 1.05 um); the
        // carried creep forces add at most 0.08 um (measured with the search reuse alone).
        let lateral = after(&settling, &tight, |p| &p.series.wheel_y);
        let lateral_step = after(&finer, &tight, |p| &p.series.wheel_y);
        assert!(
            lateral < SETTLING_TOL_Y + lateral_step,
            "{model:?}: the lateral position moved by {lateral} m against {lateral_step} m"
        );
        assert!(settling.work.searches < tight.work.searches);
        // The creep settling reruns FASTSIM after the zone at most half as often (measured 30
        // to 39 %: 636 of 1912 runs in the wheelset, 3153 of 10560 in the bogie); the search
        // reuse alone does not lower them (10878 in the bogie).
        let fastsim = |p: &Passage| p.stats.work_by_zone.after.fastsim;
        assert!(
            2 * fastsim(&settling) < fastsim(&tight),
            "{model:?}: {} FASTSIM runs after the zone against {}",
            fastsim(&settling),
            fastsim(&tight)
        );
    }
}
