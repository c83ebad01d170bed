//! The grinding plan: a design crossing against a measured one, section by section.
//!
//! At each section `x` and for each rail body present in both crossings (nose rail, wing rail,
//! ...), the two running surfaces (upper envelopes of the profile polylines) are sampled
//! on one lateral grid. The removal depth is the vertical distance `measured - design`: positive
//! where grinding takes material off, negative where the design lies above the measured surface
//! (material missing: a weld repair, not grinding). Depths are reported normal to the surfaces
//! (the vertical distance times the cosine of the steeper surface's slope), so that a flank a few
//! hundredths of a millimetre off laterally reads as that, not as its vertical magnification;
//! areas and volumes come from the vertical distances, which give the area between the two
//! surfaces exactly. The comparison covers the head down to
//! [`GrindSettings::window`] below the lower of the two tops; below that floor (and beside a
//! body) both surfaces count as the floor, so a flank that is wider on the measured rail is
//! removal down to the floor. Areas are integrals of the positive and negative parts of the depth
//! over `y` (trapezoidal), volumes integrals of the areas over `x` (trapezoidal). docs/grind.md
//! explains the choices.

use crate::geometry::{Body, BodyKind, CrossingGeometry, GeometryError};
use frogbench_models::units::to_mm;

mod plot;
pub use plot::plan_svg;

/// How a grinding plan is taken. Lengths in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrindSettings {
    /// First section, m from TP; `None`: the start of the overlap of both crossings' ranges
    /// with the nose (`x >= 0`).
    pub from: Option<f64>,
    /// Last section, m from TP; `None`: the end of that overlap.
    pub to: Option<f64>,
    /// Spacing of the sections along the track, m.
    pub step: f64,
    /// Spacing of the lateral grid, m.
    pub dy: f64,
    /// Depth of the compared head below the lower of the two tops, m.
    pub window: f64,
    /// Depths smaller than this (m) count as zero: the flagged "material missing" spans and
    /// the counts of sections that need work use it.
    pub tolerance: f64,
}

impl Default for GrindSettings {
    fn default() -> Self {
        GrindSettings {
            from: None,
            to: None,
            step: 10e-3,
            dy: 0.1e-3,
            window: 14e-3,
            tolerance: 0.02e-3,
        }
    }
}

/// The largest value of a depth and where it is. m.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Extreme {
    /// The depth, m (positive: removal; for missing material the amount missing).
    pub depth: f64,
    /// Section, m from TP.
    pub x: f64,
    /// Lateral position, m.
    pub y: f64,
}

/// A lateral span of one section where the design lies above the measured surface by more than
/// the tolerance (material missing). m.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MissingSpan {
    /// First lateral position of the span, m.
    pub y_from: f64,
    /// Last lateral position of the span, m.
    pub y_to: f64,
    /// The largest missing depth in it, m.
    pub depth: f64,
}

/// One body at one section.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionBody {
    /// Which rail.
    pub kind: BodyKind,
    /// Lateral position of the first grid point, m.
    pub y0: f64,
    /// Lateral grid spacing, m.
    pub dy: f64,
    /// Removal depth at each grid point (measured minus design, normal to the surfaces;
    /// negative where material is missing), m.
    pub depth: Vec<f64>,
    /// The measured surface at each grid point (the floor beside the body), m.
    pub z_measured: Vec<f64>,
    /// The design surface at each grid point (the floor beside the body), m.
    pub z_design: Vec<f64>,
    /// The floor of the comparison, m.
    pub floor: f64,
    /// Removed area (integral of the positive depth over y), m^2.
    pub removed_area: f64,
    /// Missing area (integral of the negative depth over y, positive), m^2.
    pub missing_area: f64,
    /// The deepest removal (0 where there is none).
    pub max_removal: Extreme,
    /// The deepest missing material (0 where there is none).
    pub max_missing: Extreme,
    /// The spans of missing material.
    pub missing: Vec<MissingSpan>,
}

impl SectionBody {
    /// Lateral position of grid point `i`, m.
    pub fn y(&self, i: usize) -> f64 {
        self.y0 + i as f64 * self.dy
    }
}

/// One section of the plan.
#[derive(Debug, Clone, PartialEq)]
pub struct GrindSection {
    /// Position, m from TP.
    pub x: f64,
    /// The bodies present in both crossings, in the design's order.
    pub bodies: Vec<SectionBody>,
    /// Bodies present in only one of the crossings here (not compared), with `true` when it is
    /// the measured one.
    pub unmatched: Vec<(BodyKind, bool)>,
}

