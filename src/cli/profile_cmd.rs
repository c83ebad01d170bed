//! `frogbench profile ...`: show a library or file profile with its kinks and key dimensions.

use super::{points_mm, round, to_json, CliError, CmdResult};
use clap::{Args, Subcommand, ValueEnum};
use frogbench_models::profile::{rail, s1002, wheel, Profile, ProfileKind};
use frogbench_models::units::to_mm;
use frogbench_study::profile_io as io;
use serde::Serialize;
use std::fmt::Write;

/// Profile subcommands.
#[derive(Debug, Subcommand)]
pub enum ProfileCommand {
    /// Show a profile: normalised points, kinks, head width (rails), flange measures (wheels).
    Show(ShowArgs),
}

/// Arguments of `profile show`.
#[derive(Debug, Args)]
pub struct ShowArgs {
    /// A library name (S1002, 54E1, 60E1, 60E2, 54E2, 56E1) or a profile file (.csv/.txt/.dat,
    /// MiniProf .ban/.whl, SIMPACK .prr/.prw).
    pub profile: String,
    /// Treat the file as a wheel or a rail (default: from the file type or its header).
    #[arg(long, value_enum)]
    pub kind: Option<KindArg>,
    /// Length unit of a plain table without a unit header.
    #[arg(long, value_enum)]
    pub unit: Option<UnitArg>,
    /// Mirror a file's profile about y = 0 before normalising (for files measured on the
    /// other rail, or with the other lateral convention).
    #[arg(long)]
    pub mirror_y: bool,
    /// Rail inclination 1:N for library rails, N in 5..=1000 (0 = upright).
    #[arg(long, default_value_t = 0.0)]
    pub inclination: f64,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Wheel or rail, on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum KindArg {
    /// A wheel profile.
    Wheel,
    /// A rail profile.
    Rail,
}

/// Length units on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum UnitArg {
    /// Millimetres.
    Mm,
    /// Metres.
    M,
}

/// The JSON report of `profile show --json` (mm; field names carry their units).
#[derive(Debug, Serialize)]
pub struct ProfileReport {
    /// Profile name.
    pub name: String,
    /// "wheel" or "rail".
    pub kind: ProfileKind,
    /// Number of points.
    pub point_count: usize,
    /// Head width 14 mm below the top, mm (rails).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head_width_mm: Option<f64>,
    /// Flange height Sh, mm (wheels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flange_height_mm: Option<f64>,
    /// Flange thickness Sd, mm (wheels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flange_thickness_mm: Option<f64>,
    /// Flange slope measure qR, mm (wheels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub qr_mm: Option<f64>,
    /// Bounding box `[y_min, y_max, z_min, z_max]`, mm.
    pub bbox_mm: [f64; 4],
    /// Kinks: `[y_mm, z_mm, tangent jump in degrees]`.
    pub kinks: Vec<[f64; 3]>,
    /// Smooth-piece boundaries (kinks and curvature jumps) as `[y_mm, z_mm]`.
    pub breaks_mm: Vec<[f64; 2]>,
    /// The normalised points, mm.
    pub points_mm: Vec<[f64; 2]>,
}

/// Runs a profile subcommand.
pub fn run(cmd: ProfileCommand) -> CmdResult {
    match cmd {
        ProfileCommand::Show(a) => show(&a),
    }
}

/// Loads a profile by library name or file, as `profile show` does.
pub fn load(a: &ShowArgs) -> Result<Profile, CliError> {
    let name = a.profile.trim();
    // 0 is upright; else 1:N with N in the range table's range (for a wheel it is refused
    // too: a wheel has no inclination, and a value out of range is nonsense for any profile).
    if a.inclination != 0.0 {
        super::flags("profile show", &[("--inclination", a.inclination)])
            .map_err(|e| CliError::Input(format!("{e} (1:N; 0 = upright)")))?;
    }
    let p = if name.eq_ignore_ascii_case("s1002") {
        s1002::profile(0.25e-3).map_err(|e| CliError::Internal(e.to_string()))?
    } else if let Ok(head) = rail::head(name) {
        head.track_profile(rail::inclination_one_in(a.inclination), rail::DEFAULT_STEP)
            .map_err(|e| CliError::Internal(e.to_string()))?
    } else {
        let opts = io::ReadOptions {
            kind: a.kind.map(|k| match k {
                KindArg::Wheel => ProfileKind::Wheel,
                KindArg::Rail => ProfileKind::Rail,
            }),
            unit: a.unit.map(|u| match u {
                UnitArg::Mm => io::LengthUnit::Millimetre,
                UnitArg::M => io::LengthUnit::Metre,
            }),
            mirror_y: a.mirror_y.then_some(true),
            ..io::ReadOptions::default()
        };
        io::read_profile(std::path::Path::new(name), &opts).map_err(CliError::input)?
    };
    Ok(p)
}

