//! Running a campaign: the output directory's checks, the parallel run
//! of the case-seeds (own rayon pool, indicatif progress), one atomic
//! record per case-seed, then the reports.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use crate::campaign::{Campaign, CampaignFile};
use crate::cases::{Plan, Shard, Unit};
use crate::error::{Error, Result};
use crate::reports::{ReportOptions, ReportSummary, write_reports};
use crate::runner::CaseRunner;
use crate::store::{
    CaseRecord, Status, campaign_copy, cases_dir, create_dir, read_campaign_copy, read_record,
    remove_stale_temporaries, write_atomic, write_record,
};

/// Options of `cargo xtask sweep`.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The campaign file.
    pub campaign: PathBuf,
    /// The output directory.
    pub out: PathBuf,
    /// Worker threads; `None` for all cores.
    pub jobs: Option<usize>,
    /// The slice of the campaign to run.
    pub shard: Shard,
    /// Skip case-seeds already complete in `out`.
    pub resume: bool,
    /// No progress bar.
    pub quiet: bool,
    /// Keep each run's full output in `out/timeseries/<case-id>/`.
    pub keep_timeseries: bool,
    /// What `report.html` shows.
    pub report: ReportOptions,
}

impl SweepOptions {
    /// Options for the whole campaign into `out`: all cores, no resume,
    /// quiet, nothing kept, the default report.
    pub fn new(campaign: impl Into<PathBuf>, out: impl Into<PathBuf>) -> Self {
        Self {
            campaign: campaign.into(),
            out: out.into(),
            jobs: None,
            shard: Shard::ALL,
            resume: false,
            quiet: true,
            keep_timeseries: false,
            report: ReportOptions::default(),
        }
    }
}

/// Checks the report's case-seed ids against the plan.
pub fn check_series_ids(plan: &Plan, report: &ReportOptions) -> Result<()> {
    match report
        .series
        .iter()
        .find(|id| plan.parse_unit_id(id).is_none())
    {
        Some(id) => Err(Error::Usage(format!(
            "--report-case {id}: not a case-seed of this campaign (ids run from {} to {})",
            plan.unit_id(plan.unit(0)),
            plan.unit_id(plan.unit(plan.n_units().saturating_sub(1)))
        ))),
        None => Ok(()),
    }
}

/// What a sweep did.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOutcome {
    /// Case-seeds of this shard.
    pub shard_units: usize,
    /// Case-seeds run now.
    pub ran: usize,
    /// Case-seeds skipped because complete (`--resume`).
    pub skipped: usize,
    /// Case-seeds run now that failed.
    pub failed_now: usize,
    /// The reports over all records in the directory.
    pub reports: ReportSummary,
}

fn parse_copy(text: &str, path: &Path) -> Result<CampaignFile> {
    toml::from_str(text).map_err(|e| Error::OutputDir {
        path: path.to_owned(),
        message: format!("unreadable campaign copy: {e}"),
    })
}

/// Checks that `out` is empty or holds results of this very campaign
/// (then only with `resume`), and writes the campaign copy.
fn prepare_out_dir(out: &Path, campaign: &Campaign, resume: bool) -> Result<()> {
    create_dir(&cases_dir(out))?;
    let copy = campaign_copy(out);
    match read_campaign_copy(out)? {
        Some(text) => {
            if parse_copy(&text, &copy)? != campaign.file {
                return Err(Error::OutputDir {
                    path: out.to_owned(),
                    message: "holds results of a different campaign; choose another --out"
                        .to_owned(),
                });
            }
            if !resume {
                return Err(Error::OutputDir {
                    path: out.to_owned(),
                    message: "holds results of this campaign already; pass --resume to \
                              continue it, or choose another --out"
                        .to_owned(),
                });
            }
            // Records a killed sweep was writing: rerun below.
            remove_stale_temporaries(out)?;
        }
        None => {
            let has_records = std::fs::read_dir(cases_dir(out))
                .map_err(|e| Error::io(cases_dir(out), e))?
                .next()
                .is_some();
            if has_records {
                return Err(Error::OutputDir {
                    path: out.to_owned(),
                    message: "has case records but no campaign.toml; choose another --out"
                        .to_owned(),
                });
            }
        }
    }
    write_atomic(&copy, campaign.text.as_bytes())
}

/// Whether a stored record is a complete, successful run of `unit`.
fn is_complete(r: &CaseRecord, plan: &Plan, unit: Unit) -> bool {
    r.status == Status::Ok
        && r.case_index == unit.case
        && r.seed_index == unit.seed_index
        && plan.seeds.get(unit.seed_index) == Some(&r.seed)
        && plan.cases.get(unit.case).map(|c| &c.overrides) == Some(&r.overrides)
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".to_owned())
}

