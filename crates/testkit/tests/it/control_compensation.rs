//! The end-to-end compensation figures with the full runner
//! (waves, vessel RAOs, crane tip, elastic wire, winch loop, payload
//! pendulum, hydrodynamics): docs/control.md, "End-to-end figures".
//!
//! Scenarios: data/scenarios/control-{heave,wave-sync,blended,prediction}-ss5.toml
//! (the thesis's tip at BODY (-5, 20, -25) m, its sphere and sea state 5,
//! ideal sensors, a stiff unlimited winch with velocity feed-forward).
//! "Ideal actuators" includes active pendulum damping with a horizontal
//! tip actuator whose limits never bind (the scenarios' `[control.pendulum]`,
//! damping ratio 1, the control crate's `PendulumDamper`): without it the payload's
//! pendulum, excited near its resonance (0.72 rad/s for the 18.75 m
//! hanging length) by the tip's horizontal motion, moves the payload
//! vertically by `L (1 - cos theta)` more than the tip moves, and no
//! winch-only compensator can remove that (checked below against the
//! swing angle). Every reference value is computed independently of the
//! compensator (tip minus vessel heave, the pendulum drop, the wave RMS),
//! never copied from a run.

use liftsim_testkit::control_harness::*;

/// Payload (sphere) height, m.
const H_M: f64 = 2.5;

fn heave_case(mode: &str) -> liftsim_scenario::Scenario {
    with_mode("control-heave-ss5", mode, &[])
}

#[test]
fn heave_with_ideal_actuators_reaches_98_percent_in_ss5_and_heave_only_leaves_the_roll_pitch_part()
{
    let heave = run(&heave_case("heave"));
    let only = run(&heave_case("heave-only"));
    let e = heave
        .run
        .metrics
        .compensation_efficiency
        .expect("efficiency");
    let e_only = only
        .run
        .metrics
        .compensation_efficiency
        .expect("efficiency");
    assert!(e >= 0.98, "heave efficiency {e}");
    // heave-only misses the tip's motion relative to the vessel's heave
    // (roll and pitch through the lever arm): its residual is that part,
    // measured independently as RMS(tip - heave) about its mean.
    let lever: Vec<f64> = only
        .steps
        .iter()
        .map(|s| s.tip_up_m - s.vessel_heave_up_m)
        .collect();
    let lever_rms = std(&lever);
    let r_only = only.run.metrics.payload_residual_rms_m.expect("residual");
    let r = heave.run.metrics.payload_residual_rms_m.expect("residual");
    // residual^2 = lever part^2 + what heave also leaves (uncorrelated).
    let expected = (lever_rms * lever_rms + r * r).sqrt();
    assert!(
        (r_only - expected).abs() < 0.05 * expected,
        "heave-only residual {r_only} vs roll/pitch part {lever_rms} (+ {r} in quadrature)"
    );
    assert!(
        e - e_only > 0.3,
        "heave {e} vs heave-only {e_only}: roll and pitch must show"
    );
}

#[test]
fn without_pendulum_damping_the_residual_is_the_pendulum_drop() {
    let o = run_with(&heave_case("heave"), undamped, 0.0);
    let m = &o.run.metrics;
    let r = m.payload_residual_rms_m.expect("residual");
    // Vertical motion of the swing L (1 - cos theta) from the recorded
    // swing angle and hanging length (not from the compensator).
    let drop = rms(o.run.samples.iter().map(pendulum_drop_m));
    assert!(
        (r - drop).abs() < 0.1 * drop,
        "residual {r} vs pendulum drop {drop}"
    );
    // ... and it is larger than the tip's whole vertical motion.
    assert!(r > m.tip_heave_rms_m, "{r} vs tip {}", m.tip_heave_rms_m);
}

#[test]
fn wave_sync_keeps_the_payload_to_surface_error_below_5_percent_of_the_wave() {
    let o = run(&scenario("control-wave-sync-ss5", &[]));
    let above: Vec<&sim_runner::Sample> = o
        .run
        .samples
        .iter()
        .filter(|s| s.payload_to_surface_m > 0.0)
        .collect();
    assert_eq!(above.len(), o.run.samples.len(), "payload stays above");
    let err = rms(above
        .iter()
        .map(|s| s.payload_to_surface_m - s.reference_payload_to_surface_m));
    let wave: Vec<f64> = above.iter().map(|s| s.wave_at_payload_up_m).collect();
    let ratio = err / std(&wave);
    assert!(ratio < 0.05, "error {err} m, ratio {ratio}");
}

