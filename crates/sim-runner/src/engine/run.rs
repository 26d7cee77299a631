//! The step loop: measure, control, integrate, record.
//!
//! Per step `t -> t + dt`:
//! 1. the wire's tension at the payload at `t` ([`start_tension_n`]),
//!    the payout and the wire's angles give the true measurements, which
//!    go through the [`SensorSuite`] to the controller, which returns the
//!    command held over the step (the tip moves by its offsets);
//! 2. the prescribed inputs at `t + dt` are taken from the coarse grid
//!    ([`Prescribed`]) with the command's tip offsets, and those at
//!    `t + dt/2` interpolated ([`super::midpoint`]);
//! 3. one RK4 step of the payload-wire-winch state;
//! 4. the sample at `t` is folded into the metrics every step and recorded
//!    every `output_interval_s`; the wire's tension profile is recorded
//!    when the payload first reaches each profile depth;
//! 5. at the end of each coarse interval the sea's probe is moved to the
//!    payload ([`Prescribed::reanchor_ahead`]).
//!
//! Nothing in the loop allocates: the recorder's buffer is sized up front.

use std::ops::ControlFlow;
use std::time::Instant as WallClock;

use control::ControlReport;
use control::sensor::SensorSuite;
use liftsim_core::control::{Controller, Measurements, OperatorReference};
use liftsim_core::hydro::{HydroForceModel, HydroInput};
use liftsim_core::lift::{LiftModel, LiftOutputs, WinchCommand};
use liftsim_core::motion::TipOffset;
use liftsim_core::ode::{Rk4, Stage};
use liftsim_core::vessel::VesselMotion;
use liftsim_core::{Body, Ned, Vec3};
use wire_winch::{SaturationCounters, SlackMonitor};

use super::midpoint::midpoint;
use super::prescribed::{Instant, Prescribed};
use super::setup::{EngineSetup, Models};
use super::stage::{StageEval, StepDynamics, start_tension_n};
use crate::Error;
use crate::metrics::{Metrics, MetricsAccumulator, MetricsConfig};
use crate::reference::{ReferencePath, ReferencePoint};
use crate::sample::Sample;

/// What a run produces; `R` is the controller's report.
#[derive(Debug, Clone)]
pub struct RunOutput<R = ControlReport> {
    /// Samples at the output interval.
    pub samples: Vec<Sample>,
    /// Metrics folded over every step.
    pub metrics: Metrics,
    /// Slack periods and snap loads seen by the wire monitor (every step).
    pub slack: SlackMonitor,
    /// Winch drive saturations (every step).
    pub saturation: SaturationCounters,
    /// The controller's own report.
    pub control: R,
    /// Simulated time, s.
    pub sim_seconds: f64,
    /// Wall-clock time of the step loop, s.
    pub wall_seconds: f64,
    /// Steps taken.
    pub steps: u64,
    /// Largest offset of the passive running wheel from the nominal tip,
    /// m (`None` without a wheel).
    pub wheel_peak_offset_m: Option<f64>,
    /// When a set-down stopped paying out, s (`None` without a set-down,
    /// or when the wire never slackened to its tension).
    pub set_down_s: Option<f64>,
    /// The wire's tension profiles at the depths the payload reached of
    /// [`EngineSetup::profile_depths_m`], in depth order.
    pub profiles: Vec<crate::profile::TensionProfile>,
}

/// The lift state of models `M`.
type State<M> = <<M as Models>::Lift as LiftModel>::State;

/// A ready-to-run simulation of models `M`.
pub struct Engine<M: Models> {
    dt_s: f64,
    n_steps: u64,
    record_every: u64,
    prescribed: Prescribed<M>,
    lift: M::Lift,
    hydro: M::Hydro,
    controller: M::Controller,
    /// The controller's [`Controller::reads_wire_angles`], asked once.
    reads_wire_angles: bool,
    sensors: SensorSuite,
    reference: ReferencePath,
    payout0_m: f64,
    clearance0_m: f64,
    half_height_m: f64,
    state: State<M>,
    metrics_cfg: MetricsConfig,
    velocity_feedforward: bool,
    initial_swing_rad: [f64; 2],
    wheel: Option<control::running_wheel::RailWheel>,
    current: Option<liftsim_core::current::CurrentProfile>,
    seabed: Option<crate::seabed::Seabed>,
    set_down: Option<super::setup::SetDown>,
    profile_depths_m: Vec<f64>,
}

