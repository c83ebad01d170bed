//! `frogbench track ...`: the 2-D FE track model of the session (static deflection line,
//! receptance, passage of the vehicle over the crossing with per-sleeper pads and USPs).

use super::{load_session, round, to_json, CliError, CmdResult};
use clap::{Args, Subcommand};
use frogbench_models::track::fe::{
    receptance, static_response, FeRunResult, FeVehicle, SimSettings, TrackModel, Trajectory,
};
use frogbench_models::units::{from_kn, from_mn_per_m, from_mn_per_m3, to_ms};
use frogbench_study::csvfile::{self, Row};
use frogbench_study::data::fe_case::{check_track_value, simulate, FeCase, PADS};
use frogbench_study::data::fe_report::{FeReport, ReferenceForces, SeriesReport, StaticReport};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Track subcommands.
#[derive(Debug, Subcommand)]
pub enum TrackCommand {
    /// Passage of the vehicle over the crossing: P1, P2, Fbl, Fsl, Ur, Usl, Dp, Mr, Shr and the
    /// objective 0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl* against the case's own pads.
    Simulate(SimulateArgs),
    /// Point receptance above a sleeper and at mid-span, 0-3000 Hz, with the resonances.
    Receptance(CaseArgs),
    /// Static deflection line and support forces under a point load.
    Static(StaticArgs),
}

