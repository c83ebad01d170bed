//! `frogbench contact at [SESSION]`: one contact state of the crossing-side wheel (position,
//! lateral shift, load or approach, creepages), every patch with its normal and tangential
//! solution, by the chosen contact model.

use super::{load_session, round, to_json, CliError, CmdResult};
use clap::{Args, ValueEnum};
use frogbench_models::contact::model::{ContactModel, PatchShape};
use frogbench_models::contact::Creepage;
use frogbench_models::geometry::BodyKind;
use frogbench_models::units::{from_kn, from_mm, from_per_mm, to_kn, to_mm, to_mm2, to_mpa};
use frogbench_study::run::contact_at::{contact_at, ContactQuery, ContactState, Loading};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// The normal contact model on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ModelArg {
    /// Hertz on the fitted gap parabola.
    Hertz,
    /// Kik-Piotrowski on the actual separation (the default of new sessions).
    Kp,
    /// The thesis-like index: Hertz on the ellipse of the undeformed penetration.
    Virail,
}

impl From<ModelArg> for ContactModel {
    fn from(m: ModelArg) -> ContactModel {
        match m {
            ModelArg::Hertz => ContactModel::Hertz,
            ModelArg::Kp => ContactModel::Kp,
            ModelArg::Virail => ContactModel::Virail,
        }
    }
}

/// A rail body on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum BodyArg {
    /// The nose rail.
    Nose,
    /// The wing rail.
    Wing,
    /// The closure rail.
    Closure,
    /// Plain rail.
    Plain,
}

impl From<BodyArg> for BodyKind {
    fn from(b: BodyArg) -> BodyKind {
        match b {
            BodyArg::Nose => BodyKind::NoseRail,
            BodyArg::Wing => BodyKind::WingRail,
            BodyArg::Closure => BodyKind::ClosureRail,
            BodyArg::Plain => BodyKind::PlainRail,
        }
    }
}

/// Arguments of `contact at`.
#[derive(Debug, Args)]
pub struct AtArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Position along the crossing, mm from TP.
    #[arg(long, allow_hyphen_values = true)]
    pub x_mm: f64,
    /// Lateral shift of the wheelset towards the crossing-side rail, mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lateral_mm: f64,
    /// Summed vertical contact force, kN.
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "approach_mm",
        conflicts_with = "approach_mm"
    )]
    pub load_kn: Option<f64>,
    /// Vertical approach of the wheel from first touch, mm.
    #[arg(long, allow_hyphen_values = true)]
    pub approach_mm: Option<f64>,
    /// Normal contact model (default: the session's `run.numerics.contact_model`).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// Longitudinal creepage at every patch (Kalker's convention).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub xi: f64,
    /// Lateral creepage.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub eta: f64,
    /// Spin creepage, 1/mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub phi_per_mm: f64,
    /// Friction coefficient (default: the session's `run.friction`).
    #[arg(long, allow_hyphen_values = true)]
    pub mu: Option<f64>,
    /// Press the wheel onto one body alone (default: every body at x).
    #[arg(long, value_enum)]
    pub body: Option<BodyArg>,
    /// Also report each patch's strips (lateral position, width, half-length, peak pressure).
    #[arg(long)]
    pub strips: bool,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// One strip of a patch in the report (mm, MPa).
#[derive(Debug, Serialize)]
pub struct StripReport {
    /// Lateral position from the deepest point, mm (contact plane).
    pub s_mm: f64,
    /// Width, mm.
    pub width_mm: f64,
    /// Half-length along the rolling direction, mm.
    pub half_length_mm: f64,
    /// Peak pressure of the strip, MPa.
    pub pressure_mpa: f64,
}

