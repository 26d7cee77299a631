//! The distributed wire's right-hand side: one sweep from the payload up
//! the segments, each node finished as soon as the segment above it is
//! known (equations in [`super`]). No allocation; per evaluation O(nodes).

use liftsim_core::lift::{LiftInput, LiftOutputs};
use liftsim_core::{Ned, Vec3};
use nalgebra::Vector3;

use super::state::LineState;
use super::{LineLift, MIN_LENGTH_M};
use crate::payload::SwingAngles;
use crate::wire::Wire;

/// One segment at one instant.
#[derive(Clone, Copy)]
struct Segment {
    /// Unit vector from the lower end up to the upper end.
    unit: Vector3<f64>,
    stretch_m: f64,
    stretch_rate_m_s: f64,
    tension_n: f64,
}

/// A segment's axial stiffness (N/m) and damping (N s/m) at its elastic
/// length `length_m`.
#[inline]
fn axial(lift: &LineLift, length_m: f64) -> (f64, f64) {
    (
        lift.lift().wire().stiffness_n_m(length_m),
        lift.damping_n_s_m(length_m),
    )
}

/// The segment from `a` (position, velocity) up to `b`, of elastic length
/// `length_m` with stiffness and damping `(k, c)` ([`axial`]), with
/// `extra_m` of fixed geometric length (the deck wire of the top segment)
/// and payout rate `payout_rate_m_s` (top segment only).
#[inline(always)]
fn segment(
    (k, c): (f64, f64),
    a: (Vector3<f64>, Vector3<f64>),
    b: (Vector3<f64>, Vector3<f64>),
    length_m: f64,
    extra_m: f64,
    payout_rate_m_s: f64,
) -> Segment {
    let rel = b.0 - a.0;
    let d = rel.norm();
    let unit = if d > 1e-9 {
        rel / d
    } else {
        Vector3::new(0.0, 0.0, -1.0)
    };
    let stretch_m = extra_m + d - length_m;
    let stretch_rate_m_s = unit.dot(&(b.1 - a.1)) - payout_rate_m_s;
    Segment {
        unit,
        stretch_m,
        stretch_rate_m_s,
        tension_n: Wire::tension_n(k, c, stretch_m, stretch_rate_m_s),
    }
}

/// Per-node wire loads: weight and buoyancy, drag, the normal added mass.
#[derive(Clone, Copy)]
struct WireLoad {
    force_n: Vector3<f64>,
    added_mass_kg: f64,
}

/// What the nodes' loads need of the wire and the water, taken once per
/// evaluation: gravity, m/s^2; the water's density, kg/m^3; the wire's
/// displaced area, m^2, and added mass per length, kg/m.
#[derive(Clone, Copy)]
struct Medium {
    g_m_s2: f64,
    rho_kg_m3: f64,
    displaced_area_m2: f64,
    added_mass_kg_m: f64,
}

impl Medium {
    fn of(lift: &LineLift) -> Self {
        let spec = lift.spec();
        Self {
            g_m_s2: lift.lift().gravity_m_s2(),
            rho_kg_m3: spec.water_density_kg_m3,
            displaced_area_m2: spec.displaced_area_m2(),
            added_mass_kg_m: spec.added_mass_per_length_kg_m(),
        }
    }
}

/// Segment `i` of the sweep at state `x` (0 at the payload, `x.nodes` the
/// top one, up to the tip over the deck wire and paid out by the winch)
/// from point `lower` up to point `upper` (position, velocity), the
/// interior segments' stiffness and damping being `interior` ([`axial`]).
#[inline(always)]
fn sweep_segment(
    lift: &LineLift,
    x: &LineState,
    i: usize,
    lower: (Vector3<f64>, Vector3<f64>),
    upper: (Vector3<f64>, Vector3<f64>),
    interior: (f64, f64),
) -> Segment {
    let n = x.nodes;
    if i == n {
        let l_top = lift.top_length_m(x.values[6], n);
        segment(
            axial(lift, l_top),
            lower,
            upper,
            l_top,
            lift.deck_m(),
            x.values[7],
        )
    } else {
        segment(
            interior,
            lower,
            upper,
            lift.spec().segment_length_m,
            0.0,
            0.0,
        )
    }
}

