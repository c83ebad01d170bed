//! Physics tests of the passage (simulate) on the Paper B case file: step and mesh
//! refinement, the Paper B trends, factorisation reuse, the reference case with the
//! locomotive.

use super::tests::case_path;
use super::{load_case, FeCase};
use crate::data::fe_report::{FeReport, ObjectiveWeights, ReferenceForces};
use crate::track::fe::test_inputs::{dip, one_wheel, settings, short_track};
use crate::track::fe::{simulate, FeRunResult, Kelvin, Simulator, TrackModel, Trajectory};
use crate::units::{to_kn, to_mm};

/// Asserts `|a / b - 1| < tol`, naming `what` and both values.
fn assert_rel(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a / b - 1.0).abs() < tol, "{what}: {a} against {b}");
}

/// The Paper B case read from its file in the repository (not the compiled-in copy).
fn reference_case() -> FeCase {
    load_case(&case_path()).unwrap()
}

/// The reference crossing cut to 24 m for fast one-wheel runs.
fn short_crossing() -> (TrackModel, Trajectory) {
    let c = reference_case();
    let mut m = c.model;
    m.x_start = -12.0;
    m.x_end = 12.0;
    m.supports.retain(|s| s.x > -12.0 && s.x < 12.0);
    (m, c.trajectory.unwrap())
}

#[test]
fn time_step_refinement_converges() {
    // (a) Second order: the contact force at a fixed time (t = 0.1 s) over a cosine dip changes
    // by ever smaller amounts as dt halves, the last ratio of successive changes >= 3
    // (Newmark average acceleration is second order; measured 2.96 then 4.5 here).
    let m = short_track();
    let mut vals = Vec::new();
    for dt in [1e-4, 5e-5, 2.5e-5, 1.25e-5] {
        let mut s = settings(dt, -4.0, 0.2);
        s.output_rate = 2500.0;
        let r = simulate(&m, &one_wheel(), &dip(), &s).unwrap();
        let k = r
            .series
            .time
            .iter()
            .position(|t| (t - 0.1).abs() < 1e-9)
            .unwrap();
        vals.push(to_kn(r.series.contact_force[0][k]));
    }
    let d: Vec<f64> = vals.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    assert!(d[0] > d[1] && d[1] > d[2], "{d:?}");
    assert!(d[1] / d[2] >= 3.0, "{d:?}");
    // (b) The crossing impact: P1 with 1e-4 s is within 0.5 % of 1.25e-5 s, the low-frequency
    // sleeper force within 3 % (measured on the kinematic 1:9 trajectory with smoothing
    // before its last regeneration: P1 391.0 vs 391.5 kN, Fsl 66.28 vs 66.28 kN; to be
    // re-measured).
    let (m, tr) = short_crossing();
    let run = |dt: f64| simulate(&m, &one_wheel(), &tr, &settings(dt, -4.0, 0.2)).unwrap();
    let (a, b) = (run(1e-4), run(1.25e-5));
    assert_rel(to_kn(a.p1), to_kn(b.p1), 0.005, "p1_kn");
    assert_rel(to_kn(a.fsl), to_kn(b.fsl), 0.03, "fsl_kn");
    assert!((to_kn(a.p2) / to_kn(b.p2) - 1.0).abs() < 0.001);
}

#[test]
fn mesh_refinement_converges() {
    // P1 of the crossing impact with 0.1 m elements (Paper B) is within 1 % of 0.025 m
    // elements (measured on the kinematic 1:9 trajectory before its last regeneration, one wheel,
    // dt = 2.5e-5 s: 0.1 m 391.5, 0.05 m 391.8, 0.025 m 390.7 kN, i.e. +0.21 %; to be
    // re-measured). The 0.05 m mesh is within 1 %
    // too. On the trajectory of the former 1:9 nose the coarse meshes were stiffer by up to
    // 2.1 % (326.3 / 323.1 / 319.5 kN); on this one the three agree within 0.27 %, and their
    // order is set by where the moving contact point meets the nodes, not by the stiffness, so
    // it is not asserted.
    let (mut m, tr) = short_crossing();
    let mut p1 = Vec::new();
    for el in [0.1, 0.05, 0.025] {
        m.element_length = el;
        p1.push(
            simulate(&m, &one_wheel(), &tr, &settings(2.5e-5, -4.0, 0.2))
                .unwrap()
                .p1,
        );
    }
    assert!((p1[0] / p1[2] - 1.0).abs() < 0.01, "{p1:?}");
    assert!((p1[1] / p1[2] - 1.0).abs() < 0.01, "{p1:?}");
}

