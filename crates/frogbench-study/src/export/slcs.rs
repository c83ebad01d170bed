//! The whole crossing as CONTACT `.slcs` slice sets (docs/geometry.md 14), one per rail: the nose
//! rail (`<stem>_nose.slcs`) and the wing rail (`<stem>_wing.slcs`), each with its slice files in
//! the folder of the same name, written by [`crate::profile::io::write_slcs`].
//!
//! Slices lie on a grid of the chosen step anchored at TP (`x = k * step`) over the crossing's
//! range, plus its ends, wherever the rail exists (the nose from TP, the wing rail from the
//! knuckle); each slice is the whole cross-section (no features). A session can use the pair as
//! its measured crossing (`profiles.measured_crossing`, bodies `nose_rail` and `wing_rail`).
//! A wing rail that exists nowhere in the range is left out unless asked for.

use super::{kind_tag, kind_words, sibling, ExportError, ExportOptions, ExportReport, Header};
use super::{Written, MAX_SLICES, MIN_STEP, X_TOL};
use crate::geometry::{BodyKind, CrossingGeometry, MeasuredCrossing, MeasuredSource};
use crate::profile::io::write_slcs;
use crate::profile::slices::{Slice, SliceInterpolation, SliceSet};
use std::path::{Path, PathBuf};

/// The `.slcs` file of rail `kind` for the export into `out`: `<stem>_<rail>.slcs`.
pub fn slcs_path(out: &Path, kind: BodyKind) -> PathBuf {
    sibling(out, &format!("_{}", kind_tag(kind)), "slcs")
}

/// Slice positions (m): `k * step` inside `range`, and the range's ends.
pub fn slice_positions(range: (f64, f64), step: f64) -> Result<Vec<f64>, ExportError> {
    if !(step.is_finite() && step >= MIN_STEP) {
        return Err(ExportError::Options(format!(
            "the slice step must be at least {} mm, found {} mm",
            MIN_STEP * 1e3,
            step * 1e3
        )));
    }
    let (lo, hi) = range;
    let n = ((hi - lo) / step).ceil() + 2.0;
    if crate::num::count(n, MAX_SLICES).is_none() {
        return Err(ExportError::Options(format!(
            "a slice step of {} mm gives {} slices over the crossing; at most {MAX_SLICES}",
            crate::check::show(step * 1e3),
            crate::check::show(n)
        )));
    }
    // Grid points closer than 1 mm to an end are left out (the end is kept).
    let k0 = crate::num::clamp_i64((lo / step).ceil());
    let k1 = crate::num::clamp_i64((hi / step).floor());
    let mut v = vec![lo];
    v.extend(
        (k0..=k1)
            .map(|k| k as f64 * step)
            .filter(|&x| x > lo + 1e-3 && x < hi - 1e-3),
    );
    if hi - lo > X_TOL {
        v.push(hi);
    }
    Ok(v)
}

/// The slice set of rail `kind` of `geometry` at `xs` (m): one slice wherever the rail exists.
/// `None` if it exists at none of them; an error where the rail is in several pieces (one
/// slice holds one curve).
pub fn slice_set(
    geometry: &dyn CrossingGeometry,
    kind: BodyKind,
    xs: &[f64],
    name: &str,
) -> Result<Option<SliceSet>, ExportError> {
    let mut slices = Vec::new();
    for &x in xs {
        let mut bodies: Vec<_> = geometry
            .bodies_at(x)
            .into_iter()
            .filter(|b| b.kind == kind)
            .collect();
        if bodies.len() > 1 {
            return Err(ExportError::Section {
                x_mm: super::round_mm(x),
                why: format!(
                    "the {} is in {} pieces there; a .slcs slice holds one curve",
                    kind_words(kind),
                    bodies.len()
                ),
            });
        }
        let Some(body) = bodies.pop() else {
            continue;
        };
        slices.push(Slice {
            x,
            profile: body.profile,
            features: Vec::new(),
        });
    }
    Ok((!slices.is_empty()).then(|| SliceSet {
        name: name.to_string(),
        slices,
        interpolation: SliceInterpolation::Interpolate,
        kinks: Vec::new(),
        accelerations: Vec::new(),
    }))
}

/// `geometry` as a measured crossing reads it back from its slice export at `xs` (m): the
/// nose-rail and wing-rail slice sets (those that exist at some `xs`), interpolated between the
/// slices. What a design is compared with when it is checked against its own export.
pub fn as_measured(
    geometry: &dyn CrossingGeometry,
    xs: &[f64],
) -> Result<MeasuredCrossing, ExportError> {
    let mut sources = Vec::new();
    for kind in [BodyKind::NoseRail, BodyKind::WingRail] {
        if let Some(set) = slice_set(geometry, kind, xs, kind_tag(kind))? {
            sources.push(MeasuredSource {
                kind,
                part_kinds: Vec::new(),
                anchored: false,
                set,
            });
        }
    }
    MeasuredCrossing::new(sources).map_err(|e| ExportError::Options(e.to_string()))
}

/// Writes the nose-rail and wing-rail slice sets of `geometry` ([`slcs_path`] beside
/// `opts.out`) at `opts.step`. The nose rail must exist somewhere; the wing rail is required
/// only with `opts.wing`.
pub(super) fn export(
    geometry: &dyn CrossingGeometry,
    header: &Header,
    opts: &ExportOptions,
) -> Result<ExportReport, ExportError> {
    let (lo, hi) = geometry.x_range();
    let xs = slice_positions((lo, hi), opts.step)?;
    let mut report = ExportReport::default();
    for kind in [BodyKind::NoseRail, BodyKind::WingRail] {
        let name = format!("{} {}", header.design, kind_words(kind));
        let Some(set) = slice_set(geometry, kind, &xs, &name)? else {
            if kind == BodyKind::NoseRail || opts.wing {
                return Err(ExportError::Options(format!(
                    "the crossing has no {} between {} and {} mm",
                    kind_words(kind),
                    super::fmt_mm(lo),
                    super::fmt_mm(hi)
                )));
            }
            continue;
        };
        let path = slcs_path(&opts.out, kind);
        let files = write_slcs(&set, &path)?;
        for (s, file) in set.slices.iter().zip(files) {
            report.files.push(Written {
                path: file,
                x: Some(s.x),
                kind: Some(kind),
                points: s.profile.points().len(),
            });
            report.sections.push(s.x);
        }
        report.files.push(Written {
            path,
            x: None,
            kind: Some(kind),
            points: set.slices.iter().map(|s| s.profile.points().len()).sum(),
        });
    }
    report.sections.sort_by(f64::total_cmp);
    report.sections.dedup();
    Ok(report)
}
