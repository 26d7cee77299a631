//! Actuator limits on a reference: speed, acceleration, power, torque and
//! stroke, with every saturation counted.
//!
//! [`RateLimiter`] passes a desired position/velocity pair through
//! **unchanged** (bit for bit) while no limit is active. When a limit
//! binds it integrates its own state, tracking the desired position with a
//! first-order pull `v = v_d + gain (p_d - p)` clipped to the limits, and
//! re-synchronises with the desired reference once it has caught up. So an
//! ideal (unlimited) actuator never sees a filtered reference, and a limited
//! one never gets a command it cannot follow.

use liftsim_core::check;

use crate::Error;

/// Limits of one actuator axis. Every field defaults to "no limit".
///
/// Power and torque limits depend on the load (`load_n`, the force the
/// actuator works against: the wire tension for the winch).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorLimits {
    /// Maximum speed, m/s (> 0).
    pub max_speed_m_s: f64,
    /// Maximum acceleration, m/s^2 (> 0).
    pub max_accel_m_s2: f64,
    /// Maximum mechanical power `|load_n * v|`, W (> 0), in both directions
    /// (motoring and regenerating).
    pub max_power_w: f64,
    /// Maximum drum (motor) torque, N m (> 0). Used with `drum_radius_m`
    /// and `drum_inertia_kg_m2`: the drum equation
    /// `(I / r) a = r T - tau` bounds the payout acceleration to
    /// `[(r T - tau_max) r / I, (r T + tau_max) r / I]`.
    pub max_torque_n_m: f64,
    /// Drum radius, m (needed only with a torque limit).
    pub drum_radius_m: f64,
    /// Drum inertia about its axis, kg m^2 (needed only with a torque limit;
    /// thesis eq. 5.14, whose `I` is the drum's: docs/theory.md, C10).
    pub drum_inertia_kg_m2: f64,
    /// Lowest allowed position, m (stroke or payout end).
    pub position_min_m: f64,
    /// Highest allowed position, m.
    pub position_max_m: f64,
    /// Gain of the pull back to the desired position while limited, 1/s.
    pub tracking_gain_1_s: f64,
}

impl Default for ActuatorLimits {
    fn default() -> Self {
        Self {
            max_speed_m_s: f64::INFINITY,
            max_accel_m_s2: f64::INFINITY,
            max_power_w: f64::INFINITY,
            max_torque_n_m: f64::INFINITY,
            drum_radius_m: 1.0,
            drum_inertia_kg_m2: 0.0,
            position_min_m: f64::NEG_INFINITY,
            position_max_m: f64::INFINITY,
            tracking_gain_1_s: 2.0,
        }
    }
}

fn positive_or_inf(name: &str, v: f64) -> Result<(), Error> {
    if v == f64::INFINITY || (v.is_finite() && v > 0.0) {
        Ok(())
    } else {
        Err(
            liftsim_core::InvalidParameter::new(name, v, "must be > 0 (or infinite for no limit)")
                .into(),
        )
    }
}

impl ActuatorLimits {
    /// Checks every field; `prefix` names the table (e.g. `control.winch`).
    pub fn validate(&self, prefix: &str) -> Result<(), Error> {
        positive_or_inf(&format!("{prefix}.max_speed_m_s"), self.max_speed_m_s)?;
        positive_or_inf(&format!("{prefix}.max_accel_m_s2"), self.max_accel_m_s2)?;
        positive_or_inf(&format!("{prefix}.max_power_w"), self.max_power_w)?;
        positive_or_inf(&format!("{prefix}.max_torque_n_m"), self.max_torque_n_m)?;
        check::positive(&format!("{prefix}.drum_radius_m"), self.drum_radius_m)?;
        check::non_negative(
            &format!("{prefix}.drum_inertia_kg_m2"),
            self.drum_inertia_kg_m2,
        )?;
        check::positive(
            &format!("{prefix}.tracking_gain_1_s"),
            self.tracking_gain_1_s,
        )?;
        if self.position_min_m.is_nan()
            || self.position_max_m.is_nan()
            || self.position_min_m >= self.position_max_m
        {
            return Err(Error::Inconsistent(format!(
                "{prefix}: position_min_m = {} must be < position_max_m = {}",
                self.position_min_m, self.position_max_m
            )));
        }
        if self.max_torque_n_m.is_finite() && self.drum_inertia_kg_m2 <= 0.0 {
            return Err(Error::Inconsistent(format!(
                "{prefix}: a torque limit needs drum_inertia_kg_m2 > 0"
            )));
        }
        Ok(())
    }
}

