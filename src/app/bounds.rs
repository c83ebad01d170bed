//! The bounds of the editable fields: the ranges of the models' one range table
//! (`frogbench_study::ranges`: the physical ranges the session loader checks, the nose
//! design vector's side limits, the crossing's ranges). A stepped value is clamped to them, a
//! typed value outside them is refused naming them, so that the workbench never holds (or
//! saves) a value the loader refuses.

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

/// The bounds of the field with session key `key` (every key of [`super::FIELDS`] has a
/// range in the range table; a key without one takes any finite number, a positive one for a
/// stiffness or a load).
pub fn of_key(key: &str) -> Bounds {
    use frogbench_study::ranges::{find, Scope};
    match find(Scope::Study, key) {
        Some(r) => Bounds {
            lower: r.lower,
            upper: if r.upper == f64::INFINITY {
                f64::MAX
            } else {
                r.upper
            },
            lower_open: r.lower_open,
        },
        // A stiffness or a load without a range is still positive.
        None if key.contains("stiffness") || key.ends_with("_kn") => Bounds {
            lower: 0.0,
            upper: f64::MAX,
            lower_open: true,
        },
        None => Bounds::closed(f64::MIN, f64::MAX),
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
