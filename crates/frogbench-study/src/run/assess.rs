//! A design's assessment: passage, damage indices, and the objective normalised by the
//! reference design computed by the same model (Paper C eq. 14), with a cache of reference runs
//! so that an optimiser or the workbench computes each reference once.

use super::inputs::simulates_measured;
use super::resolved::{input_key, InputKey, PassageCut, Resolver};
use crate::damage::objective::{objectives, Objectives};
use crate::damage::{evaluate, Filtered, Indices};
use crate::design::{reference_design, CrossingDesign, NoseSection, REFERENCE_DESIGNS};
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

/// The session the reference of `s` runs as (the one rule of the reference, used by every
/// assessment and by the workbench): `s` with the crossing of [`reference_of`] and no measured
/// crossing, or `None` when `s`'s own design (or measured crossing) is its reference.
pub fn reference_session(s: &Session) -> Result<Option<Session>, SimError> {
    let Some(d) = reference_of(s)? else {
        return Ok(None);
    };
    let mut r = s.clone();
    r.crossing = d;
    r.profiles.measured_crossing.clear();
    Ok(Some(r))
}

/// The design `s`'s results are compared with: [`reference_of`], else its own design.
pub fn compared_design(s: &Session) -> CrossingDesign {
    reference_of(s)
        .ok()
        .flatten()
        .unwrap_or_else(|| s.crossing.clone())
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

/// Reference indices computed so far, keyed by the reference's resolved input
/// ([`InputKey`]) and the cut of its passage ([`PassageCut`]), and the resolver of the designs assessed (so that a measured crossing is
/// read once across edits of other settings).
#[derive(Debug, Default)]
pub struct ReferenceCache {
    entries: Vec<(InputKey, Option<PassageCut>, Indices)>,
    /// Reference passages simulated (not found in the cache).
    pub runs: usize,
    resolver: Resolver,
}

impl ReferenceCache {
    /// The reference indices of `s` (running the reference when not cached), its passage cut
    /// by `cut`; `own` are the session's own indices, used when the design is its own
    /// reference.
    pub fn reference(
        &mut self,
        s: &Session,
        base: &Path,
        cut: Option<PassageCut>,
        own: &Indices,
    ) -> Result<Indices, SimError> {
        let Some(r) = reference_session(s)? else {
            return Ok(own.clone());
        };
        let key = input_key(&r, base);
        if let Some((.., i)) = self.entries.iter().find(|(k, c, _)| *k == key && *c == cut) {
            return Ok(i.clone());
        }
        let resolved = super::resolved::resolve_keyed(&r, base, key)?;
        let p = resolved.prepare_cut(cut)?.run()?;
        let (i, _) = evaluate(&p, &resolved.damage);
        self.runs += 1;
        self.entries.push((key, cut, i.clone()));
        Ok(i)
    }

    /// Simulates and assesses the session's design.
    pub fn assess(&mut self, s: &Session, base: &Path) -> Result<Assessment, SimError> {
        self.assess_cut(s, base, None)
    }

    /// As [`Self::assess`] with the passages (the design's and its reference's) cut by `cut`.
    pub fn assess_cut(
        &mut self,
        s: &Session,
        base: &Path,
        cut: Option<PassageCut>,
    ) -> Result<Assessment, SimError> {
        let input = self.resolver.resolve(s, base)?;
        let prepared = input.prepare_cut(cut)?;
        let passage = prepared.run()?;
        let (indices, filtered) = evaluate(&passage, &input.damage);
        let reference = self.reference(s, base, cut, &indices)?;
        let objectives = objectives(
            &indices,
            &reference,
            input.objective_weights,
            input.impact_zone,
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
