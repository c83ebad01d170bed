//! The two-level full factorial of Paper D 8 (Table D-4) on the moving-track model: 16
//! passages over four factors,
//!
//! - x1, cross-sectional shape of the nose: lambda = 1/3 (-) or 1/2 (+);
//! - x2, longitudinal height profile of the nose: as designed (-) or raised by 2 mm at the
//!   control sections II, III and V (+; Paper D's "h = 2", Figure D-16);
//! - x3, track alignment: ideal (-) or the lateral irregularity irr_2 (+);
//! - x4, wheel profile: new S1002 (-) or HIT (+; the measured stand-in of
//!   [`super::passage::WORN_WHEEL_FILE`]);
//!
//! and the responses of Figure D-26 and eq. 9: the accumulated (KS) contact pressure, the
//! accumulated (KS) energy dissipation T-gamma, the impact location, and the combined response
//! `0.5 R1 / mean(R1) + 0.5 R2 / mean(R2)` of pressure and energy dissipation.

use super::nose::{NoseDesign, NoseFamily};
use super::passage::{Case, CaseSet, WheelCase};
use super::ProblemError;
use crate::design::{CrossingDesign, NoseSection};
use crate::optim::{combined_response, DoeAnalysis, DoeFactor, FullFactorial};
use crate::session::Session;
use frogbench_models::units::to_mm;
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

/// The nose raise of factor x2 at "+", m (Paper D Table D-4: h = 2 mm).
pub const RAISE: f64 = 2e-3;

/// One response of the DOE: its values per run and their analysis.
#[derive(Debug, Clone)]
pub struct DoeResponse {
    /// Name ("ks_pressure").
    pub name: String,
    /// SI unit of the values ("Pa", "N", "m", "" for the combined response).
    pub unit: String,
    /// One value per run, in run order.
    pub values: Vec<f64>,
    /// Mean, main effects (mean and effects plots) and interactions.
    pub analysis: DoeAnalysis,
}

/// The DOE of Paper D 8 on a session's B-spline design.
#[derive(Debug, Clone)]
pub struct ModelDoe {
    /// The factors.
    pub design: FullFactorial,
    /// The runs (levels -1/+1 per factor, factor 1 fastest).
    pub runs: Vec<Vec<i8>>,
    /// The responses: ks_pressure, ks_t_gamma, impact_x, combined.
    pub responses: Vec<DoeResponse>,
}

fn factor(name: &str, low: &str, high: &str) -> DoeFactor {
    DoeFactor {
        name: name.into(),
        low: low.into(),
        high: high.into(),
    }
}

/// The design of run `levels` from the base design (its lambda replaced, its nose raised).
fn run_design(base: &CrossingDesign, levels: &[i8]) -> CrossingDesign {
    let mut d = base.clone();
    if let NoseSection::BSpline {
        ref mut lambda,
        ref mut h_mm,
        ..
    } = d.nose
    {
        *lambda = if levels[0] > 0 { 0.5 } else { 1.0 / 3.0 };
        if levels[1] > 0 {
            *h_mm += to_mm(RAISE);
            let ii = d.nose_height_mm.ii.unwrap_or(4.0);
            d.nose_height_mm.ii = Some(ii + to_mm(RAISE));
        }
    }
    d
}

/// Runs the Paper D 8 DOE on `session`'s B-spline design (or its B-spline reference): the 16
/// passages in parallel, then the analysis of every response.
pub fn paper_d_doe(session: &Session, base: &Path) -> Result<ModelDoe, ProblemError> {
    match paper_d_doe_until(session, base, &AtomicBool::new(false))? {
        DoeOutcome::Complete(d) => Ok(d),
        DoeOutcome::Interrupted { .. } => Err(ProblemError::Reference(
            "the DOE stopped without a cancel request".into(),
        )),
    }
}

