//! Tests of the design files' schema, their resolution into SI and the design's constraints.

use super::*;
use crate::geometry::{Constraint, ResolvedSection};

/// The models' tests build the reference designs in SI by hand (the models read no design
/// file): each must equal the resolution of its file here, so that a changed reference file
/// fails this test until the models' copy follows it.
#[test]
fn the_models_test_designs_are_the_reference_files_resolved() {
    for (name, _) in REFERENCE_DESIGNS {
        let models = frogbench_models::geometry::test_designs::reference_design(name).unwrap();
        let file = reference_design(name).unwrap().resolve().unwrap();
        assert_eq!(models, file, "{name}");
    }
}

#[test]
fn the_reference_files_resolve_to_their_values_in_si() {
    // profiles/crossings/ref_1in9_25_56e1_bspline.toml, every default filled in.
    let r = reference_design("ref_1in9_25_56e1_bspline")
        .unwrap()
        .resolve()
        .unwrap();
    assert_eq!(r.rail, RailName::R56E1);
    assert_eq!(r.interpolation, Interpolation::Thesis);
    assert_eq!(r.flangeway, 41.41 * 1e-3);
    assert_eq!(r.knuckle, -470.8 * 1e-3);
    assert_eq!(r.profile_spacing, 15.0 * 1e-3);
    assert_eq!(
        r.wing_raise,
        [3.16, 3.35, 3.35, 3.35, 3.30].map(|v| v * 1e-3)
    );
    assert_eq!(r.x_sections[4], 648.2 * 1e-3);
    assert_eq!(
        r.section,
        ResolvedSection::BSpline {
            lambda: 0.333_333_333_333_333_3,
            tan_gamma: 1.0 / 25.0
        }
    );
    // The end of the nose defaults to the head width times alpha (70 alpha for 54E1).
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    d.control_x_mm.iv = None;
    d.rail = RailName::R60E1;
    assert_eq!(d.resolve().unwrap().x_sections[4], 72.0 * 15.0 * 1e-3);
    assert_eq!(
        d.construction(),
        "linear, profiles every 15 mm, cubic through them"
    );
    // A design's crossing is the models' crossing of its resolution.
    let c = d.crossing().unwrap();
    assert_eq!(*c.design(), d.resolve().unwrap());
    d.nose = NoseSection::BSpline {
        h_mm: 15.0,
        t_mm: 2.0,
        lambda: 0.3,
        gamma_deg: None,
    };
    assert!(matches!(d.crossing(), Err(DesignError::OutOfBounds { .. })));
}

#[test]
fn reference_designs_load_and_validate() {
    for (name, _) in REFERENCE_DESIGNS {
        let d = reference_design(name).unwrap();
        let r = d.resolve().unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(r.x_sections.windows(2).all(|w| w[0] < w[1]), "{name}");
        assert_eq!(r.heights[4], 0.014, "{name}");
    }
    let r = reference_design("ref_1in15_bspline")
        .unwrap()
        .resolve()
        .unwrap();
    let mm = r.x_sections.map(|v| (v * 1e3).round());
    assert_eq!(mm, [0.0, 150.0, 300.0, 600.0, 1050.0]);
    let h = r.heights.map(|v| (v * 1e6).round() / 1e3);
    assert_eq!(h, [-14.0, 4.0, 9.0, 11.0, 14.0]);
    assert!((r.knuckle + 0.630).abs() < 1e-12);
    let r = reference_design("ref_1in15_semi_ellipse")
        .unwrap()
        .resolve()
        .unwrap();
    let h = r.heights.map(|v| (v * 1e6).round() / 1e3);
    assert_eq!(h, [-14.0, 4.0, 9.0, 11.0, 14.0]);
}

