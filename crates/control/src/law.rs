//! The compensation laws of the control modes: what total payout (winch
//! plus second actuator) each mode wants.
//!
//! A law returns the *payout-equivalent* reference `e = payout - offset_up`
//! (m, positive lowers the payload) and its rate; [`crate::allocation`]
//! splits it between the winch and a second actuator and
//! [`crate::limiter`] applies the actuator limits. With a rigid wire the
//! payload height is `tip_up - e - const`, so each law is a statement about
//! the payload's motion:
//!
//! | mode | `e` (position form) | payload then... |
//! |---|---|---|
//! | `none` | `p*` | moves with the tip |
//! | `heave-only` | `p* + (h - h_ref)` | keeps still only if the tip moves like the vessel origin (moonpool) |
//! | `heave` | `p* + (tip - tip_ref)` | keeps still (eq. 4.1, 4.2) |
//! | `wave-sync` | `p* + (tip - tip_ref) - kappa zeta` | follows the surface (4.3-4.7 corrected) |
//! | `blended` | `p* + (tip - tip_ref) - alpha kappa zeta` | follows the surface in the splash zone only (4.8, 4.9) |
//! | `tension` | heave, then tension trim | keeps the tension constant when submerged (4.1.2) |
//! | `deck` | `p_low + (tip - tip_ref) - (deck - deck_ref)` | follows the landing point |
//!
//! The velocity forms are the exact time derivatives of these (including
//! `d(alpha kappa)/dt zeta`: for `wave-sync` by a backward difference of
//! `kappa`, for `blended` analytically, `alpha'(c) cdot kappa + alpha
//! kappa'(d) ddot` along the path, see below).
//!
//! `blended` takes the gain's rate analytically instead of differencing
//! the gain: a backward difference divides any small jump of the measured
//! clearance (the runner moves the wave kinematics' anchor with the
//! payload, which shifts the measured surface by millimetres) by the time
//! step. The rates are those along the heave-compensated path,
//! `cdot = -pdot* - zetadot`, `ddot = pdot*`: the law's own wave term's
//! rate is left out of `cdot` on purpose. Including it (e.g. through the
//! measured payload rate) closes a loop of gain `alpha' kappa zeta` from
//! the rate reference back into itself, which diverges from step to step
//! where that gain exceeds 1 (crests above `h_p / max alpha'`: 1.67 m for
//! the smooth-step on the 2.5 m sphere). So the rate is the derivative of
//! the position form up to `alpha' kappa zeta wdot`, which the winch's
//! position loop takes up; docs/control.md ("Blending") has the numbers.
//! The slope discontinuities of the thesis's gains (the linear `alpha` at
//! both splash-zone boundaries, `kappa` at `h_v`) still step the rate.

use serde::{Deserialize, Serialize};

use crate::blend::BlendConfig;
use crate::deck::{DeckConfig, DeckReport, DeckState};
use crate::measurements::{Measurements, OperatorReference};
use crate::tension::{TensionConfig, TensionState};
use crate::wave_sync::WaveSyncConfig;

/// The compensation modes (docs/control.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// The winch follows the operator only ("motor position control").
    #[default]
    None,
    /// Compensate the vessel's heave at its origin only (moonpool
    /// assumption), eq. 4.1/4.2 with `z0` = vessel heave.
    HeaveOnly,
    /// Compensate the crane tip's full vertical motion (heave, roll, pitch
    /// and joint motion), eq. 4.1/4.2.
    Heave,
    /// Payload follows the sea surface under it (4.3-4.7, corrected).
    WaveSync,
    /// Wave synchronisation in the splash zone, heave compensation above
    /// and below it (4.8-4.9).
    Blended,
    /// Heave compensation, then constant tension when submerged (4.1.2).
    Tension,
    /// Track a landing point on a second vessel's deck.
    Deck,
}

impl Mode {
    /// The mode's name as written in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::HeaveOnly => "heave-only",
            Self::Heave => "heave",
            Self::WaveSync => "wave-sync",
            Self::Blended => "blended",
            Self::Tension => "tension",
            Self::Deck => "deck",
        }
    }
}

/// Desired payout-equivalent reference of one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Desired {
    /// Payout-equivalent position, m (positive lowers the payload).
    pub e_m: f64,
    /// Its rate, m/s.
    pub e_rate_m_s: f64,
    /// The operator's part of it, m (goes to the winch, never split).
    pub operator_m: f64,
    /// Rate of the operator's part, m/s.
    pub operator_rate_m_s: f64,
}

/// Parameters shared by the laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawParams {
    /// The mode.
    pub mode: Mode,
    /// Tip height compensated against, m up (`None`: first measurement).
    pub reference_tip_up_m: Option<f64>,
    /// Vessel heave compensated against, m up (`None`: first measurement).
    pub reference_heave_up_m: Option<f64>,
    /// Wave synchronisation parameters.
    pub wave_sync: WaveSyncConfig,
    /// Blend parameters.
    pub blend: BlendConfig,
    /// Tension control parameters.
    pub tension: TensionConfig,
    /// Deck tracking parameters.
    pub deck: DeckConfig,
}