/// How many steps each limit was active. A step can count in several.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SaturationCounts {
    /// Steps in which the speed limit clipped the reference.
    pub speed_steps: u64,
    /// Steps in which the acceleration limit clipped the reference.
    pub accel_steps: u64,
    /// Steps in which the power limit clipped the speed.
    pub power_steps: u64,
    /// Steps in which the torque limit clipped the acceleration.
    pub torque_steps: u64,
    /// Steps in which the stroke (position range) clipped the reference.
    pub stroke_steps: u64,
    /// Steps in which any limit was active.
    pub any_steps: u64,
    /// All steps seen.
    pub total_steps: u64,
}

impl SaturationCounts {
    /// Fraction of steps with any limit active, in [0, 1].
    pub fn saturated_fraction(&self) -> f64 {
        if self.total_steps == 0 {
            0.0
        } else {
            self.any_steps as f64 / self.total_steps as f64
        }
    }
}

/// One limited reference sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LimitedReference {
    /// Position, m.
    pub position_m: f64,
    /// Velocity, m/s.
    pub velocity_m_s: f64,
    /// Acceleration, m/s^2 (backward difference of the velocity).
    pub accel_m_s2: f64,
    /// True when any limit was active in this step.
    pub saturated: bool,
}

/// Speed / acceleration / power / torque / stroke limiter of a reference.
#[derive(Clone, Debug)]
pub struct RateLimiter {
    limits: ActuatorLimits,
    dt_s: f64,
    p_m: f64,
    v_m_s: f64,
    in_sync: bool,
    initialised: bool,
    counts: SaturationCounts,
}

impl RateLimiter {
    /// A limiter stepping every `dt_s` seconds.
    pub fn new(limits: ActuatorLimits, dt_s: f64) -> Result<Self, Error> {
        limits.validate("limits")?;
        check::positive("dt_s", dt_s)?;
        Ok(Self {
            limits,
            dt_s,
            p_m: 0.0,
            v_m_s: 0.0,
            in_sync: true,
            initialised: false,
            counts: SaturationCounts::default(),
        })
    }

    /// The limits in force.
    pub fn limits(&self) -> &ActuatorLimits {
        &self.limits
    }

    /// Saturation counts so far.
    pub fn counts(&self) -> SaturationCounts {
        self.counts
    }

    /// Speed bound for this load, m/s (the tighter of speed and power).
    fn speed_bound(&self, load_n: f64) -> (f64, bool) {
        let l = load_n.abs();
        let by_power = if l > 0.0 {
            self.limits.max_power_w / l
        } else {
            f64::INFINITY
        };
        if by_power < self.limits.max_speed_m_s {
            (by_power, true)
        } else {
            (self.limits.max_speed_m_s, false)
        }
    }

    /// Acceleration bounds `[lo, hi]` for this load, m/s^2, and whether the
    /// torque limit is the tighter one on each side.
    fn accel_bounds(&self, load_n: f64) -> (f64, f64, bool, bool) {
        let a = self.limits.max_accel_m_s2;
        let (mut lo, mut hi, mut tlo, mut thi) = (-a, a, false, false);
        let lim = &self.limits;
        if lim.max_torque_n_m.is_finite() && lim.drum_inertia_kg_m2 > 0.0 {
            let r = lim.drum_radius_m;
            let k = r / lim.drum_inertia_kg_m2;
            let t_lo = (r * load_n - lim.max_torque_n_m) * k;
            let t_hi = (r * load_n + lim.max_torque_n_m) * k;
            if t_lo > lo {
                lo = t_lo;
                tlo = true;
            }
            if t_hi < hi {
                hi = t_hi;
                thi = true;
            }
        }
        (lo, hi, tlo, thi)
    }

