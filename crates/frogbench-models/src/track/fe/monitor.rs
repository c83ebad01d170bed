//! Step-by-step peaks of the track responses in the crossing zone.

use super::assemble::Assembly;
use super::model::TrackModel;
use super::outputs::{Constraints, Limits, SleeperPeaks};

/// A running maximum with where and when.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Peak {
    pub value: f64,
    pub x: f64,
    pub t: f64,
}

impl Peak {
    pub fn new() -> Peak {
        Peak {
            value: f64::NEG_INFINITY,
            x: f64::NAN,
            t: f64::NAN,
        }
    }

    pub fn offer(&mut self, v: f64, x: f64, t: f64) {
        if v > self.value {
            *self = Peak { value: v, x, t };
        }
    }

    /// The value, 0 when nothing was offered.
    pub fn get(&self) -> f64 {
        if self.value.is_finite() {
            self.value
        } else {
            0.0
        }
    }
}

/// Tracks the track-response peaks of the crossing zone step by step.
#[derive(Debug, Clone)]
pub(crate) struct ZoneMonitor {
    supports: Vec<usize>,
    nodes: Vec<usize>,
    elements: Vec<(usize, [[f64; 4]; 4])>,
    pub fbl: Peak,
    pub fsl: Peak,
    pub ur: Peak,
    pub usl: Peak,
    pub dp: Peak,
    pub mr: Peak,
    pub shr: Peak,
    pub per_support: Vec<[f64; 4]>,
    /// Per support, the pad force (force on the sleeper) and the ballast force at every step,
    /// N, for the low-frequency Fsl and Fbl (see `outputs::finish`).
    pub forces: Vec<[Vec<f64>; 2]>,
}

impl ZoneMonitor {
    /// The supports whose forces are kept at every step: those of the output zone.
    pub fn zone_supports(model: &TrackModel) -> Vec<usize> {
        let (a, b) = model.output_zone();
        (0..model.supports.len())
            .filter(|&s| (a - 1e-9..=b + 1e-9).contains(&model.supports[s].x))
            .collect()
    }

    pub fn new(asm: &Assembly, model: &TrackModel) -> ZoneMonitor {
        let (a, b) = model.output_zone();
        let inside = |x: f64| x >= a - 1e-9 && x <= b + 1e-9;
        let supports = ZoneMonitor::zone_supports(model);
        let nodes: Vec<usize> = (0..asm.nodes_x.len())
            .filter(|&i| inside(asm.nodes_x[i]))
            .collect();
        let elements = (0..asm.elements.len())
            .filter(|&e| inside(asm.nodes_x[e]) && inside(asm.nodes_x[e + 1]))
            .map(|e| (e, asm.elements[e].stiffness()))
            .collect();
        let n = supports.len();
        ZoneMonitor {
            supports,
            nodes,
            elements,
            fbl: Peak::new(),
            fsl: Peak::new(),
            ur: Peak::new(),
            usl: Peak::new(),
            dp: Peak::new(),
            mr: Peak::new(),
            shr: Peak::new(),
            per_support: vec![[f64::NEG_INFINITY; 4]; n],
            forces: vec![[Vec::new(), Vec::new()]; n],
        }
    }

    /// Takes the responses of displacements `u` and velocities `v` at time `t`.
    pub fn update(&mut self, asm: &Assembly, model: &TrackModel, u: &[f64], v: &[f64], t: f64) {
        for (k, &s) in self.supports.iter().enumerate() {
            let sd = &asm.supports[s];
            let sup = &model.supports[s];
            let x = sup.x;
            let r = asm.w_dof[sd.node];
            let fsl = sup.pad.stiffness * (u[sd.sleeper] - u[r])
                + sup.pad.damping * (v[sd.sleeper] - v[r]);
            let fbl = -(sup.ballast.stiffness * u[sd.ballast_top]
                + sup.ballast.damping * v[sd.ballast_top]);
            let usl = -u[sd.sleeper];
            let dp = u[sd.sleeper] - u[r];
            self.fsl.offer(fsl, x, t);
            self.fbl.offer(fbl, x, t);
            self.usl.offer(usl, x, t);
            self.dp.offer(dp, x, t);
            self.forces[k][0].push(fsl);
            self.forces[k][1].push(fbl);
            let p = &mut self.per_support[k];
            for (slot, val) in p.iter_mut().zip([fsl, fbl, usl, dp]) {
                *slot = slot.max(val);
            }
        }
        for &i in &self.nodes {
            self.ur.offer(-u[asm.w_dof[i]], asm.nodes_x[i], t);
        }
        for (e, k) in &self.elements {
            let ue = asm.element_u(*e, u);
            let f = |i: usize| (0..4).map(|j| k[i][j] * ue[j]).sum::<f64>();
            let (m1, m2, sh) = (-f(1), f(3), f(0));
            self.mr.offer(m1.abs(), asm.nodes_x[*e], t);
            self.mr.offer(m2.abs(), asm.nodes_x[e + 1], t);
            self.shr
                .offer(sh.abs(), 0.5 * (asm.nodes_x[*e] + asm.nodes_x[e + 1]), t);
        }
    }

    /// Support positions, m, in the order of `forces`.
    pub fn support_x(&self, model: &TrackModel) -> Vec<f64> {
        self.supports.iter().map(|&s| model.supports[s].x).collect()
    }

    /// Per-support peaks (SI), with the low-frequency pad and ballast force peaks
    /// `low[k] = [fsl, fbl]` (N).
    pub fn sleeper_peaks(&self, model: &TrackModel, low: &[[f64; 2]]) -> Vec<SleeperPeaks> {
        self.supports
            .iter()
            .zip(&self.per_support)
            .zip(low)
            .map(|((&s, p), l)| SleeperPeaks {
                x: model.supports[s].x,
                fsl: l[0],
                fbl: l[1],
                fsl_raw: p[0],
                fbl_raw: p[1],
                usl: p[2],
                dp: p[3],
            })
            .collect()
    }

    /// Constraint values against `limits`.
    pub fn constraints(&self, limits: &Limits) -> Constraints {
        Constraints {
            ur: self.ur.get() / limits.ur,
            usl: self.usl.get() / limits.usl,
            dp: self.dp.get() / limits.dp,
            mr: self.mr.get() / limits.mr,
            shr: self.shr.get() / limits.shr,
        }
    }
}
