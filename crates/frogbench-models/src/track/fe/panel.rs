//! The crossing panel of the FE track model: its sleepers (numbered from 1 at the start of
//! the case's crossing panel, `[track.crossing]`, Paper B Figure B-5: 11 sleepers in the 1:9
//! reference case) and the setters of each one's rail-pad stiffness and under-sleeper-pad
//! (USP) bedding modulus, in SI, that the workbench's and the elasticity optimisation's edits
//! use (Paper B 6.2 optimises each sleeper's pad and USP).

use super::model::{Kelvin, TrackModel};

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
