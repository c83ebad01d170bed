//! The optimisation view's state: the stored histories (the session's `history` entries and
//! history files opened by path, weight sweeps among them), the running optimisation, the
//! selected history and iteration.

use frogbench_optim::{History, IterationRecord};
use frogbench_study::problems::elasticity::ElasticityVariant;
use frogbench_study::problems::{ProblemKind, StartFrom, SweepRecord};
use std::path::PathBuf;

/// One history the view lists.
#[derive(Debug, Clone, PartialEq)]
pub struct HistoryEntry {
    /// Where it comes from: "session #k" or the file's path.
    pub source: String,
    /// The history, or why it cannot be read (of a weight sweep: one record per weight pair).
    pub history: Result<History, String>,
    /// The weight sweep, when the entry is one.
    pub sweep: Option<SweepRecord>,
    /// The objective weights `[w1, w2]` the problem ran with, when the entry records them.
    pub weights: Option<[f64; 2]>,
}

/// The optimisation view's state.
#[derive(Debug, Clone)]
pub struct OptimState {
    /// The session's histories (parsed from `session.history`), then the opened files.
    pub entries: Vec<HistoryEntry>,
    /// The selected entry.
    pub selected: usize,
    /// The selected iteration of the selected entry.
    pub iteration: usize,
    /// `session.history` as last parsed.
    parsed: Vec<toml::Table>,
    /// The view entries of `parsed` (parsed once per change of the session's histories).
    stored: Vec<HistoryEntry>,
    /// Histories opened from files.
    files: Vec<HistoryEntry>,
    /// The problem the start key runs.
    pub problem: ProblemKind,
    /// Problem IV's variables for the start key.
    pub variant: ElasticityVariant,
    /// The optimisation running in the background, if any.
    pub running: Option<Running>,
    /// Where the start key's first start is: the session's design (default) or the
    /// reference.
    pub start_from: StartFrom,
}

/// Live progress of the optimisation running in the background.
#[derive(Debug, Clone, PartialEq)]
pub struct Running {
    /// The problem.
    pub problem: ProblemKind,
    /// Start being run (from 1).
    pub start: usize,
    /// Starts asked for.
    pub starts: usize,
    /// Iterations so far, all starts.
    pub iterations: usize,
    /// Evaluations so far, all starts.
    pub evaluations: usize,
    /// Evaluations of the finished starts.
    done_evaluations: usize,
    /// Best objective so far and whether that point is feasible.
    pub best: Option<(f64, bool)>,
    /// The stop key was pressed; the run ends after its current iteration.
    pub stopping: bool,
    /// The current start's history so far (variables and constraint names once the problem
    /// is built; the iterations as they arrive).
    pub live: History,
    /// The objective weights `[w1, w2]` the problem runs with (problems I-III).
    pub weights: Option<[f64; 2]>,
}

impl Running {
    /// A run of `problem` with `starts` starts and objective weights `weights` that has not
    /// reported yet.
    pub fn new(problem: ProblemKind, starts: usize, weights: Option<[f64; 2]>) -> Running {
        Running {
            problem,
            start: 0,
            starts,
            iterations: 0,
            evaluations: 0,
            done_evaluations: 0,
            best: None,
            stopping: false,
            live: History {
                method: "mam".into(),
                problem: problem.name().into(),
                ..History::default()
            },
            weights,
        }
    }

    /// Takes the built problem's description (its name, variables, constraint names).
    pub fn started(&mut self, skeleton: History) {
        self.live = History {
            iterations: std::mem::take(&mut self.live.iterations),
            ..skeleton
        };
    }

    /// Takes one iteration's record (a new start begins at iteration 0).
    pub fn record(&mut self, r: &IterationRecord) {
        if r.iteration == 0 {
            self.start += 1;
            self.done_evaluations = self.evaluations;
            self.live.iterations.clear();
        }
        self.live.iterations.push(r.clone());
        self.iterations += 1;
        self.evaluations = self.done_evaluations + r.evaluations;
        if r.best_objective.is_finite() {
            let better = match self.best {
                None => true,
                Some((f, feasible)) => {
                    (r.best_feasible && !feasible)
                        || (r.best_feasible == feasible && r.best_objective < f)
                }
            };
            if better {
                self.best = Some((r.best_objective, r.best_feasible));
            }
        }
    }
}

