//! `frogbench geometry [SESSION]`: bodies and derived quantities at one x, sweeps along the
//! crossing, geometric constraints.

use super::{load_session, points_mm, round, to_json, CliError, CmdResult};
use clap::{ArgGroup, Args};
use frogbench_models::geometry::{BodyKind, CrossingGeometry};
use frogbench_models::units::{from_mm, to_mm};
use frogbench_study::run::inputs::{geometric_constraints, measured_crossing, simulates_measured};
use frogbench_study::session::Session;
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Arguments of `geometry`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("mode").required(true).args(["at", "sweep", "check"])))]
pub struct GeometryArgs {
    /// Session file (default: the embedded default session).
    pub session: Option<PathBuf>,
    /// Distance from TP, mm: the rail bodies and derived quantities there.
    #[arg(long, value_name = "X_MM", allow_hyphen_values = true)]
    pub at: Option<f64>,
    /// Sweep along the crossing, mm: FROM:TO:STEP (e.g. -200:1200:25).
    #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true)]
    pub sweep: Option<String>,
    /// With --sweep: write the VDBWN along the sweep as a CSV `x_mm,vdbwn_mm` (where both
    /// nose and wing rail exist), the table an FE case's `[trajectory] kind = "vdbwn"` reads:
    /// the FE track driven by this crossing's (e.g. a measured crossing's) VDBWN.
    #[arg(long, value_name = "FILE", requires = "sweep")]
    pub vdbwn_csv: Option<PathBuf>,
    /// The geometric constraint values g <= 1 of the session's crossing: of its design, or of
    /// the measured crossing when the session has one.
    #[arg(long)]
    pub check: bool,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Derived quantities at one x (mm; `None` where undefined, e.g. no nose before TP).
#[derive(Debug, Serialize)]
pub struct Sample {
    /// Distance from TP, mm.
    pub x_mm: f64,
    /// Nose width at the gauge-point line, mm.
    pub nose_width_mm: Option<f64>,
    /// Nose top above the nominal rail top, mm.
    pub nose_top_mm: Option<f64>,
    /// Wing-rail top above the nominal rail top, mm.
    pub wing_top_mm: Option<f64>,
    /// Vertical distance between wing and nose tops, mm.
    pub vdbwn_mm: Option<f64>,
    /// Flangeway between nose and wing at the gauge-point line, mm.
    pub flangeway_mm: Option<f64>,
    /// Position of the through route's running edge (gauge change), mm.
    pub gauge_change_mm: Option<f64>,
    /// Smallest convex radius of curvature of the nose top in the contact band (the gauge
    /// side, down to 5 mm below the top), mm; `null` without a nose above the gauge line or
    /// where the band is flat.
    pub nose_min_radius_mm: Option<f64>,
    /// Where that radius is, y in mm (track coordinates).
    pub nose_min_radius_y_mm: Option<f64>,
}

/// A rail body in the `--at` report.
#[derive(Debug, Serialize)]
pub struct BodyReport {
    /// "closure_rail", "wing_rail", "nose_rail" or "plain_rail".
    pub name: BodyKind,
    /// Top of the body, mm.
    pub top_mm: f64,
    /// The cross-section in track coordinates, mm.
    pub points_mm: Vec<[f64; 2]>,
}

/// The `--at` report: a sample with its bodies.
#[derive(Debug, Serialize)]
pub struct AtReport {
    /// The crossing: parametric design or measured, with what was detected
    /// ([`crossing_lines`]).
    pub crossing: Vec<String>,
    /// The derived quantities.
    #[serde(flatten)]
    pub sample: Sample,
    /// The rail bodies under the crossing-side wheel.
    pub bodies: Vec<BodyReport>,
}

/// A constraint value in the `--check` report.
#[derive(Debug, Serialize)]
pub struct ConstraintReport {
    /// Constraint name.
    pub name: String,
    /// `g`, feasible when `<= 1`.
    pub value: f64,
    /// Whether `g <= 1`.
    pub feasible: bool,
}

/// The sharpest nose section where the nose can carry the wheel, in the `--check` report.
#[derive(Debug, Serialize)]
pub struct Smoothness {
    /// Smallest convex radius of curvature of the nose top in the contact band, mm (`null`
    /// when no section has one).
    pub min_radius_mm: Option<f64>,
    /// Where, mm from TP.
    pub x_mm: Option<f64>,
    /// The radius below which a section is reported as sharp, mm.
    pub threshold_mm: f64,
    /// Whether the sharpest section is below the threshold (a warning, not a constraint).
    pub sharp: bool,
}

impl Smoothness {
    fn text(&self) -> String {
        match (self.min_radius_mm, self.x_mm) {
            (Some(r), Some(x)) if self.sharp => format!(
                "warning: the nose section at {x:.0} mm bends with a radius of {r:.2} mm in the \
                 contact band, sharper than {:.0} mm: expect a concentrated contact pressure \
                 there (docs/geometry.md 4)",
                self.threshold_mm
            ),
            (Some(r), Some(x)) => format!(
                "Smoothness: the sharpest nose section where the wheel can land is at {x:.0} mm, \
                 radius {r:.2} mm (sharp below {:.0} mm)",
                self.threshold_mm
            ),
            _ => "Smoothness: no nose section where the wheel can land".into(),
        }
    }
}

fn smoothness(g: &dyn CrossingGeometry) -> Smoothness {
    let s = frogbench_models::geometry::sharpest_section(g);
    let threshold = frogbench_models::geometry::MIN_SECTION_RADIUS;
    Smoothness {
        min_radius_mm: s.map(|(_, s)| round(to_mm(s.radius), 4)),
        x_mm: s.map(|(x, _)| round(to_mm(x), 3)),
        threshold_mm: to_mm(threshold),
        sharp: s.is_some_and(|(_, s)| s.radius < threshold),
    }
}

/// Samples the derived quantities at `x` (m) of any geometry.
pub fn sample(g: &dyn CrossingGeometry, x: f64) -> Sample {
    let mm = |v: Option<f64>| v.map(|v| round(to_mm(v), 4));
    let sharp = g.nose_sharpness(x);
    Sample {
        x_mm: round(to_mm(x), 6),
        nose_width_mm: mm(g.nose_width(x)),
        nose_top_mm: mm(g.nose_top(x)),
        wing_top_mm: mm(g.wing_top(x)),
        vdbwn_mm: mm(g.vdbwn(x)),
        flangeway_mm: mm(g.flangeway(x)),
        gauge_change_mm: mm(g.gauge_change(x)),
        nose_min_radius_mm: mm(sharp.map(|s| s.radius).filter(|r| r.is_finite())),
        nose_min_radius_y_mm: mm(sharp.filter(|s| s.radius.is_finite()).map(|s| s.y)),
    }
}

/// Parses FROM:TO:STEP (mm) given to `flag` of `command` into the list of positions (m):
/// FROM and TO within the flag's range in the range table.
pub fn parse_sweep(command: &'static str, flag: &str, s: &str) -> Result<Vec<f64>, CliError> {
    use frogbench_study::ranges::{find, Scope};
    let range = find(Scope::Flag(command), flag)
        .ok_or_else(|| CliError::Internal(format!("{command} {flag}: no range")))?;
    let bad = || {
        CliError::Input(format!(
            "{flag}: expected FROM:TO:STEP in mm with STEP > 0, FROM <= TO each in {} and at \
             most 100000 samples, found '{s}'",
            range.expected()
        ))
    };
    let v: Vec<f64> = s
        .split(':')
        .map(|t| t.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    let [from, to, step] = v[..] else {
        return Err(bad());
    };
    let within = |v: f64| range.contains(v);
    if !(within(from) && within(to) && step.is_finite() && step > 0.0 && to >= from) {
        return Err(bad());
    }
    let n = frogbench_models::num::count(((to - from) / step + 1e-9).floor() + 1.0, 100_000)
        .ok_or_else(bad)?;
    Ok((0..n).map(|i| from_mm(from + i as f64 * step)).collect())
}

/// What crossing a session simulates ([`simulates_measured`]), one line per item: the
/// parametric design's name, or the measured crossing's slice sets with what was detected in each (unit, z axis, datum, slices,
/// split) and the repairs made while interpolating (`warning: ...`).
pub fn crossing_lines(s: &Session, base: &Path) -> Result<Vec<String>, CliError> {
    if !simulates_measured(s) {
        return Ok(vec![format!(
            "Crossing: parametric design '{}'",
            s.crossing.name
        )]);
    }
    let (m, sets) = measured_crossing(s, base).map_err(CliError::input)?;
    let mut out =
        vec!["Crossing: measured (the session's parametric design is not simulated)".into()];
    for r in &sets {
        out.push(format!(
            "  {} = {}: {} slices, {}; {}",
            r.key,
            r.path,
            r.slices,
            r.bodies(),
            r.read.summary()
        ));
        out.extend(r.warnings().iter().map(|w| format!("  warning: {w}")));
    }
    out.extend(m.warnings().iter().map(|w| format!("  warning: {w}")));
    Ok(out)
}

/// Runs `geometry`.
pub fn run(a: GeometryArgs) -> CmdResult {
    if a.vdbwn_csv.is_some() && a.sweep.is_none() {
        return Err(CliError::Input(
            "--vdbwn-csv: writes the VDBWN along a sweep; give --sweep FROM:TO:STEP".into(),
        ));
    }
    let (session, base) = load_session(a.session.as_deref())?;
    let crossing = crossing_lines(&session, &base)?;
    if a.check {
        let c: Vec<ConstraintReport> = geometric_constraints(&session, &base)
            .map_err(CliError::input)?
            .into_iter()
            .map(|c| ConstraintReport {
                name: c.name,
                value: round(c.value, 6),
                feasible: c.feasible,
            })
            .collect();
        let feasible = c.iter().all(|c| c.feasible);
        let geo = frogbench_study::run::inputs::crossing_geometry(&session, &base)
            .map_err(CliError::input)?;
        let smooth = smoothness(geo.as_ref());
        super::finite::check("geometry --check", &c)?;
        if a.json {
            return to_json(&serde_json::json!({
                "crossing": crossing,
                "feasible": feasible,
                "constraints": c,
                "smoothness": smooth,
            }));
        }
        let mut s = crossing.join("\n") + "\n";
        let _ = writeln!(s, "Geometric constraints (feasible when g <= 1):");
        for c in &c {
            let flag = if c.feasible { "ok" } else { "VIOLATED" };
            let _ = writeln!(s, "  {:<36} {:10.4}  {flag}", c.name, c.value);
        }
        let _ = writeln!(
            s,
            "{}",
            if feasible {
                "all satisfied"
            } else {
                "INFEASIBLE design"
            }
        );
        let _ = writeln!(s, "{}", smooth.text());
        return Ok(s);
    }
    let geo = frogbench_study::run::inputs::crossing_geometry(&session, &base)
        .map_err(CliError::input)?;
    if let Some(x_mm) = a.at {
        super::flags("geometry", &[("--at", x_mm)])?;
        let x = from_mm(x_mm);
        let bodies = geo
            .bodies_at(x)
            .into_iter()
            .map(|b| BodyReport {
                name: b.kind,
                top_mm: round(to_mm(b.profile.bbox().z_max), 4),
                points_mm: points_mm(&b.profile),
            })
            .collect();
        let r = AtReport {
            crossing,
            sample: sample(geo.as_ref(), x),
            bodies,
        };
        super::finite::check("geometry --at", &r)?;
        return if a.json { to_json(&r) } else { Ok(at_text(&r)) };
    }
    let xs = parse_sweep(
        "geometry",
        "--sweep",
        a.sweep.as_deref().unwrap_or_default(),
    )?;
    let samples: Vec<Sample> = xs.iter().map(|&x| sample(geo.as_ref(), x)).collect();
    super::finite::check("geometry --sweep", &samples)?;
    if let Some(path) = &a.vdbwn_csv {
        write_vdbwn(path, &session, &samples)?;
    }
    if a.json {
        return to_json(&serde_json::json!({ "crossing": crossing, "samples": samples }));
    }
    let mut s = crossing.join("\n") + "\n";
    let _ = writeln!(
        s,
        "{:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>9}   (mm)",
        "x", "nose w", "nose top", "wing top", "VDBWN", "flangeway", "radius"
    );
    let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    for p in &samples {
        let _ = writeln!(
            s,
            "{:>9.1} {:>9} {:>9} {:>9} {:>9} {:>10} {:>9}",
            p.x_mm,
            f(p.nose_width_mm),
            f(p.nose_top_mm),
            f(p.wing_top_mm),
            f(p.vdbwn_mm),
            f(p.flangeway_mm),
            f(p.nose_min_radius_mm)
        );
    }
    Ok(s)
}

fn at_text(r: &AtReport) -> String {
    let mut s = String::new();
    for l in &r.crossing {
        let _ = writeln!(s, "{l}");
    }
    let p = &r.sample;
    let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3} mm"));
    let _ = writeln!(s, "x = {:.1} mm from TP", p.x_mm);
    let _ = writeln!(s, "  nose width     {}", f(p.nose_width_mm));
    let _ = writeln!(s, "  nose top       {}", f(p.nose_top_mm));
    let _ = writeln!(s, "  wing top       {}", f(p.wing_top_mm));
    let _ = writeln!(s, "  VDBWN          {}", f(p.vdbwn_mm));
    let _ = writeln!(s, "  flangeway      {}", f(p.flangeway_mm));
    let _ = writeln!(s, "  gauge change   {}", f(p.gauge_change_mm));
    let _ = writeln!(
        s,
        "  nose radius    {}{}",
        f(p.nose_min_radius_mm),
        p.nose_min_radius_y_mm.map_or(String::new(), |y| format!(
            " (smallest in the contact band, at y = {y:.2} mm)"
        ))
    );
    let _ = writeln!(s, "  bodies:");
    for b in &r.bodies {
        let (lo, hi) = b
            .points_mm
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), q| {
                (l.min(q[0]), h.max(q[0]))
            });
        let name = b.name.key().to_string();
        let _ = writeln!(
            s,
            "    {name:<13} y {lo:8.2} .. {hi:8.2} mm, top {:7.3} mm, {} points",
            b.top_mm,
            b.points_mm.len()
        );
    }
    let _ = writeln!(s, "  (--json for the points)");
    s
}

