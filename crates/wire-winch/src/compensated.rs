//! The lift with a heave compensator in the load path
//! ([`crate::compensator`]), in series with the elastic wire and the winch.
//!
//! # State
//!
//! [`CompensatedState`] = `SVector<f64, 16>`: payload NED position (0..3)
//! and velocity (3..6), payout and its rate (6, 7), the rod end's NED
//! position (8..11) and velocity (11..14) (in-line: the hook; crown: the
//! tip sheave, of which only the vertical moves: it rides on the vessel's
//! cylinder under the tip), the re-balancing progress `r` in [0, 1] (14)
//! and the active servo's integral of its stroke error, m s (15; 0 when
//! passive).
//!
//! # Equations (NED, z down)
//!
//! In-line, with the hook `h` on the wire from the tip `p_t` and the
//! payload `p` on the compensator below it:
//!
//! ```text
//! wire: d = |h - p_t|, u = (h - p_t)/d, e = L_d + d - l, T = max(0, k e + c e')
//! comp: s = |p - h|, w = (p - h)/s, x = s - L_0, F = F_c(x, x')   (tension, N)
//! m_h h'' = m_h g z - T u + F w
//! (m + A) p'' = m g z - F w + F_ext
//! ```
//!
//! Crown-mounted, with the sheave `q = (p_t,n, p_t,e, z_q)` riding
//! vertically on the cylinder under the tip (`x = z_q - z_t`):
//!
//! ```text
//! wire: d = |p - q|, u = (p - q)/d, e = L_d + d - l, T as above
//! m_c z_q'' = m_c g + T u_z - F
//! (m + A) p'' = m g z - T u + F_ext
//! ```
//!
//! The winch is the plain lift's (`M_d l'' = F_w + F_m`). The cylinder's
//! axis is taken as vertical (NED z): over the degrees of roll and pitch of
//! a crane vessel its tilt changes the stroke by `1 - cos`, a part in a
//! thousand. The re-balancing progress grows at `1 / rebalance_time_s`
//! while the payload is fully submerged and blends the gas constant from
//! its in-air balance to the one that carries the submerged weight at the
//! balance stroke.

use liftsim_core::lift::{CompensatorOutputs, LiftInput, LiftModel, LiftOutputs};
use liftsim_core::{InvalidParameter, Ned, Vec3};
use nalgebra::{SVector, Vector3};

use crate::compensator::{ActiveCylinderConfig, CompensatorConfig, CompensatorMount, GasSpring};
use crate::error::Error;
use crate::lift::LiftSystem;
use crate::payload::swing_angles;
use crate::wire::Wire;

/// Number of states of [`CompensatedState`].
pub const COMPENSATED_STATES: usize = 16;

/// The integrated state (module documentation).
pub type CompensatedState = SVector<f64, COMPENSATED_STATES>;

/// Index of the rod end's NED position (3 entries).
const IDX_ROD: usize = 8;
/// Index of the rod end's NED velocity (3 entries).
const IDX_ROD_VEL: usize = 11;
/// Index of the re-balancing progress.
const IDX_REBALANCE: usize = 14;
/// Index of the servo's integral of its stroke error.
const IDX_SERVO_INTEGRAL: usize = 15;

/// Smallest unstretched length used in `k = E A / l`, m.
const MIN_LENGTH_M: f64 = 1e-3;

/// Submerged fraction from which the payload counts as fully submerged.
const FULLY_SUBMERGED: f64 = 1.0 - 1e-9;

/// The wire, winch, payload and a compensator between them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompensatedLift {
    lift: LiftSystem,
    cfg: CompensatorConfig,
    /// The gas as balanced before the splash zone.
    gas: GasSpring,
    /// The gas re-balanced for the submerged weight (= `gas` without
    /// re-balancing).
    gas_submerged: GasSpring,
    /// Active servo gains (0 when passive).
    servo: ServoGains,
}

/// The active cylinder's PID servo on its stroke error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct ServoGains {
    kp_n_m: f64,
    ki_n_m_s: f64,
    kd_n_s_m: f64,
}

