//! The prescribed (one-way) part of the simulation on the step grid
//! `t_n = n dt`: vessel motion, crane-tip motion, the sea at the payload,
//! and the second vessel's landing point. The RK4 midpoint between two
//! grid instants is interpolated from them ([`super::midpoint`]), not
//! evaluated; the vessels are evaluated on a coarser grid still and
//! interpolated on the step grid ([`super::vessel_grid`]).
//!
//! One [`PhasorClock`] over the sea's frequencies
//! ([`SeaModel::clock_omega_rad_s`]) serves every linear response: a
//! linear sea's and an RAO vessel's are each `Re{sum_i c_i e^{i w_i t}}`
//! with fixed coefficients, so a step costs O(N) multiply-adds and no
//! trigonometric call.
//!
//! The payload moves, so the sea's kinematics are taken at a probe
//! ([`SeaModel::Probe`]) that follows the payload's submerged centroid,
//! both predicted half an anchoring interval ahead: between two moves the
//! kinematics are those at the probe's point, so their error (gradient
//! times distance from it) changes sign over the interval instead of
//! lagging. [`Prescribed::follow_ahead`] moves the probe incrementally;
//! [`Prescribed::reanchor_ahead`] places it exactly.

use crane_kinematics::{TipMotionNed, tip_motion_ned};
use liftsim_core::hydro::HydroForceModel;
use liftsim_core::motion::{CraneModel, PointMotion, TipOffset};
use liftsim_core::phasor::PhasorClock;
use liftsim_core::vessel::VesselState;
use liftsim_core::wave::{ParticleKinematics, SeaKinematics, SeaModel, SurfaceKinematics};
use liftsim_core::{Ned, Vec3};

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
    fn set_sea(&mut self, k: SeaKinematics) {
        self.surface = k.surface;
        self.water = k.water;
        self.water_jerk_m_s3 = k.water_jerk_m_s3;
    }
}

/// Step-grid evaluator of everything prescribed.
pub struct Prescribed<M: Models> {
    clock: PhasorClock,
    sea: M::Sea,
    probe: <M::Sea as SeaModel>::Probe,
    origin: <M::Sea as SeaModel>::SurfacePoint,
    vessel: M::Vessel,
    vessel_grid: VesselGrid,
    deck: Option<DeckTarget<M::DeckVessel>>,
    deck_grid: Option<VesselGrid>,
    crane: M::Crane,
}