/// Builds the report of a profile.
pub fn report(p: &Profile) -> ProfileReport {
    let b = p.bbox();
    let (mut head, mut sh, mut sd, mut qr) = (None, None, None, None);
    match p.kind() {
        ProfileKind::Rail => {
            head = p
                .width_at_height(b.z_max - rail::GAUGE_POINT_DEPTH)
                .map(|w| round(to_mm(w), 4));
        }
        ProfileKind::Wheel => {
            if let Some(m) = wheel::measures(p) {
                sh = Some(round(to_mm(m.flange_height), 4));
                sd = Some(round(to_mm(m.flange_thickness), 4));
                qr = Some(round(to_mm(m.qr), 4));
            }
        }
    }
    let pts = p.points();
    ProfileReport {
        name: p.name().to_string(),
        kind: p.kind(),
        point_count: pts.len(),
        head_width_mm: head,
        flange_height_mm: sh,
        flange_thickness_mm: sd,
        qr_mm: qr,
        bbox_mm: [b.y_min, b.y_max, b.z_min, b.z_max].map(|v| round(to_mm(v), 6)),
        kinks: p
            .kinks()
            .into_iter()
            .map(|k| {
                [
                    round(to_mm(k[0]), 4),
                    round(to_mm(k[1]), 4),
                    round(k[2].to_degrees(), 3),
                ]
            })
            .collect(),
        breaks_mm: p
            .breaks()
            .iter()
            .map(|&i| [round(to_mm(pts[i][0]), 4), round(to_mm(pts[i][1]), 4)])
            .collect(),
        points_mm: points_mm(p),
    }
}

fn show(a: &ShowArgs) -> CmdResult {
    let p = load(a)?;
    let r = report(&p);
    super::finite::check("profile show", &r)?;
    if a.json {
        return to_json(&r);
    }
    let mut s = String::new();
    let kind = match r.kind {
        ProfileKind::Wheel => "wheel (tape-circle convention: y = S, z = -F(S))",
        ProfileKind::Rail => "rail (gauge point at y = 0, top at z = 0)",
    };
    let _ = writeln!(s, "{}: {kind}", r.name);
    let _ = writeln!(s, "  points              {}", r.point_count);
    let [y0, y1, z0, z1] = r.bbox_mm;
    let _ = writeln!(s, "  y range             {y0:.3} .. {y1:.3} mm");
    let _ = writeln!(s, "  z range             {z0:.3} .. {z1:.3} mm");
    if let Some(w) = r.head_width_mm {
        let _ = writeln!(s, "  head width at 14 mm {w:.3} mm");
    }
    for (label, v) in [
        ("flange height Sh   ", r.flange_height_mm),
        ("flange thickness Sd", r.flange_thickness_mm),
        ("qR                 ", r.qr_mm),
    ] {
        if let Some(v) = v {
            let _ = writeln!(s, "  {label} {v:.3} mm");
        }
    }
    let _ = writeln!(s, "  smooth pieces       {}", r.breaks_mm.len() + 1);
    if r.kinks.is_empty() {
        let _ = writeln!(s, "  kinks               none");
    } else {
        let _ = writeln!(s, "  kinks (y, z mm; tangent jump deg):");
        for k in &r.kinks {
            let _ = writeln!(s, "    {:9.3} {:9.3} {:8.2}", k[0], k[1], k[2]);
        }
    }
    let _ = writeln!(s, "  (--json for the points)");
    Ok(s)
}
