//! The operator's reference path with acceleration-limited transitions
//! (`operation.transitions = "ramp"`, `operation.max_accel_m_s2`):
//! continuity of the speed, the acceleration bound and the rate checked by
//! finite differences, phase timing against a hand-computed plan, bad
//! values rejected by name, and end to end: a stiff winch stops the
//! submerged payload at the end of the lowering without slackening the
//! wire, where the thesis's speed step slackens and snaps it.

use sim_runner::operation::Transitions;
use std::path::Path;

use liftsim_scenario::{ReferencePath, Scenario, parse_scenario, resolve_scenario_path};
use liftsim_testkit::scenarios::{bundled as scenario, bundled_run};

fn path_of(s: &Scenario) -> ReferencePath {
    ReferencePath::new(&s.plan().unwrap(), s.payload.height_m())
}

/// The thesis plan by hand (thesis-ss3..6, a 2.5 m sphere): start 5 m
/// clear, hold to 10 s, 0.2 m/s until the bottom is 3.5 m deep (8.5 m:
/// 52.5 s), 0.5 m/s to 20 m (16.5 m: 85.5 s), then hold. Knots (t, c).
const THESIS_KNOTS: [(f64, f64); 4] = [(0.0, 5.0), (10.0, 5.0), (52.5, -3.5), (85.5, -20.0)];

fn hand_clearance(t: f64) -> f64 {
    for w in THESIS_KNOTS.windows(2) {
        let ((t0, c0), (t1, c1)) = (w[0], w[1]);
        if t <= t1 {
            return c0 + (c1 - c0) * (t - t0) / (t1 - t0);
        }
    }
    THESIS_KNOTS[3].1
}

/// Every bundled plan, as (name, path): the thesis plan at several
/// accelerations and the landing plan of the vessel-to-vessel transfer.
fn ramp_paths() -> Vec<(String, ReferencePath)> {
    let mut v = Vec::new();
    for a in ["0.05", "0.2", "1.0"] {
        let s = scenario("thesis-ss3", &[&format!("operation.max_accel_m_s2={a}")]);
        v.push((format!("thesis a={a}"), path_of(&s)));
    }
    for name in ["thesis-ss5", "moonpool-ss5", "v2v-transfer", "regular-wave"] {
        let s = scenario(name, &[]);
        v.push((name.to_string(), path_of(&s)));
    }
    v
}

fn end_of(r: &ReferencePath) -> f64 {
    r.timed_end_s() + 10.0
}

#[test]
fn default_is_a_ramp_of_0_2_m_s2() {
    let s = scenario("thesis-ss3", &[]);
    assert_eq!(s.operation.transitions, Transitions::Ramp);
    assert_eq!(s.operation.max_accel_m_s2, 0.2);
    let r = path_of(&s);
    // 3 speed changes (start, change and stop of lowering).
    assert_eq!(r.blends.len(), 3);
}

#[test]
fn speed_is_continuous_across_every_boundary() {
    let eps = 1e-7;
    for (name, r) in ramp_paths() {
        let a = r.max_accel_m_s2.expect("ramp");
        let mut times: Vec<f64> = r.segments.iter().map(|s| s.t_end_s).collect();
        for b in &r.blends {
            times.extend([b.t_start_s(), b.t_end_s()]);
        }
        for t in times {
            let jump = (r.at(t + eps).rate_up_m_s - r.at(t - eps).rate_up_m_s).abs();
            assert!(
                jump <= 2.0 * eps * a + 1e-12,
                "{name}: speed jumps by {jump} m/s at t = {t} s"
            );
            let cj = (r.at(t + eps).clearance_m - r.at(t - eps).clearance_m).abs();
            assert!(
                cj <= 2.0 * eps * 10.0,
                "{name}: clearance jumps by {cj} m at {t}"
            );
        }
    }
    // The thesis's steps do jump (the check above can fail).
    let s = scenario("thesis-ss3", &["operation.transitions=\"step\""]);
    let r = path_of(&s);
    let jump = r.at(85.5 + eps).rate_up_m_s - r.at(85.5 - eps).rate_up_m_s;
    assert!((jump - 0.5).abs() < 1e-12, "step of the stop: {jump}");
}

