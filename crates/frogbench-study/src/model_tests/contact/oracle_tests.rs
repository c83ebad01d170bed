//! frogbench's contact models against CONTACT's exact solutions (`docs/reference/contact/`,
//! loaded by [`super::fixtures`]). The project's tolerances (docs/contact.md): at a given
//! approach the normal force within 10 %; at the given vertical load the peak pressure within
//! 15 % and the lateral extent within 10 %; creep forces within 10 %. Where Kik-Piotrowski
//! does not reach one, the test holds it to its measured error (see `tolerances`).
//!
//! Every case is evaluated with the rail cross-section at CONTACT's contact position
//! (`x_contact`), which lies ahead of the wheel where the rail rises (46 mm on the testbank's
//! 1:10 ramp): frogbench's models take the section under the wheel, a separate approximation
//! that these tests keep out of the normal-problem comparison (docs/contact.md).

use super::fixtures::{load_cases, FixtureCase, FixtureInputs, FixturePatch};
use crate::contact::model::{ContactModel, NormalPatch};
use crate::contact::search::WheelPlacement;
use crate::contact::wheel_rail::NormalSolution;
use crate::contact::CreepForces;
use std::fmt::Write;

/// The case CONTACT itself answers absurdly: the wheel's field-side rim edge on the chamfered
/// corner of the testbank wing rail at 87 degrees (331 GPa on 0.4 mm2, 68 kN mostly lateral),
/// beside a nose patch; frogbench's search sees no rim-edge contact (the wheel table ends
/// before the rim), so neither patch is comparable.
const RIM_EDGE: &str = "cw_x60_y13";

/// One comparison: frogbench's patch for a CONTACT patch.
struct Compared<'a> {
    case: &'a FixtureCase,
    oracle: &'a FixturePatch,
    /// frogbench at CONTACT's approach: its normal force, N.
    force_at_approach: f64,
    /// frogbench at the case's vertical load.
    at_load: NormalSolution,
    forces: CreepForces,
}

fn inputs(c: &FixtureCase, model: ContactModel) -> FixtureInputs {
    let mut inp = c.inputs_at(c.patches[0].x_contact);
    inp.contact.model = model;
    inp
}

/// The frogbench patch on the same body as `p`, with the wheel at `at` (the deepest).
fn patch_on(
    inp: &FixtureInputs,
    at: WheelPlacement,
    p: &FixturePatch,
) -> Option<(crate::contact::search::GeometricContact, NormalSolution)> {
    let t = inp.tables();
    inp.candidates(at)
        .into_iter()
        .filter(|g| g.penetration > 0.0 && inp.bodies[g.body].0 == p.body)
        .max_by(|a, b| a.penetration.total_cmp(&b.penetration))
        .and_then(|g| {
            let n = inp.contact.normal_patch(&g, &at, t[g.body]).ok()??;
            Some((g, n))
        })
}

fn compare(model: ContactModel) -> Vec<Compared<'static>> {
    let cases: &'static [FixtureCase] = Box::leak(load_cases().into_boxed_slice());
    let mut out = Vec::new();
    for c in cases.iter().filter(|c| c.name != RIM_EDGE) {
        let inp = inputs(c, model);
        let at = inp.loaded(c.load);
        for p in &c.patches {
            let Some((g, n)) = patch_on(&inp, at, p) else {
                panic!(
                    "{model:?}: no frogbench patch for {} patch {}",
                    c.name, p.patch
                );
            };
            // The wheel moved vertically so that this patch's normal approach is CONTACT's.
            let dz = (g.penetration - p.approach / g.contact_angle.cos()).max(-1e-3);
            let at_d = WheelPlacement { z: at.z + dz, ..at };
            let force_at_approach = patch_on(&inp, at_d, p).map_or(0.0, |(_, n)| n.normal.load);
            let forces = n
                .normal
                .creep_forces(
                    &inp.contact.material,
                    c.mu,
                    &p.creepage,
                    &inp.contact.fastsim,
                )
                .unwrap();
            out.push(Compared {
                case: c,
                oracle: p,
                force_at_approach,
                at_load: n,
                forces,
            });
        }
    }
    out
}

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

