//! Per-sleeper edits of the FE track model's crossing panel, as a session keeps them
//! (`[[track.fe_sleepers]]`) and as the workbench and the elasticity optimisation make them:
//! the rail-pad stiffness and the under-sleeper-pad (USP) bedding modulus of a crossing sleeper.
//!
//! Crossing sleepers are numbered from 1 at the start of the case's crossing panel
//! (`[track.crossing]`, Paper B Figure B-5: 11 sleepers in the 1:9 reference case).

use super::case::check_track_value;
use super::model::{Kelvin, TrackModel};
use super::FeError;
use crate::units::{from_mn_per_m, from_mn_per_m3};
use serde::{Deserialize, Serialize};

/// An edit of one crossing sleeper of the FE track model (Paper B 6.2 optimises each sleeper's
/// pad and USP): absent values keep the case's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SleeperEdit {
    /// Crossing sleeper number, from 1 at the start of the case's crossing panel.
    pub sleeper: usize,
    /// Rail-pad stiffness, MN/m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad_stiffness_mn_per_m: Option<f64>,
    /// Under-sleeper-pad bedding modulus, MN/m3 (0 removes the USP).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub usp_modulus_mn_per_m3: Option<f64>,
}

/// Damping given to an under-sleeper pad added by an edit, N s/m per m2 of bearing area
/// (Paper B variants v03/v04: 48 kNs/m3).
pub const USP_DAMPING_PER_AREA: f64 = 48e3;

impl TrackModel {
    /// Indices into `supports` of the crossing-panel sleepers, in order along the track (empty
    /// when the model has no crossing panel).
    pub fn crossing_supports(&self) -> Vec<usize> {
        let Some((a, b)) = self.crossing_zone else {
            return Vec::new();
        };
        (0..self.supports.len())
            .filter(|&i| self.supports[i].x >= a && self.supports[i].x <= b)
            .collect()
    }

    /// Sets the rail-pad stiffness of support `i`, N/m (damping unchanged).
    pub fn set_pad_stiffness(&mut self, i: usize, stiffness_n_per_m: f64) {
        self.supports[i].pad.stiffness = stiffness_n_per_m;
    }

    /// Sets the USP of support `i` from a bedding modulus, N/m3 (stiffness = modulus times the
    /// support's bearing area; damping [`USP_DAMPING_PER_AREA`] times the area), or removes it
    /// (`None`).
    pub fn set_usp_modulus(&mut self, i: usize, modulus_n_per_m3: Option<f64>) {
        let s = &mut self.supports[i];
        s.usp = modulus_n_per_m3.map(|m| Kelvin {
            stiffness: m * s.area,
            damping: USP_DAMPING_PER_AREA * s.area,
        });
    }

    /// The USP bedding modulus of support `i`, N/m3, if it has a USP.
    pub fn usp_modulus(&self, i: usize) -> Option<f64> {
        let s = &self.supports[i];
        s.usp.filter(|_| s.area > 0.0).map(|u| u.stiffness / s.area)
    }
}

/// Applies the session's per-sleeper edits to `model`. Errors name the edit
/// (`track.fe_sleepers[k]`) and what was expected.
pub fn apply_sleeper_edits(model: &mut TrackModel, edits: &[SleeperEdit]) -> Result<(), FeError> {
    let panel = model.crossing_supports();
    for (k, e) in edits.iter().enumerate() {
        let field = |f: &str| format!("track.fe_sleepers[{k}].{f}");
        let i = match e.sleeper.checked_sub(1).and_then(|j| panel.get(j)) {
            Some(&i) => i,
            None => {
                return Err(FeError::invalid(
                    field("sleeper"),
                    format!(
                        "expected a crossing sleeper 1..={}, found {}",
                        panel.len(),
                        e.sleeper
                    ),
                ))
            }
        };
        if let Some(kp) = e.pad_stiffness_mn_per_m {
            // The case file's physical range of pads (0.1-1e5 MN/m).
            check_track_value(&field("pad_stiffness_mn_per_m"), kp, false)?;
            model.set_pad_stiffness(i, from_mn_per_m(kp));
        }
        if let Some(u) = e.usp_modulus_mn_per_m3 {
            // The case file's range of USP moduli (0-1e5 MN/m3; 0 removes the USP).
            check_track_value(&field("usp_modulus_mn_per_m3"), u, true)?;
            model.set_usp_modulus(i, (u > 0.0).then_some(from_mn_per_m3(u)));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::case::reference_case;
    use super::*;

    fn edit(sleeper: usize, pad: Option<f64>, usp: Option<f64>) -> SleeperEdit {
        SleeperEdit {
            sleeper,
            pad_stiffness_mn_per_m: pad,
            usp_modulus_mn_per_m3: usp,
        }
    }

    #[test]
    fn reference_case_has_the_eleven_crossing_sleepers_of_paper_b() {
        // Paper B Figure B-5: 11 crossing sleepers, 0.6 m apart.
        let m = reference_case().unwrap().model;
        let p = m.crossing_supports();
        assert_eq!(p.len(), 11);
        for w in p.windows(2) {
            assert!((m.supports[w[1]].x - m.supports[w[0]].x - 0.6).abs() < 1e-9);
        }
    }

    #[test]
    fn edits_set_pad_and_usp_of_the_named_sleeper_only() {
        let mut m = reference_case().unwrap().model;
        let before = m.clone();
        apply_sleeper_edits(&mut m, &[edit(5, Some(65.0), Some(150.0))]).unwrap();
        let i = m.crossing_supports()[4];
        assert_eq!(m.supports[i].pad.stiffness, 65e6);
        let u = m.usp_modulus(i).unwrap();
        assert!((u - 150e6).abs() < 1e-3, "{u}");
        assert_eq!(m.supports[i].pad.damping, before.supports[i].pad.damping);
        let changed = (0..m.supports.len())
            .filter(|&j| m.supports[j] != before.supports[j])
            .count();
        assert_eq!(changed, 1);
        // A modulus of 0 removes the USP again.
        apply_sleeper_edits(&mut m, &[edit(5, None, Some(0.0))]).unwrap();
        assert!(m.supports[i].usp.is_none());
    }

    #[test]
    fn bad_edits_name_the_field() {
        let mut m = reference_case().unwrap().model;
        let e = apply_sleeper_edits(&mut m, &[edit(12, Some(65.0), None)]).unwrap_err();
        assert!(
            e.to_string().contains("track.fe_sleepers[0].sleeper"),
            "{e}"
        );
        assert!(e.to_string().contains("1..=11"), "{e}");
        let e = apply_sleeper_edits(&mut m, &[edit(1, Some(-1.0), None)]).unwrap_err();
        assert!(e.to_string().contains("pad_stiffness_mn_per_m"), "{e}");
        // Pads and USPs outside the case file's physical ranges.
        for (pad, usp) in [
            (Some(1e11), None),
            (Some(1e-300), None),
            (None, Some(1e300)),
        ] {
            let e = apply_sleeper_edits(&mut m, &[edit(1, pad, usp)]).unwrap_err();
            let e = e.to_string();
            assert!(
                e.contains("expected 0.1..=100000") || e.contains("expected 0..=100000"),
                "{e}"
            );
        }
        let e = apply_sleeper_edits(&mut m, &[edit(0, None, None)]).unwrap_err();
        assert!(e.to_string().contains("sleeper"), "{e}");
    }
}
