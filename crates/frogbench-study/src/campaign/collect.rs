//! Collecting a campaign's results: the shard files merged in run order (each file is in run
//! order; a run found in several files counts once, its best row: ok, failed, then error),
//! streamed twice (first the sums, then the deviations from the means), so memory holds one
//! row per shard file and one accumulator per design and value, never the run list.
//!
//! Writes (each atomically) `results.csv`, `results.jsonl` (one row per run with a row, in run
//! order), `summary.csv`, `summary.json` (per design over the other axes: mean, standard
//! deviation, RSD and worst case of the objective and of every value; the robust objective of
//! Paper E 6) and `spread.svg`.

use super::file::Campaign;
use super::results::{
    constraint_column, edge_column, json_line, rows, scan, Outcome, ResultFile, Row,
};
use super::CampaignError;
use crate::fsutil::{atomic_write, atomic_write_with};
use crate::optim::{Spread, SpreadDeviations, SpreadSum};
use serde::Serialize;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::path::{Path, PathBuf};

/// Statistics of one quantity of one design over its ok runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stat {
    /// The quantity (`objective` or a value's name).
    pub name: String,
    /// Number of ok runs with a value.
    pub n: usize,
    /// Mean, sample standard deviation (n - 1), RSD (`None` without values).
    pub spread: Option<Spread>,
    /// Smallest and largest value.
    pub range: Option<(f64, f64)>,
    /// The worst case: the largest value (the smallest for `s_wheel_min_m`; none for
    /// positions and the static load).
    pub worst: Option<f64>,
}

/// Paper E 6's robust objective of a design over the campaign's cases: `mean(F) / mean_ref(F)`
/// and `g_rsd = RSD / 0.05`, with eq. 20's penalty when a constraint is violated in a case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Robust {
    /// `mean(F) / mean(F_ref)`.
    pub objective: f64,
    /// The RSD used (the design's, or the penalty).
    pub rsd_used: f64,
    /// `rsd_used / 0.05`.
    pub g_rsd: f64,
    /// A constraint is violated (`g > 1`) in some case.
    pub infeasible: bool,
}

/// The summary of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignSummary {
    /// Position on the designs axis (0: the reference).
    pub design: usize,
    /// Its label.
    pub label: String,
    /// Runs of the design, and how many are ok, failed, in error, missing.
    pub runs: usize,
    /// Ok runs.
    pub ok: usize,
    /// Failed runs.
    pub failed: usize,
    /// Runs in error.
    pub error: usize,
    /// Runs without a row.
    pub missing: usize,
    /// The objective.
    pub objective: Stat,
    /// The robust objective, when every run of the design is ok.
    pub robust: Option<Robust>,
    /// The worst value of each constraint over the ok runs.
    pub constraints: Vec<(String, f64)>,
    /// The values (indices, ratios).
    pub values: Vec<Stat>,
}

/// What [`collect`] wrote.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Collected {
    /// `results.csv`, `results.jsonl`, `summary.csv`, `summary.json`, `spread.svg`.
    pub files: Vec<PathBuf>,
    /// Rows written (runs with a row).
    pub rows: usize,
    /// Runs without a row.
    pub missing: usize,
    /// Per design.
    pub designs: Vec<DesignSummary>,
}

fn rank(o: Outcome) -> u8 {
    match o {
        Outcome::Ok => 2,
        Outcome::Failed => 1,
        Outcome::Error => 0,
    }
}

type RowIter<'a> = Box<dyn Iterator<Item = Result<Row, CampaignError>> + 'a>;

/// The rows of every file merged in run order, one (the best) per run.
struct Merged<'a> {
    iters: Vec<RowIter<'a>>,
    heads: Vec<Option<Row>>,
    heap: BinaryHeap<Reverse<(usize, usize)>>,
    files: &'a [ResultFile],
}

impl<'a> Merged<'a> {
    fn new(c: &'a Campaign, files: &'a [ResultFile]) -> Result<Self, CampaignError> {
        let mut m = Merged {
            iters: Vec::new(),
            heads: Vec::new(),
            heap: BinaryHeap::new(),
            files,
        };
        for (k, f) in files.iter().enumerate() {
            m.iters.push(Box::new(rows(c, f)?));
            m.heads.push(None);
            m.advance(k, None)?;
        }
        Ok(m)
    }

    fn advance(&mut self, k: usize, after: Option<usize>) -> Result<(), CampaignError> {
        if let Some(row) = self.iters[k].next().transpose()? {
            if after.is_some_and(|a| row.index <= a) {
                return Err(CampaignError::Results {
                    path: self.files[k].path.display().to_string(),
                    why: format!("run {} is not in run order", row.run),
                });
            }
            self.heap.push(Reverse((row.index, k)));
            self.heads[k] = Some(row);
        }
        Ok(())
    }

