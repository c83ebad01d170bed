//! Applying an optimisation's point to the session: the nose design variables (as design
//! fields, or through the problem's nose family when the session's nose is of another), the
//! FE track's per-sleeper pads and USPs of problem IV.

use super::{fields, App, Level, View};
use frogbench_models::units;
use frogbench_study::problems::elasticity::{apply_groups, ElasticityVariant};
use frogbench_study::problems::nose::{NoseDesign, NoseFamily};

/// Applies the selected iteration's (or weight pair's) best point, one undo step: problem IV's
/// pads and USPs to the FE sleepers (track view); nose variables to the design (design view),
/// as the design's own fields when every variable names one ([`fields::by_variable_name`]),
/// else through the nose family of the problem (a semi-ellipse optimum on a B-spline session
/// replaces the nose section). Otherwise says which variable does not fit.
pub(super) fn apply(app: &mut App) -> Vec<super::Effect> {
    let Some(h) = app.optim.history() else {
        app.say(Level::Error, "no readable history selected".into());
        return vec![];
    };
    let Some(rec) = app.optim.record() else {
        app.say(Level::Error, "the history has no iterations".into());
        return vec![];
    };
    if rec.best_x.len() != h.variables.len() {
        app.say(
            Level::Error,
            format!(
                "iteration {}: best x has {} values for {} variables",
                rec.iteration,
                rec.best_x.len(),
                h.variables.len()
            ),
        );
        return vec![];
    }
    let (it, x) = (rec.iteration, rec.best_x.clone());
    let problem = h.problem.trim_end_matches(" sweep").to_string();
    if let Some(variant) = problem
        .strip_prefix("elasticity-")
        .and_then(|v| v.parse::<ElasticityVariant>().ok())
    {
        return apply_pads(app, variant, &x, it);
    }
    let targets: Option<Vec<_>> = h
        .variables
        .iter()
        .zip(&x)
        .map(|(v, &x)| {
            fields::by_variable_name(&v.name)
                .filter(|f| (f.get)(&app.session).is_some())
                // Problems keep lengths in m (SI) and angles in rad; the fields show mm, deg.
                .map(|f| (f, x * edge_factor(&v.unit, f.key)))
        })
        .collect();
    let family = match problem.as_str() {
        "semi-ellipse" => Some(NoseFamily::SemiEllipse),
        "bspline" | "robust" => Some(NoseFamily::BSpline),
        _ => None,
    };
    let fx = match (targets, family) {
        (Some(targets), _) => super::update::edit(app, |s| {
            for (f, x) in &targets {
                (f.set)(s, *x);
            }
        }),
        (None, Some(family)) => {
            let design = NoseDesign::from_session(&app.session, family)
                .and_then(|n| n.design(&x))
                .map_err(|e| e.to_string());
            match design {
                Ok(d) => super::update::edit(app, |s| s.crossing = d),
                Err(why) => {
                    app.say(Level::Error, format!("cannot apply: {why}"));
                    return vec![];
                }
            }
        }
        (None, None) => {
            let v = h
                .variables
                .iter()
                .find(|v| fields::by_variable_name(&v.name).is_none())
                .map_or("?", |v| v.name.as_str());
            app.say(
                Level::Error,
                format!("variable '{v}' is not a field of this design and the problem is unknown"),
            );
            return vec![];
        }
    };
    app.view = View::Design;
    app.selected = 0;
    remember(app, &problem, it);
    app.say(
        Level::Info,
        format!("applied the best point of iteration {it} (u undoes; P: its problem)"),
    );
    fx
}

/// Keeps which history's point the session now holds, for the design view's caption and
/// the problem panel.
fn remember(app: &mut App, problem: &str, iteration: usize) {
    let source = app
        .optim
        .entries
        .get(app.optim.selected)
        .map_or_else(String::new, |e| e.source.clone());
    app.applied = Some(super::problem::Applied {
        source,
        iteration,
        problem: problem.to_string(),
        session: app.session.clone(),
    });
}

/// Problem IV's point `x` (MN/m, MN/m3 per group of `variant`) to the FE sleepers.
fn apply_pads(
    app: &mut App,
    variant: ElasticityVariant,
    x: &[f64],
    it: usize,
) -> Vec<super::Effect> {
    let groups = match &app.fe.panel {
        Ok(p) => variant.groups(p.sleepers.len()),
        Err(e) => Err(e.clone()),
    };
    let groups = match groups {
        Ok(g) if g.len() == x.len() => g,
        Ok(_) | Err(_) => {
            app.say(
                Level::Error,
                "the history's sleeper groups do not fit this session's FE case".into(),
            );
            return vec![];
        }
    };
    let fx = super::update::edit(app, |s| *s = apply_groups(&groups, s, x));
    app.view = View::Track;
    app.say(
        Level::Info,
        format!("applied the best pads/USPs of iteration {it} (u undoes)"),
    );
    fx
}

/// Factor from a variable's unit to the unit of the field `key` (`_mm`, `_deg` keys).
fn edge_factor(unit: &str, key: &str) -> f64 {
    let (k, edge) = units::edge_unit(unit);
    if key.ends_with(&format!("_{}", edge.to_lowercase())) {
        k
    } else if unit == "rad" && key.ends_with("_deg") {
        units::to_deg(1.0)
    } else {
        1.0
    }
}
