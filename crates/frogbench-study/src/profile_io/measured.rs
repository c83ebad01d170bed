//! Measured slice sets as users have them (docs/geometry.md 14): a `.slcs` file, or a folder of
//! slice files with a positions table `positions.csv` (`x_mm,file`, one row per slice), read
//! with the length unit detected from the profile size, the vertical axis detected from the
//! shape (rail tops up) and a lateral datum applied, each with an explicit override.
//!
//! - **Unit.** The first and last slice files are measured in the unit their format declares
//!   (plain table header, SIMPACK `units.len.f`, else mm); if the larger extent is not that of a
//!   rail slice ([`PLAUSIBLE_EXTENT`]) the numbers are read as mm, m, cm or in, the first that
//!   gives a plausible size.
//! - **Vertical axis.** The slices are read with the numbers' z up; a slice whose curve lies in
//!   the lower half of its convex hull (the running tops pointing down, the flangeway a ridge)
//!   counts as upside down, and if the set's slices are upside down on balance, z is negated.
//! - **Lateral datum.** As in the file (frogbench's frame: the through route's gauge point at
//!   y = 0, the field side at +y), the gauge point found on the last slice (the smallest-y point
//!   14 mm below its highest point: the nose's gauge face where the nose is full size), the rail
//!   centre (the file's y = 0 is the centre line of a rail head whose gauge point lies half a
//!   head width to the gauge side), a given offset (the file's y of the gauge point), or
//!   detected ([`LateralDatum::Detect`], for sets that cover the crossing: the gauge point of a
//!   plain rail end slice goes to y = 0); a given datum that disagrees with a plain end slice
//!   is warned about ([`SliceReadReport::warning`]).
//!
//! Slice files must lie inside the set's folder. A slice whose size breaks the trend of its
//! neighbours is refused, naming the slice.

use super::slcs::{
    check_entries, load_layout, parse_layout, redact, slice_path, too_many_slices, Entry, Layout,
};
use super::{parse_points, read_text, IoError, IoReason, LengthUnit, ReadOptions};
use crate::csvfile;
use crate::memory::MAX_SLICES;
use crate::profile::slices::{SliceInterpolation, SliceSet};
use crate::profile::{rail, Profile};
use crate::units::{from_mm, to_mm};
use std::path::Path;

/// Extent (largest of width and height) that a rail slice may have, m: from a 20 mm nose tip
/// section to a 1 m slice across several rails.
pub const PLAUSIBLE_EXTENT: (f64, f64) = (0.020, 1.0);
/// Name of the positions table in a folder of slice files.
pub const POSITIONS_FILE: &str = "positions.csv";

/// The direction of a slice file's vertical numbers (a session's `z_axis`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VerticalAxis {
    /// The numbers grow upwards.
    Up,
    /// The numbers grow downwards (SIMPACK's convention).
    Down,
}

/// Which lateral datum a session's `datum` names ([`LateralDatum`] without its value).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DatumKind {
    /// [`LateralDatum::AsInFile`].
    File,
    /// [`LateralDatum::GaugePoint`].
    GaugePoint,
    /// [`LateralDatum::RailCentre`], the half width from the session's rail.
    RailCentre,
    /// [`LateralDatum::Offset`], the value from `datum_offset_mm`.
    Offset,
}

/// Where the file's lateral coordinate has its zero.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum LateralDatum {
    /// Already frogbench's frame (the through route's gauge point at y = 0).
    #[default]
    AsInFile,
    /// Found on the last slice: the smallest-y point 14 mm below its highest point.
    GaugePoint,
    /// The file's y = 0 is the centre line of a rail head whose gauge point lies `half_width`
    /// (m) to the gauge side of it.
    RailCentre {
        /// Half the head width at the gauge-point depth, m.
        half_width: f64,
    },
    /// The file's y of the gauge point, m.
    Offset {
        /// The gauge point's lateral coordinate in the file, m.
        y: f64,
    },
    /// Detected from an end slice that is a plain rail head (a gauge point, the crown about
    /// half a head width on its field side, nothing wider: [`PLAIN_HEAD_WIDTH`]): its gauge
    /// point goes to y = 0, reported as the file's frame, the rail centre or an offset by where
    /// the file had it; as in the file when neither end slice is a plain rail head. For sets
    /// that cover the whole crossing (their end slices are the through route's rail).
    Detect,
}

