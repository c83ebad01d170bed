//! Readers and writers of profile files (plain tables, MiniProf, SIMPACK, CONTACT `.slcs`).
//!
//! Every reader returns a [`Profile`] in the conventions of the profile core (SI, metres) or an
//! [`IoError`] naming the file, the 1-based line where there is one, and the reason. No input
//! makes a reader panic: truncated, empty and binary files give errors.
//!
//! # Normalisation on reading (for users: `docs/geometry.md` section 14)
//!
//! Each format is first brought into "file axes, z up, metres": SIMPACK's own preprocessing
//! (`shift`, `rotate`, `bound`, `mirror.y`, `mirror.z`, `inversion`, `units.len.f`) is applied,
//! then its downward z is negated; MiniProf wheels store the radial height `F` (down), which is
//! negated too; MiniProf rails and plain tables are taken as z up. Then:
//!
//! - **Gauge side (rails).** The gauge side must be the small-y side. Rule per format, override
//!   with [`ReadOptions::mirror_y`]:
//!   - SIMPACK `.prr`: y as in the file (after `mirror.y`). SIMPACK and CONTACT put the gauge side
//!     at y < 0; the sample `MBench_UIC60_v3.prr` agrees: it is canted 1:40 and its crown top lies
//!     about 7 mm to +y of the head centre, which is where the cant towards the track centre
//!     moves it (cf. `rail::RailHead::track_profile`).
//!   - MiniProf `.ban`: mirrored (y = -X). MiniProf rail files have X growing towards the gauge
//!     face: `avg_low2.ban` marks its last, +X point "add point to extend gauge face";
//!     `avg_HR.BAN`, a high rail measured over crown and gauge face only, has that face at +X;
//!     and CONTACT's testbank reads both with `mirror_y = 1` while reading the SIMPACK rail
//!     unmirrored.
//!   - plain tables: y as in the file (the table is assumed to be in frogbench's convention).
//! - **Placement (rails).** The highest point goes to z = 0; the gauge point, the smallest-y
//!   crossing of the curve 14 mm ([`rail::GAUGE_POINT_DEPTH`]) below the top, on the gauge side of
//!   the top, goes to y = 0. The curve must fall away by at least 0.5 mm on both sides of its
//!   highest point, which catches upside-down files (their highest point is an end).
//! - **Flange side (wheels).** Automatic: the flange tip is the lowest point (z up); if it lies on
//!   the +y half of the profile's lateral extent, y is negated. [`ReadOptions::mirror_y`] replaces
//!   this rule.
//! - **Lateral reference (wheels).** SIMPACK and MiniProf files carry their own origin: a wheel
//!   whose flange tip lies at y > -30 mm is measured from the flange back (MiniProf: X = 0 on the
//!   back face, the instrument's reference; `worn_high_mileage.prw`), so y -= 70 mm; otherwise
//!   y = 0 is the tape circle already (`MBench_S1002_v3.prw`, whose back-face point at -70 mm is
//!   commented out). Plain tables have no such convention: if the data contain the flange back
//!   face (the points within 1 mm of the smallest y span at least 5 mm vertically),
//!   [`wheel::to_tape_circle`] puts that face at y = -70 mm; otherwise the tip rule above applies.
//!   Then the profile is shifted vertically so that z(0) = 0. The result must have its flange tip
//!   at y < 0 and at least 10 mm below the tread (z = -F), which catches upside-down files.
//! - **Fold-backs (wheels).** Points that run back in y by at most 1 mm over the tread and
//!   flange (more than 2 mm from either lateral end) are measurement noise and are dropped
//!   (`Car7216_0001r.whl` has one of 0.6 mm at its flange tip, lines 223-224); a larger fold is
//!   rejected: the wheel is then not single-valued over the tread.
//! - Reversed point order is reordered (the first point is the small-y end); consecutive
//!   duplicate points are dropped.
//!
//! [`Placement::AsInFile`] skips the placement steps (units and axes are still converted); the
//! `.slcs` reader uses it, since the relative position of the slices is the geometry.

mod consistency;
pub mod measured;
pub mod miniprof;
pub mod plain;
pub mod simpack;
pub mod slcs;
pub mod write;

pub use slcs::{read_slcs, write_slcs};
pub use write::{atomic_write, write_plain};

