//! The lift's seam: the wire, winch and payload system as the engine
//! integrates it ([`LiftModel`]), what it takes at each RK4 stage
//! ([`LiftInput`]) and what it gives for the measurements and records
//! ([`LiftOutputs`]).
//!
//! Frame: NED (x north, y east, z down). Signs: payout and payout rate
//! positive paying out; motor force positive paying out.

use crate::check::InvalidParameter;
use crate::frame::{Ned, Vec3};
use crate::ode::OdeState;

/// What the controller asks of the winch at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WinchCommand {
    /// Payout reference, m.
    pub payout_ref_m: f64,
    /// Payout rate feedforward, m/s (e.g. thesis eq. 4.1).
    pub payout_rate_ff_m_s: f64,
    /// Motor force feedforward at the drum rim, N, positive paying out,
    /// added to the speed loop's output before the limits (torque mode:
    /// set kv = kp = 0 and command the force directly, e.g. for tension
    /// control).
    pub motor_force_ff_n: f64,
    /// Brake engaged: the drum is held (`l_dot` is frozen; set the rate
    /// state to 0 when engaging the brake).
    pub brake: bool,
}

/// Which limits acted during one drive evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DriveFlags {
    /// The rate reference was clamped to the speed limit.
    pub speed_ref_limited: bool,
    /// The speed guard stopped acceleration beyond the speed limit.
    pub speed_limited: bool,
    /// The acceleration limit clamped the motor force.
    pub accel_limited: bool,
    /// The torque limit clamped the motor force.
    pub torque_limited: bool,
    /// The power limit clamped the motor force.
    pub power_limited: bool,
    /// The reference was stopped at the drum's capacity or minimum payout.
    pub payout_end_limited: bool,
}

impl DriveFlags {
    /// Whether any limit acted.
    pub fn any(&self) -> bool {
        self.speed_ref_limited
            || self.speed_limited
            || self.accel_limited
            || self.torque_limited
            || self.power_limited
            || self.payout_end_limited
    }
}

/// The drive's response at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DriveOutput {
    /// Payout rate reference after limits, m/s.
    pub rate_ref_m_s: f64,
    /// Motor force at the drum rim, N, positive paying out.
    pub motor_force_n: f64,
    /// Motor torque, N m, positive paying out.
    pub torque_n_m: f64,
    /// Motor power `F_m l_dot`, W (negative: braking).
    pub power_w: f64,
    /// Resulting payout acceleration, m/s^2.
    pub payout_accel_m_s2: f64,
    /// Which limits acted.
    pub flags: DriveFlags,
}

/// Swing of the wire from the vertical (crate wire-winch's `payload`
/// module): the payload's offset from the tip resolved along a reference
/// heading, and its angles from the vertical, computed when asked for
/// (each an `atan2`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SwingAngles {
    /// Payload less tip along the reference heading, m.
    pub inline_m: f64,
    /// Payload less tip to the right of the heading, m.
    pub cross_m: f64,
    /// Payload less tip, down, m (> 0 with the payload below the tip).
    pub down_m: f64,
}

impl SwingAngles {
    /// In-line swing (along the reference heading), rad.
    pub fn inline_rad(&self) -> f64 {
        self.inline_m.atan2(self.down_m)
    }

    /// Cross swing (to the right of the heading), rad.
    pub fn cross_rad(&self) -> f64 {
        self.cross_m.atan2(self.down_m)
    }

    /// Total angle from the vertical, rad (>= 0).
    pub fn total_rad(&self) -> f64 {
        self.inline_m.hypot(self.cross_m).atan2(self.down_m)
    }
}

/// Everything outside the wire-winch-payload system at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LiftInput {
    /// Crane-tip (sheave) NED position, m.
    pub tip_position_m: Vec3<Ned>,
    /// Crane-tip NED velocity, m/s.
    pub tip_velocity_m_s: Vec3<Ned>,
    /// External force on the payload besides gravity and the wire, N, NED
    /// (hydrodynamics).
    pub external_force_n: Vec3<Ned>,
    /// Added mass for vertical (NED z) acceleration, kg (>= 0).
    pub added_mass_vertical_kg: f64,
    /// Added mass for horizontal acceleration, kg (>= 0).
    pub added_mass_horizontal_kg: f64,
    /// The winch command.
    pub winch: WinchCommand,
    /// Commanded offset of an active element in the load path (a hybrid
    /// compensator's cylinder), m, positive lengthening the load path
    /// (lowering the payload); 0 without one.
    pub load_path_offset_m: f64,
    /// Its rate, m/s.
    pub load_path_offset_rate_m_s: f64,
    /// Submerged part of the payload's volume, in [0, 1].
    pub payload_submerged_fraction: f64,
}

