//! The choice of normal contact model and the model-independent result of one patch.
//!
//! - [`ContactModel::Hertz`]: Hertz's ellipse on the curvatures of the gap parabola fitted
//!   over a window ([`super::search`]); cheapest; smooths edges and shoulders away.
//! - [`ContactModel::Kp`]: Kik-Piotrowski on the actual separation ([`super::kp`]), the
//!   default: outline and pressure follow shoulders, flat tops and kinks; creep forces by
//!   FASTSIM strip by strip on the same patch.
//! - [`ContactModel::Virail`]: the thesis-like index ([`super::virail`]), Hertz on the ellipse
//!   of the undeformed penetration, to set results beside the papers'.

use super::fastsim::{bound_shape, march_all, StripBound};
use super::gap::GapProfile;
use super::kp::{Strip, STRIPS};
use super::{
    fastsim, kalker_coefficients, ContactError, CreepForces, Creepage, FastsimOptions,
    Flexibilities, HertzShape, KalkerCoefficients, MaterialPair,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Normal contact model of a patch (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactModel {
    /// Hertz on the fitted gap parabola.
    Hertz,
    /// Kik-Piotrowski with Hertz-consistent virtual penetration (the default).
    #[default]
    Kp,
    /// Hertz on the ellipse of the undeformed penetration (thesis-like index).
    Virail,
}

impl ContactModel {
    /// Every model, in the order shown to users.
    pub const ALL: [ContactModel; 3] =
        [ContactModel::Hertz, ContactModel::Kp, ContactModel::Virail];

    /// The name used in sessions and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ContactModel::Hertz => "hertz",
            ContactModel::Kp => "kp",
            ContactModel::Virail => "virail",
        }
    }

    /// The model of a name (see [`ContactModel::name`]); `None` if unknown.
    pub fn parse(name: &str) -> Option<ContactModel> {
        ContactModel::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// How the pressure is distributed over a patch.
// The strips are held inline (about 600 bytes) so that patches stay `Copy` and a time step
// allocates nothing; an ellipse patch carries the unused space.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum PatchShape {
    /// Hertz's ellipsoid over the ellipse `a`, `b` of the [`NormalPatch`].
    Ellipse,
    /// Strips with `p(x, s) = scale sqrt(h_j^2 - x^2)` (Kik-Piotrowski).
    Strips {
        /// Pressure scale, Pa/m.
        scale: f64,
        /// The strips (lateral position from the deepest point, width, half-length), m.
        strips: [Strip; STRIPS],
    },
}

/// The normal solution of one patch, whatever the model (SI, contact plane).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NormalPatch {
    /// The model that produced it.
    pub model: ContactModel,
    /// Normal force, N.
    pub load: f64,
    /// Peak pressure, Pa (the damage index S of this patch).
    pub p_max: f64,
    /// Normal approach, m.
    pub approach: f64,
    /// Half-length along the rolling direction (the largest), m.
    pub a: f64,
    /// Half the lateral extent, m.
    pub b: f64,
    /// Lateral offset of the middle of the lateral extent from the deepest point, m.
    pub centre: f64,
    /// Contact area, m^2.
    pub area: f64,
    /// Hertz only: the conformal fallback of [`HertzShape`] was applied.
    pub conformal_fallback: bool,
    /// The pressure distribution.
    pub shape: PatchShape,
}

impl NormalPatch {
    /// The Hertz patch of `shape` at the approach `approach` (m).
    pub fn hertz(shape: &HertzShape, approach: f64) -> Result<NormalPatch, ContactError> {
        let h = shape.from_penetration(approach)?;
        Ok(NormalPatch {
            model: ContactModel::Hertz,
            load: h.load,
            p_max: h.p0,
            approach,
            a: h.a,
            b: h.b,
            centre: 0.0,
            area: h.area(),
            conformal_fallback: h.conformal_fallback,
            shape: PatchShape::Ellipse,
        })
    }

