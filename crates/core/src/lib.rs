//! `liftsim-core`: the small bottom crate every liftsim crate shares.
//!
//! It holds only what two or more subsystem crates must agree on:
//!
//! * [`frame`]: the NED and BODY frames as types ([`frame::Vec3<Ned>`] is not a
//!   [`frame::Vec3<Body>`]), and the zyx Euler rotation BODY -> NED.
//! * [`wave`]: one harmonic wave component, the [`wave::WaveField`] trait and
//!   the kinematics it returns.
//! * [`vessel`]: the 6-DOF vessel state (eta, nu, nu_dot) and the
//!   [`vessel::VesselMotion`] trait.
//! * [`phasor`]: the rotating-phasor bank that makes per-step evaluation of
//!   N harmonic components cost O(N) with no trigonometric call.
//! * [`ode`]: the fixed-step classical Runge-Kutta stepper.
//! * [`simd`]: runtime dispatch of hot loops to the CPU's widest SIMD
//!   instruction set, bitwise the same results on each.
//! * [`current`]: a steady current against depth, as a sampled table.
//!
//! And the seams the engine composes the subsystems through, each a trait
//! with the types it exchanges (docs/ARCHITECTURE.md lists who implements
//! them):
//!
//! * [`wave::SeaModel`]: the sea at a moving point, on the shared clock;
//! * [`vessel::VesselMotion`]: a vessel's 6-DOF state at a time;
//! * [`motion::CraneModel`]: the crane tip's motion from the vessel's state;
//! * [`lift::LiftModel`]: the wire, winch and payload dynamics;
//! * [`hydro::HydroForceModel`]: the hydrodynamic force on the payload;
//! * [`control::Controller`]: the motion-compensation controller.
//! * [`check`]: parameter validation returning [`check::InvalidParameter`].
//! * [`consts`]: physical constants in SI units.
//! * [`thesis`]: the numbers of the 2008 thesis's reference lift.
//!
//! Conventions (all crates): SI units; NED frame x north, y east, z down,
//! origin at the still water level; BODY frame x forward, y starboard,
//! z down (Fossen / SNAME). Quantities named `*_up_*` are positive upwards.

pub mod check;
pub mod consts;
pub mod control;
pub mod current;
pub mod frame;
pub mod hydro;
pub mod lift;
pub mod motion;
pub mod ode;
pub mod phasor;
pub mod simd;
pub mod thesis;
pub mod vessel;
pub mod wave;

pub use check::InvalidParameter;
pub use frame::{Body, Frame, Ned, Rotation, Vec3};
