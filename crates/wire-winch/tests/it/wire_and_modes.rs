//! Wire statics, free vertical oscillation, pendulum, linearised modes,
//! and the no-compression rule.

use crate::common;

use common::*;
use liftsim_core::Vec3;
use liftsim_validation::check;
use std::f64::consts::PI;
use wire_winch::{LiftStateParts, LiftSystem, PayloadSpec, WinchSpec, Wire, WireDamping, WireSpec};

#[test]
fn stiffness_and_static_elongation_against_hand_formula() {
    let wire = Wire::new(WireSpec::thesis()).unwrap();
    let k = wire.stiffness_n_m(L_M);
    check!(
        id: "wire-winch.wire.stiffness",
        what: "wire stiffness of the thesis wire at 75 m",
        reference: "analytic: k = EA / l",
        unit: "relative",
        measured: (k - k_hand()).abs() / k_hand(),
        at_most: 1e-12,
    );
    assert!((k - 8.25e6).abs() / 8.25e6 < 1e-3); // E A / l, thesis eq. 5.13: 8.25e6 N/m
    let f = M_KG * G;
    assert!((wire.static_elongation_m(f, L_M) - f / k_hand()).abs() < 1e-15);

    // A damped payload released with an unstretched wire settles at F/k.
    let mut spec = WireSpec::thesis();
    spec.damping = WireDamping::Ratio(0.2);
    let sys = locked_system(spec);
    let x0 = LiftStateParts {
        payload_position_m: Vec3::new(tip().x(), tip().y(), tip().z() + L_M),
        payout_m: L_M,
        ..LiftStateParts::default()
    }
    .to_state();
    let x = run(&sys, braked_input(), x0, 0.005, 4000, |_, _| {});
    let stretch = x[2] - tip().z() - L_M;
    let expected = M_KG * G / k_hand();
    println!("settled stretch {stretch:.9} m, F/k {expected:.9} m");
    check!(
        id: "wire-winch.wire.static_elongation",
        what: "settled stretch of a damped payload released on an unstretched wire (RK4, dt 0.005 s)",
        reference: "analytic: static elongation F/k = m g l / EA",
        unit: "relative",
        measured: (stretch - expected).abs() / expected,
        at_most: 1e-6,
    );
    // and the equilibrium state helper agrees
    let xe = sys.equilibrium_state(tip(), L_M, Vec3::zeros()).unwrap();
    assert!((xe[2] - tip().z() - L_M - expected).abs() < 1e-12);
}

#[test]
fn free_vertical_oscillation_at_sqrt_k_over_m() {
    let sys = locked_system(WireSpec::thesis());
    let xe = sys.equilibrium_state(tip(), L_M, Vec3::zeros()).unwrap();
    let mut x0 = xe;
    x0[2] += 0.01;
    let mut c = Crossings::new();
    let dt = 0.01; // the runner's step
    run(&sys, braked_input(), x0, dt, 2000, |t, x| {
        c.push(t, x[2] - xe[2])
    });
    let omega = 2.0 * PI / c.mean_period();
    let expected = (k_hand() / M_KG).sqrt();
    let err = (omega - expected).abs() / expected;
    println!("vertical: {omega:.5} rad/s vs sqrt(k/m) = {expected:.5} rad/s, rel err {err:e}");
    assert!((expected - 19.82).abs() < 0.01);
    check!(
        id: "wire-winch.modes.vertical_sqrt_k_over_m",
        what: "free vertical oscillation frequency of the payload on the thesis wire, drum locked (dt 0.01 s)",
        reference: "analytic: w = sqrt(k/m) = 19.82 rad/s",
        unit: "relative",
        measured: err,
        at_most: 0.005,
    );
}

#[test]
fn small_angle_pendulum_period() {
    let sys = locked_system(WireSpec::thesis());
    let xe = sys.equilibrium_state(tip(), L_M, Vec3::zeros()).unwrap();
    let hang = xe[2] - tip().z();
    let theta0: f64 = 0.02;
    let mut x0 = xe;
    // start at rest at theta0 in the north-down plane, on the same radius
    x0[0] = tip().x() + hang * theta0.sin();
    x0[2] = tip().z() + hang * theta0.cos();
    let mut c = Crossings::new();
    run(&sys, braked_input(), x0, 0.01, 20_000, |t, x| {
        c.push(t, x[0] - tip().x())
    });
    let period = c.mean_period();
    let expected = 2.0 * PI * (hang / G).sqrt();
    let err = (period - expected).abs() / expected;
    println!("pendulum: {period:.5} s vs 2 pi sqrt(l/g) = {expected:.5} s, rel err {err:e}");
    check!(
        id: "wire-winch.modes.pendulum_period",
        what: "small-angle (0.02 rad) pendulum period of the payload, drum locked (dt 0.01 s)",
        reference: "analytic: T = 2 pi sqrt(l/g)",
        unit: "relative",
        measured: err,
        at_most: 0.005,
    );
}

