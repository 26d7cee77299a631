//! The payload hanging from the crane tip on the elastic wire, paid out by
//! the winch: one 3-D model giving both the vertical wire deformation and
//! the pendulum swing.
//!
//! # State
//!
//! [`LiftState`] = `SVector<f64, 8>`: payload NED position (m, 0..3),
//! payload NED velocity (m/s, 3..6), payout `l` (m, 6), payout rate
//! `l_dot` (m/s, 7). The runner integrates it with
//! `liftsim_core::ode::rk4_step`, e.g. through [`LiftDynamics`].
//!
//! # Equations (NED, z down)
//!
//! With tip position `p_t` and velocity `v_t` (inputs, from
//! `crane-kinematics`), payload position `p`, deck wire length `L_d`
//! (drum to tip sheave, constant):
//!
//! ```text
//! d = |p - p_t|,  u = (p - p_t) / d                 (unit vector tip -> payload)
//! e = L_d + d - l                                   (stretch, m)
//! e_dot = u . (v - v_t) - l_dot
//! k = E A / l,  T = max(0, k e + c e_dot) if e > 0 else 0
//! (m + A) p_ddot = m g z_hat - T u + F_ext          (A per axis: A_h, A_h, A_v)
//! M_d l_ddot = F_w + F_m,   F_w = T (1 + max(e, 0) / (2 l))
//! ```
//!
//! `F_ext` (N, NED) is the hook for hydrodynamic forces (buoyancy, drag,
//! slamming, Froude-Krylov) and `A_v`, `A_h` (kg) the vertical and
//! horizontal added mass, so the runner writes `(m + A) a = F`.
//!
//! `F_w` is the wire's pull on the drum derived by Lagrange from the
//! elastic energy `U = E A e^2 / (2 l)` of a wire whose stiffness follows
//! its unstretched length: `-dU/dl = T (1 + e / (2 l))`. It differs from
//! the tension by the factor `1 + strain / 2` (< 1.0003 for the thesis's
//! wire at its static load) and makes the energy balance exact:
//! `d/dt (E_kin + E_pot + U) = F_m l_dot - c e_dot^2` while taut.
//!
//! The vertical special case (tip fixed, payload below it, `L_d = 0`,
//! `z_m = z_tip + l`) is the thesis's two-port 3.20-3.22:
//! `(J/r^2) z_m_ddot + d (z_m_dot - z_dot) + k (z_m - z) = F_m` and
//! `m z_ddot + d (z_dot - z_m_dot) + k (z - z_m) = F_h` with `F_h`
//! including gravity (a test shows it).

use liftsim_core::consts::STANDARD_GRAVITY_M_S2;
use liftsim_core::ode::Dynamics;
use liftsim_core::{InvalidParameter, Ned, Vec3, check};
use nalgebra::{SVector, Vector3};

pub use liftsim_core::lift::{LiftInput, LiftOutputs};

use crate::error::Error;
use crate::payload::{PayloadSpec, SwingAngles, swing_in_ned};
use crate::winch::{Winch, WinchSpec};
use crate::wire::{Wire, WireSpec};

/// Number of states of [`LiftState`].
pub const LIFT_STATES: usize = 8;

/// The integrated state: `[p_n, p_e, p_d, v_n, v_e, v_d, l, l_dot]`
/// (payload NED position m, NED velocity m/s, payout m, payout rate m/s).
pub type LiftState = SVector<f64, LIFT_STATES>;

/// Index of the payload's NED position (3 entries).
pub const IDX_POSITION: usize = 0;
/// Index of the payload's NED velocity (3 entries).
pub const IDX_VELOCITY: usize = 3;
/// Index of the payout.
pub const IDX_PAYOUT: usize = 6;
/// Index of the payout rate.
pub const IDX_PAYOUT_RATE: usize = 7;

/// Smallest unstretched length used in `k = E A / l`, m (guards the
/// division; the drive keeps the payout above `min_payout_m`).
const MIN_LENGTH_M: f64 = 1e-3;

/// The named parts of a [`LiftState`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LiftStateParts {
    /// Payload NED position, m.
    pub payload_position_m: Vec3<Ned>,
    /// Payload NED velocity, m/s.
    pub payload_velocity_m_s: Vec3<Ned>,
    /// Payout, m.
    pub payout_m: f64,
    /// Payout rate, m/s.
    pub payout_rate_m_s: f64,
}

