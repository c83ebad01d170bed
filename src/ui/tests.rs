//! The views rendered into ratatui's `TestBackend` at 80x24, 120x40 and a too-small size,
//! compared with the committed insta snapshots (`src/ui/snapshots/`). Results come from the
//! real quasi-static evaluator; the run time shown is fixed so that frames are deterministic.

use super::*;
use crate::app::{update, Action, App, Key, KeyCode};
use frogbench_study::run::dynamic::MovingTrack;
use frogbench_study::run::fe::FeRunner;
use frogbench_study::run::quasi_static::QuasiStatic;
use frogbench_study::run::{Models, RunModel, RunRequest};
use frogbench_study::session::Session;
use ratatui::backend::TestBackend;
use ratatui::style::Color;
use ratatui::Terminal;
use std::path::PathBuf;
use std::sync::Arc;

/// Runs every request among `fx` (design runs with the model each names, FE runs with the FE
/// runner) and feeds the results back.
pub(super) fn settle(app: &mut App, fx: Vec<crate::app::Effect>) {
    use crate::app::Effect;
    let models = Models {
        quasi_static: QuasiStatic::with_threads(1),
        dynamic: MovingTrack::new(true),
    };
    let mut fe = FeRunner::default();
    let mut queue = fx;
    while let Some(e) = queue.pop() {
        let a = match e {
            Effect::Run(..) | Effect::RunReference(..) => {
                let (generation, req, reference): (u64, Box<RunRequest>, bool) = match e {
                    Effect::Run(g, r) => (g, r, false),
                    Effect::RunReference(g, r) => (g, r, true),
                    _ => continue,
                };
                let result = models.run(&req).map(Arc::new).map_err(|e| e.to_string());
                Action::RunFinished {
                    generation,
                    reference,
                    result,
                    ms: 42,
                }
            }
            Effect::RunFe(..) | Effect::RunFeReference(..) => {
                let (generation, req, reference) = match e {
                    Effect::RunFe(g, r) => (g, r, false),
                    Effect::RunFeReference(g, r) => (g, r, true),
                    _ => continue,
                };
                Action::FeRunFinished {
                    generation,
                    reference,
                    result: fe.run(&req).map(Arc::new),
                    ms: 42,
                }
            }
            _ => continue,
        };
        queue.extend(update(app, a));
    }
}

pub(super) fn ready() -> App {
    let mut app = App::new(Session::default_session(), None, PathBuf::from("sessions"));
    let fx = update(&mut app, Action::Start);
    settle(&mut app, fx);
    app
}

pub(super) fn press(app: &mut App, k: Key) {
    if let Some(a) = crate::app::action_for_key(app, k) {
        let fx = update(app, a);
        settle(app, fx);
    }
}

pub(super) fn render(app: &App, w: u16, h: u16, theme: &Theme) -> Terminal<TestBackend> {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| draw(f, app, theme)).unwrap();
    t
}

pub(super) fn text(t: &Terminal<TestBackend>) -> String {
    let buf = t.backend().buffer();
    let mut s = String::new();
    for y in 0..buf.area.height {
        for x in 0..buf.area.width {
            s.push_str(buf[(x, y)].symbol());
        }
        s.push('\n');
    }
    s
}

pub(super) fn snap(app: &App, w: u16, h: u16) -> String {
    text(&render(app, w, h, &Theme::test()))
}

#[test]
fn design_view_80x24() {
    let s = snap(&ready(), 80, 24);
    assert!(s.contains("quasi-static: done in 42 ms"), "{s}");
    insta::assert_snapshot!("design_80x24", s);
}

#[test]
fn design_view_120x40() {
    insta::assert_snapshot!("design_120x40", snap(&ready(), 120, 40));
}

#[test]
fn edited_design_shows_the_change_against_the_reference_120x40() {
    let mut app = ready();
    press(&mut app, Key::ch('L'));
    let s = snap(&app, 120, 40);
    assert!(s.contains("[+] unsaved") && s.contains("ref 9.00"), "{s}");
    insta::assert_snapshot!("design_edited_120x40", s);
}

