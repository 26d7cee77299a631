//! The integration tests of `liftsim-campaign`, one test binary with a
//! module per topic (one link instead of one per file).

mod sim_runner;
mod sweep;
