//! Crates `crane-kinematics` and `wire-winch` composed (neither depends on
//! the other): vessel roll moves the thesis's starboard tip sideways and
//! the payload swings; compared with the linear forced pendulum.

use crane_kinematics::{TipBodyMotion, tip_motion_ned};
use liftsim_core::Vec3;
use liftsim_core::consts::STANDARD_GRAVITY_M_S2 as G;
use liftsim_core::ode::rk4_step;
use liftsim_core::vessel::VesselState;
use liftsim_testkit::models::ThesisLift;
use liftsim_validation::check;
use wire_winch::{LiftDynamics, LiftInput, LiftState};

#[test]
fn roll_drives_cross_swing_as_linear_forced_pendulum() {
    let lift = ThesisLift::default();
    let sys = &lift.system;
    let tip_body = TipBodyMotion::fixed(ThesisLift::tip_body_m());
    let (phi_a, w) = (0.01, 0.6); // roll amplitude rad, frequency rad/s
    let vessel = move |t: f64| VesselState {
        euler_rad: [phi_a * (w * t).sin(), 0.0, 0.0],
        angular_velocity_rad_s: Vec3::new(phi_a * w * (w * t).cos(), 0.0, 0.0),
        angular_accel_rad_s2: Vec3::new(-phi_a * w * w * (w * t).sin(), 0.0, 0.0),
        ..VesselState::default()
    };
    let input = move |t: f64, _x: &LiftState| {
        let tip = tip_motion_ned(&vessel(t), &tip_body);
        LiftInput {
            tip_position_m: tip.position_m,
            tip_velocity_m_s: tip.velocity_m_s,
            ..ThesisLift::braked_input()
        }
    };
    // Linear theory: tip sideways motion X sin(wt) with X = 25 phi_a (the
    // tip is 25 m above the roll axis); payload Y = X w0^2 / (w0^2 - w^2).
    let xe = lift.hanging_state();
    let hang = xe[2] + 25.0;
    let w0_sq = G / hang;
    let x_amp = 25.0 * phi_a;
    let y_amp = x_amp * w0_sq / (w0_sq - w * w);
    // Start on the steady-state solution.
    let mut x = xe;
    x[4] = y_amp * w;
    x[5] = 20.0 * phi_a * w; // tip vertical velocity at t = 0
    let dynamics = LiftDynamics {
        system: sys,
        inputs: input,
    };
    let dt = 0.01;
    let mut worst: f64 = 0.0;
    let mut worst_swing: f64 = 0.0;
    for n in 0..(10.0 * 2.0 * std::f64::consts::PI / w / dt) as usize {
        let t = n as f64 * dt;
        x = rk4_step(&dynamics, t, dt, &x);
        let t1 = t + dt;
        worst = worst.max((x[1] - 20.0 - y_amp * (w * t1).sin()).abs());
        let out = sys.outputs(&x, &input(t1, &x));
        worst_swing = worst_swing.max(out.swing.cross_rad().abs());
    }
    println!(
        "roll-forced swing: payload amplitude {y_amp:.4} m (tip {x_amp:.3} m), max deviation {worst:.2e} m, max cross swing {worst_swing:.4} rad"
    );
    check!(
        id: "wire-winch.composition.roll_forced_swing",
        what: "cross-swing payload motion driven by vessel roll through the crane tip",
        reference: "analytic: linear forced pendulum, steady amplitude Y = X w_n^2 / (w_n^2 - w^2)",
        unit: "of the amplitude",
        measured: worst / y_amp.abs(),
        at_most: 0.02,
    );
    // swing angle: (Y - X) / L at most
    let swing_hand = (y_amp - x_amp).abs() / hang;
    check!(
        id: "wire-winch.composition.swing_angle",
        what: "largest cross-swing angle of the roll-forced pendulum",
        reference: "analytic: (Y - X) / L",
        unit: "relative",
        measured: (worst_swing - swing_hand).abs() / swing_hand,
        at_most: 0.03,
    );
}
