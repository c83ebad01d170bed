//! The grinding plan in the design view: the legend over the cross-sections, the measured
//! surface and its hatching in a section, the depth strip under each section (removal below
//! its line, missing material above it, at one full scale for the sections shown, so that a
//! 1 mm removal fills most of it), each section's removed and missing areas, and the plan's
//! totals (volumes and deepest points of the nose and wing rail).

use super::{Role, Theme};
use crate::app::App;
use frogbench_models::geometry::BodyKind;
use frogbench_models::units::{from_mm, to_mm, to_mm2, to_mm3};
use frogbench_study::grinding::GrindSection;
use ratatui::layout::{Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Context, Line as CLine};
use ratatui::widgets::{Block, Cell, Paragraph, Row, Table, Wrap};
use ratatui::Frame;

/// The smallest full scale of the depth strip, m: smaller depths are not magnified beyond it.
const MIN_SCALE: f64 = 0.5e-3;

/// Full scales of the depth strip, mm, smallest first.
const SCALES_MM: [f64; 16] = [
    0.5, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0,
];

/// The depth strip's scale for the sections shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripScale {
    /// Full scale, m: the depth that fills the strip below (or above) its line.
    pub full: f64,
    /// Whether material is missing beyond the tolerance somewhere: the strip then has room
    /// above its line as well.
    pub missing: bool,
    /// Depths up to this (m) are not drawn: the plan's tolerance.
    pub tolerance: f64,
}

/// Depths below this (m) count as zero in the drawing: the workbench plan's tolerance.
fn tolerance() -> f64 {
    crate::app::grind::settings().tolerance
}

/// The scale of the strip for the comparisons `shown`: the smallest of [`SCALES_MM`] that holds
/// the deepest removal and missing material, at least [`MIN_SCALE`].
pub fn strip_scale<'a>(shown: impl Iterator<Item = &'a GrindSection>) -> StripScale {
    let tol = tolerance();
    let (mut deepest, mut missing) = (0.0f64, false);
    for b in shown.flat_map(|g| &g.bodies) {
        deepest = deepest.max(b.max_removal.depth).max(b.max_missing.depth);
        missing |= b.max_missing.depth > tol;
    }
    let need = to_mm(deepest.max(MIN_SCALE));
    let full = from_mm(
        SCALES_MM
            .iter()
            .copied()
            .find(|&s| s >= need - 1e-9)
            .unwrap_or(need),
    );
    StripScale {
        full,
        missing,
        tolerance: tol,
    }
}

