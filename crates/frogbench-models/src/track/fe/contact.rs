//! The wheel-rail contact of one Newmark step, solved exactly on the condensed compliance.
//!
//! With the effective matrices `A` (track) and `Av` (vehicle) fixed, the step's displacements
//! are the contact-free predictions plus the responses to the contact forces `N`:
//! `u = u* - sum_j N_j A^-1 b_j`, `q = q* + sum_j N_j Av^-1 e_j`, where `b_j` holds the rail
//! shape functions at wheel j's contact point and `e_j` picks its wheel dof. The penetrations
//! are then `delta = delta* - H N` with the contact compliance
//! `H_ij = b_i' A^-1 b_j + e_i' Av^-1 e_j` (symmetric positive definite), and the Hertz law
//! `N = C_H max(0, delta)^1.5` leaves a few nonlinear equations `delta + H phi(delta) = delta*`
//! solved by Newton's method (monotone: it converges from the contact-free prediction).
//!
//! The columns `A^-1 e_k` for the rail dofs the wheels pass are computed once per run (block
//! solves) and stored over the window where they exceed `1e-13` of their peak: the effective
//! matrix is dominated by `M / (beta dt^2)`, so they decay within a few metres.

use super::assemble::Assembly;
use super::factor::{SpdFactor, BLOCK};
use super::FeError;

/// Relative size below which column entries are dropped.
const WINDOW_TOL: f64 = 1e-13;

/// Windowed columns of `A^-1` for the rail dofs of nodes `first_node..=last_node`.
#[derive(Debug, Clone)]
pub(crate) struct Columns {
    first_node: usize,
    last_node: usize,
    /// For local column `c = 2 (node - first_node) + r`: (start row, values).
    cols: Vec<(usize, Vec<f64>)>,
}

impl Columns {
    /// Computes the columns for nodes `first_node..=last_node` with `fac` holding `A`.
    pub fn new(
        asm: &Assembly,
        fac: &mut SpdFactor,
        first_node: usize,
        last_node: usize,
    ) -> Columns {
        let n = asm.pattern.n;
        let ncol = 2 * (last_node + 1 - first_node);
        let mut cols = Vec::with_capacity(ncol);
        let mut buf = vec![0.0; n * BLOCK];
        let mut c0 = 0;
        while c0 < ncol {
            let nb = BLOCK.min(ncol - c0);
            buf[..n * nb].iter_mut().for_each(|v| *v = 0.0);
            for j in 0..nb {
                buf[j * n + dof_of(asm, first_node, c0 + j)] = 1.0;
            }
            fac.solve_block(&mut buf, nb);
            for j in 0..nb {
                let col = &buf[j * n..(j + 1) * n];
                let peak = col.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let tol = peak * WINDOW_TOL;
                let lo = col.iter().position(|v| v.abs() > tol).unwrap_or(0);
                let hi = col.iter().rposition(|v| v.abs() > tol).unwrap_or(0);
                cols.push((lo, col[lo..=hi.max(lo)].to_vec()));
            }
            c0 += nb;
        }
        Columns {
            first_node,
            last_node,
            cols,
        }
    }

    /// True when the columns cover nodes `a..=b`.
    pub fn covers(&self, a: usize, b: usize) -> bool {
        a >= self.first_node && b <= self.last_node
    }

    /// Column of local element dof `k` (0..4: w1, t1, w2, t2) of element `e`.
    fn col(&self, e: usize, k: usize) -> &(usize, Vec<f64>) {
        &self.cols[2 * (e - self.first_node) + k]
    }

    /// Entry `(row, d)` of `A^-1`, `d` the dof `k` of element `e` (a covered element).
    pub fn entry(&self, row: usize, e: usize, k: usize) -> f64 {
        let (s, v) = self.col(e, k);
        if row >= *s && row < s + v.len() {
            v[row - s]
        } else {
            0.0
        }
    }

    /// `u -= f * A^-1 e_d`, `d` the dof `k` of element `e`.
    pub fn subtract(&self, e: usize, k: usize, f: f64, u: &mut [f64]) {
        let (s, v) = self.col(e, k);
        for (ui, vi) in u[*s..s + v.len()].iter_mut().zip(v) {
            *ui -= f * vi;
        }
    }
}

fn dof_of(asm: &Assembly, first_node: usize, c: usize) -> usize {
    asm.w_dof[first_node + c / 2] + c % 2
}

/// Work arrays of [`solve_contact`], kept across the steps of a run (no allocation per step).
#[derive(Debug, Clone, Default)]
pub(crate) struct ContactScratch {
    d: Vec<f64>,
    n: Vec<f64>,
    r: Vec<f64>,
    jac: Vec<f64>,
}

