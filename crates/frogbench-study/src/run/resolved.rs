//! A session resolved: every file it names read once, every value the passage models take
//! converted to SI once, in one immutable value with a key of its content. The passage of any
//! caller (the CLI, the workbench, the problems, campaigns) is prepared from it
//! ([`Resolved::prepare`]); a [`Resolver`] keeps the last one and reuses what an edit did not
//! change (the measured crossing above all: reading and splitting a field slice set is most of
//! a re-run on it).

use super::inputs::{
    damage_settings, impact_zone, rail_profile, simulated_crossing, simulates_measured,
    static_wheel_load, vehicle_data, vehicle_model, wheel_profile, SimulatedCrossing,
};
use crate::damage::DamageSettings;
use crate::design::CrossingDesign;
use crate::fsutil::resolve as in_folder;
use crate::profile::Profile;
use crate::session::{ProfileRef, Session};
use crate::sim::alignment::Alignment;
use crate::sim::budget::PassageSetting;
use crate::sim::{Numerics, PassageInputs, PassageSettings, Prepared, PreparedCrossing, SimError};
use crate::track::moving::{Kelvin, TrackData};
use crate::vehicle::{VehicleData, VehicleModel};
use frogbench_models::units::from_mm;
use std::hash::Hash;
use std::path::Path;

use super::files::hash_bytes;
pub use super::key::InputKey;
use super::key::{Fnv, ModelSections};
use super::slice_keys::SliceKeys;
use crate::fsutil::read::DATA_FILE;

/// The passage settings of session `s` in SI: the one place the session's edge units of a
/// passage (mm, kN, km/h, MN/m, kNs/m) become SI.
pub fn passage_settings(s: &Session) -> PassageSettings {
    let t = &s.track;
    let r = &s.run;
    PassageSettings {
        rail_pad: Kelvin::from_mn_per_m(
            t.rail_pad_stiffness_mn_per_m,
            t.rail_pad_damping_kns_per_m,
        ),
        ballast: Kelvin::from_mn_per_m(t.ballast_stiffness_mn_per_m, t.ballast_damping_kns_per_m),
        gauge: from_mm(t.gauge_mm),
        flange_back_distance: from_mm(s.vehicle.flange_back_distance_mm),
        wheel_radius: from_mm(s.vehicle.wheel_radius_mm),
        static_wheel_load: static_wheel_load(s),
        friction: r.friction,
        speed: r.speed_kmh / 3.6,
        x_start: r.x_start_m,
        x_end: r.x_end_m,
        output_rate: r.output_rate_hz,
        numerics: r.numerics.to_si(),
    }
}

/// A passage cut short around the crossing zone (`run.numerics.fine_zone_m`): a setting of the
/// run, not of the session. It starts at most `run_in` before the zone and ends at most
/// `run_out` after it (the session's own range kept where shorter); the static equilibrium a
/// passage starts from is computed at its first position, so a cut changes only the run-in
/// and run-out lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassageCut {
    /// Longest run-in before the crossing zone, m.
    pub run_in: f64,
    /// Longest run-out after the crossing zone, m.
    pub run_out: f64,
}

impl PassageCut {
    /// Cuts the range of `settings` (`x_start`, `x_end`, m from TP).
    pub fn apply(&self, settings: &mut PassageSettings) {
        let z = settings.numerics.fine_zone;
        settings.x_start = settings.x_start.max(z[0] - self.run_in);
        settings.x_end = settings.x_end.min(z[1] + self.run_out);
    }
}

/// Everything a passage of a session needs, read and converted (module docs).
#[derive(Debug, Clone)]
pub struct Resolved {
    /// The content key.
    pub key: InputKey,
    /// The wheel profile (`profiles.wheel`).
    pub wheel: Profile,
    /// The rail profile (`profiles.rail`).
    pub rail: Profile,
    /// The crossing the session simulates and its geometric constraints.
    pub crossing: SimulatedCrossing,
    /// The vehicle configuration.
    pub vehicle: VehicleModel,
    /// The vehicle data (`vehicle.file`).
    pub vehicle_data: VehicleData,
    /// The moving track's data (`track.file`).
    pub track_data: TrackData,
    /// The track alignment (`run.alignment`, `[[run.irregularities]]`).
    pub alignment: Alignment,
    /// The passage settings in SI.
    pub passage: PassageSettings,
    /// The damage settings (filter, crossing zone, KS parameter).
    pub damage: DamageSettings,
    /// The allowed zone of the impact location, m from TP.
    pub impact_zone: (f64, f64),
    /// The objective's weights `[w1, w2]` of `w1 S/S* + w2 W/W*`.
    pub objective_weights: [f64; 2],
}

