//! Content keys: the one way the study layer and the workbench tell whether inputs changed.
//!
//! A key is a 64-bit FNV-1a hash (stable across runs and platforms, unlike the standard
//! library's hasher) of a value's TOML text, the form a session file holds it in; should a
//! value not serialise, its `Debug` form (complete, and deterministic within one program)
//! keys it instead. Equal keys, equal values; the keys of the session's model inputs
//! ([`super::resolved::input_key`]) add the bytes of the files they name.

use crate::session::Session;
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
/// "no unsaved changes" compares.
pub fn session_key(s: &Session) -> InputKey {
    key_of(s)
}

/// The key of what a design run (quasi-static or dynamic passage) of session `s` depends on
/// in the session: every section but the FE track model's case and sleeper edits and the
/// optimisation histories. (The files it names are not read: a file changed on disk re-runs
/// by its own event.)
pub fn design_run_key(s: &Session) -> InputKey {
    let t = &s.track;
    let track = crate::session::TrackSettings {
        fe_case: String::new(),
        fe_sleepers: Vec::new(),
        ..t.clone()
    };
    key_of(&ModelSections {
        track: &track,
        ..ModelSections::of(s)
    })
}

/// The model sections of a session (`[crossing]`, `[profiles]`, `[vehicle]`, `[track]`,
/// `[run]`), serialised together for a key.
#[derive(Debug, Serialize)]
pub(crate) struct ModelSections<'a> {
    crossing: &'a crate::geometry::CrossingDesign,
    profiles: &'a crate::session::ProfileRefs,
    vehicle: &'a crate::session::VehicleSettings,
    track: &'a crate::session::TrackSettings,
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