impl LiftStateParts {
    /// Packs into the state vector.
    pub fn to_state(&self) -> LiftState {
        let p = self.payload_position_m.v;
        let v = self.payload_velocity_m_s.v;
        LiftState::from([
            p.x,
            p.y,
            p.z,
            v.x,
            v.y,
            v.z,
            self.payout_m,
            self.payout_rate_m_s,
        ])
    }

    /// Unpacks a state vector.
    pub fn from_state(x: &LiftState) -> Self {
        Self {
            payload_position_m: Vec3::new(x[0], x[1], x[2]),
            payload_velocity_m_s: Vec3::new(x[3], x[4], x[5]),
            payout_m: x[IDX_PAYOUT],
            payout_rate_m_s: x[IDX_PAYOUT_RATE],
        }
    }
}

/// Mechanical energy of the system, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LiftEnergy {
    /// Payload kinetic energy `(1/2) m |v|^2` (with added mass per axis).
    pub payload_kinetic_j: f64,
    /// Drum kinetic energy `(1/2) (J/r^2) l_dot^2`.
    pub drum_kinetic_j: f64,
    /// Gravity potential `-m g z` (z down, zero at z = 0).
    pub gravity_potential_j: f64,
    /// Elastic energy `E A e^2 / (2 l)` (0 when slack).
    pub elastic_j: f64,
}

impl LiftEnergy {
    /// Sum of all parts, J.
    pub fn total_j(&self) -> f64 {
        self.payload_kinetic_j + self.drum_kinetic_j + self.gravity_potential_j + self.elastic_j
    }
}

/// Linearised natural frequencies about the static hanging equilibrium (no
/// external force, no damping), rad/s.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearModes {
    /// Vertical payload-on-wire mode with the drum held: `sqrt(k / (m + A_v))`.
    pub vertical_drum_locked_rad_s: f64,
    /// Vertical mode with a free drum (constant motor force):
    /// `sqrt(k (1/(m + A_v) + r^2/J))`.
    pub vertical_drum_free_rad_s: f64,
    /// Pendulum mode: `sqrt(m g / ((m + A_h) L))` with `L` the stretched
    /// hanging length.
    pub pendulum_rad_s: f64,
}

/// The wire, winch and payload, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiftSystem {
    wire: Wire,
    winch: Winch,
    mass_kg: f64,
    gravity_m_s2: f64,
}

impl LiftSystem {
    /// Validates and combines the parts; gravity is standard gravity.
    pub fn new(wire: WireSpec, winch: WinchSpec, payload: PayloadSpec) -> Result<Self, Error> {
        payload.validate()?;
        Ok(Self {
            wire: Wire::new(wire)?,
            winch: Winch::new(winch)?,
            mass_kg: payload.mass_kg,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
        })
    }

    /// As [`Self::new`] with gravity `gravity_m_s2` (> 0).
    pub fn with_gravity(mut self, gravity_m_s2: f64) -> Result<Self, Error> {
        self.gravity_m_s2 = check::positive("gravity_m_s2", gravity_m_s2)?;
        Ok(self)
    }

    /// The thesis's system: wire, drum and gains of thesis 5.3, 21 000 kg.
    pub fn thesis() -> Self {
        Self {
            wire: Wire::thesis(),
            winch: Winch::thesis(),
            mass_kg: liftsim_core::thesis::PAYLOAD_MASS_KG,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
        }
    }

    /// The wire.
    pub fn wire(&self) -> &Wire {
        &self.wire
    }
    /// The winch.
    pub fn winch(&self) -> &Winch {
        &self.winch
    }
    /// Payload mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
    /// Gravity, m/s^2.
    pub fn gravity_m_s2(&self) -> f64 {
        self.gravity_m_s2
    }

    /// Checks a state: finite, payout within the drum's range.
    pub fn check_state(&self, x: &LiftState) -> Result<(), Error> {
        for (i, v) in x.iter().enumerate() {
            check::finite(&format!("lift_state[{i}]"), *v)?;
        }
        self.winch.check_payout(x[IDX_PAYOUT])?;
        Ok(())
    }

