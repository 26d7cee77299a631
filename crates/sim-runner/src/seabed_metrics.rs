//! The `summary.json` metrics of a landing on the seabed, folded from the
//! samples' `payload_to_seabed_m` and `wire_tension_n` columns like
//! [`crate::metrics`]:
//!
//! * `seabed_landing_speed_m_s`: the payload's downward speed at first
//!   contact (`payload_to_seabed_m` crossing 0), interpolated linearly
//!   between the bracketing samples; `None` when it never lands;
//! * `seabed_contacts`: entries into contact (the landing and each
//!   re-contact), `seabed_lift_offs`: exits from it;
//! * `hold_heave_amplitude_m`: half the payload's peak-to-peak vertical
//!   motion in the hold before the set-down (the plan's window; `None`
//!   without one);
//! * `tension_daf`: the dynamic amplification factor of the wire's
//!   tension at the payload, its largest value while fully submerged and
//!   before the first contact over the payload's submerged weight (`None`
//!   if it never is);
//! * `max_top_tension_n`: the largest tension at the crane tip (a wire
//!   with mass; `None` for the massless wire).

use serde::{Deserialize, Serialize};

use crate::sample::Sample;

/// What the landing metrics need besides the samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeabedMetricsConfig {
    /// The payload's submerged weight, N (> 0).
    pub submerged_weight_n: f64,
    /// The hold before the set-down, `[start, end]`, s.
    pub hold_window_s: Option<[f64; 2]>,
}

/// The landing's metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeabedMetrics {
    /// Downward speed at first contact, m/s.
    pub seabed_landing_speed_m_s: Option<f64>,
    /// Entries into contact (the landing and the re-contacts).
    pub seabed_contacts: u64,
    /// Exits from contact.
    pub seabed_lift_offs: u64,
    /// Half the payload's peak-to-peak vertical motion in the hold before
    /// the set-down, m.
    pub hold_heave_amplitude_m: Option<f64>,
    /// Largest tension at the payload, fully submerged and before the
    /// landing, over the submerged weight.
    pub tension_daf: Option<f64>,
    /// Largest tension at the crane tip, N.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_top_tension_n: Option<f64>,
}

/// Streaming fold of the landing columns.
#[derive(Debug, Clone)]
pub struct SeabedAccumulator {
    cfg: SeabedMetricsConfig,
    payload_height_m: f64,
    in_contact: bool,
    contacts: u64,
    lift_offs: u64,
    landing_speed: Option<f64>,
    hold_min: f64,
    hold_max: f64,
    max_submerged_t: Option<f64>,
    max_top_t: Option<f64>,
    prev: Option<(f64, f64)>,
}

impl SeabedAccumulator {
    /// An empty fold for a payload of height `payload_height_m`, m.
    pub fn new(cfg: SeabedMetricsConfig, payload_height_m: f64) -> Self {
        Self {
            cfg,
            payload_height_m,
            in_contact: false,
            contacts: 0,
            lift_offs: 0,
            landing_speed: None,
            hold_min: f64::INFINITY,
            hold_max: f64::NEG_INFINITY,
            max_submerged_t: None,
            max_top_t: None,
            prev: None,
        }
    }

    /// Folds in the next sample (in time order).
    pub fn push(&mut self, s: &Sample) {
        let gap = s.payload_to_seabed_m;
        let contact = gap <= 0.0;
        if contact && !self.in_contact {
            self.contacts += 1;
            if self.landing_speed.is_none() {
                let v_up = match self.prev {
                    Some((g0, v0)) if g0 > 0.0 => {
                        let f = g0 / (g0 - gap);
                        v0 + f * (s.payload_vz_up_m_s - v0)
                    }
                    _ => s.payload_vz_up_m_s,
                };
                self.landing_speed = Some(-v_up);
            }
        } else if !contact && self.in_contact && gap.is_finite() {
            self.lift_offs += 1;
        }
        self.in_contact = contact;
        if let Some([t0, t1]) = self.cfg.hold_window_s
            && s.t_s >= t0
            && s.t_s <= t1
        {
            self.hold_min = self.hold_min.min(s.payload_z_up_m);
            self.hold_max = self.hold_max.max(s.payload_z_up_m);
        }
        if self.contacts == 0 && s.payload_to_surface_m <= -self.payload_height_m {
            let t = s.wire_tension_n;
            self.max_submerged_t = Some(self.max_submerged_t.map_or(t, |m| m.max(t)));
        }
        if s.wire_top_tension_n.is_finite() {
            let t = s.wire_top_tension_n;
            self.max_top_t = Some(self.max_top_t.map_or(t, |m| m.max(t)));
        }
        self.prev = Some((gap, s.payload_vz_up_m_s));
    }

    /// The metrics of everything pushed so far.
    pub fn finish(&self) -> SeabedMetrics {
        SeabedMetrics {
            seabed_landing_speed_m_s: self.landing_speed,
            seabed_contacts: self.contacts,
            seabed_lift_offs: self.lift_offs,
            hold_heave_amplitude_m: (self.hold_max >= self.hold_min)
                .then_some(0.5 * (self.hold_max - self.hold_min)),
            tension_daf: self
                .max_submerged_t
                .map(|t| t / self.cfg.submerged_weight_n),
            max_top_tension_n: self.max_top_t,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mk(t: f64, gap: f64, vz: f64, z: f64, tension: f64) -> Sample {
        Sample {
            t_s: t,
            payload_to_seabed_m: gap,
            payload_vz_up_m_s: vz,
            payload_z_up_m: z,
            payload_to_surface_m: -100.0,
            wire_tension_n: tension,
            ..Sample::default()
        }
    }

    #[test]
    fn landing_recontacts_heave_and_daf_by_hand() {
        let cfg = SeabedMetricsConfig {
            submerged_weight_n: 1000.0,
            hold_window_s: Some([1.0, 3.0]),
        };
        let mut acc = SeabedAccumulator::new(cfg, 2.0);
        let series = [
            mk(0.0, 5.0, -0.2, -90.0, 900.0),
            mk(1.0, 4.0, 0.0, -91.0, 1100.0),
            mk(2.0, 4.5, 0.0, -90.4, 1300.0),
            mk(3.0, 3.0, 0.0, -91.6, 1000.0),
            // Crosses 0 halfway between 1.0 (v -0.4) and -1.0 (v -0.6).
            mk(4.0, 1.0, -0.4, -93.0, 1000.0),
            mk(5.0, -1.0, -0.6, -95.0, 5000.0),
            mk(6.0, 0.5, 0.3, -94.0, 0.0),
            mk(7.0, -0.2, -0.1, -95.0, 0.0),
        ];
        for s in &series {
            acc.push(s);
        }
        let m = acc.finish();
        let v = m.seabed_landing_speed_m_s.unwrap();
        assert!((v - 0.5).abs() < 1e-12, "{v}");
        assert_eq!((m.seabed_contacts, m.seabed_lift_offs), (2, 1));
        // Hold window t in [1, 3]: z from -91.6 to -90.4.
        assert!((m.hold_heave_amplitude_m.unwrap() - 0.6).abs() < 1e-12);
        // Before the first contact the largest tension is 1300 N.
        assert!((m.tension_daf.unwrap() - 1.3).abs() < 1e-12);
        assert_eq!(m.max_top_tension_n, None);
    }
}
