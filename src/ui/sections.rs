//! The nose-rail cross-sections at the chosen distances from TP, with the reference design
//! overlaid, the wing rail, and the B-spline control points (or the semi-ellipse axes), the
//! one moved by the selected variable highlighted; tick labels in mm along y (the ends, the
//! running edge) and z (the nominal rail top, the gauge line). With a grinding plan, the
//! measured surface takes the reference design's place, under the design, with a legend over
//! the sections, a depth strip under each and its removed and missing areas in its foot
//! (`ui/grind.rs`).

use super::{grind, Role, Theme};
use crate::app::App;
use frogbench_models::geometry::{
    bspline_control_points, BodyKind, Crossing, CrossingGeometry, ResolvedSection, Zone,
    GAUGE_LINE_DEPTH, MIN_SECTION_RADIUS,
};
use frogbench_models::units::{from_mm, to_mm};
use frogbench_study::grinding::GrindSection;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Color;
use ratatui::widgets::canvas::{Canvas, Context, Line as CLine};
use ratatui::widgets::{Block, Paragraph};
use ratatui::Frame;

/// Depth below the nominal top down to which sections are drawn, mm.
const DEPTH_MM: f64 = 20.0;

/// Draws as many sections side by side as fit (28 columns each; two from 40 columns), under
/// the grinding legend when there is a plan.
pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let n = ((area.width / 28) as usize)
        .max(if area.width >= 40 { 2 } else { 1 })
        .clamp(1, 4);
    let focus = app.section_focus.min(3);
    let shown: Vec<usize> = (0..n).map(|k| (focus + k) % 4).collect();
    let comparisons: Vec<_> = shown
        .iter()
        .filter_map(|&i| app.grind.at_sections.get(i).and_then(|g| g.as_ref()))
        .collect();
    let scale = (!comparisons.is_empty()).then(|| grind::strip_scale(comparisons.into_iter()));
    let mut area = area;
    if let Some(s) = &scale {
        let [legend, rest] =
            Layout::vertical([Constraint::Length(1), Constraint::Min(0)]).areas(area);
        grind::legend(frame, legend, s, theme);
        area = rest;
    }
    let areas = Layout::horizontal(vec![Constraint::Ratio(1, n as u32); n]).split(area);
    for (&i, a) in shown.iter().zip(areas.iter()) {
        // "2/4": which of the four sections this is, when not all are shown.
        let of = (n < 4).then(|| format!(" {}/4", i + 1));
        let g = app.grind.at_sections.get(i).and_then(|g| g.as_ref());
        let grinding = g.zip(scale.as_ref());
        section(frame, *a, app, theme, (app.sections_mm[i], of), grinding);
    }
}

/// Body outlines at `x` (m) in mm, cut at [`DEPTH_MM`]: `(kind, points)`.
fn outlines(c: &dyn CrossingGeometry, x: f64) -> Vec<(BodyKind, Vec<[f64; 2]>)> {
    c.bodies_at(x)
        .into_iter()
        .map(|b| {
            let pts = b.profile.points_mm();
            (
                b.kind,
                pts.into_iter().filter(|p| p[1] > -DEPTH_MM).collect(),
            )
        })
        .collect()
}

/// Which control point (B-spline: P index; semi-ellipse: 0 = b axis, 5 = a axis) the
/// selected field moves.
fn highlighted(key: &str) -> Option<usize> {
    match key.rsplit('.').next()? {
        "h_mm" | "t_mm" | "i" | "ii" | "b1_mm" | "b2_mm" => Some(0),
        "gamma_deg" => Some(2),
        "lambda" => Some(3),
        "a1_mm" | "a2_mm" | "flangeway_mm" => Some(5),
        _ => None,
    }
}

/// Control points in track coordinates (mm) at `x` (m), or the semi-ellipse's centre and
/// axis ends `[centre, b end, a end]`.
fn control_points(c: &Crossing, x: f64) -> Option<Vec<[f64; 2]>> {
    if c.zone(x) != Zone::Nose {
        return None;
    }
    let nose = c.nose_profile(x).ok()?;
    let foot = nose.crossings_at_height(-GAUGE_LINE_DEPTH);
    let (l, r) = (*foot.first()?, *foot.last()?);
    let yc = 0.5 * (l + r);
    let h = c.nose_top(x)? + GAUGE_LINE_DEPTH;
    let rf = 0.5 * c.nose_width(x)?;
    if h <= 0.0 || rf <= 0.0 {
        return None;
    }
    let point_mm = |p: [f64; 2]| [to_mm(yc + p[0]), to_mm(p[1] - GAUGE_LINE_DEPTH)];
    match c.design().section {
        ResolvedSection::BSpline { lambda, tan_gamma } => Some(
            bspline_control_points(h, rf, lambda, tan_gamma)
                .into_iter()
                .map(point_mm)
                .collect(),
        ),
        ResolvedSection::SemiEllipse { .. } => Some(vec![
            point_mm([0.0, 0.0]),
            point_mm([0.0, h]),
            point_mm([rf, 0.0]),
        ]),
    }
}

