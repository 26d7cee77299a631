//! Criterion benchmarks: one evaluation of wire tension + payload/winch
//! derivative, the outputs, and one full RK4 step below a moving tip
//! (the tip composed with crane kinematics: crates/testkit's
//! `tip_wire_step` bench).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftsim_core::Vec3;
use liftsim_core::ode::rk4_step;
use wire_winch::{
    LiftDynamics, LiftInput, LiftState, LiftSystem, PayloadSpec, WinchCommand, WinchSpec,
    WireDamping, WireSpec,
};

fn bench(c: &mut Criterion) {
    let mut wire = WireSpec::thesis();
    wire.damping = WireDamping::Ratio(0.02);
    let sys = LiftSystem::new(wire, WinchSpec::high_bandwidth(10.0), PayloadSpec::thesis())
        .expect("valid system");
    // The thesis's tip on a heaving, rolling vessel (NED, m and m/s).
    let tip_position_m = Vec3::new(-4.9, 19.2, -23.7);
    let tip_velocity_m_s = Vec3::new(0.1, 0.7, -0.9);
    let mut x: LiftState = sys
        .equilibrium_state(tip_position_m, 75.0, Vec3::zeros())
        .expect("valid state");
    x[3] = 0.2;
    let input_for = |tip_pos, tip_vel| LiftInput {
        tip_position_m: tip_pos,
        tip_velocity_m_s: tip_vel,
        external_force_n: Vec3::new(100.0, -50.0, -2.0e4),
        added_mass_vertical_kg: 4000.0,
        added_mass_horizontal_kg: 4000.0,
        winch: WinchCommand {
            payout_ref_m: 75.2,
            payout_rate_ff_m_s: 0.3,
            ..WinchCommand::default()
        },
        ..LiftInput::default()
    };

    c.bench_function("wire tension + payload derivative", |b| {
        let input = input_for(tip_position_m, tip_velocity_m_s);
        b.iter(|| sys.derivative(black_box(&x), black_box(&input)))
    });
    c.bench_function("outputs (tension, drive flags, swing)", |b| {
        let input = input_for(tip_position_m, tip_velocity_m_s);
        b.iter(|| sys.outputs(black_box(&x), black_box(&input)))
    });
    c.bench_function("rk4 step: 4 x (wire + payload)", |b| {
        let dynamics = LiftDynamics {
            system: &sys,
            inputs: |_t: f64, _x: &LiftState| {
                input_for(black_box(tip_position_m), tip_velocity_m_s)
            },
        };
        b.iter(|| rk4_step(&dynamics, 0.0, 0.01, black_box(&x)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
