//! The executor of MAM: runs the [`MamSolver`] state machine to its end, feeding every
//! iteration to the observer and into the [`History`].

use super::{
    History, MamSettings, MamSolver, Observer, OptimError, OptimResult, Optimiser, Problem, Step,
    Termination,
};

/// The multipoint approximation method with its settings.
#[derive(Debug, Clone, Default)]
pub struct Mam {
    /// The settings.
    pub settings: MamSettings,
}

impl Mam {
    /// MAM with the given settings.
    pub fn new(settings: MamSettings) -> Self {
        Self { settings }
    }
}

impl Optimiser for Mam {
    fn name(&self) -> &str {
        "mam"
    }

    fn minimise(
        &self,
        problem: &dyn Problem,
        x0: &[f64],
        observer: &mut dyn Observer,
    ) -> Result<OptimResult, OptimError> {
        let mut solver = MamSolver::init(problem, x0, self.settings.clone())?;
        let mut history = History {
            method: self.name().into(),
            problem: problem.name(),
            variables: solver.vars.clone(),
            constraint_names: problem.constraint_names(),
            settings: Some(self.settings.clone()),
            ..Default::default()
        };
        let termination = loop {
            match solver.next_iter(problem)? {
                Step::Iteration { record, stop } => {
                    observer.observe(&record);
                    history.iterations.push(*record);
                    if let Some(t) = stop {
                        break t;
                    }
                    if observer.stop_requested() {
                        break Termination::Stopped;
                    }
                }
                Step::Stopped(t) => break t,
            }
        };
        history.termination = Some(termination.clone());
        let (x, e) = solver
            .best()
            .map(|(x, e)| (x.to_vec(), e.clone()))
            .ok_or_else(|| OptimError::NoSuccessfulEvaluation("budget too small".into()))?;
        Ok(OptimResult {
            method: self.name().into(),
            feasible: e.is_feasible(self.settings.feasibility_tol),
            best_x: x,
            best: e,
            evaluations: solver.evaluations(),
            iterations: solver.iteration,
            termination,
            history,
        })
    }
}
