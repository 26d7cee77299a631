//! The small-angle transfer function of a hull point, and the vertical
//! motion moments of a point in a sea state.

use liftsim_core::frame::{Body, Vec3};

use crate::Error;
use crate::table::{C64, Rao6, RaoTable};

/// Small-angle (linear) transfer function of the displacement of a hull
/// point at BODY position `point_m` (m), along the vessel's mean BODY axes
/// (x forward, y starboard, z down), per m of wave amplitude:
/// `xi + Theta x r`, i.e.
/// `[surge + pitch z - yaw y, sway + yaw x - roll z, heave + roll y - pitch x]`.
pub fn point_rao(rao: &Rao6, point_m: Vec3<Body>) -> [C64; 3] {
    let (x, y, z) = (point_m.x(), point_m.y(), point_m.z());
    [
        rao[0] + rao[4] * z - rao[5] * y,
        rao[1] + rao[5] * x - rao[3] * z,
        rao[2] + rao[3] * y - rao[4] * x,
    ]
}

/// Small-angle transfer function of the **upward** motion of a hull point
/// at BODY `point_m`, m per m of wave amplitude: `-(heave + roll y - pitch x)`.
pub fn point_vertical_up_rao(rao: &Rao6, point_m: Vec3<Body>) -> C64 {
    -point_rao(rao, point_m)[2]
}

/// Spectral moments `[m0, m2, m4]` of the **upward** motion of the hull
/// point at BODY `point_m` in a sea of spectral density `density(omega)`
/// (m^2 s/rad) with mean heading `heading_rad` relative to the bow
/// (liftsim convention: towards which the waves travel, positive to
/// starboard) spread over `directions` (`(offset_rad, weight)` bins, the
/// weights summing to 1; one bin `(0, 1)` when long-crested):
///
/// `m_n = int w^n sum_d w_d |H(w, heading + offset_d)|^2 S(w) dw`
///
/// over `band_rad_s = [omega_lo, omega_hi]` by the trapezoid rule on `points`
/// (>= 2) points, `H` the small-angle point transfer function
/// [`point_vertical_up_rao`]. The standard deviations of the point's
/// vertical motion, velocity and acceleration are `sqrt(m0)`, `sqrt(m2)`,
/// `sqrt(m4)`.
pub fn point_vertical_motion_moments(
    table: &RaoTable,
    point_m: Vec3<Body>,
    heading_rad: f64,
    directions: &[(f64, f64)],
    density: impl Fn(f64) -> f64,
    band_rad_s: [f64; 2],
    points: usize,
) -> Result<[f64; 3], Error> {
    let [omega_lo_rad_s, omega_hi_rad_s] = band_rad_s;
    let n = points.max(2);
    let dw = (omega_hi_rad_s - omega_lo_rad_s) / (n - 1) as f64;
    let mut m = [0.0_f64; 3];
    for i in 0..n {
        let w = omega_lo_rad_s + dw * i as f64;
        let weight = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
        let mut h2 = 0.0;
        for &(offset, wd) in directions {
            let rao = table.rao(w, heading_rad + offset)?;
            h2 += wd * point_vertical_up_rao(&rao, point_m).norm_sqr();
        }
        let sw = weight * dw * h2 * density(w);
        m[0] += sw;
        m[1] += sw * w * w;
        m[2] += sw * w * w * w * w;
    }
    Ok(m)
}
