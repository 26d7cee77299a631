//! Engine tests: determinism, convergence order of the integrator, statics,
//! ideal heave compensation on a regular wave, and the set-up errors.

use liftsim_scenario::{RunResult, run_scenario};
use liftsim_testkit::scenarios::{bundled as scenario, bundled_run, run};
use liftsim_validation::check;

#[test]
fn same_scenario_gives_bitwise_identical_samples() {
    let s = scenario(
        "thesis-ss5",
        &["simulation.duration_s=30.0", "control.mode=\"blended\""],
    );
    let a = run(&s);
    let b = run(&s);
    assert_eq!(a.samples().len(), b.samples().len());
    let differing = a
        .samples()
        .iter()
        .zip(b.samples())
        .filter(|(x, y)| {
            // Compare bit patterns (NaN == NaN for the deck columns).
            serde_json::to_string(x).unwrap() != serde_json::to_string(y).unwrap()
                || x.wire_tension_n.to_bits() != y.wire_tension_n.to_bits()
                || x.payload_z_up_m.to_bits() != y.payload_z_up_m.to_bits()
        })
        .count();
    check!(
        id: "sim-runner.engine.determinism",
        what: "recorded samples that differ between two runs of thesis-ss5 (blended, 30 s)",
        reference: "property: same scenario and seed give bitwise the same output",
        unit: "samples",
        measured: differing as f64,
        at_most: 0.0,
    );
    assert_eq!(
        a.summary.metrics.max_wire_tension_n.to_bits(),
        b.summary.metrics.max_wire_tension_n.to_bits()
    );
}

/// Payload position at the end of a 6 s hold in air (smooth dynamics, no
/// controller action) at time step `dt`.
fn hold_end_position(dt: f64) -> [f64; 3] {
    let s = scenario(
        "regular-wave",
        &[
            "control.mode=\"none\"",
            "simulation.duration_s=4.0",
            &format!("simulation.dt_s={dt}"),
            &format!("simulation.output_interval_s={dt}"),
            "wire.damping_ratio=0.0",
        ],
    );
    let r = run(&s);
    let last = r.samples().last().expect("samples");
    let mut p = [
        last.payload_z_up_m,
        last.wire_tension_n,
        last.swing_angle_rad,
    ];
    p[1] /= 1.0e5;
    p
}

