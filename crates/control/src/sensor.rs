//! The measurement layer: what sensors make of the simulator's truth.
//!
//! A [`MeasurementChannel`] applies, in this order, an optional
//! second-order **high-pass heave filter** `s^2 / (s^2 + 2 zeta wc s +
//! wc^2)` (the filter an MRU applies after integrating acceleration twice;
//! it leads in phase below `wc` and removes drift), a **transport delay** of
//! a whole number of steps (preallocated ring buffer) and seeded
//! **Gaussian white noise** (ChaCha8, Box-Muller). With delay 0, noise 0
//! and no filter the channel returns its input bit for bit.
//!
//! [`SensorSuite`] holds one channel per field of [`Measurements`],
//! grouped by instrument ([`SensorSuiteConfig`]; a scenario's `[measurement]` is [`MeasurementConfig`]), and turns a "truth"
//! `Measurements` built by the runner into the measured one.

use liftsim_core::check;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::Error;
use crate::filter::LowPass2;
use crate::measurements::Measurements;

/// Settings of one scalar channel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelConfig {
    /// Transport delay, s (>= 0), rounded to whole steps.
    pub delay_s: f64,
    /// Standard deviation of the additive white noise, in the channel's
    /// units (>= 0).
    pub noise_std: f64,
    /// Corner frequency of the high-pass heave filter, rad/s; `None` = no
    /// filter.
    pub highpass_rad_s: Option<f64>,
    /// Damping ratio of the high-pass filter (> 0 when used; 0 means
    /// `1/sqrt(2)`).
    pub highpass_damping: f64,
}

/// One sensor channel: high-pass filter, delay, noise.
#[derive(Clone, Debug)]
pub struct MeasurementChannel {
    delay: Vec<f64>,
    head: usize,
    filled: bool,
    filter: Option<LowPass2>,
    noise_std: f64,
    rng: ChaCha8Rng,
}

impl MeasurementChannel {
    /// A channel sampled every `dt_s`, its noise from stream `stream` of
    /// seed `seed`.
    pub fn new(cfg: &ChannelConfig, dt_s: f64, seed: u64, stream: u64) -> Result<Self, Error> {
        check::positive("dt_s", dt_s)?;
        check::non_negative("delay_s", cfg.delay_s)?;
        check::non_negative("noise_std", cfg.noise_std)?;
        let n = (cfg.delay_s / dt_s).round();
        if n > 1e7 {
            return Err(
                liftsim_core::InvalidParameter::new("delay_s", cfg.delay_s, "too long").into(),
            );
        }
        let filter = match cfg.highpass_rad_s {
            Some(w) => {
                let z = if cfg.highpass_damping == 0.0 {
                    std::f64::consts::FRAC_1_SQRT_2
                } else {
                    cfg.highpass_damping
                };
                Some(LowPass2::new(w, z, dt_s)?)
            }
            None => None,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Ok(Self {
            delay: vec![0.0; n as usize + 1],
            head: 0,
            filled: false,
            filter,
            noise_std: cfg.noise_std,
            rng,
        })
    }

    /// Whether the channel passes its input through unchanged: no filter,
    /// no delay, no noise ([`Self::sample`] returns `truth` itself).
    pub fn is_ideal(&self) -> bool {
        self.filter.is_none() && self.delay.len() == 1 && self.noise_std == 0.0
    }

    /// Delay in whole steps.
    pub fn delay_steps(&self) -> usize {
        self.delay.len() - 1
    }

    /// One standard normal deviate (Box-Muller on two uniforms in (0, 1]).
    fn gaussian(&mut self) -> f64 {
        let u = |r: &mut ChaCha8Rng| {
            ((r.next_u64() >> 11) as f64 + 1.0) * (1.0 / 9_007_199_254_740_992.0)
        };
        let u1 = u(&mut self.rng);
        let u2 = u(&mut self.rng);
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// Feeds the true value of this step and returns the measurement.
    /// Before the delay line has filled, the first sample is held.
    pub fn sample(&mut self, truth: f64) -> f64 {
        let x = match &mut self.filter {
            Some(f) => {
                f.step(truth);
                f.pure_high_pass(truth)
            }
            None => truth,
        };
        if !self.filled {
            self.delay.fill(x);
            self.filled = true;
        }
        self.delay[self.head] = x;
        // The ring's next slot (a compare, not an integer division: this
        // runs for every channel at every step).
        self.head += 1;
        if self.head == self.delay.len() {
            self.head = 0;
        }
        // Oldest sample: the one written n - 1 steps ago.
        let out = self.delay[self.head];
        if self.noise_std > 0.0 {
            out + self.noise_std * self.gaussian()
        } else {
            out
        }
    }
}

/// Settings of a motion sensor giving a position, its rate and its
/// acceleration (MRU, wave radar, encoder, angle sensor).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotionSensorConfig {
    /// Transport delay, s.
    pub delay_s: f64,
    /// Noise on the position, its units.
    pub position_noise_std: f64,
    /// Noise on the rate, its units per s.
    pub rate_noise_std: f64,
    /// Noise on the acceleration, its units per s^2.
    pub accel_noise_std: f64,
    /// High-pass heave filter corner, rad/s (`None`: none).
    pub highpass_rad_s: Option<f64>,
    /// High-pass damping ratio (0 means `1/sqrt(2)`).
    pub highpass_damping: f64,
}

impl MotionSensorConfig {
    fn channel(&self, noise_std: f64) -> ChannelConfig {
        ChannelConfig {
            delay_s: self.delay_s,
            noise_std,
            highpass_rad_s: self.highpass_rad_s,
            highpass_damping: self.highpass_damping,
        }
    }
}

/// Settings of every sensor channel. Default: ideal.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorSuiteConfig {
    /// Seed of all noise.
    pub seed: u64,
    /// MRU at (or computed for) the crane tip: tip height, rate, accel.
    pub tip: MotionSensorConfig,
    /// MRU at the vessel origin: heave and heave rate.
    pub vessel_heave: MotionSensorConfig,
    /// Wave radar / altimeter under the payload: elevation and rate.
    pub wave: MotionSensorConfig,
    /// Landing-point MRU on the receiving vessel: height and rate.
    pub deck: MotionSensorConfig,
    /// Wire-angle sensor: angles (position) and angle rates (rate).
    pub wire_angle: MotionSensorConfig,
    /// Drum encoder: payout (position) and payout rate (rate).
    pub encoder: MotionSensorConfig,
    /// Load cell: tension, N.
    pub load_cell: ChannelConfig,
    /// Payload position estimate: depth, clearances, hanging length
    /// (the `noise_std` applies to each, m).
    pub payload_estimate: ChannelConfig,
}

