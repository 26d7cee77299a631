//! The line in the time domain: the one-segment wire as its N = 1 case,
//! the forced response of the rod with an end mass under a heaving tip,
//! the energy balance with damping and drag off, and the terminal speed
//! of a slack payload.

use liftsim_core::lift::{LiftInput, LiftModel, WinchCommand};
use liftsim_core::{Ned, Vec3};
use liftsim_validation::check;
use wire_winch::{LiftState, LiftSystem, LineLift, LineSpec, PayloadSpec, WireDamping};

use super::*;

#[test]
fn one_segment_is_the_one_segment_wire() {
    // The thesis lift with 2 % damping, the tip heaving and swaying, the
    // winch following a moving reference.
    let mut w = wire_winch::WireSpec::thesis();
    w.damping = WireDamping::Ratio(0.02);
    let sys = LiftSystem::new(w, WinchSpec::thesis(), PayloadSpec::thesis()).unwrap();
    let line = LineLift::new(sys, LineSpec::one_segment(RHO)).unwrap();
    let input = |t: f64| LiftInput {
        tip_position_m: Vec3::new(0.3 * (0.5 * t).sin(), 0.0, -25.0 + 1.2 * (0.9 * t).sin()),
        tip_velocity_m_s: Vec3::new(0.15 * (0.5 * t).cos(), 0.0, 1.08 * (0.9 * t).cos()),
        external_force_n: Vec3::new(0.0, 0.0, -3.0e4),
        added_mass_vertical_kg: 5000.0,
        added_mass_horizontal_kg: 4000.0,
        winch: WinchCommand {
            payout_ref_m: 75.0 + 0.5 * t,
            payout_rate_ff_m_s: 0.5,
            ..WinchCommand::default()
        },
        ..LiftInput::default()
    };
    let tip0 = input(0.0).tip_position_m;
    let mut a: LiftState = sys.equilibrium_state(tip0, 75.0, Vec3::zeros()).unwrap();
    let mut b = line.equilibrium_state(tip0, 75.0, Vec3::zeros()).unwrap();
    assert_eq!(b.nodes, 0);
    let dt = 0.005;
    let mut rk_a = liftsim_core::ode::Rk4::new(&a);
    let mut worst: f64 = 0.0;
    let mut worst_t: f64 = 0.0;
    integrate(
        &line,
        &mut b,
        dt,
        4000,
        |t, _| input(t),
        |t, xb| {
            let t0 = t - dt;
            rk_a.step(&mut a, dt, |st, xs, dx| {
                LiftModel::derivative(&sys, xs, &input(t0 + st.fraction() * dt), dx)
            });
            for i in 0..8 {
                worst = worst.max((a[i] - xb.values[i]).abs());
            }

            let ta = sys.outputs(&a, &input(t)).tension_n;
            let tb = line.outputs(xb, &input(t)).tension_n;
            worst_t = worst_t.max((ta - tb).abs() / ta.abs().max(1.0));
        },
    );
    check!(
        id: "wire_winch.line.one_segment_state",
        what: "state of the line with one segment against the one-segment lift over 20 s (moving tip, payout)",
        reference: "independent: wire_winch::LiftSystem, the same equations written for one segment",
        unit: "m or m/s",
        measured: worst,
        at_most: 1e-9,
    );
    assert!(worst_t < 1e-9, "tension {worst_t}");
}

/// `|u(L)/u0|` of the exact rod with an end mass at `omega`.
fn rod_transfer(l_m: f64, omega: f64) -> f64 {
    let k = omega / (EA_N / MU_KG_M).sqrt();
    1.0 / ((k * l_m).cos() - M_KG * k / MU_KG_M * (k * l_m).sin()).abs()
}

