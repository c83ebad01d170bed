//! The inspector of the design view's charts: a cursor along the run's x samples that reads
//! the values under it (x, S, W and normal force per body, W summed, lateral contact position,
//! VDBWN), and the same numbers for every sample as a table.

use super::App;
use frogbench_models::geometry::{BodyKind, CrossingGeometry};
use frogbench_models::units::{to_kn, to_mm, to_mpa};

/// The inspector's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Inspector {
    /// The sample under the cursor (index into the result's x).
    pub index: usize,
    /// The numbers of every sample shown as a table.
    pub table: bool,
}

/// What one body carries at a sample (`None`: no contact there).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyValues {
    /// Which body.
    pub kind: BodyKind,
    /// Contact pressure S, MPa.
    pub s_mpa: Option<f64>,
    /// T-gamma W, N (the dynamic model only).
    pub w_n: Option<f64>,
    /// Normal force, kN.
    pub force_kn: Option<f64>,
    /// Lateral contact position on the rail, mm (track frame).
    pub y_mm: Option<f64>,
}

/// The values at one sample of the design's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Position, mm from TP.
    pub x_mm: f64,
    /// The bodies in contact there, in the result's order.
    pub bodies: Vec<BodyValues>,
    /// W summed over the bodies, N (what the objectives' W max is the maximum of).
    pub w_sum_n: Option<f64>,
    /// The design's VDBWN there, mm (its geometry).
    pub vdbwn_mm: Option<f64>,
}

/// A short name of a body for tables (`nose`, `wing`, ...).
pub fn body_name(kind: BodyKind) -> &'static str {
    frogbench_study::export::kind_tag(kind)
}

/// The values at sample `i` of the design's result (`None` without a result or beyond it).
pub fn sample(app: &App, i: usize) -> Option<Sample> {
    let r = app.result.as_deref()?;
    let x = *r.x.get(i)?;
    let finite = |v: f64| v.is_finite().then_some(v);
    let bodies: Vec<BodyValues> = r
        .bodies
        .iter()
        .filter(|b| b.in_contact(i))
        .map(|b| BodyValues {
            kind: b.kind,
            s_mpa: b.pressure.get(i).copied().and_then(finite).map(to_mpa),
            w_n: b
                .t_gamma
                .as_ref()
                .and_then(|w| w.get(i).copied())
                .and_then(finite),
            force_kn: b.normal_force.get(i).copied().and_then(finite).map(to_kn),
            y_mm: b.contact_y.get(i).copied().and_then(finite).map(to_mm),
        })
        .collect();
    let ws: Vec<f64> = bodies.iter().filter_map(|b| b.w_n).collect();
    let vdbwn_mm = app.crossing.as_deref().and_then(|c| c.vdbwn(x)).map(to_mm);
    Some(Sample {
        x_mm: to_mm(x),
        w_sum_n: (!ws.is_empty()).then(|| ws.iter().sum()),
        bodies,
        vdbwn_mm,
    })
}

/// Number of samples of the design's result.
pub fn samples(app: &App) -> usize {
    app.result.as_ref().map_or(0, |r| r.x.len())
}

impl Sample {
    /// One line of the values, e.g. `x 350 mm | nose S 11332 MPa F 90.7 kN y 3.1 mm | VDBWN
    /// 2.0 mm`.
    pub fn line(&self) -> String {
        let num = super::num::eng;
        let mut parts = vec![format!("x {} mm", num(self.x_mm))];
        if self.bodies.is_empty() {
            parts.push("no contact".into());
        }
        for b in &self.bodies {
            let mut s = body_name(b.kind).to_string();
            if let Some(v) = b.s_mpa {
                s.push_str(&format!(" S {} MPa", num(v)));
            }
            if let Some(v) = b.w_n {
                s.push_str(&format!(" W {} N", num(v)));
            }
            if let Some(v) = b.force_kn {
                s.push_str(&format!(" F {} kN", num(v)));
            }
            if let Some(v) = b.y_mm {
                s.push_str(&format!(" y {} mm", num(v)));
            }
            parts.push(s);
        }
        if let Some(w) = self.w_sum_n {
            parts.push(format!("W sum {} N", num(w)));
        }
        parts.push(format!(
            "VDBWN {}",
            self.vdbwn_mm
                .map_or("-".into(), |v| format!("{} mm", num(v)))
        ));
        parts.join(" | ")
    }
}

/// The inspector's actions ([`super::Action::ToggleInspect`], [`super::Action::InspectMove`],
/// [`super::Action::InspectTable`]); other actions do nothing here.
pub(super) fn handle(app: &mut App, action: super::Action) {
    use super::Action;
    match action {
        Action::ToggleInspect => toggle(app),
        Action::InspectMove(by) => step(app, by),
        Action::InspectTable => {
            if let Some(i) = &mut app.inspect {
                i.table = !i.table;
            }
        }
        _ => {}
    }
}

/// Opens or closes the inspector (design view with a result only; else says why). It opens
/// at the largest pressure (the impact), or the middle.
fn toggle(app: &mut App) {
    if app.inspect.is_some() {
        app.inspect = None;
        return;
    }
    use super::{Level, View};
    match app.view {
        View::Design if samples(app) > 0 => {
            let r = app.result.as_deref().expect("samples > 0");
            let index = r
                .impact
                .and_then(|im| r.x.iter().position(|&x| x >= im.x))
                .unwrap_or(r.x.len() / 2);
            app.inspect = Some(Inspector {
                index,
                table: false,
            });
        }
        View::Design => app.say(Level::Error, "inspector: no result to read yet".into()),
        View::Optimisation => app.say(
            Level::Info,
            "the optimisation chart's cursor is the selected iteration (Up/Down); the \
             iteration table beside it has its numbers"
                .into(),
        ),
        View::Track => app.say(
            Level::Info,
            "inspector: on the design view's charts; the track view's numbers are its tables"
                .into(),
        ),
    }
}

/// Moves the cursor by `by` samples (clamped to the result).
fn step(app: &mut App, by: i64) {
    let n = samples(app) as i64;
    if let Some(i) = &mut app.inspect {
        i.index = (i.index as i64 + by).clamp(0, (n - 1).max(0)) as usize;
    }
}