/// Runs one unit and builds its record.
fn run_unit(
    runner: &dyn CaseRunner,
    campaign: &Campaign,
    plan: &Plan,
    base: &Path,
    unit: Unit,
    keep_dir: Option<&Path>,
) -> CaseRecord {
    let case_id = plan.unit_id(unit);
    let seed = plan.seeds.get(unit.seed_index).copied().unwrap_or_default();
    let overrides = plan
        .cases
        .get(unit.case)
        .map(|c| c.overrides.clone())
        .unwrap_or_default();
    let result = catch_unwind(AssertUnwindSafe(|| match keep_dir {
        Some(dir) => std::fs::create_dir_all(dir)
            .map_err(|e| format!("{}: {e}", dir.display()))
            .and_then(|()| runner.run_keeping_output(base, &overrides, seed, dir)),
        None => runner.run(base, &overrides, seed),
    }))
    .unwrap_or_else(|p| Err(format!("panic: {}", panic_message(p.as_ref()))));
    let (status, metrics, error) = match result {
        Ok(mut m) => {
            for t in &campaign.file.drop_metrics {
                m.drop_timing(*t);
            }
            (Status::Ok, Some(m), None)
        }
        Err(e) => (Status::Failed, None, Some(e)),
    };
    CaseRecord {
        case_id,
        case_index: unit.case,
        seed_index: unit.seed_index,
        seed,
        overrides,
        status,
        metrics,
        error,
    }
}

/// Runs (a shard of) a campaign into `opts.out` with `runner`, then
/// writes the reports over every record in the directory.
pub fn sweep(opts: &SweepOptions, runner: &dyn CaseRunner) -> Result<SweepOutcome> {
    let campaign = Campaign::load(&opts.campaign)?;
    let plan = Plan::new(&campaign).map_err(|m| Error::CampaignInvalid {
        path: campaign.path.clone(),
        field: "axes".to_owned(),
        value: "(the product)".to_owned(),
        allowed: m,
    })?;
    let base = campaign.base_scenario();
    if !base.is_file() {
        return Err(Error::CampaignInvalid {
            path: campaign.path.clone(),
            field: "base_scenario".to_owned(),
            value: campaign.file.base_scenario.display().to_string(),
            allowed: format!("an existing scenario file ({} not found)", base.display()),
        });
    }
    check_series_ids(&plan, &opts.report)?;
    prepare_out_dir(&opts.out, &campaign, opts.resume)?;

    let units = plan.shard_units(opts.shard);
    let mut todo = Vec::with_capacity(units.len());
    for u in &units {
        let done = opts.resume
            && read_record(&opts.out, &plan.unit_id(*u))
                .ok()
                .flatten()
                .is_some_and(|r| is_complete(&r, &plan, *u));
        if !done {
            todo.push(*u);
        }
    }
    let skipped = units.len() - todo.len();

    let bar = if opts.quiet || todo.is_empty() {
        ProgressBar::hidden()
    } else {
        let b =
            ProgressBar::with_draw_target(Some(todo.len() as u64), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template(
            "{elapsed_precise} [{wide_bar}] {pos}/{len} done, {msg} failed, {per_sec}, ETA {eta}",
        ) {
            b.set_style(style.progress_chars("=> "));
        }
        b.set_message("0");
        b
    };
    let failed = AtomicUsize::new(0);
    let write_error: Mutex<Option<Error>> = Mutex::new(None);
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(j) = opts.jobs {
        pool = pool.num_threads(j.max(1));
    }
    let pool = pool.build().map_err(|e| Error::ThreadPool(e.to_string()))?;
    pool.install(|| {
        todo.par_iter().for_each(|u| {
            let keep = opts
                .keep_timeseries
                .then(|| opts.out.join("timeseries").join(plan.unit_id(*u)));
            let r = run_unit(runner, &campaign, &plan, &base, *u, keep.as_deref());
            if r.status == Status::Failed {
                let n = failed.fetch_add(1, Ordering::Relaxed) + 1;
                bar.set_message(n.to_string());
            }
            if let Err(e) = write_record(&opts.out, &r)
                && let Ok(mut slot) = write_error.lock()
            {
                slot.get_or_insert(e);
            }
            bar.inc(1);
        });
    });
    bar.finish_and_clear();
    if let Some(e) = write_error.into_inner().ok().flatten() {
        return Err(e);
    }
    let reports = write_reports(&opts.out, &campaign, &plan, runner, &opts.report)?;
    Ok(SweepOutcome {
        shard_units: units.len(),
        ran: todo.len(),
        skipped,
        failed_now: failed.into_inner(),
        reports,
    })
}