/// Largest step-to-step change of the winch payout reference over the steps
/// within 0.25 m (clearance) of either blend boundary (bottom at the
/// surface, top at the surface), m, and the number of such steps.
fn max_reference_step_at_boundaries(o: &Outcome) -> (f64, usize) {
    let near = |c: f64| c.abs() < 0.25 || (c + H_M).abs() < 0.25;
    let mut worst = 0.0f64;
    let mut n = 0;
    for w in o.steps.windows(2) {
        if near(w[0].clearance_m) || near(w[1].clearance_m) {
            worst = worst.max((w[1].payout_ref_m - w[0].payout_ref_m).abs());
            n += 1;
        }
    }
    (worst, n)
}

/// Largest step-to-step change of the winch payout *rate* reference over
/// the steps within 0.25 m of either blend boundary, m/s.
fn max_rate_step_at_boundaries(o: &Outcome) -> f64 {
    let near = |c: f64| c.abs() < 0.25 || (c + H_M).abs() < 0.25;
    o.steps
        .windows(2)
        .filter(|w| near(w[0].clearance_m) || near(w[1].clearance_m))
        .map(|w| (w[1].payout_rate_ref_m_s - w[0].payout_rate_ref_m_s).abs())
        .fold(0.0, f64::max)
}

#[test]
fn blended_winch_reference_is_continuous_at_the_splash_zone_boundaries() {
    let mut rate_steps = Vec::new();
    for shape in ["linear", "smooth-step"] {
        let a = format!("control.alpha_shape=\"{shape}\"");
        let coarse = run(&scenario("control-blended-ss5", &[&a]));
        let fine = run(&scenario(
            "control-blended-ss5",
            &[&a, "simulation.dt_s=0.0025"],
        ));
        let (d1, n1) = max_reference_step_at_boundaries(&coarse);
        let (d2, n2) = max_reference_step_at_boundaries(&fine);
        assert!(n1 > 10 && n2 > 20, "{shape}: boundary steps {n1} {n2}");
        // A continuous reference moves O(dt) per step: at most 10 m/s here
        // (a jump of the blend would move it by kappa zeta, ~1 m, at once).
        assert!(d1 < 10.0 * 0.005, "{shape}: step {d1} m at dt 0.005");
        // ... and halving the step halves it (a jump would not shrink).
        assert!(
            d2 < 0.65 * d1,
            "{shape}: step {d2} m at dt 0.0025 vs {d1} m at 0.005"
        );
        rate_steps.push((
            max_rate_step_at_boundaries(&coarse),
            max_rate_step_at_boundaries(&fine),
        ));
    }
    // The rate reference: the linear shape's slope jumps at the boundaries
    // (alpha' = 1/h_p inside, 0 outside), so its rate steps by about
    // kappa zeta c_dot / h_p (tenths of m/s here) whatever the time step;
    // the smooth-step's slope is zero at both ends, so its rate has no
    // kink there: its largest step must be far below the linear one at
    // both time steps. (It does not halve with dt at the engine's wave
    // anchor interval of 2 steps: the measured surface elevation steps a
    // little at each re-anchoring, docs/control.md "Blending".)
    let [(l1, l2), (s1, s2)] = [rate_steps[0], rate_steps[1]];
    assert!(
        l1 > 0.1 && l2 > 0.1,
        "linear: rate steps {l1} {l2} m/s (expected the kink)"
    );
    assert!(
        s1 < 0.25 * l1 && s2 < 0.25 * l2,
        "smooth-step rate steps {s1} {s2} m/s vs linear {l1} {l2} m/s"
    );
}

#[test]
fn predictor_recovers_most_of_the_efficiency_lost_to_half_a_second_of_delay() {
    let (ideal, delayed, predicted) = prediction_cases();
    let eff = |o: &Outcome| o.run.metrics.compensation_efficiency.expect("efficiency");
    let e_ideal = eff(&run(&ideal));
    let e_delay = eff(&run(&delayed));
    let e_pred = eff(&run(&predicted));
    // Delaying the measurement is the same as delaying the command here
    // (hold phase: the law is linear and time-invariant in the tip motion).
    let e_cmd = eff(&run_with(&ideal, |_| {}, 0.5));
    assert!(
        (e_cmd - e_delay).abs() < 0.005,
        "command delay {e_cmd} vs measurement delay {e_delay}"
    );
    let lost = e_ideal - e_delay;
    assert!(
        lost > 0.2,
        "the delay must cost something: {e_ideal} -> {e_delay}"
    );
    // Over the whole run, including the first ~35 s before the first fit.
    let recovered = (e_pred - e_delay) / lost;
    assert!(
        recovered >= 0.5,
        "recovered {recovered}: ideal {e_ideal}, delayed {e_delay}, predicted {e_pred}"
    );
}
