//! What a problem computes, written out for the engineer who reviews its history: the thesis
//! problem it is, its objective with the weights it ran with, the passages or model behind
//! the values, and what each constraint measures (every constraint is met at `g <= 1`).
//!
//! The workbench's design view scores the session's own run (one passage of the session's
//! wheel on its alignment, the session's weights); problems II and III score two wheels on
//! three alignments with Paper E's weights. [`of_problem`] and [`of_session_run`] say which,
//! so that a value is never read against the wrong definition.

use super::bspline::{ALIGNMENTS, DEFAULT_WEIGHTS, WHEEL_WEIGHTS};
use super::robust::TOLERANCE_MM;

/// A problem's definition as text (one line each, for a screen or a report).
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemDefinition {
    /// Which problem, with its source: "problem II: B-spline nose [h, t, lambda] (Paper E 5)".
    pub title: String,
    /// The objective with its weights (normalised by the reference design: 1 is the
    /// reference).
    pub objective: String,
    /// The model and passages behind the values.
    pub passages: String,
    /// The constraints by name, each with what it measures.
    pub constraints: Vec<(String, String)>,
}

/// What each named constraint `g <= 1` measures: the thesis problems' constraints and the
/// moving-track model's own (Paper C 5.3-5.4, Paper E 5.1.3, Paper B Table B-5).
const MEANINGS: [(&str, &str); 20] = [
    (
        "g_geo",
        "the design's geometric checks (monotone heights, convex sections, flangeway >= 34 mm)",
    ),
    (
        "g_iml",
        "impact location 250-650 mm from the theoretical point (worst wheel and alignment)",
    ),
    (
        "g_drm",
        "no danger-zone contact and no derailment (worst wheel and alignment)",
    ),
    (
        "rsd",
        "relative standard deviation of the objective over the variances / 0.05",
    ),
    (
        "g_missing",
        "deepest missing material against the grinding tolerance",
    ),
    ("Ur", "rail deflection / its limit"),
    ("Usl", "sleeper displacement / its limit"),
    ("Dp", "rail-pad compression / its limit"),
    ("Mr", "rail bending moment / its limit"),
    ("Shr", "rail shear force / its limit"),
    (
        "a1 <= a2",
        "first semi-ellipse no longer than the second (a1 / a2)",
    ),
    (
        "b1 <= b2",
        "first semi-ellipse no higher than the second (b1 / b2)",
    ),
    (
        "normal force <= reference",
        "KS of the normal contact force / the reference design's",
    ),
    (
        "no danger-zone contact",
        "contact towards the flange back / the 45 mm danger zone",
    ),
    (
        "impact in the allowed zone",
        "impact location against the session's impact zone",
    ),
    (
        "nose width >= 15 mm at impact",
        "15 mm / the nose width where the wheel lands",
    ),
    ("no derailment", "0, or 2 after a derailment"),
    (
        "flangeway >= 34 mm",
        "34 mm / the design's narrowest flangeway",
    ),
    (
        "height profile monotone",
        "1 + the largest drop of the nose height along x / 1 mm",
    ),
    (
        "convex sections",
        "the largest dent below a section's convex hull / 0.01 mm",
    ),
];

/// What constraint `name` measures, when it is one of the known ones: a problem's or a
/// model's constraint, a convex-section check, a design variable's side limit (`h <= 14`), or
/// a geometry that cannot be built.
pub fn constraint_meaning(name: &str) -> Option<&'static str> {
    let side_limit = |op: &str| {
        name.split_once(op)
            .is_some_and(|(_, bound)| bound.trim().parse::<f64>().is_ok())
    };
    if let Some((_, m)) = MEANINGS.iter().find(|(n, _)| *n == name) {
        Some(m)
    } else if name.starts_with("convex section") {
        constraint_meaning("convex sections")
    } else if side_limit(" <= ") || side_limit(" >= ") {
        Some("side limit: 1 + how far the variable is beyond its bound / its range")
    } else if name.starts_with("geometry (") {
        Some("the design's geometry cannot be built (the reason in the name)")
    } else {
        None
    }
}

/// One line per abbreviated constraint among `names` (`g_iml: impact location ... (met when
/// <= 1)`), in the order of the known meanings; the spelled-out names need no legend.
pub fn constraint_legend(names: &[&str]) -> Vec<String> {
    MEANINGS
        .iter()
        .take(10)
        .filter(|(n, _)| names.contains(n))
        .map(|(n, what)| format!("{n}: {what} (met when <= 1)"))
        .collect()
}

fn with_meanings(names: &[String]) -> Vec<(String, String)> {
    names
        .iter()
        .map(|n| {
            let what = constraint_meaning(n).unwrap_or("see docs/optim.md");
            (n.clone(), what.to_string())
        })
        .collect()
}

