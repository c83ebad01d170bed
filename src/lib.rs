//! frogbench: the command line and the terminal workbench on top of the study layer (`frogbench_study`), the models (`frogbench_models`) and the optimisation library (`frogbench_optim`).
//!
//! `app` is the workbench's pure state and actions, `ui` draws one frame from it, `tui` owns
//! the terminal, the threads and the files, `cli` parses the command line. The computations
//! are in the engine crate. See `docs/architecture.md`.

pub mod app;
pub mod cli;
pub mod tui;
pub mod ui;
