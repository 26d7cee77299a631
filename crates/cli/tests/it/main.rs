//! The integration tests of `cli`, one test binary with a module
//! per topic (one link instead of one per file).

mod cli_dnv_splash;
mod cli_modes;
mod cli_rao;
mod cli_run;
mod cli_scenario;
mod cli_sweep;
mod cli_waves;
mod cli_windows;
mod docs_theory;
mod props;
