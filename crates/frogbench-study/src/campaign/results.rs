//! Result rows and shard files. `<results>/shard-<i>-of-<k>.jsonl`: a header line
//! ([`ShardHeader`]: frogbench version, campaign name and checksum, shard, of, run ids), then
//! one [`Row`] per run in run order; written atomically when the shard ends. Result files of
//! another campaign or of a changed campaign (checksum) are refused, never mixed.

use super::execute::Executor;
use super::file::{Campaign, Outputs};
use super::runs::{shard_range, Run};
use super::CampaignError;
use crate::damage::Indices;
use crate::fsutil::atomic_write;
use crate::problems::passage::CaseResult;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Results.
    Ok,
    /// The run gave no valid result: a derailment, an invalid design, a simulation error.
    Failed,
    /// An internal error (a panic caught); the run is run again by the next `run`.
    Error,
}

impl Outcome {
    /// Whether the run counts as done (not run again).
    pub fn is_done(self) -> bool {
        self != Outcome::Error
    }

    /// `ok`, `failed` or `error`.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Ok => "ok",
            Outcome::Failed => "failed",
            Outcome::Error => "error",
        }
    }
}

/// A named value of a row; non-finite values are `null` (`None`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Named {
    /// The name (index names carry their SI unit: `ks_pressure_pa`).
    pub name: String,
    /// The value.
    pub value: Option<f64>,
}

impl Named {
    /// `name = value`.
    pub fn new(name: &str, value: f64) -> Self {
        Self {
            name: name.into(),
            value: Self::finite(value),
        }
    }

    /// `Some(value)` when finite.
    pub fn finite(value: f64) -> Option<f64> {
        value.is_finite().then_some(value)
    }
}

/// The inputs of a run: a label or value per axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunInputs {
    /// Design label.
    pub design: String,
    /// The design's variable values given (mm for lengths), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design_values: Option<Vec<f64>>,
    /// Wheel profile label.
    pub wheel: String,
    /// Track alignment.
    pub alignment: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Static wheel load, kN.
    pub static_wheel_load_kn: f64,
    /// Friction coefficient.
    pub friction: f64,
    /// Vehicle label.
    pub vehicle: String,
}

impl RunInputs {
    /// The inputs of `run` of `c`.
    pub fn of(c: &Campaign, run: &Run) -> Self {
        let [d, w, a, s, l, f, v] = run.pos;
        Self {
            design: c.designs[d].label.clone(),
            design_values: c.designs[d].values.clone(),
            wheel: c.wheels[w].label.clone(),
            alignment: c.alignments[a].clone(),
            speed_kmh: c.speeds_kmh[s],
            static_wheel_load_kn: c.static_loads_kn[l],
            friction: c.friction[f],
            vehicle: c.vehicles[v].label.clone(),
        }
    }
}

/// One result row (one line of a shard file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Run id.
    pub run: String,
    /// Position in the run list.
    pub index: usize,
    /// The run's inputs.
    pub inputs: RunInputs,
    /// How it ended.
    pub outcome: Outcome,
    /// Why it failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// The objective (passage mode: normalised by the reference of the same case).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<f64>,
    /// The constraints (`g <= 1`), by name.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub constraints: Vec<Named>,
    /// The damage indices (SI, unit in the name) and the objective's ratios.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub values: Vec<Named>,
}

/// A value's table column in the tool's units: the name with its SI unit suffix replaced
/// (`_pa` by `_mpa`, a force's `_n` by `_kn`, `_m` by `_mm`) and the factor from SI. T-gamma
/// stays in N (its values are tens to hundreds of N); names without a unit are kept; the
/// passage's static wheel load is `passage_static_wheel_load_kn` (the run's input column is
/// `static_wheel_load_kn`).
pub fn edge_column(name: &str) -> (String, f64) {
    let swap = |si: &str, edge: &str, k: f64| {
        name.strip_suffix(si)
            .map(|stem| (format!("{stem}{edge}"), k))
    };
    // The load the passage used, named apart from the run's input `static_wheel_load_kn`.
    if name == "static_wheel_load_n" {
        return ("passage_static_wheel_load_kn".into(), 1e-3);
    }
    let force = !name.contains("t_gamma");
    swap("_pa", "_mpa", 1e-6)
        .or_else(|| force.then(|| swap("_n", "_kn", 1e-3)).flatten())
        .or_else(|| swap("_m", "_mm", 1e3))
        .unwrap_or_else(|| (name.to_string(), 1.0))
}

