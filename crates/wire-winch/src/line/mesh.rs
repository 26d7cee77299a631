//! Paying out and hauling in: the node added on the top segment when its
//! hanging part grows past [`SPLIT_AT_SEGMENTS`] segment lengths, the top
//! node removed when it shrinks below [`MERGE_BELOW_SEGMENTS`].
//!
//! A split places the new node on the top segment's chord, one segment's
//! stretched length `s (1 + eps)` above the node below, moving so that
//! both new segments have the old one's strain `eps` and strain rate
//! `eps'` (its velocity along the chord `u . v_below + s eps'`, across it
//! interpolated between the node below and the tip): both carry the old
//! segment's tension, elastic and damping (`c = beta k`), so the tension
//! does not step. A merge removes the top node; the new top segment takes
//! the mean strain of the two it replaces, so its tension steps by a
//! share of the removed node's weight and inertia (docs/crane-wire.md
//! gives the measured size).

use nalgebra::Vector3;

use super::LineLift;
use super::spec::{MERGE_BELOW_SEGMENTS, SPLIT_AT_SEGMENTS};
use super::state::LineState;

/// Adds or removes nodes at the top of `x`, the crane tip at `tip` (NED
/// position, m, and velocity, m/s), until the top segment's hanging part
/// is within its band (once per step in practice).
pub fn remesh(lift: &LineLift, x: &mut LineState, tip: (Vector3<f64>, Vector3<f64>)) {
    let spec = lift.spec();
    if !spec.is_distributed() {
        return;
    }
    let s = spec.segment_length_m;
    let deck = lift.deck_m();
    let cap = x.capacity().min(spec.max_nodes);
    loop {
        let n = x.nodes;
        let hang = x.values[6] - n as f64 * s - deck;
        if n < cap && hang > SPLIT_AT_SEGMENTS * s {
            split(lift, x, tip);
        } else if n > 0 && hang < MERGE_BELOW_SEGMENTS * s {
            merge(x);
        } else {
            return;
        }
    }
}

/// The top segment's lower end at state `x` (position, velocity).
fn top_lower_end(x: &LineState) -> (Vector3<f64>, Vector3<f64>) {
    match x.nodes {
        0 => (x.vec3(0), x.vec3(3)),
        n => (x.node_position(n - 1), x.node_velocity(n - 1)),
    }
}

/// Adds node `n` on the top segment (module documentation).
fn split(lift: &LineLift, x: &mut LineState, (tip, tip_v): (Vector3<f64>, Vector3<f64>)) {
    let n = x.nodes;
    let s = lift.spec().segment_length_m;
    let deck = lift.deck_m();
    let (l, ld) = (x.values[6], x.values[7]);
    let l_top = lift.top_length_m(l, n);
    let (pa, va) = top_lower_end(x);
    let rel = tip - pa;
    let d = rel.norm();
    let u = if d > 1e-9 {
        rel / d
    } else {
        Vector3::new(0.0, 0.0, -1.0)
    };
    let strain = (deck + d - l_top) / l_top;
    let strain_rate = (u.dot(&(tip_v - va)) - ld) / l_top;
    let along = s * (1.0 + strain);
    let f = if d > 1e-9 { along / d } else { 0.0 };
    let w = tip_v - va;
    let p = pa + u * along;
    let v = va + (w - u * u.dot(&w)) * f + u * (s * strain_rate);
    x.nodes = n + 1;
    x.set_vec3(LineState::node_position_at(n), p);
    x.set_vec3(LineState::node_velocity_at(n), v);
}

/// Removes the top node.
fn merge(x: &mut LineState) {
    let n = x.nodes - 1;
    x.set_vec3(LineState::node_position_at(n), Vector3::zeros());
    x.set_vec3(LineState::node_velocity_at(n), Vector3::zeros());
    x.nodes = n;
}