impl<M: Models> Engine<M> {
    /// Builds the engine: places the payload at rest under the crane tip
    /// with its lowest point at the reference's initial clearance above the
    /// still water level, and checks the time step.
    pub fn new(setup: EngineSetup<M>, metrics_cfg: MetricsConfig) -> Result<Self, Error> {
        let dt = liftsim_core::check::positive("simulation.dt_s", setup.dt_s)?;
        let duration = liftsim_core::check::positive("simulation.duration_s", setup.duration_s)?;
        let n_steps = (duration / dt).round() as u64;
        let record_every = ((setup.output_interval_s / dt).round() as u64).max(1);
        let half_height_m = 0.5 * setup.hydro.height_m();
        let clearance0_m = setup.reference.at(0.0).clearance_m;

        // Nominal payout: payload centre `clearance0 + h/2` above still
        // water under the tip of the vessel at rest; hanging length d from
        // d = payout - deck + m g payout / EA (wire-winch's statics).
        let rest = setup.vessel.at_rest();
        let tip_rest = liftsim_core::motion::CraneModel::tip_motion(
            &setup.crane,
            0.0,
            &rest,
            &TipOffset::default(),
        );
        let center_z = -(clearance0_m + half_height_m);
        let hang = center_z - tip_rest.position_m.z();
        if hang.is_nan() || hang <= 0.0 {
            return Err(liftsim_core::InvalidParameter::new(
                "operation.initial_clearance_m",
                clearance0_m,
                format!(
                    "puts the payload centre at or above the crane tip ({:.2} m above still water)",
                    -tip_rest.position_m.z()
                ),
            )
            .into());
        }
        let payout0 = setup.lift.payout_for_hanging_length_m(hang);

        // Shortest wire the plan asks for: highest reference clearance.
        let max_clearance = setup
            .reference
            .segments
            .iter()
            .map(|s| s.clearance_start_m)
            .fold(clearance0_m, f64::max);
        setup.validate_time_step((payout0 - (max_clearance - clearance0_m)).max(1.0))?;

        let prescribed = Prescribed::new(
            setup.sea,
            setup.vessel,
            setup.deck,
            setup.crane,
            dt,
            setup.grid_step_s,
            Vec3::new(tip_rest.position_m.x(), tip_rest.position_m.y(), 0.0),
        )?;
        let x_like = setup
            .lift
            .equilibrium_state(tip_rest.position_m, payout0, Vec3::zeros())?;
        let mut engine = Self {
            dt_s: dt,
            n_steps,
            record_every,
            prescribed,
            lift: setup.lift,
            hydro: setup.hydro,
            reads_wire_angles: setup.controller.reads_wire_angles(),
            controller: setup.controller,
            sensors: setup.sensors,
            reference: setup.reference,
            payout0_m: payout0,
            clearance0_m,
            half_height_m,
            state: x_like,
            metrics_cfg,
            velocity_feedforward: setup.velocity_feedforward,
            initial_swing_rad: setup.initial_swing_rad,
            wheel: setup.running_wheel,
            current: setup.current,
            seabed: setup.seabed,
            set_down: setup.set_down,
            profile_depths_m: setup.profile_depths_m,
        };
        // Start at rest relative to the tip at t = 0, hanging in
        // equilibrium under it (in air: no hydrostatic force).
        let start = engine.prescribed.instant(&TipOffset::default(), 0.0);
        let x = engine.start_state(&start, payout0, 0.0)?;
        let center = engine.lift.payload_position_m(&x);
        let bottom_up = -(center.z() + half_height_m);
        if bottom_up <= start.surface.elevation_up_m {
            return Err(liftsim_core::InvalidParameter::new(
                "operation.initial_clearance_m",
                clearance0_m,
                format!(
                    "the payload starts under water (its lowest point {bottom_up:.2} m, \
                     the surface {:.2} m above still water at t = 0): must start clear of the water",
                    start.surface.elevation_up_m
                ),
            )
            .into());
        }
        engine.prescribed.reanchor(center, &engine.hydro);
        engine.state = x;
        Ok(engine)
    }

