//! The report files of an output directory, built from the stored case
//! records in unit order (so they do not depend on thread count or
//! sharding): `cases.csv`, `stats.csv`, `operability.csv`, `gain.csv` and
//! the plots. Records are streamed case by case; only per-case counters
//! stay in memory.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::campaign::Campaign;
use crate::cases::{Plan, Role, Unit};
use crate::criteria::{judge, operable};
use crate::error::{Error, Result};
use crate::html::{self, Page, Series};
use crate::metrics::{Extreme, Kind, Metric, RunMetrics};
use crate::operability::{OperabilityTable, build_tables};
use crate::plots;
use crate::runner::CaseRunner;
use crate::stats::{moments, most_probable_maximum, most_probable_minimum};
use crate::store::{CaseRecord, Status, read_record, write_atomic};

/// Per-case counts over the seeds present.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CaseCounts {
    /// Records present.
    pub present: usize,
    /// Runs that completed.
    pub ok: usize,
    /// Runs that completed and met every criterion.
    pub pass: usize,
}

/// What the reports found.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportSummary {
    /// Records present.
    pub records: usize,
    /// Of which failed runs.
    pub failed: usize,
    /// Units of the campaign without a record.
    pub missing: usize,
    /// Files written, relative to the output directory.
    pub files: Vec<PathBuf>,
}

fn num(x: f64) -> String {
    format!("{x}")
}

struct CsvOut {
    path: PathBuf,
    w: csv::Writer<Vec<u8>>,
}

impl CsvOut {
    fn new(path: PathBuf) -> Self {
        Self {
            path,
            w: csv::WriterBuilder::new().from_writer(Vec::new()),
        }
    }
    fn row<I, S>(&mut self, r: I) -> Result<()>
    where
        I: IntoIterator<Item = S>,
        S: AsRef<[u8]>,
    {
        self.w.write_record(r).map_err(|source| Error::Csv {
            path: self.path.clone(),
            source,
        })
    }
    fn finish(self) -> Result<()> {
        let bytes = self.w.into_inner().map_err(|e| Error::Csv {
            path: self.path.clone(),
            source: e.into_error().into(),
        })?;
        write_atomic(&self.path, &bytes)
    }
}

/// Reads every record of case `case` present in `dir`, in seed order.
fn case_records(dir: &Path, plan: &Plan, case: usize) -> Result<Vec<CaseRecord>> {
    let mut out = Vec::new();
    for seed_index in 0..plan.seeds.len() {
        let id = plan.unit_id(Unit { case, seed_index });
        if let Some(r) = read_record(dir, &id)? {
            out.push(r);
        }
    }
    Ok(out)
}

/// The metrics of a completed run's record; `None` for a failed run.
pub fn ok_metrics<'a>(dir: &Path, r: &'a CaseRecord) -> Result<Option<&'a RunMetrics>> {
    match (r.status, &r.metrics) {
        (Status::Failed, _) => Ok(None),
        (Status::Ok, Some(m)) => Ok(Some(m)),
        (Status::Ok, None) => Err(Error::Record {
            path: crate::store::record_path(dir, &r.case_id),
            message: "status ok but no metrics; delete it to rerun the case".to_owned(),
        }),
    }
}

/// What the HTML report shows besides the tables.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ReportOptions {
    /// The case-seeds whose time series the report plots (ids such as
    /// `c0012-s03`); none: the completed run with the largest
    /// `max_wire_tension_n` (the first such in unit order).
    pub series: Vec<String>,
}

