//! `frogbench contact ...`: Hertz and FASTSIM calculators and quasi-static contact sweeps.

use super::{round, to_json, CliError, CmdResult};
use clap::{Args, Subcommand, ValueEnum};
use frogbench_models::contact::{
    fastsim, kalker_coefficients, Creepage, Curvatures, FastsimOptions, Flexibilities, HertzPatch,
    Material, MaterialPair, TractionBound,
};
use frogbench_models::units::{from_gpa, from_kn, from_mm, from_per_mm, to_mm, to_mpa, to_nmm};
use serde::Serialize;
use std::fmt::Write;

/// Contact subcommands.
#[derive(Debug, Subcommand)]
pub enum ContactCommand {
    /// Hertz elliptic contact for given radii, load and material.
    Hertz(HertzArgs),
    /// FASTSIM creep forces for a given patch, load, creepages and friction.
    Fastsim(FastsimArgs),
    /// Quasi-static (rigid) contact geometry of the wheelset over lateral shifts, or along the
    /// crossing at a fixed shift (`--x-sweep`).
    Sweep(super::sweep_cmd::SweepArgs),
    /// One contact state of the crossing-side wheel: every patch's force, peak pressure,
    /// outline, position and creep forces by the chosen contact model.
    At(super::contact_at_cmd::AtArgs),
}