/// The totals of one body kind over the plan.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BodyTotals {
    /// Which rail.
    pub kind: BodyKind,
    /// Removed volume, m^3.
    pub removed_volume: f64,
    /// Missing volume (design above the measured surface), m^3.
    pub missing_volume: f64,
    /// The deepest removal over the plan.
    pub max_removal: Extreme,
    /// The deepest missing material over the plan.
    pub max_missing: Extreme,
    /// Sections where the body was compared.
    pub sections: usize,
    /// Sections with missing material beyond the tolerance.
    pub sections_missing: usize,
}

/// A grinding plan: the sections and the totals per body kind.
#[derive(Debug, Clone, PartialEq)]
pub struct GrindPlan {
    /// How it was taken.
    pub settings: GrindSettings,
    /// The sections, in increasing `x`.
    pub sections: Vec<GrindSection>,
    /// The totals per body kind, in order of first appearance.
    pub totals: Vec<BodyTotals>,
}

impl GrindPlan {
    /// The totals of one body kind, if it was compared anywhere.
    pub fn totals_of(&self, kind: BodyKind) -> Option<&BodyTotals> {
        self.totals.iter().find(|t| t.kind == kind)
    }

    /// The section nearest to `x` (m), if any.
    pub fn section_near(&self, x: f64) -> Option<&GrindSection> {
        self.sections
            .iter()
            .min_by(|a, b| (a.x - x).abs().total_cmp(&(b.x - x).abs()))
    }
}

/// The largest number of sections, and of lateral points per section, a plan takes (a budget
/// against settings that would ask for unbounded work).
pub const MAX_SAMPLES: usize = 200_000;

/// Inset of the lateral grid from the outermost body ends, m.
const EDGE: f64 = 1e-6;

fn invalid(variable: &str, value: f64, why: &str) -> GeometryError {
    GeometryError::Invalid {
        variable: variable.into(),
        value,
        why: why.into(),
    }
}

impl GrindSettings {
    /// Checks the settings, naming the CLI flag (in mm) that is wrong.
    pub fn validate(&self) -> Result<(), GeometryError> {
        // The ranges of the `grind` flags in the range table (with their reasons), in mm.
        let mm = [
            ("--step-mm", self.step),
            ("--dy-mm", self.dy),
            ("--window-mm", self.window),
            ("--tolerance-mm", self.tolerance),
        ];
        for (name, v) in mm {
            let r = crate::ranges::find(crate::ranges::Scope::Flag("grind"), name);
            if let Some(r) = r.filter(|r| !r.contains(to_mm(v))) {
                let show = crate::check::show;
                let why = match r.lower_open {
                    true => format!("must be a positive number of at most {} mm", show(r.upper)),
                    false => format!("must be between {} and {} mm", show(r.lower), show(r.upper)),
                };
                return Err(invalid(name, to_mm(v), &why));
            }
        }
        for (name, v) in [("--from-mm", self.from), ("--to-mm", self.to)] {
            if let Some(v) = v.filter(|v| !v.is_finite()) {
                return Err(invalid(name, v, "must be a finite number"));
            }
        }
        Ok(())
    }

    /// The section positions over the overlap of the two ranges, m.
    fn positions(
        &self,
        design: (f64, f64),
        measured: (f64, f64),
    ) -> Result<Vec<f64>, GeometryError> {
        let lo = self.from.unwrap_or(design.0.max(measured.0).max(0.0));
        let hi = self.to.unwrap_or(design.1.min(measured.1));
        if hi < lo || hi.is_nan() || lo.is_nan() {
            return Err(GeometryError::Slices {
                name: "grinding plan".into(),
                why: format!(
                    "no sections: from {:.1} mm to {:.1} mm (the design covers {:.1}..{:.1} mm, \
                     the measured crossing {:.1}..{:.1} mm)",
                    to_mm(lo),
                    to_mm(hi),
                    to_mm(design.0),
                    to_mm(design.1),
                    to_mm(measured.0),
                    to_mm(measured.1)
                ),
            });
        }
        let n = ((hi - lo) / self.step).floor() + 1.0;
        let Some(n) = crate::num::count(n, MAX_SAMPLES) else {
            return Err(invalid(
                "--step-mm",
                to_mm(self.step),
                &format!(
                    "gives {} sections over {:.0} mm: too many",
                    crate::check::show(n),
                    to_mm(hi - lo)
                ),
            ));
        };
        let mut xs: Vec<f64> = (0..n).map(|i| lo + i as f64 * self.step).collect();
        if hi - xs[n - 1] > 1e-9 {
            xs.push(hi);
        }
        Ok(xs)
    }
}