#[test]
fn acceleration_bounded_and_rate_is_the_derivative_by_finite_differences() {
    let h = 1e-3;
    for (name, r) in ramp_paths() {
        let a = r.max_accel_m_s2.expect("ramp");
        let n = (end_of(&r) / h) as usize;
        let mut max_fd_accel: f64 = 0.0;
        for i in 1..n {
            let t = i as f64 * h + 0.37e-3; // off the phase boundaries' grid
            let (m, p0, p) = (r.at(t - h), r.at(t), r.at(t + h));
            // Central difference of the clearance vs the rate: exact for a
            // quadratic, off by <= a h / 2 where the acceleration switches.
            let fd = (p.clearance_m - m.clearance_m) / (2.0 * h);
            assert!(
                (fd - p0.rate_up_m_s).abs() <= 0.5 * a * h + 1e-9,
                "{name}: rate {} vs finite difference {fd} at t = {t}",
                p0.rate_up_m_s
            );
            // Second difference of the clearance bounded by the limit.
            let acc = (p.clearance_m - 2.0 * p0.clearance_m + m.clearance_m) / (h * h);
            assert!(
                acc.abs() <= a * (1.0 + 1e-9) + 1e-6,
                "{name}: |accel| {acc} > {a} at t = {t}"
            );
            max_fd_accel = max_fd_accel.max(acc.abs());
            // The reported acceleration is the derivative of the rate.
            let fd_rate = (p.rate_up_m_s - m.rate_up_m_s) / (2.0 * h);
            assert!(
                (fd_rate - p0.accel_up_m_s2).abs() <= 0.5 * a + 1e-9
                    || (p.accel_up_m_s2 != m.accel_up_m_s2),
                "{name}: accel {} vs finite difference {fd_rate} at t = {t}",
                p0.accel_up_m_s2
            );
        }
        // ... and is reached: the blends really use the limit.
        assert!(
            max_fd_accel > 0.99 * a,
            "{name}: max accel {max_fd_accel} of {a}"
        );
    }
}

#[test]
fn phase_timing_unchanged_and_clearance_differs_only_inside_blends() {
    for a in [0.05, 0.2, 1.0] {
        let s = scenario("thesis-ss3", &[&format!("operation.max_accel_m_s2={a}")]);
        let r = path_of(&s);
        // Phase boundaries where the hand plan has them.
        for (k, &(t, _)) in THESIS_KNOTS.iter().enumerate().skip(1) {
            assert_eq!(r.at(t - 1e-9).phase, k - 1, "a = {a}, t = {t}");
            assert_eq!(r.at(t + 1e-9).phase, k, "a = {a}, t = {t}");
        }
        // Blends centred on the boundaries, width dv / a.
        let dv = [0.2, 0.3, 0.5];
        for (b, (&(t, _), dv)) in r.blends.iter().zip(THESIS_KNOTS[1..].iter().zip(dv)) {
            assert!((b.t_center_s - t).abs() < 1e-12);
            assert!((2.0 * b.half_width_s - dv / a).abs() < 1e-12);
        }
        // Outside the blends the straight lines; inside within dv^2 / (8 a).
        for i in 0..=12_000 {
            let t = i as f64 * 0.01;
            let c = r.at(t).clearance_m;
            let inside = r
                .blends
                .iter()
                .find(|b| t > b.t_start_s() && t < b.t_end_s());
            let d = (c - hand_clearance(t)).abs();
            match inside {
                None => assert!(d < 1e-9, "a = {a}: {d} m off the plan at t = {t}"),
                Some(b) => {
                    let dv = b.rate_after_up_m_s - b.rate_before_up_m_s;
                    assert!(d <= dv * dv / (8.0 * a) + 1e-9, "a = {a}: {d} m at {t}");
                }
            }
        }
    }
}

#[test]
fn landing_approach_speed_is_blended_and_clearance_keeps_falling() {
    let s = scenario("v2v-transfer", &[]);
    let r = path_of(&s);
    let (_, speed) = r.landing.expect("landing plan");
    let a = r.max_accel_m_s2.expect("ramp");
    let t_land = r.timed_end_s();
    let b = r.blends.last().expect("blend into the landing");
    assert!((b.t_center_s - t_land).abs() < 1e-12);
    assert!((b.rate_after_up_m_s + speed).abs() < 1e-12);
    let later = t_land + b.half_width_s + 5.0;
    let p = r.at(later);
    assert_eq!(p.landing_speed_m_s, Some(speed));
    assert!((p.rate_up_m_s + speed).abs() < 1e-12);
    let q = r.at(later + 2.0);
    assert!((q.clearance_m - (p.clearance_m - 2.0 * speed)).abs() < 1e-9);
    assert!(b.accel_up_m_s2.abs() <= a);
}

