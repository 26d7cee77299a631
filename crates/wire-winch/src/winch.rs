//! The winch: drum, motor, speed loop and limits.
//!
//! States (owned by the integrator, see [`crate::lift`]): the payout `l`
//! (m of unstretched wire off the drum) and its rate `l_dot` (m/s,
//! positive paying out). The drum, reduced to the wire's line of action,
//! has mass `M_d = J / r^2`:
//!
//! ```text
//! M_d l_ddot = F_w + F_m                          (thesis eq. 3.20)
//! ```
//!
//! with `F_w` the wire's pull on the drum (see [`crate::lift`]) and `F_m`
//! the motor force at the drum rim, **positive paying out** (thesis `Fm`).
//! Motor torque `tau = F_m r` (N m), power `P = F_m l_dot` (W, positive
//! when the motor drives the drum, negative when it brakes/regenerates).
//!
//! # Speed loop (how the thesis's kv = 25 000, kp = 15 are read)
//!
//! The thesis (5.3) gives "kv = 25 000, kp = 15" for "the motor control
//! loop" and "motor position control" without units. liftsim reads them as
//! a cascade: a proportional position loop `kp` (1/s) produces a payout
//! rate reference, a proportional speed loop `kv` (N per m/s at the drum
//! rim, i.e. N m per rad/s of drum speed for r = 1 m) produces the motor
//! force:
//!
//! ```text
//! v_ref = clamp(l_dot_ff + kp (l_ref - l), -v_max, v_max)
//! F_m   = kv (v_ref - l_dot) + F_ff - [load feedforward] F_w
//! ```
//!
//! (`F_ff` is the command's motor-force feedforward, zero unless a
//! controller uses torque mode.)
//!
//! With the thesis's numbers (no load feedforward) the speed loop's
//! bandwidth is `kv / M`: 25 000 / 15 700 = 1.59 rad/s for the drum alone
//! and 25 000 / 36 700 = 0.68 rad/s with the 21 000 kg payload following
//! the drum on the stiff wire; the closed position loop is
//! `M s^2 + kv s + kv kp`: omega_n = sqrt(kv kp / M) = 3.20 rad/s with
//! damping ratio 0.11 (payload on), and a static droop of
//! `m g / (kv kp)` = 0.55 m under the hanging payload. Both bandwidths are
//! at or below the wave frequencies of Table 5.1 (0.74-1.57 rad/s), so
//! with these gains the winch cannot track a compensation reference: this
//! is the "response time" concern of the thesis. [`SpeedLoop::thesis`]
//! reproduces them; [`SpeedLoop::with_bandwidth`] (and the default) gives
//! a realistic drive with load (tension) feedforward, whose speed loop
//! then only has to move the drum's own inertia.
//!
//! # Limits and saturation
//!
//! Applied in this order, each reported in [`DriveFlags`]: speed reference
//! clamp; no reference beyond the drum's capacity or below its minimum
//! payout; acceleration limit (the force is clamped so that
//! `|l_ddot| <= a_max`); speed guard (no acceleration away from zero while
//! `|l_dot| >= v_max`); torque limit `|F_m| r <= tau_max`; power limit
//! `|F_m l_dot| <= P_max`. Torque and power are physical limits applied
//! last, so when they saturate the acceleration limit can be exceeded (the
//! load then drives the drum); the flags say so.

use liftsim_core::check;

use liftsim_core::thesis;

pub use liftsim_core::lift::{DriveFlags, DriveOutput, WinchCommand};

use crate::error::Error;

/// The drum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrumSpec {
    /// Effective radius at the wire's line of action, m (thesis: 1).
    pub radius_m: f64,
    /// Moment of inertia about its axis, kg m^2 (including the motor
    /// reduced to the drum; thesis eq. 5.14 read as docs/theory.md C10 says:
    /// 15 700, the drum's, not the payload's).
    pub inertia_kg_m2: f64,
    /// Wire length the drum holds, m.
    pub capacity_m: f64,
    /// Smallest payout the drive allows, m (> 0).
    pub min_payout_m: f64,
}

