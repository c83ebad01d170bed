//! The axes of a campaign file that name things (designs, wheels, alignments, vehicles), each
//! read and checked up front; an absent axis is the base session's value.

use super::file::{
    design_session, nose_design, nose_family, point_of, read_text, Ctx, Design, DesignKind, Mode,
    RawDesign, VehicleAxis,
};
use super::CampaignError;
use crate::problems::passage::WheelCase;
use crate::problems::ProblemKind;
use crate::profile::ProfileKind;
use crate::profile_io::{parse_profile, ReadOptions};
use crate::run::inputs;
use crate::session::Session;
use crate::vehicle::VehicleKind;
use std::path::Path;

/// The designs: the reference first, then the axis' entries.
pub(super) fn designs(
    ctx: &mut Ctx,
    raw: Option<Vec<RawDesign>>,
    s: &Session,
    mode: &Mode,
) -> Result<Vec<Design>, CampaignError> {
    if raw.as_ref().is_some_and(|r| r.is_empty()) {
        return Err(ctx.bad("axes.designs", "expected a non-empty list"));
    }
    let raw = raw.unwrap_or_default();
    let mut out = Vec::with_capacity(raw.len() + 1);
    match mode {
        Mode::Passage { .. } => {
            let family = crate::problems::nose::NoseFamily::of(&s.crossing.nose);
            let nose = nose_design(ctx, s, family, "base_session")?;
            out.push(Design {
                label: "reference".into(),
                values: None,
                kind: DesignKind::Crossing(Box::new(nose.reference.clone())),
            });
        }
        Mode::Problem { .. } => out.push(Design {
            label: "reference".into(),
            values: None,
            kind: DesignKind::Point(None),
        }),
    }
    for (i, d) in raw.into_iter().enumerate() {
        let key = format!("axes.designs[{i}]");
        out.push(design(ctx, &key, d, s, mode)?);
    }
    Ok(out)
}

fn design(
    ctx: &mut Ctx,
    key: &str,
    d: RawDesign,
    s: &Session,
    mode: &Mode,
) -> Result<Design, CampaignError> {
    let given: Option<ProblemKind> = match &d.problem {
        None => None,
        Some(p) => Some(
            p.parse()
                .map_err(|e| ctx.bad(&format!("{key}.problem"), e))?,
        ),
    };
    let problem_kind = match mode {
        Mode::Problem { kind, .. } => {
            if let Some(g) = given.filter(|g| g != kind) {
                return Err(ctx.bad(
                    &format!("{key}.problem"),
                    format!("the campaign's [problem] is {kind}, not {g}"),
                ));
            }
            Some(*kind)
        }
        Mode::Passage { .. } => given,
    };
    let given_count = [d.session.is_some(), d.values.is_some(), d.x.is_some()]
        .iter()
        .filter(|g| **g)
        .count();
    if given_count != 1 {
        return Err(ctx.bad(
            key,
            "expected one of { session = \"file.toml\" }, { problem = \"...\", values = [...] } \
             or, in a [problem] campaign, { x = [...] } (SI values)",
        ));
    }
    if let Some(x) = d.x {
        return exact_design(ctx, key, x, d.label, s, mode);
    }
    if let Some(rel) = &d.session {
        if given.is_some() {
            return Err(ctx.bad(
                &format!("{key}.problem"),
                "a session design takes no problem",
            ));
        }
        let k = format!("{key}.session");
        let ds = design_session(ctx, &k, rel)?;
        if inputs::simulates_measured(&ds) {
            return Err(ctx.bad(&k, "a measured crossing is not a design of a campaign"));
        }
        let label = d.label.unwrap_or_else(|| rel.clone());
        return match problem_kind {
            None => Ok(Design {
                label,
                values: None,
                kind: DesignKind::Crossing(Box::new(ds.crossing)),
            }),
            Some(kind) => {
                let family = nose_family(kind).ok_or_else(|| {
                    ctx.bad(
                        &k,
                        "problem elasticity takes designs as values, not sessions",
                    )
                })?;
                let nose = nose_design(ctx, s, family, "base_session")?;
                let x = nose.exact_session_point(&ds).ok_or_else(|| {
                    ctx.bad(
                        &k,
                        format!("the session's crossing is not a {} nose", family.name()),
                    )
                })?;
                Ok(Design {
                    label,
                    values: Some(edge_values(&nose.variables(), &x)),
                    kind: DesignKind::Exact(x),
                })
            }
        };
    }
    let values = d.values.unwrap_or_default();
    let k = format!("{key}.values");
    let kind = problem_kind.ok_or_else(|| {
        ctx.bad(
            &format!("{key}.problem"),
            "values need a problem (semi-ellipse, bspline)",
        )
    })?;
    let label = d.label.unwrap_or_else(|| {
        let v: Vec<String> = values.iter().map(|x| crate::check::show(*x)).collect();
        format!("{kind}[{}]", v.join(", "))
    });
    let family = nose_family(kind);
    if let Some(family) = family {
        let nose = nose_design(ctx, s, family, "base_session")?;
        let x = point_of(&nose.variables(), &values).map_err(|e| ctx.bad(&k, e))?;
        if matches!(mode, Mode::Passage { .. }) {
            let crossing = nose.design(&x).map_err(|e| ctx.bad(&k, e))?;
            return Ok(Design {
                label,
                values: Some(values),
                kind: DesignKind::Crossing(Box::new(crossing)),
            });
        }
    } else if matches!(mode, Mode::Passage { .. }) {
        return Err(ctx.bad(
            &format!("{key}.problem"),
            "a passage campaign takes nose designs (semi-ellipse, bspline); elasticity needs [problem]",
        ));
    }
    Ok(Design {
        label,
        values: Some(values.clone()),
        kind: DesignKind::Point(Some(values)),
    })
}

