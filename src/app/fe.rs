//! The FE track model in the workbench: the crossing panel's sleepers as editable cells
//! (pad stiffness, USP modulus) kept in `session.track.fe_sleepers`, the background FE runs
//! (latest wins, like the design runs) and their results against the unedited case.

use super::{App, Effect, RunStatus};
use frogbench_models::track::fe::FeRunResult;
use frogbench_study::data::fe_report::ReferenceForces;
use frogbench_study::run::fe::{unedited, FePanel, FeRequest};
use frogbench_study::run::key::{key_of, InputKey};
use frogbench_study::run::wheel_input::design_key;
use frogbench_study::session::{FeWheelInput, Session, SleeperEdit};
use std::sync::Arc;

/// A column of the sleeper table that can be edited.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SleeperColumn {
    /// Rail-pad stiffness, MN/m.
    Pad,
    /// Under-sleeper-pad bedding modulus, MN/m3 (none: no USP).
    Usp,
}

impl SleeperColumn {
    /// Both columns, left to right.
    pub const ALL: [SleeperColumn; 2] = [SleeperColumn::Pad, SleeperColumn::Usp];

    /// Name shown (and used in messages).
    pub fn name(self) -> &'static str {
        match self {
            SleeperColumn::Pad => "pad stiffness",
            SleeperColumn::Usp => "USP modulus",
        }
    }

    /// Unit shown.
    pub fn unit(self) -> &'static str {
        match self {
            SleeperColumn::Pad => "MN/m",
            SleeperColumn::Usp => "MN/m3",
        }
    }

    /// Fine and coarse steps, in the unit shown.
    pub fn steps(self) -> (f64, f64) {
        match self {
            SleeperColumn::Pad => (10.0, 100.0),
            SleeperColumn::Usp => (10.0, 50.0),
        }
    }
}

/// Smallest pad stiffness a step goes down to, MN/m (the model needs a positive pad).
pub const MIN_PAD_MN_PER_M: f64 = 1.0;

/// One editable cell of the sleeper table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SleeperCell {
    /// Crossing sleeper number, from 1.
    pub sleeper: usize,
    /// Which value.
    pub column: SleeperColumn,
}

/// The FE state of the workbench.
#[derive(Debug, Clone)]
pub struct FeState {
    /// The session's case without edits (its sleepers), or why it cannot be read (or that it
    /// is being read: [`FeState::reading`]).
    pub panel: Result<Arc<FePanel>, String>,
    /// Whether the case file is being read ([`Effect::ReadFeCase`] not answered yet).
    pub reading: bool,
    /// The column selected in the sleeper table.
    pub column: SleeperColumn,
    /// Generation of the FE inputs on screen.
    pub generation: u64,
    /// The FE inputs (`fe_case`, `fe_sleepers`, the wheel input) of the generation on screen.
    pub inputs: FeInputs,
    /// Generation of the reference run asked for last.
    pub reference_generation: u64,
    /// State of the FE run of the inputs on screen.
    pub run: RunStatus,
    /// The last good result and the generation it belongs to (may be stale).
    pub result: Option<(u64, Arc<FeRunResult>)>,
    /// The unedited case's result (the reference of the objective).
    pub reference: Option<Arc<FeRunResult>>,
}

/// The parts of a session an FE run depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct FeInputs {
    /// `track.fe_case` (the file the case is read from, as the session names it).
    pub case: String,
    /// The key of `track.fe_sleepers`.
    pub sleepers: InputKey,
    /// The key of the wheel input: `track.fe_wheel_input` and, for `"design"`, what the design
    /// trajectory depends on (`run::wheel_input::design_key`); a change re-runs the reference.
    pub wheel: InputKey,
}

fn inputs(s: &Session) -> FeInputs {
    let wheel = match s.track.fe_wheel_input {
        FeWheelInput::Case => None,
        FeWheelInput::Design => Some(design_key(s)),
    };
    FeInputs {
        case: s.track.fe_case.clone(),
        sleepers: key_of(&s.track.fe_sleepers),
        wheel: key_of(&wheel),
    }
}

