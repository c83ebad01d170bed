//! Campaigns (`docs/campaigns.md`): a TOML file naming a base session and axes
//! (designs, wheel profiles, alignments, speeds, static loads, friction, vehicles) whose
//! product is a list of runs, each one moving-track passage (passage mode) or one evaluation of
//! a thesis problem (problem mode), each with a stable id.
//!
//! - [`file`]: the campaign file, read and checked, every file it names read up front;
//! - [`runs`]: the run list, run ids, shards (contiguous blocks of the run list);
//! - [`execute`]: running runs, the reference design's passage per case cached in the
//!   [`Executor`], the runs of one design on its crossing prepared once;
//! - [`results`]: result rows and shard files (`shard-<i>-of-<k>.jsonl`), written atomically;
//!   status from the result files;
//! - [`status`]: runs done, failed, in error, missing;
//! - [`collect`]: the results table and the summary per design, streamed from the shard files;
//! - [`svg`]: the spread per design.
//!
//! Nothing here reads a clock or prints: the CLI times calibrations and draws progress.

mod axes;
pub mod collect;
pub mod execute;
pub mod file;
pub mod results;
pub mod runs;
pub mod status;
mod summary;
pub mod svg;
#[cfg(test)]
mod tests;

pub use collect::{collect, Collected, DesignSummary, Stat};
pub use execute::{Executor, RunOutput};
pub use file::{
    problem_table, Campaign, CarriedReference, Design, DesignKind, Mode, Outputs, VehicleAxis,
};
pub use results::{
    run_shard, scan, Outcome, ResultFile, Row, RunInputs, ShardHeader, ShardOutcome,
};
pub use runs::{Run, AXES};
pub use status::{pending, status, Status};

use thiserror::Error;

/// Why a campaign could not be read, run or collected.
#[derive(Debug, Error)]
pub enum CampaignError {
    /// The campaign file or a file it names is wrong (bad input).
    #[error("{file}{}: {key}: {why}", crate::session::line_suffix(*line))]
    Input {
        /// The file.
        file: String,
        /// 1-based line of the key (0 if unknown, then not shown).
        line: usize,
        /// Dotted key, e.g. `axes.speeds_kmh[1]`.
        key: String,
        /// What was expected.
        why: String,
    },
    /// A result file that cannot be used with this campaign: of another campaign, of a changed
    /// campaign (checksum), unreadable or malformed (bad input: the user's folder).
    #[error("{path}: {why}")]
    Results {
        /// The result file.
        path: String,
        /// What is wrong.
        why: String,
    },
    /// A file could not be written (not the user's input).
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl CampaignError {
    /// Whether the error is the user's input (CLI exit 2) rather than an internal failure.
    pub fn is_input(&self) -> bool {
        !matches!(self, CampaignError::Io { .. })
    }
}
