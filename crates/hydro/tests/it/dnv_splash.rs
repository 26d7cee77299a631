//! DNV-RP-H103 section 4 simplified method against a hand-computed example.

use approx::assert_relative_eq;
use hydro::{SplashInput, dnv_splash};

/// The worked example. Numbers chosen so the hand arithmetic is short:
/// Tz = 2 pi s (omega = 1 rad/s), d = 0.981 m (exponent 0.1).
fn example() -> SplashInput {
    SplashInput {
        hs_m: 2.0,
        tz_s: 2.0 * core::f64::consts::PI,
        mass_kg: 20_000.0,
        displaced_volume_m3: 10.0,
        added_mass_heave_kg: 5_000.0,
        slamming_area_m2: 4.0,
        slamming_coefficient: 5.0,
        projected_area_m2: 4.0,
        drag_coefficient: 2.5,
        waterline_area_m2: 4.0,
        submerged_cog_depth_m: 0.981,
        lowering_velocity_m_s: 0.5,
        crane_tip_amplitude_m: 0.5,
        crane_tip_velocity_m_s: 0.6,
        crane_tip_acceleration_m_s2: 1.0,
        water_density_kg_m3: 1025.0,
        gravity_m_s2: 9.81,
        static_weight_min_n: None,
        static_weight_max_n: None,
        hoisting_stiffness_n_m: Some(1.0e6),
        snap_velocity_m_s: Some(0.5),
    }
}

#[test]
fn simplified_method_matches_hand_calculation() {
    // Hand calculation (each line from the previous, g = 9.81, rho = 1025):
    // Tz range: sqrt(25.2 pi * 2 / 9.81) = sqrt(16.1406) = 4.0175 s <= 2 pi <= 13 -> in range.
    // zeta_a = 0.9 * 2 = 1.8 m.
    // decay = exp(-4 pi^2 * 0.981 / ((2 pi)^2 * 9.81)) = exp(-0.1) = 0.904837418.
    // v_w = 1.8 * 1 * 0.904837418 = 1.628707352 m/s; a_w = 1.628707352 m/s^2 (omega = 1).
    // v_s = 0.5 + sqrt(0.6^2 + 1.628707352^2) = 0.5 + sqrt(0.36 + 2.652687640)
    //     = 0.5 + 1.735709549 = 2.235709549 m/s.
    // F_slam = 0.5 * 1025 * 5 * 4 * 2.235709549^2 = 10250 * 4.998397 = 51233.57 N.
    // F_D    = 0.5 * 1025 * 2.5 * 4 * v_s^2    = 5125 * 4.998397  = 25616.79 N.
    // dV = 4 * sqrt(1.8^2 + 0.5^2) = 4 * sqrt(3.49) = 4 * 1.868154 = 7.472617 m^3.
    // F_rho = 1025 * 7.472617 * 9.81 = 75139.03 N.
    // F_M = sqrt((25000 * 1.0)^2 + ((10250 + 5000) * 1.628707)^2)
    //     = sqrt(25000^2 + 24837.79^2) = sqrt(6.25e8 + 6.169158e8) = 35240.82 N.
    // F_hyd = sqrt((25616.79 + 51233.57)^2 + (35240.82 - 75139.03)^2)
    //       = sqrt(76850.36^2 + 39898.21^2) = sqrt(5.905978e9 + 1.591867e9) = 86590.09 N.
    // F_static = 20000 * 9.81 - 1025 * 10 * 9.81 = 196200 - 100552.5 = 95647.5 N.
    // slack limit = 0.9 * 95647.5 = 86082.75 N < F_hyd -> slack slings expected.
    // F_snap = 0.5 * sqrt(1e6 * 25000) = 0.5 * 158113.88 = 79056.94 N.
    // F_total = 95647.5 + max(86590.09, 79056.94) = 182237.59 N; DAF = / 196200 = 0.928836.
    let r = dnv_splash(&example()).unwrap();
    let tol = 2e-6; // hand values carry 7 significant digits
    assert_relative_eq!(r.tz_min_s, 4.0175, max_relative = 1e-4);
    assert!(r.tz_in_range);
    assert_relative_eq!(r.wave_amplitude_m, 1.8, max_relative = 1e-12);
    assert_relative_eq!(r.depth_decay, 0.904837418, max_relative = 1e-8);
    assert_relative_eq!(r.water_velocity_m_s, 1.628707352, max_relative = 1e-8);
    assert_relative_eq!(r.water_acceleration_m_s2, 1.628707352, max_relative = 1e-8);
    assert_relative_eq!(r.impact_velocity_m_s, 2.235709549, max_relative = 1e-8);
    assert_relative_eq!(r.slamming_force_n, 51233.57, max_relative = tol);
    assert_relative_eq!(r.drag_force_n, 25616.79, max_relative = tol);
    assert_relative_eq!(r.displacement_change_m3, 7.472617, max_relative = tol);
    assert_relative_eq!(r.varying_buoyancy_force_n, 75139.03, max_relative = tol);
    assert_relative_eq!(r.mass_force_n, 35240.82, max_relative = tol);
    assert_relative_eq!(r.hydrodynamic_force_n, 86590.09, max_relative = tol);
    assert_relative_eq!(r.static_weight_min_n, 95647.5, max_relative = 1e-12);
    assert_relative_eq!(r.slack_sling_limit_n, 86082.75, max_relative = 1e-12);
    assert!(!r.slack_sling_ok, "F_hyd 86590 > 0.9 F_static 86083: slack");
    assert_relative_eq!(r.snap_force_n.unwrap(), 79056.94, max_relative = tol);
    assert_relative_eq!(r.total_force_n, 182237.59, max_relative = tol);
    assert_relative_eq!(r.dynamic_amplification_factor, 0.928836, max_relative = tol);
}

