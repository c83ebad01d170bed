//! The sub-region (search box bounded by the move limits) and the move-limit rules of Paper B
//! 5.3: shrink when the approximations are poor (1) or the optimum is interior (2), keep the
//! size on a boundary (3), enlarge when moving steadily in the same direction (4), shrink on
//! oscillation (5).

use super::{DesignVariable, MamSettings};
use serde::{Deserialize, Serialize};

/// What happens to the size of the sub-region after an iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MoveDecision {
    /// Multiply the side by `shrink_factor`.
    Shrink,
    /// Keep the side.
    Keep,
    /// Multiply the side by `enlarge_factor` (up to `max_size`).
    Enlarge,
}

/// Which rule of Paper B 5.3 led to the decision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MoveReason {
    /// Rule 1: the approximations are not adequate at the sub-problem's optimum.
    PoorApproximation,
    /// Rule 2: the approximations are good and the optimum is interior (no move limit active).
    InteriorOptimum,
    /// Rule 3/4: good approximations, optimum on a move limit, no steady direction yet.
    OnBoundary,
    /// Rule 4: good approximations, on a move limit, moving in the same direction as before.
    SameDirection,
    /// Rule 5: good approximations, on a move limit, the moves oscillate.
    Oscillation,
    /// The sub-problem could not be set up or solved (treated like rule 1).
    SubProblemFailed,
}

/// Applies the rules: `good` approximations, `active` move limit, `cos` of the angle between
/// this move and the previous one (range-scaled), when both exist.
pub fn decide(
    good: bool,
    active: bool,
    cos: Option<f64>,
    s: &MamSettings,
) -> (MoveDecision, MoveReason) {
    if !good {
        return (MoveDecision::Shrink, MoveReason::PoorApproximation);
    }
    if !active {
        return (MoveDecision::Shrink, MoveReason::InteriorOptimum);
    }
    match cos {
        Some(c) if c < s.oscillation_cos => (MoveDecision::Shrink, MoveReason::Oscillation),
        Some(c) if c > s.same_direction_cos => (MoveDecision::Enlarge, MoveReason::SameDirection),
        _ => (MoveDecision::Keep, MoveReason::OnBoundary),
    }
}

/// The new side after a decision.
pub fn resize(size: f64, d: MoveDecision, s: &MamSettings) -> f64 {
    match d {
        MoveDecision::Shrink => size * s.shrink_factor,
        MoveDecision::Keep => size,
        MoveDecision::Enlarge => (size * s.enlarge_factor).min(s.max_size),
    }
}

/// The box `[lower, upper]` of side `size * range` around `centre`; where it would cross a
/// bound it is shifted back inside (keeping its side), so the centre may sit off-centre.
pub fn sub_region(vars: &[DesignVariable], centre: &[f64], size: f64) -> (Vec<f64>, Vec<f64>) {
    let mut lo = Vec::with_capacity(vars.len());
    let mut hi = Vec::with_capacity(vars.len());
    for (v, &c) in vars.iter().zip(centre) {
        let w = (size * v.range()).min(v.range());
        let (mut a, mut b) = (c - 0.5 * w, c + 0.5 * w);
        if a < v.lower {
            a = v.lower;
            b = v.lower + w;
        }
        if b > v.upper {
            b = v.upper;
            a = v.upper - w;
        }
        lo.push(a.max(v.lower));
        hi.push(b.min(v.upper));
    }
    (lo, hi)
}

/// Cosine of the angle between two range-scaled moves (`None` if either is zero).
pub fn cosine(a: &[f64], b: &[f64], vars: &[DesignVariable]) -> Option<f64> {
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for ((x, y), v) in a.iter().zip(b).zip(vars) {
        let (x, y) = (x / v.range(), y / v.range());
        ab += x * y;
        aa += x * x;
        bb += y * y;
    }
    (aa > 1e-24 && bb > 1e-24).then(|| ab / (aa * bb).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_and_region() {
        let s = MamSettings::default();
        assert_eq!(
            decide(false, true, Some(1.0), &s).1,
            MoveReason::PoorApproximation
        );
        assert_eq!(decide(true, false, None, &s).1, MoveReason::InteriorOptimum);
        assert_eq!(decide(true, true, Some(-0.9), &s).0, MoveDecision::Shrink);
        assert_eq!(decide(true, true, Some(0.9), &s).0, MoveDecision::Enlarge);
        assert_eq!(decide(true, true, Some(0.0), &s).0, MoveDecision::Keep);
        assert_eq!(resize(0.8, MoveDecision::Enlarge, &s), 1.0);
        let v = vec![DesignVariable::new("x", 0.0, 10.0, "mm")];
        let (lo, hi) = sub_region(&v, &[9.5], 0.2);
        assert!((lo[0] - 8.0).abs() < 1e-12 && (hi[0] - 10.0).abs() < 1e-12);
        assert!((cosine(&[1.0], &[-2.0], &v).unwrap() + 1.0).abs() < 1e-12);
    }
}
