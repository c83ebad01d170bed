//! The rail bodies under the crossing-side wheel, tabulated along the track once per design.
//!
//! `CrossingGeometry::bodies_at` costs 2-30 microseconds, far too much for every time step, so
//! the bodies are sampled at stations every `table_step` (default 10 mm) over the geometry's
//! varying range, on one lateral grid `y = k dy` shared by all stations (`dy` = the contact
//! grid, 0.2 mm), cropped to the lateral reach of the wheel. Between stations every grid height
//! is interpolated along `x` by the Catmull-Rom cubic through four stations (linear where only
//! two carry the body): for a body whose features move laterally by `s` per station (the wing
//! rail at 1/alpha: 0.67 mm per 10 mm for 1:15), the interpolation error of the heights is of
//! order `s^4 z'''' / 384`, below 0.01 micrometre on rail-head radii of 13 mm and more.
//!
//! Bodies are followed along `x` in two *channels*: the running rail that becomes the wing
//! rail (closure rail, wing rail) and the rail that becomes the nose (nose rail, plain rail
//! beyond the nose). Where a channel appears or disappears between two stations the nearest
//! station decides. Outside the tabulated range the geometry's end bodies are used unchanged.

use crate::contact::search::SurfaceTable;
use crate::geometry::{BodyKind, CrossingGeometry};
use crate::profile::Profile;
use std::sync::atomic::{AtomicU64, Ordering};

/// Lateral crop of the tables in the rail frame, m: the wheel reaches at most 70 mm to the
/// gauge side and 65 mm to the field side of its tape circle; beyond +-25 mm of lateral shift
/// (32.5 mm nominal) the wheel has derailed.
pub const CROP: (f64, f64) = (-0.065, 0.125);

/// The channel of a body kind (see the module docs).
fn channel(kind: BodyKind) -> usize {
    match kind {
        BodyKind::NoseRail | BodyKind::PlainRail => 0,
        BodyKind::ClosureRail | BodyKind::WingRail => 1,
    }
}

/// One body at one station on the shared grid.
#[derive(Debug, Clone, PartialEq)]
struct Section {
    kind: BodyKind,
    /// Grid index of the first sample (y = k0 dy).
    k0: i64,
    z: Vec<f64>,
}

/// The rail bodies of a view: surface tables (shared grid) and their kinds, with a version
/// that changes whenever the tables change.
#[derive(Debug, Clone, Default)]
pub struct RailView {
    /// Surface tables, in the rail frame (m).
    pub tables: Vec<SurfaceTable>,
    /// What each table is.
    pub kinds: Vec<BodyKind>,
    /// Changes whenever the tables change (0 = never filled).
    pub version: u64,
}

/// The tabulated crossing (module docs).
#[derive(Debug)]
pub struct RailTables {
    dy: f64,
    x0: f64,
    dx: f64,
    stations: usize,
    /// `channels[c][station]`.
    channels: [Vec<Option<Section>>; 2],
    before: Vec<(BodyKind, SurfaceTable)>,
    after: Vec<(BodyKind, SurfaceTable)>,
    counter: AtomicU64,
}

const VERSION_BEFORE: u64 = 1;
/// Version of the stock-rail view (never produced by [`RailTables::fill`]).
pub const VERSION_STOCK: u64 = 3;
const VERSION_AFTER: u64 = 100;

impl RailView {
    /// A view of one body `p` of kind `kind` on the grid `dy` (m), with version `version`
    /// (choose one that [`RailTables::fill`] never gives: 0 or 3..=99).
    pub fn single(kind: BodyKind, p: &Profile, dy: f64, version: u64) -> Option<RailView> {
        let s = section(kind, p, dy)?;
        Some(RailView {
            tables: vec![table_of(&s, dy)],
            kinds: vec![kind],
            version,
        })
    }
}

/// Samples `p` on the grid `k dy` over its lateral extent within [`CROP`].
fn section(kind: BodyKind, p: &Profile, dy: f64) -> Option<Section> {
    let b = p.bbox();
    let k0 = crate::num::clamp_i64((b.y_min.max(CROP.0) / dy).ceil());
    let k1 = crate::num::clamp_i64((b.y_max.min(CROP.1) / dy).floor());
    if k1 < k0 + 2 {
        return None;
    }
    let n = crate::num::unsigned(k1 - k0 + 1);
    Some(Section {
        kind,
        k0,
        z: p.envelope_on_grid(k0 as f64 * dy, dy, n),
    })
}

