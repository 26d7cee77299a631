//! `[simulation]`: the fixed time step, the simulated duration, the output
//! interval, the prescribed motion's coarse grid and the payload depths at
//! which the wire's tension profile is recorded.

use liftsim_core::InvalidParameter;
use liftsim_core::check::{Range, field, fmt_number};
use serde::{Deserialize, Serialize};

use crate::engine::vessel_grid::MAX_GRID_STEP_S;

/// The most integration steps a run may take.
pub const MAX_STEPS: f64 = 1e9;

/// Most depths [`SimulationConfig::profile_depths_m`] may list.
pub const MAX_PROFILE_DEPTHS: usize = 100;

/// Deepest profile depth, m.
pub const MAX_PROFILE_DEPTH_M: f64 = 1e4;

/// Output interval the default aims at, s (rounded to a whole number of
/// steps).
const NOMINAL_OUTPUT_INTERVAL_S: f64 = 0.05;

/// `[simulation]`: time stepping. Every field has a default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationConfig {
    /// Simulated time, s, in (0, 1e6]. Default 120.
    pub duration_s: f64,
    /// Fixed integration time step, s, in (0, 1], at most `duration_s` and
    /// [`MAX_STEPS`] steps. Default 0.005. The engine also checks it
    /// against the fastest linear mode (wire-payload and winch loop).
    pub dt_s: f64,
    /// Interval between recorded samples, s: a whole multiple of `dt_s`, at
    /// most `duration_s`. Default: the multiple of `dt_s` nearest 0.05 s
    /// (at least `dt_s`); [`Self::output_interval_s`] gives it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub output_interval_s: Option<f64>,
    /// Longest step of the coarse grid on which the sea at the payload is
    /// evaluated, s, in [0, [`MAX_GRID_STEP_S`]]; the steps in between
    /// interpolate it (quintic Hermite, [`crate::engine::sea_grid`]). The
    /// vessels, interpolated in time only, are evaluated on a grid
    /// [`crate::engine::vessel_grid::VESSEL_GRID_FACTOR`] (2) times as
    /// long ([`crate::engine::vessel_grid`]). Both grid steps are also kept
    /// within 0.3 rad of the sea's fastest harmonic. 0 evaluates the
    /// prescribed motion at every step (a reference for the
    /// interpolation; slower). Default [`MAX_GRID_STEP_S`] (0.05).
    pub prescribed_grid_step_s: f64,
    /// Depths of the payload's lowest point below the still water level,
    /// m (NED z, down), at which the wire's tension profile is recorded
    /// once, when the payload first reaches each: increasing, each in
    /// (0, [`MAX_PROFILE_DEPTH_M`]], at most [`MAX_PROFILE_DEPTHS`].
    /// Default none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub profile_depths_m: Vec<f64>,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        Self {
            duration_s: 120.0,
            dt_s: 0.005,
            output_interval_s: None,
            prescribed_grid_step_s: MAX_GRID_STEP_S,
            profile_depths_m: Vec::new(),
        }
    }
}