    /// The payload hanging at rest relative to the tip `now.tip` at payout
    /// `payout_m`, with payout rate `payout_rate_m_s` (in air), swung out
    /// by the initial swing angles (BODY planes): the wire direction is
    /// that of gravity plus the horizontal force `m g tan(angle)` per axis.
    fn start_state(
        &self,
        now: &Instant,
        payout_m: f64,
        payout_rate_m_s: f64,
    ) -> Result<State<M>, Error> {
        let mg = self.lift.mass_kg() * self.lift.gravity_m_s2();
        let [sx, sy] = self.initial_swing_rad;
        let swing_body = Vec3::<Body>::new(mg * sx.tan(), mg * sy.tan(), 0.0);
        let swing: Vec3<Ned> = now.vessel_body_to_ned.apply(swing_body);
        let mut x = self
            .lift
            .equilibrium_state(now.tip.position_m, payout_m, swing)?;
        let v = now.tip.velocity_m_s;
        self.lift.set_velocities(
            &mut x,
            Vec3::new(v.x(), v.y(), v.z() + payout_rate_m_s),
            payout_rate_m_s,
        );
        Ok(x)
    }

    /// Initial payout (unstretched wire from the drum), m.
    pub fn initial_payout_m(&self) -> f64 {
        self.payout0_m
    }

    /// Number of steps the run takes.
    pub fn steps(&self) -> u64 {
        self.n_steps
    }

    /// The operator's reference at `t_s`, where the plan is at `now`
    /// (`self.reference.at(t_s)`): the plan's payout and rate; held from
    /// `stopped_s` on (a set-down that has slackened the wire).
    fn operator(
        &self,
        t_s: f64,
        now: &ReferencePoint,
        stopped_s: Option<f64>,
    ) -> (OperatorReference, f64) {
        let (r, rate) = match stopped_s {
            Some(ts) if t_s >= ts => (self.reference.at(ts), 0.0),
            _ => (*now, now.rate_up_m_s),
        };
        let op = OperatorReference {
            payout_m: self.payout0_m + (self.clearance0_m - r.clearance_m),
            payout_rate_m_s: -rate,
            clearance_m: Some(r.clearance_m),
        };
        (op, r.clearance_m)
    }

    /// The payout the operator adds at the plan's clearance `clearance_m`
    /// with the lift at state `x`, m: the change of the load path's static
    /// extension at the plan's submergence, taken off
    /// ([`LiftModel::static_extension_change_m`]: the operator lowers by
    /// the payload's depth). `None` for a load path of fixed length.
    fn extension_payout_m(&self, clearance_m: f64, x: &State<M>) -> Option<f64> {
        self.lift
            .static_extension_change_m(x, &|| self.static_load_n(clearance_m))
            .map(|change| -change)
    }

    /// The payload's weight less its buoyancy in still water with its
    /// lowest point `clearance_m` above the still water level, N.
    fn static_load_n(&self, clearance_m: f64) -> f64 {
        let still = self.hydro.evaluate(&HydroInput {
            center_m: Vec3::new(0.0, 0.0, -(clearance_m + self.half_height_m)),
            ..HydroInput::default()
        });
        self.lift.mass_kg() * self.lift.gravity_m_s2() + still.buoyancy_n.z()
    }

