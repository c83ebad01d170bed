//! Physics and data tests of the passage (simulate): static start, step and mesh refinement,
//! the Paper B trends, factorisation reuse, loss of contact, the reference case file.

use super::model::tests::plain_support;
use super::*;
use std::path::Path;

pub(crate) fn one_wheel() -> FeVehicle {
    FeVehicle::OneWheel(OneWheel {
        unsprung_mass: 1000.0,
        static_load: 82e3,
        hertz_constant: 9.3e10,
    })
}

pub(crate) fn settings(dt: f64, start: f64, duration: f64) -> SimSettings {
    SimSettings {
        speed: 140.0 / 3.6,
        duration,
        leading_wheel_start_x: start,
        time_step: dt,
        newmark: Newmark::default(),
        output_rate: 5000.0,
        p2_cutoff: 100.0,
        accel_point_x: 0.3,
        accel_cutoff: 500.0,
        limits: Limits {
            ur: 2e-3,
            usl: 2e-3,
            dp: 1.4e-3,
            mr: 70e3,
            shr: 300e3,
        },
        weights: ObjectiveWeights::default(),
        reference: None,
    }
}

/// Asserts `|a / b - 1| < tol`, naming `what` and both values.
fn assert_rel(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a / b - 1.0).abs() < tol, "{what}: {a} against {b}");
}

fn short_track() -> TrackModel {
    let mut m = TrackModel::uniform(-10.0, 10.0, 0.6, RailSection::uic54(), plain_support());
    m.crossing_zone = Some((-1.5, 3.0));
    m
}

fn dip() -> Trajectory {
    Trajectory {
        base: TrajectoryBase::Flat,
        irregularities: vec![Irregularity::Dip {
            centre_x: 0.3,
            length: 0.6,
            depth: 1e-3,
        }],
        smoothing_length: 0.0,
    }
}

