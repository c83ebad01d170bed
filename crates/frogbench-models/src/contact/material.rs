//! Elastic constants of the two bodies in contact (SI): Young's modulus, Poisson's ratio, the
//! combined modulus E* of Hertz theory and Kalker's combined shear modulus and Poisson's ratio.

use super::ContactError;
use serde::Serialize;

/// An isotropic linear elastic material.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Material {
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio (dimensionless), in (-1, 0.5).
    pub poisson_ratio: f64,
}

impl Material {
    /// Rail and wheel steel: E = 210 GPa, nu = 0.3.
    pub const STEEL: Material = Material {
        youngs_modulus: 210e9,
        poisson_ratio: 0.3,
    };

    /// A material with Young's modulus `e` (Pa, finite and > 0) and Poisson's ratio `nu` in
    /// (-1, 0.5).
    pub fn new(e: f64, nu: f64) -> Result<Material, ContactError> {
        if !(e.is_finite() && e > 0.0 && nu > -1.0 && nu < 0.5) {
            return Err(ContactError::BadMaterial { e, nu });
        }
        Ok(Material {
            youngs_modulus: e,
            poisson_ratio: nu,
        })
    }

    /// Shear modulus `E / (2 (1 + nu))`, Pa.
    pub fn shear_modulus(&self) -> f64 {
        self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))
    }
}

/// Combined elastic constants of two bodies in contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MaterialPair {
    e_star: f64,
    shear_modulus: f64,
    poisson_ratio: f64,
}

impl MaterialPair {
    /// Combines two materials: `1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2` (Johnson 4.22),
    /// Kalker's combined shear modulus `2/G = 1/G1 + 1/G2` and Poisson's ratio
    /// `nu = (G/2)(nu1/G1 + nu2/G2)`.
    pub fn new(body1: Material, body2: Material) -> Result<MaterialPair, ContactError> {
        for m in [body1, body2] {
            Material::new(m.youngs_modulus, m.poisson_ratio)?;
        }
        let inv_e = (1.0 - body1.poisson_ratio.powi(2)) / body1.youngs_modulus
            + (1.0 - body2.poisson_ratio.powi(2)) / body2.youngs_modulus;
        let (g1, g2) = (body1.shear_modulus(), body2.shear_modulus());
        let g = 2.0 / (1.0 / g1 + 1.0 / g2);
        let nu = 0.5 * g * (body1.poisson_ratio / g1 + body2.poisson_ratio / g2);
        Ok(MaterialPair {
            e_star: 1.0 / inv_e,
            shear_modulus: g,
            poisson_ratio: nu,
        })
    }

    /// Steel on steel (E = 210 GPa, nu = 0.3): E* = 115.4 GPa, G = 80.8 GPa.
    pub fn steel() -> MaterialPair {
        let m = Material::STEEL;
        let g = m.shear_modulus();
        MaterialPair {
            e_star: m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio.powi(2))),
            shear_modulus: g,
            poisson_ratio: m.poisson_ratio,
        }
    }

    /// From a combined modulus `e_star` (Pa) and Poisson's ratio `nu`, assuming two bodies of
    /// the same material, so that `G = E* (1 - nu)`.
    pub fn from_combined(e_star: f64, nu: f64) -> Result<MaterialPair, ContactError> {
        if !(e_star.is_finite() && e_star > 0.0 && nu > -1.0 && nu < 0.5) {
            return Err(ContactError::BadMaterial { e: e_star, nu });
        }
        Ok(MaterialPair {
            e_star,
            shear_modulus: e_star * (1.0 - nu),
            poisson_ratio: nu,
        })
    }

    /// Combined modulus E*, Pa.
    pub fn e_star(&self) -> f64 {
        self.e_star
    }

    /// Combined shear modulus G (Kalker), Pa.
    pub fn shear_modulus(&self) -> f64 {
        self.shear_modulus
    }

    /// Combined Poisson's ratio (Kalker), dimensionless.
    pub fn poisson_ratio(&self) -> f64 {
        self.poisson_ratio
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(x: f64, y: f64) -> f64 {
        ((x - y) / y).abs()
    }

    #[test]
    fn combined_material_constants() {
        // Johnson 4.22: E* = E / (2 (1 - nu^2)) for equal bodies; Kalker: G and nu of the body.
        // Tolerance 1e-14 relative.
        let pair = MaterialPair::new(Material::STEEL, Material::STEEL).unwrap();
        assert!(rel(pair.e_star(), 210e9 / 1.82) < 1e-14);
        assert!(rel(pair.shear_modulus(), 210e9 / 2.6) < 1e-14);
        assert!(rel(pair.poisson_ratio(), 0.3) < 1e-14);
        let steel = MaterialPair::steel();
        assert!(rel(steel.e_star(), pair.e_star()) < 1e-14);
        let comb = MaterialPair::from_combined(pair.e_star(), 0.3).unwrap();
        assert!(rel(comb.shear_modulus(), pair.shear_modulus()) < 1e-14);
    }
}
