//! A scenario's `[control]` and `[measurement]` as TOML: defaults, every
//! sub-table, unknown keys rejected in every table, bad values named by
//! their TOML path, and the controller built from them.

use control::Controller;
use control::blend::BlendShape;
use control::limiter::ActuatorLimits;
use control::running_wheel::WheelAxis;
use control::sensor::MeasurementConfig;
use control::{ControlConfig, Feedforward, Mode};

fn parse(s: &str) -> Result<ControlConfig, toml::de::Error> {
    toml::from_str(s)
}

fn build(c: &ControlConfig) -> Result<(), String> {
    c.validate("control").map_err(|e| e.to_string())?;
    c.params(ActuatorLimits::default(), Some(25.0), Some(0.0))
        .build(0.01)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn empty_table_is_no_compensation() {
    let c = parse("").unwrap();
    assert_eq!(c, ControlConfig::default());
    assert_eq!(c.mode, Mode::None);
    assert_eq!(c.feedforward, Feedforward::Position);
    assert!(c.pendulum.is_none() && c.secondary.is_none() && c.running_wheel.is_none());
    build(&c).unwrap();
}

#[test]
fn every_field_and_sub_table_parses_and_builds() {
    let c = parse(
        r#"
        mode = "blended"
        feedforward = "velocity"
        h_v_m = 1.0
        kappa_wavenumber_rad_m = 0.1
        alpha_shape = "smooth-step"
        alpha_height_m = 2.5
        tension_setpoint_n = 1.0e5
        tension_gain_m_s_per_n = 1e-7
        prediction_horizon_s = 0.5
        [pendulum]
        damping_ratio = 0.2
        max_accel_m_s2 = 2.0
        [secondary]
        crossover_rad_s = 0.4
        max_stroke_m = 1.0
        max_power_w = 4e5
        [running_wheel]
        axis = "x"
        damper_n_s_m = 5e4
        "#,
    )
    .unwrap();
    assert_eq!(c.mode, Mode::Blended);
    assert_eq!(c.alpha_shape, BlendShape::SmoothStep);
    assert_eq!(c.running_wheel.map(|w| w.axis), Some(WheelAxis::X));
    let p = c.params(ActuatorLimits::default(), Some(25.0), Some(0.0));
    assert_eq!(p.wave_sync.decay_wavenumber_rad_m, 0.1);
    assert_eq!(p.prediction.map(|p| p.horizon_s), Some(0.5));
    assert_eq!(p.secondary.map(|s| s.limits().position_max_m), Some(1.0));
    build(&c).unwrap();
    for m in [
        "none",
        "heave-only",
        "heave",
        "wave-sync",
        "blended",
        "tension",
        "deck",
    ] {
        let c = parse(&format!("mode = \"{m}\"")).unwrap();
        let ctl = c
            .params(ActuatorLimits::default(), None, None)
            .build(0.01)
            .unwrap();
        assert_eq!(ctl.mode_name(), m);
    }
}

#[test]
fn unknown_keys_are_rejected_in_every_table() {
    assert!(parse("mode = \"heave-and-roll\"").is_err());
    assert!(parse("modes = \"heave\"").is_err());
    assert!(parse("alpha_shape = \"square\"").is_err());
    assert!(parse("[pendulum]\ndamping = 0.2").is_err());
    assert!(parse("[secondary]\nstroke_m = 1.0").is_err());
    assert!(parse("[running_wheel]\naxis = \"z\"").is_err());
    assert!(parse("[running_wheel]\nmass_kg = 1.0").is_err());
    assert!(toml::from_str::<MeasurementConfig>("motion_delay = 0.1").is_err());
}

#[test]
fn bad_values_are_named_by_their_toml_path() {
    let cases = [
        ("h_v_m = 200.0", "control.h_v_m"),
        ("alpha_height_m = 0.0", "control.alpha_height_m"),
        (
            "kappa_wavenumber_rad_m = -0.1",
            "control.kappa_wavenumber_rad_m",
        ),
        (
            "tension_gain_m_s_per_n = 2.0",
            "control.tension_gain_m_s_per_n",
        ),
        (
            "prediction_horizon_s = 61.0",
            "control.prediction_horizon_s",
        ),
        (
            "[pendulum]\ndamping_ratio = -0.1",
            "control.pendulum.damping_ratio",
        ),
        (
            "[secondary]\nmax_stroke_m = 0.0",
            "control.secondary.max_stroke_m",
        ),
        (
            "[running_wheel]\nwheel_mass_kg = 0.0",
            "control.running_wheel.wheel_mass_kg",
        ),
    ];
    for (text, path) in cases {
        let c = parse(text).unwrap();
        let e = c
            .validate("control")
            .err()
            .unwrap_or_else(|| panic!("{text} accepted"));
        assert_eq!(e.name, path, "{text}: {e}");
    }
    let m: MeasurementConfig = toml::from_str("wave_delay_s = 11.0").unwrap();
    assert_eq!(
        m.validate("measurement").unwrap_err().name,
        "measurement.wave_delay_s"
    );
}

/// The stock controller reads the wire's angles only with pendulum
/// damping (with prediction too), so the engine may skip them otherwise.
#[test]
fn only_pendulum_damping_reads_the_wire_angles() {
    let built = |toml: &str| {
        let c = parse(toml).unwrap();
        c.validate("control").unwrap();
        c.params(ActuatorLimits::default(), Some(25.0), Some(0.0))
            .build(0.01)
            .unwrap()
    };
    for mode in ["none", "heave", "wave-sync", "blended"] {
        assert!(
            !built(&format!("mode = \"{mode}\"")).reads_wire_angles(),
            "{mode}"
        );
    }
    let damped = "mode = \"heave\"\n[pendulum]\ndamping_ratio = 0.2\nmax_accel_m_s2 = 2.0";
    assert!(built(damped).reads_wire_angles());
    let predicted = format!("prediction_horizon_s = 0.5\n{damped}");
    assert!(built(&predicted).reads_wire_angles());
    assert!(!built("mode = \"heave\"\nprediction_horizon_s = 0.5").reads_wire_angles());
}