    /// The non-Hertzian patch of `gap` by `model` (`Kp` or `Virail`) with the combined
    /// modulus `e_star` (Pa) and the rail's longitudinal radius (m).
    pub fn from_gap(
        model: ContactModel,
        gap: &GapProfile,
        e_star: f64,
        rail_long_radius: f64,
    ) -> Result<NormalPatch, ContactError> {
        match model {
            ContactModel::Virail => {
                let v = super::virail::solve(gap, e_star, rail_long_radius)?;
                Ok(NormalPatch {
                    model,
                    load: v.load,
                    p_max: v.p0,
                    approach: v.approach,
                    a: v.a,
                    b: v.b,
                    centre: 0.5 * (v.extent.0 + v.extent.1),
                    area: PI * v.a * v.b,
                    conformal_fallback: false,
                    shape: PatchShape::Ellipse,
                })
            }
            _ => {
                let k = super::kp::solve(gap, e_star, rail_long_radius)?;
                Ok(NormalPatch {
                    model: ContactModel::Kp,
                    load: k.load,
                    p_max: k.p_max,
                    approach: k.approach,
                    a: k.half_length(),
                    b: 0.5 * (k.extent.1 - k.extent.0),
                    centre: 0.5 * (k.extent.0 + k.extent.1),
                    area: k.area,
                    conformal_fallback: false,
                    shape: PatchShape::Strips {
                        scale: k.pressure_scale,
                        strips: k.strips,
                    },
                })
            }
        }
    }

    /// The patch at the approach `approach` (m) with its load, peak pressure and outline
    /// multiplied by `load`, `pressure` and `size` (the area by `size^2`); the strips'
    /// pressure scale follows the peak pressure.
    pub fn scaled(&self, approach: f64, load: f64, pressure: f64, size: f64) -> NormalPatch {
        let shape = match self.shape {
            PatchShape::Ellipse => PatchShape::Ellipse,
            PatchShape::Strips { scale, strips } => PatchShape::Strips {
                scale: scale * pressure / size,
                strips: strips.map(|s| Strip {
                    s: s.s * size,
                    width: s.width * size,
                    half_length: s.half_length * size,
                }),
            },
        };
        NormalPatch {
            load: self.load * load,
            p_max: self.p_max * pressure,
            approach,
            a: self.a * size,
            b: self.b * size,
            centre: self.centre * size,
            area: self.area * size * size,
            shape,
            ..*self
        }
    }

    /// Semi-axes `(a, b)` of the ellipse of the same area and lateral extent, m: what
    /// Kalker's coefficients and FASTSIM's flexibilities are taken from.
    pub fn equivalent_ellipse(&self) -> (f64, f64) {
        match self.shape {
            PatchShape::Ellipse => (self.a, self.b),
            PatchShape::Strips { .. } => (self.area / (PI * self.b), self.b),
        }
    }

    /// Pressure at `(x, s)` (m, contact plane, `s` from the deepest point), Pa.
    pub fn pressure(&self, x: f64, s: f64) -> f64 {
        match &self.shape {
            PatchShape::Ellipse => {
                let (u, v) = (x / self.a, (s - self.centre) / self.b);
                self.p_max * (1.0 - u * u - v * v).max(0.0).sqrt()
            }
            PatchShape::Strips { scale, strips } => strips
                .iter()
                .find(|st| (s - st.s).abs() <= 0.5 * st.width)
                .map_or(0.0, |st| {
                    scale * (st.half_length * st.half_length - x * x).max(0.0).sqrt()
                }),
        }
    }

    /// FASTSIM creep forces on this patch (on the wheel, Kalker's convention) for friction
    /// `mu` and creepages `creep` (at the deepest point). Ellipses use [`fastsim()`] with the
    /// options' traction bound; strips are marched one by one with the bound `mu p` and the
    /// flexibilities of the [`NormalPatch::equivalent_ellipse`]. A zero-load patch gives zero
    /// forces in full slip.
    pub fn creep_forces(
        &self,
        material: &MaterialPair,
        mu: f64,
        creep: &Creepage,
        opts: &FastsimOptions,
    ) -> Result<CreepForces, ContactError> {
        self.creep_forces_by(mu, creep, opts, || {
            let (ae, be) = self.equivalent_ellipse();
            Flexibilities::new(ae, be, material)
        })
    }

