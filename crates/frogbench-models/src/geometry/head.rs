//! The upright rail head as the nose section needs it: its crown above the gauge line (to
//! blend the nose into the head towards section IV) and its flank below the gauge point
//! (continued under every nose section), sampled from the EN 13674 arc chains of
//! `profile::rail`.

use crate::profile::rail::{Element, RailHead};

/// The upright rail head as the nose needs it: its crown above the gauge line (for blending),
/// and its flank below the gauge point (continued under every nose section).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct HeadShape {
    /// Crown from the centre line to the gauge point, `(r, z)` above the gauge line, m; dense,
    /// `r` strictly increasing.
    crown: Vec<[f64; 2]>,
    /// Half width of the head at the gauge line, m.
    pub half_width: f64,
    /// Height of the crown above the gauge line, m (14 mm).
    pub height: f64,
    /// Flank below the gauge point as offsets `(dr, dz)` from it, m: `dr` outward, `dz <= 0`.
    pub flank: Vec<[f64; 2]>,
    /// Indices in `flank` where one element of the head contour ends and the next begins.
    pub flank_breaks: Vec<usize>,
}

impl HeadShape {
    /// Samples the head's element chain (crown arcs at 0.05 mm, flank coarsely).
    pub(crate) fn new(head: &RailHead, depth: f64) -> HeadShape {
        let fine = 0.05e-3;
        // (r, z) with r = -x: the chain describes the left half, x negative outwards.
        let mut crown = vec![[0.0, depth]];
        let mut flank = Vec::new();
        let mut flank_breaks = Vec::new();
        let mut gauge: Option<[f64; 2]> = None;
        for e in &head.elements {
            let ds = if gauge.is_none() { fine } else { 0.5e-3 };
            let pts = sample_element(e, ds);
            if gauge.is_some() {
                flank_breaks.push(flank.len() - 1);
            }
            for p in pts {
                let (r, z) = (-p[0], p[1] + depth);
                match gauge {
                    None if z >= 0.0 => {
                        if r > crown[crown.len() - 1][0] {
                            crown.push([r, z]);
                        }
                    }
                    None => {
                        let q = crown[crown.len() - 1];
                        let g = [q[0] + (r - q[0]) * q[1] / (q[1] - z), 0.0];
                        if g[0] > q[0] {
                            crown.push(g);
                        } else {
                            let n = crown.len();
                            crown[n - 1][1] = 0.0;
                        }
                        flank.push([0.0, 0.0]);
                        flank.push([r - g[0], z]);
                        gauge = Some(g);
                    }
                    Some(g) => flank.push([r - g[0], z]),
                }
            }
        }
        let half_width = crown[crown.len() - 1][0];
        if flank.is_empty() {
            flank.push([0.0, 0.0]);
        }
        // Keep the flank while it leans outwards: the fillet under the head curls back
        // inwards, which would make the two flanks of a thin nose cross each other.
        if let Some(k) = flank.windows(2).position(|w| w[1][0] < w[0][0]) {
            flank.truncate(k + 1);
            flank_breaks.retain(|&b| b < k);
        }
        HeadShape {
            crown,
            half_width,
            height: depth,
            flank,
            flank_breaks,
        }
    }

    /// Crown height above the gauge line at relative position `u = r / half_width`, scaled to
    /// unit height (1 at the centre, 0 at the gauge point).
    pub(crate) fn crown_v(&self, u: f64) -> f64 {
        self.crown_z(u * self.half_width) / self.height
    }

    /// Crown height above the gauge line at `r` (m from the centre line), m.
    pub(crate) fn crown_z(&self, r: f64) -> f64 {
        let c = &self.crown;
        let n = c.len();
        if r <= 0.0 {
            return c[0][1];
        }
        if r >= c[n - 1][0] {
            return 0.0;
        }
        let k = c.partition_point(|p| p[0] <= r).clamp(1, n - 1);
        let (a, b) = (c[k - 1], c[k]);
        a[1] + (b[1] - a[1]) * (r - a[0]) / (b[0] - a[0])
    }

    /// Lateral offset of the head's gauge-side edge at height `z` above the gauge line
    /// (m), relative to the gauge point, positive towards the head centre: on the crown for
    /// `z > 0`, on the flank (negative, the flank leans outwards) for `z < 0`.
    pub(crate) fn edge_offset(&self, z: f64) -> f64 {
        if z >= 0.0 {
            let c = &self.crown;
            if z >= c[0][1] {
                return self.half_width;
            }
            let k = c.partition_point(|p| p[1] > z).clamp(1, c.len() - 1);
            let (a, b) = (c[k - 1], c[k]);
            let r = a[0] + (b[0] - a[0]) * (z - a[1]) / (b[1] - a[1]);
            self.half_width - r
        } else {
            -self.flank_dr(z)
        }
    }

    /// Outward offset `dr` of the flank at `dz` (<= 0) below the gauge point, m (the last
    /// flank point's offset below the flank).
    pub(crate) fn flank_dr(&self, dz: f64) -> f64 {
        let f = &self.flank;
        for w in f.windows(2) {
            if dz >= w[1][1] {
                let t = if w[0][1] > w[1][1] {
                    (w[0][1] - dz) / (w[0][1] - w[1][1])
                } else {
                    0.0
                };
                return w[0][0] + t * (w[1][0] - w[0][0]);
            }
        }
        f[f.len() - 1][0]
    }
}

/// Points of a head element from its start to its end (end included, start excluded), at
/// most `ds` apart (m); a line gives only its end.
fn sample_element(e: &Element, ds: f64) -> Vec<[f64; 2]> {
    match *e {
        Element::Line { to, .. } => vec![to],
        Element::Arc { .. } => e.sample(ds),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::rail::head;

    #[test]
    fn head_shape_of_54e1() {
        let hs = HeadShape::new(head("54E1").unwrap(), 0.014);
        // Half width at the gauge line: the R13 arc at z = -14 mm, 22.0163 + sqrt(13^2 -
        // 0.7492^2) = 34.99469 mm (rail_arcs.txt prints 34.9941).
        assert!(
            (hs.half_width - 34.99469e-3).abs() < 1e-8,
            "{}",
            hs.half_width
        );
        assert!((hs.crown_v(0.0) - 1.0).abs() < 1e-12);
        assert!(hs.crown_v(1.0).abs() < 1e-12);
        // The flank leans outwards at 1:20 below the gauge point.
        let dr = hs.flank_dr(-0.010);
        assert!((dr - 0.0005).abs() < 0.0001, "{dr}");
        assert!(hs.edge_offset(0.0).abs() < 1e-9);
        assert!((hs.edge_offset(-0.010) + dr).abs() < 1e-12);
        assert!(hs.edge_offset(0.002) > 0.0);
        assert!(!hs.flank_breaks.is_empty());
    }
}
