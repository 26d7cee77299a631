//! The `summary.json` metrics, computed from a run's samples.
//!
//! [`MetricsAccumulator`] is a streaming fold (O(1) memory, no allocation):
//! the runner may feed it every integration step, so that short events
//! (slack periods, snap peaks) are not lost to output decimation.
//! [`compute_metrics`] is the same fold over a recorded slice.
//!
//! Definitions (all over the whole run unless stated):
//! * tension extrema and standard deviation (population, 1/N), slack events,
//!   snap loads and the DNV slack-sling check stop at the first deck contact
//!   (a landed payload unloads the wire on purpose);
//! * a **slack event** is an entry into `wire_tension_n <= slack_threshold_n`
//!   (a run that starts slack counts one);
//! * a **snap load** is the first tension peak after a slack period: the
//!   largest tension from the end of the slack period until the tension
//!   first decreases; `max_snap_load_n` is the largest over the run;
//! * the **splash zone** is `-payload_height_m < payload_to_surface_m < 0`
//!   (payload partly submerged);
//! * `dnv_slack_sling_ok`: DNV-RP-H103 section 4.7.2 requires the
//!   hydrodynamic force not to exceed 90 % of the static weight in air (the
//!   slings keep at least 10 % of it); applied to the time-domain tension,
//!   `min_wire_tension_n >= 0.1 m g`;
//! * `tip_heave_rms_m`: RMS of `tip_z_up_m` about its mean;
//! * `payload_residual_rms_m`: RMS of `payload_bottom - reference`, with
//!   payload bottom = `payload_z_up_m - payload_height_m / 2` and reference
//!   = `reference_payload_to_surface_m` (the operator's path above the still
//!   water level), over the window of [`ResidualWindow`]: the whole run,
//!   except for `blended`, where heave compensation acts only once the
//!   payload is fully submerged (alpha = 0), and the window is the fully
//!   submerged samples;
//! * `compensation_efficiency = 1 - payload_residual_rms_m / tip_heave_rms_m`
//!   (`None` if the tip does not move);
//! * winch maxima are of absolute values; `max_winch_power_w` is max |P|;
//! * a **saturation event** is an entry into `winch_saturated`;
//! * the compensator's, with one in the load path:
//!   [`crate::compensator_metrics`]; the landing's, with a seabed:
//!   [`crate::seabed_metrics`] (the first seabed contact ends the tension
//!   statistics as a deck contact does);
//! * `landing_relative_velocity_m_s`: the payload's downward speed relative
//!   to the landing point at first contact (`payload_to_deck_m` crossing
//!   0), interpolated linearly between the bracketing samples; positive =
//!   closing. `None` when it never lands.

use serde::{Deserialize, Serialize};

use crate::compensator_metrics::{CompensatorAccumulator, CompensatorMetrics};
use crate::sample::Sample;
use crate::seabed_metrics::{SeabedAccumulator, SeabedMetrics, SeabedMetricsConfig};
use control::Mode as ControlMode;

/// Over which samples `payload_residual_rms_m` is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ResidualWindow {
    /// Every sample (before any deck contact).
    WholeRun,
    /// Samples with the payload fully submerged
    /// (`payload_to_surface_m <= -payload_height_m`).
    FullySubmerged,
}

impl ResidualWindow {
    /// The window in which `mode` compensates heave.
    pub fn for_mode(mode: ControlMode) -> Self {
        match mode {
            ControlMode::Blended => Self::FullySubmerged,
            _ => Self::WholeRun,
        }
    }

    /// In words, for `summary.json`.
    pub fn describe(&self) -> &'static str {
        match self {
            Self::WholeRun => "whole run (until any deck contact)",
            Self::FullySubmerged => {
                "payload fully submerged (blended mode's heave-compensation phase)"
            }
        }
    }
}

/// What the metrics need besides the samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricsConfig {
    /// Payload vertical extent, m (splash zone, payload bottom).
    pub payload_height_m: f64,
    /// Payload weight in air m g, N (DNV slack-sling check).
    pub weight_in_air_n: f64,
    /// Tension at or below which the wire counts as slack, N.
    pub slack_threshold_n: f64,
    /// Window of the residual RMS.
    pub residual_window: ResidualWindow,
    /// Stroke of the compensator in the load path, m (`None` without one).
    pub compensator_stroke_m: Option<f64>,
    /// The landing on a seabed (`None` without one).
    pub seabed: Option<SeabedMetricsConfig>,
}

