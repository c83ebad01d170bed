//! Small dense linear algebra on nalgebra: the weighted least-squares fits of the optimiser
//! (normal equations with a ridge term, Cholesky) and the dense solves of the FE vehicle and
//! wheel-rail contact (LU with partial pivoting). Sizes are a few to a few dozen unknowns;
//! the sparse FE track system is faer's (`track::fe`). Matrices cross this interface as
//! row-major slices.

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

/// The LU factors of the row-major `n x n` matrix `a`, or `None` when a pivot is below
/// `1e-14` times the largest entry (singular for the purpose of these small systems) or NaN.
fn lu(n: usize, a: &[f64]) -> Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let lu = DMatrix::from_row_slice(n, n, a).lu();
    let regular = lu.u().diagonal().iter().all(|d| d.abs() > 1e-14 * scale);
    regular.then_some(lu)
}

/// Solves the dense system `a x = b` (`a` row-major `n x n`) by LU with partial pivoting;
/// `None` if singular.
pub(crate) fn solve(n: usize, a: &[f64], b: &[f64]) -> Option<Vec<f64>> {
    let x = lu(n, a)?.solve(&DVector::from_column_slice(b))?;
    Some(x.as_slice().to_vec())
}

/// The inverse of the row-major `n x n` matrix `a`, row-major; `None` if singular.
pub(crate) fn inverse(n: usize, a: &[f64]) -> Option<Vec<f64>> {
    let inv = lu(n, a)?.try_inverse()?;
    // nalgebra stores column-major: the transpose's storage is the row-major inverse.
    Some(inv.transpose().as_slice().to_vec())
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

    #[test]
    fn solve_and_inverse_of_a_pivoting_system() {
        // a[0][0] = 0 needs a row exchange; x = (1, 2, 3) exactly.
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.0, 5.0];
        let b = [7.0, 6.0, 17.0];
        let x = solve(3, &a, &b).unwrap();
        for (xi, e) in x.iter().zip([1.0, 2.0, 3.0]) {
            assert!((xi - e).abs() < 1e-12, "{x:?}");
        }
        let inv = inverse(3, &a).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let p: f64 = (0..3).map(|k| a[i * 3 + k] * inv[k * 3 + j]).sum();
                let e = if i == j { 1.0 } else { 0.0 };
                assert!((p - e).abs() < 1e-12, "A A^-1 [{i}][{j}] = {p}");
            }
        }
        // Singular (second row twice the first): refused.
        assert!(solve(2, &[1.0, 2.0, 2.0, 4.0], &[1.0, 2.0]).is_none());
        assert!(inverse(2, &[1.0, 2.0, 2.0, 4.0]).is_none());
    }
}
