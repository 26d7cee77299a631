//! `liftsim merge` (and `cargo xtask merge`): joins the output directories of the shards of
//! one campaign into one directory with the same files a single run
//! writes.

use std::path::{Path, PathBuf};

use crate::campaign::{Campaign, CampaignFile};
use crate::cases::Plan;
use crate::error::{Error, Result};
use crate::reports::{ReportOptions, ReportSummary, write_reports};
use crate::runner::CaseRunner;
use crate::store::{
    campaign_copy, cases_dir, create_dir, read_campaign_copy, record_path, write_atomic,
};

/// What a merge did.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeOutcome {
    /// Records copied into the output directory.
    pub copied: usize,
    /// The reports of the merged directory (`missing` > 0 when shards
    /// are absent or incomplete).
    pub reports: ReportSummary,
}

fn same_dir(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// The campaign text of a sweep output directory (its `campaign.toml`).
pub fn campaign_text(dir: &Path) -> Result<String> {
    read_campaign_copy(dir)?.ok_or_else(|| Error::OutputDir {
        path: dir.to_owned(),
        message: "no campaign.toml: not a sweep output directory".to_owned(),
    })
}

/// Merges the shard directories `dirs` into `out` (which may be one of
/// them). All must hold the same campaign; a case-seed present in
/// several must be identical in each. `campaign_file`, when given, is the
/// campaign file itself (it must be the same campaign): the report's time
/// series need its base scenario, which the copies cannot locate.
/// `runner` reruns the report's case-seeds.
pub fn merge(
    out: &Path,
    dirs: &[PathBuf],
    campaign_file: Option<&Path>,
    runner: &dyn CaseRunner,
    report: &ReportOptions,
) -> Result<MergeOutcome> {
    let Some(first) = dirs.first() else {
        return Err(Error::Usage(
            "merge: give at least one directory".to_owned(),
        ));
    };
    let mut text = None;
    let mut file: Option<CampaignFile> = None;
    for d in dirs {
        let t = campaign_text(d)?;
        let f: CampaignFile = toml::from_str(&t).map_err(|e| Error::OutputDir {
            path: campaign_copy(d),
            message: format!("unreadable campaign copy: {e}"),
        })?;
        match &file {
            Some(f0) if *f0 != f => {
                return Err(Error::OutputDir {
                    path: d.clone(),
                    message: format!(
                        "holds a different campaign than {}; merge shards of one campaign only",
                        first.display()
                    ),
                });
            }
            Some(_) => {}
            None => {
                file = Some(f);
                text = Some(t);
            }
        }
    }
    let text = text.unwrap_or_default();
    let campaign = match campaign_file {
        Some(path) => {
            let c = Campaign::load(path)?;
            if Some(&c.file) != file.as_ref() {
                return Err(Error::OutputDir {
                    path: first.clone(),
                    message: format!(
                        "holds a different campaign than {}; give the campaign the shards ran",
                        path.display()
                    ),
                });
            }
            c
        }
        None => Campaign::from_toml(&text, &campaign_copy(out))?,
    };
    let plan = Plan::new(&campaign).map_err(Error::Usage)?;
    crate::execute::check_series_ids(&plan, report)?;
    create_dir(&cases_dir(out))?;
    write_atomic(&campaign_copy(out), text.as_bytes())?;
    let mut copied = 0;
    for k in 0..plan.n_units() {
        let id = plan.unit_id(plan.unit(k));
        let mut found: Option<(PathBuf, String)> = None;
        for d in dirs {
            let p = record_path(d, &id);
            let t = match std::fs::read_to_string(&p) {
                Ok(t) => t,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
                Err(e) => return Err(Error::io(&p, e)),
            };
            match &found {
                Some((p0, t0)) if *t0 != t => {
                    return Err(Error::Record {
                        path: p,
                        message: format!("differs from {}; which is right?", p0.display()),
                    });
                }
                Some(_) => {}
                None => found = Some((p, t)),
            }
        }
        if let Some((p, t)) = found
            && !p.parent().is_some_and(|dir| same_dir(dir, &cases_dir(out)))
        {
            write_atomic(&record_path(out, &id), t.as_bytes())?;
            copied += 1;
        }
    }
    let reports = write_reports(out, &campaign, &plan, runner, report)?;
    Ok(MergeOutcome { copied, reports })
}
