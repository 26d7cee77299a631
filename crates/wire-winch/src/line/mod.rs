//! The distributed wire: a lumped-mass line from the crane tip to the
//! payload, in 3-D, as OrcaFlex and MoorDyn discretise a line, paid out
//! and hauled in at the top.
//!
//! # Mesh
//!
//! N segments join the payload, `n = N - 1` nodes and the crane tip. Every
//! segment but the top one has the unstretched length `s`
//! ([`LineSpec::segment_length_m`]); the top one takes the rest of the
//! payout `l`: its elastic length is `l_top = l - n s` (the deck wire
//! `L_d`, drum to sheave, is its upper part and does not move), its hanging
//! part `l_top - L_d`. Paying out lengthens the top segment; when its
//! hanging part exceeds 1.6 `s` a node is added on it `s` (stretched)
//! above the node below, and when hauling in shortens it below 0.4 `s` its
//! lower node is removed ([`mesh`]). With no node the line is the
//! one-segment wire of [`crate::lift`].
//!
//! # Equations (NED, z down)
//!
//! Segment `i` from its lower end `a` to its upper end `b` (`u` the unit
//! vector from `a` to `b`, `d = |b - a|`), of elastic length `l_i`:
//!
//! ```text
//! e_i = d - l_i                      (lower segments)
//! e_n = L_d + d - l_top              (top segment, b = the tip)
//! e_i' = u . (v_b - v_a)   (- l' for the top segment)
//! T_i = max(0, k_i e_i + c_i e_i')  if e_i > 0, else 0,   k_i = E A / l_i
//! c_i = beta k_i,  beta = zeta_h s sqrt(mu / E A)
//! ```
//!
//! The wire never pushes; `c_i = beta k_i` damps the highest mode of a
//! uniform chain (nodes in opposition, `omega = 2 sqrt(k / (mu s))`) at the
//! ratio `zeta_h` (1: critically, [`spec::HIGHEST_MODE_DAMPING_RATIO`]), a
//! physical mode of frequency `omega` at about `zeta_h omega /
//! omega_max`; the one-segment wire keeps its own damping
//! ([`crate::WireDamping`]). A node `j` stands for the wire length `l_j`
//! half of each segment beside it, of mass `m_j = mu l_j`, submerged
//! fraction `f_j = clamp(z_j / l_j + 1/2, 0, 1)` and tangent `t` (the mean
//! of the two segments' directions); with the current `U(z)` (crate
//! `liftsim_core::current`) and `v_r = U - v`, `v_t = (v_r . t) t`,
//! `v_n = v_r - v_t`:
//!
//! ```text
//! F_j = T_above u_above - T_below u_below + (mu - f_j rho A_w) g l_j z
//!     + f_j 1/2 rho C_dn d l_j |v_n| v_n + f_j 1/2 rho C_dt pi d l_j |v_t| v_t
//! a_j = (F_j . t) t / m_j + (F_j - (F_j . t) t) / (m_j + f_j C_an rho A_w l_j)
//! ```
//!
//! `A_w = pi d^2 / 4`. The payload is the lowest node: its own mass, half
//! of the lowest segment's wire (its weight, buoyancy and drag), and the
//! engine's hydrodynamic force and added mass per axis as in
//! [`crate::lift`]. The winch is the one-segment wire's with the pull of
//! the top segment, `F_w = T_n (1 + e_n / (2 l_top))`.
//!
//! Neglected: the waves' particle motion at the wire's nodes (the current
//! acts on them; below a wave length the waves' does not), the momentum the
//! wire brings off the drum, and contact of the wire with the seabed.
//!
//! # Modules
//!
//! [`spec`] (the parameters and the mesh rules), [`state`] (the
//! integrated state), [`dynamics`] (the right-hand side), [`mesh`] (node
//! added or removed at the top), [`statics`] (the hanging equilibrium),
//! [`modes`] (the linearised axial and pendulum modes, faer), [`energy`]
//! (the mechanical energy).

pub mod dynamics;
pub mod energy;
pub mod mesh;
pub mod modes;
pub mod spec;
pub mod state;
pub mod statics;

use liftsim_core::current::CurrentProfile;
use liftsim_core::lift::{LiftInput, LiftModel, LiftOutputs};
use liftsim_core::{InvalidParameter, Ned, Vec3};

