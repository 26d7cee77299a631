//! A crown-mounted heave compensator on the distributed wire: the
//! lumped-mass line of [`crate::line`] hangs from the cylinder's sheave
//! instead of the crane tip, and the cylinder ([`crate::cylinder`], the
//! force law of [`crate::compensator`]) carries the line's top tension.
//!
//! # Equations (NED, z down)
//!
//! The sheave `q = (p_t,n, p_t,e, z_q)` rides vertically on the cylinder
//! under the tip `p_t` (stroke `x = z_q - z_t`, rate `x' = z_q' - z_t'`);
//! the line's top segment runs from its top node (or the payload, with no
//! node) to `q`, so the sheave's motion changes the hanging length one
//! for one and the deck wire `L_d` (drum to sheave) stays the top
//! segment's fixed part. With `T_top` the top segment's tension and `u`
//! the unit vector from the sheave down to the top node:
//!
//! ```text
//! m_c z_q'' = m_c g + T_top u_z - F(x, x')
//! ```
//!
//! with `F` the cylinder's tension ([`Cylinder::force`]): the gas, its
//! damping and friction, the end stops and, in a hybrid, the active
//! cylinder. Everything below the sheave is the line's right-hand side
//! ([`crate::line::dynamics`]) with the sheave in the tip's place. As for
//! the one-segment wire ([`crate::compensated`]) the cylinder's axis is
//! NED z and the deck wire's pull on the sheave is not carried by it.
//!
//! Left out: the upper half of the top segment's wire (which no node
//! carries: the line puts it on the tip) is not added to the sheave's
//! moving mass, and the in-line mount (between the line's lowest node and
//! the payload) is not built ([`CompensatedLine::new`] refuses it).
//!
//! # Statics
//!
//! At rest the gas carries `T_top u_z + m_c g`: the line's hanging
//! equilibrium ([`crate::line::statics`]) below the sheave at the static
//! stroke of that load, found by a fixed point (the top tension depends on
//! the sheave's depth only through the submergence of the wire near the
//! surface).

pub mod state;

use liftsim_core::lift::{LiftInput, LiftModel, LiftOutputs};
use liftsim_core::{InvalidParameter, Ned, Vec3};
use nalgebra::{SVector, Vector3};

pub use state::CompensatedLineState;
use state::{REBALANCE, SERVO_INTEGRAL, SHEAVE_RATE, SHEAVE_Z};

use crate::compensator::{CompensatorConfig, CompensatorMount};
use crate::cylinder::Cylinder;
use crate::error::Error;
use crate::line::dynamics::{evaluate as line_evaluate, static_wire_load};
use crate::line::spec::MERGE_BELOW_SEGMENTS;
use crate::line::{LineLift, LineModes, LineState, ModeInput};

/// Fixed-point passes of the statics (setup only; the sheave's depth
/// changes the top tension only through the wire's submergence).
const STATIC_PASSES: usize = 4;

/// The distributed wire, the winch, the payload and a crown-mounted
/// compensator carrying the wire's top.
#[derive(Clone, Debug, PartialEq)]
pub struct CompensatedLine {
    line: LineLift,
    cyl: Cylinder,
}

/// The sheave's load from the line at one instant.
struct TopLoad {
    /// Vertical pull of the top segment on the sheave, N (down).
    vertical_n: f64,
}

