//! The whole crossing as CONTACT `.slcs` slice sets (docs/geometry.md 14), one per rail: the nose
//! rail (`<stem>_nose.slcs`) and the wing rail (`<stem>_wing.slcs`), each with its slice files in
//! the folder of the same name inside the set's version folder, written as one file set
//! ([`crate::fileset`]: `<stem>.set` names the current `<stem>.set.vN/`).
//!
//! Slices lie on a grid of the chosen step anchored at TP (`x = k * step`) over the crossing's
//! range, plus its ends, wherever the rail exists (the nose from TP, the wing rail from the
//! knuckle); each slice is the whole cross-section (no features). A session can use the pair as
//! its measured crossing (`profiles.measured_crossing`, bodies `nose_rail` and `wing_rail`).
//! A wing rail that exists nowhere in the range is left out unless asked for.

use super::{kind_tag, kind_words, sibling, ExportError, ExportOptions, ExportReport, Header};
use super::{Written, MAX_SLICES, MIN_STEP, X_TOL};
use crate::fileset::{FileSet, Member, SetFile};
use crate::geometry::{BodyKind, CrossingGeometry, MeasuredCrossing, MeasuredSource};
use crate::profile::slices::{Slice, SliceInterpolation, SliceSet};
use crate::profile_io::measured::{read_slice_set, LateralDatum, SliceReadOptions};
use crate::profile_io::slcs::{index_text, slice_names};
use crate::profile_io::write::plain_text;
use frogbench_models::units::to_mm;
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
            to_mm(MIN_STEP),
            to_mm(step)
        )));
    }
    let (lo, hi) = range;
    let n = ((hi - lo) / step).ceil() + 2.0;
    if crate::num::count(n, MAX_SLICES).is_none() {
        return Err(ExportError::Options(format!(
            "a slice step of {} mm gives {} slices over the crossing; at most {MAX_SLICES}",
            crate::check::show(to_mm(step)),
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
/// `opts.out`) at `opts.step` as one file set ([`crate::fileset`]: one version folder, a
/// manifest switched by one rename, a lock against a second export of the same name). The
/// nose rail must exist somewhere; the wing rail is required only with `opts.wing`. The set is
/// read back from its version folder before anything is switched: a step too coarse for the
/// measured-crossing reader is refused, the previous set kept.
pub(super) fn export(
    geometry: &dyn CrossingGeometry,
    header: &Header,
    opts: &ExportOptions,
) -> Result<ExportReport, ExportError> {
    let (lo, hi) = geometry.x_range();
    let xs = slice_positions((lo, hi), opts.step)?;
    let mut rails = Vec::new();
    for kind in [BodyKind::NoseRail, BodyKind::WingRail] {
        let name = format!("{} {}", header.design, kind_words(kind));
        match slice_set(geometry, kind, &xs, &name)? {
            Some(set) => rails.push((kind, set)),
            None if kind == BodyKind::NoseRail || opts.wing => {
                return Err(ExportError::Options(format!(
                    "the crossing has no {} between {} and {} mm",
                    kind_words(kind),
                    super::fmt_mm(lo),
                    super::fmt_mm(hi)
                )))
            }
            None => {}
        }
    }
    let plan = SetPlan::new(&opts.out, rails)?;
    let written = plan.write(&mut crate::fileset::Plan::default())?;
    Ok(plan.report(&written))
}

/// The rails of a `.slcs` export laid out as a file set: where it goes and what it holds.
pub(crate) struct SetPlan {
    /// The set's folder (the members' links followed).
    dir: PathBuf,
    /// The set's name: the stem of the export's `out`.
    name: String,
    /// Per rail: its kind, member file name, slice folder inside the version, and set.
    rails: Vec<(BodyKind, String, String, SliceSet)>,
}

impl SetPlan {
    /// The set of `rails` for the export into `out`: each member at [`slcs_path`], its
    /// symbolic link followed; every member must end up in one folder.
    pub(crate) fn new(
        out: &Path,
        rails: Vec<(BodyKind, SliceSet)>,
    ) -> Result<SetPlan, ExportError> {
        let name = out
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|s| !s.is_empty())
            .ok_or_else(|| ExportError::Options(format!("{}: no file name", out.display())))?
            .to_string();
        let mut dir: Option<(PathBuf, PathBuf)> = None;
        let mut laid = Vec::new();
        for (kind, set) in rails {
            let at = slcs_path(out, kind);
            let target = crate::fileset::follow_links(&at)
                .map_err(|e| ExportError::Options(format!("{}: {e}", at.display())))?;
            let here = target.parent().map(Path::to_path_buf).unwrap_or_default();
            let file = target
                .file_name()
                .and_then(|f| f.to_str())
                .ok_or_else(|| ExportError::Options(format!("{}: no file name", at.display())))?
                .to_string();
            match &dir {
                Some((d, first)) if *d != here => {
                    return Err(ExportError::Options(format!(
                        "{} lies in {}, {} in {}: the files of a slice-set export share one \
                         folder (link both or neither)",
                        first.display(),
                        folder_words(d),
                        at.display(),
                        folder_words(&here)
                    )))
                }
                Some(_) => {}
                None => dir = Some((here, at.clone())),
            }
            let stem = file.strip_suffix(".slcs").unwrap_or(&file).to_string();
            crate::profile_io::slcs::check_set(&set, &at)?;
            laid.push((kind, file, stem, set));
        }
        Ok(SetPlan {
            dir: dir.map(|(d, _)| d).unwrap_or_default(),
            name,
            rails: laid,
        })
    }

    /// Writes the set under the test hooks `hooks` (none: [`crate::fileset::Plan::default`]).
    pub(crate) fn write(
        &self,
        hooks: &mut crate::fileset::Plan,
    ) -> Result<crate::fileset::WrittenSet, ExportError> {
        let mut files = Vec::new();
        let mut members = Vec::new();
        for (_, file, folder, set) in &self.rails {
            let names: Vec<String> = slice_names(set.slices.len())
                .map(|n| format!("{folder}/{n}"))
                .collect();
            for (s, n) in set.slices.iter().zip(&names) {
                files.push(SetFile {
                    path: n.clone(),
                    bytes: plain_text(&s.profile).into_bytes(),
                });
            }
            members.push(Member {
                name: file.clone(),
                text: Box::new(move |prefix: &str, mark: &str| {
                    let named: Vec<String> = names.iter().map(|n| format!("{prefix}{n}")).collect();
                    index_text(set, &named, Some(mark))
                }),
            });
        }
        let set = FileSet {
            dir: self.dir.clone(),
            name: self.name.clone(),
            members,
            files,
        };
        let verify = |folder: &Path| self.reads_back(folder);
        crate::fileset::write_set_planned(&set, &verify, hooks).map_err(ExportError::from)
    }

    /// Whether every rail of the filled version folder `folder` reads back as the measured
    /// crossing of a session does (`body = "nose_rail"` / `"wing_rail"`: datum as in the file);
    /// the reader's reason otherwise.
    fn reads_back(&self, folder: &Path) -> Result<(), String> {
        let opts = SliceReadOptions {
            datum: LateralDatum::AsInFile,
            ..SliceReadOptions::default()
        };
        for (kind, file, _, set) in &self.rails {
            if let Err(e) = read_slice_set(folder.join(file), &opts) {
                let step = set
                    .slices
                    .windows(2)
                    .map(|w| w[1].x - w[0].x)
                    .fold(0.0, f64::max);
                return Err(format!(
                    "the {} slice set (slices up to {} mm apart) would not read back as a \
                     measured crossing: {}; refused, the previous set is kept: give a smaller \
                     slice step",
                    kind_words(*kind),
                    crate::check::show(to_mm(step)),
                    e.reason
                ));
            }
        }
        Ok(())
    }

    /// The export's report of what `written` holds: each rail's slice files, then its index.
    fn report(&self, written: &crate::fileset::WrittenSet) -> ExportReport {
        let mut report = ExportReport::default();
        let mut data = written.files.iter();
        for ((kind, _, _, set), index) in self.rails.iter().zip(&written.members) {
            for (s, file) in set.slices.iter().zip(data.by_ref()) {
                report.files.push(Written {
                    path: file.clone(),
                    x: Some(s.x),
                    kind: Some(*kind),
                    points: s.profile.points().len(),
                });
                report.sections.push(s.x);
            }
            report.files.push(Written {
                path: index.clone(),
                x: None,
                kind: Some(*kind),
                points: set.slices.iter().map(|s| s.profile.points().len()).sum(),
            });
        }
        report.sections.sort_by(f64::total_cmp);
        report.sections.dedup();
        report
    }
}

/// A folder for a message (`.` for the current one).
fn folder_words(d: &Path) -> String {
    if d.as_os_str().is_empty() {
        "the current folder".into()
    } else {
        d.display().to_string()
    }
}