/// `[measurement]` of a scenario: delays and white noise of the motion
/// (crane tip, vessel heave, deck), wave and tension sensors. Default:
/// ideal sensors.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MeasurementConfig {
    /// Delay of the vessel, crane-tip and deck motion measurement, s, in
    /// [0, 10].
    pub motion_delay_s: f64,
    /// Delay of the wave elevation measurement, s, in [0, 10].
    pub wave_delay_s: f64,
    /// Delay of the wire tension measurement, s, in [0, 10].
    pub tension_delay_s: f64,
    /// Standard deviation of white noise on measured positions, m, in
    /// [0, 100].
    pub motion_noise_m: f64,
    /// Standard deviation of white noise on the measured wave elevation, m,
    /// in [0, 100].
    pub wave_noise_m: f64,
    /// Standard deviation of white noise on the measured tension, N, in
    /// [0, 1e9].
    pub tension_noise_n: f64,
    /// Seed of the noise generator.
    pub seed: u64,
}

impl MeasurementConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), liftsim_core::InvalidParameter> {
        use liftsim_core::check::{Range, field};
        let f = |name| field(at, name);
        let delay = Range::NonNeg(10.0);
        delay.check(&f("motion_delay_s"), self.motion_delay_s)?;
        delay.check(&f("wave_delay_s"), self.wave_delay_s)?;
        delay.check(&f("tension_delay_s"), self.tension_delay_s)?;
        Range::NonNeg(100.0).check(&f("motion_noise_m"), self.motion_noise_m)?;
        Range::NonNeg(100.0).check(&f("wave_noise_m"), self.wave_noise_m)?;
        Range::NonNeg(1e9).check(&f("tension_noise_n"), self.tension_noise_n)?;
        Ok(())
    }

    /// Every channel's settings: the motion delay and noise on the tip,
    /// vessel-heave and deck sensors, the wave delay and noise on the wave
    /// sensor, the tension delay and noise on the load cell; the rest ideal.
    pub fn suite(&self) -> SensorSuiteConfig {
        let motion = MotionSensorConfig {
            delay_s: self.motion_delay_s,
            position_noise_std: self.motion_noise_m,
            ..MotionSensorConfig::default()
        };
        SensorSuiteConfig {
            seed: self.seed,
            tip: motion,
            vessel_heave: motion,
            deck: motion,
            wave: MotionSensorConfig {
                delay_s: self.wave_delay_s,
                position_noise_std: self.wave_noise_m,
                ..MotionSensorConfig::default()
            },
            load_cell: ChannelConfig {
                delay_s: self.tension_delay_s,
                noise_std: self.tension_noise_n,
                ..ChannelConfig::default()
            },
            ..SensorSuiteConfig::default()
        }
    }
}

