//! The hanging line at rest: the tension profile against the submerged
//! weight of wire and payload, the payload's depth against the stretched
//! length, and the equilibrium's derivative (nothing moves).

use liftsim_core::lift::{LiftInput, LiftModel};
use liftsim_core::{Ned, Vec3};
use liftsim_validation::check;

use super::*;

#[test]
fn the_static_tension_profile_is_the_submerged_weight_below() {
    let line = rod(50.0, 200);
    let spec = line.spec();
    let w_sub = spec.submerged_weight_n_m(G);
    let buoyancy = -2.0e5;
    let w_p = M_KG * G + buoyancy;
    let tip = Vec3::<Ned>::new(3.0, -4.0, 0.0);
    let mut worst_t: f64 = 0.0;
    let mut worst_z: f64 = 0.0;
    for l in [180.0, 1000.0, 1525.0] {
        let x = line
            .equilibrium_state(tip, l, Vec3::new(0.0, 0.0, buoyancy))
            .unwrap();
        let input = LiftInput {
            external_force_n: Vec3::new(0.0, 0.0, buoyancy),
            ..braked(tip, Vec3::zeros(), l)
        };
        let mut profile = vec![[0.0; 2]; 256];
        let k = line.tension_profile(&x, &input, &mut profile);
        assert_eq!(k, x.nodes + 1);
        // Segment i spans [i s, (i + 1) s] of unstretched wire above the
        // payload (the top one to l): its tension is the weight below its
        // midpoint.
        let s = 50.0;
        let mut stretched = 0.0;
        for (i, &[t, _]) in profile[..k].iter().enumerate() {
            let (a, b) = (
                i as f64 * s,
                if i + 1 == k { l } else { (i + 1) as f64 * s },
            );
            let exact = w_p + w_sub * 0.5 * (a + b);
            worst_t = worst_t.max((t - exact).abs() / exact);
            // Exact stretch of the segment: int (1 + T / EA) over it.
            stretched += (b - a) * (1.0 + exact / EA_N);
        }
        let depth = line.payload_position_m(&x).z() - tip.z();
        worst_z = worst_z.max((depth - stretched).abs());
        // The payload hangs straight below the tip.
        let p = line.payload_position_m(&x);
        assert!((p.x() - tip.x()).abs() < 1e-9 && (p.y() - tip.y()).abs() < 1e-9);
        // Nothing accelerates.
        let mut dx = x.clone();
        line.derivative(&x, &input, &mut dx);
        let worst_a = dx.values.as_slice()[..x.used()]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst_a < 1e-6, "largest rate {worst_a} at {l} m");
    }
    check!(
        id: "wire_winch.line.static_tension_profile",
        what: "segment tensions of the line hanging at rest in water (180, 1000, 1525 m)",
        reference: "analytic: payload's submerged weight plus the wire's below each segment's midpoint",
        unit: "relative",
        measured: worst_t,
        at_most: 1e-9,
    );
    check!(
        id: "wire_winch.line.static_depth",
        what: "payload depth below the tip of the line hanging at rest",
        reference: "analytic: int (1 + T/EA) over the unstretched length",
        unit: "m",
        measured: worst_z,
        at_most: 1e-6,
    );
}
