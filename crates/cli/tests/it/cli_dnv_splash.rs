//! `liftsim dnv-splash` from the command line, on the bundled `thesis-ss5`
//! scenario (time-domain part shortened to 60 s): the table shows every
//! term and both sides; the JSON parses and its numbers agree with
//! independent references (closed-form PM Tz, the thesis's wire stiffness,
//! DNV's slamming and snap formulas by hand, the crane-tip motion
//! integrated here from `liftsim rao`'s point-RAO curve, the characteristic
//! water kinematics against crate `waves`' Airy wave, the Tz-range sweep's
//! governing point recomputed with crate `hydro`); a bad `--set` exits with
//! code 2 and one line.

use std::f64::consts::PI;

use liftsim_testkit::cli::{assert_fails, run_cli, run_cli_ok};
use liftsim_testkit::models::vessel_file;
use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_liftsim");
const SHORT: &str = "simulation.duration_s=60";

fn num(v: &Value, path: &[&str]) -> f64 {
    let mut x = v;
    for p in path {
        x = &x[*p];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path:?} is not a number: {x}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn table_shows_every_term_and_both_sides() {
    let text = run_cli_ok(BIN, &["dnv-splash", "thesis-ss5", "--set", SHORT]);
    for needle in [
        "Hs 3.00 m",
        "Tz ",
        "eta_ct",
        "v_ct",
        "a_ct",
        "slamming force F_slam",
        "varying buoyancy F_rho",
        "mass force F_M",
        "drag force F_D",
        "hydrodynamic force F_hyd",
        "slack sling limit",
        "slack sling check",
        "snap load F_snap",
        "total F_total",
        "DAF",
        "DNV simplified",
        "time domain",
        "min wire tension",
        "max wire tension",
        "eq. not verified",
        "DNV Tz range sweep (4.3.2.1",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in:\n{text}");
    }
    assert!(!text.contains("(not run)"), "{text}");
    let skipped = run_cli_ok(BIN, &["dnv-splash", "thesis-ss5", "--no-time-domain"]);
    assert!(skipped.contains("(not run)"), "{skipped}");
}

/// The scenario's Pierson-Moskowitz density S(w) = A w^-5 exp(-B w^-4).
fn pm_density(hs: f64, wp: f64, w: f64) -> f64 {
    let a = 5.0 / 16.0 * hs * hs * wp.powi(4);
    let b = 1.25 * wp.powi(4);
    a * w.powi(-5) * (-b * w.powi(-4)).exp()
}

/// `(omega, |H_point_up|)` from `liftsim rao --point`.
fn point_rao_curve(heading_deg: f64) -> Vec<(f64, f64)> {
    let h = format!("{heading_deg}");
    let vessel = vessel_file("construction_vessel.json");
    let text = run_cli_ok(
        BIN,
        &[
            "rao",
            vessel.to_str().unwrap(),
            "--heading",
            &h,
            "--point=-5,20,-25",
        ],
    );
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|c| *c == "point_up_amp_m_m")
        .unwrap();
    lines
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (f[0], f[col])
        })
        .collect()
}

fn interp(curve: &[(f64, f64)], w: f64) -> f64 {
    match curve.windows(2).find(|p| p[0].0 <= w && w <= p[1].0) {
        Some(p) => p[0].1 + (p[1].1 - p[0].1) * (w - p[0].0) / (p[1].0 - p[0].0),
        None => 0.0, // above the table (the band starts above its first row)
    }
}

