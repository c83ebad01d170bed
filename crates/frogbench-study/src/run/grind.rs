//! The grinding plan of a session: its parametric design ([`inputs::design_crossing`]) against
//! the measured crossing it starts from ([`inputs::grind_from`]), and the plan's files (the CSV
//! of every grid point, the SVG), the same for `frogbench grind` and the workbench's export.
//! The fit of the design to that crossing is an optimisation problem:
//! `problems::grind_fit`.

use super::inputs::{self, MeasuredSetReport};
use crate::geometry::MeasuredCrossing;
use crate::geometry::{Crossing, GeometryError};
use crate::grinding::{grinding_plan, plan_svg, GrindPlan, GrindSettings};
use crate::session::{Session, SessionError};
use frogbench_models::units::to_mm;
use std::fmt::Write;
use std::path::Path;
use thiserror::Error;

/// Why a grinding plan could not be made; every variant is bad input.
#[derive(Debug, Error)]
pub enum GrindError {
    /// The session, its design or its measured crossing.
    #[error(transparent)]
    Session(#[from] SessionError),
    /// The plan's settings or the two crossings' ranges.
    #[error(transparent)]
    Plan(#[from] GeometryError),
}

/// The two crossings of a plan and what was read for the measured one.
#[derive(Debug, Clone)]
pub struct GrindInputs {
    /// The session's parametric design.
    pub design: Crossing,
    /// The measured crossing.
    pub measured: MeasuredCrossing,
    /// What was detected per slice set.
    pub reports: Vec<MeasuredSetReport>,
}

impl GrindInputs {
    /// The design of `s` against its measured crossing (`profiles.grind_from`, else
    /// `profiles.measured_crossing`); relative paths from `base`.
    pub fn load(s: &Session, base: &Path) -> Result<GrindInputs, GrindError> {
        let (measured, reports) = inputs::grind_from(s, base)?;
        Ok(GrindInputs {
            design: inputs::design_crossing(s)?,
            measured,
            reports,
        })
    }

    /// The plan with `settings`.
    pub fn plan(&self, settings: &GrindSettings) -> Result<GrindPlan, GrindError> {
        Ok(grinding_plan(&self.design, &self.measured, settings)?)
    }
}

/// The sections the plan's SVG draws across, m from TP.
pub const SVG_SECTIONS: [f64; 3] = [0.2, 0.3, 0.5];

/// The plan's CSV: one row per grid point, `x_mm,body,y_mm,z_design_mm,z_measured_mm,depth_mm`
/// (lengths in mm; the depth positive where grinding removes material).
pub fn plan_csv(plan: &GrindPlan) -> String {
    let mut out = String::from("x_mm,body,y_mm,z_design_mm,z_measured_mm,depth_mm\n");
    for s in &plan.sections {
        for b in &s.bodies {
            let tag = serde_json::to_value(b.kind)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default();
            for i in 0..b.depth.len() {
                let _ = writeln!(
                    out,
                    "{:.3},{tag},{:.3},{:.4},{:.4},{:.4}",
                    to_mm(s.x),
                    to_mm(b.y(i)),
                    to_mm(b.z_design[i]),
                    to_mm(b.z_measured[i]),
                    to_mm(b.depth[i])
                );
            }
        }
    }
    out
}

/// The plan's SVG for the design named `design`: the areas along x, then the sections at
/// [`SVG_SECTIONS`].
pub fn plan_svg_text(plan: &GrindPlan, design: &str) -> String {
    plan_svg(plan, &format!("Grinding plan: {design}"), &SVG_SECTIONS)
}
