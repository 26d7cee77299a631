//! The `sweep` and `merge` command lines (clap definitions and what they
//! run), one implementation for `liftsim sweep` / `liftsim merge` and
//! `cargo xtask sweep` / `cargo xtask merge`, so the two are the same
//! command. docs/campaigns.md documents every option.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Args, ValueEnum};

use crate::reports::{ReportOptions, ReportSummary};
use crate::{Campaign, CaseRunner, Error, ProcessRunner, Result, Shard, SimRunner, SweepOptions};
use crate::{SyntheticRunner, memory};

/// Which case runner a sweep uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RunnerKind {
    /// In-process: the simulator called on the worker threads.
    Sim,
    /// The `liftsim` binary, one process per case-seed.
    Process,
    /// The synthetic stand-in (tests, performance of the machinery).
    Synthetic,
}

/// The runner options `sweep` and `merge` share (`merge` reruns the
/// report's case-seeds).
#[derive(Debug, Clone, Args)]
pub struct RunnerArgs {
    /// The case runner.
    #[arg(long, value_enum, default_value = "sim")]
    pub runner: RunnerKind,
    /// With `--runner synthetic`: busy-loop iterations per run (a CPU
    /// cost for measuring parallel scaling).
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub synthetic_spin: u64,
    /// With `--runner process`: the `liftsim` executable [default: $LIFTSIM,
    /// else next to this executable, else on the PATH].
    #[arg(long, value_name = "PATH")]
    pub liftsim: Option<PathBuf>,
    /// The case-seed whose time series report.html plots, e.g. c0012-s03
    /// (repeatable) [default: the run with the largest maximum tension].
    #[arg(long = "report-case", value_name = "ID")]
    pub report_case: Vec<String>,
}

impl RunnerArgs {
    /// The runner for `campaign` (its seed path).
    pub fn runner(&self, campaign: &Campaign) -> Box<dyn CaseRunner> {
        let seed_path = campaign.file.paths.seed.clone();
        match self.runner {
            RunnerKind::Sim => Box::new(SimRunner::new(seed_path)),
            RunnerKind::Process => {
                let program = self
                    .liftsim
                    .clone()
                    .unwrap_or_else(ProcessRunner::default_program);
                Box::new(ProcessRunner::new(program, seed_path))
            }
            RunnerKind::Synthetic => Box::new(SyntheticRunner {
                spin: self.synthetic_spin,
                ..Default::default()
            }),
        }
    }

    /// What the HTML report shows.
    pub fn report(&self) -> ReportOptions {
        ReportOptions {
            series: self.report_case.clone(),
        }
    }
}

/// `sweep CAMPAIGN.toml [options]`.
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// The campaign file.
    #[arg(value_name = "CAMPAIGN.toml")]
    pub campaign: PathBuf,
    /// Output directory [default: out/campaigns/<campaign file stem>].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Worker threads [default: all cores].
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Run only slice I (0-based) of N, e.g. `--shard 2/8`.
    #[arg(long, default_value = "0/1", value_name = "I/N")]
    pub shard: Shard,
    /// Skip case-seeds already complete in the output directory.
    #[arg(long)]
    pub resume: bool,
    /// No progress bar and no summary.
    #[arg(long)]
    pub quiet: bool,
    /// Keep each run's full output under DIR/timeseries/<case-id>/.
    #[arg(long)]
    pub keep_timeseries: bool,
    /// Print wall time and peak memory at the end (on stderr).
    #[arg(long)]
    pub verbose: bool,
    /// The runner and the report's time series.
    #[command(flatten)]
    pub runner: RunnerArgs,
}

/// `merge [--out DIR] DIR...`.
#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// Output directory [default: the first DIR].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// The shards' output directories.
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// The campaign file the shards ran: report.html's time series need
    /// its base scenario [default: none, the report says so].
    #[arg(long, value_name = "CAMPAIGN.toml")]
    pub campaign: Option<PathBuf>,
    /// No summary.
    #[arg(long)]
    pub quiet: bool,
    /// The runner and the report's time series.
    #[command(flatten)]
    pub runner: RunnerArgs,
}

