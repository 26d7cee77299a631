//! [`EngineSetup`]: the models the engine composes, chosen by a [`Models`]
//! type, and the checks made before the first step.

use control::StockController;
use control::running_wheel::RailWheel;
use control::sensor::SensorSuite;
use crane_kinematics::HeldCrane;
use hydro::HydroModel;
use liftsim_core::control::Controller;
use liftsim_core::current::CurrentProfile;
use liftsim_core::hydro::HydroForceModel;
use liftsim_core::lift::LiftModel;
use liftsim_core::motion::CraneModel;
use liftsim_core::vessel::VesselMotion;
use liftsim_core::wave::SeaModel;
use liftsim_core::{Body, InvalidParameter, Vec3};
use vessel_rao::RaoVessel;
use waves::WaveRealisation;
use wire_winch::LiftSystem;

use crate::reference::ReferencePath;
use crate::seabed::Seabed;

/// Default largest `omega dt` accepted for the fastest linear mode (RK4).
pub const MAX_OMEGA_DT: f64 = 0.5;

/// Largest `omega dt` accepted for the fastest critically damped mode
/// ([`LiftModel::damped_mode_rad_s`]): RK4 is stable on the negative real
/// axis to 2.78, and on the imaginary axis to 2.83.
pub const MAX_DAMPED_OMEGA_DT: f64 = 2.0;

/// The models an engine composes: one type per seam of `liftsim-core`.
/// The engine is generic over it, so every call is statically dispatched.
pub trait Models {
    /// The sea.
    type Sea: SeaModel;
    /// The crane vessel.
    type Vessel: VesselMotion;
    /// The receiving vessel of a vessel-to-vessel transfer.
    type DeckVessel: VesselMotion;
    /// The crane on the crane vessel.
    type Crane: CraneModel;
    /// The wire, winch and payload.
    type Lift: LiftModel;
    /// The payload's hydrodynamics.
    type Hydro: HydroForceModel;
    /// The controller.
    type Controller: Controller;
}

/// The stock crates' models: a linear sea realised from a spectrum
/// (`waves`), RAO vessels (`vessel-rao`), a crane with its joints held
/// (`crane-kinematics`), the elastic wire and winch (`wire-winch`), the
/// splash-zone hydrodynamics (`hydro`) and the standard controller
/// (`control`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Stock;

impl Models for Stock {
    type Sea = WaveRealisation;
    type Vessel = RaoVessel;
    type DeckVessel = RaoVessel;
    type Crane = HeldCrane;
    type Lift = LiftSystem;
    type Hydro = HydroModel;
    type Controller = StockController;
}

/// Models `M` with the controller replaced by `C` (see
/// [`EngineSetup::with_controller`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct WithController<M, C>(core::marker::PhantomData<(M, C)>);

impl<M: Models, C: Controller> Models for WithController<M, C> {
    type Sea = M::Sea;
    type Vessel = M::Vessel;
    type DeckVessel = M::DeckVessel;
    type Crane = M::Crane;
    type Lift = M::Lift;
    type Hydro = M::Hydro;
    type Controller = C;
}

/// Models `M` with the lift replaced by `L` (see
/// [`EngineSetup::with_lift`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct WithLift<M, L>(core::marker::PhantomData<(M, L)>);

impl<M: Models, L: LiftModel> Models for WithLift<M, L> {
    type Sea = M::Sea;
    type Vessel = M::Vessel;
    type DeckVessel = M::DeckVessel;
    type Crane = M::Crane;
    type Lift = L;
    type Hydro = M::Hydro;
    type Controller = M::Controller;
}

/// A landing point on a second vessel's deck (vessel-to-vessel transfer).
#[derive(Clone, Debug)]
pub struct DeckTarget<V> {
    /// The receiving vessel, moving in the same sea.
    pub vessel: V,
    /// Landing point in the receiving vessel's BODY frame, m.
    pub point_body_m: Vec3<Body>,
    /// The deck-payload contact.
    pub contact: DeckContact,
}

/// Deck-payload contact: a compression-only spring-damper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeckContact {
    /// Contact stiffness, N/m.
    pub stiffness_n_m: f64,
    /// Contact damping, N s/m (the force never pulls).
    pub damping_n_s_m: f64,
}