#[test]
fn slack_sling_passes_when_heavier_and_snap_governs_when_stiff() {
    // Double the mass: F_static = 40000*9.81 - 100552.5 = 291847.5 N, limit
    // 262662.75 N; F_hyd changes only through F_M (M + A33 = 45000):
    // F_M = sqrt(45000^2 + 24837.79^2) = sqrt(2.025e9 + 6.169158e8) = 51399.57 N,
    // F_hyd = sqrt(76850.36^2 + (51399.57 - 75139.03)^2)
    //       = sqrt(5.905978e9 + 5.635620e8) = 80433.45 N <= 262662.75 -> ok.
    let mut i = example();
    i.mass_kg = 40_000.0;
    i.hoisting_stiffness_n_m = Some(1.0e8);
    let r = dnv_splash(&i).unwrap();
    assert_relative_eq!(r.mass_force_n, 51399.57, max_relative = 1e-6);
    assert_relative_eq!(r.hydrodynamic_force_n, 80433.45, max_relative = 1e-6);
    assert!(r.slack_sling_ok);
    // Snap: 0.5 * sqrt(1e8 * 45000) = 0.5 * 2121320.34 = 1060660.17 N governs.
    assert_relative_eq!(r.snap_force_n.unwrap(), 1_060_660.17, max_relative = 1e-7);
    assert_relative_eq!(
        r.total_force_n,
        291_847.5 + 1_060_660.17,
        max_relative = 1e-7
    );
}

#[test]
fn tz_lower_bound_is_the_retrieved_guidance_note() {
    // DNV-RP-H103 4.3.2.1 guidance note (text retrieved): the lower Tz limit
    // is where Hmax = 1.8 Hs equals lambda / 7 with lambda = g Tz^2 / (2 pi).
    // Check that relation at tz_min, not the code's closed form.
    use core::f64::consts::PI;
    for hs in [0.5, 2.0, 3.7, 6.0] {
        let mut i = example();
        i.hs_m = hs;
        let tz = dnv_splash(&i).unwrap().tz_min_s;
        let lambda = i.gravity_m_s2 * tz * tz / (2.0 * PI);
        assert_relative_eq!(lambda / 7.0, 1.8 * hs, max_relative = 1e-12);
        // The form recalled as printed, 8.9 sqrt(Hs/g) (not retrievable), agrees to 0.03 %.
        assert_relative_eq!(tz, 8.9 * (hs / i.gravity_m_s2).sqrt(), max_relative = 3e-4);
    }
}