#[test]
fn modes_agree_with_linearisation() {
    // Drum locked, added mass vertical 10 t and horizontal 4 t:
    // omega_v = sqrt(k / (m + A_v)), omega_p = sqrt(m g / ((m + A_h) L)).
    let sys = locked_system(WireSpec::thesis());
    let (av, ah) = (10_000.0, 4_000.0);
    let mut input = braked_input();
    input.added_mass_vertical_kg = av;
    input.added_mass_horizontal_kg = ah;
    let xe = sys.equilibrium_state(tip(), L_M, Vec3::zeros()).unwrap();
    let hang = xe[2] - tip().z();
    let modes = sys.linear_modes(L_M, av, ah);
    let wv_hand = (k_hand() / (M_KG + av)).sqrt();
    let wp_hand = (M_KG * G / ((M_KG + ah) * hang)).sqrt();
    assert!((modes.vertical_drum_locked_rad_s - wv_hand).abs() / wv_hand < 1e-12);
    assert!((modes.pendulum_rad_s - wp_hand).abs() / wp_hand < 1e-12);

    let mut x0 = xe;
    x0[2] += 0.01;
    let mut c = Crossings::new();
    run(&sys, input, x0, 0.005, 2000, |t, x| c.push(t, x[2] - xe[2]));
    let wv = 2.0 * PI / c.mean_period();
    let mut x0 = xe;
    x0[4] = 0.05; // small east-west swing
    let mut c = Crossings::new();
    run(&sys, input, x0, 0.01, 20_000, |t, x| {
        c.push(t, x[1] - tip().y())
    });
    let wp = 2.0 * PI / c.mean_period();
    println!(
        "added mass: vertical {wv:.5} vs {wv_hand:.5}, pendulum {wp:.6} vs {wp_hand:.6} rad/s"
    );
    check!(
        id: "wire-winch.modes.added_mass_vertical",
        what: "simulated vertical frequency with 10 t vertical added mass",
        reference: "analytic: w = sqrt(k / (m + A_v))",
        unit: "relative",
        measured: (wv - wv_hand).abs() / wv_hand,
        at_most: 0.005,
    );
    check!(
        id: "wire-winch.modes.added_mass_pendulum",
        what: "simulated pendulum frequency with 4 t horizontal added mass",
        reference: "analytic: w = sqrt(m g / ((m + A_h) L))",
        unit: "relative",
        measured: (wp - wp_hand).abs() / wp_hand,
        at_most: 0.005,
    );

    // Free drum in torque mode (kv = kp = 0) with a constant motor force
    // holding the static load: two-mass mode sqrt(k (1/m + r^2/J)).
    let mut winch = WinchSpec::thesis();
    winch.speed_loop.kv_n_s_m = 0.0;
    winch.speed_loop.kp_1_s = 0.0;
    let sys = LiftSystem::new(WireSpec::thesis(), winch, PayloadSpec::thesis()).unwrap();
    let xe = sys.equilibrium_state(tip(), L_M, Vec3::zeros()).unwrap();
    let f_w0 = sys.outputs(&xe, &braked_input()).wire_force_on_drum_n;
    let mut input = braked_input();
    input.winch.brake = false;
    input.winch.motor_force_ff_n = -f_w0;
    let mut x0 = xe;
    x0[2] += 0.01;
    let e0 = xe[2] - tip().z() - L_M;
    let mut c = Crossings::new();
    let mut max_drift: f64 = 0.0;
    run(&sys, input, x0, 0.002, 2000, |t, x| {
        c.push(t, x[2] - tip().z() - x[6] - e0);
        max_drift = max_drift.max((x[6] - L_M).abs());
    });
    let wf = 2.0 * PI / c.mean_period();
    let wf_hand = (k_hand() * (1.0 / M_KG + 1.0 / 15_700.0)).sqrt();
    let wf_model = sys.linear_modes(L_M, 0.0, 0.0).vertical_drum_free_rad_s;
    println!(
        "free drum: {wf:.4} vs {wf_hand:.4} rad/s (model {wf_model:.4}), payout excursion {max_drift:.4} m"
    );
    assert!((wf_model - wf_hand).abs() / wf_hand < 1e-12);
    check!(
        id: "wire-winch.modes.free_drum",
        what: "simulated two-mass frequency, free drum in torque mode holding the static load",
        reference: "analytic: w = sqrt(k (1/m + r^2/J))",
        unit: "relative",
        measured: (wf - wf_hand).abs() / wf_hand,
        at_most: 0.005,
    );

    // The drum oscillates (momentum sharing: ~m/(m+M_d) of 2 x 0.01 m) but does not run away.
    assert!(max_drift < 0.02);
}

#[test]
fn tension_is_never_negative_and_damping_never_compresses() {
    // Direct rule checks.
    assert_eq!(Wire::tension_n(1e6, 1e5, -0.01, 0.0), 0.0);
    assert_eq!(Wire::tension_n(1e6, 1e5, -0.01, 5.0), 0.0);
    assert_eq!(Wire::tension_n(1e6, 1e5, 0.01, -1.0), 0.0); // damping cannot pull below 0
    assert!((Wire::tension_n(1e6, 1e5, 0.01, -0.05) - 5e3).abs() < 1e-9);
}

#[test]
fn infallible_presets_equal_validated_ones() {
    assert_eq!(Wire::thesis(), Wire::new(WireSpec::thesis()).unwrap());
    assert_eq!(
        wire_winch::Winch::thesis(),
        wire_winch::Winch::new(WinchSpec::thesis()).unwrap()
    );
    assert_eq!(
        LiftSystem::thesis(),
        LiftSystem::new(
            WireSpec::thesis(),
            WinchSpec::thesis(),
            PayloadSpec::thesis()
        )
        .unwrap()
    );
}
