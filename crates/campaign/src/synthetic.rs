//! A synthetic [`CaseRunner`]: a cheap deterministic function of the
//! overrides and the seed with the shape of a real summary. It exercises
//! the campaign machinery (tests, `--runner synthetic`, the peak-memory
//! measurement); it is not physics.
//!
//! The model: a dynamic factor `d = hs_m * f(mode) * (1 + 0.15 g)`, with
//! `g` a standard Gumbel variate drawn from a hash of (overrides, seed)
//! (the mode excluded, so all modes see the same realisation, as with a
//! real wave seed) and `f` = 1 for `none`, 0.7 `heave-only`, 0.6 `wave-sync`, 0.4
//! `blended`, 0.2 `heave`, 1 otherwise. Tensions are `W (1 +/- 0.25 d)`
//! with `W = 206 010 N` (21 000 kg), slack when `1 - 0.25 d < 0`.

use std::path::Path;

use sim_runner::metrics::Metrics;

use crate::cases::splitmix64;
use crate::metrics::RunMetrics;
use crate::runner::CaseRunner;
use crate::timeseries::TimeSeries;

/// Static weight of the synthetic payload, N (21 000 kg x 9.81 m/s^2).
pub const WEIGHT_N: f64 = 206_010.0;

/// The synthetic runner.
#[derive(Debug, Clone)]
pub struct SyntheticRunner {
    /// TOML path read as Hs, m (default `sea.hs_m`; 2.0 when absent).
    pub hs_path: String,
    /// TOML path read as Tp, s (default `sea.tp_s`; 8.0 when absent).
    pub tp_path: String,
    /// TOML path read as the control mode (default `control.mode`).
    pub mode_path: String,
    /// Runs with Hs above this fail with an error ("numerical blow-up").
    pub fail_above_hs_m: Option<f64>,
    /// Runs whose override value for `.0` equals `.1` fail with an error.
    pub fail_when: Option<(String, String)>,
    /// Iterations of a busy loop per run, to give runs a CPU cost when
    /// measuring the parallel scaling of the machinery (0: none).
    pub spin: u64,
}

impl Default for SyntheticRunner {
    fn default() -> Self {
        Self {
            hs_path: "sea.hs_m".to_owned(),
            tp_path: "sea.tp_s".to_owned(),
            mode_path: "control.mode".to_owned(),
            fail_above_hs_m: None,
            fail_when: None,
            spin: 0,
        }
    }
}

/// FNV-1a over bytes, then SplitMix64: a deterministic 64-bit hash.
fn hash(overrides: &[(String, String)], skip: &str, seed: u64) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for (k, v) in overrides.iter().filter(|(k, _)| k != skip) {
        for b in k.bytes().chain([b'=']).chain(v.bytes()).chain([0]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    splitmix64(h ^ splitmix64(seed))
}

/// Uniform in (0, 1) from the top 53 bits of `x`.
fn unit_interval(x: u64) -> f64 {
    ((x >> 11) as f64 + 0.5) / (1u64 << 53) as f64
}

impl SyntheticRunner {
    fn value<'a>(overrides: &'a [(String, String)], path: &str) -> Option<&'a str> {
        overrides
            .iter()
            .find(|(k, _)| k == path)
            .map(|(_, v)| v.as_str())
    }
}

/// The synthetic model's inputs of one case-seed.
struct Draw {
    hs: f64,
    tp: f64,
    /// The mode factor `f`.
    f: f64,
    deck: bool,
    g: f64,
    g2: f64,
}

impl SyntheticRunner {
    fn draw(&self, overrides: &[(String, String)], seed: u64) -> Result<Draw, String> {
        let num = |path: &str, default: f64| -> Result<f64, String> {
            match Self::value(overrides, path) {
                None => Ok(default),
                Some(v) => v
                    .parse::<f64>()
                    .map_err(|_| format!("{path} = {v}: not a number")),
            }
        };
        let hs = num(&self.hs_path, 2.0)?;
        let tp = num(&self.tp_path, 8.0)?;
        let mode = Self::value(overrides, &self.mode_path)
            .map(|m| m.trim_matches('"'))
            .unwrap_or("none");
        if let Some((p, v)) = &self.fail_when
            && Self::value(overrides, p) == Some(v.as_str())
        {
            return Err(format!("synthetic failure: {p} = {v}"));
        }
        if let Some(limit) = self.fail_above_hs_m
            && hs > limit
        {
            return Err(format!("synthetic blow-up: hs_m {hs} > {limit}"));
        }
        let f = match mode {
            "none" => 1.0,
            "heave-only" => 0.7,
            "wave-sync" => 0.6,
            "blended" => 0.4,
            "heave" => 0.2,
            _ => 1.0,
        };
        let h = hash(overrides, &self.mode_path, seed);
        Ok(Draw {
            hs,
            tp,
            f,
            deck: mode == "deck",
            g: -(-unit_interval(h).ln()).ln(),
            g2: -(-unit_interval(splitmix64(h)).ln()).ln(),
        })
    }
}

