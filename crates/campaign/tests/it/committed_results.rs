//! The committed campaign results are what the engine computes now.
//!
//! `cargo xtask results --check` compares the pages of docs/results with
//! their CSVs; this compares the CSVs with the engine. For every
//! `docs/results/<name>/stats.csv`, the last case of the bundled campaign
//! `data/campaigns/<name>.toml` whose runs all kept the wire taut (no
//! slack event in any seed: a slack wire's snap makes the run sensitive
//! to the last bit of any input) is rerun with every seed, as a one-case
//! campaign through [`sweep`], and its stats row must equal the committed
//! one within [`REL_TOL`]. A change that moves a campaign's numbers fails
//! here until the campaign is rerun (the recipe is in
//! docs/results/campaigns.md).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use liftsim_campaign::{Campaign, Plan, SimRunner, SweepOptions, sweep};

/// Largest relative difference accepted per stats value.
const REL_TOL: f64 = 1e-6;
/// Differences below this are accepted whatever the value (a standard
/// deviation of identical runs is round-off, about 1e-17).
const ABS_TOL: f64 = 1e-12;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Rows of a CSV file as column -> value, in order.
fn read_rows(path: &Path) -> Vec<BTreeMap<String, String>> {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = r.headers().unwrap().clone();
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            header
                .iter()
                .zip(rec.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

/// The campaign at `path` reduced to its case `case` of `plan`: the axes
/// removed, the case's overrides (the campaign's `set` entries and its
/// axis values) as `set`, everything else (seeds, criteria, paths) kept.
fn one_case_campaign(path: &Path, campaign: &Campaign, plan: &Plan, case: usize) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let mut table: toml::Table = toml::from_str(&text).unwrap();
    for key in ["axes", "axis", "sea_state", "set"] {
        table.remove(key);
    }
    table.insert(
        "base_scenario".into(),
        toml::Value::String(campaign.base_scenario().display().to_string()),
    );
    let mut set = toml::Table::new();
    for (p, literal) in &plan.cases[case].overrides {
        let v: toml::Table = toml::from_str(&format!("v = {literal}")).unwrap();
        set.insert(p.clone(), v["v"].clone());
    }
    table.insert("set".into(), toml::Value::Table(set));
    toml::to_string(&table).unwrap()
}

/// Whether committed value `want` and recomputed `got` agree.
fn agree(want: &str, got: &str) -> bool {
    match (want.parse::<f64>(), got.parse::<f64>()) {
        (Ok(a), Ok(b)) if a.is_finite() && b.is_finite() => {
            (a - b).abs() <= ABS_TOL || (a - b).abs() <= REL_TOL * a.abs().max(b.abs())
        }
        _ => want == got,
    }
}

#[test]
fn committed_campaign_stats_match_the_engine() {
    let results = repo().join("docs/results");
    let mut checked = Vec::new();
    let mut failures = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(&results)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("stats.csv").is_file())
        .collect();
    names.sort();
    for dir in names {
        let name = dir.file_name().unwrap().to_string_lossy().to_string();
        let path = repo().join("data/campaigns").join(format!("{name}.toml"));
        let campaign = Campaign::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        let plan = Plan::new(&campaign).unwrap();
        let committed = read_rows(&dir.join("stats.csv"));
        let case = committed
            .iter()
            .filter(|r| r["slack_events_max"] == "0" && r["n_failed"] == "0")
            .filter_map(|r| r["case_index"].parse::<usize>().ok())
            .max()
            .unwrap_or_else(|| panic!("{name}: no case without slack"));
        let tmp = tempfile::tempdir().unwrap();
        let file = tmp.path().join(format!("{name}-case.toml"));
        std::fs::write(&file, one_case_campaign(&path, &campaign, &plan, case)).unwrap();
        let out = tmp.path().join("out");
        let runner = SimRunner::new(campaign.file.paths.seed.clone());
        sweep(&SweepOptions::new(&file, &out), &runner).unwrap_or_else(|e| panic!("{name}: {e}"));
        let got = read_rows(&out.join("stats.csv"));
        assert_eq!(got.len(), 1, "{name}: one case");
        let want = committed
            .iter()
            .find(|r| r["case_index"] == case.to_string())
            .unwrap_or_else(|| panic!("{name}: no row for case {case}"));
        let axes: Vec<&str> = plan.columns.iter().map(|c| c.name.as_str()).collect();
        let mut compared = 0;
        for (column, w) in want {
            if column == "case_index" || axes.contains(&column.as_str()) {
                continue;
            }
            // A column no run of the one case fills is left out of its
            // table; the committed row has it empty.
            let g = got[0].get(column).map_or("", String::as_str);
            compared += 1;
            if !agree(w, g) {
                failures.push(format!(
                    "{name} case {case} ({}): {column} committed {w}, engine {g}",
                    plan.cases[case].labels.join(", ")
                ));
            }
        }
        checked.push(format!("{name} case {case}: {compared} values"));
    }
    eprintln!("{}", checked.join("\n"));
    assert!(checked.len() >= 7, "{checked:?}");
    assert!(
        failures.is_empty(),
        "committed results are stale (rerun them, docs/results/campaigns.md):\n{}",
        failures.join("\n")
    );
}
