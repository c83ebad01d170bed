//! Test support: reference results of CONTACT (E.A.H. Vollebregt's exact half-space solver,
//! eve70a/CONTACT, Apache-2.0) for the wheel on crossing noses, from
//! `docs/reference/contact/cases.csv` (written by `tools/contact-fixtures/make_fixtures.py`; the
//! README beside the table names the inputs, the conventions and CONTACT's version).
//!
//! [`load_cases`] reads the table; [`FixtureCase::inputs`] builds frogbench's inputs of a case
//! from the same profile files CONTACT read: the wheel table, the rail bodies at `x` (through
//! the `.slcs` reader and [`MeasuredCrossing`]) and the wheel placement. All values are SI and
//! in frogbench's conventions (forces on the wheel, Kalker's creepages; contact angle positive
//! towards flange contact); the table's columns are in mm, kN, MPa, degrees.

use crate::contact::search::DEFAULT_GRID;
use crate::contact::search::{
    search, GeometricContact, SearchSettings, SurfaceTable, WheelPlacement,
};
use crate::contact::wheel_rail::WheelRailContact;
use crate::contact::Creepage;
use crate::geometry::{BodyKind, CrossingGeometry};
use crate::geometry::{MeasuredCrossing, MeasuredSource};
use crate::profile::{Profile, ProfileKind};
use crate::profile_io::{read_profile, read_slcs, ReadOptions};
use std::path::{Path, PathBuf};

/// The fixture table, relative to the repository root.
pub const CASES_CSV: &str = "docs/reference/contact/cases.csv";
/// Half the track gauge used for the creepage lever arms, m (1435 mm track).
const HALF_GAUGE: f64 = 0.7175;
/// Nominal wheel radius of every case, m.
const R0: f64 = 0.46;

/// CONTACT's result for one contact patch (SI, frogbench's conventions).
#[derive(Debug, Clone, PartialEq)]
pub struct FixturePatch {
    /// Patch number in CONTACT's output (1-based).
    pub patch: usize,
    /// The rail body carrying it (`NoseRail` or `WingRail`).
    pub body: BodyKind,
    /// Creepages of the patch as CONTACT computed them, converted to Kalker's sign (1/m spin).
    pub creepage: Creepage,
    /// Normal force, N.
    pub normal_force: f64,
    /// Normal approach, m.
    pub approach: f64,
    /// Largest element pressure, Pa.
    pub max_pressure: f64,
    /// Extent of the contact area along CONTACT's inclined lateral axis, m.
    pub width: f64,
    /// Extent of the contact area in the rolling direction, m.
    pub length: f64,
    /// Contact area (elements in contact times element area), m^2.
    pub area: f64,
    /// Lateral position of CONTACT's contact reference point on the rail, m (rail frame).
    pub y_rail: f64,
    /// Height of that point, m (rail frame, z up).
    pub z_rail: f64,
    /// Lateral position on the rail of CONTACT's largest element pressure, m.
    pub y_pmax: f64,
    /// Position of CONTACT's contact reference point along the track, m (ahead of the wheel
    /// where the rail rises).
    pub x_contact: f64,
    /// Lateral position of the reference point on the wheel profile (S), m.
    pub s_wheel: f64,
    /// Contact angle, rad (frogbench's sign).
    pub contact_angle: f64,
    /// Longitudinal creep force on the wheel, N.
    pub fx: f64,
    /// Lateral creep force on the wheel (contact frame), N.
    pub fy: f64,
    /// Spin moment on the wheel about the contact normal, N m.
    pub mz: f64,
    /// Element sizes of CONTACT's grid (rolling direction, lateral), m.
    pub element: (f64, f64),
}

/// One case: a wheel position on a rail slice set, and CONTACT's patches.
#[derive(Debug, Clone, PartialEq)]
pub struct FixtureCase {
    /// Case name (the `.inp`/`.out` stem in `docs/reference/contact/`).
    pub name: String,
    /// `normal` (frictionless normal problem) or `creep` (steady rolling with friction).
    pub problem: String,
    /// Wheel profile file, relative to the repository root.
    pub wheel_file: PathBuf,
    /// Rail slice set (`.slcs`), relative to the repository root.
    pub rail_file: PathBuf,
    /// Longitudinal position along the slice set, m.
    pub x: f64,
    /// Lateral position of the wheel's tape-circle point in the rail frame, m.
    pub wheel_y: f64,
    /// Vertical wheel load, N.
    pub load: f64,
    /// Friction coefficient (0 for normal problems).
    pub mu: f64,
    /// CONTACT's patches, in its order.
    pub patches: Vec<FixturePatch>,
}