impl FeState {
    /// The FE state of a workbench on `session`: the built-in case's panel, or, for a case
    /// file, "being read" until the start effects have read it ([`changed`]).
    pub fn new(session: &Session) -> FeState {
        FeState {
            panel: panel_without_files(session),
            reading: false,
            column: SleeperColumn::Pad,
            generation: 0,
            inputs: inputs(session),
            reference_generation: 0,
            run: RunStatus::Idle,
            result: None,
            reference: None,
        }
    }

    /// Number of crossing sleepers (0 when the case cannot be read).
    pub fn sleepers(&self) -> usize {
        self.panel.as_ref().map_or(0, |p| p.sleepers.len())
    }

    /// Whether the result on screen belongs to older inputs.
    pub fn is_stale(&self) -> bool {
        self.result
            .as_ref()
            .is_some_and(|(g, _)| *g != self.generation)
    }

    /// The objective `w_p1 P1/P1* + w_fbl Fbl/Fbl* + w_fsl Fsl/Fsl*` of the result on screen
    /// against the reference run.
    pub fn objective(&self) -> Option<f64> {
        let (_, r) = self.result.as_ref()?;
        let reference = ReferenceForces::of(self.reference.as_ref()?);
        let w = self.panel.as_ref().ok()?.weights;
        Some(reference.objective(r, &w))
    }
}

/// The value of `cell` in `session` (edit or the case's value); `None` for "no USP".
pub fn cell_value(s: &Session, panel: &FePanel, cell: SleeperCell) -> Option<f64> {
    let base = panel.sleepers.get(cell.sleeper.checked_sub(1)?)?;
    let edit = s
        .track
        .fe_sleepers
        .iter()
        .find(|e| e.sleeper == cell.sleeper);
    match cell.column {
        SleeperColumn::Pad => Some(
            edit.and_then(|e| e.pad_stiffness_mn_per_m)
                .unwrap_or(base.pad_mn_per_m),
        ),
        SleeperColumn::Usp => match edit.and_then(|e| e.usp_modulus_mn_per_m3) {
            Some(u) if u > 0.0 => Some(u),
            Some(_) => None,
            None => base.usp_mn_per_m3,
        },
    }
}

/// Sets `cell` in `session` to `value` (`None` for a USP: none; for a pad: the case's value),
/// keeping only the edits that differ from the case, in sleeper order.
pub fn set_cell(s: &mut Session, panel: &FePanel, cell: SleeperCell, value: Option<f64>) {
    let Some(base) = cell
        .sleeper
        .checked_sub(1)
        .and_then(|i| panel.sleepers.get(i))
    else {
        return;
    };
    let edits = &mut s.track.fe_sleepers;
    let k = match edits.iter().position(|e| e.sleeper == cell.sleeper) {
        Some(k) => k,
        None => {
            edits.push(SleeperEdit {
                sleeper: cell.sleeper,
                pad_stiffness_mn_per_m: None,
                usp_modulus_mn_per_m3: None,
            });
            edits.len() - 1
        }
    };
    let e = &mut edits[k];
    match cell.column {
        SleeperColumn::Pad => {
            e.pad_stiffness_mn_per_m = value.filter(|v| *v != base.pad_mn_per_m);
        }
        SleeperColumn::Usp => {
            let want = value.filter(|v| *v > 0.0);
            e.usp_modulus_mn_per_m3 = match (want, base.usp_mn_per_m3) {
                (w, b) if w == b => None,
                (Some(w), _) => Some(w),
                (None, Some(_)) => Some(0.0),
                (None, None) => None,
            };
        }
    }
    edits.retain(|e| e.pad_stiffness_mn_per_m.is_some() || e.usp_modulus_mn_per_m3.is_some());
    edits.sort_by_key(|e| e.sleeper);
}

/// The value after a step of `cell` (`up`, `coarse`): pads stay at or above
/// [`MIN_PAD_MN_PER_M`]; a USP stepped down to 0 is removed.
pub fn stepped(current: Option<f64>, column: SleeperColumn, up: bool, coarse: bool) -> Option<f64> {
    let (fine, big) = column.steps();
    let step = if coarse { big } else { fine };
    let v = current.unwrap_or(0.0) + if up { step } else { -step };
    let v = (v * 1e9).round() / 1e9;
    match column {
        SleeperColumn::Pad => Some(v.max(MIN_PAD_MN_PER_M)),
        SleeperColumn::Usp => (v > 0.0).then_some(v),
    }
}