/// Everything one run needs.
pub struct EngineSetup<M: Models> {
    /// Fixed time step, s.
    pub dt_s: f64,
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Interval between recorded samples, s (a multiple of `dt_s`).
    pub output_interval_s: f64,
    /// The sea.
    pub sea: M::Sea,
    /// The crane vessel in that sea.
    pub vessel: M::Vessel,
    /// The crane (the controller's secondary actuator and pendulum damper,
    /// and a running wheel, add offsets to its tip).
    pub crane: M::Crane,
    /// Wire, winch and payload mass.
    pub lift: M::Lift,
    /// Payload geometry and hydrodynamics.
    pub hydro: M::Hydro,
    /// The controller.
    pub controller: M::Controller,
    /// The measurement layer between truth and controller.
    pub sensors: SensorSuite,
    /// The operator's reference path (clearance of the payload's lowest
    /// point above still water, vs time).
    pub reference: ReferencePath,
    /// Landing target for a vessel-to-vessel transfer.
    pub deck: Option<DeckTarget<M::DeckVessel>>,
    /// Longest step of the coarse grid on which the sea at the payload is
    /// evaluated (and the sea's probe moves), s; the vessels' grid is
    /// [`super::vessel_grid::VESSEL_GRID_FACTOR`] times as long
    /// (`simulation.prescribed_grid_step_s`, default
    /// [`super::vessel_grid::MAX_GRID_STEP_S`]; below `dt_s`: every step
    /// evaluated).
    pub grid_step_s: f64,
    /// Largest `omega dt` accepted for the fastest linear mode
    /// ([`MAX_OMEGA_DT`]).
    pub max_omega_dt: f64,
    /// Velocity feed-forward (eq. 4.1 / 4.6): the winch gets the
    /// controller's payout rate and the drum-inertia force for its
    /// acceleration as feed-forward. Otherwise position feed-forward
    /// (eq. 4.2 / 4.7, the thesis's chapter 5): the winch tracks the
    /// position reference with the operator's rate only.
    pub velocity_feedforward: bool,
    /// Initial swing of the wire from the vertical at t = 0, rad, in the
    /// BODY x-z and y-z planes (payload at rest relative to the tip).
    pub initial_swing_rad: [f64; 2],
    /// Passive running wheel at the crane tip, if any: its offset moves
    /// the tip along its rail (see [`control::running_wheel::RailWheel`]).
    pub running_wheel: Option<RailWheel>,
    /// A steady current, added to the water's velocity at the payload
    /// (the lift puts it on a distributed wire's nodes itself); `None`:
    /// still water.
    pub current: Option<CurrentProfile>,
    /// The seabed the payload may land on, if any.
    pub seabed: Option<Seabed>,
    /// The set-down of the plan's last phase, if any: the engine stops
    /// paying out when the wire's tension at the payload falls to it.
    pub set_down: Option<SetDown>,
    /// Depths of the payload's lowest point, m (down, increasing), at
    /// which the wire's tension profile is recorded once
    /// ([`crate::profile`]); empty: none.
    pub profile_depths_m: Vec<f64>,
}

/// A set-down on the seabed ([`crate::operation::Phase::SetDown`]) as the
/// engine runs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetDown {
    /// Index of the set-down phase in the plan.
    pub phase: usize,
    /// Tension at the payload at or below which, once the payload has
    /// touched the seabed, the operator stops paying out, N.
    pub tension_n: f64,
}

impl<M: Models> EngineSetup<M> {
    /// The same setup with `controller` in place of its controller (e.g. a
    /// scenario's setup run with a controller written elsewhere).
    pub fn with_controller<C: Controller>(
        self,
        controller: C,
    ) -> EngineSetup<WithController<M, C>> {
        EngineSetup {
            dt_s: self.dt_s,
            duration_s: self.duration_s,
            output_interval_s: self.output_interval_s,
            sea: self.sea,
            vessel: self.vessel,
            crane: self.crane,
            lift: self.lift,
            hydro: self.hydro,
            controller,
            sensors: self.sensors,
            reference: self.reference,
            deck: self.deck,
            grid_step_s: self.grid_step_s,
            max_omega_dt: self.max_omega_dt,
            velocity_feedforward: self.velocity_feedforward,
            initial_swing_rad: self.initial_swing_rad,
            running_wheel: self.running_wheel,
            current: self.current,
            seabed: self.seabed,
            set_down: self.set_down,
            profile_depths_m: self.profile_depths_m,
        }
    }

    /// The same setup with `lift` in place of its lift (a compensator in
    /// the load path, a distributed wire).
    pub fn with_lift<L: LiftModel>(self, lift: L) -> EngineSetup<WithLift<M, L>> {
        EngineSetup {
            dt_s: self.dt_s,
            duration_s: self.duration_s,
            output_interval_s: self.output_interval_s,
            sea: self.sea,
            vessel: self.vessel,
            crane: self.crane,
            lift,
            hydro: self.hydro,
            controller: self.controller,
            sensors: self.sensors,
            reference: self.reference,
            deck: self.deck,
            grid_step_s: self.grid_step_s,
            max_omega_dt: self.max_omega_dt,
            velocity_feedforward: self.velocity_feedforward,
            initial_swing_rad: self.initial_swing_rad,
            running_wheel: self.running_wheel,
            current: self.current,
            seabed: self.seabed,
            set_down: self.set_down,
            profile_depths_m: self.profile_depths_m,
        }
    }

    /// Rejects a time step too large for the lift's fastest mode at the
    /// shortest wire the run will see (`min_payout_m`), naming
    /// `simulation.dt_s`.
    pub fn validate_time_step(&self, min_payout_m: f64) -> Result<(), InvalidParameter> {
        let w = self.lift.fastest_mode_rad_s(min_payout_m);
        let omega_dt = w * self.dt_s;
        if omega_dt.is_nan() || omega_dt > self.max_omega_dt {
            return Err(InvalidParameter::new(
                "simulation.dt_s",
                self.dt_s,
                format!(
                    "too large for the fastest mode ({w:.1} rad/s at payout {min_payout_m:.1} m): \
                     must be <= {:.5} s (omega dt <= {})",
                    self.max_omega_dt / w,
                    self.max_omega_dt
                ),
            ));
        }
        let wd = self.lift.damped_mode_rad_s(min_payout_m);
        if wd * self.dt_s > MAX_DAMPED_OMEGA_DT {
            return Err(InvalidParameter::new(
                "simulation.dt_s",
                self.dt_s,
                format!(
                    "too large for the wire's discretisation ({wd:.1} rad/s, critically damped): \
                     must be <= {:.5} s (omega dt <= {MAX_DAMPED_OMEGA_DT}); or fewer wire.segments",
                    MAX_DAMPED_OMEGA_DT / wd
                ),
            ));
        }
        Ok(())
    }
}
