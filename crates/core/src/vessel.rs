//! The 6-DOF vessel state and the [`VesselMotion`] trait.
//!
//! Fossen's notation: `eta = [x, y, z, phi, theta, psi]` is the NED position
//! of the BODY origin and the zyx Euler angles; `nu = [u, v, w, p, q, r]` the
//! BODY-frame linear and angular velocities; `nu_dot` their time derivative.
//!
//! [`VesselState::from_eta`] gives `nu` and `nu_dot` from `eta` and its
//! first two time derivatives, Fossen (2011) eq. 2.40: `p_dot = R(Theta)
//! v`, `Theta_dot = T(Theta) w`, hence `v = R^T p_dot`, `w = T^-1
//! Theta_dot` with
//!
//! ```text
//! T^-1 = [ 1      0        -s(theta)       ]
//!        [ 0   c(phi)   c(theta) s(phi)    ]
//!        [ 0  -s(phi)   c(theta) c(phi)    ]
//! ```
//!
//! and, differentiating exactly (so `nu_dot` is the derivative of `nu`),
//! `v_dot = R^T p_ddot - w x v` (from `R_dot = R S(w)`), and
//! `w_dot = T^-1 Theta_ddot + d(T^-1)/dt Theta_dot`.

use crate::check::InvalidParameter;
use crate::frame::{Body, Ned, Rotation, Vec3};
use crate::phasor::PhasorClock;
use nalgebra::{Matrix3, Vector3};

/// Position, attitude and their rates of one vessel at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VesselState {
    /// NED position of the BODY origin, m.
    pub position_m: Vec3<Ned>,
    /// Euler angles `[phi, theta, psi]` (roll, pitch, yaw), rad.
    pub euler_rad: [f64; 3],
    /// d/dt of `position_m`, m/s, NED.
    pub position_rate_m_s: Vec3<Ned>,
    /// d/dt of `euler_rad`, rad/s.
    pub euler_rate_rad_s: [f64; 3],
    /// d2/dt2 of `position_m`, m/s^2, NED.
    pub position_accel_m_s2: Vec3<Ned>,
    /// d2/dt2 of `euler_rad`, rad/s^2.
    pub euler_accel_rad_s2: [f64; 3],
    /// BODY linear velocity `[u, v, w]`, m/s.
    pub linear_velocity_m_s: Vec3<Body>,
    /// BODY angular velocity `[p, q, r]`, rad/s.
    pub angular_velocity_rad_s: Vec3<Body>,
    /// d/dt of the BODY linear velocity, m/s^2 (BODY components).
    pub linear_accel_m_s2: Vec3<Body>,
    /// d/dt of the BODY angular velocity, rad/s^2 (BODY components).
    pub angular_accel_rad_s2: Vec3<Body>,
}

impl VesselState {
    /// A state that is NaN everywhere (what no computation may use shows
    /// up as NaN).
    pub fn nan() -> Self {
        let n = Vec3::new(f64::NAN, f64::NAN, f64::NAN);
        let a = [f64::NAN; 3];
        Self {
            position_m: n,
            euler_rad: a,
            position_rate_m_s: n,
            euler_rate_rad_s: a,
            position_accel_m_s2: n,
            euler_accel_rad_s2: a,
            linear_velocity_m_s: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
            angular_velocity_rad_s: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
            linear_accel_m_s2: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
            angular_accel_rad_s2: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
        }
    }

    /// The full state from `eta = [x, y, z, phi, theta, psi]` (NED m, rad)
    /// and its first and second time derivatives (module documentation).
    pub fn from_eta(eta: &[f64; 6], eta_dot: &[f64; 6], eta_ddot: &[f64; 6]) -> Self {
        Self::from_eta_rotated(eta, eta_dot, eta_ddot).0
    }

