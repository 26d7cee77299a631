//! No column without content: in a blended lowering of thesis-ss5 through
//! the splash zone, every column of `timeseries.csv` moves, and the
//! columns of parts the run does not have (deck, compensator) are left out.

use liftsim_output::timeseries_csv;
use liftsim_scenario::{FileCheck, load_scenario, resolve_scenario_path, run_scenario};
use sim_runner::sample::OPTIONAL_COLUMNS;

/// Columns that are rightly constant in this run, and why.
const CONSTANT: [(&str, &str); 1] = [(
    "winch_saturated",
    "the thesis winch has no limits, so it never saturates",
)];

#[test]
fn every_column_of_a_blended_lowering_moves() {
    let path = resolve_scenario_path("thesis-ss5").unwrap();
    let sets = vec!["control.mode=\"blended\"".to_string()];
    let s = load_scenario(&path, &sets, FileCheck::Check).unwrap();
    let r = run_scenario(&s, &mut |_| {}).unwrap();
    let csv = timeseries_csv(r.samples()).unwrap();
    let mut rd = csv::Reader::from_reader(csv.as_slice());
    let header: Vec<String> = rd.headers().unwrap().iter().map(str::to_string).collect();
    let rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();
    for c in OPTIONAL_COLUMNS {
        assert!(
            !header.iter().any(|h| h == c),
            "{c} is written for a run without its part"
        );
    }
    let mut flat = Vec::new();
    for (i, name) in header.iter().enumerate() {
        let first = &rows[0][i];
        let moves = rows.iter().any(|r| &r[i] != first);
        let expected_constant = CONSTANT.iter().any(|(c, _)| c == name);
        if moves == expected_constant {
            flat.push(name.clone());
        }
    }
    assert!(
        flat.is_empty(),
        "columns constant (or, if listed as constant, moving) in a blended SS5 lowering: {flat:?}"
    );
}
