//! Time integration of the vehicle-track passage: Newmark's method (average acceleration by
//! default: unconditionally stable, second order, no numerical damping) with the constant
//! effective matrix `K + a0 M + a1 C` of the track factorised once; the Hertz contact is solved
//! exactly in every step (see `contact`), so there is no splitting error between vehicle,
//! contact and track.
//!
//! [`Simulator`] keeps the assembly and the factorisation: [`Simulator::set_model`] with a model
//! of the same structure (only support or section values changed) reuses the symbolic
//! factorisation and refactorises numerically.

use super::assemble::Assembly;
use super::contact::{solve_contact, Columns, ContactScratch};
use super::factor::SpdFactor;
use super::massdamping::MassDamping;
use super::model::{positive, TrackModel};
use super::monitor::ZoneMonitor;
use super::outputs::{finish, FeRunResult, FinishInput};
use super::settings::MAX_STEPS;
pub use super::settings::{Newmark, SimSettings};
use super::static_::static_solve;
use super::trajectory::Trajectory;
use super::vehicle::FeVehicle;
use super::FeError;
use crate::linalg::inverse as inverse_dense;

/// Newmark integration constants.
#[derive(Debug, Clone, Copy)]
struct Consts {
    dt: f64,
    gamma: f64,
    a: [f64; 6],
}

impl Consts {
    fn new(dt: f64, nm: Newmark) -> Consts {
        let (b, g) = (nm.beta, nm.gamma);
        Consts {
            dt,
            gamma: g,
            a: [
                1.0 / (b * dt * dt),
                g / (b * dt),
                1.0 / (b * dt),
                1.0 / (2.0 * b) - 1.0,
                g / b - 1.0,
                dt * (g / (2.0 * b) - 1.0),
            ],
        }
    }

    /// Effective values `K + a0 M + a1 C`.
    fn effective(&self, k: &[f64], m: &[f64], c: &[f64]) -> Vec<f64> {
        (0..k.len())
            .map(|i| k[i] + self.a[0] * m[i] + self.a[1] * c[i])
            .collect()
    }

    /// Weights `(w1, w2)` with `rhs = M w1 + C w2`.
    fn weights(&self, u: &[f64], v: &[f64], a: &[f64], w1: &mut [f64], w2: &mut [f64]) {
        let c = &self.a;
        for i in 0..u.len() {
            w1[i] = c[0] * u[i] + c[2] * v[i] + c[3] * a[i];
            w2[i] = c[1] * u[i] + c[4] * v[i] + c[5] * a[i];
        }
    }

    /// Newmark update of `v`, `a` given the new displacements `un` (old `u` overwritten), and
    /// the next step's weights `(w1, w2)` in the same pass.
    fn update(
        &self,
        u: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        un: &[f64],
        w1: &mut [f64],
        w2: &mut [f64],
    ) {
        let c = &self.a;
        for i in 0..u.len() {
            let an = c[0] * (un[i] - u[i]) - c[2] * v[i] - c[3] * a[i];
            let vn = v[i] + self.dt * ((1.0 - self.gamma) * a[i] + self.gamma * an);
            (u[i], v[i], a[i]) = (un[i], vn, an);
            w1[i] = c[0] * un[i] + c[2] * vn + c[3] * an;
            w2[i] = c[1] * un[i] + c[4] * vn + c[5] * an;
        }
    }
}

/// The track assembled and factorised for a time step, reusable across runs and edits.
#[derive(Debug)]
pub struct Simulator {
    model: TrackModel,
    asm: Assembly,
    factor: SpdFactor,
    consts: Consts,
    newmark: Newmark,
    a_factorised: bool,
    columns: Option<Columns>,
}

impl Simulator {
    /// Assembles `model` and analyses the matrix structure for steps of `time_step` (s).
    pub fn new(model: &TrackModel, time_step: f64, newmark: Newmark) -> Result<Simulator, FeError> {
        positive("settings.time_step", time_step)?;
        let asm = Assembly::new(model)?;
        let factor = SpdFactor::new(&asm.pattern)?;
        Ok(Simulator {
            model: model.clone(),
            asm,
            factor,
            consts: Consts::new(time_step, newmark),
            newmark,
            a_factorised: false,
            columns: None,
        })
    }

