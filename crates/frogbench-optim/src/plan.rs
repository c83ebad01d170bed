//! The plan of experiments of an iteration and the weights of the fits.
//!
//! Plan (`star`): the centre of the sub-region (when not yet evaluated) plus one-at-a-time
//! points `c + d_i h_i e_i` (h the half-width, `d_i = +-1` the sign of the last move in that
//! variable, + at first, flipped when the point would leave the sub-region). Points evaluated
//! earlier that lie inside the sub-region are reused: their range-scaled displacements from the
//! centre are orthogonalised (Gram-Schmidt) and a direction `e_i` is sampled only if it is not
//! already spanned by at least `plan_min_spread` half-widths. So an iteration costs at most N
//! plan points plus the candidate, often fewer. `star_both` samples `c +- h_i e_i` for every i.

use super::{better, Evaluation, MamSettings, PlanKind};

/// Range-scaled displacement of `x` from `c` in half-widths `h`.
fn scaled(x: &[f64], c: &[f64], h: &[f64]) -> Vec<f64> {
    x.iter()
        .zip(c)
        .zip(h)
        .map(|((x, c), h)| (x - c) / h)
        .collect()
}

/// Residual of `v` after removing its components along the orthonormal `basis`.
fn residual(v: &[f64], basis: &[Vec<f64>]) -> Vec<f64> {
    let mut r = v.to_vec();
    for q in basis {
        let d: f64 = r.iter().zip(q).map(|(a, b)| a * b).sum();
        r.iter_mut().zip(q).for_each(|(a, b)| *a -= d * b);
    }
    r
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// The new points to evaluate. `existing`: points already evaluated inside the sub-region,
/// most recent first. `last_move`: the previous move, for the sides of the star.
pub(crate) fn plan(
    centre: &[f64],
    lo: &[f64],
    hi: &[f64],
    existing: &[&[f64]],
    last_move: Option<&[f64]>,
    s: &MamSettings,
) -> Vec<Vec<f64>> {
    let n = centre.len();
    let h: Vec<f64> = lo.iter().zip(hi).map(|(a, b)| 0.5 * (b - a)).collect();
    let inside = |v: f64, i: usize| v >= lo[i] - 1e-12 * h[i] && v <= hi[i] + 1e-12 * h[i];
    let mut out = Vec::new();
    match s.plan {
        PlanKind::Star => {
            let mut basis: Vec<Vec<f64>> = Vec::new();
            for x in existing {
                let r = residual(&scaled(x, centre, &h), &basis);
                let nr = norm(&r);
                if nr >= s.plan_min_spread && basis.len() < n {
                    basis.push(r.iter().map(|a| a / nr).collect());
                }
            }
            for i in 0..n {
                if basis.len() >= n {
                    break;
                }
                let mut e = vec![0.0; n];
                e[i] = 1.0;
                let r = residual(&e, &basis);
                let nr = norm(&r);
                if nr < s.plan_min_spread {
                    continue;
                }
                let mut d = match last_move {
                    Some(m) if m[i] < 0.0 => -1.0,
                    _ => 1.0,
                };
                if !inside(centre[i] + d * h[i], i) {
                    d = -d;
                }
                let mut p = centre.to_vec();
                p[i] = (centre[i] + d * h[i]).clamp(lo[i], hi[i]);
                if (p[i] - centre[i]).abs() < 0.25 * h[i] {
                    continue;
                }
                basis.push(r.iter().map(|a| a / nr).collect());
                out.push(p);
            }
        }
        PlanKind::StarBoth => {
            for i in 0..n {
                for d in [1.0, -1.0] {
                    let mut p = centre.to_vec();
                    p[i] = (centre[i] + d * h[i]).clamp(lo[i], hi[i]);
                    if (p[i] - centre[i]).abs() < 0.25 * h[i] {
                        continue;
                    }
                    let near = existing
                        .iter()
                        .any(|x| scaled(x, &p, &h).iter().all(|v| v.abs() < 0.1));
                    if !near {
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

/// The smallest shift `s >= 0` that lifts `values` to at least `fraction` times their spread
/// (a constant non-positive response is lifted to 1). Shared by the fits and the weights.
pub(crate) fn shift_for(values: &[f64], fraction: f64) -> f64 {
    let lo = values.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = values.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let spread = hi - lo;
    if spread > 0.0 {
        (fraction * spread - lo).max(0.0)
    } else if lo > 0.0 {
        0.0
    } else {
        1.0 - lo
    }
}

/// Weights of the fit points: for the objective `min(1, ((f_best + s)/(f_p + s))^alpha)`,
/// times `infeasible_weight` for infeasible points (good, feasible points count most; after
/// Toropov et al.); for constraint j `exp(-beta |g_j - 1|)` (points near the constraint's
/// boundary count most). Every weight is at least 1e-6. Returns `[objective, g_1, ..]`.
pub(crate) fn weights(evals: &[&Evaluation], m: usize, s: &MamSettings) -> Vec<Vec<f64>> {
    let f: Vec<f64> = evals.iter().map(|e| e.objective).collect();
    let s0 = shift_for(&f, s.shift_fraction);
    let best = evals.iter().copied().reduce(|a, b| {
        if better(b, a, s.feasibility_tol) {
            b
        } else {
            a
        }
    });
    let fb = best.map_or(0.0, |e| e.objective);
    let mut out = Vec::with_capacity(m + 1);
    out.push(
        evals
            .iter()
            .map(|e| {
                let r = ((fb + s0) / (e.objective + s0)).max(0.0);
                let mut w = r.powf(s.objective_weight_exponent).min(1.0);
                if !e.is_feasible(s.feasibility_tol) {
                    w *= s.infeasible_weight;
                }
                w.max(1e-6)
            })
            .collect(),
    );
    for j in 0..m {
        out.push(
            evals
                .iter()
                .map(|e| {
                    (-s.constraint_weight_rate * (e.constraints[j] - 1.0).abs())
                        .exp()
                        .max(1e-6)
                })
                .collect(),
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn star_reuses_spanned_directions() {
        let s = MamSettings::default();
        let c = [1.0, 1.0, 1.0];
        let (lo, hi) = ([0.5; 3], [1.5; 3]);
        assert_eq!(plan(&c, &lo, &hi, &[], None, &s).len(), 3);
        // An earlier point along x0 already spans that direction.
        let old = [1.5, 1.0, 1.0];
        let p = plan(&c, &lo, &hi, &[&old[..]], Some(&[-1.0, -1.0, 1.0]), &s);
        assert_eq!(p.len(), 2);
        assert_eq!(p[0], vec![1.0, 0.5, 1.0]);
        let w = weights(
            &[
                &Evaluation::ok(1.0, vec![1.0]),
                &Evaluation::ok(3.0, vec![3.0]),
            ],
            1,
            &s,
        );
        assert!(w[0][0] == 1.0 && w[0][1] < 1.0 && w[1][0] > w[1][1]);
        assert_eq!(shift_for(&[-1.0, 1.0], 0.1), 1.2);
    }
}
