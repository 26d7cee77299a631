//! The campaign's output directory: one JSON record per case-seed in
//! `DIR/cases/<case-id>.json`, written atomically (temporary file in the
//! same directory, then rename), and `DIR/campaign.toml`, the campaign the
//! records belong to.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::metrics::{RunMetrics, record_field};

/// Outcome of one case-seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// The run completed; `metrics` holds its summary.
    Ok,
    /// The run failed; `error` says why.
    Failed,
}

/// What is stored per case-seed. Deterministic: no timings, no paths of
/// the machine that ran it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseRecord {
    /// The unit id, also the file stem (`c0012-s03`).
    pub case_id: String,
    /// Case index in the product order.
    pub case_index: usize,
    /// Index in the seed list.
    pub seed_index: usize,
    /// The seed.
    pub seed: u64,
    /// The overrides the case ran with.
    pub overrides: Vec<(String, String)>,
    /// Outcome.
    pub status: Status,
    /// The run's metrics (`None`, written `{}`, when failed).
    #[serde(with = "record_field")]
    pub metrics: Option<RunMetrics>,
    /// The error message when failed.
    pub error: Option<String>,
}

/// The name prefix of the temporary files of [`write_atomic`].
pub const TMP_PREFIX: &str = ".tmp-";

/// Writes `bytes` to `path` atomically: a temporary file in the same
/// directory, then renamed over `path`, so a killed process leaves the
/// old file or the new one, never a part. No fsync: that would guard
/// against a power loss too but costs ~5 ms per record here; a record
/// torn by a crash of the machine is unreadable and `--resume` reruns it.
/// The file is created with mode 0644 on Unix.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let mut builder = tempfile::Builder::new();
    builder.prefix(TMP_PREFIX);
    // Ordinary result files (0644), not tempfile's private 0600.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(|e| Error::io(dir, e))?;
    tmp.write_all(bytes).map_err(|e| Error::io(tmp.path(), e))?;
    tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
    Ok(())
}

/// The records directory of an output directory.
pub fn cases_dir(out: &Path) -> PathBuf {
    out.join("cases")
}

/// The record file of a unit id.
pub fn record_path(out: &Path, id: &str) -> PathBuf {
    cases_dir(out).join(format!("{id}.json"))
}

/// Writes one record atomically.
pub fn write_record(out: &Path, r: &CaseRecord) -> Result<()> {
    let mut bytes = serde_json::to_vec_pretty(r).map_err(|e| Error::Record {
        path: record_path(out, &r.case_id),
        message: e.to_string(),
    })?;
    bytes.push(b'\n');
    write_atomic(&record_path(out, &r.case_id), &bytes)
}

/// Reads a record; `Ok(None)` when there is none.
pub fn read_record(out: &Path, id: &str) -> Result<Option<CaseRecord>> {
    let path = record_path(out, id);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(Error::io(&path, e)),
    };
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|e| Error::Record {
            path,
            message: format!("unreadable case record ({e}); delete it to rerun the case"),
        })
}

/// Path of `DIR/campaign.toml`, the copy of the campaign file the
/// records belong to.
pub fn campaign_copy(out: &Path) -> PathBuf {
    out.join("campaign.toml")
}

/// Reads `DIR/campaign.toml`; `Ok(None)` when absent.
pub fn read_campaign_copy(out: &Path) -> Result<Option<String>> {
    let path = campaign_copy(out);
    match std::fs::read_to_string(&path) {
        Ok(t) => Ok(Some(t)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(Error::io(&path, e)),
    }
}

/// Removes the temporary files a killed process left in `DIR/cases/`
/// (records it was writing when it died: they are rerun); returns how
/// many. Only for a directory no other sweep is writing to.
pub fn remove_stale_temporaries(out: &Path) -> Result<usize> {
    let dir = cases_dir(out);
    let entries = match std::fs::read_dir(&dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(0),
        Err(e) => return Err(Error::io(&dir, e)),
    };
    let mut n = 0;
    for e in entries {
        let e = e.map_err(|e| Error::io(&dir, e))?;
        if e.file_name().to_string_lossy().starts_with(TMP_PREFIX) {
            std::fs::remove_file(e.path()).map_err(|err| Error::io(e.path(), err))?;
            n += 1;
        }
    }
    Ok(n)
}

/// Creates a directory and its parents.
pub fn create_dir(path: &Path) -> Result<()> {
    std::fs::create_dir_all(path).map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner::CaseRunner;

    #[test]
    fn record_round_trips_and_leaves_no_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        create_dir(&cases_dir(dir.path())).unwrap();
        let metrics = crate::synthetic::SyntheticRunner::default()
            .run(Path::new("b"), &[], 1)
            .ok();
        let r = CaseRecord {
            case_id: "c0001-s02".into(),
            case_index: 1,
            seed_index: 2,
            seed: 99,
            overrides: vec![("sea.hs_m".into(), "2.5".into())],
            status: Status::Ok,
            metrics,
            error: None,
        };
        write_record(dir.path(), &r).unwrap();
        assert_eq!(
            read_record(dir.path(), "c0001-s02").unwrap(),
            Some(r.clone())
        );
        assert_eq!(read_record(dir.path(), "c0001-s03").unwrap(), None);
        let names: Vec<_> = std::fs::read_dir(cases_dir(dir.path()))
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        assert_eq!(names, ["c0001-s02.json"]);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(record_path(dir.path(), "c0001-s02"))
                .unwrap()
                .permissions()
                .mode();
            assert_eq!(mode & 0o777, 0o644);
        }
        std::fs::write(record_path(dir.path(), "bad"), "{").unwrap();
        assert!(read_record(dir.path(), "bad").is_err());
        // A failed run's record: `{}` metrics, read back as none.
        let failed = CaseRecord {
            case_id: "c0002-s00".into(),
            status: Status::Failed,
            metrics: None,
            error: Some("blow-up".into()),
            ..r.clone()
        };
        write_record(dir.path(), &failed).unwrap();
        let text = std::fs::read_to_string(record_path(dir.path(), "c0002-s00")).unwrap();
        assert!(text.contains("\"metrics\": {}"), "{text}");
        assert_eq!(read_record(dir.path(), "c0002-s00").unwrap(), Some(failed));
        std::fs::write(cases_dir(dir.path()).join(".tmp-x1"), "{").unwrap();
        assert_eq!(remove_stale_temporaries(dir.path()).unwrap(), 1);
        assert!(!cases_dir(dir.path()).join(".tmp-x1").exists());
    }
}