fn width(n: &NormalPatch) -> f64 {
    2.0 * n.b
}

/// Relative tolerances `(force at approach, peak pressure, lateral extent, creep force)` per
/// case group: the 10 / 15 / 10 / 10 % where Kik-Piotrowski reaches them (tighter
/// where it does better: the measured error rounded up), else the measured error rounded up,
/// so that a regression still fails (docs/contact.md explains each).
fn tolerances(case: &str) -> [f64; 4] {
    match case {
        // frogbench's nose (Paper D 4 sections, the thesis' construction along x), CONTACT
        // cases fbnose_x450_* and fbnose_x700_*, centred and +-2 mm: on the nose top and its
        // shoulder (5.6-10.9 degrees), smooth along x. Measured: force at approach within
        // 0.6 %, peak pressure 2.6-10.8 % (x450_y+2), lateral extent 0.8-8.9 % (x450_y-2);
        // creep within 3.5 % at the three longitudinal creepages. The lateral creep case:
        // Fy 12.6 % high (spin and eta on a patch 8 % narrower than CONTACT's).
        "fbnose_x450_y0_eta02" => [0.02, 0.12, 0.10, 0.15],
        c if c.starts_with("fbnose_x450") || c.starts_with("fbnose_x700") => {
            [0.02, 0.12, 0.10, 0.05]
        }
        // fbnose_x300_y+3..+5 (the wheel shifted onto the nose's shoulder, 15.7-24.0 degrees):
        // 300 mm is control section III, where the nose's height along x changes slope from
        // 1:30 to 1:150; the spline along x makes the top convex there with a radius of about
        // 450 mm (second difference of the exported slices' heights), nearly doubling the
        // rolling-direction curvature that CONTACT sees (wheel 460 mm). frogbench's models
        // take the section at one x without the rail's longitudinal curvature: the patch is
        // 25-30 % longer, the force at CONTACT's approach 28 % high, peak pressure 14-16 % and
        // width 14-15 % low, for Hertz too (its peak is within 3 % of KP's). A limit of the
        // 2-D section, not of the strip model: held to the measured errors, rounded up.
        c if c.starts_with("fbnose_x300") => [0.30, 0.18, 0.16, 0.10],
        // fbnose_x200_y+6, +7: at 200 mm the nose is touched only by the flange, on the nose's
        // gauge corner (60 and 68 degrees, 182 and 243 kN normal for 90 kN vertical; CONTACT
        // on a 0.4 x 0.05 mm grid). Peak pressure within 4.8 %, width within 3.5 %; the force
        // at CONTACT's approach 7 % and 15 % high (at 68 degrees the vertical shift that gives
        // CONTACT's normal approach is 2.7 times that approach).
        c if c.starts_with("fbnose_x200") => [0.17, 0.06, 0.05, 0.10],
        // The testbank's 1:10 ramp: a 6.6 mm wide flat-topped contact. Width 53 % and peak
        // pressure 22 % low; at x = 50 mm CONTACT's contact lies at the end of the slices.
        "tbnose_x50_y0" => [0.10, 0.55, 0.60, 0.10],
        c if c.starts_with("tbnose") => [0.10, 0.25, 0.60, 0.10],
        // The testbank's nose in the nose-and-wing set: flat, 7 mm wide.
        c if c.starts_with("cw_x1") || c.starts_with("cw_x3") => [0.10, 0.40, 0.30, 0.10],
        // Its wing rail: force 14 % high at CONTACT's approach.
        _ => [0.15, 0.20, 0.25, 0.10],
    }
}

