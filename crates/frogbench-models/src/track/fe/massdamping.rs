//! The per-step product `M x + C y` of the Newmark right-hand side.

use super::assemble::Pattern;

/// The per-step product `M x + C y`: `M` stored by diagonals (the numbering keeps its
/// half-bandwidth at 4 or 5, and each diagonal is a vectorisable multiply-add), `C` as its few
/// nonzero upper-triangle entries (the dampers).
#[derive(Debug, Clone)]
pub(crate) struct MassDamping {
    n: usize,
    /// `(offset o, d)` with `d[i] = M[i][i + o]` for `i` in `0..n - o`, `o >= 0`.
    diags: Vec<(usize, Vec<f64>)>,
    /// Upper entries of `M` off the stored diagonals.
    m: Vec<(usize, usize, f64)>,
    c: Vec<(usize, usize, f64)>,
}

impl MassDamping {
    /// From the upper-triangle values `m`, `c` on `p`.
    pub fn new(p: &Pattern, m: &[f64], c: &[f64]) -> MassDamping {
        let n = p.n;
        let mut diags: Vec<(usize, Vec<f64>)> = Vec::new();
        let mut cl = Vec::new();
        for j in 0..n {
            for q in p.col_ptr[j]..p.col_ptr[j + 1] {
                let i = p.row_idx[q];
                if m[q] != 0.0 {
                    let o = j - i;
                    if !diags.iter().any(|d| d.0 == o) {
                        diags.push((o, vec![0.0; n - o]));
                    }
                    if let Some(d) = diags.iter_mut().find(|d| d.0 == o) {
                        d.1[i] = m[q];
                    }
                }
                if c[q] != 0.0 {
                    cl.push((i, j, c[q]));
                }
            }
        }
        diags.sort_by_key(|d| d.0);
        // Diagonals that are mostly zero (the offsets that only support nodes create) are
        // cheaper as entries of the sparse list.
        let (dense, sparse): (Vec<_>, Vec<_>) = diags
            .into_iter()
            .partition(|(_, d)| 4 * d.iter().filter(|v| **v != 0.0).count() >= d.len());
        let mut m_sparse = Vec::new();
        for (o, d) in sparse {
            for (i, v) in d.iter().enumerate() {
                if *v != 0.0 {
                    m_sparse.push((i, i + o, *v));
                }
            }
        }
        MassDamping {
            n,
            diags: dense,
            m: m_sparse,
            c: cl,
        }
    }

    /// `out = M x + C y`.
    pub fn apply(&self, x: &[f64], y: &[f64], out: &mut [f64]) {
        let n = self.n;
        out[..n].iter_mut().for_each(|v| *v = 0.0);
        for (o, d) in &self.diags {
            let o = *o;
            // Upper: out[i] += d[i] x[i + o]; lower (o > 0): out[i + o] += d[i] x[i].
            for ((oi, di), xi) in out[..n - o].iter_mut().zip(d).zip(&x[o..]) {
                *oi += di * xi;
            }
            if o > 0 {
                for ((oi, di), xi) in out[o..].iter_mut().zip(d).zip(&x[..n - o]) {
                    *oi += di * xi;
                }
            }
        }
        for &(i, j, v) in &self.m {
            out[i] += v * x[j];
            if i != j {
                out[j] += v * x[i];
            }
        }
        for &(i, j, v) in &self.c {
            out[i] += v * y[j];
            if i != j {
                out[j] += v * y[i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::assemble::Assembly;
    use super::super::model::{Kelvin, RailSection, TrackModel};
    use super::super::test_inputs::plain_support;
    use super::*;

    #[test]
    fn equals_the_symmetric_products() {
        // M x + C y by diagonals and sparse lists equals the symmetric products on the pattern
        // (supports with a USP included, so that every offset occurs).
        let mut m = TrackModel::uniform(-4.0, 4.0, 0.6, RailSection::uic54(), plain_support());
        m.supports[3].usp = Some(Kelvin {
            stiffness: 50e6,
            damping: 2e4,
        });
        m.supports[4].ballast_mass = 300.0;
        let a = Assembly::new(&m).unwrap();
        let n = a.pattern.n;
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
        let y: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).cos()).collect();
        let mut out = vec![0.0; n];
        MassDamping::new(&a.pattern, &a.m, &a.c).apply(&x, &y, &mut out);
        let (mut mx, mut cy) = (vec![0.0; n], vec![0.0; n]);
        a.pattern.matvec(&a.m, &x, &mut mx);
        a.pattern.matvec(&a.c, &y, &mut cy);
        for i in 0..n {
            let e = mx[i] + cy[i];
            assert!(
                (out[i] - e).abs() < 1e-9 * (1.0 + e.abs()),
                "{i}: {} {e}",
                out[i]
            );
        }
    }
}