    fn next_row(&mut self) -> Result<Option<Row>, CampaignError> {
        let Some(Reverse((index, k))) = self.heap.pop() else {
            return Ok(None);
        };
        let mut best = self.heads[k].take();
        self.advance(k, Some(index))?;
        while let Some(&Reverse((i, j))) = self.heap.peek() {
            if i != index {
                break;
            }
            self.heap.pop();
            let other = self.heads[j].take();
            if let (Some(b), Some(o)) = (&best, &other) {
                if rank(o.outcome) > rank(b.outcome) {
                    best = other;
                }
            }
            self.advance(j, Some(index))?;
        }
        Ok(best)
    }
}

/// Streams every row of `c` once, in run order.
fn each_row(
    c: &Campaign,
    files: &[ResultFile],
    mut f: impl FnMut(Row) -> Result<(), CampaignError>,
) -> Result<(), CampaignError> {
    let mut m = Merged::new(c, files)?;
    while let Some(row) = m.next_row()? {
        f(row)?;
    }
    Ok(())
}

/// How the worst case of a value is taken.
fn worst_of(name: &str) -> Option<fn(f64, f64) -> f64> {
    match name {
        "s_wheel_min_m" => Some(f64::min),
        "impact_x_m" | "static_wheel_load_n" => None,
        _ => Some(f64::max),
    }
}

#[derive(Clone)]
pub(super) struct Quantity {
    sum: SpreadSum,
    dev: Option<SpreadDeviations>,
    worst: Option<f64>,
    range: Option<(f64, f64)>,
}

impl Quantity {
    pub(super) fn new() -> Self {
        Self {
            sum: SpreadSum::default(),
            dev: None,
            worst: None,
            range: None,
        }
    }

    fn first(&mut self, name: &str, v: f64) {
        self.sum.add(v);
        self.range = Some(self.range.map_or((v, v), |(a, b)| (a.min(v), b.max(v))));
        if let Some(w) = worst_of(name) {
            self.worst = Some(self.worst.map_or(v, |a| w(a, v)));
        }
    }

    fn second(&mut self, v: f64) {
        self.dev
            .get_or_insert_with(|| SpreadDeviations::new(&self.sum))
            .add(v);
    }

    pub(super) fn stat(&self, name: &str) -> Stat {
        let n = self.sum.count();
        Stat {
            name: name.into(),
            n,
            spread: (n > 0).then(|| {
                self.dev
                    .unwrap_or_else(|| SpreadDeviations::new(&self.sum))
                    .spread()
            }),
            range: self.range,
            worst: self.worst,
        }
    }
}

pub(super) struct Acc {
    pub(super) counts: [usize; 3],
    pub(super) objective: Quantity,
    pub(super) values: Vec<Option<Quantity>>,
    pub(super) constraints: Vec<Option<f64>>,
}

/// Index of `name` in `names`, added when new.
fn slot(names: &mut Vec<String>, name: &str) -> usize {
    names.iter().position(|n| n == name).unwrap_or_else(|| {
        names.push(name.into());
        names.len() - 1
    })
}

pub(super) fn csv_error(e: csv::Error) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

/// A table cell: the value, or empty when there is none or it is not finite.
pub(super) fn num(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite())
        .map_or(String::new(), |x| x.to_string())
}

