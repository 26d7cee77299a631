//! Crane-tip position, velocity and acceleration in NED (thesis eq.
//! 3.4-3.13, corrected).
//!
//! With `p_o` the NED position of the BODY origin, `R = R_b^n(Theta)`, BODY
//! velocities `v_o = [u, v, w]`, `omega = [p, q, r]`, their BODY-frame
//! derivatives `v_o_dot`, `omega_dot` (Fossen's nu_dot), and the tip's BODY
//! position `r` with its BODY-frame time derivatives `r_dot`, `r_ddot`
//! (from crane joint motion):
//!
//! ```text
//! p_tip     = p_o + R r                                               (3.7-3.8)
//! p_tip_dot = R [ v_o + S(omega) r + r_dot ]                          (3.10 corrected)
//! p_tip_ddot= R [ v_o_dot + S(omega) v_o + (S(omega_dot) + S(omega)^2) r
//!                 + 2 S(omega) r_dot + r_ddot ]                       (3.13 corrected)
//! ```
//!
//! Corrections to the thesis: eq. 3.10 omits `r_dot` although the text says
//! the tip moves relative to the base; eq. 3.12-3.13 differentiate
//! `R (omega x r)` but miss the second Coriolis term (`R S(omega) r_dot`
//! from differentiating `R r_dot`, hence the factor 2) and `R r_ddot`. With
//! a fixed tip (`r_dot = r_ddot = 0`) both reduce to the thesis's
//! expressions. The rotation is [`Rotation::from_euler_zyx`] of
//! `liftsim-core` (R = Rz Ry Rx, with the thesis's eq. 3.5 typos fixed).
//!
//! The vessel's linear velocity is taken from `VesselState::linear_velocity_m_s`
//! and `linear_accel_m_s2` (nu, nu_dot in BODY), the angular ones from
//! `angular_velocity_rad_s` and `angular_accel_rad_s2`; the NED rate fields
//! of [`VesselState`] are not used.

use liftsim_core::frame::skew;
use liftsim_core::motion::PointMotion;
use liftsim_core::vessel::VesselState;
use liftsim_core::{Body, Ned, Rotation, Vec3};

/// The tip relative to the vessel: BODY position and its BODY-frame time
/// derivatives (as seen by an observer on the vessel).
pub type TipBodyMotion = PointMotion<Body>;

/// The tip's inertial motion, NED.
pub type TipMotionNed = PointMotion<Ned>;

/// The tip's NED position, velocity and acceleration from the vessel state
/// and the tip's BODY motion (corrected thesis eq. 3.8, 3.10, 3.13).
/// No allocation, no trigonometry beyond the rotation matrix.
pub fn tip_motion_ned(vessel: &VesselState, tip: &TipBodyMotion) -> TipMotionNed {
    tip_motion_ned_with_rotation(vessel, &vessel.body_to_ned(), tip)
}

/// As [`tip_motion_ned`] with the rotation already computed (the runner
/// may share one rotation between several points).
pub fn tip_motion_ned_with_rotation(
    vessel: &VesselState,
    rot: &Rotation<Body, Ned>,
    tip: &TipBodyMotion,
) -> TipMotionNed {
    let r = tip.position_m.v;
    let r_dot = tip.velocity_m_s.v;
    let r_ddot = tip.accel_m_s2.v;
    let v_o = vessel.linear_velocity_m_s.v;
    let v_o_dot = vessel.linear_accel_m_s2.v;
    let s_w = skew(&vessel.angular_velocity_rad_s.v);
    let s_wd = skew(&vessel.angular_accel_rad_s2.v);
    let vel_body = v_o + s_w * r + r_dot;
    let acc_body = v_o_dot + s_w * v_o + (s_wd + s_w * s_w) * r + 2.0 * (s_w * r_dot) + r_ddot;
    TipMotionNed {
        position_m: vessel.position_m + rot.apply(tip.position_m),
        velocity_m_s: Vec3::from_vector(rot.m * vel_body),
        accel_m_s2: Vec3::from_vector(rot.m * acc_body),
    }
}

/// A crane whose joints are held at their set points: the tip's BODY
/// motion is fixed, displaced by the controller's offsets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldCrane {
    /// The tip relative to the vessel.
    pub tip: TipBodyMotion,
}

impl liftsim_core::motion::CraneModel for HeldCrane {
    fn tip_motion(
        &self,
        t_s: f64,
        vessel: &VesselState,
        offset: &liftsim_core::motion::TipOffset,
    ) -> TipMotionNed {
        self.tip_motion_rotated(t_s, vessel, &vessel.body_to_ned(), offset)
    }

    fn tip_motion_rotated(
        &self,
        _t_s: f64,
        vessel: &VesselState,
        body_to_ned: &Rotation<Body, Ned>,
        offset: &liftsim_core::motion::TipOffset,
    ) -> TipMotionNed {
        let mut body = self.tip;
        body.position_m += offset.position_m;
        body.velocity_m_s += offset.velocity_m_s;
        tip_motion_ned_with_rotation(vessel, body_to_ned, &body)
    }
}