/// A compensator's state and power at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CompensatorOutputs {
    /// Stroke (extension under load), m; outside `[0, stroke]` on a stop.
    pub stroke_m: f64,
    /// Stroke rate, m/s (positive extending).
    pub stroke_rate_m_s: f64,
    /// Gas pressure, Pa.
    pub gas_pressure_pa: f64,
    /// Force the compensator transmits, N (positive in tension).
    pub force_n: f64,
    /// Power dissipated by its damping, friction and stops, W (>= 0).
    pub dissipated_power_w: f64,
    /// Force of the active cylinder of a hybrid, N (0 when passive).
    pub active_force_n: f64,
    /// Power of the active cylinder, W (`force x stroke rate`, positive
    /// delivered to the load).
    pub active_power_w: f64,
    /// Whether an end stop is in contact.
    pub on_stop: bool,
    /// Whether it has an active cylinder (a hybrid).
    pub active: bool,
}

/// Everything an output row needs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LiftOutputs {
    /// Wire tension at the payload, N (>= 0).
    pub tension_n: f64,
    /// Wire pull on the drum, N.
    pub wire_force_on_drum_n: f64,
    /// Stretch `e`, m (negative: slack).
    pub stretch_m: f64,
    /// Stretch rate, m/s.
    pub stretch_rate_m_s: f64,
    /// Stiffness `E A / l`, N/m.
    pub stiffness_n_m: f64,
    /// Whether the wire is slack (tension 0).
    pub slack: bool,
    /// Whether the tension exceeds the wire's safe working load.
    pub swl_exceeded: bool,
    /// Whether the tension exceeds the wire's minimum breaking load (the
    /// model does not break the wire; the runner decides what to do).
    pub mbl_exceeded: bool,
    /// Tip-to-payload distance, m.
    pub hanging_length_m: f64,
    /// Payload NED acceleration, m/s^2.
    pub payload_accel_m_s2: Vec3<Ned>,
    /// Swing in NED (heading 0: inline = north, cross = east); use crate
    /// wire-winch's `swing_angles` with the vessel's yaw for vessel axes.
    pub swing: SwingAngles,
    /// The drive's force, torque, power and saturation flags.
    pub drive: DriveOutput,
    /// The compensator in the load path, if any.
    pub compensator: Option<CompensatorOutputs>,
    /// Wire tension at the crane tip, N, where it differs from the
    /// tension at the payload (a wire with mass); `None` for a massless
    /// wire.
    pub top_tension_n: Option<f64>,
}

/// A wire-winch-payload system the engine integrates: its state, its
/// derivative at each RK4 stage, its outputs, and the statics and modes
/// the engine needs to start a run and to check the time step.
///
/// The payload is a point at the end of the wire (its geometric centre);
/// the state may hold more (wire nodes, the drum, a compensator).
pub trait LiftModel {
    /// The integrated state.
    type State: OdeState;

    /// Payload mass in air, kg.
    fn mass_kg(&self) -> f64;

    /// Gravity, m/s^2.
    fn gravity_m_s2(&self) -> f64;

    /// Mass the winch motor accelerates per m/s^2 of payout (the drum's
    /// `J / r^2`), kg: the engine's velocity feed-forward force.
    fn winch_inertia_kg(&self) -> f64;

    /// The payout (unstretched wire off the drum), m, at which the payload
    /// hangs at rest `hanging_length_m` below the tip in air.
    fn payout_for_hanging_length_m(&self, hanging_length_m: f64) -> f64;

    /// The fastest linear mode at payout `payout_m`, rad/s, that the time
    /// step must resolve (RK4's accuracy: the engine asks `omega dt <=
    /// 0.5`).
    fn fastest_mode_rad_s(&self, payout_m: f64) -> f64;

