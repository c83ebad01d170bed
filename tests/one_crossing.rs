//! One crossing geometry per session: `geometry --check`, `geometry --at`, `simulate`,
//! `contact at`, `evaluate`, the campaigns, the no-terminal summary and the workbench's state
//! all use the crossing the session simulates (its measured crossing when it names one, else
//! its parametric design) and the same geometric constraints.

mod common;
use common::{bad_input, frogbench, json, short_session_toml, temp_dir};
use frogbench::app::{simulated, update, Action, App, Effect};
use frogbench_study::session::Session;
use std::path::{Path, PathBuf};

/// Where the nose is compared, mm from TP.
const X_MM: f64 = 300.0;

/// The short-passage default session in `d` as `name`, naming the testbank's one-polyline
/// crossing (`cross+wing.slcs`, lateral datum at the gauge point) as its measured crossing
/// when `measured`.
fn session(d: &Path, name: &str, measured: bool) -> PathBuf {
    let mut text = short_session_toml();
    if measured {
        let set = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/profiles/measured/cross+wing.slcs"
        );
        text = text.replacen(
            "rail = { library = \"54E1\" }",
            &format!(
                "rail = {{ library = \"54E1\" }}\nmeasured_crossing = [{{ path = \"{set}\", \
                 datum = \"gauge_point\" }}]"
            ),
            1,
        );
    }
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// `(name, value)` of a JSON constraint list.
fn named(v: &serde_json::Value) -> Vec<(String, f64)> {
    v.as_array()
        .expect("a constraint list")
        .iter()
        .map(|c| {
            (
                c["name"].as_str().unwrap().to_string(),
                c["value"].as_f64().unwrap(),
            )
        })
        .collect()
}

/// The workbench on `path`, started, with its reads of a measured crossing answered.
fn workbench(path: &Path) -> App {
    let s = Session::load(path).unwrap().session;
    let mut a = App::new(s, Some(path.to_path_buf()), path.parent().unwrap().into());
    let fx = update(&mut a, Action::Start);
    for e in fx {
        if let Effect::ReadMeasuredCrossing { session, base } = e {
            let answer = simulated::read_action(&session, &base);
            update(&mut a, answer);
        }
    }
    a
}

/// Checks that every path reports the same crossing and constraints as `geometry`, and
/// returns `geometry --check`'s constraints and `geometry --at X_MM`'s nose top, mm.
fn same_crossing_everywhere(p: &Path) -> (Vec<(String, f64)>, f64) {
    let f = p.to_str().unwrap();
    let check = json(&["geometry", f, "--check", "--json"]);
    let geometric = named(&check["constraints"]);
    let at = json(&["geometry", f, "--at", &X_MM.to_string(), "--json"]);
    let top = at["nose_top_mm"].as_f64().unwrap();

    // simulate: the same crossing, every geometric constraint with its value, and the nose
    // width at its impact as `geometry --at` gives it there.
    let sim = json(&["simulate", f, "--json"]);
    assert_eq!(sim["crossing"], check["crossing"]);
    let simulated = named(&sim["constraints"]);
    for c in &geometric {
        assert!(
            simulated.contains(c),
            "{c:?} not in simulate's {simulated:?}"
        );
    }
    let impact = sim["impact_x_mm"].as_f64().expect("an impact");
    let at_impact = json(&["geometry", f, "--at", &impact.to_string(), "--json"]);
    let width = at_impact["nose_width_mm"].as_f64().unwrap();
    let g = simulated
        .iter()
        .find(|c| c.0 == "nose width >= 15 mm at impact")
        .expect("the impact-width constraint")
        .1;
    assert!((g - 15.0 / width).abs() < 1e-4, "g {g}, width {width} mm");

    // contact at: solved on the same crossing, which has the same nose there.
    let contact = json(&[
        "contact",
        "at",
        f,
        "--x-mm",
        &X_MM.to_string(),
        "--lateral-mm",
        "0",
        "--load-kn",
        "89",
        "--json",
    ]);
    assert_eq!(contact["crossing"], check["crossing"]);
    assert_eq!(contact["geometry"]["nose_top_mm"].as_f64(), Some(top));
    assert_eq!(contact["geometry"]["nose_width_mm"], at["nose_width_mm"]);

    // The workbench: the same constraints before any run, and the same nose.
    let a = workbench(p);
    assert_eq!(a.constraints.len(), geometric.len(), "{:?}", a.constraints);
    for (c, (name, value)) in a.constraints.iter().zip(&geometric) {
        assert_eq!(&c.name, name);
        assert!(
            (c.value - value).abs() <= 5e-7,
            "{name}: {} vs {value}",
            c.value
        );
    }
    let geo = a.simulated.geometry().expect("a simulated crossing");
    let wb_top = geo.nose_top(X_MM * 1e-3).unwrap() * 1e3;
    assert!((wb_top - top).abs() <= 5e-5, "{wb_top} vs {top}");

    // Without a terminal the workbench prints the same constraints' count.
    let (code, out, err) = frogbench(&["--session", f]);
    assert_eq!(code, 0, "{err}");
    let n = geometric.len();
    assert!(
        out.contains(&format!("geometric constraints: {n} of {n} satisfied")),
        "{out}"
    );
    (geometric, top)
}