/// Largest lateral extent of a plain rail head slice from its gauge point to its field side, m
/// (EN 13674-1 heads are 67-72 mm wide at the gauge-point depth, their foot 140-150 mm wide
/// but centred).
pub const PLAIN_HEAD_WIDTH: f64 = 0.085;

/// Where the crown (highest point) of a plain rail head lies from its gauge point, m: about
/// half the head width, moved by wear and by the rail's inclination.
pub const PLAIN_CROWN_OFFSET: (f64, f64) = (0.015, 0.055);

/// Half the head width of the rail a detected rail-centre datum names, m (54E1 to 60E1:
/// 35-36 mm at the gauge-point depth).
const NOMINAL_HALF_HEAD: f64 = 0.0355;

/// How far a plain end slice's gauge point (or head centre) may lie from y = 0 for the file's
/// frame (or the rail centre) to be recognised, and how far two datums may disagree before a
/// warning, m.
pub const DATUM_TOLERANCE: f64 = 0.003;

/// How to read a measured slice set; `None` fields are detected.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SliceReadOptions {
    /// Length unit of the slice files; `None`: detected from the profile size.
    pub unit: Option<LengthUnit>,
    /// Whether the slice files' vertical numbers grow downwards; `None`: detected.
    pub z_down: Option<bool>,
    /// Lateral datum.
    pub datum: LateralDatum,
    /// Negate the files' lateral coordinate; `None`: the format's rule.
    pub mirror_y: Option<bool>,
    /// The set covers the whole crossing (one polyline per slice, no `body`): its end slices,
    /// when plain rail heads, are the through route's rail, against which a given datum is
    /// checked.
    pub whole_crossing: bool,
    /// Whether the slice files may lie outside the set's folder ([`ReadOptions::outside_files`]).
    pub outside_files: bool,
}

/// What was found or applied while reading a slice set (for the CLI and the workbench).
#[derive(Debug, Clone, PartialEq)]
pub struct SliceReadReport {
    /// The length unit used.
    pub unit: LengthUnit,
    /// Whether the unit was detected (else given).
    pub unit_detected: bool,
    /// Whether the files' vertical numbers grow downwards (so z was negated).
    pub z_down: bool,
    /// Whether the vertical axis was detected (else given).
    pub z_detected: bool,
    /// The datum applied (never [`LateralDatum::Detect`]).
    pub datum: LateralDatum,
    /// Whether the datum was detected (else given).
    pub datum_detected: bool,
    /// A datum given that disagrees with a plain rail end slice, or two end slices that
    /// disagree.
    pub warning: Option<String>,
    /// Lateral shift applied to every slice (frogbench y = file y + shift), m.
    pub y_shift: f64,
    /// Smallest and largest slice spacing, m (0 for a single slice).
    pub spacing: (f64, f64),
}

impl SliceReadReport {
    /// One line for the engineer: unit, vertical axis, datum and shift, slice spacing (mm),
    /// each marked "detected" or "given".
    pub fn summary(&self) -> String {
        let how = |d: bool| if d { "detected" } else { "given" };
        let datum = match self.datum {
            LateralDatum::AsInFile => "as in the file".to_string(),
            LateralDatum::GaugePoint => "gauge point of the last slice".to_string(),
            LateralDatum::RailCentre { .. } => "rail centre".to_string(),
            LateralDatum::Offset { y } => format!("offset {:.3} mm", to_mm(y)),
            LateralDatum::Detect => "detected".to_string(),
        };
        format!(
            "unit {} ({}), z {} in the files ({}), lateral datum {datum} ({}, y {:+.3} mm), \
             slices {:.3}-{:.3} mm apart",
            self.unit.symbol(),
            how(self.unit_detected),
            if self.z_down { "down" } else { "up" },
            how(self.z_detected),
            how(self.datum_detected),
            to_mm(self.y_shift),
            to_mm(self.spacing.0),
            to_mm(self.spacing.1)
        )
    }
}