/// Writes all reports of `dir` for `campaign`; `runner` reruns the
/// case-seeds whose time series `report.html` plots.
pub fn write_reports(
    dir: &Path,
    campaign: &Campaign,
    plan: &Plan,
    runner: &dyn CaseRunner,
    opts: &ReportOptions,
) -> Result<ReportSummary> {
    let criteria = &campaign.file.criteria;
    let mut page = Page::default();
    // The default time series: the largest maximum tension.
    let mut worst: Option<(f64, Unit)> = None;
    // Pass 1: metric columns and per-case counts.
    let mut kinds: BTreeMap<Metric, Kind> = BTreeMap::new();
    let mut counts = vec![CaseCounts::default(); plan.cases.len()];
    let (mut records, mut failed) = (0, 0);
    for (case, count) in counts.iter_mut().enumerate() {
        for r in case_records(dir, plan, case)? {
            records += 1;
            count.present += 1;
            let Some(m) = ok_metrics(dir, &r)? else {
                failed += 1;
                continue;
            };
            count.ok += 1;
            if judge(criteria, m).pass {
                count.pass += 1;
            }
            // A column for every metric with a value in some run.
            for metric in Metric::ALL {
                if let Some(kind) = m.get(*metric).kind() {
                    kinds.entry(*metric).or_insert(kind);
                }
            }
        }
    }
    let metric_names: Vec<Metric> = kinds.keys().copied().collect();
    let axis_names: Vec<&str> = plan.columns.iter().map(|c| c.name.as_str()).collect();

    // Pass 2: cases.csv and stats.csv, one case at a time.
    let mut cases_csv = CsvOut::new(dir.join("cases.csv"));
    let mut head: Vec<String> = ["case_id", "case_index", "seed_index", "seed"]
        .iter()
        .map(|s| (*s).to_owned())
        .collect();
    head.extend(axis_names.iter().map(|s| (*s).to_owned()));
    head.extend(
        ["status", "pass", "fail_reasons", "error"]
            .iter()
            .map(|s| (*s).to_owned()),
    );
    head.extend(metric_names.iter().map(|m| m.name().to_owned()));
    cases_csv.row(&head)?;

    let mut stats_csv = CsvOut::new(dir.join("stats.csv"));
    let mut shead: Vec<String> = vec!["case_index".to_owned()];
    shead.extend(axis_names.iter().map(|s| (*s).to_owned()));
    shead.extend(
        [
            "n_seeds",
            "n_ok",
            "n_failed",
            "n_pass",
            "pass_fraction",
            "operable",
        ]
        .iter()
        .map(|s| (*s).to_owned()),
    );
    for (k, kind) in &kinds {
        match kind {
            Kind::Number => {
                for s in ["mean", "std", "min", "max"] {
                    shead.push(format!("{k}_{s}"));
                }
                if k.extreme().is_some() {
                    shead.push(format!("{k}_mpm"));
                }
            }
            Kind::Bool => shead.push(format!("{k}_fraction_true")),
            Kind::Text => {}
        }
    }
    stats_csv.row(&shead)?;
    page.stats.columns = shead.clone();

    for case in &plan.cases {
        let recs = case_records(dir, plan, case.index)?;
        for r in &recs {
            let mut row = vec![
                r.case_id.clone(),
                r.case_index.to_string(),
                r.seed_index.to_string(),
                r.seed.to_string(),
            ];
            row.extend(case.labels.iter().cloned());
            let m = ok_metrics(dir, r)?;
            if let Some(t) = m.and_then(|m| m.get(Metric::MaxWireTensionN).number())
                && worst.is_none_or(|(w, _)| t > w)
            {
                let unit = Unit {
                    case: r.case_index,
                    seed_index: r.seed_index,
                };
                worst = Some((t, unit));
            }
            let (status, pass, reasons) = match m {
                Some(m) => {
                    let v = judge(criteria, m);
                    ("ok", v.pass, v.reasons.join(";"))
                }
                None => ("failed", false, "failed_run".to_owned()),
            };
            row.push(status.to_owned());
            row.push(pass.to_string());
            row.push(reasons);
            row.push(r.error.clone().unwrap_or_default());
            row.extend(
                metric_names
                    .iter()
                    .map(|k| m.map(|m| m.get(*k).cell()).unwrap_or_default()),
            );
            cases_csv.row(&row)?;
        }
        let c = counts.get(case.index).copied().unwrap_or_default();
        if c.present == 0 {
            continue;
        }
        let mut row = vec![case.index.to_string()];
        row.extend(case.labels.iter().cloned());
        let frac = c.pass as f64 / c.present as f64;
        row.extend([
            c.present.to_string(),
            c.ok.to_string(),
            (c.present - c.ok).to_string(),
            c.pass.to_string(),
            num(frac),
            operable(c.pass, c.present, criteria.pass_fraction).to_string(),
        ]);
        let ok: Vec<&RunMetrics> = recs
            .iter()
            .filter(|r| r.status == Status::Ok)
            .filter_map(|r| r.metrics.as_ref())
            .collect();
        for (k, kind) in &kinds {
            match kind {
                Kind::Number => {
                    let x: Vec<f64> = ok.iter().filter_map(|m| m.get(*k).number()).collect();
                    match moments(&x) {
                        Some(m) => row.extend([num(m.mean), num(m.std), num(m.min), num(m.max)]),
                        None => row.extend(std::iter::repeat_n(String::new(), 4)),
                    }
                    let mpm = match k.extreme() {
                        Some(Extreme::Max) => Some(most_probable_maximum(&x)),
                        Some(Extreme::Min) => Some(most_probable_minimum(&x)),
                        None => None,
                    };
                    if let Some(m) = mpm {
                        row.push(m.map(num).unwrap_or_default());
                    }
                }
                Kind::Bool => {
                    let b: Vec<bool> = ok.iter().filter_map(|m| m.get(*k).bool()).collect();
                    row.push(if b.is_empty() {
                        String::new()
                    } else {
                        num(b.iter().filter(|v| **v).count() as f64 / b.len() as f64)
                    });
                }
                Kind::Text => {}
            }
        }
        page.stats.push(&row);
        stats_csv.row(&row)?;
    }
    cases_csv.finish()?;
    stats_csv.finish()?;
    let mut files = vec![PathBuf::from("cases.csv"), PathBuf::from("stats.csv")];

    // Operability, gain and plots.
    let mut tables = None;
    if plan.columns.iter().any(|c| c.role == Role::Hs) {
        let t = build_tables(plan, &counts, criteria.pass_fraction);
        write_operability(dir, plan, &t)?;
        files.push(PathBuf::from("operability.csv"));
        if let Some(f) = write_gain(dir, plan, &t, &campaign.file.baseline_mode)? {
            files.push(f);
        }
        files.extend(plots::write_plots(
            dir,
            plan,
            &t,
            &campaign.file.baseline_mode,
        )?);
        tables = Some(t);
    }
    let missing = plan.n_units().saturating_sub(records);
    if let Some(tables) = &tables {
        html::operability(&mut page, plan, tables);
    }
    page.title = campaign
        .file
        .name
        .clone()
        .unwrap_or_else(|| "campaign".to_owned());
    page.facts = facts(campaign, plan, records, failed, missing);
    let ids: Vec<String> = if opts.series.is_empty() {
        worst.map(|(_, u)| plan.unit_id(u)).into_iter().collect()
    } else {
        opts.series.clone()
    };
    for id in ids {
        match series(campaign, plan, runner, &id) {
            Ok(s) => page.series.push(s),
            Err(note) => page.notes.push(note),
        }
    }
    html::write(dir, &page)?;
    files.push(PathBuf::from("report.html"));
    Ok(ReportSummary {
        records,
        failed,
        missing,
        files,
    })
}

