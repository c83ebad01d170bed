//! Mesh, degree-of-freedom numbering and the sparse K, M, C of the track.
//!
//! The three matrices share one sparsity pattern (upper triangle, compressed columns), so the
//! Newmark matrix `K + a0 M + a1 C` is a value-wise sum and a change of support values keeps
//! the pattern: the symbolic factorisation can be reused. Degrees of freedom are numbered in
//! order of `x` (rail node `w`, `theta`, then that node's sleeper and ballast-top), which keeps
//! the matrix banded: it is factorised without reordering.

use super::beam::BeamElement;
use super::model::{TrackModel, MAX_ELEMENTS};
use super::FeError;

/// Key points closer than this are merged when meshing, m.
const MERGE_TOL: f64 = 1.0e-3;

/// Upper-triangle compressed-column sparsity pattern.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Pattern {
    /// Matrix dimension.
    pub n: usize,
    /// Column pointers, `n + 1` entries.
    pub col_ptr: Vec<usize>,
    /// Row indices, sorted within each column, each `<=` its column.
    pub row_idx: Vec<usize>,
}

impl Pattern {
    fn from_pairs(n: usize, pairs: &mut Vec<(usize, usize)>) -> Pattern {
        // (col, row) order.
        pairs.sort_unstable_by_key(|&(r, c)| (c, r));
        pairs.dedup();
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(pairs.len());
        for &(r, c) in pairs.iter() {
            col_ptr[c + 1] += 1;
            row_idx.push(r);
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        Pattern {
            n,
            col_ptr,
            row_idx,
        }
    }

    /// Position of entry (i, j) in the value arrays (either order of i, j).
    pub fn index(&self, i: usize, j: usize) -> usize {
        let (r, c) = if i <= j { (i, j) } else { (j, i) };
        let rows = &self.row_idx[self.col_ptr[c]..self.col_ptr[c + 1]];
        // The pattern is built from the same pairs that are assembled: always present.
        self.col_ptr[c] + rows.binary_search(&r).unwrap_or(0)
    }

    /// `out = A x` for the symmetric matrix with upper-triangle values `v`.
    #[allow(dead_code)]
    pub fn matvec(&self, v: &[f64], x: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|o| *o = 0.0);
        for j in 0..self.n {
            let xj = x[j];
            let mut acc = 0.0;
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.row_idx[p];
                if i == j {
                    acc += v[p] * xj;
                } else {
                    out[i] += v[p] * xj;
                    acc += v[p] * x[i];
                }
            }
            out[j] += acc;
        }
    }
}

/// Degrees of freedom of one support.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SupportDofs {
    /// Rail node of the support.
    pub node: usize,
    /// Sleeper dof.
    pub sleeper: usize,
    /// Dof at the top of the ballast spring (the sleeper when there is no USP).
    pub ballast_top: usize,
}

/// The assembled track.
#[derive(Debug, Clone)]
pub(crate) struct Assembly {
    /// Node positions, m, increasing.
    pub nodes_x: Vec<f64>,
    /// Element `e` joins nodes `e` and `e + 1`.
    pub elements: Vec<BeamElement>,
    /// Rail vertical dof of each node.
    pub w_dof: Vec<usize>,
    /// Support dofs, in the model's support order.
    pub supports: Vec<SupportDofs>,
    /// Sparsity pattern.
    pub pattern: Pattern,
    /// Stiffness values on the pattern.
    pub k: Vec<f64>,
    /// Mass values.
    pub m: Vec<f64>,
    /// Damping values.
    pub c: Vec<f64>,
}