/// Two sections of one channel at the same station: their upper envelope.
fn merge(a: Section, b: Section) -> Section {
    let k0 = a.k0.min(b.k0);
    let k1 = (a.k0 + a.z.len() as i64).max(b.k0 + b.z.len() as i64);
    let get = |s: &Section, k: i64| {
        let i = k - s.k0;
        if let Some(&z) = usize::try_from(i).ok().and_then(|i| s.z.get(i)) {
            z
        } else {
            f64::NAN
        }
    };
    let z = (k0..k1)
        .map(|k| {
            let (u, v) = (get(&a, k), get(&b, k));
            if u.is_nan() {
                v
            } else if v.is_nan() {
                u
            } else {
                u.max(v)
            }
        })
        .collect();
    Section {
        kind: a.kind,
        k0,
        z,
    }
}

fn table_of(s: &Section, dy: f64) -> SurfaceTable {
    SurfaceTable {
        y0: s.k0 as f64 * dy,
        dy,
        z: s.z.clone(),
    }
}

impl RailTables {
    /// Tabulates `geo` every `dx` (m) on the lateral grid `dy` (m).
    pub fn new(geo: &dyn CrossingGeometry, dx: f64, dy: f64) -> RailTables {
        let (a, b) = geo.x_range();
        let x0 = a - dx;
        let stations = crate::num::ceil_index((b - a) / dx, crate::num::MAX_GRID) + 3;
        let mut channels: [Vec<Option<Section>>; 2] = [Vec::new(), Vec::new()];
        for j in 0..stations {
            let x = x0 + j as f64 * dx;
            let mut at: [Option<Section>; 2] = [None, None];
            for body in geo.bodies_at(x) {
                let Some(s) = section(body.kind, &body.profile, dy) else {
                    continue;
                };
                let c = channel(body.kind);
                at[c] = Some(match at[c].take() {
                    Some(prev) => merge(prev, s),
                    None => s,
                });
            }
            let [s0, s1] = at;
            channels[0].push(s0);
            channels[1].push(s1);
        }
        let ends = |x: f64| -> Vec<(BodyKind, SurfaceTable)> {
            geo.bodies_at(x)
                .iter()
                .filter_map(|b| section(b.kind, &b.profile, dy).map(|s| (b.kind, table_of(&s, dy))))
                .collect()
        };
        RailTables {
            dy,
            x0,
            dx,
            stations,
            channels,
            before: ends(x0 - dx),
            after: ends(x0 + (stations + 1) as f64 * dx),
            counter: AtomicU64::new(VERSION_AFTER),
        }
    }

    /// The closure rail before the crossing, if the geometry has one: the through-route rail
    /// that the opposite (stock) rail mirrors, so that plain track is exactly symmetric.
    pub fn closure_rail(&self) -> Option<SurfaceTable> {
        self.before
            .iter()
            .find(|(k, _)| *k == BodyKind::ClosureRail)
            .map(|(_, t)| t.clone())
    }

    /// Longitudinal range of the stations, m.
    pub fn range(&self) -> (f64, f64) {
        (self.x0, self.x0 + (self.stations - 1) as f64 * self.dx)
    }

    /// Fills `view` with the bodies at `x` (m from TP).
    pub fn fill(&self, x: f64, view: &mut RailView) {
        let (lo, hi) = self.range();
        if x < lo || x > hi {
            let (set, version) = if x < lo {
                (&self.before, VERSION_BEFORE)
            } else {
                (&self.after, VERSION_AFTER)
            };
            if view.version != version {
                view.tables.clear();
                view.kinds.clear();
                for (k, t) in set {
                    view.tables.push(t.clone());
                    view.kinds.push(*k);
                }
                view.version = version;
            }
            return;
        }
        let u = (x - self.x0) / self.dx;
        let i = crate::num::floor_index(u, self.stations - 2);
        let t = u - i as f64;
        let mut used = 0;
        for c in 0..2 {
            let ch = &self.channels[c];
            let (p1, p2) = (ch[i].as_ref(), ch[i + 1].as_ref());
            let near = if t < 0.5 { p1 } else { p2 };
            let Some(kind) = near.map(|s| s.kind) else {
                continue;
            };
            if used == view.tables.len() {
                view.tables.push(SurfaceTable {
                    y0: 0.0,
                    dy: self.dy,
                    z: Vec::new(),
                });
                view.kinds.push(kind);
            }
            let out = &mut view.tables[used];
            view.kinds[used] = kind;
            used += 1;
            match (p1, p2) {
                (Some(a), Some(b)) => {
                    let p0 = if i > 0 { ch[i - 1].as_ref() } else { None };
                    let p3 = ch.get(i + 2).and_then(|s| s.as_ref());
                    match (p0, p3) {
                        (Some(s0), Some(s3)) => {
                            blend(&[s0, a, b, s3], &catmull_rom(t), self.dy, out)
                        }
                        _ => blend(&[a, b], &[1.0 - t, t], self.dy, out),
                    }
                }
                _ => {
                    let s = near.expect("checked above");
                    blend(&[s], &[1.0], self.dy, out);
                }
            }
        }
        view.tables.truncate(used);
        view.kinds.truncate(used);
        view.version = self.counter.fetch_add(1, Ordering::Relaxed) + 1;
    }
}