/// Collects `c`'s results (module docs); `Err` on a result file that is not the campaign's.
pub fn collect(c: &Campaign) -> Result<Collected, CampaignError> {
    let files = scan(c, false)?;
    let nd = c.designs.len();
    let mut acc: Vec<Acc> = (0..nd)
        .map(|_| Acc {
            counts: [0; 3],
            objective: Quantity::new(),
            values: Vec::new(),
            constraints: Vec::new(),
        })
        .collect();
    let (mut value_names, mut constraint_names) = (Vec::new(), Vec::new());
    let mut count = 0;
    each_row(c, &files, |row| {
        count += 1;
        let a = &mut acc[c.run(row.index).design()];
        a.counts[rank(row.outcome) as usize] += 1;
        if row.outcome != Outcome::Ok {
            return Ok(());
        }
        if let Some(v) = row.objective {
            a.objective.first("objective", v);
        }
        for nv in &row.values {
            let k = slot(&mut value_names, &nv.name);
            a.values.resize(a.values.len().max(k + 1), None);
            if let Some(v) = nv.value {
                a.values[k]
                    .get_or_insert_with(Quantity::new)
                    .first(&nv.name, v);
            }
        }
        for g in &row.constraints {
            let k = slot(&mut constraint_names, &g.name);
            a.constraints.resize(a.constraints.len().max(k + 1), None);
            let v = g.value.unwrap_or(f64::INFINITY);
            a.constraints[k] = Some(a.constraints[k].map_or(v, |w: f64| w.max(v)));
        }
        Ok(())
    })?;
    let dir = &c.results_dir;
    std::fs::create_dir_all(dir).map_err(|source| io_err(dir, source))?;
    let csv_path = dir.join("results.csv");
    let jsonl_path = dir.join("results.jsonl");
    let mut failure: Option<CampaignError> = None;
    let header: Vec<String> = [
        "run",
        "index",
        "design",
        "design_values",
        "wheel",
        "alignment",
        "speed_kmh",
        "static_wheel_load_kn",
        "friction",
        "vehicle",
        "outcome",
        "reason",
        "objective",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain(constraint_names.iter().map(|n| constraint_column(n)))
    .chain(value_names.iter().map(|n| edge_column(n).0))
    .collect();
    let written = atomic_write_with(&csv_path, |wc| {
        atomic_write_with(&jsonl_path, |wj| {
            let mut csv = csv::Writer::from_writer(&mut *wc);
            csv.write_record(&header).map_err(csv_error)?;
            let r = each_row(c, &files, |row| {
                let io = |e: std::io::Error| io_err(&csv_path, e);
                wj.write_all(json_line(&row).as_bytes()).map_err(io)?;
                csv.write_record(csv_record(&row, &constraint_names, &value_names))
                    .map_err(|e| io(csv_error(e)))?;
                let a = &mut acc[c.run(row.index).design()];
                if row.outcome == Outcome::Ok {
                    if let Some(v) = row.objective {
                        a.objective.second(v);
                    }
                    for nv in &row.values {
                        let k = value_names.iter().position(|n| *n == nv.name);
                        let q = k.and_then(|k| a.values.get_mut(k)).and_then(|q| q.as_mut());
                        if let (Some(v), Some(q)) = (nv.value, q) {
                            q.second(v);
                        }
                    }
                }
                Ok(())
            });
            if let Err(e) = r {
                failure = Some(e);
                return Err(std::io::Error::other("collect failed"));
            }
            csv.flush()
        })
    });
    if let Some(e) = failure {
        return Err(e);
    }
    written.map_err(|e| io_err(&csv_path, e))?;
    let designs = super::summary::summaries(c, &acc, &value_names, &constraint_names);
    let summary_json = dir.join("summary.json");
    let summary_csv = dir.join("summary.csv");
    let svg = dir.join("spread.svg");
    let json = serde_json::to_string_pretty(&designs).unwrap_or_default() + "\n";
    atomic_write(&summary_json, json.as_bytes()).map_err(|e| io_err(&summary_json, e))?;
    let text = super::summary::summary_csv_text(&designs, &value_names)
        .map_err(|e| io_err(&summary_csv, e))?;
    atomic_write(&summary_csv, text.as_bytes()).map_err(|e| io_err(&summary_csv, e))?;
    let plot = super::svg::spread_svg(&c.name, &designs);
    atomic_write(&svg, plot.as_bytes()).map_err(|e| io_err(&svg, e))?;
    Ok(Collected {
        files: vec![csv_path, jsonl_path, summary_csv, summary_json, svg],
        rows: count,
        missing: c.run_count() - count,
        designs,
    })
}

fn io_err(path: &Path, source: std::io::Error) -> CampaignError {
    CampaignError::Io {
        path: path.display().to_string(),
        source,
    }
}

fn csv_record(row: &Row, constraints: &[String], values: &[String]) -> Vec<String> {
    let i = &row.inputs;
    let dv = i.design_values.as_ref().map_or(String::new(), |v| {
        v.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    });
    let mut r = vec![
        row.run.clone(),
        row.index.to_string(),
        i.design.clone(),
        dv,
        i.wheel.clone(),
        i.alignment.clone(),
        i.speed_kmh.to_string(),
        i.static_wheel_load_kn.to_string(),
        i.friction.to_string(),
        i.vehicle.clone(),
        row.outcome.name().into(),
        row.reason.clone().unwrap_or_default(),
        num(row.objective),
    ];
    let find = |list: &[super::results::Named], n: &str, k: f64| {
        num(list
            .iter()
            .find(|v| v.name == n)
            .and_then(|v| v.value)
            .map(|v| v * k))
    };
    r.extend(constraints.iter().map(|n| find(&row.constraints, n, 1.0)));
    r.extend(
        values
            .iter()
            .map(|n| find(&row.values, n, edge_column(n).1)),
    );
    r
}