impl Default for OptimState {
    fn default() -> Self {
        OptimState {
            entries: Vec::new(),
            selected: 0,
            iteration: 0,
            parsed: Vec::new(),
            stored: Vec::new(),
            files: Vec::new(),
            problem: ProblemKind::Bspline,
            variant: ElasticityVariant::HomogeneousPads,
            running: None,
            start_from: StartFrom::Design,
        }
    }
}

impl OptimState {
    /// Re-reads the session's histories when they changed.
    pub fn refresh(&mut self, history: &[toml::Table]) {
        if self.parsed == history && !self.entries.is_empty() {
            return;
        }
        self.parsed = history.to_vec();
        self.stored = history
            .iter()
            .enumerate()
            .flat_map(|(k, t)| table_entries("session", k, t))
            .collect();
        self.rebuild();
    }

    /// The entries again: the session's (`stored`), the files, the running start.
    fn rebuild(&mut self) {
        let was_empty = self.entries.is_empty();
        let follow = self.following_live();
        self.entries = self
            .stored
            .iter()
            .cloned()
            .chain(self.files.iter().cloned())
            .chain(self.running.as_ref().map(|r| HistoryEntry {
                source: format!("{LIVE} start {}/{}", r.start.max(1), r.starts),
                history: Ok(r.live.clone()),
                sweep: None,
                weights: r.weights,
            }))
            .collect();
        if follow {
            self.selected = self.entries.len() - 1;
        }
        self.clamp();
        if was_empty || follow {
            self.iteration = self.last_iteration();
        }
    }

    /// Whether the running start's entry is selected at its last iteration (or nothing is
    /// shown), so that the view follows the run as it goes.
    fn following_live(&self) -> bool {
        self.running.is_some()
            && match self.entries.get(self.selected) {
                None => true,
                Some(e) => {
                    e.source.starts_with(LIVE)
                        && self.iteration + 1
                            >= e.history.as_ref().map_or(0, |h| h.iterations.len())
                }
            }
    }

    /// Starts showing a run and selects it: the view follows its iterations until another
    /// history or an earlier iteration is chosen.
    pub fn run_started(&mut self, run: Running) {
        self.running = Some(run);
        self.rebuild();
        self.selected = self.entries.len() - 1;
        self.iteration = self.last_iteration();
    }

    /// Updates the running start's entry after `f` changed the run.
    pub fn update_run(&mut self, f: impl FnOnce(&mut Running)) {
        if let Some(r) = &mut self.running {
            f(r);
            self.rebuild();
        }
    }

    /// Ends the run: its entry goes (the finished history arrives with the session).
    pub fn run_ended(&mut self) -> Option<Running> {
        let r = self.running.take();
        self.rebuild();
        r
    }

    /// Adds the histories read from the file `path` (replacing those opened from it before)
    /// and selects the first: one bare history, or the `[[history]]` tables of a session file.
    pub fn add_file(&mut self, path: PathBuf, found: FileHistories) {
        let name = path.display().to_string();
        let new: Vec<HistoryEntry> = match found {
            FileHistories::Bare(h) => vec![HistoryEntry {
                source: name.clone(),
                history: Ok(*h),
                sweep: None,
                weights: None,
            }],
            FileHistories::Tables(tables) => tables
                .iter()
                .enumerate()
                .flat_map(|(k, t)| table_entries(&name, k, t))
                .collect(),
        };
        let of_file = |e: &HistoryEntry| {
            e.source == name
                || e.source
                    .strip_prefix(name.as_str())
                    .is_some_and(|r| r.starts_with(" #"))
        };
        self.files.retain(|f| !of_file(f));
        self.entries.retain(|f| !of_file(f));
        let first = self.entries.len();
        self.files.extend(new.iter().cloned());
        self.entries.extend(new);
        self.selected = first.min(self.entries.len().saturating_sub(1));
        self.iteration = self.last_iteration();
    }

    /// The selected history, if it could be read.
    pub fn history(&self) -> Option<&History> {
        self.entries.get(self.selected)?.history.as_ref().ok()
    }

    /// The selected iteration's record.
    pub fn record(&self) -> Option<&IterationRecord> {
        self.history()?.iterations.get(self.iteration)
    }

