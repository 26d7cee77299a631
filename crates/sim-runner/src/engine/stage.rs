//! The integrated part's right-hand side for one RK4 step: the lift
//! ([`LiftModel`]: payload on the wire, winch drum and motor), the
//! hydrodynamic force and added mass ([`HydroForceModel`]), and deck
//! contact.
//!
//! RK4 asks for the derivative at the start, the midpoint (twice) and the
//! end of the step ([`Stage`]); the prescribed inputs at those three
//! instants are computed before the step ([`super::prescribed::Instant`])
//! and picked here by stage.

use crane_kinematics::TipMotionNed;
use liftsim_core::hydro::{HydroForceModel, HydroForces, HydroInput};
use liftsim_core::lift::{LiftInput, LiftModel, LiftOutputs, WinchCommand};
use liftsim_core::ode::Stage;
use liftsim_core::{Ned, Vec3};

use liftsim_core::current::CurrentProfile;

use super::prescribed::Instant;
use super::setup::{DeckContact, Models};
use crate::seabed::Seabed;

/// Deck contact force on the payload, N, NED (upwards = negative z), and
/// the penetration, m (positive in contact).
pub fn deck_contact(
    deck: &DeckContact,
    landing: &TipMotionNed,
    bottom_z_m: f64,
    velocity_z_m_s: f64,
) -> (Vec3<Ned>, f64) {
    let penetration = bottom_z_m - landing.position_m.z();
    if penetration <= 0.0 {
        return (Vec3::zeros(), penetration);
    }
    let rate = velocity_z_m_s - landing.velocity_m_s.z();
    let f = (deck.stiffness_n_m * penetration + deck.damping_n_s_m * rate).max(0.0);
    (Vec3::new(0.0, 0.0, -f), penetration)
}

/// One step's dynamics: the three stage instants and the held command.
pub struct StepDynamics<'a, M: Models> {
    /// Wire, winch, payload.
    pub lift: &'a M::Lift,
    /// Payload hydrodynamics.
    pub hydro: &'a M::Hydro,
    /// Deck contact, if there is a deck.
    pub deck: Option<DeckContact>,
    /// The current at the payload, if any.
    pub current: Option<&'a CurrentProfile>,
    /// The seabed, if any.
    pub seabed: Option<Seabed>,
    /// Step, s.
    pub dt_s: f64,
    /// Prescribed inputs at the start, the midpoint and the end of the step
    /// (borrowed: the engine's instants are not copied per stage).
    pub stages: [&'a Instant; 3],
    /// Winch command at the start of the step.
    pub winch: WinchCommand,
    /// Rate of the winch's payout reference over the step, m/s: the
    /// reference is held to first order, `payout_ref_m + rate (t - t0)`
    /// (the controller's own payout rate reference), so a reference that
    /// moves (lowering, compensation) is not lagged by half a step on
    /// average, which a zero-order hold does (an O(dt) error in the speed
    /// loop's `kp (ref - payout)` term).
    pub payout_ref_rate_m_s: f64,
    /// Acceleration of the payout reference over the step, m/s^2: the
    /// reference's second-order term `accel (t - t0)^2 / 2` (the
    /// operator's acceleration-limited transitions and compensation).
    pub payout_ref_accel_m_s2: f64,
    /// Rate of the winch's payout-rate feed-forward over the step, m/s^2:
    /// the feed-forward is held to first order too,
    /// `payout_rate_ff_m_s + rate (t - t0)`.
    pub payout_rate_ff_rate_m_s2: f64,
    /// Offset of the active element in the load path at the start of the
    /// step and its rate, m and m/s (positive lengthening; zero without
    /// one), held to first order over the step like the tip offsets.
    pub load_path_offset: [f64; 2],
}

/// Everything evaluated at one stage for state `x`.
pub struct StageEval {
    /// The lift's input.
    pub input: LiftInput,
    /// The hydrodynamic terms.
    pub hydro: HydroForces,
    /// Deck contact force, N, NED.
    pub contact_n: Vec3<Ned>,
    /// Deck penetration, m (positive in contact; NaN without a deck).
    pub penetration_m: f64,
    /// Seabed contact force, N, NED.
    pub seabed_force_n: Vec3<Ned>,
    /// From the payload's lowest point down to the seabed, m (negative in
    /// contact; NaN without a seabed).
    pub above_seabed_m: f64,
}