/// `x` (SI) in edge units (mm for lengths), for labels and result rows.
fn edge_values(vars: &[crate::optim::DesignVariable], x: &[f64]) -> Vec<f64> {
    vars.iter()
        .zip(x)
        .map(|(v, xi)| xi * super::file::edge_factor(v))
        .collect()
}

/// A design given as the problem's SI values `x` (problem mode only), checked against the
/// problem's variables where the file alone can tell (the nose problems).
fn exact_design(
    ctx: &mut Ctx,
    key: &str,
    x: Vec<f64>,
    label: Option<String>,
    s: &Session,
    mode: &Mode,
) -> Result<Design, CampaignError> {
    let k = format!("{key}.x");
    let Mode::Problem { kind, .. } = mode else {
        return Err(ctx.bad(&k, "SI values x = [...] need a [problem] campaign"));
    };
    let values = match nose_family(*kind) {
        Some(family) => {
            let vars = nose_design(ctx, s, family, "base_session")?.variables();
            crate::optim::validate_point(&vars, &x).map_err(|e| ctx.bad(&k, e.to_string()))?;
            edge_values(&vars, &x)
        }
        None => x.clone(),
    };
    let label = label.unwrap_or_else(|| {
        let v: Vec<String> = values.iter().map(|x| crate::check::show(*x)).collect();
        format!("{kind}[{}]", v.join(", "))
    });
    Ok(Design {
        label,
        values: Some(values),
        kind: DesignKind::Exact(x),
    })
}

/// The wheels: library names ("S1002", "HIT"), files, or `{ folder = "dir" }`.
pub(super) fn wheels(
    ctx: &mut Ctx,
    raw: Option<Vec<toml::Value>>,
    s: &Session,
    session_dir: &Path,
) -> Result<Vec<WheelCase>, CampaignError> {
    let Some(raw) = raw else {
        let w = &s.profiles.wheel;
        let label = w
            .path
            .clone()
            .or_else(|| w.library.clone())
            .unwrap_or_else(|| "S1002".into());
        if let Some(p) = &w.path {
            if let Ok(bytes) = crate::fsutil::read::read_bytes(
                &crate::fsutil::resolve(session_dir, p),
                crate::fsutil::read::CAMPAIGN_INPUT,
            ) {
                ctx.hash(p, &bytes);
            }
        }
        let wc = WheelCase::of_session(s, session_dir, &label)
            .map_err(|e| ctx.bad("base_session", e))?;
        return Ok(vec![wc]);
    };
    if raw.is_empty() {
        return Err(ctx.bad("axes.wheels", "expected a non-empty list"));
    }
    let mut out = Vec::new();
    for (i, v) in raw.iter().enumerate() {
        let key = format!("axes.wheels[{i}]");
        match v {
            toml::Value::String(name) => out.push(wheel(ctx, &key, name)?),
            toml::Value::Table(t) if t.len() == 1 && t.contains_key("folder") => {
                let k = format!("{key}.folder");
                let Some(dir) = t.get("folder").and_then(|f| f.as_str()) else {
                    return Err(ctx.bad(&k, "expected a folder name"));
                };
                out.extend(folder(ctx, &k, dir)?);
            }
            _ => {
                return Err(ctx.bad(
                    &key,
                    "expected a library name (\"S1002\", \"HIT\"), a profile file or { folder = \"dir\" }",
                ))
            }
        }
    }
    Ok(out)
}

fn parse_wheel(text: &str, path: &Path) -> Result<crate::profile::Profile, String> {
    let opts = ReadOptions {
        kind: Some(ProfileKind::Wheel),
        ..ReadOptions::default()
    };
    parse_profile(text, path, None, &opts).map_err(|e| e.to_string())
}

