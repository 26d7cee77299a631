//! `cargo xtask tidy`: checks that keep the repository's structure and
//! docs true, after rust-analyzer's `xtask/src/tidy.rs`, and run by the
//! test suite (`xtask/tests/it/tidy.rs`). Every failure names file:line
//! and what is wrong, and all of them are reported together.
//!
//! The checks, one module each:
//! * [`module_docs`]: every `.rs` file under `crates/` and `xtask/`
//!   starts with a `//!` module doc;
//! * [`deps`]: the dependency direction of the workspace's crates (and no
//!   front-end crate in the engine's tree);
//! * [`code_map`]: `docs/ARCHITECTURE.md` has a section for every crate
//!   directory and every path it names exists;
//! * [`history`]: comments in `.rs` files, and the lines of `README.md`,
//!   `docs/**/*.md` and `data/**/*.toml`, describe the code as it is,
//!   without references to issues, commits or the project's history;
//! * [`results_pages`]: every results page gives the command that
//!   regenerates it.
//!
//! Directories named `target` and those whose name starts with `.` are
//! not searched.

pub mod code_map;
pub mod deps;
pub mod history;
pub mod module_docs;
pub mod results_pages;
pub mod rust_comments;

use std::fmt;
use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// One failed check: where, and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Failure {
    /// The file, relative to the repository root.
    pub path: PathBuf,
    /// The 1-based line.
    pub line: usize,
    /// What is wrong, and what to do.
    pub what: String,
}

impl Failure {
    /// A failure at `path:line`.
    pub fn new(path: &Path, line: usize, what: impl Into<String>) -> Self {
        Self {
            path: path.to_owned(),
            line,
            what: what.into(),
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.path.display(), self.line, self.what)
    }
}

/// Every file under `root/dir` whose name ends in `ext`, as paths
/// relative to `root`, sorted.
fn files(root: &Path, dir: &str, ext: &str) -> Result<Vec<PathBuf>> {
    fn walk(root: &Path, d: &Path, ext: &str, out: &mut Vec<PathBuf>) -> Result<()> {
        let entries = std::fs::read_dir(d).map_err(|e| Error::io(d, e))?;
        for entry in entries {
            let entry = entry.map_err(|e| Error::io(d, e))?;
            let p = entry.path();
            let name = entry.file_name().to_string_lossy().into_owned();
            if p.is_dir() {
                if name != "target" && !name.starts_with('.') {
                    walk(root, &p, ext, out)?;
                }
            } else if name.ends_with(ext) {
                out.push(p.strip_prefix(root).unwrap_or(&p).to_owned());
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    let start = root.join(dir);
    if start.is_dir() {
        walk(root, &start, ext, &mut out)?;
    }
    out.sort();
    Ok(out)
}

fn read(root: &Path, rel: &Path) -> Result<String> {
    let p = root.join(rel);
    std::fs::read_to_string(&p).map_err(|e| Error::io(p, e))
}

/// The workspace members' manifests, from the root `Cargo.toml`.
fn manifests(root: &Path) -> Result<Vec<deps::Manifest>> {
    let text = read(root, Path::new("Cargo.toml"))?;
    let doc: toml::Table = text.parse().map_err(|e: toml::de::Error| Error::Tidy {
        path: root.join("Cargo.toml"),
        message: e.message().to_owned(),
    })?;
    let members = doc
        .get("workspace")
        .and_then(|w| w.get("members"))
        .and_then(toml::Value::as_array)
        .into_iter()
        .flatten()
        .filter_map(toml::Value::as_str);
    members
        .map(|m| {
            let path = Path::new(m).join("Cargo.toml");
            Ok(deps::Manifest {
                text: read(root, &path)?,
                path,
            })
        })
        .collect()
}

/// Runs every check on the repository at `root`; the failures, sorted by
/// file and line (empty when the repository is tidy).
pub fn tidy(root: &Path) -> Result<Vec<Failure>> {
    let mut failures = Vec::new();
    for dir in ["crates", "xtask"] {
        for rel in files(root, dir, ".rs")? {
            let text = read(root, &rel)?;
            failures.extend(module_docs::check(&rel, &text));
            failures.extend(history::check_rust(&rel, &text));
        }
    }
    let mut markdown = files(root, "docs", ".md")?;
    markdown.push(PathBuf::from("README.md"));
    for rel in markdown {
        let text = read(root, &rel)?;
        failures.extend(history::check_text(&rel, &text));
        if results_pages::is_results_page(&rel) {
            failures.extend(results_pages::check(&rel, &text));
        }
    }
    for rel in files(root, "data", ".toml")? {
        failures.extend(history::check_text(&rel, &read(root, &rel)?));
    }

    let arch = PathBuf::from("docs/ARCHITECTURE.md");
    let mut crate_dirs = Vec::new();
    let crates = root.join("crates");
    for e in std::fs::read_dir(&crates).map_err(|e| Error::io(&crates, e))? {
        let e = e.map_err(|e| Error::io(&crates, e))?;
        if e.path().is_dir() {
            crate_dirs.push(e.file_name().to_string_lossy().into_owned());
        }
    }
    crate_dirs.sort();
    failures.extend(code_map::check(
        &arch,
        &read(root, &arch)?,
        &crate_dirs,
        &|p| root.join(p).exists(),
    ));

    let manifests = manifests(root)?;
    failures.extend(deps::check_manifests(&manifests));
    let graph = deps::normal_graph(root).map_err(|message| Error::Tidy {
        path: root.join("Cargo.toml"),
        message,
    })?;
    if let Some(engine) = manifests
        .iter()
        .find(|m| m.path == Path::new("crates/sim-runner/Cargo.toml"))
    {
        failures.extend(deps::check_engine_tree(&graph, engine));
    }

    failures.sort();
    failures.dedup();
    Ok(failures)
}
