//! The RK4 midpoint's prescribed inputs, interpolated from the two ends of
//! the step instead of evaluated.
//!
//! The sea at the payload comes from its own grid's interpolant at the
//! step's middle ([`super::sea_grid`]); the crane tip and the deck are
//! interpolated from the step's ends as follows.
//!
//! Every prescribed input (crane tip, deck) is a smooth
//! function of time within a step, and its value, first and second
//! derivative are known at both ends of the step (the full-step instants
//! compute them anyway, for the controller and the next step's first
//! stage). The quintic Hermite interpolant through these six numbers is
//! exact for polynomials up to degree 5; at the midpoint its value is
//!
//! `f(h/2) = (f0 + f1)/2 + 5h/32 (f0' - f1') + h^2/64 (f0'' + f1'')`
//!
//! and its derivative
//!
//! `f'(h/2) = 15/(8h) (f1 - f0) - 7/16 (f0' + f1') + h/32 (f1'' - f0'')`,
//!
//! with errors `O(h^6)` (the value) and `O(h^7)` (the derivative: the
//! error term's weight `(t - t0)^3 (t - t1)^3` has zero slope at the
//! midpoint). For the 0.01 s step and the wave band below 5 rad/s that is
//! below 1e-10 of the signal, far below RK4's own `O(h^5)` local error, so
//! the integrator keeps its fourth order (the convergence test in
//! the engine's tests check it against the evaluated midpoint). The
//! midpoint then costs a few dozen multiply-adds instead of the vessel's
//! six DOF sums, the fused wave pass and a half-step advance of the phasor
//! clock.
//!
//! What no stage uses (the vessel state, the tip's, the deck's and the
//! surface's accelerations, the water's jerk) is NaN at the midpoint, so
//! that a misuse shows.

use crane_kinematics::TipMotionNed;
use liftsim_core::vessel::VesselState;
use liftsim_core::wave::{SeaKinematics, SurfaceKinematics};
use liftsim_core::{Ned, Rotation, Vec3};
use nalgebra::Matrix3;

use super::prescribed::Instant;

/// Value and derivative at the midpoint of `[0, h]` of the quintic Hermite
/// interpolant of `(f, f', f'')` given at both ends.
#[inline]
pub fn quintic_midpoint(f0: [f64; 3], f1: [f64; 3], h: f64) -> (f64, f64) {
    let value = 0.5 * (f0[0] + f1[0])
        + (5.0 / 32.0) * h * (f0[1] - f1[1])
        + (h * h / 64.0) * (f0[2] + f1[2]);
    let rate = (15.0 / 8.0) * (f1[0] - f0[0]) / h - (7.0 / 16.0) * (f0[1] + f1[1])
        + (h / 32.0) * (f1[2] - f0[2]);
    (value, rate)
}

/// [`quintic_midpoint`] per component of NED vectors: value, rate.
#[inline]
fn quintic_midpoint_vec(f0: [Vec3<Ned>; 3], f1: [Vec3<Ned>; 3], h: f64) -> (Vec3<Ned>, Vec3<Ned>) {
    let c = |g: fn(&Vec3<Ned>) -> f64| {
        quintic_midpoint(
            [g(&f0[0]), g(&f0[1]), g(&f0[2])],
            [g(&f1[0]), g(&f1[1]), g(&f1[2])],
            h,
        )
    };
    let (x, y, z) = (c(|v| v.x()), c(|v| v.y()), c(|v| v.z()));
    (Vec3::new(x.0, y.0, z.0), Vec3::new(x.1, y.1, z.1))
}

/// A NaN vector (what no stage reads).
fn nan3() -> Vec3<Ned> {
    Vec3::new(f64::NAN, f64::NAN, f64::NAN)
}

/// A point's motion at the midpoint: position and velocity interpolated,
/// acceleration NaN.
fn point_midpoint(a: &TipMotionNed, b: &TipMotionNed, h: f64) -> TipMotionNed {
    let (position_m, velocity_m_s) = quintic_midpoint_vec(
        [a.position_m, a.velocity_m_s, a.accel_m_s2],
        [b.position_m, b.velocity_m_s, b.accel_m_s2],
        h,
    );
    TipMotionNed {
        position_m,
        velocity_m_s,
        accel_m_s2: nan3(),
    }
}

/// The prescribed inputs at the midpoint of the step of length `h_s` from
/// instant `a` to instant `b` (same tip-offset law), the tip and deck by
/// quintic Hermite interpolation, the sea `sea` as given. Fields no RK4
/// stage reads are NaN.
pub fn midpoint(a: &Instant, b: &Instant, h_s: f64, sea: SeaKinematics) -> Instant {
    Instant {
        t_s: a.t_s + 0.5 * h_s,
        vessel: VesselState::nan(),
        vessel_body_to_ned: Rotation::from_matrix_unchecked(Matrix3::from_element(f64::NAN)),
        tip: point_midpoint(&a.tip, &b.tip, h_s),
        surface: SurfaceKinematics {
            accel_up_m_s2: f64::NAN,
            ..sea.surface
        },
        water: sea.water,
        water_jerk_m_s3: nan3(),
        deck: match (&a.deck, &b.deck) {
            (Some(p), Some(q)) => Some(point_midpoint(p, q, h_s)),
            _ => None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value is exact for every polynomial up to degree 5 and the
    /// derivative up to degree 6 (the error term's weight
    /// `(t - t0)^3 (t - t1)^3` has zero slope at the midpoint); not beyond.
    #[test]
    fn quintic_midpoint_is_exact_to_degree_five_and_six() {
        let h = 0.7;
        for p in 0..=7_i32 {
            let f = |t: f64| t.powi(p);
            let d = |t: f64| {
                if p >= 1 {
                    f64::from(p) * t.powi(p - 1)
                } else {
                    0.0
                }
            };
            let dd = |t: f64| {
                if p >= 2 {
                    f64::from(p * (p - 1)) * t.powi(p - 2)
                } else {
                    0.0
                }
            };
            let (t0, t1) = (0.3, 0.3 + h);
            let (v, r) = quintic_midpoint([f(t0), d(t0), dd(t0)], [f(t1), d(t1), dd(t1)], h);
            let tm = t0 + 0.5 * h;
            let (ev, er) = ((v - f(tm)).abs(), (r - d(tm)).abs());
            assert_eq!(ev < 1e-13, p <= 5, "degree {p}: value error {ev:e}");
            assert_eq!(er < 1e-12, p <= 6, "degree {p}: rate error {er:e}");
        }
    }
}
