//! Internal consistency of CONTACT's fixture table on the S&C benchmark crossing
//! (`docs/reference/contact/uk_cases.csv`, written by
//! `tools/contact-fixtures/make_uk_fixtures.py`; its README names the columns).
//!
//! The table is CONTACT's answer for the S1002 wheel on `profiles/measured/uk_crossing.slcs` at
//! 90 kN, with the undeformed gap recomputed from the slices beside CONTACT's. These tests read
//! only the committed table: every solved case has its patches, every patch lies on a named
//! body, the patches' vertical forces sum to the load where CONTACT's surface matches the
//! slices, and the cases marked as matching are exactly the trusted positions the README lists,
//! within the gap tolerance it gives.

use std::collections::BTreeMap;
use std::path::PathBuf;

/// The table, relative to the repository root.
const TABLE: &str = "docs/reference/contact/uk_cases.csv";
/// Vertical wheel load of every case, kN.
const LOAD_KN: f64 = 90.0;
/// How closely the patches' vertical forces sum to the load, kN: CONTACT's Newton iteration on
/// the wheelset height stops within 1e-5 relative (EPS); the table's 6 significant digits and
/// the normal forces' 4 in CONTACT's output leave a few 10 N.
const LOAD_TOL_KN: f64 = 0.1;
/// The gap tolerance of "CONTACT's surface matches the slices", mm (the script's TOL_GAP).
const TOL_GAP_MM: f64 = 0.05;
/// The cases whose CONTACT surface matches the slices (README: the trusted positions).
const TRUSTED: &[&str] = &[
    "uk_x-300_y0",
    "uk_x-300_y-3",
    "uk_x-300_y+3",
    "uk_x-150_y0",
    "uk_x225_y0",
    "uk_x250_y0",
    "uk_x250_y-3",
    "uk_x250_y+3",
    "uk_x275_y0",
    "uk_x300_y0",
    "uk_x400_y0",
    "uk_x400_y-3",
    "uk_x400_y+3",
    "uk_x600_y0",
    "uk_x800_y0",
    "uk_x800_y-3",
    "uk_x800_y+3",
    "uk_x900_y0",
    "uk_x1300_y0",
];

struct Row(BTreeMap<String, String>);

impl Row {
    fn s(&self, k: &str) -> &str {
        self.0
            .get(k)
            .unwrap_or_else(|| panic!("{TABLE}: no column {k}"))
    }
    fn v(&self, k: &str) -> f64 {
        let s = self.s(k);
        s.parse()
            .unwrap_or_else(|_| panic!("{TABLE}: {k} = {s:?} of {}", self.s("case")))
    }
}

fn rows() -> Vec<Row> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(TABLE);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_owned)
        .collect();
    lines
        .enumerate()
        .map(|(n, l)| {
            assert!(!l.contains('"'), "{TABLE}: row {} is quoted", n + 1);
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), header.len(), "{TABLE}: row {}", n + 1);
            Row(header
                .iter()
                .cloned()
                .zip(f.iter().map(|s| s.to_string()))
                .collect())
        })
        .collect()
}

/// Rows per case, in table order.
fn by_case(rows: &[Row]) -> Vec<(String, Vec<&Row>)> {
    let mut out: Vec<(String, Vec<&Row>)> = Vec::new();
    for r in rows {
        let c = r.s("case");
        match out.last_mut() {
            Some((name, rs)) if name == c => rs.push(r),
            _ => {
                assert!(
                    out.iter().all(|(n, _)| n != c),
                    "{TABLE}: case {c} not contiguous"
                );
                out.push((c.to_owned(), vec![r]));
            }
        }
    }
    out
}

fn solved(rs: &[&Row]) -> bool {
    rs.iter().all(|r| r.s("patch") != "0")
}