/// The session whose FE track case is used.
#[derive(Debug, Args)]
pub struct CaseArgs {
    /// Session file (default: the embedded default session and the built-in Paper B case).
    pub session: Option<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `track simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Pads file (CSV `x_m,pad_stiffness_mn_per_m[,usp_modulus_mn_per_m3]`): the support
    /// nearest each x gets that pad (and USP); the result is compared with the unedited case.
    #[arg(long)]
    pub pads: Option<PathBuf>,
    /// Write the force series (CSV) here.
    #[arg(long)]
    pub series: Option<PathBuf>,
}

/// Arguments of `track static`.
#[derive(Debug, Args)]
pub struct StaticArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Point load, kN (downward).
    #[arg(long, allow_hyphen_values = true)]
    pub load_kn: f64,
    /// Where the load acts, m (default: the support nearest the middle of the rail).
    #[arg(long, allow_hyphen_values = true)]
    pub x_m: Option<f64>,
}

/// Runs a track subcommand.
pub fn run(cmd: TrackCommand) -> CmdResult {
    match cmd {
        TrackCommand::Simulate(a) => simulate_cmd(&a),
        TrackCommand::Receptance(a) => receptance_cmd(&a),
        TrackCommand::Static(a) => static_cmd(&a),
    }
}

/// The FE case of the session (`track.fe_case`, or the built-in Paper B reference case when
/// that is empty, with the session's `track.fe_sleepers` edits).
pub fn session_case(session: Option<&Path>) -> Result<FeCase, CliError> {
    let (s, base) = load_session(session)?;
    frogbench_study::run::inputs::fe_case(&s, &base).map_err(CliError::input)
}

fn middle_support(m: &TrackModel) -> f64 {
    let mid = 0.5 * (m.x_start + m.x_end);
    m.supports
        .iter()
        .map(|s| s.x)
        .min_by(|a, b| (a - mid).abs().total_cmp(&(b - mid).abs()))
        .unwrap_or(mid)
}

fn static_cmd(a: &StaticArgs) -> CmdResult {
    super::flags("track static", &[("--load-kn", a.load_kn)])?;
    if let Some(x) = a.x_m {
        super::flags("track static", &[("--x-m", x)])?;
    }
    let case = session_case(a.case.session.as_deref())?;
    let x = a.x_m.unwrap_or_else(|| middle_support(&case.model));
    let r = static_response(&case.model, from_kn(a.load_kn), x).map_err(CliError::input)?;
    let r = StaticReport::new(&r);
    super::finite::check("track static", &r)?;
    if a.case.json {
        return to_json(&r);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Static point load {} kN at x = {:.3} m",
        r.load_kn, r.load_x_m
    );
    let _ = writeln!(
        s,
        "  max deflection      {:8.3} mm at {:.2} m",
        r.max_deflection_mm, r.max_deflection_x_m
    );
    let _ = writeln!(
        s,
        "  max bending moment  {:8.3} kNm at {:.2} m",
        r.max_moment_knm, r.max_moment_x_m
    );
    let _ = writeln!(
        s,
        "  support forces sum  {:8.3} kN",
        r.support_forces_sum_kn
    );
    let _ = writeln!(
        s,
        "  Winkler check: EI {:.3e} N m2, support {:.1} MN/m every {:.2} m -> w0 {:.3} mm, M0 {:.2} kNm",
        r.rail_ei_nm2, r.support_stiffness_mn_per_m, r.sleeper_spacing_m, r.winkler_deflection_mm, r.winkler_moment_knm
    );
    let loaded: Vec<String> = r
        .support_x_m
        .iter()
        .zip(&r.support_forces_kn)
        .filter(|(_, f)| f.abs() > 0.01 * r.load_kn)
        .map(|(x, f)| format!("{x:.2} m: {f:.2}"))
        .collect();
    let _ = writeln!(s, "  support forces (kN): {}", loaded.join(", "));
    Ok(s)
}

fn receptance_cmd(a: &CaseArgs) -> CmdResult {
    let case = session_case(a.session.as_deref())?;
    let m = &case.model;
    let x_sl = middle_support(m);
    let spacing = m
        .supports
        .windows(2)
        .find(|w| w[0].x <= x_sl && w[1].x > x_sl)
        .map_or(0.6, |w| w[1].x - w[0].x);
    let freqs: Vec<f64> = (1..=300).map(|k| k as f64 * 10.0).collect();
    let r = receptance(m, &freqs, &[x_sl, x_sl + 0.5 * spacing]).map_err(CliError::input)?;
    super::finite::check("track receptance", &r)?;
    if a.json {
        return to_json(&serde_json::json!({
            "frequencies_hz": r.frequencies_hz,
            "receptance_m_per_n": {
                "above_sleeper": r.above_sleeper.magnitude_m_per_n,
                "mid_span": r.mid_span.magnitude_m_per_n,
            },
            "above_sleeper_x_m": r.above_sleeper.x_m,
            "mid_span_x_m": r.mid_span.x_m,
            "pinned_pinned_hz": r.pinned_pinned_hz,
            "pinned_pinned_closed_form_hz": r.pinned_pinned_closed_form_hz,
            "track_resonance_hz": r.track_resonance_hz,
        }));
    }
    let mut s = String::new();
    let f = |v: Option<f64>| v.map_or("not found".to_string(), |v| format!("{v:.0} Hz"));
    let _ = writeln!(
        s,
        "Point receptance, 10-3000 Hz (above sleeper at {:.2} m, mid-span)",
        x_sl
    );
    let _ = writeln!(s, "  track resonance     {}", f(r.track_resonance_hz));
    let _ = writeln!(
        s,
        "  pinned-pinned       {} (closed form {:.0} Hz)",
        f(r.pinned_pinned_hz),
        r.pinned_pinned_closed_form_hz
    );
    let _ = writeln!(
        s,
        "  {:>6} {:>14} {:>14}   (m/N)",
        "f Hz", "above sleeper", "mid-span"
    );
    for k in (0..freqs.len()).step_by(20) {
        let _ = writeln!(
            s,
            "  {:>6.0} {:>14.3e} {:>14.3e}",
            freqs[k], r.above_sleeper.magnitude_m_per_n[k], r.mid_span.magnitude_m_per_n[k]
        );
    }
    Ok(s)
}

/// Applies a pads file to `model`; errors name the file and line.
pub fn apply_pads(model: &mut TrackModel, path: &Path) -> Result<usize, CliError> {
    let rows: Vec<Row<(f64, f64, Option<f64>)>> =
        csvfile::read(path, &PADS).map_err(CliError::input)?;
    let bad = |line: usize, why: &str| CliError::Input(format!("{}:{line}: {why}", path.display()));
    for &Row {
        line,
        value: (x, k, usp),
    } in &rows
    {
        // The FE case file's physical ranges (pads 0.1-1e5 MN/m, USP moduli 0-1e5 MN/m3).
        check_track_value("pad_stiffness_mn_per_m", k, false)
            .map_err(|e| bad(line, &e.to_string()))?;
        let j = (0..model.supports.len())
            .min_by(|&a, &b| {
                let d = |j: usize| (model.supports[j].x - x).abs();
                d(a).total_cmp(&d(b))
            })
            .filter(|&j| (model.supports[j].x - x).abs() <= 0.05)
            .ok_or_else(|| bad(line, &format!("no sleeper within 50 mm of x = {x} m")))?;
        model.set_pad_stiffness(j, from_mn_per_m(k));
        if let Some(u) = usp {
            // A USP given in a pads file is one: zero (no USP) is an empty cell there.
            frogbench_models::check::positive("usp_modulus_mn_per_m3", u)
                .map_err(|e| bad(line, &e.to_string()))?;
            check_track_value("usp_modulus_mn_per_m3", u, false)
                .map_err(|e| bad(line, &e.to_string()))?;
            model.set_usp_modulus(j, Some(from_mn_per_m3(u)));
        }
    }
    Ok(rows.len())
}

/// Environment variable naming the directory of the reference-passage cache (default
/// `$XDG_CACHE_HOME/frogbench`, else `$HOME/.cache/frogbench`; an empty value disables it).
pub const CACHE_ENV: &str = "FROGBENCH_CACHE_DIR";

fn cache_dir() -> Option<PathBuf> {
    let env = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty());
    match std::env::var_os(CACHE_ENV) {
        Some(v) if v.is_empty() => None,
        Some(v) => Some(PathBuf::from(v)),
        None => env("XDG_CACHE_HOME")
            .map(|d| PathBuf::from(d).join("frogbench"))
            .or_else(|| env("HOME").map(|h| PathBuf::from(h).join(".cache/frogbench"))),
    }
}

/// The cache file of the reference passage of this exact case: the checksum of the model,
/// vehicle, trajectory and settings as their `Debug` text (every number to the last bit) and
/// of this executable's size and modification time (a rebuilt model never reuses an old
/// result).
fn cache_file(m: &TrackModel, v: &FeVehicle, t: &Trajectory, s: &SimSettings) -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let meta = std::fs::metadata(&exe).ok()?;
    let key = format!(
        "{m:?}|{v:?}|{t:?}|{s:?}|{}|{:?}",
        meta.len(),
        meta.modified().ok()
    );
    let sum = frogbench_study::fsutil::checksum(key.as_bytes()).replace(':', "-");
    Some(
        cache_dir()?
            .join("fe_reference")
            .join(format!("{sum}.json")),
    )
}

/// The reference forces of `case` from the cache, if this case was run before.
fn cached_reference(file: Option<&Path>) -> Option<ReferenceForces> {
    let text =
        frogbench_study::fsutil::read::read_text(file?, frogbench_study::fsutil::read::DATA_FILE)
            .ok()?;
    serde_json::from_str(&text).ok()
}

/// Stores `r` for the case; a cache that cannot be written is skipped (it only saves time).
fn store_reference(file: Option<&Path>, r: &ReferenceForces) {
    if let (Some(f), Ok(text)) = (file, serde_json::to_string(r)) {
        if f.parent()
            .is_some_and(|d| std::fs::create_dir_all(d).is_ok())
        {
            let _ = frogbench_study::fsutil::atomic_write(f, text.as_bytes());
        }
    }
}

fn simulate_cmd(a: &SimulateArgs) -> CmdResult {
    let (session, base) = load_session(a.case.session.as_deref())?;
    let case = frogbench_study::run::inputs::fe_case(&session, &base).map_err(CliError::input)?;
    let wheel_input =
        frogbench_study::run::wheel_input::describe(&session, case.trajectory.as_ref());
    let missing = |what: &str| CliError::Input(format!("the FE case has no [{what}] section"));
    let vehicle = case.vehicle.ok_or_else(|| missing("vehicle"))?;
    let trajectory = case
        .trajectory
        .clone()
        .ok_or_else(|| missing("trajectory"))?;
    let settings = case.settings.clone().ok_or_else(|| missing("run"))?;
    let mut model = case.model.clone();
    if let Some(p) = &a.pads {
        apply_pads(&mut model, p)?;
    }
    // The reference: the case as it is, run by the same model; run only when its result is not
    // known (the unedited case is its own reference; an edited one looks it up in the cache).
    let file = cache_file(&case.model, &vehicle, &trajectory, &settings);
    let run = |m: &TrackModel, s: &SimSettings| -> Result<FeRunResult, CliError> {
        simulate(m, &vehicle, &trajectory, s).map_err(CliError::input)
    };
    let (r, reference) = if model == case.model {
        let r = run(&model, &settings)?;
        let rf = ReferenceForces::of(&r);
        store_reference(file.as_deref(), &rf);
        (r, rf)
    } else {
        let rf = match cached_reference(file.as_deref()) {
            Some(rf) => rf,
            None => {
                let rf = ReferenceForces::of(&run(&case.model, &settings)?);
                store_reference(file.as_deref(), &rf);
                rf
            }
        };
        (run(&model, &settings)?, rf)
    };
    let r = FeReport::new(&r, Some((&reference, &case.weights)));
    let reference = reference.report();
    super::finite::check("track simulate", &r)?;
    super::finite::check("track simulate", &reference)?;
    if let Some(path) = &a.series {
        let text = series_csv(&r.series);
        frogbench_study::fsutil::atomic_write(path, text.as_bytes())
            .map_err(|e| CliError::Input(format!("{}: {e}", path.display())))?;
    }
    if a.case.json {
        return to_json(&r);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "FE track passage over the crossing ({} steps of {:.2e} s)",
        r.steps, r.time_step_s
    );
    let _ = writeln!(s, "  wheel input: {wheel_input}");
    for (name, v, unit, x) in [
        ("P1 ", r.p1_kn, "kN ", r.p1_x_m),
        ("P2 ", r.p2_kn, "kN ", r.p2_x_m),
        ("Fbl", r.fbl_kn, "kN ", r.fbl_x_m),
        ("Fsl", r.fsl_kn, "kN ", r.fsl_x_m),
        ("Ur ", r.ur_mm, "mm ", r.ur_x_m),
        ("Usl", r.usl_mm, "mm ", r.usl_x_m),
        ("Dp ", r.dp_mm, "mm ", r.dp_x_m),
        ("Mr ", r.mr_knm, "kNm", r.mr_x_m),
        ("Shr", r.shr_kn, "kN ", r.shr_x_m),
    ] {
        let _ = writeln!(s, "  {name} {v:9.3} {unit} at x = {x:6.2} m");
    }
    let _ = writeln!(
        s,
        "  contact loss {:.1} ms (all wheels)",
        to_ms(r.contact_loss_s)
    );
    if let Some(o) = r.objective {
        let _ = writeln!(
            s,
            "  objective 0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl* = {:.4} (reference: P1* {:.1}, Fbl* {:.1}, Fsl* {:.1} kN)",
            round(o, 6),
            reference.p1_kn,
            reference.fbl_kn,
            reference.fsl_kn
        );
    }
    let _ = writeln!(
        s,
        "  (--json for constraints, per-sleeper peaks and series)"
    );
    Ok(s)
}

/// The series of a run as CSV: time, per wheel its position, force and P2 force, and the
/// filtered rail acceleration.
fn series_csv(r: &SeriesReport) -> String {
    let wheels = r.wheel_x_m.len();
    let mut s = String::from("time_s");
    for w in 1..=wheels {
        let _ = write!(s, ",wheel{w}_x_m,wheel{w}_force_kn,wheel{w}_force_p2_kn");
    }
    let _ = writeln!(s, ",rail_accel_m_per_s2_at_{:.3}_m", r.rail_accel_x_m);
    for (i, t) in r.time_s.iter().enumerate() {
        let _ = write!(s, "{t}");
        for w in 0..wheels {
            let get =
                |v: &Vec<Vec<f64>>| v.get(w).and_then(|c| c.get(i)).copied().unwrap_or(f64::NAN);
            let _ = write!(
                s,
                ",{},{},{}",
                get(&r.wheel_x_m),
                get(&r.contact_force_kn),
                get(&r.contact_force_p2_kn)
            );
        }
        let _ = writeln!(
            s,
            ",{}",
            r.rail_accel_m_per_s2.get(i).copied().unwrap_or(f64::NAN)
        );
    }
    s
}
