//! The grinding plan in the workbench: the measured crossing is read once as an effect, the
//! plan follows every design edit without reading again, and a stale answer is ignored; `x`
//! exports the templates at the sections chosen with `c` and the plan beside them, exactly as
//! `frogbench grind --csv --svg` writes it.

use super::tests::key;
use super::*;
use frogbench_models::geometry::{BodyKind, MeasuredCrossing};
use frogbench_study::design::NoseSection;
use frogbench_study::export::slcs::as_measured;
use frogbench_study::session::ProfileRef;

/// The default design with `h_mm = h`, as a measured crossing sliced every 20 mm.
fn measured_with_h(h: f64) -> Arc<MeasuredCrossing> {
    let mut d = Session::default_session().crossing;
    if let NoseSection::BSpline { h_mm, .. } = &mut d.nose {
        *h_mm = h;
    }
    let c = d.crossing().unwrap();
    let xs: Vec<f64> = (0..=60).map(|k| k as f64 * 0.02).collect();
    Arc::new(as_measured(&c, &xs).unwrap())
}

fn nose_removed(a: &App) -> f64 {
    a.grind
        .plan
        .as_ref()
        .and_then(|p| p.totals_of(BodyKind::NoseRail))
        .map(|t| t.removed_volume)
        .unwrap()
}

fn reads(fx: &[Effect]) -> usize {
    fx.iter()
        .filter(|e| matches!(e, Effect::ReadGrindFrom { .. }))
        .count()
}

#[test]
fn the_plan_follows_design_edits_without_reading_again() {
    let mut s = Session::default_session();
    s.profiles.grind_from = vec![ProfileRef {
        path: Some("worn.slcs".into()),
        ..ProfileRef::default()
    }];
    let mut a = App::new(s, None, PathBuf::from("/tmp/fb-sessions"));
    let fx = update(&mut a, Action::Start);
    assert_eq!(reads(&fx), 1);
    assert!(a.grind.reading && a.grind.plan.is_none());
    // An answer for other slice sets is ignored.
    update(
        &mut a,
        Action::GrindFromRead {
            source: vec![],
            result: Ok((measured_with_h(10.0), vec![])),
        },
    );
    assert!(a.grind.reading);
    let source = a.grind.source.clone();
    update(
        &mut a,
        Action::GrindFromRead {
            source: source.clone(),
            result: Ok((
                measured_with_h(10.0),
                vec!["worn.slcs 61 slices, unit mm (detected)".into()],
            )),
        },
    );
    assert!(!a.grind.reading && a.grind.error.is_none());
    // What was detected is said.
    let said = a.message.as_ref().map(|m| m.1.clone()).unwrap_or_default();
    assert!(said.contains("unit mm (detected)"), "{said}");
    // The design (h 9 mm) is 1 mm below the measured nose (h 10 mm) at section III: grinding.
    let before = nose_removed(&a);
    assert!(before > 1e-6, "{before}");
    assert_eq!(a.grind.at_sections.len(), 4);
    assert!(a.grind.at_sections.iter().all(|s| s.is_some()));
    // Raising h towards the measured nose removes less, and reads nothing again.
    let fx = key(&mut a, Key::ch('+'));
    assert_eq!(reads(&fx), 0);
    let after = nose_removed(&a);
    assert!(after < before, "{after} vs {before}");
    // A failed read shows its reason and no plan.
    update(
        &mut a,
        Action::GrindFromRead {
            source,
            result: Err("worn.slcs: no such file".into()),
        },
    );
    assert_eq!(a.grind.error.as_deref(), Some("worn.slcs: no such file"));
}

#[test]
fn a_session_without_a_measured_crossing_has_no_plan() {
    let mut a = super::tests::app();
    let fx = update(&mut a, Action::Start);
    assert_eq!(reads(&fx), 0);
    assert!(a.grind.plan.is_none() && a.grind.source.is_empty());
}

/// Replaces the text of the open prompt with `text` and accepts it.
fn answer(a: &mut App, text: &str) -> Vec<Effect> {
    for _ in 0..200 {
        key(a, Key::plain(KeyCode::Backspace));
    }
    for c in text.chars() {
        key(a, Key::ch(c));
    }
    key(a, Key::plain(KeyCode::Enter))
}

/// A workbench on the default design (h 9 mm) grinding from `measured`, read.
fn grinding(s: Session, path: Option<PathBuf>, measured: Arc<MeasuredCrossing>) -> App {
    let mut a = App::new(s, path, PathBuf::from("/tmp/fb-sessions"));
    update(&mut a, Action::Start);
    let source = a.grind.source.clone();
    update(
        &mut a,
        Action::GrindFromRead {
            source,
            result: Ok((measured, vec![])),
        },
    );
    a
}

