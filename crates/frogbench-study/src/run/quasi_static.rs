//! The quasi-static evaluator: the crossing-side wheel rolled slowly along the crossing under
//! its static wheel load, the fast model behind the workbench's live editing.
//!
//! At each `x` of the grid the rail bodies are tabulated, the wheel (centred wheelset, no roll,
//! at the session's nominal radius) is lowered until the vertical Hertz forces on all bodies
//! carry the static wheel load ([`crate::contact::wheel_rail::WheelRailContact::height_for_load`]; inputs from
//! [`super::inputs::contact_inputs`]), and every loaded patch
//! gives its body's normal force, Hertz peak pressure S and contact position. No dynamics: no
//! impact amplification, no T-gamma (the creepages of a straight, steady wheelset vanish), so
//! the results are labelled "quasi-static" wherever they are shown. The dynamic moving-track
//! model implements the same [`RunModel`] and can replace it.

use super::inputs::ContactInputs;
use super::resolved::Resolver;
use super::{BodySeries, RunError, RunModel, RunRequest, RunResult};
use crate::contact::search::{
    search, GeometricContact, SurfaceTable, WheelPlacement, DEFAULT_GRID,
};
use crate::geometry::BodyKind;
use frogbench_models::units::to_mm;

/// The order in which body series are reported.
const BODY_ORDER: [BodyKind; 4] = [
    BodyKind::ClosureRail,
    BodyKind::WingRail,
    BodyKind::NoseRail,
    BodyKind::PlainRail,
];

/// The quasi-static evaluator (see the module docs).
#[derive(Debug, Default)]
pub struct QuasiStatic {
    /// Threads to spread the grid over; 0 means one per available core.
    pub threads: usize,
    /// The last resolved input (a measured crossing is read once across edits).
    resolver: std::sync::Mutex<Resolver>,
}

/// One position's contact: per body (in [`BODY_ORDER`]) force, pressure, y, s; and wheel z.
#[derive(Debug, Clone, Copy)]
struct Sample {
    wheel_z: f64,
    per_body: [[f64; 4]; 4],
}

impl QuasiStatic {
    /// The evaluator spreading its grid over `threads` threads (0: one per core).
    pub fn with_threads(threads: usize) -> QuasiStatic {
        QuasiStatic {
            threads,
            ..QuasiStatic::default()
        }
    }

    fn setup(&self, req: &RunRequest) -> Result<ContactInputs, RunError> {
        let setup = |e: String| RunError::Setup(e);
        let input = self
            .resolver
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .resolve(&req.session, &req.base)
            .map_err(|e| setup(e.to_string()))?;
        let geometry = input
            .crossing
            .geometry()
            .map_err(|e| setup(super::inputs::invalid(&req.session, "crossing", e).to_string()))?;
        Ok(ContactInputs::new(&input.wheel, geometry, &input.passage))
    }

    fn sample(
        st: &ContactInputs,
        x: f64,
        scratch: &mut Vec<GeometricContact>,
    ) -> Result<Sample, RunError> {
        let fail = |e: crate::contact::ContactError| RunError::At {
            x_mm: to_mm(x),
            why: e.to_string(),
        };
        let bodies = st.geometry.bodies_at(x);
        let tables: Vec<SurfaceTable> = bodies
            .iter()
            .map(|b| SurfaceTable::from_profile(&b.profile, DEFAULT_GRID))
            .collect();
        let refs: Vec<&SurfaceTable> = tables.iter().collect();
        let z = st
            .contact
            .height_for_load(st.placement, &refs, st.static_wheel_load)
            .map_err(fail)?;
        search(
            &st.contact.wheel,
            WheelPlacement { z, ..st.placement },
            &refs,
            &st.contact.search,
            scratch,
        );
        let mut per_body = [[f64::NAN; 4]; 4];
        let mut biggest = [0.0f64; 4];
        let at = WheelPlacement { z, ..st.placement };
        for c in scratch.iter().filter(|c| c.penetration > 0.0) {
            let Some(n) = st
                .contact
                .normal_patch(c, &at, refs[c.body])
                .map_err(fail)?
            else {
                continue;
            };
            let Some(k) = BODY_ORDER.iter().position(|&k| k == bodies[c.body].kind) else {
                continue;
            };
            let e = &mut per_body[k];
            e[0] = e[0].max(0.0) + n.normal.load;
            e[1] = if e[1].is_nan() {
                n.normal.p_max
            } else {
                e[1].max(n.normal.p_max)
            };
            if n.normal.load > biggest[k] {
                biggest[k] = n.normal.load;
                e[2] = c.y;
                e[3] = c.s_wheel;
            }
        }
        Ok(Sample {
            wheel_z: z,
            per_body,
        })
    }

    fn threads(&self, n: usize) -> usize {
        let t = match self.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            t => t,
        };
        t.clamp(1, n.max(1))
    }
}

/// Name of the threads that evaluate the contact along x.
pub const EVALUATOR_THREAD: &str = "frogbench-evaluator";

