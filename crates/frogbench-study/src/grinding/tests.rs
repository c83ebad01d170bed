//! Tests of the grinding plan: a design against itself, against itself worn or raised by a known
//! depth, and bad settings (against its own slice export: `export::tests`).

use super::*;
use crate::geometry::test_designs::reference_design;
use crate::geometry::Crossing;

fn reference() -> Crossing {
    Crossing::new(&reference_design("ref_1in15_bspline").unwrap()).unwrap()
}

/// A crossing whose bodies are those of `inner` moved by `dz` (m), the nose only when
/// `nose_only`.
struct Shifted<'a> {
    inner: &'a Crossing,
    dz: f64,
    nose_only: bool,
}

impl CrossingGeometry for Shifted<'_> {
    fn bodies_at(&self, x: f64) -> Vec<Body> {
        self.inner
            .bodies_at(x)
            .into_iter()
            .map(|b| {
                if self.nose_only && b.kind != BodyKind::NoseRail {
                    return b;
                }
                Body {
                    kind: b.kind,
                    profile: b.profile.translated(0.0, self.dz),
                }
            })
            .collect()
    }
    fn x_range(&self) -> (f64, f64) {
        self.inner.x_range()
    }
}

fn settings() -> GrindSettings {
    GrindSettings {
        to: Some(0.6),
        step: 0.05,
        ..GrindSettings::default()
    }
}

#[test]
fn a_design_against_itself_is_zero_everywhere() {
    let c = reference();
    let plan = grinding_plan(&c, &c, &settings()).unwrap();
    assert_eq!(plan.sections.len(), 13);
    assert_eq!(plan.sections[0].x, 0.0);
    for s in &plan.sections {
        assert!(s.unmatched.is_empty());
        for b in &s.bodies {
            assert!(b.depth.iter().all(|d| *d == 0.0), "x = {}", s.x);
            assert_eq!((b.removed_area, b.missing_area), (0.0, 0.0));
            assert!(b.missing.is_empty());
        }
    }
    for t in &plan.totals {
        assert_eq!((t.removed_volume, t.missing_volume), (0.0, 0.0));
    }
    let kinds: Vec<BodyKind> = plan.totals.iter().map(|t| t.kind).collect();
    assert_eq!(kinds, [BodyKind::NoseRail, BodyKind::WingRail]);
}

/// Removal `d` over a raised head: exactly `d` wherever the head is above the floor, so the
/// area lies between `d` times the head's width at the floor and at `d` below it.
#[test]
fn a_measured_crossing_raised_or_worn_by_a_known_depth_returns_that_depth() {
    let c = reference();
    let d = 0.8e-3;
    for (dz, removal) in [(d, true), (-d, false)] {
        let m = Shifted {
            inner: &c,
            dz,
            nose_only: true,
        };
        let s = settings();
        let plan = grinding_plan(&c, &m, &s).unwrap();
        let nose = plan.totals_of(BodyKind::NoseRail).unwrap();
        let wing = plan.totals_of(BodyKind::WingRail).unwrap();
        assert_eq!((wing.removed_volume, wing.missing_volume), (0.0, 0.0));
        let (deep, none) = if removal {
            (nose.max_removal, nose.max_missing)
        } else {
            (nose.max_missing, nose.max_removal)
        };
        // A vertical shift is `d` vertically everywhere; normal to the surface it is `d` on the
        // crown (slope below 0.045 on the grid: cosine above 0.999).
        assert!((deep.depth - d).abs() < 1e-3 * d, "{deep:?}");
        assert_eq!(none.depth, 0.0);
        assert_eq!(nose.sections_missing, if removal { 0 } else { 13 });
        for sec in &plan.sections {
            let b = sec
                .bodies
                .iter()
                .find(|b| b.kind == BodyKind::NoseRail)
                .unwrap();
            // The middle of the highest run of grid points (a flat top is a run of equal
            // heights whose ends touch the flanks).
            let zmax = b.z_design.iter().fold(f64::NEG_INFINITY, |a, z| a.max(*z));
            let top: Vec<usize> = (0..b.depth.len())
                .filter(|&i| b.z_design[i] >= zmax - 1e-9)
                .collect();
            let mid = b.depth[top[top.len() / 2]];
            assert!((mid.abs() - d).abs() < 1e-3 * d, "x = {}: {mid}", sec.x);
            let area = if removal {
                b.removed_area
            } else {
                b.missing_area
            };
            let opposite = if removal {
                b.missing_area
            } else {
                b.removed_area
            };
            assert_eq!(opposite, 0.0);
            // The floor is `window` below the lower top; the head's width there and `d` lower
            // (measured on the design) bound the area.
            let body = c
                .bodies_at(sec.x)
                .into_iter()
                .find(|b| b.kind == BodyKind::NoseRail)
                .unwrap();
            let f = b.floor + if removal { 0.0 } else { d };
            // Near TP the nose does not reach the floor: its whole width counts.
            let bb = body.profile.bbox();
            let full = bb.y_max - bb.y_min;
            let w_top = body.profile.width_at_height(f).unwrap_or(full);
            let w_low = body.profile.width_at_height(f - d).unwrap_or(full);
            let tol = 2.0 * s.dy * d;
            assert!(
                area >= d * w_top - tol && area <= d * w_low + tol,
                "x = {}: {area:e} outside [{:e}, {:e}]",
                sec.x,
                d * w_top,
                d * w_low
            );
            if !removal {
                assert_eq!(b.missing.len(), 1, "x = {}", sec.x);
            }
        }
        // Volume: the trapezoid of the areas over x.
        let areas: Vec<(f64, f64)> = plan
            .sections
            .iter()
            .map(|s| {
                let b = &s.bodies[0];
                (s.x, b.removed_area + b.missing_area)
            })
            .collect();
        let v: f64 = areas
            .windows(2)
            .map(|w| 0.5 * (w[1].0 - w[0].0) * (w[0].1 + w[1].1))
            .sum();
        let got = nose.removed_volume + nose.missing_volume;
        assert!((got - v).abs() <= 1e-15, "{got:e} {v:e}");
    }
}

#[test]
fn bad_settings_name_the_flag() {
    let c = reference();
    let bad = [
        (
            GrindSettings {
                step: 0.0,
                ..settings()
            },
            "--step-mm",
        ),
        (
            GrindSettings {
                dy: f64::NAN,
                ..settings()
            },
            "--dy-mm",
        ),
        (
            GrindSettings {
                window: -1.0,
                ..settings()
            },
            "--window-mm",
        ),
        (
            GrindSettings {
                tolerance: f64::INFINITY,
                ..settings()
            },
            "--tolerance-mm",
        ),
        (
            GrindSettings {
                step: 1e-12,
                ..settings()
            },
            "--step-mm",
        ),
        (
            GrindSettings {
                dy: 1e-12,
                ..settings()
            },
            "--dy-mm",
        ),
        (
            GrindSettings {
                from: Some(0.5),
                to: Some(0.2),
                ..settings()
            },
            "no sections",
        ),
    ];
    for (s, flag) in bad {
        let e = grinding_plan(&c, &c, &s).unwrap_err().to_string();
        assert!(e.contains(flag), "{flag}: {e}");
    }
}
