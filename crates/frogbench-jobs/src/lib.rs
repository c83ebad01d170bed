//! frogbench-jobs: the job layer of frogbench, between the study layer (what is computed) and
//! the binary (who asks and who shows it).
//!
//! - [`worker`]: a background thread per family of runs with a latest-wins slot per kind of
//!   run (design, reference): a new job replaces the queued one, each answer carries the tag
//!   the caller gave its job, a panicking run is a failed run;
//! - [`optimisation`]: an optimisation of the thesis' problems on its own thread, its progress
//!   and its end as callbacks, stopped by a flag after the current iteration;
//! - [`slurm`]: Slurm's commands (the job-array script, `sbatch`, `squeue`, `sacct`,
//!   `scancel`, each killed after a timeout);
//! - [`submission`]: a campaign as a job array (the shards with runs missing), the record of
//!   the submissions and Slurm's view of each;
//! - [`executor`]: an optimiser's batches of points as problem-mode campaigns on Slurm, read
//!   back as the problem's evaluations.
//!
//! Nothing here prints or touches a terminal; callers turn the callbacks into their messages.

pub mod executor;
pub mod optimisation;
pub mod slurm;
pub mod submission;
pub mod worker;

/// The text of a caught panic's payload (a `&str` or `String` message, else a placeholder).
pub use frogbench_study::run::panic_message;
