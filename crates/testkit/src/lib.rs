//! `liftsim-testkit`: test support shared by the liftsim crates (never a
//! dependency of a library; `cargo xtask tidy` checks it is only ever a
//! dev-dependency).
//!
//! * [`scenarios`]: the bundled scenarios by name with `--set` overrides,
//!   loaded and run.
//! * [`cli`]: running a workspace binary and reading its output (exit
//!   codes, one-line errors, CSV).
//! * [`models`]: test models with their reference solutions (the thesis
//!   lift, a regular sea, the bundled vessel).
//! * [`control_harness`]: the control figures' runs (full runner with a
//!   recording controller), shared by their tests and examples.
//! * [`transfer_sway`]: the deck-landing and sway figures' runs.
//! * [`compensator_cases`]: the passive, active and hybrid compensators'
//!   figures.

pub mod cli;
pub mod compensator_cases;
pub mod control_harness;
pub mod models;
pub mod scenarios;
pub mod transfer_sway;