/// Amplitude at `omega` of `z(t)` over the samples, by projection.
fn amplitude(samples: &[(f64, f64)], omega: f64) -> f64 {
    let mean = samples.iter().map(|s| s.1).sum::<f64>() / samples.len() as f64;
    let (mut a, mut b) = (0.0, 0.0);
    for &(t, z) in samples {
        a += (z - mean) * (omega * t).sin();
        b += (z - mean) * (omega * t).cos();
    }
    2.0 * (a * a + b * b).sqrt() / samples.len() as f64
}

#[test]
fn forced_response_matches_the_rod_below_resonance() {
    let dt = 0.005;
    let u0 = 0.1;
    let mut worst: f64 = 0.0;
    let mut table = Vec::new();
    for l in [1000.0, 2000.0] {
        let line = rod(50.0, 200);
        let omega1 = 2.0 * std::f64::consts::PI / rod_periods_s(l, 1)[0];
        for r in [0.3, 0.5, 0.7, 0.8] {
            let omega = r * omega1;
            let period = 2.0 * std::f64::consts::PI / omega;
            let ramp = 20.0 * period;
            let measure = 10.0 * period;
            let tip_at = |t: f64| {
                // Raised-cosine ramp of the amplitude over `ramp`.
                let (e, de) = if t < ramp {
                    let p = std::f64::consts::PI * t / ramp;
                    (
                        0.5 * (1.0 - p.cos()),
                        0.5 * p.sin() * std::f64::consts::PI / ramp,
                    )
                } else {
                    (1.0, 0.0)
                };
                let z = u0 * e * (omega * t).sin();
                let v = u0 * (e * omega * (omega * t).cos() + de * (omega * t).sin());
                (Vec3::<Ned>::new(0.0, 0.0, z), Vec3::<Ned>::new(0.0, 0.0, v))
            };
            let mut x = line
                .equilibrium_state(Vec3::zeros(), l, Vec3::zeros())
                .unwrap();
            let steps = ((ramp + measure) / dt).round() as usize;
            let mut samples = Vec::new();
            integrate(
                &line,
                &mut x,
                dt,
                steps,
                |t, _| {
                    let (p, v) = tip_at(t);
                    braked(p, v, l)
                },
                |t, x| {
                    if t > ramp {
                        samples.push((t, x.values[2]));
                    }
                },
            );
            let measured = amplitude(&samples, omega) / u0;
            let exact = rod_transfer(l, omega);
            let err = (measured - exact).abs() / exact;
            table.push((l, r, measured, exact));
            worst = worst.max(err);
        }
    }
    check!(
        id: "wire_winch.line.forced_response",
        what: "|u(L)/u0| of the line held at 1000 and 2000 m under a heaving tip at 0.3-0.8 omega1, drag off",
        reference: "analytic: elastic rod with an end mass, u(L)/u0 = 1 / (cos kL - (M k / m) sin kL)",
        unit: "relative",
        measured: worst,
        at_most: 0.03,
        "{table:?}"
    );
}

#[test]
fn energy_is_conserved_with_damping_and_drag_off() {
    let spec = LineSpec {
        highest_mode_damping_ratio: 0.0,
        ..rod_spec(50.0, 200)
    };
    let sys = LiftSystem::new(wire(EA_N), winch(), PayloadSpec { mass_kg: M_KG })
        .unwrap()
        .with_gravity(G)
        .unwrap();
    let line = LineLift::new(sys, spec).unwrap();
    // Hanging 500 m below a tip 20 m above the water (the top node crosses
    // the surface), pulled aside and down: it swings and rings.
    let tip = Vec3::<Ned>::new(0.0, 0.0, -20.0);
    let l = 520.0;
    let mut x = line.equilibrium_state(tip, l, Vec3::zeros()).unwrap();
    // Displaced in proportion to the distance below the tip (mostly the
    // first pendulum and axial modes): 15 m aside, 0.8 m down at the
    // payload.
    let depth = x.values[2] - tip.z();
    let shift = |x: &mut LineState, i: usize| {
        let f = (x.values[i + 2] - tip.z()) / depth;
        x.values[i] += 15.0 * f;
        x.values[i + 2] += 0.8 * f;
    };
    shift(&mut x, 0);
    for j in 0..x.nodes {
        shift(&mut x, LineState::node_position_at(j));
    }
    let input = braked(tip, Vec3::zeros(), l);
    let e0 = line.energy_j(&x, tip);
    let mut worst: f64 = 0.0;
    let scale = M_KG * G * 1.0; // a metre of the payload's weight
    integrate(
        &line,
        &mut x,
        0.001,
        100_000,
        |_, _| input,
        |_, x| {
            worst = worst.max((line.energy_j(x, tip) - e0).abs());
        },
    );
    check!(
        id: "wire_winch.line.energy_drift",
        what: "mechanical energy of the swinging, ringing line over 100 s, damping and drag off",
        reference: "analytic: conservative system (gravity, buoyancy, elastic segments)",
        unit: "J per (payload weight x 1 m)",
        measured: worst / scale,
        at_most: 1e-6,
    );
}

