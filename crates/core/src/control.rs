//! The controller's seam: what it sees ([`Measurements`]), what the
//! operator asks for ([`OperatorReference`]), what it commands
//! ([`ActuatorCommand`]), and the [`Controller`] trait the engine calls once
//! per step.
//!
//! Sign conventions used throughout the crate:
//!
//! * Vertical quantities named `*_up_*` are positive **upwards** (NED `-z`).
//! * Payout is positive when wire is **paid out** (the payload goes down).
//! * With a rigid wire and no pendulum motion the payload's height is
//!   `payload_up = tip_up + secondary_offset_up - payout - const`, so when
//!   the crane tip goes up by `dz` the winch must pay out `dz` (eq. 4.1/4.2).
//! * Horizontal wire angles and tip commands are in the vessel's BODY axes:
//!   `x` forward, `y` starboard. A positive `wire_angle_x_rad` means the
//!   payload hangs forward (+x) of the crane tip.

/// The sensor readings handed to a controller at one instant.
///
/// These are the *measured* values (after the measurement layer's delay,
/// noise and filtering, crate control's `sensor`), never the simulator's truth,
/// although with ideal sensors they equal it exactly. The runner fills the
/// fields it can; each mode documents which fields it reads, the others may
/// stay zero.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurements {
    /// Crane-tip vertical position, m, positive up (e.g. NED `-z` of the tip
    /// from an MRU at the tip or from vessel motion plus lever arm).
    pub tip_up_m: f64,
    /// Crane-tip vertical velocity, m/s, positive up.
    pub tip_rate_up_m_s: f64,
    /// Crane-tip vertical acceleration, m/s^2, positive up.
    pub tip_accel_up_m_s2: f64,
    /// Heave of the vessel at its BODY origin, m, positive up (NED `-z` of
    /// the origin). Only the `heave-only` mode reads it.
    pub vessel_heave_up_m: f64,
    /// Heave rate of the vessel at its BODY origin, m/s, positive up.
    pub vessel_heave_rate_up_m_s: f64,
    /// Sea-surface elevation under the payload, m, positive up above the
    /// still water level (wave radar / altimeter).
    pub wave_up_m: f64,
    /// Rate of the sea-surface elevation under the payload, m/s, positive up.
    pub wave_rate_up_m_s: f64,
    /// Estimated depth of the payload's reference point (its centre) below
    /// the still water level, m, positive down (negative above the water).
    /// Argument of the depth decay `kappa` (eq. 4.5).
    pub payload_depth_m: f64,
    /// Estimated height of the payload's *bottom* above the local sea
    /// surface, m: positive when clear of the water, `-payload_height_m` or
    /// less when fully submerged. Argument of the blend factor `alpha`
    /// (eq. 4.9).
    pub payload_clearance_m: f64,
    /// Estimated height of the payload's bottom above the landing point on
    /// the receiving deck, m (deck mode); `<= 0` means contact.
    pub payload_above_deck_m: f64,
    /// Wire tension at the load cell, N (positive in tension).
    pub tension_n: f64,
    /// Drum payout from the encoder, m (positive paid out).
    pub payout_m: f64,
    /// Drum payout rate from the encoder, m/s (positive paying out).
    pub payout_rate_m_s: f64,
    /// Vertical position of the landing point on the receiving vessel's
    /// deck, m, positive up.
    pub deck_up_m: f64,
    /// Vertical velocity of the landing point, m/s, positive up.
    pub deck_rate_up_m_s: f64,
    /// Wire angle from the vertical in the BODY x-z plane, rad; positive
    /// when the payload hangs forward (+x BODY) of the tip.
    pub wire_angle_x_rad: f64,
    /// Wire angle from the vertical in the BODY y-z plane, rad; positive
    /// when the payload hangs to starboard (+y BODY) of the tip.
    pub wire_angle_y_rad: f64,
    /// Rate of `wire_angle_x_rad`, rad/s.
    pub wire_angle_rate_x_rad_s: f64,
    /// Rate of `wire_angle_y_rad`, rad/s.
    pub wire_angle_rate_y_rad_s: f64,
    /// Pendulum length from the tip sheave to the payload's centre, m.
    pub hanging_length_m: f64,
}

impl Measurements {
    /// Estimated vertical velocity of the payload, m/s, positive up, from a
    /// rigid wire: tip rate minus payout rate (ignores wire stretch and the
    /// pendulum's vertical motion).
    pub fn payload_rate_up_estimate_m_s(&self) -> f64 {
        self.tip_rate_up_m_s - self.payout_rate_m_s
    }
}

