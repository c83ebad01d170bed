//! Content keys: the one way the study layer and the workbench tell whether inputs changed.
//!
//! A key is a 64-bit FNV-1a hash (stable across runs and platforms, unlike the standard
//! library's hasher) of a value's TOML text, the form a session file holds it in; should a
//! value not serialise, its `Debug` form (complete, and deterministic within one program)
//! keys it instead. Equal keys, equal values; the keys of the session's model inputs
//! ([`super::resolved::input_key`]) add the bytes of the files they name.

use crate::session::{FeWheelInput, Session, TrackSettings};
use serde::Serialize;
use std::fmt::Debug;
use std::hash::{Hash, Hasher};

/// The key of some inputs: equal keys, equal inputs (a 64-bit FNV-1a hash of their content).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct InputKey(pub u64);

/// FNV-1a 64 as a [`Hasher`].
pub(crate) struct Fnv(u64);

impl Fnv {
    /// A hasher at FNV-1a's offset basis.
    pub(crate) fn new() -> Fnv {
        Fnv(0xcbf2_9ce4_8422_2325)
    }

    /// Adds `value`'s TOML text, as the value of a key `v` (so that a list or a number
    /// serialises too); its `Debug` form when it does not serialise.
    pub(crate) fn add<T: Serialize + Debug + ?Sized>(&mut self, value: &T) {
        #[derive(Serialize)]
        struct Keyed<'a, T: ?Sized> {
            v: &'a T,
        }
        toml::to_string(&Keyed { v: value })
            .unwrap_or_else(|_| format!("{value:?}"))
            .hash(self);
    }

    /// The key of what was added.
    pub(crate) fn key(&self) -> InputKey {
        InputKey(self.0)
    }
}

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 ^= u64::from(*b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// The key of `value` (its TOML text; see the module).
pub fn key_of<T: Serialize + Debug + ?Sized>(value: &T) -> InputKey {
    let mut h = Fnv::new();
    h.add(value);
    h.key()
}

/// The key of a whole session as it would be saved (every section, its histories too): what
/// "no unsaved changes" compares. It is the key of the session's text ([`text_key`] of
/// [`Session::to_toml`]), so that a caller holding that text (the workbench writes it to its
/// recovery file) keys it without serialising the session again.
pub fn session_key(s: &Session) -> InputKey {
    s.to_toml().map_or_else(|_| key_of(s), |t| text_key(&t))
}

/// The key of a session's text as [`Session::to_toml`] writes it ([`session_key`]).
pub fn text_key(text: &str) -> InputKey {
    let mut h = Fnv::new();
    text.hash(&mut h);
    h.key()
}

/// The key of what a design run (quasi-static or dynamic passage) of session `s` depends on
/// in the session: every section but the FE track model's case and sleeper edits and the
/// optimisation histories. (The files it names are not read: a file changed on disk re-runs
/// by its own event.)
pub fn design_run_key(s: &Session) -> InputKey {
    // Every field named: a new track setting is keyed (or left out) by a decision here.
    let TrackSettings {
        file,
        rail_pad_stiffness_mn_per_m,
        rail_pad_damping_kns_per_m,
        ballast_stiffness_mn_per_m,
        ballast_damping_kns_per_m,
        gauge_mm,
        fe_case: _,
        fe_sleepers: _,
        fe_wheel_input,
    } = &s.track;
    key_of(&ModelSections {
        crossing: &s.crossing,
        profiles: &s.profiles,
        vehicle: &s.vehicle,
        run: &s.run,
        track: &DesignTrack {
            file,
            rail_pad_stiffness_mn_per_m,
            rail_pad_damping_kns_per_m,
            ballast_stiffness_mn_per_m,
            ballast_damping_kns_per_m,
            gauge_mm,
            fe_wheel_input,
        },
    })
}

/// The `[track]` settings a design run depends on (borrowed): all but the FE track model's
/// case and sleeper edits.
#[derive(Debug, Serialize)]
struct DesignTrack<'a> {
    file: &'a str,
    rail_pad_stiffness_mn_per_m: &'a f64,
    rail_pad_damping_kns_per_m: &'a f64,
    ballast_stiffness_mn_per_m: &'a f64,
    ballast_damping_kns_per_m: &'a f64,
    gauge_mm: &'a f64,
    fe_wheel_input: &'a FeWheelInput,
}