#[test]
fn every_solved_case_has_numbered_patches_on_a_body() {
    let rows = rows();
    let cases = by_case(&rows);
    assert!(cases.len() >= 10, "{} cases", cases.len());
    for (c, rs) in &cases {
        if !solved(rs) {
            assert_eq!(rs.len(), 1, "{c}: an unsolved case has one row");
            assert!(rs[0].s("mismatch").contains("unsolved"), "{c}");
            assert_eq!(rs[0].s("surface_matches"), "no", "{c}");
            continue;
        }
        for (k, r) in rs.iter().enumerate() {
            assert_eq!(
                r.v("patch") as usize,
                k + 1,
                "{c}: patches numbered 1, 2, ..."
            );
            assert!(
                matches!(r.s("body"), "nose" | "wing"),
                "{c}: body {}",
                r.s("body")
            );
            assert!(r.v("normal_force_kn") > 0.0, "{c}");
            assert!(r.v("approach_mm") > 0.0, "{c}");
            assert!(r.v("max_pressure_mpa") > 0.0, "{c}");
            assert!(r.v("width_mm") > 0.0 && r.v("length_mm") > 0.0, "{c}");
            assert_eq!(r.v("load_kn"), LOAD_KN, "{c}");
        }
        // Two patches of one case lie on different bodies or apart on one.
        let nose = rs.iter().filter(|r| r.s("body") == "nose").count();
        let wing = rs.iter().filter(|r| r.s("body") == "wing").count();
        assert_eq!(nose + wing, rs.len(), "{c}");
    }
}

#[test]
fn the_patches_carry_the_vertical_load() {
    let rows = rows();
    for (c, rs) in by_case(&rows) {
        // Where CONTACT's surface is wrong its iteration on the wheelset height may stop short
        // of the load (the reason is then in `mismatch`).
        if !solved(&rs) || rs[0].s("surface_matches") != "yes" {
            continue;
        }
        // Normal problems (no tangential forces): the load is the sum of FN cos(angle).
        let fz: f64 = rs
            .iter()
            .map(|r| r.v("normal_force_kn") * r.v("contact_angle_deg").to_radians().cos())
            .sum();
        assert!(
            (fz - LOAD_KN).abs() <= LOAD_TOL_KN,
            "{c}: patches carry {fz:.3} kN vertically"
        );
        for r in &rs {
            assert!((r.v("vertical_force_sum_kn") - fz).abs() <= 0.01, "{c}");
        }
    }
}

#[test]
fn surface_flags_follow_the_gap_columns() {
    let rows = rows();
    for (c, rs) in by_case(&rows) {
        let flag = rs[0].s("surface_matches");
        assert!(rs.iter().all(|r| r.s("surface_matches") == flag), "{c}");
        let trusted = TRUSTED.contains(&c.as_str());
        assert_eq!(flag == "yes", trusted, "{c}: surface_matches = {flag}");
        if !solved(&rs) {
            continue;
        }
        for r in &rs {
            let g = r.v("gap_contact_mm") - r.v("gap_slices_mm");
            assert!((g - r.v("gap_diff_mm")).abs() < 1e-4, "{c}: gap_diff_mm");
            // CONTACT's gap: its final wheelset height less the patch's normal approach over
            // cos(contact angle).
            let gc =
                r.v("z_ws_mm") - r.v("approach_mm") / r.v("contact_angle_deg").to_radians().cos();
            assert!(
                (gc - r.v("gap_contact_mm")).abs() < 1e-4,
                "{c}: gap_contact_mm"
            );
            if trusted {
                assert!(g.abs() <= TOL_GAP_MM, "{c}: gap differs by {g:.4} mm");
                let dz = r.v("z_rail_diff_mm");
                assert!(
                    dz.abs() <= TOL_GAP_MM,
                    "{c}: rail height differs by {dz:.4} mm"
                );
                assert!(r.s("mismatch").is_empty(), "{c}");
            }
        }
        if !trusted {
            assert!(
                !rs[0].s("mismatch").is_empty(),
                "{c}: a mismatch names its reason"
            );
        }
        // The first touch of CONTACT's surfaces is the smallest of its patches' gaps (within
        // the Newton iteration's first step) where it matches the slices.
        if trusted {
            let gmin = rs
                .iter()
                .map(|r| r.v("gap_contact_mm"))
                .fold(f64::INFINITY, f64::min);
            let first = rs[0].v("z_ws_first_touch_mm");
            assert!(
                (gmin - first).abs() <= TOL_GAP_MM,
                "{c}: first touch {first}"
            );
        }
    }
}