/// The wire's tension at the payload at `x` under `input`, N: the lowest
/// segment's, as [`evaluate`] gives it.
pub fn payload_tension_n(lift: &LineLift, x: &LineState, input: &LiftInput) -> f64 {
    let payload = (x.vec3(0), x.vec3(3));
    let upper = if x.nodes == 0 {
        (input.tip_position_m.v, input.tip_velocity_m_s.v)
    } else {
        (x.node_position(0), x.node_velocity(0))
    };
    let interior = axial(lift, lift.spec().segment_length_m);
    sweep_segment(lift, x, 0, payload, upper, interior).tension_n
}

/// The wire's own loads on a node at `p` moving at `v` that stands for
/// `length_m` of wire along tangent `t` (unit).
#[inline(always)]
fn wire_load(
    lift: &LineLift,
    medium: &Medium,
    p: &Vector3<f64>,
    v: &Vector3<f64>,
    t: &Vector3<f64>,
    length_m: f64,
) -> WireLoad {
    let spec = lift.spec();
    let g = medium.g_m_s2;
    let wet = if length_m > 0.0 {
        (p.z / length_m + 0.5).clamp(0.0, 1.0)
    } else {
        f64::from(p.z > 0.0)
    };
    let rho = medium.rho_kg_m3;
    let a_w = medium.displaced_area_m2;
    let mut force_n = Vector3::new(
        0.0,
        0.0,
        (spec.mass_per_length_kg_m - wet * rho * a_w) * g * length_m,
    );
    if wet > 0.0 {
        let vr = lift.current().velocity_m_s(p.z).v - v;
        let along = vr.dot(t);
        let vt = t * along;
        let vn = vr - vt;
        let q = 0.5 * rho * spec.hydro_diameter_m * length_m * wet;
        force_n += vn * (q * spec.drag_coefficient_normal * vn.norm());
        force_n +=
            vt * (q * core::f64::consts::PI * spec.drag_coefficient_tangential * along.abs());
    }
    WireLoad {
        force_n,
        added_mass_kg: wet * medium.added_mass_kg_m * length_m,
    }
}

/// The wire's static load on a node at `p` (at rest, tangent `t`)
/// standing for `length_m` of wire: weight, buoyancy and the current's
/// drag, N, NED.
pub fn static_wire_load(
    lift: &LineLift,
    p: &Vector3<f64>,
    t: &Vector3<f64>,
    length_m: f64,
) -> Vector3<f64> {
    wire_load(lift, &Medium::of(lift), p, &Vector3::zeros(), t, length_m).force_n
}

/// The mean of two unit vectors, normalised (the first if they cancel).
#[inline]
fn tangent(below: &Vector3<f64>, above: &Vector3<f64>) -> Vector3<f64> {
    let m = below + above;
    let n = m.norm();
    if n > 1e-12 { m / n } else { *below }
}

