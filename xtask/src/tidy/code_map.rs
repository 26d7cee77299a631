//! The code-map check: `docs/ARCHITECTURE.md` names every crate, and
//! every file or directory it names exists.
//!
//! * Every directory in `crates/` has a `` ### `crates/<dir>` `` heading.
//! * Every inline code span that looks like a path (see
//!   [`looks_like_path`]: it ends in `.rs`, `.md` or `/`, or starts with
//!   `src/`, `tests/`, `examples/`, `benches/`, `crates/`, `docs/`,
//!   `data/` or `xtask/`) names something that exists. A span is resolved
//!   against, in order: the `src/` directory of the section it appears in
//!   and the section's directory itself (a section is a `### `
//!   heading whose title is a backticked directory, such as
//!   `` ### `crates/waves` ``, and lasts to the next heading), then the
//!   repository root, then `docs/`. Outside a crate's section, write paths
//!   from the repository root.
//!
//! Fenced code blocks are not read.

use std::path::Path;

use super::Failure;

/// The prefixes that make a code span a path.
const PATH_PREFIXES: [&str; 8] = [
    "src/",
    "tests/",
    "examples/",
    "benches/",
    "crates/",
    "docs/",
    "data/",
    "xtask/",
];

/// Whether an inline code span names a file or directory.
pub fn looks_like_path(span: &str) -> bool {
    !span.is_empty()
        && !span.contains(char::is_whitespace)
        && !span.contains("::")
        && (span.ends_with(".rs")
            || span.ends_with(".md")
            || span.ends_with('/')
            || PATH_PREFIXES.iter().any(|p| span.starts_with(p)))
}

/// The directory a `### ` heading's title names, if it is one backticked
/// path (`` ### `crates/waves` `` or `` ### `crates/core` (`liftsim-core`) ``).
fn section_dir(heading: &str) -> Option<&str> {
    let title = heading.strip_prefix("### ")?.trim_start();
    let rest = title.strip_prefix('`')?;
    let dir = &rest[..rest.find('`')?];
    (!dir.contains(char::is_whitespace)).then_some(dir)
}

/// The failures of the architecture document `doc` (at `path`) for the
/// crate directories `crate_dirs`; `exists` says whether a
/// repository-relative path exists.
pub fn check(
    path: &Path,
    doc: &str,
    crate_dirs: &[String],
    exists: &dyn Fn(&str) -> bool,
) -> Vec<Failure> {
    let mut failures = Vec::new();
    let map_line = doc
        .lines()
        .position(|l| l.trim() == "## Code map")
        .map_or(1, |i| i + 1);
    for dir in crate_dirs {
        let heading = format!("### `crates/{dir}`");
        if !doc.lines().any(|l| l.starts_with(&heading)) {
            failures.push(Failure::new(
                path,
                map_line,
                format!("the code map has no `{heading}` section for crate directory crates/{dir}"),
            ));
        }
    }
    let mut section: Option<String> = None;
    let mut fenced = false;
    let mut open_span: Option<String> = None;
    for (i, line) in doc.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        if line.starts_with('#') {
            section = section_dir(line).map(str::to_owned);
        }
        let mut text = match open_span.take() {
            Some(s) => format!("`{s} {line}"),
            None => line.to_owned(),
        };
        if text.matches('`').count() % 2 == 1 {
            let last = text.rfind('`').unwrap_or(0);
            open_span = Some(text[last + 1..].to_owned());
            text.truncate(last);
        }
        for span in text.split('`').skip(1).step_by(2) {
            if !looks_like_path(span) {
                continue;
            }
            let mut tried = Vec::new();
            if let Some(base) = &section {
                tried.push(format!("{base}/src/{span}"));
                tried.push(format!("{base}/{span}"));
            }
            tried.push(span.to_owned());
            tried.push(format!("docs/{span}"));
            if !tried.iter().any(|t| exists(t.trim_end_matches('/'))) {
                failures.push(Failure::new(
                    path,
                    i + 1,
                    format!(
                        "names `{span}`, which does not exist (looked for {})",
                        tried.join(", ")
                    ),
                ));
            }
        }
    }
    failures
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILES: [&str; 6] = [
        "crates/waves",
        "crates/waves/src/field.rs",
        "crates/waves/src/probe",
        "crates/waves/tests/it",
        "docs/waves.md",
        "README.md",
    ];

    fn run(doc: &str, dirs: &[&str]) -> Vec<(usize, String)> {
        let dirs: Vec<String> = dirs.iter().map(|d| d.to_string()).collect();
        check(Path::new("docs/ARCHITECTURE.md"), doc, &dirs, &|p| {
            FILES.contains(&p)
        })
        .into_iter()
        .map(|f| (f.line, f.what))
        .collect()
    }

    const GOOD: &str = "# A\n\n## Code map\n\n### `crates/waves`\n\n`field.rs`, `probe/`,\n\
                        `tests/it/`. See `docs/waves.md`, `waves.md`, `README.md`.\n\n\
                        ## Invariants\n\n`Vec3<Ned>`, `waves::field`, `cargo xtask tidy`.\n";

    #[test]
    fn a_true_map_passes() {
        assert_eq!(run(GOOD, &["waves"]), []);
    }

    #[test]
    fn a_crate_missing_from_the_map_fails() {
        let f = run(GOOD, &["waves", "hydro"]);
        assert_eq!(f.len(), 1, "{f:?}");
        assert_eq!(f[0].0, 3);
        assert!(f[0].1.contains("crates/hydro"), "{f:?}");
    }

    #[test]
    fn a_path_that_does_not_exist_fails() {
        let doc = format!(
            "{GOOD}\n### `crates/waves`\n\n`gone.rs` and `src/\nfield.rs`\n\n## X\n\n`field.rs`\n"
        );
        let f = run(&doc, &["waves"]);
        let lines: Vec<usize> = f.iter().map(|f| f.0).collect();
        assert_eq!(lines, [16, 21], "{f:?}");
        assert!(f[0].1.contains("`gone.rs`"), "{f:?}");
    }

    #[test]
    fn fenced_blocks_are_not_read() {
        let doc = format!("{GOOD}\n```text\n`gone.rs`\n```\n");
        assert_eq!(run(&doc, &["waves"]), []);
    }
}
