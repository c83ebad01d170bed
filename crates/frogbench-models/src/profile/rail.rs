//! Rail heads 54E1, 60E1, 60E2, 54E2 and 56E1 (EN 13674-1) as tangent arc chains, built from the
//! compiled-in data file `profiles/rails/rail_arcs.txt`, and their placement in track
//! coordinates with a rail inclination.

use super::{Profile, ProfileError, ProfileKind};
use crate::units::from_mm;
use std::sync::OnceLock;
use thiserror::Error;

/// The arc-chain data (EN 13674-1 head contours; source in `profiles/rails/NOTICE.md`).
const RAIL_ARCS: &str = include_str!("../../../../profiles/rails/rail_arcs.txt");

/// Height below the rail top at which the gauge point and the head width are taken, m.
pub const GAUGE_POINT_DEPTH: f64 = 0.014;

/// Default sampling step along the head contour, m.
pub const DEFAULT_STEP: f64 = 0.25e-3;

/// An element of the left half of a head contour (upright rail, m, x lateral with 0 on the
/// centre line and negative outwards, z up with 0 at the crown).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Element {
    /// Circular arc of radius `r` about `centre`, from `from` to `to`.
    Arc {
        /// Radius, m.
        r: f64,
        /// Centre (x, z), m.
        centre: [f64; 2],
        /// Start point (x, z), m.
        from: [f64; 2],
        /// End point (x, z), m.
        to: [f64; 2],
    },
    /// Straight line from `from` to `to` (x, z), m.
    Line {
        /// Start point, m.
        from: [f64; 2],
        /// End point, m.
        to: [f64; 2],
    },
}

/// A rail head: its name and the left half of its contour as an element chain.
#[derive(Debug, Clone, PartialEq)]
pub struct RailHead {
    /// EN name, e.g. "54E1".
    pub name: String,
    /// Elements from the crown outwards, down the gauge face to the end of the fillet under the
    /// head (the underside line towards the web is left out: it never carries a wheel).
    pub elements: Vec<Element>,
}

/// Errors of the rail library.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RailError {
    /// The rail name is not in the library.
    #[error("unknown rail '{0}': expected one of 54E1, 60E1, 60E2, 54E2, 56E1")]
    Unknown(String),
    /// A line of the data file could not be parsed.
    #[error("rail_arcs.txt line {line}: {why}")]
    Data {
        /// 1-based line number.
        line: usize,
        /// What was wrong.
        why: String,
    },
    /// The sampled contour was not a valid profile.
    #[error("rail {name}: {source}")]
    Profile {
        /// Rail name.
        name: String,
        /// The profile error.
        source: ProfileError,
    },
}

/// All rail heads of the library, parsed once from the compiled-in data.
pub fn library() -> Result<&'static [RailHead], RailError> {
    static LIB: OnceLock<Result<Vec<RailHead>, RailError>> = OnceLock::new();
    LIB.get_or_init(|| parse_arcs(RAIL_ARCS))
        .as_ref()
        .map(|v| v.as_slice())
        .map_err(Clone::clone)
}

/// The rail head named `name` (case-insensitive: "54E1", "60E1", "60E2", "54E2", "56E1").
pub fn head(name: &str) -> Result<&'static RailHead, RailError> {
    library()?
        .iter()
        .find(|h| h.name.eq_ignore_ascii_case(name.trim()))
        .ok_or_else(|| RailError::Unknown(name.to_string()))
}

fn numbers(s: &str) -> Vec<f64> {
    s.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+'))
        .filter_map(|t| t.parse::<f64>().ok())
        .collect()
}

fn parse_arcs(text: &str) -> Result<Vec<RailHead>, RailError> {
    let mut heads: Vec<RailHead> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        let err = |why: &str| RailError::Data {
            line: i + 1,
            why: why.to_string(),
        };
        if let Some(rest) = line.strip_prefix("====") {
            let name = rest
                .split_whitespace()
                .next()
                .ok_or_else(|| err("no rail name"))?;
            heads.push(RailHead {
                name: name.to_string(),
                elements: Vec::new(),
            });
        } else if line.starts_with("ARC") || line.starts_with("LINE") {
            let h = heads
                .last_mut()
                .ok_or_else(|| err("element before a rail name"))?;
            let v: Vec<f64> = numbers(line).into_iter().map(from_mm).collect();
            let e = if line.starts_with("ARC") {
                if v.len() != 7 {
                    return Err(err("ARC needs R, centre, from and to"));
                }
                Element::Arc {
                    r: v[0],
                    centre: [v[1], v[2]],
                    from: [v[3], v[4]],
                    to: [v[5], v[6]],
                }
            } else {
                if v.len() != 4 {
                    return Err(err("LINE needs from and to"));
                }
                Element::Line {
                    from: [v[0], v[1]],
                    to: [v[2], v[3]],
                }
            };
            h.elements.push(e);
        }
    }
    // Drop the head-underside line (the last element of each chain).
    for h in &mut heads {
        if matches!(h.elements.last(), Some(Element::Line { .. })) && h.elements.len() > 4 {
            h.elements.pop();
        }
    }
    Ok(heads)
}

