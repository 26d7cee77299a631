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

use liftsim_core::lift::{LiftInput, LiftModel, LiftOutputs};
use liftsim_core::{InvalidParameter, Ned, Vec3};
use nalgebra::{SVector, Vector3};

use crate::compensator::{CompensatorConfig, CompensatorMount, GasSpring};
use crate::cylinder::Cylinder;
use crate::error::Error;
use crate::lift::LiftSystem;
use crate::line::modes::periods;
use crate::line::{LineModes, ModeInput};
use crate::payload::swing_in_ned;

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

/// The wire, winch, payload and a compensator between them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompensatedLift {
    lift: LiftSystem,
    cyl: Cylinder,
}

/// Everything the derivative and the outputs share.
struct Eval {
    dx: CompensatedState,
    out: LiftOutputs,
}

impl CompensatedLift {
    /// The lift `lift` with compensator `cfg`, its gas balanced for the
    /// payload's balance weight `balance_n` (N) and re-balanced (when
    /// configured) for its submerged weight `submerged_weight_n` (N)
    /// ([`Cylinder::new`]).
    pub fn new(
        lift: LiftSystem,
        cfg: CompensatorConfig,
        balance_n: f64,
        submerged_weight_n: f64,
    ) -> Result<Self, Error> {
        let cyl = Cylinder::new(
            cfg,
            lift.mass_kg(),
            lift.gravity_m_s2(),
            balance_n,
            submerged_weight_n,
        )?;
        Ok(Self { lift, cyl })
    }

    /// The lift without the compensator.
    pub fn lift(&self) -> &LiftSystem {
        &self.lift
    }

    /// The compensator's cylinder.
    pub fn cylinder(&self) -> &Cylinder {
        &self.cyl
    }

    /// The compensator's parameters.
    pub fn config(&self) -> &CompensatorConfig {
        self.cyl.config()
    }

    /// The gas as balanced before the splash zone.
    pub fn gas(&self) -> &GasSpring {
        self.cyl.gas()
    }

    /// The gas after re-balancing for the submerged weight.
    pub fn gas_submerged(&self) -> &GasSpring {
        self.cyl.gas_submerged()
    }

    /// Natural period of the payload (with `added_mass_kg` of added mass;
    /// crown-mounted, with the sheave's moving mass) on the gas spring
    /// linearised at the balance stroke, s; infinite without gas (an
    /// active-only cylinder).
    pub fn natural_period_s(&self, added_mass_kg: f64) -> f64 {
        let moving = match self.config().mount {
            CompensatorMount::InLine => 0.0,
            CompensatorMount::Crown => self.config().moving_mass_kg,
        };
        self.cyl
            .natural_period_s(self.lift.mass_kg() + added_mass_kg + moving)
    }

    /// Gas pressure at the balance stroke, Pa (before re-balancing).
    pub fn balance_pressure_pa(&self) -> f64 {
        self.cyl.balance_pressure_pa()
    }

    /// The stroke at which the compensator carries `force_n` statically, m
    /// ([`Cylinder::static_stroke_m`]).
    pub fn static_stroke_m(&self, force_n: f64) -> f64 {
        self.cyl.static_stroke_m(force_n)
    }

