//! The track view: the moving-track settings as editable fields (left, top), the FE track
//! model's results against the unedited case (left, bottom), the crossing panel's sleepers as
//! an editable table and bar charts of pad stiffness and USP modulus per sleeper (right).

use super::design::fields_table;
use super::{Role, Theme};
use crate::app::{fe, App, RunStatus, SleeperCell, SleeperColumn, View};
use frogbench_models::units::{to_kn, to_ms};
use frogbench_study::run::fe::{fe_constraints, FePanel};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{
    Bar, BarChart, BarGroup, Block, Cell, Paragraph, Row, Table, TableState, Wrap,
};
use ratatui::Frame;

/// The FE run state as text: "FE: running...", "FE: done in N ms", "FE: FAILED: why".
pub fn fe_run_text(app: &App) -> (String, Role) {
    match &app.fe.run {
        RunStatus::Idle => ("FE track: not run yet".into(), Role::Dim),
        RunStatus::Running { .. } => ("FE track: running...".into(), Role::Mark),
        RunStatus::Done { ms } => (format!("FE track: done in {ms} ms"), Role::Good),
        RunStatus::Failed { why } => (format!("FE track: FAILED: {why}"), Role::Bad),
    }
}

/// The track view.
pub fn draw_track(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    // Narrow (80 columns): the sleeper table keeps the 40 columns it needs, the results the
    // rest.
    let split = if area.width < 100 {
        [Constraint::Min(0), Constraint::Length(40)]
    } else {
        [Constraint::Percentage(45), Constraint::Percentage(55)]
    };
    let [left, right] = Layout::horizontal(split).areas(area);
    let n = app.fields().len() as u16 + 2;
    let [fields, results] =
        Layout::vertical([Constraint::Length(n), Constraint::Min(0)]).areas(left);
    fields_table(frame, fields, app, theme, "Moving track (uniform), vehicle");
    fe_results(frame, results, app, theme);
    match &app.fe.panel {
        Ok(panel) => {
            let h = (panel.sleepers.len() as u16 + 3).min(right.height.saturating_sub(6));
            let [table, bars] =
                Layout::vertical([Constraint::Length(h), Constraint::Min(0)]).areas(right);
            sleeper_table(frame, table, app, panel, theme);
            bar_charts(frame, bars, app, panel, theme);
        }
        Err(why) => frame.render_widget(
            Paragraph::new(format!("FE case cannot be read: {why}"))
                .style(theme.style(Role::Bad))
                .wrap(Wrap { trim: true })
                .block(Block::bordered().title("FE track model: sleepers")),
            right,
        ),
    }
}

fn value_text(v: Option<f64>) -> String {
    v.map_or("-".into(), crate::app::num::eng)
}

fn sleeper_table(frame: &mut Frame, area: Rect, app: &App, panel: &FePanel, theme: &Theme) {
    let fields = app.fields().len();
    let selected_row = app
        .selected
        .checked_sub(fields)
        .filter(|_| app.view == View::Track);
    let col = app.fe.column;
    let head = |c: SleeperColumn, text: &'static str| {
        if c == col {
            Cell::from(format!("[{text}]")).style(theme.style(Role::Selected))
        } else {
            Cell::from(text)
        }
    };
    let header = Row::new(vec![
        Cell::from("#"),
        Cell::from("x mm"),
        head(SleeperColumn::Pad, "pad"),
        head(SleeperColumn::Usp, "USP"),
        Cell::from("rail cm2/cm4"),
    ])
    .style(theme.style(Role::Dim));
    let rows: Vec<Row> = panel
        .sleepers
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let cell = |column| {
                let c = SleeperCell {
                    sleeper: s.number,
                    column,
                };
                let v = fe::cell_value(&app.session, panel, c);
                let base = match column {
                    SleeperColumn::Pad => Some(s.pad_mn_per_m),
                    SleeperColumn::Usp => s.usp_mn_per_m3,
                };
                let edited = v != base;
                let text = format!("{}{}", value_text(v), if edited { "*" } else { "" });
                let mut style = if edited {
                    theme.style(Role::Nose)
                } else {
                    Style::default()
                };
                if selected_row == Some(i) && column == col {
                    style = theme.style(Role::Selected);
                }
                Cell::from(text).style(style)
            };
            Row::new(vec![
                Cell::from(format!("{}", s.number)),
                Cell::from(format!("{:.0}", s.x_mm)),
                cell(SleeperColumn::Pad),
                cell(SleeperColumn::Usp),
                Cell::from(format!("{:.0}/{:.0}", s.rail_area_cm2, s.rail_inertia_cm4)),
            ])
        })
        .collect();
    let title = "Sleepers: pad MN/m, USP MN/m3, *edited";
    let table = Table::new(
        rows,
        [
            Constraint::Length(2),
            Constraint::Length(5),
            Constraint::Length(7),
            Constraint::Length(7),
            Constraint::Min(8),
        ],
    )
    .header(header)
    .block(Block::bordered().title(title))
    .row_highlight_style(theme.highlight())
    .highlight_symbol(">");
    let mut state = TableState::default().with_selected(selected_row);
    frame.render_stateful_widget(table, area, &mut state);
    super::hits::targets(
        area,
        1,
        state.offset(),
        panel.sleepers.len(),
        fields,
        View::Track,
    );
}