impl Resolved {
    /// The prepared passage (nothing is read).
    pub fn prepare(&self) -> Result<Prepared, SimError> {
        self.prepare_cut(None)
    }

    /// As [`Self::prepare`] with the passage cut by `cut` (`None`: the session's range).
    pub fn prepare_cut(&self, cut: Option<PassageCut>) -> Result<Prepared, SimError> {
        let mut inputs = self.passage_inputs(&self.wheel, &self.vehicle_data)?;
        if let Some(c) = cut {
            c.apply(&mut inputs.settings);
        }
        Prepared::new(inputs).map_err(with_session_keys)
    }

    /// As [`Self::prepare`] with another wheel profile and vehicle data (the wheel-profile
    /// sets of the optimisation problems).
    pub fn prepare_with(
        &self,
        wheel: &Profile,
        vehicle_data: &VehicleData,
    ) -> Result<Prepared, SimError> {
        Prepared::new(self.passage_inputs(wheel, vehicle_data)?).map_err(with_session_keys)
    }

    /// The crossing this input simulates, tabulated once for every passage over it
    /// ([`Self::prepare_on`]).
    pub fn prepare_crossing(&self) -> Result<PreparedCrossing, SimError> {
        tabulate(&self.crossing, &self.passage.numerics)
    }

    /// As [`Self::prepare_with`] on `crossing` (from [`Self::prepare_crossing`] of an input
    /// sharing this one's simulated crossing, [`resolve_sharing`]): the same prepared passage
    /// without tabulating the crossing again.
    pub fn prepare_on(
        &self,
        crossing: &PreparedCrossing,
        wheel: &Profile,
        vehicle_data: &VehicleData,
    ) -> Result<Prepared, SimError> {
        Prepared::on_crossing(self.passage_inputs(wheel, vehicle_data)?, crossing)
            .map_err(with_session_keys)
    }

    fn passage_inputs<'a>(
        &'a self,
        wheel: &'a Profile,
        vehicle_data: &'a VehicleData,
    ) -> Result<PassageInputs<'a>, SimError> {
        Ok(PassageInputs {
            wheel,
            rail: &self.rail,
            geometry: self.crossing.geometry().map_err(SimError::Input)?,
            vehicle: self.vehicle,
            vehicle_data,
            track_data: &self.track_data,
            settings: self.passage.clone(),
            alignment: self.alignment.clone(),
        })
    }
}

/// The crossing tabulated once for every passage over it with `numerics`.
fn tabulate(
    crossing: &SimulatedCrossing,
    numerics: &Numerics,
) -> Result<PreparedCrossing, SimError> {
    let geometry = crossing.geometry().map_err(SimError::Input)?;
    Ok(PreparedCrossing::new(geometry, numerics))
}

/// The crossing session `s` simulates with `design` as its `[crossing]`, and its tables for
/// every passage over it with `s`'s numerics ([`Resolved::prepare_on`] of an input resolved by
/// [`resolve_sharing`]), as [`Resolved::prepare_crossing`] of `s` with its design replaced
/// gives them: `design`'s parametric crossing (no file read), or the measured crossing `s`
/// names. A measured crossing takes of the design only its rail inclination (that of a
/// library rail it is placed by): one read for another inclination than `s`'s is refused (an
/// input error; each passage then prepares its own).
pub fn prepare_design(
    s: &Session,
    base: &Path,
    design: &CrossingDesign,
) -> Result<(SimulatedCrossing, PreparedCrossing), SimError> {
    let crossing = if !simulates_measured(s) {
        SimulatedCrossing::parametric(design)
    } else if design.inclination_one_in == s.crossing.inclination_one_in {
        simulated_crossing(s, base).map_err(sim_input)?
    } else {
        return Err(SimError::Input(format!(
            "the measured crossing is placed by a rail of inclination 1:{}, not 1:{}",
            s.crossing.inclination_one_in, design.inclination_one_in
        )));
    };
    let tables = tabulate(&crossing, &s.run.numerics.to_si())?;
    Ok((crossing, tables))
}

