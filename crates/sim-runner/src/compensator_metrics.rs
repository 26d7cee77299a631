//! The `summary.json` metrics of a compensator in the load path, folded
//! from the samples' `compensator_*` columns like [`crate::metrics`]:
//!
//! * the stroke used: its smallest and largest value, and their difference;
//! * an **end-stop hit** is an entry of the stroke outside `[0, stroke]`
//!   (a run that starts on a stop counts one);
//! * the gas pressure's range;
//! * the energy taken by damping, friction and the stops, `integral P dt`
//!   (trapezoidal between consecutive samples: every step in a run, the
//!   recorded interval when replayed from `timeseries.csv`);
//! * for a hybrid, the active cylinder's energy `integral |P| dt` and its
//!   largest `|P|` (the measure `control`'s actuator usage takes).

use serde::{Deserialize, Serialize};

use crate::sample::Sample;

/// The compensator's metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompensatorMetrics {
    /// Smallest stroke, m.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub compensator_min_stroke_m: f64,
    /// Largest stroke, m.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub compensator_max_stroke_m: f64,
    /// Largest less smallest stroke, m.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub compensator_stroke_used_m: f64,
    /// Number of entries onto an end stop.
    pub compensator_end_stop_hits: u64,
    /// Smallest gas pressure, Pa.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub compensator_min_gas_pressure_pa: f64,
    /// Largest gas pressure, Pa.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub compensator_max_gas_pressure_pa: f64,
    /// Energy dissipated by damping, friction and end stops, J.
    #[serde(deserialize_with = "crate::nan_as_null::read")]
    pub compensator_energy_dissipated_j: f64,
    /// Energy of the active cylinder, `integral |P| dt`, J (`None` when
    /// passive).
    pub compensator_active_energy_j: Option<f64>,
    /// Largest |power| of the active cylinder, W (`None` when passive).
    pub compensator_max_active_power_w: Option<f64>,
}

/// Streaming fold of the compensator columns.
#[derive(Debug, Clone)]
pub struct CompensatorAccumulator {
    stroke_m: f64,
    min_stroke: f64,
    max_stroke: f64,
    on_stop: bool,
    hits: u64,
    min_p: f64,
    max_p: f64,
    dissipated_j: f64,
    active_j: f64,
    max_active_w: f64,
    active: bool,
    prev: Option<(f64, f64, f64)>,
}

impl CompensatorAccumulator {
    /// An empty fold for a compensator of stroke `stroke_m`, m.
    pub fn new(stroke_m: f64) -> Self {
        Self {
            stroke_m,
            min_stroke: f64::INFINITY,
            max_stroke: f64::NEG_INFINITY,
            on_stop: false,
            hits: 0,
            min_p: f64::INFINITY,
            max_p: f64::NEG_INFINITY,
            dissipated_j: 0.0,
            active_j: 0.0,
            max_active_w: 0.0,
            active: false,
            prev: None,
        }
    }

    /// Folds in the next sample (in time order).
    pub fn push(&mut self, s: &Sample) {
        let x = s.compensator_stroke_m;
        if x.is_nan() {
            return;
        }
        self.min_stroke = self.min_stroke.min(x);
        self.max_stroke = self.max_stroke.max(x);
        let on_stop = !(0.0..=self.stroke_m).contains(&x);
        if on_stop && !self.on_stop {
            self.hits += 1;
        }
        self.on_stop = on_stop;
        self.min_p = self.min_p.min(s.compensator_gas_pressure_pa);
        self.max_p = self.max_p.max(s.compensator_gas_pressure_pa);
        let active_w = s.compensator_active_power_w.abs();
        self.active |= !active_w.is_nan();
        let active_w = if active_w.is_nan() { 0.0 } else { active_w };
        self.max_active_w = self.max_active_w.max(active_w);
        let dissipated_w = s.compensator_dissipated_power_w;
        if let Some((t0, d0, a0)) = self.prev {
            let dt = s.t_s - t0;
            self.dissipated_j += 0.5 * dt * (d0 + dissipated_w);
            self.active_j += 0.5 * dt * (a0 + active_w);
        }
        self.prev = Some((s.t_s, dissipated_w, active_w));
    }

    /// The metrics so far (`None` if no sample had a compensator).
    pub fn finish(&self) -> Option<CompensatorMetrics> {
        self.prev.map(|_| CompensatorMetrics {
            compensator_min_stroke_m: self.min_stroke,
            compensator_max_stroke_m: self.max_stroke,
            compensator_stroke_used_m: self.max_stroke - self.min_stroke,
            compensator_end_stop_hits: self.hits,
            compensator_min_gas_pressure_pa: self.min_p,
            compensator_max_gas_pressure_pa: self.max_p,
            compensator_energy_dissipated_j: self.dissipated_j,
            compensator_active_energy_j: self.active.then_some(self.active_j),
            compensator_max_active_power_w: self.active.then_some(self.max_active_w),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t_s: f64, stroke_m: f64, dissipated_w: f64) -> Sample {
        Sample {
            t_s,
            compensator_stroke_m: stroke_m,
            compensator_gas_pressure_pa: 1e6 + stroke_m,
            compensator_force_n: 0.0,
            compensator_dissipated_power_w: dissipated_w,
            ..Sample::default()
        }
    }

    #[test]
    fn counts_stop_entries_and_integrates_power() {
        let mut a = CompensatorAccumulator::new(2.0);
        for (i, x) in [1.0, 2.5, 2.6, 1.0, -0.1, 0.5].into_iter().enumerate() {
            a.push(&at(i as f64 * 0.5, x, 10.0));
        }
        let m = a.finish().unwrap();
        assert_eq!(m.compensator_end_stop_hits, 2);
        assert_eq!(m.compensator_min_stroke_m, -0.1);
        assert_eq!(m.compensator_max_stroke_m, 2.6);
        assert!((m.compensator_energy_dissipated_j - 25.0).abs() < 1e-12);
        assert_eq!(m.compensator_active_energy_j, None);
    }

    #[test]
    fn no_compensator_no_metrics() {
        let mut a = CompensatorAccumulator::new(2.0);
        a.push(&Sample::default());
        assert_eq!(a.finish(), None);
    }
}
