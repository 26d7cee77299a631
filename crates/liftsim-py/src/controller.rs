//! A Python object as the engine's controller ([`PyController`]): the
//! engine calls its `step(t_s, measurements) -> dict` once per control
//! step, with the GIL taken for the call only.
//!
//! `measurements` holds every field of
//! [`liftsim_core::control::Measurements`] under its Rust name (units in
//! the name: `tip_up_m`, `tension_n`, ...) and the operator's reference
//! as `operator_payout_m`, `operator_payout_rate_m_s` and
//! `operator_clearance_m` (`None` without a clearance wish). The returned
//! dict holds fields of [`liftsim_core::control::ActuatorCommand`] under
//! their Rust names: `payout_ref_m` and `payout_rate_ref_m_s` are
//! required, the others ([`OPTIONAL_COMMANDS`]) and `blend_gain` (the
//! recorded wave-synchronisation weight, in [0, 1]) default to 0. Other
//! keys are refused. A controller with a `start(context)` method has it
//! called once before the first step with the run's
//! [`ControllerContext`] as a dict.
//!
//! The run's control report is what the stock controller reports without
//! limits, split, pendulum damper or deck: the winch usage of the
//! commanded payout and rate (as the stock controller tallies it) and
//! `total_steps` steps without saturation. An exception raised by `step`
//! (or a malformed return value) is kept, the engine stops
//! ([`Controller::stop_requested`]) and the caller re-raises it with its
//! traceback.

use control::allocation::ActuatorUsage;
use control::limiter::SaturationCounts;
use control::{ActuatorCommand, ControlReport, Measurements, OperatorReference, StepReport};
use liftsim_core::control::Controller;
use liftsim_scenario::ControllerContext;
use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

/// The command fields a controller may return besides the two required
/// ones (`payout_ref_m`, `payout_rate_ref_m_s`) and `blend_gain`.
pub const OPTIONAL_COMMANDS: [&str; 7] = [
    "payout_accel_ref_m_s2",
    "secondary_offset_up_ref_m",
    "secondary_offset_up_rate_ref_m_s",
    "tip_velocity_x_cmd_m_s",
    "tip_velocity_y_cmd_m_s",
    "tip_offset_x_cmd_m",
    "tip_offset_y_cmd_m",
];

/// A Python controller in the engine.
#[derive(Debug)]
pub struct PyController {
    step: Py<PyAny>,
    dt_s: f64,
    usage: ActuatorUsage,
    calls: u64,
    blend_gain: f64,
    /// The first exception raised by the controller; the run stops on it.
    pub error: Option<PyErr>,
}

/// The context as the dict `start(context)` receives.
fn context_dict<'py>(py: Python<'py>, c: &ControllerContext) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("dt_s", c.dt_s)?;
    d.set_item("duration_s", c.duration_s)?;
    d.set_item("steps", c.steps)?;
    d.set_item("tip_rest_up_m", c.tip_rest_up_m)?;
    d.set_item("mode", c.mode.name())?;
    d.set_item(
        "feedforward",
        match c.feedforward {
            control::Feedforward::Position => "position",
            control::Feedforward::Velocity => "velocity",
        },
    )?;
    Ok(d)
}

impl PyController {
    /// Wraps `object` (which must have a callable `step`) and calls its
    /// `start(context)` if it has one.
    pub fn new(
        py: Python<'_>,
        object: &Bound<'_, PyAny>,
        ctx: &ControllerContext,
    ) -> PyResult<Self> {
        let step = object.getattr(intern!(py, "step")).map_err(|_| {
            PyTypeError::new_err(
                "controller: expected an object with a method step(t_s, measurements) -> dict",
            )
        })?;
        if !step.is_callable() {
            return Err(PyTypeError::new_err("controller.step is not callable"));
        }
        if let Ok(start) = object.getattr(intern!(py, "start"))
            && start.is_callable()
        {
            start.call1((context_dict(py, ctx)?,))?;
        }
        Ok(Self {
            step: step.unbind(),
            dt_s: ctx.dt_s,
            usage: ActuatorUsage::default(),
            calls: 0,
            blend_gain: 0.0,
            error: None,
        })
    }