#[test]
fn export_carries_the_chosen_sections_and_the_plan() {
    let mut s = Session::default_session();
    s.profiles.grind_from = vec![ProfileRef {
        path: Some("worn.slcs".into()),
        ..ProfileRef::default()
    }];
    let mut a = grinding(s, None, measured_with_h(10.0));
    key(&mut a, Key::ch('c'));
    answer(&mut a, "200 300 500 590");
    assert_eq!(a.sections_mm, [200.0, 300.0, 500.0, 590.0]);
    key(&mut a, Key::ch('x'));
    let fx = answer(&mut a, "exports/job.dxf");
    match fx.as_slice() {
        [Effect::Export(r)] => {
            assert_eq!(r.sections_mm, vec![200.0, 300.0, 500.0, 590.0]);
            let g = r.grind.as_ref().expect("the plan goes with the templates");
            assert!(Arc::ptr_eq(&g.plan, a.grind.plan.as_ref().unwrap()));
            assert_eq!(g.design, a.session.crossing.name);
        }
        fx => panic!("one export effect expected, found {fx:?}"),
    }
    assert_eq!(
        export::grind_paths(std::path::Path::new("exports/job.dxf")),
        (
            PathBuf::from("exports/job_grind.csv"),
            PathBuf::from("exports/job_grind.svg")
        )
    );
}

/// A fresh folder holding `m_nose.slcs`, `m_wing.slcs` (the default design with h = 10 mm as
/// slices every 10 mm) and `s.toml`, the default design grinding from them.
fn h9_against_h10_on_disk(tag: &str) -> (PathBuf, PathBuf) {
    use frogbench_study::export::{export_session, ExportFormat, ExportOptions, ReferenceChoice};
    let dir = std::env::temp_dir().join(format!("fb-grind-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut m = Session::default_session();
    if let NoseSection::BSpline { h_mm, .. } = &mut m.crossing.nose {
        *h_mm = 10.0;
    }
    let mut opts = ExportOptions::new(ExportFormat::Slcs, dir.join("m"));
    opts.wing = true;
    export_session(&m, &dir, &ReferenceChoice::Session, &opts).unwrap();
    let mut s = Session::default_session();
    s.profiles.grind_from = [("nose", BodyKind::NoseRail), ("wing", BodyKind::WingRail)]
        .map(|(tag, body)| ProfileRef {
            path: Some(format!("m_{tag}.slcs")),
            body: Some(body),
            ..ProfileRef::default()
        })
        .to_vec();
    let path = dir.join("s.toml");
    s.save(&path).unwrap();
    (dir, path)
}

#[test]
fn x_writes_the_templates_at_the_chosen_sections_and_the_plan_as_grind_does() {
    let (dir, path) = h9_against_h10_on_disk("export");
    let s = Session::load(&path).unwrap().session;
    let Action::GrindFromRead { result, .. } = grind::read_action(&s, &dir) else {
        panic!("a read answer expected");
    };
    let measured = result.unwrap().0;
    let mut a = grinding(s, Some(path.clone()), measured);
    key(&mut a, Key::ch('c'));
    answer(&mut a, "200 300 500 590");
    key(&mut a, Key::ch('x'));
    let out = dir.join("out/job.csv");
    let Some(Effect::Export(req)) = answer(&mut a, out.to_str().unwrap()).pop() else {
        panic!("an export effect expected");
    };
    let done = crate::tui::files::export(*req).unwrap();
    // The templates at the chosen sections, nose and wing rail.
    let at: Vec<f64> = done
        .templates
        .report
        .sections
        .iter()
        .map(|x| x * 1e3)
        .collect();
    assert_eq!(at.len(), 4);
    for (x, want) in at.iter().zip([200.0, 300.0, 500.0, 590.0]) {
        assert!((x - want).abs() < 1e-9, "{at:?}");
    }
    assert_eq!(done.templates.report.templates.len(), 8);
    let (csv, svg) = export::grind_paths(&out);
    assert_eq!(done.plan_files, vec![csv.clone(), svg.clone()]);
    // The plan's files are those of `frogbench grind --csv --svg`, byte for byte.
    let (cli_csv, cli_svg) = (dir.join("cli.csv"), dir.join("cli.svg"));
    let args = [
        "frogbench",
        "grind",
        path.to_str().unwrap(),
        "--csv",
        cli_csv.to_str().unwrap(),
        "--svg",
        cli_svg.to_str().unwrap(),
    ];
    let code = crate::cli::run(args, |_| std::process::ExitCode::FAILURE);
    assert_eq!(code, std::process::ExitCode::SUCCESS);
    let read = |p: &std::path::Path| std::fs::read(p).unwrap();
    assert_eq!(read(&csv), read(&cli_csv));
    assert_eq!(read(&svg), read(&cli_svg));
    assert!(
        read(&csv).len() > 100_000,
        "every grid point of every section"
    );
    // The message log names what was written.
    update(&mut a, Action::Exported(Ok(done)));
    let said = &a.log.last().unwrap().text;
    assert!(said.contains("at 200, 300, 500, 590 mm"), "{said}");
    for p in [&csv, &svg] {
        assert!(said.contains(&p.display().to_string()), "{said}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
