//! Resolution of a [`CrossingDesign`] into the models' SI design with every default filled in,
//! and the side limits of its values: the one place the design's millimetres become SI.

use super::{head_width_mm, CrossingDesign, DesignError, NoseSection};
use crate::geometry::{ResolvedDesign, ResolvedSection, SECTION_NAMES};
use crate::profile::rail::inclination_one_in;
use frogbench_models::units::from_mm;

/// Default spacing of the generated profiles of the thesis' construction, mm: Paper D
/// Table D-1 ("-225 ~ 1050: 15 mm, parameterised nose rail (changing profile) + wing rail").
pub const DEFAULT_PROFILE_SPACING_MM: f64 = 15.0;

/// `Ok(value)` when it lies within the bounds the range table gives design key `key`
/// (`nose.h_mm`, `control_x_mm.ii`), else the error naming the key, the value and the bounds.
pub(crate) fn in_bounds(key: &str, value: f64) -> Result<f64, DesignError> {
    in_row(key, key, value)
}

/// As [`in_bounds`] with the bounds of table row `crossing.<row>` (a bound wider than the
/// key's own side limit), the error naming `key`.
fn in_row(row: &str, key: &str, value: f64) -> Result<f64, DesignError> {
    let (lower, upper) = crate::ranges::crossing_bounds(row);
    if lower <= value && value <= upper {
        Ok(value)
    } else {
        Err(DesignError::OutOfBounds {
            variable: key.to_string(),
            value,
            lower,
            upper,
        })
    }
}

impl CrossingDesign {
    /// Checks every parameter against its bounds and fills in the defaults, in SI units.
    pub fn resolve(&self) -> Result<ResolvedDesign, DesignError> {
        for (name, v, _, _) in self.nose.design_vector() {
            in_bounds(name, v)?;
        }
        self.resolve_unbounded()
    }

    /// As [`CrossingDesign::resolve`] but without the side limits of the nose design vector
    /// (used to evaluate constraints of infeasible designs); the structural checks remain.
    pub fn resolve_unbounded(&self) -> Result<ResolvedDesign, DesignError> {
        let alpha = in_bounds("alpha", self.alpha)?;
        let n = self.inclination_one_in;
        if n != 0.0 {
            in_bounds("inclination_one_in", n)?;
        }
        let f = in_bounds("flangeway_mm", self.flangeway_mm)?;
        let knuckle = match self.knuckle_mm {
            Some(k) => in_bounds("knuckle_mm", k)?,
            None => -alpha * f,
        };
        let c = &self.control_x_mm;
        let xs_mm = [
            0.0,
            c.ii.unwrap_or(10.0 * alpha),
            c.iii.unwrap_or(20.0 * alpha),
            c.v.unwrap_or(40.0 * alpha),
            c.iv.unwrap_or(head_width_mm(self.rail) * alpha),
        ];
        let keys = ["", "control_x_mm.ii", "control_x_mm.iii", "control_x_mm.v"];
        for k in 1..5 {
            let key = if k == 4 { "control_x_mm.iv" } else { keys[k] };
            in_bounds(key, xs_mm[k])?;
            if xs_mm[k] <= xs_mm[k - 1] {
                return Err(DesignError::Invalid {
                    variable: key.to_string(),
                    value: xs_mm[k],
                    why: format!(
                        "control sections must be in the order I < II < III < V < IV; section {} \
                         is at {} mm",
                        SECTION_NAMES[k - 1],
                        xs_mm[k - 1]
                    ),
                });
            }
        }
        let h = &self.nose_height_mm;
        let table = [h.i, h.ii, h.iii, h.v, h.iv];
        let hkeys = ["i", "ii", "iii", "v", "iv"];
        let mut heights: [Option<f64>; 5] = [None; 5];
        for (k, t) in table.iter().enumerate() {
            if let Some(v) = *t {
                let key = format!("nose_height_mm.{}", hkeys[k]);
                heights[k] = Some(in_bounds(&key, v)?);
            }
        }
        for (k, v, by) in self.nose.heights_set() {
            if let Some(t) = heights[k] {
                if (t - v).abs() > 1e-9 {
                    return Err(DesignError::HeightConflict {
                        section: SECTION_NAMES[k],
                        key: hkeys[k],
                        table: t,
                        by,
                        design: v,
                    });
                }
            }
            heights[k] = Some(v);
        }
        let mut hm = [
            heights[0].unwrap_or(-14.0),
            heights[1].unwrap_or(4.0),
            heights[2].unwrap_or(9.0),
            0.0,
            heights[4].unwrap_or(14.0),
        ];
        // Section V defaults to the straight line III-IV (no extra control section).
        hm[3] = heights[3].unwrap_or_else(|| {
            hm[2] + (hm[4] - hm[2]) * (xs_mm[3] - xs_mm[2]) / (xs_mm[4] - xs_mm[2])
        });
        let w = &self.wing_raise_mm;
        let mut raise = [0.0; 5];
        for (k, r) in [w.i, w.ii, w.iii, w.v, w.iv].iter().enumerate() {
            let key = format!("wing_raise_mm.{}", hkeys[k]);
            raise[k] = from_mm(in_bounds(&key, r.unwrap_or(0.0))?);
        }
        let section = match self.nose {
            NoseSection::SemiEllipse { a1_mm, a2_mm, .. } => {
                for (key, a) in [("nose.a1_mm", a1_mm), ("nose.a2_mm", a2_mm)] {
                    if !(a > 0.0 && a.is_finite()) {
                        return Err(DesignError::Invalid {
                            variable: key.into(),
                            value: a,
                            why: "a semi-axis must be positive".into(),
                        });
                    }
                }
                ResolvedSection::SemiEllipse {
                    a1: from_mm(a1_mm),
                    a2: from_mm(a2_mm),
                }
            }
            NoseSection::BSpline {
                lambda, gamma_deg, ..
            } => {
                if !lambda.is_finite() {
                    return Err(DesignError::Invalid {
                        variable: "nose.lambda".into(),
                        value: lambda,
                        why: "not a number".into(),
                    });
                }
                let tan_gamma = match gamma_deg {
                    Some(g) => in_row("buildable.nose.gamma_deg", "nose.gamma_deg", g)?
                        .to_radians()
                        .tan(),
                    None => 1.0 / 25.0,
                };
                ResolvedSection::BSpline { lambda, tan_gamma }
            }
        };
        for (k, v) in hm.iter().enumerate() {
            if !v.is_finite() {
                return Err(DesignError::Invalid {
                    variable: format!("nose_height_mm.{}", hkeys[k]),
                    value: *v,
                    why: "not a number".into(),
                });
            }
        }
        Ok(ResolvedDesign {
            name: self.name.clone(),
            alpha,
            rail: self.rail,
            inclination: inclination_one_in(n),
            flangeway: from_mm(f),
            knuckle: from_mm(knuckle),
            interpolation: self.interpolation,
            profile_spacing: from_mm(in_bounds(
                "profile_spacing_mm",
                self.profile_spacing_mm
                    .unwrap_or(DEFAULT_PROFILE_SPACING_MM),
            )?),
            x_sections: xs_mm.map(from_mm),
            heights: hm.map(from_mm),
            wing_raise: raise,
            section,
        })
    }
}