/// The grinding plan of `design` against `measured`.
pub fn grinding_plan(
    design: &dyn CrossingGeometry,
    measured: &dyn CrossingGeometry,
    settings: &GrindSettings,
) -> Result<GrindPlan, GeometryError> {
    settings.validate()?;
    let xs = settings.positions(design.x_range(), measured.x_range())?;
    let mut sections = Vec::with_capacity(xs.len());
    for &x in &xs {
        sections.push(section(design, measured, x, settings)?);
    }
    let totals = totals(&sections);
    Ok(GrindPlan {
        settings: *settings,
        sections,
        totals,
    })
}

/// The plan at one section.
pub fn section(
    design: &dyn CrossingGeometry,
    measured: &dyn CrossingGeometry,
    x: f64,
    settings: &GrindSettings,
) -> Result<GrindSection, GeometryError> {
    let d = design.bodies_at(x);
    let m = measured.bodies_at(x);
    let mut kinds: Vec<BodyKind> = Vec::new();
    for b in d.iter().chain(&m) {
        if !kinds.contains(&b.kind) {
            kinds.push(b.kind);
        }
    }
    let mut out = GrindSection {
        x,
        bodies: Vec::new(),
        unmatched: Vec::new(),
    };
    for kind in kinds {
        let (bd, bm) = (of_kind(&d, kind), of_kind(&m, kind));
        match (bd.is_empty(), bm.is_empty()) {
            (false, false) => out.bodies.push(compare(kind, &bd, &bm, x, settings)?),
            (true, false) => out.unmatched.push((kind, true)),
            (false, true) => out.unmatched.push((kind, false)),
            (true, true) => {}
        }
    }
    Ok(out)
}

/// The bodies of one kind.
fn of_kind(bodies: &[Body], kind: BodyKind) -> Vec<&Body> {
    bodies.iter().filter(|b| b.kind == kind).collect()
}