impl Assembly {
    /// Meshes and assembles `model` (validated here).
    pub fn new(model: &TrackModel) -> Result<Assembly, FeError> {
        model.validate()?;
        let nodes_x = mesh(model);
        let nn = nodes_x.len();
        let elements: Vec<BeamElement> = nodes_x
            .windows(2)
            .map(|w| {
                let sec = model.section_at(0.5 * (w[0] + w[1]));
                BeamElement::new(sec, w[1] - w[0], model.beam)
            })
            .collect();
        // Support nodes.
        let mut node_support = vec![None; nn];
        for (s, sup) in model.supports.iter().enumerate() {
            let i = nearest_node(&nodes_x, sup.x);
            if (nodes_x[i] - sup.x).abs() > MERGE_TOL || node_support[i].is_some() {
                return Err(FeError::invalid(
                    format!("supports[{s}].x"),
                    "supports must be more than 1 mm apart",
                ));
            }
            node_support[i] = Some(s);
        }
        let mut w_dof = vec![0; nn];
        let mut supports = vec![
            SupportDofs {
                node: 0,
                sleeper: 0,
                ballast_top: 0
            };
            model.supports.len()
        ];
        let mut n = 0;
        for i in 0..nn {
            w_dof[i] = n;
            n += 2;
            if let Some(s) = node_support[i] {
                let sleeper = n;
                n += 1;
                let ballast_top = if model.supports[s].usp.is_some() {
                    n += 1;
                    n - 1
                } else {
                    sleeper
                };
                supports[s] = SupportDofs {
                    node: i,
                    sleeper,
                    ballast_top,
                };
            }
        }
        // Pattern.
        let mut pairs = Vec::new();
        for e in 0..elements.len() {
            let d = [w_dof[e], w_dof[e] + 1, w_dof[e + 1], w_dof[e + 1] + 1];
            for &a in &d {
                for &b in &d {
                    if a <= b {
                        pairs.push((a, b));
                    }
                }
            }
        }
        for sd in &supports {
            let r = w_dof[sd.node];
            pairs.extend([(r, r), (r, sd.sleeper), (sd.sleeper, sd.sleeper)]);
            pairs.extend([
                (sd.sleeper, sd.ballast_top),
                (sd.ballast_top, sd.ballast_top),
            ]);
        }
        let pattern = Pattern::from_pairs(n, &mut pairs);
        let nnz = pattern.row_idx.len();
        let mut asm = Assembly {
            nodes_x,
            elements,
            w_dof,
            supports,
            pattern,
            k: vec![0.0; nnz],
            m: vec![0.0; nnz],
            c: vec![0.0; nnz],
        };
        asm.fill(model);
        Ok(asm)
    }

    fn fill(&mut self, model: &TrackModel) {
        let p = &self.pattern;
        for (e, el) in self.elements.iter().enumerate() {
            let d = [
                self.w_dof[e],
                self.w_dof[e] + 1,
                self.w_dof[e + 1],
                self.w_dof[e + 1] + 1,
            ];
            let (ke, me) = (el.stiffness(), el.mass());
            for a in 0..4 {
                for b in 0..4 {
                    if d[a] <= d[b] {
                        let q = p.index(d[a], d[b]);
                        self.k[q] += ke[a][b];
                        self.m[q] += me[a][b];
                    }
                }
            }
        }
        for (sd, sup) in self.supports.iter().zip(&model.supports) {
            let r = self.w_dof[sd.node];
            let mut link = |i: usize, j: usize, k: f64, c: f64| {
                for (a, b, s) in [(i, i, 1.0), (j, j, 1.0), (i, j, -1.0)] {
                    let q = p.index(a, b);
                    self.k[q] += s * k;
                    self.c[q] += s * c;
                }
            };
            link(r, sd.sleeper, sup.pad.stiffness, sup.pad.damping);
            if let Some(u) = sup.usp {
                link(sd.sleeper, sd.ballast_top, u.stiffness, u.damping);
            }
            let q = p.index(sd.ballast_top, sd.ballast_top);
            self.k[q] += sup.ballast.stiffness;
            self.c[q] += sup.ballast.damping;
            self.m[q] += sup.ballast_mass;
            let q = p.index(sd.sleeper, sd.sleeper);
            self.m[q] += sup.sleeper_mass;
        }
    }

    /// Element containing `x` (m) and the local coordinate `xi` in [0, 1].
    pub fn locate(&self, x: f64) -> Option<(usize, f64)> {
        let xs = &self.nodes_x;
        let n = xs.len();
        if !(x >= xs[0] && x <= xs[n - 1]) {
            return None;
        }
        let e = xs.partition_point(|&v| v <= x).saturating_sub(1).min(n - 2);
        let xi = ((x - xs[e]) / (xs[e + 1] - xs[e])).clamp(0.0, 1.0);
        Some((e, xi))
    }

    /// Rail dofs and shape-function weights of a vertical point at `x` (m): the rail
    /// displacement there is `sum w[k] u[d[k]]`, and a unit force there loads `d` with `w`.
    pub fn point(&self, x: f64) -> Option<([usize; 4], [f64; 4])> {
        self.point_in(x).map(|(_, d, w)| (d, w))
    }

