//! Criterion benchmarks of crane-tip kinematics composed with the lift
//! (crates `crane-kinematics` and `wire-winch`): one evaluation of tip
//! kinematics + wire tension + payload/winch derivative, and one full RK4
//! step. Here because the two physics crates do not depend on each other.

use std::hint::black_box;

use crane_kinematics::{TipBodyMotion, tip_motion_ned};
use criterion::{Criterion, criterion_group, criterion_main};
use liftsim_core::Vec3;
use liftsim_core::ode::rk4_step;
use liftsim_core::vessel::VesselState;
use wire_winch::{
    LiftDynamics, LiftInput, LiftState, LiftSystem, PayloadSpec, WinchCommand, WinchSpec,
    WireDamping, WireSpec,
};

fn vessel() -> VesselState {
    VesselState {
        position_m: Vec3::new(0.1, -0.2, 0.8),
        euler_rad: [0.03, -0.02, 0.1],
        linear_velocity_m_s: Vec3::new(0.1, 0.2, -0.5),
        angular_velocity_rad_s: Vec3::new(0.02, 0.01, 0.003),
        linear_accel_m_s2: Vec3::new(0.1, -0.3, 0.6),
        angular_accel_rad_s2: Vec3::new(-0.01, 0.02, 0.001),
        ..VesselState::default()
    }
}

fn bench(c: &mut Criterion) {
    let mut wire = WireSpec::thesis();
    wire.damping = WireDamping::Ratio(0.02);
    let sys = LiftSystem::new(wire, WinchSpec::high_bandwidth(10.0), PayloadSpec::thesis())
        .expect("valid system");
    let tip_body = TipBodyMotion::fixed(Vec3::new(-5.0, 20.0, -25.0));
    let v = vessel();
    let tip = tip_motion_ned(&v, &tip_body);
    let mut x: LiftState = sys
        .equilibrium_state(tip.position_m, 75.0, Vec3::zeros())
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

    c.bench_function("tip kinematics + wire + payload derivative", |b| {
        b.iter(|| {
            let t = tip_motion_ned(black_box(&v), black_box(&tip_body));
            sys.derivative(black_box(&x), &input_for(t.position_m, t.velocity_m_s))
        })
    });
    c.bench_function("rk4 step: 4 x (tip kinematics + wire + payload)", |b| {
        let dynamics = LiftDynamics {
            system: &sys,
            inputs: |_t: f64, _x: &LiftState| {
                let t = tip_motion_ned(black_box(&v), &tip_body);
                input_for(t.position_m, t.velocity_m_s)
            },
        };
        b.iter(|| rk4_step(&dynamics, 0.0, 0.01, black_box(&x)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
