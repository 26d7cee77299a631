//! Shared harness of the issue-5 end-to-end figures: used by
//! `tests/control_compensation.rs` and by
//! `examples/control_compensation.rs` (through `#[path]`), so that the
//! tests and the documented numbers come from the same runs.
//!
//! A run is the full runner (`liftsim_scenario::build::engine_setup` and the
//! engine) with two things a scenario file cannot say: the control crate's
//! [`ControllerParams`] may be changed (e.g. the scenario's pendulum damping
//! switched off, or another damping ratio), and the controller is wrapped
//! in [`Recording`], which logs the winch reference of every step and can
//! delay the whole command by a whole number of steps (an actuator delay).

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};

use control::{
    ActuatorCommand, ControlReport, Controller, ControllerParams, Measurements, OperatorReference,
    StepReport, StockController,
};
use liftsim_scenario::Scenario;
use liftsim_scenario::build::{controller_params, engine_setup, tip_body};
use sim_runner::Sample;
use sim_runner::engine::{Engine, RunOutput};

pub use crate::scenarios::bundled as scenario;

/// Bundled scenario `name` with `control.mode` set to `mode` and the
/// `extra` overrides.
pub fn with_mode(name: &str, mode: &str, extra: &[&str]) -> Scenario {
    let m = format!("control.mode=\"{mode}\"");
    let mut sets = vec![m.as_str()];
    sets.extend_from_slice(extra);
    scenario(name, &sets)
}

/// The prediction figure's three cases of `control-prediction-ss5`:
/// `(no delay, 0.5 s measurement delay, delay + predictor)`.
pub fn prediction_cases() -> (Scenario, Scenario, Scenario) {
    let name = "control-prediction-ss5";
    (
        scenario(
            name,
            &[
                "control.prediction_horizon_s=0.0",
                "measurement.motion_delay_s=0.0",
            ],
        ),
        scenario(name, &["control.prediction_horizon_s=0.0"]),
        scenario(name, &[]),
    )
}

/// One step of the controller as the engine saw it.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Time, s.
    pub t_s: f64,
    /// Winch payout reference handed to the winch, m.
    pub payout_ref_m: f64,
    /// Winch payout rate reference, m/s.
    pub payout_rate_ref_m_s: f64,
    /// The operator's payout reference p*, m.
    pub operator_payout_m: f64,
    /// Measured tip height, m up.
    pub tip_up_m: f64,
    /// Measured wave elevation under the payload, m up.
    pub wave_up_m: f64,
    /// Measured clearance of the payload's lowest point above the surface, m.
    pub clearance_m: f64,
    /// Measured vessel heave at its origin, m up.
    pub vessel_heave_up_m: f64,
    /// Commanded horizontal tip offsets (pendulum damper), m, BODY x and y.
    pub tip_offset_m: [f64; 2],
}

/// A controller wrapper that logs every step and optionally delays the
/// command by `delay_steps` steps (the first `delay_steps` steps get the
/// first command).
pub struct Recording {
    inner: StockController,
    log: Arc<Mutex<Vec<Step>>>,
    queue: VecDeque<ActuatorCommand>,
    delay_steps: usize,
}

impl Controller for Recording {
    type Report = ControlReport;

    fn update(&mut self, t_s: f64, meas: &Measurements, op: &OperatorReference) -> ActuatorCommand {
        let fresh = self.inner.update(t_s, meas, op);
        if self.queue.is_empty() {
            for _ in 0..self.delay_steps {
                self.queue.push_back(fresh);
            }
        }
        self.queue.push_back(fresh);
        let cmd = self.queue.pop_front().unwrap_or(fresh);
        if let Ok(mut log) = self.log.lock() {
            log.push(Step {
                t_s,
                payout_ref_m: cmd.payout_ref_m,
                payout_rate_ref_m_s: cmd.payout_rate_ref_m_s,
                operator_payout_m: op.payout_m,
                tip_up_m: meas.tip_up_m,
                wave_up_m: meas.wave_up_m,
                clearance_m: meas.payload_clearance_m,
                vessel_heave_up_m: meas.vessel_heave_up_m,
                tip_offset_m: [cmd.tip_offset_x_cmd_m, cmd.tip_offset_y_cmd_m],
            });
        }
        cmd
    }

