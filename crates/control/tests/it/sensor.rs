//! Measurement layer: ideal = identity; delay exact; noise statistics;
//! high-pass heave filter gain and phase against its transfer function.

use control::Measurements;
use control::sensor::{
    ChannelConfig, MeasurementChannel, MotionSensorConfig, SensorSuite, SensorSuiteConfig,
};
use std::f64::consts::TAU;

const DT: f64 = 0.01;

#[test]
fn ideal_suite_returns_the_truth_exactly() {
    let mut s = SensorSuite::new(&SensorSuiteConfig::default(), DT).unwrap();
    for i in 0..100 {
        let x = i as f64 * 0.37 + 0.1;
        let t = Measurements {
            tip_up_m: x,
            tip_rate_up_m_s: x + 1.0,
            tip_accel_up_m_s2: x + 2.0,
            vessel_heave_up_m: x + 3.0,
            vessel_heave_rate_up_m_s: x + 4.0,
            wave_up_m: x + 5.0,
            wave_rate_up_m_s: x + 6.0,
            payload_depth_m: x + 7.0,
            payload_clearance_m: x + 8.0,
            payload_above_deck_m: x + 9.0,
            tension_n: x + 10.0,
            payout_m: x + 11.0,
            payout_rate_m_s: x + 12.0,
            deck_up_m: x + 13.0,
            deck_rate_up_m_s: x + 14.0,
            wire_angle_x_rad: x + 15.0,
            wire_angle_y_rad: x + 16.0,
            wire_angle_rate_x_rad_s: x + 17.0,
            wire_angle_rate_y_rad_s: x + 18.0,
            hanging_length_m: x + 19.0,
        };
        assert_eq!(s.measure(&t), t);
    }
    assert!(s.is_ideal());
}

#[test]
fn an_ideal_channel_passes_its_input_bitwise_so_the_suite_may_skip_it() {
    // The suite skips its channels when all are ideal; this is what a
    // stepped ideal channel gives, bit for bit.
    let mut ch = MeasurementChannel::new(&ChannelConfig::default(), DT, 7, 3).unwrap();
    assert!(ch.is_ideal());
    for x in [0.1, -0.0, 1e-310, -3.7e12, f64::INFINITY] {
        assert_eq!(ch.sample(x).to_bits(), x.to_bits());
    }
    // Any delay, noise or filter makes a channel, and its suite, not ideal.
    for cfg in [
        ChannelConfig {
            delay_s: DT,
            ..Default::default()
        },
        ChannelConfig {
            noise_std: 1e-3,
            ..Default::default()
        },
        ChannelConfig {
            highpass_rad_s: Some(0.05),
            ..Default::default()
        },
    ] {
        assert!(!MeasurementChannel::new(&cfg, DT, 0, 0).unwrap().is_ideal());
        let suite = SensorSuiteConfig {
            load_cell: cfg,
            ..Default::default()
        };
        assert!(!SensorSuite::new(&suite, DT).unwrap().is_ideal());
    }
    // A delay below half a step rounds to none: still ideal.
    let short = ChannelConfig {
        delay_s: 0.4 * DT,
        ..Default::default()
    };
    assert!(
        MeasurementChannel::new(&short, DT, 0, 0)
            .unwrap()
            .is_ideal()
    );
}

#[test]
fn delay_is_exact_in_samples() {
    let cfg = ChannelConfig {
        delay_s: 0.37,
        ..Default::default()
    };
    let mut c = MeasurementChannel::new(&cfg, DT, 1, 0).unwrap();
    assert_eq!(c.delay_steps(), 37);
    let input: Vec<f64> = (0..500).map(|i| ((i * 7919) % 101) as f64).collect();
    for (n, &x) in input.iter().enumerate() {
        let y = c.sample(x);
        let expected = input[n.saturating_sub(37)];
        assert_eq!(y, expected, "n {n}");
    }
}