    /// The current track model.
    pub fn model(&self) -> &TrackModel {
        &self.model
    }

    /// Replaces the track model. Returns `true` when the symbolic factorisation was reused
    /// (same mesh and dof structure: only values changed), `false` when it was redone.
    pub fn set_model(&mut self, model: &TrackModel) -> Result<bool, FeError> {
        let asm = Assembly::new(model)?;
        let reused = self.factor.fits(&asm.pattern);
        if !reused {
            self.factor = SpdFactor::new(&asm.pattern)?;
        }
        self.asm = asm;
        self.model = model.clone();
        self.a_factorised = false;
        self.columns = None;
        Ok(reused)
    }

    /// Runs one passage of `vehicle` over `trajectory`.
    pub fn run(
        &mut self,
        vehicle: &FeVehicle,
        trajectory: &Trajectory,
        settings: &SimSettings,
    ) -> Result<FeRunResult, FeError> {
        settings.validate()?;
        vehicle.validate()?;
        trajectory.validate()?;
        if settings.time_step != self.consts.dt || settings.newmark != self.newmark {
            self.consts = Consts::new(settings.time_step, settings.newmark);
            self.newmark = settings.newmark;
            self.a_factorised = false;
            self.columns = None;
        }
        let vm = vehicle.matrices();
        let nw = vm.wheel_dof.len();
        let steps = crate::num::count(
            (settings.duration / settings.time_step).round().max(1.0),
            MAX_STEPS,
        )
        .ok_or_else(|| {
            FeError::invalid(
                "settings.time_step",
                format!(
                    "the duration over the time step is {} steps, more than {MAX_STEPS}",
                    crate::check::show(settings.duration / settings.time_step)
                ),
            )
        })?;
        // The memory budget before anything is tabulated or factorised: every step keeps each
        // wheel's force, the acceleration and two forces per support of the output zone
        // (twice: the filtered copies of `outputs::finish`).
        let kept = nw + 1 + 2 * ZoneMonitor::zone_supports(&self.model).len();
        #[allow(clippy::cast_precision_loss)] // an estimate
        let bytes = 2.0 * 8.0 * (steps + 1) as f64 * kept as f64;
        crate::memory::within_budget(
            &format!("the passage ({steps} steps, {kept} series kept at every step)",),
            bytes,
            "the duration, raise the time step or give the track a crossing zone (without \
             one, every sleeper's forces are kept)",
        )
        .map_err(|why| FeError::invalid("settings.duration", why))?;
        let t_end = steps as f64 * settings.time_step;
        let x0: Vec<f64> = vm
            .wheel_offset
            .iter()
            .map(|o| settings.leading_wheel_start_x + o)
            .collect();
        // Wheels stay at least 1 m inside the rail.
        let lo = x0.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = x0.iter().cloned().fold(f64::NEG_INFINITY, f64::max) + settings.speed * t_end;
        if lo < self.model.x_start + 1.0 || hi > self.model.x_end - 1.0 {
            return Err(FeError::invalid(
                "settings.leading_wheel_start_x",
                format!(
                    "the wheels travel over [{lo:.2}, {hi:.2}] m, which must lie 1 m inside the \
                     rail [{:.2}, {:.2}] m",
                    self.model.x_start, self.model.x_end
                ),
            ));
        }
        // The wheel must not skip elements: at most half the shortest element per step.
        let shortest = self
            .asm
            .elements
            .iter()
            .map(|e| e.length)
            .fold(f64::INFINITY, f64::min);
        if settings.speed * settings.time_step > 0.5 * shortest {
            return Err(FeError::invalid(
                "settings.time_step",
                format!(
                    "the wheels move {:.4} m per step of {} s, more than half the shortest rail \
                     element ({shortest:.4} m): the scheme cannot resolve the contact; use a \
                     step below {:.2e} s",
                    settings.speed * settings.time_step,
                    settings.time_step,
                    0.5 * shortest / settings.speed
                ),
            ));
        }
        let asm = &self.asm;
        let n = asm.pattern.n;
        let geometry = trajectory.sampled(lo, hi)?;
        // Static initial state.
        self.factor.factorize(&asm.k)?;
        self.a_factorised = false;
        let mut q_static = vehicle.static_wheel_loads();
        let mut u = vec![0.0; n];
        let mut zw = vec![0.0; nw];
        for _ in 0..20 {
            let loads: Vec<(f64, f64)> = x0.iter().cloned().zip(q_static.iter().cloned()).collect();
            u = static_solve(asm, &mut self.factor, &loads).ok_or_else(|| {
                FeError::invalid("settings.leading_wheel_start_x", "off the rail")
            })?;
            for i in 0..nw {
                let (d, w) = asm.point(x0[i]).unwrap_or(([0; 4], [0.0; 4]));
                let ur: f64 = (0..4).map(|k| w[k] * u[d[k]]).sum();
                zw[i] = ur + geometry.height(x0[i]) - (q_static[i] / vm.hertz).powf(2.0 / 3.0);
            }
            let q_new = vm
                .wheel_reactions(&zw)
                .ok_or_else(|| FeError::Solver("singular vehicle stiffness".into()))?;
            let change = q_new
                .iter()
                .zip(&q_static)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            q_static = q_new;
            if change < 1e-9 * q_static.iter().cloned().fold(1.0, f64::max) {
                break;
            }
        }
        let mut q = vm
            .static_state(&zw)
            .ok_or_else(|| FeError::Solver("singular vehicle stiffness".into()))?;
        // Effective matrices.
        let c = self.consts;
        self.factor
            .factorize(&c.effective(&asm.k, &asm.m, &asm.c))?;
        self.a_factorised = true;
        let nv = vm.n;
        let av: Vec<f64> = (0..nv * nv)
            .map(|ij| {
                let diag = if ij / nv == ij % nv {
                    vm.m[ij / nv]
                } else {
                    0.0
                };
                vm.k[ij] + c.a[0] * diag + c.a[1] * vm.c[ij]
            })
            .collect();
        let av_inv = inverse_dense(nv, &av)
            .ok_or_else(|| FeError::Solver("singular vehicle matrix".into()))?;
        // Columns of A^-1 over the nodes the wheels pass.
        let (e_lo, _) = asm.locate(lo).unwrap_or((0, 0.0));
        let (e_hi, _) = asm.locate(hi).unwrap_or((asm.elements.len() - 1, 0.0));
        let (n_lo, n_hi) = (e_lo, (e_hi + 1).min(asm.nodes_x.len() - 1));
        if !self
            .columns
            .as_ref()
            .is_some_and(|cl| cl.covers(n_lo, n_hi))
        {
            self.columns = Some(Columns::new(asm, &mut self.factor, n_lo, n_hi));
        }
        let cols = self
            .columns
            .as_ref()
            .ok_or_else(|| FeError::Solver("no columns".into()))?;
        let mc = MassDamping::new(&asm.pattern, &asm.m, &asm.c);
        // State.
        let (mut v, mut a) = (vec![0.0; n], vec![0.0; n]);
        let (mut qv, mut qa) = (vec![0.0; nv], vec![0.0; nv]);
        let (mut w1, mut w2, mut un) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut qn, mut rv) = (vec![0.0; nv], vec![0.0; nv]);
        let mut forces: Vec<Vec<f64>> = (0..nw).map(|i| vec![q_static[i]]).collect();
        let (zone_a, zone_b) = self.model.output_zone();
        let mut monitor = ZoneMonitor::new(asm, &self.model);
        let (acc_d, acc_w) = asm
            .point(settings.accel_point_x)
            .ok_or_else(|| FeError::invalid("settings.accel_point_x", "outside the rail"))?;
        let mut accel = vec![0.0];
        let mut n_prev = q_static.clone();
        let mut nf = vec![0.0; nw];
        let mut scratch = ContactScratch::default();
        let mut max_it = 0;
        let mut loss_steps = 0usize;
        let mut h = vec![0.0; nw * nw];
        let mut dstar = vec![0.0; nw];
        let mut pts = vec![(0usize, [0usize; 4], [0.0f64; 4]); nw];
        let (mut qw1, mut qw2) = (vec![0.0; nv], vec![0.0; nv]);
        c.weights(&u, &v, &a, &mut w1, &mut w2);
        c.weights(&q, &qv, &qa, &mut qw1, &mut qw2);
        for step in 1..=steps {
            let t = step as f64 * c.dt;
            // Track prediction without contact forces.
            mc.apply(&w1, &w2, &mut un);
            self.factor.solve(&mut un);
            // Vehicle prediction.
            for i in 0..nv {
                let mut s = vm.f[i] + vm.m[i] * qw1[i];
                for j in 0..nv {
                    s += vm.c[i * nv + j] * qw2[j];
                }
                rv[i] = s;
            }
            for i in 0..nv {
                qn[i] = (0..nv).map(|j| av_inv[i * nv + j] * rv[j]).sum();
            }
            // Contact.
            for i in 0..nw {
                let xi = x0[i] + settings.speed * t;
                pts[i] = asm.point_in(xi).unwrap_or((0, [0; 4], [0.0; 4]));
                let (_, d, w) = &pts[i];
                let ur: f64 = (0..4).map(|k| w[k] * un[d[k]]).sum();
                dstar[i] = ur + geometry.height(xi) - qn[vm.wheel_dof[i]];
            }
            for i in 0..nw {
                for j in 0..nw {
                    let (_, di, wi) = &pts[i];
                    let (ej, _, wj) = &pts[j];
                    let mut s = av_inv[vm.wheel_dof[i] * nv + vm.wheel_dof[j]];
                    for kj in 0..4 {
                        for ki in 0..4 {
                            s += wi[ki] * wj[kj] * cols.entry(di[ki], *ej, kj);
                        }
                    }
                    h[i * nw + j] = s;
                }
            }
            let it = solve_contact(&h, &dstar, vm.hertz, &n_prev, &mut scratch, &mut nf)?;
            max_it = max_it.max(it);
            for j in 0..nw {
                let (ej, _, wj) = &pts[j];
                for k in 0..4 {
                    cols.subtract(*ej, k, nf[j] * wj[k], &mut un);
                }
                for i in 0..nv {
                    qn[i] += nf[j] * av_inv[i * nv + vm.wheel_dof[j]];
                }
                forces[j].push(nf[j]);
                let xj = x0[j] + settings.speed * t;
                if nf[j] == 0.0 && xj >= zone_a && xj <= zone_b {
                    loss_steps += 1;
                }
            }
            std::mem::swap(&mut n_prev, &mut nf);
            c.update(&mut u, &mut v, &mut a, &un, &mut w1, &mut w2);
            c.update(&mut q, &mut qv, &mut qa, &qn, &mut qw1, &mut qw2);
            monitor.update(asm, &self.model, &u, &v, t);
            accel.push((0..4).map(|k| acc_w[k] * a[acc_d[k]]).sum());
        }
        Ok(finish(FinishInput {
            settings,
            model: &self.model,
            x0: &x0,
            forces: &forces,
            accel: &accel,
            monitor: &monitor,
            q_static: &q_static,
            steps,
            max_it,
            loss_time: loss_steps as f64 * c.dt,
        }))
    }
}

/// Runs one passage on a new [`Simulator`] (see [`Simulator::run`]).
pub fn simulate(
    model: &TrackModel,
    vehicle: &FeVehicle,
    trajectory: &Trajectory,
    settings: &SimSettings,
) -> Result<FeRunResult, FeError> {
    Simulator::new(model, settings.time_step, settings.newmark)?.run(vehicle, trajectory, settings)
}
