//! Small dense linear algebra for the fits: weighted least squares through the normal
//! equations with a ridge term, solved by Cholesky. The fits have at most a few dozen unknowns
//! and their columns are centred and scaled to [-1, 1] beforehand, so this is well conditioned.

/// Solves `min_c sum_p w_p (t_p - c0 - sum_i c_i u_pi)^2 + ridge sum_i c_i^2` (the intercept is
/// not penalised). `rows[p]` holds `u_p`; returns `[c0, c1, ..]`, or `None` when the system
/// cannot be solved (no positive weight, non-finite data).
pub(crate) fn weighted_least_squares(
    rows: &[Vec<f64>],
    targets: &[f64],
    weights: &[f64],
    ridge: f64,
) -> Option<Vec<f64>> {
    let n = rows.first()?.len() + 1;
    let mut a = vec![0.0; n * n];
    let mut rhs = vec![0.0; n];
    let mut basis = vec![0.0; n];
    let mut wsum = 0.0;
    for ((u, &t), &w) in rows.iter().zip(targets).zip(weights) {
        if !(w > 0.0 && t.is_finite()) {
            continue;
        }
        wsum += w;
        basis[0] = 1.0;
        basis[1..].copy_from_slice(u);
        for i in 0..n {
            rhs[i] += w * basis[i] * t;
            for j in 0..=i {
                a[i * n + j] += w * basis[i] * basis[j];
            }
        }
    }
    if wsum <= 0.0 {
        return None;
    }
    for i in 1..n {
        a[i * n + i] += ridge * wsum;
    }
    // Tiny relative ridge on the intercept as well, in case every weight sits on one point.
    a[0] += 1e-14 * wsum;
    cholesky_solve(&mut a, &mut rhs, n)?;
    rhs.iter().all(|v| v.is_finite()).then_some(rhs)
}

/// Solves `A x = b` for symmetric positive definite `A` (lower triangle used, overwritten);
/// the solution replaces `b`.
fn cholesky_solve(a: &mut [f64], b: &mut [f64], n: usize) -> Option<()> {
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= a[j * n + k] * a[j * n + k];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / d;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[i * n + k] * b[k];
        }
        b[i] = s / a[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[k * n + i] * b[k];
        }
        b[i] = s / a[i * n + i];
    }
    Some(())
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
    }
}
