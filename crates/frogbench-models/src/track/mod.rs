//! Track models: the moving track of the vehicle-turnout simulation (`moving`) and the 2-D
//! finite-element track with per-sleeper supports (`fe`), and the spring-damper element both
//! are built of.

pub mod fe;
pub mod moving;

/// A linear spring and a viscous damper in parallel (a Kelvin element), SI: a rail pad, a
/// ballast or under-sleeper-pad layer, a suspension stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kelvin {
    /// Stiffness, N/m.
    pub stiffness: f64,
    /// Damping, N s/m.
    pub damping: f64,
}

impl Kelvin {
    /// The element of a stiffness in MN/m and a damping in kN s/m, the units of the session and
    /// the data files, converted through [`crate::units`].
    pub fn from_mn_per_m(stiffness_mn_per_m: f64, damping_kns_per_m: f64) -> Kelvin {
        Kelvin {
            stiffness: crate::units::from_mn_per_m(stiffness_mn_per_m),
            damping: crate::units::from_kn_s_per_m(damping_kns_per_m),
        }
    }
}