pub use modes::{LineModes, ModeInput};
pub use spec::{LineSpec, nodes_for};
pub use state::LineState;

use crate::error::Error;
use crate::lift::LiftSystem;

/// Smallest elastic length of a segment used in `k = E A / l`, m.
pub(crate) const MIN_LENGTH_M: f64 = 1e-3;

/// The distributed wire, the winch and the payload.
#[derive(Clone, Debug, PartialEq)]
pub struct LineLift {
    lift: LiftSystem,
    spec: LineSpec,
    current: CurrentProfile,
    /// `beta`, s: damping over stiffness of every segment.
    retardation_s: f64,
}

impl LineLift {
    /// The wire, winch and payload of `lift` with the distribution `spec`,
    /// in still water.
    pub fn new(lift: LiftSystem, spec: LineSpec) -> Result<Self, Error> {
        spec.validate()?;
        let ea = lift.wire().ea_n();
        let retardation_s = if spec.is_distributed() {
            spec.highest_mode_damping_ratio
                * spec.segment_length_m
                * (spec.mass_per_length_kg_m / ea).sqrt()
        } else {
            0.0
        };
        Ok(Self {
            lift,
            spec,
            current: CurrentProfile::still(),
            retardation_s,
        })
    }

    /// The same line in current `current` (on the nodes; the engine puts
    /// it on the payload).
    pub fn with_current(mut self, current: CurrentProfile) -> Self {
        self.current = current;
        self
    }

    /// The one-segment lift underneath (wire, winch, payload mass).
    pub fn lift(&self) -> &LiftSystem {
        &self.lift
    }

    /// The distribution.
    pub fn spec(&self) -> &LineSpec {
        &self.spec
    }

    /// The current on the nodes.
    pub fn current(&self) -> &CurrentProfile {
        &self.current
    }

    /// A state with room for the most nodes, none in use.
    pub fn empty_state(&self) -> LineState {
        LineState::zeros(self.spec.max_nodes)
    }

    /// Deck wire (drum to sheave), m.
    pub(crate) fn deck_m(&self) -> f64 {
        self.lift.winch().spec().deck_wire_length_m
    }

    /// Elastic length of the top segment at payout `payout_m` with `nodes`
    /// nodes, m (at least [`MIN_LENGTH_M`]).
    pub(crate) fn top_length_m(&self, payout_m: f64, nodes: usize) -> f64 {
        let below = if nodes == 0 {
            0.0
        } else {
            nodes as f64 * self.spec.segment_length_m
        };
        (payout_m - below).max(MIN_LENGTH_M)
    }

    /// Damping coefficient of a segment of elastic length `length_m`, N s/m.
    #[inline]
    pub(crate) fn damping_n_s_m(&self, length_m: f64) -> f64 {
        if self.spec.is_distributed() {
            self.retardation_s * self.lift.wire().stiffness_n_m(length_m)
        } else {
            self.lift
                .wire()
                .damping_n_s_m(length_m, self.lift.mass_kg())
        }
    }

    /// Damping over stiffness of every segment, s (0 for one segment).
    pub fn retardation_s(&self) -> f64 {
        self.retardation_s
    }

    /// The Gershgorin bound on the axial modes of the mesh at payout
    /// `payout_m`, rad/s: `max_j sqrt(2 (k_below + k_above) / m_j)` over
    /// the nodes with the top segment at its shortest (0.4 `s`).
    pub fn discretisation_mode_rad_s(&self, payout_m: f64) -> f64 {
        if !self.spec.is_distributed() {
            return 0.0;
        }
        let s = self.spec.segment_length_m;
        let ea = self.lift.wire().ea_n();
        let mu = self.spec.mass_per_length_kg_m;
        let k = ea / s;
        let top_hang = spec::MERGE_BELOW_SEGMENTS * s;
        let k_top = ea / (top_hang + self.deck_m());
        let m_top = mu * 0.5 * (s + top_hang);
        let interior = (4.0 * k / (mu * s)).sqrt();
        let top = (2.0 * (k + k_top) / m_top).sqrt();
        let _ = payout_m;
        interior.max(top)
    }
}

impl LiftModel for LineLift {
    type State = LineState;

    fn mass_kg(&self) -> f64 {
        self.lift.mass_kg()
    }

