//! Validation of a [`CrossingDesign`] into SI values with every default filled in.

use super::design::{CrossingDesign, Interpolation, NoseSection, RailName};
use super::GeometryError;
use crate::profile::rail::inclination_one_in;

/// The nose cross-section parameters in SI, as resolved from [`NoseSection`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ResolvedSection {
    /// Semi-ellipse lateral semi-axes at sections II and III, m.
    SemiEllipse {
        /// At section II, m.
        a1: f64,
        /// At section III, m.
        a2: f64,
    },
    /// B-spline shape parameters.
    BSpline {
        /// `|P P3| / |P M|` (dimensionless).
        lambda: f64,
        /// Tangent of the inclination of P0-P2 (dimensionless).
        tan_gamma: f64,
    },
}

/// A validated design in SI units with every default filled in. Arrays over the control
/// sections are in the order of increasing x: I, II, III, V, IV.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedDesign {
    /// The design's name.
    pub name: String,
    /// Crossing angle 1:alpha.
    pub alpha: f64,
    /// The rail.
    pub rail: RailName,
    /// Rail inclination, rad (0 upright).
    pub inclination: f64,
    /// Flangeway, m.
    pub flangeway: f64,
    /// Knuckle position, m (negative).
    pub knuckle: f64,
    /// Construction along the track.
    pub interpolation: Interpolation,
    /// Spacing of the generated profiles of the thesis' construction, m (at most; each
    /// interval between control sections is divided into equal parts).
    pub profile_spacing: f64,
    /// Control-section positions I, II, III, V, IV, m from TP.
    pub x_sections: [f64; 5],
    /// Nose top above the gauge line at I, II, III, V, IV, m.
    pub heights: [f64; 5],
    /// Wing-rail raise at I, II, III, V, IV, m.
    pub wing_raise: [f64; 5],
    /// Cross-section parameters.
    pub section: ResolvedSection,
}

/// Default spacing of the generated profiles of the thesis' construction, mm: Paper D
/// Table D-1 ("-225 ~ 1050: 15 mm, parameterised nose rail (changing profile) + wing rail").
pub const DEFAULT_PROFILE_SPACING_MM: f64 = 15.0;

/// Names of the control sections in x order.
pub const SECTION_NAMES: [&str; 5] = ["I", "II", "III", "V", "IV"];

/// `Ok(value)` when it lies within the bounds the range table gives design key `key`
/// (`nose.h_mm`, `control_x_mm.ii`), else the error naming the key, the value and the bounds.
pub(crate) fn in_bounds(key: &str, value: f64) -> Result<f64, GeometryError> {
    in_row(key, key, value)
}

/// As [`in_bounds`] with the bounds of table row `crossing.<row>` (a bound wider than the
/// key's own side limit), the error naming `key`.
fn in_row(row: &str, key: &str, value: f64) -> Result<f64, GeometryError> {
    let (lower, upper) = crate::ranges::crossing_bounds(row);
    if lower <= value && value <= upper {
        Ok(value)
    } else {
        Err(GeometryError::OutOfBounds {
            variable: key.to_string(),
            value,
            lower,
            upper,
        })
    }
}

impl CrossingDesign {
    /// Checks every parameter against its bounds and fills in the defaults, in SI units.
    pub fn resolve(&self) -> Result<ResolvedDesign, GeometryError> {
        for (name, v, _, _) in self.nose.design_vector() {
            in_bounds(name, v)?;
        }
        self.resolve_unbounded()
    }

