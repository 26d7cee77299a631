//! The bundled scenarios (`data/scenarios/*.toml`) and name resolution for
//! `liftsim run NAME`.
//!
//! The data a bundled scenario needs (`data/scenarios`, `data/vessels`'
//! RAO files, `data/campaigns`) is embedded in the binary at build time
//! ([`include_dir`]), so an installed `liftsim` has it wherever it runs.
//! On first use it is written out once to a directory of its own under
//! the user's cache (named by the crate version and a hash of the
//! contents, written to a temporary name and renamed), where scenario
//! files refer to each other by relative path as in the source tree.
//! `$LIFTSIM_DATA` names another data directory instead.

use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

use include_dir::{Dir, include_dir};

use super::error::ScenarioError;

/// The bundled data, embedded.
static DATA: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/../../data");

/// The file kinds embedded data may hold (scenarios, campaigns, RAO
/// tables); others (scripts, images) are skipped.
const EMBEDDED_EXTENSIONS: [&str; 3] = ["toml", "json", "4"];

/// The data directory: `$LIFTSIM_DATA` if set, else the embedded data,
/// written out under the cache on first use (module documentation). If
/// it cannot be written out, the build's source tree.
pub fn data_dir() -> PathBuf {
    match std::env::var_os("LIFTSIM_DATA") {
        Some(d) if !d.is_empty() => PathBuf::from(d),
        _ => embedded_data_dir().unwrap_or_else(|_| {
            normalise(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data"))
        }),
    }
}

/// Files of the embedded data, relative to `data/`, in a fixed order.
fn embedded_files() -> Vec<&'static include_dir::File<'static>> {
    fn walk(d: &'static Dir<'static>, out: &mut Vec<&'static include_dir::File<'static>>) {
        for f in d.files() {
            let ext = f.path().extension().and_then(|e| e.to_str()).unwrap_or("");
            if EMBEDDED_EXTENSIONS.contains(&ext) {
                out.push(f);
            }
        }
        for sub in d.dirs() {
            walk(sub, out);
        }
    }
    let mut out = Vec::new();
    walk(&DATA, &mut out);
    out.sort_by(|a, b| a.path().cmp(b.path()));
    out
}

/// The embedded data written out to `dir` (which must not exist yet is
/// not required: files are overwritten).
pub fn write_embedded_data(dir: &Path) -> std::io::Result<()> {
    for f in embedded_files() {
        let path = dir.join(f.path());
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(path, f.contents())?;
    }
    Ok(())
}

/// The cache directory the embedded data is written out to: under
/// `$XDG_CACHE_HOME`, else `$HOME/.cache`, else the system's temporary
/// directory.
fn cache_root() -> PathBuf {
    let env = |k: &str| {
        std::env::var_os(k)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    env("XDG_CACHE_HOME")
        .or_else(|| env("HOME").map(|h| h.join(".cache")))
        .unwrap_or_else(std::env::temp_dir)
}

/// The embedded data's directory under the cache, written out if missing.
fn embedded_data_dir() -> std::io::Result<PathBuf> {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for f in embedded_files() {
        f.path().hash(&mut h);
        f.contents().hash(&mut h);
    }
    let root = cache_root().join("liftsim").join(format!(
        "data-{}-{:016x}",
        env!("CARGO_PKG_VERSION"),
        h.finish()
    ));
    let data = root.join("data");
    if data.join("scenarios").is_dir() {
        return Ok(data);
    }
    std::fs::create_dir_all(&root)?;
    let staging = root.join(format!(".data-{}", std::process::id()));
    write_embedded_data(&staging)?;
    match std::fs::rename(&staging, &data) {
        Ok(()) => Ok(data),
        // Another process wrote it first: use theirs.
        Err(_) if data.join("scenarios").is_dir() => {
            let _ = std::fs::remove_dir_all(&staging);
            Ok(data)
        }
        Err(e) => Err(e),
    }
}

/// Removes `.` and `name/..` pairs from a path without touching the file
/// system (`a/b/../c` -> `a/c`; a leading `..` is kept).
pub fn normalise(path: &Path) -> PathBuf {
    use std::path::Component;
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                let last_is_normal =
                    matches!(out.components().next_back(), Some(Component::Normal(_)));
                if last_is_normal {
                    out.pop();
                } else {
                    out.push("..");
                }
            }
            other => out.push(other.as_os_str()),
        }
    }
    if out.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        out
    }
}

/// The bundled scenarios directory, `data_dir()/scenarios`.
pub fn scenarios_dir() -> PathBuf {
    data_dir().join("scenarios")
}

/// One bundled scenario.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BundledScenario {
    /// Name (file stem), e.g. `thesis-ss5`.
    pub name: String,
    /// The file.
    pub path: PathBuf,
    /// Its `description` field (empty if absent or unreadable).
    pub description: String,
}

/// The bundled scenarios, sorted by name. A missing directory gives an
/// empty list.
pub fn list_bundled() -> Vec<BundledScenario> {
    list_in(&scenarios_dir())
}