impl DrumSpec {
    /// The thesis's drum: r = 1 m, J = 15 700 kg m^2 (a solid steel-like
    /// cylinder, density 5000 kg/m^3, about 2 m long); capacity 3000 m
    /// (not given by the thesis).
    pub fn thesis() -> Self {
        Self {
            radius_m: thesis::DRUM_RADIUS_M,
            inertia_kg_m2: thesis::DRUM_INERTIA_KG_M2,
            capacity_m: 3000.0,
            min_payout_m: 1.0,
        }
    }

    /// Inertia `(1/2) rho pi r^2 L r^2` of a solid cylinder, kg m^2.
    pub fn solid_cylinder_inertia_kg_m2(radius_m: f64, length_m: f64, density_kg_m3: f64) -> f64 {
        0.5 * density_kg_m3 * core::f64::consts::PI * radius_m.powi(2) * length_m * radius_m.powi(2)
    }

    /// Drum inertia reduced to the wire line, `J / r^2`, kg.
    pub fn reduced_mass_kg(&self) -> f64 {
        self.inertia_kg_m2 / (self.radius_m * self.radius_m)
    }
}

/// Drive limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveLimits {
    /// Largest |payout rate|, m/s.
    pub max_speed_m_s: f64,
    /// Largest |payout acceleration| the drive commands, m/s^2.
    pub max_accel_m_s2: f64,
    /// Largest |motor torque| at the drum, N m.
    pub max_torque_n_m: f64,
    /// Largest |motor power|, W.
    pub max_power_w: f64,
}

impl DriveLimits {
    /// No limits (the thesis gives none).
    pub const fn unlimited() -> Self {
        Self {
            max_speed_m_s: f64::INFINITY,
            max_accel_m_s2: f64::INFINITY,
            max_torque_n_m: f64::INFINITY,
            max_power_w: f64::INFINITY,
        }
    }
}

impl Default for DriveLimits {
    /// Illustrative limits of a large offshore AHC winch: 3 m/s, 3 m/s^2,
    /// 600 kN m, 2 MW.
    fn default() -> Self {
        Self {
            max_speed_m_s: 3.0,
            max_accel_m_s2: 3.0,
            max_torque_n_m: 6.0e5,
            max_power_w: 2.0e6,
        }
    }
}

/// The motor's speed loop (see the module docs for how the gains are read).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedLoop {
    /// Speed-loop gain, N per (m/s) at the drum rim (= N m s/rad of drum
    /// speed times r^2).
    pub kv_n_s_m: f64,
    /// Position-loop gain, 1/s (m/s of rate reference per m of error).
    pub kp_1_s: f64,
    /// Whether the drive adds the measured wire pull to its force (load
    /// feedforward), so the speed loop only has to move the drum.
    pub load_feedforward: bool,
}

impl SpeedLoop {
    /// The thesis's gains kv = 25 000 N s/m, kp = 15 1/s, no load
    /// feedforward.
    pub fn thesis() -> Self {
        Self {
            kv_n_s_m: thesis::WINCH_KV_N_S_M,
            kp_1_s: thesis::WINCH_KP_1_S,
            load_feedforward: false,
        }
    }

    /// A speed loop of bandwidth `bandwidth_rad_s` for a drum of reduced
    /// mass `drum_reduced_mass_kg` (J/r^2) with load feedforward
    /// (`kv = bandwidth * J / r^2`), and a position loop of bandwidth
    /// `position_bandwidth_rad_s` (`kp`).
    pub fn with_bandwidth(
        bandwidth_rad_s: f64,
        drum_reduced_mass_kg: f64,
        position_bandwidth_rad_s: f64,
    ) -> Self {
        Self {
            kv_n_s_m: bandwidth_rad_s * drum_reduced_mass_kg,
            kp_1_s: position_bandwidth_rad_s,
            load_feedforward: true,
        }
    }

    /// Bandwidth of the speed loop, rad/s, for a moving mass `mass_kg`
    /// (the drum's J/r^2, plus the payload's mass when it follows the drum
    /// without load feedforward).
    pub fn bandwidth_rad_s(&self, mass_kg: f64) -> f64 {
        self.kv_n_s_m / mass_kg
    }
}

/// A winch's parameters (a scenario's `[winch]` is [`crate::WinchConfig`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchSpec {
    /// The drum.
    pub drum: DrumSpec,
    /// Drive limits.
    pub limits: DriveLimits,
    /// Speed loop.
    pub speed_loop: SpeedLoop,
    /// Fixed wire length between the drum and the crane-tip sheave, m
    /// (part of the payout, stretched by the same tension).
    pub deck_wire_length_m: f64,
}