    /// As [`CrossingDesign::resolve`] but without the side limits of the nose design vector
    /// (used to evaluate constraints of infeasible designs); the structural checks remain.
    pub fn resolve_unbounded(&self) -> Result<ResolvedDesign, GeometryError> {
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
            c.iv.unwrap_or(self.rail.head_width_mm() * alpha),
        ];
        let keys = ["", "control_x_mm.ii", "control_x_mm.iii", "control_x_mm.v"];
        for k in 1..5 {
            let key = if k == 4 { "control_x_mm.iv" } else { keys[k] };
            in_bounds(key, xs_mm[k])?;
            if xs_mm[k] <= xs_mm[k - 1] {
                return Err(GeometryError::Invalid {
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
                    return Err(GeometryError::HeightConflict {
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
            raise[k] = in_bounds(&key, r.unwrap_or(0.0))? * 1e-3;
        }
        let section = match self.nose {
            NoseSection::SemiEllipse { a1_mm, a2_mm, .. } => {
                for (key, a) in [("nose.a1_mm", a1_mm), ("nose.a2_mm", a2_mm)] {
                    if !(a > 0.0 && a.is_finite()) {
                        return Err(GeometryError::Invalid {
                            variable: key.into(),
                            value: a,
                            why: "a semi-axis must be positive".into(),
                        });
                    }
                }
                ResolvedSection::SemiEllipse {
                    a1: a1_mm * 1e-3,
                    a2: a2_mm * 1e-3,
                }
            }
            NoseSection::BSpline {
                lambda, gamma_deg, ..
            } => {
                if !lambda.is_finite() {
                    return Err(GeometryError::Invalid {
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
                return Err(GeometryError::Invalid {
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
            flangeway: f * 1e-3,
            knuckle: knuckle * 1e-3,
            interpolation: self.interpolation,
            profile_spacing: in_bounds(
                "profile_spacing_mm",
                self.profile_spacing_mm
                    .unwrap_or(DEFAULT_PROFILE_SPACING_MM),
            )? * 1e-3,
            x_sections: xs_mm.map(|v| v * 1e-3),
            heights: hm.map(|v| v * 1e-3),
            wing_raise: raise,
            section,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::design::{reference_design, REFERENCE_DESIGNS};

    #[test]
    fn reference_designs_load_and_validate() {
        for (name, _) in REFERENCE_DESIGNS {
            let d = reference_design(name).unwrap();
            let r = d.resolve().unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(r.x_sections.windows(2).all(|w| w[0] < w[1]), "{name}");
            assert_eq!(r.heights[4], 0.014, "{name}");
        }
        let r = reference_design("ref_1in15_bspline")
            .unwrap()
            .resolve()
            .unwrap();
        let mm = r.x_sections.map(|v| (v * 1e3).round());
        assert_eq!(mm, [0.0, 150.0, 300.0, 600.0, 1050.0]);
        let h = r.heights.map(|v| (v * 1e6).round() / 1e3);
        assert_eq!(h, [-14.0, 4.0, 9.0, 11.0, 14.0]);
        assert!((r.knuckle + 0.630).abs() < 1e-12);
        let r = reference_design("ref_1in15_semi_ellipse")
            .unwrap()
            .resolve()
            .unwrap();
        let h = r.heights.map(|v| (v * 1e6).round() / 1e3);
        assert_eq!(h, [-14.0, 4.0, 9.0, 11.0, 14.0]);
    }

    #[test]
    fn every_bound_of_the_resolver_is_a_row_of_the_range_table() {
        let keys = [
            "alpha",
            "inclination_one_in",
            "flangeway_mm",
            "knuckle_mm",
            "control_x_mm.ii",
            "control_x_mm.iv",
            "nose_height_mm.i",
            "nose_height_mm.iii",
            "nose_height_mm.iv",
            "wing_raise_mm.v",
            "profile_spacing_mm",
            "buildable.nose.gamma_deg",
            "nose.a1_mm",
            "nose.b2_mm",
            "nose.h_mm",
            "nose.t_mm",
            "nose.lambda",
            "nose.gamma_deg",
        ];
        for k in keys {
            assert!(crate::ranges::crossing(k).is_some(), "{k}");
        }
        // The table's row decides: its bounds are the ones the resolver reports.
        let mut d = reference_design("ref_1in15_bspline").unwrap();
        d.alpha = 31.0;
        let r = crate::ranges::crossing("alpha").unwrap();
        assert_eq!(
            d.resolve().unwrap_err(),
            GeometryError::OutOfBounds {
                variable: "alpha".into(),
                value: 31.0,
                lower: r.lower,
                upper: r.upper
            }
        );
        let e = in_bounds("no.such.key", 1.0).unwrap_err().to_string();
        assert_eq!(e, "no.such.key = 1 is outside its bounds [NaN, NaN]");
    }

    #[test]
    fn round_trip_through_toml() {
        let d = reference_design("ref_1in15_bspline").unwrap();
        let text = d.to_toml_string().unwrap();
        let back = CrossingDesign::from_toml_str(&text).unwrap();
        assert_eq!(d, back);
    }

    #[test]
    fn out_of_bounds_errors_name_the_variable_value_and_bounds() {
        let mut d = reference_design("ref_1in15_semi_ellipse").unwrap();
        d.nose = NoseSection::SemiEllipse {
            a1_mm: 4.0,
            b1_mm: 4.0,
            a2_mm: 19.5,
            b2_mm: 9.0,
        };
        let e = d.resolve().unwrap_err();
        assert_eq!(
            e,
            GeometryError::OutOfBounds {
                variable: "nose.a2_mm".into(),
                value: 19.5,
                lower: 2.0,
                upper: 18.0
            }
        );
        assert_eq!(
            e.to_string(),
            "nose.a2_mm = 19.5 is outside its bounds [2, 18]"
        );
        let mut d = reference_design("ref_1in15_bspline").unwrap();
        d.nose = NoseSection::BSpline {
            h_mm: 9.0,
            t_mm: 2.0,
            lambda: -0.3,
            gamma_deg: None,
        };
        let msg = d.resolve().unwrap_err().to_string();
        assert_eq!(msg, "nose.lambda = -0.3 is outside its bounds [-0.2, 1]");
        d.nose = NoseSection::BSpline {
            h_mm: 15.0,
            t_mm: 2.0,
            lambda: 0.3,
            gamma_deg: None,
        };
        assert!(d
            .resolve()
            .unwrap_err()
            .to_string()
            .starts_with("nose.h_mm = 15"));
        d.nose = NoseSection::BSpline {
            h_mm: f64::NAN,
            t_mm: 2.0,
            lambda: 0.3,
            gamma_deg: None,
        };
        assert!(d
            .resolve()
            .unwrap_err()
            .to_string()
            .starts_with("nose.h_mm = NaN"));
    }

    #[test]
    fn structural_errors() {
        let mut d = reference_design("ref_1in15_bspline").unwrap();
        d.nose_height_mm.iii = Some(8.0);
        let e = d.resolve().unwrap_err();
        assert!(
            matches!(e, GeometryError::HeightConflict { section: "III", .. }),
            "{e}"
        );
        d.nose_height_mm.iii = Some(9.0); // the same value is accepted
        d.resolve().unwrap();
        d.nose_height_mm.i = Some(2.0);
        assert!(d
            .resolve()
            .unwrap_err()
            .to_string()
            .starts_with("nose_height_mm.i = 2"));
        let mut d = reference_design("ref_1in15_bspline").unwrap();
        d.control_x_mm.v = Some(250.0);
        let e = d.resolve().unwrap_err().to_string();
        assert!(e.contains("control_x_mm.v = 250"), "{e}");
    }

    #[test]
    fn unknown_fields_are_rejected() {
        let text = "alpha = 15\nflangeway_mm = 42\ncolour = 'red'\n[nose]\ntype = 'bspline'\n\
                    h_mm = 9\nt_mm = 2\nlambda = 0.3\n";
        let e = CrossingDesign::from_toml_str(text).unwrap_err().to_string();
        assert!(e.contains("colour"), "{e}");
        let text = "alpha = 15\nflangeway_mm = 42\n[nose]\ntype = 'bspline'\n\
                    h_mm = 9\nt_mm = 2\nlambda = 0.3\nlamda = 1\n";
        let e = CrossingDesign::from_toml_str(text).unwrap_err().to_string();
        assert!(e.contains("lamda"), "{e}");
    }
}
