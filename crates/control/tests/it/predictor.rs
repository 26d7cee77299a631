//! The AR predictor on a sum of sinusoids with noise, and its use to cancel
//! an actuator delay in heave compensation.

use control::prediction::{PredictionConfig, PredictiveController};
use control::predictor::{ArPredictor, PredictorConfig};
use control::sensor::{ChannelConfig, MeasurementChannel};
use control::{Controller, ControllerParams, Measurements, Mode, OperatorReference};

const DT: f64 = 0.05;

/// Three-component "sea" (rad/s, m, rad).
const COMP: [(f64, f64, f64); 3] = [(0.62, 1.0, 0.3), (0.85, 0.7, 2.1), (1.21, 0.4, 4.0)];

fn sea(t: f64) -> (f64, f64) {
    COMP.iter().fold((0.0, 0.0), |(y, r), &(w, a, ph)| {
        (y + a * (w * t + ph).sin(), r + a * w * (w * t + ph).cos())
    })
}

#[test]
fn half_second_prediction_beats_the_delayed_signal_by_far() {
    let cfg = PredictorConfig {
        horizon_s: 0.5,
        ..Default::default()
    };
    let mut p = ArPredictor::new(cfg, DT).unwrap();
    assert_eq!(p.horizon_steps(), 10);
    let mut noise = MeasurementChannel::new(
        &ChannelConfig {
            noise_std: 0.02,
            ..Default::default()
        },
        DT,
        7,
        0,
    )
    .unwrap();
    let h = 0.5;
    let (mut e_pred, mut e_delay, mut e_rate, mut sig, mut n) = (0.0, 0.0, 0.0, 0.0, 0);
    for i in 0..((600.0 / DT) as usize) {
        let t = i as f64 * DT;
        let (y, r) = sea(t);
        let y_meas = noise.sample(y);
        p.push(y_meas, r);
        let q = p.predict();
        if t > 200.0 {
            let (y_ahead, r_ahead) = sea(t + h);
            e_pred += (q.value - y_ahead).powi(2);
            e_delay += (y - y_ahead).powi(2);
            e_rate += (q.rate - r_ahead).powi(2);
            sig += r_ahead.powi(2);
            n += 1;
        }
    }
    let rms_pred = (e_pred / n as f64).sqrt();
    let rms_delay = (e_delay / n as f64).sqrt();
    let rms_rate = (e_rate / sig).sqrt();
    println!(
        "rms prediction error {rms_pred:.4} m, delayed signal {rms_delay:.4} m, rate rel {rms_rate:.4}"
    );
    assert!(
        rms_pred < 0.1 * rms_delay,
        "prediction {rms_pred} vs delay {rms_delay}"
    );
    assert!(
        rms_pred < 0.03,
        "noise is 0.02 m: prediction error {rms_pred}"
    );
    assert!(rms_rate < 0.05, "relative rate error {rms_rate}");
    assert!(p.refits() >= 40);
}

#[test]
fn before_the_first_fit_the_prediction_is_the_latest_sample() {
    let mut p = ArPredictor::new(PredictorConfig::default(), DT).unwrap();
    p.push(1.5, -0.2);
    let q = p.predict();
    assert_eq!((q.value, q.rate), (1.5, -0.2));
    assert!(!p.is_fitted());
}

#[test]
fn bad_predictor_settings_are_rejected() {
    for cfg in [
        PredictorConfig {
            order: 1,
            ..Default::default()
        },
        PredictorConfig {
            horizon_s: -0.1,
            ..Default::default()
        },
        PredictorConfig {
            window_s: 2.0,
            ..Default::default()
        },
        PredictorConfig {
            ridge: f64::NAN,
            ..Default::default()
        },
    ] {
        assert!(ArPredictor::new(cfg, DT).is_err(), "{cfg:?}");
    }
}

/// Heave compensation with the winch command applied `delay` later, on a
/// kinematic rigid wire: RMS payload motion / RMS tip motion.
fn residual_with_delay(predict: bool) -> f64 {
    let delay = (0.5 / DT) as usize;
    let base = ControllerParams {
        mode: Mode::Heave,
        reference_tip_up_m: Some(25.0),
        ..ControllerParams::default()
    }
    .build_compensation(DT)
    .unwrap();
    let mut c: Box<dyn Controller<Report = control::ControlReport>> = if predict {
        let pc = PredictionConfig {
            horizon_s: 0.5,
            ..Default::default()
        };
        Box::new(PredictiveController::new(base, &pc, DT).unwrap())
    } else {
        Box::new(base)
    };
    let op = OperatorReference::default();
    let mut queue = vec![0.0; delay + 1];
    let (mut r2, mut t2, mut n) = (0.0, 0.0, 0);
    let mut first = None;
    for i in 0..((600.0 / DT) as usize) {
        let t = i as f64 * DT;
        let (y, r) = sea(t);
        let m = Measurements {
            tip_up_m: 25.0 + y,
            tip_rate_up_m_s: r,
            ..Default::default()
        };
        let cmd = c.update(t, &m, &op);
        queue[i % (delay + 1)] = cmd.payout_ref_m;
        let applied = if i >= delay {
            queue[(i - delay) % (delay + 1)]
        } else {
            0.0
        };
        let payload = 25.0 + y - applied;
        if t > 200.0 {
            let p0 = *first.get_or_insert(25.0);
            r2 += (payload - p0).powi(2);
            t2 += y * y;
            n += 1;
        }
    }
    let _ = n;
    (r2 / t2).sqrt()
}

#[test]
fn prediction_recovers_most_of_the_efficiency_lost_to_a_half_second_delay() {
    let lost = residual_with_delay(false);
    let with_pred = residual_with_delay(true);
    println!("residual/tip RMS: delayed {lost:.4}, with prediction {with_pred:.4}");
    // efficiency = 1 - residual; the delay loses `lost`, prediction must
    // recover at least half of it, here far more.
    assert!(lost > 0.3);
    assert!(with_pred < 0.5 * lost);
    assert!(with_pred < 0.05);
}