    /// As [`Assembly::point`], with the element index first.
    pub fn point_in(&self, x: f64) -> Option<(usize, [usize; 4], [f64; 4])> {
        let (e, xi) = self.locate(x)?;
        let d = [
            self.w_dof[e],
            self.w_dof[e] + 1,
            self.w_dof[e + 1],
            self.w_dof[e + 1] + 1,
        ];
        Some((e, d, self.elements[e].shape(xi)))
    }

    /// Element nodal displacements `[w1, t1, w2, t2]` of element `e` from `u`.
    pub fn element_u(&self, e: usize, u: &[f64]) -> [f64; 4] {
        let (a, b) = (self.w_dof[e], self.w_dof[e + 1]);
        [u[a], u[a + 1], u[b], u[b + 1]]
    }

    /// Index of the node nearest to `x` (m).
    #[cfg(test)]
    pub fn nearest_node(&self, x: f64) -> usize {
        nearest_node(&self.nodes_x, x)
    }
}

fn nearest_node(xs: &[f64], x: f64) -> usize {
    let i = xs.partition_point(|&v| v < x);
    if i == 0 {
        0
    } else if i >= xs.len() {
        xs.len() - 1
    } else if (xs[i] - x).abs() < (x - xs[i - 1]).abs() {
        i
    } else {
        i - 1
    }
}

/// Node positions: the rail ends, every support and every zone boundary, with each interval
/// split into equal elements no longer than `element_length` (`far_element_length` away from
/// the crossing, [`TrackModel::element_length_for`]).
fn mesh(model: &TrackModel) -> Vec<f64> {
    let mut keys: Vec<f64> = vec![model.x_start, model.x_end];
    keys.extend(model.supports.iter().map(|s| s.x));
    for z in &model.rail_zones {
        for x in [z.x_from, z.x_to] {
            if x > model.x_start && x < model.x_end {
                keys.push(x);
            }
        }
    }
    keys.sort_by(f64::total_cmp);
    // Merge near-duplicates, keeping supports (they come before zone bounds only by value, so
    // prefer a support position when one is within the tolerance).
    let sup: Vec<f64> = model.supports.iter().map(|s| s.x).collect();
    let mut merged: Vec<f64> = Vec::with_capacity(keys.len());
    for x in keys {
        match merged.last_mut() {
            Some(last) if x - *last < MERGE_TOL => {
                if sup.contains(&x) {
                    *last = x;
                }
            }
            _ => merged.push(x),
        }
    }
    let mut nodes = vec![merged[0]];
    for w in merged.windows(2) {
        let len = w[1] - w[0];
        let el = model.element_length_for(w[0], w[1]);
        // `validate` bounds the rail to MAX_ELEMENTS elements of the shortest length, and
        // `el` is at least that length: the clamp never bites on a validated model.
        let n = crate::num::ceil_index(len / el - 1e-9, MAX_ELEMENTS).max(1);
        for k in 1..=n {
            nodes.push(if k == n {
                w[1]
            } else {
                w[0] + len * k as f64 / n as f64
            });
        }
    }
    nodes
}

#[cfg(test)]
mod tests {
    use super::super::model::RailSection;
    use super::super::test_inputs::plain_support;
    use super::*;

    #[test]
    fn mesh_puts_nodes_on_supports_and_symmetric_pattern() {
        let m = TrackModel::uniform(0.0, 6.0, 0.65, RailSection::uic54(), plain_support());
        let a = Assembly::new(&m).unwrap();
        for s in &m.supports {
            let i = a.nearest_node(s.x);
            assert!((a.nodes_x[i] - s.x).abs() < 1e-12);
        }
        assert!(a
            .nodes_x
            .windows(2)
            .all(|w| w[1] - w[0] <= 0.1 + 1e-12 && w[1] > w[0]));
        // Rigid-body check: K times a uniform rail+sleeper translation (pads unstretched)
        // leaves only the ballast forces; total equals the sum of ballast stiffnesses.
        let mut u = vec![1.0; a.pattern.n];
        for i in 0..a.nodes_x.len() {
            u[a.w_dof[i] + 1] = 0.0;
        }
        let mut f = vec![0.0; a.pattern.n];
        a.pattern.matvec(&a.k, &u, &mut f);
        let total: f64 = f.iter().sum();
        let expected: f64 = m.supports.iter().map(|s| s.ballast.stiffness).sum();
        assert!(
            (total - expected).abs() < 1e-6 * expected,
            "{total} {expected}"
        );
    }
}