/// The error message of an invalid scenario (thesis-ss3 with `sets`).
fn error_of(sets: &[&str]) -> String {
    let path = resolve_scenario_path("thesis-ss3").expect("bundled");
    let text = std::fs::read_to_string(&path).expect("read");
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match parse_scenario(&text, Path::new(&path), &sets) {
        Ok(_) => panic!("{sets:?} accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_values_are_rejected_with_the_field_name() {
    for v in ["0.0", "-0.2", "nan", "inf", "11.0"] {
        let e = error_of(&[&format!("operation.max_accel_m_s2={v}")]);
        assert!(
            e.contains("operation.max_accel_m_s2") && e.contains("(0, 10]"),
            "{v}: {e}"
        );
        assert!(e.contains("thesis-ss3.toml"), "{e}");
    }
    let e = error_of(&["operation.max_accel_m_s2=\"fast\""]);
    assert!(e.contains("operation.max_accel_m_s2"), "{e}");
    // Too small for the plan: the 33 s lowering has speed changes of 0.3
    // and 0.5 m/s at its ends: a >= 0.8 / 66 = 0.01212 m/s^2.
    let e = error_of(&["operation.max_accel_m_s2=0.01"]);
    assert!(
        e.contains("operation.max_accel_m_s2") && e.contains("0.01212") && e.contains("overlap"),
        "{e}"
    );
    let e = error_of(&["operation.transitions=\"smooth\""]);
    assert!(
        e.contains("operation.transitions") && e.contains("\"ramp\"") && e.contains("\"step\""),
        "{e}"
    );
    // With steps the acceleration is kept and checked, but not needed.
    scenario(
        "thesis-ss3",
        &[
            "operation.transitions=\"step\"",
            "operation.max_accel_m_s2=0.01",
        ],
    );
}

/// Min and max wire tension, N, and slack-sample count over `t0..t1` s.
fn tension_window(r: &liftsim_scenario::RunResult, t0: f64, t1: f64) -> (f64, f64, usize) {
    let w: Vec<f64> = r
        .samples()
        .iter()
        .filter(|s| s.t_s >= t0 && s.t_s <= t1)
        .map(|s| s.wire_tension_n)
        .collect();
    let min = w.iter().copied().fold(f64::INFINITY, f64::min);
    let max = w.iter().copied().fold(0.0, f64::max);
    (min, max, w.iter().filter(|&&t| t <= 0.0).count())
}

#[test]
fn stiff_winch_stops_the_lowering_without_slack_with_a_ramp() {
    // The campaign's stiff winch (kv 471 000, kp 3, velocity feed-forward)
    // in wave synchronisation, SS3 seed 1; run until 95 s.
    let stiff = [
        "control.mode=\"wave-sync\"",
        "winch.kv=471000.0",
        "winch.kp=3.0",
        "control.feedforward=\"velocity\"",
        "sea.seed=1",
        "simulation.duration_s=95.0",
    ];
    let ramp = bundled_run("thesis-ss3", &stiff);
    let mut sets = stiff.to_vec();
    sets.push("operation.transitions=\"step\"");
    let step = bundled_run("thesis-ss3", &sets);

    // Submerged weight of the 21 t, 2.5 m sphere: (m - rho V) g.
    let v = std::f64::consts::PI / 6.0 * 2.5f64.powi(3);
    let w_sub = (21_000.0 - 1000.0 * v) * 9.80665;
    let (ramp_min, ramp_max, ramp_slack) = tension_window(&ramp, 84.0, 95.0);
    let (step_min, step_max, step_slack) = tension_window(&step, 84.0, 95.0);
    eprintln!(
        "stop of lowering, 84-95 s: ramp min {:.1} max {:.1} kN ({} slack samples, {} slack events in the run); \
         step min {:.1} max {:.1} kN ({} slack samples, {} events, max snap {:.1} kN); submerged weight {:.1} kN",
        ramp_min / 1e3,
        ramp_max / 1e3,
        ramp_slack,
        ramp.output.slack.slack_events,
        step_min / 1e3,
        step_max / 1e3,
        step_slack,
        step.output.slack.slack_events,
        step.output.slack.max_snap_n / 1e3,
        w_sub / 1e3
    );
    // The step slackens the wire and snaps it to more than twice the
    // submerged weight ...
    assert!(step_slack > 0 && step.output.slack.slack_events > 0);
    assert!(step_max > 2.0 * w_sub, "step max {step_max}");
    // ... the ramp (0.2 m/s^2: inertia force ~5 kN) keeps the tension
    // within 20 % of the submerged weight and the wire taut all run.
    assert_eq!(ramp_slack, 0);
    assert_eq!(ramp.output.slack.slack_events, 0);
    assert!(
        ramp_min > 0.8 * w_sub && ramp_max < 1.2 * w_sub,
        "ramp {ramp_min}..{ramp_max}"
    );
}