fn case_path() -> std::path::PathBuf {
    Path::new(crate::REPO_ROOT).join("profiles/tracks/fe_1in9_paper_b.toml")
}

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
fn static_start_on_level_track_stays_near_the_static_load() {
    // Starting from static equilibrium on a level uniform track the contact force starts at the
    // static load exactly and then only varies with the sleeper passing (parametric excitation
    // at 65 Hz for 0.6 m and 140 km/h; measured 78.7-85.3 kN): within 6 % of 82 kN, and its
    // time mean equals the static load (momentum balance of the wheel) within 0.5 %.
    let r = simulate(
        &short_track(),
        &one_wheel(),
        &Trajectory::flat(),
        &settings(1e-4, -4.0, 0.15),
    )
    .unwrap();
    let f = &r.series.contact_force_kn[0];
    assert!((f[0] - 82.0).abs() < 1e-9, "{}", f[0]);
    let (lo, hi) = f
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
    assert!(lo > 0.94 * 82.0 && hi < 1.06 * 82.0, "{lo} {hi}");
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    assert!((mean / 82.0 - 1.0).abs() < 0.005, "{mean}");
    assert_eq!(r.contact_loss_s, 0.0);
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
            .time_s
            .iter()
            .position(|t| (t - 0.1).abs() < 1e-9)
            .unwrap();
        vals.push(r.series.contact_force_kn[0][k]);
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
    assert_rel(a.p1_kn, b.p1_kn, 0.005, "p1_kn");
    assert_rel(a.fsl_kn, b.fsl_kn, 0.03, "fsl_kn");
    assert!((a.p2_kn / b.p2_kn - 1.0).abs() < 0.001);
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
                .p1_kn,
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
    let dp1 = d(rs.p1_kn, base.p1_kn);
    assert!(
        (-0.35..=-0.15).contains(&dp1),
        "P1 {} -> {}",
        base.p1_kn,
        rs.p1_kn
    );
    assert!(
        d(rs.fbl_kn, base.fbl_kn).abs() < dp1.abs(),
        "Fbl {} {}",
        base.fbl_kn,
        rs.fbl_kn
    );
    assert!(
        d(rs.fsl_kn, base.fsl_kn).abs() < dp1.abs(),
        "Fsl {} {}",
        base.fsl_kn,
        rs.fsl_kn
    );
    // Softer support, larger deflections (Paper B 6: displacement constraints become active).
    assert!(rs.ur_mm > base.ur_mm);
    // The objective of a design against the reference run of the same model.
    let w = ObjectiveWeights::default();
    assert!((base.objective_against(&base.reference_forces(), &w) - 1.0).abs() < 1e-12);
    assert!(rs.objective_against(&base.reference_forces(), &w) < 0.9);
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
        ru.fbl_kn < 0.85 * base.fbl_kn,
        "Fbl {} {}",
        base.fbl_kn,
        ru.fbl_kn
    );
    assert!(
        ru.fsl_kn < 0.85 * base.fsl_kn,
        "Fsl {} {}",
        base.fsl_kn,
        ru.fsl_kn
    );
    let pads = run_case(&c, &with_crossing_pads(&c.model, 100e6));
    let dp1 = |r: &FeRunResult| (r.p1_kn / base.p1_kn - 1.0).abs();
    assert!(
        dp1(&ru) < 0.5 * dp1(&pads),
        "P1 {} -> {} (USPs), {} (pads)",
        base.p1_kn,
        ru.p1_kn,
        pads.p1_kn
    );
    let (hard, soft) = (
        run_case(&c, &with_crossing_usps(&c.model, 300e6)),
        run_case(&c, &with_crossing_usps(&c.model, 50e6)),
    );
    assert_rel(hard.p1_kn, soft.p1_kn, 0.05, "p1_kn");
    // The softer USP is the better one for the ballast (Paper B v03/v05).
    assert!(soft.fbl_kn < hard.fbl_kn && soft.fsl_kn < hard.fsl_kn);
    assert!(ru.usl_mm > base.usl_mm);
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
    assert!((r1.p1_kn - fresh.p1_kn).abs() < 1e-9 * fresh.p1_kn);
    assert!((r1.fsl_kn - fresh.fsl_kn).abs() < 1e-9 * fresh.fsl_kn);
    assert!(r1.p1_kn != r0.p1_kn);
    // A USP changes the dof structure: the symbolic analysis is redone.
    edited.supports[k].usp = Some(Kelvin {
        stiffness: 50e6,
        damping: 20e3,
    });
    assert!(!sim.set_model(&edited).unwrap());
}

#[test]
fn the_wheel_may_lose_contact() {
    // A 2 mm step-down ramp over 5 cm at 140 km/h: the wheel flies (N = 0 for a while), lands,
    // and the force stays finite and non-negative.
    let tr = Trajectory {
        base: TrajectoryBase::Tabulated {
            x: vec![0.0, 0.05],
            z: vec![0.0, -2e-3],
        },
        irregularities: vec![],
        smoothing_length: 0.0,
    };
    let r = simulate(
        &short_track(),
        &one_wheel(),
        &tr,
        &settings(1e-4, -4.0, 0.2),
    )
    .unwrap();
    assert!(r.contact_loss_s > 1e-3, "{}", r.contact_loss_s);
    let f = &r.series.contact_force_kn[0];
    assert!(f.iter().all(|v| v.is_finite() && *v >= 0.0));
    assert!(f.contains(&0.0));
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
    assert_eq!(r.static_wheel_loads_kn.len(), 4);
    assert!((r.static_wheel_loads_kn[0] - 82.04).abs() < 0.01);
    assert!(
        r.p1_kn > r.p2_kn && r.p2_kn > 82.0,
        "{} {}",
        r.p1_kn,
        r.p2_kn
    );
    assert!(r.p1_x_m > 0.23 && r.p1_x_m < 0.3, "{}", r.p1_x_m);
    assert_eq!(r.per_sleeper.len(), 11);
    assert!(r.constraints.ur > 0.0 && r.constraints.shr > 0.0);
    // 0.61 s (Paper B) in steps of 2e-4 s (the case file; refinement in docs/track_fe.md).
    assert_eq!(r.steps, 3050);
    assert!(r.objective.is_none());
    // The result serialises with its unit-named fields (the CLI writes it as JSON).
    let text = toml::to_string(&r).unwrap();
    assert!(
        text.contains("p1_kn = ") && text.contains("fbl_kn = "),
        "{text}"
    );
}