    /// Checks an input: finite, non-negative added masses.
    pub fn check_input(&self, input: &LiftInput) -> Result<(), Error> {
        for (name, v) in [
            ("tip_position_m", input.tip_position_m.v),
            ("tip_velocity_m_s", input.tip_velocity_m_s.v),
            ("external_force_n", input.external_force_n.v),
        ] {
            for c in v.iter() {
                check::finite(name, *c)?;
            }
        }
        check::non_negative("added_mass_vertical_kg", input.added_mass_vertical_kg)?;
        check::non_negative("added_mass_horizontal_kg", input.added_mass_horizontal_kg)?;
        check::finite("winch.payout_ref_m", input.winch.payout_ref_m)?;
        check::finite("winch.payout_rate_ff_m_s", input.winch.payout_rate_ff_m_s)?;
        check::finite("winch.motor_force_ff_n", input.winch.motor_force_ff_n)?;
        Ok(())
    }

    /// The payload hanging at rest below the tip at `tip_position_m` with
    /// payout `payout_m`, under gravity and a static external force
    /// `static_force_n` (e.g. buoyancy); the wire carries the net weight.
    pub fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<LiftState, Error> {
        self.winch.check_payout(payout_m)?;
        let net = Vector3::new(0.0, 0.0, self.mass_kg * self.gravity_m_s2) + static_force_n.v;
        if net.z.is_nan() || net.z <= 0.0 {
            return Err(InvalidParameter::new(
                "static_force_n.z + m g",
                net.z,
                "the net static force must pull the payload down (> 0) to hang on the wire",
            )
            .into());
        }
        let t = net.norm();
        let u = net / t;
        let e = self.wire.static_elongation_m(t, payout_m);
        let d = payout_m - self.winch.spec().deck_wire_length_m + e;
        Ok(LiftStateParts {
            payload_position_m: Vec3::from_vector(tip_position_m.v + u * d),
            payload_velocity_m_s: Vec3::zeros(),
            payout_m,
            payout_rate_m_s: 0.0,
        }
        .to_state())
    }

    /// Linearised modes at payout `payout_m` with added masses (kg).
    pub fn linear_modes(
        &self,
        payout_m: f64,
        added_vertical_kg: f64,
        added_horizontal_kg: f64,
    ) -> LinearModes {
        let l = payout_m.max(MIN_LENGTH_M);
        let k = self.wire.stiffness_n_m(l);
        let mg = self.mass_kg * self.gravity_m_s2;
        let hang = l - self.winch.spec().deck_wire_length_m + mg / k;
        let mv = self.mass_kg + added_vertical_kg;
        LinearModes {
            vertical_drum_locked_rad_s: (k / mv).sqrt(),
            vertical_drum_free_rad_s: (k * (1.0 / mv + 1.0 / self.winch.reduced_mass_kg())).sqrt(),
            pendulum_rad_s: (mg / ((self.mass_kg + added_horizontal_kg) * hang)).sqrt(),
        }
    }

    /// State derivative: no allocation, no panics.
    pub fn derivative(&self, x: &LiftState, input: &LiftInput) -> LiftState {
        self.evaluate(x, input).0
    }

    /// Outputs (tension, stretch, drive and saturation flags, swing...)
    /// consistent with [`Self::derivative`].
    pub fn outputs(&self, x: &LiftState, input: &LiftInput) -> LiftOutputs {
        let mut out = self.evaluate(x, input).1;
        out.swing = swing_in_ned(input.tip_position_m, Vec3::new(x[0], x[1], x[2]));
        out
    }

    /// Mechanical energy at state `x` with added masses (kg).
    pub fn energy(
        &self,
        x: &LiftState,
        tip_position_m: Vec3<Ned>,
        added_vertical_kg: f64,
        added_horizontal_kg: f64,
    ) -> LiftEnergy {
        let p = Vector3::new(x[0], x[1], x[2]);
        let v = Vector3::new(x[3], x[4], x[5]);
        let l = x[IDX_PAYOUT].max(MIN_LENGTH_M);
        let e = self.winch.spec().deck_wire_length_m + (p - tip_position_m.v).norm() - l;
        let mh = self.mass_kg + added_horizontal_kg;
        let mv = self.mass_kg + added_vertical_kg;
        LiftEnergy {
            payload_kinetic_j: 0.5 * (mh * (v.x * v.x + v.y * v.y) + mv * v.z * v.z),
            drum_kinetic_j: 0.5 * self.winch.reduced_mass_kg() * x[IDX_PAYOUT_RATE].powi(2),
            gravity_potential_j: -self.mass_kg * self.gravity_m_s2 * p.z,
            elastic_j: if e > 0.0 {
                0.5 * self.wire.ea_n() * e * e / l
            } else {
                0.0
            },
        }
    }

