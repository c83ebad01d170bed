//! The weighted least-squares fit behind the optimiser's approximations: normal equations with
//! a ridge term, solved by Cholesky on nalgebra. A few to a few dozen unknowns.

use nalgebra::{DMatrix, DVector};

/// Solves `min_c sum_p w_p (t_p - c0 - sum_i c_i u_pi)^2 + ridge sum_i c_i^2` (the intercept is
/// not penalised). `rows[p]` holds `u_p`; returns `[c0, c1, ..]`, or `None` when the system
/// cannot be solved (no positive weight, non-finite data). The fits' columns are centred and
/// scaled to [-1, 1] beforehand, so the normal equations are well conditioned.
pub(crate) fn weighted_least_squares(
    rows: &[Vec<f64>],
    targets: &[f64],
    weights: &[f64],
    ridge: f64,
) -> Option<Vec<f64>> {
    let n = rows.first()?.len() + 1;
    let mut a = DMatrix::<f64>::zeros(n, n);
    let mut rhs = DVector::<f64>::zeros(n);
    let mut basis = DVector::<f64>::zeros(n);
    let mut wsum = 0.0;
    for ((u, &t), &w) in rows.iter().zip(targets).zip(weights) {
        if !(w > 0.0 && t.is_finite()) {
            continue;
        }
        wsum += w;
        basis[0] = 1.0;
        basis.rows_mut(1, n - 1).copy_from_slice(u);
        for i in 0..n {
            rhs[i] += w * basis[i] * t;
            for j in 0..=i {
                a[(i, j)] += w * basis[i] * basis[j];
            }
        }
    }
    a.fill_upper_triangle_with_lower_triangle();
    if wsum <= 0.0 {
        return None;
    }
    for i in 1..n {
        a[(i, i)] += ridge * wsum;
    }
    // Tiny relative ridge on the intercept as well, in case every weight sits on one point.
    a[(0, 0)] += 1e-14 * wsum;
    let c = a.cholesky()?.solve(&rhs);
    c.iter()
        .all(|v| v.is_finite())
        .then(|| c.as_slice().to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_exact_linear_model() {
        let rows: Vec<Vec<f64>> = (0..6)
            .map(|p| vec![(p as f64 * 0.7).sin(), (p as f64 * 1.3).cos()])
            .collect();
        let t: Vec<f64> = rows.iter().map(|u| 2.0 - 3.0 * u[0] + 0.5 * u[1]).collect();
        let w = vec![1.0, 2.0, 0.5, 1.0, 3.0, 1.0];
        let c = weighted_least_squares(&rows, &t, &w, 1e-12).unwrap();
        assert!((c[0] - 2.0).abs() < 1e-9 && (c[1] + 3.0).abs() < 1e-9);
        assert!((c[2] - 0.5).abs() < 1e-9);
        // Under-determined: one point, two unknown slopes -> ridge keeps it solvable.
        let c = weighted_least_squares(&rows[..1], &t[..1], &w[..1], 1e-8).unwrap();
        let pred = c[0] + c[1] * rows[0][0] + c[2] * rows[0][1];
        assert!((pred - t[0]).abs() < 1e-6, "{c:?}");
        // No positive weight: no fit.
        assert!(weighted_least_squares(&rows, &t, &[0.0; 6], 1e-8).is_none());
    }
}
