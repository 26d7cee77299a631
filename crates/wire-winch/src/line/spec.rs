//! [`LineSpec`]: what a distributed wire adds to the one-segment wire (its
//! mass, its hydrodynamic coefficients and its discretisation), and the
//! rules of the mesh: where a node is added or removed at the top.

use liftsim_core::check;

use crate::error::Error;

/// The top segment is split (a node added) when its hanging length
/// exceeds this many segment lengths as the winch pays out.
pub const SPLIT_AT_SEGMENTS: f64 = 1.6;

/// The top node is removed (its segment merged into the one above) when
/// the top segment's hanging length falls below this many segment lengths
/// as the winch hauls in. The gap to [`SPLIT_AT_SEGMENTS`] - 1 keeps a
/// winch that oscillates about a split from splitting and merging at every
/// wave.
pub const MERGE_BELOW_SEGMENTS: f64 = 0.4;

/// The top segment's hanging length after a split and before a merge, in
/// segment lengths, on a mesh made from scratch ([`nodes_for`]).
pub const CANONICAL_TOP_MIN_SEGMENTS: f64 = SPLIT_AT_SEGMENTS - 1.0;

/// Damping ratio of the highest discretisation mode (1: critically
/// damped; the physical modes get a ratio in proportion to their
/// frequency, docs/crane-wire.md).
pub const HIGHEST_MODE_DAMPING_RATIO: f64 = 1.0;

/// A distributed wire's parameters beyond the one-segment wire's
/// [`crate::WireSpec`] (a scenario's `[wire]` is [`crate::WireConfig`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineSpec {
    /// Mass per unit length in air, kg/m (> 0 with more than one segment).
    pub mass_per_length_kg_m: f64,
    /// Diameter for the wire's buoyancy, drag and added mass, m (> 0).
    pub hydro_diameter_m: f64,
    /// Normal (cross-flow) drag coefficient on the diameter, >= 0.
    pub drag_coefficient_normal: f64,
    /// Tangential (skin friction) drag coefficient on the circumference
    /// `pi d`, >= 0.
    pub drag_coefficient_tangential: f64,
    /// Normal added-mass coefficient on the displaced area `pi d^2 / 4`,
    /// >= 0 (no tangential added mass).
    pub added_mass_coefficient_normal: f64,
    /// Unstretched length of every segment but the top one, m (> 0;
    /// infinite: one segment, the massless wire of `crate::lift`).
    pub segment_length_m: f64,
    /// Most nodes between the payload and the tip (the state's capacity):
    /// beyond it the top segment grows instead of splitting.
    pub max_nodes: usize,
    /// Water density, kg/m^3 (> 0).
    pub water_density_kg_m3: f64,
    /// Damping ratio of the highest discretisation mode, >= 0
    /// ([`HIGHEST_MODE_DAMPING_RATIO`]; 0 for energy checks).
    pub highest_mode_damping_ratio: f64,
}

impl LineSpec {
    /// One segment: the one-segment wire of [`crate::LiftSystem`] (no
    /// mass, no drag), in water of density `water_density_kg_m3`.
    pub fn one_segment(water_density_kg_m3: f64) -> Self {
        Self {
            mass_per_length_kg_m: 0.0,
            hydro_diameter_m: 1.0,
            drag_coefficient_normal: 0.0,
            drag_coefficient_tangential: 0.0,
            added_mass_coefficient_normal: 0.0,
            segment_length_m: f64::INFINITY,
            max_nodes: 0,
            water_density_kg_m3,
            highest_mode_damping_ratio: HIGHEST_MODE_DAMPING_RATIO,
        }
    }

    /// Checks every field; the names are this struct's.
    pub fn validate(&self) -> Result<(), Error> {
        check::non_negative("line.mass_per_length_kg_m", self.mass_per_length_kg_m)?;
        check::positive("line.hydro_diameter_m", self.hydro_diameter_m)?;
        check::non_negative("line.drag_coefficient_normal", self.drag_coefficient_normal)?;
        check::non_negative(
            "line.drag_coefficient_tangential",
            self.drag_coefficient_tangential,
        )?;
        check::non_negative(
            "line.added_mass_coefficient_normal",
            self.added_mass_coefficient_normal,
        )?;
        if self.segment_length_m.is_nan() || self.segment_length_m <= 0.0 {
            return Err(liftsim_core::InvalidParameter::new(
                "line.segment_length_m",
                self.segment_length_m,
                "must be > 0 (infinite: one segment)",
            )
            .into());
        }
        check::positive("line.water_density_kg_m3", self.water_density_kg_m3)?;
        check::non_negative(
            "line.highest_mode_damping_ratio",
            self.highest_mode_damping_ratio,
        )?;
        if self.is_distributed() && self.mass_per_length_kg_m <= 0.0 {
            return Err(liftsim_core::InvalidParameter::new(
                "line.mass_per_length_kg_m",
                self.mass_per_length_kg_m,
                "must be > 0 for a wire of more than one segment (its nodes carry its mass)",
            )
            .into());
        }
        Ok(())
    }

    /// Whether the wire has nodes between the payload and the tip.
    pub fn is_distributed(&self) -> bool {
        self.segment_length_m.is_finite() && self.max_nodes > 0
    }

    /// Displaced area `pi d^2 / 4`, m^2.
    pub fn displaced_area_m2(&self) -> f64 {
        core::f64::consts::PI * 0.25 * self.hydro_diameter_m * self.hydro_diameter_m
    }

    /// Weight in water per unit length, N/m, under gravity `g_m_s2`.
    pub fn submerged_weight_n_m(&self, g_m_s2: f64) -> f64 {
        (self.mass_per_length_kg_m - self.water_density_kg_m3 * self.displaced_area_m2()) * g_m_s2
    }

    /// Normal added mass per unit length when submerged, kg/m.
    pub fn added_mass_per_length_kg_m(&self) -> f64 {
        self.added_mass_coefficient_normal * self.water_density_kg_m3 * self.displaced_area_m2()
    }
}

/// The nodes between the payload and the tip of a mesh made from scratch
/// for a hanging (unstretched) length `hanging_m` with segments of
/// `segment_m` and at most `max_nodes`: the top segment's hanging length is
/// in `[0.6, 1.6)` segment lengths, or shorter than that with no node.
pub fn nodes_for(hanging_m: f64, segment_m: f64, max_nodes: usize) -> usize {
    if !segment_m.is_finite() || hanging_m.is_nan() || hanging_m < SPLIT_AT_SEGMENTS * segment_m {
        return 0;
    }
    let n = (hanging_m / segment_m - CANONICAL_TOP_MIN_SEGMENTS).floor();
    (n as usize).min(max_nodes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_canonical_mesh_keeps_the_top_segment_in_its_band() {
        for i in 0..2000 {
            let l = 0.37 * f64::from(i);
            let n = nodes_for(l, 50.0, 1000);
            let top = l - n as f64 * 50.0;
            if n > 0 {
                assert!((30.0..80.0).contains(&top), "{l} {n} {top}");
            } else {
                assert!(top < 80.0);
            }
        }
        assert_eq!(nodes_for(1e6, 50.0, 7), 7);
        assert_eq!(nodes_for(1e6, f64::INFINITY, 7), 0);
    }
}