/// One mode's law with its run-time state.
#[derive(Clone, Debug)]
pub struct CompensationLaw {
    p: LawParams,
    dt_s: f64,
    tip_ref_m: Option<f64>,
    heave_ref_m: Option<f64>,
    gain_prev: Option<f64>,
    gain_m: f64,
    trim_m: f64,
    tension: TensionState,
    deck: DeckState,
}

impl CompensationLaw {
    /// A law stepped every `dt_s` (validated by the caller).
    pub fn new(p: LawParams, dt_s: f64) -> Self {
        Self {
            tip_ref_m: p.reference_tip_up_m,
            heave_ref_m: p.reference_heave_up_m,
            deck: DeckState {
                deck_ref_m: p.deck.reference_deck_up_m,
                ..DeckState::default()
            },
            p,
            dt_s,
            gain_prev: None,
            gain_m: 0.0,
            trim_m: 0.0,
            tension: TensionState::default(),
        }
    }

    /// The mode.
    pub fn mode(&self) -> Mode {
        self.p.mode
    }

    /// Time tension control engaged, s (tension mode).
    pub fn tension_engaged_at_s(&self) -> Option<f64> {
        self.tension.engaged_at_s
    }

    /// Tension set-point in force after engagement, N.
    pub fn tension_setpoint_n(&self) -> Option<f64> {
        self.tension.engaged_at_s.map(|_| self.tension.setpoint_n)
    }

    /// The wave-following gain `kappa` (wave-sync) or `alpha kappa`
    /// (blended) of the last step, in [0, 1]; 0 for the other modes.
    pub fn wave_gain(&self) -> f64 {
        self.gain_m
    }

    /// Deck-mode observations.
    pub fn deck_report(&self) -> Option<DeckReport> {
        (self.p.mode == Mode::Deck).then_some(self.deck.report)
    }

    /// The tip motion relative to its reference, m, and its rate.
    fn tip(&mut self, m: &Measurements) -> (f64, f64) {
        let r = *self.tip_ref_m.get_or_insert(m.tip_up_m);
        (m.tip_up_m - r, m.tip_rate_up_m_s)
    }

    /// Wave-following term `g zeta` with `g = kappa` or `alpha kappa`.
    /// `gain_rate`: the gain's time derivative if known analytically, else
    /// (`None`) a backward difference of the gain.
    fn wave_term(
        &mut self,
        m: &Measurements,
        op: &OperatorReference,
        gain: f64,
        gain_rate: Option<f64>,
    ) -> (f64, f64) {
        let gdot =
            gain_rate.unwrap_or_else(|| self.gain_prev.map_or(0.0, |g0| (gain - g0) / self.dt_s));
        self.gain_prev = Some(gain);
        self.gain_m = gain;
        let mut trim_rate = 0.0;
        if let Some(c_des) = op.clearance_m
            && self.p.wave_sync.clearance_gain_1_s > 0.0
        {
            // Too high (clearance above the wish): pay out.
            trim_rate =
                gain * self.p.wave_sync.clearance_gain_1_s * (m.payload_clearance_m - c_des);
            self.trim_m += trim_rate * self.dt_s;
        }
        (
            gain * m.wave_up_m - self.trim_m,
            gain * m.wave_rate_up_m_s + gdot * m.wave_up_m - trim_rate,
        )
    }