#[test]
fn noise_has_the_configured_statistics_and_is_seeded() {
    let cfg = ChannelConfig {
        noise_std: 0.3,
        ..Default::default()
    };
    let n = 200_000;
    let mut c = MeasurementChannel::new(&cfg, DT, 42, 3).unwrap();
    let xs: Vec<f64> = (0..n).map(|_| c.sample(5.0) - 5.0).collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let kurt = xs.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n as f64 / (var * var);
    assert!(mean.abs() < 4.0 * 0.3 / (n as f64).sqrt(), "mean {mean}");
    assert!((var.sqrt() / 0.3 - 1.0).abs() < 0.01, "std {}", var.sqrt());
    assert!((kurt - 3.0).abs() < 0.1, "kurtosis {kurt} (Gaussian: 3)");
    // lag-1 autocorrelation ~ 0 (white)
    let r1 = xs
        .windows(2)
        .map(|w| (w[0] - mean) * (w[1] - mean))
        .sum::<f64>()
        / (n as f64 * var);
    assert!(r1.abs() < 4.0 / (n as f64).sqrt(), "r1 {r1}");
    // same seed and stream: same sequence; other stream: different
    let mut c2 = MeasurementChannel::new(&cfg, DT, 42, 3).unwrap();
    let mut c3 = MeasurementChannel::new(&cfg, DT, 42, 4).unwrap();
    let a: Vec<f64> = (0..10).map(|_| c2.sample(5.0) - 5.0).collect();
    assert_eq!(&a[..], &xs[..10]);
    assert!((0..10).any(|i| c3.sample(5.0) - 5.0 != xs[i]));
}

#[test]
fn heave_filter_gain_and_phase_match_the_transfer_function() {
    // H(s) = s^2 / (s^2 + 2 zeta wc s + wc^2), at w = 0.3 rad/s
    let (wc, zeta, w) = (0.1, 0.7, 0.3);
    let cfg = ChannelConfig {
        highpass_rad_s: Some(wc),
        highpass_damping: zeta,
        ..Default::default()
    };
    let mut c = MeasurementChannel::new(&cfg, DT, 0, 0).unwrap();
    let period = TAU / w;
    let settle = 300.0;
    let n_per = 10.0;
    let (mut a_s, mut a_c) = (0.0, 0.0);
    let n_total = ((settle + n_per * period) / DT).round() as usize;
    let n_settle = (settle / DT).round() as usize;
    let n_meas = n_total - n_settle;
    for i in 0..n_total {
        let t = i as f64 * DT;
        let y = c.sample((w * t).sin());
        if i >= n_settle {
            a_s += y * (w * t).sin();
            a_c += y * (w * t).cos();
        }
    }
    // y ~ G sin(wt + phi) = G cos(phi) sin + G sin(phi) cos
    let (gs, gc) = (2.0 * a_s / n_meas as f64, 2.0 * a_c / n_meas as f64);
    let gain = gs.hypot(gc);
    let phase = gc.atan2(gs);
    // analytic
    let (re, im) = (wc * wc - w * w, 2.0 * zeta * wc * w);
    let h_gain = w * w / re.hypot(im);
    let h_phase = std::f64::consts::PI - im.atan2(re); // arg(-w^2) - arg(den)
    liftsim_validation::check!(
        id: "control.sensor.highpass_gain",
        what: "gain of the MRU heave high-pass (wc 0.1 rad/s, zeta 0.7) at 0.3 rad/s, by correlation",
        reference: "analytic: |H(jw)|, H(s) = s^2 / (s^2 + 2 zeta wc s + wc^2)",
        unit: "relative",
        measured: (gain - h_gain).abs() / h_gain,
        at_most: 2e-3,
        "gain {gain} vs {h_gain}"
    );
    liftsim_validation::check!(
        id: "control.sensor.highpass_phase",
        what: "phase of the same filter at 0.3 rad/s",
        reference: "analytic: arg H(jw)",
        unit: "rad",
        measured: (phase - h_phase).abs(),
        at_most: 2e-3,
        "phase {phase} vs {h_phase}"
    );

    assert!(phase > 0.0, "a high-pass leads in phase");
}

#[test]
fn suite_groups_share_delay_and_bad_config_is_rejected() {
    let cfg = SensorSuiteConfig {
        tip: MotionSensorConfig {
            delay_s: 0.1,
            ..Default::default()
        },
        ..Default::default()
    };
    let mut s = SensorSuite::new(&cfg, DT).unwrap();
    let mut out = Vec::new();
    for i in 0..30 {
        let m = Measurements {
            tip_up_m: i as f64,
            tip_rate_up_m_s: 2.0 * i as f64,
            wave_up_m: i as f64,
            ..Default::default()
        };
        out.push(s.measure(&m));
    }
    assert_eq!(out[25].tip_up_m, 15.0);
    assert_eq!(out[25].tip_rate_up_m_s, 30.0);
    assert_eq!(out[25].wave_up_m, 25.0);
    let bad = SensorSuiteConfig {
        load_cell: ChannelConfig {
            noise_std: -1.0,
            ..Default::default()
        },
        ..Default::default()
    };
    assert!(SensorSuite::new(&bad, DT).is_err());
    let bad = ChannelConfig {
        delay_s: f64::NAN,
        ..Default::default()
    };
    assert!(MeasurementChannel::new(&bad, DT, 0, 0).is_err());
}