/// A constraint's table column: its name as an identifier (lower case, `<=` as `le`, `>=` as
/// `ge`, every other run of non-alphanumerics as `_`), prefixed `g_` unless it is already:
/// `normal force <= reference` is `g_normal_force_le_reference`.
pub fn constraint_column(name: &str) -> String {
    let words = name.replace("<=", " le ").replace(">=", " ge ");
    let mut id = String::new();
    for c in words.chars() {
        if c.is_ascii_alphanumeric() {
            id.push(c.to_ascii_lowercase());
        } else if !id.is_empty() && !id.ends_with('_') {
            id.push('_');
        }
    }
    let id = id.trim_end_matches('_');
    if id.starts_with("g_") {
        id.to_string()
    } else {
        format!("g_{id}")
    }
}

/// The damage indices of a row, SI with the unit in the name.
pub fn index_values(i: &Indices) -> Vec<Named> {
    vec![
        Named::new("ks_pressure_pa", i.ks_pressure),
        Named::new("ks_t_gamma_n", i.ks_t_gamma),
        Named::new("ks_normal_force_n", i.ks_normal_force),
        Named::new("max_pressure_pa", i.max_pressure.0),
        Named::new("max_t_gamma_n", i.max_t_gamma.0),
        Named::new("max_normal_force_n", i.max_normal_force.0),
        Named::new("impact_x_m", i.impact.map_or(f64::NAN, |p| p.0)),
        Named::new("s_wheel_min_m", i.s_wheel_min),
        Named::new("max_check_force_n", i.max_check_force),
        Named::new("static_wheel_load_n", i.static_wheel_load),
    ]
}

impl Row {
    /// A row without results: `outcome` and its reason.
    pub fn failure(run: &Run, inputs: RunInputs, outcome: Outcome, why: String) -> Row {
        Row {
            run: run.id(),
            index: run.index,
            inputs,
            outcome,
            reason: Some(why),
            objective: None,
            constraints: Vec::new(),
            values: Vec::new(),
        }
    }

    /// The row of a passage: `ok`, or `failed` after a derailment (results kept).
    pub fn of_case(run: &Run, inputs: RunInputs, r: &CaseResult, outputs: &Outputs) -> Row {
        let reason = r
            .indices
            .derailment
            .map(|d| format!("derailment ({:?}) at x = {:.3} m", d.reason, d.x));
        let mut row = Row::failure(run, inputs, Outcome::Ok, String::new());
        row.outcome = if reason.is_some() {
            Outcome::Failed
        } else {
            Outcome::Ok
        };
        row.reason = reason;
        if outputs.objectives {
            let o = &r.objectives;
            row.objective = Named::finite(o.objective);
            row.constraints = o
                .constraints
                .iter()
                .map(|c| Named::new(&c.name, c.value))
                .collect();
            row.values
                .push(Named::new("pressure_ratio", o.pressure_ratio));
            row.values
                .push(Named::new("t_gamma_ratio", o.t_gamma_ratio));
        }
        if outputs.indices {
            row.values.extend(index_values(&r.indices));
        }
        row
    }
}

/// The first line of a shard file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardHeader {
    /// frogbench version that wrote it.
    pub frogbench: String,
    /// The campaign file's name.
    pub campaign: String,
    /// The campaign's checksum.
    pub checksum: String,
    /// Shard index (0-based).
    pub shard: usize,
    /// Number of shards.
    pub of: usize,
    /// The ids of the shard's runs.
    pub runs: Vec<String>,
}

/// A shard file of the results folder.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultFile {
    /// The file.
    pub path: PathBuf,
    /// Its header.
    pub header: ShardHeader,
}

/// `shard-<i>-of-<k>.jsonl`.
pub fn shard_file_name(shard: usize, of: usize) -> String {
    format!("shard-{shard}-of-{of}.jsonl")
}

fn parse_name(name: &str) -> Option<(usize, usize)> {
    let rest = name.strip_prefix("shard-")?.strip_suffix(".jsonl")?;
    let (i, k) = rest.split_once("-of-")?;
    let (i, k): (usize, usize) = (i.parse().ok()?, k.parse().ok()?);
    (i < k).then_some((i, k))
}

fn bad_file(path: &Path, why: impl Into<String>) -> CampaignError {
    CampaignError::Results {
        path: path.display().to_string(),
        why: why.into(),
    }
}

/// The lines of a shard file, each capped, through the input primitive.
fn shard_lines(
    path: &Path,
) -> Result<impl Iterator<Item = std::io::Result<String>>, CampaignError> {
    crate::fsutil::read::lines_capped(path, crate::memory::MAX_RESULT_LINE_BYTES)
        .map_err(|e| bad_file(path, e.to_string()))
}