/// The weighted objective `w1 S/S* + w2 W/W*` with weights `w` as text (`0.50 S/S* + 0.50
/// W/W*`).
pub fn weighted(w: [f64; 2]) -> String {
    format!("{:.2} S/S* + {:.2} W/W*", w[0], w[1])
}

/// `weights` as text, or what a history without them ran with.
fn weights_or(weights: Option<[f64; 2]>, unknown: &str) -> String {
    weights.map_or_else(|| unknown.to_string(), weighted)
}

/// The definition of the problem named `name` (a history's `problem`: `semi-ellipse`,
/// `bspline`, `robust`, `elasticity-<variant>`, `grind-fit-<goal>`, each possibly followed by
/// ` sweep`), with the weights it ran with (`None`: not recorded) and its constraint names.
pub fn of_problem(
    name: &str,
    weights: Option<[f64; 2]>,
    constraint_names: &[String],
) -> ProblemDefinition {
    let (base, sweep) = match name.strip_suffix(" sweep") {
        Some(b) => (b, true),
        None => (name, false),
    };
    let alignments = ALIGNMENTS.join(", ");
    let wheels = format!(
        "S1002 ({:.2}) and HIT ({:.2})",
        WHEEL_WEIGHTS[0], WHEEL_WEIGHTS[1]
    );
    let (title, objective, passages) = match base {
        "semi-ellipse" => (
            "problem I: semi-ellipse nose [a1, b1, a2, b2] (Paper C 5)".to_string(),
            weights_or(
                weights,
                "w1 S/S* + w2 W/W* (weights not recorded: the session's when it ran)",
            ),
            "one moving-track passage of the session's wheel on its alignment; S: KS of the \
             contact pressure, W: KS of the wear number, *: the reference design's"
                .to_string(),
        ),
        "bspline" | "robust" => {
            let w = weights_or(
                weights,
                &format!(
                    "{} (weights not recorded: the default)",
                    weighted(DEFAULT_WEIGHTS)
                ),
            );
            let objective = format!("sum over {wheels} of {w}, ideal alignment");
            let passages = format!(
                "2 wheels x 3 alignments ({alignments}) per design; constraints the worst of \
                 the six passages"
            );
            if base == "bspline" {
                (
                    "problem II: B-spline nose [h, t, lambda] (Paper E 5)".to_string(),
                    objective,
                    passages,
                )
            } else {
                (
                    "problem III: robust B-spline nose [h, t, lambda] (Paper E 6)".to_string(),
                    format!("mean over the design variances of problem II's objective ({objective}) / the reference's"),
                    format!(
                        "9 variances (h, t at -{TOLERANCE_MM}, 0, +{TOLERANCE_MM} mm), each as \
                         problem II: {passages}"
                    ),
                )
            }
        }
        b if b.starts_with("elasticity") => (
            format!(
                "problem IV: track elasticity, variables {} (Paper B 5)",
                b.strip_prefix("elasticity-").unwrap_or("pads")
            ),
            "0.80 P1/P1* + 0.15 Fbl/Fbl* + 0.05 Fsl/Fsl* (Paper B eq. 5; the FE case's \
             [objective] weights)"
                .to_string(),
            "one FE track passage of the case's wheel (2-D FE track model)".to_string(),
        ),
        b if b.starts_with("grind-fit") => (
            format!(
                "grinding fit ({}) of the nose design to the measured crossing",
                b.strip_prefix("grind-fit-").unwrap_or("removal")
            ),
            "removed (or missing) nose volume / the start design's removed + missing, + 0.01"
                .to_string(),
            "no passage: the geometry against the measured slices".to_string(),
        ),
        other => (
            format!("problem `{other}` (not one of frogbench's)"),
            weights_or(weights, "not known"),
            "not known".to_string(),
        ),
    };
    let objective = if sweep {
        format!("weight sweep of {objective}: one optimum per weight pair")
    } else {
        objective
    };
    ProblemDefinition {
        title,
        objective,
        passages,
        constraints: with_meanings(constraint_names),
    }
}

