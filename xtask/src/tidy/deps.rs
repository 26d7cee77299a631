//! The dependency-direction check, read from the crates' `Cargo.toml`
//! (with the `toml` crate) and, for the engine's tree, from the resolve of
//! `cargo metadata` (with `cargo_metadata`).
//!
//! Among liftsim's own crates:
//! * `liftsim-core` depends on none (dev: `liftsim-validation`);
//! * `liftsim-validation` has no dependency at all;
//! * the physics crates ([`PHYSICS`]) depend on `liftsim-core` only (dev:
//!   also `liftsim-validation`);
//! * `sim-runner` depends on `liftsim-core` and the physics crates only
//!   (dev: also `liftsim-validation`);
//! * nothing depends on the CLI crate `liftsim`, not even as a
//!   dev-dependency, but the Python binding [`BINDING`], the other front
//!   end, which calls the CLI's subcommands (`spectrum`, `realise`,
//!   `rao`) with Python's arguments;
//! * `liftsim-testkit` is only ever a dev-dependency;
//! * the campaign crate `liftsim-campaign` sits over the scenario and
//!   output layers (`liftsim-core`, the physics crates, `sim-runner`,
//!   `liftsim-scenario`, `liftsim-output`), and only the front ends
//!   [`CAMPAIGN_USERS`] depend on it;
//! * `sim-runner`'s normal dependency tree holds none of
//!   [`ENGINE_BANNED`] (the front ends' crates).

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::path::{Path, PathBuf};

use super::Failure;

/// The physics crates: one per subsystem, each over `liftsim-core`.
pub const PHYSICS: [&str; 6] = [
    "waves",
    "vessel-rao",
    "crane-kinematics",
    "wire-winch",
    "hydro",
    "control",
];
const CORE: &str = "liftsim-core";
const VALIDATION: &str = "liftsim-validation";
const ENGINE: &str = "sim-runner";
const CLI: &str = "liftsim";
const TESTKIT: &str = "liftsim-testkit";
/// The Python binding (`crates/liftsim-py`).
pub const BINDING: &str = "liftsim-py";
const CAMPAIGN: &str = "liftsim-campaign";
const SCENARIO: &str = "liftsim-scenario";
const OUTPUT: &str = "liftsim-output";

/// The crates that may depend on `liftsim-campaign`: the front ends.
pub const CAMPAIGN_USERS: [&str; 3] = [CLI, "xtask", BINDING];

/// Crates that belong to the front ends, never to the engine's tree.
pub const ENGINE_BANNED: [&str; 5] = ["clap", "toml", "csv", "plotters", "indicatif"];

/// A workspace member's manifest.
#[derive(Debug, Clone)]
pub struct Manifest {
    /// Repository-relative path of the `Cargo.toml`.
    pub path: PathBuf,
    /// Its text.
    pub text: String,
}

/// How a dependency is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Normal,
    Dev,
    Build,
}

impl Kind {
    fn table(self) -> &'static str {
        match self {
            Kind::Normal => "dependencies",
            Kind::Dev => "dev-dependencies",
            Kind::Build => "build-dependencies",
        }
    }
}

/// One dependency of a manifest: the key it is written under, the package
/// it names, and how it is used.
struct Dep {
    key: String,
    package: String,
    kind: Kind,
    table: String,
}

/// The package name and the dependencies of a manifest.
fn parse(m: &Manifest) -> Result<(String, Vec<Dep>), String> {
    let doc: toml::Table = m
        .text
        .parse()
        .map_err(|e: toml::de::Error| e.message().to_owned())?;
    let name = doc
        .get("package")
        .and_then(|p| p.get("name"))
        .and_then(toml::Value::as_str)
        .ok_or("no [package] name")?
        .to_owned();
    let mut deps = Vec::new();
    let mut tables: Vec<(String, &toml::Table)> = vec![(String::new(), &doc)];
    if let Some(targets) = doc.get("target").and_then(toml::Value::as_table) {
        for (cfg, t) in targets {
            if let Some(t) = t.as_table() {
                tables.push((format!("target.{cfg}."), t));
            }
        }
    }
    for (prefix, t) in tables {
        for kind in [Kind::Normal, Kind::Dev, Kind::Build] {
            let Some(entries) = t.get(kind.table()).and_then(toml::Value::as_table) else {
                continue;
            };
            for (key, v) in entries {
                let package = v
                    .get("package")
                    .and_then(toml::Value::as_str)
                    .unwrap_or(key)
                    .to_owned();
                deps.push(Dep {
                    key: key.clone(),
                    package,
                    kind,
                    table: format!("{prefix}{}", kind.table()),
                });
            }
        }
    }
    Ok((name, deps))
}

