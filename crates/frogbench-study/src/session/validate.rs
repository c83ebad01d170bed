//! The checks of a session after parsing: ranges of every value and the combinations (the
//! reference, the profile references, the crossing design), each naming its key.

use super::{DatumKind, Session, SessionError, SCHEMA};
use crate::check::{self, RangeError};
use crate::profile_io::LengthUnit;
use crate::ranges::{self, Scope};
use frogbench_models::units::to_mm;

pub use crate::check::X_LIMIT_M;

/// The session keys of plain numbers of the vehicle, track and run settings that have a
/// physical range in the range table (`crate::ranges::RANGES`, with the
/// reasons). The loader refuses anything outside; the workbench's fields take their bounds
/// from the same table.
pub const PHYSICAL_KEYS: [&str; 14] = [
    "vehicle.static_wheel_load_kn",
    "vehicle.wheel_radius_mm",
    "vehicle.flange_back_distance_mm",
    "track.rail_pad_stiffness_mn_per_m",
    "track.ballast_stiffness_mn_per_m",
    "track.rail_pad_damping_kns_per_m",
    "track.ballast_damping_kns_per_m",
    "track.gauge_mm",
    "run.speed_kmh",
    "run.x_start_m",
    "run.x_end_m",
    "run.output_rate_hz",
    "run.lowpass_hz",
    "run.friction",
];

/// The physical range `(lowest, highest)` of session key `key`, if it has one (the models'
/// range table).
pub fn physical_range(key: &str) -> Option<(f64, f64)> {
    ranges::find(Scope::Study, key).map(|r| (r.lower, r.upper))
}

/// `value` of session key `key` checked against the range table (under the range of
/// `table_key`, e.g. `run.irregularities.amplitude_mm` for `run.irregularities[2].amplitude_mm`).
fn ranged(table_key: &str, key: &str, value: f64) -> Result<f64, RangeError> {
    match ranges::find(Scope::Study, table_key) {
        Some(r) => r.check_as(key, value),
        None => ranges::check(Scope::Study, key, value),
    }
}

impl Session {
    /// Checks ranges and combinations, naming the key of the first problem.
    pub fn validate(&self, origin: &str) -> Result<(), SessionError> {
        let bad = |key: &str, why: String| SessionError::Invalid {
            line: 0,
            path: origin.to_string(),
            key: key.to_string(),
            why,
        };
        if self.schema != SCHEMA {
            return Err(bad(
                "schema",
                format!(
                    "this build reads schema {SCHEMA}, the file has {}",
                    self.schema
                ),
            ));
        }
        for (key, r) in self.profile_refs() {
            match (&r.library, &r.path) {
                (Some(_), None) | (None, Some(_)) => {}
                _ => {
                    return Err(bad(
                        &key,
                        "give exactly one of `library` or `path`".to_string(),
                    ))
                }
            }
        }
        let r = &self.run;
        for (key, value) in self.physical_values() {
            ranged(key, key, value).map_err(|e: RangeError| bad(&e.key, e.why()))?;
        }
        if r.x_end_m.partial_cmp(&r.x_start_m) != Some(std::cmp::Ordering::Greater) {
            return Err(bad(
                "run.x_end_m",
                format!(
                    "must be beyond run.x_start_m ({} m), found {} m",
                    check::show(r.x_start_m),
                    check::show(r.x_end_m)
                ),
            ));
        }
        if self.run.lowpass_hz >= 0.5 * self.run.output_rate_hz {
            return Err(bad(
                "run.lowpass_hz",
                format!(
                    "must be below half the output rate ({} Hz), found {} Hz",
                    check::show(0.5 * self.run.output_rate_hz),
                    check::show(self.run.lowpass_hz)
                ),
            ));
        }
        self.validate_simulation(origin)?;
        self.validate_irregularities(origin)?;
        self.validate_sleeper_edits(origin)?;
        self.validate_measured(origin)?;
        self.crossing
            .resolve()
            .map(|_| ())
            .map_err(|e| crossing_error(origin, e))
    }