/// The lateral extent and top of a group of bodies, m.
fn extent(bodies: &[&Body]) -> (f64, f64, f64) {
    bodies.iter().fold(
        (f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
        |(lo, hi, top), b| {
            let bb = b.profile.bbox();
            (lo.min(bb.y_min), hi.max(bb.y_max), top.max(bb.z_max))
        },
    )
}

/// The upper envelope of a group of bodies on the grid, clipped to the floor (the floor where
/// no body is): the polylines of the profiles, interpolated linearly between their points (in
/// one pass over the segments, O(points + grid)). Between points 0.5 mm apart on a radius of
/// 2 mm the chord lies 0.016 mm below the arc; on the 10 mm and larger radii of a running
/// surface, below 0.003 mm.
fn envelope(bodies: &[&Body], y0: f64, dy: f64, n: usize, floor: f64) -> Vec<f64> {
    let mut z = vec![floor; n];
    let last = n as f64 - 1.0;
    for b in bodies {
        for w in b.profile.points().windows(2) {
            let ([ya, za], [yb, zb]) = (w[0], w[1]);
            if ya == yb {
                continue;
            }
            let (lo, hi) = (ya.min(yb), ya.max(yb));
            let i0 = crate::num::ceil_index((lo - y0) / dy, z.len());
            let i1 = ((hi - y0) / dy).floor().min(last);
            if i1 < 0.0 {
                continue;
            }
            let slope = (zb - za) / (yb - ya);
            for (j, s) in z
                .iter_mut()
                .enumerate()
                .take(crate::num::clamp_index(i1, usize::MAX - 1) + 1)
                .skip(i0)
            {
                let v = za + slope * (y0 + j as f64 * dy - ya);
                if v > *s {
                    *s = v;
                }
            }
        }
    }
    z
}

fn compare(
    kind: BodyKind,
    design: &[&Body],
    measured: &[&Body],
    x: f64,
    s: &GrindSettings,
) -> Result<SectionBody, GeometryError> {
    let (dlo, dhi, dtop) = extent(design);
    let (mlo, mhi, mtop) = extent(measured);
    if ![dlo, dhi, dtop, mlo, mhi, mtop]
        .iter()
        .all(|v| v.is_finite())
    {
        return Err(invalid(
            "grinding plan section (x, mm)",
            to_mm(x),
            "a body has no finite points",
        ));
    }
    let floor = dtop.min(mtop) - s.window;
    // The grid starts and ends just inside the outermost ends, so that ends that agree to the
    // precision of a file (a slice export rounds to 1e-6 mm) are both on the grid.
    let (lo, hi) = (dlo.min(mlo) + EDGE, dhi.max(mhi) - EDGE);
    let n = ((hi - lo) / s.dy).ceil() + 1.0;
    let Some(n) = crate::num::count(n, MAX_SAMPLES) else {
        return Err(invalid(
            "--dy-mm",
            to_mm(s.dy),
            &format!(
                "gives {} lateral points over {:.0} mm",
                crate::check::show(n),
                to_mm(hi - lo)
            ),
        ));
    };
    let zd = envelope(design, lo, s.dy, n, floor);
    let zm = envelope(measured, lo, s.dy, n, floor);
    let vertical = zm.iter().zip(&zd).map(|(m, d)| m - d);
    let depth: Vec<f64> = vertical
        .clone()
        .zip(normal_cosines(&zd, &zm, s.dy))
        .map(|(v, c)| v * c)
        .collect();
    let mut out = SectionBody {
        kind,
        y0: lo,
        dy: s.dy,
        removed_area: trapezoid(vertical.clone().map(|d| d.max(0.0)), s.dy),
        missing_area: trapezoid(vertical.map(|d| (-d).max(0.0)), s.dy),
        max_removal: Extreme {
            x,
            ..Extreme::default()
        },
        max_missing: Extreme {
            x,
            ..Extreme::default()
        },
        missing: Vec::new(),
        depth,
        z_measured: zm,
        z_design: zd,
        floor,
    };
    let mut span: Option<MissingSpan> = None;
    for i in 0..n {
        let (d, y) = (out.depth[i], out.y(i));
        if d > out.max_removal.depth {
            out.max_removal = Extreme { depth: d, x, y };
        }
        if -d > out.max_missing.depth {
            out.max_missing = Extreme { depth: -d, x, y };
        }
        if -d > s.tolerance {
            let sp = span.get_or_insert(MissingSpan {
                y_from: y,
                y_to: y,
                depth: 0.0,
            });
            sp.y_to = y;
            sp.depth = sp.depth.max(-d);
        } else if let Some(sp) = span.take() {
            out.missing.push(sp);
        }
    }
    out.missing.extend(span);
    Ok(out)
}

/// The cosine of the steeper of the two surfaces' slopes at each grid point (central
/// differences, one-sided at the ends; the step down to the floor beside a body counts): a
/// vertical distance times it is the distance normal to the surfaces, to first order in the
/// depth, so that a flank offset laterally reads as its lateral offset, not as its vertical
/// magnification.
fn normal_cosines<'a>(zd: &'a [f64], zm: &'a [f64], h: f64) -> impl Iterator<Item = f64> + 'a {
    let n = zd.len();
    (0..n).map(move |i| {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        if a == b {
            return 1.0;
        }
        let slope = |z: &[f64]| ((z[b] - z[a]) / ((b - a) as f64 * h)).abs();
        1.0 / slope(zd).max(slope(zm)).hypot(1.0)
    })
}

/// Trapezoidal integral of equally spaced values, spacing `h`.
fn trapezoid(v: impl Iterator<Item = f64>, h: f64) -> f64 {
    let (mut sum, mut first, mut last, mut n) = (0.0, 0.0, 0.0, 0usize);
    for (i, x) in v.enumerate() {
        if i == 0 {
            first = x;
        }
        sum += x;
        last = x;
        n += 1;
    }
    if n < 2 {
        return 0.0;
    }
    h * (sum - 0.5 * (first + last))
}

fn totals(sections: &[GrindSection]) -> Vec<BodyTotals> {
    let mut out: Vec<BodyTotals> = Vec::new();
    // Per kind: the previous section's (x, removed, missing) for the trapezoid along x.
    let mut prev: Vec<(BodyKind, f64, f64, f64)> = Vec::new();
    for sec in sections {
        for b in &sec.bodies {
            let t = match out.iter_mut().find(|t| t.kind == b.kind) {
                Some(t) => t,
                None => {
                    out.push(BodyTotals {
                        kind: b.kind,
                        removed_volume: 0.0,
                        missing_volume: 0.0,
                        max_removal: b.max_removal,
                        max_missing: b.max_missing,
                        sections: 0,
                        sections_missing: 0,
                    });
                    out.last_mut().expect("just pushed")
                }
            };
            t.sections += 1;
            if !b.missing.is_empty() {
                t.sections_missing += 1;
            }
            if b.max_removal.depth > t.max_removal.depth {
                t.max_removal = b.max_removal;
            }
            if b.max_missing.depth > t.max_missing.depth {
                t.max_missing = b.max_missing;
            }
            match prev.iter_mut().find(|p| p.0 == b.kind) {
                Some(p) => {
                    let h = sec.x - p.1;
                    t.removed_volume += 0.5 * h * (p.2 + b.removed_area);
                    t.missing_volume += 0.5 * h * (p.3 + b.missing_area);
                    *p = (b.kind, sec.x, b.removed_area, b.missing_area);
                }
                None => prev.push((b.kind, sec.x, b.removed_area, b.missing_area)),
            }
        }
        // A body absent at a section ends its run: the volume is not bridged over the gap.
        prev.retain(|p| sec.bodies.iter().any(|b| b.kind == p.0));
    }
    out
}

#[cfg(test)]
mod tests;