/// One patch in the report (mm, kN, MPa, N).
#[derive(Debug, Serialize)]
pub struct PatchReport {
    /// Body carrying the patch.
    pub body: BodyKind,
    /// Normal force, kN.
    pub normal_force_kn: f64,
    /// Peak pressure, MPa.
    pub max_pressure_mpa: f64,
    /// Lateral extent of the patch, mm (contact plane).
    pub width_mm: f64,
    /// Longitudinal extent (twice the largest half-length), mm.
    pub length_mm: f64,
    /// Contact area, mm^2.
    pub area_mm2: f64,
    /// Normal approach of the patch, mm.
    pub approach_mm: f64,
    /// Lateral position of the deepest point on the rail, mm (rail frame).
    pub y_rail_mm: f64,
    /// Position on the wheel (S), mm.
    pub s_wheel_mm: f64,
    /// Contact angle, degrees.
    pub contact_angle_deg: f64,
    /// Rolling radius, mm.
    pub rolling_radius_mm: f64,
    /// Longitudinal creep force on the wheel, N.
    pub fx_n: f64,
    /// Lateral creep force on the wheel, N.
    pub fy_n: f64,
    /// Spin moment, N m.
    pub mz_nm: f64,
    /// Fraction of the patch in adhesion.
    pub adhesion_fraction: f64,
    /// The strips (with `--strips`; Kik-Piotrowski patches only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub strips: Option<Vec<StripReport>>,
}

/// The report of `contact at`.
#[derive(Debug, Serialize)]
pub struct AtReport {
    /// The crossing the contact is solved on, as `geometry` and `simulate` name it (the
    /// parametric design, or the measured crossing with its slice sets).
    pub crossing: Vec<String>,
    /// That crossing at `x_mm` (nose width and top, wing top, VDBWN, flangeway; mm).
    pub geometry: super::geometry_cmd::Sample,
    /// Contact model used.
    pub model: &'static str,
    /// Position along the crossing, mm from TP.
    pub x_mm: f64,
    /// Lateral shift of the wheelset, mm.
    pub lateral_mm: f64,
    /// Vertical approach of the wheel from first touch, mm.
    pub approach_mm: f64,
    /// Summed vertical force, kN.
    pub vertical_force_kn: f64,
    /// The patches.
    pub patches: Vec<PatchReport>,
}

fn report(
    a: &AtArgs,
    st: &ContactState,
    crossing: Vec<String>,
    geometry: super::geometry_cmd::Sample,
) -> AtReport {
    let patches = st
        .patches
        .iter()
        .map(|p| {
            let n = &p.normal.normal;
            let strips = match (&n.shape, a.strips) {
                (PatchShape::Strips { scale, strips }, true) => Some(
                    strips
                        .iter()
                        .map(|s| StripReport {
                            s_mm: round(to_mm(s.s), 4),
                            width_mm: round(to_mm(s.width), 4),
                            half_length_mm: round(to_mm(s.half_length), 4),
                            pressure_mpa: round(to_mpa(scale * s.half_length), 2),
                        })
                        .collect(),
                ),
                _ => None,
            };
            PatchReport {
                body: p.body,
                normal_force_kn: round(to_kn(n.load), 4),
                max_pressure_mpa: round(to_mpa(n.p_max), 2),
                width_mm: round(to_mm(2.0 * n.b), 4),
                length_mm: round(to_mm(2.0 * n.a), 4),
                area_mm2: round(to_mm2(n.area), 4),
                approach_mm: round(to_mm(n.approach), 6),
                y_rail_mm: round(to_mm(p.y_rail), 4),
                s_wheel_mm: round(to_mm(p.s_wheel), 4),
                contact_angle_deg: round(p.contact_angle.to_degrees(), 4),
                rolling_radius_mm: round(to_mm(p.normal.rolling_radius), 4),
                fx_n: round(p.forces.fx, 2),
                fy_n: round(p.forces.fy, 2),
                mz_nm: round(p.forces.mz, 4),
                adhesion_fraction: round(p.forces.adhesion_fraction, 4),
                strips,
            }
        })
        .collect();
    AtReport {
        crossing,
        geometry,
        model: st.model.name(),
        x_mm: a.x_mm,
        lateral_mm: a.lateral_mm,
        approach_mm: round(to_mm(st.approach), 6),
        vertical_force_kn: round(to_kn(st.vertical_force), 4),
        patches,
    }
}