    /// As [`NormalPatch::creep_forces`], with Kalker's coefficients `kalker` of this patch's
    /// equivalent ellipse already at hand ([`NormalPatch::kalker`]): the same forces without
    /// looking the coefficients up again.
    pub fn creep_forces_with(
        &self,
        material: &MaterialPair,
        mu: f64,
        creep: &Creepage,
        opts: &FastsimOptions,
        kalker: &KalkerCoefficients,
    ) -> Result<CreepForces, ContactError> {
        self.creep_forces_by(mu, creep, opts, || {
            let (ae, be) = self.equivalent_ellipse();
            Flexibilities::from_kalker(ae, be, material.shear_modulus(), kalker)
        })
    }

    /// [`NormalPatch::creep_forces`] with the flexibilities from `flex` (called only for a
    /// loaded patch, after the other inputs are checked).
    fn creep_forces_by(
        &self,
        mu: f64,
        creep: &Creepage,
        opts: &FastsimOptions,
        flex: impl FnOnce() -> Result<Flexibilities, ContactError>,
    ) -> Result<CreepForces, ContactError> {
        if !(mu.is_finite() && mu >= 0.0) {
            return Err(ContactError::BadFriction { mu });
        }
        creep.check()?;
        opts.check()?;
        if self.load == 0.0 {
            return Ok(CreepForces::none());
        }
        let flex = flex()?;
        match &self.shape {
            PatchShape::Ellipse => fastsim(self.a, self.b, self.load, mu, &flex, creep, opts),
            PatchShape::Strips { scale, strips } => {
                let inv = [1.0 / flex.l1, 1.0 / flex.l2, 1.0 / flex.l3];
                let bound = StripBound {
                    elliptic: true,
                    amp: mu * scale,
                };
                // Every strip, low to high s; empty strips add nothing.
                let t = march_all(
                    strips.iter().map(|s| (s.s, s.half_length, s.width)),
                    bound_shape(opts.nx, true),
                    creep,
                    inv,
                    bound,
                );
                if !(t.fx.is_finite() && t.fy.is_finite() && t.mz.is_finite()) {
                    return Err(ContactError::NonFiniteCreepage {
                        xi: creep.xi,
                        eta: creep.eta,
                        phi: creep.phi,
                    });
                }
                let adhesion = if t.area > 0.0 {
                    (t.adhesion / t.area).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                Ok(CreepForces {
                    fx: t.fx,
                    fy: t.fy,
                    mz: t.mz,
                    adhesion_fraction: adhesion,
                    slip_fraction: 1.0 - adhesion,
                })
            }
        }
    }

    /// Kalker's linear creep coefficients of the equivalent ellipse `(f11, f22, f23)`: N, N,
    /// N m (`f11 = G a b C11`, `f22 = G a b C22`, `f23 = G (a b)^1.5 C23`).
    pub fn linear_coefficients(&self, material: &MaterialPair) -> Result<[f64; 3], ContactError> {
        Ok(self.linear_from(material, &self.kalker(material)?))
    }

    /// Kalker's coefficients of the [`NormalPatch::equivalent_ellipse`] for the Poisson's
    /// ratio of `material`.
    pub fn kalker(&self, material: &MaterialPair) -> Result<KalkerCoefficients, ContactError> {
        let (a, b) = self.equivalent_ellipse();
        kalker_coefficients(a / b, material.poisson_ratio())
    }

    /// [`NormalPatch::linear_coefficients`] from this patch's Kalker coefficients `k`
    /// ([`NormalPatch::kalker`]): N, N, N m.
    pub fn linear_from(&self, material: &MaterialPair, k: &KalkerCoefficients) -> [f64; 3] {
        let (a, b) = self.equivalent_ellipse();
        let c2 = a * b;
        let g = material.shear_modulus();
        [g * c2 * k.c11, g * c2 * k.c22, g * c2 * c2.sqrt() * k.c23]
    }
}