/// The 1-based line where `key` is written in `table` (`[table]` then
/// `key = ...` or `key.workspace = ...`, or a `[table.key]` header).
fn line_of(text: &str, table: &str, key: &str) -> usize {
    let mut current = String::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if let Some(h) = t.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            if h == format!("{table}.{key}") {
                return i + 1;
            }
            current = h.to_owned();
        } else if current == table
            && t.strip_prefix(key)
                .is_some_and(|r| r.trim_start().starts_with(['=', '.']))
        {
            return i + 1;
        }
    }
    1
}

/// Why `package` may not depend on the liftsim crate `dep` as `kind`.
fn forbidden(package: &str, dep: &str, kind: Kind) -> Option<String> {
    let dev = kind == Kind::Dev;
    if dep == CLI && !(package == BINDING && kind == Kind::Normal) {
        return Some(
            "nothing but the Python binding depends on the CLI crate `liftsim`, not even a test"
                .into(),
        );
    }
    if dep == TESTKIT && !dev {
        return Some("`liftsim-testkit` is test support: a dev-dependency only".into());
    }
    if dep == CAMPAIGN && !CAMPAIGN_USERS.contains(&package) {
        return Some(
            "only the front ends (`liftsim`, `xtask`) depend on the campaign crate \
             `liftsim-campaign`"
                .into(),
        );
    }
    let mut allowed: Vec<&'static str> = match package {
        CORE => vec![],
        CAMPAIGN => [CORE, ENGINE, SCENARIO, OUTPUT]
            .into_iter()
            .chain(PHYSICS)
            .chain(dev.then_some(TESTKIT))
            .collect(),
        VALIDATION => return Some("`liftsim-validation` has no dependency of its own".into()),
        p if PHYSICS.contains(&p) => vec![CORE],
        ENGINE => [CORE].into_iter().chain(PHYSICS).collect(),
        _ => return None,
    };
    if dev {
        allowed.push(VALIDATION);
    }
    (!allowed.contains(&dep)).then(|| {
        let names: Vec<String> = allowed.iter().map(|a| format!("`{a}`")).collect();
        format!(
            "`{package}` may depend on {} among liftsim's crates{}",
            if names.is_empty() {
                "none".to_owned()
            } else {
                names.join(", ")
            },
            if dev { " (as dev-dependencies)" } else { "" }
        )
    })
}

/// The failures of the workspace members' manifests.
pub fn check_manifests(manifests: &[Manifest]) -> Vec<Failure> {
    let mut failures = Vec::new();
    let mut parsed = Vec::new();
    for m in manifests {
        match parse(m) {
            Ok(p) => parsed.push((m, p)),
            Err(e) => failures.push(Failure::new(
                &m.path,
                1,
                format!("unreadable manifest: {e}"),
            )),
        }
    }
    let ours: BTreeSet<&str> = parsed.iter().map(|(_, (n, _))| n.as_str()).collect();
    for (m, (name, deps)) in &parsed {
        for d in deps {
            let other_dep = !ours.contains(d.package.as_str());
            let why = if other_dep {
                (name == VALIDATION && d.kind == Kind::Normal)
                    .then(|| "`liftsim-validation` has no dependency of its own".to_owned())
            } else {
                forbidden(name, &d.package, d.kind)
            };
            if let Some(why) = why {
                failures.push(Failure::new(
                    &m.path,
                    line_of(&m.text, &d.table, &d.key),
                    format!("[{}] `{}`: {why}", d.table, d.key),
                ));
            }
        }
    }
    failures
}

/// Package name -> the names of its normal (non-dev, non-build)
/// dependencies, for every package of the resolve.
pub type Graph = BTreeMap<String, BTreeSet<String>>;