/// What is wrong with a JSON line, by position only (the line's content is not quoted: a
/// shard's name may lead to any file).
fn json_why(e: &serde_json::Error) -> String {
    use serde_json::error::Category;
    let what = match e.classify() {
        Category::Io => "unreadable",
        Category::Syntax => "not JSON",
        Category::Data => "JSON of another form",
        Category::Eof => "JSON cut short",
    };
    format!("{what} (at column {})", e.column())
}

fn read_header(path: &Path) -> Result<ShardHeader, CampaignError> {
    let line = match shard_lines(path)?.next() {
        Some(l) => l.map_err(|e| bad_file(path, e.to_string()))?,
        None => String::new(),
    };
    serde_json::from_str(&line).map_err(|e| {
        bad_file(
            path,
            format!("line 1: not a shard header: {}", json_why(&e)),
        )
    })
}

/// Why `h` does not belong to `c`, if it does not.
fn foreign(c: &Campaign, h: &ShardHeader, name_of: (usize, usize)) -> Option<String> {
    if h.campaign != c.name {
        return Some(format!(
            "results of campaign {:?}, not {:?}: refused (results are never mixed; use another results folder, or --overwrite)",
            h.campaign, c.name
        ));
    }
    if h.checksum != c.checksum {
        return Some(format!(
            "written with campaign checksum {}, the campaign now has {}: {} or a file it names changed since; refused (results are never mixed; --overwrite discards them)",
            h.checksum, c.checksum, c.name
        ));
    }
    if (h.shard, h.of) != name_of {
        return Some(format!("header says shard {} of {}", h.shard, h.of));
    }
    // No campaign command splits into more shards than runs; a larger count is not ours
    // (and would size the status' shard table).
    if h.of > c.run_count().max(1) {
        return Some(format!(
            "{} shards for a campaign of {} runs: not a shard file of this campaign",
            h.of,
            c.run_count()
        ));
    }
    None
}

/// The shard files of `c`'s results folder, sorted by name. A file of another campaign, of a
/// changed campaign or with a broken header is an error naming it, unless `overwrite`: then
/// it is deleted.
pub fn scan(c: &Campaign, overwrite: bool) -> Result<Vec<ResultFile>, CampaignError> {
    let dir = &c.results_dir;
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(bad_file(dir, e.to_string())),
    };
    let mut files: Vec<(PathBuf, (usize, usize))> = entries
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            parse_name(&n).map(|ik| (e.path(), ik))
        })
        .collect();
    files.sort();
    let mut out = Vec::new();
    for (path, ik) in files {
        let why = match read_header(&path) {
            Ok(h) => match foreign(c, &h, ik) {
                None => {
                    out.push(ResultFile { path, header: h });
                    continue;
                }
                Some(w) => w,
            },
            Err(CampaignError::Results { why, .. }) => why,
            Err(e) => return Err(e),
        };
        if !overwrite {
            return Err(bad_file(&path, why));
        }
        std::fs::remove_file(&path).map_err(|source| CampaignError::Io {
            path: path.display().to_string(),
            source,
        })?;
    }
    Ok(out)
}

/// Streams the rows of a shard file (after its header), one line at a time, each checked
/// against the campaign's run list.
pub fn rows<'a>(
    c: &'a Campaign,
    file: &'a ResultFile,
) -> Result<impl Iterator<Item = Result<Row, CampaignError>> + 'a, CampaignError> {
    let lines = shard_lines(&file.path)?;
    let n = c.run_count();
    Ok(lines
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.as_ref().is_ok_and(|l| l.trim().is_empty()))
        .map(move |(k, l)| {
            let at = |why: String| bad_file(&file.path, format!("line {}: {why}", k + 1));
            let l = l.map_err(|e| at(e.to_string()))?;
            let row: Row = serde_json::from_str(&l).map_err(|e| at(json_why(&e)))?;
            if row.index >= n || c.run(row.index).id() != row.run {
                return Err(at(format!(
                    "run {} #{} is not in the campaign",
                    row.run, row.index
                )));
            }
            Ok(row)
        }))
}

/// What [`run_shard`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct ShardOutcome {
    /// Runs run now.
    pub ran: usize,
    /// Runs with a result already (ok or failed, in any result file).
    pub skipped: usize,
    /// The shard file written (none when nothing was run).
    pub written: Option<PathBuf>,
}

