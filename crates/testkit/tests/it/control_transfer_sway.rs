//! End-to-end figures with the full runner (docs/control.md, "Deck
//! landing", "Pendulum damping", "Several actuators"): each test runs
//! bundled scenarios and checks a figure against a bound derived from the
//! physics, not against numbers copied from a run.

use control::running_wheel::{RunningWheel, RunningWheelConfig};
use liftsim_testkit::transfer_sway::*;
use sim_runner::Sample;

const SEEDS: [u64; 8] = [1, 2, 3, 4, 5, 6, 7, 8];

/// `deck` lands softly in sea state 4 whatever the wave realisation: the
/// closing speed at first contact is the commanded landing speed
/// (control::deck default 0.2 m/s) up to the tracking residual, so it is
/// below the 0.5 m/s and above half the landing speed (it does not
/// hover), and a lift-off after landing stays below 0.1 m. `none` lands with the
/// random relative motion of tip and deck on top of the operator's
/// 0.3 m/s: a spread several times that of `deck`.
#[test]
fn deck_lands_below_half_a_metre_per_second_in_sea_state_4() {
    let landing_speed = control::deck::DeckConfig::default().landing_speed_m_s;
    let mut deck = Vec::new();
    let mut none = Vec::new();
    for seed in SEEDS {
        for (mode, out) in [("deck", &mut deck), ("none", &mut none)] {
            let s = scenario(
                "v2v-ss4",
                &sets(&[
                    &format!("control.mode=\"{mode}\""),
                    &format!("sea.seed={seed}"),
                ]),
            )
            .unwrap();
            let r = run(&s).unwrap();
            let l = landing(&r).unwrap_or_else(|| panic!("{mode} seed {seed}: no landing"));
            out.push(l);
        }
    }
    for (seed, l) in SEEDS.iter().zip(&deck) {
        assert!(
            l.closing_speed_m_s < 0.5 && l.closing_speed_m_s > 0.5 * landing_speed,
            "deck seed {seed}: closing speed {} m/s",
            l.closing_speed_m_s
        );
        assert!(
            (l.closing_speed_m_s - landing_speed).abs() < 0.1,
            "deck seed {seed}: closing speed {} m/s, landing speed {landing_speed}",
            l.closing_speed_m_s
        );
        // A lift-off during the set-down is at most the tracking residual
        // of the thesis's slow winch (a few cm), never a drop.
        assert!(l.recontacts <= 1, "deck seed {seed}: {l:?}");
        assert!(l.max_separation_m < 0.1, "deck seed {seed}: {l:?}");
    }
    let v = |x: &[Landing]| x.iter().map(|l| l.closing_speed_m_s).collect::<Vec<_>>();
    let (_, sd_deck) = mean_std(&v(&deck));
    let (_, sd_none) = mean_std(&v(&none));
    assert!(
        sd_none > 3.0 * sd_deck,
        "spread of the closing speed over seeds: none {sd_none}, deck {sd_deck}"
    );
}

fn sway(
    sets_: &[&str],
) -> (
    Decay,
    Vec<Sample>,
    liftsim_scenario::Scenario,
    liftsim_scenario::RunResult,
) {
    let s = scenario("control-sway-calm", &sets(sets_)).unwrap();
    let r = run(&s).unwrap();
    let d = swing_decay(r.samples(), 0.0, s.simulation.duration_s, 1e-3).expect("decay fit");
    (d, r.samples().to_vec(), s, r)
}