    fn last_iteration(&self) -> usize {
        self.history()
            .map_or(0, |h| h.iterations.len().saturating_sub(1))
    }

    fn clamp(&mut self) {
        self.selected = self.selected.min(self.entries.len().saturating_sub(1));
        self.iteration = self.iteration.min(self.last_iteration());
    }

    /// Selects the history `d` entries on (wrapping), at its last iteration.
    pub fn select_history(&mut self, d: i32) {
        let n = self.entries.len() as i32;
        if n > 0 {
            self.selected = (self.selected as i32 + d).rem_euclid(n) as usize;
            self.iteration = self.last_iteration();
        }
    }

    /// Moves the iteration by `d` (clamped to the history).
    pub fn step_iteration(&mut self, d: i64) {
        let last = self.last_iteration() as i64;
        self.iteration = (self.iteration as i64 + d).clamp(0, last) as usize;
    }
}

/// Source label of the running start's entry.
pub const LIVE: &str = "running:";

/// The histories of a history file: one bare history, or the `[[history]]` tables of a
/// session file.
#[derive(Debug, Clone, PartialEq)]
pub enum FileHistories {
    /// A history file (`History` as TOML).
    Bare(Box<History>),
    /// The `[[history]]` tables of a session file (at least one).
    Tables(Vec<toml::Table>),
}

/// The histories in the text of the file `path`, or why there are none (a message naming the
/// file): a session file's `[[history]]` tables, else the file read as one history; a file
/// with neither (a session without `[[history]]`, a history without iterations) has no
/// optimisation history.
pub fn file_histories(path: &std::path::Path, text: &str) -> Result<FileHistories, String> {
    let bad = |why: String| format!("cannot read history {}: {why}", path.display());
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| bad(e.to_string()))?;
    let none = || format!("{} has no optimisation history", path.display());
    if let Some(v) = table.get("history") {
        let tables: Vec<toml::Table> = v
            .as_array()
            .map(|a| a.iter().filter_map(|t| t.as_table().cloned()).collect())
            .ok_or_else(|| bad("`history` is not an array of tables ([[history]])".into()))?;
        return if tables.is_empty() {
            Err(none())
        } else {
            Ok(FileHistories::Tables(tables))
        };
    }
    let h = History::from_toml(text).map_err(|e| bad(e.to_string()))?;
    if h.iterations.is_empty() {
        return Err(none());
    }
    Ok(FileHistories::Bare(Box::new(h)))
}

/// The view's entries of the history table `k` of `label` (the session, or a session file's
/// path): one per start of an optimisation entry (`problems::HistoryEntry`, written by
/// `frogbench optimise` and the workbench), or the table itself read as a bare `History`.
fn table_entries(label: &str, k: usize, t: &toml::Table) -> Vec<HistoryEntry> {
    if let Ok(e) = frogbench_study::problems::HistoryEntry::from_table(t) {
        if let Some(sweep) = e.sweep {
            return vec![HistoryEntry {
                source: format!("{label} #{} weight sweep", k + 1),
                history: Ok(sweep.as_history(&e.method, &e.problem)),
                sweep: Some(sweep),
                weights: None,
            }];
        }
        let n = e.runs.len();
        return e
            .runs
            .into_iter()
            .enumerate()
            .map(|(r, h)| HistoryEntry {
                source: format!(
                    "{label} #{} start {}/{n}{}",
                    k + 1,
                    r + 1,
                    if r == e.best_run { " (best)" } else { "" }
                ),
                history: Ok(h),
                sweep: None,
                weights: e.weights,
            })
            .collect();
    }
    vec![HistoryEntry {
        source: format!("{label} #{}", k + 1),
        history: t.clone().try_into::<History>().map_err(|e| e.to_string()),
        sweep: None,
        weights: None,
    }]
}

/// Largest constraint value `g` of the best point known after `rec` (the evaluated point whose
/// x is the record's best x), `None` when it is not among the points or has no constraints.
pub fn best_max_constraint(h: &History, upto: usize) -> Option<f64> {
    best_point(h, upto).map(|p| {
        p.constraints
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    })
}