    /// The fastest mode at payout `payout_m` that the model damps
    /// critically, rad/s (a distributed wire's discretisation modes): the
    /// time step must keep RK4 stable on it (`omega dt <= 2`), not resolve
    /// it. Default 0: none.
    fn damped_mode_rad_s(&self, payout_m: f64) -> f64 {
        let _ = payout_m;
        0.0
    }

    /// A discrete change of the state between two steps (a distributed
    /// wire adds or removes a node at the top as the winch pays out or
    /// hauls in), made by the engine after every step with the crane tip
    /// then at `tip_position_m` (NED, m) moving at `tip_velocity_m_s`
    /// (m/s). Default: none.
    fn between_steps(
        &self,
        x: &mut Self::State,
        tip_position_m: Vec3<Ned>,
        tip_velocity_m_s: Vec3<Ned>,
    ) {
        let _ = (x, tip_position_m, tip_velocity_m_s);
    }

    /// The wire's tension profile at state `x`: for each segment from the
    /// payload up, its tension (N) and the depth of its midpoint (m, NED
    /// z), written into `out` as far as it reaches; returns how many were
    /// written. Default: the single segment at the tension of
    /// [`Self::outputs`].
    fn tension_profile(&self, x: &Self::State, input: &LiftInput, out: &mut [[f64; 2]]) -> usize {
        let Some(first) = out.first_mut() else {
            return 0;
        };
        let p = self.payload_position_m(x);
        *first = [
            self.outputs(x, input).tension_n,
            0.5 * (p.z() + input.tip_position_m.z()),
        ];
        1
    }

    /// The most segments [`Self::tension_profile`] can write (the room a
    /// caller sizes its buffer for once). Default 1.
    fn max_segments(&self) -> usize {
        1
    }

    /// The payload hanging at rest below the tip at `tip_position_m` with
    /// payout `payout_m` under gravity and a static external force
    /// `static_force_n` (NED).
    fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<Self::State, InvalidParameter>;

    /// Sets the payload's velocity (NED, m/s) and the payout rate (m/s) of
    /// state `x`, everything else at rest relative to them.
    fn set_velocities(&self, x: &mut Self::State, payload_m_s: Vec3<Ned>, payout_rate_m_s: f64);

    /// The payload's position, m, NED.
    fn payload_position_m(&self, x: &Self::State) -> Vec3<Ned>;

    /// The payload's velocity, m/s, NED.
    fn payload_velocity_m_s(&self, x: &Self::State) -> Vec3<Ned>;

    /// `[payout, payout rate]`, m and m/s.
    fn payout(&self, x: &Self::State) -> [f64; 2];

    /// The state derivative into `dx` (no allocation).
    fn derivative(&self, x: &Self::State, input: &LiftInput, dx: &mut Self::State);

    /// The outputs at state `x` (consistent with the derivative).
    fn outputs(&self, x: &Self::State, input: &LiftInput) -> LiftOutputs;

    /// The wire's tension at the payload, N: [`Self::outputs`]'
    /// `tension_n`, which depends on the state, the crane tip, the winch
    /// command and the load-path offset of `input`, not on its
    /// hydrodynamic fields (external force, added masses, submerged
    /// fraction), which may be left at their defaults. The default
    /// evaluates the outputs; a model may compute the tension alone (the
    /// engine measures it every step before the controller acts).
    fn payload_tension_n(&self, x: &Self::State, input: &LiftInput) -> f64 {
        self.outputs(x, input).tension_n
    }

    /// How much further below the crane tip the payload hangs at state
    /// `x` under the static load `load_n()` (N: its weight less its
    /// buoyancy; a closure, evaluated only by a load path that needs it)
    /// than under its weight in air, m: a compensator's change of static
    /// stroke (with its re-balancing at `x`). The engine's operator pays
    /// out by the payload's depth, so the plan's payout takes it off.
    /// `None` (default): the load path's length does not depend on the
    /// load beyond the wire's stretch, which the plan leaves to the winch.
    fn static_extension_change_m(&self, x: &Self::State, load_n: &dyn Fn() -> f64) -> Option<f64> {
        let _ = (x, load_n);
        None
    }

    /// Whether the load path holds an active element that takes
    /// [`LiftInput::load_path_offset_m`] (then the engine sends the
    /// controller's second-actuator command there instead of moving the
    /// crane tip). Default: none.
    fn has_active_element(&self) -> bool {
        false
    }
}
