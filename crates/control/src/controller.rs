//! The standard controllers behind `liftsim-core`'s [`Controller`] trait:
//! [`CompensationController`] (a mode's law, an optional split with a
//! second actuator, the winch limits and optional active pendulum damping)
//! and [`StockController`], the one a scenario builds (with or without
//! prediction), dispatched statically.

use crate::allocation::{ActuatorUsage, AllocationReport, Splitter};
use crate::deck::DeckReport;
use crate::law::{CompensationLaw, Mode};
use crate::limiter::{RateLimiter, SaturationCounts};
use crate::measurements::{ActuatorCommand, Measurements, OperatorReference, StepReport};
use crate::pendulum::PendulumDamper;
use crate::prediction::PredictiveController;

pub use liftsim_core::control::Controller;

/// Run summary of a controller.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlReport {
    /// Saturations of the winch reference.
    pub winch_saturations: SaturationCounts,
    /// Winch usage (travel, speed, energy, power) as commanded.
    pub winch_usage: ActuatorUsage,
    /// Split between winch and second actuator, when configured.
    pub allocation: Option<AllocationReport>,
    /// Saturations of the active pendulum damper's x and y axes.
    pub pendulum_saturations: Option<[SaturationCounts; 2]>,
    /// Deck-mode observations.
    pub deck: Option<DeckReport>,
    /// Time tension control engaged, s.
    pub tension_engaged_at_s: Option<f64>,
    /// Tension set-point after engagement, N.
    pub tension_setpoint_n: Option<f64>,
    /// Predictor refits (when prediction is on).
    pub predictor_refits: u64,
}

/// Law + split + limits + pendulum damping.
#[derive(Clone, Debug)]
pub struct CompensationController {
    law: CompensationLaw,
    split: Option<Splitter>,
    winch: RateLimiter,
    pendulum: Option<PendulumDamper>,
    usage: ActuatorUsage,
    dt_s: f64,
}

impl CompensationController {
    /// Assembles a controller from its validated parts (see
    /// [`crate::config::ControlConfig::build`] for the usual way).
    pub fn from_parts(
        law: CompensationLaw,
        split: Option<Splitter>,
        winch: RateLimiter,
        pendulum: Option<PendulumDamper>,
        dt_s: f64,
    ) -> Self {
        Self {
            law,
            split,
            winch,
            pendulum,
            usage: ActuatorUsage::default(),
            dt_s,
        }
    }

    /// The mode.
    pub fn mode(&self) -> Mode {
        self.law.mode()
    }
}

impl Controller for CompensationController {
    type Report = ControlReport;

    fn update(&mut self, t_s: f64, meas: &Measurements, op: &OperatorReference) -> ActuatorCommand {
        let d = self.law.desired(t_s, meas, op);
        let mut cmd = ActuatorCommand::default();
        let (p_w, v_w) = match &mut self.split {
            Some(s) => {
                let sp = s.step(&d, meas.tension_n);
                cmd.secondary_offset_up_ref_m = sp.secondary.position_m;
                cmd.secondary_offset_up_rate_ref_m_s = sp.secondary.velocity_m_s;
                (sp.winch_m, sp.winch_rate_m_s)
            }
            None => (d.e_m, d.e_rate_m_s),
        };
        let w = self.winch.step(p_w, v_w, meas.tension_n);
        cmd.payout_ref_m = w.position_m;
        cmd.payout_rate_ref_m_s = w.velocity_m_s;
        cmd.payout_accel_ref_m_s2 = w.accel_m_s2;
        self.usage
            .add(self.dt_s, w.position_m, w.velocity_m_s, meas.tension_n);
        if let Some(s) = &mut self.split {
            s.record_winch(w.position_m, w.velocity_m_s, meas.tension_n);
        }
        if let Some(p) = &mut self.pendulum {
            let (v, off) = p.step(meas);
            cmd.tip_velocity_x_cmd_m_s = v[0];
            cmd.tip_velocity_y_cmd_m_s = v[1];
            cmd.tip_offset_x_cmd_m = off[0];
            cmd.tip_offset_y_cmd_m = off[1];
        }
        cmd
    }

    fn report(&self) -> ControlReport {
        ControlReport {
            winch_saturations: self.winch.counts(),
            winch_usage: self.usage,
            allocation: self.split.as_ref().map(Splitter::report),
            pendulum_saturations: self.pendulum.as_ref().map(PendulumDamper::counts),
            deck: self.law.deck_report(),
            tension_engaged_at_s: self.law.tension_engaged_at_s(),
            tension_setpoint_n: self.law.tension_setpoint_n(),
            predictor_refits: 0,
        }
    }

    fn step_report(&self) -> StepReport {
        StepReport {
            blend_gain: self.law.wave_gain(),
        }
    }

    /// Only the pendulum damper reads the wire's angles.
    fn reads_wire_angles(&self) -> bool {
        self.pendulum.is_some()
    }

    fn mode_name(&self) -> &str {
        self.law.mode().name()
    }
}

/// The controller a scenario builds: the standard one, wrapped with
/// predictors when prediction is on.
// Built once per run: the plain variant stays unboxed so that its every
// step is not an indirection away.
#[allow(clippy::large_enum_variant)]
#[derive(Debug)]
pub enum StockController {
    /// Without prediction.
    Plain(CompensationController),
    /// With AR prediction of the measured motions.
    Predictive(Box<PredictiveController<CompensationController>>),
}

impl Controller for StockController {
    type Report = ControlReport;

    #[inline]
    fn update(&mut self, t_s: f64, meas: &Measurements, op: &OperatorReference) -> ActuatorCommand {
        match self {
            Self::Plain(c) => c.update(t_s, meas, op),
            Self::Predictive(c) => c.update(t_s, meas, op),
        }
    }

    #[inline]
    fn step_report(&self) -> StepReport {
        match self {
            Self::Plain(c) => c.step_report(),
            Self::Predictive(c) => c.step_report(),
        }
    }

    fn report(&self) -> ControlReport {
        match self {
            Self::Plain(c) => c.report(),
            Self::Predictive(c) => c.report(),
        }
    }

    fn mode_name(&self) -> &str {
        match self {
            Self::Plain(c) => c.mode_name(),
            Self::Predictive(c) => c.mode_name(),
        }
    }

    fn reads_wire_angles(&self) -> bool {
        match self {
            Self::Plain(c) => c.reads_wire_angles(),
            Self::Predictive(c) => c.reads_wire_angles(),
        }
    }
}
