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
use crate::linalg::solve as solve_dense;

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

/// Solves `delta + H phi(delta) = delta_star` for the penetrations (m), `phi(d) = ch d^1.5`
/// for `d > 0`, else 0; `h` row-major `nw x nw`. Returns the contact forces (N) and the number
/// of Newton iterations.
pub(crate) fn solve_contact(
    h: &[f64],
    delta_star: &[f64],
    ch: f64,
    guess: &[f64],
) -> Result<(Vec<f64>, usize), FeError> {
    let nw = delta_star.len();
    let phi = |d: f64| if d > 0.0 { ch * d * d.sqrt() } else { 0.0 };
    let dphi = |d: f64| if d > 0.0 { 1.5 * ch * d.sqrt() } else { 0.0 };
    // Start from the previous forces: delta = delta* - H N_prev.
    let mut d: Vec<f64> = (0..nw)
        .map(|i| delta_star[i] - (0..nw).map(|j| h[i * nw + j] * guess[j]).sum::<f64>())
        .collect();
    let scale = delta_star.iter().fold(1e-6f64, |m, v| m.max(v.abs()));
    let mut n = vec![0.0; nw];
    let mut r = vec![0.0; nw];
    let mut jac = vec![0.0; nw * nw];
    for it in 1..=60 {
        for i in 0..nw {
            n[i] = phi(d[i]);
        }
        for i in 0..nw {
            r[i] = d[i] - delta_star[i] + (0..nw).map(|j| h[i * nw + j] * n[j]).sum::<f64>();
            for j in 0..nw {
                jac[i * nw + j] = h[i * nw + j] * dphi(d[j]) + if i == j { 1.0 } else { 0.0 };
            }
        }
        // One wheel: the scalar Newton step.
        let step = if nw == 1 {
            vec![r[0] / jac[0]]
        } else {
            solve_dense(nw, &jac, &r)
                .ok_or_else(|| FeError::Solver("singular contact Jacobian".into()))?
        };
        let mut big = 0.0f64;
        for i in 0..nw {
            d[i] -= step[i];
            big = big.max(step[i].abs());
        }
        if big <= 1e-12 * scale {
            return Ok((d.iter().map(|&x| phi(x)).collect(), it));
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
        let (n, it) = solve_contact(&[h], &[1e-4], ch, &[0.0]).unwrap();
        let d = (n[0] / ch).powf(2.0 / 3.0);
        assert!((d + h * n[0] - 1e-4).abs() < 1e-15, "{d}");
        assert!(it < 30);
        let (n, _) = solve_contact(&[h], &[-1e-5], ch, &[1e5]).unwrap();
        assert_eq!(n[0], 0.0);
    }
}