    /// The wire from `top` to `end` (each a position and a velocity, NED)
    /// at payout `[l, l']`, carrying `carried_kg` below it (for the wire's
    /// damping ratio).
    #[inline]
    pub(crate) fn wire_leg(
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
        let stretch_m = self.winch.spec().deck_wire_length_m + length_m - l;
        let stretch_rate_m_s = unit.dot(&(end[1] - top[1])) - payout[1];
        let stiffness_n_m = self.wire.stiffness_n_m(l);
        let c = self.wire.damping_n_s_m(l, carried_kg);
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

    /// The wire from the crane tip down to the payload at `x`.
    #[inline]
    fn payload_leg(&self, x: &LiftState, input: &LiftInput) -> WireLeg {
        self.wire_leg(
            [input.tip_position_m.v, input.tip_velocity_m_s.v],
            [
                Vector3::new(x[0], x[1], x[2]),
                Vector3::new(x[3], x[4], x[5]),
            ],
            [x[IDX_PAYOUT], x[IDX_PAYOUT_RATE]],
            self.mass_kg,
        )
    }

    fn evaluate(&self, x: &LiftState, input: &LiftInput) -> (LiftState, LiftOutputs) {
        let v = Vector3::new(x[3], x[4], x[5]);
        let l_raw = x[IDX_PAYOUT];
        let ld = x[IDX_PAYOUT_RATE];
        let leg = self.payload_leg(x, input);
        let (u, t) = (leg.unit, leg.tension_n);
        let f_w = leg.drum_force_n;
        let drive = self.winch.drive(&input.winch, l_raw, ld, f_w);
        let f = Vector3::new(0.0, 0.0, self.mass_kg * self.gravity_m_s2) - u * t
            + input.external_force_n.v;
        let mh = self.mass_kg + input.added_mass_horizontal_kg;
        let mv = self.mass_kg + input.added_mass_vertical_kg;
        let a = Vector3::new(f.x / mh, f.y / mh, f.z / mv);
        let (l_dot, l_ddot) = if input.winch.brake {
            (0.0, 0.0)
        } else {
            (ld, drive.payout_accel_m_s2)
        };
        let dx = LiftState::from([v.x, v.y, v.z, a.x, a.y, a.z, l_dot, l_ddot]);
        let out = LiftOutputs {
            tension_n: t,
            wire_force_on_drum_n: f_w,
            stretch_m: leg.stretch_m,
            stretch_rate_m_s: leg.stretch_rate_m_s,
            stiffness_n_m: leg.stiffness_n_m,
            slack: t <= 0.0,
            swl_exceeded: t > self.wire.swl_n(),
            mbl_exceeded: t > self.wire.mbl_n(),
            hanging_length_m: leg.length_m,
            payload_accel_m_s2: Vec3::from_vector(a),
            swing: SwingAngles::default(), // filled by `outputs` only
            drive,
            compensator: None,
            top_tension_n: None,
        };
        (dx, out)
    }
}

/// The wire between its top and its end ([`LiftSystem::wire_leg`]).
pub(crate) struct WireLeg {
    /// Unit vector from top to end, NED.
    pub unit: Vector3<f64>,
    /// Stretch, m.
    pub stretch_m: f64,
    /// Stretch rate, m/s.
    pub stretch_rate_m_s: f64,
    /// Axial stiffness, N/m.
    pub stiffness_n_m: f64,
    /// Tension, N.
    pub tension_n: f64,
    /// Pull on the drum, N.
    pub drum_force_n: f64,
    /// Distance from top to end, m.
    pub length_m: f64,
}

impl liftsim_core::lift::LiftModel for LiftSystem {
    type State = LiftState;