#[test]
fn every_bound_of_the_resolver_is_a_row_of_the_range_table() {
    let keys = [
        "alpha",
        "inclination_one_in",
        "flangeway_mm",
        "knuckle_mm",
        "control_x_mm.ii",
        "control_x_mm.iv",
        "nose_height_mm.i",
        "nose_height_mm.iii",
        "nose_height_mm.iv",
        "wing_raise_mm.v",
        "profile_spacing_mm",
        "buildable.nose.gamma_deg",
        "nose.a1_mm",
        "nose.b2_mm",
        "nose.h_mm",
        "nose.t_mm",
        "nose.lambda",
        "nose.gamma_deg",
    ];
    for k in keys {
        assert!(crate::ranges::crossing(k).is_some(), "{k}");
    }
    // The table's row decides: its bounds are the ones the resolver reports.
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    d.alpha = 31.0;
    let r = crate::ranges::crossing("alpha").unwrap();
    assert_eq!(
        d.resolve().unwrap_err(),
        DesignError::OutOfBounds {
            variable: "alpha".into(),
            value: 31.0,
            lower: r.lower,
            upper: r.upper
        }
    );
    let e = super::resolve::in_bounds("no.such.key", 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "no.such.key = 1 is outside its bounds [NaN, NaN]");
}

#[test]
fn round_trip_through_toml() {
    let d = reference_design("ref_1in15_bspline").unwrap();
    let text = d.to_toml_string().unwrap();
    let back = CrossingDesign::from_toml_str(&text).unwrap();
    assert_eq!(d, back);
}

#[test]
fn out_of_bounds_errors_name_the_variable_value_and_bounds() {
    let mut d = reference_design("ref_1in15_semi_ellipse").unwrap();
    d.nose = NoseSection::SemiEllipse {
        a1_mm: 4.0,
        b1_mm: 4.0,
        a2_mm: 19.5,
        b2_mm: 9.0,
    };
    let e = d.resolve().unwrap_err();
    assert_eq!(
        e,
        DesignError::OutOfBounds {
            variable: "nose.a2_mm".into(),
            value: 19.5,
            lower: 2.0,
            upper: 18.0
        }
    );
    assert_eq!(
        e.to_string(),
        "nose.a2_mm = 19.5 is outside its bounds [2, 18]"
    );
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    d.nose = NoseSection::BSpline {
        h_mm: 9.0,
        t_mm: 2.0,
        lambda: -0.3,
        gamma_deg: None,
    };
    let msg = d.resolve().unwrap_err().to_string();
    assert_eq!(msg, "nose.lambda = -0.3 is outside its bounds [-0.2, 1]");
    d.nose = NoseSection::BSpline {
        h_mm: 15.0,
        t_mm: 2.0,
        lambda: 0.3,
        gamma_deg: None,
    };
    assert!(d
        .resolve()
        .unwrap_err()
        .to_string()
        .starts_with("nose.h_mm = 15"));
    d.nose = NoseSection::BSpline {
        h_mm: f64::NAN,
        t_mm: 2.0,
        lambda: 0.3,
        gamma_deg: None,
    };
    assert!(d
        .resolve()
        .unwrap_err()
        .to_string()
        .starts_with("nose.h_mm = NaN"));
}

#[test]
fn structural_errors() {
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    d.nose_height_mm.iii = Some(8.0);
    let e = d.resolve().unwrap_err();
    assert!(
        matches!(e, DesignError::HeightConflict { section: "III", .. }),
        "{e}"
    );
    d.nose_height_mm.iii = Some(9.0); // the same value is accepted
    d.resolve().unwrap();
    d.nose_height_mm.i = Some(2.0);
    assert!(d
        .resolve()
        .unwrap_err()
        .to_string()
        .starts_with("nose_height_mm.i = 2"));
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    d.control_x_mm.v = Some(250.0);
    let e = d.resolve().unwrap_err().to_string();
    assert!(e.contains("control_x_mm.v = 250"), "{e}");
}

#[test]
fn unknown_fields_are_rejected() {
    let text = "alpha = 15\nflangeway_mm = 42\ncolour = 'red'\n[nose]\ntype = 'bspline'\n\
                h_mm = 9\nt_mm = 2\nlambda = 0.3\n";
    let e = CrossingDesign::from_toml_str(text).unwrap_err().to_string();
    assert!(e.contains("colour"), "{e}");
    let text = "alpha = 15\nflangeway_mm = 42\n[nose]\ntype = 'bspline'\n\
                h_mm = 9\nt_mm = 2\nlambda = 0.3\nlamda = 1\n";
    let e = CrossingDesign::from_toml_str(text).unwrap_err().to_string();
    assert!(e.contains("lamda"), "{e}");
}