/// A length in mm without trailing zeros (`1.25`, `0.5`, `2`).
fn short_mm(v_m: f64) -> String {
    let s = format!("{:.2}", to_mm(v_m));
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The legend line over the sections: which line is which, the colours (and signs) of removal
/// and missing material, the strip's full scale; the longest form that fits `width`.
pub fn legend(frame: &mut Frame, area: Rect, scale: &StripScale, theme: &Theme) {
    let s = short_mm(scale.full);
    let forms: [[&str; 5]; 4] = [
        [
            "─ design (nose, wing)",
            "  ─ measured surface",
            "  ▄ -removed (ground off)",
            "  ▀ +missing (weld)",
            "; strip under each section: depth, full scale",
        ],
        [
            "─ design",
            " ─ measured",
            " ▄ -removed",
            " ▀ +missing",
            "; strip: depth, full scale",
        ],
        [
            "─ design",
            " ─ measured",
            " ▄ -removed",
            " ▀ +missing",
            ", strip",
        ],
        ["─design", " ─measured", " ▄-cut", " ▀+add", ""],
    ];
    let scale_text = |f: &[&str; 5]| {
        if f[4].is_empty() {
            format!(" 0-{s}mm")
        } else {
            format!("{} {s} mm", f[4])
        }
    };
    let len = |f: &[&str; 5]| {
        f[..4].iter().map(|t| t.chars().count()).sum::<usize>() + scale_text(f).chars().count()
    };
    let f = forms
        .iter()
        .find(|f| len(f) <= usize::from(area.width))
        .unwrap_or(&forms[3]);
    let line = Line::from(vec![
        Span::styled(f[0], theme.style(Role::Nose)),
        Span::styled(f[1], theme.style(Role::Mark)),
        Span::styled(f[2], theme.style(Role::Removal)),
        Span::styled(f[3], theme.style(Role::Missing)),
        Span::styled(scale_text(f), theme.style(Role::Dim)),
    ]);
    frame.render_widget(Paragraph::new(line), area);
}

/// Rows of the depth strip in a section whose inside is `inner_rows` high: a quarter of it,
/// 2 to 5 rows (none when fewer than 5 rows are inside).
pub fn strip_rows(inner_rows: u16) -> u16 {
    if inner_rows < 5 {
        0
    } else {
        (inner_rows / 4).clamp(2, 5)
    }
}

/// The section's removed and missing areas (mm2) for its bottom border: per body when it fits
/// `width`, else summed, with fewer decimals last.
pub fn areas_title(g: &GrindSection, width: u16) -> String {
    let of = |k: BodyKind| {
        g.bodies
            .iter()
            .filter(|b| b.kind == k)
            .fold((0.0, 0.0), |a, b| {
                (a.0 + to_mm2(b.removed_area), a.1 + to_mm2(b.missing_area))
            })
    };
    let (n, w) = (of(BodyKind::NoseRail), of(BodyKind::WingRail));
    let all = g.bodies.iter().fold((0.0, 0.0), |a, b| {
        (a.0 + to_mm2(b.removed_area), a.1 + to_mm2(b.missing_area))
    });
    super::fit::first_fitting(
        &[
            format!(
                "nose -{:.1}/+{:.1} wing -{:.1}/+{:.1} mm2",
                n.0, n.1, w.0, w.1
            ),
            format!("-{:.1}/+{:.1} mm2", all.0, all.1),
            format!("-{:.1}/+{:.1}mm2", all.0, all.1),
            format!("-{:.0}/+{:.0}mm2", all.0, all.1),
        ],
        width,
    )
}

/// The depth strip of a section: against y (the section's bounds `yb`, mm), the removal depth
/// hanging below the line and the missing material above it, at `scale`.
pub fn strip(
    frame: &mut Frame,
    area: Rect,
    g: &GrindSection,
    yb: [f64; 2],
    s: &StripScale,
    theme: &Theme,
) {
    let full = to_mm(s.full);
    let top = if s.missing { full } else { 0.0 };
    let canvas = Canvas::default()
        .marker(theme.marker)
        .x_bounds(yb)
        .y_bounds([-full, top])
        .paint(|ctx| {
            let line = theme.color(Role::Dim);
            ctx.draw(&CLine::new(yb[0], 0.0, yb[1], 0.0, line));
            ctx.layer();
            bars(ctx, g, s.tolerance, theme);
        });
    frame.render_widget(canvas, area);
}

/// A bar at every grid point whose depth exceeds the tolerance: down to the removal depth, up
/// to the missing depth (mm).
fn bars(ctx: &mut Context, g: &GrindSection, tol: f64, theme: &Theme) {
    for b in &g.bodies {
        for (i, &d) in b.depth.iter().enumerate() {
            if d.abs() <= tol {
                continue;
            }
            let role = if d > 0.0 {
                Role::Removal
            } else {
                Role::Missing
            };
            let y = to_mm(b.y(i));
            ctx.draw(&CLine::new(y, 0.0, y, -to_mm(d), theme.color(role)));
        }
    }
}

/// The measured surface of a grinding comparison (mm) and its hatching: a vertical stroke every
/// 0.5 mm from the design to the measured surface where they differ by more than the
/// tolerance, in the removal colour where grinding removes material and in the missing colour
/// where material is missing. The design is drawn after it, on top.
pub fn overlay(ctx: &mut Context, g: &GrindSection, theme: &Theme) {
    let tol = tolerance();
    for b in &g.bodies {
        let mm = |i: usize, z: &[f64]| [to_mm(b.y(i)), to_mm(z[i])];
        let every = ((0.5e-3 / b.dy).round() as usize).max(1);
        for i in (0..b.depth.len()).step_by(every) {
            if b.depth[i].abs() <= tol {
                continue;
            }
            let role = if b.depth[i] > 0.0 {
                Role::Removal
            } else {
                Role::Missing
            };
            let (d, m) = (mm(i, &b.z_design), mm(i, &b.z_measured));
            ctx.draw(&CLine::new(d[0], d[1], m[0], m[1], theme.color(role)));
        }
        let on: Vec<[f64; 2]> = (0..b.depth.len())
            .filter(|&i| b.z_measured[i] > b.floor)
            .map(|i| mm(i, &b.z_measured))
            .collect();
        for w in on.windows(2) {
            let c = theme.color(Role::Mark);
            ctx.draw(&CLine::new(w[0][0], w[0][1], w[1][0], w[1][1], c));
        }
    }
}

/// Rows the totals block takes: its border and, with a plan, a header and one row per rail;
/// while reading or after a failure, the message.
pub fn totals_height(app: &App, width: u16) -> u16 {
    let g = &app.grind;
    if g.source.is_empty() {
        return 0;
    }
    if let Some(e) = &g.error {
        let lines = super::fit::wrapped(&e.to_string(), usize::from(width.saturating_sub(2))).1;
        return 2 + lines.min(3);
    }
    match &g.plan {
        Some(p) => 3 + rails(p).count() as u16,
        None => 3,
    }
}

/// The totals of the rails the block lists: the nose and the wing rail.
fn rails(
    p: &frogbench_study::grinding::GrindPlan,
) -> impl Iterator<Item = &frogbench_study::grinding::BodyTotals> {
    p.totals
        .iter()
        .filter(|t| t.kind == BodyKind::NoseRail || t.kind == BodyKind::WingRail)
}

/// The plan's totals: per rail the removed and missing volume (mm3) and the deepest removal
/// and missing material (mm), missing material beyond the tolerance in the bad style; the
/// header abbreviated below 50 columns, with the abbreviations in the title.
pub fn totals(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    if area.height == 0 {
        return;
    }
    let g = &app.grind;
    let inner_w = area.width.saturating_sub(2);
    let wide = inner_w >= 50;
    let title = if wide {
        "Grinding plan against the measured crossing"
    } else {
        "Grind: rem removed, mis missing"
    };
    let block = Block::bordered().title(super::fit::first_fitting(
        &[title.to_string(), "Grind".into()],
        inner_w,
    ));
    let text = if let Some(e) = &g.error {
        Some((format!("grinding plan: {e}"), Role::Bad))
    } else if g.reading {
        Some(("reading the measured crossing".to_string(), Role::Dim))
    } else if g.plan.is_none() {
        Some(("no plan: the design is invalid".to_string(), Role::Dim))
    } else {
        None
    };
    if let Some((t, role)) = text {
        let p = Paragraph::new(t)
            .style(theme.style(role))
            .wrap(Wrap { trim: true })
            .block(block);
        frame.render_widget(p, area);
        return;
    }
    let Some(plan) = &g.plan else {
        return;
    };
    let header: [&str; 5] = if wide {
        ["", "removed mm3", "deepest mm", "missing mm3", "deepest mm"]
    } else {
        ["", "rem mm3", "deep mm", "mis mm3", "deep mm"]
    };
    let tol = plan.settings.tolerance;
    let head = header.map(|h| Cell::from(Line::from(h).right_aligned()));
    let mut rows = vec![Row::new(head.to_vec()).style(theme.style(Role::Dim))];
    for t in rails(plan) {
        let body = if t.kind == BodyKind::NoseRail {
            "nose"
        } else {
            "wing"
        };
        let bad = if t.max_missing.depth > tol {
            theme.style(Role::Bad)
        } else {
            Default::default()
        };
        let num = |v: String| Cell::from(Line::from(v).right_aligned());
        rows.push(Row::new(vec![
            Cell::from(body),
            num(format!("{:.0}", to_mm3(t.removed_volume))),
            num(format!("{:.2}", to_mm(t.max_removal.depth))),
            num(format!("{:.0}", to_mm3(t.missing_volume))).style(bad),
            num(format!("{:.2}", to_mm(t.max_missing.depth))).style(bad),
        ]));
    }
    let w: [u16; 5] = if wide {
        [4, 11, 10, 11, 10]
    } else {
        [4, 7, 7, 7, 7]
    };
    let table = Table::new(rows, w.map(Constraint::Length))
        .column_spacing(1)
        .block(block);
    frame.render_widget(table, area);
}