/// Catmull-Rom weights at `t` in [0, 1] for the stations `i-1, i, i+1, i+2`.
fn catmull_rom(t: f64) -> [f64; 4] {
    let (t2, t3) = (t * t, t * t * t);
    [
        0.5 * (-t + 2.0 * t2 - t3),
        0.5 * (2.0 - 5.0 * t2 + 3.0 * t3),
        0.5 * (t + 4.0 * t2 - 3.0 * t3),
        0.5 * (-t2 + t3),
    ]
}

/// `out = sum w_j s_j` on the grid `dy` over the union of the grid ranges (NaN where any
/// section is missing).
fn blend(s: &[&Section], w: &[f64], dy: f64, out: &mut SurfaceTable) {
    let k0 = s.iter().map(|q| q.k0).min().unwrap_or(0);
    let k1 = s.iter().map(|q| q.k0 + q.z.len() as i64).max().unwrap_or(0);
    let n = crate::num::unsigned(k1 - k0);
    out.z.clear();
    // NaN outside the common range of the sections; inside it the weighted sum in section
    // order.
    out.z.resize(n, f64::NAN);
    let lo = s.iter().map(|q| q.k0).max().unwrap_or(0);
    let hi = s.iter().map(|q| q.k0 + q.z.len() as i64).min().unwrap_or(0);
    if hi > lo {
        // k0 <= lo < hi <= k1: in range.
        let common = &mut out.z[crate::num::unsigned(lo - k0)..crate::num::unsigned(hi - k0)];
        common.fill(0.0);
        for (q, &wj) in s.iter().zip(w) {
            let from = crate::num::unsigned(lo - q.k0);
            for (o, &v) in common.iter_mut().zip(&q.z[from..]) {
                *o += wj * v;
            }
        }
    }
    out.y0 = k0 as f64 * dy;
    out.dy = dy;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{reference_design, Crossing};

    #[test]
    fn interpolated_tables_match_the_geometry_between_stations() {
        // Between the 10 mm stations the Catmull-Rom heights are compared with the bodies
        // sampled directly at that x, on the running surface (top 10 mm of a body, slope below
        // 0.5: contact angles below 27 degrees). Measured: below 1 um on the closure, wing and
        // plain rail and on the nose beyond section III; 5-15 um on the nose between 120 and
        // 330 mm, where its section changes fastest (1-3 um with 5 mm stations); tolerances 2
        // and 20 um. The damage indices change by 0.06 % from 10 to 5 mm (docs/simulation.md).
        // The nose before section II (at least 10 mm below the rail top, out of reach: the tip
        // cut flat and, from 120 mm, the first intervals of the thesis' generated profiles,
        // where the section changes its shape fastest: 41 um at 123.4 mm, 31 um at 138.4 mm)
        // and steep flanks of bodies moving sideways (up to 0.2 mm at slopes above 2) are not
        // checked.
        let c = Crossing::new(&reference_design("ref_1in15_bspline").unwrap()).unwrap();
        let dy = crate::contact::search::DEFAULT_GRID;
        let t = RailTables::new(&c, 0.01, dy);
        let mut view = RailView::default();
        for x in [
            -0.7, -0.4153, -0.0021, 0.1234, 0.1634, 0.2233, 0.3337, 0.6071, 0.9045, 1.2,
        ] {
            t.fill(x, &mut view);
            for b in c.bodies_at(x) {
                let k = view.kinds.iter().position(|&k| k == b.kind);
                let tab = &view.tables[k.unwrap_or_else(|| panic!("x = {x}: {:?}", b.kind))];
                let top = b.profile.bbox().z_max;
                let mut worst: f64 = 0.0;
                for (i, &z) in tab.z.iter().enumerate() {
                    let y = tab.y0 + i as f64 * dy;
                    let Some(sp) = b.profile.surface_at(y) else {
                        continue;
                    };
                    if z.is_finite() && sp.z > top - 0.010 && sp.slope.abs() < 0.5 {
                        worst = worst.max((z - sp.z).abs());
                    }
                }
                let tol = if b.kind == BodyKind::NoseRail && x < 0.34 {
                    20e-6
                } else {
                    2e-6
                };
                if b.kind != BodyKind::NoseRail || x >= 0.15 {
                    assert!(worst < tol, "x = {x} {:?}: {worst}", b.kind);
                }
            }
        }
    }
}