/// Hashes the name and the content of the file `path` (relative to `base`), or that it cannot
/// be read.
fn hash_file(h: &mut Fnv, base: &Path, path: &str) {
    path.hash(h);
    hash_bytes(h, &in_folder(base, path), DATA_FILE);
}

/// The content key of session `s` with its files in `base` ([`InputKey`]): the TOML of its
/// model sections (`[crossing]`, `[profiles]`, `[vehicle]`, `[track]`, `[run]`), the bytes of
/// the profile, vehicle, track and irregularity files, and of the measured slice sets (each
/// index and the slice files it names).
pub fn input_key(s: &Session, base: &Path) -> InputKey {
    let sets = SliceKeys::default().keys(base, &s.profiles.measured_crossing);
    key_with(s, base, &sets)
}

/// [`input_key`] with the content keys of the measured slice sets already taken (by
/// [`SliceKeys::keys`] on `s.profiles.measured_crossing`).
fn key_with(s: &Session, base: &Path, sets: &[Option<InputKey>]) -> InputKey {
    let mut h = Fnv::new();
    h.add(&ModelSections::of(s));
    for r in [&s.profiles.wheel, &s.profiles.rail] {
        if let Some(p) = &r.path {
            hash_file(&mut h, base, p);
        }
    }
    for f in [&s.vehicle.file, &s.track.file] {
        if !f.is_empty() {
            hash_file(&mut h, base, f);
        }
    }
    for irr in &s.run.irregularities {
        if let Some(f) = &irr.file {
            hash_file(&mut h, base, f);
        }
    }
    hash_sets(&mut h, &s.profiles.measured_crossing, sets);
    h.key()
}

/// Adds the session entries of slice sets and their content keys.
fn hash_sets(h: &mut Fnv, refs: &[ProfileRef], sets: &[Option<InputKey>]) {
    for (r, k) in refs.iter().zip(sets) {
        r.path.hash(h);
        k.map(|k| k.0).hash(h);
    }
}

/// Resolves session `s` (relative files from `base`): reads every file it names once.
pub fn resolve(s: &Session, base: &Path) -> Result<Resolved, SimError> {
    resolve_keyed(s, base, input_key(s, base))
}

/// As [`resolve`], with the simulated crossing `shared` (of an input resolved before) taken
/// as it is when `s` simulates the same parametric design, so that its geometry is not built
/// again; otherwise (another design, a measured crossing) resolved as [`resolve`] does.
pub fn resolve_sharing(
    s: &Session,
    base: &Path,
    shared: &SimulatedCrossing,
) -> Result<Resolved, SimError> {
    let crossing = match shared {
        SimulatedCrossing::Parametric { design, .. }
            if !simulates_measured(s) && **design == s.crossing =>
        {
            shared.clone()
        }
        _ => simulated_crossing(s, base).map_err(sim_input)?,
    };
    resolve_with(s, base, input_key(s, base), crossing)
}

/// As [`resolve`] with the key already computed (by [`input_key`] on the same session).
pub(crate) fn resolve_keyed(s: &Session, base: &Path, key: InputKey) -> Result<Resolved, SimError> {
    let crossing = simulated_crossing(s, base).map_err(sim_input)?;
    resolve_with(s, base, key, crossing)
}

/// As [`resolve`] with the key and the simulated crossing already known.
fn resolve_with(
    s: &Session,
    base: &Path,
    key: InputKey,
    crossing: SimulatedCrossing,
) -> Result<Resolved, SimError> {
    let r = &s.run;
    Ok(Resolved {
        key,
        wheel: wheel_profile(s, base).map_err(sim_input)?,
        rail: rail_profile(s, base).map_err(sim_input)?,
        crossing,
        vehicle: vehicle_model(s),
        vehicle_data: vehicle_data(s, base)?,
        track_data: crate::data::track::load(&s.track.file, base)
            .map_err(|e| SimError::Input(format!("track.file: {e}")))?,
        alignment: crate::data::alignment::alignment(&r.alignment, &r.irregularities, base)
            .map_err(|e| SimError::Input(format!("run.alignment: {e}")))?,
        passage: passage_settings(s),
        damage: damage_settings(s),
        impact_zone: impact_zone(s),
        objective_weights: r.objective_weights,
    })
}

