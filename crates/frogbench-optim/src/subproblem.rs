//! The cheap sub-problem of an iteration, solved exactly. With monomial approximations of the
//! objective and of every constraint, in scaled log variables `u` (the sub-region is
//! `-1 <= u_i <= 1`) `ln F0` and `ln(F_j + s_j)` are linear, so
//! `min F0  s.t. F_j <= 1, move limits` is the linear programme
//! `min b0 . u  s.t. c_j + b_j . u <= ln(1 + s_j), -1 <= u <= 1`,
//! solved by clarabel's interior-point method (which also proves infeasibility). When the
//! approximate constraints cannot be met inside the move limits, a phase 1 finds the least
//! violation `t` and the objective is then minimised with the constraints relaxed by `t`.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};

/// A linear function `c + b . u` of the scaled log variables.
#[derive(Debug, Clone)]
pub(crate) struct Linear {
    pub c: f64,
    pub b: Vec<f64>,
}

/// The solution of the sub-problem.
#[derive(Debug, Clone)]
pub(crate) struct SubSolution {
    /// Optimum in scaled log variables.
    pub u: Vec<f64>,
    /// Dual values of the rows `u_i <= 1` (change of `ln F0` per unit of the bound).
    pub dual_upper: Vec<f64>,
    /// Dual values of the rows `-u_i <= 1`.
    pub dual_lower: Vec<f64>,
    /// The approximate constraints could not all be met (phase 1 was needed).
    pub relaxed: bool,
}

/// Solves `min obj(u) s.t. cons_j(u) <= rhs_j, -1 <= u <= 1`; `None` if the solver fails
/// numerically.
pub(crate) fn solve(obj: &Linear, cons: &[(Linear, f64)], n: usize) -> Option<SubSolution> {
    let rows: Vec<(Vec<f64>, f64)> = cons
        .iter()
        .map(|(l, rhs)| (l.b.clone(), rhs - l.c))
        .collect();
    match lp(&obj.b, &rows, n) {
        Lp::Solved(u, z) => Some(split(u, &z, rows.len(), n, false)),
        Lp::Failed => None,
        Lp::Infeasible => {
            // Phase 1: min t s.t. b_j.u - t <= r_j, box, t >= -10 (variables [u, t]).
            let mut q = vec![0.0; n + 1];
            q[n] = 1.0;
            let mut rows1: Vec<(Vec<f64>, f64)> = rows
                .iter()
                .map(|(b, r)| {
                    let mut b = b.clone();
                    b.push(-1.0);
                    (b, *r)
                })
                .collect();
            let mut tl = vec![0.0; n + 1];
            tl[n] = -1.0;
            rows1.push((tl, 10.0));
            let t = match lp(&q, &rows1, n) {
                Lp::Solved(u, _) => u[n],
                _ => return None,
            };
            let slack = t.max(0.0) * (1.0 + 1e-6) + 1e-9;
            let relaxed: Vec<(Vec<f64>, f64)> =
                rows.iter().map(|(b, r)| (b.clone(), r + slack)).collect();
            match lp(&obj.b, &relaxed, n) {
                Lp::Solved(u, z) => Some(split(u, &z, rows.len(), n, true)),
                _ => None,
            }
        }
    }
}

fn split(u: Vec<f64>, z: &[f64], m: usize, n: usize, relaxed: bool) -> SubSolution {
    let clamp: Vec<f64> = u.iter().take(n).map(|v| v.clamp(-1.0, 1.0)).collect();
    SubSolution {
        u: clamp,
        dual_upper: z[m..m + n].to_vec(),
        dual_lower: z[m + n..m + 2 * n].to_vec(),
        relaxed,
    }
}

enum Lp {
    Solved(Vec<f64>, Vec<f64>),
    Infeasible,
    Failed,
}

/// `min q.x s.t. a_k.x <= r_k` (rows) and `-1 <= x_i <= 1` for the first `ndes` variables
/// (box rows appended after the rows, upper bounds first). Returns primal and dual values.
fn lp(q: &[f64], rows: &[(Vec<f64>, f64)], ndes: usize) -> Lp {
    let nvar = q.len();
    let m = rows.len() + 2 * ndes;
    // Dense column-major assembly into CSC.
    let mut colptr = Vec::with_capacity(nvar + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for j in 0..nvar {
        for (k, (a, _)) in rows.iter().enumerate() {
            let v = a.get(j).copied().unwrap_or(0.0);
            if v != 0.0 {
                rowval.push(k);
                nzval.push(v);
            }
        }
        if j < ndes {
            rowval.push(rows.len() + j);
            nzval.push(1.0);
            rowval.push(rows.len() + ndes + j);
            nzval.push(-1.0);
        }
        colptr.push(rowval.len());
    }
    let a = CscMatrix::new(m, nvar, colptr, rowval, nzval);
    let mut b: Vec<f64> = rows.iter().map(|r| r.1).collect();
    b.extend(std::iter::repeat_n(1.0, 2 * ndes));
    let p = CscMatrix::<f64>::zeros((nvar, nvar));
    let settings = match DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(200)
        .build()
    {
        Ok(s) => s,
        Err(_) => return Lp::Failed,
    };
    let cones = [NonnegativeConeT(m)];
    let mut solver = match DefaultSolver::new(&p, q, &a, &b, &cones, settings) {
        Ok(s) => s,
        Err(_) => return Lp::Failed,
    };
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let x = solver.solution.x.clone();
            if x.iter().all(|v| v.is_finite()) {
                Lp::Solved(x, solver.solution.z.clone())
            } else {
                Lp::Failed
            }
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Lp::Infeasible,
        _ => Lp::Failed,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lp_vertex_constraint_and_phase1() {
        // min -u0 - u1 s.t. u0 + u1 <= 0.5: optimum on the constraint, box duals ~0 on u0 and u1
        // upper bounds only if they bind.
        let obj = Linear {
            c: 0.0,
            b: vec![-1.0, -2.0],
        };
        let cons = vec![(
            Linear {
                c: 0.0,
                b: vec![1.0, 1.0],
            },
            0.5,
        )];
        let s = solve(&obj, &cons, 2).unwrap();
        assert!(!s.relaxed);
        assert!(
            (s.u[1] - 1.0).abs() < 1e-6 && (s.u[0] + 0.5).abs() < 1e-6,
            "{:?}",
            s.u
        );
        assert!(s.dual_upper[1] > 0.5);
        // Infeasible within the box: u0 >= 3 is impossible, phase 1 takes u0 = 1.
        let cons = vec![(
            Linear {
                c: 0.0,
                b: vec![-1.0, 0.0],
            },
            -3.0,
        )];
        let s = solve(&obj, &cons, 2).unwrap();
        assert!(s.relaxed);
        assert!((s.u[0] - 1.0).abs() < 1e-6);
    }
}
