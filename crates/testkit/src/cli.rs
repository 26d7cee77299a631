//! Running a binary of the workspace (`liftsim`, `xtask`) in a test, and
//! reading what it wrote: one helper each instead of a copy per test file.
//!
//! The binary's path comes from the calling test, e.g.
//! `env!("CARGO_BIN_EXE_liftsim")` (cargo sets it for the package's own
//! integration tests only).

use std::ffi::OsStr;
use std::path::Path;
use std::process::{Command, Output};

/// Runs `bin` with `args` (without `RUST_BACKTRACE`, so that a panic
/// shows as one); panics only if the process cannot be started.
pub fn run_cli(bin: impl AsRef<OsStr>, args: &[&str]) -> Output {
    command(bin.as_ref(), args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {:?}: {e}", bin.as_ref()))
}

/// [`run_cli`] in the working directory `dir`.
pub fn run_cli_in(bin: impl AsRef<OsStr>, dir: &Path, args: &[&str]) -> Output {
    command(bin.as_ref(), args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {:?} in {}: {e}", bin.as_ref(), dir.display()))
}

fn command(bin: &OsStr, args: &[&str]) -> Command {
    let mut c = Command::new(bin);
    c.args(args).env_remove("RUST_BACKTRACE");
    c
}

/// Runs `bin` with `args`, asserts exit code 0 (showing stderr if not) and
/// returns stdout.
pub fn run_cli_ok(bin: impl AsRef<OsStr>, args: &[&str]) -> String {
    stdout_ok(&run_cli(bin, args))
}

/// Asserts that `o` exited with code 0 (showing stderr if not); its stdout.
pub fn stdout_ok(o: &Output) -> String {
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(o));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The process's stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts a clean refusal: exit code 2, nothing on stdout, exactly one
/// line on stderr holding every needle, and no panic or backtrace.
/// Returns the line.
pub fn assert_fails(o: &Output, needles: &[&str]) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "stderr: {err}");
    assert!(
        !err.contains("panicked") && !err.to_lowercase().contains("backtrace"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    for n in needles {
        assert!(err.contains(n), "missing {n:?} in: {err}");
    }
    assert!(
        o.stdout.is_empty(),
        "stdout on error: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    err
}

/// A CSV file's header and rows, as text.
pub fn csv_rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let head = r
        .headers()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .iter()
        .map(str::to_owned)
        .collect();
    let rows = r
        .records()
        .map(|x| {
            x.unwrap_or_else(|e| panic!("{}: {e}", path.display()))
                .iter()
                .map(str::to_owned)
                .collect()
        })
        .collect();
    (head, rows)
}

/// The index of column `name` in `head`.
pub fn col(head: &[String], name: &str) -> usize {
    head.iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {head:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_rows_and_col_read_a_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.csv");
        std::fs::write(&p, "a,b\n1,2\n3,4\n").unwrap();
        let (head, rows) = csv_rows(&p);
        assert_eq!(col(&head, "b"), 1);
        assert_eq!(rows, [["1", "2"], ["3", "4"]]);
    }

    #[test]
    #[should_panic(expected = "no column c")]
    fn col_names_a_missing_column() {
        col(&["a".to_owned()], "c");
    }
}