impl Element {
    /// Points along the element from its start to its end (end included exactly, start
    /// excluded), spaced at most `ds` apart, m.
    pub fn sample(&self, ds: f64) -> Vec<[f64; 2]> {
        match *self {
            Element::Line { from, to } => {
                let len = (to[0] - from[0]).hypot(to[1] - from[1]);
                let n = crate::num::ceil_index(len / ds, super::MAX_RESAMPLE).max(1);
                (1..=n)
                    .map(|j| {
                        let t = j as f64 / n as f64;
                        [
                            from[0] + t * (to[0] - from[0]),
                            from[1] + t * (to[1] - from[1]),
                        ]
                    })
                    .collect()
            }
            Element::Arc {
                r,
                centre,
                from,
                to,
            } => {
                let a0 = (from[1] - centre[1]).atan2(from[0] - centre[0]);
                let mut a1 = (to[1] - centre[1]).atan2(to[0] - centre[0]);
                // The shorter way round: all head arcs span less than a half turn.
                let pi = std::f64::consts::PI;
                while a1 - a0 > pi {
                    a1 -= 2.0 * pi;
                }
                while a1 - a0 < -pi {
                    a1 += 2.0 * pi;
                }
                let n =
                    crate::num::ceil_index((a1 - a0).abs() * r / ds, super::MAX_RESAMPLE).max(1);
                (1..=n)
                    .map(|j| {
                        if j == n {
                            return to;
                        }
                        let a = a0 + (a1 - a0) * j as f64 / n as f64;
                        [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
                    })
                    .collect()
            }
        }
    }
}

impl RailHead {
    /// The whole head contour of the upright rail (x lateral, 0 on the centre line; z up, 0 at
    /// the crown), m, from the left fillet end over the crown to the right fillet end, with
    /// the element joints as break points.
    pub fn upright_contour(&self, ds: f64) -> (Vec<[f64; 2]>, Vec<usize>) {
        let mut half = vec![[0.0, 0.0]];
        let mut joints = Vec::new();
        for e in &self.elements {
            half.extend(e.sample(ds));
            joints.push(half.len() - 1);
        }
        joints.pop(); // the last element's end is the contour end, not a joint
        let n = half.len();
        let mut pts: Vec<[f64; 2]> = half.iter().rev().copied().collect();
        let mut breaks: Vec<usize> = joints.iter().map(|&j| n - 1 - j).collect();
        pts.extend(half.iter().skip(1).map(|p| [-p[0], p[1]]));
        breaks.extend(joints.iter().map(|&j| n - 1 + j));
        breaks.sort_unstable();
        (pts, breaks)
    }

    /// The upright head as a profile (x as y), m.
    pub fn upright_profile(&self, ds: f64) -> Result<Profile, RailError> {
        let (pts, breaks) = self.upright_contour(ds);
        Profile::new(self.name.clone(), ProfileKind::Rail, pts, &breaks).map_err(|source| {
            RailError::Profile {
                name: self.name.clone(),
                source,
            }
        })
    }