    fn evaluate(&self, x: &CompensatedState, input: &LiftInput) -> Eval {
        let g = self.lift.gravity_m_s2();
        let m = self.lift.mass_kg();
        let mc = self.config().moving_mass_kg;
        let zhat = Vector3::new(0.0, 0.0, 1.0);
        let p = Vector3::new(x[0], x[1], x[2]);
        let v = Vector3::new(x[3], x[4], x[5]);
        let (l_raw, ld) = (x[6], x[7]);
        let r = x[IDX_REBALANCE];
        let tip = input.tip_position_m.v;
        let tip_v = input.tip_velocity_m_s.v;
        let gas = self.cyl.gas_at(r);
        let offset = [input.load_path_offset_m, input.load_path_offset_rate_m_s];
        let mh = self.lift.mass_kg() + input.added_mass_horizontal_kg;
        let mv = self.lift.mass_kg() + input.added_mass_vertical_kg;
        let mut dx = CompensatedState::zeros();
        let (leg, comp, accel, integral_rate);
        match self.config().mount {
            CompensatorMount::InLine => {
                let h = Vector3::new(x[IDX_ROD], x[IDX_ROD + 1], x[IDX_ROD + 2]);
                let hv = Vector3::new(x[IDX_ROD_VEL], x[IDX_ROD_VEL + 1], x[IDX_ROD_VEL + 2]);
                leg = self
                    .lift
                    .wire_leg([tip, tip_v], [h, hv], [l_raw, ld], m + mc);
                let rel = p - h;
                let s = rel.norm();
                let w = if s > 1e-9 { rel / s } else { zhat };
                let xs = s - self.config().retracted_length_m;
                let xsd = w.dot(&(v - hv));
                (comp, integral_rate) =
                    self.cyl.force(&gas, xs, xsd, offset, x[IDX_SERVO_INTEGRAL]);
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
                leg = self.lift.wire_leg([q, qv], [p, v], [l_raw, ld], m);
                let xs = zq - tip.z;
                let xsd = zqd - tip_v.z;
                (comp, integral_rate) =
                    self.cyl.force(&gas, xs, xsd, offset, x[IDX_SERVO_INTEGRAL]);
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
        dx[IDX_REBALANCE] = self
            .cyl
            .rebalance_rate_1_s(r, input.payload_submerged_fraction);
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
        let (m, mc) = (self.lift.mass_kg(), self.config().moving_mass_kg);
        let p = Vector3::new(x[0], x[1], x[2]);
        let v = Vector3::new(x[3], x[4], x[5]);
        let l = x[6].max(MIN_LENGTH_M);
        let tip = tip_position_m.v;
        let (rod, rod_v, stroke) = match self.config().mount {
            CompensatorMount::InLine => {
                let h = Vector3::new(x[IDX_ROD], x[IDX_ROD + 1], x[IDX_ROD + 2]);
                (
                    h,
                    Vector3::new(x[IDX_ROD_VEL], x[IDX_ROD_VEL + 1], x[IDX_ROD_VEL + 2]),
                    (p - h).norm() - self.config().retracted_length_m,
                )
            }
            CompensatorMount::Crown => (
                Vector3::new(tip.x, tip.y, x[IDX_ROD + 2]),
                Vector3::new(0.0, 0.0, x[IDX_ROD_VEL + 2]),
                x[IDX_ROD + 2] - tip.z,
            ),
        };
        let wire_top = match self.config().mount {
            CompensatorMount::InLine => tip,
            CompensatorMount::Crown => rod,
        };
        let wire_end = match self.config().mount {
            CompensatorMount::InLine => rod,
            CompensatorMount::Crown => p,
        };
        let e = self.lift.winch().spec().deck_wire_length_m + (wire_end - wire_top).norm() - l;
        let elastic = if e > 0.0 {
            0.5 * self.lift.wire().ea_n() * e * e / l
        } else {
            0.0
        };
        let stored = self.cyl.stored_energy_j(stroke, x[IDX_REBALANCE]);
        0.5 * m * v.norm_squared()
            + 0.5 * mc * rod_v.norm_squared()
            + 0.5 * self.lift.winch().reduced_mass_kg() * x[7] * x[7]
            - m * g * p.z
            - mc * g * rod.z
            + elastic
            + stored
    }

    /// The same lift with the gas re-balanced for the submerged weight
    /// ([`Cylinder::submerged`]; itself without re-balancing): the gas at
    /// depth.
    pub fn submerged(&self) -> Self {
        Self {
            cyl: self.cyl.submerged(),
            ..*self
        }
    }

    /// The linearised modes at `input` ([`crate::line::modes`]) of the
    /// one-segment wire (`k_w = E A / l`, `l` the payout) with the
    /// compensator's moving mass `m_c` and its linearised stiffness `k_c`
    /// ([`Cylinder::stiffness_n_m`]) at its static stroke, the gas at
    /// depth ([`Self::submerged`]), hanging at rest below the tip (drum
    /// held). In-line: the payload on the cylinder on the hook `m_c` on
    /// the wire, axially `[m + A_v, m_c]` joined by `[k_c, k_w]`, and the
    /// payload swinging on the cylinder (its static force over its length)
    /// below the hook swinging on the wire. Crown: the payload on the wire
    /// on the sheave `m_c` on the cylinder, `[k_w, k_c]`, the sheave riding
    /// vertically (the pendulum is the wire's). A massless `m_c` gives the
    /// springs in series, `1 / k = 1 / k_w + 1 / k_c`.
    /// `input.hanging_length_m` is the wire's hanging length (the payout
    /// less the deck wire).
    pub fn modes(&self, input: &ModeInput) -> Result<LineModes, Error> {
        let at = self.submerged();
        let g = self.lift.gravity_m_s2();
        let (m, mc) = (self.lift.mass_kg(), self.config().moving_mass_kg);
        let payout = input.hanging_length_m + self.lift.winch().spec().deck_wire_length_m;
        let tip = Vector3::new(0.0, 0.0, input.tip_z_m);
        let x = at.equilibrium_state(
            Vec3::from_vector(tip),
            payout,
            Vec3::new(0.0, 0.0, input.static_force_z_n),
        )?;
        let p = Vector3::new(x[0], x[1], x[2]);
        let rod = Vector3::new(x[IDX_ROD], x[IDX_ROD + 1], x[IDX_ROD + 2]);
        let k_w = self.lift.wire().stiffness_n_m(payout.max(MIN_LENGTH_M));
        // The static load on the payload's end (weight less buoyancy).
        let w = m * g + input.static_force_z_n;
        let (mv, mh) = (
            m + input.added_mass_vertical_kg,
            m + input.added_mass_horizontal_kg,
        );
        let (stroke, wire_n, axial, lateral) = match self.config().mount {
            CompensatorMount::InLine => {
                let s_c = (p - rod).norm();
                let stroke = s_c - self.config().retracted_length_m;
                let k_c = at.cyl.stiffness_n_m(at.cyl.gas(), stroke);
                let wire_n = w + mc * g;
                let d_w = (rod - tip).norm();
                (
                    stroke,
                    wire_n,
                    ([mv, mc], [k_c, k_w]),
                    vec![(mh, w / s_c.max(1e-9)), (mc, wire_n / d_w.max(1e-9))],
                )
            }
            CompensatorMount::Crown => {
                let stroke = rod.z - tip.z;
                let k_c = at.cyl.stiffness_n_m(at.cyl.gas(), stroke);
                let d_w = (p - rod).norm();
                (
                    stroke,
                    w,
                    ([mv, mc], [k_w, k_c]),
                    vec![(mh, w / d_w.max(1e-9))],
                )
            }
        };
        let (m_lat, k_lat): (Vec<f64>, Vec<f64>) = lateral.into_iter().unzip();
        Ok(LineModes {
            hanging_length_m: input.hanging_length_m,
            nodes: 0,
            vertical_periods_s: periods(&axial.0, &axial.1)?,
            pendulum_periods_s: periods(&m_lat, &k_lat)?,
            payload_tension_n: w,
            top_tension_n: wire_n,
            payload_depth_m: p.z,
            compensator_stroke_m: Some(stroke),
            compensator_stiffness_n_m: Some(match self.config().mount {
                CompensatorMount::InLine => axial.1[0],
                CompensatorMount::Crown => axial.1[1],
            }),
        })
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
        let (m, mc) = (self.lift.mass_kg(), self.config().moving_mass_kg);
        let (wire_hang, carried) = match self.config().mount {
            CompensatorMount::InLine => (
                hanging_length_m - self.config().retracted_length_m - self.static_stroke_m(m * g),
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
        let mc = self.config().moving_mass_kg;
        let k_gas = self.cyl.balance_stiffness_n_m();
        let rod = ((k_wire + k_gas) / mc).sqrt();
        self.lift
            .fastest_mode_rad_s(payout_m)
            .max(rod)
            .max(self.cyl.fastest_mode_rad_s(self.lift.mass_kg()))
    }

    fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<CompensatedState, InvalidParameter> {
        let g = self.lift.gravity_m_s2();
        let (m, mc) = (self.lift.mass_kg(), self.config().moving_mass_kg);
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
        let carried_n = match self.config().mount {
            CompensatorMount::InLine => net.norm(),
            CompensatorMount::Crown => net.z + mc * g,
        };
        // The servo's integral carries what the gas does not.
        x[IDX_SERVO_INTEGRAL] = self.cyl.servo_integral_at_rest_m_s(carried_n);
        let (p, rod) = match self.config().mount {
            CompensatorMount::InLine => {
                let stroke = self.static_stroke_m(net.norm());
                let t = (net + Vector3::new(0.0, 0.0, mc * g)).norm();
                let d = payout_m - deck + wire.static_elongation_m(t, payout_m);
                let h = tip + u * d;
                (h + u * (self.config().retracted_length_m + stroke), h)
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
        if self.config().mount == CompensatorMount::Crown {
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
        out.swing = swing_in_ned(input.tip_position_m, Vec3::new(x[0], x[1], x[2]));
        out
    }

    /// The static stroke under `load_n` with the gas re-balanced as far
    /// as `x` says, less the static stroke under the weight in air (for a
    /// crown-mounted cylinder both with the sheave's weight).
    fn static_extension_change_m(
        &self,
        x: &CompensatedState,
        load_n: &dyn Fn() -> f64,
    ) -> Option<f64> {
        let load_n = load_n();
        let g = self.lift.gravity_m_s2();
        let moving_n = match self.config().mount {
            CompensatorMount::InLine => 0.0,
            CompensatorMount::Crown => self.config().moving_mass_kg * g,
        };
        let now = self.cyl.with_gas(self.cyl.gas_at(x[IDX_REBALANCE]));
        let in_air = self.static_stroke_m(self.lift.mass_kg() * g + moving_n);
        Some(now.static_stroke_m(load_n + moving_n) - in_air)
    }

    fn has_active_element(&self) -> bool {
        self.config().active.is_some()
    }
}
