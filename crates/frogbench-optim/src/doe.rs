//! Design of experiments (Paper D 8): the two-level full factorial over named factors, the
//! responses, the data of the DOE mean plot (average response at "-" and "+" of every factor)
//! and of the effects plot (Paper D eq. 7-8: `Ef_i = av_i+ / av - av_i- / av`), two-factor
//! interactions and the combined response of eq. 9 (the plots are the study layer's).

use super::OptimError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// A two-level factor: its name and what "-" and "+" mean.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DoeFactor {
    /// Name ("x1").
    pub name: String,
    /// Meaning of the low level ("lambda = 1/3").
    pub low: String,
    /// Meaning of the high level ("lambda = 1/2").
    pub high: String,
}

/// The two-level full factorial design over up to 16 factors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FullFactorial {
    /// The factors.
    pub factors: Vec<DoeFactor>,
}

/// Main effect of a factor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FactorEffect {
    /// Factor name.
    pub name: String,
    /// Average response at "-".
    pub mean_low: f64,
    /// Average response at "+".
    pub mean_high: f64,
    /// `mean_high - mean_low`.
    pub effect: f64,
    /// The effect normalised by the overall mean (Paper D eq. 7-8; the effects plot shows its
    /// absolute value in %).
    pub normalised_effect: f64,
}

/// Two-factor interaction: mean response where the product of the two levels is + minus where
/// it is -.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Interaction {
    /// First factor.
    pub a: String,
    /// Second factor.
    pub b: String,
    /// The interaction effect.
    pub effect: f64,
}

/// The analysis of one response.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DoeAnalysis {
    /// Overall mean response.
    pub mean: f64,
    /// Main effects, in factor order (the mean plot and the effects plot).
    pub main: Vec<FactorEffect>,
    /// Two-factor interactions, pairs in order (0,1), (0,2), .., (1,2), ..
    pub interactions: Vec<Interaction>,
}

impl FullFactorial {
    /// The design; 1 to 16 factors with distinct names.
    pub fn new(factors: Vec<DoeFactor>) -> Result<Self, OptimError> {
        if factors.is_empty() || factors.len() > 16 {
            return Err(OptimError::InvalidDesign("1 to 16 factors".into()));
        }
        for (i, f) in factors.iter().enumerate() {
            if factors[..i].iter().any(|g| g.name == f.name) {
                return Err(OptimError::InvalidDesign(format!(
                    "factor {} twice",
                    f.name
                )));
            }
        }
        Ok(Self { factors })
    }

    /// The 2^k runs in standard (Yates) order: factor 1 alternates fastest; levels -1 / +1.
    pub fn runs(&self) -> Vec<Vec<i8>> {
        let k = self.factors.len();
        (0..1usize << k)
            .map(|r| {
                (0..k)
                    .map(|i| if r >> i & 1 == 1 { 1 } else { -1 })
                    .collect()
            })
            .collect()
    }

    /// Evaluates `response` at every run, in parallel.
    pub fn evaluate<F: Fn(&[i8]) -> f64 + Sync>(&self, response: F) -> Vec<f64> {
        self.runs().par_iter().map(|r| response(r)).collect()
    }

    /// Mean, main effects and two-factor interactions of `responses` (one per run, in run order).
    pub fn analyse(&self, responses: &[f64]) -> Result<DoeAnalysis, OptimError> {
        let runs = self.runs();
        if responses.len() != runs.len() || responses.iter().any(|v| !v.is_finite()) {
            return Err(OptimError::InvalidDesign(format!(
                "{} finite responses needed, {} given",
                runs.len(),
                responses.len()
            )));
        }
        let n = runs.len() as f64;
        let mean = responses.iter().sum::<f64>() / n;
        let contrast = |sign: &dyn Fn(&[i8]) -> i8| -> (f64, f64) {
            let (mut hi, mut lo) = (0.0, 0.0);
            for (r, y) in runs.iter().zip(responses) {
                if sign(r) > 0 {
                    hi += y
                } else {
                    lo += y
                }
            }
            (lo / (n / 2.0), hi / (n / 2.0))
        };
        let main = self
            .factors
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let (lo, hi) = contrast(&|r: &[i8]| r[i]);
                FactorEffect {
                    name: f.name.clone(),
                    mean_low: lo,
                    mean_high: hi,
                    effect: hi - lo,
                    normalised_effect: if mean != 0.0 {
                        (hi - lo) / mean
                    } else {
                        f64::NAN
                    },
                }
            })
            .collect();
        let mut interactions = Vec::new();
        for i in 0..self.factors.len() {
            for j in i + 1..self.factors.len() {
                let (lo, hi) = contrast(&|r: &[i8]| r[i] * r[j]);
                interactions.push(Interaction {
                    a: self.factors[i].name.clone(),
                    b: self.factors[j].name.clone(),
                    effect: hi - lo,
                });
            }
        }
        Ok(DoeAnalysis {
            mean,
            main,
            interactions,
        })
    }
}

/// The combined response of Paper D eq. 9: `R = sum_k w_k R_k / mean(R_k)` run by run.
pub fn combined_response(responses: &[Vec<f64>], weights: &[f64]) -> Result<Vec<f64>, OptimError> {
    let n = responses.first().map_or(0, |r| r.len());
    if responses.len() != weights.len() || responses.iter().any(|r| r.len() != n) {
        return Err(OptimError::InvalidDesign(
            "one weight per response, equal lengths".into(),
        ));
    }
    let means: Vec<f64> = responses
        .iter()
        .map(|r| r.iter().sum::<f64>() / n as f64)
        .collect();
    if means.iter().any(|m| !(m.is_finite() && *m != 0.0)) {
        return Err(OptimError::InvalidDesign(
            "response means must be finite and non-zero".into(),
        ));
    }
    Ok((0..n)
        .map(|p| {
            responses
                .iter()
                .zip(weights)
                .zip(&means)
                .map(|((r, w), m)| w * r[p] / m)
                .sum()
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design(k: usize) -> FullFactorial {
        FullFactorial::new(
            (1..=k)
                .map(|i| DoeFactor {
                    name: format!("x{i}"),
                    low: "-".into(),
                    high: "+".into(),
                })
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn effects_of_a_known_linear_model_recovered_exactly() {
        let d = design(4);
        // y = 10 + 2 x1 - 3 x2 + 0.5 x3 + 1.5 x1 x2 (x4 inert): effects are twice the coefficients.
        let y = d.evaluate(|r| {
            let x: Vec<f64> = r.iter().map(|&v| v as f64).collect();
            10.0 + 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2] + 1.5 * x[0] * x[1]
        });
        assert_eq!(y.len(), 16);
        let a = d.analyse(&y).unwrap();
        assert_eq!(a.mean, 10.0);
        let eff: Vec<f64> = a.main.iter().map(|f| f.effect).collect();
        assert_eq!(eff, vec![4.0, -6.0, 1.0, 0.0]);
        assert_eq!(a.main[0].mean_low, 8.0);
        assert_eq!(a.main[0].normalised_effect, 0.4);
        assert_eq!(a.interactions[0].effect, 3.0);
        assert!(a.interactions[1..].iter().all(|i| i.effect == 0.0));
        assert!(d.analyse(&y[..3]).is_err());
        let c = combined_response(&[y.clone(), y.clone()], &[0.5, 0.5]).unwrap();
        assert!((c.iter().sum::<f64>() / 16.0 - 1.0).abs() < 1e-12);
    }
}