const N_CHANNELS: usize = 20;

/// One channel per [`Measurements`] field.
#[derive(Clone, Debug)]
pub struct SensorSuite {
    ch: Vec<MeasurementChannel>,
    /// Every channel [`MeasurementChannel::is_ideal`]: the measurements
    /// are the truth, and no channel need be stepped.
    ideal: bool,
}

impl SensorSuite {
    /// Builds all channels for step `dt_s`.
    pub fn new(cfg: &SensorSuiteConfig, dt_s: f64) -> Result<Self, Error> {
        let mut configs: Vec<ChannelConfig> = Vec::with_capacity(N_CHANNELS);
        let g = &cfg.tip;
        configs.extend([
            g.channel(g.position_noise_std),
            g.channel(g.rate_noise_std),
            g.channel(g.accel_noise_std),
        ]);
        for g in [&cfg.vessel_heave, &cfg.wave] {
            configs.extend([g.channel(g.position_noise_std), g.channel(g.rate_noise_std)]);
        }
        configs.extend([cfg.payload_estimate; 3]);
        configs.push(cfg.load_cell);
        configs.extend([
            cfg.encoder.channel(cfg.encoder.position_noise_std),
            cfg.encoder.channel(cfg.encoder.rate_noise_std),
        ]);
        configs.extend([
            cfg.deck.channel(cfg.deck.position_noise_std),
            cfg.deck.channel(cfg.deck.rate_noise_std),
        ]);
        let w = &cfg.wire_angle;
        configs.extend([
            w.channel(w.position_noise_std),
            w.channel(w.position_noise_std),
            w.channel(w.rate_noise_std),
            w.channel(w.rate_noise_std),
        ]);
        configs.push(cfg.payload_estimate);
        debug_assert_eq!(configs.len(), N_CHANNELS);
        let ch = configs
            .iter()
            .enumerate()
            .map(|(i, c)| MeasurementChannel::new(c, dt_s, cfg.seed, i as u64))
            .collect::<Result<Vec<_>, _>>()?;
        let ideal = ch.iter().all(MeasurementChannel::is_ideal);
        Ok(Self { ch, ideal })
    }

    /// Whether every channel is ideal (no filter, delay or noise): then
    /// [`Self::measure`] returns the truth unchanged, bitwise what its
    /// channels would give, without stepping them.
    pub fn is_ideal(&self) -> bool {
        self.ideal
    }

    /// The measured values for this step's truth (call once per step).
    pub fn measure(&mut self, t: &Measurements) -> Measurements {
        if self.ideal {
            return *t;
        }
        let truth = [
            t.tip_up_m,
            t.tip_rate_up_m_s,
            t.tip_accel_up_m_s2,
            t.vessel_heave_up_m,
            t.vessel_heave_rate_up_m_s,
            t.wave_up_m,
            t.wave_rate_up_m_s,
            t.payload_depth_m,
            t.payload_clearance_m,
            t.payload_above_deck_m,
            t.tension_n,
            t.payout_m,
            t.payout_rate_m_s,
            t.deck_up_m,
            t.deck_rate_up_m_s,
            t.wire_angle_x_rad,
            t.wire_angle_y_rad,
            t.wire_angle_rate_x_rad_s,
            t.wire_angle_rate_y_rad_s,
            t.hanging_length_m,
        ];
        let mut o = [0.0; N_CHANNELS];
        for ((out, ch), v) in o.iter_mut().zip(self.ch.iter_mut()).zip(truth) {
            *out = ch.sample(v);
        }
        Measurements {
            tip_up_m: o[0],
            tip_rate_up_m_s: o[1],
            tip_accel_up_m_s2: o[2],
            vessel_heave_up_m: o[3],
            vessel_heave_rate_up_m_s: o[4],
            wave_up_m: o[5],
            wave_rate_up_m_s: o[6],
            payload_depth_m: o[7],
            payload_clearance_m: o[8],
            payload_above_deck_m: o[9],
            tension_n: o[10],
            payout_m: o[11],
            payout_rate_m_s: o[12],
            deck_up_m: o[13],
            deck_rate_up_m_s: o[14],
            wire_angle_x_rad: o[15],
            wire_angle_y_rad: o[16],
            wire_angle_rate_x_rad_s: o[17],
            wire_angle_rate_y_rad_s: o[18],
            hanging_length_m: o[19],
        }
    }
}