/// Checks a typed value for `column`: pads positive; USP >= 0 (0: none).
pub fn check_typed(column: SleeperColumn, v: f64) -> Result<Option<f64>, String> {
    match column {
        SleeperColumn::Pad if v > 0.0 && v.is_finite() => Ok(Some(v)),
        SleeperColumn::Pad => Err(format!("pad stiffness: expected > 0 MN/m, found {v}")),
        SleeperColumn::Usp if v == 0.0 => Ok(None),
        SleeperColumn::Usp if v > 0.0 && v.is_finite() => Ok(Some(v)),
        SleeperColumn::Usp => Err(format!(
            "USP modulus: expected >= 0 MN/m3 (0: no USP), found {v}"
        )),
    }
}

/// The panel of the built-in case (no file involved), or "being read" for a case file.
fn panel_without_files(s: &Session) -> Result<Arc<FePanel>, String> {
    if s.track.fe_case.is_empty() {
        FePanel::of_session(s, std::path::Path::new(".")).map(Arc::new)
    } else {
        Err(format!("reading {} ...", s.track.fe_case))
    }
}

/// After a change of the session: asks for the case file to be read when `fe_case` changed
/// (or at start, `force`), and for an FE run when the FE inputs changed (`force`: in any
/// case, with the reference, e.g. at start).
pub(super) fn changed(app: &mut App, force: bool) -> Vec<Effect> {
    let now = inputs(&app.session);
    if now == app.fe.inputs && !force {
        return Vec::new();
    }
    let mut out = Vec::new();
    let case_changed = now.case != app.fe.inputs.case;
    let wheel_changed = now.wheel != app.fe.inputs.wheel;
    if case_changed {
        app.fe.panel = panel_without_files(&app.session);
        app.fe.reading = false;
    }
    if (case_changed || force) && !now.case.is_empty() {
        app.fe.reading = true;
        out.push(Effect::ReadFeCase {
            session: Arc::new(unedited(&app.session)),
            base: app.base.clone(),
        });
    }
    if case_changed || wheel_changed {
        // The old reference belongs to another case or wheel: no objective until the new one.
        app.fe.reference = None;
    }
    if case_changed || wheel_changed || force {
        app.fe.reference_generation += 1;
        out.push(Effect::RunFeReference(
            app.fe.reference_generation,
            Box::new(FeRequest {
                session: Arc::new(unedited(&app.session)),
                base: app.base.clone(),
            }),
        ));
    }
    app.fe.inputs = now;
    app.fe.generation += 1;
    if let (Err(why), false) = (&app.fe.panel, app.fe.reading) {
        app.fe.run = RunStatus::Failed {
            why: format!("FE case: {why}"),
        };
        return out;
    }
    app.fe.run = RunStatus::Running {
        generation: app.fe.generation,
    };
    out.push(Effect::RunFe(
        app.fe.generation,
        Box::new(FeRequest {
            session: app.session.clone(),
            base: app.base.clone(),
        }),
    ));
    out
}

/// The case file was read: its panel is shown when it is still the session's case.
pub(super) fn case_read(app: &mut App, fe_case: &str, result: Result<Arc<FePanel>, String>) {
    if fe_case != app.fe.inputs.case {
        return;
    }
    app.fe.reading = false;
    if let Err(why) = &result {
        app.fe.run = RunStatus::Failed {
            why: format!("FE case: {why}"),
        };
    }
    app.fe.panel = result;
}

/// A finished FE run: shown only when it belongs to the inputs on screen (latest wins).
pub(super) fn finished(
    app: &mut App,
    generation: u64,
    reference: bool,
    result: Result<Arc<FeRunResult>, String>,
    ms: u64,
) {
    if reference {
        if generation == app.fe.reference_generation {
            match result {
                Ok(r) => app.fe.reference = Some(r),
                Err(why) => app.say(
                    super::Level::Error,
                    format!("FE reference run failed: {why}"),
                ),
            }
        }
        return;
    }
    if generation != app.fe.generation {
        return;
    }
    match result {
        Ok(r) => {
            app.fe.result = Some((generation, r));
            app.fe.run = RunStatus::Done { ms };
        }
        Err(why) => app.fe.run = RunStatus::Failed { why },
    }
}
