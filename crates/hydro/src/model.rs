//! The per-step hydrodynamic force on the payload (thesis eq. 3.47 and 5.2,
//! corrected; DNV-RP-H103 section 3.2 for the force terms).
//!
//! With submergence `h` (m, lowest point below the local surface), relative
//! water velocity `v_r = u_water - v_payload` (NED) and `f_vol = V(h)/V`:
//!
//! ```text
//! buoyancy      F_B   = -rho g V(h) e_z                  (NED: up is -z)
//! drag, quad.   F_D,i = 1/2 rho C_D,i A_i(h) |v_r| v_r,i  (per NED axis i)
//! drag, linear  F_L,i = d_i f_vol v_r,i
//! water accel.  F_I,i = (rho V(h) + A_i(h)) a_water,i      (Froude-Krylov + added mass)
//! slamming      F_S   = -(dA_z/dh) hdot^2 e_z   if hdot > 0, else 0
//! added mass    A_x,y(h) = A_x,y,full f_vol,  A_z(h) = A_z,full f(h)
//! ```
//!
//! Slamming: the momentum of the water moving with the payload is
//! `A_z(h) v_r,up`; its rate `d/dt(A_z v_r) = A_z dv_r/dt + (dA_z/dh) hdot v_r`.
//! The first part is the added-mass force (the runner keeps `A_z a_payload` on
//! the left of its equation, `A_z a_water` is in `F_I`); the second, with
//! `v_r,up = -hdot` at the surface, is `(dA_z/dh) hdot^2` **upwards** on the
//! payload: it resists water entry, as thesis section 3.6 states (the sign of
//! its printed `-dZ/dz_r zdot_r^2` follows from its z-up axis, where
//! `dZ/dz_r < 0`). The term is applied only while the submergence grows
//! (`hdot > 0`): on water exit momentum theory would also push upwards, which
//! is not observed (no impact on exit), so it is switched off. Because it is
//! quadratic in `hdot`, the switch is continuous.
//!
//! Thesis eq. 5.2 scales the added mass and drag by `d_p/d` (linear in
//! submergence); that makes `dA/dh` jump at entry and full submergence. Here
//! the round shapes use their exact submerged volume or area fraction and the
//! flat-bottomed shapes a C1 smoothstep, so every force is continuous.

pub use liftsim_core::hydro::{AddedMass, HydroForces, HydroInput};
use liftsim_core::{Ned, Vec3};

use crate::coefficients::ResolvedCoefficients;
use crate::shape::Submerged;
use crate::{Error, HydroCoefficients, PayloadShape};

/// A validated payload geometry with its resolved coefficients: build once,
/// evaluate every step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydroModel {
    shape: PayloadShape,
    coefficients: ResolvedCoefficients,
    half_height_m: f64,
}

impl HydroModel {
    /// Validates `shape` and `coefficients`; errors name the bad field.
    pub fn new(shape: PayloadShape, coefficients: &HydroCoefficients) -> Result<Self, Error> {
        shape.validate()?;
        let coefficients = coefficients.resolve(&shape)?;
        Ok(Self {
            shape,
            coefficients,
            half_height_m: 0.5 * shape.height_m(),
        })
    }

    /// The geometry.
    pub fn shape(&self) -> &PayloadShape {
        &self.shape
    }

    /// The coefficients in use (defaults resolved).
    pub fn coefficients(&self) -> &ResolvedCoefficients {
        &self.coefficients
    }

    /// Submergence of the lowest point, m (unclamped: negative when clear of
    /// the water, above the height when the top is under), from the centre
    /// depth `center_z_down_m` (NED z) and the surface elevation (up).
    pub fn raw_submergence_m(&self, center_z_down_m: f64, surface_elevation_up_m: f64) -> f64 {
        surface_elevation_up_m + center_z_down_m + self.half_height_m
    }

    /// Geometry of the submerged part at submergence `h_m`.
    pub fn submerged(&self, h_m: f64) -> Submerged {
        self.shape.submerged(h_m, self.coefficients.transition_m)
    }
    /// Depth below the still water level of the centroid of the submerged
    /// part, m, when the lowest point is `h_m` below it (flat surface):
    /// `int_0^h V(z) dz / V(h)`, 0 at `h = 0`.
    pub fn submerged_centroid_depth_m(&self, h_m: f64) -> f64 {
        let center_z = h_m - self.half_height_m;
        self.submerged_centroid_m(Vec3::new(0.0, 0.0, center_z), 0.0)
            .z()
    }

