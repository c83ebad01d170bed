//! The bounds of the editable fields: the ranges the session loader accepts (its physical
//! ranges, `session::PHYSICAL_RANGES`, taken from the engine; the nose design vector's side
//! limits, the crossing's ranges, positive stiffnesses and loads). A stepped
//! value is clamped to them, a typed value outside them is refused naming them, so that the
//! workbench never holds (or saves) a value the loader refuses.

use super::fields::Field;

/// The values a field takes, in the field's unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lowest value (excluded when `lower_open`).
    pub lower: f64,
    /// Highest value (`f64::MAX`: no upper limit but a finite number).
    pub upper: f64,
    /// The lower bound itself is refused (a positive number).
    pub lower_open: bool,
}

impl Bounds {
    const fn closed(lower: f64, upper: f64) -> Bounds {
        Bounds {
            lower,
            upper,
            lower_open: false,
        }
    }

    const POSITIVE: Bounds = Bounds {
        lower: 0.0,
        upper: f64::MAX,
        lower_open: true,
    };

    /// Whether `v` is inside.
    pub fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && v <= self.upper
            && if self.lower_open {
                v > self.lower
            } else {
                v >= self.lower
            }
    }

    /// The bounds as shown: `[5, 14]`, `> 0`, `>= 0`.
    pub fn text(&self) -> String {
        let n = frogbench_models::check::show;
        match (self.lower_open, self.upper == f64::MAX) {
            (true, true) => format!("> {}", n(self.lower)),
            (false, true) => format!(">= {}", n(self.lower)),
            (true, false) => format!("({}, {}]", n(self.lower), n(self.upper)),
            (false, false) => format!("[{}, {}]", n(self.lower), n(self.upper)),
        }
    }
}

/// The bounds of the field with session key `key` (every key of [`super::FIELDS`]).
pub fn of_key(key: &str) -> Bounds {
    if let Some((lo, hi)) = frogbench_study::session::physical_range(key) {
        // The loader's own table: the same bounds by construction.
        return Bounds::closed(lo, hi);
    }
    let last = key.rsplit('.').next().unwrap_or(key);
    match key {
        "crossing.nose.h_mm" => Bounds::closed(5.0, 14.0),
        "crossing.nose.t_mm" => Bounds::closed(0.0, 6.0),
        "crossing.nose.lambda" => Bounds::closed(-0.2, 1.0),
        "crossing.nose.gamma_deg" => Bounds::closed(0.0, 10.0),
        "crossing.nose.a1_mm" => Bounds::closed(2.0, 13.0),
        "crossing.nose.a2_mm" => Bounds::closed(2.0, 18.0),
        "crossing.nose.b1_mm" | "crossing.nose.b2_mm" => Bounds::closed(2.0, 14.0),
        "crossing.nose_height_mm.i" => Bounds::closed(-20.0, 0.0),
        "crossing.flangeway_mm" => Bounds::closed(20.0, 80.0),
        _ if key.starts_with("crossing.nose_height_mm.") => Bounds::closed(-20.0, 20.0),
        _ if key.starts_with("crossing.wing_raise_mm.") => Bounds::closed(-5.0, 5.0),
        _ if last.contains("stiffness") || last.ends_with("_kn") => Bounds::POSITIVE,
        _ => Bounds::closed(f64::MIN, f64::MAX),
    }
}

/// A typed value for `f`: `Err` naming the bounds when it is outside them.
pub fn typed(f: &Field, v: f64) -> Result<f64, String> {
    let b = of_key(f.key);
    if b.contains(v) {
        Ok(v)
    } else {
        Err(format!(
            "{} is outside the bounds {} {}",
            frogbench_models::check::show(v),
            b.text(),
            f.unit
        )
        .trim_end()
        .to_string())
    }
}

/// The value a step from `from` to `to` gives: clamped to the bounds (a positive field stops
/// one fine step above 0 or stays); `Err` when the value is already at the bound.
pub fn stepped(f: &Field, from: f64, to: f64) -> Result<f64, String> {
    let b = of_key(f.key);
    let v = if b.lower_open && to <= b.lower {
        if from - f.fine > b.lower {
            from - f.fine
        } else {
            from
        }
    } else {
        to.clamp(b.lower, b.upper)
    };
    if v == from && to != from {
        return Err(format!(
            "{} is at its bound ({} {})",
            f.label,
            b.text(),
            f.unit
        ));
    }
    Ok(v)
}