/// frogbench's inputs for one case.
#[derive(Debug, Clone)]
pub struct FixtureInputs {
    /// The contact model of the wheel (the wheel table, `r0` = 460 mm, the case's friction).
    pub contact: WheelRailContact,
    /// Rail bodies at the case's `x`: kind and surface table.
    pub bodies: Vec<(BodyKind, SurfaceTable)>,
    /// The wheel placement with `z = 0` (to be found, e.g. by [`FixtureInputs::loaded`]).
    pub placement: WheelPlacement,
}

impl FixtureInputs {
    /// The body tables in the order of [`FixtureInputs::bodies`].
    pub fn tables(&self) -> Vec<&SurfaceTable> {
        self.bodies.iter().map(|(_, t)| t).collect()
    }

    /// The placement at which frogbench's Hertz model carries `load` (N) vertically.
    pub fn loaded(&self, load: f64) -> WheelPlacement {
        let z = self
            .contact
            .height_for_load(self.placement, &self.tables(), load)
            .expect("height for the load");
        WheelPlacement {
            z,
            ..self.placement
        }
    }

    /// The penetrating candidates of frogbench's search at `at`.
    pub fn candidates(&self, at: WheelPlacement) -> Vec<GeometricContact> {
        let mut out = Vec::new();
        search(
            &self.contact.wheel,
            at,
            &self.tables(),
            &SearchSettings::default(),
            &mut out,
        );
        out
    }
}

fn repo(rel: &Path) -> PathBuf {
    Path::new(crate::REPO_ROOT).join(rel)
}

/// Reads the fixture table; panics with the line on a malformed row (test support).
pub fn load_cases() -> Vec<FixtureCase> {
    let path = repo(Path::new(CASES_CSV));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let mut cases: Vec<FixtureCase> = Vec::new();
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), header.len(), "{CASES_CSV}: row {}", n + 1);
        let s = |k: &str| f[header.iter().position(|h| *h == k).expect(k)];
        let v = |k: &str| -> f64 { s(k).parse().unwrap_or(f64::NAN) };
        let mm = |k: &str| v(k) * 1e-3;
        let patch = FixturePatch {
            patch: s("patch").parse().expect("patch number"),
            body: match s("body") {
                "wing" => BodyKind::WingRail,
                _ => BodyKind::NoseRail,
            },
            creepage: Creepage {
                xi: v("xi"),
                eta: v("eta"),
                phi: v("phi_per_mm") * 1e3,
            },
            normal_force: v("normal_force_kn") * 1e3,
            approach: mm("approach_mm"),
            max_pressure: v("max_pressure_mpa") * 1e6,
            width: mm("width_mm"),
            length: mm("length_mm"),
            area: v("area_mm2") * 1e-6,
            y_rail: mm("y_rail_mm"),
            z_rail: mm("z_rail_mm"),
            y_pmax: mm("y_pmax_mm"),
            x_contact: mm("x_contact_mm"),
            s_wheel: mm("s_wheel_mm"),
            contact_angle: v("contact_angle_deg").to_radians(),
            fx: v("fx_n"),
            fy: v("fy_n"),
            mz: v("mz_nm"),
            element: (mm("dx_mm"), mm("dy_mm")),
        };
        match cases.last_mut() {
            Some(c) if c.name == s("case") => c.patches.push(patch),
            _ => cases.push(FixtureCase {
                name: s("case").to_string(),
                problem: s("problem").to_string(),
                wheel_file: s("wheel_file").into(),
                rail_file: s("rail_file").into(),
                x: mm("x_mm"),
                wheel_y: mm("wheel_y_mm"),
                load: v("load_kn") * 1e3,
                mu: v("mu"),
                patches: vec![patch],
            }),
        }
    }
    cases
}

impl FixtureCase {
    /// frogbench's inputs of the case, read from the same files as CONTACT's.
    pub fn inputs(&self) -> FixtureInputs {
        self.inputs_at(self.x)
    }

    /// As [`FixtureCase::inputs`] with the rail bodies taken at `x` (m) instead of the
    /// wheel's position: at CONTACT's contact position, which lies ahead of the wheel where
    /// the rail rises along the track (`x_contact_mm`).
    pub fn inputs_at(&self, x: f64) -> FixtureInputs {
        let opts = ReadOptions::default();
        let wheel = read_profile(repo(&self.wheel_file), &opts).expect("wheel profile");
        let wheel = SurfaceTable::from_profile(&wheel, DEFAULT_GRID);
        let set = read_slcs(repo(&self.rail_file), &opts).expect("slice set");
        let crossing = MeasuredCrossing::new(vec![MeasuredSource {
            kind: BodyKind::NoseRail,
            part_kinds: vec![],
            anchored: false,
            set,
        }])
        .expect("measured crossing");
        let bodies = crossing
            .bodies_at(x)
            .into_iter()
            .flat_map(|b| split_at_flangeway(&b.profile))
            .map(|(k, p)| (k, SurfaceTable::from_profile(&p, DEFAULT_GRID)))
            .collect();
        FixtureInputs {
            contact: WheelRailContact::new(wheel, R0, self.mu, HALF_GAUGE),
            bodies,
            placement: WheelPlacement {
                y: self.wheel_y,
                z: 0.0,
                roll: 0.0,
            },
        }
    }
}

