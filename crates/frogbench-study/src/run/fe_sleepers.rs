//! The session's per-sleeper edits of the FE track model's crossing panel
//! (`[[track.fe_sleepers]]`, [`SleeperEdit`]), as the workbench and the elasticity
//! optimisation make them, applied in SI to the case's model: each edit's values are checked
//! against the case file's ranges and converted from MN/m and MN/m3 once, here.

use crate::data::fe_case::check_track_value;
use crate::session::SleeperEdit;
use crate::track::fe::{FeError, TrackModel};
use frogbench_models::units::{from_mn_per_m, from_mn_per_m3};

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
    use super::*;
    use crate::data::fe_case::reference_case;

    fn edit(sleeper: usize, pad: Option<f64>, usp: Option<f64>) -> SleeperEdit {
        SleeperEdit {
            sleeper,
            pad_stiffness_mn_per_m: pad,
            usp_modulus_mn_per_m3: usp,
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
