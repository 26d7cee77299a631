//! The payload as a point mass, and its swing angles.
//!
//! Swing angles are defined in NED from the vector `d = p_payload - p_tip`
//! (z down) and a reference heading `psi` (rad, normally the vessel's
//! yaw): with `d_in = d_x cos(psi) + d_y sin(psi)` (horizontal offset
//! along the heading) and `d_cross = -d_x sin(psi) + d_y cos(psi)` (to the
//! right of it, i.e. starboard for the vessel's heading),
//!
//! ```text
//! inline = atan2(d_in, d_z)      cross = atan2(d_cross, d_z)
//! total  = atan2(sqrt(d_in^2 + d_cross^2), d_z)
//! ```
//!
//! so a payload hanging straight down has all three zero, `inline > 0`
//! when it swings ahead of the tip and `cross > 0` when it swings to the
//! right (starboard). With `psi = 0`, inline is the north-south swing and
//! cross the east-west swing.

use liftsim_core::{Ned, Vec3, check, thesis};

pub use liftsim_core::lift::SwingAngles;

use crate::error::Error;

/// A point-mass payload.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadSpec {
    /// Mass in air, kg (thesis: 21 000; its density: docs/theory.md C9).
    pub mass_kg: f64,
}

impl PayloadSpec {
    /// The thesis's payload mass, 21 000 kg (as simulated in the thesis;
    /// a 2.5 m sphere of density 5000 kg/m^3 would be 40 900 kg).
    pub fn thesis() -> Self {
        Self {
            mass_kg: thesis::PAYLOAD_MASS_KG,
        }
    }

    /// Checks the mass is finite and positive.
    pub fn validate(&self) -> Result<(), Error> {
        check::positive("payload.mass_kg", self.mass_kg)?;
        Ok(())
    }
}

/// Swing of the wire from `tip_m` to `payload_m` (both NED, m) relative
/// to heading `heading_rad`.
pub fn swing_angles(tip_m: Vec3<Ned>, payload_m: Vec3<Ned>, heading_rad: f64) -> SwingAngles {
    let d = payload_m - tip_m;
    let (s, c) = heading_rad.sin_cos();
    SwingAngles {
        inline_m: d.x() * c + d.y() * s,
        cross_m: -d.x() * s + d.y() * c,
        down_m: d.z(),
    }
}

/// [`swing_angles`] in NED (heading 0: in-line is north, cross is east),
/// without the heading's rotation.
pub fn swing_in_ned(tip_m: Vec3<Ned>, payload_m: Vec3<Ned>) -> SwingAngles {
    let d = payload_m - tip_m;
    SwingAngles {
        inline_m: d.x(),
        cross_m: d.y(),
        down_m: d.z(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn swing_angle_conventions() {
        let tip = Vec3::<Ned>::new(1.0, 2.0, -25.0);
        // 10 m below, 1 m north, 2 m east.
        let p = Vec3::<Ned>::new(2.0, 4.0, -15.0);
        let s = swing_angles(tip, p, 0.0);
        assert!((s.inline_rad() - 0.1_f64.atan()).abs() < 1e-15);
        assert!((s.cross_rad() - 0.2_f64.atan()).abs() < 1e-15);
        assert!((s.total_rad() - 5.0_f64.sqrt().atan2(10.0)).abs() < 1e-15);
        // The NED swing is the heading-0 one, the same angles to the bit.
        let n = swing_in_ned(tip, p);
        assert_eq!(n.inline_rad().to_bits(), s.inline_rad().to_bits());
        assert_eq!(n.cross_rad().to_bits(), s.cross_rad().to_bits());
        assert_eq!(n.total_rad().to_bits(), s.total_rad().to_bits());
        // Heading east (psi = 90 deg): east offset is in-line, north offset
        // is to the left (negative cross).
        let s = swing_angles(tip, p, core::f64::consts::FRAC_PI_2);
        assert!((s.inline_rad() - 0.2_f64.atan()).abs() < 1e-12);
        assert!((s.cross_rad() + 0.1_f64.atan()).abs() < 1e-12);
        assert!((s.total_rad() - 5.0_f64.sqrt().atan2(10.0)).abs() < 1e-15);
        assert!(PayloadSpec { mass_kg: 0.0 }.validate().is_err());
    }
}
