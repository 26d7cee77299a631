//! The engine's error type. Each subsystem crate's error enum is wrapped
//! here with `#[from]`, so `?` carries it up to the caller.

use thiserror::Error;

/// Everything that can go wrong building or running the engine.
#[derive(Debug, Error)]
pub enum Error {
    /// A parameter outside its allowed range.
    #[error(transparent)]
    Invalid(#[from] liftsim_core::InvalidParameter),
    /// The wave model rejected a parameter.
    #[error(transparent)]
    Waves(#[from] waves::Error),
    /// An RAO file or vessel-motion input is invalid.
    #[error(transparent)]
    Vessel(#[from] vessel_rao::Error),
    /// A crane geometry or joint value is invalid.
    #[error(transparent)]
    Crane(#[from] crane_kinematics::Error),
    /// A wire, winch or payload parameter is invalid.
    #[error(transparent)]
    WireWinch(#[from] wire_winch::Error),
    /// A payload shape or hydrodynamic coefficient is invalid.
    #[error(transparent)]
    Hydro(#[from] hydro::Error),
    /// A controller or measurement parameter is invalid.
    #[error(transparent)]
    Control(#[from] control::Error),
    /// The simulation blew up (NaN or infinite state).
    #[error(
        "the simulation diverged at t = {t_s:.3} s (non-finite state): \
         reduce simulation.dt_s or check the scenario's parameters"
    )]
    Diverged {
        /// Time of the first non-finite state, s.
        t_s: f64,
    },
    /// The caller's progress callback asked to stop (e.g. Ctrl-C).
    #[error("the run was interrupted at t = {t_s:.3} s")]
    Interrupted {
        /// Simulation time when the run stopped, s.
        t_s: f64,
    },
    /// The controller asked to stop ([`liftsim_core::control::Controller::stop_requested`]).
    #[error("the controller stopped the run at t = {t_s:.3} s")]
    ControllerStopped {
        /// Simulation time of the step whose command was refused, s.
        t_s: f64,
    },
}