/// The facts at the top of the HTML report.
fn facts(
    campaign: &Campaign,
    plan: &Plan,
    records: usize,
    failed: usize,
    missing: usize,
) -> Vec<(String, String)> {
    let f = &campaign.file;
    let c = &f.criteria;
    let mut criteria = Vec::new();
    if c.no_slack {
        criteria.push("no slack".to_owned());
    }
    if c.dnv_slack_sling {
        criteria.push("DNV slack sling".to_owned());
    }
    match &c.max_tension_n {
        Some(crate::campaign::TensionLimit::Newton(x)) => {
            criteria.push(format!("max tension <= {} kN", num(x / 1e3)));
        }
        Some(crate::campaign::TensionLimit::Named(_)) => {
            criteria.push("max tension <= SWL".to_owned());
        }
        None => {}
    }
    if let Some(x) = c.landing_velocity_m_s {
        criteria.push(format!("landing velocity <= {} m/s", num(x)));
    }
    if let Some(x) = c.max_winch_speed_m_s {
        criteria.push(format!("winch speed <= {} m/s", num(x)));
    }
    if let Some(x) = c.max_winch_power_w {
        criteria.push(format!("winch power <= {} kW", num(x / 1e3)));
    }
    for m in &c.metric {
        let mut s = m.metric.name().to_owned();
        if let Some(x) = m.min {
            s = format!("{} <= {s}", num(x));
        }
        if let Some(x) = m.max {
            s = format!("{s} <= {}", num(x));
        }
        criteria.push(s);
    }
    let axes: Vec<&str> = plan.columns.iter().map(|c| c.name.as_str()).collect();
    vec![
        (
            "base scenario".to_owned(),
            f.base_scenario.display().to_string(),
        ),
        ("axes".to_owned(), axes.join(", ")),
        (
            "cases".to_owned(),
            format!(
                "{} x {} seeds = {} case-seeds",
                plan.cases.len(),
                plan.seeds.len(),
                plan.n_units()
            ),
        ),
        (
            "records".to_owned(),
            format!("{records} ({failed} failed runs, {missing} missing)"),
        ),
        (
            "criteria".to_owned(),
            if criteria.is_empty() {
                "none (every completed run passes)".to_owned()
            } else {
                criteria.join("; ")
            },
        ),
        (
            "operable".to_owned(),
            format!(
                "at least {} % of a case's seeds pass",
                num(100.0 * c.pass_fraction)
            ),
        ),
    ]
}

