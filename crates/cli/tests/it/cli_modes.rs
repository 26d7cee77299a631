//! `liftsim modes` from the command line: the JSON's keys; the vertical
//! periods of the elastic rod with an end mass (EA 3e8 N, 25 kg/m, 100 t,
//! tip fixed) at 1000 to 4000 m against the exact roots of
//! `kL tan kL = m L / M` at the default segment count; the resonant depth
//! against the periods either side of it; the table; bad lengths and a bad
//! segment count exit with code 2 and one line naming the field, the value
//! and what is allowed.

use liftsim_testkit::cli::{assert_fails, run_cli, run_cli_ok};
use liftsim_validation::check;
use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_liftsim");

/// The rod on the bundled deep-water lift: E A = 3e8 N on its 96 mm wire,
/// 25 kg/m, a 100 t payload without added mass, no deck wire (the crane
/// tip 25 m up, the payload 6 m high), a sea deep enough for 4000 m.
fn rod_sets() -> Vec<String> {
    let area = std::f64::consts::PI / 4.0 * 0.096 * 0.096;
    [
        format!("wire.e_pa={}", 3.0e8 / area),
        "wire.mass_per_length_kg_m=25".into(),
        "wire.length_at_surface_m=22".into(),
        "payload.mass_kg=1e5".into(),
        "payload.heave_added_mass_kg=0".into(),
        "sea.depth_m=5000".into(),
    ]
    .into_iter()
    .flat_map(|s| ["--set".to_string(), s])
    .collect()
}

fn modes_json(extra: &[&str]) -> Value {
    let sets = rod_sets();
    let mut args: Vec<&str> = vec!["modes", "deep-template"];
    args.extend(sets.iter().map(String::as_str));
    args.extend_from_slice(extra);
    args.push("--json");
    serde_json::from_str(&run_cli_ok(BIN, &args)).expect("modes --json is JSON")
}

/// The first root of `x tan x = r` (bisection on `(0, pi/2)`).
fn first_root(r: f64) -> f64 {
    let (mut a, mut b) = (1e-12, std::f64::consts::FRAC_PI_2 - 1e-12);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m * m.tan() > r {
            b = m;
        } else {
            a = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn the_rod_periods_match_the_exact_rod_at_the_default_segment_count() {
    let j = modes_json(&["--lengths-m", "1000,2000,3000,4000"]);
    for key in [
        "ea_n",
        "mass_per_length_kg_m",
        "payload_mass_kg",
        "payload_added_mass_kg",
        "modes",
    ] {
        assert!(j.get(key).is_some(), "missing {key}: {j}");
    }
    assert!((j["ea_n"].as_f64().unwrap() - 3.0e8).abs() < 1.0);
    assert_eq!(j["payload_added_mass_kg"].as_f64(), Some(0.0));
    let (ea, mu, m): (f64, f64, f64) = (3.0e8, 25.0, 1.0e5);
    let c = (ea / mu).sqrt();
    let issue = [3.778, 5.553, 7.054, 8.433];
    let mut worst: f64 = 0.0;
    for (i, row) in j["modes"].as_array().unwrap().iter().enumerate() {
        let l = row["length_m"].as_f64().unwrap();
        let kl = first_root(mu * l / m);
        let exact = 2.0 * std::f64::consts::PI * l / (kl * c);
        assert!((exact - issue[i]).abs() < 5e-4, "{exact} vs {}", issue[i]);
        let t1 = row["vertical_periods_s"][0].as_f64().unwrap();
        worst = worst.max((t1 - exact).abs() / exact);
        let p = row["pendulum_periods_s"].as_array().unwrap();
        assert!(!p.is_empty() && p[0].as_f64().unwrap() > t1);
    }
    check!(
        id: "cli.modes.rod_first_period",
        what: "first vertical period of liftsim modes at 1000-4000 m, default segment count (one per 50 m)",
        reference: "analytic: elastic rod with an end mass, kL tan kL = m L / M",
        unit: "relative",
        measured: worst,
        at_most: 5e-3,
    );
}

#[test]
fn the_resonant_depth_lies_where_the_first_period_crosses_tp() {
    // The bundled sea's Tp is 8 s; the rod's T1 passes it between 3000
    // and 4000 m.
    let j = modes_json(&["--lengths-m", "3000,4000"]);
    let l = j["resonant_length_m"].as_f64().expect("a resonant length");
    assert!((3000.0..4000.0).contains(&l), "{l}");
    let d = j["resonant_depth_m"].as_f64().unwrap();
    let at = modes_json(&["--lengths-m", &format!("{l}")]);
    // The payload's centre hangs the wire's length below the tip (25 m
    // up) less half its height (3 m), plus the wire's stretch, which is
    // less than the top tension's over the whole length.
    let stretch = d - (l - 25.0 + 3.0);
    let most = l * at["modes"][0]["top_tension_n"].as_f64().unwrap() / 3.0e8;
    assert!(
        stretch > 0.0 && stretch < most,
        "stretch {stretch} of at most {most}"
    );
    let t1 = at["modes"][0]["vertical_periods_s"][0].as_f64().unwrap();
    assert!((t1 - 8.0).abs() < 1e-6, "{t1}");
}

#[test]
fn the_table_lists_each_length() {
    let out = run_cli_ok(BIN, &["modes", "deep-template", "--lengths-m", "500,1500"]);
    for needle in [
        "EA ",
        "vertical_periods_s",
        "pendulum_periods_s",
        "500.0",
        "1500.0",
    ] {
        assert!(out.contains(needle), "missing {needle:?} in:\n{out}");
    }
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let o = run_cli(BIN, &["modes", "deep-template", "--lengths-m", "500,-5"]);
    assert_fails(&o, &["--lengths-m", "-5", "(0, 10000]"]);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data");
    let text = std::fs::read_to_string(format!("{data}/scenarios/deep-template.toml"))
        .unwrap()
        .replace(
            "../vessels/construction_vessel.json",
            &format!("{data}/vessels/construction_vessel.json"),
        )
        .replace(
            "mass_per_length_kg_m = 40.0",
            "mass_per_length_kg_m = 40.0\nsegments = 0",
        );
    std::fs::write(&file, text).unwrap();
    let o = run_cli(BIN, &["modes", file.to_str().unwrap()]);
    assert_fails(&o, &["bad.toml", "wire.segments", "0", "[1, 1000]"]);
}
