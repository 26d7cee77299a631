//! The prescribed (one-way) part of the simulation on the step grid
//! `t_n = n dt`: vessel motion, crane-tip motion, the sea at the payload,
//! and the second vessel's landing point. The RK4 midpoint between two
//! grid instants is interpolated ([`super::midpoint`]), not evaluated.
//!
//! The vessels and the sea are evaluated on coarser grids of `K` steps
//! (`EngineSetup::grid_step_s` for the sea, twice that for the vessels)
//! and interpolated on the step grid in between: the vessels by
//! [`super::vessel_grid`], the sea at the payload by [`super::sea_grid`],
//! whose probe moves with the payload at the coarse grid's instants
//! ([`Prescribed::reanchor_ahead`]). The vessel's BODY -> NED rotation
//! is computed once per step ([`Instant::vessel_body_to_ned`]) for the
//! crane tip, the measurements and the running wheel.
//!
//! Each grid has one [`PhasorClock`] over the sea's frequencies
//! ([`SeaModel::clock_omega_rad_s`]), stepping the coarse interval: a
//! linear sea's and an RAO vessel's responses are each `Re{sum_i c_i e^{i
//! w_i t}}` with fixed coefficients, so an evaluation costs O(N)
//! multiply-adds and no trigonometric call.

use crane_kinematics::{TipMotionNed, tip_motion_ned_with_rotation};
use liftsim_core::motion::{CraneModel, PointMotion, TipOffset};
#[cfg(doc)]
use liftsim_core::phasor::PhasorClock;
use liftsim_core::vessel::VesselState;
use liftsim_core::wave::{ParticleKinematics, SeaKinematics, SeaModel, SurfaceKinematics};
use liftsim_core::{Body, Ned, Rotation, Vec3};

use super::sea_grid::SeaGrid;
use super::setup::{DeckTarget, Models};
use super::vessel_grid::{self, VesselGrid};
use crate::Error;

/// The prescribed values at one instant of the step grid (or, interpolated,
/// at a step's midpoint).
#[derive(Clone, Copy, Debug, Default)]
pub struct Instant {
    /// Time, s.
    pub t_s: f64,
    /// The crane vessel's state.
    pub vessel: VesselState,
    /// Its BODY -> NED rotation (`vessel.body_to_ned()`, computed once).
    pub vessel_body_to_ned: Rotation<Body, Ned>,
    /// Crane-tip motion in NED (with the controller's tip offsets).
    pub tip: TipMotionNed,
    /// Sea surface at the payload's probe (elevation up).
    pub surface: SurfaceKinematics,
    /// Water particle kinematics at the probe (NED).
    pub water: ParticleKinematics,
    /// Water particle jerk (d/dt of `water.acceleration_m_s2`) at the
    /// probe, m/s^3, NED.
    pub water_jerk_m_s3: Vec3<Ned>,
    /// Landing point on the second vessel's deck, NED, if any.
    pub deck: Option<TipMotionNed>,
}

impl Instant {
    /// Sets the sea fields from `k`.
    pub fn set_sea(&mut self, k: SeaKinematics) {
        self.surface = k.surface;
        self.water = k.water;
        self.water_jerk_m_s3 = k.water_jerk_m_s3;
    }
}

/// Step-grid evaluator of everything prescribed.
pub struct Prescribed<M: Models> {
    /// Steps taken.
    step: u64,
    dt_s: f64,
    sea: M::Sea,
    sea_grid: SeaGrid<M::Sea>,
    vessel: M::Vessel,
    vessel_grid: VesselGrid,
    deck: Option<DeckTarget<M::DeckVessel>>,
    deck_grid: Option<VesselGrid>,
    crane: M::Crane,
}

impl<M: Models> Prescribed<M> {
    /// At `t = 0`, advancing `step_s` per [`Self::advance`], the sea on a
    /// grid of at most `grid_step_s` and the vessels on one of at most
    /// [`vessel_grid::VESSEL_GRID_FACTOR`] times that, the sea's probe at
    /// `probe_m` until the first [`Self::reanchor`].
    pub fn new(
        sea: M::Sea,
        vessel: M::Vessel,
        deck: Option<DeckTarget<M::DeckVessel>>,
        crane: M::Crane,
        step_s: f64,
        grid_step_s: f64,
        probe_m: Vec3<Ned>,
    ) -> Result<Self, Error> {
        let omega = sea.clock_omega_rad_s();
        let omega_max = omega.iter().copied().fold(0.0, f64::max);
        let k = vessel_grid::substeps(step_s, omega_max, grid_step_s);
        let k_vessel = vessel_grid::substeps(
            step_s,
            omega_max,
            vessel_grid::VESSEL_GRID_FACTOR * grid_step_s,
        );
        let vessel_grid = VesselGrid::new(&vessel, &omega, step_s, k_vessel)?;
        let deck_grid = match &deck {
            Some(d) => Some(VesselGrid::new(&d.vessel, &omega, step_s, k_vessel)?),
            None => None,
        };
        let sea_grid = SeaGrid::new(&sea, step_s, k, probe_m)?;
        Ok(Self {
            step: 0,
            dt_s: step_s,
            sea,
            sea_grid,
            vessel,
            vessel_grid,
            deck,
            deck_grid,
            crane,
        })
    }