use crate::profile::{rail, wheel, Profile, ProfileError, ProfileKind};
use crate::units::to_mm;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// A failure to read or write a profile file: the file, the 1-based line where one applies, and
/// the reason.
#[derive(Debug, Error)]
#[error("{}{}: {reason}", .path.display(), line_suffix(.line))]
pub struct IoError {
    /// The file concerned.
    pub path: PathBuf,
    /// 1-based line number, where the reason belongs to one line.
    pub line: Option<usize>,
    /// What was wrong.
    pub reason: IoReason,
}

fn line_suffix(line: &Option<usize>) -> String {
    match line {
        Some(l) => format!(", line {l}"),
        None => String::new(),
    }
}

impl IoError {
    /// An error about `path` (at `line`, 1-based, if given).
    pub fn new(path: impl Into<PathBuf>, line: Option<usize>, reason: IoReason) -> IoError {
        IoError {
            path: path.into(),
            line,
            reason,
        }
    }
}

/// Why a file could not be read or written.
#[derive(Debug, Error)]
pub enum IoReason {
    /// A coordinate is NaN or infinite.
    #[error("not a finite number (NaN or infinite)")]
    NotFinite,
    /// Fewer than 3 distinct points.
    #[error("a profile needs at least 3 distinct points, found {found}")]
    TooFewPoints {
        /// Number of distinct points found.
        found: usize,
    },
    /// The segment starting at the error's line crosses the one starting at `other_line`.
    #[error("the curve intersects itself: the segment from this line crosses the segment from line {other_line}")]
    SelfIntersection {
        /// 1-based line of the first point of the other segment.
        other_line: usize,
    },
    /// A wheel whose tread is not a single-valued function of y (it folds back at this line).
    #[error("the wheel profile is not single-valued over the tread: it runs back in y near y = {y_mm:.3} mm (file axes)")]
    WheelNotSingleValued {
        /// Lateral position of the fold in the file's axes, mm.
        y_mm: f64,
    },
    /// A length unit that is not mm, cm, m or in.
    /// (The token is kept for the program, not shown: the content of the file is not quoted.)
    #[error("unknown unit (expected mm, cm, m or in)")]
    UnknownUnit(String),
    /// The file format could not be recognised.
    #[error("unknown format: {0}")]
    UnknownFormat(String),
    /// A key or section the format requires is missing.
    #[error("missing header key '{0}'")]
    MissingKey(String),
    /// A field that should be a number is not.
    /// (The field is kept for the program, never shown: the file may be anything, e.g. a wrong
    /// path to a system file, and its content is not quoted.)
    #[error(
        "unreadable number: a field that should be a number is not (its content is not shown)"
    )]
    BadNumber(String),
    /// The operating system refused to read or write.
    #[error("I/O error: {0}")]
    Io(std::io::Error),
    /// The points were rejected by the profile core.
    #[error("{0}")]
    Profile(ProfileError),
    /// Any other violation of the format or of the conventions.
    #[error("{0}")]
    Invalid(String),
    /// A slice file of a `.slcs` set could not be read.
    #[error("slice file: {0}")]
    SliceFile(Box<IoError>),
}

/// A length unit of file data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LengthUnit {
    /// Millimetres (the default of plain tables and MiniProf files).
    #[default]
    Millimetre,
    /// Centimetres.
    Centimetre,
    /// Metres.
    Metre,
    /// Inches (25.4 mm).
    Inch,
}

impl LengthUnit {
    /// The size of the unit in metres (m per unit).
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Millimetre => 1e-3,
            LengthUnit::Centimetre => 1e-2,
            LengthUnit::Metre => 1.0,
            LengthUnit::Inch => 0.0254,
        }
    }

    /// Parses a unit name ("mm", "millimetre", "cm", "m", "metre", "meter", "in", "inch", ...);
    /// `None` if it is not a known length unit.
    pub fn parse(name: &str) -> Option<LengthUnit> {
        let n = name.trim().trim_matches(|c| c == '\'' || c == '"');
        match n.to_ascii_lowercase().as_str() {
            "mm" | "millimetre" | "millimetres" | "millimeter" | "millimeters" => {
                Some(LengthUnit::Millimetre)
            }
            "cm" | "centimetre" | "centimetres" | "centimeter" | "centimeters" => {
                Some(LengthUnit::Centimetre)
            }
            "m" | "metre" | "metres" | "meter" | "meters" => Some(LengthUnit::Metre),
            "in" | "inch" | "inches" => Some(LengthUnit::Inch),
            _ => None,
        }
    }

    /// Short symbol ("mm", "cm", "m", "in").
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Millimetre => "mm",
            LengthUnit::Centimetre => "cm",
            LengthUnit::Metre => "m",
            LengthUnit::Inch => "in",
        }
    }
}

