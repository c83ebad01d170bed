//! Sparse Cholesky factorisation (faer, `L D L^T` form) of a symmetric positive definite
//! matrix on a [`Pattern`], with the symbolic analysis kept so that a matrix with the same
//! pattern and new values (a Newmark step change, a pad stiffness edit) is refactorised
//! numerically only. The `L D L^T` form is used because its unit-diagonal triangular solves are
//! about 10 % faster than those of `L L^T` on these banded matrices; positive definiteness is
//! checked on `D`. One-vector solves of banded factors use a dense-band copy of faer's factor.

use super::assemble::Pattern;
use super::FeError;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, LdltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// Largest number of right-hand sides solved at once by [`SpdFactor::solve_block`].
pub(crate) const BLOCK: usize = 32;

/// A symbolic factorisation and the numeric factor of the last matrix given to it.
pub(crate) struct SpdFactor {
    pattern: Pattern,
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    buffer: MemBuffer,
    factorised: bool,
    band: Option<BandLdlt>,
}

/// Widest lower band of `L` the register-window substitution handles.
const MAX_BAND: usize = 5;

/// The simplicial `L D L^T` factor of a banded matrix copied into dense band rows for the
/// one-vector solves of the time loop. The substitutions keep the last `MAX_BAND` unknowns in
/// registers, so the chain from one unknown to the next is a single multiply-add instead of a
/// store and a reload (the solve is latency bound on these banded matrices).
#[derive(Debug, Clone)]
struct BandLdlt {
    /// `lo[j][k] = L[j][j - 1 - k]` (row j, left of the diagonal), zero-padded.
    lo: Vec<[f64; MAX_BAND]>,
    /// `up[j][k] = L[j + 1 + k][j]` (column j, below the diagonal), zero-padded.
    up: Vec<[f64; MAX_BAND]>,
    inv_d: Vec<f64>,
}

impl BandLdlt {
    /// From faer's simplicial column storage (`D_jj` first in each column, then `L_ij`);
    /// `None` if the band is wider than `MAX_BAND`.
    fn new(n: usize, cp: &[usize], ri: &[usize], v: &[f64]) -> Option<BandLdlt> {
        let mut b = BandLdlt {
            lo: vec![[0.0; MAX_BAND]; n],
            up: vec![[0.0; MAX_BAND]; n],
            inv_d: Vec::with_capacity(n),
        };
        for j in 0..n {
            b.inv_d.push(1.0 / v[cp[j]]);
            for p in cp[j] + 1..cp[j + 1] {
                let i = ri[p];
                let k = i.checked_sub(j + 1).filter(|&k| k < MAX_BAND)?;
                b.lo[i][k] = v[p];
                b.up[j][k] = v[p];
            }
        }
        Some(b)
    }

    fn solve(&self, x: &mut [f64]) {
        // Forward, L y = b: w[k] holds y[j - 1 - k].
        let mut w = [0.0; MAX_BAND];
        for (xj, l) in x.iter_mut().zip(&self.lo) {
            let mut s = 0.0;
            for k in 1..MAX_BAND {
                s += l[k] * w[k];
            }
            let y = *xj - s - l[0] * w[0];
            for k in (1..MAX_BAND).rev() {
                w[k] = w[k - 1];
            }
            w[0] = y;
            *xj = y;
        }
        // Backward, D L^T x = y: w[k] holds x[j + 1 + k].
        let mut w = [0.0; MAX_BAND];
        for ((xj, u), d) in x.iter_mut().zip(&self.up).zip(&self.inv_d).rev() {
            let mut s = 0.0;
            for k in 1..MAX_BAND {
                s += u[k] * w[k];
            }
            let v = *xj * d - s - u[0] * w[0];
            for k in (1..MAX_BAND).rev() {
                w[k] = w[k - 1];
            }
            w[0] = v;
            *xj = v;
        }
    }
}

impl std::fmt::Debug for SpdFactor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpdFactor")
            .field("n", &self.pattern.n)
            .field("l_nnz", &self.l_values.len())
            .field("factorised", &self.factorised)
            .finish()
    }
}

