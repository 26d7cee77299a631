//! The time series of one case-seed for the report's plots: a few of a
//! run's recorded columns (`timeseries.csv`'s names and units), thinned
//! to at most [`MAX_POINTS`] points by keeping every k-th sample.

use serde::Serialize;
use sim_runner::Sample;

/// Most points per series kept for the report.
pub const MAX_POINTS: usize = 2000;

/// Named columns on a common time axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeSeries {
    /// Time, s.
    pub t_s: Vec<f64>,
    /// `(column name, values)`, each as long as `t_s`.
    pub columns: Vec<(String, Vec<f64>)>,
}

/// The columns the report plots, as `timeseries.csv` names them.
pub const COLUMNS: [&str; 7] = [
    "wire_tension_n",
    "hydro_force_up_n",
    "payload_to_surface_m",
    "reference_payload_to_surface_m",
    "wave_at_payload_up_m",
    "winch_speed_m_s",
    "winch_power_w",
];

fn column(s: &Sample, i: usize) -> f64 {
    match i {
        0 => s.wire_tension_n,
        1 => s.hydro_force_up_n,
        2 => s.payload_to_surface_m,
        3 => s.reference_payload_to_surface_m,
        4 => s.wave_at_payload_up_m,
        5 => s.winch_speed_m_s,
        _ => s.winch_power_w,
    }
}

impl TimeSeries {
    /// The report's columns of a run's samples, thinned.
    pub fn of_samples(samples: &[Sample]) -> Self {
        let step = samples.len().div_ceil(MAX_POINTS).max(1);
        let kept: Vec<&Sample> = samples.iter().step_by(step).collect();
        Self {
            t_s: kept.iter().map(|s| s.t_s).collect(),
            columns: COLUMNS
                .iter()
                .enumerate()
                .map(|(i, name)| {
                    (
                        (*name).to_owned(),
                        kept.iter().map(|s| column(s, i)).collect(),
                    )
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_at_most_max_points_from_the_first_sample() {
        let samples: Vec<Sample> = (0..4500)
            .map(|i| Sample {
                t_s: i as f64 * 0.01,
                wire_tension_n: i as f64,
                ..Sample::default()
            })
            .collect();
        let ts = TimeSeries::of_samples(&samples);
        assert!(ts.t_s.len() <= MAX_POINTS, "{}", ts.t_s.len());
        assert_eq!(ts.t_s[0], 0.0);
        assert_eq!(ts.columns[0].0, "wire_tension_n");
        assert_eq!(ts.columns[0].1[1], 3.0);
        assert_eq!(ts.columns.len(), COLUMNS.len());
    }
}