#[test]
fn integrator_converges_at_fourth_order() {
    let e = |a: [f64; 3], b: [f64; 3]| {
        a.iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let reference = hold_end_position(0.000625);
    let e1 = e(hold_end_position(0.01), reference);
    let e2 = e(hold_end_position(0.005), reference);
    let order = (e1 / e2).log2();
    check!(
        id: "sim-runner.engine.rk4_order_min",
        what: "observed convergence order of the whole engine (hold in air, dt 0.01 vs 0.005 s, reference dt 0.000625 s)",
        reference: "analytic: RK4 is fourth order (lower bound)",
        unit: "-",
        measured: order,
        at_least: 3.5,
        "errors {e1:e}, {e2:e}"
    );
    check!(
        id: "sim-runner.engine.rk4_order_max",
        what: "the same observed order (upper bound: an order far above 4 means the errors are not asymptotic)",
        reference: "analytic: RK4 is fourth order (upper bound)",
        unit: "-",
        measured: order,
        at_most: 4.6,
        "errors {e1:e}, {e2:e}"
    );
}

#[test]
fn tension_in_calm_air_is_the_weight() {
    let s = scenario(
        "regular-wave",
        &[
            "sea.amplitude_m=1e-9",
            "control.mode=\"none\"",
            "simulation.duration_s=4.0",
        ],
    );
    let r = run(&s);
    let w = s.payload.mass_kg * liftsim_core::consts::STANDARD_GRAVITY_M_S2;
    for x in r.samples() {
        check!(
            id: "sim-runner.engine.static_tension",
            what: "wire tension at every sample of a 4 s run in calm air (payload hanging)",
            reference: "analytic: static equilibrium, T = m g",
            unit: "relative",
            measured: (x.wire_tension_n - w).abs() / w,
            at_most: 1e-6,
            "t = {}: tension {} vs m g {w}",
            x.t_s,
            x.wire_tension_n
        );
    }
}

#[test]
fn ideal_heave_compensation_holds_the_payload_still_in_air() {
    // Regular long wave (0.4 rad/s, below the ~0.7 rad/s pendulum mode),
    // payload held in air: `heave` with velocity feed-forward and a stiff
    // winch removes nearly all of the tip's vertical motion (what remains
    // is the pendulum's second-order vertical motion and the winch loop's
    // lag). Near the pendulum resonance the swing's vertical motion
    // dominates instead; see docs/control.md.
    let sets = [
        "simulation.duration_s=60.0",
        "sea.omega_rad_s=0.4",
        "control.feedforward=\"velocity\"",
        "winch.kv=471000.0",
        "winch.kp=3.0",
        "operation.phases=[{kind=\"hold\", duration_s=60.0}]",
    ];
    let mut with: Vec<&str> = sets.to_vec();
    with.push("control.mode=\"heave\"");
    let mut without: Vec<&str> = sets.to_vec();
    without.push("control.mode=\"none\"");
    let c = bundled_run("regular-wave", &with);
    let n = bundled_run("regular-wave", &without);
    let eff_c = c
        .summary
        .metrics
        .compensation_efficiency
        .expect("efficiency");
    let eff_n = n
        .summary
        .metrics
        .compensation_efficiency
        .expect("efficiency");
    check!(
        id: "sim-runner.engine.ideal_heave_compensation",
        what: "compensation efficiency of `heave` on a long regular wave (0.4 rad/s), payload held in air, stiff winch",
        reference: "analytic: ideal compensation removes the tip heave (efficiency 1, less the pendulum's second-order motion)",
        unit: "-",
        measured: eff_c,
        at_least: 0.99,
    );
    assert!(eff_n.abs() < 0.2, "no compensation, efficiency {eff_n}");
}

#[test]
fn too_large_a_step_is_an_error_naming_dt() {
    let s = scenario(
        "thesis-ss5",
        &["simulation.dt_s=0.05", "simulation.output_interval_s=0.05"],
    );
    let e = run_scenario(&s, &mut |_| {}).expect_err("dt too large");
    let msg = e.to_string();
    assert!(msg.contains("simulation.dt_s"), "{msg}");
    assert!(msg.contains("must be <="), "{msg}");
}

#[test]
fn jointed_cranes_put_the_tip_where_their_geometry_says() {
    // A nodding boom slewed to starboard, level, 20 m long, from
    // (-5, 0, -25) and an A-frame leaning 14.036 deg outboard from
    // (-5, 15, -5) with a 20.6155 m leg both reach the thesis's fixed tip
    // (-5, 20, -25): the runs must agree with the fixed-tip run.
    let base = ["simulation.duration_s=20.0"];
    let fixed = bundled_run("thesis-ss5", &base);
    let boom = bundled_run(
        "thesis-ss5",
        &[
            base[0],
            "crane={type=\"nodding-boom\", base_body_m=[-5.0, 0.0, -25.0], slew_deg=90.0, \
             boom_length_m=20.0, luff_deg=0.0}",
        ],
    );
    let frame = bundled_run(
        "thesis-ss5",
        &[
            base[0],
            "crane={type=\"a-frame\", base_body_m=[-5.0, 15.0, -5.0], azimuth_deg=90.0, \
             leg_length_m=20.615528, angle_deg=14.036243}",
        ],
    );
    let m = |r: &RunResult| r.summary.metrics.clone();
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    for (name, other, tol) in [("nodding boom", &boom, 1e-9), ("a-frame", &frame, 1e-5)] {
        check!(
            id: "sim-runner.engine.jointed_crane_tip",
            what: "tip heave rms of a nodding boom (limit 1e-9) and an A-frame (limit 1e-5) set to reach the thesis tip",
            reference: "independent: the same run with a fixed tip at that point",
            unit: "relative",
            measured: rel(m(other).tip_heave_rms_m, m(&fixed).tip_heave_rms_m),
            at_most: tol,
            "{name}: tip heave {} vs {}",
            m(other).tip_heave_rms_m,
            m(&fixed).tip_heave_rms_m
        );

        assert!(
            rel(m(other).max_wire_tension_n, m(&fixed).max_wire_tension_n) < tol,
            "{name}: max tension"
        );
    }
}
