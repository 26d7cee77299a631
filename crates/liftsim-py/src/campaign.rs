//! The campaign library the binding calls, behind one module: the
//! sweep, the merge, the campaign file and its case runner come from
//! `liftsim-campaign` (the code behind `liftsim sweep` / `cargo xtask
//! sweep` and `merge`).
//!
//! [`StoppableRunner`] is the in-process case runner of `liftsim sweep`
//! ([`SimRunner`]'s scenario loading, the engine, the run's typed
//! metrics) with a stop flag: once set, a run in
//! progress ends at its next 1 % and the runs not yet started fail at
//! once, each recorded as failed with the message [`INTERRUPTED`] (so
//! that a resumed sweep runs them again).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

pub use liftsim_campaign::Error as CampaignError;
use liftsim_campaign::reports::ReportOptions;
pub use liftsim_campaign::reports::ReportSummary;
pub use liftsim_campaign::{Campaign, MergeOutcome, Shard, SweepOptions, SweepOutcome};
use liftsim_campaign::{CaseRunner, Plan, RunMetrics, SimRunner, TimeSeries};

/// The message of a case-seed stopped by Ctrl-C.
pub const INTERRUPTED: &str = "interrupted (Ctrl-C)";

/// Loads a campaign file: its seed path and its number of case-seeds.
pub fn load(path: &Path) -> Result<(String, usize), CampaignError> {
    let c = Campaign::load(path)?;
    let units = Plan::new(&c)
        .map(|p| p.shard_units(Shard::ALL).len())
        .unwrap_or(0);
    Ok((c.file.paths.seed.clone(), units))
}

/// Runs a campaign (`liftsim sweep`).
pub fn sweep(opts: &SweepOptions, runner: &StoppableRunner) -> Result<SweepOutcome, CampaignError> {
    liftsim_campaign::sweep(opts, runner)
}

/// Merges shard directories (`liftsim merge`), with the default report
/// (its time series rerun in process).
pub fn merge(out: &Path, dirs: &[PathBuf]) -> Result<MergeOutcome, CampaignError> {
    let seed_path = match dirs.first() {
        Some(d) => Campaign::load(&d.join("campaign.toml"))
            .map(|c| c.file.paths.seed.clone())
            .unwrap_or_else(|_| "sea.seed".to_owned()),
        None => "sea.seed".to_owned(),
    };
    let runner = SimRunner::new(seed_path);
    liftsim_campaign::merge(out, dirs, None, &runner, &ReportOptions::default())
}

/// The in-process case runner with a stop flag and a count of finished
/// case-seeds.
#[derive(Debug)]
pub struct StoppableRunner {
    sim: SimRunner,
    /// Set to stop the campaign.
    pub stop: AtomicBool,
    /// Case-seeds finished (successful or not).
    pub done: AtomicUsize,
}

impl StoppableRunner {
    /// A runner writing the seed to `seed_path` (campaign `paths.seed`).
    pub fn new(seed_path: String) -> Self {
        Self {
            sim: SimRunner::new(seed_path),
            stop: AtomicBool::new(false),
            done: AtomicUsize::new(0),
        }
    }

    fn simulate(
        &self,
        base: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<RunMetrics, String> {
        if self.stop.load(Ordering::Relaxed) {
            return Err(INTERRUPTED.to_owned());
        }
        let scenario = self.sim.scenario(base, overrides, seed)?;
        let result = liftsim_scenario::run_scenario_until(&scenario, &mut |_| {
            if self.stop.load(Ordering::Relaxed) {
                std::ops::ControlFlow::Break(())
            } else {
                std::ops::ControlFlow::Continue(())
            }
        });
        match result {
            Ok(r) => Ok(RunMetrics::from_summary(&r.summary)),
            Err(_) if self.stop.load(Ordering::Relaxed) => Err(INTERRUPTED.to_owned()),
            Err(e) => Err(e.to_string()),
        }
    }
}

impl CaseRunner for StoppableRunner {
    fn run(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<RunMetrics, String> {
        let r = self.simulate(base_scenario, overrides, seed);
        self.done.fetch_add(1, Ordering::Relaxed);
        r
    }

    fn time_series(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<TimeSeries, String> {
        self.sim.time_series(base_scenario, overrides, seed)
    }
}
