//! Property tests of every input parser: random mutations of the bundled
//! files (a value replaced by an awkward one, a line deleted or doubled,
//! the text cut short, a character inserted) and random `--set` values
//! never panic. A scenario goes through `liftsim check` (everything but
//! the time loop): exit 0, or exit 2 with a message that names the field
//! or the line. Campaign files, RAO JSON, WAMIT `.4` and `--set` go
//! through their library parsers: `Ok`, or an error naming the field, the
//! line or the file. Case counts are modest so the suite stays fast.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use proptest::prelude::*;
use proptest::test_runner::Config;

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data")
        .canonicalize()
        .unwrap()
}

fn files(dir: &str, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(data().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    v.sort();
    v
}

/// Awkward replacement values (TOML/JSON literals and bare words).
const VALUES: &[&str] = &[
    "-1",
    "0",
    "-0.0",
    "1e308",
    "-1e308",
    "1e-300",
    "nan",
    "inf",
    "-inf",
    "\"x\"",
    "\"\"",
    "[]",
    "{}",
    "true",
    "99999999999999999999",
    "[1.0, \"a\"]",
    "null",
    "0x10",
    "1_000",
];

/// One mutation of a text.
#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the value of the `k`-th `key = value` line.
    Value(usize, String),
    /// Delete line `k` (mod the line count).
    Delete(usize),
    /// Write line `k` twice.
    Double(usize),
    /// Cut the text at byte `k` (mod the length, on a char boundary).
    Cut(usize),
    /// Insert a character at byte `k`.
    Insert(usize, char),
    /// Replace a number somewhere (the `k`-th) by another.
    Number(usize, f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (
            any::<usize>(),
            prop_oneof![
                proptest::sample::select(VALUES).prop_map(str::to_owned),
                any::<f64>().prop_map(|x| format!("{x:?}")),
                any::<i64>().prop_map(|x| x.to_string()),
            ]
        )
            .prop_map(|(k, v)| Mutation::Value(k, v)),
        any::<usize>().prop_map(Mutation::Delete),
        any::<usize>().prop_map(Mutation::Double),
        any::<usize>().prop_map(Mutation::Cut),
        (
            any::<usize>(),
            proptest::sample::select(
                &['"', '[', ']', '{', '=', ',', '\n', '#', '\\', 'é', '\0'][..]
            )
        )
            .prop_map(|(k, c)| Mutation::Insert(k, c)),
        (any::<usize>(), any::<f64>()).prop_map(|(k, x)| Mutation::Number(k, x)),
    ]
}

/// The mutated text and, for a value replacement, the key replaced.
fn apply(text: &str, m: &Mutation) -> (String, Option<String>) {
    let lines: Vec<&str> = text.lines().collect();
    let boundary = |k: usize| {
        let mut k = k % (text.len() + 1);
        while !text.is_char_boundary(k) {
            k -= 1;
        }
        k
    };
    match m {
        Mutation::Value(k, v) => {
            let kv: Vec<usize> = (0..lines.len())
                .filter(|&i| {
                    let l = lines[i].trim_start();
                    !l.starts_with('#') && !l.starts_with('[') && l.contains(" = ")
                })
                .collect();
            if kv.is_empty() {
                return (text.to_owned(), None);
            }
            let i = kv[k % kv.len()];
            let (key, _) = lines[i].split_once(" = ").unwrap();
            let mut out: Vec<String> = lines.iter().map(|l| (*l).to_owned()).collect();
            out[i] = format!("{key} = {v}");
            (
                out.join("\n"),
                Some(key.trim().trim_matches('"').to_owned()),
            )
        }
        Mutation::Delete(k) | Mutation::Double(k) => {
            let i = k % lines.len().max(1);
            let mut out: Vec<&str> = lines.clone();
            if matches!(m, Mutation::Delete(_)) {
                out.remove(i);
            } else {
                out.insert(i, lines[i]);
            }
            (out.join("\n"), None)
        }
        Mutation::Cut(k) => (text[..boundary(*k)].to_owned(), None),
        Mutation::Insert(k, c) => {
            let b = boundary(*k);
            (format!("{}{c}{}", &text[..b], &text[b..]), None)
        }
        Mutation::Number(k, x) => {
            // The k-th run of digits (with sign, point and exponent).
            let bytes = text.as_bytes();
            let mut starts = Vec::new();
            let mut i = 0;
            while i < bytes.len() {
                if bytes[i].is_ascii_digit() && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric()) {
                    let s = i;
                    while i < bytes.len()
                        && (bytes[i].is_ascii_digit() || b".eE-+".contains(&bytes[i]))
                    {
                        i += 1;
                    }
                    starts.push((s, i));
                } else {
                    i += 1;
                }
            }
            if starts.is_empty() {
                return (text.to_owned(), None);
            }
            let (s, e) = starts[k % starts.len()];
            (format!("{}{x:?}{}", &text[..s], &text[e..]), None)
        }
    }
}