fn wheel(ctx: &mut Ctx, key: &str, name: &str) -> Result<WheelCase, CampaignError> {
    let lib = if name.eq_ignore_ascii_case("s1002") {
        Some(WheelCase::s1002())
    } else if name.eq_ignore_ascii_case("hit") {
        Some(WheelCase::hit())
    } else {
        None
    };
    if let Some(w) = lib {
        return w.map_err(|e| ctx.bad(key, e));
    }
    let (path, text) = read_text(ctx, key, name)?;
    let profile = parse_wheel(&text, &path).map_err(|e| ctx.bad(key, e))?;
    Ok(WheelCase {
        label: name.to_string(),
        profile,
    })
}

/// Every file of `dir` (sorted by name; hidden files and sub-folders skipped), all read before
/// any error: the unreadable ones are listed together.
fn folder(ctx: &mut Ctx, key: &str, dir: &str) -> Result<Vec<WheelCase>, CampaignError> {
    let full = crate::fsutil::resolve(ctx.dir(), dir);
    let entries =
        std::fs::read_dir(&full).map_err(|e| ctx.bad(key, format!("{}: {e}", full.display())))?;
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .filter(|e| e.file_type().is_ok_and(|t| !t.is_dir()))
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    if names.is_empty() {
        return Err(ctx.bad(key, format!("{}: no profile files", full.display())));
    }
    let mut out = Vec::new();
    let mut bad = Vec::new();
    for n in names {
        let rel = format!("{}/{n}", dir.trim_end_matches('/'));
        let path = full.join(&n);
        let parsed = crate::fsutil::read::read_bytes(&path, crate::fsutil::read::CAMPAIGN_INPUT)
            .map_err(|e| e.to_string())
            .and_then(|b| String::from_utf8(b).map_err(|_| "not UTF-8 text".to_string()))
            .and_then(|t| {
                ctx.hash(&rel, t.as_bytes());
                parse_wheel(&t, &path)
            });
        match parsed {
            Ok(profile) => out.push(WheelCase {
                label: rel,
                profile,
            }),
            Err(e) => bad.push(format!("{n} ({})", e.lines().next().unwrap_or(""))),
        }
    }
    if !bad.is_empty() {
        return Err(ctx.bad(
            key,
            format!(
                "{} unreadable profile file(s) in {}: {}",
                bad.len(),
                full.display(),
                bad.join("; ")
            ),
        ));
    }
    Ok(out)
}

/// The alignments, each one the session accepts (files relative to the base session's folder).
pub(super) fn alignments(
    ctx: &Ctx,
    raw: Option<Vec<String>>,
    s: &Session,
    session_dir: &Path,
) -> Result<Vec<String>, CampaignError> {
    let Some(raw) = raw else {
        return Ok(vec![s.run.alignment.clone()]);
    };
    if raw.is_empty() {
        return Err(ctx.bad("axes.alignments", "expected a non-empty list"));
    }
    for (i, a) in raw.iter().enumerate() {
        crate::data::alignment::alignment(a, &s.run.irregularities, session_dir)
            .map_err(|e| ctx.bad(&format!("axes.alignments[{i}]"), e))?;
    }
    Ok(raw)
}

/// The vehicles: `vehicle.model` names and/or vehicle data files.
pub(super) fn vehicles(
    ctx: &mut Ctx,
    raw: Option<Vec<String>>,
    s: &Session,
    session_dir: &Path,
) -> Result<Vec<VehicleAxis>, CampaignError> {
    let base_data = inputs::vehicle_data(s, session_dir).map_err(|e| ctx.bad("base_session", e))?;
    let Some(raw) = raw else {
        return Ok(vec![VehicleAxis {
            label: s.vehicle.model.name().to_string(),
            model: s.vehicle.model,
            data: base_data,
        }]);
    };
    if raw.is_empty() {
        return Err(ctx.bad("axes.vehicles", "expected a non-empty list"));
    }
    let mut out = Vec::new();
    for (i, v) in raw.iter().enumerate() {
        let key = format!("axes.vehicles[{i}]");
        if let Ok(model) = v.parse::<VehicleKind>() {
            out.push(VehicleAxis {
                label: v.clone(),
                model,
                data: base_data.clone(),
            });
            continue;
        }
        let data = match crate::data::vehicle::builtin(v) {
            Some(d) => d,
            None => {
                let (path, _) = read_text(ctx, &key, v).map_err(|_| {
                    ctx.bad(
                        &key,
                        format!("{v:?}: expected \"wheelset\", \"bogie\", \"vehicle\" or a vehicle data file"),
                    )
                })?;
                crate::data::vehicle::load(&path.display().to_string(), ctx.dir())
                    .map_err(|e| ctx.bad(&key, e))?
            }
        };
        out.push(VehicleAxis {
            label: v.clone(),
            model: s.vehicle.model,
            data,
        });
    }
    Ok(out)
}