#[test]
fn slack_check_uses_min_weight_and_total_uses_max_weight() {
    // DNV 4.4: slack sling limit on F_static-min, F_total = max(F_static-max +
    // F_hyd, F_static-max + F_snap), DAF = F_total / (M g). With F_hyd =
    // 86590.09 N and F_snap = 79056.94 N from the hand example:
    // limit = 0.9 * 80000 = 72000 N < F_hyd -> slack;
    // F_total = 110000 + 86590.09 = 196590.09 N; DAF = 196590.09 / 196200 = 1.001988.
    let mut i = example();
    i.static_weight_min_n = Some(80_000.0);
    i.static_weight_max_n = Some(110_000.0);
    let r = dnv_splash(&i).unwrap();
    assert_relative_eq!(r.slack_sling_limit_n, 72_000.0, max_relative = 1e-12);
    assert!(!r.slack_sling_ok);
    assert_relative_eq!(r.total_force_n, 196_590.09, max_relative = 1e-7);
    assert_relative_eq!(
        r.dynamic_amplification_factor,
        1.001988,
        max_relative = 1e-6
    );
    // Without K and v_snap the hydrodynamic term alone is added.
    i.hoisting_stiffness_n_m = None;
    let r = dnv_splash(&i).unwrap();
    assert!(r.snap_force_n.is_none());
    assert_relative_eq!(r.total_force_n, 196_590.09, max_relative = 1e-7);
}

#[test]
fn short_period_is_flagged_out_of_range() {
    let mut i = example();
    i.tz_s = 3.0; // below 4.0175 s
    assert!(!dnv_splash(&i).unwrap().tz_in_range);
    i.tz_s = 14.0;
    assert!(!dnv_splash(&i).unwrap().tz_in_range);
}

#[test]
fn bad_input_is_an_error() {
    let mut i = example();
    i.hs_m = 0.0;
    assert!(dnv_splash(&i).unwrap_err().to_string().contains("hs_m"));
    let mut i = example();
    i.mass_kg = -1.0;
    assert!(dnv_splash(&i).unwrap_err().to_string().contains("mass_kg"));
    let mut i = example();
    i.drag_coefficient = f64::NAN;
    assert!(dnv_splash(&i).is_err());
    let mut i = example();
    i.hoisting_stiffness_n_m = Some(0.0);
    assert!(dnv_splash(&i).is_err());
    // A floating object (rho V g > M g) is outside the method.
    let mut i = example();
    i.displaced_volume_m3 = 30.0;
    assert!(dnv_splash(&i).unwrap_err().to_string().contains("static"));
}

