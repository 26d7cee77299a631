//! `liftsim-campaign`: sea-state campaigns, what `liftsim sweep`,
//! `liftsim merge` and `cargo xtask sweep` run (docs/campaigns.md).
//!
//! A campaign file ([`campaign`]) names a base scenario and axes;
//! [`cases`] enumerates their Cartesian product with a seed list;
//! [`execute`] runs the case-seeds in parallel through a
//! [`runner::CaseRunner`] (in-process [`sim::SimRunner`] by default),
//! storing one record per case-seed ([`store`]) with the run's typed
//! [`metrics::RunMetrics`]; [`reports`] turns the records into CSV tables
//! ([`stats`], [`criteria`]), operability tables ([`operability`]), SVG
//! plots ([`plots`]) and the HTML report ([`html`]); [`merge`] joins the
//! output directories of shards.
//!
//! * [`metrics`]: the record's metrics and [`metrics::Metric`], each by name.
//! * [`timeseries`]: a case-seed's time series for the report.
//! * [`synthetic`]: a stand-in runner for tests and timing.
//! * [`memory`]: the process's peak memory.
//! * [`error`]: the crate's error enum.
//! * `command` (feature `cli`): the `sweep` and `merge` command lines.

pub mod campaign;
pub mod cases;
#[cfg(feature = "cli")]
pub mod command;
pub mod criteria;
pub mod error;
pub mod execute;
pub mod html;
pub mod memory;
pub mod merge;
pub mod metrics;
pub mod operability;
pub mod plots;
pub mod reports;
pub mod runner;
pub mod sim;
pub mod stats;
pub mod store;
pub mod synthetic;
pub mod timeseries;

pub use campaign::Campaign;
pub use cases::{Plan, Shard};
pub use error::{Error, Result};
pub use execute::{SweepOptions, SweepOutcome, sweep};
pub use merge::{MergeOutcome, merge};
pub use metrics::{Metric, RunMetrics};
pub use runner::{CaseRunner, ProcessRunner};
pub use sim::SimRunner;
pub use synthetic::SyntheticRunner;
pub use timeseries::TimeSeries;