/// Writes the VDBWN of `samples` as the FE case's `x_mm,vdbwn_mm` table, with a header naming
/// where it comes from; refused when no sample has both rails.
fn write_vdbwn(
    path: &std::path::Path,
    session: &frogbench_study::session::Session,
    samples: &[Sample],
) -> Result<(), CliError> {
    let rows: Vec<(f64, f64)> = samples
        .iter()
        .filter_map(|p| Some((p.x_mm, p.vdbwn_mm?)))
        .collect();
    if rows.len() < 2 {
        return Err(CliError::Input(format!(
            "--vdbwn-csv {}: the sweep has {} positions with both nose and wing rail; an FE \
             trajectory needs at least 2",
            path.display(),
            rows.len()
        )));
    }
    let source = if !simulates_measured(session) {
        format!("the parametric design {}", session.crossing.name)
    } else {
        let paths: Vec<&str> = session
            .profiles
            .measured_crossing
            .iter()
            .filter_map(|r| r.path.as_deref())
            .collect();
        format!("the measured crossing {}", paths.join(", "))
    };
    let mut text = format!(
        "# Vertical distance between the top of the wing rail and the top of the nose (VDBWN), \
         mm, from TP,\n# of {source}, written by `frogbench geometry --sweep --vdbwn-csv` \
         (session {}).\n# For an FE case: [trajectory] kind = \"vdbwn\", file = this file \
         (docs/track_fe.md).\nx_mm,vdbwn_mm\n",
        session.name
    );
    for (x, v) in rows {
        let _ = writeln!(text, "{x:.3},{v:.4}");
    }
    frogbench_study::fsutil::atomic_write(path, text.as_bytes())
        .map_err(|e| CliError::Input(format!("{}: {e}", path.display())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweep_parsing() {
        let v = parse_sweep("geometry", "--sweep", "-100:100:50").unwrap();
        assert_eq!(v.len(), 5);
        assert!((v[0] + 0.1).abs() < 1e-12 && (v[4] - 0.1).abs() < 1e-12);
        for bad in [
            "1:2",
            "0:10:0",
            "10:0:1",
            "a:b:c",
            "0:1e9:0.001",
            "1e300:1e300:1",
        ] {
            assert!(parse_sweep("geometry", "--sweep", bad).is_err(), "{bad}");
        }
    }
}
