//! [`PredictiveController`]: any controller fed with motion predicted a
//! horizon ahead, to cancel actuator and measurement delay.
//!
//! Each selected channel (tip height and rate, vessel heave and rate, wave
//! elevation and rate, deck height and rate) has its own [`ArPredictor`];
//! before calling the inner controller the measured values are replaced by
//! their predictions `horizon_s` ahead. Only past measurements are used.

use crate::Error;
use crate::controller::{ControlReport, Controller};
use crate::measurements::{ActuatorCommand, Measurements, OperatorReference, StepReport};
use crate::predictor::{ArPredictor, PredictorConfig};

/// Parameters of prediction (`[control.prediction]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PredictionConfig {
    /// Horizon, s: the total delay to cancel.
    pub horizon_s: f64,
    /// AR order.
    pub order: usize,
    /// Lag spacing, s.
    pub lag_spacing_s: f64,
    /// Fitting window, s.
    pub window_s: f64,
    /// Row spacing in the window, s.
    pub fit_stride_s: f64,
    /// Refit interval, s.
    pub refit_interval_s: f64,
    /// Ridge regularisation (relative).
    pub ridge: f64,
    /// Predict the crane-tip height and rate.
    pub tip: bool,
    /// Predict the vessel heave and rate.
    pub vessel_heave: bool,
    /// Predict the wave elevation and rate.
    pub wave: bool,
    /// Predict the deck landing point height and rate.
    pub deck: bool,
}

impl Default for PredictionConfig {
    fn default() -> Self {
        let p = PredictorConfig::default();
        Self {
            horizon_s: p.horizon_s,
            order: p.order,
            lag_spacing_s: p.lag_spacing_s,
            window_s: p.window_s,
            fit_stride_s: p.fit_stride_s,
            refit_interval_s: p.refit_interval_s,
            ridge: p.ridge,
            tip: true,
            vessel_heave: true,
            wave: true,
            deck: true,
        }
    }
}

impl PredictionConfig {
    /// The predictor settings.
    pub fn predictor(&self) -> PredictorConfig {
        PredictorConfig {
            horizon_s: self.horizon_s,
            order: self.order,
            lag_spacing_s: self.lag_spacing_s,
            window_s: self.window_s,
            fit_stride_s: self.fit_stride_s,
            refit_interval_s: self.refit_interval_s,
            ridge: self.ridge,
        }
    }
}

/// A controller wrapped with predictors.
#[derive(Debug)]
pub struct PredictiveController<C: Controller> {
    inner: C,
    tip: Option<ArPredictor>,
    heave: Option<ArPredictor>,
    wave: Option<ArPredictor>,
    deck: Option<ArPredictor>,
}

impl<C: Controller> PredictiveController<C> {
    /// Wraps `inner`, stepped every `dt_s`.
    pub fn new(inner: C, cfg: &PredictionConfig, dt_s: f64) -> Result<Self, Error> {
        let pc = cfg.predictor();
        let mk = |on: bool| -> Result<Option<ArPredictor>, Error> {
            if on {
                Ok(Some(ArPredictor::new(pc, dt_s)?))
            } else {
                Ok(None)
            }
        };
        Ok(Self {
            inner,
            tip: mk(cfg.tip)?,
            heave: mk(cfg.vessel_heave)?,
            wave: mk(cfg.wave)?,
            deck: mk(cfg.deck)?,
        })
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }
}

fn predict(p: &mut Option<ArPredictor>, value: &mut f64, rate: &mut f64) {
    if let Some(p) = p {
        p.push(*value, *rate);
        let q = p.predict();
        *value = q.value;
        *rate = q.rate;
    }
}

impl<C: Controller<Report = ControlReport>> Controller for PredictiveController<C> {
    type Report = ControlReport;

    fn update(&mut self, t_s: f64, meas: &Measurements, op: &OperatorReference) -> ActuatorCommand {
        let mut m = *meas;
        predict(&mut self.tip, &mut m.tip_up_m, &mut m.tip_rate_up_m_s);
        predict(
            &mut self.heave,
            &mut m.vessel_heave_up_m,
            &mut m.vessel_heave_rate_up_m_s,
        );
        predict(&mut self.wave, &mut m.wave_up_m, &mut m.wave_rate_up_m_s);
        predict(&mut self.deck, &mut m.deck_up_m, &mut m.deck_rate_up_m_s);
        self.inner.update(t_s, &m, op)
    }

    fn report(&self) -> ControlReport {
        let mut r = self.inner.report();
        r.predictor_refits = [&self.tip, &self.heave, &self.wave, &self.deck]
            .iter()
            .filter_map(|p| p.as_ref().map(ArPredictor::refits))
            .sum();
        r
    }

    fn step_report(&self) -> StepReport {
        self.inner.step_report()
    }

    fn mode_name(&self) -> &str {
        self.inner.mode_name()
    }

    fn reads_wire_angles(&self) -> bool {
        self.inner.reads_wire_angles()
    }
}
