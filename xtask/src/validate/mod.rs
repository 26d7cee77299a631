//! `cargo xtask validate`: runs the whole test suite with
//! `LIFTSIM_VALIDATION_LOG` set, so that every `liftsim_validation::check!`
//! a test evaluates is logged ([`record`]), and renders the log as
//! `docs/validation.md` ([`render`]). [`sources`] finds the check ids in
//! the sources without running them, for the test that keeps the document
//! and the code in step.

pub mod record;
pub mod render;
pub mod sources;

use std::path::{Path, PathBuf};
use std::process::Command;

pub use record::{CheckSummary, Record, read_log, summarise};
pub use render::{Header, render};
pub use sources::{doc_ids, source_ids};

use crate::error::{Error, Result};

/// The command `cargo xtask validate` runs, as written in the document.
pub const TEST_COMMAND: &str = "cargo test --workspace --release --locked --no-fail-fast";

/// Options of `cargo xtask validate`.
#[derive(Debug, Clone)]
pub struct ValidateOptions {
    /// The workspace root.
    pub root: PathBuf,
    /// The document to write.
    pub out: PathBuf,
    /// Render this existing log instead of running the suite.
    pub from_log: Option<PathBuf>,
    /// Keep the log of the run at this path.
    pub keep_log: Option<PathBuf>,
}

/// What a validation run found.
#[derive(Debug, Clone)]
pub struct ValidateOutcome {
    /// Whether the test suite passed (`None` when rendered from a log).
    pub suite_passed: Option<bool>,
    /// One summary per check id.
    pub checks: Vec<CheckSummary>,
    /// Ids in the sources that no test evaluated.
    pub not_evaluated: Vec<String>,
    /// Whether the document was written.
    pub written: bool,
}

impl ValidateOutcome {
    /// Whether everything passed: the suite, every check, every id
    /// evaluated.
    pub fn ok(&self) -> bool {
        self.suite_passed != Some(false)
            && self.checks.iter().all(|c| c.failed == 0)
            && self.not_evaluated.is_empty()
            && self.written
    }
}

/// The workspace root (the parent of xtask's manifest directory).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Runs the suite (or reads `from_log`), then writes the document. The
/// document is not written when no check was logged at all (a build
/// failure, say), so a broken run cannot empty it.
pub fn validate(opts: &ValidateOptions) -> Result<ValidateOutcome> {
    let (log_path, suite_passed, _tmp) = match &opts.from_log {
        Some(p) => (p.clone(), None, None),
        None => {
            let tmp = tempfile::Builder::new()
                .prefix("liftsim-validation-")
                .suffix(".jsonl")
                .tempfile()
                .map_err(|e| Error::io(std::env::temp_dir(), e))?;
            let path = opts
                .keep_log
                .clone()
                .unwrap_or_else(|| tmp.path().to_path_buf());
            if path.exists() {
                std::fs::remove_file(&path).map_err(|e| Error::io(&path, e))?;
            }
            let passed = run_suite(&opts.root, &path)?;
            (path, Some(passed), Some(tmp))
        }
    };
    let records = if log_path.exists() {
        read_log(&log_path)?
    } else {
        Vec::new()
    };
    let checks = summarise(&records);
    let evaluated: std::collections::BTreeSet<&str> =
        checks.iter().map(|c| c.id.as_str()).collect();
    let not_evaluated: Vec<String> = source_ids(&opts.root)?
        .into_iter()
        .map(|(id, _)| id)
        .filter(|id| !evaluated.contains(id.as_str()))
        .collect();
    let written = !checks.is_empty();
    if written {
        let header = Header { suite_passed };
        let text = render(&header, &checks, &not_evaluated);
        liftsim_campaign::store::write_atomic(&opts.out, text.as_bytes())?;
    }
    Ok(ValidateOutcome {
        suite_passed,
        checks,
        not_evaluated,
        written,
    })
}

/// Runs [`TEST_COMMAND`] in `root` with the log variable set to `log`;
/// returns whether it passed. Its output goes to the terminal.
fn run_suite(root: &Path, log: &Path) -> Result<bool> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut args = TEST_COMMAND.split_whitespace().skip(1);
    let status = Command::new(&cargo)
        .args(&mut args)
        .current_dir(root)
        .env(liftsim_validation::LOG_ENV, log)
        .status()
        .map_err(|e| Error::io(PathBuf::from(&cargo), e))?;
    Ok(status.success())
}
