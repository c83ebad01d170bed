//! `frogbench simulate [SESSION]`: one passage of the moving-track model over the crossing,
//! its damage indices, the objective normalised by the reference design and the constraints.

use super::geometry_cmd::ConstraintReport;
use super::sim_error;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::Args;
use frogbench_models::units::{to_kn, to_mm, to_mpa};
use frogbench_study::run::assess::{reference_of, Assessment, ReferenceCache};
use frogbench_study::session::{ProfileRef, Session};
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Arguments of `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Vehicle configuration instead of the session's `vehicle.model`.
    #[arg(long, value_parser = ["wheelset", "bogie", "vehicle"])]
    pub model: Option<String>,
    /// Track alignment instead of the session's `run.alignment`.
    #[arg(long, value_parser = ["ideal", "irr_1", "irr_2", "irr_3"])]
    pub alignment: Option<String>,
    /// Wheel profile file instead of the session's (MiniProf, SIMPACK or 2-column text).
    #[arg(long, value_name = "FILE")]
    pub wheel: Option<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Write the unfiltered series of the leading wheelset to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub series: Option<PathBuf>,
}

/// A derailment in the report.
#[derive(Debug, Serialize)]
pub struct DerailmentReport {
    /// Where, mm from TP (the derailed wheelset).
    pub x_mm: f64,
    /// Wheelset index, 1 = leading.
    pub wheelset: usize,
    /// "crossing" or "opposite".
    pub wheel: &'static str,
    /// What happened.
    pub reason: frogbench_models::sim::DerailmentReason,
}

/// The `simulate --json` report (SI at the engine, mm / kN / MPa / N here).
#[derive(Debug, Serialize)]
pub struct SimulateReport {
    /// The crossing simulated: the parametric design or the measured crossing with what was
    /// detected in its slice sets.
    pub crossing: Vec<String>,
    /// Vehicle configuration.
    pub model: &'static str,
    /// Track alignment.
    pub alignment: String,
    /// Static wheel load, kN.
    pub static_wheel_load_kn: f64,
    /// Largest filtered normal force of the crossing-side wheel in the crossing zone, kN.
    pub max_normal_force_kn: f64,
    /// Where, mm from TP.
    pub max_normal_force_x_mm: f64,
    /// Largest filtered S, the maximum elastic contact pressure of a patch (the session's
    /// normal contact model), MPa.
    pub max_pressure_mpa: f64,
    /// Where, mm from TP.
    pub max_pressure_x_mm: f64,
    /// Largest filtered T-gamma, N (J/m).
    pub max_t_gamma_n: f64,
    /// Impact location (largest pressure on the nose), mm from TP.
    pub impact_x_mm: Option<f64>,
    /// First contact on the nose rail, mm from TP.
    pub transition_start_mm: Option<f64>,
    /// Last contact on the wing rail, mm from TP.
    pub transition_end_mm: Option<f64>,
    /// KS (rho = 50) of the pressure in the crossing zone, MPa.
    pub ks_pressure_mpa: f64,
    /// KS of T-gamma, N.
    pub ks_t_gamma_n: f64,
    /// KS of the normal force, kN.
    pub ks_normal_force_kn: f64,
    /// Contact farthest towards the flange back (S coordinate), mm.
    pub s_wheel_min_mm: f64,
    /// Any contact in the danger zone (45 mm or more towards the flange back).
    pub danger_zone_contact: bool,
    /// Largest check-rail force, kN.
    pub max_check_rail_force_kn: f64,
    /// Whether a wheel derailed.
    pub derailed: bool,
    /// The derailment.
    pub derailment: Option<DerailmentReport>,
    /// The reference design the objective is normalised by ("self" for the design itself).
    pub reference_design: String,
    /// How the reference is built along the track: by the session's construction rules
    /// (`null` for a measured crossing, its own reference).
    pub reference_construction: Option<String>,
    /// KS pressure of the reference, MPa.
    pub reference_ks_pressure_mpa: f64,
    /// KS T-gamma of the reference, N.
    pub reference_ks_t_gamma_n: f64,
    /// Weighted objective `w1 S/S* + w2 W/W*`.
    pub objective: f64,
    /// `S/S*`.
    pub pressure_ratio: f64,
    /// `W/W*`.
    pub t_gamma_ratio: f64,
    /// Dynamic and geometric constraints, `g <= 1`.
    pub constraints: Vec<ConstraintReport>,
    /// All constraints satisfied.
    pub feasible: bool,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Time steps.
    pub steps: u64,
}

/// The session with the command-line overrides applied.
fn overridden(a: &SimulateArgs) -> Result<(Session, PathBuf), CliError> {
    let (mut s, base) = load_session(a.session.as_deref())?;
    if let Some(m) = &a.model {
        s.vehicle.model = m.parse().map_err(CliError::Input)?;
    }
    if let Some(al) = &a.alignment {
        s.run.alignment = al.clone();
    }
    if let Some(w) = &a.wheel {
        let abs = if w.is_absolute() {
            w.clone()
        } else {
            std::env::current_dir().map_err(CliError::input)?.join(w)
        };
        s.profiles.wheel = ProfileRef {
            library: None,
            path: Some(abs.display().to_string()),
            checksum: None,
            body: None,
            ..Default::default()
        };
    }
    Ok((s, base))
}

fn report(s: &Session, base: &Path, a: &Assessment) -> Result<SimulateReport, CliError> {
    let i = &a.indices;
    let mm = |v: Option<f64>| v.map(|x| round(to_mm(x), 2));
    // The measured crossing's own constraints when the session has one, not its unused design's.
    let geometric =
        frogbench_study::run::inputs::geometric_constraints(s, base).map_err(CliError::input)?;
    let mut constraints: Vec<ConstraintReport> = a
        .objectives
        .constraints
        .iter()
        .chain(geometric.iter())
        .map(|c| ConstraintReport {
            name: c.name.clone(),
            value: round(c.value, 6),
            feasible: c.feasible,
        })
        .collect();
    constraints.dedup_by(|x, y| x.name == y.name);
    let reference = reference_of(s).map_err(sim_error)?;
    Ok(SimulateReport {
        crossing: super::geometry_cmd::crossing_lines(s, base)?,
        model: a.passage.model.name(),
        alignment: s.run.alignment.clone(),
        static_wheel_load_kn: round(to_kn(i.static_wheel_load), 3),
        max_normal_force_kn: round(to_kn(i.max_normal_force.0), 3),
        max_normal_force_x_mm: round(to_mm(i.max_normal_force.1), 2),
        max_pressure_mpa: round(to_mpa(i.max_pressure.0), 2),
        max_pressure_x_mm: round(to_mm(i.max_pressure.1), 2),
        max_t_gamma_n: round(i.max_t_gamma.0, 3),
        impact_x_mm: mm(i.impact.map(|p| p.0)),
        transition_start_mm: mm(i.transition_start),
        transition_end_mm: mm(i.transition_end),
        ks_pressure_mpa: round(to_mpa(i.ks_pressure), 3),
        ks_t_gamma_n: round(i.ks_t_gamma, 3),
        ks_normal_force_kn: round(to_kn(i.ks_normal_force), 3),
        s_wheel_min_mm: round(to_mm(i.s_wheel_min), 3),
        danger_zone_contact: i.danger_zone_contact,
        max_check_rail_force_kn: round(to_kn(i.max_check_force), 3),
        derailed: i.derailment.is_some(),
        derailment: i.derailment.map(|d| DerailmentReport {
            x_mm: round(to_mm(d.x), 1),
            wheelset: d.wheelset + 1,
            wheel: if d.crossing_side {
                "crossing"
            } else {
                "opposite"
            },
            reason: d.reason,
        }),
        reference_construction: reference.as_ref().map(|d| d.construction()),
        reference_design: reference.map_or("self".into(), |d| d.name),
        reference_ks_pressure_mpa: round(to_mpa(a.reference.ks_pressure), 3),
        reference_ks_t_gamma_n: round(a.reference.ks_t_gamma, 3),
        objective: round(a.objectives.objective, 6),
        pressure_ratio: round(a.objectives.pressure_ratio, 6),
        t_gamma_ratio: round(a.objectives.t_gamma_ratio, 6),
        feasible: constraints.iter().all(|c| c.feasible),
        constraints,
        duration_s: round(a.passage.duration, 6),
        steps: a.passage.stats.steps,
    })
}

fn human(r: &SimulateReport) -> String {
    let mut s = String::new();
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.0}"));
    for l in &r.crossing {
        let _ = writeln!(s, "{l}");
    }
    let _ = writeln!(
        s,
        "Passage: {} at {} kN static wheel load, alignment {}, {:.3} s simulated in {} steps",
        r.model, r.static_wheel_load_kn, r.alignment, r.duration_s, r.steps
    );
    let _ = writeln!(
        s,
        "  max normal force   {:9.1} kN   at {:7.0} mm",
        r.max_normal_force_kn, r.max_normal_force_x_mm
    );
    let _ = writeln!(
        s,
        "  max elastic contact pressure S {:9.0} MPa  at {:7.0} mm",
        r.max_pressure_mpa, r.max_pressure_x_mm
    );
    let _ = writeln!(s, "  max T-gamma        {:9.1} N", r.max_t_gamma_n);
    // The zone runs from the first nose contact to the last wing contact; when the wheel
    // leaves the wing before it meets the nose, there is none, and the gap is a flight.
    let zone = match (r.transition_start_mm, r.transition_end_mm) {
        (Some(a), Some(b)) if a > b => format!(
            "no transition zone: the wheel leaves the wing rail at {b:.0} mm and meets the nose \
             at {a:.0} mm"
        ),
        (a, b) => format!("transition zone {} .. {} mm", opt(a), opt(b)),
    };
    let _ = writeln!(
        s,
        "  impact (max S on the nose) at {} mm; {zone}",
        opt(r.impact_x_mm)
    );
    let _ = writeln!(
        s,
        "  KS (rho 50): S {:.0} MPa, W {:.1} N, F {:.1} kN",
        r.ks_pressure_mpa, r.ks_t_gamma_n, r.ks_normal_force_kn
    );
    let _ = writeln!(
        s,
        "  contact farthest to the flange back: S = {:.1} mm ({}); check rail {:.1} kN",
        r.s_wheel_min_mm,
        if r.danger_zone_contact {
            "DANGER ZONE"
        } else {
            "outside the danger zone"
        },
        r.max_check_rail_force_kn
    );
    if let Some(d) = &r.derailment {
        let _ = writeln!(
            s,
            "  DERAILED: wheelset {} ({} wheel) at {:.0} mm: {:?}",
            d.wheelset, d.wheel, d.x_mm, d.reason
        );
    }
    let _ = writeln!(
        s,
        "Objective {:.4} (S/S* {:.4}, W/W* {:.4}; reference {}{})",
        r.objective,
        r.pressure_ratio,
        r.t_gamma_ratio,
        r.reference_design,
        r.reference_construction
            .as_ref()
            .map_or(String::new(), |c| format!(", built like the design: {c}"))
    );
    for c in &r.constraints {
        let flag = if c.feasible { "ok" } else { "VIOLATED" };
        let _ = writeln!(s, "  {:<36} {:10.4}  {flag}", c.name, c.value);
    }
    s
}

/// Runs `simulate`.
pub fn run(a: SimulateArgs) -> CmdResult {
    let (s, base) = overridden(&a)?;
    let mut cache = ReferenceCache::default();
    let assessment = cache.assess(&s, &base).map_err(sim_error)?;
    if let Some(path) = &a.series {
        write_series(path, &assessment)?;
    }
    let r = report(&s, &base, &assessment)?;
    super::finite::check("simulate", &r)?;
    if a.json {
        to_json(&r)
    } else {
        Ok(human(&r))
    }
}

fn write_series(path: &Path, a: &Assessment) -> Result<(), CliError> {
    frogbench_study::fsutil::atomic_write(path, a.passage.series.to_csv().as_bytes())
        .map_err(|e| CliError::Input(format!("{}: {e}", path.display())))
}