/// The normal-dependency graph of the workspace at `root`, from `cargo
/// metadata`'s resolve.
pub fn normal_graph(root: &Path) -> Result<Graph, String> {
    use cargo_metadata::{DependencyKind, MetadataCommand};
    let meta = MetadataCommand::new()
        .manifest_path(root.join("Cargo.toml"))
        .exec()
        .map_err(|e| format!("cargo metadata: {e}"))?;
    let resolve = meta.resolve.as_ref().ok_or("cargo metadata: no resolve")?;
    let name = |id: &cargo_metadata::PackageId| meta[id].name.to_string();
    let mut g = Graph::new();
    for node in &resolve.nodes {
        let deps = node
            .deps
            .iter()
            .filter(|d| d.dep_kinds.iter().any(|k| k.kind == DependencyKind::Normal))
            .map(|d| name(&d.pkg))
            .collect();
        g.entry(name(&node.id))
            .or_default()
            .extend::<BTreeSet<String>>(deps);
    }
    Ok(g)
}

/// The failures of `sim-runner`'s normal tree in `graph`: each banned
/// crate it reaches, with the path that reaches it, reported at the line
/// of `manifest` (sim-runner's) that starts the path.
pub fn check_engine_tree(graph: &Graph, manifest: &Manifest) -> Vec<Failure> {
    let mut failures = Vec::new();
    let mut parent: BTreeMap<&str, &str> = BTreeMap::new();
    let mut queue = VecDeque::from([ENGINE]);
    let mut seen = BTreeSet::from([ENGINE]);
    while let Some(p) = queue.pop_front() {
        for d in graph.get(p).into_iter().flatten() {
            if seen.insert(d.as_str()) {
                parent.insert(d.as_str(), p);
                queue.push_back(d.as_str());
            }
        }
    }
    for banned in ENGINE_BANNED {
        if !seen.contains(banned) {
            continue;
        }
        let mut chain = vec![banned];
        while let Some(p) = parent.get(chain[chain.len() - 1]) {
            chain.push(p);
        }
        chain.reverse();
        let first = chain.get(1).copied().unwrap_or(banned);
        failures.push(Failure::new(
            &manifest.path,
            line_of(&manifest.text, "dependencies", first),
            format!(
                "`sim-runner`'s normal dependency tree holds `{banned}` ({}): the engine does no \
                 I/O and has no CLI",
                chain.join(" -> ")
            ),
        ));
    }
    failures
}

#[cfg(test)]
mod tests {
    use super::*;

    fn manifest(dir: &str, name: &str, deps: &str) -> Manifest {
        Manifest {
            path: PathBuf::from(format!("crates/{dir}/Cargo.toml")),
            text: format!("[package]\nname = \"{name}\"\n\n{deps}"),
        }
    }

    fn workspace(extra: Vec<Manifest>) -> Vec<Manifest> {
        let mut w = vec![
            manifest(
                "core",
                CORE,
                "[dev-dependencies]\nliftsim-validation.workspace = true\n",
            ),
            manifest("validation", VALIDATION, "[dependencies]\n"),
            manifest("cli", CLI, "[dependencies]\nsim-runner.workspace = true\n"),
            manifest(
                "testkit",
                TESTKIT,
                "[dependencies]\nwaves = { path = \"../waves\" }\n",
            ),
            manifest(
                "sim-runner",
                ENGINE,
                "[dependencies]\nliftsim-core.workspace = true\nwaves.workspace = true\n",
            ),
        ];
        w.extend(extra);
        w
    }

    fn failures(w: &[Manifest]) -> Vec<String> {
        check_manifests(w).iter().map(ToString::to_string).collect()
    }

    #[test]
    fn the_allowed_directions_pass() {
        let w = workspace(vec![manifest(
            "waves",
            "waves",
            "[dependencies]\nliftsim-core.workspace = true\nserde = \"1\"\n\n\
             [dev-dependencies]\nliftsim-validation.workspace = true\n",
        )]);
        assert_eq!(failures(&w), Vec::<String>::new());
    }

    #[test]
    fn a_physics_crate_on_another_physics_crate_fails() {
        let w = workspace(vec![
            manifest(
                "waves",
                "waves",
                "[dependencies]\nliftsim-core.workspace = true\n",
            ),
            manifest(
                "wire-winch",
                "wire-winch",
                "[dependencies]\nliftsim-core.workspace = true\n\n[dev-dependencies]\n\
                 approx = \"0.5\"\nwaves.workspace = true\n",
            ),
        ]);
        let f = failures(&w);
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(
            f[0].starts_with("crates/wire-winch/Cargo.toml:9: [dev-dependencies] `waves`"),
            "{f:?}"
        );
    }