impl SpdFactor {
    /// Symbolic analysis of `pattern` (no reordering: the numbering is already banded).
    pub fn new(pattern: &Pattern) -> Result<SpdFactor, FeError> {
        let sym = SymbolicSparseColMatRef::new_checked(
            pattern.n,
            pattern.n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        );
        let symbolic = factorize_symbolic_cholesky(
            sym,
            Side::Upper,
            SymmetricOrdering::Identity,
            Default::default(),
        )
        .map_err(|e| FeError::Solver(format!("symbolic factorisation: {e:?}")))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(BLOCK, Par::Seq),
        ]);
        let buffer = MemBuffer::try_new(req)
            .map_err(|_| FeError::Solver("out of memory for the solver workspace".into()))?;
        Ok(SpdFactor {
            pattern: pattern.clone(),
            l_values: vec![0.0; symbolic.len_val()],
            symbolic,
            buffer,
            factorised: false,
            band: None,
        })
    }

    /// True when `pattern` is the one this symbolic factorisation was made for.
    pub fn fits(&self, pattern: &Pattern) -> bool {
        &self.pattern == pattern
    }

    /// Numeric factorisation of the matrix with upper-triangle `values` on the pattern.
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), FeError> {
        self.factorised = false;
        self.band = None;
        let p = &self.pattern;
        let sym = SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx);
        let a = SparseColMatRef::new(sym, values);
        self.symbolic
            .factorize_numeric_ldlt::<f64>(
                &mut self.l_values,
                a,
                Side::Upper,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut self.buffer),
                Default::default(),
            )
            .map_err(|e| FeError::Solver(format!("factorisation failed: {e:?}")))?;
        // Simplicial storage keeps D_jj first in each column of L (faer's layout).
        if let SymbolicCholeskyRaw::Simplicial(s) = self.symbolic.raw() {
            let cp = s.col_ptr();
            if (0..p.n).any(|j| self.l_values[cp[j]].is_nan() || self.l_values[cp[j]] <= 0.0) {
                return Err(FeError::Solver(
                    "the matrix is not positive definite".into(),
                ));
            }
            self.band = BandLdlt::new(p.n, cp, s.row_idx(), &self.l_values);
        }
        self.factorised = true;
        Ok(())
    }

    /// Solves `A x = b` in place for one right-hand side of length `n`: for a simplicial
    /// factor with a lower band of at most `MAX_BAND` (always the case for the track's
    /// x-ordered numbering) by the register-window band substitution over faer's factor
    /// (about 1.4 times faster than faer's general sparse solve here), else by faer's solve.
    pub fn solve(&mut self, rhs: &mut [f64]) {
        match &self.band {
            Some(b) => b.solve(&mut rhs[..self.pattern.n]),
            None => self.solve_block(rhs, 1),
        }
    }

    /// Solves for `ncols <= BLOCK` right-hand sides stored column-major in `rhs`.
    pub fn solve_block(&mut self, rhs: &mut [f64], ncols: usize) {
        debug_assert!(self.factorised && ncols <= BLOCK);
        let n = self.pattern.n;
        let ldlt = LdltRef::new(&self.symbolic, &self.l_values);
        ldlt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut rhs[..n * ncols], n, ncols),
            Par::Seq,
            MemStack::new(&mut self.buffer),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pattern3() -> Pattern {
        // Upper triangle of a full 3x3: columns (0), (0,1), (0,1,2).
        Pattern {
            n: 3,
            col_ptr: vec![0, 1, 3, 6],
            row_idx: vec![0, 0, 1, 0, 1, 2],
        }
    }

    #[test]
    fn solves_spd_and_rejects_indefinite() {
        // A = [[4,1,0],[1,3,1],[0,1,2]]: solve A x = A [1,2,3].
        let p = pattern3();
        let mut f = SpdFactor::new(&p).unwrap();
        f.factorize(&[4.0, 1.0, 3.0, 0.0, 1.0, 2.0]).unwrap();
        let mut b = vec![6.0, 10.0, 8.0];
        f.solve(&mut b);
        for (x, e) in b.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - e).abs() < 1e-12, "{x}");
        }
        // Same pattern, new values (symbolic reuse): an indefinite matrix is refused.
        assert!(f.factorize(&[1.0, 2.0, 1.0, 0.0, 0.0, 1.0]).is_err());
        assert!(f.fits(&p));
    }

    #[test]
    fn band_solve_of_a_track_matrix_equals_faers_solve() {
        // The Newmark matrix of a uniform track: the band copy is used and agrees with faer's
        // sparse solve to round-off.
        use super::super::assemble::Assembly;
        use super::super::model::{RailSection, TrackModel};
        use super::super::test_inputs::plain_support;
        let m = TrackModel::uniform(-6.0, 6.0, 0.6, RailSection::uic54(), plain_support());
        let asm = Assembly::new(&m).unwrap();
        let a: Vec<f64> = (0..asm.k.len())
            .map(|i| asm.k[i] + 4e8 * asm.m[i] + 2e4 * asm.c[i])
            .collect();
        let mut f = SpdFactor::new(&asm.pattern).unwrap();
        f.factorize(&a).unwrap();
        assert!(f.band.is_some());
        let n = asm.pattern.n;
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let (mut x1, mut x2) = (b.clone(), b.clone());
        f.solve(&mut x1);
        f.solve_block(&mut x2, 1);
        let big = x2.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(x1.iter().zip(&x2).all(|(p, q)| (p - q).abs() < 1e-13 * big));
    }
}
