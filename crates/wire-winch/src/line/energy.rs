//! The distributed wire's mechanical energy, for the energy balance with
//! damping and drag off: kinetic energy of the payload (with half the
//! lowest segment's wire), the nodes and the drum, the potential of
//! gravity and buoyancy, and the segments' elastic energy.
//!
//! Buoyancy on a node standing for `l` of wire is `rho g A_w l f(z)` up
//! with `f = clamp(z / l + 1/2, 0, 1)`; its potential is the work done
//! against it from `z = -l/2` down ([`buoyancy_potential_j`]).

use liftsim_core::{Ned, Vec3};
use nalgebra::Vector3;

use super::LineLift;
use super::state::LineState;

/// Potential of the buoyancy on a node standing for `length_m` of wire
/// of displaced area `area_m2` at depth `z_m`, J: `int_{-l/2}^{z} rho g
/// A_w l f(zeta) d zeta`.
pub fn buoyancy_potential_j(rho_g: f64, area_m2: f64, length_m: f64, z_m: f64) -> f64 {
    let l = length_m;
    let c = rho_g * area_m2 * l;
    if z_m <= -0.5 * l {
        0.0
    } else if z_m < 0.5 * l {
        c * (z_m + 0.5 * l).powi(2) / (2.0 * l)
    } else {
        c * (0.5 * l + (z_m - 0.5 * l))
    }
}

impl LineLift {
    /// Mechanical energy at state `x` with the tip at `tip_position_m`, J
    /// (module documentation); the payload's own added mass and
    /// hydrodynamics are not included (none act in the energy checks).
    pub fn energy_j(&self, x: &LineState, tip_position_m: Vec3<Ned>) -> f64 {
        let sys = self.lift();
        let spec = self.spec();
        let g = sys.gravity_m_s2();
        let ea = sys.wire().ea_n();
        let mu = spec.mass_per_length_kg_m;
        let rho_g = spec.water_density_kg_m3 * g;
        let a_w = spec.displaced_area_m2();
        let n = x.nodes;
        let s = spec.segment_length_m;
        let l = x.values[6];
        let l_top = self.top_length_m(l, n);
        let deck = self.deck_m();
        let top_hang = (l_top - deck).max(0.0);
        let seg_len = |i: usize| if i == n { top_hang } else { s };
        let point = |i: usize| -> Vector3<f64> {
            if i == 0 {
                x.vec3(0)
            } else if i <= n {
                x.node_position(i - 1)
            } else {
                tip_position_m.v
            }
        };
        let mut e = 0.5 * sys.winch().reduced_mass_kg() * x.values[7] * x.values[7];
        // Payload with half the lowest segment.
        let p = x.vec3(0);
        let (half, distributed) = if spec.is_distributed() {
            (0.5 * seg_len(0), true)
        } else {
            (0.0, false)
        };
        let m_p = sys.mass_kg() + mu * half;
        e += 0.5 * m_p * x.vec3(3).norm_squared() - m_p * g * p.z;
        if distributed {
            e += buoyancy_potential_j(rho_g, a_w, half, p.z);
        }
        for j in 0..n {
            let len = 0.5 * (s + seg_len(j + 1));
            let m = mu * len;
            let z = x.node_position(j).z;
            e += 0.5 * m * x.node_velocity(j).norm_squared() - m * g * z
                + buoyancy_potential_j(rho_g, a_w, len, z);
        }
        for i in 0..=n {
            let d = (point(i + 1) - point(i)).norm();
            let (stretch, elastic) = if i == n {
                (deck + d - l_top, l_top)
            } else {
                (d - s, s)
            };
            if stretch > 0.0 {
                e += 0.5 * ea * stretch * stretch / elastic;
            }
        }
        e
    }
}