impl ServoGains {
    /// Gains that place the poles of payload mass `mass_kg` on the servo
    /// at `(s^2 + 2 zeta w s + w^2)(s + w)`, `w` the bandwidth: `m s^3 +
    /// kd s^2 + kp s + ki` with `kd = (2 zeta + 1) w m`, `kp = (2 zeta + 1)
    /// w^2 m`, `ki = w^3 m`. The integral carries the static load the gas
    /// does not (all of it for an active-only cylinder).
    fn placed(mass_kg: f64, a: ActiveCylinderConfig) -> Self {
        let (w, z) = (a.bandwidth_rad_s, a.damping_ratio);
        Self {
            kp_n_m: (2.0 * z + 1.0) * w * w * mass_kg,
            ki_n_m_s: w * w * w * mass_kg,
            kd_n_s_m: (2.0 * z + 1.0) * w * mass_kg,
        }
    }
}

/// The wire between its top and its end.
struct WireLeg {
    /// Unit vector from top to end, NED.
    unit: Vector3<f64>,
    stretch_m: f64,
    stretch_rate_m_s: f64,
    stiffness_n_m: f64,
    tension_n: f64,
    /// Pull on the drum, N (the plain lift's).
    drum_force_n: f64,
    /// Distance from top to end, m.
    length_m: f64,
}

/// Everything the derivative and the outputs share.
struct Eval {
    dx: CompensatedState,
    out: LiftOutputs,
}

impl CompensatedLift {
    /// The lift `lift` with compensator `cfg`, its gas balanced for the
    /// payload's balance weight `balance_n` (N) and re-balanced (when
    /// configured) for its submerged weight `submerged_weight_n` (N). A
    /// crown-mounted cylinder also carries its moving mass (the sheave):
    /// its weight is added to both.
    pub fn new(
        lift: LiftSystem,
        cfg: CompensatorConfig,
        balance_n: f64,
        submerged_weight_n: f64,
    ) -> Result<Self, Error> {
        cfg.validate("compensator")?;
        let carried_n = match cfg.mount {
            CompensatorMount::InLine => 0.0,
            CompensatorMount::Crown => cfg.moving_mass_kg * lift.gravity_m_s2(),
        };
        let (balance_n, submerged_weight_n) =
            (balance_n + carried_n, submerged_weight_n + carried_n);
        let mut gas = cfg.gas_spring(balance_n);
        if cfg.active.is_some_and(|a| !a.gas) {
            gas.gas_constant = 0.0;
        }
        let gas_submerged = if cfg.rebalance_submerged && gas.gas_constant > 0.0 {
            gas.rebalanced(submerged_weight_n, cfg.balance_stroke_m())
        } else {
            gas
        };
        let servo = cfg.active.map_or(ServoGains::default(), |a| {
            ServoGains::placed(lift.mass_kg(), a)
        });
        Ok(Self {
            lift,
            cfg,
            gas,
            gas_submerged,
            servo,
        })
    }

    /// The lift without the compensator.
    pub fn lift(&self) -> &LiftSystem {
        &self.lift
    }

    /// The compensator's parameters.
    pub fn config(&self) -> &CompensatorConfig {
        &self.cfg
    }

    /// The gas as balanced before the splash zone.
    pub fn gas(&self) -> &GasSpring {
        &self.gas
    }

    /// The gas after re-balancing for the submerged weight.
    pub fn gas_submerged(&self) -> &GasSpring {
        &self.gas_submerged
    }

    /// The same lift with gas `gas` (for statics at a re-balancing step).
    fn with_gas(&self, gas: GasSpring) -> Self {
        Self { gas, ..*self }
    }

    /// The gas at re-balancing progress `r` in [0, 1].
    fn gas_at(&self, r: f64) -> GasSpring {
        let r = r.clamp(0.0, 1.0);
        GasSpring {
            gas_constant: self.gas.gas_constant
                + r * (self.gas_submerged.gas_constant - self.gas.gas_constant),
            ..self.gas
        }
    }

    /// Natural period of the payload (with `added_mass_kg` of added mass;
    /// crown-mounted, with the sheave's moving mass) on the gas spring
    /// linearised at the balance stroke, s; infinite without gas (an
    /// active-only cylinder).
    pub fn natural_period_s(&self, added_mass_kg: f64) -> f64 {
        if self.gas.gas_constant <= 0.0 {
            return f64::INFINITY;
        }
        let moving = match self.cfg.mount {
            CompensatorMount::InLine => 0.0,
            CompensatorMount::Crown => self.cfg.moving_mass_kg,
        };
        self.gas.natural_period_s(
            self.lift.mass_kg() + added_mass_kg + moving,
            self.cfg.balance_stroke_m(),
        )
    }

