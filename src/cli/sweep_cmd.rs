//! `frogbench contact sweep [SESSION]`: rigid contact geometry of the wheelset over lateral
//! shifts (plain track or at one x of the crossing), or along the crossing at one shift.

use super::geometry_cmd::parse_sweep;
use super::{load_session, round, to_json, CliError, CmdResult};
use clap::Args;
use frogbench_models::contact::search::SurfaceTable;
use frogbench_models::contact::sweep::{
    contact_at_shift, equivalent_conicity, interpolate, WheelContact,
};
use frogbench_models::geometry::BodyKind;
use frogbench_models::units::{from_mm, to_mm, to_mrad};
use frogbench_study::run::wheel_input::KinematicSetup;
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `contact sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Lateral shifts of the wheelset towards the crossing-side rail, mm: FROM:TO:STEP.
    #[arg(long, default_value = "-10:10:0.5", allow_hyphen_values = true)]
    pub shift: String,
    /// Put the crossing-side wheel on the crossing at this distance from TP (mm) instead of
    /// plain track.
    #[arg(long, value_name = "X_MM", allow_hyphen_values = true)]
    pub at: Option<f64>,
    /// Amplitude of the equivalent conicity, mm.
    #[arg(long, default_value_t = 3.0)]
    pub amplitude_mm: f64,
    /// Sweep along the crossing instead, mm: FROM:TO:STEP at the fixed shift `--fixed-shift-mm`.
    #[arg(
        long,
        value_name = "FROM:TO:STEP",
        allow_hyphen_values = true,
        conflicts_with = "at"
    )]
    pub x_sweep: Option<String>,
    /// Lateral shift for `--x-sweep`, mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub fixed_shift_mm: f64,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// A contact point in a sweep report (mm, degrees).
#[derive(Debug, Serialize)]
pub struct PointReport {
    /// Body carrying the point (for the opposite wheel always "plain_rail").
    pub body: BodyKind,
    /// Lateral position on the rail, mm (the rail's own frame).
    pub y_mm: f64,
    /// Height of the contact point, mm.
    pub z_mm: f64,
    /// Position on the wheel (S), mm.
    pub s_wheel_mm: f64,
    /// Rolling radius at the point, mm.
    pub rolling_radius_mm: f64,
    /// Contact angle, degrees.
    pub contact_angle_deg: f64,
}

/// One lateral shift in a sweep report.
#[derive(Debug, Serialize)]
pub struct ShiftReport {
    /// Lateral shift towards the crossing-side rail, mm.
    pub shift_mm: f64,
    /// Rolling-radius difference (crossing side minus other side), mm.
    pub delta_r_mm: f64,
    /// Wheelset roll, mrad.
    pub roll_mrad: f64,
    /// Contact points of the crossing-side wheel.
    pub crossing_wheel: Vec<PointReport>,
    /// Contact points of the other wheel.
    pub other_wheel: Vec<PointReport>,
}

/// One x position of an `--x-sweep` report.
#[derive(Debug, Serialize)]
pub struct XReport {
    /// Distance from TP, mm.
    pub x_mm: f64,
    /// Height of the wheel's tape-circle point (the vertical wheel trajectory), mm.
    pub wheel_z_mm: f64,
    /// Contact points of the crossing-side wheel.
    pub points: Vec<PointReport>,
}

fn setup(a: &SweepArgs) -> Result<KinematicSetup, CliError> {
    let (s, base) = load_session(a.session.as_deref())?;
    KinematicSetup::of_session(&s, &base).map_err(CliError::input)
}

fn points(w: &WheelContact, kinds: &[BodyKind], wheel: &SurfaceTable, r0: f64) -> Vec<PointReport> {
    w.points
        .iter()
        .map(|c| PointReport {
            body: kinds.get(c.body).copied().unwrap_or(BodyKind::PlainRail),
            y_mm: round(to_mm(c.y), 4),
            z_mm: round(to_mm(c.z), 4),
            s_wheel_mm: round(to_mm(c.s_wheel), 4),
            rolling_radius_mm: round(to_mm(r0 - wheel.z_at(c.s_wheel)), 4),
            contact_angle_deg: round(c.contact_angle.to_degrees(), 4),
        })
        .collect()
}

/// Runs `contact sweep`.
pub fn run(a: &SweepArgs) -> CmdResult {
    let cmd = "contact sweep";
    super::flags(
        cmd,
        &[
            ("--amplitude-mm", a.amplitude_mm),
            ("--fixed-shift-mm", a.fixed_shift_mm),
        ],
    )?;
    if let Some(x_mm) = a.at {
        super::flags(cmd, &[("--at", x_mm)])?;
    }
    let st = setup(a)?;
    if let Some(xs) = &a.x_sweep {
        return x_sweep(a, &st, &parse_sweep(cmd, "--x-sweep", xs)?);
    }
    let (kinds, tables) = match a.at {
        Some(x_mm) => st.bodies_at(from_mm(x_mm)),
        None => (vec![BodyKind::PlainRail], vec![st.plain.clone()]),
    };
    let refs: Vec<&SurfaceTable> = tables.iter().collect();
    let mut rows = Vec::new();
    let mut table = Vec::new();
    for s in parse_sweep(cmd, "--shift", &a.shift)? {
        let Some(p) = contact_at_shift(&st.wheelset, &st.wheel, &refs, &st.plain, s) else {
            continue;
        };
        table.push((s, p.delta_r));
        rows.push(ShiftReport {
            shift_mm: round(to_mm(s), 6),
            delta_r_mm: round(to_mm(p.delta_r), 6),
            roll_mrad: round(to_mrad(p.roll), 6),
            crossing_wheel: points(&p.crossing_wheel, &kinds, &st.wheel, st.wheelset.r0),
            other_wheel: points(&p.other_wheel, &[], &st.wheel, st.wheelset.r0),
        });
    }
    let amp = from_mm(a.amplitude_mm);
    let covered = table.first().is_some_and(|t| t.0 <= -amp + 1e-12)
        && table.last().is_some_and(|t| t.0 >= amp - 1e-12);
    let conicity = covered.then(|| round(equivalent_conicity(amp, |y| interpolate(&table, y)), 6));
    super::finite::check("contact sweep", &rows)?;
    super::finite::check("contact sweep", &conicity)?;
    if a.json {
        return to_json(&serde_json::json!({
            "x_mm": a.at,
            "amplitude_mm": a.amplitude_mm,
            "equivalent_conicity": conicity,
            "shifts": rows,
        }));
    }
    let mut s = String::new();
    let where_ =
        a.at.map_or("plain track".to_string(), |x| format!("x = {x} mm from TP"));
    let _ = writeln!(s, "Rigid contact geometry, crossing-side wheel on {where_}");
    let _ = writeln!(
        s,
        "{:>8} {:>9} {:>28} {:>24}",
        "shift", "dr", "crossing wheel: S, angle", "other wheel: S, angle"
    );
    for r in &rows {
        let fmt = |p: &[PointReport]| {
            p.iter()
                .map(|q| format!("{:.1}/{:.1}°", q.s_wheel_mm, q.contact_angle_deg))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let _ = writeln!(
            s,
            "{:>8.2} {:>9.4} {:>28} {:>24}",
            r.shift_mm,
            r.delta_r_mm,
            fmt(&r.crossing_wheel),
            fmt(&r.other_wheel)
        );
    }
    let _ = match conicity {
        Some(c) => writeln!(
            s,
            "equivalent conicity at {} mm amplitude: {c:.4} (harmonic linearisation of dr)",
            a.amplitude_mm
        ),
        None => writeln!(
            s,
            "equivalent conicity: the shift range does not cover +-{} mm",
            a.amplitude_mm
        ),
    };
    let _ = writeln!(
        s,
        "(shift, dr in mm; S in mm on the wheel, angle in degrees)"
    );
    Ok(s)
}

fn x_sweep(a: &SweepArgs, st: &KinematicSetup, xs: &[f64]) -> CmdResult {
    let shift = from_mm(a.fixed_shift_mm);
    let rows: Vec<XReport> = xs
        .iter()
        .filter_map(|&x| st.sample(x, shift))
        .map(|p| XReport {
            x_mm: round(to_mm(p.x), 6),
            wheel_z_mm: round(to_mm(p.wheel_z), 5),
            points: points(&p.contact, &p.kinds, &st.wheel, st.wheelset.r0),
        })
        .collect();
    super::finite::check("contact sweep", &rows)?;
    if a.json {
        return to_json(&serde_json::json!({ "shift_mm": a.fixed_shift_mm, "samples": rows }));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Wheel along the crossing at {} mm lateral shift (rigid contact)",
        a.fixed_shift_mm
    );
    let _ = writeln!(
        s,
        "{:>9} {:>9}  contact points (body: y mm, S mm, r mm, angle deg)",
        "x mm", "wheel z"
    );
    for r in &rows {
        let pts: Vec<String> = r
            .points
            .iter()
            .map(|p| {
                let name = serde_json::to_value(p.body)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default();
                format!(
                    "{name}: {:.1}, {:.1}, {:.2}, {:.1}",
                    p.y_mm, p.s_wheel_mm, p.rolling_radius_mm, p.contact_angle_deg
                )
            })
            .collect();
        let _ = writeln!(
            s,
            "{:>9.1} {:>9.3}  {}",
            r.x_mm,
            r.wheel_z_mm,
            pts.join(" | ")
        );
    }
    Ok(s)
}
