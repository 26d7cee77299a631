//! A [`Scenario`] -> the engine's [`EngineSetup`]: each section builds its
//! crate's object; this module passes between them what one section needs
//! from another (the tip's height for the wire's deck length and the
//! compensated reference, the winch's limits for the controller, the
//! payload's mass for the deck and seabed contact, the plan's deepest
//! point for the distributed wire's segments and the current's profile),
//! and the compensated lift of `[compensator]` on either wire.

use control::limiter::ActuatorLimits;
use control::running_wheel::RailWheel;
use control::sensor::SensorSuite;
use control::{ControllerParams, Feedforward};
use crane_kinematics::{HeldCrane, TipBodyMotion};
use liftsim_core::Vec3;
use sim_runner::Error;
use sim_runner::engine::{DeckContact, DeckTarget, EngineSetup, SetDown, Stock};
use sim_runner::metrics::{MetricsConfig, ResidualWindow};
use sim_runner::operation::{Operation, Phase};
use sim_runner::reference::ReferencePath;
use sim_runner::seabed_metrics::SeabedMetricsConfig;
use wire_winch::{CompensatedLift, CompensatedLine, LiftSystem, LineLift};

use liftsim_core::consts::STANDARD_GRAVITY_M_S2 as G_M_S2;

use crate::Scenario;

/// Deck contact stiffness, N/m, and damping ratio of the contact mode.
const DECK_STIFFNESS_N_M: f64 = 2.0e7;
const DECK_DAMPING_RATIO: f64 = 0.7;

/// The crane tip's motion relative to the vessel (BODY), joints at their
/// set points.
pub fn tip_body(s: &Scenario) -> Result<TipBodyMotion, Error> {
    Ok(s.crane.tip_body()?)
}

/// Wire, winch and payload, with the deck wire from the tip's height: the
/// hanging length at the surface is the tip's height above still water
/// (vessel at rest, level) less half the payload's height.
pub fn lift_system(s: &Scenario, tip: &TipBodyMotion) -> Result<LiftSystem, Error> {
    let hanging_length_at_surface_m = -tip.position_m.z() - 0.5 * s.payload.height_m();
    Ok(wire_winch::lift_system(
        &s.wire,
        &s.winch,
        s.payload.mass_kg,
        hanging_length_at_surface_m,
        G_M_S2,
    )?)
}

/// The lift with the scenario's compensator in its load path (`None`
/// without `[compensator]`): balanced for the weight it names, re-balanced
/// for the submerged weight.
pub fn compensated_lift(s: &Scenario, lift: LiftSystem) -> Result<Option<CompensatedLift>, Error> {
    let Some(c) = s.compensator else {
        return Ok(None);
    };
    let in_air = s.payload.weight_in_air_n(G_M_S2);
    let submerged = s.payload.submerged_weight_n(G_M_S2);
    let balance = c.balance_weight_n("compensator", in_air, submerged)?;
    Ok(Some(CompensatedLift::new(lift, c, balance, submerged)?))
}

/// The distributed wire `line` hanging from the scenario's crown-mounted
/// compensator (`None` without `[compensator]`), balanced as
/// [`compensated_lift`]'s.
pub fn compensated_line(s: &Scenario, line: LineLift) -> Result<Option<CompensatedLine>, Error> {
    let Some(c) = s.compensator else {
        return Ok(None);
    };
    let in_air = s.payload.weight_in_air_n(G_M_S2);
    let submerged = s.payload.submerged_weight_n(G_M_S2);
    let balance = c.balance_weight_n("compensator", in_air, submerged)?;
    Ok(Some(CompensatedLine::new(line, c, balance, submerged)?))
}

/// The distributed wire of scenario `s` on `lift` (`None` for the
/// one-segment wire): `wire.segments` segments (or its default from the
/// longest hanging wire of the plan), in the scenario's current.
pub fn line_lift(s: &Scenario, lift: &LiftSystem) -> Result<Option<LineLift>, Error> {
    let plan = s.plan()?;
    let longest = s.deepest_hanging_m(&plan);
    let line = wire_winch::line_lift(*lift, &s.wire, longest, s.payload.water_density_kg_m3)?;
    if !line.spec().is_distributed() {
        return Ok(None);
    }
    Ok(Some(match current_profile(s, &plan) {
        Some(c) => line.with_current(c),
        None => line,
    }))
}

/// The current of scenario `s`, sampled down to the plan's deepest point
/// (`None`: still water).
pub fn current_profile(
    s: &Scenario,
    plan: &Operation,
) -> Option<liftsim_core::current::CurrentProfile> {
    let c = s.current.as_ref()?;
    let deepest = plan
        .phases
        .iter()
        .filter_map(|p| p.target_depth_m())
        .fold(s.sea.depth_m.unwrap_or(0.0), f64::max);
    c.profile(deepest, s.sea.depth_m)
}

/// The controller's parameters: the compensators hold the payload against
/// the crane tip's (and the vessel's) position at rest, `tip_rest_up_m` and
/// 0, which is what a high-passed MRU signal is referred to.
pub fn controller_params(s: &Scenario, tip_rest_up_m: f64) -> ControllerParams {
    let k = &s.winch;
    let d = k.drive_limits();
    let winch = ActuatorLimits {
        max_speed_m_s: d.max_speed_m_s,
        max_accel_m_s2: d.max_accel_m_s2,
        max_power_w: d.max_power_w,
        max_torque_n_m: d.max_torque_n_m,
        drum_radius_m: k.drum_radius_m,
        drum_inertia_kg_m2: k.drum_inertia_kg_m2,
        ..ActuatorLimits::default()
    };
    s.control.params(winch, Some(tip_rest_up_m), Some(0.0))
}