/// The single-profile file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileFormat {
    /// Plain table `.csv`, `.txt`, `.dat`: columns y z (optional third column ignored).
    Plain,
    /// MiniProf `.ban` (rail) or `.whl` (wheel).
    MiniProf,
    /// SIMPACK `.prr` (rail) or `.prw` (wheel).
    Simpack,
}

impl ProfileFormat {
    /// The format an extension (without the dot, any case) stands for.
    pub fn from_extension(ext: &str) -> Option<ProfileFormat> {
        match ext.to_ascii_lowercase().as_str() {
            "csv" | "txt" | "dat" => Some(ProfileFormat::Plain),
            "ban" | "whl" => Some(ProfileFormat::MiniProf),
            "prr" | "prw" => Some(ProfileFormat::Simpack),
            _ => None,
        }
    }

    /// The format the content clearly belongs to (SIMPACK section markers, a MiniProf first
    /// line or MiniProf keys), if any; plain tables have no marker.
    pub fn sniff(text: &str) -> Option<ProfileFormat> {
        let mut first = true;
        for line in text.lines().take(200) {
            let t = line.trim().trim_start_matches('\u{feff}');
            if t.is_empty() {
                continue;
            }
            let lower = t.to_ascii_lowercase();
            if first && (lower.starts_with("miniprof") || lower.starts_with("#miniwheelprof")) {
                return Some(ProfileFormat::MiniProf);
            }
            first = false;
            let word = lower.split('!').next().unwrap_or("").trim();
            if matches!(word, "point.begin" | "header.begin" | "spline.begin") {
                return Some(ProfileFormat::Simpack);
            }
            let key = lower.trim_start_matches('"');
            if key.starts_with("columndef=")
                || key.starts_with("xypoints=")
                || key.starts_with("mptypeno=")
            {
                return Some(ProfileFormat::MiniProf);
            }
        }
        None
    }
}

/// Where a read profile is put.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Placement {
    /// Into frogbench's convention (see the module documentation).
    #[default]
    Normalise,
    /// Units and axes converted (z up, m), gauge side / flange side as the format's rule or
    /// [`ReadOptions::mirror_y`] says, but no translation: the file's origin is kept.
    AsInFile,
}

/// Options of the profile readers.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadOptions {
    /// Wheel or rail; `None`: from the file (SIMPACK `type`, a plain table's `# kind:` line, a
    /// MiniProf `#MINIWHEELPROF` line) or its extension (`.whl`/`.prw` wheel, `.ban`/`.prr`
    /// rail).
    pub kind: Option<ProfileKind>,
    /// Length unit of the coordinates, overriding what the file says; `None`: from the file
    /// (plain table header, SIMPACK `units.len.f`), mm for plain tables and MiniProf.
    pub unit: Option<LengthUnit>,
    /// Whether to negate the file's lateral coordinate (after SIMPACK's own `mirror.y`);
    /// `None`: the format's rule (module documentation).
    pub mirror_y: Option<bool>,
    /// Whether the file's vertical axis points down, so that z is negated (after SIMPACK's
    /// own `mirror.z`); `None`: the format's rule (SIMPACK and MiniProf wheels: down; MiniProf
    /// rails: up; plain tables: up, unless the second column is headed `F`).
    pub flip_z: Option<bool>,
    /// Normalise into frogbench's convention (default) or keep the file's origin.
    pub placement: Placement,
    /// If set, split the curve into pieces where consecutive segments turn by more than this
    /// angle, rad (kink detection for measured data); break points given by the file are kept
    /// either way.
    pub kink_angle: Option<f64>,
    /// Whether a slice set may name slice files outside its folder (absolute paths, `..`, or
    /// symbolic links leaving it); default `false`: refused, so that a set cannot make the
    /// reader open (and quote) arbitrary files. A session allows it with `outside_files =
    /// true` on the slice set's entry.
    pub outside_files: bool,
}

/// The largest profile or slice file read, bytes (64 MiB, [`crate::memory::MAX_INPUT_BYTES`]):
/// a measured profile is some 10 kB, a slice set's index a few kB; the cap keeps a wrong path
/// (a 1 GB file) from filling the memory. Files are read through the input primitive
/// ([`crate::fsutil::read`]): devices, FIFOs and directories are refused without blocking.
pub const MAX_FILE_BYTES: u64 = crate::fsutil::read::PROFILE.max_bytes;