impl CompensatedLine {
    /// The line `line` hanging from a crown-mounted compensator `cfg`, its
    /// gas balanced for the payload's balance weight `balance_n` (N) and
    /// re-balanced (when configured) for its submerged weight
    /// `submerged_weight_n` (N) ([`Cylinder::new`]; the wire's weight is
    /// not in either: give `precharge_pa` to balance the wire's weight at
    /// depth too). An in-line mount is refused.
    pub fn new(
        line: LineLift,
        cfg: CompensatorConfig,
        balance_n: f64,
        submerged_weight_n: f64,
    ) -> Result<Self, Error> {
        if cfg.mount != CompensatorMount::Crown {
            return Err(InvalidParameter::new(
                "compensator.mount",
                "\"in-line\"",
                "the distributed wire (wire.segments > 1) carries only a crown-mounted \
                 compensator: set compensator.mount = \"crown\", or wire.segments = 1",
            )
            .into());
        }
        let sys = line.lift();
        let cyl = Cylinder::new(
            cfg,
            sys.mass_kg(),
            sys.gravity_m_s2(),
            balance_n,
            submerged_weight_n,
        )?;
        Ok(Self { line, cyl })
    }

    /// The line without the compensator.
    pub fn line(&self) -> &LineLift {
        &self.line
    }

    /// The compensator's cylinder.
    pub fn cylinder(&self) -> &Cylinder {
        &self.cyl
    }

    /// The compensator's parameters.
    pub fn config(&self) -> &CompensatorConfig {
        self.cyl.config()
    }

    /// The sheave's moving mass, kg.
    fn sheave_mass_kg(&self) -> f64 {
        self.cyl.config().moving_mass_kg
    }

    /// The sheave's position and velocity at state `x` under the tip of
    /// `input` (NED).
    #[inline]
    fn sheave(&self, x: &CompensatedLineState, input: &LiftInput) -> [Vector3<f64>; 2] {
        let (tip, tip_v) = (input.tip_position_m.v, input.tip_velocity_m_s.v);
        [
            Vector3::new(tip.x, tip.y, x.sheave_z_m()),
            Vector3::new(tip_v.x, tip_v.y, x.sheave_rate_m_s()),
        ]
    }

    /// `input` with the sheave in the tip's place: the line's input.
    #[inline]
    fn line_input(&self, x: &CompensatedLineState, input: &LiftInput) -> LiftInput {
        let [q, qv] = self.sheave(x, input);
        LiftInput {
            tip_position_m: Vec3::from_vector(q),
            tip_velocity_m_s: Vec3::from_vector(qv),
            ..*input
        }
    }

    /// The top segment's pull on the sheave at `q` for line state `x` whose
    /// outputs are `out`.
    #[inline]
    fn top_load(&self, x: &LineState, q: &Vector3<f64>, out: &LiftOutputs) -> TopLoad {
        let lower = match x.nodes {
            0 => x.vec3(0),
            n => x.node_position(n - 1),
        };
        let rel = lower - q;
        let d = rel.norm();
        let uz = if d > 1e-9 { rel.z / d } else { 1.0 };
        let t = out.top_tension_n.unwrap_or(out.tension_n);
        TopLoad { vertical_n: t * uz }
    }

    /// The line's outputs and the cylinder's, writing the derivative into
    /// `dx` and the tension profile into `profile` when given.
    fn evaluate(
        &self,
        x: &CompensatedLineState,
        input: &LiftInput,
        dx: Option<&mut CompensatedLineState>,
        profile: Option<&mut [[f64; 2]]>,
    ) -> LiftOutputs {
        let g = self.line.lift().gravity_m_s2();
        let mc = self.sheave_mass_kg();
        let li = self.line_input(x, input);
        let [q, qv] = self.sheave(x, input);
        let (line_dx, sheave_dx) = match dx {
            Some(d) => (Some(&mut d.line), Some(&mut d.sheave)),
            None => (None, None),
        };
        let mut out = line_evaluate(&self.line, &x.line, &li, line_dx, profile);
        let top = self.top_load(&x.line, &q, &out);
        let r = x.sheave[REBALANCE];
        let gas = self.cyl.gas_at(r);
        let stroke = q.z - input.tip_position_m.z();
        let rate = qv.z - input.tip_velocity_m_s.z();
        let offset = [input.load_path_offset_m, input.load_path_offset_rate_m_s];
        let (comp, integral_rate) =
            self.cyl
                .force(&gas, stroke, rate, offset, x.sheave[SERVO_INTEGRAL]);
        if let Some(d) = sheave_dx {
            d[SHEAVE_Z] = qv.z;
            d[SHEAVE_RATE] = (mc * g + top.vertical_n - comp.force_n) / mc;
            d[REBALANCE] = self
                .cyl
                .rebalance_rate_1_s(r, input.payload_submerged_fraction);
            d[SERVO_INTEGRAL] = integral_rate;
        }
        out.hanging_length_m = (x.line.vec3(0) - input.tip_position_m.v).norm();
        out.compensator = Some(comp);
        out
    }