/// A DOE run to its end or stopped by its cancel flag.
#[derive(Debug, Clone)]
pub enum DoeOutcome {
    /// All 16 runs and the analysis.
    Complete(ModelDoe),
    /// The cancel flag was set: the runs done so far (levels) and their responses
    /// `[ks_pressure (Pa), ks_t_gamma (N), impact_x (m)]`, without the analysis (a full
    /// factorial needs every run).
    Interrupted {
        /// The factorial.
        design: FullFactorial,
        /// The runs done, in run order.
        runs: Vec<Vec<i8>>,
        /// Their responses.
        values: Vec<[f64; 3]>,
    },
}

/// [`paper_d_doe`], polling `cancel` between batches of as many runs as there are worker
/// threads: once it is set, no new batch starts and the runs done so far are returned.
pub fn paper_d_doe_until(
    session: &Session,
    base: &Path,
    cancel: &AtomicBool,
) -> Result<DoeOutcome, ProblemError> {
    let nose = NoseDesign::from_session(session, NoseFamily::BSpline)?;
    let base_design = nose.design(&nose.reference_point())?;
    let design = FullFactorial::new(vec![
        factor("x1", "lambda = 1/3", "lambda = 1/2"),
        factor("x2", "nose as designed", "nose raised 2 mm"),
        factor("x3", "ideal alignment", "irr_2"),
        factor("x4", "S1002", "HIT"),
    ])
    .map_err(|e| ProblemError::Input(e.to_string()))?;
    let alignments = ["ideal".to_string(), "irr_2".to_string()];
    let cases = CaseSet::new(
        session,
        base,
        vec![WheelCase::s1002()?, WheelCase::hit()?],
        &alignments,
        [0.5, 0.5],
        &base_design,
        None,
    )?;
    let runs = design.runs();
    let run = |r: &Vec<i8>| -> Result<[f64; 3], ProblemError> {
        let d = run_design(&base_design, r);
        let wheel = usize::from(r[3] > 0);
        let al = &alignments[usize::from(r[2] > 0)];
        let keep = |c: &Case| c.wheel == wheel && &c.alignment == al;
        let res = cases.run(&d, &keep).into_iter().flatten().next();
        let what = || format!("DOE run {r:?}");
        let res = res
            .ok_or_else(|| ProblemError::Reference(format!("{}: no passage", what())))?
            .map_err(|e| ProblemError::Reference(format!("{}: {e}", what())))?;
        let i = &res.indices;
        let x = i.impact.map_or(f64::NAN, |p| p.0);
        Ok([i.ks_pressure, i.ks_t_gamma, x])
    };
    let batch = rayon::current_num_threads().max(1);
    let mut results: Vec<Result<[f64; 3], ProblemError>> = Vec::with_capacity(runs.len());
    for chunk in runs.chunks(batch) {
        if cancel.load(Ordering::Relaxed) {
            let done = results.into_iter().collect::<Result<Vec<_>, _>>()?;
            return Ok(DoeOutcome::Interrupted {
                design,
                runs: runs[..done.len()].to_vec(),
                values: done,
            });
        }
        results.extend(chunk.par_iter().map(run).collect::<Vec<_>>());
    }
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); 3];
    for (r, res) in runs.iter().zip(results) {
        let v = res?;
        if v[2].is_nan() {
            return Err(ProblemError::Reference(format!(
                "DOE run {r:?}: no impact on the nose"
            )));
        }
        for k in 0..3 {
            values[k].push(v[k]);
        }
    }
    let combined = combined_response(&values[..2], &[0.5, 0.5])
        .map_err(|e| ProblemError::Reference(e.to_string()))?;
    values.push(combined);
    let names = [
        ("ks_pressure", "Pa"),
        ("ks_t_gamma", "N"),
        ("impact_x", "m"),
        ("combined", ""),
    ];
    let mut responses = Vec::new();
    for ((name, unit), v) in names.iter().zip(values) {
        let analysis = design
            .analyse(&v)
            .map_err(|e| ProblemError::Reference(format!("{name}: {e}")))?;
        responses.push(DoeResponse {
            name: name.to_string(),
            unit: unit.to_string(),
            values: v,
            analysis,
        });
    }
    Ok(DoeOutcome::Complete(ModelDoe {
        design,
        runs,
        responses,
    }))
}