/// Reads a measured slice set: a `.slcs` file, or a folder holding [`POSITIONS_FILE`] and the
/// slice files. Positions, profiles and features in metres, z up, `opts.datum` applied.
pub fn read_slice_set(
    path: impl AsRef<Path>,
    opts: &SliceReadOptions,
) -> Result<(SliceSet, SliceReadReport), IoError> {
    // A member of a frogbench file set is read as its manifest says (docs/export.md).
    let path = &crate::fileset::member_to_read(path.as_ref());
    let (file, layout, name) = if path.is_dir() {
        let file = path.join(POSITIONS_FILE);
        let layout = positions_layout(&file)?;
        let name = path
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or("slices")
            .to_string();
        (file, layout, name)
    } else {
        let layout = parse_layout(&read_text(path)?, path)?;
        (path.to_path_buf(), layout, String::new())
    };
    let dir = file.parent().unwrap_or(Path::new("")).to_path_buf();
    check_entries(&layout.entries, &dir, opts.outside_files, &file)?;
    let (unit, unit_detected) = match opts.unit {
        Some(u) => (u, false),
        None => (detect_unit(&file, &dir, &layout, opts.outside_files)?, true),
    };
    let spacing = layout
        .entries
        .windows(2)
        .map(|w| w[1].x - w[0].x)
        .fold(None, |acc: Option<(f64, f64)>, h| {
            Some(acc.map_or((h, h), |(a, b)| (a.min(h), b.max(h))))
        })
        .unwrap_or((0.0, 0.0));
    let entries = layout.entries.clone();
    let read_opts = ReadOptions {
        unit: Some(unit),
        flip_z: Some(opts.z_down.unwrap_or(false)),
        mirror_y: opts.mirror_y,
        outside_files: opts.outside_files,
        ..ReadOptions::default()
    };
    let mut set = load_layout(layout, &file, &read_opts)?;
    if !name.is_empty() {
        set.name = name;
    }
    let slice_err = |k: usize, why: String| {
        IoError::new(
            &file,
            Some(entries[k].line),
            IoReason::Invalid(format!("{}: {why}", entry_name(&entries, k))),
        )
    };
    check_along_x(&set, &slice_err)?;
    let (z_down, z_detected) = match opts.z_down {
        Some(d) => (d, false),
        None => {
            let upside_down = set
                .slices
                .iter()
                .map(|s| hull_balance(s.profile.points()))
                .sum::<f64>()
                < 0.0;
            if upside_down {
                negate_z(&mut set).map_err(|(k, why)| slice_err(k, why))?;
            }
            (upside_down, true)
        }
    };
    let plain = plain_end(&set);
    let (datum, datum_detected) = match opts.datum {
        LateralDatum::Detect => (detected_datum(plain.first().map(|p| p.1)), true),
        d => (d, false),
    };
    let y_shift = match datum {
        LateralDatum::AsInFile | LateralDatum::Detect => 0.0,
        LateralDatum::RailCentre { half_width } => half_width,
        LateralDatum::Offset { y } => -y,
        LateralDatum::GaugePoint => {
            let k = set.slices.len() - 1;
            -gauge_point(&set.slices[k].profile).ok_or_else(|| {
                slice_err(
                    k,
                    format!(
                        "no gauge point: the slice does not reach {:.0} mm below its highest \
                         point on the gauge side",
                        to_mm(rail::GAUGE_POINT_DEPTH)
                    ),
                )
            })?
        }
    };
    let warning = opts
        .whole_crossing
        .then(|| datum_warning(&plain, y_shift, datum_detected, &entries))
        .flatten();
    if y_shift != 0.0 {
        for s in &mut set.slices {
            s.profile = s.profile.translated(y_shift, 0.0);
        }
    }
    let report = SliceReadReport {
        unit,
        unit_detected,
        z_down,
        z_detected,
        datum,
        datum_detected,
        warning,
        y_shift,
        spacing,
    };
    Ok((set, report))
}

/// The slice files that the index of a slice set names, relative to the index's folder, as
/// [`read_slice_set`] takes them; `text` is the content of the index `index` (named in
/// nothing but the parse): a `.slcs` file, or a folder's positions table if `positions_table`.
/// `None` when the index does not parse (such a set cannot be read either).
pub fn slice_files(index: &Path, text: &str, positions_table: bool) -> Option<Vec<String>> {
    let layout = if positions_table {
        parse_positions(text, index)
    } else {
        parse_layout(text, index)
    };
    Some(layout.ok()?.entries.into_iter().map(|e| e.name).collect())
}

/// The layout of a folder's positions table: `x_mm,file` rows, positions increasing.
fn positions_layout(file: &Path) -> Result<Layout, IoError> {
    let invalid =
        |line: Option<usize>, why: String| IoError::new(file, line, IoReason::Invalid(why));
    if !file.is_file() {
        return Err(invalid(
            None,
            format!(
                "a folder of slice files needs a positions table '{POSITIONS_FILE}' with the \
                 columns x_mm,file"
            ),
        ));
    }
    let text = crate::fsutil::read::read_text(file, crate::fsutil::read::TABLE)
        .map_err(|e| invalid(None, e.to_string()))?;
    parse_positions(&text, file)
}

