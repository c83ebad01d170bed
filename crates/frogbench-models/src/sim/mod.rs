//! The moving-track vehicle-turnout simulation (thesis 2.2; Papers C 3, D 2, E 3;
//! docs/simulation.md): a vehicle configuration (one wheelset, a bogie, the full
//! vehicle) runs at constant speed over the crossing; under every wheel a moving track; the
//! wheel-rail contact of every wheel at every step through the contact module, on the rail
//! bodies of the crossing geometry (crossing-side wheel) or the plain stock rail and the check
//! rail (opposite wheel). Output: the leading wheelset's series at the output rate
//! ([`series::Series`]); the damage indices are in `crate::damage`.
//!
//! Use: [`Prepared::new`] once per design with its [`PassageInputs`] (tabulates the rail
//! bodies, builds the model, finds the static equilibrium), then [`Prepared::run`] (any number
//! of times: it does not change the prepared state). The passages over one crossing that
//! differ in other inputs (wheel, speed, friction, alignment, load, vehicle) share its
//! tabulated rail bodies: [`PreparedCrossing::new`] once, then [`Prepared::on_crossing`]
//! for each, the same prepared passage as [`Prepared::new`]'s. The inputs of a session's design are
//! built by `crate::run::inputs`; the assessment against the reference design (damage
//! indices, objective) is `crate::run::assess`.

pub mod alignment;
pub mod assemble;
pub mod budget;
pub mod integrate;
pub mod model;
mod numerics;
pub mod rails;
pub mod series;
mod statics;
pub mod wheel;

pub use budget::{MAX_OUTPUT_SAMPLES, MAX_TIME_STEPS};
pub use numerics::Numerics;

use crate::contact::search::{SurfaceTable, DEFAULT_GRID};
use crate::contact::sweep::WheelsetGeometry;
use crate::contact::wheel_rail::WheelRailContact;
use crate::contact::{ContactError, FastsimOptions, TractionBound};
use crate::geometry::{BodyKind, CrossingGeometry};
use crate::profile::Profile;
use crate::track::moving::{Kelvin, MovingTrack, TrackData};
use crate::vehicle::{VehicleData, VehicleModel};
use std::sync::Arc;
use thiserror::Error;

/// Why a simulation could not run. Derailment is not an error: see [`Passage::derailment`].
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// The session, a data file or a profile cannot be used (bad input).
    #[error("{0}")]
    Input(String),
    /// The contact module refused an evaluation.
    #[error("contact at x = {x_m:.3} m: {source}")]
    Contact {
        /// Position of the wheelset, m from TP.
        x_m: f64,
        /// The contact error.
        source: ContactError,
    },
    /// The state became non-finite (the time step is too large for the model).
    #[error("the simulation diverged at x = {x_m:.3} m (time step too large?)")]
    Diverged {
        /// Position of the leading wheelset, m from TP.
        x_m: f64,
    },
    /// The passage would exceed its budget of samples, memory or time steps.
    #[error(transparent)]
    Budget(#[from] budget::BudgetError),
}

/// How a wheel left the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DerailmentReason {
    /// The wheel moved more than 20 mm towards the field side of its rail: its flange climbed
    /// over the rail head.
    FlangeClimb,
    /// The wheel moved more than 20 mm towards the gauge side of its rail: it ran off the
    /// rail head into the track.
    RailRunOff,
    /// The wheel's tape circle rose more than 15 mm above the rail top.
    WheelLift,
    /// A wheel had no contact for more than 1 m of travel.
    LossOfContact,
}

/// A derailment, reported as a result.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Derailment {
    /// Position of the derailed wheelset, m from TP.
    pub x: f64,
    /// Index of the wheelset (0 = leading).
    pub wheelset: usize,
    /// Whether it is the crossing-side wheel.
    pub crossing_side: bool,
    /// What happened.
    pub reason: DerailmentReason,
}

/// The result of one passage.
#[derive(Debug, Clone)]
pub struct Passage {
    /// The leading wheelset's series (unfiltered).
    pub series: series::Series,
    /// A derailment, if one happened (the series stops there).
    pub derailment: Option<Derailment>,
    /// Time steps taken.
    pub stats: integrate::RunStats,
    /// Work of the contact evaluations, summed over the wheels.
    pub work: wheel::WorkCounts,
    /// The static wheel load, N.
    pub static_wheel_load: f64,
    /// The vehicle configuration.
    pub model: VehicleModel,
    /// Simulated time, s.
    pub duration: f64,
}

/// A design prepared for simulation (module docs).
#[derive(Clone)]
pub struct Prepared {
    geometry: Arc<dyn CrossingGeometry>,
    model: model::Model,
    q0: Vec<f64>,
    v0: Vec<f64>,
    stepping: integrate::Stepping,
    static_wheel_load: f64,
    vehicle: VehicleModel,
}