/// Active pendulum damping (tip velocity `c theta` from the wire angle,
/// target zeta 0.1) and the passive running wheel (d = 70 kN s/m) each at
/// least halve the swing's 1/e decay time of the undamped release, in the
/// full simulation (elastic 3-D wire, winch, tip), and each decays at the
/// rate the linear analysis predicts: zeta = c / (2 sqrt(g L)) for the
/// active damper, the swing mode of the linearised eqs. 3.41-3.42 for the
/// wheel.
#[test]
fn pendulum_damping_halves_the_swing_decay_time() {
    let (none, s0, _, _) = sway(&[]);
    // Undamped: the 5 deg swing keeps its amplitude (no drag in air).
    assert!((s0[0].swing_angle_rad - 5f64.to_radians()).abs() < 1e-3);
    assert!(none.sigma_1_s.abs() < 2e-4, "{none:?}");

    let (active, _, _, r) = sway(&["control.pendulum.damping_ratio=0.1"]);
    assert!(
        active.decay_time_s < 0.5 * none.decay_time_s,
        "{active:?} vs {none:?}"
    );
    assert!((active.zeta - 0.1).abs() < 0.015, "{active:?}");
    let sat = r.output.control.pendulum_saturations.unwrap();
    assert_eq!(
        sat[1].speed_steps, 0,
        "the 1 m/s tip speed limit must not bind at 5 deg"
    );

    let (wheel, samples, s, _) = sway(&["control.running_wheel.damper_n_s_m=70000.0"]);
    assert!(
        wheel.decay_time_s < 0.5 * none.decay_time_s,
        "{wheel:?} vs {none:?}"
    );
    let rw = s.control.running_wheel.unwrap();
    let model = RunningWheel::new(RunningWheelConfig {
        payload_mass_kg: s.payload.mass_kg,
        wheel_mass_kg: rw.wheel_mass_kg,
        length_m: hanging_length_m(&samples),
        spring_n_m: rw.spring_n_m,
        damper_n_s_m: rw.damper_n_s_m,
        pendulum_friction_n_m_s: 0.0,
        gravity_m_s2: 9.81,
    })
    .unwrap();
    let swing = model.linear_modes()[0];
    let sigma = swing.zeta * swing.omega_n_rad_s;
    assert!(
        (wheel.sigma_1_s - sigma).abs() < 0.1 * sigma,
        "full sim {wheel:?} vs linear eqs. 3.41-3.42 {swing:?} (sigma {sigma})"
    );
    assert!((wheel.omega_d_rad_s - swing.omega_d_rad_s).abs() < 0.02 * swing.omega_d_rad_s);
}

/// Splitting heave compensation in SS5 between the winch and a compensating
/// cylinder that takes the motion above 0.3 rad/s (most of the wave
/// energy) leaves the winch the slow part: its travel and energy drop by
/// more than half, while the payload is held as well as by the winch
/// alone (the total compensation is kept exactly by construction), and no
/// limit of the cylinder is exceeded beyond its counted saturations.
#[test]
fn cylinder_takes_the_wave_frequency_part_of_the_compensation() {
    let s = scenario("control-split-ss5", &[]).unwrap();
    let mut alone_s = s.clone();
    alone_s.control.secondary = None;
    let split = run(&s).unwrap();
    let alone = run(&alone_s).unwrap();
    let t0 = 20.0;
    let (ua, us) = (
        winch_use(alone.samples(), t0),
        winch_use(split.samples(), t0),
    );
    assert!(us.travel_m < 0.5 * ua.travel_m, "{us:?} vs {ua:?}");
    assert!(us.energy_j < 0.5 * ua.energy_j, "{us:?} vs {ua:?}");
    let (ea, es) = (
        efficiency(alone.samples(), t0),
        efficiency_against_tip(split.samples(), alone.samples(), t0),
    );
    assert!(
        (es - ea).abs() < 0.02,
        "efficiency with split {es} vs winch alone {ea}"
    );
    // The cylinder's offset never exceeds its stroke.
    let stroke = s.control.secondary.unwrap().max_stroke_m;
    for (x, a) in split.samples().iter().zip(alone.samples()) {
        assert!((x.tip_z_up_m - a.tip_z_up_m).abs() <= stroke + 1e-6);
    }
    let rep = split.output.control.allocation.unwrap();
    assert!(rep.secondary.peak_excursion_m <= stroke + 1e-9);
    assert!(
        rep.secondary.peak_speed_m_s <= s.control.secondary.unwrap().max_speed_m_s.unwrap() + 1e-9
    );
}