    /// The wire's static load that the top segment carries at state `x`
    /// (the nodes and the payload's half of the lowest segment): `[in
    /// water, in air]`, N, down.
    fn carried_wire_weight_n(&self, x: &LineState) -> [f64; 2] {
        let spec = self.line.spec();
        if !spec.is_distributed() {
            return [0.0, 0.0];
        }
        let g = self.line.lift().gravity_m_s2();
        let n = x.nodes;
        let s = spec.segment_length_m;
        let top_hang = (self.line.top_length_m(x.values[6], n) - self.line.deck_m()).max(0.0);
        let seg_len = |i: usize| if i == n { top_hang } else { s };
        let down = Vector3::new(0.0, 0.0, 1.0);
        let mut water = 0.0;
        let mut wire_m = 0.0;
        for i in 0..=n {
            let (p, len) = if i == 0 {
                (x.vec3(0), 0.5 * seg_len(0))
            } else {
                (x.node_position(i - 1), 0.5 * (s + seg_len(i)))
            };
            // Along a vertical tangent the current's drag has no vertical
            // part: what remains is the weight less the buoyancy.
            water += static_wire_load(&self.line, &p, &down, len).z;
            wire_m += len;
        }
        [water, spec.mass_per_length_kg_m * g * wire_m]
    }

    /// Mechanical energy at state `x` with the tip at `tip_position_m`, J:
    /// the line's ([`LineLift::energy_j`] with the sheave as its top), the
    /// sheave's kinetic and gravity energy, and the gas's and the stops'
    /// stored energy (for the energy balance with damping off).
    pub fn energy_j(&self, x: &CompensatedLineState, tip_position_m: Vec3<Ned>) -> f64 {
        let g = self.line.lift().gravity_m_s2();
        let mc = self.sheave_mass_kg();
        let tip = tip_position_m.v;
        let zq = x.sheave_z_m();
        let q = Vec3::new(tip.x, tip.y, zq);
        self.line.energy_j(&x.line, q) + 0.5 * mc * x.sheave_rate_m_s().powi(2) - mc * g * zq
            + self.cyl.stored_energy_j(zq - tip.z, x.sheave[REBALANCE])
    }