/// Runs shard `shard` of `of` of `c` by `exec`: every run of the block without an ok or failed
/// row in any result file of the campaign, then writes `shard-<shard>-of-<of>.jsonl` (every
/// run of the block that has a row) atomically, and each run's series when asked. `version`
/// is recorded in the header. Once `stop` is set no further run starts; the finished ones are
/// written.
pub fn run_shard(
    c: &Campaign,
    exec: &Executor,
    shard: usize,
    of: usize,
    version: &str,
    stop: &AtomicBool,
    done: &(dyn Fn(&Row) + Sync),
) -> Result<ShardOutcome, CampaignError> {
    if of == 0 || shard >= of {
        return Err(CampaignError::Input {
            file: c.file.display().to_string(),
            line: 0,
            key: "--shard".into(),
            why: format!("expected 0 <= shard < of and of > 0, found shard {shard} of {of}"),
        });
    }
    let range = shard_range(shard, of, c.run_count());
    let mut have: Vec<Option<Row>> = vec![None; range.len()];
    for f in scan(c, false)? {
        let theirs = shard_range(f.header.shard, f.header.of, c.run_count());
        if theirs.end <= range.start || theirs.start >= range.end {
            continue;
        }
        for row in rows(c, &f)? {
            let row = row?;
            if range.contains(&row.index) && row.outcome.is_done() {
                have[row.index - range.start].get_or_insert(row);
            }
        }
    }
    let todo: Vec<Run> = range
        .clone()
        .filter(|i| have[i - range.start].is_none())
        .map(|i| c.run(i))
        .collect();
    let skipped = range.len() - todo.len();
    if todo.is_empty() {
        return Ok(ShardOutcome {
            ran: 0,
            skipped,
            written: None,
        });
    }
    let outputs = exec.run_all(&todo, stop, done);
    let io = |path: &Path, source| CampaignError::Io {
        path: path.display().to_string(),
        source,
    };
    let mut ran = 0;
    for (run, out) in todo.iter().zip(outputs) {
        let Some(out) = out else { continue };
        ran += 1;
        if let Some(series) = &out.series {
            let dir = c.results_dir.join("series");
            std::fs::create_dir_all(&dir).map_err(|e| io(&dir, e))?;
            let p = dir.join(format!("{}.csv", run.id()));
            atomic_write(&p, series.as_bytes()).map_err(|e| io(&p, e))?;
        }
        have[run.index - range.start] = Some(out.row);
    }
    let header = ShardHeader {
        frogbench: version.into(),
        campaign: c.name.clone(),
        checksum: c.checksum.clone(),
        shard,
        of,
        runs: range.clone().map(|i| c.run(i).id()).collect(),
    };
    let mut text = json_line(&header);
    for row in have.iter().flatten() {
        text.push_str(&json_line(row));
    }
    std::fs::create_dir_all(&c.results_dir).map_err(|e| io(&c.results_dir, e))?;
    let path = c.results_dir.join(shard_file_name(shard, of));
    atomic_write(&path, text.as_bytes()).map_err(|e| io(&path, e))?;
    Ok(ShardOutcome {
        ran,
        skipped,
        written: Some(path),
    })
}

/// `v` as one line of JSON, newline-terminated (rows and headers hold strings, numbers and
/// lists only: serialising them cannot fail).
pub(super) fn json_line<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default() + "\n"
}

#[cfg(test)]
mod tests {
    use super::{constraint_column, edge_column};

    #[test]
    fn table_columns_are_identifiers_in_the_tools_units() {
        assert_eq!(
            edge_column("max_normal_force_n"),
            ("max_normal_force_kn".into(), 1e-3)
        );
        assert_eq!(
            edge_column("ks_pressure_pa"),
            ("ks_pressure_mpa".into(), 1e-6)
        );
        assert_eq!(edge_column("impact_x_m"), ("impact_x_mm".into(), 1e3));
        assert_eq!(edge_column("ks_t_gamma_n"), ("ks_t_gamma_n".into(), 1.0));
        assert_eq!(
            edge_column("pressure_ratio"),
            ("pressure_ratio".into(), 1.0)
        );
        assert_eq!(
            constraint_column("normal force <= reference"),
            "g_normal_force_le_reference"
        );
        assert_eq!(
            constraint_column("nose width >= 15 mm at impact"),
            "g_nose_width_ge_15_mm_at_impact"
        );
        assert_eq!(constraint_column("g_iml"), "g_iml");
        assert_eq!(constraint_column("no derailment"), "g_no_derailment");
    }
}