#[test]
fn json_agrees_with_independent_references() {
    let text = run_cli_ok(BIN, &["dnv-splash", "thesis-ss5", "--json", "--set", SHORT]);
    let v: Value = serde_json::from_str(&text).unwrap();
    let d = &v["dnv"];
    let f = num(d, &["characteristic_hydrodynamic_force_n"]);
    assert!(f.is_finite() && f > 0.0, "{f}");

    // Tz of a PM spectrum: Tp (1.25 pi)^(-1/4) (closed-form moments).
    let (hs, wp) = (3.0, 1.05);
    let tz = 2.0 * PI / wp * (1.25 * PI).powf(-0.25);
    assert!(rel(num(d, &["sea", "tz_s"]), tz) < 1e-3);
    assert!(rel(num(d, &["sea", "hs_m"]), hs) < 1e-12);

    // Wire stiffness: thesis 5.3, 8.25e6 N/m (E pi d^2 / 4 / 75 m).
    let k = num(d, &["hoisting_stiffness_n_m"]);
    assert!(rel(k, 8.25e6) < 1e-3, "{k}");

    // Crane-tip motion: integrate |H|^2 S w^2n here from the RAO curve.
    let tip = &d["tip"];
    let band = tip["omega_band_rad_s"].as_array().unwrap();
    let (lo, hi) = (band[0].as_f64().unwrap(), band[1].as_f64().unwrap());
    let rel_heading = num(tip, &["relative_heading_deg"]);
    assert!((rel_heading - 225.0).abs() < 1e-9);
    let curve = point_rao_curve(rel_heading);
    let n = 20_000;
    let dw = (hi - lo) / n as f64;
    let mut m = [0.0; 3];
    for i in 0..n {
        let w = lo + dw * (i as f64 + 0.5);
        let s = interp(&curve, w).powi(2) * pm_density(hs, wp, w) * dw;
        m[0] += s;
        m[1] += s * w * w;
        m[2] += s * w.powi(4);
    }
    for (key, mi) in [
        ("motion_std_m", m[0]),
        ("velocity_std_m_s", m[1]),
        ("acceleration_std_m_s2", m[2]),
    ] {
        let got = num(tip, &[key]);
        assert!(rel(got, mi.sqrt()) < 0.015, "{key}: {got} vs {}", mi.sqrt());
    }
    let factor = num(tip, &["sigma_factor"]);
    assert_eq!(factor, 3.6);
    assert!(rel(num(tip, &["amplitude_m"]), 3.6 * m[0].sqrt()) < 0.015);

    // Entry stage of the 2.5 m sphere, rho 1000: DNV's formulas by hand.
    let stages = d["stages"].as_array().unwrap();
    assert_eq!(stages.len(), 3);
    let entry = &stages[0];
    assert_eq!(entry["name"], "entry");
    let area = PI * 1.25 * 1.25;
    let r = &entry["result"];
    let vs = num(r, &["impact_velocity_m_s"]);
    let v_w = 0.9 * hs * 2.0 * PI / tz; // d = 0 at entry
    let v_ct = num(tip, &["velocity_m_s"]);
    assert!(rel(vs, 0.2 + (v_ct * v_ct + v_w * v_w).sqrt()) < 2e-3);
    let slam = 0.5 * 1000.0 * 5.0 * area * vs * vs;
    assert!(rel(num(r, &["slamming_force_n"]), slam) < 1e-9);
    let weight = 21_000.0 * 9.81;
    assert_eq!(
        r["slack_sling_ok"].as_bool().unwrap(),
        num(r, &["hydrodynamic_force_n"]) <= 0.9 * weight
    );
    // Half stage: water-line area of the sphere's equator, half its volume.
    let half = &stages[1]["input"];
    assert!(rel(num(half, &["waterline_area_m2"]), area) < 1e-6);
    assert!(
        rel(
            num(half, &["displaced_volume_m3"]),
            2.0 / 3.0 * PI * 1.25f64.powi(3)
        ) < 1e-6
    );
    // Hemisphere centroid 3R/8 below the water plane.
    assert!(rel(num(half, &["submerged_cog_depth_m"]), 3.0 * 1.25 / 8.0) < 1e-4);
    // Snap load where slack: v_r sqrt(K (M + A33)).
    if let Some(snap) = r["snap_force_n"].as_f64() {
        assert!(rel(snap, vs * (k * 21_000.0).sqrt()) < 1e-9);
    }

    // Characteristic kinematics = amplitude of the vertical particle velocity
    // and acceleration of a deep-water Airy wave (amplitude 0.9 Hs, period
    // Tz, standard gravity) at the centroid depth d, from crate `waves`.
    for st in stages {
        let depth = num(&st["input"], &["submerged_cog_depth_m"]);
        let tz_in = num(&st["input"], &["tz_s"]);
        let omega = 2.0 * PI / tz_in;
        let k = waves::wavenumber_rad_m(omega, None).unwrap();
        let sea = waves::WaveRealisation::from_components(
            vec![waves::WaveComponent {
                amplitude_m: 0.9 * hs,
                omega_rad_s: omega,
                wavenumber_rad_m: k,
                direction_rad: 0.0,
                phase_rad: 0.0,
            }],
            None,
            waves::Stretching::default(),
        )
        .unwrap();
        let (mut vmax, mut amax) = (0.0_f64, 0.0_f64);
        for i in 0..4000 {
            let t = tz_in * i as f64 / 4000.0;
            let p = sea.particle_linear(liftsim_core::Vec3::new(0.0, 0.0, depth), t);
            vmax = vmax.max(p.velocity_m_s.z().abs());
            amax = amax.max(p.acceleration_m_s2.z().abs());
        }
        let r = &st["result"];
        assert!(
            rel(num(r, &["water_velocity_m_s"]), vmax) < 1e-5,
            "{}",
            st["name"]
        );
        assert!(
            rel(num(r, &["water_acceleration_m_s2"]), amax) < 1e-5,
            "{}",
            st["name"]
        );
    }

    // Tz-range sweep (DNV 4.3.2.1): the range in 1 s steps from the
    // retrieved lower bound to 13 s ...
    let range = &d["tz_range"];
    let grid: Vec<f64> = range["tz_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let tz_min = num(&entry["result"], &["tz_min_s"]);
    assert!(rel(grid[0], tz_min) < 1e-12);
    assert_eq!(*grid.last().unwrap(), 13.0);
    for w in grid.windows(2).take(grid.len() - 2) {
        assert!((w[1] - w[0] - 1.0).abs() < 1e-9, "{grid:?}");
    }
    // ... its governing tip motion integrated here for PM with Tp = 1.4 Tz
    // over [0.5 wp, 5 wp] ...
    let tz_g = num(range, &["governing_tz_s"]);
    assert!(grid.contains(&tz_g));
    let wp_g = 2.0 * PI / (1.4 * tz_g);
    let (lo, hi) = (0.5 * wp_g, 5.0 * wp_g);
    let dw = (hi - lo) / n as f64;
    let mut m0 = 0.0;
    for i in 0..n {
        let w = lo + dw * (i as f64 + 0.5);
        m0 += interp(&curve, w).powi(2) * pm_density(hs, wp_g, w) * dw;
    }
    let gtip = &range["governing_tip"];
    assert!(rel(num(gtip, &["motion_std_m"]), m0.sqrt()) < 0.015);
    // ... and its F_hyd recomputed with crate hydro from that stage's input.
    let gname = range["governing_stage"].as_str().unwrap();
    let gst = stages.iter().find(|st| st["name"] == gname).unwrap();
    let mut input: hydro::SplashInput = serde_json::from_value(gst["input"].clone()).unwrap();
    input.tz_s = tz_g;
    input.crane_tip_amplitude_m = num(gtip, &["amplitude_m"]);
    input.crane_tip_velocity_m_s = num(gtip, &["velocity_m_s"]);
    input.crane_tip_acceleration_m_s2 = num(gtip, &["acceleration_m_s2"]);
    let f_g = hydro::dnv_splash(&input).unwrap().hydrodynamic_force_n;
    assert!(rel(num(range, &["hydrodynamic_force_n"]), f_g) < 1e-12);

    // Time-domain side present and sensible.
    let td = &v["time_domain"];
    let f_td = num(td, &["splash_zone_max_abs_hydro_force_n"]);
    assert!(f_td.is_finite() && f_td > 0.0);
    assert!(num(td, &["min_wire_tension_n"]) <= num(td, &["max_wire_tension_n"]));
    assert!(rel(num(td, &["sim_seconds"]), 60.0) < 1e-6);

    // The not-verified mark is in the JSON too.
    let notes = d["notes"].as_array().unwrap();
    assert!(
        notes
            .iter()
            .any(|n| n.as_str().unwrap().contains("eq. not verified"))
    );
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for args in [
        &["dnv-splash", "thesis-ss5", "--set", "sea.hs_m=-1"][..],
        &["dnv-splash", "thesis-ss5", "--set", "payload.nonsense=1"][..],
        &["dnv-splash", "thesis-ss5", "--tip-sigma-factor", "-1"][..],
        &["dnv-splash", "no-such-scenario-file.toml"][..],
    ] {
        assert_fails(&run_cli(BIN, args), &[]);
    }
    let o = run_cli(BIN, &["dnv-splash", "thesis-ss5", "--set", "sea.hs_m=-1"]);
    assert_fails(&o, &["sea.hs_m"]);
}
