//! The integration tests of `liftsim-campaign`, one test binary with a
//! module per topic (one link instead of one per file).

mod bundled;
mod committed_results;
mod report_html;
mod sim_runner;
mod sweep;