impl WinchSpec {
    /// The thesis's winch: thesis drum, kv = 25 000, kp = 15, no limits.
    pub fn thesis() -> Self {
        Self {
            drum: DrumSpec::thesis(),
            limits: DriveLimits::unlimited(),
            speed_loop: SpeedLoop::thesis(),
            deck_wire_length_m: 0.0,
        }
    }

    /// The thesis drum with a realistic drive: [`DriveLimits::default`]
    /// and a speed loop of `bandwidth_rad_s` with load feedforward
    /// (position loop `bandwidth_rad_s / 10`).
    pub fn high_bandwidth(bandwidth_rad_s: f64) -> Self {
        let drum = DrumSpec::thesis();
        Self {
            drum,
            limits: DriveLimits::default(),
            speed_loop: SpeedLoop::with_bandwidth(
                bandwidth_rad_s,
                drum.reduced_mass_kg(),
                bandwidth_rad_s / 10.0,
            ),
            deck_wire_length_m: 0.0,
        }
    }
}

/// Counts of steps in which each limit acted (the runner calls
/// [`SaturationCounters::record`] once per step).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SaturationCounters {
    /// Steps recorded.
    pub steps: u64,
    /// Steps with the rate reference clamped.
    pub speed_ref_limited: u64,
    /// Steps with the speed guard active.
    pub speed_limited: u64,
    /// Steps with the acceleration limit active.
    pub accel_limited: u64,
    /// Steps with the torque limit active.
    pub torque_limited: u64,
    /// Steps with the power limit active.
    pub power_limited: u64,
    /// Steps stopped at a payout end.
    pub payout_end_limited: u64,
}

impl SaturationCounters {
    /// Adds one step's flags.
    pub fn record(&mut self, f: &DriveFlags) {
        self.steps += 1;
        self.speed_ref_limited += u64::from(f.speed_ref_limited);
        self.speed_limited += u64::from(f.speed_limited);
        self.accel_limited += u64::from(f.accel_limited);
        self.torque_limited += u64::from(f.torque_limited);
        self.power_limited += u64::from(f.power_limited);
        self.payout_end_limited += u64::from(f.payout_end_limited);
    }
}

/// A validated winch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Winch {
    spec: WinchSpec,
    reduced_mass_kg: f64,
}

impl Winch {
    /// Validates `spec`: positive radius, inertia, capacity, minimum payout
    /// below capacity, non-negative gains, positive limits, deck wire
    /// length in [0, minimum payout).
    pub fn new(spec: WinchSpec) -> Result<Self, Error> {
        let d = &spec.drum;
        check::positive("winch.drum.radius_m", d.radius_m)?;
        check::positive("winch.drum.inertia_kg_m2", d.inertia_kg_m2)?;
        check::positive("winch.drum.capacity_m", d.capacity_m)?;
        check::positive("winch.drum.min_payout_m", d.min_payout_m)?;
        check::in_range("winch.drum.min_payout_m", d.min_payout_m, 0.0, d.capacity_m)?;
        let l = &spec.limits;
        for (name, v) in [
            ("winch.limits.max_speed_m_s", l.max_speed_m_s),
            ("winch.limits.max_accel_m_s2", l.max_accel_m_s2),
            ("winch.limits.max_torque_n_m", l.max_torque_n_m),
            ("winch.limits.max_power_w", l.max_power_w),
        ] {
            if v != f64::INFINITY {
                check::positive(name, v)?;
            }
        }
        check::non_negative("winch.speed_loop.kv_n_s_m", spec.speed_loop.kv_n_s_m)?;
        check::non_negative("winch.speed_loop.kp_1_s", spec.speed_loop.kp_1_s)?;
        check::non_negative("winch.deck_wire_length_m", spec.deck_wire_length_m)?;
        if spec.deck_wire_length_m >= d.min_payout_m {
            return Err(liftsim_core::InvalidParameter::new(
                "winch.deck_wire_length_m",
                spec.deck_wire_length_m,
                format!("must be < winch.drum.min_payout_m = {}", d.min_payout_m),
            )
            .into());
        }
        Ok(Self {
            spec,
            reduced_mass_kg: d.reduced_mass_kg(),
        })
    }