/// Every metric of `summary.json` that comes from the samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Samples folded.
    pub samples: u64,
    /// Largest wire tension, N.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub max_wire_tension_n: f64,
    /// Smallest wire tension, N.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub min_wire_tension_n: f64,
    /// Mean wire tension, N.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub mean_wire_tension_n: f64,
    /// Standard deviation of the wire tension, N.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub std_wire_tension_n: f64,
    /// Number of slack events.
    pub slack_events: u64,
    /// Largest snap load, N (`None` without slack events).
    pub max_snap_load_n: Option<f64>,
    /// Largest |hydro_force_up_n|, N.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub max_abs_hydro_force_n: f64,
    /// Largest |hydro_force_up_n| with the payload partly submerged, N
    /// (`None` if it never was).
    pub splash_zone_max_abs_hydro_force_n: Option<f64>,
    /// DNV-RP-H103 slack-sling check (`min_wire_tension_n >= 0.1 m g`).
    pub dnv_slack_sling_ok: bool,
    /// RMS of the tip's vertical motion about its mean, m.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub tip_heave_rms_m: f64,
    /// RMS of the payload's vertical motion relative to the reference, m
    /// (`None` if the window holds no sample).
    pub payload_residual_rms_m: Option<f64>,
    /// The residual window, in words.
    pub payload_residual_window: String,
    /// 1 - residual / tip heave (`None` if either is unavailable or the tip
    /// does not move).
    pub compensation_efficiency: Option<f64>,
    /// Largest |winch_speed_m_s|, m/s.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub max_winch_speed_m_s: f64,
    /// Largest |winch_accel_m_s2|, m/s^2.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub max_winch_accel_m_s2: f64,
    /// Largest |winch_power_w|, W.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub max_winch_power_w: f64,
    /// Number of entries into winch saturation.
    pub saturation_events: u64,
    /// Downward speed relative to the deck at first contact, m/s.
    pub landing_relative_velocity_m_s: Option<f64>,
    /// The compensator's metrics (absent without one).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub compensator: Option<CompensatorMetrics>,
    /// The landing's metrics (absent without a seabed).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub seabed: Option<SeabedMetrics>,
}

/// Welford running mean and variance.
#[derive(Debug, Clone, Copy, Default)]
struct Welford {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Welford {
    fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    fn std(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            (self.m2 / self.n as f64).max(0.0).sqrt()
        }
    }
}

/// Streaming metrics: [`push`](Self::push) each sample in time order, then
/// [`finish`](Self::finish).
#[derive(Debug, Clone)]
pub struct MetricsAccumulator {
    cfg: MetricsConfig,
    n: u64,
    tension: Welford,
    max_t: f64,
    min_t: f64,
    slack: bool,
    slack_events: u64,
    snap_tracking: bool,
    snap_peak: f64,
    max_snap: Option<f64>,
    max_hydro: f64,
    splash_hydro: Option<f64>,
    tip: Welford,
    resid_sq: f64,
    resid_n: u64,
    max_speed: f64,
    max_accel: f64,
    max_power: f64,
    saturated: bool,
    saturation_events: u64,
    landed: bool,
    landing_v: Option<f64>,
    prev: Option<Sample>,
    compensator: Option<CompensatorAccumulator>,
    seabed: Option<SeabedAccumulator>,
}

impl MetricsAccumulator {
    /// An empty accumulator.
    pub fn new(cfg: MetricsConfig) -> Self {
        Self {
            cfg,
            n: 0,
            tension: Welford::default(),
            max_t: f64::NEG_INFINITY,
            min_t: f64::INFINITY,
            slack: false,
            slack_events: 0,
            snap_tracking: false,
            snap_peak: 0.0,
            max_snap: None,
            max_hydro: 0.0,
            splash_hydro: None,
            tip: Welford::default(),
            resid_sq: 0.0,
            resid_n: 0,
            max_speed: 0.0,
            max_accel: 0.0,
            max_power: 0.0,
            saturated: false,
            saturation_events: 0,
            landed: false,
            landing_v: None,
            prev: None,
            compensator: cfg.compensator_stroke_m.map(CompensatorAccumulator::new),
            seabed: cfg
                .seabed
                .map(|c| SeabedAccumulator::new(c, cfg.payload_height_m)),
        }
    }

    fn end_snap(&mut self) {
        if self.snap_tracking {
            self.snap_tracking = false;
            self.max_snap = Some(
                self.max_snap
                    .map_or(self.snap_peak, |m| m.max(self.snap_peak)),
            );
        }
    }