/// The time series of case-seed `id`, or a note saying why not.
fn series(
    campaign: &Campaign,
    plan: &Plan,
    runner: &dyn CaseRunner,
    id: &str,
) -> std::result::Result<Series, String> {
    let u = plan
        .parse_unit_id(id)
        .ok_or_else(|| format!("time series: no case-seed {id} in this campaign"))?;
    let case = &plan.cases[u.case];
    let seed = plan.seeds[u.seed_index];
    let data = runner
        .time_series(&campaign.base_scenario(), &case.overrides, seed)
        .map_err(|e| format!("time series of {id}: {e}"))?;
    let label: Vec<String> = plan
        .columns
        .iter()
        .zip(&case.labels)
        .map(|(c, v)| format!("{} = {v}", c.name))
        .chain(std::iter::once(format!("seed {seed}")))
        .collect();
    Ok(Series {
        id: id.to_owned(),
        label: label.join(", "),
        data,
    })
}

fn write_operability(dir: &Path, plan: &Plan, tables: &[OperabilityTable]) -> Result<()> {
    let mut out = CsvOut::new(dir.join("operability.csv"));
    let group_names: Vec<&str> = plan
        .columns
        .iter()
        .filter(|c| c.role == Role::Group)
        .map(|c| c.name.as_str())
        .collect();
    let hs_values = tables.first().map(|t| t.hs_m.clone()).unwrap_or_default();
    let mut head: Vec<String> = group_names.iter().map(|s| (*s).to_owned()).collect();
    if let Some(p) = plan.period {
        head.push(p.column().to_owned());
    }
    head.push("limiting_hs_m".to_owned());
    head.push("workable_cells".to_owned());
    head.extend(hs_values.iter().map(|h| format!("hs_m={h}")));
    out.row(&head)?;
    for t in tables {
        for (pi, per) in t.periods.iter().enumerate() {
            let mut row = t.group.clone();
            if plan.period.is_some() {
                row.push(per.map(num).unwrap_or_default());
            }
            row.push(t.limiting_hs_m(pi).map(num).unwrap_or_default());
            row.push(t.workable_in_row(pi).to_string());
            for hi in 0..t.hs_m.len() {
                row.push(
                    match t.cell(pi, hi) {
                        Some(c) if c.operable => "pass",
                        Some(_) => "fail",
                        None => "",
                    }
                    .to_owned(),
                );
            }
            out.row(&row)?;
        }
    }
    out.finish()
}

/// `gain.csv`: workable cells per control mode and the gain over the
/// baseline mode, per combination of the other group axes.
fn write_gain(
    dir: &Path,
    plan: &Plan,
    tables: &[OperabilityTable],
    baseline: &str,
) -> Result<Option<PathBuf>> {
    let groups: Vec<&str> = plan
        .columns
        .iter()
        .filter(|c| c.role == Role::Group)
        .map(|c| c.name.as_str())
        .collect();
    let Some(mode_col) = groups.iter().position(|g| *g == "control_mode") else {
        return Ok(None);
    };
    let mut out = CsvOut::new(dir.join("gain.csv"));
    let mut head: Vec<String> = groups.iter().map(|s| (*s).to_owned()).collect();
    head.extend([
        "workable_cells".to_owned(),
        "run_cells".to_owned(),
        format!("gain_vs_{baseline}"),
    ]);
    out.row(&head)?;
    for t in tables {
        let others = |g: &[String]| -> Vec<String> {
            g.iter()
                .enumerate()
                .filter(|(i, _)| *i != mode_col)
                .map(|(_, v)| v.clone())
                .collect()
        };
        let base = tables.iter().find(|b| {
            b.group.get(mode_col).map(String::as_str) == Some(baseline)
                && others(&b.group) == others(&t.group)
        });
        let mut row = t.group.clone();
        row.push(t.workable_cells().to_string());
        row.push(t.run_cells().to_string());
        row.push(
            base.map(|b| (t.workable_cells() as i64 - b.workable_cells() as i64).to_string())
                .unwrap_or_default(),
        );
        out.row(&row)?;
    }
    out.finish()?;
    Ok(Some(PathBuf::from("gain.csv")))
}
