//! Analysis shared by `tests/it/control_transfer_sway.rs` and
//! `examples/control_transfer_sway.rs`: docs/control.md's figures deck
//! landing, pendulum damping and several actuators, measured
//! from full runs of the bundled scenarios.

use liftsim_scenario::{RunResult, Scenario, run_scenario};
use sim_runner::Sample;

pub use crate::scenarios::try_bundled as scenario;

/// Runs a scenario.
pub fn run(s: &Scenario) -> Result<RunResult, liftsim_scenario::ScenarioError> {
    run_scenario(s, &mut |_| {})
}

/// `--set` arguments from string slices.
pub fn sets(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// Height above the deck that counts as a lift-off after landing, m
/// (control::deck's default `liftoff_threshold_m`).
pub const LIFTOFF_M: f64 = 0.05;

/// What a landing did, from the simulator's truth.
#[derive(Clone, Copy, Debug)]
pub struct Landing {
    /// Time of the first contact, s.
    pub t_s: f64,
    /// Closing speed payload - deck at the first contact, m/s (positive
    /// when the payload moves down relative to the deck; interpolated at
    /// the crossing, every step).
    pub closing_speed_m_s: f64,
    /// Contacts after a lift-off above [`LIFTOFF_M`] (recorded samples).
    pub recontacts: u32,
    /// Largest height of the payload's bottom above the landing point after
    /// the first contact, m.
    pub max_separation_m: f64,
}

/// The landing of a run, if the payload reached the deck.
pub fn landing(r: &RunResult) -> Option<Landing> {
    let v = r.summary.metrics.landing_relative_velocity_m_s?;
    let s = r.samples();
    let first = s.iter().position(|x| x.payload_to_deck_m <= 0.0)?;
    let mut lifted = false;
    let mut recontacts = 0;
    let mut max_sep = f64::NEG_INFINITY;
    for x in &s[first..] {
        let h = x.payload_to_deck_m;
        max_sep = max_sep.max(h);
        if h > LIFTOFF_M {
            lifted = true;
        } else if lifted && h <= 0.0 {
            lifted = false;
            recontacts += 1;
        }
    }
    Some(Landing {
        t_s: s[first].t_s,
        closing_speed_m_s: v,
        recontacts,
        max_separation_m: max_sep,
    })
}

/// Exponential decay of the swing amplitude, fitted to its envelope.
#[derive(Clone, Copy, Debug)]
pub struct Decay {
    /// Decay rate sigma of the envelope `A exp(-sigma t)`, 1/s (least
    /// squares of ln(peak) against time).
    pub sigma_1_s: f64,
    /// Time for the amplitude to fall to 1/e, s (`1 / sigma`; infinite when
    /// the envelope does not decay).
    pub decay_time_s: f64,
    /// Damped swing frequency from the peak spacing, rad/s.
    pub omega_d_rad_s: f64,
    /// Damping ratio `sigma / sqrt(sigma^2 + omega_d^2)`.
    pub zeta: f64,
    /// Number of peaks fitted.
    pub peaks: usize,
    /// First and last fitted peak, rad.
    pub first_peak_rad: f64,
    /// Last fitted peak, rad.
    pub last_peak_rad: f64,
}

/// Fits the envelope of the total swing angle (its local maxima, two per
/// swing period) over `[t0_s, t1_s]`, peaks above `min_peak_rad` only
/// (below it the envelope is lost in the wire's own vertical ripple).
pub fn swing_decay(samples: &[Sample], t0_s: f64, t1_s: f64, min_peak_rad: f64) -> Option<Decay> {
    let a: Vec<(f64, f64)> = samples
        .iter()
        .filter(|s| s.t_s >= t0_s && s.t_s <= t1_s)
        .map(|s| (s.t_s, s.swing_angle_rad))
        .collect();
    let peaks: Vec<(f64, f64)> = a
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1 && w[1].1 > min_peak_rad)
        .map(|w| (w[1].0, w[1].1))
        .collect();
    if peaks.len() < 3 {
        return None;
    }
    let n = peaks.len() as f64;
    let (st, sy) = peaks
        .iter()
        .fold((0.0, 0.0), |(st, sy), (t, p)| (st + t, sy + p.ln()));
    let (mt, my) = (st / n, sy / n);
    let (sxy, sxx) = peaks.iter().fold((0.0, 0.0), |(sxy, sxx), (t, p)| {
        (sxy + (t - mt) * (p.ln() - my), sxx + (t - mt) * (t - mt))
    });
    let sigma = -sxy / sxx;
    let spacing = (peaks[peaks.len() - 1].0 - peaks[0].0) / (n - 1.0);
    let omega_d = std::f64::consts::PI / spacing;
    Some(Decay {
        sigma_1_s: sigma,
        decay_time_s: if sigma > 0.0 {
            1.0 / sigma
        } else {
            f64::INFINITY
        },
        omega_d_rad_s: omega_d,
        zeta: sigma / (sigma * sigma + omega_d * omega_d).sqrt(),
        peaks: peaks.len(),
        first_peak_rad: peaks[0].1,
        last_peak_rad: peaks[peaks.len() - 1].1,
    })
}

