//! The moving-track passage (`crate::sim`) behind the workbench's live view: one passage of
//! the session's vehicle over the crossing, its damage indices (`crate::damage`) and the
//! objective and dynamic constraints against the reference design run by the same model
//! (`crate::run::assess`, cached so that each reference passage runs once).
//!
//! The series shown are the 500 Hz low-pass filtered force, pressure S and T-gamma W of the
//! crossing-side bodies (as the thesis plots them), sampled at the passage's output rate,
//! `NaN` where the unfiltered force of the body is below [`CONTACT_FRACTION`] of the static
//! load. The transition zone, the impact location and the maxima of W and F are the damage
//! module's (first nose contact .. last wing contact; largest filtered pressure on the nose;
//! W and F summed over the crossing-side bodies, inside the crossing zone).
//!
//! Fast configuration ([`MovingTrack::fast`]): the passage is shortened to start 3 m before
//! the crossing zone (`run.numerics.fine_zone_m`) and to end 1.5 m after it ([`FAST`], a
//! [`PassageCut`] of the resolved input's passage, the session untouched); the static
//! equilibrium the run starts from is computed at its first position, so this changes only
//! the run-in length. The session's own range is used when it is shorter.

use super::assess::{Assessment, ReferenceCache};
use super::resolved::PassageCut;
use super::{BodySeries, Impact, RunError, RunModel, RunRequest, RunResult};
use crate::damage::CONTACT_FRACTION;
use crate::geometry::BodyKind;
use crate::sim::series::Channel;
use crate::sim::SimError;
use frogbench_models::units::to_mm;
use std::sync::Mutex;

/// Run-in before the crossing zone in the fast configuration, m.
pub const FAST_RUN_IN: f64 = 3.0;
/// Run-out after the crossing zone in the fast configuration, m.
pub const FAST_RUN_OUT: f64 = 1.5;
/// The cut of the fast configuration's passages.
pub const FAST: PassageCut = PassageCut {
    run_in: FAST_RUN_IN,
    run_out: FAST_RUN_OUT,
};

/// The moving-track passage as a [`RunModel`] (see the module docs).
#[derive(Debug, Default)]
pub struct MovingTrack {
    /// Shorten the passage to the fast configuration (module docs).
    pub fast: bool,
    cache: Mutex<ReferenceCache>,
}

impl MovingTrack {
    /// The model; `fast` selects the fast configuration.
    pub fn new(fast: bool) -> MovingTrack {
        MovingTrack {
            fast,
            cache: Mutex::new(ReferenceCache::default()),
        }
    }

    /// The cut of this model's passages: [`FAST`] in the fast configuration, else none (the
    /// session's range).
    pub fn cut(&self) -> Option<PassageCut> {
        self.fast.then_some(FAST)
    }

    /// Reference passages run so far (not found in the cache).
    pub fn reference_runs(&self) -> usize {
        self.cache.lock().map_or(0, |c| c.runs)
    }
}

fn run_error(e: SimError) -> RunError {
    match e {
        SimError::Input(m) => RunError::Setup(m),
        SimError::Budget(b) => RunError::Setup(b.render(super::session_key)),
        SimError::Contact { x_m, source } => RunError::At {
            x_mm: to_mm(x_m),
            why: source.to_string(),
        },
        SimError::Diverged { x_m } => RunError::At {
            x_mm: to_mm(x_m),
            why: "the simulation diverged (time step too large?)".into(),
        },
    }
}

/// The workbench's result of an assessment, reported on `req.grid`'s span.
pub fn result_of(a: &Assessment, req: &RunRequest, label: &'static str) -> RunResult {
    let s = &a.passage.series;
    let keep: Vec<usize> = (0..s.len())
        .filter(|&i| s.x[i] >= req.grid.start && s.x[i] <= req.grid.end)
        .collect();
    let threshold = CONTACT_FRACTION * a.passage.static_wheel_load;
    let mut bodies = Vec::new();
    for kind in [
        BodyKind::ClosureRail,
        BodyKind::WingRail,
        BodyKind::NoseRail,
        BodyKind::PlainRail,
    ] {
        let c = Channel::of(kind);
        let ci = Channel::ALL.iter().position(|&q| q == c).unwrap_or(0);
        let raw = &s.channels[ci];
        if !keep.iter().any(|&i| raw.normal_force[i] > threshold) {
            continue;
        }
        let [f, p, w] = &a.filtered.channels[ci];
        let mut b = BodySeries::empty(kind, keep.len(), true);
        let tg = b.t_gamma.get_or_insert_with(Vec::new);
        for (j, &i) in keep.iter().enumerate() {
            if raw.normal_force[i] > threshold {
                tg[j] = w[i];
                b.normal_force[j] = f[i];
                b.pressure[j] = p[i];
                b.contact_y[j] = raw.y_rail[i];
                b.s_wheel[j] = raw.s_wheel[i];
            }
        }
        bodies.push(b);
    }
    let ind = &a.indices;
    let mut r = RunResult {
        model: label,
        x: keep.iter().map(|&i| s.x[i]).collect(),
        wheel_z: keep.iter().map(|&i| s.wheel_z[i]).collect(),
        bodies,
        transition_zone: None,
        impact: None,
        max_force: 0.0,
        max_t_gamma: None,
        objective: Some(a.objectives.objective),
        model_constraints: a.objectives.constraints.clone(),
    };
    r.finish();
    // The damage module's definitions (as `frogbench simulate` reports them): W and F summed
    // over the crossing-side bodies, the transition from the unfiltered series, the impact on
    // the nose.
    r.max_t_gamma = Some(ind.max_t_gamma.0);
    r.max_force = ind.max_normal_force.0;
    r.transition_zone = ind.transition_start.zip(ind.transition_end);
    r.impact = ind.impact.map(|(x, p)| Impact {
        x,
        pressure: p,
        body: BodyKind::NoseRail,
    });
    r
}