    /// Gas pressure at the balance stroke, Pa (before re-balancing).
    pub fn balance_pressure_pa(&self) -> f64 {
        self.gas.pressure_pa(self.cfg.balance_stroke_m())
    }

    /// The stroke at which the compensator carries `force_n` statically, m
    /// (on a stop beyond the stroke, by its stiffness).
    /// An active cylinder's servo holds the balance stroke.
    pub fn static_stroke_m(&self, force_n: f64) -> f64 {
        let g = &self.gas;
        let k = self.cfg.stop_stiffness_n_m;
        if self.cfg.active.is_some() {
            return self.cfg.balance_stroke_m();
        }
        let (f0, fs) = (g.force_n(0.0), g.force_n(self.cfg.stroke_m));
        if force_n < f0 {
            -(f0 - force_n) / k
        } else if force_n > fs {
            self.cfg.stroke_m + (force_n - fs) / k
        } else {
            g.stroke_for_force_m(force_n)
        }
    }

    /// The end stops' damping coefficient, N s/m: the damping ratio of
    /// the lighter of the moving mass and the payload on the stop.
    fn stop_damping_n_s_m(&self) -> f64 {
        let k = self.cfg.stop_stiffness_n_m;
        let m = self.cfg.moving_mass_kg.min(self.lift.mass_kg());
        2.0 * self.cfg.stop_damping_ratio * (k * m).sqrt()
    }

    /// The end stops at stroke `x` and rate `xd`: their force (positive:
    /// adds to the tension, the upper stop resisting extension; negative:
    /// the lower stop pushing the ends apart) and the power their damping
    /// takes, W (>= 0). A stop presses with `max(0, k d + c d')` at
    /// penetration `d`: it never pulls, so it gains no energy.
    fn stop(&self, x: f64, xd: f64) -> (f64, f64) {
        let k = self.cfg.stop_stiffness_n_m;
        let c = self.stop_damping_n_s_m();
        let s = self.cfg.stroke_m;
        let (d, rate, sign) = if x > s {
            (x - s, xd, 1.0)
        } else if x < 0.0 {
            (-x, -xd, -1.0)
        } else {
            return (0.0, 0.0);
        };
        let f = k * d + c * rate;
        if f > 0.0 {
            (sign * f, c * rate * rate)
        } else {
            (0.0, 0.0)
        }
    }

    /// The compensator's tension at stroke `x`, rate `xd`, with the gas
    /// `gas`, the active offset reference `(x_ref, xd_ref)` relative to
    /// the balance stroke and the servo's integral `integral_m_s`; its
    /// outputs and the rate of the servo's integral (0 while the force
    /// limit holds it: no wind-up).
    fn force(
        &self,
        gas: &GasSpring,
        x: f64,
        xd: f64,
        offset: [f64; 2],
        integral_m_s: f64,
    ) -> (CompensatorOutputs, f64) {
        let c = &self.cfg;
        // On a stop the piston is at the end of its travel: the gas is
        // compressed no further.
        let pressure = if gas.gas_constant > 0.0 {
            gas.pressure_pa(x.clamp(0.0, c.stroke_m))
        } else {
            0.0
        };
        let f_gas = pressure * gas.area_m2;
        let f_orifice = c.orifice_damping_n_s2_m2 * xd.abs() * xd;
        let f_laminar = c.laminar_damping_n_s_m * xd;
        let f_friction = c.seal_friction_n * (xd / c.friction_speed_m_s).tanh();
        let (f_stop, stop_dissipation) = self.stop(x, xd);
        let (active, integral_rate) = match c.active {
            Some(a) => {
                let k = &self.servo;
                let error = c.balance_stroke_m() + offset[0] - x;
                let f =
                    k.kp_n_m * error + k.ki_n_m_s * integral_m_s + k.kd_n_s_m * (offset[1] - xd);
                match a.max_force_n {
                    Some(m) if f.abs() > m => (f.clamp(-m, m), 0.0),
                    _ => (f, error),
                }
            }
            None => (0.0, 0.0),
        };
        // The active cylinder pulls the ends together with `-active` (a
        // positive servo force extends the stroke).
        let force_n = f_gas + f_orifice + f_laminar + f_friction + f_stop - active;
        let out = CompensatorOutputs {
            stroke_m: x,
            stroke_rate_m_s: xd,
            gas_pressure_pa: pressure,
            force_n,
            dissipated_power_w: (f_orifice + f_laminar + f_friction) * xd + stop_dissipation,
            active_force_n: active,
            active_power_w: active * xd,
            on_stop: !(0.0..=c.stroke_m).contains(&x),
            active: c.active.is_some(),
        };
        (out, integral_rate)
    }