/// With a cylinder too small for SS5 (stroke 0.1 m, 0.1 m/s, 10 kW) its
/// limits bind and are counted, its offset stays within the stroke, and
/// the winch takes what it could not do: the payload is held as by the
/// winch alone, and the winch still saves travel.
#[test]
fn a_saturating_cylinder_hands_the_rest_to_the_winch() {
    let s = scenario(
        "control-split-ss5",
        &sets(&[
            "control.secondary.max_stroke_m=0.1",
            "control.secondary.max_speed_m_s=0.1",
            "control.secondary.max_power_w=10000.0",
            "simulation.duration_s=150.0",
        ]),
    )
    .unwrap();
    let mut alone_s = s.clone();
    alone_s.control.secondary = None;
    let (split, alone) = (run(&s).unwrap(), run(&alone_s).unwrap());
    let rep = split.output.control.allocation.unwrap();
    let sat = rep.secondary_saturations;
    assert!(sat.stroke_steps > 0 && sat.power_steps > 0, "{sat:?}");
    for (x, a) in split.samples().iter().zip(alone.samples()) {
        assert!((x.tip_z_up_m - a.tip_z_up_m).abs() <= 0.1 + 1e-6);
    }
    let t0 = 20.0;
    let (ea, es) = (
        efficiency(alone.samples(), t0),
        efficiency_against_tip(split.samples(), alone.samples(), t0),
    );
    assert!(
        (es - ea).abs() < 0.02,
        "efficiency with split {es} vs winch alone {ea}"
    );
    let (ua, us) = (
        winch_use(alone.samples(), t0),
        winch_use(split.samples(), t0),
    );
    assert!(us.travel_m < ua.travel_m, "{us:?} vs {ua:?}");
}

/// The swing envelope of `control-sway-submerged` from the start of the
/// hold under water on: its peaks (two per period, as in `swing_decay`).
fn submerged(sets_: &[&str]) -> (Vec<(f64, f64)>, f64, liftsim_scenario::RunResult) {
    let s = scenario("control-sway-submerged", &sets(sets_)).unwrap();
    let r = run(&s).unwrap();
    let x = r.samples();
    // The hold starts where the reference reaches its 15 m depth.
    let t_hold = x
        .iter()
        .find(|x| x.reference_payload_to_surface_m <= -15.0 + 1e-6)
        .expect("the reference reaches 15 m")
        .t_s;
    let peaks = x
        .windows(3)
        .filter(|w| {
            w[0].t_s >= t_hold
                && w[1].swing_angle_rad > w[0].swing_angle_rad
                && w[1].swing_angle_rad >= w[2].swing_angle_rad
                && w[1].swing_angle_rad > 1e-3
        })
        .map(|w| (w[1].t_s, w[1].swing_angle_rad))
        .collect();
    let l = x
        .iter()
        .find(|x| x.t_s >= t_hold)
        .map(|x| (x.tip_z_up_m - x.payload_z_up_m) / x.swing_angle_rad.cos())
        .unwrap();
    (peaks, l, r)
}

/// Time for the envelope to fall from its first peak (the amplitude the
/// hold starts with) to half of it, s: ln(peak) interpolated linearly in
/// time between the two peaks that straddle the half. Defined whatever the
/// decay law (quadratic drag does not decay exponentially); `None` when
/// the run ends first.
fn half_time_s(peaks: &[(f64, f64)]) -> Option<f64> {
    let (t0, a0) = *peaks.first()?;
    let half = 0.5 * a0;
    let w = peaks.windows(2).find(|w| w[1].1 <= half)?;
    let ((ta, aa), (tb, ab)) = (w[0], w[1]);
    let f = (aa.ln() - half.ln()) / (aa.ln() - ab.ln());
    Some(ta + f * (tb - ta) - t0)
}

