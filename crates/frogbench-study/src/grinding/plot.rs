//! The SVG of a grinding plan: the removed and missing areas along the crossing per body, and
//! cross-sections with the design, the measured surface and the removal (red) and missing
//! material (blue) shaded between them. Axes in mm.

use super::{GrindPlan, SectionBody};
use crate::geometry::BodyKind;
use crate::plot::{colour, document, text, Axis, Frame, Stroke};
use frogbench_models::units::{to_mm, to_mm2, to_mm3};

/// Fill of the removal.
const REMOVAL: &str = "#d62728";
/// Fill of the missing material.
const MISSING: &str = "#1f77b4";

fn label(kind: BodyKind) -> &'static str {
    match kind {
        BodyKind::NoseRail => "nose",
        BodyKind::WingRail => "wing",
        BodyKind::ClosureRail => "closure rail",
        BodyKind::PlainRail => "plain rail",
    }
}

/// The plan's SVG: the areas along x, then one cross-section panel per position of `at` (m;
/// the nearest section of the plan is drawn).
pub fn plan_svg(plan: &GrindPlan, title: &str, at: &[f64]) -> String {
    let width = 980.0;
    let fw = width - 90.0;
    let mut body = String::new();
    let xs: Vec<f64> = plan.sections.iter().map(|s| to_mm(s.x)).collect();
    let xr = (
        xs.first().copied().unwrap_or(0.0),
        xs.last()
            .copied()
            .unwrap_or(1.0)
            .max(xs.first().copied().unwrap_or(0.0) + 1.0),
    );
    let amax = plan
        .sections
        .iter()
        .flat_map(|s| &s.bodies)
        .map(|b| to_mm2(b.removed_area.max(b.missing_area)))
        .fold(0.0f64, f64::max)
        .max(0.1);
    let f = Frame::new(70.0, 40.0, (fw, 220.0), xr, (0.0, 1.05 * amax)).clipped(0);
    f.axes(
        &mut body,
        Axis::nice("x from TP [mm]", xr),
        Axis::nice("area per section [mm2]", (0.0, amax)),
    );
    let mut row = 0;
    for t in &plan.totals {
        for (missing, fill) in [(false, REMOVAL), (true, MISSING)] {
            let pts: Vec<[f64; 2]> = plan
                .sections
                .iter()
                .filter_map(|s| {
                    let b = s.bodies.iter().find(|b| b.kind == t.kind)?;
                    let a = if missing {
                        b.missing_area
                    } else {
                        b.removed_area
                    };
                    Some([to_mm(s.x), to_mm2(a)])
                })
                .collect();
            let dash = if t.kind == BodyKind::NoseRail {
                ""
            } else {
                Stroke::DASHED
            };
            let stroke = Stroke::new(fill, 1.6, dash);
            f.line(&mut body, &pts, &stroke);
            let what = if missing { "missing" } else { "removed" };
            f.legend(
                &mut body,
                row,
                &format!(
                    "{} {what}: {:.1} mm3",
                    label(t.kind),
                    to_mm3(if missing {
                        t.missing_volume
                    } else {
                        t.removed_volume
                    })
                ),
                &stroke,
            );
            row += 1;
        }
    }
    let mut top = 40.0 + 220.0 + 60.0;
    for (i, &x) in at.iter().enumerate() {
        let Some(sec) = plan.section_near(x) else {
            continue;
        };
        for b in &sec.bodies {
            top += section_panel(&mut body, b, sec.x, top, fw, i * 8 + 1 + b.kind as usize) + 55.0;
        }
    }
    document(width, top, title, &body)
}

/// One body's cross-section at `x` (m) at `top` px; returns its height in px.
fn section_panel(out: &mut String, b: &SectionBody, x: f64, top: f64, fw: f64, clip: usize) -> f64 {
    let n = b.depth.len();
    let y = |i: usize| to_mm(b.y(i));
    let zmax = to_mm(
        b.z_design
            .iter()
            .chain(&b.z_measured)
            .fold(f64::NEG_INFINITY, |a, z| a.max(*z)),
    );
    let zr = (to_mm(b.floor) - 1.0, zmax + 1.0);
    let yr = (y(0) - 1.0, y(n.saturating_sub(1)) + 1.0);
    let fh = (fw * (zr.1 - zr.0) / (yr.1 - yr.0)).clamp(120.0, 320.0);
    let f = Frame::new(70.0, top, (fw, fh), yr, zr).clipped(clip);
    f.axes(out, Axis::nice("y [mm]", yr), Axis::nice("z [mm]", zr));
    // Shading: each run of one sign, between the two surfaces.
    let mut i = 0;
    while i < n {
        let sign = b.z_measured[i] > b.z_design[i];
        let below = b.z_measured[i] < b.z_design[i];
        if !sign && !below {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < n && (b.z_measured[j] > b.z_design[j]) == sign && b.z_measured[j] != b.z_design[j]
        {
            j += 1;
        }
        let mut poly: Vec<[f64; 2]> = (i..j).map(|k| [y(k), to_mm(b.z_measured[k])]).collect();
        poly.extend((i..j).rev().map(|k| [y(k), to_mm(b.z_design[k])]));
        f.area(out, &poly, if sign { REMOVAL } else { MISSING }, 0.45);
        i = j;
    }
    let line = |z: &[f64]| -> Vec<[f64; 2]> { (0..n).map(|k| [y(k), to_mm(z[k])]).collect() };
    let design = Stroke::new(colour(0), 1.4, "");
    let measured = Stroke::new(colour(1), 1.4, Stroke::DASHED);
    f.line(out, &line(&b.z_design), &design);
    f.line(out, &line(&b.z_measured), &measured);
    f.legend(out, 0, "design", &design);
    f.legend(out, 1, "measured", &measured);
    text(
        out,
        f.left + f.width - 8.0,
        f.top + 16.0,
        &format!(
            "{} at x = {:.0} mm: removed {:.2} mm2 (deepest {:.3} mm), missing {:.2} mm2 (deepest {:.3} mm)",
            label(b.kind),
            to_mm(x),
            to_mm2(b.removed_area),
            to_mm(b.max_removal.depth),
            to_mm2(b.missing_area),
            to_mm(b.max_missing.depth)
        ),
        12.0,
        "end",
    );
    fh
}