/// Keeps the last resolved input and the last measured crossing read, so that a run whose
/// key is unchanged reads nothing and an edit of a measured session's settings does not read
/// its slice sets again. The slice sets are keyed by their content, asked of their files'
/// stamps first: a slice file touched with its bytes unchanged changes nothing.
#[derive(Debug, Default)]
pub struct Resolver {
    last: Option<std::sync::Arc<Resolved>>,
    measured: Option<(InputKey, SimulatedCrossing)>,
    slice_keys: SliceKeys,
    /// Inputs resolved (not found as the last one).
    pub resolved: usize,
}

impl Resolver {
    /// The resolved input of `s`: the last one when its key is unchanged.
    pub fn resolve(
        &mut self,
        s: &Session,
        base: &Path,
    ) -> Result<std::sync::Arc<Resolved>, SimError> {
        let sets = self.slice_keys.keys(base, &s.profiles.measured_crossing);
        let key = key_with(s, base, &sets);
        if let Some(r) = self.last.as_ref().filter(|r| r.key == key) {
            return Ok(r.clone());
        }
        let crossing = self.crossing(s, base, &sets)?;
        let r = std::sync::Arc::new(resolve_with(s, base, key, crossing)?);
        self.resolved += 1;
        self.last = Some(r.clone());
        Ok(r)
    }

    /// Times the bytes of a measured slice set were read to key it (a set first keyed, or one
    /// whose files' stamps changed or had not settled).
    pub fn slice_set_reads(&self) -> usize {
        self.slice_keys.bytes_read
    }

    /// The simulated crossing of `s`: a measured one is read again only when its slice sets
    /// (their session entries or the content keys `sets` of their files) changed.
    fn crossing(
        &mut self,
        s: &Session,
        base: &Path,
        sets: &[Option<InputKey>],
    ) -> Result<SimulatedCrossing, SimError> {
        if s.profiles.measured_crossing.is_empty() {
            return simulated_crossing(s, base).map_err(sim_input);
        }
        let mut h = Fnv::new();
        for r in &s.profiles.measured_crossing {
            h.add(r);
        }
        hash_sets(&mut h, &s.profiles.measured_crossing, sets);
        // The rail is the datum of a set given relative to the rail centre.
        h.add(&s.profiles.rail);
        s.crossing.inclination_one_in.to_bits().hash(&mut h);
        let key = h.key();
        if let Some((k, c)) = &self.measured {
            if *k == key {
                return Ok(c.clone());
            }
        }
        let c = simulated_crossing(s, base).map_err(sim_input)?;
        self.measured = Some((key, c.clone()));
        Ok(c)
    }
}

fn sim_input(e: impl std::fmt::Display) -> SimError {
    SimError::Input(e.to_string())
}

/// A passage's budget refusal as bad input that names the session keys of the settings to
/// change; other errors as they are.
fn with_session_keys(e: SimError) -> SimError {
    match e {
        SimError::Budget(b) => SimError::Input(b.render(session_key)),
        e => e,
    }
}