/// The layout of the positions table `file` whose text is `text`.
fn parse_positions(text: &str, file: &Path) -> Result<Layout, IoError> {
    let invalid =
        |line: Option<usize>, why: String| IoError::new(file, line, IoReason::Invalid(why));
    let table = csvfile::Table::with_header(&["x_mm", "file"], 2, 1);
    let rows: Vec<csvfile::Row<(f64, String)>> =
        csvfile::parse(text, &file.display().to_string(), &table)
            .map_err(|e| invalid(Some(e.line).filter(|&l| l > 0), e.why))?;
    if let Some(r) = rows.get(MAX_SLICES) {
        return Err(invalid(Some(r.line), too_many_slices(rows.len())));
    }
    let mut entries: Vec<Entry> = Vec::with_capacity(rows.len());
    for r in rows {
        let (x_mm, name) = r.value;
        let x = from_mm(x_mm);
        if !x.is_finite() {
            return Err(IoError::new(file, Some(r.line), IoReason::NotFinite));
        }
        if let Some(prev) = entries.last() {
            if x - prev.x < 1e-6 {
                return Err(invalid(
                    Some(r.line),
                    format!(
                        "slice positions must increase: {x_mm:.4} mm after {:.4} mm",
                        to_mm(prev.x)
                    ),
                ));
            }
        }
        entries.push(Entry {
            line: r.line,
            x,
            name,
        });
    }
    let n = entries.len();
    Ok(Layout {
        entries,
        features: vec![None; n],
        interpolation: SliceInterpolation::Interpolate,
        kinks: Vec::new(),
        accelerations: Vec::new(),
        nparts: 0,
    })
}

/// The unit in which the first and last slice files have a plausible rail-slice size.
fn detect_unit(
    file: &Path,
    dir: &Path,
    layout: &Layout,
    outside: bool,
) -> Result<LengthUnit, IoError> {
    let ends: Vec<&Entry> = match (layout.entries.first(), layout.entries.last()) {
        (Some(a), Some(b)) => vec![a, b],
        _ => return Ok(LengthUnit::Millimetre),
    };
    // Extent in the file's numbers (read as mm) and as the file declares it.
    let mut numbers = 0.0f64;
    let mut declared: Option<f64> = Some(0.0);
    for e in ends {
        let slice_err = |er: IoError| {
            IoError::new(
                file,
                Some(e.line),
                IoReason::SliceFile(Box::new(redact(er))),
            )
        };
        let slice_file = slice_path(dir, &e.name, outside)
            .map_err(|why| IoError::new(file, Some(e.line), IoReason::Invalid(why)))?;
        let text = read_text(&slice_file).map_err(slice_err)?;
        let as_mm = ReadOptions {
            unit: Some(LengthUnit::Millimetre),
            ..ReadOptions::default()
        };
        let pts = parse_points(&text, &slice_file, &as_mm).map_err(slice_err)?;
        numbers = numbers.max(to_mm(extent(&pts)));
        declared = match (
            declared,
            parse_points(&text, &slice_file, &ReadOptions::default()),
        ) {
            (Some(d), Ok(p)) => Some(d.max(extent(&p))),
            _ => None,
        };
    }
    let plausible = |m: f64| (PLAUSIBLE_EXTENT.0..=PLAUSIBLE_EXTENT.1).contains(&m);
    let units = [
        LengthUnit::Millimetre,
        LengthUnit::Metre,
        LengthUnit::Centimetre,
        LengthUnit::Inch,
    ];
    if let Some(d) = declared.filter(|&d| plausible(d) && numbers > 0.0) {
        // The declared unit: the one whose size matches the ratio of the two readings.
        let per_number = d / numbers;
        if let Some(u) = units
            .iter()
            .find(|u| (u.metres() / per_number - 1.0).abs() < 1e-6)
        {
            return Ok(*u);
        }
    }
    units
        .iter()
        .find(|u| plausible(numbers * u.metres()))
        .copied()
        .ok_or_else(|| {
            IoError::new(
                file,
                None,
                IoReason::Invalid(format!(
                    "the slices are {numbers:.4} (file numbers) across, not the size of a rail \
                     slice in mm, m, cm or in: give the unit"
                )),
            )
        })
}