/// The reference case's pieces and its passage.
fn reference_passage() -> (FeCase, FeRunResult) {
    let c = reference_case();
    let r = run_case(&c, &c.model);
    (c, r)
}

fn run_case(c: &FeCase, m: &TrackModel) -> FeRunResult {
    let (v, tr, st) = (
        c.vehicle.as_ref().unwrap(),
        c.trajectory.as_ref().unwrap(),
        c.settings.as_ref().unwrap(),
    );
    simulate(m, v, tr, st).unwrap()
}

fn with_crossing_pads(m: &TrackModel, k_n_per_m: f64) -> TrackModel {
    let mut m = m.clone();
    for i in m.crossing_supports() {
        m.set_pad_stiffness(i, k_n_per_m);
    }
    m
}

fn with_crossing_usps(m: &TrackModel, modulus_n_per_m3: f64) -> TrackModel {
    let mut m = m.clone();
    for i in m.crossing_supports() {
        m.set_usp_modulus(i, Some(modulus_n_per_m3));
    }
    m
}

#[test]
fn paper_b_trends_soft_pads() {
    // Paper B 6.1 (v01/v02): soft crossing pads give the lowest P1, 257 -> 194 kN (-25 %), and
    // act strongly on the high-frequency P1 but weakly on the low-frequency Fbl and Fsl. Test:
    // pads of 100 MN/m (damping kept, as problem IV varies them) under the 11
    // crossing sleepers lower P1 by 15-35 % (Paper B's -25 % +- 10 points), and Fbl and Fsl
    // change by less than P1 does. Measured (`frogbench track simulate --pads`,
    // 2026-12-24): P1 383.6 -> 305.7 kN (-20.3 %), Fbl -9.4 %, Fsl
    // -8.9 %; the wheel leaves the rail for less time (contact loss 22.6 -> 1.4 ms).
    let (c, base) = reference_passage();
    let rs = run_case(&c, &with_crossing_pads(&c.model, 100e6));
    let d = |a: f64, b: f64| a / b - 1.0;
    let dp1 = d(to_kn(rs.p1), to_kn(base.p1));
    assert!(
        (-0.35..=-0.15).contains(&dp1),
        "P1 {} -> {}",
        to_kn(base.p1),
        to_kn(rs.p1)
    );
    assert!(
        d(to_kn(rs.fbl), to_kn(base.fbl)).abs() < dp1.abs(),
        "Fbl {} {}",
        to_kn(base.fbl),
        to_kn(rs.fbl)
    );
    assert!(
        d(to_kn(rs.fsl), to_kn(base.fsl)).abs() < dp1.abs(),
        "Fsl {} {}",
        to_kn(base.fsl),
        to_kn(rs.fsl)
    );
    // Softer support, larger deflections (Paper B 6: displacement constraints become active).
    assert!(to_mm(rs.ur) > to_mm(base.ur));
    // The objective of a design against the reference run of the same model.
    let w = ObjectiveWeights::default();
    let reference = ReferenceForces::of(&base);
    assert!((reference.objective(&base, &w) - 1.0).abs() < 1e-12);
    assert!(reference.objective(&rs, &w) < 0.9);
}

#[test]
fn paper_b_trends_usps() {
    // Paper B 6.1 (v03-v06) and Markine et al.: USPs lower Fbl and Fsl markedly and leave P1
    // almost unchanged ("the USPs have almost no effect on the impact force (P1) compared with
    // that of the rail pads"). Test: USPs of 100 MN/m3, 48 kNs/m3 (Paper B v03: 99 MN/m3)
    // under the crossing sleepers lower Fbl and Fsl by more than 15 % and change P1 by less
    // than half of what soft pads (100 MN/m) change it; a softer USP (50 MN/m3) is the better
    // one for the ballast and the sleepers (v03/v05). Measured: Fbl 75.7 -> 55.3 kN (-26.9 %),
    // Fsl 64.0 -> 43.2 kN (-32.5 %), P1 383.6 -> 361.9 kN (-5.7 %, against -20.3 % for the
    // soft pads). Paper B has USPs raise P1 slightly and a stiffer USP lower it (v04/v06).
    // That order is not asserted: P1 at 50 / 100 / 300 MN/m3 is 362.0 / 361.9 / 379.2 kN on
    // this case's trajectory but was 313.9 / 311.1 / 308.4 kN (Paper B's order) on the
    // trajectory of the former 1:9 nose, so the order of these few-percent differences follows
    // the wheel input, not the track (docs/track_fe.md).
    let (c, base) = reference_passage();
    let ru = run_case(&c, &with_crossing_usps(&c.model, 100e6));
    assert!(
        to_kn(ru.fbl) < 0.85 * to_kn(base.fbl),
        "Fbl {} {}",
        to_kn(base.fbl),
        to_kn(ru.fbl)
    );
    assert!(
        to_kn(ru.fsl) < 0.85 * to_kn(base.fsl),
        "Fsl {} {}",
        to_kn(base.fsl),
        to_kn(ru.fsl)
    );
    let pads = run_case(&c, &with_crossing_pads(&c.model, 100e6));
    let dp1 = |r: &FeRunResult| (to_kn(r.p1) / to_kn(base.p1) - 1.0).abs();
    assert!(
        dp1(&ru) < 0.5 * dp1(&pads),
        "P1 {} -> {} (USPs), {} (pads)",
        to_kn(base.p1),
        to_kn(ru.p1),
        to_kn(pads.p1)
    );
    let (hard, soft) = (
        run_case(&c, &with_crossing_usps(&c.model, 300e6)),
        run_case(&c, &with_crossing_usps(&c.model, 50e6)),
    );
    assert_rel(to_kn(hard.p1), to_kn(soft.p1), 0.05, "p1_kn");
    // The softer USP is the better one for the ballast (Paper B v03/v05).
    assert!(to_kn(soft.fbl) < to_kn(hard.fbl) && to_kn(soft.fsl) < to_kn(hard.fsl));
    assert!(to_mm(ru.usl) > to_mm(base.usl));
}