#[test]
fn invalid_design_is_explained_and_the_result_marked_stale() {
    let mut app = ready();
    // Typing 2 is refused at the field now; an invalid design arrives otherwise (an applied
    // optimisation point): set it and re-run as a changed file does.
    if let frogbench_study::design::NoseSection::BSpline { h_mm, .. } =
        &mut app.session_mut().crossing.nose
    {
        *h_mm = 2.0;
    }
    let fx = update(&mut app, Action::ProfileChanged("p".into()));
    settle(&mut app, fx);
    app.message = None;
    let s = snap(&app, 120, 40);
    assert!(
        s.contains("INVALID: nose.h_mm = 2 is outside its bounds [5, 14]"),
        "{s}"
    );
    assert!(s.contains("STALE"), "{s}");
    insta::assert_snapshot!("design_invalid_120x40", s);
}

#[test]
fn too_small() {
    let s = snap(&ready(), 60, 20);
    assert!(s.contains("terminal too small") && s.contains("60x20"));
    insta::assert_snapshot!("too_small_60x20", s);
}

#[test]
fn help_track_and_optimisation_views() {
    let mut app = ready();
    press(&mut app, Key::ch('?'));
    insta::assert_snapshot!("help_80x24", snap(&app, 80, 24));
    insta::assert_snapshot!("help_120x40", snap(&app, 120, 40));
    press(&mut app, Key::plain(KeyCode::Esc));
    press(&mut app, Key::ch('3'));
    let s = snap(&app, 80, 24);
    assert!(s.contains("No optimisation history"), "{s}");
    insta::assert_snapshot!("optimisation_empty_80x24", s);
}

#[test]
fn prompts_are_drawn_over_the_view() {
    let mut app = ready();
    press(&mut app, Key::ch('S'));
    let s = snap(&app, 80, 24);
    assert!(
        s.contains("Save as (in sessions)") && s.contains("> default.toml "),
        "{s}"
    );
}

#[test]
fn no_color_mode_uses_no_colour_and_the_fallback_marker_no_braille() {
    let app = ready();
    let theme = Theme {
        colors: ColorMode::None,
        marker: ratatui::symbols::Marker::HalfBlock,
    };
    let t = render(&app, 120, 40, &theme);
    let buf = t.backend().buffer();
    for cell in buf.content() {
        assert!(matches!(cell.fg, Color::Reset), "coloured cell {cell:?}");
        assert!(!('\u{2801}'..='\u{28ff}').contains(&cell.symbol().chars().next().unwrap_or(' ')));
    }
    // States stay readable without colour: the words are there.
    let s = text(&t);
    assert!(s.contains("ok") && s.contains("done in 42 ms"));
}

#[test]
fn themes_from_the_environment() {
    let env = |pairs: &'static [(&'static str, &'static str)]| {
        move |k: &str| pairs.iter().find(|p| p.0 == k).map(|p| p.1.to_string())
    };
    assert_eq!(
        Theme::from_env(env(&[("NO_COLOR", "1")])).colors,
        ColorMode::None
    );
    assert_eq!(
        Theme::from_env(env(&[("TERM", "xterm-256color")])).colors,
        ColorMode::Ansi256
    );
    assert_eq!(
        Theme::from_env(env(&[("TERM", "xterm")])).colors,
        ColorMode::Ansi16
    );
    let t = Theme::from_env(env(&[("TERM", "linux")]));
    assert_eq!(t.marker, ratatui::symbols::Marker::HalfBlock);
    let t = Theme::from_env(env(&[("FROGBENCH_MARKER", "dot")]));
    assert_eq!(t.marker, ratatui::symbols::Marker::Dot);
}