    /// Folds in the next sample.
    pub fn push(&mut self, s: &Sample) {
        self.n += 1;
        // Deck contact: first crossing of payload_to_deck_m through 0.
        if !self.landed && s.payload_to_deck_m <= 0.0 {
            self.landed = true;
            let rel_up = |x: &Sample| x.payload_vz_up_m_s - x.deck_vz_up_m_s;
            let v_up = match &self.prev {
                Some(p) if p.payload_to_deck_m > 0.0 => {
                    let f = p.payload_to_deck_m / (p.payload_to_deck_m - s.payload_to_deck_m);
                    rel_up(p) + f * (rel_up(s) - rel_up(p))
                }
                _ => rel_up(s),
            };
            self.landing_v = Some(-v_up);
            self.end_snap();
        }
        if !self.landed && s.payload_to_seabed_m <= 0.0 {
            // On the seabed: the set-down unloads the wire on purpose.
            self.landed = true;
            self.end_snap();
        }
        if !self.landed {
            let t = s.wire_tension_n;
            self.tension.push(t);
            self.max_t = self.max_t.max(t);
            self.min_t = self.min_t.min(t);
            let slack_now = t <= self.cfg.slack_threshold_n;
            if slack_now && !self.slack {
                self.slack_events += 1;
                self.end_snap();
            } else if !slack_now && self.slack {
                self.snap_tracking = true;
                self.snap_peak = t;
            } else if self.snap_tracking {
                if t >= self.snap_peak {
                    self.snap_peak = t;
                } else {
                    self.end_snap();
                }
            }
            self.slack = slack_now;

            let h = self.cfg.payload_height_m;
            let in_window = match self.cfg.residual_window {
                ResidualWindow::WholeRun => true,
                ResidualWindow::FullySubmerged => s.payload_to_surface_m <= -h,
            };
            if in_window {
                let r = s.payload_z_up_m - 0.5 * h - s.reference_payload_to_surface_m;
                self.resid_sq += r * r;
                self.resid_n += 1;
            }
        }
        let f = s.hydro_force_up_n.abs();
        self.max_hydro = self.max_hydro.max(f);
        let h = self.cfg.payload_height_m;
        if s.payload_to_surface_m < 0.0 && s.payload_to_surface_m > -h {
            self.splash_hydro = Some(self.splash_hydro.map_or(f, |m| m.max(f)));
        }
        self.tip.push(s.tip_z_up_m);
        self.max_speed = self.max_speed.max(s.winch_speed_m_s.abs());
        self.max_accel = self.max_accel.max(s.winch_accel_m_s2.abs());
        self.max_power = self.max_power.max(s.winch_power_w.abs());
        if s.winch_saturated && !self.saturated {
            self.saturation_events += 1;
        }
        self.saturated = s.winch_saturated;
        if let Some(c) = &mut self.compensator {
            c.push(s);
        }
        if let Some(b) = &mut self.seabed {
            b.push(s);
        }
        self.prev = Some(*s);
    }

    /// The metrics of everything pushed so far.
    pub fn finish(&self) -> Metrics {
        let mut me = self.clone();
        me.end_snap();
        let has_t = me.tension.n > 0;
        let min_t = if has_t { me.min_t } else { 0.0 };
        let tip_rms = me.tip.std();
        let resid = (me.resid_n > 0).then(|| (me.resid_sq / me.resid_n as f64).sqrt());
        Metrics {
            samples: me.n,
            max_wire_tension_n: if has_t { me.max_t } else { 0.0 },
            min_wire_tension_n: min_t,
            mean_wire_tension_n: me.tension.mean,
            std_wire_tension_n: me.tension.std(),
            slack_events: me.slack_events,
            max_snap_load_n: me.max_snap,
            max_abs_hydro_force_n: me.max_hydro,
            splash_zone_max_abs_hydro_force_n: me.splash_hydro,
            dnv_slack_sling_ok: has_t && min_t >= 0.1 * me.cfg.weight_in_air_n,
            tip_heave_rms_m: tip_rms,
            payload_residual_rms_m: resid,
            payload_residual_window: me.cfg.residual_window.describe().to_string(),
            compensation_efficiency: resid.filter(|_| tip_rms > 0.0).map(|r| 1.0 - r / tip_rms),
            max_winch_speed_m_s: me.max_speed,
            max_winch_accel_m_s2: me.max_accel,
            max_winch_power_w: me.max_power,
            saturation_events: me.saturation_events,
            landing_relative_velocity_m_s: me.landing_v,
            compensator: me
                .compensator
                .as_ref()
                .and_then(CompensatorAccumulator::finish),
            seabed: me.seabed.as_ref().map(SeabedAccumulator::finish),
        }
    }
}

/// The metrics of a recorded series (samples in time order).
pub fn compute_metrics(samples: &[Sample], cfg: &MetricsConfig) -> Metrics {
    let mut acc = MetricsAccumulator::new(*cfg);
    for s in samples {
        acc.push(s);
    }
    acc.finish()
}