/// What the operator (or a higher-level planner) asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OperatorReference {
    /// Payout reference, m (positive paid out): where the winch would be with
    /// a motionless tip and a flat sea (`z*_m` of eq. 4.2).
    pub payout_m: f64,
    /// Payout-rate reference, m/s (positive paying out): `zdot*_m` of
    /// eq. 4.1. Should be the time derivative of `payout_m`.
    pub payout_rate_m_s: f64,
    /// Desired payload-bottom to sea-surface clearance, m, for the optional
    /// slow clearance trim of `wave-sync` and `blended` (ignored when `None`
    /// or when the trim gain is zero).
    pub clearance_m: Option<f64>,
}

/// What a controller commands at one instant.
///
/// The winch reference is a consistent position/velocity pair (the winch
/// crate's motor loop may use either or both, like the thesis's
/// `kv`, `kp` loop, eq. 5.3) plus the acceleration for feed-forward.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActuatorCommand {
    /// Winch payout position reference, m (positive paid out).
    pub payout_ref_m: f64,
    /// Winch payout-rate reference, m/s (positive paying out).
    pub payout_rate_ref_m_s: f64,
    /// Winch payout acceleration reference, m/s^2 (feed-forward).
    pub payout_accel_ref_m_s2: f64,
    /// Second actuator's reference (compensating cylinder, luffing boom,
    /// sub-A-frame), expressed as the **vertical tip offset** it must add,
    /// m, positive up; zero without a second actuator. The runner maps it to
    /// cylinder stroke or boom angle.
    pub secondary_offset_up_ref_m: f64,
    /// Rate of `secondary_offset_up_ref_m`, m/s, positive up.
    pub secondary_offset_up_rate_ref_m_s: f64,
    /// Horizontal crane-tip velocity command relative to the vessel, BODY x
    /// (forward), m/s, for active pendulum damping; zero when unused.
    pub tip_velocity_x_cmd_m_s: f64,
    /// Horizontal crane-tip velocity command relative to the vessel, BODY y
    /// (starboard), m/s.
    pub tip_velocity_y_cmd_m_s: f64,
    /// Horizontal tip offset from its nominal position, BODY x, m: the
    /// integral of `tip_velocity_x_cmd_m_s`.
    pub tip_offset_x_cmd_m: f64,
    /// Horizontal tip offset from its nominal position, BODY y, m.
    pub tip_offset_y_cmd_m: f64,
}

/// What a controller tells about its last step, for the recorded samples.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepReport {
    /// Wave-synchronisation weight `alpha kappa` of eq. 4.8 applied in the
    /// step, in [0, 1]: 1 = pure wave synchronisation, 0 = pure heave
    /// compensation or a mode that does not blend.
    pub blend_gain: f64,
}

/// A motion-compensation controller, called once per fixed step.
///
/// Time argument: `t_s` is the simulation time in seconds at the start of
/// the step, increasing by the step the controller was built for on every
/// call. `update` must not allocate.
pub trait Controller {
    /// What the controller reports at the end of a run (`()` if nothing).
    type Report: Clone + core::fmt::Debug;

    /// One control step at time `t_s` from the measurements `meas` and the
    /// operator's reference `op`.
    fn update(&mut self, t_s: f64, meas: &Measurements, op: &OperatorReference) -> ActuatorCommand;

    /// About the last step (default: no blending).
    fn step_report(&self) -> StepReport {
        StepReport::default()
    }

    /// The run so far.
    fn report(&self) -> Self::Report;

    /// The controller's name (a mode name for the stock one).
    fn mode_name(&self) -> &str;

    /// Whether the controller asks the engine to end the run after its
    /// last [`Controller::update`] (default: never). A controller that
    /// could not compute a command (one written in Python that raised an
    /// exception) returns `true`; the engine then stops with an error
    /// instead of applying that step's command.
    fn stop_requested(&self) -> bool {
        false
    }

    /// Whether [`Controller::update`] reads the wire's angles and their
    /// rates (`Measurements::wire_angle_*`), asked once before the run: for
    /// a controller that does not, the engine leaves them NaN and skips
    /// their trigonometry. Default: `true`.
    fn reads_wire_angles(&self) -> bool {
        true
    }
}