/// The wire's tension at the payload, N, of `lift` at state `x` at instant
/// `now` under the winch command `winch` with the load path's active
/// element at `load_path_offset` (m, m/s): [`LiftModel::payload_tension_n`]
/// with the lift input [`StepDynamics::evaluate`] gives at
/// [`Stage::Start`], less its hydrodynamic fields (the tension does not
/// depend on them).
pub fn start_tension_n<L: LiftModel>(
    lift: &L,
    now: &Instant,
    winch: WinchCommand,
    load_path_offset: [f64; 2],
    x: &L::State,
) -> f64 {
    let input = LiftInput {
        tip_position_m: now.tip.position_m,
        tip_velocity_m_s: now.tip.velocity_m_s,
        winch,
        load_path_offset_m: load_path_offset[0],
        load_path_offset_rate_m_s: load_path_offset[1],
        ..LiftInput::default()
    };
    lift.payload_tension_n(x, &input)
}

/// The index of `stage` in [`StepDynamics::stages`].
fn index(stage: Stage) -> usize {
    match stage {
        Stage::Start => 0,
        Stage::Mid => 1,
        Stage::End => 2,
    }
}

impl<M: Models> StepDynamics<'_, M> {
    /// The input and force terms at `stage` for state `x`.
    pub fn evaluate(&self, stage: Stage, x: &<M::Lift as LiftModel>::State) -> StageEval {
        let s = self.stages[index(stage)];
        let center = self.lift.payload_position_m(x);
        let velocity = self.lift.payload_velocity_m_s(x);
        let mut water = s.water;
        if let Some(c) = self.current {
            water.velocity_m_s += c.velocity_m_s(center.z());
        }
        let hydro = self.hydro.evaluate(&HydroInput {
            center_m: center,
            velocity_m_s: velocity,
            surface: s.surface,
            water,
        });
        let bottom_z = center.z() + 0.5 * self.hydro.height_m();
        let (seabed_force_n, above_seabed_m) = match &self.seabed {
            Some(b) => {
                let (f, p) = b.force(bottom_z, velocity);
                (f, -p)
            }
            None => (Vec3::zeros(), f64::NAN),
        };
        let (contact_n, penetration_m) = match (self.deck, &s.deck) {
            (Some(d), Some(landing)) => deck_contact(
                &d,
                landing,
                center.z() + 0.5 * self.hydro.height_m(),
                velocity.z(),
            ),
            _ => (Vec3::zeros(), f64::NAN),
        };
        let a = hydro.added_mass;
        let mut winch = self.winch;
        if stage != Stage::Start {
            let tau = stage.fraction() * self.dt_s;
            winch.payout_ref_m +=
                tau * (self.payout_ref_rate_m_s + 0.5 * tau * self.payout_ref_accel_m_s2);
            winch.payout_rate_ff_m_s += tau * self.payout_rate_ff_rate_m_s2;
        }
        let input = LiftInput {
            tip_position_m: s.tip.position_m,
            tip_velocity_m_s: s.tip.velocity_m_s,
            external_force_n: if self.seabed.is_some() {
                hydro.total_n + contact_n + seabed_force_n
            } else {
                hydro.total_n + contact_n
            },
            added_mass_vertical_kg: a.z_kg,
            added_mass_horizontal_kg: 0.5 * (a.x_kg + a.y_kg),
            winch,
            load_path_offset_m: self.load_path_offset[0]
                + stage.fraction() * self.dt_s * self.load_path_offset[1],
            load_path_offset_rate_m_s: self.load_path_offset[1],
            payload_submerged_fraction: hydro.submerged_fraction,
        };
        StageEval {
            input,
            hydro,
            contact_n,
            penetration_m,
            seabed_force_n,
            above_seabed_m,
        }
    }

    /// The lift's outputs at `stage` for state `x`.
    pub fn outputs(
        &self,
        stage: Stage,
        x: &<M::Lift as LiftModel>::State,
    ) -> (LiftOutputs, StageEval) {
        let e = self.evaluate(stage, x);
        (self.lift.outputs(x, &e.input), e)
    }

    /// The state derivative at `stage` for state `x`, into `dx`.
    #[inline]
    pub fn derivative(
        &self,
        stage: Stage,
        x: &<M::Lift as LiftModel>::State,
        dx: &mut <M::Lift as LiftModel>::State,
    ) {
        let e = self.evaluate(stage, x);
        self.lift.derivative(x, &e.input, dx);
    }
}