/// How a command ended when it did not fail outright.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Every case-seed of the directory ran.
    Complete,
    /// Some case-seeds failed (recorded) or, after a merge, are missing:
    /// exit code 1.
    Incomplete {
        /// Failed runs.
        failed: usize,
        /// Case-seeds without a record.
        missing: usize,
    },
}

impl Outcome {
    fn of(r: &ReportSummary, count_missing: bool) -> Self {
        let missing = if count_missing { r.missing } else { 0 };
        if r.failed > 0 || missing > 0 {
            Self::Incomplete {
                failed: r.failed,
                missing,
            }
        } else {
            Self::Complete
        }
    }

    /// The process exit code: 0 or 1.
    pub fn exit_code(self) -> u8 {
        match self {
            Self::Complete => 0,
            Self::Incomplete { .. } => 1,
        }
    }
}

fn print_reports(out: &mut dyn Write, dir: &Path, r: &ReportSummary) -> Result<()> {
    writeln!(
        out,
        "{} case-seed records ({} failed, {} missing) in {}",
        r.records,
        r.failed,
        r.missing,
        dir.display()
    )?;
    for f in &r.files {
        writeln!(out, "  {}", dir.join(f).display())?;
    }
    Ok(())
}

/// Runs `sweep`, printing its summary to `out` unless quiet.
pub fn sweep(args: &SweepArgs, out: &mut dyn Write) -> Result<Outcome> {
    let start = Instant::now();
    let stem = args
        .campaign
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "campaign".to_owned());
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/campaigns").join(stem));
    let campaign = Campaign::load(&args.campaign)?;
    if args.runner.runner == RunnerKind::Sim && cfg!(debug_assertions) && !args.quiet {
        eprintln!(
            "warning: this is a debug build; the in-process simulator runs ~24x slower \
             than in release (cargo build --release)"
        );
    }
    let runner = args.runner.runner(&campaign);
    let opts = SweepOptions {
        campaign: args.campaign.clone(),
        out: dir.clone(),
        jobs: args.jobs,
        shard: args.shard,
        resume: args.resume,
        quiet: args.quiet,
        keep_timeseries: args.keep_timeseries,
        report: args.runner.report(),
    };
    let outcome = crate::sweep(&opts, runner.as_ref())?;
    if !args.quiet {
        writeln!(
            out,
            "shard {}/{}: {} case-seeds, {} run ({} failed), {} already complete",
            args.shard.index,
            args.shard.count,
            outcome.shard_units,
            outcome.ran,
            outcome.failed_now,
            outcome.skipped
        )?;
        print_reports(out, &dir, &outcome.reports)?;
    }
    if args.verbose {
        let peak = memory::peak_rss_kib().map_or_else(
            || "unknown".to_owned(),
            |k| format!("{:.1} MiB", k as f64 / 1024.0),
        );
        eprintln!(
            "wall time {:.2} s, peak memory (VmHWM) {peak}",
            start.elapsed().as_secs_f64()
        );
    }
    Ok(Outcome::of(&outcome.reports, false))
}

/// Runs `merge`, printing its summary to `out` unless quiet.
pub fn merge(args: &MergeArgs, out: &mut dyn Write) -> Result<Outcome> {
    let Some(first) = args.dirs.first() else {
        return Err(Error::Usage("merge: give at least one directory".into()));
    };
    let dir = args.out.clone().unwrap_or_else(|| first.clone());
    let campaign = match &args.campaign {
        Some(path) => Campaign::load(path)?,
        None => Campaign::from_toml(
            &crate::merge::campaign_text(first)?,
            &crate::store::campaign_copy(first),
        )?,
    };
    let runner = args.runner.runner(&campaign);
    let m = crate::merge(
        &dir,
        &args.dirs,
        args.campaign.as_deref(),
        runner.as_ref(),
        &args.runner.report(),
    )?;
    if !args.quiet {
        writeln!(out, "copied {} records", m.copied)?;
        print_reports(out, &dir, &m.reports)?;
    }
    Ok(Outcome::of(&m.reports, true))
}