fn extent(pts: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for q in 0..2 {
            lo[q] = lo[q].min(p[q]);
            hi[q] = hi[q].max(p[q]);
        }
    }
    (hi[0] - lo[0]).max(hi[1] - lo[1])
}

/// Refuses a slice whose size breaks the trend of its neighbours along x (a slice of another
/// rail in the set: a UIC60 head, 72 mm wide 14 mm below its top, between nose slices 21 mm
/// wide there): its width 14 mm below its top, its overall width or its height differs from
/// the mean of its two neighbours (the next one at an end) by more than 10 mm and by more than
/// half of that mean. A nose growing from its tip stays within this.
fn check_along_x(
    set: &SliceSet,
    slice_err: &dyn Fn(usize, String) -> IoError,
) -> Result<(), IoError> {
    let sizes: Vec<[f64; 3]> = set
        .slices
        .iter()
        .map(|s| {
            let b = s.profile.bbox();
            let top = s
                .profile
                .width_at_height(b.z_max - rail::GAUGE_POINT_DEPTH)
                .unwrap_or(f64::NAN);
            [top, b.y_max - b.y_min, b.z_max - b.z_min]
        })
        .collect();
    let n = sizes.len();
    if n < 3 {
        return Ok(());
    }
    // The slice that breaks the trend the most is the one named (its neighbours, compared
    // with a mean that includes it, break it less).
    let mut worst: Option<(f64, usize, &str, f64, f64)> = None;
    for k in 0..n {
        let trend = |d: usize| match k {
            0 => sizes[1][d],
            _ if k == n - 1 => sizes[n - 2][d],
            _ => 0.5 * (sizes[k - 1][d] + sizes[k + 1][d]),
        };
        for (d, what) in [(0, "wide 14 mm below its top"), (1, "wide"), (2, "high")] {
            let (v, t) = (sizes[k][d], trend(d));
            let excess = (v - t).abs() / 10e-3_f64.max(0.5 * t);
            // NaN (no width at that depth here or at a neighbour) compares false: not judged.
            if excess > 1.0 && worst.is_none_or(|w| excess > w.0) {
                worst = Some((excess, k, what, v, t));
            }
        }
    }
    if let Some((_, k, what, v, t)) = worst {
        return Err(slice_err(
            k,
            format!(
                "{:.1} mm {what}, its neighbours about {:.1} mm: a slice of another rail or body \
                 in the set?",
                to_mm(v),
                to_mm(t)
            ),
        ));
    }
    Ok(())
}

/// Mean height of the curve above the lower half of its convex hull minus its mean depth below
/// the upper half (per point, the hulls as functions of y): positive when the curve hugs its
/// upper hull, as a rail with its running tops up does.
pub(crate) fn hull_balance(pts: &[[f64; 2]]) -> f64 {
    let mut sorted = pts.to_vec();
    sorted.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let upper = chain(&sorted, 1.0);
    let lower = chain(&sorted, -1.0);
    let n = pts.len().max(1) as f64;
    pts.iter()
        .map(|p| (p[1] - hull_at(&lower, p[0])) - (hull_at(&upper, p[0]) - p[1]))
        .sum::<f64>()
        / n
}

/// Monotone-chain half hull of points sorted by y: `sign` 1 the upper, -1 the lower.
fn chain(sorted: &[[f64; 2]], sign: f64) -> Vec<[f64; 2]> {
    let mut h: Vec<[f64; 2]> = Vec::new();
    for &p in sorted {
        while h.len() >= 2 {
            let (a, b) = (h[h.len() - 2], h[h.len() - 1]);
            let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            if sign * cross >= 0.0 {
                h.pop();
            } else {
                break;
            }
        }
        h.push(p);
    }
    h
}

fn hull_at(h: &[[f64; 2]], y: f64) -> f64 {
    let k = h.partition_point(|q| q[0] < y).clamp(1, h.len().max(2) - 1);
    if h.len() < 2 {
        return h.first().map_or(0.0, |q| q[1]);
    }
    let (a, b) = (h[k - 1], h[k]);
    if b[0] > a[0] {
        a[1] + (b[1] - a[1]) * (y - a[0]) / (b[0] - a[0])
    } else {
        a[1].max(b[1])
    }
}

