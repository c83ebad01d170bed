//! The status of a campaign from its result files: runs ok, failed, in error and missing,
//! the shard files, and the shards without a file.

use super::file::Campaign;
use super::results::{rows, scan, Outcome, ResultFile};
use super::CampaignError;
use serde::Serialize;

/// Runs done, failed, in error and missing, from the result files.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Status {
    /// Runs in the campaign.
    pub runs: usize,
    /// Runs with an `ok` row.
    pub ok: usize,
    /// Runs with a `failed` row.
    pub failed: usize,
    /// Runs whose only rows are `error`.
    pub error: usize,
    /// Runs without a row.
    pub missing: usize,
    /// The first missing runs (at most 20 ids).
    pub missing_runs: Vec<String>,
    /// The shard files: name and number of rows.
    pub files: Vec<(String, usize)>,
    /// For each shard count `of` found in the files: the shard indices without a file.
    pub missing_shards: Vec<(usize, Vec<usize>)>,
}

/// The status of `c` from its result files (streamed, a line at a time).
pub fn status(c: &Campaign) -> Result<Status, CampaignError> {
    let n = c.run_count();
    let files = scan(c, false)?;
    let (best, counts) = best_outcomes(c, &files)?;
    let mut listed = Vec::new();
    let mut ofs: Vec<(usize, Vec<bool>)> = Vec::new();
    for (f, &count) in files.iter().zip(&counts) {
        let name = f.path.file_name().map(|s| s.to_string_lossy().into_owned());
        listed.push((name.unwrap_or_default(), count));
        let h = &f.header;
        match ofs.iter_mut().find(|(k, _)| *k == h.of) {
            Some((_, seen)) => seen[h.shard] = true,
            None => {
                let mut seen = vec![false; h.of];
                seen[h.shard] = true;
                ofs.push((h.of, seen));
            }
        }
    }
    let count = |v: u8| best.iter().filter(|&&b| b == v).count();
    Ok(Status {
        runs: n,
        ok: count(3),
        failed: count(2),
        error: count(1),
        missing: count(0),
        missing_runs: (0..n)
            .filter(|&i| best[i] == 0)
            .take(20)
            .map(|i| c.run(i).id())
            .collect(),
        files: listed,
        missing_shards: ofs
            .into_iter()
            .map(|(k, seen)| (k, (0..k).filter(|&i| !seen[i]).collect()))
            .collect(),
    })
}

/// The best outcome of every run over the result files `files` of `c` (0 no row, 1 `error`,
/// 2 `failed`, 3 `ok`; streamed, one row at a time), and the number of rows of each file.
fn best_outcomes(
    c: &Campaign,
    files: &[ResultFile],
) -> Result<(Vec<u8>, Vec<usize>), CampaignError> {
    let mut best = vec![0u8; c.run_count()];
    let mut counts = Vec::with_capacity(files.len());
    for f in files {
        let mut count = 0;
        for row in rows(c, f)? {
            let row = row?;
            let v = match row.outcome {
                Outcome::Error => 1,
                Outcome::Failed => 2,
                Outcome::Ok => 3,
            };
            best[row.index] = best[row.index].max(v);
            count += 1;
        }
        counts.push(count);
    }
    Ok((best, counts))
}

/// Which runs of `c` still need running (no row, or only `error` rows), by run index, from
/// the result files: what `campaign submit` sends to the queue again.
pub fn pending(c: &Campaign) -> Result<Vec<bool>, CampaignError> {
    let files = scan(c, false)?;
    Ok(best_outcomes(c, &files)?
        .0
        .into_iter()
        .map(|b| b < 2)
        .collect())
}
