//! The integration tests of `testkit`, one test binary with a module
//! per topic (one link instead of one per file).

mod compensator;
mod compensator_figures;
mod composition;
mod control_compensation;
mod control_transfer_sway;
mod engine;
mod reference_path;
mod seabed;
mod time_step;