#[test]
fn bad_files_name_the_file_and_the_field() {
    let text = std::fs::read_to_string(case_path()).unwrap();
    let p = case_path();
    let err = |t: &str| parse_case(t, &p).unwrap_err().to_string();
    // A negative pad stiffness under crossing sleeper 4 (index 3).
    let bad = text.replace(
        "pad_stiffness_mn_per_m = [3032, 3032, 3032, 3032,",
        "pad_stiffness_mn_per_m = [3032, 3032, 3032, -5,",
    );
    let e = err(&bad);
    assert!(
        e.contains("fe_1in9_paper_b.toml")
            && e.contains("track.crossing.pad_stiffness_mn_per_m[3]"),
        "{e}"
    );
    // Zero sleeper mass.
    let e = err(&text.replace("sleeper_mass_kg = 140.0", "sleeper_mass_kg = 0.0"));
    assert!(e.contains("track.plain_support.sleeper_mass_kg"), "{e}");
    // Mismatched per-sleeper array length.
    let e = err(&text.replace(
        "pad_damping_kns_per_m = [120, 120,",
        "pad_damping_kns_per_m = [120,",
    ));
    assert!(
        e.contains("track.crossing.pad_damping_kns_per_m") && e.contains("11 sleepers"),
        "{e}"
    );
    // Unknown field (a unit-less name).
    let e = err(&text.replace("spacing_m = 0.6 ", "spacing = 0.6 "));
    assert!(e.contains("track.plain_support"), "{e}");
    // A missing file.
    let e = load_model(Path::new("/no/such/case.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("/no/such/case.toml"), "{e}");
}

#[test]
fn tabulated_trajectory_and_one_wheel_from_a_case_file() {
    // A case whose trajectory is a table exported by another model (x_mm,z_mm) and whose
    // vehicle is the one-wheel configuration; the table's dip shows in the trajectory.
    let dir = std::env::temp_dir().join(format!("frogbench-fe-case-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("traj.csv"), "x_mm,z_mm\n-1000,0\n0,-1.5\n500,0\n").unwrap();
    let text = std::fs::read_to_string(case_path()).unwrap();
    let start = text.find("[vehicle.full]").unwrap();
    let end = text.find("[run]").unwrap();
    let new = format!(
        "{}[vehicle.one_wheel]\nunsprung_mass_kg = 1000.0\nstatic_load_kn = 82.0\n\
         hertz_constant_n_per_m1p5 = 9.3e10\n\n[trajectory]\nkind = \"tabulated\"\n\
         file = \"traj.csv\"\nirregularities = [{{ sine = {{ start_x_m = 2.0, end_x_m = 3.2, \
         wavelength_m = 1.2, amplitude_mm = 0.3 }} }}]\n\n{}",
        &text[..start],
        &text[end..]
    );
    let p = dir.join("case.toml");
    std::fs::write(&p, &new).unwrap();
    let c = load_case(&p).unwrap();
    let tr = c.trajectory.unwrap();
    assert!((tr.height(0.0) + 1.5e-3).abs() < 1e-15);
    assert!((tr.height(2.3) - 0.3e-3).abs() < 1e-12);
    assert!(matches!(c.vehicle, Some(FeVehicle::OneWheel(_))));
    // Only one of the two transition bounds is an error naming the field.
    let ts = text.find("[trajectory]").unwrap();
    let bad = format!(
        "{}[trajectory]\nkind = \"vdbwn\"\nfile = \"vdbwn_1in9_engineering.csv\"\n\
         wing_drop_start_x_m = -0.2\nwing_drop_slope = 5.56e-3\ntransition_start_x_m = 0.25\n\n{}",
        &text[..ts],
        &text[end..]
    );
    let e = parse_case(&bad, &case_path()).unwrap_err().to_string();
    assert!(e.contains("trajectory.transition_end_x_m"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