/// The pendulum-damping figure made non-trivial: held 15 m under still
/// water, the undamped swing decays by itself (the sphere's quadratic drag), so
/// halving its decay time is a real requirement. The undamped envelope
/// follows the quadratic-drag law `d(1/A)/dt = (4 / (3 pi)) kappa omega`
/// (averaged energy loss of `theta'' + omega^2 theta + kappa |theta'|
/// theta' = 0`), with `kappa = rho Cd A_p L / (2 (m + m_a))`, `m_a =
/// rho V / 2` (potential flow about a sphere) and `omega^2 = (m - rho V) g
/// / ((m + m_a) L)`; the active damper (target zeta 0.1) and the running
/// wheel (retuned for the submerged weight to zeta 0.1, d ~45 kN s/m)
/// each at least halve the time for the envelope
/// to fall from its amplitude at the start of the hold to half of it.
/// The damped cases start the hold with a smaller swing (they damp it
/// during the lowering too), where drag is weaker: comparing each from its
/// own start understates their gain.
#[test]
fn pendulum_damping_halves_the_submerged_swing_decay_time() {
    let (none, l, _) = submerged(&[]);
    let s = scenario("control-sway-submerged", &[]).unwrap();
    let p = &s.payload;
    let hydro::PayloadShape::Sphere { diameter_m } = p.geometry("payload").unwrap() else {
        panic!("a sphere")
    };
    assert!(p.ca.is_none());
    let rho = p.water_density_kg_m3;
    let volume = std::f64::consts::PI * diameter_m.powi(3) / 6.0;
    let m_tot = p.mass_kg + 0.5 * rho * volume;
    let area = std::f64::consts::PI * diameter_m * diameter_m / 4.0;
    let kappa = rho * p.cd * area * l / (2.0 * m_tot);
    let omega = ((p.mass_kg - rho * volume) * liftsim_core::consts::STANDARD_GRAVITY_M_S2
        / (m_tot * l))
        .sqrt();
    let rate = 4.0 / (3.0 * std::f64::consts::PI) * kappa * omega;
    // d(1/A)/dt over the first and the last half of the undamped envelope.
    let n = none.len();
    assert!(n >= 8, "{none:?}");
    let slope = |a: (f64, f64), b: (f64, f64)| (1.0 / b.1 - 1.0 / a.1) / (b.0 - a.0);
    let (early, late) = (slope(none[0], none[n / 2]), slope(none[n / 2], none[n - 1]));
    for m in [early, late] {
        assert!(
            (m - rate).abs() < 0.1 * rate,
            "undamped d(1/A)/dt {early} then {late} 1/(rad s), quadratic drag {rate} (L {l} m)"
        );
    }

    let t_none = half_time_s(&none).expect("the undamped swing halves within the run");
    let (active, _, r) = submerged(&["control.pendulum.damping_ratio=0.1"]);
    let t_active = half_time_s(&active).expect("active halves");
    // The wheel retuned for the water: its swing mode `s^2 + (W / (l d)) s
    // + omega^2` (light wheel, docs/control.md) with the submerged weight W
    // gives zeta 0.1 at d = W / (2 zeta omega l) (~45 kN s/m; the in-air
    // 70 kN s/m gives zeta ~0.07 here).
    let d =
        p.submerged_weight_n(liftsim_core::consts::STANDARD_GRAVITY_M_S2) / (2.0 * 0.1 * omega * l);
    let (wheel, _, _) = submerged(&[&format!("control.running_wheel.damper_n_s_m={d}")]);
    let t_wheel = half_time_s(&wheel).expect("wheel halves");
    let msg = format!(
        "half time: none {t_none:.1} s from {:.2} deg, active {t_active:.1} s from {:.2} deg, \
         wheel {t_wheel:.1} s from {:.2} deg",
        none[0].1.to_degrees(),
        active[0].1.to_degrees(),
        wheel[0].1.to_degrees()
    );
    eprintln!("{msg}; undamped d(1/A)/dt {early} {late}, model {rate}, L {l}, wheel d {d}");
    assert!(t_active <= 0.5 * t_none, "{msg}");
    assert!(t_wheel <= 0.5 * t_none, "{msg} (wheel d {d} N s/m)");
    let sat = r.output.control.pendulum_saturations.unwrap();
    assert_eq!(sat[1].any_steps, 0, "the damper must not saturate: {sat:?}");
}
