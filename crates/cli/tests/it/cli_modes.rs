//! `liftsim modes` from the command line: the JSON's keys; the vertical
//! periods of the elastic rod with an end mass (EA 3e8 N, 25 kg/m, 100 t,
//! tip fixed) at 1000 to 4000 m against the exact roots of
//! `kL tan kL = m L / M` at the default segment count; the resonant depth
//! against the periods either side of it; the table; bad lengths and a bad
//! segment count exit with code 2 and one line naming the field, the value
//! and what is allowed. With the crown-mounted passive compensator of
//! `deep-template-passive`: the gas's stiffness and force at the reported
//! stroke against the polytropic law, the first vertical period against
//! the gas in series with the wire, and the gas's lift-off from its stop,
//! a jump of the period over Tp that is no resonance.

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
    // The vessel-to-vessel box (10 t, 24 m^3) would float submerged.
    let o = run_cli(BIN, &["modes", "v2v-ss4"]);
    assert_fails(
        &o,
        &["payload.mass_kg", "10000", "24600 kg", "24.00 m^3", "float"],
    );
}

/// `liftsim modes deep-template-passive --json` with `sets` and `extra`.
fn passive_json(sets: &[&str], extra: &[&str]) -> Value {
    let mut args: Vec<&str> = vec!["modes", "deep-template-passive"];
    for s in sets {
        args.extend(["--set", s]);
    }
    args.extend_from_slice(extra);
    args.push("--json");
    serde_json::from_str(&run_cli_ok(BIN, &args)).expect("modes --json is JSON")
}

#[test]
fn the_compensator_is_in_series_with_the_wire() {
    // deep-template-passive's gas (data/scenarios/deep-template-passive.toml)
    // on its wire without deck wire (the tip 25 m up, the payload 6 m high).
    let (a, v0, n, p0, m_c) = (0.15, 5.71, 1.4, 1.006e7, 1.0e4);
    let g = 9.80665;
    let j = passive_json(
        &["wire.length_at_surface_m=22"],
        &["--lengths-m", "1000,1500"],
    );
    let (ea, mu) = (
        j["ea_n"].as_f64().unwrap(),
        j["mass_per_length_kg_m"].as_f64().unwrap(),
    );
    let m = j["payload_mass_kg"].as_f64().unwrap() + j["payload_added_mass_kg"].as_f64().unwrap();
    let mut worst_gas: f64 = 0.0;
    let mut worst_period: f64 = 0.0;
    for row in j["modes"].as_array().unwrap() {
        let l = row["length_m"].as_f64().unwrap();
        let x = row["compensator_stroke_m"].as_f64().expect("a stroke");
        let k_c = row["compensator_stiffness_n_m"]
            .as_f64()
            .expect("a stiffness");
        assert!((0.0..8.0).contains(&x), "off the stops at {l} m: {x}");
        // The polytropic law at the stroke: p = p0 (V0 / V)^n, k = n p A^2 / V;
        // the gas carries the top tension and the sheave's weight.
        let v = v0 - a * x;
        let p = p0 * (v0 / v).powf(n);
        let top = row["top_tension_n"].as_f64().unwrap();
        worst_gas = worst_gas
            .max((k_c - n * p * a * a / v).abs() / k_c)
            .max((p * a - (top + m_c * g)).abs() / (p * a));
        // Springs in series, Rayleigh's mass on the static shape (the
        // sheave moves phi = k / k_c, the wire linearly from phi to 1).
        let k_w = ea / l;
        let k = 1.0 / (1.0 / k_w + 1.0 / k_c);
        let phi = k / k_c;
        let mass = m + m_c * phi * phi + mu * l * (phi * phi + phi + 1.0) / 3.0;
        let series = 2.0 * std::f64::consts::PI * (mass / k).sqrt();
        let gas_alone = 2.0 * std::f64::consts::PI * ((m + m_c) / k_c).sqrt();
        let wire_alone = 2.0 * std::f64::consts::PI * ((m + mu * l / 3.0) / k_w).sqrt();
        let t1 = row["vertical_periods_s"][0].as_f64().unwrap();
        assert!(
            t1 > gas_alone && t1 > wire_alone,
            "{l} m: {t1} s, gas alone {gas_alone} s, wire alone {wire_alone} s"
        );
        worst_period = worst_period.max((t1 - series).abs() / series);
    }
    check!(
        id: "cli.modes.compensator_gas",
        what: "deep-template-passive at 1000 and 1500 m (no deck wire): the compensator's stiffness at its reported stroke, and its force against the top tension and the sheave's weight",
        reference: "analytic: p = p0 (V0 / (V0 - A x))^n, k = n p A^2 / V, p A = T_top + m_c g",
        unit: "relative",
        measured: worst_gas,
        at_most: 1e-6,
    );
    check!(
        id: "cli.modes.compensator_series_period",
        what: "first vertical period of liftsim modes deep-template-passive at 1000 and 1500 m (no deck wire)",
        reference: "analytic: springs in series, 1 / k = 1 / k_w + 1 / k_c, k_w = E A / L, M = m + A + m_c phi^2 + mu L (phi^2 + phi + 1) / 3",
        unit: "relative",
        measured: worst_period,
        at_most: 3e-3,
    );
    // Without the compensator the rows have no compensator keys.
    let bare: Value = serde_json::from_str(&run_cli_ok(
        BIN,
        &["modes", "deep-template", "--lengths-m", "1000", "--json"],
    ))
    .unwrap();
    assert!(
        bare["modes"][0].get("compensator_stroke_m").is_none(),
        "{bare}"
    );
}

#[test]
fn the_gas_lifting_off_its_stop_is_no_resonance() {
    // Sized for the wire's weight at depth, the gas sits on its lower stop
    // at 100 m (the wire's short period, below Tp) and is off it at 500 m
    // (the gas's long period, above Tp): the first period jumps over Tp
    // where the wire's weight lifts the gas off, which is no crossing.
    let j = passive_json(&[], &["--lengths-m", "100,500"]);
    let rows = j["modes"].as_array().unwrap();
    let tp = j["peak_period_s"].as_f64().unwrap();
    let t = |i: usize| rows[i]["vertical_periods_s"][0].as_f64().unwrap();
    assert!(rows[0]["compensator_stroke_m"].as_f64().unwrap() < 0.0);
    assert!(t(0) < tp && t(1) > tp, "{} / {} s", t(0), t(1));
    assert!(j["resonant_length_m"].is_null(), "{j}");
    let out = run_cli_ok(
        BIN,
        &["modes", "deep-template-passive", "--lengths-m", "500"],
    );
    for needle in ["stroke_m", "k_comp_n_m", "does not cross Tp"] {
        assert!(out.contains(needle), "missing {needle:?} in:\n{out}");
    }
}