    /// The static stroke under the top load of the line hanging at rest
    /// below the sheave, and that line state, for the tip at `tip`, payout
    /// `payout_m` and static force `static_force_n` on the payload.
    fn statics(
        &self,
        tip: Vector3<f64>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<(f64, f64, LineState), InvalidParameter> {
        self.statics_with(&self.cyl, tip, payout_m, static_force_n)
    }

    /// [`Self::statics`] with the cylinder `cyl` (its gas as balanced, or
    /// as re-balanced at depth).
    fn statics_with(
        &self,
        cyl: &Cylinder,
        tip: Vector3<f64>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<(f64, f64, LineState), InvalidParameter> {
        let sys = self.line.lift();
        let g = sys.gravity_m_s2();
        let carried = cyl.carried_weight_n(g);
        let mut stroke = cyl.static_stroke_m(sys.mass_kg() * g + static_force_n.z() + carried);
        let mut load = 0.0;
        let mut lx = self.line.empty_state();
        for pass in 0..=STATIC_PASSES {
            let q = tip + Vector3::new(0.0, 0.0, stroke);
            lx = self
                .line
                .equilibrium_state(Vec3::from_vector(q), payout_m, static_force_n)?;
            if pass == STATIC_PASSES {
                break;
            }
            let at_rest = LiftInput {
                tip_position_m: Vec3::from_vector(q),
                ..LiftInput::default()
            };
            let out = line_evaluate(&self.line, &lx, &at_rest, None, None);
            load = self.top_load(&lx, &q, &out).vertical_n + carried;
            stroke = cyl.static_stroke_m(load);
        }
        Ok((stroke, load, lx))
    }

    /// The static stroke of the line hanging at rest below the tip at
    /// `tip_position_m` with payout `payout_m` under static force
    /// `static_force_n` on the payload, m, and the load the cylinder
    /// carries there (the top tension's vertical part and the sheave's
    /// weight), N; with the gas as balanced (before re-balancing: call it
    /// on [`Self::submerged`] for the gas at depth).
    pub fn static_stroke_m(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<(f64, f64), InvalidParameter> {
        let (stroke, load, _) = self.statics(tip_position_m.v, payout_m, static_force_n)?;
        Ok((stroke, load))
    }

    /// The first vertical natural period, s, of the payload (with
    /// `added_mass_kg` of added mass) on `hanging_m` of wire below the
    /// sheave with the cylinder carrying `load_n` (N) statically: the
    /// cylinder linearised at the static stroke of that load (`k_g`,
    /// [`Cylinder::stiffness_n_m`]: the gas's `n p A^2 / V` inside the
    /// travel) in series with the wire (`k_w = E A / l`, `l` its elastic
    /// length with the deck wire), `k = k_g k_w / (k_g + k_w)`, and
    /// Rayleigh's mass on the static deflection shape: the payload moves
    /// 1, the sheave `phi = k / k_g`, the hanging wire linearly from `a =
    /// phi + (1 - phi) L_d / l` at its top to 1, `M = m + A + m_c phi^2 +
    /// mu L (a^2 + a + 1) / 3`. With the gas as balanced (call it on
    /// [`Self::submerged`] for the gas at depth). [`Self::modes`] solves
    /// the same chain without an assumed shape.
    pub fn series_natural_period_s(&self, hanging_m: f64, added_mass_kg: f64, load_n: f64) -> f64 {
        let sys = self.line.lift();
        let stroke = self.cyl.static_stroke_m(load_n);
        let k_g = self.cyl.stiffness_n_m(self.cyl.gas(), stroke);
        if k_g <= 0.0 {
            return f64::INFINITY;
        }
        let deck = self.line.deck_m();
        let elastic_m = (hanging_m + deck).max(crate::line::MIN_LENGTH_M);
        let k_w = sys.wire().ea_n() / elastic_m;
        let k = k_g * k_w / (k_g + k_w);
        let phi = k / k_g;
        let a = phi + (1.0 - phi) * deck / elastic_m;
        let wire_kg = self.line.spec().mass_per_length_kg_m * hanging_m.max(0.0);
        let mass = sys.mass_kg()
            + added_mass_kg
            + self.sheave_mass_kg() * phi * phi
            + wire_kg * (a * a + a + 1.0) / 3.0;
        2.0 * core::f64::consts::PI * (mass / k).sqrt()
    }

    /// The same lift with the gas re-balanced for the submerged weight
    /// ([`Cylinder::submerged`]; itself without re-balancing): the gas at
    /// depth.
    pub fn submerged(&self) -> Self {
        Self {
            line: self.line.clone(),
            cyl: self.cyl.submerged(),
        }
    }

    /// The linearised modes at `input` ([`crate::line::modes`]): the line
    /// hanging at rest from the sheave at the static stroke of its top
    /// load, with the gas at depth ([`Self::submerged`]); the sheave's
    /// moving mass one more mass of the axial chain, between the top
    /// segment (`E A / l_top`) and the tip, to which the cylinder's
    /// linearised stiffness ([`Cylinder::stiffness_n_m`]) joins it. The
    /// sheave rides vertically under the tip: the pendulum chain is the
    /// line's, with the sheave as its top. `input.hanging_length_m` is the
    /// wire below the sheave (the payout less the deck wire).
    pub fn modes(&self, input: &ModeInput) -> Result<LineModes, Error> {
        let cyl = self.cyl.submerged();
        let tip = Vector3::new(0.0, 0.0, input.tip_z_m);
        let payout = input.hanging_length_m + self.line.deck_m();
        let force = Vec3::new(0.0, 0.0, input.static_force_z_n);
        let (stroke, _, x) = self.statics_with(&cyl, tip, payout, force)?;
        let q = tip + Vector3::new(0.0, 0.0, stroke);
        let k_c = cyl.stiffness_n_m(cyl.gas(), stroke);
        let mut chain = self.line.chain(&x, q, input);
        chain.m_axial.push(self.sheave_mass_kg());
        chain.k_axial.push(k_c);
        let mut modes = chain.modes(input, &x)?;
        modes.compensator_stroke_m = Some(stroke);
        modes.compensator_stiffness_n_m = Some(k_c);
        Ok(modes)
    }
}

impl LiftModel for CompensatedLine {
    type State = CompensatedLineState;

    fn mass_kg(&self) -> f64 {
        self.line.lift().mass_kg()
    }

    fn gravity_m_s2(&self) -> f64 {
        self.line.lift().gravity_m_s2()
    }

    fn winch_inertia_kg(&self) -> f64 {
        self.line.lift().winch().reduced_mass_kg()
    }

    /// The line's payout for the hanging length less the static stroke
    /// under the weight in air of the payload, the sheave and the wire
    /// (a fixed point: the wire's weight follows the payout).
    fn payout_for_hanging_length_m(&self, hanging_length_m: f64) -> f64 {
        let sys = self.line.lift();
        let g = sys.gravity_m_s2();
        let base = sys.mass_kg() * g + self.cyl.carried_weight_n(g);
        let tip = Vec3::new(0.0, 0.0, -(2.0 * hanging_length_m.abs() + 1.0e3));
        let mut stroke = self.cyl.static_stroke_m(base);
        let mut payout = self
            .line
            .payout_for_hanging_length_m(hanging_length_m - stroke);
        for _ in 0..STATIC_PASSES {
            let Ok(x) = self.line.equilibrium_state(tip, payout, Vec3::zeros()) else {
                break;
            };
            let [_, air] = self.carried_wire_weight_n(&x);
            stroke = self.cyl.static_stroke_m(base + air);
            payout = self
                .line
                .payout_for_hanging_length_m(hanging_length_m - stroke);
        }
        payout
    }

    /// The line's modes, the sheave on the shortest top segment and the
    /// gas, and the cylinder's own (stops, friction, servo).
    fn fastest_mode_rad_s(&self, payout_m: f64) -> f64 {
        let spec = self.line.spec();
        let top_m = if spec.is_distributed() {
            payout_m.min(self.line.deck_m() + MERGE_BELOW_SEGMENTS * spec.segment_length_m)
        } else {
            payout_m
        };
        let k_top = self
            .line
            .lift()
            .wire()
            .stiffness_n_m(top_m.max(crate::line::MIN_LENGTH_M));
        let rod = ((k_top + self.cyl.balance_stiffness_n_m()) / self.sheave_mass_kg()).sqrt();
        self.line
            .fastest_mode_rad_s(payout_m)
            .max(rod)
            .max(self.cyl.fastest_mode_rad_s(self.mass_kg()))
    }

    fn damped_mode_rad_s(&self, payout_m: f64) -> f64 {
        self.line.damped_mode_rad_s(payout_m)
    }

    /// The line's nodes added and removed at its top, the sheave.
    fn between_steps(
        &self,
        x: &mut CompensatedLineState,
        tip_position_m: Vec3<Ned>,
        tip_velocity_m_s: Vec3<Ned>,
    ) {
        let (t, tv) = (tip_position_m.v, tip_velocity_m_s.v);
        let q = Vec3::new(t.x, t.y, x.sheave_z_m());
        let qv = Vec3::new(tv.x, tv.y, x.sheave_rate_m_s());
        self.line.between_steps(&mut x.line, q, qv);
    }

    fn tension_profile(
        &self,
        x: &CompensatedLineState,
        input: &LiftInput,
        out: &mut [[f64; 2]],
    ) -> usize {
        let n = (x.line.nodes + 1).min(out.len());
        self.evaluate(x, input, None, Some(&mut out[..n]));
        n
    }

    fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<CompensatedLineState, InvalidParameter> {
        let tip = tip_position_m.v;
        let (stroke, load, line) = self.statics(tip, payout_m, static_force_n)?;
        let mut sheave = SVector::<f64, 4>::zeros();
        sheave[SHEAVE_Z] = tip.z + stroke;
        // The servo's integral carries what the gas does not.
        sheave[SERVO_INTEGRAL] = self.cyl.servo_integral_at_rest_m_s(load);
        Ok(CompensatedLineState { line, sheave })
    }

    /// The line's velocities; the sheave moves with the payload less the
    /// payout rate (the wire between them at rest relative to both).
    fn set_velocities(
        &self,
        x: &mut CompensatedLineState,
        payload_m_s: Vec3<Ned>,
        payout_rate_m_s: f64,
    ) {
        self.line
            .set_velocities(&mut x.line, payload_m_s, payout_rate_m_s);
        x.sheave[SHEAVE_RATE] = payload_m_s.z() - payout_rate_m_s;
    }

    #[inline]
    fn payload_position_m(&self, x: &CompensatedLineState) -> Vec3<Ned> {
        self.line.payload_position_m(&x.line)
    }

    #[inline]
    fn payload_velocity_m_s(&self, x: &CompensatedLineState) -> Vec3<Ned> {
        self.line.payload_velocity_m_s(&x.line)
    }

    #[inline]
    fn payout(&self, x: &CompensatedLineState) -> [f64; 2] {
        self.line.payout(&x.line)
    }

    #[inline]
    fn derivative(
        &self,
        x: &CompensatedLineState,
        input: &LiftInput,
        dx: &mut CompensatedLineState,
    ) {
        self.evaluate(x, input, Some(dx), None);
    }

    fn outputs(&self, x: &CompensatedLineState, input: &LiftInput) -> LiftOutputs {
        let mut out = self.evaluate(x, input, None, None);
        out.swing = crate::payload::swing_in_ned(input.tip_position_m, self.payload_position_m(x));
        out
    }

    /// The static stroke under `load_n` and the wire's weight in water at
    /// `x`, with the gas re-balanced as far as `x` says, less the static
    /// stroke under the payload's and the same wire's weight in air (both
    /// with the sheave's weight). The wire's own weight, which grows with
    /// the payout, lengthens the load path through the gas as it does
    /// through the wire's elasticity: left to the winch, as the line
    /// without a compensator leaves it.
    fn static_extension_change_m(
        &self,
        x: &CompensatedLineState,
        load_n: &dyn Fn() -> f64,
    ) -> Option<f64> {
        let load_n = load_n();
        let g = self.gravity_m_s2();
        let carried = self.cyl.carried_weight_n(g);
        let [water, air] = self.carried_wire_weight_n(&x.line);
        let now = self.cyl.with_gas(self.cyl.gas_at(x.sheave[REBALANCE]));
        let in_air = self.cyl.static_stroke_m(self.mass_kg() * g + air + carried);
        Some(now.static_stroke_m(load_n + water + carried) - in_air)
    }

    fn has_active_element(&self) -> bool {
        self.config().active.is_some()
    }
}