impl<M: Models> Prescribed<M> {
    /// At `t = 0`, advancing `step_s` per [`Self::advance`], the vessels
    /// on a grid of at most `vessel_grid_step_s`, the probe at `probe_m`.
    pub fn new(
        sea: M::Sea,
        vessel: M::Vessel,
        deck: Option<DeckTarget<M::DeckVessel>>,
        crane: M::Crane,
        step_s: f64,
        vessel_grid_step_s: f64,
        probe_m: Vec3<Ned>,
    ) -> Result<Self, Error> {
        let omega = sea.clock_omega_rad_s();
        let clock = PhasorClock::new(&omega, 0.0, step_s)?;
        let omega_max = omega.iter().copied().fold(0.0, f64::max);
        let k = vessel_grid::substeps(step_s, omega_max, vessel_grid_step_s);
        let vessel_grid = VesselGrid::new(&vessel, &omega, step_s, k)?;
        let deck_grid = match &deck {
            Some(d) => Some(VesselGrid::new(&d.vessel, &omega, step_s, k)?),
            None => None,
        };
        let probe = sea.probe(&clock, probe_m);
        let origin = sea.surface_point(0.0, 0.0);
        Ok(Self {
            clock,
            sea,
            probe,
            origin,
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

    /// The probe's depth rule: the payload centred at `center_m` (NED) with
    /// the surface there `[elevation, rate, acceleration]` = `zeta_now` at
    /// the clock's time; the surface extrapolated `lookahead_s` ahead, and
    /// the depth of the submerged centroid under it.
    fn centroid_depth(
        hydro: &M::Hydro,
        center_m: Vec3<Ned>,
        lookahead_s: f64,
    ) -> impl FnOnce([f64; 3]) -> (f64, f64) + '_ {
        move |[zeta0, zeta_rate, zeta_acc]| {
            let zeta = zeta0 + lookahead_s * (zeta_rate + 0.5 * lookahead_s * zeta_acc);
            (hydro.submerged_centroid_m(center_m, zeta).z(), zeta)
        }
    }

    /// Places the payload's probe exactly at its centre `center_m`:
    /// horizontal position of the centre, depth of the submerged centroid
    /// (the sea's stretching above the still water level).
    pub fn reanchor(&mut self, center_m: Vec3<Ned>, hydro: &M::Hydro) {
        self.reanchor_ahead(center_m, Vec3::zeros(), 0.0, hydro);
    }

    /// As [`Self::reanchor`] at the point where the payload, now at
    /// `center_m` moving at `velocity_m_s` (NED), will be `lookahead_s`
    /// later, with the surface elevation there extrapolated as far.
    pub fn reanchor_ahead(
        &mut self,
        center_m: Vec3<Ned>,
        velocity_m_s: Vec3<Ned>,
        lookahead_s: f64,
        hydro: &M::Hydro,
    ) {
        let c = center_m + velocity_m_s * lookahead_s;
        let depth = Self::centroid_depth(hydro, c, lookahead_s);
        self.sea
            .place_probe(&mut self.probe, &self.clock, c.x(), c.y(), depth);
    }

    /// As [`Self::reanchor_ahead`], moving the probe incrementally from
    /// where it is; the sea of `instant` (taken at the clock's time) is
    /// updated to the new point in the same pass.
    pub fn follow_ahead(
        &mut self,
        center_m: Vec3<Ned>,
        velocity_m_s: Vec3<Ned>,
        lookahead_s: f64,
        hydro: &M::Hydro,
        instant: &mut Instant,
    ) {
        let c = center_m + velocity_m_s * lookahead_s;
        let depth = Self::centroid_depth(hydro, c, lookahead_s);
        let k = self
            .sea
            .move_probe(&mut self.probe, &self.clock, c.x(), c.y(), depth);
        instant.set_sea(k);
    }

    /// Time of the clock, s.
    pub fn time_s(&self) -> f64 {
        self.clock.time_s()
    }

    /// Moves the clock one step (`step_s` of [`Self::new`]) forward.
    pub fn advance(&mut self) {
        self.clock.advance();
        self.vessel_grid.advance(&self.vessel);
        if let (Some(g), Some(d)) = (&mut self.deck_grid, &self.deck) {
            g.advance(&d.vessel);
        }
    }

    /// Wave elevation at the NED origin, m, up, at the clock's time.
    pub fn wave_at_origin_up_m(&self) -> f64 {
        self.sea.elevation_up_m(&self.origin, &self.clock)
    }

    /// The vessel state at the clock's time.
    pub fn vessel_state(&self) -> VesselState {
        self.vessel_grid.state()
    }

    /// The crane tip in NED for vessel state `vessel` with the controller's
    /// `offset` evaluated `since_step_s` after the start of the step.
    pub fn tip(&self, vessel: &VesselState, offset: &TipOffset, since_step_s: f64) -> TipMotionNed {
        let at = TipOffset {
            position_m: offset.position_m + offset.velocity_m_s * since_step_s,
            velocity_m_s: offset.velocity_m_s,
        };
        self.crane.tip_motion(self.clock.time_s(), vessel, &at)
    }

    /// Updates the sea in `instant` (taken at the clock's current time)
    /// after a [`Self::reanchor_ahead`]: the vessel, tip and deck do not
    /// depend on the probe, so the result is bitwise [`Self::instant`]'s at
    /// the same time and offset.
    pub fn refresh_sea(&self, instant: &mut Instant) {
        instant.set_sea(self.sea.kinematics(&self.probe, &self.clock));
    }

    /// Everything at the clock's time, with the tip offset as in [`Self::tip`].
    pub fn instant(&self, offset: &TipOffset, since_step_s: f64) -> Instant {
        let vessel = self.vessel_state();
        let tip = self.tip(&vessel, offset, since_step_s);
        let deck = match (&self.deck, &self.deck_grid) {
            (Some(d), Some(g)) => Some(tip_motion_ned(
                &g.state(),
                &PointMotion::fixed(d.point_body_m),
            )),
            _ => None,
        };
        let mut instant = Instant {
            t_s: self.clock.time_s(),
            vessel,
            tip,
            deck,
            ..Instant::default()
        };
        self.refresh_sea(&mut instant);
        instant
    }
}