    /// The wire from `top` to `end` (each a position and a velocity, NED)
    /// at payout `[l, l']`, carrying `carried_kg` below it.
    fn wire(
        &self,
        top: [Vector3<f64>; 2],
        end: [Vector3<f64>; 2],
        payout: [f64; 2],
        carried_kg: f64,
    ) -> WireLeg {
        let l = payout[0].max(MIN_LENGTH_M);
        let rel = end[0] - top[0];
        let length_m = rel.norm();
        let unit = if length_m > 1e-9 {
            rel / length_m
        } else {
            Vector3::new(0.0, 0.0, 1.0)
        };
        let stretch_m = self.lift.winch().spec().deck_wire_length_m + length_m - l;
        let stretch_rate_m_s = unit.dot(&(end[1] - top[1])) - payout[1];
        let wire = self.lift.wire();
        let stiffness_n_m = wire.stiffness_n_m(l);
        let c = wire.damping_n_s_m(l, carried_kg);
        let tension_n = Wire::tension_n(stiffness_n_m, c, stretch_m, stretch_rate_m_s);
        WireLeg {
            unit,
            stretch_m,
            stretch_rate_m_s,
            stiffness_n_m,
            tension_n,
            drum_force_n: tension_n * (1.0 + stretch_m.max(0.0) / (2.0 * l)),
            length_m,
        }
    }