#[test]
fn a_measured_session_uses_its_measured_crossing_everywhere() {
    let d = temp_dir("one-crossing-measured");
    let p = session(&d, "m.toml", true);
    let (geometric, top) = same_crossing_everywhere(&p);
    // The measured crossing's own constraints, not the parametric design's side limits.
    let names: Vec<&str> = geometric.iter().map(|c| c.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "height profile monotone",
            "convex sections",
            "flangeway >= 34 mm"
        ]
    );
    // Its nose, not the design's (5 mm below the rail top at 300 mm).
    assert!((top + 2.249).abs() < 1e-3, "{top}");
    let f = p.to_str().unwrap();
    let (_, out, _) = frogbench(&["--session", f]);
    assert!(
        out.contains("simulated crossing: the measured crossing"),
        "{out}"
    );

    // evaluate and the campaigns refuse it, naming the measured crossing.
    bad_input(
        &["evaluate", f, "--problem", "bspline", "--json"],
        &[
            "profiles.measured_crossing",
            "not a design of problem bspline",
        ],
    );
    std::fs::write(d.join("c.toml"), "base_session = \"m.toml\"\n").unwrap();
    bad_input(
        &["campaign", "plan", d.join("c.toml").to_str().unwrap()],
        &["base_session", "profiles.measured_crossing"],
    );
    std::fs::write(
        d.join("p.toml"),
        "base_session = \"s.toml\"\n[axes]\ndesigns = [{ session = \"m.toml\" }]\n",
    )
    .unwrap();
    session(&d, "s.toml", false);
    bad_input(
        &["campaign", "plan", d.join("p.toml").to_str().unwrap()],
        &["axes.designs[0].session", "measured crossing"],
    );
}

#[test]
fn a_parametric_session_uses_its_design_everywhere() {
    let d = temp_dir("one-crossing-parametric");
    let p = session(&d, "s.toml", false);
    let (geometric, top) = same_crossing_everywhere(&p);
    // Section III of the default 1:15 B-spline design: h = 9 mm above the gauge line.
    assert!((top + 5.0).abs() < 1e-3, "{top}");
    assert!(geometric.iter().any(|c| c.0 == "nose.h_mm <= 14"));
    // evaluate's g_geo is the largest of the design's geometric constraints other than the
    // side limits (problem II, Paper E 5.1.3).
    let e = json(&[
        "evaluate",
        p.to_str().unwrap(),
        "--problem",
        "bspline",
        "--json",
    ]);
    let g_geo = named(&e["constraints"])
        .into_iter()
        .find(|c| c.0 == "g_geo")
        .unwrap()
        .1;
    let expected = geometric
        .iter()
        .filter(|c| !c.0.starts_with("nose."))
        .map(|c| c.1)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((g_geo - expected).abs() <= 1e-6, "{g_geo} vs {expected}");
}