/// The model sections of a session (`[crossing]`, `[profiles]`, `[vehicle]`, `[track]`,
/// `[run]`), serialised together for a key; `T` is the track section as keyed (the whole
/// [`TrackSettings`], or a design run's part of it).
#[derive(Debug, Serialize)]
pub(crate) struct ModelSections<'a, T: Serialize = TrackSettings> {
    crossing: &'a crate::design::CrossingDesign,
    profiles: &'a crate::session::ProfileRefs,
    vehicle: &'a crate::session::VehicleSettings,
    track: &'a T,
    run: &'a crate::session::RunSettings,
}

impl<'a> ModelSections<'a> {
    /// The model sections of `s`.
    pub(crate) fn of(s: &'a Session) -> ModelSections<'a> {
        ModelSections {
            crossing: &s.crossing,
            profiles: &s.profiles,
            vehicle: &s.vehicle,
            track: &s.track,
            run: &s.run,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::SleeperEdit;

    #[test]
    fn the_session_key_follows_every_section_and_the_design_key_ignores_fe_and_history() {
        let s = Session::default_session();
        let (whole, design) = (session_key(&s), design_run_key(&s));
        assert_eq!(whole, session_key(&s.clone()));

        let mut crossing = s.clone();
        crossing.crossing.flangeway_mm += 0.5;
        assert_ne!(session_key(&crossing), whole);
        assert_ne!(design_run_key(&crossing), design);

        let mut fe = s.clone();
        fe.track.fe_sleepers.push(SleeperEdit {
            sleeper: 3,
            pad_stiffness_mn_per_m: Some(300.0),
            usp_modulus_mn_per_m3: None,
        });
        fe.track.fe_case = "case.toml".into();
        assert_ne!(session_key(&fe), whole, "an FE edit is an unsaved change");
        assert_eq!(design_run_key(&fe), design, "but not a design run's input");

        let mut pads = s.clone();
        pads.track.rail_pad_stiffness_mn_per_m *= 2.0;
        assert_ne!(design_run_key(&pads), design, "the moving track's pads are");

        // Every other section, and the track's other settings, are followed too.
        let edits: [fn(&mut Session); 6] = [
            |s| s.track.file = "track.toml".into(),
            |s| s.track.gauge_mm += 1.0,
            |s| s.track.fe_wheel_input = crate::session::FeWheelInput::Design,
            |s| s.vehicle.wheel_radius_mm += 1.0,
            |s| s.profiles.wheel.path = Some("w.whl".into()),
            |s| s.run.speed_kmh += 1.0,
        ];
        for (i, edit) in edits.iter().enumerate() {
            let mut t = s.clone();
            edit(&mut t);
            assert_ne!(design_run_key(&t), design, "edit {i}");
        }
    }

    #[test]
    fn the_session_key_is_the_key_of_its_saved_text() {
        let mut s = Session::default_session();
        assert_eq!(session_key(&s), text_key(&s.to_toml().unwrap()));
        s.history.push(toml::Table::new());
        assert_eq!(session_key(&s), text_key(&s.to_toml().unwrap()));
        assert_ne!(text_key("a = 1\n"), text_key("a = 2\n"));
    }

    #[test]
    fn lists_and_options_are_keyed_by_their_toml_text() {
        let mut text = Fnv::new();
        "v = [1, 2]\n".hash(&mut text);
        assert_eq!(key_of(&vec![1, 2]), text.key());
        assert_ne!(key_of(&Some(1)), key_of(&None::<i32>));
    }

    #[test]
    fn the_key_is_fnv_1a_of_the_toml_text() {
        // FNV-1a 64 of the empty string is the offset basis; of "a" it is 0xaf63dc4c8601ec8c
        // (the published test vectors, www.isthe.com/chongo/tech/comp/fnv).
        let mut h = Fnv::new();
        h.write(b"a");
        assert_eq!(h.finish(), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(Fnv::new().finish(), 0xcbf2_9ce4_8422_2325);
    }
}