#[test]
fn reference_designs_are_feasible() {
    for name in [
        "ref_1in15_semi_ellipse",
        "ref_1in15_bspline",
        "ref_1in9_bspline",
    ] {
        let d = reference_design(name).unwrap();
        let cs = constraints(&d);
        for c in &cs {
            assert!(c.feasible, "{name}: {} = {}", c.name, c.value);
        }
        assert!(cs.iter().any(|c| c.name == "flangeway >= 34 mm"));
    }
    for name in ["ref_1in12_60e1_bspline", "ref_1in9_25_56e1_bspline"] {
        let d = reference_design(name).unwrap();
        for c in constraints(&d) {
            assert!(c.feasible, "{name}: {} = {}", c.name, c.value);
        }
    }
}

#[test]
fn constraints_on_the_built_crossing_are_those_of_the_design() {
    // The workbench passes the crossing it built for the design view; the values must be the
    // ones the design gives alone, bit for bit, for feasible and infeasible designs.
    let mut designs: Vec<CrossingDesign> = ["ref_1in15_semi_ellipse", "ref_1in15_bspline"]
        .iter()
        .map(|n| reference_design(n).unwrap())
        .collect();
    let mut zig = designs[1].clone();
    zig.nose = NoseSection::BSpline {
        h_mm: 9.0,
        t_mm: 2.0,
        lambda: 1.0,
        gamma_deg: None,
    };
    designs.push(zig);
    for d in &designs {
        let c = d.crossing().unwrap();
        let bits = |cs: Vec<Constraint>| -> Vec<(String, u64)> {
            cs.into_iter()
                .map(|c| (c.name, c.value.to_bits()))
                .collect()
        };
        assert_eq!(bits(constraints_on(d, Some(&c))), bits(constraints(d)));
    }
}

#[test]
fn a_bad_semi_ellipse_design_is_infeasible() {
    let mut d = reference_design("ref_1in15_semi_ellipse").unwrap();
    // Wider and higher at B than at C, and too wide at C: b1 > b2, a1 > a2, a2 beyond its
    // side limit (flangeway 42 - 10 - 19 = 13 mm... at C: 62 - 10 - 19 = 33 mm < 34).
    d.nose = NoseSection::SemiEllipse {
        a1_mm: 12.0,
        b1_mm: 12.0,
        a2_mm: 19.0,
        b2_mm: 6.0,
    };
    let cs = constraints(&d);
    let bad: Vec<&str> = cs
        .iter()
        .filter(|c| !c.feasible)
        .map(|c| c.name.as_str())
        .collect();
    for n in [
        "nose.a2_mm <= 18",
        "b1 <= b2",
        "height profile monotone",
        "flangeway >= 34 mm",
    ] {
        assert!(bad.contains(&n), "{n} not in {bad:?}");
    }
    assert!(!bad.contains(&"a1 <= a2"));
    let a1a2 = cs.iter().find(|c| c.name == "a1 <= a2").unwrap();
    assert!((a1a2.value - 12.0 / 19.0).abs() < 1e-12);
}

#[test]
fn a_zig_zag_bspline_section_is_infeasible() {
    let mut d = reference_design("ref_1in15_bspline").unwrap();
    // lambda = 1 pulls P3 onto the chord P0-P5: the section gets a dent.
    d.nose = NoseSection::BSpline {
        h_mm: 9.0,
        t_mm: 2.0,
        lambda: 1.0,
        gamma_deg: None,
    };
    let cs = constraints(&d);
    let convex = cs.iter().find(|c| c.name == "convex section V").unwrap();
    assert!(!convex.feasible, "{}", convex.value);
    // t = 6 and h = 14: V at 20 mm above IV's 14: the height profile falls.
    d.nose = NoseSection::BSpline {
        h_mm: 14.0,
        t_mm: 6.0,
        lambda: 0.3,
        gamma_deg: None,
    };
    let cs = constraints(&d);
    let m = cs
        .iter()
        .find(|c| c.name == "height profile monotone")
        .unwrap();
    assert!(!m.feasible && (m.value - 7.0).abs() < 1e-9, "{}", m.value);
}