    /// The desired payout-equivalent reference at time `t_s`.
    pub fn desired(&mut self, t_s: f64, m: &Measurements, op: &OperatorReference) -> Desired {
        let (p_op, v_op) = (op.payout_m, op.payout_rate_m_s);
        let out = |e: f64, v: f64| Desired {
            e_m: e,
            e_rate_m_s: v,
            operator_m: p_op,
            operator_rate_m_s: v_op,
        };
        self.gain_m = 0.0;
        match self.p.mode {
            Mode::None => out(p_op, v_op),
            Mode::HeaveOnly => {
                let r = *self.heave_ref_m.get_or_insert(m.vessel_heave_up_m);
                out(
                    p_op + (m.vessel_heave_up_m - r),
                    v_op + m.vessel_heave_rate_up_m_s,
                )
            }
            Mode::Heave => {
                let (z, zd) = self.tip(m);
                out(p_op + z, v_op + zd)
            }
            Mode::WaveSync => {
                let (z, zd) = self.tip(m);
                let g = self.p.wave_sync.kappa(m.payload_depth_m);
                let (w, wd) = self.wave_term(m, op, g, None);
                out(p_op + z - w, v_op + zd - wd)
            }
            Mode::Blended => {
                let (z, zd) = self.tip(m);
                let (c, d) = (m.payload_clearance_m, m.payload_depth_m);
                let (alpha, kappa) = (self.p.blend.alpha(c), self.p.wave_sync.kappa(d));
                // d(alpha kappa)/dt along the heave-compensated path
                // (module doc: not through the measured payload rate).
                let (c_rate, d_rate) = (-v_op - m.wave_rate_up_m_s, v_op);
                let g_rate = self.p.blend.alpha_slope_1_m(c) * c_rate * kappa
                    + alpha * self.p.wave_sync.kappa_slope_1_m(d) * d_rate;
                let g_rate = if g_rate.is_finite() { g_rate } else { 0.0 };
                let (w, wd) = self.wave_term(m, op, alpha * kappa, Some(g_rate));
                out(p_op + z - w, v_op + zd - wd)
            }
            Mode::Tension => {
                let (z, zd) = self.tip(m);
                let (e, v) = self.tension_law(t_s, m, z, zd);
                out(p_op + e, v_op + v)
            }
            Mode::Deck => {
                let (z, zd) = self.tip(m);
                let (e, v) = self.deck_law(t_s, m, op, z, zd);
                Desired {
                    e_m: e,
                    e_rate_m_s: v,
                    operator_m: e - z,
                    operator_rate_m_s: v - zd,
                }
            }
        }
    }

    fn tension_law(&mut self, t_s: f64, m: &Measurements, z: f64, zd: f64) -> (f64, f64) {
        let c = self.p.tension;
        let dt = self.dt_s;
        let s = &mut self.tension;
        let f = s.filtered_n.get_or_insert(m.tension_n);
        *f += (m.tension_n - *f) * (dt / (c.tension_filter_time_s + dt));
        if s.engaged_at_s.is_none() && m.payload_depth_m >= c.engage_depth_m {
            s.engaged_at_s = Some(t_s);
            s.setpoint_n = c.setpoint_n.unwrap_or(*f);
            s.weight = 0.0;
            s.ff_prev = 1.0;
        }
        if s.engaged_at_s.is_none() {
            return (z, zd);
        }
        let err = m.tension_n - s.setpoint_n;
        let trim_rate = s.weight * (c.kp_m_s_per_n * err + c.ki_m_s2_per_n * s.integral_n_s);
        // Integrate after using the current value (explicit Euler): the
        // reference at engagement equals the heave one.
        let trim_before = s.trim_m;
        s.trim_m += trim_rate * dt;
        s.integral_n_s += err * dt * s.weight.min(1.0);
        let ff = if c.keep_tip_feedforward {
            1.0
        } else {
            1.0 - s.weight
        };
        let ffdot = (ff - s.ff_prev) / dt;
        s.ff_prev = ff;
        s.weight = if c.ramp_time_s > 0.0 {
            (s.weight + dt / c.ramp_time_s).min(1.0)
        } else {
            1.0
        };
        (ff * z + trim_before, ff * zd + ffdot * z + trim_rate)
    }

    fn deck_law(
        &mut self,
        t_s: f64,
        m: &Measurements,
        op: &OperatorReference,
        z: f64,
        zd: f64,
    ) -> (f64, f64) {
        let c = self.p.deck;
        let dt = self.dt_s;
        let s = &mut self.deck;
        let deck_ref = *s.deck_ref_m.get_or_insert(m.deck_up_m);
        let low = *s.lowering_m.get_or_insert(op.payout_m);
        let h = m.payload_above_deck_m;
        let landed = s.report.touched_down_at_s.is_some();
        if !landed && h <= c.touchdown_threshold_m {
            s.report.touched_down_at_s = Some(t_s);
            s.report.touchdown_relative_velocity_up_m_s =
                Some(m.payload_rate_up_estimate_m_s() - m.deck_rate_up_m_s);
        } else if landed {
            s.report.max_separation_after_landing_m =
                s.report.max_separation_after_landing_m.max(h);
            if h > c.liftoff_threshold_m {
                s.lifted_off = true;
            } else if s.lifted_off && h <= c.touchdown_threshold_m {
                s.lifted_off = false;
                s.report.recontacts += 1;
            }
        }
        let rate = if s.report.touched_down_at_s.is_some() {
            if s.set_down_done_m < c.set_down_length_m {
                let r = c
                    .set_down_rate_m_s
                    .min((c.set_down_length_m - s.set_down_done_m) / dt);
                s.set_down_done_m += r * dt;
                r
            } else {
                0.0
            }
        } else if h <= c.slow_zone_m {
            op.payout_rate_m_s.min(c.landing_speed_m_s)
        } else {
            op.payout_rate_m_s
        };
        s.lowering_m = Some(low + rate * dt);
        let d = m.deck_up_m - deck_ref;
        (low + z - d, rate + zd - m.deck_rate_up_m_s)
    }
}