    #[test]
    fn the_engine_on_a_front_end_fails() {
        let mut w = workspace(vec![manifest("scenario", "liftsim-scenario", "")]);
        w[4].text
            .push_str("liftsim-scenario = { path = \"../scenario\" }\n");
        let f = failures(&w);
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].contains("sim-runner/Cargo.toml:7:"), "{f:?}");
    }

    #[test]
    fn a_dependency_on_the_cli_fails_even_for_tests() {
        let w = workspace(vec![manifest(
            "output",
            "liftsim-output",
            "[target.'cfg(unix)'.dev-dependencies]\nliftsim = { path = \"../cli\" }\n",
        )]);
        let f = failures(&w);
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].contains("CLI crate"), "{f:?}");
    }

    #[test]
    fn only_the_python_binding_may_depend_on_the_cli() {
        let cli = "[dependencies]\nliftsim = { path = \"../cli\" }\n";
        let ok = workspace(vec![manifest("liftsim-py", BINDING, cli)]);
        assert!(failures(&ok).is_empty(), "{:?}", failures(&ok));
        let dev = "[dev-dependencies]\nliftsim = { path = \"../cli\" }\n";
        let f = failures(&workspace(vec![manifest("liftsim-py", BINDING, dev)]));
        assert_eq!(f.len(), 1, "{f:?}");
    }

    #[test]
    fn testkit_as_a_normal_dependency_fails() {
        let w = workspace(vec![manifest(
            "output",
            "liftsim-output",
            "[dependencies.kit]\npackage = \"liftsim-testkit\"\npath = \"../testkit\"\n",
        )]);
        let f = failures(&w);
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].starts_with("crates/output/Cargo.toml:4:"), "{f:?}");
        assert!(f[0].contains("dev-dependency only"), "{f:?}");
    }

    #[test]
    fn the_campaign_crate_sits_between_the_scenario_layer_and_the_front_ends() {
        let w = workspace(vec![
            manifest(
                "campaign",
                CAMPAIGN,
                "[dependencies]\nsim-runner.workspace = true\nliftsim-scenario.workspace = true\n\
                 liftsim-output.workspace = true\n\n[dev-dependencies]\n\
                 liftsim-testkit.workspace = true\nliftsim-validation.workspace = true\n",
            ),
            manifest(
                "scenario",
                SCENARIO,
                "[dependencies]\nsim-runner.workspace = true\n",
            ),
        ]);
        assert_eq!(failures(&w), Vec::<String>::new());
        let mut bad = w.clone();
        bad[4].text.push_str("liftsim-campaign.workspace = true\n");
        bad[5]
            .text
            .push_str("[build-dependencies]\nliftsim-testkit.workspace = true\n");
        let f = failures(&bad);
        assert_eq!(f.len(), 2, "{f:?}");
        assert!(f.iter().any(|f| f.contains("only the front ends")), "{f:?}");
        let mut bad = w;
        bad[6].text.push_str("liftsim-campaign.workspace = true\n");
        let f = failures(&bad);
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].starts_with("crates/scenario/Cargo.toml"), "{f:?}");
    }

    #[test]
    fn the_bottom_crates_depend_on_nothing() {
        let mut w = workspace(vec![]);
        w[0].text
            .push_str("[dependencies]\nsim-runner.workspace = true\n");
        w[1].text.push_str("serde = \"1\"\n");
        let f = failures(&w);
        assert_eq!(f.len(), 2, "{f:?}");
    }

    #[test]
    fn a_banned_crate_in_the_engine_tree_fails() {
        let m = manifest(
            "sim-runner",
            ENGINE,
            "[dependencies]\nliftsim-core.workspace = true\nwaves.workspace = true\n",
        );
        let edge = |g: &mut Graph, a: &str, b: &str| {
            g.entry(a.to_owned()).or_default().insert(b.to_owned());
        };
        let mut g = Graph::new();
        edge(&mut g, ENGINE, CORE);
        edge(&mut g, ENGINE, "waves");
        edge(&mut g, "waves", "serde");
        assert_eq!(check_engine_tree(&g, &m).len(), 0);
        edge(&mut g, "waves", "rand");
        edge(&mut g, "rand", "toml");
        let f: Vec<String> = check_engine_tree(&g, &m)
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].starts_with("crates/sim-runner/Cargo.toml:6:"), "{f:?}");
        assert!(
            f[0].contains("sim-runner -> waves -> rand -> toml"),
            "{f:?}"
        );
    }
}