    /// Every key of [`PHYSICAL_KEYS`] with its value in this session.
    fn physical_values(&self) -> Vec<(&'static str, f64)> {
        let (v, t, r) = (&self.vehicle, &self.track, &self.run);
        PHYSICAL_KEYS
            .iter()
            .map(|&key| {
                let value = match key {
                    "vehicle.static_wheel_load_kn" => v.static_wheel_load_kn,
                    "vehicle.wheel_radius_mm" => v.wheel_radius_mm,
                    "vehicle.flange_back_distance_mm" => v.flange_back_distance_mm,
                    "track.rail_pad_stiffness_mn_per_m" => t.rail_pad_stiffness_mn_per_m,
                    "track.ballast_stiffness_mn_per_m" => t.ballast_stiffness_mn_per_m,
                    "track.rail_pad_damping_kns_per_m" => t.rail_pad_damping_kns_per_m,
                    "track.ballast_damping_kns_per_m" => t.ballast_damping_kns_per_m,
                    "track.gauge_mm" => t.gauge_mm,
                    "run.speed_kmh" => r.speed_kmh,
                    "run.x_start_m" => r.x_start_m,
                    "run.x_end_m" => r.x_end_m,
                    "run.output_rate_hz" => r.output_rate_hz,
                    "run.lowpass_hz" => r.lowpass_hz,
                    "run.friction" => r.friction,
                    // A key added to the list without its value here fails every load.
                    _ => f64::NAN,
                };
                (key, value)
            })
            .collect()
    }