    /// NED position of the centroid of the submerged part, m: the point at
    /// which DNV-RP-H103 (4.3.4) evaluates the water particle kinematics.
    /// `center_m` is the payload centre, `surface_elevation_up_m` the local
    /// surface elevation. Clear of the water it is the lowest point.
    pub fn submerged_centroid_m(
        &self,
        center_m: Vec3<Ned>,
        surface_elevation_up_m: f64,
    ) -> Vec3<Ned> {
        let h_raw = self.raw_submergence_m(center_m.z(), surface_elevation_up_m);
        let s = self.submerged(h_raw);
        let h = s.submergence_m;
        let below_centre_m = match self.shape {
            PayloadShape::Sphere { diameter_m } => {
                // Cap of height h: centroid 3 (2R - h)^2 / (4 (3R - h)) below
                // the centre (3R/8 for the hemisphere, 0 for the whole sphere).
                let r = 0.5 * diameter_m;
                3.0 * (2.0 * r - h) * (2.0 * r - h) / (4.0 * (3.0 * r - h))
            }
            PayloadShape::HorizontalCylinder {
                diameter_m,
                length_m,
            } => {
                // Segment: first moment about the centre (2/3) c^3, c the half
                // chord; 4R/(3 pi) for the half circle.
                let area = s.volume_m3 / length_m;
                if area > 0.0 {
                    let c2 = (h * (diameter_m - h)).max(0.0);
                    2.0 / 3.0 * c2 * c2.sqrt() / area
                } else {
                    self.half_height_m
                }
            }
            PayloadShape::VerticalCylinder { .. }
            | PayloadShape::Box { .. }
            | PayloadShape::Generic { .. } => self.half_height_m - 0.5 * h,
        };
        Vec3::new(center_m.x(), center_m.y(), center_m.z() + below_centre_m)
    }

    /// Every hydrodynamic term for one state. No allocation, one `acos` and
    /// a few square roots at most; never panics (NaN in, NaN out).
    pub fn evaluate(&self, input: &HydroInput) -> HydroForces {
        let c = &self.coefficients;
        let rho = c.rho_kg_m3;
        let h_raw = self.raw_submergence_m(input.center_m.z(), input.surface.elevation_up_m);
        // d/dt of h = zeta + z_c + H/2.
        let h_dot = input.surface.rate_up_m_s + input.velocity_m_s.z();
        let s = self.submerged(h_raw);
        let v = s.volume_m3;

        let added_mass = AddedMass {
            x_kg: c.added_mass_full_kg[0] * s.volume_fraction,
            y_kg: c.added_mass_full_kg[1] * s.volume_fraction,
            z_kg: c.added_mass_full_kg[2] * s.heave_profile,
        };

        let buoyancy_n = Vec3::new(0.0, 0.0, -rho * c.g_m_s2 * v);

        let vr = input.water.velocity_m_s - input.velocity_m_s;
        let q = 0.5 * rho * vr.norm();
        let drag_quadratic_n = Vec3::new(
            q * c.drag[0] * s.area_x_m2 * vr.x(),
            q * c.drag[1] * s.area_y_m2 * vr.y(),
            q * c.drag[2] * s.area_z_m2 * vr.z(),
        );
        let f = s.volume_fraction;
        let d = &c.linear_damping_n_s_m;
        let drag_linear_n = Vec3::new(d[0] * f * vr.x(), d[1] * f * vr.y(), d[2] * f * vr.z());

        let slam_up = if c.slamming && h_dot > 0.0 {
            c.added_mass_full_kg[2] * s.heave_profile_slope_per_m * h_dot * h_dot
        } else {
            0.0
        };
        let slamming_n = Vec3::new(0.0, 0.0, -slam_up);

        let aw = input.water.acceleration_m_s2;
        let rv = rho * v;
        let water_inertia_n = Vec3::new(
            (rv + added_mass.x_kg) * aw.x(),
            (rv + added_mass.y_kg) * aw.y(),
            (rv + added_mass.z_kg) * aw.z(),
        );

        let total_n = buoyancy_n + drag_quadratic_n + drag_linear_n + slamming_n + water_inertia_n;
        HydroForces {
            submergence_m: s.submergence_m,
            submergence_rate_m_s: h_dot,
            submerged_volume_m3: v,
            submerged_fraction: s.volume_fraction,
            added_mass,
            buoyancy_n,
            drag_quadratic_n,
            drag_linear_n,
            slamming_n,
            water_inertia_n,
            total_n,
        }
    }
}

impl liftsim_core::hydro::HydroForceModel for HydroModel {
    fn evaluate(&self, input: &HydroInput) -> HydroForces {
        HydroModel::evaluate(self, input)
    }

    fn submerged_centroid_m(&self, center_m: Vec3<Ned>, surface_elevation_up_m: f64) -> Vec3<Ned> {
        HydroModel::submerged_centroid_m(self, center_m, surface_elevation_up_m)
    }

    fn height_m(&self) -> f64 {
        self.shape.height_m()
    }
}