#[test]
fn a_slack_payload_sinks_at_its_terminal_speed() {
    // A 2.5 m sphere of 100 t, fully submerged: buoyancy, quadratic drag
    // with Cd 1 on its disc and added mass 1/2 rho V, on the massless
    // wire paid out at twice its terminal speed: the wire stays slack. (A
    // wire with mass trails behind a payload that sinks faster than it,
    // and the payload drags the wire below its slack part.)
    let mass = 1.0e5;
    let (radius, cd, ca) = (1.25, 1.0, 0.5);
    let volume = 4.0 / 3.0 * std::f64::consts::PI * radius * radius * radius;
    let area = std::f64::consts::PI * radius * radius;
    let sys = LiftSystem::new(wire(EA_N), winch(), PayloadSpec { mass_kg: mass })
        .unwrap()
        .with_gravity(G)
        .unwrap();
    let line = LineLift::new(sys, LineSpec::one_segment(RHO)).unwrap();
    let v_ref = {
        let w = (mass - RHO * volume) * G;
        (2.0 * w / (RHO * cd * area)).sqrt()
    };
    let speed = 2.0 * v_ref;
    let tip = Vec3::<Ned>::new(0.0, 0.0, -20.0);
    let l0 = 120.0;
    let mut x = line.equilibrium_state(tip, l0, Vec3::zeros()).unwrap();
    let input = |t: f64, x: &LineState| {
        let v = line.payload_velocity_m_s(x);
        let drag = v * (-0.5 * RHO * cd * area * v.norm());
        let buoyancy = Vec3::<Ned>::new(0.0, 0.0, -RHO * volume * G);
        LiftInput {
            tip_position_m: tip,
            external_force_n: drag + buoyancy,
            added_mass_vertical_kg: ca * RHO * volume,
            added_mass_horizontal_kg: ca * RHO * volume,
            winch: WinchCommand {
                payout_ref_m: l0 + speed * t,
                payout_rate_ff_m_s: speed,
                ..WinchCommand::default()
            },
            ..LiftInput::default()
        }
    };
    let mut last = 0.0;
    let mut max_tension: f64 = 0.0;
    integrate(&line, &mut x, 0.002, 30_000, input, |t, x| {
        if t > 40.0 {
            last = x.values[5];
            max_tension = max_tension.max(line.outputs(x, &input(t, x)).tension_n);
        }
    });
    assert_eq!(max_tension, 0.0, "the wire stays slack");
    check!(
        id: "wire_winch.line.terminal_speed",
        what: "sinking speed of a slack 100 t sphere after 60 s (wire paid out at twice the terminal speed)",
        reference: "analytic: drag equilibrium, W_sub = 1/2 rho Cd A v^2",
        unit: "relative",
        measured: (last - v_ref).abs() / v_ref,
        at_most: 2e-3,
        "v {last} vs {v_ref}"
    );
}