#[test]
fn json_form_with_defaults() {
    let i: SplashInput = serde_json::from_str(
        r#"{"hs_m":2,"tz_s":6,"mass_kg":20000,"displaced_volume_m3":10,
            "added_mass_heave_kg":5000,"slamming_area_m2":4,"projected_area_m2":4,
            "drag_coefficient":2.5,"waterline_area_m2":4,"submerged_cog_depth_m":1}"#,
    )
    .unwrap();
    assert_eq!(i.slamming_coefficient, 5.0);
    assert_eq!(i.lowering_velocity_m_s, 0.5);
    assert_eq!(i.gravity_m_s2, liftsim_core::consts::STANDARD_GRAVITY_M_S2);
    assert!(dnv_splash(&i).unwrap().snap_force_n.is_none());
    let out = serde_json::to_string(&dnv_splash(&i).unwrap()).unwrap();
    assert!(out.contains("\"hydrodynamic_force_n\""));
    assert!(serde_json::from_str::<SplashInput>(r#"{"hs":2}"#).is_err());
}

/// Mass-spring impact: a mass `m` arriving at `v` on a linear spring `k`
/// (no gravity, the spring only pushes), state (x, v).
struct Impact {
    m: f64,
    k: f64,
}

impl liftsim_core::ode::Dynamics<2> for Impact {
    fn derivative(&self, _t: f64, x: &nalgebra::SVector<f64, 2>) -> nalgebra::SVector<f64, 2> {
        let f = if x[0] > 0.0 { -self.k * x[0] } else { 0.0 };
        nalgebra::SVector::<f64, 2>::new(x[1], f / self.m)
    }
}

#[test]
fn snap_load_is_the_peak_force_of_the_mass_spring_impact() {
    // Independent of the formula's text: integrate (M + A33) x'' = -K x from
    // x = 0, x' = v_snap with RK4 and take the largest spring force K x.
    // DNV's F_snap = v_snap sqrt(K (M + A33)) must be that peak.
    for (mass_kg, k, v) in [
        (20_000.0, 1.0e6, 0.5),
        (45_000.0, 1.0e8, 0.5),
        (30_000.0, 2.5e6, 1.7),
    ] {
        let mut i = example();
        i.mass_kg = mass_kg;
        i.hoisting_stiffness_n_m = Some(k);
        i.snap_velocity_m_s = Some(v);
        let snap = dnv_splash(&i).unwrap().snap_force_n.unwrap();
        let m = mass_kg + i.added_mass_heave_kg;
        let sys = Impact { m, k };
        let period = 2.0 * core::f64::consts::PI * (m / k).sqrt();
        let dt = period / 40_000.0;
        let mut x = nalgebra::SVector::<f64, 2>::new(0.0, v);
        let mut peak = 0.0_f64;
        for n in 0..20_000 {
            x = liftsim_core::ode::rk4_step(&sys, n as f64 * dt, dt, &x);
            peak = peak.max(k * x[0]);
        }
        assert_relative_eq!(snap, peak, max_relative = 1e-6);
    }
}

#[test]
fn tz_sweep_covers_dnv_range_in_one_second_steps() {
    use hydro::dnv_splash::dnv_splash_tz_sweep;
    // Hs = 2 m: range [4.0175, 13] s (4.3.2.1), 1 s steps: 4.0175 ... 12.0175, 13.
    let sweep = dnv_splash_tz_sweep(&example(), 1.0).unwrap();
    assert_eq!(sweep.tz_s.len(), 10);
    assert_relative_eq!(sweep.tz_s[0], 4.0175, max_relative = 1e-4);
    assert_relative_eq!(sweep.tz_s[8], 12.0175, max_relative = 1e-4);
    assert_eq!(sweep.tz_s[9], 13.0);
    // Each point is the method at that period.
    for (t, r) in sweep.tz_s.iter().zip(&sweep.results) {
        let mut i = example();
        i.tz_s = *t;
        assert_eq!(*r, dnv_splash(&i).unwrap());
    }
    // The governing point is the largest F_hyd, and the slack check is the AND.
    let max = sweep
        .results
        .iter()
        .map(|r| r.hydrodynamic_force_n)
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(sweep.governing.hydrodynamic_force_n, max);
    assert_eq!(
        sweep.slack_sling_ok,
        sweep.results.iter().all(|r| r.slack_sling_ok)
    );
    // At the surface (d = 0) every term grows as Tz falls (v_w ~ 1/Tz,
    // a_w ~ 1/Tz^2, the tip terms fixed): the shortest period governs.
    let mut i = example();
    i.submerged_cog_depth_m = 0.0;
    let s0 = dnv_splash_tz_sweep(&i, 1.0).unwrap();
    assert_eq!(s0.governing_tz_s, s0.tz_s[0]);
}

#[test]
fn tz_sweep_finds_the_analytic_kinematics_maxima_below_the_surface() {
    use hydro::dnv_splash::dnv_splash_tz_sweep;
    // With c = 4 pi^2 d / g, v_w ~ e^(-c/Tz^2)/Tz peaks at Tz = sqrt(2c) and
    // a_w ~ e^(-c/Tz^2)/Tz^2 at Tz = sqrt(c) (d/dTz = 0). d = 8 m, g = 9.81:
    // c = 32.193, Tz = 8.024 s and 5.674 s, both inside [4.0175, 13] s.
    use core::f64::consts::PI;
    let mut i = example();
    i.submerged_cog_depth_m = 8.0;
    let c = 4.0 * PI * PI * 8.0 / 9.81;
    let step = 1e-3;
    let s = dnv_splash_tz_sweep(&i, step).unwrap();
    let argmax = |f: &dyn Fn(&hydro::SplashResult) -> f64| {
        let (k, _) = s
            .results
            .iter()
            .enumerate()
            .max_by(|a, b| f(a.1).total_cmp(&f(b.1)))
            .unwrap();
        s.tz_s[k]
    };
    assert!((argmax(&|r| r.water_velocity_m_s) - (2.0 * c).sqrt()).abs() <= step);
    assert!((argmax(&|r| r.water_acceleration_m_s2) - c.sqrt()).abs() <= step);
}

#[test]
fn tz_sweep_rejects_bad_step_and_empty_range() {
    use hydro::dnv_splash::dnv_splash_tz_sweep;
    assert!(dnv_splash_tz_sweep(&example(), 0.0).is_err());
    assert!(dnv_splash_tz_sweep(&example(), f64::NAN).is_err());
    assert!(dnv_splash_tz_sweep(&example(), 1e-9).is_err());
    // Hs = 25 m: sqrt(25.2 pi 25 / 9.81) = 14.2 s > 13 s: no range.
    let mut i = example();
    i.hs_m = 25.0;
    i.mass_kg = 2.0e6; // keep the object heavy enough for the method
    let e = dnv_splash_tz_sweep(&i, 1.0).unwrap_err().to_string();
    assert!(e.contains("hs_m"), "{e}");
}