/// Evaluates the line at `x` under `input`: writes the derivative into
/// `dx` and each segment's `[tension, midpoint depth]` into `profile` (as
/// far as it reaches) when given; returns the outputs (swing left at its
/// default). Without `dx` the nodes between the payload and the tip are
/// not loaded (the outputs need only the segments and the payload).
pub fn evaluate(
    lift: &LineLift,
    x: &LineState,
    input: &LiftInput,
    mut dx: Option<&mut LineState>,
    mut profile: Option<&mut [[f64; 2]]>,
) -> LiftOutputs {
    let sys = lift.lift();
    let spec = lift.spec();
    let g = sys.gravity_m_s2();
    let n = x.nodes;
    let s = spec.segment_length_m;
    let mu = spec.mass_per_length_kg_m;
    let (l_raw, ld) = (x.values[6], x.values[7]);
    let l_top = lift.top_length_m(l_raw, n);
    let deck = lift.deck_m();
    let tip = (input.tip_position_m.v, input.tip_velocity_m_s.v);
    let payload = (x.vec3(0), x.vec3(3));
    // Hanging (unstretched) length of wire each node stands for.
    let top_hang = (l_top - deck).max(0.0);
    let seg_len = |i: usize| if i == n { top_hang } else { s };

    if let Some(dx) = dx.as_deref_mut() {
        dx.nodes = n;
    }

    // Sweep: segment i joins point i (0 = payload, j + 1 = node j) and
    // point i + 1 (n + 1 = the tip).
    let point = |i: usize| -> (Vector3<f64>, Vector3<f64>) {
        if i == 0 {
            payload
        } else {
            (x.node_position(i - 1), x.node_velocity(i - 1))
        }
    };
    let mut lower = payload;
    let mut below: Option<Segment> = None;
    let mut first: Option<Segment> = None;
    let mut stretch_sum = 0.0;
    let mut stretch_rate_sum = 0.0;
    let mut top = None;
    let mut payload_accel = Vector3::zeros();
    // Every segment but the top one has the mesh's length.
    let interior = axial(lift, s);
    let medium = Medium::of(lift);
    for i in 0..=n {
        let upper = if i == n { tip } else { point(i + 1) };
        let seg = sweep_segment(lift, x, i, lower, upper, interior);
        stretch_sum += seg.stretch_m;
        stretch_rate_sum += seg.stretch_rate_m_s;
        if let Some(p) = profile.as_deref_mut()
            && let Some(slot) = p.get_mut(i)
        {
            let mid_z = if i == n {
                0.5 * (lower.0.z + tip.0.z)
            } else {
                0.5 * (lower.0.z + upper.0.z)
            };
            *slot = [seg.tension_n, mid_z];
        }
        // Finish point i (its segments below and above are known).
        let pull_up = seg.unit * seg.tension_n;
        if i == 0 {
            first = Some(seg);
            // The payload with half of the lowest segment's wire (none on
            // the one-segment wire, which has no mass and no volume).
            let (wire_n, m_wire) = if spec.is_distributed() {
                let half = 0.5 * seg_len(0);
                let w = wire_load(lift, &medium, &lower.0, &lower.1, &seg.unit, half);
                (w.force_n, mu * half)
            } else {
                (Vector3::zeros(), 0.0)
            };
            let f = Vector3::new(0.0, 0.0, sys.mass_kg() * g)
                + pull_up
                + input.external_force_n.v
                + wire_n;
            let mh = sys.mass_kg() + input.added_mass_horizontal_kg + m_wire;
            let mv = sys.mass_kg() + input.added_mass_vertical_kg + m_wire;
            payload_accel = Vector3::new(f.x / mh, f.y / mh, f.z / mv);
            if let Some(dx) = dx.as_deref_mut() {
                dx.set_vec3(0, lower.1);
                dx.set_vec3(3, payload_accel);
            }
        } else if let (Some(b), Some(dx)) = (below, dx.as_deref_mut()) {
            let j = i - 1;
            let len = 0.5 * (s + seg_len(i));
            let t = tangent(&b.unit, &seg.unit);
            let wire = wire_load(lift, &medium, &lower.0, &lower.1, &t, len);
            let f = pull_up - b.unit * b.tension_n + wire.force_n;
            let m = mu * len;
            let ft = f.dot(&t);
            let a = t * (ft / m) + (f - t * ft) / (m + wire.added_mass_kg);
            dx.set_vec3(LineState::node_position_at(j), lower.1);
            dx.set_vec3(LineState::node_velocity_at(j), a);
        }
        if i == n {
            top = Some(seg);
        }
        below = Some(seg);
        lower = upper;
    }
    let (first, top) = (
        first.unwrap_or_else(zero_segment),
        top.unwrap_or_else(zero_segment),
    );
    let f_w = top.tension_n * (1.0 + top.stretch_m.max(0.0) / (2.0 * l_top.max(MIN_LENGTH_M)));
    let drive = sys.winch().drive(&input.winch, l_raw, ld, f_w);
    if let Some(dx) = dx {
        let (l_dot, l_ddot) = if input.winch.brake {
            (0.0, 0.0)
        } else {
            (ld, drive.payout_accel_m_s2)
        };
        dx.values[6] = l_dot;
        dx.values[7] = l_ddot;
    }
    let wire = sys.wire();
    let t = first.tension_n;
    LiftOutputs {
        tension_n: t,
        wire_force_on_drum_n: f_w,
        stretch_m: stretch_sum,
        stretch_rate_m_s: stretch_rate_sum,
        stiffness_n_m: wire.stiffness_n_m(l_raw.max(MIN_LENGTH_M)),
        slack: t <= 0.0,
        swl_exceeded: top.tension_n.max(t) > wire.swl_n(),
        mbl_exceeded: top.tension_n.max(t) > wire.mbl_n(),
        hanging_length_m: (payload.0 - tip.0).norm(),
        payload_accel_m_s2: Vec3::<Ned>::from_vector(payload_accel),
        swing: SwingAngles::default(),
        drive,
        compensator: None,
        top_tension_n: spec.is_distributed().then_some(top.tension_n),
    }
}

fn zero_segment() -> Segment {
    Segment {
        unit: Vector3::new(0.0, 0.0, -1.0),
        stretch_m: 0.0,
        stretch_rate_m_s: 0.0,
        tension_n: 0.0,
    }
}