#[test]
fn track_view_with_an_edited_sleeper_80x24_and_120x40() {
    let mut app = ready();
    press(&mut app, Key::ch('2'));
    let s = snap(&app, 80, 24);
    assert!(
        s.contains("FE track: done in 42 ms") && s.contains("P1 kN"),
        "{s}"
    );
    // Sleeper 5 (under the nose): pad 3032 -> 2532 MN/m, USP 150 MN/m3.
    app.selected = app.fields().len() + 4;
    for _ in 0..5 {
        press(&mut app, Key::ch('H'));
    }
    press(&mut app, Key::ch(']'));
    press(&mut app, Key::plain(KeyCode::Enter));
    for c in "150".chars() {
        press(&mut app, Key::ch(c));
    }
    press(&mut app, Key::plain(KeyCode::Enter));
    let s = snap(&app, 80, 24);
    assert!(s.contains("2532*") && s.contains("150*"), "{s}");
    insta::assert_snapshot!("track_80x24", s);
    let s = snap(&app, 120, 40);
    assert!(s.contains("USP modulus (max 150 MN/m3)"), "{s}");
    insta::assert_snapshot!("track_120x40", s);
}

#[test]
fn optimisation_view_of_a_synthetic_history_80x24_and_120x40() {
    let mut s = Session::default_session();
    let h = crate::app::optim::synthetic_history();
    s.history.push(toml::Table::try_from(&h).unwrap());
    let mut app = App::new(s, None, PathBuf::from("sessions"));
    press(&mut app, Key::ch('3'));
    press(&mut app, Key::ch('k'));
    let s = snap(&app, 80, 24);
    assert!(s.contains("nose_bspline") && s.contains("converged"), "{s}");
    assert!(s.contains("h+ lambda+") && s.contains("NO"), "{s}");
    insta::assert_snapshot!("optimisation_80x24", s);
    insta::assert_snapshot!("optimisation_120x40", snap(&app, 120, 40));
}

#[test]
fn design_view_with_the_dynamic_model_120x40() {
    let mut app = ready();
    press(&mut app, Key::ch('m'));
    let s = snap(&app, 120, 40);
    assert!(s.contains("dynamic: done in 42 ms"), "{s}");
    assert!(
        s.contains("normal force <= reference") && s.contains("KS(W)"),
        "{s}"
    );
    insta::assert_snapshot!("design_dynamic_120x40", s);
    insta::assert_snapshot!("design_dynamic_80x24", snap(&app, 80, 24));
}

#[test]
fn a_running_optimisation_shows_its_progress_in_the_view_and_the_status_line() {
    use frogbench_optim::IterationRecord;
    let mut app = ready();
    press(&mut app, Key::ch('3'));
    press(&mut app, Key::ch('g'));
    for (iteration, evaluations, best) in [(0, 7, 1.0), (1, 14, 0.8125)] {
        let r = IterationRecord {
            iteration,
            evaluations,
            best_objective: best,
            best_feasible: true,
            ..IterationRecord::default()
        };
        crate::app::update(
            &mut app,
            crate::app::Action::OptimisationProgress(Box::new(r)),
        );
    }
    let s = snap(&app, 80, 24);
    assert!(
        s.contains("RUNNING bspline start 1/1: 2 it., 14 evals, best 0.8125 feasible  g stops"),
        "{s}"
    );
    insta::assert_snapshot!("optimisation_running_80x24", s);
    press(&mut app, Key::ch('1'));
    let s = snap(&app, 120, 40);
    assert!(s.contains("optimising bspline: 14 evaluations"), "{s}");
    press(&mut app, Key::ch('3'));
    press(&mut app, Key::ch('g'));
    assert!(snap(&app, 80, 24).contains("STOPPING"));
}

#[test]
fn a_weight_sweep_shows_the_pairs_and_the_compromise_set_120x40() {
    let mut app = crate::app::App::new(
        frogbench_study::session::Session::load(std::path::Path::new(
            "docs/screenshots/optimised_session.toml",
        ))
        .unwrap()
        .session,
        None,
        PathBuf::from("sessions"),
    );
    press(&mut app, Key::ch('3'));
    while !app.optim.entries[app.optim.selected]
        .source
        .ends_with("weight sweep")
    {
        press(&mut app, Key::ch(']'));
    }
    let s = snap(&app, 120, 40);
    assert!(s.contains("Weight pairs") && s.contains("Pareto"), "{s}");
    assert!(s.contains("compromise set"), "{s}");
    insta::assert_snapshot!("optimisation_sweep_120x40", s);
    insta::assert_snapshot!("optimisation_sweep_80x24", snap(&app, 80, 24));
}
