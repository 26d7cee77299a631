//! The hanging equilibrium of the distributed wire: the payload and every
//! node at rest under gravity, buoyancy, the current's drag and a static
//! force on the payload, on the mesh a lowering to that payout makes
//! ([`super::nodes_for`]).
//!
//! From the payload up, each segment carries the force that holds
//! everything below it, `T_{i+1} = T_i - F_i` (`F_i` the node's weight in
//! water and its drag at rest in the current); each segment lies along its
//! tension with the stretched length `l_i (1 + |T_i| / E A)`; the nodes
//! are placed from the tip down. Submergence and drag depend on where the
//! nodes are, so the two passes repeat to a fixed point.

use liftsim_core::{InvalidParameter, Ned, Vec3};
use nalgebra::Vector3;

use super::LineLift;
use super::dynamics::static_wire_load;
use super::spec::nodes_for;
use super::state::LineState;
use crate::error::Error;

/// Passes of the fixed point (setup only; the change after the last is
/// far below a millimetre for any lift liftsim bundles).
const PASSES: usize = 12;

/// The equilibrium state (module documentation) below the tip at
/// `tip_position_m` with payout `payout_m` and static force
/// `static_force_n` (NED, N) on the payload.
pub fn equilibrium_state(
    lift: &LineLift,
    tip_position_m: Vec3<Ned>,
    payout_m: f64,
    static_force_n: Vec3<Ned>,
) -> Result<LineState, Error> {
    let sys = lift.lift();
    sys.winch().check_payout(payout_m)?;
    let spec = lift.spec();
    let g = sys.gravity_m_s2();
    let ea = sys.wire().ea_n();
    let deck = lift.deck_m();
    let s = spec.segment_length_m;
    let tip = tip_position_m.v;
    let mut x = lift.empty_state();
    let n = if spec.is_distributed() {
        nodes_for(payout_m - deck, s, spec.max_nodes.min(x.capacity()))
    } else {
        0
    };
    x.nodes = n;
    x.values[6] = payout_m;
    let l_top = lift.top_length_m(payout_m, n);
    let top_hang = (l_top - deck).max(0.0);
    let seg_len = |i: usize| if i == n { top_hang } else { s };
    // First guess: hanging straight down from the tip, unstretched.
    let mut z = tip.z;
    for i in (0..=n).rev() {
        z += if i == n { top_hang } else { s };
        let p = Vector3::new(tip.x, tip.y, z);
        if i == 0 {
            x.set_vec3(0, p);
        } else {
            x.set_vec3(LineState::node_position_at(i - 1), p);
        }
    }
    let position = |x: &LineState, i: usize| {
        if i == 0 {
            x.vec3(0)
        } else {
            x.node_position(i - 1)
        }
    };
    let up = |x: &LineState, i: usize| -> Vector3<f64> {
        let a = position(x, i);
        let b = if i == n { tip } else { position(x, i + 1) };
        let r = b - a;
        let d = r.norm();
        if d > 1e-9 {
            r / d
        } else {
            Vector3::new(0.0, 0.0, -1.0)
        }
    };
    let passes = if spec.is_distributed() { PASSES } else { 1 };
    for _ in 0..passes {
        // Tensions from the payload up (force on each segment's lower end).
        let mut forces: Vec<Vector3<f64>> = Vec::with_capacity(n + 1);
        let mut t = {
            let mut f = Vector3::new(0.0, 0.0, sys.mass_kg() * g) + static_force_n.v;
            if spec.is_distributed() {
                f += static_wire_load(lift, &position(&x, 0), &up(&x, 0), 0.5 * seg_len(0));
            }
            if f.z.is_nan() || f.z <= 0.0 {
                return Err(InvalidParameter::new(
                    "static_force_n.z + m g",
                    f.z,
                    "the net static force must pull the payload down (> 0) to hang on the wire",
                )
                .into());
            }
            -f
        };
        forces.push(t);
        for i in 1..=n {
            let tangent = {
                let m = up(&x, i - 1) + up(&x, i);
                let k = m.norm();
                if k > 1e-12 { m / k } else { up(&x, i) }
            };
            let len = 0.5 * (s + seg_len(i));
            t -= static_wire_load(lift, &position(&x, i), &tangent, len);
            forces.push(t);
        }
        // Positions from the tip down.
        let mut upper = tip;
        for i in (0..=n).rev() {
            let f = forces[i];
            let mag = f.norm();
            let u = f / mag;
            let d = if i == n {
                l_top * (1.0 + mag / ea) - deck
            } else {
                s * (1.0 + mag / ea)
            };
            let lower = upper - u * d;
            if i == 0 {
                x.set_vec3(0, lower);
            } else {
                x.set_vec3(LineState::node_position_at(i - 1), lower);
            }
            upper = lower;
        }
    }
    Ok(x)
}

/// The payout at which the payload hangs at rest `hanging_length_m` below
/// the tip in air, m (a fixed point on [`equilibrium_state`]; the one-segment
/// wire's closed form when there are no nodes).
pub fn payout_for_hanging_length_m(lift: &LineLift, hanging_length_m: f64) -> f64 {
    let sys = lift.lift();
    let closed = liftsim_core::lift::LiftModel::payout_for_hanging_length_m(sys, hanging_length_m);
    if !lift.spec().is_distributed() {
        return closed;
    }
    // In air: the tip far above the water.
    let tip = Vec3::new(0.0, 0.0, -(2.0 * hanging_length_m.abs() + 1.0e3));
    let mut l = closed;
    for _ in 0..50 {
        let Ok(x) = equilibrium_state(lift, tip, l, Vec3::zeros()) else {
            return closed;
        };
        let hang = (x.vec3(0) - tip.v).norm();
        let err = hanging_length_m - hang;
        l += err;
        if err.abs() <= 1e-10 * hanging_length_m.abs().max(1.0) {
            break;
        }
    }
    l
}
