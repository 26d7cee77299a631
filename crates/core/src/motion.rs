//! The motion of a point: position, velocity and acceleration in one
//! frame, and the crane's seam ([`CraneModel`]).

use crate::frame::{Body, Frame, Ned, Rotation, Vec3};
use crate::vessel::VesselState;

/// Position, velocity and acceleration of a point, components in frame
/// `F`. For a point given relative to the vessel (`F = Body`) the rates are
/// BODY-frame time derivatives, as seen by an observer on the vessel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointMotion<F: Frame> {
    /// Position, m.
    pub position_m: Vec3<F>,
    /// Velocity, m/s.
    pub velocity_m_s: Vec3<F>,
    /// Acceleration, m/s^2.
    pub accel_m_s2: Vec3<F>,
}

impl<F: Frame> PointMotion<F> {
    /// A point at rest at `position_m`.
    pub fn fixed(position_m: Vec3<F>) -> Self {
        Self {
            position_m,
            ..Self::default()
        }
    }
}

/// Displacement of the crane tip from its nominal position commanded by the
/// controller (second actuator, pendulum damper) or moved by a running
/// wheel, BODY, held as a constant velocity over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipOffset {
    /// Offset, m, BODY.
    pub position_m: Vec3<Body>,
    /// Its rate, m/s, BODY.
    pub velocity_m_s: Vec3<Body>,
}

/// A crane on the vessel: where the wire leaves it.
pub trait CraneModel {
    /// The tip's (sheave's) motion in NED at time `t_s` (s since the start
    /// of the run) for the vessel in state `vessel`, the tip displaced from
    /// its nominal position by `offset`.
    fn tip_motion(&self, t_s: f64, vessel: &VesselState, offset: &TipOffset) -> PointMotion<Ned>;

    /// As [`Self::tip_motion`], given the vessel's BODY -> NED rotation
    /// `body_to_ned` (`vessel.body_to_ned()`, which the engine computes
    /// once per step for all its users). Default: [`Self::tip_motion`].
    fn tip_motion_rotated(
        &self,
        t_s: f64,
        vessel: &VesselState,
        body_to_ned: &Rotation<Body, Ned>,
        offset: &TipOffset,
    ) -> PointMotion<Ned> {
        let _ = body_to_ned;
        self.tip_motion(t_s, vessel, offset)
    }
}
