//! Checks that the files a scenario refers to (RAO files) exist and can be
//! read, so `liftsim check` catches them before a run.

use std::path::Path;

use super::error::ScenarioError;
use crate::Scenario;

/// Checks `vessel.rao_file` and `second_vessel.rao_file`.
pub fn check_referenced_files(s: &Scenario) -> Result<(), ScenarioError> {
    if let Some(f) = &s.vessel.rao_file {
        check_rao(&s.file, "vessel.rao_file", f)?;
    }
    if let Some(f) = s.second_vessel.as_ref().and_then(|v| v.rao_file.as_ref()) {
        check_rao(&s.file, "second_vessel.rao_file", f)?;
    }
    Ok(())
}

/// One RAO file: readable; non-empty; a `.json` file must parse as JSON, a
/// `.4` file must be text (a `.nc` file is binary). Its content is checked
/// when it is imported ([`crate::imports`]).
pub fn check_rao(scenario: &Path, toml_path: &str, rao: &Path) -> Result<(), ScenarioError> {
    let fail = |problem: String| ScenarioError::ReferencedFile {
        file: scenario.to_path_buf(),
        path: toml_path.to_string(),
        referenced: rao.to_path_buf(),
        problem,
    };
    if rao.is_dir() {
        return Err(fail("is a directory, not an RAO file".into()));
    }
    let bytes = std::fs::read(rao).map_err(|e| {
        fail(match e.kind() {
            std::io::ErrorKind::NotFound => {
                "file not found (paths are relative to the scenario file)".into()
            }
            std::io::ErrorKind::PermissionDenied => "cannot be read: permission denied".into(),
            _ => format!("cannot be read: {e}"),
        })
    })?;
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(fail("is empty".into()));
    }
    let is_json = rao
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    // Syntax only (no tree is built): the importer reads the fields.
    if is_json && let Err(e) = serde_json::from_slice::<serde::de::IgnoredAny>(&bytes) {
        return Err(fail(format!("is not valid JSON: {e}")));
    }
    let is_netcdf = rao.extension().and_then(|e| e.to_str()) == Some("nc");
    if !is_json && !is_netcdf && std::str::from_utf8(&bytes).is_err() {
        return Err(fail("is not a text (WAMIT .4) file".into()));
    }
    Ok(())
}