    /// Restarts the limiter at position `p_m`, velocity `v_m_s` (bumpless
    /// start). The first [`Self::step`] does this by itself from the desired
    /// reference.
    pub fn reset(&mut self, p_m: f64, v_m_s: f64) {
        self.p_m = p_m;
        self.v_m_s = v_m_s;
        self.in_sync = true;
        self.initialised = true;
    }

    /// One step: the desired position `p_d_m` and velocity `v_d_m_s` and the
    /// load the actuator works against, N. Returns the limited reference.
    pub fn step(&mut self, p_d_m: f64, v_d_m_s: f64, load_n: f64) -> LimitedReference {
        let dt = self.dt_s;
        let lim = self.limits;
        self.counts.total_steps += 1;
        if !self.initialised {
            self.p_m = p_d_m.clamp(lim.position_min_m, lim.position_max_m);
            let (vmax, _) = self.speed_bound(load_n);
            self.v_m_s = v_d_m_s.clamp(-vmax, vmax);
            self.initialised = true;
            self.in_sync = self.p_m == p_d_m && self.v_m_s == v_d_m_s;
            // The first sample starts at the desired state (bumpless); use
            // `reset` to start from the actuator's actual state instead.
        }
        let v_prev = self.v_m_s;
        let mut v = if self.in_sync {
            v_d_m_s
        } else {
            v_d_m_s + lim.tracking_gain_1_s * (p_d_m - self.p_m)
        };
        let (mut speed_sat, mut power_sat, mut accel_sat, mut torque_sat, mut stroke_sat) =
            (false, false, false, false, false);
        let (vmax, by_power) = self.speed_bound(load_n);
        if v.abs() > vmax {
            v = vmax.copysign(v);
            if by_power {
                power_sat = true;
            } else {
                speed_sat = true;
            }
        }
        // Stroke: do not drive past the ends within this step.
        let p_pred = self.p_m + v * dt;
        if p_pred > lim.position_max_m && v > 0.0 {
            v = ((lim.position_max_m - self.p_m) / dt).max(0.0);
            stroke_sat = true;
        } else if p_pred < lim.position_min_m && v < 0.0 {
            v = ((lim.position_min_m - self.p_m) / dt).min(0.0);
            stroke_sat = true;
        }
        let (alo, ahi, tlo, thi) = self.accel_bounds(load_n);
        let a_wanted = (v - v_prev) / dt;
        if a_wanted > ahi {
            v = v_prev + ahi * dt;
            if thi {
                torque_sat = true;
            } else {
                accel_sat = true;
            }
        } else if a_wanted < alo {
            v = v_prev + alo * dt;
            if tlo {
                torque_sat = true;
            } else {
                accel_sat = true;
            }
        }
        let saturated = speed_sat || power_sat || accel_sat || torque_sat || stroke_sat;
        let c = &mut self.counts;
        c.speed_steps += u64::from(speed_sat);
        c.power_steps += u64::from(power_sat);
        c.accel_steps += u64::from(accel_sat);
        c.torque_steps += u64::from(torque_sat);
        c.stroke_steps += u64::from(stroke_sat);
        c.any_steps += u64::from(saturated);

        if self.in_sync && !saturated {
            // Exact pass-through.
            self.p_m = p_d_m;
            self.v_m_s = v_d_m_s;
        } else {
            let p_new =
                (self.p_m + 0.5 * (v_prev + v) * dt).clamp(lim.position_min_m, lim.position_max_m);
            self.p_m = p_new;
            self.v_m_s = v;
            self.in_sync = false;
            if !saturated {
                // Caught up: re-synchronise when the desired reference is
                // within 10 um and reachable this step (speed and
                // acceleration within limits); the snap moves the
                // position by at most that tolerance.
                let tol_p = 1e-5 + 1e-9 * p_d_m.abs();
                let a_snap = (v_d_m_s - v_prev) / dt;
                if (p_new - p_d_m).abs() < tol_p
                    && v_d_m_s.abs() <= vmax
                    && a_snap >= alo
                    && a_snap <= ahi
                {
                    self.p_m = p_d_m;
                    self.v_m_s = v_d_m_s;
                    self.in_sync = true;
                }
            }
        }
        LimitedReference {
            position_m: self.p_m,
            velocity_m_s: self.v_m_s,
            accel_m_s2: (self.v_m_s - v_prev) / dt,
            saturated,
        }
    }
}
