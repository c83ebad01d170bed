//! What `frogbench` without a subcommand does: the interactive workbench (`crate::tui`) in a
//! terminal; when standard output is not a terminal, the summary of the session it would
//! open on (crossing at its control sections, constraint values) and the CLI help.

use super::geometry_cmd::sample;
use frogbench_models::units::from_mm;
use frogbench_study::session::Session;
use std::fmt::Write;
use std::io::IsTerminal;
use std::process::ExitCode;

/// The text printed instead of the workbench when there is no terminal: session summary (the
/// crossing it simulates, with relative slice-set paths from `base`, and its constraints) and
/// CLI help.
pub fn summary(session: &Session, base: &std::path::Path) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "frogbench: standard output is not a terminal, so the workbench does not open. It \
         would open on the session '{}':",
        session.name
    );
    let _ = writeln!(s, "  {}", session.description);
    let _ = writeln!(
        s,
        "  wheel {}, rail {}, {} kN static wheel load at {} km/h",
        session
            .profiles
            .wheel
            .library
            .as_deref()
            .unwrap_or("(file)"),
        session.profiles.rail.library.as_deref().unwrap_or("(file)"),
        session.vehicle.static_wheel_load_kn,
        session.run.speed_kmh
    );
    let simulated = frogbench_study::run::inputs::simulated_crossing(session, base);
    match simulated
        .as_ref()
        .map_err(ToString::to_string)
        .and_then(|c| c.geometry())
    {
        Ok(geo) => {
            let what = if simulated.as_ref().is_ok_and(|c| c.is_measured()) {
                "the measured crossing (profiles.measured_crossing)".to_string()
            } else {
                format!("the parametric design '{}'", session.crossing.name)
            };
            let _ = writeln!(s, "\n  simulated crossing: {what}");
            let _ = writeln!(
                s,
                "  {:>8} {:>10} {:>10} {:>10} {:>9}   (mm)",
                "x", "nose width", "nose top", "wing top", "VDBWN"
            );
            let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.2}"));
            for x_mm in [0.0, 150.0, 300.0, 600.0, 900.0, 1050.0] {
                let p = sample(geo.as_ref(), from_mm(x_mm));
                let _ = writeln!(
                    s,
                    "  {:>8.0} {:>10} {:>10} {:>10} {:>9}",
                    p.x_mm,
                    f(p.nose_width_mm),
                    f(p.nose_top_mm),
                    f(p.wing_top_mm),
                    f(p.vdbwn_mm)
                );
            }
        }
        Err(e) => {
            let _ = writeln!(s, "  (the crossing could not be built: {e})");
        }
    }
    let c = simulated.map(|c| c.constraints()).unwrap_or_default();
    let bad: Vec<&str> = c
        .iter()
        .filter(|c| !c.feasible)
        .map(|c| c.name.as_str())
        .collect();
    let _ = writeln!(
        s,
        "\n  geometric constraints: {} of {} satisfied{}",
        c.len() - bad.len(),
        c.len(),
        if bad.is_empty() {
            String::new()
        } else {
            format!(" (violated: {})", bad.join(", "))
        }
    );
    let _ = writeln!(s, "\nThe CLI works without a terminal:\n");
    s.push_str(&super::help_text());
    s
}

/// Opens the workbench (see [`crate::tui::run`]) when standard output is a terminal; else
/// prints the [`summary`] of the session it would open on (exit 2 if that cannot be loaded).
pub fn open(opts: crate::tui::Options) -> ExitCode {
    if std::io::stdout().is_terminal() {
        return crate::tui::run(opts);
    }
    let (session, base) = match super::load_session(opts.session.as_deref()) {
        Ok(loaded) => loaded,
        Err(e) => {
            eprintln!("frogbench: error: {e}");
            return ExitCode::from(2);
        }
    };
    print!("{}", summary(&session, &base));
    ExitCode::SUCCESS
}