    #[inline]
    fn payload_tension_n(&self, x: &LiftState, input: &LiftInput) -> f64 {
        self.payload_leg(x, input).tension_n
    }

    fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    fn gravity_m_s2(&self) -> f64 {
        self.gravity_m_s2
    }

    fn winch_inertia_kg(&self) -> f64 {
        self.winch.reduced_mass_kg()
    }

    /// `d = l - L_d + m g l / EA` solved for `l` (the static stretch of the
    /// wire off the drum under the weight in air).
    fn payout_for_hanging_length_m(&self, hanging_length_m: f64) -> f64 {
        let mg = self.mass_kg * self.gravity_m_s2;
        (hanging_length_m + self.winch.spec().deck_wire_length_m) / (1.0 + mg / self.wire.ea_n())
    }

    /// The larger of the two-mass wire mode (drum free or held) and the
    /// winch speed loop's pole `kv / (J / r^2)`.
    fn fastest_mode_rad_s(&self, payout_m: f64) -> f64 {
        let modes = self.linear_modes(payout_m, 0.0, 0.0);
        let loop_pole = self.winch.spec().speed_loop.kv_n_s_m / self.winch.reduced_mass_kg();
        modes
            .vertical_drum_free_rad_s
            .max(modes.vertical_drum_locked_rad_s)
            .max(loop_pole)
    }

    fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<LiftState, InvalidParameter> {
        LiftSystem::equilibrium_state(self, tip_position_m, payout_m, static_force_n).map_err(|e| {
            match e {
                Error::Invalid(p) => p,
                other => InvalidParameter::new("lift", "", other.to_string()),
            }
        })
    }

    fn set_velocities(&self, x: &mut LiftState, payload_m_s: Vec3<Ned>, payout_rate_m_s: f64) {
        x[IDX_VELOCITY] = payload_m_s.x();
        x[IDX_VELOCITY + 1] = payload_m_s.y();
        x[IDX_VELOCITY + 2] = payload_m_s.z();
        x[IDX_PAYOUT_RATE] = payout_rate_m_s;
    }

    #[inline]
    fn payload_position_m(&self, x: &LiftState) -> Vec3<Ned> {
        Vec3::new(x[IDX_POSITION], x[IDX_POSITION + 1], x[IDX_POSITION + 2])
    }

    #[inline]
    fn payload_velocity_m_s(&self, x: &LiftState) -> Vec3<Ned> {
        Vec3::new(x[IDX_VELOCITY], x[IDX_VELOCITY + 1], x[IDX_VELOCITY + 2])
    }

    #[inline]
    fn payout(&self, x: &LiftState) -> [f64; 2] {
        [x[IDX_PAYOUT], x[IDX_PAYOUT_RATE]]
    }

    #[inline]
    fn derivative(&self, x: &LiftState, input: &LiftInput, dx: &mut LiftState) {
        *dx = LiftSystem::derivative(self, x, input);
    }

    #[inline]
    fn outputs(&self, x: &LiftState, input: &LiftInput) -> LiftOutputs {
        LiftSystem::outputs(self, x, input)
    }
}

/// Anything that gives the [`LiftInput`] at time `t_s` (the runner's
/// vessel + crane + hydro + controller composition). Closures
/// `Fn(f64, &LiftState) -> LiftInput` implement it.
pub trait LiftInputs {
    /// The input at time `t_s` for state `x`.
    fn inputs(&self, t_s: f64, x: &LiftState) -> LiftInput;
}

impl<F: Fn(f64, &LiftState) -> LiftInput> LiftInputs for F {
    fn inputs(&self, t_s: f64, x: &LiftState) -> LiftInput {
        self(t_s, x)
    }
}

/// [`LiftSystem`] with an input source, as a [`Dynamics`] for `rk4_step`.
pub struct LiftDynamics<'a, I: LiftInputs> {
    /// The system.
    pub system: &'a LiftSystem,
    /// The input source.
    pub inputs: I,
}

impl<I: LiftInputs> Dynamics<LIFT_STATES> for LiftDynamics<'_, I> {
    fn derivative(&self, t_s: f64, x: &LiftState) -> LiftState {
        self.system.derivative(x, &self.inputs.inputs(t_s, x))
    }
}