impl RunModel for MovingTrack {
    fn label(&self) -> &'static str {
        "dynamic"
    }

    fn run(&self, req: &RunRequest) -> Result<RunResult, RunError> {
        // A run that panicked while holding the cache may have left it half-updated: start
        // the next one from an empty cache instead of failing every run after it.
        let mut cache = self.cache.lock().unwrap_or_else(|poisoned| {
            let mut c = poisoned.into_inner();
            *c = ReferenceCache::default();
            c
        });
        self.cache.clear_poison();
        let a = cache
            .assess_cut(&req.session, &req.base, self.cut())
            .map_err(run_error)?;
        Ok(result_of(&a, req, self.label()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::XGrid;
    use crate::session::Session;

    fn request(s: Session) -> RunRequest {
        RunRequest {
            session: s.into(),
            base: ".".into(),
            grid: XGrid::fast(),
            model: crate::run::ModelKind::Dynamic,
        }
    }

    #[test]
    fn the_fast_passage_of_the_reference_fills_t_gamma_the_transition_and_the_impact() {
        let m = MovingTrack::new(true);
        let r = m.run(&request(Session::default_session())).unwrap();
        assert_eq!(r.model, "dynamic");
        // Output at 5 kHz and 140 km/h: a sample every 7.8 mm over the 1.5 m of the grid.
        assert!(r.x.len() > 150 && r.x.len() < 250, "{}", r.x.len());
        let nose = r.body(BodyKind::NoseRail).expect("nose contact");
        assert!(nose.t_gamma.as_ref().unwrap().iter().any(|w| *w > 0.0));
        let (a, b) = r.transition_zone.expect("transition zone");
        assert!(0.0 < a && a <= b && b < 1.0, "{a} {b}");
        // Paper E 5.1.3 puts the reference's impact inside 250-650 mm from TP.
        let imp = r.impact.unwrap();
        assert!(imp.x > 0.25 && imp.x < 0.65, "{imp:?}");
        assert!(r.max_t_gamma.unwrap() > 0.0);
        // The design is its own reference ("auto" finds the same design): objective 1.
        assert!((r.objective.unwrap() - 1.0).abs() < 1e-12);
        let names: Vec<&str> = r
            .model_constraints
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        assert!(names.contains(&"normal force <= reference"), "{names:?}");
        assert!(names.contains(&"no danger-zone contact"), "{names:?}");
        assert_eq!(m.reference_runs(), 0);
    }

    #[test]
    fn fast_shortens_only_the_run_in_and_run_out() {
        let s = Session::default_session();
        let cut = |s: &Session| {
            let mut p = crate::run::resolved::passage_settings(s);
            FAST.apply(&mut p);
            (p.x_start, p.x_end)
        };
        assert_eq!(cut(&s), (-4.0, 3.0));
        assert_eq!(MovingTrack::new(true).cut(), Some(FAST));
        assert_eq!(MovingTrack::new(false).cut(), None);
        let mut short = s.clone();
        short.run.x_start_m = -2.0;
        assert_eq!(cut(&short).0, -2.0);
    }

    #[test]
    fn the_fast_run_is_the_full_run_of_the_session_over_the_cut_range() {
        // The cut is a setting of the run: the same passage, to the bit, as a session whose
        // own range is the cut one (reference included).
        let s = Session::default_session();
        let fast = MovingTrack::new(true).run(&request(s.clone())).unwrap();
        let mut short = s;
        (short.run.x_start_m, short.run.x_end_m) = (-4.0, 3.0);
        let full = MovingTrack::new(false).run(&request(short)).unwrap();
        assert_eq!(fast.x, full.x);
        assert_eq!(fast.wheel_z, full.wheel_z);
        assert_eq!(fast.max_force.to_bits(), full.max_force.to_bits());
        assert_eq!(
            fast.objective.map(f64::to_bits),
            full.objective.map(f64::to_bits)
        );
    }

    #[test]
    fn a_bad_vehicle_is_a_setup_error() {
        let mut s = Session::default_session();
        s.vehicle.file = "no_such_vehicle.toml".into();
        let e = MovingTrack::new(true).run(&request(s)).unwrap_err();
        assert!(matches!(e, RunError::Setup(_)), "{e}");
    }

    #[test]
    fn a_run_that_panics_holding_the_cache_does_not_fail_the_next_one() {
        let m = MovingTrack::new(true);
        // A run that panics while it holds the reference cache (the workbench issue's
        // `gauge_mm = 1e300`, refused by the loader now): poison the cache as it did.
        let _ = std::thread::scope(|scope| {
            scope
                .spawn(|| {
                    let _held = m.cache.lock();
                    panic!("a model panicking while it holds the reference cache");
                })
                .join()
        });
        assert!(m.cache.is_poisoned());
        let r = m.run(&request(Session::default_session()));
        assert!(r.is_ok(), "{:?}", r.err());
        assert!(!m.cache.is_poisoned());
    }
}