/// Reads one profile, choosing the format by content and extension (`.csv/.txt/.dat` plain,
/// `.ban/.whl` MiniProf, `.prr/.prw` SIMPACK), and normalises it (module documentation). The
/// profile's coordinates are in metres.
pub fn read_profile(path: impl AsRef<Path>, opts: &ReadOptions) -> Result<Profile, IoError> {
    let path = path.as_ref();
    let text = read_text(path)?;
    parse_profile(&text, path, None, opts)
}

/// As [`read_profile`], on the text of a file: `name_for_errors` names it in errors (its
/// extension and stem also serve as for a path); `format`: `None` to sniff it. The profile's
/// coordinates are in metres.
pub fn parse_profile(
    text: &str,
    name_for_errors: impl AsRef<Path>,
    format: Option<ProfileFormat>,
    opts: &ReadOptions,
) -> Result<Profile, IoError> {
    load(text, name_for_errors.as_ref(), format, opts).map(|l| l.profile)
}

/// Reads a file as text: invalid UTF-8 is replaced (MiniProf headers may be Latin-1), NUL bytes
/// mark binary data and are an error.
pub(crate) fn read_text(path: &Path) -> Result<String, IoError> {
    let bytes =
        crate::fsutil::read::read_bytes(path, crate::fsutil::read::PROFILE).map_err(|e| {
            let reason = if e.kind() == std::io::ErrorKind::InvalidInput {
                IoReason::Invalid(e.to_string())
            } else {
                IoReason::Io(e)
            };
            IoError::new(path, None, reason)
        })?;
    if bytes.contains(&0) {
        return Err(IoError::new(
            path,
            None,
            IoReason::UnknownFormat("binary data, not a text file".into()),
        ));
    }
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// A profile as read, and whether its points were reversed with respect to the file order.
pub(crate) struct Loaded {
    pub profile: Profile,
    pub reversed: bool,
}

/// The points of a file before normalisation (internal).
pub(crate) struct Parsed {
    /// Points in the file's axes after the format's own preprocessing, m.
    pub pts: Vec<[f64; 2]>,
    /// 1-based line of each point.
    pub lines: Vec<usize>,
    /// Break indices into `pts` given by the file.
    pub breaks: Vec<usize>,
    /// Wheel or rail, if the file says.
    pub kind: Option<ProfileKind>,
    /// The format's axis rules.
    pub rules: Rules,
}

/// Axis conventions of a format (internal).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Rules {
    /// Plain table; `z_down` if its second column is the radial height F.
    Plain { z_down: bool },
    /// MiniProf: wheels X from the flange back and Y = F (down); rails X towards the gauge face
    /// and Y up.
    MiniProf,
    /// SIMPACK: z down, gauge / flange side at y < 0.
    Simpack,
}

impl Rules {
    fn z_down(self, kind: ProfileKind) -> bool {
        match self {
            Rules::Plain { z_down } => z_down,
            Rules::MiniProf => kind == ProfileKind::Wheel,
            Rules::Simpack => true,
        }
    }

    fn mirror_y(self, kind: ProfileKind) -> bool {
        matches!(self, Rules::MiniProf) && kind == ProfileKind::Rail
    }
}

/// A plain-table wheel contains its flange back face if the points within this distance (m) of
/// its smallest y span at least [`BACK_FACE_HEIGHT`] vertically.
const BACK_FACE_WIDTH: f64 = 1e-3;
/// See [`BACK_FACE_WIDTH`], m.
const BACK_FACE_HEIGHT: f64 = 5e-3;
/// Largest fold-back in y over a wheel's tread and flange that is taken for measurement noise
/// and removed, m; larger folds are rejected.
const FOLD_NOISE: f64 = 1e-3;
/// A wheel whose flange tip lies at y > this (file axes, m) and has no back face is measured
/// from the flange back rather than from the tape circle.
const BACK_ORIGIN_TIP_Y: f64 = -0.030;
/// Smallest flange height accepted after normalisation, m.
const MIN_FLANGE_HEIGHT: f64 = 0.010;
/// How far a rail's curve must fall on both sides of its highest point, m.
const TOP_DROP: f64 = 0.5e-3;
/// Plausible size of a profile (largest of width and height), m.
pub(crate) const MIN_EXTENT: f64 = 0.005;
/// See [`MIN_EXTENT`], m.
pub(crate) const MAX_EXTENT: f64 = 1.0;