/// Everything the engine needs for scenario `s`.
pub fn engine_setup(s: &Scenario) -> Result<(EngineSetup<Stock>, MetricsConfig), Error> {
    let sim = &s.simulation;
    let waves = s.sea.realisation()?;
    let v = &s.vessel;
    let table = crate::imports::table(s, "vessel", &v.rao_file, &v.import, || v.import_table())?;
    let vessel = v.vessel(&table, waves.components())?;
    let tip = tip_body(s)?;
    let lift = lift_system(s, &tip)?;
    let hydro = s.payload.hydro_model(G_M_S2)?;
    let controller = controller_params(s, -tip.position_m.z()).build(sim.dt_s)?;
    let sensors = SensorSuite::new(&s.measurement.suite(), sim.dt_s)?;
    let plan = s.plan()?;
    let reference = ReferencePath::new(&plan, s.payload.height_m());
    let deck = match &s.second_vessel {
        Some(v) => {
            let [x, y, z] = v.landing_point_body_m()?;
            let m = s.payload.mass_kg;
            let table = crate::imports::table(s, "second_vessel", &v.rao_file, &v.import, || {
                v.import_table()
            })?;
            Some(DeckTarget {
                vessel: v.vessel(&table, waves.components())?,
                point_body_m: Vec3::new(x, y, z),
                contact: DeckContact {
                    stiffness_n_m: DECK_STIFFNESS_N_M,
                    damping_n_s_m: 2.0 * DECK_DAMPING_RATIO * (DECK_STIFFNESS_N_M * m).sqrt(),
                },
            })
        }
        None => None,
    };
    let setup = EngineSetup {
        dt_s: sim.dt_s,
        duration_s: sim.duration_s,
        output_interval_s: sim.output_interval_s(),
        sea: waves,
        vessel,
        crane: HeldCrane { tip },
        lift,
        hydro,
        controller,
        sensors,
        reference,
        deck,
        grid_step_s: sim.prescribed_grid_step_s,
        max_omega_dt: sim_runner::engine::setup::MAX_OMEGA_DT,
        velocity_feedforward: s.control.feedforward == Feedforward::Velocity,
        initial_swing_rad: [
            s.payload.initial_swing_x_deg.to_radians(),
            s.payload.initial_swing_y_deg.to_radians(),
        ],
        running_wheel: s.control.running_wheel.map(RailWheel::new).transpose()?,
        current: current_profile(s, &plan),
        seabed: s
            .seabed_depth_m()
            .zip(s.seabed)
            .map(|(depth, b)| b.contact(depth, s.payload.mass_kg)),
        set_down: set_down(s, &plan),
        profile_depths_m: sim.profile_depths_m.clone(),
    };
    Ok((setup, metrics_config(s)))
}

/// The set-down of plan `op` as the engine runs it (`None` without one).
fn set_down(s: &Scenario, op: &Operation) -> Option<SetDown> {
    op.phases.iter().enumerate().find_map(|(i, p)| match *p {
        Phase::SetDown {
            tension_fraction, ..
        } => Some(SetDown {
            phase: i,
            tension_n: tension_fraction * s.payload.submerged_weight_n(G_M_S2),
        }),
        _ => None,
    })
}

/// What the metrics need from scenario `s`.
pub fn metrics_config(s: &Scenario) -> MetricsConfig {
    MetricsConfig {
        payload_height_m: s.payload.height_m(),
        weight_in_air_n: s.payload.weight_in_air_n(G_M_S2),
        slack_threshold_n: 0.0,
        residual_window: ResidualWindow::for_mode(s.control.mode),
        compensator_stroke_m: s.compensator.map(|c| c.stroke_m),
        seabed: s.seabed.map(|_| SeabedMetricsConfig {
            submerged_weight_n: s.payload.submerged_weight_n(G_M_S2),
            hold_window_s: s.plan().ok().and_then(|op| hold_before_set_down_s(&op, s)),
        }),
    }
}

/// The plan's hold just before its set-down, `[start, end]`, s, less
/// the speed changes either side.
fn hold_before_set_down_s(op: &Operation, s: &Scenario) -> Option<[f64; 2]> {
    let i = op
        .phases
        .iter()
        .position(|p| matches!(p, Phase::SetDown { .. }))?;
    let hold = i.checked_sub(1)?;
    if !matches!(op.phases[hold], Phase::Hold { .. }) {
        return None;
    }
    let path = ReferencePath::new(op, s.payload.height_m());
    let segs: Vec<_> = path.segments.iter().filter(|g| g.phase == hold).collect();
    let (mut t0, mut t1) = (segs.first()?.t_start_s, segs.last()?.t_end_s);
    // Without the speed changes that reach into it (`transitions =
    // "ramp"`): the heave is the payload's motion while the plan holds.
    for b in &path.blends {
        if b.t_start_s() < t0 && b.t_end_s() > t0 {
            t0 = b.t_end_s();
        }
        if b.t_start_s() < t1 && b.t_end_s() > t1 {
            t1 = b.t_start_s();
        }
    }
    (t1 > t0).then_some([t0, t1])
}
