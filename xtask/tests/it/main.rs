//! The integration tests of `xtask`, one test binary with a module
//! per topic (one link instead of one per file).

mod cli;
mod results;
mod tidy;
mod validation_doc;