/// Depth below a body's top beyond which an interior lowest point is a flangeway floor, m.
const FLANGEWAY_DEPTH: f64 = 0.02;

/// Splits a body that holds nose and wing in one polyline (CONTACT's `cross+wing.slcs`) at the
/// lowest point of its flangeway: the nose on the small-y side, the wing beyond. Other bodies
/// are returned whole, as nose rails.
fn split_at_flangeway(p: &Profile) -> Vec<(BodyKind, Profile)> {
    let pts = p.points();
    let (k, low) =
        pts.iter().enumerate().fold(
            (0, f64::INFINITY),
            |a, (i, q)| if q[1] < a.1 { (i, q[1]) } else { a },
        );
    let top = |r: &[[f64; 2]]| r.iter().map(|q| q[1]).fold(f64::NEG_INFINITY, f64::max);
    let interior = k > 2 && k + 3 < pts.len();
    if interior && top(&pts[..k]) - low > FLANGEWAY_DEPTH && top(&pts[k..]) - low > FLANGEWAY_DEPTH
    {
        let part = |r: &[[f64; 2]]| Profile::new("fixture", ProfileKind::Rail, r.to_vec(), &[]);
        if let (Ok(nose), Ok(wing)) = (part(&pts[..=k]), part(&pts[k..])) {
            return vec![(BodyKind::NoseRail, nose), (BodyKind::WingRail, wing)];
        }
    }
    vec![(BodyKind::NoseRail, p.clone())]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_complete() {
        let cases = load_cases();
        assert!(cases.len() >= 20, "{} cases", cases.len());
        for c in &cases {
            assert!(!c.patches.is_empty(), "{}", c.name);
            assert!(
                c.x.is_finite() && c.wheel_y.is_finite() && c.load > 0.0,
                "{}",
                c.name
            );
            assert!(
                c.mu.is_finite() && repo(&c.rail_file).exists(),
                "{}",
                c.name
            );
            for (i, p) in c.patches.iter().enumerate() {
                assert_eq!(p.patch, i + 1, "{}", c.name);
                // Every field of the patch is finite: Debug prints NaN and infinities by name.
                let all = format!("{p:?}");
                assert!(
                    !all.contains("NaN") && !all.contains("inf"),
                    "{}: {all}",
                    c.name
                );
                assert!(p.normal_force > 0.0 && p.area > 0.0, "{}", c.name);
            }
        }
    }

    /// Patches frogbench's search is known not to find: the rim edge of the wheel's field side
    /// (contact angle 87 degrees) on the wing's chamfered gauge corner, an edge contact.
    const NOT_FOUND: &[(&str, usize)] = &[("cw_x60_y13", 1)];

    /// For every CONTACT patch, the deepest candidate of frogbench's search on the same body,
    /// at the height where the Hertz model carries the load, lies within 0.5 mm laterally of
    /// CONTACT's contact reference point, or of its pressure peak: on the wide, asymmetric
    /// patches of the testbank noses (the patch running from the shoulder onto the flat top)
    /// CONTACT's reference point, the centre of its contact region, lies 1.5-2.2 mm field-side
    /// of the pressure peak, where frogbench's deepest point is.
    #[test]
    fn search_finds_contact_where_contact_does() {
        let mut bad = Vec::new();
        for c in load_cases() {
            let inp = c.inputs();
            let cands = inp.candidates(inp.loaded(c.load));
            for p in &c.patches {
                let deepest = cands
                    .iter()
                    .filter(|g| inp.bodies[g.body].0 == p.body)
                    .max_by(|a, b| a.penetration.total_cmp(&b.penetration));
                let known_missing = NOT_FOUND.contains(&(c.name.as_str(), p.patch));
                let near = |g: &GeometricContact| {
                    (g.y - p.y_rail).abs() <= 0.5e-3 || (g.y - p.y_pmax).abs() <= 0.5e-3
                };
                match (deepest, known_missing) {
                    (None, true) => {}
                    (Some(g), false) if near(g) => {}
                    (g, _) => bad.push(format!(
                        "{} patch {}: frogbench y = {:?} mm, CONTACT {:.3} mm (peak {:.3} mm)",
                        c.name,
                        p.patch,
                        g.map(|g| g.y * 1e3),
                        p.y_rail * 1e3,
                        p.y_pmax * 1e3
                    )),
                }
            }
        }
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }
}