/// The evaluated point whose x is the best x of iteration `upto`, among the points known by
/// then and with its constraints; `None` when it is not among them.
pub fn best_point(h: &History, upto: usize) -> Option<&frogbench_optim::PointRecord> {
    let rec = h.iterations.get(upto)?;
    h.iterations[..=upto]
        .iter()
        .flat_map(|r| r.points.iter())
        .find(|p| p.x == rec.best_x && !p.constraints.is_empty())
}

/// Evaluations of a history (those of its last iteration record).
pub fn evaluations(h: &History) -> usize {
    h.iterations.last().map_or(0, |r| r.evaluations)
}

/// Termination as text ("running or unknown" when absent).
pub fn termination(h: &History) -> String {
    use frogbench_optim::Termination as T;
    match &h.termination {
        None => "unknown".into(),
        Some(T::Converged) => "converged".into(),
        Some(T::MinimumSize) => "minimum size".into(),
        Some(T::EvaluationCap) => "evaluation cap".into(),
        Some(T::IterationCap) => "iteration cap".into(),
        Some(T::Baseline(s)) => s.clone(),
        Some(T::Stopped) => "stopped".into(),
    }
}

/// A small synthetic MAM history over the design's own variables `h`, `t`, `lambda` (three
/// iterations: an infeasible start, a feasible step on two move limits, a worse candidate),
/// for tests.
#[cfg(test)]
pub(crate) fn synthetic_history() -> History {
    use frogbench_optim::{DesignVariable, PointRecord, Termination};
    let point = |x: [f64; 3], f: f64, g: [f64; 2]| PointRecord {
        x: x.to_vec(),
        objective: Some(f),
        constraints: g.to_vec(),
        failed: None,
    };
    let rec =
        |i: usize, evals, size, p: PointRecord, best: &PointRecord, feasible, limits: &[&str]| {
            IterationRecord {
                iteration: i,
                evaluations: evals,
                size,
                points: vec![p],
                best_x: best.x.clone(),
                best_objective: best.objective.unwrap_or(f64::NAN),
                best_violation: best
                    .constraints
                    .iter()
                    .fold(0.0, |m, g| f64::max(m, g - 1.0)),
                best_feasible: feasible,
                active_move_limits: limits.iter().map(|s| s.to_string()).collect(),
                ..IterationRecord::default()
            }
        };
    let p0 = point([9.0, 2.0, 1.0 / 3.0], 1.0, [1.05, 0.9]);
    let p1 = point([10.0, 2.5, 0.4], 0.93, [0.98, 0.7]);
    let p2 = point([9.5, 2.2, 0.35], 0.95, [0.97, 0.8]);
    History {
        method: "mam".into(),
        problem: "nose_bspline".into(),
        variables: vec![
            DesignVariable::new("h", 5.0, 14.0, "mm"),
            DesignVariable::new("t", 0.0, 6.0, "mm"),
            DesignVariable::new("lambda", -0.2, 1.0, ""),
        ],
        constraint_names: vec!["normal force <= reference".into(), "flangeway".into()],
        settings: None,
        iterations: vec![
            rec(0, 7, 0.25, p0.clone(), &p0, false, &[]),
            rec(1, 14, 0.25, p1.clone(), &p1, true, &["h+", "lambda+"]),
            rec(2, 21, 0.125, p2, &p1, true, &[]),
        ],
        termination: Some(Termination::Converged),
    }
}

/// The default session with one problem II entry of one start (Paper E's weights recorded):
/// the synthetic history as `bspline` with the constraints `g_iml`, `g_drm`, for tests.
#[cfg(test)]
pub(crate) fn problem_ii_session() -> frogbench_study::session::Session {
    let mut h = synthetic_history();
    h.problem = "bspline".into();
    h.constraint_names = vec!["g_iml".into(), "g_drm".into()];
    let entry = frogbench_study::problems::HistoryEntry {
        kind: "optimise".into(),
        problem: "bspline".into(),
        method: "mam".into(),
        seed: 1,
        starts: 1,
        best_run: 0,
        best_objective: 0.93,
        feasible: true,
        weights: Some([1.0, 0.0]),
        best_x: vec![10.0, 2.5, 0.4],
        runs: vec![h],
        sweep: None,
    };
    let mut s = frogbench_study::session::Session::default_session();
    s.history.push(entry.to_table().expect("a history table"));
    s
}