fn input(e: impl std::fmt::Display) -> SimError {
    SimError::Input(e.to_string())
}

/// The values of a passage besides its profiles, geometry, data files and alignment, SI (the
/// study layer converts a session's edge units into it once).
#[derive(Debug, Clone, PartialEq)]
pub struct PassageSettings {
    /// Vertical rail pad (N/m, N s/m).
    pub rail_pad: Kelvin,
    /// Vertical ballast per rail seat (N/m, N s/m).
    pub ballast: Kelvin,
    /// Track gauge, m.
    pub gauge: f64,
    /// Flange-back distance of the wheelsets, m.
    pub flange_back_distance: f64,
    /// Nominal wheel rolling radius, m.
    pub wheel_radius: f64,
    /// Static wheel load, N.
    pub static_wheel_load: f64,
    /// Wheel-rail friction coefficient.
    pub friction: f64,
    /// Train speed, m/s.
    pub speed: f64,
    /// Start of the passage, m from TP.
    pub x_start: f64,
    /// End of the passage, m from TP.
    pub x_end: f64,
    /// Output sampling rate, Hz.
    pub output_rate: f64,
    /// Time steps, crossing zone, rail tabulation, FASTSIM grid (units in the field names).
    pub numerics: Numerics,
}

/// Everything a passage needs, loaded and in SI (built from a session's resolved input by the
/// study layer, `run::resolved`).
#[derive(Clone)]
pub struct PassageInputs<'a> {
    /// The wheel profile (tape-circle convention).
    pub wheel: &'a Profile,
    /// The plain (stock) rail profile in track coordinates, used when the crossing geometry
    /// has no closure rail.
    pub rail: &'a Profile,
    /// The crossing geometry under the crossing-side wheel.
    pub geometry: Arc<dyn CrossingGeometry>,
    /// The vehicle configuration.
    pub vehicle: VehicleModel,
    /// The vehicle's masses, inertias and suspensions.
    pub vehicle_data: &'a VehicleData,
    /// The track data (rail, sleepers, check rail).
    pub track_data: &'a TrackData,
    /// The passage's values in SI (track, wheelset, load, friction, speed, range, numerics).
    pub settings: PassageSettings,
    /// The track alignment (rail offsets along the track).
    pub alignment: alignment::Alignment,
}

/// A crossing geometry with its rail bodies tabulated along the track: the part of a
/// passage's preparation that depends on the design and the rail tabulation step alone, so
/// that the passages over one crossing (other wheels, speeds, friction values, alignments,
/// loads, vehicles) share it ([`Prepared::on_crossing`]).
#[derive(Clone)]
pub struct PreparedCrossing {
    geometry: Arc<dyn CrossingGeometry>,
    table_step: f64,
    tables: Arc<rails::RailTables>,
}

impl PreparedCrossing {
    /// Tabulates `geometry` every `numerics.table_step` along the track.
    pub fn new(geometry: Arc<dyn CrossingGeometry>, numerics: &Numerics) -> PreparedCrossing {
        let table_step = numerics.table_step;
        let tables = Arc::new(rails::RailTables::new(
            geometry.as_ref(),
            table_step,
            DEFAULT_GRID,
        ));
        PreparedCrossing {
            geometry,
            table_step,
            tables,
        }
    }

    /// The crossing geometry.
    pub fn geometry(&self) -> &Arc<dyn CrossingGeometry> {
        &self.geometry
    }

    /// Whether these are the tables of `geometry` (the same value) at step `step`, m.
    fn fits(&self, geometry: &Arc<dyn CrossingGeometry>, step: f64) -> bool {
        std::ptr::addr_eq(Arc::as_ptr(&self.geometry), Arc::as_ptr(geometry))
            && self.table_step.to_bits() == step.to_bits()
    }
}

impl Prepared {
    /// Prepares a passage: tabulates the rail bodies, builds the model and finds the static
    /// equilibrium.
    pub fn new(inputs: PassageInputs<'_>) -> Result<Prepared, SimError> {
        Self::build(inputs, None)
    }

    /// As [`Prepared::new`] on the rail tables of `crossing` when `inputs.geometry` is that
    /// crossing's geometry (the same value) at the same tabulation step, else (another
    /// geometry) tabulated afresh: the same prepared passage either way.
    pub fn on_crossing(
        inputs: PassageInputs<'_>,
        crossing: &PreparedCrossing,
    ) -> Result<Prepared, SimError> {
        Self::build(inputs, Some(crossing))
    }