fn polyline(ctx: &mut Context, pts: &[[f64; 2]], color: Color) {
    for w in pts.windows(2) {
        ctx.draw(&CLine::new(w[0][0], w[0][1], w[1][0], w[1][1], color));
    }
}

/// Tick labels of a cross-section, mm: `(y, z, text)` in data coordinates. Along y (bottom
/// row): the left end, the running edge `0` and the right end; along z (left edge): the
/// nominal rail top `0` and the gauge line `-14`. `cell` is the data size of one character
/// `(along y, along z)`, so that the right-hand label ends inside the frame.
fn ticks(yb: [f64; 2], zb: [f64; 2], cell: (f64, f64)) -> Vec<(f64, f64, String)> {
    let right = format!("{:.0}mm", yb[1]);
    let mut v = vec![
        (yb[0], zb[0], format!("{:.0}", yb[0])),
        (yb[1] - cell.0 * right.len() as f64, zb[0], right),
    ];
    if yb[0] + 4.0 * cell.0 < 0.0 && 0.0 < yb[1] - 8.0 * cell.0 {
        v.push((0.0, zb[0], "0".into()));
    }
    let gauge = -to_mm(GAUGE_LINE_DEPTH);
    for (z, t) in [(0.0, "0"), (gauge, "-14")] {
        if zb[0] + cell.1 < z && z <= zb[1] {
            v.push((yb[0], z, t.to_string()));
        }
    }
    v
}