/// The scenarios in `dir`, sorted by name.
pub fn list_in(dir: &Path) -> Vec<BundledScenario> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut out: Vec<BundledScenario> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .filter_map(|path| {
            let name = path.file_stem()?.to_str()?.to_string();
            let description = std::fs::read_to_string(&path)
                .ok()
                .and_then(|t| t.parse::<toml::Table>().ok())
                .and_then(|t| {
                    t.get("description")
                        .and_then(|d| d.as_str())
                        .map(str::to_string)
                })
                .unwrap_or_default();
            Some(BundledScenario {
                name,
                path,
                description,
            })
        })
        .collect();
    out.sort_by(|a, b| a.name.cmp(&b.name));
    out
}

/// A scenario argument as a file: an existing path is used as is;
/// otherwise a bare name (`thesis-ss5`, with or without `.toml`) is looked
/// up among the bundled scenarios.
pub fn resolve_scenario_path(name_or_path: &str) -> Result<PathBuf, ScenarioError> {
    resolve_in(name_or_path, &scenarios_dir())
}

/// [`resolve_scenario_path`] against a given scenarios directory.
pub fn resolve_in(name_or_path: &str, dir: &Path) -> Result<PathBuf, ScenarioError> {
    let p = Path::new(name_or_path);
    // A directory of that name (e.g. a run's output directory named after
    // its scenario) is not a scenario file: a bare name still finds the
    // bundled scenario.
    if p.is_file() || (p.exists() && !p.is_dir()) {
        return Ok(p.to_path_buf());
    }
    let bare = !name_or_path.contains(['/', '\\']);
    if bare && !name_or_path.is_empty() {
        let stem = name_or_path.strip_suffix(".toml").unwrap_or(name_or_path);
        let candidate = dir.join(format!("{stem}.toml"));
        if candidate.is_file() {
            return Ok(candidate);
        }
    }
    if !bare || name_or_path.ends_with(".toml") {
        // Looks like a path: report it as a missing file.
        return Err(ScenarioError::Read {
            file: p.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        });
    }
    let names: Vec<String> = list_in(dir).into_iter().map(|b| b.name).collect();
    Err(ScenarioError::NotFound {
        name: name_or_path.to_string(),
        available: if names.is_empty() {
            format!("none found in {}", dir.display())
        } else {
            names.join(", ")
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_data_holds_every_bundled_scenario_and_its_vessels() {
        let d = tempfile::tempdir().unwrap();
        write_embedded_data(d.path()).unwrap();
        let list = list_in(&d.path().join("scenarios"));
        let names: Vec<&str> = list.iter().map(|b| b.name.as_str()).collect();
        assert!(
            names.contains(&"thesis-ss5") && names.contains(&"v2v-ss4"),
            "{names:?}"
        );
        let from_source =
            list_in(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/scenarios"));
        assert_eq!(list.len(), from_source.len());
        for v in [
            "construction_vessel.json",
            "cargo_barge.json",
            "construction_vessel.4",
        ] {
            assert!(d.path().join("vessels").join(v).is_file(), "{v}");
        }
        assert!(d.path().join("campaigns/thesis.toml").is_file());
        assert!(!d.path().join("vessels/generate.py").exists());
        // And the cache copy is where data_dir() finds it.
        assert!(
            embedded_data_dir()
                .unwrap()
                .join("scenarios/thesis-ss5.toml")
                .is_file()
        );
    }

    #[test]
    fn normalises_lexically() {
        assert_eq!(
            normalise(Path::new("/a/b/../../data/./x")),
            PathBuf::from("/data/x")
        );
        assert_eq!(
            normalise(Path::new("s/../../v.json")),
            PathBuf::from("../v.json")
        );
        assert_eq!(normalise(Path::new("./")), PathBuf::from("."));
    }

    #[test]
    fn resolves_paths_and_bundled_names() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("alpha.toml"), "description = \"first\"\n").unwrap();
        std::fs::write(d.path().join("beta.toml"), "not toml [").unwrap();
        std::fs::write(d.path().join("notes.txt"), "x").unwrap();
        let l = list_in(d.path());
        assert_eq!(l.len(), 2);
        assert_eq!(
            (l[0].name.as_str(), l[0].description.as_str()),
            ("alpha", "first")
        );
        assert_eq!(
            (l[1].name.as_str(), l[1].description.as_str()),
            ("beta", "")
        );
        assert_eq!(
            resolve_in("alpha", d.path()).unwrap(),
            d.path().join("alpha.toml")
        );
        assert_eq!(
            resolve_in("alpha.toml", d.path()).unwrap(),
            d.path().join("alpha.toml")
        );
        let full = d.path().join("beta.toml");
        assert_eq!(resolve_in(full.to_str().unwrap(), d.path()).unwrap(), full);
        let e = resolve_in("gamma", d.path()).unwrap_err().to_string();
        assert!(e.contains("gamma") && e.contains("alpha, beta"), "{e}");
        assert!(matches!(
            resolve_in("x/gamma.toml", d.path()),
            Err(ScenarioError::Read { .. })
        ));
    }
}