    /// The thesis's winch ([`WinchSpec::thesis`]), infallible.
    pub fn thesis() -> Self {
        let spec = WinchSpec::thesis();
        Self {
            spec,
            reduced_mass_kg: spec.drum.reduced_mass_kg(),
        }
    }

    /// The specification.
    pub fn spec(&self) -> &WinchSpec {
        &self.spec
    }

    /// Drum inertia reduced to the wire line, J/r^2, kg.
    pub fn reduced_mass_kg(&self) -> f64 {
        self.reduced_mass_kg
    }

    /// Checks a payout against the drum: `min_payout_m <= payout_m <=
    /// capacity_m`.
    pub fn check_payout(&self, payout_m: f64) -> Result<f64, Error> {
        let d = &self.spec.drum;
        if payout_m.is_finite() && payout_m >= d.min_payout_m && payout_m <= d.capacity_m {
            Ok(payout_m)
        } else {
            Err(Error::PayoutOutOfRange {
                payout_m,
                capacity_m: d.capacity_m,
            })
        }
    }

    /// The drive's force and the drum's acceleration for command `cmd` at
    /// payout `payout_m`, rate `rate_m_s` and wire pull on the drum
    /// `wire_force_n` (N, positive pulling wire off the drum). Pure, no
    /// allocation.
    pub fn drive(
        &self,
        cmd: &WinchCommand,
        payout_m: f64,
        rate_m_s: f64,
        wire_force_n: f64,
    ) -> DriveOutput {
        let mut flags = DriveFlags::default();
        let lim = &self.spec.limits;
        let drum = &self.spec.drum;
        let m_d = self.reduced_mass_kg;
        let r = drum.radius_m;
        if cmd.brake {
            return DriveOutput {
                rate_ref_m_s: 0.0,
                motor_force_n: -wire_force_n,
                torque_n_m: -wire_force_n * r,
                power_w: 0.0,
                payout_accel_m_s2: 0.0,
                flags,
            };
        }
        let sl = &self.spec.speed_loop;
        let mut v_ref = cmd.payout_rate_ff_m_s + sl.kp_1_s * (cmd.payout_ref_m - payout_m);
        if v_ref.abs() > lim.max_speed_m_s {
            v_ref = v_ref.clamp(-lim.max_speed_m_s, lim.max_speed_m_s);
            flags.speed_ref_limited = true;
        }
        if (payout_m >= drum.capacity_m && v_ref > 0.0)
            || (payout_m <= drum.min_payout_m && v_ref < 0.0)
        {
            v_ref = 0.0;
            flags.payout_end_limited = true;
        }
        let mut f = sl.kv_n_s_m * (v_ref - rate_m_s) + cmd.motor_force_ff_n;
        if sl.load_feedforward {
            f -= wire_force_n;
        }
        // Acceleration the drive would command.
        let mut a = (f + wire_force_n) / m_d;
        if a.abs() > lim.max_accel_m_s2 {
            a = a.clamp(-lim.max_accel_m_s2, lim.max_accel_m_s2);
            flags.accel_limited = true;
        }
        if (rate_m_s >= lim.max_speed_m_s && a > 0.0) || (rate_m_s <= -lim.max_speed_m_s && a < 0.0)
        {
            a = 0.0;
            flags.speed_limited = true;
        }
        if flags.accel_limited || flags.speed_limited {
            f = a * m_d - wire_force_n;
        }
        let f_torque = lim.max_torque_n_m / r;
        if f.abs() > f_torque {
            f = f.clamp(-f_torque, f_torque);
            flags.torque_limited = true;
        }
        let p = f * rate_m_s;
        if p.abs() > lim.max_power_w {
            let f_power = lim.max_power_w / rate_m_s.abs();
            f = f.clamp(-f_power, f_power);
            flags.power_limited = true;
        }
        DriveOutput {
            rate_ref_m_s: v_ref,
            motor_force_n: f,
            torque_n_m: f * r,
            power_w: f * rate_m_s,
            payout_accel_m_s2: (f + wire_force_n) / m_d,
            flags,
        }
    }
}