    /// True measurements at an instant, the wire's tension at the payload
    /// being `tension_n` (N).
    fn truth(&self, now: &Instant, x: &State<M>, tension_n: f64) -> Measurements {
        let tip = now.tip;
        let p = self.lift.payload_position_m(x);
        let v = self.lift.payload_velocity_m_s(x);
        let [payout_m, payout_rate_m_s] = self.lift.payout(x);
        let zeta = now.surface.elevation_up_m;
        // Wire angles in BODY axes (payload relative to the tip), NaN for
        // a controller that does not read them.
        let r = now.vessel_body_to_ned.inverse();
        let d: Vec3<Body> = r.apply(p - tip.position_m);
        let dv: Vec3<Body> = r.apply(v - tip.velocity_m_s);
        let [ax, ay, ax_rate, ay_rate] = if self.reads_wire_angles {
            let rate = |u: f64, du: f64| {
                let r2 = u * u + d.z() * d.z();
                if r2 > 0.0 {
                    (du * d.z() - u * dv.z()) / r2
                } else {
                    0.0
                }
            };
            [
                d.x().atan2(d.z()),
                d.y().atan2(d.z()),
                rate(d.x(), dv.x()),
                rate(d.y(), dv.y()),
            ]
        } else {
            [f64::NAN; 4]
        };
        let (deck_up, deck_rate, above_deck) = match &now.deck {
            Some(k) => (
                -k.position_m.z(),
                -k.velocity_m_s.z(),
                k.position_m.z() - (p.z() + self.half_height_m),
            ),
            None => (0.0, 0.0, f64::INFINITY),
        };
        Measurements {
            tip_up_m: -tip.position_m.z(),
            tip_rate_up_m_s: -tip.velocity_m_s.z(),
            tip_accel_up_m_s2: -tip.accel_m_s2.z(),
            vessel_heave_up_m: -now.vessel.position_m.z(),
            vessel_heave_rate_up_m_s: -now.vessel.position_rate_m_s.z(),
            wave_up_m: zeta,
            wave_rate_up_m_s: now.surface.rate_up_m_s,
            payload_depth_m: p.z(),
            payload_clearance_m: -(p.z() + self.half_height_m) - zeta,
            payload_above_deck_m: above_deck,
            tension_n,
            payout_m,
            payout_rate_m_s,
            deck_up_m: deck_up,
            deck_rate_up_m_s: deck_rate,
            wire_angle_x_rad: ax,
            wire_angle_y_rad: ay,
            wire_angle_rate_x_rad_s: ax_rate,
            wire_angle_rate_y_rad_s: ay_rate,
            hanging_length_m: d.norm(),
        }
    }

    fn sample(
        &self,
        now: &Instant,
        x: &State<M>,
        out: &LiftOutputs,
        eval: &StageEval,
        reference_m: f64,
    ) -> Sample {
        let zeta = now.surface.elevation_up_m;
        let p = self.lift.payload_position_m(x);
        let [payout_m, payout_rate_m_s] = self.lift.payout(x);
        let bottom_up = -(p.z() + self.half_height_m);
        // Full hydrodynamic force, including -A a_payload.
        let a_z = out.payload_accel_m_s2.z();
        let hydro_up = -(eval.hydro.total_n.z() - eval.hydro.added_mass.z_kg * a_z);
        Sample {
            t_s: now.t_s,
            // Filled when the sample is recorded (not used by the metrics).
            wave_at_origin_up_m: f64::NAN,
            wave_at_payload_up_m: zeta,
            tip_z_up_m: -now.tip.position_m.z(),
            payload_z_up_m: -p.z(),
            payload_to_surface_m: bottom_up - zeta,
            reference_payload_to_surface_m: reference_m,
            wire_tension_n: out.tension_n,
            hydro_force_up_n: hydro_up,
            winch_payout_m: payout_m - self.payout0_m,
            winch_speed_m_s: payout_rate_m_s,
            // Filled when the sample is recorded (not used by the metrics).
            swing_angle_rad: f64::NAN,
            tip_vz_up_m_s: -now.tip.velocity_m_s.z(),
            payload_vz_up_m_s: -self.lift.payload_velocity_m_s(x).z(),
            winch_accel_m_s2: out.drive.payout_accel_m_s2,
            winch_torque_n_m: out.drive.torque_n_m,
            winch_power_w: out.drive.power_w,
            control_alpha: self.controller.step_report().blend_gain,
            winch_saturated: out.drive.flags.any(),
            payload_to_deck_m: match &now.deck {
                Some(k) => bottom_up - (-k.position_m.z()),
                None => f64::NAN,
            },
            payload_to_seabed_m: eval.above_seabed_m,
            seabed_force_up_n: if self.seabed.is_some() {
                -eval.seabed_force_n.z()
            } else {
                f64::NAN
            },
            wire_top_tension_n: out.top_tension_n.unwrap_or(f64::NAN),
            deck_vz_up_m_s: match &now.deck {
                Some(k) => -k.velocity_m_s.z(),
                None => f64::NAN,
            },
            ..Sample::compensator_columns(out.compensator.as_ref())
        }
    }