/// An error message names something: the key replaced, a field in
/// backticks, a line, or the file.
fn names_something(msg: &str, key: Option<&str>, file: &str) -> bool {
    !msg.trim().is_empty()
        && (key.is_some_and(|k| msg.contains(k))
            || msg.contains('`')
            || msg.contains("line")
            || msg.contains(file))
}

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(48))]

    /// Scenario TOML, through `liftsim check` (a copy next to a link to the
    /// bundled vessels, so relative RAO paths still resolve).
    #[test]
    fn mutated_scenarios_check_or_exit_2_naming_the_field(
        file in 0usize..64, m in mutation()
    ) {
        let all = files("scenarios", "toml");
        let src = &all[file % all.len()];
        let text = std::fs::read_to_string(src).unwrap();
        let (mutated, key) = apply(&text, &m);
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("scenarios")).unwrap();
        #[cfg(unix)]
        std::os::unix::fs::symlink(data().join("vessels"), dir.path().join("vessels")).unwrap();
        let path = dir.path().join("scenarios").join(src.file_name().unwrap());
        std::fs::write(&path, &mutated).unwrap();
        let o = liftsim_testkit::cli::run_cli(
            env!("CARGO_BIN_EXE_liftsim"),
            &["check", path.to_str().unwrap()],
        );
        let err = String::from_utf8_lossy(&o.stderr);
        prop_assert!(
            matches!(o.status.code(), Some(0 | 2)),
            "{m:?} on {}: exit {:?}\n{err}", src.display(), o.status.code()
        );
        if o.status.code() == Some(2) {
            prop_assert!(
                names_something(&err, key.as_deref(), "scenarios/"),
                "{m:?} on {}: {err}", src.display()
            );
        }
    }

    /// Campaign TOML: the file and its grid of cases.
    #[test]
    fn mutated_campaigns_load_or_name_the_field(file in 0usize..64, m in mutation()) {
        let all = files("campaigns", "toml");
        let src = &all[file % all.len()];
        let (mutated, key) = apply(&std::fs::read_to_string(src).unwrap(), &m);
        let r = catch_unwind(AssertUnwindSafe(|| {
            liftsim_campaign::Campaign::from_toml(&mutated, src)
                .map_err(|e| e.to_string())
                .and_then(|c| liftsim_campaign::Plan::new(&c).map(|p| p.n_units()))
        }));
        prop_assert!(r.is_ok(), "{m:?} on {} panicked", src.display());
        if let Ok(Err(msg)) = r {
            prop_assert!(names_something(&msg, key.as_deref(), "campaigns/"), "{m:?}: {msg}");
        }
    }

    /// RAO JSON.
    #[test]
    fn mutated_rao_json_reads_or_names_the_problem(file in 0usize..64, m in mutation()) {
        let all = files("vessels", "json");
        let src = &all[file % all.len()];
        let (mutated, _) = apply(&std::fs::read_to_string(src).unwrap(), &m);
        let name = src.file_name().unwrap().to_string_lossy().into_owned();
        let r = catch_unwind(|| vessel_rao::json::parse_json(&mutated, &name).map(drop));
        prop_assert!(r.is_ok(), "{m:?} on {name} panicked");
        if let Ok(Err(e)) = r {
            let msg = e.to_string();
            prop_assert!(names_something(&msg, None, &name), "{m:?}: {msg}");
        }
    }

    /// WAMIT `.4`.
    #[test]
    fn mutated_wamit_reads_or_names_the_problem(file in 0usize..64, m in mutation()) {
        let all = files("vessels", "4");
        let src = &all[file % all.len()];
        let (mutated, _) = apply(&std::fs::read_to_string(src).unwrap(), &m);
        let name = src.file_name().unwrap().to_string_lossy().into_owned();
        let r = catch_unwind(|| {
            vessel_rao::wamit::import_wamit4_text(
                &mutated,
                &name,
                vessel_rao::wamit::Companions::default(),
                &vessel_rao::ImportOptions::default(),
            )
            .map(drop)
        });
        prop_assert!(r.is_ok(), "{m:?} on {name} panicked");
        if let Ok(Err(e)) = r {
            let msg = e.to_string();
            prop_assert!(names_something(&msg, None, &name), "{m:?}: {msg}");
        }
    }

    /// `--set PATH=VALUE` with real and made-up paths and awkward values.
    #[test]
    fn set_values_apply_or_name_the_path(
        path in proptest::sample::select(&[
            "sea.hs_m", "sea.wp_rad_s", "sea.seed", "sea.kind", "sea.n_components",
            "wire.swl_n", "wire.damping_ratio", "winch.max_speed_m_s", "payload.mass_kg",
            "simulation.duration_s", "simulation.dt_s", "control.mode", "operation",
            "sea", "nosuch.field", "sea.hs_m.deeper", "", "=", "a..b",
        ][..]),
        value in prop_oneof![
            proptest::sample::select(VALUES).prop_map(str::to_owned),
            any::<f64>().prop_map(|x| format!("{x:?}")),
            "[a-z=\\[\\]\"., 0-9]{0,12}",
        ],
    ) {
        let src = data().join("scenarios/thesis-ss5.toml");
        let text = std::fs::read_to_string(&src).unwrap();
        let set = format!("{path}={value}");
        let r = catch_unwind(AssertUnwindSafe(|| {
            liftsim_scenario::parse_scenario(&text, &src, std::slice::from_ref(&set)).map(drop)
        }));
        prop_assert!(r.is_ok(), "--set {set} panicked");
        if let Ok(Err(e)) = r {
            let msg = e.to_string();
            prop_assert!(
                !path.is_empty() && msg.contains(path) || msg.contains("--set"),
                "--set {set}: {msg}"
            );
        }
    }
}