/// Hanging length from the tip sheave to the payload centre at t = 0, m.
pub fn hanging_length_m(samples: &[Sample]) -> f64 {
    let s = &samples[0];
    (s.tip_z_up_m - s.payload_z_up_m) / s.swing_angle_rad.cos()
}

/// Winch use over a run, from the recorded samples (trapezoidal).
#[derive(Clone, Copy, Debug, Default)]
pub struct WinchUse {
    /// Travel `integral |v| dt`, m.
    pub travel_m: f64,
    /// Largest `|v|`, m/s.
    pub peak_speed_m_s: f64,
    /// Energy `integral |P| dt`, J.
    pub energy_j: f64,
    /// Largest `|P|`, W.
    pub peak_power_w: f64,
    /// RMS of `P`, W.
    pub rms_power_w: f64,
}

/// Winch use of the samples from `t0_s` on.
pub fn winch_use(samples: &[Sample], t0_s: f64) -> WinchUse {
    let s: Vec<&Sample> = samples.iter().filter(|s| s.t_s >= t0_s).collect();
    let mut u = WinchUse::default();
    let mut p2 = 0.0;
    for w in s.windows(2) {
        let dt = w[1].t_s - w[0].t_s;
        u.travel_m += 0.5 * dt * (w[0].winch_speed_m_s.abs() + w[1].winch_speed_m_s.abs());
        u.energy_j += 0.5 * dt * (w[0].winch_power_w.abs() + w[1].winch_power_w.abs());
        p2 += 0.5 * dt * (w[0].winch_power_w.powi(2) + w[1].winch_power_w.powi(2));
    }
    for x in &s {
        u.peak_speed_m_s = u.peak_speed_m_s.max(x.winch_speed_m_s.abs());
        u.peak_power_w = u.peak_power_w.max(x.winch_power_w.abs());
    }
    let span = s.last().map_or(0.0, |l| l.t_s) - s.first().map_or(0.0, |f| f.t_s);
    u.rms_power_w = if span > 0.0 { (p2 / span).sqrt() } else { 0.0 };
    u
}

/// Compensation efficiency `1 - RMS(payload_up) / RMS(tip_up)` (both about
/// their means) of the samples from `t0_s` on.
pub fn efficiency(samples: &[Sample], t0_s: f64) -> f64 {
    efficiency_against_tip(samples, samples, t0_s)
}

/// [`efficiency`] of the payload in `samples` against the tip of
/// `nominal` (sample by sample, same times): for a run whose recorded tip
/// includes a second actuator's offset, measured against the nominal tip
/// of the same sea and vessel without it.
pub fn efficiency_against_tip(samples: &[Sample], nominal: &[Sample], t0_s: f64) -> f64 {
    let s: Vec<(&Sample, &Sample)> = samples
        .iter()
        .zip(nominal)
        .filter(|(x, _)| x.t_s >= t0_s)
        .collect();
    let rms = |f: &dyn Fn(&(&Sample, &Sample)) -> f64| {
        let n = s.len() as f64;
        let m = s.iter().map(f).sum::<f64>() / n;
        (s.iter().map(|x| (f(x) - m).powi(2)).sum::<f64>() / n).sqrt()
    };
    1.0 - rms(&|(x, _)| x.payload_z_up_m) / rms(&|(_, t)| t.tip_z_up_m)
}

/// Mean and sample standard deviation.
pub fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (m, var.sqrt())
}
