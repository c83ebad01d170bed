//! Analytic reference problems with known optima (the MAM and structural-optimisation
//! literature's classics), used by the tests and the bench, and wrappers that add seeded noise,
//! evaluation failures or a simulated evaluation cost.

use super::{DesignVariable, Evaluation, Problem, SplitMix64};
use std::time::{Duration, Instant};

/// An analytic problem: variables, constraint names, the function, a start point and the
/// known optimum.
#[derive(Debug, Clone)]
pub struct Analytic {
    /// Name.
    pub name: &'static str,
    /// Design variables.
    pub vars: Vec<DesignVariable>,
    /// Constraint names.
    pub constraints: Vec<String>,
    /// Objective and constraints at x.
    pub f: fn(&[f64]) -> (f64, Vec<f64>),
    /// Suggested start point.
    pub x0: Vec<f64>,
    /// Known optimum.
    pub x_star: Vec<f64>,
    /// Known optimal objective.
    pub f_star: f64,
}

impl Problem for Analytic {
    fn variables(&self) -> Vec<DesignVariable> {
        self.vars.clone()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.constraints.clone()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let (f, g) = (self.f)(x);
        Evaluation::ok(f, g)
    }
    fn name(&self) -> String {
        self.name.into()
    }
}

fn var(name: &str, lo: f64, hi: f64) -> DesignVariable {
    DesignVariable::new(name, lo, hi, "")
}

/// Unconstrained convex quadratic in 3 variables, minimum 1 inside the box at (2, 1, 3):
/// `1 + (x1-2)^2 + 2(x2-1)^2 + (x1-2)(x2-1) + 0.5(x3-3)^2`.
pub fn quadratic3() -> Analytic {
    Analytic {
        name: "quadratic3",
        vars: vec![
            var("x1", 0.5, 5.0),
            var("x2", 0.2, 3.0),
            var("x3", 1.0, 6.0),
        ],
        constraints: vec![],
        f: |x| {
            let (a, b, c) = (x[0] - 2.0, x[1] - 1.0, x[2] - 3.0);
            (1.0 + a * a + 2.0 * b * b + a * b + 0.5 * c * c, vec![])
        },
        x0: vec![4.0, 2.5, 1.5],
        x_star: vec![2.0, 1.0, 3.0],
        f_star: 1.0,
    }
}

/// The same kind of bowl with a variable whose bounds include negatives (like the thesis'
/// lambda in [-0.2, 1]): `1 + (x1-2)^2 + 4(lambda+0.1)^2`, minimum at (2, -0.1).
pub fn negative_lambda() -> Analytic {
    Analytic {
        name: "negative_lambda",
        vars: vec![var("x1", 0.5, 4.0), var("lambda", -0.2, 1.0)],
        constraints: vec![],
        f: |x| {
            let (a, l) = (x[0] - 2.0, x[1] + 0.1);
            (1.0 + a * a + 4.0 * l * l, vec![])
        },
        x0: vec![3.5, 0.8],
        x_star: vec![2.0, -0.1],
        f_star: 1.0,
    }
}

/// Svanberg's (1987) two-bar truss: weight `c1 x1 sqrt(1 + x2^2)` under two stress
/// constraints, `0.2 <= x1 <= 4`, `0.1 <= x2 <= 1.6`, c1 = 1, c2 = 0.124. The stress
/// constraint g1 is active at the optimum (1.4116, 0.3771), f* = 1.50865 (from the 1-D
/// reduced problem on g1 = 1).
pub fn two_bar_truss() -> Analytic {
    Analytic {
        name: "two_bar_truss",
        vars: vec![var("x1", 0.2, 4.0), var("x2", 0.1, 1.6)],
        constraints: vec!["stress1".into(), "stress2".into()],
        f: |x| {
            let r = (1.0 + x[1] * x[1]).sqrt();
            let g1 = 0.124 * r * (8.0 / x[0] + 1.0 / (x[0] * x[1]));
            let g2 = 0.124 * r * (8.0 / x[0] - 1.0 / (x[0] * x[1]));
            (x[0] * r, vec![g1, g2])
        },
        x0: vec![1.5, 0.5],
        x_star: vec![1.411_631, 0.377_072],
        f_star: 1.508_652,
    }
}

