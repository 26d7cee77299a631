//! `[seabed]`: a flat seabed at the sea's depth and the contact of the
//! payload's lowest point with it: a soil spring and damper that only
//! push, and Coulomb friction on the horizontal motion, regularised over a
//! small sliding speed so that the force is continuous:
//!
//! ```text
//! p = z_bottom - depth                        (penetration, m; > 0 in contact)
//! N = max(0, k p + c p')                      (up)
//! F_h = -mu N tanh(|v_h| / v_s) v_h / |v_h|   (against the sliding velocity)
//! c = 2 zeta sqrt(k m)                        (m the payload's mass)
//! ```
//!
//! The wire's nodes do not touch the seabed (they hang above the payload
//! until the set-down slackens the wire).

use liftsim_core::InvalidParameter;
use liftsim_core::check::{Range, field};
use liftsim_core::{Ned, Vec3};
use serde::{Deserialize, Serialize};

/// `[seabed]` as written. Every field has a default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SeabedConfig {
    /// Soil stiffness under the payload's footprint, N/m, in (0, 1e10].
    /// Default 2e7 (a subsea template on soft clay settles about 6 cm
    /// under 1.2 MN).
    pub stiffness_n_m: f64,
    /// Damping ratio of the payload on the soil spring, in [0, 2]. Default
    /// 0.5.
    pub damping_ratio: f64,
    /// Coulomb friction coefficient, in [0, 2]. Default 0.5.
    pub friction_coefficient: f64,
    /// Sliding speed over which the friction builds up (`tanh`), m/s, in
    /// (0, 1]. Default 0.01.
    pub friction_speed_m_s: f64,
}

impl Default for SeabedConfig {
    fn default() -> Self {
        Self {
            stiffness_n_m: 2.0e7,
            damping_ratio: 0.5,
            friction_coefficient: 0.5,
            friction_speed_m_s: 0.01,
        }
    }
}

impl SeabedConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        let f = |name| field(at, name);
        Range::Pos(1e10).check(&f("stiffness_n_m"), self.stiffness_n_m)?;
        Range::NonNeg(2.0).check(&f("damping_ratio"), self.damping_ratio)?;
        Range::NonNeg(2.0).check(&f("friction_coefficient"), self.friction_coefficient)?;
        Range::Pos(1.0).check(&f("friction_speed_m_s"), self.friction_speed_m_s)?;
        Ok(())
    }

    /// The contact with the seabed at depth `depth_m` (m, NED z > 0) for a
    /// payload of mass `mass_kg`.
    pub fn contact(&self, depth_m: f64, mass_kg: f64) -> Seabed {
        Seabed {
            depth_m,
            stiffness_n_m: self.stiffness_n_m,
            damping_n_s_m: 2.0 * self.damping_ratio * (self.stiffness_n_m * mass_kg).sqrt(),
            friction_coefficient: self.friction_coefficient,
            friction_speed_m_s: self.friction_speed_m_s,
        }
    }
}

/// The seabed as the engine uses it (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seabed {
    /// Depth of the seabed, m, NED z.
    pub depth_m: f64,
    /// Soil stiffness, N/m.
    pub stiffness_n_m: f64,
    /// Soil damping, N s/m.
    pub damping_n_s_m: f64,
    /// Coulomb friction coefficient.
    pub friction_coefficient: f64,
    /// Regularising sliding speed, m/s.
    pub friction_speed_m_s: f64,
}

impl Seabed {
    /// The force on the payload (N, NED) with its lowest point at depth
    /// `bottom_z_m` moving at `velocity_m_s`, and the penetration (m,
    /// positive in contact).
    pub fn force(&self, bottom_z_m: f64, velocity_m_s: Vec3<Ned>) -> (Vec3<Ned>, f64) {
        let p = bottom_z_m - self.depth_m;
        if p <= 0.0 {
            return (Vec3::zeros(), p);
        }
        let normal = (self.stiffness_n_m * p + self.damping_n_s_m * velocity_m_s.z()).max(0.0);
        let (vx, vy) = (velocity_m_s.x(), velocity_m_s.y());
        let speed = (vx * vx + vy * vy).sqrt();
        let (fx, fy) = if speed > 0.0 {
            let f = self.friction_coefficient * normal * (speed / self.friction_speed_m_s).tanh()
                / speed;
            (-f * vx, -f * vy)
        } else {
            (0.0, 0.0)
        };
        (Vec3::new(fx, fy, -normal), p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_soil_pushes_and_rubs_but_never_pulls() {
        let s = SeabedConfig::default().contact(100.0, 1.0e5);
        assert_eq!(s.force(99.0, Vec3::zeros()).0, Vec3::zeros());
        let (f, p) = s.force(100.01, Vec3::zeros());
        assert!((p - 0.01).abs() < 1e-12);
        assert!((f.z() + 2.0e5).abs() < 1e-6, "{f:?}");
        // Lifting off fast: the damper would pull; the force is zero.
        assert_eq!(s.force(100.01, Vec3::new(0.0, 0.0, -10.0)).0.z(), 0.0);
        // Sliding well above the regularising speed: mu N against it.
        let (f, _) = s.force(100.01, Vec3::new(1.0, 0.0, 0.0));
        assert!((f.x() + 0.5 * 2.0e5).abs() < 1e-6, "{f:?}");
        assert!(SeabedConfig::default().validate("seabed").is_ok());
        let e = SeabedConfig {
            friction_speed_m_s: 0.0,
            ..SeabedConfig::default()
        }
        .validate("seabed")
        .unwrap_err();
        assert_eq!(e.name, "seabed.friction_speed_m_s");
    }
}