    fn call(
        &self,
        py: Python<'_>,
        t_s: f64,
        m: &Measurements,
        op: &OperatorReference,
    ) -> PyResult<(ActuatorCommand, f64)> {
        let d = PyDict::new(py);
        macro_rules! put {
            ($($f:ident),* $(,)?) => {
                $( d.set_item(intern!(py, stringify!($f)), m.$f)?; )*
            };
        }
        put!(
            tip_up_m,
            tip_rate_up_m_s,
            tip_accel_up_m_s2,
            vessel_heave_up_m,
            vessel_heave_rate_up_m_s,
            wave_up_m,
            wave_rate_up_m_s,
            payload_depth_m,
            payload_clearance_m,
            payload_above_deck_m,
            tension_n,
            payout_m,
            payout_rate_m_s,
            deck_up_m,
            deck_rate_up_m_s,
            wire_angle_x_rad,
            wire_angle_y_rad,
            wire_angle_rate_x_rad_s,
            wire_angle_rate_y_rad_s,
            hanging_length_m,
        );
        d.set_item(intern!(py, "operator_payout_m"), op.payout_m)?;
        d.set_item(intern!(py, "operator_payout_rate_m_s"), op.payout_rate_m_s)?;
        d.set_item(intern!(py, "operator_clearance_m"), op.clearance_m)?;
        let out = self.step.bind(py).call1((t_s, d))?;
        let out = out.cast::<PyDict>().map_err(|_| {
            PyTypeError::new_err(format!(
                "controller.step returned {}, not a dict of commands (payout_ref_m, \
                 payout_rate_ref_m_s, ...)",
                out.get_type()
                    .name()
                    .map_or_else(|_| "?".to_string(), |n| n.to_string())
            ))
        })?;
        let mut cmd = ActuatorCommand::default();
        let mut blend = 0.0;
        let (mut has_p, mut has_v) = (false, false);
        for (k, v) in out.iter() {
            let key = k.cast::<PyString>()?.to_cow()?.into_owned();
            let x: f64 = v.extract().map_err(|_| {
                PyTypeError::new_err(format!(
                    "controller.step: command {key} = {} is not a number",
                    v.repr().map_or_else(|_| "?".to_string(), |r| r.to_string())
                ))
            })?;
            if !x.is_finite() {
                return Err(PyValueError::new_err(format!(
                    "controller.step at t = {t_s} s: command {key} = {x} is not finite"
                )));
            }
            let slot = match key.as_str() {
                "payout_ref_m" => {
                    has_p = true;
                    &mut cmd.payout_ref_m
                }
                "payout_rate_ref_m_s" => {
                    has_v = true;
                    &mut cmd.payout_rate_ref_m_s
                }
                "payout_accel_ref_m_s2" => &mut cmd.payout_accel_ref_m_s2,
                "secondary_offset_up_ref_m" => &mut cmd.secondary_offset_up_ref_m,
                "secondary_offset_up_rate_ref_m_s" => &mut cmd.secondary_offset_up_rate_ref_m_s,
                "tip_velocity_x_cmd_m_s" => &mut cmd.tip_velocity_x_cmd_m_s,
                "tip_velocity_y_cmd_m_s" => &mut cmd.tip_velocity_y_cmd_m_s,
                "tip_offset_x_cmd_m" => &mut cmd.tip_offset_x_cmd_m,
                "tip_offset_y_cmd_m" => &mut cmd.tip_offset_y_cmd_m,
                "blend_gain" => &mut blend,
                _ => {
                    return Err(PyKeyError::new_err(format!(
                        "controller.step returned an unknown command {key:?}; the commands are \
                         payout_ref_m, payout_rate_ref_m_s, {}, blend_gain",
                        OPTIONAL_COMMANDS.join(", ")
                    )));
                }
            };
            *slot = x;
        }
        if !(has_p && has_v) {
            return Err(PyKeyError::new_err(format!(
                "controller.step at t = {t_s} s returned no {}: payout_ref_m (m) and \
                 payout_rate_ref_m_s (m/s) are required",
                if has_p {
                    "payout_rate_ref_m_s"
                } else {
                    "payout_ref_m"
                }
            )));
        }
        Ok((cmd, blend))
    }
}

impl Controller for PyController {
    type Report = ControlReport;

    fn update(&mut self, t_s: f64, meas: &Measurements, op: &OperatorReference) -> ActuatorCommand {
        if self.error.is_some() {
            return ActuatorCommand::default();
        }
        match Python::attach(|py| self.call(py, t_s, meas, op)) {
            Ok((cmd, blend)) => {
                self.calls += 1;
                self.blend_gain = blend;
                self.usage.add(
                    self.dt_s,
                    cmd.payout_ref_m,
                    cmd.payout_rate_ref_m_s,
                    meas.tension_n,
                );
                cmd
            }
            Err(e) => {
                self.error = Some(e);
                ActuatorCommand::default()
            }
        }
    }

    fn step_report(&self) -> StepReport {
        StepReport {
            blend_gain: self.blend_gain,
        }
    }

    fn report(&self) -> ControlReport {
        ControlReport {
            winch_saturations: SaturationCounts {
                total_steps: self.calls,
                ..SaturationCounts::default()
            },
            winch_usage: self.usage,
            ..ControlReport::default()
        }
    }

    fn mode_name(&self) -> &str {
        "python"
    }

    fn stop_requested(&self) -> bool {
        self.error.is_some()
    }
}