/// Monomial problem with an analytic solution: maximise the area `x1 x2` (minimise its
/// inverse) with `x1 x2^2 / 8 <= 1`, `0.5 <= x1, x2 <= 4`. Optimum at the side limit x1 = 4
/// and the active constraint: x* = (4, sqrt 2), f* = 1 / (4 sqrt 2).
pub fn monomial_area() -> Analytic {
    Analytic {
        name: "monomial_area",
        vars: vec![var("x1", 0.5, 4.0), var("x2", 0.5, 4.0)],
        constraints: vec!["g".into()],
        f: |x| (1.0 / (x[0] * x[1]), vec![x[0] * x[1] * x[1] / 8.0]),
        x0: vec![1.0, 1.0],
        x_star: vec![4.0, std::f64::consts::SQRT_2],
        f_star: 0.25 / std::f64::consts::SQRT_2,
    }
}

/// Svanberg's cantilever beam of five hollow square segments: minimise `0.0624 sum x_i` with
/// `61/x1^3 + 37/x2^3 + 19/x3^3 + 7/x4^3 + 1/x5^3 <= 1`, `1 <= x_i <= 10`. Analytic optimum
/// (Lagrange): `x_i = c_i^(1/4) (sum c^(1/4))^(1/3)`, f* = 1.33996.
pub fn cantilever_beam() -> Analytic {
    const C: [f64; 5] = [61.0, 37.0, 19.0, 7.0, 1.0];
    let k = C.iter().map(|c| c.powf(0.25)).sum::<f64>().cbrt();
    Analytic {
        name: "cantilever_beam",
        vars: (1..=5).map(|i| var(&format!("x{i}"), 1.0, 10.0)).collect(),
        constraints: vec!["tip".into()],
        f: |x| {
            let g = C.iter().zip(x).map(|(c, x)| c / (x * x * x)).sum();
            (0.0624 * x.iter().sum::<f64>(), vec![g])
        },
        x0: vec![5.0; 5],
        x_star: C.iter().map(|c| c.powf(0.25) * k).collect(),
        f_star: 0.0624 * C.iter().map(|c| c.powf(0.25) * k).sum::<f64>(),
    }
}

/// A problem with seeded, reproducible noise on the objective: `f (1 + sigma u)`, u uniform in
/// [-1, 1] drawn from a hash of the point's bits and the seed (the same point always gets the
/// same noise, whatever the evaluation order).
#[derive(Debug, Clone)]
pub struct Noisy<P> {
    /// The noiseless problem.
    pub inner: P,
    /// Relative noise amplitude.
    pub sigma: f64,
    /// Seed.
    pub seed: u64,
}

impl<P: Problem> Problem for Noisy<P> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let mut e = self.inner.evaluate(x);
        let h = x.iter().fold(self.seed, |h, v| {
            SplitMix64::new(h ^ v.to_bits()).next_u64()
        });
        e.objective *= 1.0 + self.sigma * (2.0 * SplitMix64::new(h).next_f64() - 1.0);
        e
    }
    fn name(&self) -> String {
        format!("noisy {}", self.inner.name())
    }
}

/// A problem that fails (like a derailed run) wherever `x[index] > above`.
#[derive(Debug, Clone)]
pub struct Failing<P> {
    /// The problem.
    pub inner: P,
    /// Variable index that triggers the failure.
    pub index: usize,
    /// Threshold.
    pub above: f64,
}

impl<P: Problem> Problem for Failing<P> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if x[self.index] > self.above {
            Evaluation::failure("derailed")
        } else {
            self.inner.evaluate(x)
        }
    }
}

/// A problem whose every evaluation costs `cost` of wall time (busy-waiting, so it behaves like a
/// computation), to measure the optimiser's own overhead against realistic evaluations.
#[derive(Debug, Clone)]
pub struct Costly<P> {
    /// The problem.
    pub inner: P,
    /// Simulated cost of one evaluation.
    pub cost: Duration,
}

impl<P: Problem> Problem for Costly<P> {
    fn variables(&self) -> Vec<DesignVariable> {
        self.inner.variables()
    }
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names()
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let t = Instant::now();
        let e = self.inner.evaluate(x);
        while t.elapsed() < self.cost {
            std::hint::spin_loop();
        }
        e
    }
}