    /// Checks the user's irregularities (`[[run.irregularities]]`), naming the entry's key:
    /// amplitudes and wavelengths within their ranges (the range table's
    /// `run.irregularities.*`), and a span `start_m < end_m` that meets the passage.
    fn validate_irregularities(&self, origin: &str) -> Result<(), SessionError> {
        use crate::data::alignment::IrregularityKind;
        let r = &self.run;
        let bad = |key: String, why: String| SessionError::Invalid {
            line: 0,
            path: origin.to_string(),
            key,
            why,
        };
        for (i, irr) in r.irregularities.iter().enumerate() {
            let key = |f: &str| format!("run.irregularities[{i}].{f}");
            let amplitude = "run.irregularities.amplitude_mm";
            ranged(amplitude, &key("amplitude_mm"), irr.amplitude_mm)
                .map_err(|e| bad(e.key.clone(), e.why()))?;
            if let Some(w) = irr.wavelength_m {
                ranged("run.irregularities.wavelength_m", &key("wavelength_m"), w)
                    .map_err(|e| bad(e.key.clone(), e.why()))?;
            }
            if irr.kind == IrregularityKind::Measured {
                continue;
            }
            let (s, e) = (irr.start_m, irr.end_m);
            if !(s.is_finite() && e.is_finite() && s < e && e > r.x_start_m && s < r.x_end_m) {
                return Err(bad(
                    key("end_m"),
                    format!(
                        "expected start_m < end_m on the passage (run.x_start_m {} m .. \
                         run.x_end_m {} m), found {} .. {} m",
                        check::show(r.x_start_m),
                        check::show(r.x_end_m),
                        check::show(s),
                        check::show(e)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Checks the FE sleeper edits (`[[track.fe_sleepers]]`) against the FE case's ranges of
    /// pads and USPs, whether or not the session names a case: an edit out of range is
    /// refused when the session is read, never kept unused.
    fn validate_sleeper_edits(&self, origin: &str) -> Result<(), SessionError> {
        let bad = |key: String, why: String| SessionError::Invalid {
            line: 0,
            path: origin.to_string(),
            key,
            why,
        };
        for (k, e) in self.track.fe_sleepers.iter().enumerate() {
            let key = |f: &str| format!("track.fe_sleepers[{k}].{f}");
            if e.sleeper == 0 {
                return Err(bad(
                    key("sleeper"),
                    "expected a crossing sleeper number from 1, found 0".into(),
                ));
            }
            for (f, v) in [
                ("pad_stiffness_mn_per_m", e.pad_stiffness_mn_per_m),
                ("usp_modulus_mn_per_m3", e.usp_modulus_mn_per_m3),
            ] {
                let Some(v) = v else { continue };
                let range = ranges::find(Scope::FeCase, f)
                    .ok_or_else(|| bad(key(f), "has no range in the range table".into()))?;
                range
                    .check_as(&key(f), v)
                    .map_err(|e| bad(key(f), e.why()))?;
            }
        }
        Ok(())
    }

    /// Checks the measured crossing's slice-set options, naming the key.
    fn validate_measured(&self, origin: &str) -> Result<(), SessionError> {
        let bad = |key: String, why: String| SessionError::Invalid {
            line: 0,
            path: origin.to_string(),
            key,
            why,
        };
        for (key, r) in [
            ("profiles.wheel", &self.profiles.wheel),
            ("profiles.rail", &self.profiles.rail),
        ] {
            let set = [
                ("body", r.body.is_some()),
                ("unit", r.unit.is_some()),
                ("z_axis", r.z_axis.is_some()),
                ("datum", r.datum.is_some()),
                ("datum_offset_mm", r.datum_offset_mm.is_some()),
                ("outside_files", r.outside_files.is_some()),
                ("x_tp_mm", r.x_tp_mm.is_some()),
            ];
            if let Some((name, _)) = set.iter().find(|(_, s)| *s) {
                return Err(bad(
                    format!("{key}.{name}"),
                    "only a measured crossing (profiles.measured_crossing or profiles.grind_from) takes this key".into(),
                ));
            }
        }
        let lists = [
            (
                "profiles.measured_crossing",
                &self.profiles.measured_crossing,
            ),
            ("profiles.grind_from", &self.profiles.grind_from),
        ];
        for (i, list, r) in lists
            .iter()
            .flat_map(|(l, v)| v.iter().enumerate().map(move |(i, r)| (i, *l, r)))
        {
            let key = |k: &str| format!("{list}[{i}]{k}");
            if r.path.is_none() {
                return Err(bad(
                    key(""),
                    "a measured crossing needs `path` (a .slcs file or a folder with \
                     positions.csv)"
                        .into(),
                ));
            }
            if let Some(u) = &r.unit {
                if LengthUnit::parse(u).is_none() {
                    return Err(bad(
                        key(".unit"),
                        format!("unknown unit {u:?}: expected \"mm\", \"cm\", \"m\" or \"in\" (omit it to detect the unit)"),
                    ));
                }
            }
            if let Some(v) = r.x_tp_mm.filter(|v| !v.is_finite() || v.abs() > 10_000.0) {
                return Err(bad(
                    key(".x_tp_mm"),
                    format!(
                        "{v} mm: the slices' x of the theoretical point must be finite and within \
                         10 m of the files' x = 0"
                    ),
                ));
            }
            let offset = r.datum == Some(DatumKind::Offset);
            match r.datum_offset_mm {
                None if offset => {
                    return Err(bad(
                        key(".datum_offset_mm"),
                        "datum = \"offset\" needs datum_offset_mm (the files' y of the gauge point, mm)".into(),
                    ))
                }
                Some(v) if !offset || !v.is_finite() => {
                    return Err(bad(
                        key(".datum_offset_mm"),
                        format!("{v} is only taken, finite, with datum = \"offset\""),
                    ))
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Checks the objective and the numerics, naming the key.
    pub(super) fn validate_simulation(&self, origin: &str) -> Result<(), SessionError> {
        let bad = |key: &str, why: String| SessionError::Invalid {
            line: 0,
            path: origin.to_string(),
            key: key.to_string(),
            why,
        };
        let r = &self.run;
        // The named alignment, checked here so that its error names the file and line (the
        // user components are checked with the irregularities).
        frogbench_models::sim::alignment::Alignment::named(&r.alignment)
            .map_err(|e| bad("run.alignment", e))?;
        let w = r.objective_weights;
        if !(w.iter().all(|v| v.is_finite() && *v >= 0.0) && (w[0] + w[1] - 1.0).abs() <= 1e-6) {
            return Err(bad(
                "run.objective_weights",
                format!(
                    "expected two weights >= 0 that sum to 1 (e.g. [0.5, 0.5]), found [{}, {}]",
                    check::show(w[0]),
                    check::show(w[1])
                ),
            ));
        }
        let z = r.impact_zone_mm;
        if !(z[0].is_finite() && z[1] <= 1e5 && z[0] > 0.0 && z[1] > z[0]) {
            return Err(bad(
                "run.impact_zone_mm",
                format!(
                    "expected [from, to] with 0 < from < to <= 100000 mm, found [{}, {}]",
                    check::show(z[0]),
                    check::show(z[1])
                ),
            ));
        }
        // The passage must cross the impact zone, the part of the crossing its results are
        // taken from: a passage starting beyond it reports a force of 0 kN at NaN mm.
        if !(to_mm(r.x_start_m) < z[0] && to_mm(r.x_end_m) > z[1]) {
            return Err(bad(
                "run.x_start_m",
                format!(
                    "the passage run.x_start_m .. run.x_end_m ({} .. {} m) must cross the \
                     impact zone run.impact_zone_mm ({} .. {} mm from TP)",
                    check::show(r.x_start_m),
                    check::show(r.x_end_m),
                    check::show(z[0]),
                    check::show(z[1])
                ),
            ));
        }
        let n = &r.numerics;
        let f = n.fine_zone_m;
        if !(f[0] >= -X_LIMIT_M && f[1] <= X_LIMIT_M && f[1] > f[0]) {
            return Err(bad(
                "run.numerics.fine_zone_m",
                format!(
                    "expected [from, to] with -{X_LIMIT_M} m <= from < to <= {X_LIMIT_M} m, found [{}, {}]",
                    check::show(f[0]),
                    check::show(f[1])
                ),
            ));
        }
        let period_us = 1e6 / r.output_rate_hz;
        for (key, h) in [
            ("run.numerics.fine_step_us", n.fine_step_us),
            ("run.numerics.far_step_us", n.far_step_us),
        ] {
            let k = period_us / h;
            // A step longer than the output period divides it into no step at all (k rounds
            // to 0) and would be ignored by the passage: at least one step per period.
            let whole = (k - k.round()).abs() < 1e-6 && (1.0..=1e4).contains(&k.round());
            if !(h.is_finite() && h > 0.0 && whole) {
                return Err(bad(
                    key,
                    format!(
                        "must divide the output period ({} us) into at most 10000 steps, found {}",
                        check::show(period_us),
                        check::show(h)
                    ),
                ));
            }
        }
        let range = |e: check::RangeError| bad(&e.key, e.why());
        let step = "run.numerics.table_step_mm";
        ranged(step, step, n.table_step_mm).map_err(range)?;
        let grid = "run.numerics.fastsim_grid";
        ranged(grid, grid, n.fastsim_grid as f64).map_err(range)?;
        Ok(())
    }
}

/// A crossing that does not resolve, named by its own key (`crossing.flangeway_mm`, whose line
/// the message then gives) when the error names one, else by `crossing`.
fn crossing_error(origin: &str, e: crate::design::DesignError) -> SessionError {
    use crate::design::DesignError as G;
    let (key, why) = match &e {
        G::OutOfBounds {
            variable,
            value,
            lower,
            upper,
        } => (
            format!("crossing.{variable}"),
            format!(
                "{} is outside its bounds [{}, {}]",
                check::show(*value),
                check::show(*lower),
                check::show(*upper)
            ),
        ),
        G::Invalid {
            variable,
            value,
            why,
        } => (
            format!("crossing.{variable}"),
            format!("{}: {why}", check::show(*value)),
        ),
        e => ("crossing".to_string(), e.to_string()),
    };
    SessionError::Invalid {
        line: 0,
        path: origin.to_string(),
        key,
        why,
    }
}