    /// As [`Self::from_eta`], with the state's [`Self::body_to_ned`] (the
    /// rotation it computes on the way).
    pub fn from_eta_rotated(
        eta: &[f64; 6],
        eta_dot: &[f64; 6],
        eta_ddot: &[f64; 6],
    ) -> (Self, Rotation<Body, Ned>) {
        let (phi, theta, psi) = (eta[3], eta[4], eta[5]);
        let (dphi, dtheta) = (eta_dot[3], eta_dot[4]);
        let (sphi, cphi) = phi.sin_cos();
        let (sth, cth) = theta.sin_cos();
        let rotation = Rotation::<Body, Ned>::from_euler_zyx(phi, theta, psi);
        let rt = rotation.m.transpose();
        #[rustfmt::skip]
        let t_inv = Matrix3::new(
            1.0, 0.0, -sth,
            0.0, cphi, cth * sphi,
            0.0, -sphi, cth * cphi,
        );
        // d/dt of T^-1.
        #[rustfmt::skip]
        let t_inv_dot = Matrix3::new(
            0.0, 0.0, -cth * dtheta,
            0.0, -sphi * dphi, -sth * dtheta * sphi + cth * cphi * dphi,
            0.0, -cphi * dphi, -sth * dtheta * cphi - cth * sphi * dphi,
        );
        let p_dot = Vector3::new(eta_dot[0], eta_dot[1], eta_dot[2]);
        let p_ddot = Vector3::new(eta_ddot[0], eta_ddot[1], eta_ddot[2]);
        let th_dot = Vector3::new(eta_dot[3], eta_dot[4], eta_dot[5]);
        let th_ddot = Vector3::new(eta_ddot[3], eta_ddot[4], eta_ddot[5]);
        let v = rt * p_dot;
        let w = t_inv * th_dot;
        let v_dot = rt * p_ddot - w.cross(&v);
        let w_dot = t_inv * th_ddot + t_inv_dot * th_dot;
        let state = Self {
            position_m: Vec3::new(eta[0], eta[1], eta[2]),
            euler_rad: [phi, theta, psi],
            position_rate_m_s: Vec3::from_vector(p_dot),
            euler_rate_rad_s: [eta_dot[3], eta_dot[4], eta_dot[5]],
            position_accel_m_s2: Vec3::from_vector(p_ddot),
            euler_accel_rad_s2: [eta_ddot[3], eta_ddot[4], eta_ddot[5]],
            linear_velocity_m_s: Vec3::from_vector(v),
            angular_velocity_rad_s: Vec3::from_vector(w),
            linear_accel_m_s2: Vec3::from_vector(v_dot),
            angular_accel_rad_s2: Vec3::from_vector(w_dot),
        };
        (state, rotation)
    }

    /// `[eta, eta_dot, eta_ddot]` (NED m and rad, their rates and
    /// accelerations): what [`Self::from_eta`] takes.
    pub fn eta(&self) -> [[f64; 6]; 3] {
        let six = |p: &Vec3<Ned>, e: &[f64; 3]| [p.x(), p.y(), p.z(), e[0], e[1], e[2]];
        [
            six(&self.position_m, &self.euler_rad),
            six(&self.position_rate_m_s, &self.euler_rate_rad_s),
            six(&self.position_accel_m_s2, &self.euler_accel_rad_s2),
        ]
    }

    /// The rotation BODY -> NED of the current attitude (zyx Euler angles).
    pub fn body_to_ned(&self) -> Rotation<Body, Ned> {
        let [phi, theta, psi] = self.euler_rad;
        Rotation::from_euler_zyx(phi, theta, psi)
    }
}

/// Anything that gives a vessel's state as a function of time: the
/// engine's vessel seam.
///
/// Time argument: `t_s` is seconds since the start of the wave realisation
/// driving the vessel. Implementations are pure in `t_s`.
pub trait VesselMotion {
    /// The vessel state at time `t_s`.
    fn state_at(&self, t_s: f64) -> VesselState;

    /// The state at the time of the engine's `clock` (`clock.time_s()`);
    /// a vessel moving in the clock's harmonics overrides it to use the
    /// clock's phasors instead of trigonometry. Default: [`Self::state_at`].
    fn state_on(&self, clock: &PhasorClock) -> VesselState {
        self.state_at(clock.time_s())
    }

    /// Checks that [`Self::state_on`] can use `clock` (e.g. that it rotates
    /// the vessel's own frequencies). Default: any clock.
    fn check_clock(&self, clock: &PhasorClock) -> Result<(), InvalidParameter> {
        let _ = clock;
        Ok(())
    }

    /// The vessel at rest at its mean position (its heading, level).
    fn at_rest(&self) -> VesselState;
}
