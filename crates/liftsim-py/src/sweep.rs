//! `sweep` and `merge`: a campaign run as `cargo xtask sweep` runs it
//! (the same case runner, rayon pool, records and reports, through
//! [`crate::campaign`]), with the GIL released. The campaign runs on a
//! worker thread while the calling thread, every 0.1 s, checks for
//! signals (Ctrl-C sets the runner's stop flag: the campaign ends within
//! a step's 1 %, its reports are written, then `KeyboardInterrupt` is
//! raised) and reports progress.

use std::path::PathBuf;
use std::sync::atomic::Ordering;
use std::time::Duration;

use pyo3::prelude::*;

use crate::campaign::{self, Shard, StoppableRunner, SweepOptions};
use crate::error::{Error, Result};

/// What a sweep or merge did, as `(key, value)` pairs for a dict.
type Outcome = Vec<(&'static str, Py<PyAny>)>;

fn reports(py: Python<'_>, r: &campaign::ReportSummary, out: &mut Outcome) -> PyResult<()> {
    out.push(("records", r.records.into_pyobject(py)?.into_any().unbind()));
    out.push(("failed", r.failed.into_pyobject(py)?.into_any().unbind()));
    out.push(("missing", r.missing.into_pyobject(py)?.into_any().unbind()));
    let files: Vec<String> = r.files.iter().map(|f| f.display().to_string()).collect();
    out.push(("files", files.into_pyobject(py)?.into_any().unbind()));
    Ok(())
}

/// Runs a campaign file into `out` (as `cargo xtask sweep CAMPAIGN --out
/// OUT`); `progress(done, total)` is called every 0.1 s with the
/// case-seeds finished.
#[pyfunction]
#[pyo3(signature = (campaign, out, jobs = None, resume = false, progress = None))]
pub fn sweep(
    py: Python<'_>,
    campaign: PathBuf,
    out: PathBuf,
    jobs: Option<usize>,
    resume: bool,
    progress: Option<Py<PyAny>>,
) -> PyResult<Outcome> {
    let (seed_path, total) = campaign::load(&campaign).map_err(Error::from)?;
    let runner = StoppableRunner::new(seed_path);
    let opts = SweepOptions {
        campaign,
        out,
        jobs,
        shard: Shard::ALL,
        resume,
        quiet: true,
        keep_timeseries: false,
        report: Default::default(),
    };
    let mut raised: Option<PyErr> = None;
    let result = py.detach(|| {
        std::thread::scope(|s| {
            let worker = s.spawn(|| campaign::sweep(&opts, &runner));
            let mut last = usize::MAX;
            while !worker.is_finished() {
                std::thread::sleep(Duration::from_millis(100));
                if raised.is_some() {
                    continue;
                }
                let done = runner.done.load(Ordering::Relaxed);
                let r = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    if let Some(cb) = &progress
                        && done != last
                    {
                        cb.call1(py, (done, total))?;
                    }
                    Ok(())
                });
                last = done;
                if let Err(e) = r {
                    runner.stop.store(true, Ordering::Relaxed);
                    raised = Some(e);
                }
            }
            worker
                .join()
                .map_err(|_| Error::Panic("the campaign's worker thread panicked".into()))
        })
    });
    if let Some(cb) = &progress
        && raised.is_none()
    {
        cb.call1(py, (runner.done.load(Ordering::Relaxed), total))?;
    }
    let outcome = result?.map_err(Error::from);
    if let Some(e) = raised {
        return Err(e);
    }
    let o = outcome?;
    let mut d: Outcome = vec![
        (
            "shard_units",
            o.shard_units.into_pyobject(py)?.into_any().unbind(),
        ),
        ("ran", o.ran.into_pyobject(py)?.into_any().unbind()),
        ("skipped", o.skipped.into_pyobject(py)?.into_any().unbind()),
        (
            "failed_now",
            o.failed_now.into_pyobject(py)?.into_any().unbind(),
        ),
    ];
    reports(py, &o.reports, &mut d)?;
    Ok(d)
}

/// Merges shard directories into `out` (as `cargo xtask merge OUT
/// DIR...`).
#[pyfunction]
pub fn merge(py: Python<'_>, out: PathBuf, dirs: Vec<PathBuf>) -> PyResult<Outcome> {
    let o = py
        .detach(|| campaign::merge(&out, &dirs))
        .map_err(Error::from)?;
    let mut d: Outcome = vec![("copied", o.copied.into_pyobject(py)?.into_any().unbind())];
    reports(py, &o.reports, &mut d)?;
    Ok(d)
}

/// A CSV file (a campaign's `stats.csv`, `operability.csv`, ...) as
/// `(name, array)` columns.
#[pyfunction]
pub fn read_table(py: Python<'_>, path: PathBuf) -> PyResult<Vec<(String, Py<PyAny>)>> {
    let columns = py.detach(|| -> Result<crate::table::Columns> {
        let bytes =
            std::fs::read(&path).map_err(|e| Error::Io(format!("{}: {e}", path.display())))?;
        crate::table::parse(&bytes, &path.display().to_string())
    })?;
    crate::table::to_python(py, columns)
}
