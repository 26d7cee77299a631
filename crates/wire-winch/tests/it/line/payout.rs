//! Paying out and hauling in at constant speed through node changes: the
//! tension at the top and at the payload before and after each node is
//! added or removed, against the static tension.

use liftsim_core::lift::{LiftInput, LiftModel, WinchCommand};
use liftsim_core::ode::Rk4;
use liftsim_core::{Ned, Vec3};
use liftsim_validation::check;

use super::*;

/// The payout reference of a winch that accelerates to `speed` over
/// `ramp_s` (raised cosine), keeps it to `t_turn`, then reverses to
/// `-speed` over the same ramp; its payout and rate at `t`.
fn plan(t: f64, l0: f64, speed: f64, ramp_s: f64, t_turn: f64) -> (f64, f64) {
    // Rate profile v(t); payout by integrating it in closed form.
    let pi = std::f64::consts::PI;
    let up = |t: f64| -> (f64, f64) {
        // v = speed (1 - cos(pi t / ramp)) / 2 for t < ramp, then speed.
        if t < ramp_s {
            let v = 0.5 * speed * (1.0 - (pi * t / ramp_s).cos());
            let l = 0.5 * speed * (t - ramp_s / pi * (pi * t / ramp_s).sin());
            (l, v)
        } else {
            (0.5 * speed * ramp_s + speed * (t - ramp_s), speed)
        }
    };
    if t < t_turn {
        let (l, v) = up(t);
        (l0 + l, v)
    } else {
        let (l_turn, _) = up(t_turn);
        let tau = t - t_turn;
        // v = speed cos(pi tau / (2 ramp)) over 2 ramps, then -speed.
        let w = 2.0 * ramp_s;
        if tau < w {
            let v = speed * (pi * tau / w).cos();
            let l = speed * w / pi * (pi * tau / w).sin();
            (l0 + l_turn + l, v)
        } else {
            let l_w = 0.0;
            (l0 + l_turn + l_w - speed * (tau - w), -speed)
        }
    }
}

#[test]
fn paying_out_and_hauling_in_through_node_changes_steps_no_tension() {
    let line = rod(50.0, 200);
    let spec = *line.spec();
    let w_sub = spec.submerged_weight_n_m(G);
    let tip = Vec3::<Ned>::new(0.0, 0.0, -20.0);
    let (l0, speed, ramp, t_turn) = (100.0, 1.0, 20.0, 520.0);
    let t_end: f64 = 1100.0;
    let dt = 0.005;
    let input = |t: f64| {
        let (l, v) = plan(t, l0, speed, ramp, t_turn);
        LiftInput {
            tip_position_m: tip,
            winch: WinchCommand {
                payout_ref_m: l,
                payout_rate_ff_m_s: v,
                ..WinchCommand::default()
            },
            ..LiftInput::default()
        }
    };
    let mut x = line.equilibrium_state(tip, l0, Vec3::zeros()).unwrap();
    let mut rk = Rk4::new(&x);
    let (mut splits, mut merges) = (0, 0);
    let (mut split_jump, mut merge_jump, mut step_change): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut prev_top: Option<f64> = None;
    let steps = (t_end / dt).round() as usize;
    for i in 0..steps {
        let t0 = i as f64 * dt;
        rk.step(&mut x, dt, |st, xs, dx| {
            line.derivative(xs, &input(t0 + st.fraction() * dt), dx)
        });
        let u = input(t0 + dt);
        let before = line.outputs(&x, &u);
        let n = x.nodes;
        line.between_steps(&mut x, u.tip_position_m, u.tip_velocity_m_s);
        let after = line.outputs(&x, &u);
        let hang = x.values[6];
        let static_top = M_KG * G + w_sub * hang;
        let top_b = before.top_tension_n.unwrap();
        let top_a = after.top_tension_n.unwrap();
        let jump = (top_a - top_b)
            .abs()
            .max((after.tension_n - before.tension_n).abs())
            / static_top;
        if x.nodes > n {
            splits += 1;
            split_jump = split_jump.max(jump);
        } else if x.nodes < n {
            merges += 1;
            merge_jump = merge_jump.max(jump);
        }
        if x.nodes != n
            && let Some(p) = prev_top
        {
            step_change = step_change.max((top_a - p).abs() / static_top);
        }
        prev_top = Some(top_a);
    }
    assert!(
        splits >= 9 && merges >= 9,
        "{splits} splits, {merges} merges"
    );
    check!(
        id: "wire_winch.line.payout_split_jump",
        what: "tension step at the top and at the payload when a node is added, paying out at 1 m/s from 100 to 600 m",
        reference: "requirement: no tension step when a segment is added (exact by construction: equal strain and strain rate)",
        unit: "relative to the static top tension",
        measured: split_jump,
        at_most: 1e-9,
    );
    check!(
        id: "wire_winch.line.haul_in_merge_jump",
        what: "tension step at the top and at the payload when a node is removed, hauling in at 1 m/s",
        reference: "requirement: no tension step above 1 % of the static tension",
        unit: "relative to the static top tension",
        measured: merge_jump,
        at_most: 0.01,
    );
    check!(
        id: "wire_winch.line.payout_step_change",
        what: "change of the top tension over a step with a node change, paying out and hauling in at 1 m/s",
        reference: "requirement: no tension step above 1 % of the static tension",
        unit: "relative to the static top tension",
        measured: step_change,
        at_most: 0.01,
    );
}