/// The session key of a passage setting.
pub fn session_key(setting: PassageSetting) -> &'static str {
    match setting {
        PassageSetting::Range => "run.x_start_m..run.x_end_m",
        PassageSetting::OutputRate => "run.output_rate_hz",
        PassageSetting::Speed => "run.speed_kmh",
        PassageSetting::FineStep => "run.numerics.fine_step_us",
        PassageSetting::FarStep => "run.numerics.far_step_us",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn top() -> &'static Path {
        Path::new(crate::REPO_ROOT)
    }

    #[test]
    fn the_key_follows_the_model_inputs_and_ignores_results_and_history() {
        let s = Session::default_session();
        let k = input_key(&s, top());
        assert_eq!(input_key(&s, top()), k, "a key is deterministic");
        let text =
            toml::to_string(&ModelSections::of(&s)).expect("the model sections serialise as TOML");
        assert!(
            text.contains("[crossing") && text.contains("[run"),
            "{text}"
        );
        let mut t = s.clone();
        t.results.insert("x".into(), toml::Value::Integer(1));
        t.history.clear();
        assert_eq!(input_key(&t, top()), k, "results are not inputs");
        let mut t = s.clone();
        t.track.rail_pad_stiffness_mn_per_m *= 2.0;
        assert_ne!(input_key(&t, top()), k);
        let mut t = s.clone();
        t.crossing.flangeway_mm += 0.001;
        assert_ne!(input_key(&t, top()), k);
    }

    #[test]
    fn a_file_edit_changes_the_key() {
        let d = std::env::temp_dir().join(format!("frogbench-key-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let wheel = Path::new(crate::REPO_ROOT).join("profiles/measured/Car7813_0001r.whl");
        std::fs::copy(&wheel, d.join("w.whl")).unwrap();
        let mut s = Session::default_session();
        s.profiles.wheel = ProfileRef {
            path: Some("w.whl".into()),
            ..ProfileRef::default()
        };
        let k = input_key(&s, &d);
        let mut text = std::fs::read_to_string(d.join("w.whl")).unwrap();
        text.push('\n');
        std::fs::write(d.join("w.whl"), text).unwrap();
        assert_ne!(input_key(&s, &d), k);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_passage_over_its_budget_is_bad_input_naming_the_session_keys() {
        // The models name the settings plainly; the study names them by their keys.
        let mut s = Session::default_session();
        s.run.output_rate_hz = 1e9;
        let e = resolve(&s, top()).unwrap().prepare().err().unwrap();
        let SimError::Input(m) = &e else {
            panic!("{e:?}")
        };
        assert!(
            m.contains("output samples")
                && m.contains("shorten run.x_start_m..run.x_end_m or lower run.output_rate_hz"),
            "{m}"
        );
        s.run.output_rate_hz = 5000.0;
        s.run.numerics.far_step_us = 1e-3;
        let e = resolve(&s, top()).unwrap().prepare().err().unwrap();
        assert!(
            e.to_string()
                .starts_with("run.numerics.far_step_us = 0.001 us divides"),
            "{e}"
        );
    }

    #[test]
    fn a_resolved_passage_is_the_one_prepared_from_the_session() {
        // The same inputs by both routes: the passages agree to the last bit.
        let mut s = Session::default_session();
        s.run.x_start_m = -1.0;
        s.run.x_end_m = 1.5;
        let r = resolve(&s, top()).unwrap();
        let a = r.prepare().unwrap().run().unwrap();
        let b = super::super::inputs::prepare(&s, top())
            .unwrap()
            .run()
            .unwrap();
        assert_eq!(a.series.x, b.series.x);
        assert_eq!(
            a.series.channels[0].normal_force,
            b.series.channels[0].normal_force
        );
    }

    #[test]
    fn a_designs_crossing_is_prepared_from_the_design_and_a_measured_one_at_its_inclination() {
        let s = Session::default_session();
        let mut design = s.crossing.clone();
        design.flangeway_mm += 1.0;
        let (c, tables) = prepare_design(&s, top(), &design).unwrap();
        let SimulatedCrossing::Parametric { design: d, .. } = &c else {
            panic!("the default session simulates its parametric design");
        };
        assert_eq!(**d, design);
        // The passage on it is the one of the session with the design in its [crossing].
        let mut t = s.clone();
        t.crossing = design;
        t.run.x_start_m = -0.5;
        t.run.x_end_m = 1.0;
        let r = resolve_sharing(&t, top(), &c).unwrap();
        let a = r
            .prepare_on(&tables, &r.wheel, &r.vehicle_data)
            .unwrap()
            .run()
            .unwrap();
        let b = resolve(&t, top())
            .unwrap()
            .prepare()
            .unwrap()
            .run()
            .unwrap();
        assert_eq!(a.series.wheel_z, b.series.wheel_z);

        let path = Path::new(crate::REPO_ROOT).join("sessions/uk_crossing.toml");
        let m = Session::load(&path).unwrap().session;
        let mut other = m.crossing.clone();
        other.inclination_one_in += 20.0;
        let Err(e) = prepare_design(&m, path.parent().unwrap(), &other) else {
            panic!("a measured crossing was shared at another inclination");
        };
        assert!(
            matches!(&e, SimError::Input(w) if w.contains("inclination")),
            "{e}"
        );
    }

    #[test]
    fn the_resolver_reads_a_measured_crossing_once_across_edits_of_other_keys() {
        let path = Path::new(crate::REPO_ROOT).join("sessions/uk_crossing.toml");
        let s = Session::load(&path).unwrap().session;
        let base = path.parent().unwrap();
        let mut r = Resolver::default();
        let a = r.resolve(&s, base).unwrap();
        let again = r.resolve(&s, base).unwrap();
        assert!(
            std::sync::Arc::ptr_eq(&a, &again),
            "an unchanged key resolves nothing"
        );
        let mut t = s.clone();
        t.run.speed_kmh += 10.0;
        let b = r.resolve(&t, base).unwrap();
        assert_eq!(r.resolved, 2);
        assert_ne!(a.key, b.key);
        let (SimulatedCrossing::Measured(ma), SimulatedCrossing::Measured(mb)) =
            (&a.crossing, &b.crossing)
        else {
            panic!("the benchmark session simulates its measured crossing");
        };
        assert!(
            std::sync::Arc::ptr_eq(ma, mb),
            "the slice sets were read again"
        );
    }

    /// The benchmark session with its measured slice set copied into a fresh folder (named
    /// by its absolute path; every file settled, modified an hour ago), and that folder.
    fn measured_copy(name: &str) -> (Session, PathBuf, PathBuf) {
        let path = Path::new(crate::REPO_ROOT).join("sessions/uk_crossing.toml");
        let mut s = Session::load(&path).unwrap().session;
        let dir = std::env::temp_dir().join(format!("fb-slices-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("uk_crossing")).unwrap();
        let from = Path::new(crate::REPO_ROOT).join("profiles/measured");
        std::fs::copy(from.join("uk_crossing.slcs"), dir.join("uk_crossing.slcs")).unwrap();
        for e in std::fs::read_dir(from.join("uk_crossing")).unwrap() {
            let e = e.unwrap();
            let to = dir.join("uk_crossing").join(e.file_name());
            std::fs::copy(e.path(), &to).unwrap();
            touch(&to, hour_ago());
        }
        touch(&dir.join("uk_crossing.slcs"), hour_ago());
        let index = dir.join("uk_crossing.slcs");
        s.profiles.measured_crossing[0].path = Some(index.to_string_lossy().into_owned());
        (s, path.parent().unwrap().to_path_buf(), dir)
    }

    fn hour_ago() -> std::time::SystemTime {
        std::time::SystemTime::now() - std::time::Duration::from_secs(3600)
    }

    /// Sets the modification time of `file` to `t`, its bytes unchanged.
    fn touch(file: &Path, t: std::time::SystemTime) {
        let f = std::fs::File::options().write(true).open(file).unwrap();
        f.set_modified(t).unwrap();
    }

    #[test]
    fn a_touched_slice_file_prepares_nothing_again_and_a_changed_byte_does() {
        let (s, base, dir) = measured_copy("touch");
        let slice = dir.join("uk_crossing/Crossing_40.txt");
        let hour_ago = hour_ago();
        let mut r = Resolver::default();
        let a = r.resolve(&s, &base).unwrap();
        assert_eq!((r.resolved, r.slice_set_reads()), (1, 1));
        // Touched (its modification time moved, settled), its bytes unchanged: the stamp
        // changed, the bytes are keyed once, and the input is the one resolved.
        touch(&slice, hour_ago + std::time::Duration::from_secs(60));
        let b = r.resolve(&s, &base).unwrap();
        assert!(
            std::sync::Arc::ptr_eq(&a, &b),
            "a touched slice file re-prepared"
        );
        assert_eq!((r.resolved, r.slice_set_reads()), (1, 2));
        // Then nothing changes: the stamps alone say so, no byte is read.
        r.resolve(&s, &base).unwrap();
        assert_eq!(
            r.slice_set_reads(),
            2,
            "an unchanged, settled stamp reads no bytes"
        );
        assert_eq!(
            input_key(&s, &base),
            a.key,
            "the stateless key is the resolver's"
        );

        // One byte of one slice file changed, its size kept (the last digit of its first
        // number, 1e-13 mm): another key, read again.
        let mut bytes = std::fs::read(&slice).unwrap();
        let k = bytes.iter().position(|b| *b == b'E').unwrap() - 1;
        bytes[k] = if bytes[k] == b'1' { b'2' } else { b'1' };
        std::fs::write(&slice, &bytes).unwrap();
        touch(&slice, hour_ago + std::time::Duration::from_secs(60));
        let c = r.resolve(&s, &base).unwrap();
        assert_ne!(c.key, a.key, "a changed slice file kept the key");
        assert_eq!(r.resolved, 2);
        let (SimulatedCrossing::Measured(ma), SimulatedCrossing::Measured(mc)) =
            (&a.crossing, &c.crossing)
        else {
            panic!("the benchmark session simulates its measured crossing");
        };
        assert!(
            !std::sync::Arc::ptr_eq(ma, mc),
            "the slice sets were not read again"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