/// The definition of the session's own run, the one the design view shows: `model` (its
/// description), the session's `weights` (`None`: the model computes no weighted objective),
/// `wheel` on `alignment`, and the constraints shown.
pub fn of_session_run(
    model: &str,
    weights: Option<[f64; 2]>,
    wheel: &str,
    alignment: &str,
    constraint_names: &[String],
) -> ProblemDefinition {
    ProblemDefinition {
        title: "the session's run (not a thesis problem)".to_string(),
        objective: weights.map_or_else(
            || "none: this model gives indices, no weighted objective".to_string(),
            |w| format!("{} (run.objective_weights)", weighted(w)),
        ),
        passages: format!(
            "one {model} run of wheel {wheel} on alignment {alignment}; S: KS of the contact \
             pressure, W: KS of the wear number, *: the reference design's by the same model"
        ),
        constraints: with_meanings(constraint_names),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn problem_ii_names_paper_e_wheels_alignments_and_its_weights() {
        let d = of_problem(
            "bspline",
            Some([1.0, 0.0]),
            &names(&super::super::bspline::CONSTRAINTS),
        );
        assert!(d.title.starts_with("problem II"), "{}", d.title);
        assert!(
            d.objective.contains("1.00 S/S* + 0.00 W/W*"),
            "{}",
            d.objective
        );
        assert!(
            d.objective.contains("S1002 (0.25) and HIT (0.75)"),
            "{}",
            d.objective
        );
        assert!(d.passages.contains("ideal, irr_1, irr_2"), "{}", d.passages);
        assert_eq!(d.constraints.len(), 3);
        assert!(
            d.constraints[1].1.contains("250-650 mm"),
            "{:?}",
            d.constraints
        );
    }

    #[test]
    fn recorded_weights_win_and_missing_ones_are_said_to_be_missing() {
        let d = of_problem("semi-ellipse", Some([0.3, 0.7]), &[]);
        assert!(
            d.objective.contains("0.30 S/S* + 0.70 W/W*"),
            "{}",
            d.objective
        );
        let d = of_problem("semi-ellipse", None, &[]);
        assert!(d.objective.contains("not recorded"), "{}", d.objective);
        let d = of_problem("robust", None, &[]);
        assert!(d.title.starts_with("problem III"), "{}", d.title);
        assert!(
            d.objective.contains("1.00 S/S* + 0.00 W/W*"),
            "{}",
            d.objective
        );
    }

    #[test]
    fn sweeps_elasticity_and_unknown_problems_are_named() {
        assert!(of_problem("semi-ellipse sweep", Some([0.5, 0.5]), &[])
            .objective
            .starts_with("weight sweep"));
        let d = of_problem("elasticity-zones", None, &names(&["Ur", "Dp"]));
        assert!(d.title.contains("zones"), "{}", d.title);
        assert!(d.objective.contains("0.80 P1/P1*"), "{}", d.objective);
        assert_eq!(d.constraints[1].1, "rail-pad compression / its limit");
        let d = of_problem("mystery", None, &names(&["g_x"]));
        assert!(d.title.contains("not one of frogbench's"), "{}", d.title);
        assert_eq!(d.constraints[0].1, "see docs/optim.md");
    }

    #[test]
    fn side_limits_section_checks_and_broken_geometry_are_explained() {
        assert!(constraint_meaning("h_mm <= 14")
            .unwrap()
            .starts_with("side limit"));
        assert!(constraint_meaning("a1_mm >= 5.5")
            .unwrap()
            .starts_with("side limit"));
        assert_eq!(
            constraint_meaning("convex section II"),
            constraint_meaning("convex sections")
        );
        assert!(constraint_meaning("geometry (no nose rail)").is_some());
        assert_eq!(constraint_meaning("a1 <= a2 soon"), None);
    }

    #[test]
    fn every_problem_constraint_has_a_meaning() {
        use super::super::{bspline, elasticity, semi_ellipse};
        let all = bspline::CONSTRAINTS
            .iter()
            .chain(&semi_ellipse::CONSTRAINTS)
            .chain(&elasticity::CONSTRAINT_NAMES)
            .chain(&["rsd", "g_missing"]);
        for n in all {
            assert!(constraint_meaning(n).is_some(), "{n} has no meaning");
        }
    }

    #[test]
    fn default_weights_are_the_sessions_for_i_and_paper_es_for_ii_and_iii() {
        use super::super::ProblemKind as K;
        let mut s = crate::session::Session::default_session();
        s.run.objective_weights = [0.3, 0.7];
        assert_eq!(K::SemiEllipse.default_weights(&s), Some([0.3, 0.7]));
        assert_eq!(K::Bspline.default_weights(&s), Some(DEFAULT_WEIGHTS));
        assert_eq!(K::Robust.default_weights(&s), Some([1.0, 0.0]));
        assert_eq!(K::Elasticity.default_weights(&s), None);
        assert_eq!(K::GrindFit.default_weights(&s), None);
    }

    #[test]
    fn the_legend_explains_only_the_abbreviations() {
        let l = constraint_legend(&["a1 <= a2", "g_geo", "g_iml", "g_drm"]);
        assert_eq!(l.len(), 3, "{l:?}");
        assert!(
            l[1].starts_with("g_iml: impact location 250-650 mm"),
            "{l:?}"
        );
    }

    #[test]
    fn the_session_run_names_its_weights_wheel_and_alignment() {
        let d = of_session_run("moving-track", Some([0.5, 0.5]), "S1002", "irr_1", &[]);
        assert!(
            d.objective.starts_with("0.50 S/S* + 0.50 W/W*"),
            "{}",
            d.objective
        );
        assert!(d.passages.contains("S1002") && d.passages.contains("irr_1"));
        assert!(d.title.contains("not a thesis problem"));
        let d = of_session_run("quasi-static", None, "S1002", "ideal", &[]);
        assert!(d.objective.starts_with("none"), "{}", d.objective);
    }
}