/// Negates z of every slice (breaks and features unchanged).
fn negate_z(set: &mut SliceSet) -> Result<(), (usize, String)> {
    for (k, s) in set.slices.iter_mut().enumerate() {
        let pts: Vec<[f64; 2]> = s.profile.points().iter().map(|p| [p[0], -p[1]]).collect();
        s.profile = Profile::new(s.profile.name(), s.profile.kind(), pts, s.profile.breaks())
            .map_err(|e| (k, e.to_string()))?;
    }
    Ok(())
}

/// The end slices (index, gauge point y, crown y; m) that are a plain rail head: a gauge point
/// ([`rail::GAUGE_POINT_DEPTH`] below the top, from the gauge side), the highest point
/// [`PLAIN_CROWN_OFFSET`] on its field side and nothing farther than [`PLAIN_HEAD_WIDTH`] from
/// it (measured slices often stop short of the field side's gauge-point depth). The first,
/// then the last.
fn plain_end(set: &SliceSet) -> Vec<(usize, (f64, f64))> {
    let n = set.slices.len();
    let ends = if n > 1 { vec![0, n - 1] } else { vec![0] };
    ends.into_iter()
        .filter_map(|k| {
            let p = &set.slices[k].profile;
            let b = p.bbox();
            let g = gauge_point(p)?;
            let crown = p.points().iter().max_by(|a, b| a[1].total_cmp(&b[1]))?[0];
            let off = crown - g;
            ((PLAIN_CROWN_OFFSET.0..=PLAIN_CROWN_OFFSET.1).contains(&off)
                && b.y_max - g <= PLAIN_HEAD_WIDTH)
                .then_some((k, (g, crown)))
        })
        .collect()
}

/// The datum a plain end slice (gauge point and crown y, m) tells: the file's frame when its
/// gauge point is at y = 0, the rail centre when its crown is there or its gauge point half a
/// nominal head width to the gauge side, else the offset of its gauge point; the file's frame
/// without such a slice. The gauge point goes to y = 0 in every case but the file's frame.
fn detected_datum(plain: Option<(f64, f64)>) -> LateralDatum {
    match plain {
        None => LateralDatum::AsInFile,
        Some((g, _)) if g.abs() <= DATUM_TOLERANCE => LateralDatum::AsInFile,
        Some((g, c))
            if c.abs() <= DATUM_TOLERANCE || (g + NOMINAL_HALF_HEAD).abs() <= DATUM_TOLERANCE =>
        {
            LateralDatum::RailCentre { half_width: -g }
        }
        Some((g, _)) => LateralDatum::Offset { y: g },
    }
}

/// Slice `k` of a set's layout for a message: its number from 1, position (mm) and file.
fn entry_name(entries: &[Entry], k: usize) -> String {
    format!(
        "slice {} (x = {:.3} mm, '{}')",
        k + 1,
        to_mm(entries[k].x),
        entries[k].name
    )
}

/// A warning when the plain end slices put the gauge point elsewhere than the datum applied
/// (shift `y_shift`, m), or disagree with each other.
fn datum_warning(
    plain: &[(usize, (f64, f64))],
    y_shift: f64,
    detected: bool,
    entries: &[Entry],
) -> Option<String> {
    let name = |k: usize| entry_name(entries, k);
    if let [(a, (ga, _)), (b, (gb, _))] = plain {
        if (ga - gb).abs() > DATUM_TOLERANCE {
            return Some(format!(
                "the plain rail end slices disagree: the gauge point of {} is at y = {:.1} mm, \
                 that of {} at {:.1} mm (in the file); the set is not straight, or one end is \
                 another rail",
                name(*a),
                to_mm(*ga),
                name(*b),
                to_mm(*gb)
            ));
        }
    }
    let &(k, (g, _)) = plain.first()?;
    let at = g + y_shift;
    (!detected && at.abs() > DATUM_TOLERANCE).then(|| {
        format!(
            "with the datum given, the gauge point of {} (a plain rail head) lies at y = {:.1} \
             mm instead of 0 (omit `datum` to detect it)",
            name(k),
            to_mm(at)
        )
    })
}

/// The smallest-y crossing of the curve 14 mm below its highest point, m.
pub fn gauge_point(p: &Profile) -> Option<f64> {
    let top = p.bbox().z_max;
    p.crossings_at_height(top - rail::GAUGE_POINT_DEPTH)
        .first()
        .copied()
}

#[cfg(test)]
#[path = "measured_tests.rs"]
pub(crate) mod tests;