fn bar_charts(frame: &mut Frame, area: Rect, app: &App, panel: &FePanel, theme: &Theme) {
    if area.height < 4 {
        return;
    }
    let values = |column| -> Vec<u64> {
        panel
            .sleepers
            .iter()
            .map(|s| {
                let c = SleeperCell {
                    sleeper: s.number,
                    column,
                };
                fe::cell_value(&app.session, panel, c).map_or(0, |v| v.round().max(0.0) as u64)
            })
            .collect()
    };
    let any_usp = values(SleeperColumn::Usp).iter().any(|v| *v > 0);
    // Both charts from 6 rows (80x24 included), the USP one saying when there is none.
    let [pad, usp] = if area.height >= 6 {
        Layout::vertical([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(area)
    } else {
        [area, Rect::default()]
    };
    let mut chart = |column: SleeperColumn, role: Role, title: String, r: Rect| {
        let bars: Vec<Bar> = values(column)
            .into_iter()
            .zip(&panel.sleepers)
            .map(|(v, s)| {
                Bar::default()
                    .value(v)
                    .label(Line::from(format!("{}", s.number)))
                    .text_value(String::new())
                    .style(theme.style(role))
            })
            .collect();
        let w = (r.width.saturating_sub(2) / panel.sleepers.len().max(1) as u16)
            .saturating_sub(1)
            .clamp(1, 6);
        let chart = BarChart::default()
            .block(Block::bordered().title(title))
            .data(BarGroup::default().bars(&bars))
            .bar_width(w)
            .bar_gap(1);
        frame.render_widget(chart, r);
    };
    let max = |column| {
        let top = panel
            .sleepers
            .iter()
            .filter_map(|s| {
                let c = SleeperCell {
                    sleeper: s.number,
                    column,
                };
                fe::cell_value(&app.session, panel, c)
            })
            .fold(f64::NEG_INFINITY, f64::max);
        crate::app::num::eng(top)
    };
    chart(
        SleeperColumn::Pad,
        Role::Wing,
        super::fit::first_fitting(
            &[
                format!(
                    "pad stiffness per sleeper (max {} MN/m)",
                    max(SleeperColumn::Pad)
                ),
                format!("pad stiffness (max {} MN/m)", max(SleeperColumn::Pad)),
            ],
            pad.width.saturating_sub(2),
        ),
        pad,
    );
    if usp.height > 0 {
        chart(
            SleeperColumn::Usp,
            Role::Nose,
            if any_usp {
                format!("USP modulus (max {} MN/m3)", max(SleeperColumn::Usp))
            } else {
                "USP modulus: no USP on these sleepers".into()
            },
            usp,
        );
    }
}

fn fe_results(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let stale = app.fe.is_stale() || matches!(app.fe.run, RunStatus::Failed { .. });
    let r = app.fe.result.as_ref().map(|(_, r)| r.as_ref());
    let reference = app.fe.reference.as_deref();
    let cons = r.map(fe_constraints);
    let violated = cons
        .as_ref()
        .map_or(0, |c| c.iter().filter(|(_, g)| *g > 1.0).count());
    let mut title = Vec::new();
    if stale && r.is_some() {
        title.push(Span::styled("STALE ", theme.style(Role::Bad)));
    }
    if violated > 0 {
        title.push(Span::styled(
            format!("{violated} VIOLATED "),
            theme.style(Role::Bad),
        ));
    }
    title.push(Span::raw("FE track vs unedited case"));
    let mut block = Block::bordered().title(Line::from(title));
    if let Ok(panel) = &app.fe.panel {
        // The wheel input on the bottom border: there at every size.
        block = block.title_bottom(format!("w: {}", panel.wheel_label(&app.session)));
    }
    let mut inner = block.inner(area);
    frame.render_widget(block, area);
    if let RunStatus::Failed { why } = &app.fe.run {
        let lines = (why.len() as u16 + 8) / inner.width.max(1) + 1;
        let [e, rest] =
            Layout::vertical([Constraint::Length(lines.min(3)), Constraint::Min(0)]).areas(inner);
        frame.render_widget(
            Paragraph::new(format!("FAILED: {why}"))
                .style(theme.style(Role::Bad))
                .wrap(Wrap { trim: true }),
            e,
        );
        inner = rest;
    }
    let Some(r) = r else {
        frame.render_widget(
            Paragraph::new(fe_run_text(app).0).style(theme.style(Role::Dim)),
            inner,
        );
        return;
    };
    let dim = |s: Style| if stale { theme.style(Role::Dim) } else { s };
    let force = |name: &str, v: f64, rf: Option<f64>| {
        Row::new(vec![
            format!("{name} kN"),
            format!("{v:.1}"),
            rf.map_or("-".into(), |x| format!("{x:.1}")),
            rf.map_or("-".into(), |x| format!("{:+.1}", v - x)),
        ])
        .style(dim(Style::default()))
    };
    let mut rows = vec![
        Row::new(vec!["", "value", "ref", "change"]).style(theme.style(Role::Dim)),
        force("P1", to_kn(r.p1), reference.map(|x| to_kn(x.p1))),
        force("P2", to_kn(r.p2), reference.map(|x| to_kn(x.p2))),
        force("Fbl", to_kn(r.fbl), reference.map(|x| to_kn(x.fbl))),
        force("Fsl", to_kn(r.fsl), reference.map(|x| to_kn(x.fsl))),
    ];
    let refs = reference.map(fe_constraints);
    // Narrow (80x24): no reference column (the change is against it), names wrapped.
    let narrow = inner.width < 44;
    let w = if narrow {
        inner.width.saturating_sub(16).max(8)
    } else {
        inner.width.saturating_sub(23).max(8)
    };
    let mut constraint_rows = Vec::new();
    let mut constraint_height = 0u16;
    for (k, (name, g)) in fe_constraints(r).into_iter().enumerate() {
        let (status, role) = if g <= 1.0 {
            ("ok", Role::Good)
        } else {
            ("VIOLATED", Role::Bad)
        };
        let (label, h) = super::fit::wrapped(&format!("g {name}"), usize::from(w));
        constraint_height += h;
        constraint_rows.push(
            Row::new(vec![
                Cell::from(label),
                Cell::from(format!("{g:.2}")),
                Cell::from(refs.map_or("-".into(), |c| format!("{:.2}", c[k].1))),
                Cell::from(status).style(theme.style(role)),
            ])
            .height(h),
        );
    }
    // The contact loss when there is room for it beside every constraint (header, four
    // forces, the objective and the constraints first).
    let loss_row = rows.len() as u16 + 2 + constraint_height <= inner.height;
    rows.extend(loss_row.then(|| {
        Row::new(vec![
            "loss ms".to_string(),
            format!("{:.1}", to_ms(r.contact_loss)),
            reference.map_or("-".into(), |x| format!("{:.1}", to_ms(x.contact_loss))),
            reference.map_or("-".into(), |x| {
                format!("{:+.1}", to_ms(r.contact_loss - x.contact_loss))
            }),
        ])
        .style(dim(Style::default()))
    }));
    let o = app.fe.objective();
    rows.push(
        Row::new(vec![
            "objective".to_string(),
            o.map_or("-".into(), |o| format!("{o:.3}")),
            reference.map_or("-".into(), |_| "1.000".into()),
            o.map_or("-".into(), |o| format!("{:+.3}", o - 1.0)),
        ])
        .style(dim(Style::default())),
    );
    rows.extend(constraint_rows);
    let widths = if narrow {
        vec![
            Constraint::Length(w),
            Constraint::Length(5),
            Constraint::Length(0),
            Constraint::Length(8),
        ]
    } else {
        vec![
            Constraint::Length(w),
            Constraint::Length(6),
            Constraint::Length(6),
            Constraint::Length(8),
        ]
    };
    let table = Table::new(rows, widths).column_spacing(1);
    frame.render_widget(table, inner);
}