/// Time spans `(start_s, end_s)` in which the payload is partly submerged
/// (the splash zone), from a recorded series; used to shade the plots.
pub fn splash_zone_spans(samples: &[Sample], payload_height_m: f64) -> Vec<(f64, f64)> {
    let mut spans = Vec::new();
    let mut start: Option<f64> = None;
    for s in samples {
        let inside = s.payload_to_surface_m < 0.0 && s.payload_to_surface_m > -payload_height_m;
        match (inside, start) {
            (true, None) => start = Some(s.t_s),
            (false, Some(t0)) => {
                spans.push((t0, s.t_s));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(t0), Some(last)) = (start, samples.last()) {
        spans.push((t0, last.t_s));
    }
    spans
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> MetricsConfig {
        MetricsConfig {
            payload_height_m: 2.0,
            weight_in_air_n: 1000.0,
            slack_threshold_n: 0.0,
            residual_window: ResidualWindow::WholeRun,
            compensator_stroke_m: None,
            seabed: None,
        }
    }

    fn series(tension: &[f64]) -> Vec<Sample> {
        tension
            .iter()
            .enumerate()
            .map(|(i, &t)| Sample {
                t_s: i as f64,
                wire_tension_n: t,
                payload_to_surface_m: 5.0,
                ..Sample::default()
            })
            .collect()
    }

    #[test]
    fn tension_statistics_by_hand() {
        // 100, 200, 300, 400: mean 250, population variance 12500.
        let m = compute_metrics(&series(&[100.0, 200.0, 300.0, 400.0]), &cfg());
        assert_eq!(m.samples, 4);
        assert_eq!(m.max_wire_tension_n, 400.0);
        assert_eq!(m.min_wire_tension_n, 100.0);
        assert!((m.mean_wire_tension_n - 250.0).abs() < 1e-12);
        assert!((m.std_wire_tension_n - 12500f64.sqrt()).abs() < 1e-9);
        assert_eq!(m.slack_events, 0);
        assert_eq!(m.max_snap_load_n, None);
        // min 100 = 0.1 m g exactly: passes; 99 fails.
        assert!(m.dnv_slack_sling_ok);
        assert!(!compute_metrics(&series(&[99.0, 500.0]), &cfg()).dnv_slack_sling_ok);
    }

    #[test]
    fn slack_events_and_snap_loads_by_hand() {
        // Two slack periods; first re-tension peaks at 900 then decays,
        // second peaks at 1500 (rising over two samples) then decays.
        let t = [
            500.0, 0.0, 0.0, 300.0, 900.0, 600.0, 700.0, 0.0, 800.0, 1500.0, 1200.0, 2000.0,
        ];
        let m = compute_metrics(&series(&t), &cfg());
        assert_eq!(m.slack_events, 2);
        // The later 2000 N is not a snap (the first peak after slack was 1500).
        assert_eq!(m.max_snap_load_n, Some(1500.0));
        assert_eq!(m.max_wire_tension_n, 2000.0);
        assert_eq!(m.min_wire_tension_n, 0.0);
        assert!(!m.dnv_slack_sling_ok);
        // Ends while still rising after slack: the last value is the peak.
        let m = compute_metrics(&series(&[400.0, 0.0, 100.0, 250.0]), &cfg());
        assert_eq!((m.slack_events, m.max_snap_load_n), (1, Some(250.0)));
        // Starting slack counts one event.
        let m = compute_metrics(&series(&[0.0, 10.0, 5.0]), &cfg());
        assert_eq!((m.slack_events, m.max_snap_load_n), (1, Some(10.0)));
    }

    #[test]
    fn hydro_force_and_splash_zone() {
        let h = [
            (-3.0, 5.0),
            (10.0, 0.5),
            (-40.0, -0.1),
            (25.0, -1.9),
            (-90.0, -2.0),
            (60.0, -5.0),
        ];
        let s: Vec<Sample> = h
            .iter()
            .enumerate()
            .map(|(i, &(f, z))| Sample {
                t_s: i as f64,
                hydro_force_up_n: f,
                payload_to_surface_m: z,
                ..Sample::default()
            })
            .collect();
        let m = compute_metrics(&s, &cfg());
        assert_eq!(m.max_abs_hydro_force_n, 90.0);
        // Partly submerged: z in (-2, 0): samples 2 and 3 only.
        assert_eq!(m.splash_zone_max_abs_hydro_force_n, Some(40.0));
        assert_eq!(splash_zone_spans(&s, 2.0), vec![(2.0, 4.0)]);
        assert_eq!(
            compute_metrics(&series(&[1.0]), &cfg()).splash_zone_max_abs_hydro_force_n,
            None
        );
    }

    #[test]
    fn tip_heave_residual_and_efficiency_by_hand() {
        // Tip: 10 + A sin, sampled at 4 points per period: values 10, 11, 10, 9:
        // mean 10, RMS about the mean sqrt((0+1+0+1)/4) = sqrt(0.5).
        // Payload centre = reference + h/2 + residual, residual 0.1, -0.1, 0.1, -0.1: RMS 0.1.
        let tip = [10.0, 11.0, 10.0, 9.0];
        let res = [0.1, -0.1, 0.1, -0.1];
        let s: Vec<Sample> = (0..4)
            .map(|i| Sample {
                t_s: i as f64,
                tip_z_up_m: tip[i],
                reference_payload_to_surface_m: 3.0 - i as f64,
                payload_z_up_m: 3.0 - i as f64 + 1.0 + res[i],
                payload_to_surface_m: 3.0,
                ..Sample::default()
            })
            .collect();
        let m = compute_metrics(&s, &cfg());
        assert!((m.tip_heave_rms_m - 0.5f64.sqrt()).abs() < 1e-12);
        let r = m.payload_residual_rms_m.unwrap();
        assert!((r - 0.1).abs() < 1e-12, "{r}");
        let e = m.compensation_efficiency.unwrap();
        assert!((e - (1.0 - 0.1 / 0.5f64.sqrt())).abs() < 1e-12);
        // Fully-submerged window: no sample qualifies -> None.
        let sub = MetricsConfig {
            residual_window: ResidualWindow::FullySubmerged,
            ..cfg()
        };
        let m = compute_metrics(&s, &sub);
        assert_eq!(
            (m.payload_residual_rms_m, m.compensation_efficiency),
            (None, None)
        );
        // Still tip: efficiency undefined.
        let still: Vec<Sample> = s
            .iter()
            .map(|x| Sample {
                tip_z_up_m: 1.0,
                ..*x
            })
            .collect();
        assert_eq!(
            compute_metrics(&still, &cfg()).compensation_efficiency,
            None
        );
    }

    #[test]
    fn winch_maxima_and_saturation_events() {
        let v = [
            (0.5, -2.0, 100.0, false),
            (-1.5, 1.0, -300.0, true),
            (1.0, 0.5, 200.0, true),
            (0.0, 0.0, 0.0, false),
            (0.2, 0.1, 10.0, true),
        ];
        let s: Vec<Sample> = v
            .iter()
            .map(|&(sp, ac, p, sat)| Sample {
                winch_speed_m_s: sp,
                winch_accel_m_s2: ac,
                winch_power_w: p,
                winch_saturated: sat,
                wire_tension_n: 1.0,
                ..Sample::default()
            })
            .collect();
        let m = compute_metrics(&s, &cfg());
        assert_eq!(
            (
                m.max_winch_speed_m_s,
                m.max_winch_accel_m_s2,
                m.max_winch_power_w
            ),
            (1.5, 2.0, 300.0)
        );
        assert_eq!(m.saturation_events, 2);
    }

    #[test]
    fn landing_velocity_interpolated_and_tension_stops_at_contact() {
        // Deck clearance 1.0 -> -1.0 crosses 0 halfway; relative velocity up
        // -0.4 then -0.6 -> -0.5 at contact: closing speed 0.5 m/s.
        let mk = |t: f64, d: f64, vz: f64, ten: f64| Sample {
            t_s: t,
            payload_to_deck_m: d,
            payload_vz_up_m_s: vz,
            deck_vz_up_m_s: 0.1,
            wire_tension_n: ten,
            payload_to_surface_m: 5.0,
            ..Sample::default()
        };
        let s = vec![
            mk(0.0, 2.0, -0.3, 1000.0),
            mk(1.0, 1.0, -0.3, 1000.0),
            mk(2.0, -1.0, -0.5, 0.0),
            mk(3.0, -1.0, 0.0, 0.0),
        ];
        let m = compute_metrics(&s, &cfg());
        let v = m.landing_relative_velocity_m_s.unwrap();
        assert!((v - 0.5).abs() < 1e-12, "{v}");
        // The slack after landing is intended: no slack event, min tension 1000.
        assert_eq!((m.slack_events, m.min_wire_tension_n), (0, 1000.0));
        // No deck (NaN): never lands.
        assert_eq!(
            compute_metrics(&series(&[1.0, 2.0]), &cfg()).landing_relative_velocity_m_s,
            None
        );
    }
}
