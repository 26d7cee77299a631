//! The integration tests of `liftsim-campaign`, one test binary with a
//! module per topic (one link instead of one per file).

mod report_html;
mod sim_runner;
mod sweep;