    /// The head in the track coordinates of the crossing-side rail: tilted towards the track
    /// centre (the gauge side, negative y) by `inclination` (rad; `atan(1/40)` for 1:40), then
    /// placed with its highest point at `z = 0` and the gauge point (14 mm below that) at
    /// `y = 0`.
    pub fn track_profile(&self, inclination: f64, ds: f64) -> Result<Profile, RailError> {
        let up = self.upright_profile(ds)?.rotated(inclination, 0.0, 0.0);
        let top = up.bbox().z_max;
        let gauge = up
            .crossings_at_height(top - GAUGE_POINT_DEPTH)
            .first()
            .copied()
            .unwrap_or(0.0);
        Ok(up.translated(-gauge, -top))
    }
}

/// Rail inclination 1:n as an angle, rad (n = 0 means upright).
pub fn inclination_one_in(n: f64) -> f64 {
    if n == 0.0 {
        0.0
    } else {
        (1.0 / n).atan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unit tangent of an element at its start (`at_end = false`) or end, in the direction of
    /// the chain (from the crown outwards).
    fn tangent(e: &Element, at_end: bool) -> [f64; 2] {
        match *e {
            Element::Line { from, to } => {
                let l = (to[0] - from[0]).hypot(to[1] - from[1]);
                [(to[0] - from[0]) / l, (to[1] - from[1]) / l]
            }
            Element::Arc {
                r,
                centre,
                from,
                to,
            } => {
                let p = if at_end { to } else { from };
                // Every head arc runs counter-clockwise (the chain turns left going outwards and
                // down): the tangent is the radius turned by +90 degrees.
                [-(p[1] - centre[1]) / r, (p[0] - centre[0]) / r]
            }
        }
    }

    #[test]
    fn library_has_five_heads_with_tangent_chains() {
        let lib = library().unwrap();
        let names: Vec<&str> = lib.iter().map(|h| h.name.as_str()).collect();
        assert_eq!(names, ["54E1", "60E1", "60E2", "54E2", "56E1"]);
        for h in lib {
            let mut end = [0.0, 0.0];
            // At the crown the contour is horizontal (symmetric head).
            let mut dir = [-1.0, 0.0];
            for e in &h.elements {
                let (from, to) = match *e {
                    Element::Arc { from, to, .. } | Element::Line { from, to } => (from, to),
                };
                // Each element starts where the previous one ends (data printed to 1e-4 mm).
                assert!(
                    (from[0] - end[0]).hypot(from[1] - end[1]) < 2e-7,
                    "{}",
                    h.name
                );
                // ... in the previous one's direction: the points printed to 1e-4 mm give the
                // tangent of the R2-R3 fillets to within about 5e-5 rad.
                if let Element::Arc { r, centre, .. } = *e {
                    let rr = (from[0] - centre[0]).hypot(from[1] - centre[1]);
                    assert!((rr - r).abs() < 2e-7, "{}: start off its arc", h.name);
                }
                let t = tangent(e, false);
                let kink = (dir[0] * t[1] - dir[1] * t[0]).atan2(dir[0] * t[0] + dir[1] * t[1]);
                assert!(kink.abs() < 1e-4, "{}: kink {kink} rad", h.name);
                end = to;
                dir = tangent(e, true);
            }
        }
    }

    #[test]
    fn head_widths_match_en_13674() {
        // EN 13674-1 head widths: 54E1 70 mm, 60E1 72 mm, 56E1 69.85 mm (2.75 in, BS 113A),
        // dimensioned where the gauge-corner arc meets the 1:20 flank (14.100, 14.300 and
        // 14.530 mm below the crown in profiles/rails/rail_arcs.txt): the chains reproduce
        // them within 1e-3 mm. At the gauge point, 14 mm below the crown, the head is narrower
        // (still on the arc): 69.988, 71.962 and 69.775 mm (the data's printed half widths),
        // within 0.1 mm of nominal.
        for (name, nominal, flank_top, recon) in [
            ("54E1", 70.0, 14.1001, 69.988),
            ("60E1", 72.0, 14.3000, 71.962),
            ("56E1", 69.85, 14.5301, 69.775),
        ] {
            let p = head(name).unwrap().upright_profile(DEFAULT_STEP).unwrap();
            let w = p.width_at_height(-GAUGE_POINT_DEPTH).unwrap() * 1e3;
            assert!((w - nominal).abs() < 0.1, "{name}: {w}");
            assert!((w - recon).abs() < 1e-3, "{name}: {w}");
            let w = p.width_at_height(-flank_top * 1e-3).unwrap() * 1e3;
            assert!((w - nominal).abs() < 1e-3, "{name}: {w} at the flank's top");
        }
    }

    #[test]
    fn track_profile_puts_gauge_point_at_origin() {
        let p = head("54E1")
            .unwrap()
            .track_profile(inclination_one_in(40.0), DEFAULT_STEP)
            .unwrap();
        let c = p.crossings_at_height(-GAUGE_POINT_DEPTH);
        assert!(c[0].abs() < 1e-9);
        assert!(p.bbox().z_max.abs() < 1e-12);
        // Tilted towards the gauge side, the highest point of the R300 crown moves by about
        // 300 mm * sin(1/40) = 7.5 mm from the head centre (y ~ 35 mm) to the field side.
        let top = p
            .points()
            .iter()
            .max_by(|a, b| a[1].total_cmp(&b[1]))
            .unwrap();
        assert!(top[0] > 0.040 && top[0] < 0.045, "top at {}", top[0]);
    }

    #[test]
    fn unknown_rail_is_an_error() {
        assert_eq!(head("49E1").unwrap_err(), RailError::Unknown("49E1".into()));
    }
}
