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

/// Samples whose optional columns are set in some rows only: column `k` of
/// [`OPTIONAL_COLUMNS`] holds `k + 1 + row / 10` in rows `k ..` and `NaN`
/// before; the last column is `NaN` throughout.
fn partly_optional_samples() -> Vec<sim_runner::Sample> {
    (0..40)
        .map(|row| {
            let mut s = sim_runner::Sample {
                t_s: 0.05 * f64::from(row),
                wire_tension_n: 1000.0 + f64::from(row),
                ..sim_runner::Sample::default()
            };
            let v = |k: u32| {
                if row >= k {
                    f64::from(k + 1) + f64::from(row) / 10.0
                } else {
                    f64::NAN
                }
            };
            s.payload_to_deck_m = v(0);
            s.deck_vz_up_m_s = v(1);
            s.compensator_stroke_m = v(2);
            s.compensator_gas_pressure_pa = v(3);
            s.compensator_force_n = v(4);
            s.compensator_dissipated_power_w = v(5);
            s.compensator_active_power_w = v(6);
            s.payload_to_seabed_m = v(7);
            s.seabed_force_up_n = v(8);
            s
        })
        .collect()
}

/// `Sample::optional_values` follows `OPTIONAL_COLUMNS`, and the time
/// series keeps exactly the optional columns some row sets, each with its
/// values, every other column whole (the streamed writer against a plain
/// serialisation of every column).
#[test]
fn optional_columns_are_kept_where_set_and_dropped_where_nan_throughout() {
    let samples = partly_optional_samples();
    for (row, s) in samples.iter().enumerate() {
        for (k, v) in s.optional_values().iter().enumerate() {
            let want = if row >= k && k < OPTIONAL_COLUMNS.len() - 1 {
                (k + 1) as f64 + row as f64 / 10.0
            } else {
                f64::NAN
            };
            assert!(
                v == &want || (v.is_nan() && want.is_nan()),
                "{}: {v} vs {want}",
                OPTIONAL_COLUMNS[k]
            );
        }
    }
    let mut full = csv::Writer::from_writer(Vec::new());
    for s in &samples {
        full.serialize(s).unwrap();
    }
    let full = full.into_inner().unwrap();
    let mut rd = csv::Reader::from_reader(full.as_slice());
    let all: Vec<String> = rd.headers().unwrap().iter().map(str::to_string).collect();
    let all_rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();

    let got = timeseries_csv(&samples).unwrap();
    let mut rd = csv::Reader::from_reader(got.as_slice());
    let header: Vec<String> = rd.headers().unwrap().iter().map(str::to_string).collect();
    let rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();
    let dropped = OPTIONAL_COLUMNS[OPTIONAL_COLUMNS.len() - 1];
    let kept: Vec<&String> = all.iter().filter(|c| c.as_str() != dropped).collect();
    assert_eq!(header.iter().collect::<Vec<_>>(), kept);
    assert_eq!(rows.len(), samples.len());
    for (r, full_row) in rows.iter().zip(&all_rows) {
        let want: Vec<&str> = all
            .iter()
            .zip(full_row.iter())
            .filter(|(c, _)| c.as_str() != dropped)
            .map(|(_, v)| v)
            .collect();
        assert_eq!(r.iter().collect::<Vec<_>>(), want);
    }
    // Nothing dropped when every optional column is set somewhere.
    let mut every = samples.clone();
    every[5].wire_top_tension_n = 1.0;
    let text = String::from_utf8(timeseries_csv(&every).unwrap()).unwrap();
    assert_eq!(text.lines().next().unwrap(), all.join(","));
    // No samples: the header of every column.
    let empty = String::from_utf8(timeseries_csv(&[]).unwrap()).unwrap();
    assert_eq!(empty.trim_end(), all.join(","));
}
