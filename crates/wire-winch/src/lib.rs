//! `wire-winch`: the elastic wire, the winch (drum, motor, speed loop,
//! limits) and the payload hanging from the crane tip in 3-D.
//!
//! * [`wire`]: `k(l) = E A / l`, damping, no compression, static
//!   elongation, MBL and SWL (thesis 3.16-3.17).
//! * [`winch`]: drum inertia (the thesis's J = 15 700 kg m^2 is the
//!   drum's, docs/theory.md C10), motor speed loop (the thesis's
//!   kv = 25 000, kp = 15 and how they are read), limits on speed,
//!   acceleration, torque and power with saturation flags and counters.
//! * [`lift`]: the integrated system (payload position and velocity,
//!   payout and payout rate) as an `SVector<f64, 8>` for
//!   `liftsim_core::ode::rk4_step`, with hooks for the hydrodynamic force
//!   and added mass; the thesis's two-port 3.20-3.22 is its vertical
//!   special case.
//! * [`payload`]: the point-mass payload and its swing angles.
//! * [`config`]: `[wire]` and `[winch]` of a scenario, and the lift they
//!   make with the payload.
//! * [`compensator`], [`cylinder`], [`compensated`]: a passive or hybrid
//!   heave compensator in the load path (gas spring, damping, friction,
//!   end stops, active cylinder), its force law, and the lift with it.
//! * [`compensated_line`]: a crown-mounted compensator carrying the
//!   distributed wire.
//! * [`slack`]: slack detection and the snap load on re-tensioning.
//! * [`line`]: the distributed (lumped-mass) wire for deep water: nodes
//!   with mass, buoyancy, drag and added mass in a current, segments that
//!   never push, payout through nodes added and removed at the top, and
//!   the linearised axial and pendulum modes.
//!
//! Frame: NED (x north, y east, z down). Signs: payout and payout rate
//! positive paying out; motor force positive paying out.

pub mod compensated;
pub mod compensated_line;
pub mod compensator;
pub mod config;
pub mod cylinder;
pub mod error;
pub mod lift;
pub mod line;
pub mod payload;
pub mod slack;
pub mod winch;
pub mod wire;

pub use compensated::{COMPENSATED_STATES, CompensatedLift, CompensatedState};
pub use compensated_line::{CompensatedLine, CompensatedLineState};
pub use compensator::{CompensatorConfig, CompensatorMount, GasSpring};
pub use config::{WinchConfig, WireConfig, lift_system, line_lift};
pub use cylinder::Cylinder;
pub use error::Error;
pub use lift::{
    LIFT_STATES, LiftDynamics, LiftEnergy, LiftInput, LiftInputs, LiftOutputs, LiftState,
    LiftStateParts, LiftSystem, LinearModes,
};
pub use line::{LineLift, LineModes, LineSpec, LineState, ModeInput};
pub use payload::{PayloadSpec, SwingAngles, swing_angles, swing_in_ned};
pub use slack::{SlackMonitor, SnapEvent};
pub use winch::{
    DriveFlags, DriveLimits, DriveOutput, DrumSpec, SaturationCounters, SpeedLoop, Winch,
    WinchCommand, WinchSpec,
};
pub use wire::{Wire, WireDamping, WireSpec};