impl SimulationConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        let f = |name| field(at, name);
        let duration_s = Range::Pos(1e6).check(&f("duration_s"), self.duration_s)?;
        let dt_s = Range::Pos(1.0).check(&f("dt_s"), self.dt_s)?;
        if dt_s > duration_s {
            return Err(InvalidParameter::new(
                f("dt_s"),
                fmt_number(dt_s),
                format!("must be <= {} ({duration_s})", f("duration_s")),
            ));
        }
        if duration_s / dt_s > MAX_STEPS {
            return Err(InvalidParameter::new(
                f("dt_s"),
                fmt_number(dt_s),
                format!(
                    "gives {:.3e} steps for {duration_s} s; at most {MAX_STEPS:e} steps are allowed",
                    duration_s / dt_s
                ),
            ));
        }
        Range::NonNeg(MAX_GRID_STEP_S)
            .check(&f("prescribed_grid_step_s"), self.prescribed_grid_step_s)?;
        let interval =
            Range::Pos(duration_s).check(&f("output_interval_s"), self.output_interval_s())?;
        let ratio = interval / dt_s;
        if ratio < 1.0 - 1e-9 || (ratio - ratio.round()).abs() > 1e-6 * ratio.max(1.0) {
            return Err(InvalidParameter::new(
                f("output_interval_s"),
                fmt_number(interval),
                format!("must be a whole multiple of {} ({dt_s} s)", f("dt_s")),
            ));
        }
        self.validate_profile_depths(at)
    }

    /// Checks [`Self::profile_depths_m`]: increasing, each in (0, 1e4],
    /// at most [`MAX_PROFILE_DEPTHS`] of them.
    fn validate_profile_depths(&self, at: &str) -> Result<(), InvalidParameter> {
        let name = field(at, "profile_depths_m");
        let depths = &self.profile_depths_m;
        if depths.len() > MAX_PROFILE_DEPTHS {
            return Err(InvalidParameter::new(
                &name,
                format!("{} depths", depths.len()),
                format!("at most {MAX_PROFILE_DEPTHS} depths"),
            ));
        }
        for (i, &d) in depths.iter().enumerate() {
            let at_i = format!("{name}[{i}]");
            Range::Pos(MAX_PROFILE_DEPTH_M).check(&at_i, d)?;
            if i > 0 && d <= depths[i - 1] {
                return Err(InvalidParameter::new(
                    at_i,
                    fmt_number(d),
                    format!(
                        "must be deeper than the depth before it ({} m): depths increase",
                        fmt_number(depths[i - 1])
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Fills the derived default (`output_interval_s`).
    pub fn resolve(&mut self) {
        self.output_interval_s = Some(self.output_interval_s());
    }

    /// Interval between recorded samples, s (the given one or the default).
    pub fn output_interval_s(&self) -> f64 {
        self.output_interval_s.unwrap_or_else(|| {
            (NOMINAL_OUTPUT_INTERVAL_S / self.dt_s)
                .round()
                .clamp(1.0, (self.duration_s / self.dt_s).floor().max(1.0))
                * self.dt_s
        })
    }

    /// Number of integration steps: `ceil(duration_s / dt_s)` (a duration
    /// within 1e-9 steps of a multiple of dt is not rounded up).
    pub fn steps(&self) -> usize {
        let n = self.duration_s / self.dt_s;
        let r = n.round();
        let n = if (n - r).abs() < 1e-9 { r } else { n.ceil() };
        // Validated: duration / dt <= MAX_STEPS, so the cast is exact.
        n as usize
    }

    /// Steps between recorded samples (>= 1).
    pub fn output_every_steps(&self) -> usize {
        ((self.output_interval_s() / self.dt_s).round() as usize).max(1)
    }

    /// Number of samples a run records: one at t = 0 and one every
    /// `output_every_steps` steps.
    pub fn output_samples(&self) -> usize {
        self.steps() / self.output_every_steps() + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_output_interval_is_a_whole_number_of_steps() {
        let mut s = SimulationConfig {
            dt_s: 0.003,
            ..SimulationConfig::default()
        };
        assert!((s.output_interval_s() - 0.051).abs() < 1e-12);
        s.resolve();
        assert_eq!(s.output_interval_s, Some(s.output_interval_s()));
        assert!(s.validate("simulation").is_ok());
    }

    #[test]
    fn errors_name_the_field_by_its_path() {
        let s = SimulationConfig {
            dt_s: 5.0,
            ..SimulationConfig::default()
        };
        let e = s.validate("simulation").unwrap_err();
        assert_eq!(
            (e.name.as_str(), e.value.as_str()),
            ("simulation.dt_s", "5")
        );
        let s = SimulationConfig {
            dt_s: 0.01,
            output_interval_s: Some(0.015),
            ..SimulationConfig::default()
        };
        let e = s.validate("simulation").unwrap_err();
        assert!(e.allowed.contains("multiple of simulation.dt_s"), "{e}");
    }
}