/// The section at `at` (mm from TP, and which of the four it is), with its grinding comparison
/// and the strip's scale when there is a plan.
fn section(
    frame: &mut Frame,
    area: Rect,
    app: &App,
    theme: &Theme,
    at: (f64, Option<String>),
    grind: Option<(&GrindSection, &grind::StripScale)>,
) {
    let (x_mm, of) = at;
    let x = from_mm(x_mm);
    let Some(c) = app
        .crossing
        .as_deref()
        .or(app.reference_crossing.as_deref())
    else {
        frame.render_widget(Paragraph::new("no geometry").block(Block::bordered()), area);
        return;
    };
    let current = outlines(c, x);
    // With a grinding comparison the measured surface takes the reference design's place.
    let reference = app
        .reference_crossing
        .as_deref()
        .filter(|_| grind.is_none())
        .map(|r| outlines(r, x));
    let ctrl = app.crossing.as_deref().and_then(|c| control_points(c, x));
    let sel = app.selected_field().and_then(|f| highlighted(f.key));
    let all = current
        .iter()
        .chain(reference.iter().flatten())
        .flat_map(|(_, p)| p.iter());
    let (mut y0, mut y1, mut z1) = (f64::INFINITY, f64::NEG_INFINITY, -DEPTH_MM);
    for p in all {
        y0 = y0.min(p[0]);
        y1 = y1.max(p[0]);
        z1 = z1.max(p[1]);
    }
    if !y0.is_finite() {
        (y0, y1) = (-40.0, 40.0);
    }
    // Wide enough to show the nose and the wing rail's running side, not its field side.
    let wing_edge = current
        .iter()
        .filter(|(k, _)| *k == BodyKind::WingRail)
        .flat_map(|(_, p)| p.iter().map(|q| q[0]))
        .fold(f64::INFINITY, f64::min);
    if wing_edge.is_finite() {
        // The wing rail's running side is what the wheel meets; its field side is not shown.
        y1 = y1.min(wing_edge + 20.0);
    }
    let vdbwn = c
        .vdbwn(x)
        .map_or(String::new(), |v| format!(" VDBWN {:.1}", to_mm(v)));
    // The nose's smallest radius of curvature in the contact band, flagged below the
    // threshold of docs/geometry.md section 4.
    let radius = c
        .nose_sharpness(x)
        .filter(|s| s.radius.is_finite())
        .map_or(String::new(), |s| {
            let sharp = if s.radius < MIN_SECTION_RADIUS {
                " SHARP"
            } else {
                ""
            };
            format!(" R {:.1}{sharp}", to_mm(s.radius))
        });
    let keys = of.unwrap_or_default();
    let measured = if app.session.profiles.measured_crossing.is_empty() {
        ""
    } else {
        " (design drawn; the measured crossing is simulated)"
    };
    let title = super::fit::first_fitting(
        &[
            format!("x {x_mm:.0} mm{vdbwn}{radius}{keys}{measured}"),
            format!("x {x_mm:.0} mm{vdbwn}{radius}{keys}"),
            format!("x {x_mm:.0}{vdbwn}{radius}{keys}"),
            format!("x {x_mm:.0}{vdbwn}"),
            format!("x {x_mm:.0} mm"),
        ],
        area.width.saturating_sub(2),
    );
    let marker = theme.marker;
    let (yb, zb) = ([y0 - 2.0, y1 + 2.0], [-DEPTH_MM, z1 + 4.0]);
    let mut block = Block::bordered().title(title);
    let inner = block.inner(area);
    let strip_rows = grind.map_or(0, |_| grind::strip_rows(inner.height));
    if let Some((g, _)) = grind {
        block = block.title_bottom(grind::areas_title(g, inner.width));
    }
    let [plot, strip] =
        Layout::vertical([Constraint::Min(0), Constraint::Length(strip_rows)]).areas(inner);
    frame.render_widget(block, area);
    if let Some((g, s)) = grind.filter(|_| strip_rows > 0) {
        grind::strip(frame, strip, g, yb, s, theme);
    }
    let cols = f64::from(plot.width.max(1));
    let rows = f64::from(plot.height.max(1));
    let cell = ((yb[1] - yb[0]) / cols, (zb[1] - zb[0]) / rows);
    let tick_labels = ticks(yb, zb, cell);
    let canvas = Canvas::default()
        .marker(marker)
        .x_bounds(yb)
        .y_bounds(zb)
        .paint(|ctx| {
            for (_, pts) in reference.iter().flatten() {
                polyline(ctx, pts, theme.color(Role::Reference));
            }
            // The measured surface under the design, so that the design's line stays whole.
            if let Some((g, _)) = grind {
                grind::overlay(ctx, g, theme);
            }
            ctx.layer();
            for (kind, pts) in &current {
                let role = if *kind == BodyKind::WingRail {
                    Role::Wing
                } else {
                    Role::Nose
                };
                polyline(ctx, pts, theme.color(role));
            }
            if let Some(cp) = &ctrl {
                ctx.layer();
                if cp.len() == 6 {
                    polyline(ctx, cp, theme.color(Role::Control));
                } else {
                    for end in &cp[1..] {
                        polyline(ctx, &[cp[0], *end], theme.color(Role::Control));
                    }
                }
                let chosen = |i: usize| match (cp.len(), sel) {
                    (6, Some(s)) => s == i,
                    (3, Some(0)) => i == 1,
                    (3, Some(5)) => i == 2,
                    _ => false,
                };
                // The selected point last, so that no neighbour hides it.
                let order = (0..cp.len())
                    .filter(|&i| !chosen(i))
                    .chain((0..cp.len()).filter(|&i| chosen(i)));
                for i in order {
                    let (role, text) = if chosen(i) {
                        (Role::Selected, "@")
                    } else {
                        (Role::Control, "o")
                    };
                    ctx.print(
                        cp[i][0],
                        cp[i][1],
                        ratatui::text::Span::styled(text, theme.style(role)),
                    );
                }
            }
            ctx.layer();
            for (y, z, t) in &tick_labels {
                ctx.print(
                    *y,
                    *z,
                    ratatui::text::Span::styled(t.clone(), theme.style(Role::Dim)),
                );
            }
            // On the top row, clear of the tick labels.
            let label_y = zb[1] - cell.1 * 0.5;
            ctx.print(
                y0,
                label_y,
                ratatui::text::Span::styled("nose", theme.style(Role::Nose)),
            );
            if wing_edge.is_finite() {
                ctx.print(
                    wing_edge,
                    label_y,
                    ratatui::text::Span::styled("wing", theme.style(Role::Wing)),
                );
            }
        });
    frame.render_widget(canvas, plot);
}
