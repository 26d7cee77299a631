//! The line in a uniform current: the time-domain steady state (from the
//! line hanging straight down in still water) and the statics against an
//! independent quasi-static solution of the continuous cable.

use liftsim_core::current::CurrentProfile;
use liftsim_core::lift::{LiftInput, LiftModel};
use liftsim_core::{Ned, Vec3};
use liftsim_validation::check;
use nalgebra::Vector3;

use super::*;

const U_M_S: f64 = 1.0;
const CDA_M2: f64 = 20.0;
const BUOYANCY_N: f64 = -2.0e5;

fn line_spec() -> LineSpec {
    LineSpec {
        drag_coefficient_normal: 1.2,
        drag_coefficient_tangential: 0.008,
        added_mass_coefficient_normal: 1.0,
        ..rod_spec(50.0, 200)
    }
}

/// Payload drag in the current, N, NED.
fn payload_drag(v: Vector3<f64>) -> Vector3<f64> {
    let vr = Vector3::new(U_M_S, 0.0, 0.0) - v;
    vr * (0.5 * RHO * CDA_M2 * vr.norm())
}

/// The continuous cable at rest in the current, integrated from the
/// payload up over `l_m` of unstretched wire: the tip relative to the
/// payload (m) and the tension `top_mid_m` below the tip (N).
fn continuous(l_m: f64, top_mid_m: f64, spec: &LineSpec) -> (Vector3<f64>, f64) {
    let w = spec.submerged_weight_n_m(G);
    let d = spec.hydro_diameter_m;
    let load = |f: &Vector3<f64>| -> Vector3<f64> {
        // Distributed load on the wire per unit length (NED): weight and
        // the current's drag on the tangent t = F / |F|.
        let t = f / f.norm();
        let u = Vector3::new(U_M_S, 0.0, 0.0);
        let ut = t * u.dot(&t);
        let un = u - ut;
        Vector3::new(0.0, 0.0, w)
            + un * (0.5 * RHO * spec.drag_coefficient_normal * d * un.norm())
            + ut * (0.5
                * RHO
                * spec.drag_coefficient_tangential
                * std::f64::consts::PI
                * d
                * ut.norm())
    };
    // F: the force the wire above exerts on everything below, pointing up.
    let mut f = -(Vector3::new(0.0, 0.0, M_KG * G + BUOYANCY_N) + payload_drag(Vector3::zeros()));
    let mut r = Vector3::zeros();
    let n = 20_000;
    let h = l_m / n as f64;
    let rates = |f: &Vector3<f64>| -> (Vector3<f64>, Vector3<f64>) {
        let m = f.norm();
        (-load(f), f / m * (1.0 + m / EA_N))
    };
    let mut top = f64::NAN;
    for i in 0..n {
        if top.is_nan() && i as f64 * h >= l_m - top_mid_m {
            top = f.norm();
        }
        let (a1, b1) = rates(&f);
        let (a2, b2) = rates(&(f + a1 * (0.5 * h)));
        let (a3, b3) = rates(&(f + a2 * (0.5 * h)));
        let (a4, b4) = rates(&(f + a3 * h));
        f += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (h / 6.0);
        r += (b1 + b2 * 2.0 + b3 * 2.0 + b4) * (h / 6.0);
    }
    (r, top)
}

#[test]
fn the_steady_state_in_a_current_is_the_quasi_static_cable() {
    let spec = line_spec();
    let sys = wire_winch::LiftSystem::new(
        wire(EA_N),
        winch(),
        wire_winch::PayloadSpec { mass_kg: M_KG },
    )
    .unwrap()
    .with_gravity(G)
    .unwrap();
    let line = wire_winch::LineLift::new(sys, spec)
        .unwrap()
        .with_current(CurrentProfile::uniform([U_M_S, 0.0]));
    let tip = Vec3::<Ned>::new(0.0, 0.0, 0.0);
    let l = 1000.0;
    // The top segment (50 m at 1000 m) hangs from the tip: compare its
    // tension with the continuous cable's at its midpoint.
    let (rel, top) = continuous(l, 25.0, &spec);
    let offset = rel.x.abs();

    // The statics with the current.
    let at_rest =
        Vec3::from_vector(Vector3::new(0.0, 0.0, BUOYANCY_N) + payload_drag(Vector3::zeros()));
    let xs = line.equilibrium_state(tip, l, at_rest).unwrap();
    let statics_rel = tip.v - xs.vec3(0);
    let statics_err = (statics_rel - rel).norm() / offset;

    // The time domain from hanging straight down in still water.
    let mut x = line
        .equilibrium_state(tip, l, Vec3::new(0.0, 0.0, BUOYANCY_N))
        .unwrap();
    let input = |_t: f64, x: &LineState| LiftInput {
        external_force_n: Vec3::from_vector(
            Vector3::new(0.0, 0.0, BUOYANCY_N) + payload_drag(x.vec3(3)),
        ),
        ..braked(tip, Vec3::zeros(), l)
    };
    integrate(&line, &mut x, 0.005, 100_000, input, |_, _| {});
    let dyn_rel = tip.v - x.vec3(0);
    let dyn_err = (dyn_rel - rel).norm() / offset;
    let top_dyn = line.outputs(&x, &input(0.0, &x)).top_tension_n.unwrap();
    assert!(x.vec3(3).norm() < 1e-3, "at rest: {}", x.vec3(3).norm());
    check!(
        id: "wire_winch.line.current_steady_state",
        what: "payload position below the tip after 500 s in a 1 m/s uniform current (1000 m of wire, 20 segments)",
        reference: "independent: quasi-static continuous cable with normal and tangential drag (RK4 on the arc length)",
        unit: "relative to the horizontal offset",
        measured: dyn_err,
        at_most: 5e-3,
        "offset {offset:.2} m, time domain {dyn_rel:?}, reference {rel:?}"
    );
    check!(
        id: "wire_winch.line.current_statics",
        what: "payload position below the tip from the line's statics in a 1 m/s uniform current",
        reference: "independent: quasi-static continuous cable with normal and tangential drag",
        unit: "relative to the horizontal offset",
        measured: statics_err,
        at_most: 5e-3,
    );
    check!(
        id: "wire_winch.line.current_top_tension",
        what: "top segment tension of the line at rest in a 1 m/s uniform current",
        reference: "independent: quasi-static continuous cable, tension at the top segment midpoint",
        unit: "relative",
        measured: (top_dyn - top).abs() / top,
        at_most: 1e-3,
    );
}