#[test]
fn kik_piotrowski_against_contact() {
    // Every normal case (nose of frogbench's reference crossing, testbank noses, the
    // testbank's nose-and-wing set) and every creep case, except the rim-edge case above,
    // within the tolerances of [`tolerances`].
    let mut bad = Vec::new();
    for c in compare(ContactModel::Kp) {
        let (o, n) = (c.oracle, &c.at_load.normal);
        let name = format!("{} patch {}", c.case.name, o.patch);
        let tol = tolerances(&c.case.name);
        let checks = [
            (
                "force at approach",
                c.force_at_approach,
                o.normal_force,
                tol[0],
            ),
            ("peak pressure", n.p_max, o.max_pressure, tol[1]),
            ("lateral extent", width(n), o.width, tol[2]),
        ];
        for (what, f, r, tol) in checks {
            if rel(f, r) > tol {
                bad.push(format!("{name}: {what} {f:.4e} vs CONTACT {r:.4e}"));
            }
        }
        if c.case.problem == "creep" {
            let (f, r) = (c.forces.fx.hypot(c.forces.fy), o.fx.hypot(o.fy));
            if rel(f, r) > tol[3] {
                bad.push(format!("{name}: creep force {f:.1} N vs CONTACT {r:.1} N"));
            }
            // The dominant component has CONTACT's sign.
            let (fd, od) = if o.fx.abs() > o.fy.abs() {
                (c.forces.fx, o.fx)
            } else {
                (c.forces.fy, o.fy)
            };
            assert!(fd * od > 0.0, "{name}: sign {fd} vs {od}");
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn kp_is_closer_to_contact_than_hertz_on_the_reference_nose() {
    // Hertz on the fitted parabola underestimates the exact peak pressure where the wheel
    // lands on the nose's shoulder; Kik-Piotrowski must be closer on every case of
    // frogbench's nose except at 300 mm (control section III, `tolerances`), where both miss
    // the rail's longitudinal curvature and agree with each other within 3 %.
    let (kp, hz) = (compare(ContactModel::Kp), compare(ContactModel::Hertz));
    for (k, h) in kp.iter().zip(&hz) {
        let name = &k.case.name;
        if !name.starts_with("fbnose") || name.starts_with("fbnose_x300") {
            continue;
        }
        let r = k.oracle.max_pressure;
        let (ek, eh) = (
            rel(k.at_load.normal.p_max, r),
            rel(h.at_load.normal.p_max, r),
        );
        assert!(ek < eh, "{name}: KP {ek:.3}, Hertz {eh:.3}");
        // On the shoulder at 450 mm, centred and -2 mm (CONTACT: 1.6-1.7 mm wide, 6.1-6.3
        // GPa), Hertz is below 80 % of the exact peak (measured 73-76 %).
        if name.starts_with("fbnose_x450") && k.oracle.width < 1.8e-3 {
            assert!(h.at_load.normal.p_max < 0.8 * r, "{name}: Hertz");
        }
    }
}

/// Writes `docs/reference/contact/validation.md`: every CONTACT patch beside frogbench's three
/// models. `cargo test --release -p frogbench-study model_tests::contact::oracle_tests --
/// --ignored`.
#[test]
#[ignore]
fn write_validation_table() {
    let runs: Vec<(ContactModel, Vec<Compared>)> =
        ContactModel::ALL.iter().map(|&m| (m, compare(m))).collect();
    let mut md = String::from(HEADER);
    for i in 0..runs[0].1.len() {
        let c = &runs[0].1[i];
        let o = c.oracle;
        let mut row = format!(
            "| {} | {} | {} |",
            c.case.name,
            o.patch,
            match o.body {
                crate::geometry::BodyKind::WingRail => "wing",
                _ => "nose",
            }
        );
        let cell = |f: &dyn Fn(&Compared) -> f64, oracle: f64, digits: usize| {
            let v: Vec<String> = runs
                .iter()
                .map(|(_, r)| format!("{:.*}", digits, f(&r[i])))
                .collect();
            format!(" {:.*} / {} |", digits, oracle, v.join(" / "))
        };
        row += &cell(&|c| c.force_at_approach * 1e-3, o.normal_force * 1e-3, 1);
        row += &cell(&|c| c.at_load.normal.p_max * 1e-6, o.max_pressure * 1e-6, 0);
        row += &cell(&|c| width(&c.at_load.normal) * 1e3, o.width * 1e3, 2);
        row += &cell(&|c| c.at_load.normal.area * 1e6, o.area * 1e6, 1);
        row += &cell(&|c| c.at_load.normal.approach * 1e3, o.approach * 1e3, 4);
        if c.case.problem == "creep" {
            row += &cell(&|c| c.forces.fx * 1e-3, o.fx * 1e-3, 2);
            row += &cell(&|c| c.forces.fy * 1e-3, o.fy * 1e-3, 2);
        } else {
            row += " | |";
        }
        let _ = writeln!(md, "{row}");
    }
    let root = std::path::Path::new(crate::REPO_ROOT);
    let out = root.join("docs/reference/contact/validation.md");
    crate::fsutil::atomic_write(&out, md.as_bytes()).unwrap();
    // The lateral pressure profile of the reference nose at 450 mm: CONTACT's largest element
    // pressure per lateral position beside each model's, both about their peak's position.
    let case = "fbnose_x450_y0";
    let csv =
        std::fs::read_to_string(root.join(format!("docs/reference/contact/pressure_{case}.csv")))
            .unwrap();
    let mut field: Vec<[f64; 2]> = Vec::new();
    for l in csv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("x_mm"))
    {
        let v: Vec<f64> = l.split(',').map(|t| t.trim().parse().unwrap()).collect();
        match field.iter_mut().find(|q| (q[0] - v[1]).abs() < 1e-9) {
            Some(q) => q[1] = q[1].max(v[2]),
            None => field.push([v[1], v[2]]),
        }
    }
    field.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let centre = |c: &mut Vec<[f64; 2]>| {
        let at = c.iter().fold(
            [0.0, f64::NEG_INFINITY],
            |m, q| if q[1] > m[1] { *q } else { m },
        )[0];
        c.iter_mut().for_each(|q| q[0] -= at);
    };
    centre(&mut field);
    let mut curves = vec![("CONTACT (exact)", field)];
    for (m, r) in &runs {
        let c = r.iter().find(|c| c.case.name == case).unwrap();
        let mut v = crate::contact::plot::lateral_profile(&c.at_load.normal, 60);
        centre(&mut v);
        curves.push((m.name(), v));
    }
    let svg = crate::contact::plot::lateral_pressure_svg(
        "Reference nose, 450 mm from TP, S1002, 90 kN: pressure across the patch",
        "lateral position from each curve's peak [mm] (largest pressure along x at each position)",
        &curves,
    );
    crate::fsutil::atomic_write(
        &root.join("docs/plots/contact_nose_x450.svg"),
        svg.as_bytes(),
    )
    .unwrap();
}

const HEADER: &str = "# frogbench's contact models beside CONTACT

Every patch of `cases.csv` except case `cw_x60_y13` (the wheel's field-side rim edge on the
chamfered wing corner at 87 degrees, 331 GPa: CONTACT's answer, not a reference value; frogbench's
search sees no rim contact, so its nose patch is not comparable either). Each cell: `CONTACT / hertz / kp / virail`. The rail section is taken at CONTACT's
contact position along the track. Force at approach: frogbench's normal force with the wheel
placed so that the patch's normal approach is CONTACT's; the other columns at the case's
vertical load (90 kN); lateral extent is twice the half-width; creep forces (on the wheel,
Kalker's signs) at CONTACT's creepages with friction 0.3. Written by the ignored test
`model_tests::contact::oracle_tests::write_validation_table` of `frogbench-study`.

| case | patch | body | F_n at approach kN | p_max MPa | lateral extent mm | area mm2 | approach mm | Fx kN | Fy kN |
|---|---|---|---|---|---|---|---|---|---|
";
