//! A design's assessment: passage, damage indices, and the objective normalised by the
//! reference design computed by the same model (Paper C eq. 14), with a cache of reference runs
//! so that an optimiser or the workbench computes each reference once.

use super::inputs::{damage_settings, impact_zone, prepare, simulates_measured};
use crate::damage::objective::{objectives, Objectives};
use crate::damage::{evaluate, Filtered, Indices};
use crate::geometry::{reference_design, CrossingDesign, NoseSection, REFERENCE_DESIGNS};
use crate::session::Session;
use crate::sim::{Passage, SimError};
use std::path::Path;

fn same_family(a: &CrossingDesign, b: &CrossingDesign) -> bool {
    let kind = |d: &CrossingDesign| matches!(d.nose, NoseSection::BSpline { .. });
    a.alpha == b.alpha
        && a.rail == b.rail
        && a.inclination_one_in == b.inclination_one_in
        && kind(a) == kind(b)
}

/// The reference design of the session (`run.reference_design`), built by the session's
/// construction rules ([`CrossingDesign::built_like`]), or `None` when the session's own design
/// is its reference ("self", no matching reference for "auto", a measured crossing, or a
/// design equal to its reference).
pub fn reference_of(s: &Session) -> Result<Option<CrossingDesign>, SimError> {
    let name = s.run.reference_design.as_str();
    let d = match name {
        "self" => return Ok(None),
        "auto" => {
            if simulates_measured(s) {
                return Ok(None);
            }
            let found = REFERENCE_DESIGNS.iter().find_map(|(n, _)| {
                reference_design(n)
                    .ok()
                    .filter(|d| same_family(d, &s.crossing))
            });
            match found {
                Some(d) => d,
                None => return Ok(None),
            }
        }
        n => reference_design(n)
            .map_err(|e| SimError::Input(format!("run.reference_design: {e}")))?,
    };
    // The reference is built by the session's construction rules, so that the objective
    // compares designs and not constructions.
    let d = d.built_like(&s.crossing);
    let strip = |d: &CrossingDesign| CrossingDesign {
        name: String::new(),
        ..d.clone()
    };
    if strip(&d) == strip(&s.crossing) && !simulates_measured(s) {
        return Ok(None);
    }
    Ok(Some(d))
}

/// Everything computed for one design.
#[derive(Debug, Clone)]
pub struct Assessment {
    /// The passage.
    pub passage: Passage,
    /// Its damage indices.
    pub indices: Indices,
    /// The filtered series.
    pub filtered: Filtered,
    /// The reference design's indices.
    pub reference: Indices,
    /// Objective and dynamic constraints.
    pub objectives: Objectives,
}

/// Reference indices computed so far, keyed by the reference session's TOML text.
#[derive(Debug, Clone, Default)]
pub struct ReferenceCache {
    entries: Vec<(String, Indices)>,
    /// Reference passages simulated (not found in the cache).
    pub runs: usize,
}

impl ReferenceCache {
    /// The reference indices of `s` (running the reference when not cached); `own` are the
    /// session's own indices, used when the design is its own reference.
    pub fn reference(
        &mut self,
        s: &Session,
        base: &Path,
        own: &Indices,
    ) -> Result<Indices, SimError> {
        let Some(d) = reference_of(s)? else {
            return Ok(own.clone());
        };
        let mut r = s.clone();
        r.crossing = d;
        r.profiles.measured_crossing.clear();
        r.results = toml::Table::new();
        r.history.clear();
        let key = r.to_toml().map_err(|e| SimError::Input(e.to_string()))?;
        if let Some((_, i)) = self.entries.iter().find(|(k, _)| *k == key) {
            return Ok(i.clone());
        }
        let p = prepare(&r, base)?.run()?;
        let (i, _) = evaluate(&p, &damage_settings(&r));
        self.runs += 1;
        self.entries.push((key, i.clone()));
        Ok(i)
    }

    /// Simulates and assesses the session's design.
    pub fn assess(&mut self, s: &Session, base: &Path) -> Result<Assessment, SimError> {
        let prepared = prepare(s, base)?;
        let passage = prepared.run()?;
        let (indices, filtered) = evaluate(&passage, &damage_settings(s));
        let reference = self.reference(s, base, &indices)?;
        let objectives = objectives(
            &indices,
            &reference,
            s.run.objective_weights,
            impact_zone(s),
            prepared.geometry(),
        );
        Ok(Assessment {
            passage,
            indices,
            filtered,
            reference,
            objectives,
        })
    }
}