    fn report(&self) -> ControlReport {
        self.inner.report()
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

/// A run's engine output and the per-step controller log.
pub struct Outcome {
    /// The engine's output (samples every `output_interval_s`, metrics
    /// folded every step).
    pub run: RunOutput,
    /// One entry per step.
    pub steps: Vec<Step>,
}

/// Runs `s` with its controller configuration changed by `tweak` and the
/// command delayed by `command_delay_s` (rounded to whole steps).
pub fn run_with(
    s: &Scenario,
    tweak: impl FnOnce(&mut ControllerParams),
    command_delay_s: f64,
) -> Outcome {
    let (setup, metrics) = engine_setup(s).expect("engine setup");
    let tip_rest_up_m = -tip_body(s).expect("tip").position_m.z();
    let mut cfg = controller_params(s, tip_rest_up_m);
    tweak(&mut cfg);
    let log = Arc::new(Mutex::new(Vec::new()));
    let setup = setup.with_controller(Recording {
        inner: cfg.build(s.simulation.dt_s).expect("controller"),
        log: Arc::clone(&log),
        queue: VecDeque::new(),
        delay_steps: (command_delay_s / s.simulation.dt_s).round() as usize,
    });
    let run = Engine::new(setup, metrics)
        .expect("engine")
        .run(&mut |_| {})
        .expect("run");
    let steps = std::mem::take(&mut *log.lock().expect("log"));
    Outcome { run, steps }
}

/// Runs `s` as the runner does (no change, no delay), with the log.
pub fn run(s: &Scenario) -> Outcome {
    run_with(s, |_| {}, 0.0)
}

/// Switches the scenario's active pendulum damping off.
pub fn undamped(c: &mut ControllerParams) {
    c.pendulum = None;
}

/// Active pendulum damping on both axes with target damping ratio `zeta`
/// and an ideal (unlimited) horizontal tip actuator.
pub fn ideal_pendulum_damping(zeta: f64) -> control::pendulum::PendulumDampingConfig {
    control::pendulum::PendulumDampingConfig {
        damping_ratio: zeta,
        max_speed_m_s: 1.0e3,
        max_accel_m_s2: None,
        max_offset_m: 1.0e3,
        ..Default::default()
    }
}

/// Root mean square of `x` about zero.
pub fn rms(x: impl Iterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for v in x {
        s += v * v;
        n += 1;
    }
    if n == 0 {
        f64::NAN
    } else {
        (s / n as f64).sqrt()
    }
}

/// RMS of `x` about its mean.
pub fn std(x: &[f64]) -> f64 {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    rms(x.iter().map(|v| v - m))
}

/// The compensation figures of `summary.json` (same definitions as
/// `sim_runner::metrics`: tip RMS about its mean, residual RMS of payload
/// bottom minus reference about zero) over the recorded samples with
/// `t0_s <= t <= t1_s`: `(tip_rms_m, residual_rms_m, efficiency)`.
pub fn efficiency_in(samples: &[Sample], h_m: f64, t0_s: f64, t1_s: f64) -> (f64, f64, f64) {
    let w: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.t_s >= t0_s && s.t_s <= t1_s)
        .collect();
    let tip: Vec<f64> = w.iter().map(|s| s.tip_z_up_m).collect();
    let tip_rms = std(&tip);
    let resid = rms(w
        .iter()
        .map(|s| s.payload_z_up_m - 0.5 * h_m - s.reference_payload_to_surface_m));
    (tip_rms, resid, 1.0 - resid / tip_rms)
}

/// Vertical drop of a pendulum of the sample's hanging length at its swing
/// angle, `L (1 - cos theta)`, m (the part of the payload's vertical motion
/// that is not tip motion). `L` from the tip and payload heights and the
/// angle: `L cos theta = tip - payload`.
pub fn pendulum_drop_m(s: &Sample) -> f64 {
    let c = s.swing_angle_rad.cos();
    let l = (s.tip_z_up_m - s.payload_z_up_m) / c;
    l * (1.0 - c)
}