    fn gravity_m_s2(&self) -> f64 {
        self.lift.gravity_m_s2()
    }

    fn winch_inertia_kg(&self) -> f64 {
        self.lift.winch().reduced_mass_kg()
    }

    fn payout_for_hanging_length_m(&self, hanging_length_m: f64) -> f64 {
        statics::payout_for_hanging_length_m(self, hanging_length_m)
    }

    /// The one-segment wire's modes (payload on the wire, drum, speed
    /// loop) and the pendulum-like transverse modes of the top segment
    /// under the payload's weight.
    fn fastest_mode_rad_s(&self, payout_m: f64) -> f64 {
        let mut w = self.lift.fastest_mode_rad_s(payout_m);
        if self.spec.is_distributed() {
            // Transverse: a node of the shortest top segment under the
            // whole hanging weight, sqrt(T / (m_j l)).
            let s = self.spec.segment_length_m;
            let g = self.lift.gravity_m_s2();
            let mu = self.spec.mass_per_length_kg_m;
            let hang = (payout_m - self.deck_m()).max(s);
            let t = (self.lift.mass_kg() + mu * hang) * g;
            let top_hang = spec::MERGE_BELOW_SEGMENTS * s;
            let m_top = mu * 0.5 * (s + top_hang);
            w = w.max((t * (1.0 / top_hang + 1.0 / s) / m_top).sqrt());
        }
        w
    }

    fn damped_mode_rad_s(&self, payout_m: f64) -> f64 {
        self.discretisation_mode_rad_s(payout_m)
    }

    fn between_steps(
        &self,
        x: &mut LineState,
        tip_position_m: Vec3<Ned>,
        tip_velocity_m_s: Vec3<Ned>,
    ) {
        mesh::remesh(self, x, (tip_position_m.v, tip_velocity_m_s.v));
    }

    fn equilibrium_state(
        &self,
        tip_position_m: Vec3<Ned>,
        payout_m: f64,
        static_force_n: Vec3<Ned>,
    ) -> Result<LineState, InvalidParameter> {
        statics::equilibrium_state(self, tip_position_m, payout_m, static_force_n).map_err(|e| {
            match e {
                Error::Invalid(p) => p,
                other => InvalidParameter::new("payout_m", payout_m, other.to_string()),
            }
        })
    }

    /// Every node moves with the payload: the hanging wire translates with
    /// it (an inextensible wire paid out at `l'` moves down at `l'` along
    /// its whole length).
    fn set_velocities(&self, x: &mut LineState, payload_m_s: Vec3<Ned>, payout_rate_m_s: f64) {
        x.set_vec3(3, payload_m_s.v);
        x.values[7] = payout_rate_m_s;
        for j in 0..x.nodes {
            x.set_vec3(LineState::node_velocity_at(j), payload_m_s.v);
        }
    }

    #[inline]
    fn payload_position_m(&self, x: &LineState) -> Vec3<Ned> {
        Vec3::from_vector(x.vec3(0))
    }

    #[inline]
    fn payload_velocity_m_s(&self, x: &LineState) -> Vec3<Ned> {
        Vec3::from_vector(x.vec3(3))
    }

    #[inline]
    fn payout(&self, x: &LineState) -> [f64; 2] {
        [x.values[6], x.values[7]]
    }

    #[inline]
    fn derivative(&self, x: &LineState, input: &LiftInput, dx: &mut LineState) {
        dynamics::evaluate(self, x, input, Some(dx), None);
    }

    #[inline]
    fn payload_tension_n(&self, x: &LineState, input: &LiftInput) -> f64 {
        dynamics::payload_tension_n(self, x, input)
    }

    fn outputs(&self, x: &LineState, input: &LiftInput) -> LiftOutputs {
        let mut out = dynamics::evaluate(self, x, input, None, None);
        out.swing = crate::payload::swing_in_ned(input.tip_position_m, self.payload_position_m(x));
        out
    }

    fn max_segments(&self) -> usize {
        self.spec.max_nodes + 1
    }

    fn tension_profile(&self, x: &LineState, input: &LiftInput, out: &mut [[f64; 2]]) -> usize {
        let n = (x.nodes + 1).min(out.len());
        dynamics::evaluate(self, x, input, None, Some(&mut out[..n]));
        n
    }
}