pub(crate) fn load(
    text: &str,
    path: &Path,
    format: Option<ProfileFormat>,
    opts: &ReadOptions,
) -> Result<Loaded, IoError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let format = match format {
        Some(f) => f,
        None => detect_format(&ext, text).map_err(|r| IoError::new(path, None, r))?,
    };
    let parsed = match format {
        ProfileFormat::Plain => plain::parse(text, path, opts)?,
        ProfileFormat::MiniProf => miniprof::parse(text, path, opts)?,
        ProfileFormat::Simpack => simpack::parse(text, path, opts)?,
    };
    let ext_kind = match ext.as_str() {
        "whl" | "prw" => Some(ProfileKind::Wheel),
        "ban" | "prr" => Some(ProfileKind::Rail),
        _ => None,
    };
    let word = |k: ProfileKind| match k {
        ProfileKind::Wheel => "wheel",
        ProfileKind::Rail => "rail",
    };
    let file_kind = parsed
        .kind
        .map(|k| (k, "its kind line or SIMPACK type"))
        .or(ext_kind.map(|k| (k, "its extension")));
    if let (Some(asked), Some((found, by))) = (opts.kind, file_kind) {
        if asked != found {
            return Err(IoError::new(
                path,
                None,
                IoReason::Invalid(format!(
                    "read as a {} (--kind {0}, or the session key naming it), but {by} says {}",
                    word(asked),
                    word(found)
                )),
            ));
        }
    }
    let kind = opts.kind.or(file_kind.map(|k| k.0)).ok_or_else(|| {
        IoError::new(
            path,
            None,
            IoReason::Invalid(
                "cannot tell a wheel from a rail: give --kind wheel|rail or a '# kind: wheel' \
                 / '# kind: rail' line"
                    .into(),
            ),
        )
    })?;
    let name = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("profile")
        .to_string();
    finish(parsed, kind, name, path, opts)
}

/// The points of a profile file in its own axes (after the format's preprocessing, before any
/// axis convention or check), m, as its unit option or the file says: what unit detection
/// measures.
pub(crate) fn parse_points(
    text: &str,
    path: &Path,
    opts: &ReadOptions,
) -> Result<Vec<[f64; 2]>, IoError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let format = detect_format(&ext, text).map_err(|r| IoError::new(path, None, r))?;
    let parsed = match format {
        ProfileFormat::Plain => plain::parse(text, path, opts)?,
        ProfileFormat::MiniProf => miniprof::parse(text, path, opts)?,
        ProfileFormat::Simpack => simpack::parse(text, path, opts)?,
    };
    Ok(parsed.pts)
}

fn detect_format(ext: &str, text: &str) -> Result<ProfileFormat, IoReason> {
    if ext == "slcs" {
        return Err(IoReason::UnknownFormat(
            "a .slcs file holds a set of slices: read it with read_slcs".into(),
        ));
    }
    if let Some(f) = ProfileFormat::sniff(text) {
        return Ok(f);
    }
    ProfileFormat::from_extension(ext).ok_or_else(|| {
        IoReason::UnknownFormat(format!(
            "extension '{ext}' is none of .csv .txt .dat .ban .whl .prr .prw and the content \
             has no SIMPACK or MiniProf marker"
        ))
    })
}