impl RunModel for QuasiStatic {
    fn label(&self) -> &'static str {
        "quasi-static"
    }

    fn run(&self, req: &RunRequest) -> Result<RunResult, RunError> {
        let st = self.setup(req)?;
        let xs = req.grid.points();
        if xs.is_empty() {
            return Err(RunError::Setup("the x grid is empty".into()));
        }
        let chunk = xs.len().div_ceil(self.threads(xs.len()));
        let samples: Result<Vec<Vec<Sample>>, RunError> = std::thread::scope(|scope| {
            let handles: Vec<_> = xs
                .chunks(chunk)
                .map(|part| {
                    let st = &st;
                    std::thread::Builder::new()
                        .name(EVALUATOR_THREAD.into())
                        .spawn_scoped(scope, move || {
                            let mut scratch = Vec::new();
                            part.iter()
                                .map(|&x| Self::sample(st, x, &mut scratch))
                                .collect::<Result<Vec<_>, _>>()
                        })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| match h {
                    Ok(h) => h.join().unwrap_or_else(|p| {
                        Err(RunError::Setup(format!(
                            "evaluator thread panicked: {}",
                            crate::run::panic_message(p.as_ref())
                        )))
                    }),
                    Err(e) => Err(RunError::Setup(format!("cannot start a thread: {e}"))),
                })
                .collect()
        });
        let samples: Vec<Sample> = samples?.into_iter().flatten().collect();
        let n = xs.len();
        let mut bodies = Vec::new();
        for (k, &kind) in BODY_ORDER.iter().enumerate() {
            if samples.iter().all(|s| s.per_body[k][0].is_nan()) {
                continue;
            }
            let mut b = BodySeries::empty(kind, n, false);
            for (i, s) in samples.iter().enumerate() {
                let [f, p, y, sw] = s.per_body[k];
                b.normal_force[i] = f;
                b.pressure[i] = p;
                b.contact_y[i] = y;
                b.s_wheel[i] = sw;
            }
            bodies.push(b);
        }
        let mut r = RunResult {
            model: self.label(),
            x: xs,
            wheel_z: samples.iter().map(|s| s.wheel_z).collect(),
            bodies,
            transition_zone: None,
            impact: None,
            max_force: 0.0,
            max_t_gamma: None,
            objective: None,
            model_constraints: Vec::new(),
        };
        r.finish();
        Ok(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::XGrid;
    use crate::session::Session;

    fn request(grid: XGrid) -> RunRequest {
        RunRequest {
            session: Session::default_session().into(),
            base: ".".into(),
            grid,
            model: Default::default(),
        }
    }

    #[test]
    fn the_reference_crossing_has_a_transition_and_an_impact_on_the_nose() {
        let r = QuasiStatic::default().run(&request(XGrid::fast())).unwrap();
        assert_eq!(r.x.len(), 301);
        let (a, b) = r.transition_zone.expect("transition zone");
        assert!(0.0 < a && a <= b && b < 1.05, "transition {a} .. {b}");
        let imp = r.impact.unwrap();
        // The static wheel on the nose shoulder (Kik-Piotrowski, the default), where the
        // sections of Paper D's rule bend with radii of 4.5 mm and more: 4-8 GPa (CONTACT's
        // exact solutions on this nose, docs/contact.md; a knee of 0.6-1.8 mm gave 10-14 GPa).
        // The impact lies beyond the transfer, on the nose between III and V.
        assert!(imp.pressure > 4e9 && imp.pressure < 8e9, "{imp:?}");
        assert!(imp.x > 0.3 && imp.x < 0.6, "{imp:?}");
        // Total vertical force carries the load everywhere (the force is normal, so slightly
        // above 89 kN on inclined patches); no body carries more than about the load.
        assert!(r.max_force > 88e3 && r.max_force < 100e3, "{}", r.max_force);
        assert!(r.body(BodyKind::NoseRail).is_some() && r.body(BodyKind::WingRail).is_some());
        assert!(r.max_t_gamma.is_none());
    }

    #[test]
    fn one_thread_and_two_threads_agree() {
        let g = XGrid {
            start: 0.2,
            end: 0.5,
            step: 0.02,
        };
        let a = QuasiStatic::with_threads(1).run(&request(g)).unwrap();
        let b = QuasiStatic::with_threads(2).run(&request(g)).unwrap();
        // NaN marks "no contact": compare the printed forms (NaN != NaN).
        assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }

    #[test]
    fn an_invalid_design_is_a_setup_error() {
        let mut req = request(XGrid::fast());
        std::sync::Arc::make_mut(&mut req.session)
            .crossing
            .flangeway_mm = 5.0;
        let e = QuasiStatic::default().run(&req).unwrap_err();
        assert!(e.to_string().contains("flangeway_mm"), "{e}");
    }
}

#[cfg(test)]
mod measured_tests {
    use super::*;
    use crate::run::XGrid;
    use crate::session::{ProfileRef, Session};

    #[test]
    fn a_measured_crossing_runs() {
        // The CONTACT testbank's artificial nose (profiles/measured/cross_nose.slcs) alone.
        let mut s = Session::default_session();
        s.profiles.measured_crossing = vec![ProfileRef {
            library: None,
            path: Some("profiles/measured/cross_nose.slcs".into()),
            checksum: None,
            body: Some(BodyKind::NoseRail),
            ..Default::default()
        }];
        let req = RunRequest {
            session: s.into(),
            base: crate::REPO_ROOT.into(),
            grid: XGrid {
                start: -0.1,
                end: 0.1,
                step: 0.02,
            },
            model: Default::default(),
        };
        let r = QuasiStatic::default().run(&req).unwrap();
        let nose = r.body(BodyKind::NoseRail).expect("contact on the nose");
        assert!(nose.pressure.iter().all(|p| p.is_finite() && *p > 1e8));
        assert_eq!(r.impact.map(|i| i.body), Some(BodyKind::NoseRail));
    }
}