#[test]
fn pad_edit_reuses_the_symbolic_factorisation() {
    // One pad stiffness edited: same pattern, so the symbolic analysis is kept, and the result
    // equals a fresh simulation to round-off.
    let (m, tr) = short_crossing();
    let s = settings(1e-4, -4.0, 0.1);
    let mut sim = Simulator::new(&m, s.time_step, s.newmark).unwrap();
    let r0 = sim.run(&one_wheel(), &tr, &s).unwrap();
    let mut edited = m.clone();
    let k = edited.nearest_support(0.3).unwrap();
    edited.supports[k].pad.stiffness = 150e6;
    assert!(sim.set_model(&edited).unwrap());
    let r1 = sim.run(&one_wheel(), &tr, &s).unwrap();
    let fresh = simulate(&edited, &one_wheel(), &tr, &s).unwrap();
    assert!((to_kn(r1.p1) - to_kn(fresh.p1)).abs() < 1e-9 * to_kn(fresh.p1));
    assert!((to_kn(r1.fsl) - to_kn(fresh.fsl)).abs() < 1e-9 * to_kn(fresh.fsl));
    assert!(to_kn(r1.p1) != to_kn(r0.p1));
    // A USP changes the dof structure: the symbolic analysis is redone.
    edited.supports[k].usp = Some(Kelvin {
        stiffness: 50e6,
        damping: 20e3,
    });
    assert!(!sim.set_model(&edited).unwrap());
}

#[test]
fn reference_case_runs_with_the_locomotive() {
    // The data file of Paper B's case: 82 kN static wheel loads, P1 > P2 > static load, the
    // impact just after the wheel's transfer from the wing rail to the nose (the lowest point
    // of the trajectory, 0.230 m from TP: measured at 0.260 m), constraints computed.
    let c = reference_case();
    assert_eq!(
        c.model
            .supports
            .iter()
            .filter(|s| s.x > -2.4 && s.x < 4.2)
            .count(),
        11
    );
    let r = simulate(
        &c.model,
        c.vehicle.as_ref().unwrap(),
        c.trajectory.as_ref().unwrap(),
        c.settings.as_ref().unwrap(),
    )
    .unwrap();
    assert_eq!(r.static_wheel_loads.len(), 4);
    assert!((to_kn(r.static_wheel_loads[0]) - 82.04).abs() < 0.01);
    assert!(
        to_kn(r.p1) > to_kn(r.p2) && to_kn(r.p2) > 82.0,
        "{} {}",
        to_kn(r.p1),
        to_kn(r.p2)
    );
    assert!(r.p1_x > 0.23 && r.p1_x < 0.3, "{}", r.p1_x);
    assert_eq!(r.per_sleeper.len(), 11);
    assert!(r.constraints.ur > 0.0 && r.constraints.shr > 0.0);
    // 0.61 s (Paper B) in steps of 2e-4 s (the case file; refinement in docs/track_fe.md).
    assert_eq!(r.steps, 3050);
    // Its report serialises with unit-named fields (the CLI writes it as JSON); without a
    // reference it carries no objective.
    let report = FeReport::new(&r, None);
    assert!(report.objective.is_none() && report.reference.is_none());
    let text = toml::to_string(&report).unwrap();
    assert!(
        text.contains("p1_kn = ") && text.contains("fbl_kn = "),
        "{text}"
    );
}