/// Arguments of `contact hertz`.
#[derive(Debug, Args)]
pub struct HertzArgs {
    /// Wheel rolling radius, mm (`inf` allowed).
    #[arg(long, allow_hyphen_values = true)]
    pub wheel_radius_mm: f64,
    /// Wheel profile radius in the lateral plane, mm (negative: concave; `inf`: flat).
    #[arg(long, allow_hyphen_values = true)]
    pub wheel_lateral_radius_mm: f64,
    /// Rail profile radius in the lateral plane, mm (negative: concave; `inf`: flat).
    #[arg(long, allow_hyphen_values = true)]
    pub rail_lateral_radius_mm: f64,
    /// Rail radius along the track, mm (default `inf`: straight rail).
    #[arg(long, default_value_t = f64::INFINITY, allow_hyphen_values = true)]
    pub rail_longitudinal_radius_mm: f64,
    /// Normal load, kN.
    #[arg(long, allow_hyphen_values = true)]
    pub load_kn: f64,
    /// Young's modulus of both bodies, GPa.
    #[arg(long, default_value_t = 210.0, allow_hyphen_values = true)]
    pub young_gpa: f64,
    /// Poisson's ratio of both bodies.
    #[arg(long, default_value_t = 0.3, allow_hyphen_values = true)]
    pub poisson: f64,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// The JSON report of `contact hertz`.
#[derive(Debug, Serialize)]
pub struct HertzReport {
    /// Semi-axis in the rolling direction, mm.
    pub a_mm: f64,
    /// Lateral semi-axis, mm.
    pub b_mm: f64,
    /// Peak pressure `3N / (2 pi a b)`, MPa.
    pub p0_mpa: f64,
    /// Approach, mm.
    pub delta_mm: f64,
    /// Hertz constant in `N = C_H delta^1.5`, N/m^1.5.
    pub c_h_n_per_m1_5: f64,
    /// Relative curvature A (rolling direction), 1/m.
    pub curvature_a_per_m: f64,
    /// Relative curvature B (lateral), 1/m.
    pub curvature_b_per_m: f64,
    /// Whether the conformal fallback clamped the smaller curvature.
    pub conformal_fallback: bool,
}

/// Arguments of `contact fastsim`.
#[derive(Debug, Args)]
pub struct FastsimArgs {
    /// Semi-axis along the rolling direction, mm.
    #[arg(long, allow_hyphen_values = true)]
    pub a_mm: f64,
    /// Lateral semi-axis, mm.
    #[arg(long, allow_hyphen_values = true)]
    pub b_mm: f64,
    /// Normal load, kN.
    #[arg(long, allow_hyphen_values = true)]
    pub load_kn: f64,
    /// Longitudinal creepage (Kalker's convention).
    #[arg(long, allow_hyphen_values = true)]
    pub xi: f64,
    /// Lateral creepage.
    #[arg(long, allow_hyphen_values = true)]
    pub eta: f64,
    /// Spin creepage, 1/mm.
    #[arg(long, allow_hyphen_values = true)]
    pub phi_per_mm: f64,
    /// Friction coefficient.
    #[arg(long, allow_hyphen_values = true)]
    pub mu: f64,
    /// Combined shear modulus, GPa.
    #[arg(long, default_value_t = 82.0, allow_hyphen_values = true)]
    pub shear_gpa: f64,
    /// Poisson's ratio (Kalker's coefficients are tabulated for 0..0.5).
    #[arg(long, default_value_t = 0.28, allow_hyphen_values = true)]
    pub poisson: f64,
    /// Grid: elements per strip along x, number of strips.
    #[arg(long, default_value = "20,20", value_parser = parse_grid)]
    pub grid: (usize, usize),
    /// Traction bound.
    #[arg(long, value_enum, default_value_t = BoundArg::Parabolic)]
    pub bound: BoundArg,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Traction bound on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum BoundArg {
    /// Kalker's parabolic bound.
    Parabolic,
    /// The elliptic (Hertz pressure) bound.
    Elliptic,
}

/// The JSON report of `contact fastsim`.
#[derive(Debug, Serialize)]
pub struct FastsimReport {
    /// Longitudinal creep force, N.
    pub fx_n: f64,
    /// Lateral creep force, N.
    pub fy_n: f64,
    /// Spin moment, N mm.
    pub mz_nmm: f64,
    /// Fraction of the patch in adhesion.
    pub adhesion_fraction: f64,
    /// Fraction of the patch in slip.
    pub slip_fraction: f64,
    /// Traction bound mu N, N.
    pub mu_n: f64,
}

fn parse_grid(s: &str) -> Result<(usize, usize), String> {
    let (a, b) = s
        .split_once(',')
        .ok_or_else(|| format!("expected NX,NY (e.g. 20,20), found '{s}'"))?;
    let p = |t: &str| {
        t.trim()
            .parse::<usize>()
            .map_err(|_| format!("expected whole numbers NX,NY, found '{s}'"))
    };
    Ok((p(a)?, p(b)?))
}

/// Runs a contact subcommand.
pub fn run(cmd: ContactCommand) -> CmdResult {
    match cmd {
        ContactCommand::Hertz(a) => hertz(&a),
        ContactCommand::Fastsim(a) => fastsim_cmd(&a),
        ContactCommand::Sweep(a) => super::sweep_cmd::run(&a),
        ContactCommand::At(a) => super::contact_at_cmd::run(&a),
    }
}

/// A radius flag, mm: `inf` (flat or straight) or a finite magnitude within the range table's
/// `radius_mm` of `contact hertz`, with a sign only where `signed` (concave profiles).
fn radius(flag: &str, r: f64, signed: bool) -> Result<(), CliError> {
    if r == f64::INFINITY || (signed && r == f64::NEG_INFINITY) {
        return Ok(());
    }
    let range = frogbench_study::ranges::find(
        frogbench_study::ranges::Scope::Flag("contact hertz"),
        "radius_mm",
    )
    .ok_or_else(|| CliError::Internal("no range of contact hertz radii".into()))?;
    if !signed {
        return range.check_as(flag, r).map(|_| ()).map_err(CliError::input);
    }
    let show = frogbench_models::check::show;
    let (lo, hi) = (range.lower, range.upper);
    if !(r.is_finite() && range.contains(r.abs())) {
        return Err(CliError::Input(format!(
            "{flag}: expected a radius of {} mm..={} mm in magnitude (or inf), found {}",
            show(lo),
            show(hi),
            show(r)
        )));
    }
    Ok(())
}

fn hertz(a: &HertzArgs) -> CmdResult {
    radius("--wheel-radius-mm", a.wheel_radius_mm, false)?;
    radius("--wheel-lateral-radius-mm", a.wheel_lateral_radius_mm, true)?;
    radius("--rail-lateral-radius-mm", a.rail_lateral_radius_mm, true)?;
    radius(
        "--rail-longitudinal-radius-mm",
        a.rail_longitudinal_radius_mm,
        false,
    )?;
    super::flags(
        "contact hertz",
        &[
            ("--load-kn", a.load_kn),
            ("--young-gpa", a.young_gpa),
            ("--poisson", a.poisson),
        ],
    )?;
    let mat = Material::new(from_gpa(a.young_gpa), a.poisson).map_err(CliError::input)?;
    let pair = MaterialPair::new(mat, mat).map_err(CliError::input)?;
    let curv = Curvatures::from_radii(
        from_mm(a.wheel_radius_mm),
        from_mm(a.wheel_lateral_radius_mm),
        from_mm(a.rail_lateral_radius_mm),
        from_mm(a.rail_longitudinal_radius_mm),
    )
    .map_err(CliError::input)?;
    let p = HertzPatch::new(curv, &pair, from_kn(a.load_kn)).map_err(CliError::input)?;
    let r = HertzReport {
        a_mm: round(to_mm(p.a), 6),
        b_mm: round(to_mm(p.b), 6),
        p0_mpa: round(to_mpa(p.p0), 4),
        delta_mm: round(to_mm(p.delta), 7),
        c_h_n_per_m1_5: p.c_h,
        curvature_a_per_m: curv.a,
        curvature_b_per_m: curv.b,
        conformal_fallback: p.conformal_fallback,
    };
    super::finite::check("contact hertz", &r)?;
    if a.json {
        return to_json(&r);
    }
    let mut s = String::new();
    let _ = writeln!(s, "Hertz contact (a along the rolling direction)");
    let _ = writeln!(s, "  a      {:10.4} mm", r.a_mm);
    let _ = writeln!(s, "  b      {:10.4} mm", r.b_mm);
    let _ = writeln!(s, "  p0     {:10.1} MPa", r.p0_mpa);
    let _ = writeln!(s, "  delta  {:10.5} mm", r.delta_mm);
    let _ = writeln!(s, "  C_H    {:10.4e} N/m^1.5", r.c_h_n_per_m1_5);
    if r.conformal_fallback {
        let _ = writeln!(
            s,
            "  note: near-conformal contact; the smaller curvature was raised to 1e-3 of the larger"
        );
    }
    Ok(s)
}

fn fastsim_cmd(a: &FastsimArgs) -> CmdResult {
    let cmd = "contact fastsim";
    super::flags(
        cmd,
        &[
            ("--a-mm", a.a_mm),
            ("--b-mm", a.b_mm),
            ("--load-kn", a.load_kn),
            ("--xi", a.xi),
            ("--eta", a.eta),
            ("--phi-per-mm", a.phi_per_mm),
            ("--mu", a.mu),
            ("--shear-gpa", a.shear_gpa),
            ("--poisson", a.poisson),
        ],
    )?;
    let grid = frogbench_study::ranges::find(frogbench_study::ranges::Scope::Flag(cmd), "--grid");
    let inside = |n: usize| grid.is_some_and(|r| r.contains(n as f64));
    if !(inside(a.grid.0) && inside(a.grid.1)) {
        let (lo, hi) = grid.map_or((1.0, 1.0), |r| (r.lower, r.upper));
        return Err(CliError::Input(format!(
            "--grid: expected NX,NY each {lo}..={hi}, found {},{}",
            a.grid.0, a.grid.1
        )));
    }
    let c = kalker_coefficients(a.a_mm / a.b_mm, a.poisson).map_err(CliError::input)?;
    let flex =
        Flexibilities::from_kalker(from_mm(a.a_mm), from_mm(a.b_mm), from_gpa(a.shear_gpa), &c)
            .map_err(CliError::input)?;
    let bound = match a.bound {
        BoundArg::Parabolic => TractionBound::Parabolic,
        BoundArg::Elliptic => TractionBound::Elliptic,
    };
    let opts = FastsimOptions::new(a.grid.0, a.grid.1, bound).map_err(CliError::input)?;
    let creep = Creepage::new(a.xi, a.eta, from_per_mm(a.phi_per_mm)).map_err(CliError::input)?;
    let load = from_kn(a.load_kn);
    let f = fastsim(
        from_mm(a.a_mm),
        from_mm(a.b_mm),
        load,
        a.mu,
        &flex,
        &creep,
        &opts,
    )
    .map_err(CliError::input)?;
    let r = FastsimReport {
        fx_n: round(f.fx, 4),
        fy_n: round(f.fy, 4),
        mz_nmm: round(to_nmm(f.mz), 4),
        adhesion_fraction: round(f.adhesion_fraction, 6),
        slip_fraction: round(f.slip_fraction, 6),
        mu_n: a.mu * load,
    };
    super::finite::check("contact fastsim", &r)?;
    if a.json {
        return to_json(&r);
    }
    let mut s = String::new();
    let _ = writeln!(s, "FASTSIM ({}x{} grid)", a.grid.0, a.grid.1);
    let _ = writeln!(s, "  Fx     {:12.2} N", r.fx_n);
    let _ = writeln!(s, "  Fy     {:12.2} N", r.fy_n);
    let _ = writeln!(s, "  Mz     {:12.2} N mm", r.mz_nmm);
    let _ = writeln!(
        s,
        "  |F|/muN {:11.4}",
        r.fx_n.hypot(r.fy_n) / r.mu_n.max(1e-300)
    );
    let _ = writeln!(
        s,
        "  adhesion {:9.1} % of the patch",
        100.0 * r.adhesion_fraction
    );
    Ok(s)
}