/// Checks every numeric flag against its range (the range table's `contact at` flags), naming
/// the flag in its own unit.
fn check_flags(a: &AtArgs) -> Result<(), CliError> {
    let optional = [
        ("--load-kn", a.load_kn),
        ("--approach-mm", a.approach_mm),
        ("--mu", a.mu),
    ];
    let given: Vec<(&str, f64)> = optional
        .iter()
        .filter_map(|&(f, v)| v.map(|v| (f, v)))
        .collect();
    super::flags(
        "contact at",
        &[
            ("--x-mm", a.x_mm),
            ("--lateral-mm", a.lateral_mm),
            ("--xi", a.xi),
            ("--eta", a.eta),
            ("--phi-per-mm", a.phi_per_mm),
        ],
    )?;
    super::flags("contact at", &given)
}

/// Runs `contact at`.
pub fn run(a: &AtArgs) -> CmdResult {
    check_flags(a)?;
    let (session, base) = load_session(a.session.as_deref())?;
    let loading = match (a.load_kn, a.approach_mm) {
        (Some(n), None) => Loading::Load(from_kn(n)),
        (None, Some(d)) => Loading::Approach(from_mm(d)),
        _ => return Err(CliError::input("give one of --load-kn and --approach-mm")),
    };
    let creepage =
        Creepage::new(a.xi, a.eta, from_per_mm(a.phi_per_mm)).map_err(CliError::input)?;
    let q = ContactQuery {
        x: from_mm(a.x_mm),
        lateral_shift: from_mm(a.lateral_mm),
        loading,
        model: a.model.map(Into::into),
        creepage,
        mu: a.mu,
        only: a.body.map(Into::into),
    };
    let st = contact_at(&session, &base, &q).map_err(CliError::input)?;
    let crossing = super::geometry_cmd::crossing_lines(&session, &base)?;
    let geo = frogbench_study::run::inputs::crossing_geometry(&session, &base)
        .map_err(CliError::input)?;
    let r = report(
        a,
        &st,
        crossing,
        super::geometry_cmd::sample(geo.as_ref(), q.x),
    );
    super::finite::check("contact at", &r)?;
    if a.json {
        return to_json(&r);
    }
    let mut s = r.crossing.join("\n") + "\n";
    let _ = writeln!(
        s,
        "Contact at x = {} mm, lateral shift {} mm ({} model)",
        a.x_mm, a.lateral_mm, r.model
    );
    let _ = writeln!(
        s,
        "  vertical force {:.3} kN, approach {:.5} mm",
        r.vertical_force_kn, r.approach_mm
    );
    if r.patches.is_empty() {
        let _ = writeln!(s, "  no patch: the wheel does not touch at this approach");
    }
    for (i, p) in r.patches.iter().enumerate() {
        let _ = writeln!(
            s,
            "  patch {} on {:?}: N {:.3} kN, p_max {:.0} MPa, {:.2} x {:.2} mm (width x length), \
             area {:.2} mm2",
            i + 1,
            p.body,
            p.normal_force_kn,
            p.max_pressure_mpa,
            p.width_mm,
            p.length_mm,
            p.area_mm2
        );
        let _ = writeln!(
            s,
            "    at y_rail {:.2} mm, s_wheel {:.2} mm, angle {:.2} deg; Fx {:.1} N, Fy {:.1} N, \
             Mz {:.3} N m",
            p.y_rail_mm, p.s_wheel_mm, p.contact_angle_deg, p.fx_n, p.fy_n, p.mz_nm
        );
    }
    Ok(s)
}