impl CaseRunner for SyntheticRunner {
    fn run(
        &self,
        _base: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<RunMetrics, String> {
        let Draw {
            hs,
            tp,
            f,
            deck,
            g,
            g2,
        } = self.draw(overrides, seed)?;
        let mut acc = 0u64;
        for i in 0..self.spin {
            acc = std::hint::black_box(splitmix64(acc ^ i));
        }
        std::hint::black_box(acc);
        let steepness = 2.0 * std::f64::consts::PI / tp;
        let d = hs * f * (1.0 + 0.15 * g) * (0.5 + 0.5 * steepness);
        let max_t = WEIGHT_N * (1.0 + 0.25 * d);
        let min_t = WEIGHT_N * (1.0 - 0.25 * d);
        let slack = if min_t < 0.0 {
            (1.0 + (-min_t / WEIGHT_N * 10.0)).floor() as u64
        } else {
            0
        };
        let speed = 0.3 + (1.0 - f) * hs * steepness * 0.5 * (1.0 + 0.1 * g2);
        let splash = 0.12 * WEIGHT_N * hs * f * (1.0 + 0.15 * g2);
        let residual = 0.25 * hs * f * (1.0 + 0.1 * g2);
        Ok(RunMetrics {
            metrics: Metrics {
                samples: 2001,
                max_wire_tension_n: max_t,
                min_wire_tension_n: min_t.max(0.0),
                mean_wire_tension_n: WEIGHT_N,
                std_wire_tension_n: 0.25 * d * WEIGHT_N / std::f64::consts::SQRT_2,
                slack_events: slack,
                max_snap_load_n: (slack > 0).then_some(max_t * 1.5),
                max_abs_hydro_force_n: splash,
                splash_zone_max_abs_hydro_force_n: Some(splash),
                dnv_slack_sling_ok: 0.12 * hs * f * (1.0 + 0.15 * g2) < 0.9,
                tip_heave_rms_m: 0.25 * hs,
                payload_residual_rms_m: Some(residual),
                payload_residual_window: "synthetic".to_owned(),
                compensation_efficiency: Some(1.0 - f),
                max_winch_speed_m_s: speed,
                max_winch_accel_m_s2: speed * steepness,
                max_winch_power_w: speed * max_t,
                saturation_events: 0,
                landing_relative_velocity_m_s: deck.then_some(0.1 * hs * (1.0 + 0.1 * g2)),
                compensator: None,
                seabed: None,
            },
            sim_seconds: 100.0,
            wall_seconds: Some(0.001),
            realtime_factor: Some(1e5),
            compensator: None,
            safe_working_load_n: Some(2.0 * WEIGHT_N),
        })
    }

    fn run_keeping_output(
        &self,
        base: &Path,
        overrides: &[(String, String)],
        seed: u64,
        keep_dir: &Path,
    ) -> Result<RunMetrics, String> {
        let m = self.run(base, overrides, seed)?;
        let ts = keep_dir.join("timeseries.csv");
        std::fs::write(&ts, "t_s,wire_tension_n\n0,206010\n")
            .map_err(|e| format!("{}: {e}", ts.display()))?;
        Ok(m)
    }

    /// 100 s at 0.05 s: the tension oscillating at the peak period between
    /// the run's extremes, the other columns in proportion.
    fn time_series(
        &self,
        base: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<TimeSeries, String> {
        let m = self.run(base, overrides, seed)?;
        let Draw { tp, hs, f, .. } = self.draw(overrides, seed)?;
        let w = 2.0 * std::f64::consts::PI / tp;
        let t_s: Vec<f64> = (0..2001).map(|i| i as f64 * 0.05).collect();
        let amp = 0.5 * (m.metrics.max_wire_tension_n - m.metrics.min_wire_tension_n);
        let mid = 0.5 * (m.metrics.max_wire_tension_n + m.metrics.min_wire_tension_n);
        let col = |g: &dyn Fn(f64) -> f64| t_s.iter().map(|t| g(*t)).collect::<Vec<f64>>();
        let columns = vec![
            (
                "wire_tension_n".to_owned(),
                col(&|t| mid + amp * (w * t).sin()),
            ),
            (
                "hydro_force_up_n".to_owned(),
                col(&|t| 0.1 * amp * (w * t).cos()),
            ),
            (
                "payload_to_surface_m".to_owned(),
                col(&|t| 5.0 - 0.1 * t + 0.25 * hs * f * (w * t).sin()),
            ),
            (
                "reference_payload_to_surface_m".to_owned(),
                col(&|t| 5.0 - 0.1 * t),
            ),
            (
                "wave_at_payload_up_m".to_owned(),
                col(&|t| 0.5 * hs * (w * t + 0.3).sin()),
            ),
            (
                "winch_speed_m_s".to_owned(),
                col(&|t| m.metrics.max_winch_speed_m_s * (w * t).cos()),
            ),
            (
                "winch_power_w".to_owned(),
                col(&|t| m.metrics.max_winch_power_w * (w * t).cos() * (w * t).sin().abs()),
            ),
        ];
        Ok(TimeSeries { t_s, columns })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_seed_dependent() {
        let r = SyntheticRunner::default();
        let o = vec![("sea.hs_m".to_owned(), "2.0".to_owned())];
        let a = r.run(Path::new("b"), &o, 1).unwrap();
        let b = r.run(Path::new("b"), &o, 1).unwrap();
        let c = r.run(Path::new("b"), &o, 2).unwrap();
        assert_eq!(a, b);
        assert_ne!(a.metrics.max_wire_tension_n, c.metrics.max_wire_tension_n);
    }

    #[test]
    fn compensation_lowers_tension_range() {
        let r = SyntheticRunner::default();
        let run = |mode: &str| {
            r.run(
                Path::new("b"),
                &[
                    ("control.mode".to_owned(), format!("\"{mode}\"")),
                    ("sea.hs_m".to_owned(), "3.0".to_owned()),
                ],
                7,
            )
            .unwrap()
            .metrics
            .max_wire_tension_n
        };
        // Same seed and sea state: same draw, so only the mode factor differs.
        assert!(run("heave") < run("none"));
    }
}