    fn evaluate(&self, x: &CompensatedState, input: &LiftInput) -> Eval {
        let g = self.lift.gravity_m_s2();
        let m = self.lift.mass_kg();
        let mc = self.cfg.moving_mass_kg;
        let zhat = Vector3::new(0.0, 0.0, 1.0);
        let p = Vector3::new(x[0], x[1], x[2]);
        let v = Vector3::new(x[3], x[4], x[5]);
        let (l_raw, ld) = (x[6], x[7]);
        let r = x[IDX_REBALANCE];
        let tip = input.tip_position_m.v;
        let tip_v = input.tip_velocity_m_s.v;
        let gas = self.gas_at(r);
        let offset = [input.load_path_offset_m, input.load_path_offset_rate_m_s];
        let mh = self.lift.mass_kg() + input.added_mass_horizontal_kg;
        let mv = self.lift.mass_kg() + input.added_mass_vertical_kg;
        let mut dx = CompensatedState::zeros();
        let (leg, comp, accel, integral_rate);
        match self.cfg.mount {
            CompensatorMount::InLine => {
                let h = Vector3::new(x[IDX_ROD], x[IDX_ROD + 1], x[IDX_ROD + 2]);
                let hv = Vector3::new(x[IDX_ROD_VEL], x[IDX_ROD_VEL + 1], x[IDX_ROD_VEL + 2]);
                leg = self.wire([tip, tip_v], [h, hv], [l_raw, ld], m + mc);
                let rel = p - h;
                let s = rel.norm();
                let w = if s > 1e-9 { rel / s } else { zhat };
                let xs = s - self.cfg.retracted_length_m;
                let xsd = w.dot(&(v - hv));
                (comp, integral_rate) = self.force(&gas, xs, xsd, offset, x[IDX_SERVO_INTEGRAL]);
                let f_h = zhat * (mc * g) - leg.unit * leg.tension_n + w * comp.force_n;
                let a_h = f_h / mc;
                let f_p = zhat * (m * g) - w * comp.force_n + input.external_force_n.v;
                accel = Vector3::new(f_p.x / mh, f_p.y / mh, f_p.z / mv);
                for i in 0..3 {
                    dx[IDX_ROD + i] = hv[i];
                    dx[IDX_ROD_VEL + i] = a_h[i];
                }
            }
            CompensatorMount::Crown => {
                let zq = x[IDX_ROD + 2];
                let zqd = x[IDX_ROD_VEL + 2];
                let q = Vector3::new(tip.x, tip.y, zq);
                let qv = Vector3::new(tip_v.x, tip_v.y, zqd);
                leg = self.wire([q, qv], [p, v], [l_raw, ld], m);
                let xs = zq - tip.z;
                let xsd = zqd - tip_v.z;
                (comp, integral_rate) = self.force(&gas, xs, xsd, offset, x[IDX_SERVO_INTEGRAL]);
                let a_q = (mc * g + leg.tension_n * leg.unit.z - comp.force_n) / mc;
                let f_p = zhat * (m * g) - leg.unit * leg.tension_n + input.external_force_n.v;
                accel = Vector3::new(f_p.x / mh, f_p.y / mh, f_p.z / mv);
                dx[IDX_ROD + 2] = zqd;
                dx[IDX_ROD_VEL + 2] = a_q;
            }
        }
        let drive = self
            .lift
            .winch()
            .drive(&input.winch, l_raw, ld, leg.drum_force_n);
        for i in 0..3 {
            dx[i] = v[i];
            dx[3 + i] = accel[i];
        }
        (dx[6], dx[7]) = if input.winch.brake {
            (0.0, 0.0)
        } else {
            (ld, drive.payout_accel_m_s2)
        };
        dx[IDX_SERVO_INTEGRAL] = integral_rate;
        dx[IDX_REBALANCE] = if self.cfg.rebalance_submerged
            && input.payload_submerged_fraction >= FULLY_SUBMERGED
            && r < 1.0
        {
            1.0 / self.cfg.rebalance_time_s
        } else {
            0.0
        };
        let wire = self.lift.wire();
        let t = leg.tension_n;
        let out = LiftOutputs {
            tension_n: t,
            wire_force_on_drum_n: leg.drum_force_n,
            stretch_m: leg.stretch_m,
            stretch_rate_m_s: leg.stretch_rate_m_s,
            stiffness_n_m: leg.stiffness_n_m,
            slack: t <= 0.0,
            swl_exceeded: t > wire.swl_n(),
            mbl_exceeded: t > wire.mbl_n(),
            hanging_length_m: (p - tip).norm().max(leg.length_m),
            payload_accel_m_s2: Vec3::from_vector(accel),
            swing: Default::default(),
            drive,
            compensator: Some(comp),
            top_tension_n: None,
        };
        Eval { dx, out }
    }

    /// Mechanical energy at state `x` with no added mass, J: kinetic
    /// energy of payload, rod end and drum, gravity potential, wire
    /// elastic energy, gas energy and the stops' elastic energy (for the
    /// energy balance with damping off).
    pub fn energy_j(&self, x: &CompensatedState, tip_position_m: Vec3<Ned>) -> f64 {
        let g = self.lift.gravity_m_s2();
        let (m, mc) = (self.lift.mass_kg(), self.cfg.moving_mass_kg);
        let p = Vector3::new(x[0], x[1], x[2]);
        let v = Vector3::new(x[3], x[4], x[5]);
        let l = x[6].max(MIN_LENGTH_M);
        let tip = tip_position_m.v;
        let (rod, rod_v, stroke) = match self.cfg.mount {
            CompensatorMount::InLine => {
                let h = Vector3::new(x[IDX_ROD], x[IDX_ROD + 1], x[IDX_ROD + 2]);
                (
                    h,
                    Vector3::new(x[IDX_ROD_VEL], x[IDX_ROD_VEL + 1], x[IDX_ROD_VEL + 2]),
                    (p - h).norm() - self.cfg.retracted_length_m,
                )
            }
            CompensatorMount::Crown => (
                Vector3::new(tip.x, tip.y, x[IDX_ROD + 2]),
                Vector3::new(0.0, 0.0, x[IDX_ROD_VEL + 2]),
                x[IDX_ROD + 2] - tip.z,
            ),
        };
        let wire_top = match self.cfg.mount {
            CompensatorMount::InLine => tip,
            CompensatorMount::Crown => rod,
        };
        let wire_end = match self.cfg.mount {
            CompensatorMount::InLine => rod,
            CompensatorMount::Crown => p,
        };
        let e = self.lift.winch().spec().deck_wire_length_m + (wire_end - wire_top).norm() - l;
        let elastic = if e > 0.0 {
            0.5 * self.lift.wire().ea_n() * e * e / l
        } else {
            0.0
        };
        let s = self.cfg.stroke_m;
        let k = self.cfg.stop_stiffness_n_m;
        let stop = if stroke > s {
            0.5 * k * (stroke - s).powi(2)
        } else if stroke < 0.0 {
            0.5 * k * stroke * stroke
        } else {
            0.0
        };
        let gas = self.gas_at(x[IDX_REBALANCE]);
        let gas_e = if gas.gas_constant > 0.0 {
            gas.energy_j(stroke.clamp(0.0, s))
                + gas.force_n(s) * (stroke - s).max(0.0)
                + gas.force_n(0.0) * stroke.min(0.0)
        } else {
            0.0
        };
        0.5 * m * v.norm_squared()
            + 0.5 * mc * rod_v.norm_squared()
            + 0.5 * self.lift.winch().reduced_mass_kg() * x[7] * x[7]
            - m * g * p.z
            - mc * g * rod.z
            + elastic
            + gas_e
            + stop
    }
}

