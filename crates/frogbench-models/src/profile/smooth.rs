//! Whittaker smoothing of a run of profile points (penalised least squares with a
//! second-difference penalty), solved as a banded symmetric positive definite system.

/// Smooths `pts` in place, coordinate by coordinate, minimising
/// `sum (x_i - p_i)^2 + lambda * sum (x_{i-1} - 2 x_i + x_{i+1})^2` with both end points held
/// fixed; `lambda` is dimensionless (the penalty acts on index differences).
pub(crate) fn whittaker_fixed_ends(pts: &mut [[f64; 2]], lambda: f64) {
    let n = pts.len();
    if n < 4 {
        return;
    }
    for c in 0..2 {
        let data: Vec<f64> = pts.iter().map(|p| p[c]).collect();
        let x = solve_whittaker(&data, lambda);
        for (p, v) in pts.iter_mut().zip(x).take(n - 1).skip(1) {
            p[c] = v;
        }
    }
}

/// Solves `(W + lambda D^T D) x = W y` with unit weights inside and a very large weight at
/// both ends, by banded Cholesky (half bandwidth 2).
fn solve_whittaker(y: &[f64], lambda: f64) -> Vec<f64> {
    let n = y.len();
    let pin = 1e12;
    // Band storage: a[i][d] = A[i][i - d] for d = 0, 1, 2.
    let mut a = vec![[0.0f64; 3]; n];
    let mut b: Vec<f64> = y.to_vec();
    for (i, row) in a.iter_mut().enumerate() {
        let w = if i == 0 || i == n - 1 { pin } else { 1.0 };
        row[0] = w;
        b[i] *= w;
    }
    // D^T D for second differences: rows of D are [1, -2, 1] at k, k+1, k+2.
    for k in 0..n - 2 {
        let coef = [1.0, -2.0, 1.0];
        for p in 0..3 {
            for q in 0..=p {
                a[k + p][p - q] += lambda * coef[p] * coef[q];
            }
        }
    }
    // Cholesky: L stored in the same band.
    for i in 0..n {
        for d in (1..=2.min(i)).rev() {
            let j = i - d;
            let mut s = a[i][d];
            for e in (d + 1)..=2 {
                if e <= i && e - d <= 2 && j >= e - d {
                    s -= a[i][e] * a[j][e - d];
                }
            }
            a[i][d] = s / a[j][0];
        }
        let mut s = a[i][0];
        for v in &a[i][1..=2.min(i)] {
            s -= v * v;
        }
        a[i][0] = s.sqrt();
    }
    // Forward and back substitution.
    for i in 0..n {
        let mut s = b[i];
        for d in 1..=2.min(i) {
            s -= a[i][d] * b[i - d];
        }
        b[i] = s / a[i][0];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for d in 1..=2 {
            if i + d < n {
                s -= a[i + d][d] * b[i + d];
            }
        }
        b[i] = s / a[i][0];
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_lines_are_left_alone() {
        let y: Vec<f64> = (0..20).map(|i| 0.5 * i as f64 + 1.0).collect();
        let x = solve_whittaker(&y, 100.0);
        for (a, b) in x.iter().zip(&y) {
            assert!((a - b).abs() < 1e-6, "{a} {b}");
        }
    }

    #[test]
    fn matches_a_dense_solve() {
        let y: Vec<f64> = (0..8).map(|i| ((i * 7) % 5) as f64).collect();
        let lambda = 3.0;
        let x = solve_whittaker(&y, lambda);
        // Residual of the normal equations, assembled densely.
        let n = y.len();
        let mut a = vec![vec![0.0; n]; n];
        for (i, row) in a.iter_mut().enumerate() {
            row[i] = if i == 0 || i == n - 1 { 1e12 } else { 1.0 };
        }
        for k in 0..n - 2 {
            let c = [1.0, -2.0, 1.0];
            for p in 0..3 {
                for q in 0..3 {
                    a[k + p][k + q] += lambda * c[p] * c[q];
                }
            }
        }
        for i in 0..n {
            let w = if i == 0 || i == n - 1 { 1e12 } else { 1.0 };
            let r: f64 = (0..n).map(|j| a[i][j] * x[j]).sum::<f64>() - w * y[i];
            assert!(r.abs() < 1e-6 * w.max(1.0), "row {i}: {r}");
        }
    }
}