/// Converts axes, orders and validates the points, and places the profile.
fn finish(
    parsed: Parsed,
    kind: ProfileKind,
    name: String,
    path: &Path,
    opts: &ReadOptions,
) -> Result<Loaded, IoError> {
    let err = |line: Option<usize>, reason: IoReason| IoError::new(path, line, reason);
    let invalid = |msg: String| IoError::new(path, None, IoReason::Invalid(msg));
    let Parsed {
        mut pts,
        lines,
        breaks,
        rules,
        ..
    } = parsed;
    if pts.is_empty() {
        return Err(err(None, IoReason::TooFewPoints { found: 0 }));
    }
    for b in &breaks {
        if *b >= pts.len() {
            return Err(invalid(format!(
                "break index {b} is outside the {} points",
                pts.len()
            )));
        }
    }
    if opts.flip_z.unwrap_or(rules.z_down(kind)) {
        pts.iter_mut().for_each(|p| p[1] = -p[1]);
    }
    let mut mirror = opts.mirror_y.unwrap_or(rules.mirror_y(kind));
    if kind == ProfileKind::Wheel
        && opts.mirror_y.is_none()
        && opts.placement == Placement::Normalise
    {
        // Flange side: the tip (lowest point) must be on the small-y half after mirroring.
        let sign = if mirror { -1.0 } else { 1.0 };
        let (lo, hi) = range(pts.iter().map(|p| sign * p[0]));
        if let Some(tip) = pts.iter().min_by(|a, b| a[1].total_cmp(&b[1])) {
            if sign * tip[0] > 0.5 * (lo + hi) {
                mirror = !mirror;
            }
        }
    }
    if mirror {
        pts.iter_mut().for_each(|p| p[0] = -p[0]);
    }
    // Drop consecutive duplicates (as Profile::new does), keeping lines and breaks in step.
    let mut kp: Vec<[f64; 2]> = Vec::with_capacity(pts.len());
    let mut kl: Vec<usize> = Vec::with_capacity(pts.len());
    let mut map = vec![0usize; pts.len()];
    for (i, p) in pts.iter().enumerate() {
        let dup = kp
            .last()
            .is_some_and(|q| (q[0] - p[0]).hypot(q[1] - p[1]) < 1e-12);
        if !dup {
            kp.push(*p);
            kl.push(lines.get(i).copied().unwrap_or(0));
        }
        map[i] = kp.len() - 1;
    }
    if kp.len() < 3 {
        return Err(err(None, IoReason::TooFewPoints { found: kp.len() }));
    }
    let (ylo, yhi) = range(kp.iter().map(|p| p[0]));
    let (zlo, zhi) = range(kp.iter().map(|p| p[1]));
    let extent = (yhi - ylo).max(zhi - zlo);
    if !(MIN_EXTENT..=MAX_EXTENT).contains(&extent) {
        return Err(invalid(format!(
            "the profile is {:.4} mm across, not the size of a rail or wheel profile: wrong \
             length unit?",
            to_mm(extent)
        )));
    }
    if let Some((a, b)) = repeated_point(&kp) {
        let (la, lb) = (kl[a], kl[b]);
        return Err(err(
            Some(lb).filter(|&l| l > 0),
            IoReason::Invalid(format!(
                "the point of line {la} comes again {} points later: the curve folds back on \
                 itself (a row pasted twice?)",
                b - a
            )),
        ));
    }
    let mut brk: Vec<usize> = breaks.iter().map(|&b| map[b]).collect();
    let n = kp.len();
    let reversed = kp[0][0] > kp[n - 1][0];
    if reversed {
        kp.reverse();
        kl.reverse();
        brk.iter_mut().for_each(|b| *b = n - 1 - *b);
    }
    if kind == ProfileKind::Wheel {
        remove_small_folds(&mut kp, &mut kl, &mut brk);
        if kp.len() < 3 {
            return Err(err(None, IoReason::TooFewPoints { found: kp.len() }));
        }
    }
    let n = kp.len();
    if let Some(angle) = opts.kink_angle {
        for i in 1..n - 1 {
            let a = (kp[i][1] - kp[i - 1][1]).atan2(kp[i][0] - kp[i - 1][0]);
            let b = (kp[i + 1][1] - kp[i][1]).atan2(kp[i + 1][0] - kp[i][0]);
            let turn = (b - a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            if turn.abs() > angle {
                brk.push(i);
            }
        }
    }
    let profile = Profile::new(name, kind, kp.clone(), &brk)
        .map_err(|e| map_profile_error(e, &kp, &kl, path))?;
    // After Profile::new, which names a wheel's fold over the tread itself.
    if let Some((i, turn)) = consistency::reversal(&kp) {
        return Err(err(
            Some(kl[i]).filter(|&l| l > 0),
            IoReason::Invalid(format!(
                "the curve turns back on itself at this point (by {} degrees, more than {}): \
                 rows out of order or a spike in z?",
                crate::check::show(turn.round()),
                crate::check::show(consistency::MAX_TURN_DEG)
            )),
        ));
    }
    let profile = match opts.placement {
        Placement::AsInFile => profile,
        Placement::Normalise => match kind {
            ProfileKind::Rail => place_rail(profile).map_err(invalid)?,
            ProfileKind::Wheel => {
                place_wheel(profile, matches!(rules, Rules::Plain { .. })).map_err(invalid)?
            }
        },
    };
    Ok(Loaded { profile, reversed })
}

/// Drops the points of a wheel (ordered from small y) that run back in y by at most
/// [`FOLD_NOISE`] over the tread and flange, i.e. outside 2 mm from either lateral end, as
/// `Profile`'s single-valuedness check counts them (measurement noise, e.g. at the flange tip of
/// `Car7216_0001r.whl`); breaks on dropped points are dropped.
fn remove_small_folds(pts: &mut Vec<[f64; 2]>, lines: &mut Vec<usize>, breaks: &mut Vec<usize>) {
    let (ylo, yhi) = range(pts.iter().map(|p| p[0]));
    let (lo, hi) = (ylo + 2e-3, yhi - 2e-3);
    let mut keep = vec![true; pts.len()];
    let mut run = f64::NEG_INFINITY;
    for (i, p) in pts.iter().enumerate() {
        if p[0] < run - 1e-9 && run > lo && run < hi && run - p[0] <= FOLD_NOISE {
            keep[i] = false;
        } else {
            run = run.max(p[0]);
        }
    }
    if keep.iter().all(|&k| k) {
        return;
    }
    let mut new_index = vec![usize::MAX; pts.len()];
    let mut j = 0;
    for (i, &k) in keep.iter().enumerate() {
        if k {
            new_index[i] = j;
            j += 1;
        }
    }
    let mut it = keep.iter();
    pts.retain(|_| *it.next().unwrap_or(&true));
    let mut it = keep.iter();
    lines.retain(|_| *it.next().unwrap_or(&true));
    *breaks = breaks
        .iter()
        .filter_map(|&b| new_index.get(b).copied().filter(|&i| i != usize::MAX))
        .collect();
}

/// The first pair `(i, j)`, `j > i + 1`, of points that coincide (within 1 nm) other than the
/// two ends of a closed curve: a curve running back over itself.
fn repeated_point(pts: &[[f64; 2]]) -> Option<(usize, usize)> {
    let mut order: Vec<usize> = (0..pts.len()).collect();
    order.sort_by(|&a, &b| {
        pts[a][0]
            .total_cmp(&pts[b][0])
            .then(pts[a][1].total_cmp(&pts[b][1]))
    });
    let last = pts.len().saturating_sub(1);
    // Equal points are neighbours in (y, z) order: one pass, O(n log n) for any input.
    order
        .windows(2)
        .filter_map(|w| {
            let (p, q) = (pts[w[0]], pts[w[1]]);
            let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
            let same = (q[0] - p[0]).abs() <= 1e-9 && (q[1] - p[1]).abs() <= 1e-9;
            (same && b > a + 1 && !(a == 0 && b == last)).then_some((a, b))
        })
        .min()
}

fn range(it: impl Iterator<Item = f64>) -> (f64, f64) {
    it.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// Maps a profile-core error on the ordered points `pts` (lines `lines`) to a file error.
fn map_profile_error(e: ProfileError, pts: &[[f64; 2]], lines: &[usize], path: &Path) -> IoError {
    let line_of = |i: usize| lines.get(i).copied().filter(|&l| l > 0);
    match e {
        ProfileError::NotFinite { index } => {
            IoError::new(path, line_of(index), IoReason::NotFinite)
        }
        ProfileError::TooFewPoints { found } => {
            IoError::new(path, None, IoReason::TooFewPoints { found })
        }
        ProfileError::SelfIntersection { first, second } => {
            match (line_of(first), line_of(second)) {
                (Some(a), Some(b)) => IoError::new(
                    path,
                    Some(b.max(a)),
                    IoReason::SelfIntersection {
                        other_line: a.min(b),
                    },
                ),
                _ => IoError::new(path, None, IoReason::Profile(e)),
            }
        }
        ProfileError::WheelNotSingleValued { y_mm } => {
            // The fold starts at the point with this y whose successor lies at smaller y.
            let at = (0..pts.len().saturating_sub(1)).find(|&i| {
                (pts[i][0] * 1e3 - y_mm).abs() < 1e-9 * y_mm.abs().max(1.0)
                    && pts[i + 1][0] < pts[i][0]
            });
            IoError::new(
                path,
                at.and_then(|i| line_of(i + 1)),
                IoReason::WheelNotSingleValued { y_mm },
            )
        }
        ProfileError::BadBreak { .. } => IoError::new(path, None, IoReason::Profile(e)),
    }
}

/// Rail placement: highest point at z = 0, gauge point at y = 0.
fn place_rail(p: Profile) -> Result<Profile, String> {
    let (y_top, top) = p
        .points()
        .iter()
        .map(|q| (q[0], q[1]))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .ok_or("empty profile")?;
    // The top of a rail lies inside its curve, which falls away on both sides; an upside-down
    // file has its highest point at (or next to) an end.
    let i_top = p
        .points()
        .iter()
        .position(|q| q[1] == top)
        .ok_or("empty profile")?;
    let (before, after) = p.points().split_at(i_top);
    let low = |s: &[[f64; 2]]| s.iter().map(|q| q[1]).fold(f64::INFINITY, f64::min);
    if low(before) > top - TOP_DROP || low(after) > top - TOP_DROP {
        return Err(format!(
            "the highest point of the rail is at an end of the curve, not on a running surface \
             falling away on both sides by {:.1} mm: is the file upside down (its z growing \
             downwards; a measured crossing takes z_axis = \"down\")?",
            to_mm(TOP_DROP)
        ));
    }
    let gauge = p
        .crossings_at_height(top - rail::GAUGE_POINT_DEPTH)
        .into_iter()
        .find(|&y| y < y_top)
        .ok_or_else(|| {
            format!(
                "no gauge point: the gauge (small-y) side of the rail does not reach {:.0} mm \
                 below the top: is the gauge side on the large-y side (mirror the file: \
                 profile show --mirror-y), or is this not a whole rail head?",
                to_mm(rail::GAUGE_POINT_DEPTH)
            )
        })?;
    Ok(p.translated(-gauge, -top))
}

/// Wheel placement: tape-circle convention (see the module documentation); `use_back_face`:
/// the format has no lateral reference of its own (plain tables), so a flange back face in the
/// data is used.
fn place_wheel(p: Profile, use_back_face: bool) -> Result<Profile, String> {
    let (tip_y, _) = p
        .points()
        .iter()
        .map(|q| (q[0], q[1]))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .ok_or("empty profile")?;
    let y_min = p.bbox().y_min;
    let (face_lo, face_hi) = range(
        p.points()
            .iter()
            .filter(|q| q[0] <= y_min + BACK_FACE_WIDTH)
            .map(|q| q[1]),
    );
    let has_back = y_min < tip_y && face_hi - face_lo >= BACK_FACE_HEIGHT;
    let placed = if use_back_face && has_back {
        wheel::to_tape_circle(&p).ok_or_else(|| {
            "the wheel has no tread 70 mm from its flange back (the tape circle)".to_string()
        })?
    } else {
        let dy = if tip_y > BACK_ORIGIN_TIP_Y {
            -wheel::TAPE_FROM_BACK
        } else {
            0.0
        };
        let z0 = p.z_at(-dy).ok_or_else(|| {
            format!(
                "the wheel profile does not reach the tape circle (y = {:.1} mm in the file's \
                 axes)",
                to_mm(-dy)
            )
        })?;
        p.translated(dy, -z0)
    };
    let (ty, tz) = placed
        .points()
        .iter()
        .map(|q| (q[0], q[1]))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .ok_or("empty profile")?;
    if ty >= 0.0 || tz > -MIN_FLANGE_HEIGHT {
        return Err(format!(
            "no flange below the tread at y < 0 (lowest point {:.2} mm at y = {:.2} mm): is the \
             file upside down (its z growing downwards) or mirrored (profile show --mirror-y)?",
            to_mm(tz),
            to_mm(ty)
        ));
    }
    Ok(placed)
}

/// Splits a data line into fields: on `;` (then `,` inside a field is a decimal comma) if the
/// line has one, else on commas; always on whitespace. Empty fields are dropped.
pub(crate) fn split_fields(line: &str) -> Vec<String> {
    if line.contains(';') {
        line.split(';')
            .flat_map(|f| f.split_whitespace())
            .map(|f| f.replace(',', "."))
            .collect()
    } else {
        line.split(|c: char| c == ',' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .map(str::to_string)
            .collect()
    }
}

/// Parses a number field; accepts Fortran `D` exponents. NaN and infinities parse (the caller
/// rejects them with their line).
pub(crate) fn parse_number(field: &str) -> Option<f64> {
    let f = field.trim();
    if let Ok(v) = f.parse::<f64>() {
        return Some(v);
    }
    if f.contains(['d', 'D'])
        && f.chars()
            .all(|c| c.is_ascii_digit() || "+-.dDeE".contains(c))
    {
        return f.replace(['d', 'D'], "e").parse::<f64>().ok();
    }
    None
}

/// The leading numeric fields of a line and the index of the first non-numeric field.
pub(crate) fn leading_numbers(fields: &[String]) -> (Vec<f64>, usize) {
    let mut out = Vec::new();
    for f in fields {
        match parse_number(f) {
            Some(v) => out.push(v),
            None => break,
        }
    }
    let n = out.len();
    (out, n)
}

#[cfg(test)]
mod slcs_safety_tests;
#[cfg(test)]
pub(crate) mod tests;