impl LiftModel for CompensatedLift {
    type State = CompensatedState;

    fn mass_kg(&self) -> f64 {
        self.lift.mass_kg()
    }

    fn gravity_m_s2(&self) -> f64 {
        self.lift.gravity_m_s2()
    }

    fn winch_inertia_kg(&self) -> f64 {
        self.lift.winch().reduced_mass_kg()
    }

    /// The wire's share of the hanging length, less the compensator's at
    /// its static stroke under the weight in air, as the plain lift.
    fn payout_for_hanging_length_m(&self, hanging_length_m: f64) -> f64 {
        let g = self.lift.gravity_m_s2();
        let (m, mc) = (self.lift.mass_kg(), self.cfg.moving_mass_kg);
        let (wire_hang, carried) = match self.cfg.mount {
            CompensatorMount::InLine => (
                hanging_length_m - self.cfg.retracted_length_m - self.static_stroke_m(m * g),
                m + mc,
            ),
            CompensatorMount::Crown => (hanging_length_m - self.static_stroke_m(m * g + mc * g), m),
        };
        (wire_hang + self.lift.winch().spec().deck_wire_length_m)
            / (1.0 + carried * g / self.lift.wire().ea_n())
    }

    /// The plain lift's modes, the rod end on the wire and the gas, the
    /// end stops, the active servo, and the seal friction's regularised
    /// damping on the moving mass.
    fn fastest_mode_rad_s(&self, payout_m: f64) -> f64 {
        let k_wire = self.lift.wire().stiffness_n_m(payout_m.max(MIN_LENGTH_M));
        let mc = self.cfg.moving_mass_kg;
        let k_gas = self.gas.stiffness_n_m(self.cfg.balance_stroke_m());
        let rod = ((k_wire + k_gas) / mc).sqrt();
        let stop = (self.cfg.stop_stiffness_n_m / mc.min(self.lift.mass_kg())).sqrt();
        let friction = self.cfg.seal_friction_n / self.cfg.friction_speed_m_s / mc;
        let servo = self.cfg.active.map_or(0.0, |a| a.bandwidth_rad_s);
        self.lift
            .fastest_mode_rad_s(payout_m)
            .max(rod)
            .max(stop)
            .max(friction)
            .max(servo)
    }

    fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<CompensatedState, InvalidParameter> {
        let g = self.lift.gravity_m_s2();
        let (m, mc) = (self.lift.mass_kg(), self.cfg.moving_mass_kg);
        let net = Vector3::new(0.0, 0.0, m * g) + static_force_n.v;
        if net.z.is_nan() || net.z <= 0.0 {
            return Err(InvalidParameter::new(
                "static_force_n.z + m g",
                net.z,
                "the net static force must pull the payload down (> 0) to hang on the wire",
            ));
        }
        self.lift
            .winch()
            .check_payout(payout_m)
            .map_err(|e| InvalidParameter::new("payout_m", payout_m, e.to_string()))?;
        let u = net / net.norm();
        let tip = tip_position_m.v;
        let wire = self.lift.wire();
        let deck = self.lift.winch().spec().deck_wire_length_m;
        let mut x = CompensatedState::zeros();
        let carried_n = match self.cfg.mount {
            CompensatorMount::InLine => net.norm(),
            CompensatorMount::Crown => net.z + mc * g,
        };
        if self.servo.ki_n_m_s > 0.0 {
            // The servo's integral carries what the gas does not.
            let f_gas = self.gas.force_n(self.cfg.balance_stroke_m())
                * f64::from(self.gas.gas_constant > 0.0);
            x[IDX_SERVO_INTEGRAL] = (f_gas - carried_n) / self.servo.ki_n_m_s;
        }
        let (p, rod) = match self.cfg.mount {
            CompensatorMount::InLine => {
                let stroke = self.static_stroke_m(net.norm());
                let t = (net + Vector3::new(0.0, 0.0, mc * g)).norm();
                let d = payout_m - deck + wire.static_elongation_m(t, payout_m);
                let h = tip + u * d;
                (h + u * (self.cfg.retracted_length_m + stroke), h)
            }
            CompensatorMount::Crown => {
                let t = net.norm();
                let stroke = self.static_stroke_m(t * u.z + mc * g);
                let q = tip + Vector3::new(0.0, 0.0, stroke);
                let d = payout_m - deck + wire.static_elongation_m(t, payout_m);
                (q + u * d, q)
            }
        };
        for i in 0..3 {
            x[i] = p[i];
            x[IDX_ROD + i] = rod[i];
        }
        x[6] = payout_m;
        Ok(x)
    }

    fn set_velocities(
        &self,
        x: &mut CompensatedState,
        payload_m_s: Vec3<Ned>,
        payout_rate_m_s: f64,
    ) {
        // The rod end moves with the tip (payload velocity less the payout
        // rate along the line, as the payload does relative to the tip).
        for i in 0..3 {
            x[3 + i] = payload_m_s.v[i];
            x[IDX_ROD_VEL + i] = payload_m_s.v[i];
        }
        if self.cfg.mount == CompensatorMount::Crown {
            x[IDX_ROD_VEL] = 0.0;
            x[IDX_ROD_VEL + 1] = 0.0;
            x[IDX_ROD_VEL + 2] = payload_m_s.z() - payout_rate_m_s;
        }
        x[7] = payout_rate_m_s;
    }

    #[inline]
    fn payload_position_m(&self, x: &CompensatedState) -> Vec3<Ned> {
        Vec3::new(x[0], x[1], x[2])
    }

    #[inline]
    fn payload_velocity_m_s(&self, x: &CompensatedState) -> Vec3<Ned> {
        Vec3::new(x[3], x[4], x[5])
    }

    #[inline]
    fn payout(&self, x: &CompensatedState) -> [f64; 2] {
        [x[6], x[7]]
    }

    fn derivative(&self, x: &CompensatedState, input: &LiftInput, dx: &mut CompensatedState) {
        *dx = self.evaluate(x, input).dx;
    }

    fn outputs(&self, x: &CompensatedState, input: &LiftInput) -> LiftOutputs {
        let mut out = self.evaluate(x, input).out;
        out.swing = swing_angles(input.tip_position_m, Vec3::new(x[0], x[1], x[2]), 0.0);
        out
    }

    /// The static stroke under `load_n` with the gas re-balanced as far
    /// as `x` says, less the static stroke under the weight in air (for a
    /// crown-mounted cylinder both with the sheave's weight).
    fn static_extension_change_m(&self, x: &CompensatedState, load_n: f64) -> Option<f64> {
        let g = self.lift.gravity_m_s2();
        let moving_n = match self.cfg.mount {
            CompensatorMount::InLine => 0.0,
            CompensatorMount::Crown => self.cfg.moving_mass_kg * g,
        };
        let now = self.with_gas(self.gas_at(x[IDX_REBALANCE]));
        let in_air = self.static_stroke_m(self.lift.mass_kg() * g + moving_n);
        Some(now.static_stroke_m(load_n + moving_n) - in_air)
    }

    fn has_active_element(&self) -> bool {
        self.cfg.active.is_some()
    }
}