/// Solves the row-major `n x n` system `a x = b` in place (`b` becomes `x`) by Gaussian
/// elimination with partial pivoting; false if singular.
fn gauss_in_place(n: usize, a: &mut [f64], b: &mut [f64]) -> bool {
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))
            .unwrap_or(k);
        let pivot = a[p * n + k].abs();
        if pivot == 0.0 || pivot.is_nan() {
            return false;
        }
        if p != k {
            for j in 0..n {
                a.swap(k * n + j, p * n + j);
            }
            b.swap(k, p);
        }
        for i in k + 1..n {
            let f = a[i * n + k] / a[k * n + k];
            for j in k..n {
                a[i * n + j] -= f * a[k * n + j];
            }
            b[i] -= f * b[k];
        }
    }
    for k in (0..n).rev() {
        let s: f64 = (k + 1..n).map(|j| a[k * n + j] * b[j]).sum();
        b[k] = (b[k] - s) / a[k * n + k];
    }
    true
}

/// Solves `delta + H phi(delta) = delta_star` for the penetrations (m), `phi(d) = ch d^1.5`
/// for `d > 0`, else 0; `h` row-major `nw x nw`, starting from the forces `guess` (N). Writes
/// the contact forces (N) to `out` and returns the number of Newton iterations.
pub(crate) fn solve_contact(
    h: &[f64],
    delta_star: &[f64],
    ch: f64,
    guess: &[f64],
    w: &mut ContactScratch,
    out: &mut [f64],
) -> Result<usize, FeError> {
    let nw = delta_star.len();
    let phi = |d: f64| if d > 0.0 { ch * d * d.sqrt() } else { 0.0 };
    let dphi = |d: f64| if d > 0.0 { 1.5 * ch * d.sqrt() } else { 0.0 };
    // Start from the previous forces: delta = delta* - H N_prev.
    w.d.clear();
    w.d.extend(
        (0..nw).map(|i| delta_star[i] - (0..nw).map(|j| h[i * nw + j] * guess[j]).sum::<f64>()),
    );
    w.n.resize(nw, 0.0);
    w.r.resize(nw, 0.0);
    w.jac.resize(nw * nw, 0.0);
    let scale = delta_star.iter().fold(1e-6f64, |m, v| m.max(v.abs()));
    for it in 1..=60 {
        for i in 0..nw {
            w.n[i] = phi(w.d[i]);
        }
        for i in 0..nw {
            w.r[i] = w.d[i] - delta_star[i] + (0..nw).map(|j| h[i * nw + j] * w.n[j]).sum::<f64>();
            for j in 0..nw {
                w.jac[i * nw + j] = h[i * nw + j] * dphi(w.d[j]) + if i == j { 1.0 } else { 0.0 };
            }
        }
        // The Newton step overwrites r.
        if !gauss_in_place(nw, &mut w.jac, &mut w.r) {
            return Err(FeError::Solver("singular contact Jacobian".into()));
        }
        let mut big = 0.0f64;
        for i in 0..nw {
            w.d[i] -= w.r[i];
            big = big.max(w.r[i].abs());
        }
        if big <= 1e-12 * scale {
            for (o, &d) in out.iter_mut().zip(&w.d) {
                *o = phi(d);
            }
            return Ok(it);
        }
    }
    Err(FeError::Solver(
        "the wheel-rail contact did not converge in 60 Newton iterations".into(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_wheel_newton_matches_the_scalar_root() {
        // d + h ch d^1.5 = d*: check the residual and loss of contact for negative d*.
        let (h, ch) = (1e-9, 9.3e10);
        let mut w = ContactScratch::default();
        let mut n = [0.0];
        let it = solve_contact(&[h], &[1e-4], ch, &[0.0], &mut w, &mut n).unwrap();
        let d = (n[0] / ch).powf(2.0 / 3.0);
        assert!((d + h * n[0] - 1e-4).abs() < 1e-15, "{d}");
        assert!(it < 30);
        solve_contact(&[h], &[-1e-5], ch, &[1e5], &mut w, &mut n).unwrap();
        assert_eq!(n[0], 0.0);
    }

    #[test]
    fn coupled_wheels_solve_the_condensed_system() {
        // Two wheels with cross-compliance: the residual of d + H phi(d) = d* vanishes and the
        // pivoting elimination agrees with the dense LU of the crate.
        let (ch, h) = (9.3e10, [2e-9, 3e-10, 3e-10, 1.5e-9]);
        let ds = [1.2e-4, 0.8e-4];
        let mut w = ContactScratch::default();
        let mut n = [0.0; 2];
        solve_contact(&h, &ds, ch, &[0.0, 0.0], &mut w, &mut n).unwrap();
        for i in 0..2 {
            let d = (n[i] / ch).powf(2.0 / 3.0);
            let r = d - ds[i] + h[2 * i] * n[0] + h[2 * i + 1] * n[1];
            assert!(r.abs() < 1e-15, "{r}");
        }
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 4.0, 1.0, 3.0];
        let b = [3.0, 2.0, 8.0];
        let (mut a2, mut b2) = (a, b);
        assert!(gauss_in_place(3, &mut a2, &mut b2));
        let e = crate::linalg::solve(3, &a, &b).unwrap();
        assert!(
            b2.iter().zip(&e).all(|(x, y)| (x - y).abs() < 1e-12),
            "{b2:?} {e:?}"
        );
    }
}