    /// Runs to the end. `progress` is called now and then with the fraction
    /// done.
    pub fn run(
        self,
        progress: &mut dyn FnMut(f64),
    ) -> Result<RunOutput<<M::Controller as Controller>::Report>, Error> {
        self.run_until(&mut |f| {
            progress(f);
            ControlFlow::Continue(())
        })
    }

    /// As [`Engine::run`], and `progress` (called every 1 % of the steps
    /// and at the end, with the fraction done) may stop the run by
    /// returning [`ControlFlow::Break`]: the run then ends with
    /// [`Error::Interrupted`]. A controller's
    /// [`Controller::stop_requested`] ends it with
    /// [`Error::ControllerStopped`].
    pub fn run_until(
        mut self,
        progress: &mut dyn FnMut(f64) -> ControlFlow<()>,
    ) -> Result<RunOutput<<M::Controller as Controller>::Report>, Error> {
        let wall = WallClock::now();
        let dt = self.dt_s;
        let capacity = (self.n_steps / self.record_every + 2) as usize;
        let mut samples = Vec::with_capacity(capacity);
        let mut metrics = MetricsAccumulator::new(self.metrics_cfg);
        let mut slack = SlackMonitor::new(0.0);
        let mut saturation = SaturationCounters::default();
        let mut offset = TipOffset::default();
        // The second actuator's vertical command goes to an active element
        // in the load path when the lift has one, else to the crane tip.
        let active_load_path = self.lift.has_active_element();
        let mut load_path_offset = [0.0; 2];
        // The operator's payout for the load path's static extension
        // (a compensator's stroke change), m, and its speed limit, m/s.
        let mut extension_payout = 0.0;
        let extension_speed = self
            .reference
            .segments
            .iter()
            .map(|s| s.rate_up_m_s.abs())
            .fold(0.1, f64::max);
        let mut winch = WinchCommand {
            payout_ref_m: self.payout0_m,
            ..WinchCommand::default()
        };
        let mut cur = self.prescribed.instant(&offset, 0.0);
        // The tip offset `cur.tip` is displaced by.
        let mut cur_offset = Prescribed::<M>::offset_at(&offset, 0.0);
        let progress_every = (self.n_steps / 100).max(1);
        // The next steps that record a sample and report progress (counted,
        // not found by an integer division every step).
        let mut next_record = 0;
        let mut next_progress = progress_every;
        let mut x = self.state.clone();
        let mut rk4 = Rk4::new(&x);
        // A set-down: whether the payload has touched the seabed, and when
        // the operator stopped paying out.
        let mut touched = false;
        let mut stopped_s: Option<f64> = None;
        let mut profiles =
            crate::profile::ProfileRecorder::new(&self.profile_depths_m, self.lift.max_segments());
        for n in 0..=self.n_steps {
            let t = n as f64 * dt;
            // 1. measure and control at t.
            // The plan at t, once per step.
            let plan_now = self.reference.at(t);
            let (mut op, reference_m) = self.operator(t, &plan_now, stopped_s);
            if let Some(target) = self.extension_payout_m(reference_m, &x) {
                // Paid out no faster than the plan's fastest speed.
                let step =
                    (target - extension_payout).clamp(-extension_speed * dt, extension_speed * dt);
                op.payout_m += extension_payout;
                op.payout_rate_m_s += step / dt;
                extension_payout += step;
            }
            let tension_prev_n = start_tension_n(&self.lift, &cur, winch, load_path_offset, &x);
            let mut truth = self.truth(&cur, &x, tension_prev_n);
            if offset.position_m.z() != 0.0 || offset.velocity_m_s.z() != 0.0 {
                // The compensators see the tip's motion without the second
                // actuator's own vertical offset (control::measurements:
                // payload_up = tip_up + secondary_offset_up - payout), else
                // the offset would feed back into its own reference.
                let horizontal = TipOffset {
                    position_m: Vec3::new(offset.position_m.x(), offset.position_m.y(), 0.0),
                    velocity_m_s: Vec3::new(offset.velocity_m_s.x(), offset.velocity_m_s.y(), 0.0),
                };
                let nominal = self.prescribed.tip(&cur, &horizontal, dt);
                truth.tip_up_m = -nominal.position_m.z();
                truth.tip_rate_up_m_s = -nominal.velocity_m_s.z();
                truth.tip_accel_up_m_s2 = -nominal.accel_m_s2.z();
            }
            let meas = self.sensors.measure(&truth);
            let cmd = self.controller.update(t, &meas, &op);
            if self.controller.stop_requested() {
                return Err(Error::ControllerStopped { t_s: t });
            }
            winch = if self.velocity_feedforward {
                WinchCommand {
                    payout_ref_m: cmd.payout_ref_m,
                    payout_rate_ff_m_s: cmd.payout_rate_ref_m_s,
                    motor_force_ff_n: self.lift.winch_inertia_kg() * cmd.payout_accel_ref_m_s2,
                    brake: false,
                }
            } else {
                WinchCommand {
                    payout_ref_m: cmd.payout_ref_m,
                    payout_rate_ff_m_s: op.payout_rate_m_s,
                    motor_force_ff_n: 0.0,
                    brake: false,
                }
            };
            let secondary_down = [
                -cmd.secondary_offset_up_ref_m,
                -cmd.secondary_offset_up_rate_ref_m_s,
            ];
            let tip_down = if active_load_path {
                load_path_offset = secondary_down;
                [0.0; 2]
            } else {
                secondary_down
            };
            offset = TipOffset {
                position_m: Vec3::new(cmd.tip_offset_x_cmd_m, cmd.tip_offset_y_cmd_m, tip_down[0]),
                velocity_m_s: Vec3::new(
                    cmd.tip_velocity_x_cmd_m_s,
                    cmd.tip_velocity_y_cmd_m_s,
                    tip_down[1],
                ),
            };
            if let Some(w) = &mut self.wheel {
                let payload = self.lift.payload_position_m(&x);
                let (u0, u_rate) = w.step(
                    &wheel_input(&cur, payload, tension_prev_n, w, self.lift.gravity_m_s2()),
                    dt,
                );
                let [ex, ey] = w.config().axis_body();
                offset.position_m += Vec3::new(ex * u0, ey * u0, 0.0);
                offset.velocity_m_s += Vec3::new(ex * u_rate, ey * u_rate, 0.0);
            }
            // The controller's offset moves the tip (unchanged when it is
            // the one `cur` was evaluated with).
            if Prescribed::<M>::offset_at(&offset, 0.0) != cur_offset {
                cur.tip = self.prescribed.tip(&cur, &offset, 0.0);
            }
            if n == 0 {
                // Start in the state the controller asks for: the payload
                // hangs in equilibrium at the commanded payout, moving with
                // the tip less the commanded payout rate (no start-up jolt).
                x = self.start_state(&cur, cmd.payout_ref_m, cmd.payout_rate_ref_m_s)?;
            }

            // 2. record at t with the command in force. The reference's and
            //    the feed-forward's slopes over the step: a backward
            //    difference from the controller; the operator's exact
            //    acceleration for position feed-forward.
            let finite_or_zero = |a: f64| if a.is_finite() { a } else { 0.0 };
            let payout_ref_accel_m_s2 = finite_or_zero(cmd.payout_accel_ref_m_s2);
            let mut dynamics = StepDynamics::<M> {
                lift: &self.lift,
                hydro: &self.hydro,
                deck: self.prescribed.deck().map(|d| d.contact),
                current: self.current.as_ref(),
                seabed: self.seabed,
                dt_s: dt,
                stages: [&cur; 3],
                winch,
                payout_ref_rate_m_s: cmd.payout_rate_ref_m_s,
                payout_ref_accel_m_s2,
                payout_rate_ff_rate_m_s2: if self.velocity_feedforward {
                    payout_ref_accel_m_s2
                } else {
                    finite_or_zero(-plan_now.accel_up_m_s2)
                },
                load_path_offset,
            };
            let (out, eval) = dynamics.outputs(Stage::Start, &x);
            let s = self.sample(&cur, &x, &out, &eval, reference_m);
            metrics.push(&s);
            slack.update(t, out.tension_n);
            saturation.record(&out.drive.flags);
            let record = n == next_record;
            if record {
                next_record += self.record_every;
            }
            if (record || n == self.n_steps) && samples.len() < capacity {
                samples.push(Sample {
                    wave_at_origin_up_m: self.prescribed.wave_at_origin_up_m(),
                    swing_angle_rad: out.swing.total_rad(),
                    ..s
                });
            }
            if !s.payload_z_up_m.is_finite() || !out.tension_n.is_finite() {
                return Err(Error::Diverged { t_s: t });
            }
            if profiles.pending() {
                let depth = -s.payload_z_up_m + self.half_height_m;
                profiles.observe(t, depth, &self.lift, &x, &eval.input);
            }
            if let Some(sd) = &self.set_down
                && stopped_s.is_none()
            {
                touched |= eval.above_seabed_m <= 0.0;
                if touched && out.tension_n <= sd.tension_n && plan_now.phase == sd.phase {
                    stopped_s = Some(t);
                }
            }
            if n == self.n_steps {
                break;
            }

            // 3. prescribed inputs at t + dt, and at t + dt/2 interpolated
            //    from both ends of the step.
            self.prescribed.advance();
            let end = self.prescribed.instant(&offset, dt);
            let mid = midpoint(&cur, &end, dt, self.prescribed.sea_midpoint());

            // 4. integrate.
            dynamics.stages = [&cur, &mid, &end];
            rk4.step(&mut x, dt, |stage, xs, dx| {
                dynamics.derivative(stage, xs, dx)
            });
            cur = end;
            cur_offset = Prescribed::<M>::offset_at(&offset, dt);
            self.lift
                .between_steps(&mut x, cur.tip.position_m, cur.tip.velocity_m_s);

            // 5. move the sea's probe to the payload at the end of a coarse
            //    interval.
            if self.prescribed.reanchor_due() {
                let (p, v) = (
                    self.lift.payload_position_m(&x),
                    self.lift.payload_velocity_m_s(&x),
                );
                self.prescribed.reanchor_ahead(p, v, &self.hydro, &mut cur);
            }
            if n + 1 == next_progress {
                next_progress += progress_every;
                if progress((n + 1) as f64 / self.n_steps as f64).is_break() {
                    return Err(Error::Interrupted {
                        t_s: (n + 1) as f64 * dt,
                    });
                }
            }
        }
        if progress(1.0).is_break() {
            return Err(Error::Interrupted {
                t_s: self.n_steps as f64 * dt,
            });
        }
        let wall_seconds = wall.elapsed().as_secs_f64();
        Ok(RunOutput {
            samples,
            metrics: metrics.finish(),
            slack,
            saturation,
            control: self.controller.report(),
            sim_seconds: self.n_steps as f64 * dt,
            wall_seconds,
            steps: self.n_steps,
            wheel_peak_offset_m: self.wheel.as_ref().map(|w| w.peak_offset_m()),
            set_down_s: stopped_s,
            profiles: profiles.into_profiles(),
        })
    }
}

/// The forces on the running wheel at instant `now` for the payload at
/// `payload_m` (NED) with wire tension `tension_n`: the wire's pull on the
/// sheave and the tip's specific force, both along the rail (BODY).
fn wheel_input(
    now: &Instant,
    payload_m: Vec3<Ned>,
    tension_n: f64,
    wheel: &control::running_wheel::RailWheel,
    gravity_m_s2: f64,
) -> control::running_wheel::RailWheelInput {
    let to_body = now.vessel_body_to_ned.inverse();
    let wire: Vec3<Body> = to_body.apply(payload_m - now.tip.position_m);
    let n = wire.norm();
    let specific: Vec3<Body> =
        to_body.apply(now.tip.accel_m_s2 - Vec3::<Ned>::new(0.0, 0.0, gravity_m_s2));
    let [ax, ay] = wheel.config().axis_body();
    let along = |v: Vec3<Body>| ax * v.x() + ay * v.y();
    control::running_wheel::RailWheelInput {
        wire_force_along_n: if n > 0.0 {
            tension_n.max(0.0) * along(wire) / n
        } else {
            0.0
        },
        tip_specific_force_along_m_s2: along(specific),
    }
}