    /// The sea.
    pub fn sea(&self) -> &M::Sea {
        &self.sea
    }

    /// The crane vessel.
    pub fn vessel(&self) -> &M::Vessel {
        &self.vessel
    }

    /// The deck target, if any.
    pub fn deck(&self) -> Option<&DeckTarget<M::DeckVessel>> {
        self.deck.as_ref()
    }

    /// Steps of the sea's coarse interval.
    pub fn grid_substeps(&self) -> u32 {
        self.sea_grid.substeps()
    }

    /// Places the sea's probe at the payload centred at `center_m` (at
    /// rest) at `t = 0`, before the first step.
    pub fn reanchor(&mut self, center_m: Vec3<Ned>, hydro: &M::Hydro) {
        self.sea_grid
            .reanchor(&self.sea, center_m, Vec3::zeros(), hydro);
    }

    /// Whether the current step ends a coarse interval: the sea's probe
    /// moves ([`Self::reanchor_ahead`]).
    pub fn reanchor_due(&self) -> bool {
        self.sea_grid.at_interval_end()
    }

    /// At the end of a coarse interval, moves the sea's probe to the
    /// payload, now centred at `center_m` and moving at `velocity_m_s`
    /// (NED), for the next interval ([`super::sea_grid`]) and updates the
    /// sea of `instant` (the current one); otherwise does nothing.
    pub fn reanchor_ahead(
        &mut self,
        center_m: Vec3<Ned>,
        velocity_m_s: Vec3<Ned>,
        hydro: &M::Hydro,
        instant: &mut Instant,
    ) {
        if self.sea_grid.at_interval_end() {
            let k = self
                .sea_grid
                .reanchor(&self.sea, center_m, velocity_m_s, hydro);
            instant.set_sea(k);
        }
    }

    /// The sea at the payload at the middle of the step that has just
    /// ended (for the RK4 midpoint).
    pub fn sea_midpoint(&self) -> SeaKinematics {
        self.sea_grid.midpoint()
    }

    /// Time of the current step, s.
    pub fn time_s(&self) -> f64 {
        self.step as f64 * self.dt_s
    }

    /// One step (`step_s` of [`Self::new`]) forward.
    pub fn advance(&mut self) {
        self.step += 1;
        self.sea_grid.advance(&self.sea);
        self.vessel_grid.advance(&self.vessel);
        if let (Some(g), Some(d)) = (&mut self.deck_grid, &self.deck) {
            g.advance(&d.vessel);
        }
    }

    /// Wave elevation at the NED origin, m, up, at the current step.
    pub fn wave_at_origin_up_m(&self) -> f64 {
        self.sea_grid.elevation_at_origin_up_m()
    }

    /// The controller's `offset`, held at constant velocity, evaluated
    /// `since_step_s` after the start of the step (what [`Self::tip`]
    /// displaces the tip by).
    pub fn offset_at(offset: &TipOffset, since_step_s: f64) -> TipOffset {
        TipOffset {
            position_m: offset.position_m + offset.velocity_m_s * since_step_s,
            velocity_m_s: offset.velocity_m_s,
        }
    }

    /// The crane tip in NED for the vessel of instant `now` with the
    /// controller's `offset` evaluated `since_step_s` after the start of
    /// the step.
    pub fn tip(&self, now: &Instant, offset: &TipOffset, since_step_s: f64) -> TipMotionNed {
        let at = Self::offset_at(offset, since_step_s);
        self.crane
            .tip_motion_rotated(self.time_s(), &now.vessel, &now.vessel_body_to_ned, &at)
    }

    /// Everything at the current step, with the tip offset as in [`Self::tip`].
    pub fn instant(&self, offset: &TipOffset, since_step_s: f64) -> Instant {
        let (vessel, vessel_body_to_ned) = self.vessel_grid.state_rotated();
        let deck = match (&self.deck, &self.deck_grid) {
            (Some(d), Some(g)) => {
                let (state, rotation) = g.state_rotated();
                Some(tip_motion_ned_with_rotation(
                    &state,
                    &rotation,
                    &PointMotion::fixed(d.point_body_m),
                ))
            }
            _ => None,
        };
        let mut instant = Instant {
            t_s: self.time_s(),
            vessel,
            vessel_body_to_ned,
            deck,
            ..Instant::default()
        };
        instant.tip = self.tip(&instant, offset, since_step_s);
        instant.set_sea(self.sea_grid.kinematics());
        instant
    }
}
