//! The integration tests of `xtask`, one test binary with a module
//! per topic (one link instead of one per file).

mod cli;
mod sim_runner;
mod sweep;
mod tidy;
mod validation_doc;
