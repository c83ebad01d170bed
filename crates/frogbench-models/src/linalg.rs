//! Small dense linear algebra on nalgebra: the dense solves of the FE vehicle and
//! wheel-rail contact (LU with partial pivoting). Sizes are a few to a few dozen unknowns;
//! the sparse FE track system is faer's (`track::fe`). Matrices cross this interface as
//! row-major slices.

use nalgebra::{DMatrix, DVector};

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