    fn build(
        inputs: PassageInputs<'_>,
        crossing: Option<&PreparedCrossing>,
    ) -> Result<Prepared, SimError> {
        let geo = inputs.geometry;
        let p = &inputs.settings;
        let vehicle = inputs.vehicle;
        let track = MovingTrack::new(inputs.track_data, p.rail_pad, p.ballast);
        let n = &p.numerics;
        // The budget first: nothing is tabulated for a passage that cannot run.
        let stepping = budget::stepping(
            (p.x_start, p.x_end),
            p.speed,
            p.output_rate,
            (n.fine_step, n.far_step),
            (n.fine_zone[0], n.fine_zone[1]),
        )?;
        let r0 = p.wheel_radius;
        let gauge = p.gauge;
        let q = p.static_wheel_load;
        let geom = WheelsetGeometry::new(gauge, p.flange_back_distance, r0);
        let mut contact = WheelRailContact::new(
            SurfaceTable::from_profile(inputs.wheel, DEFAULT_GRID),
            r0,
            p.friction,
            0.5 * gauge,
        );
        contact.fastsim =
            FastsimOptions::new(n.fastsim_grid, n.fastsim_grid, TractionBound::Parabolic)
                .map_err(input)?;
        contact.model = n.contact_model;
        let asm =
            assemble::assemble(vehicle, inputs.vehicle_data, q, r0).map_err(|e| input(e.0))?;
        let step = n.table_step;
        let tables = match crossing.filter(|c| c.fits(&geo, step)) {
            Some(c) => Arc::clone(&c.tables),
            None => Arc::new(rails::RailTables::new(geo.as_ref(), step, DEFAULT_GRID)),
        };
        let stock = match tables.closure_rail() {
            Some(t) => rails::RailView {
                tables: vec![t],
                kinds: vec![BodyKind::PlainRail],
                version: rails::VERSION_STOCK,
            },
            None => rails::RailView::single(
                BodyKind::PlainRail,
                inputs.rail,
                DEFAULT_GRID,
                rails::VERSION_STOCK,
            )
            .ok_or_else(|| input("the rail profile has no running surface"))?,
        };
        let nb = asm.bodies.len() * assemble::NQ;
        let slot = |side: f64, track: usize, view: rails::RailView| model::WheelSlot {
            side,
            contact: wheel::WheelContact::new(contact.clone()),
            view,
            track,
            placement: crate::contact::search::WheelPlacement {
                y: geom.tape_y,
                z: 0.0,
                roll: 0.0,
            },
            check_force: 0.0,
        };
        let sets = (0..asm.wheelsets.len())
            .map(|i| model::WheelsetSlot {
                body: asm.wheelsets[i],
                offset: asm.offsets[i],
                wheels: [
                    slot(1.0, nb + 2 * i * model::NT, rails::RailView::default()),
                    slot(-1.0, nb + (2 * i + 1) * model::NT, stock.clone()),
                ],
            })
            .collect::<Vec<_>>();
        let speed = p.speed;
        let mut m = model::Model {
            n: nb + 2 * sets.len() * model::NT,
            sets,
            asm,
            inv_mass: Vec::new(),
            damp: Vec::new(),
            damp_fixed: Vec::new(),
            track,
            geom,
            half_gauge: 0.5 * gauge,
            speed,
            x_start: p.x_start,
            rails: tables,
            stock,
            check: model::CheckRail::new(&inputs.track_data.check_rail),
            alignment: inputs.alignment,
        };
        m.init_masses();
        let (q0, v0) = statics::equilibrium(&mut m, q)?;
        Ok(Prepared {
            geometry: geo,
            model: m,
            q0,
            v0,
            stepping,
            static_wheel_load: q,
            vehicle,
        })
    }

    /// The crossing geometry of the design.
    pub fn geometry(&self) -> &dyn CrossingGeometry {
        self.geometry.as_ref()
    }

    /// Turns the contact caches of `wheel` on or off (on by default; for tests).
    pub fn set_caching(&mut self, on: bool) {
        for s in &mut self.model.sets {
            for w in &mut s.wheels {
                w.contact.caching = on;
            }
        }
    }

    /// Turns the looser reuse of the searches after the crossing zone on (the default) or off
    /// (for tests: [`integrate::Stepping::settling`]).
    pub fn set_settling(&mut self, on: bool) {
        self.stepping.settling = on;
    }

    /// Runs the passage.
    pub fn run(&self) -> Result<Passage, SimError> {
        let mut m = self.model.clone();
        let mut series =
            series::Series::new(1.0 / self.stepping.period, self.stepping.intervals + 1);
        let (stats, derailment) = integrate::run(
            &mut m,
            self.q0.clone(),
            self.v0.clone(),
            &self.stepping,
            &mut series,
        )?;
        let work = integrate::work_so_far(&m);
        Ok(Passage {
            duration: series.t.last().copied().unwrap_or(0.0),
            series,
            derailment,
            stats,
            work,
            static_wheel_load: self.static_wheel_load,
            model: self.vehicle,
        })
    }
}
