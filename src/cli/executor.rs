//! `optimise --executor slurm`: every batch of design points MAM asks for evaluated as a
//! Slurm job array by the job layer (`frogbench_jobs::executor`; docs/campaigns.md, "The
//! optimiser on Slurm"). The local executor (the default) evaluates the batches on this
//! process's threads.

pub use frogbench_jobs::executor::{BatchSpec, SlurmProblem};

/// Where `optimise` evaluates its batches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ExecutorKind {
    /// On this machine's threads.
    #[default]
    Local,
    /// As Slurm job arrays (`sbatch`), one campaign per batch.
    Slurm,
}
