//! [`LineState`]: the distributed wire's integrated state, a
//! `DVector<f64>` sized once for the most nodes, and how many nodes are in
//! use.
//!
//! Layout: payload NED position (0..3) and velocity (3..6), payout `l` (6)
//! and its rate (7), as [`crate::LiftState`]; then node `j` (0 just above
//! the payload, counting up to the tip) at `8 + 6 j`: its NED position
//! (3) and velocity (3). Nodes are added and removed at the top, so a
//! change of the mesh touches only the last node.

use liftsim_core::ode::OdeState;
use nalgebra::{DVector, Vector3};

/// Entries before the first node.
pub const NODES_AT: usize = 8;
/// Entries per node.
pub const PER_NODE: usize = 6;

/// The state of a [`super::LineLift`].
#[derive(Clone, Debug, PartialEq)]
pub struct LineState {
    /// The entries (layout in the module documentation), sized for the
    /// most nodes.
    pub values: DVector<f64>,
    /// Nodes in use between the payload and the tip.
    pub nodes: usize,
}

impl LineState {
    /// All zeros with room for `max_nodes` nodes, none in use.
    pub fn zeros(max_nodes: usize) -> Self {
        Self {
            values: DVector::zeros(NODES_AT + PER_NODE * max_nodes),
            nodes: 0,
        }
    }

    /// Entries in use.
    #[inline]
    pub fn used(&self) -> usize {
        NODES_AT + PER_NODE * self.nodes
    }

    /// Most nodes it has room for.
    pub fn capacity(&self) -> usize {
        (self.values.len() - NODES_AT) / PER_NODE
    }

    /// The 3-vector at entry `i`.
    #[inline]
    pub fn vec3(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.values[i], self.values[i + 1], self.values[i + 2])
    }

    /// Sets the 3-vector at entry `i`.
    #[inline]
    pub fn set_vec3(&mut self, i: usize, v: Vector3<f64>) {
        self.values[i] = v.x;
        self.values[i + 1] = v.y;
        self.values[i + 2] = v.z;
    }

    /// Entry of node `j`'s position.
    #[inline]
    pub fn node_position_at(j: usize) -> usize {
        NODES_AT + PER_NODE * j
    }

    /// Entry of node `j`'s velocity.
    #[inline]
    pub fn node_velocity_at(j: usize) -> usize {
        NODES_AT + PER_NODE * j + 3
    }

    /// Node `j`'s NED position, m.
    #[inline]
    pub fn node_position(&self, j: usize) -> Vector3<f64> {
        self.vec3(Self::node_position_at(j))
    }

    /// Node `j`'s NED velocity, m/s.
    #[inline]
    pub fn node_velocity(&self, j: usize) -> Vector3<f64> {
        self.vec3(Self::node_velocity_at(j))
    }
}

impl OdeState for LineState {
    /// Over the entries in use (the derivative's node count is the
    /// state's).
    #[inline]
    fn set_axpy(out: &mut Self, x: &Self, a: f64, k: &Self) {
        out.nodes = x.nodes;
        let n = x.used();
        let (o, xv, kv) = (
            &mut out.values.as_mut_slice()[..n],
            &x.values.as_slice()[..n],
            &k.values.as_slice()[..n],
        );
        for ((o, xi), ki) in o.iter_mut().zip(xv).zip(kv) {
            *o = xi + ki * a;
        }
    }

    #[inline]
    fn rk4_update(x: &mut Self, [k1, k2, k3, k4]: [&Self; 4], h: f64) {
        let w = h / 6.0;
        let n = x.used();
        let xv = &mut x.values.as_mut_slice()[..n];
        let (a, b, c, d) = (
            &k1.values.as_slice()[..n],
            &k2.values.as_slice()[..n],
            &k3.values.as_slice()[..n],
            &k4.values.as_slice()[..n],
        );
        for i in 0..n {
            xv[i] += (a[i] + b[i] * 2.0 + c[i] * 2.0 + d[i]) * w;
        }
    }

    fn all_finite(&self) -> bool {
        self.values.as_slice()[..self.used()]
            .iter()
            .all(|v| v.is_finite())
    }
}
