//! `[wire]` and `[winch]`: the hoisting wire and the winch of a scenario,
//! as the file writes them, and the [`LiftSystem`] they make with the
//! payload's mass, or the distributed [`LineLift`] of a wire with more
//! than one segment. Every field has a default: the thesis's wire and
//! winch (thesis 5.3, `liftsim_core::thesis`).

use liftsim_core::check::{Range, field, fmt_number};
use liftsim_core::{InvalidParameter, thesis};
use serde::{Deserialize, Serialize};

use crate::line::spec::HIGHEST_MODE_DAMPING_RATIO;
use crate::{
    DriveLimits, DrumSpec, Error, LiftSystem, LineLift, LineSpec, PayloadSpec, SpeedLoop,
    WinchSpec, WireDamping, WireSpec,
};

/// Wire length the drum holds, m (not a limit any bundled lift reaches).
const DRUM_CAPACITY_M: f64 = 1.0e6;

/// Smallest payout the drive allows beyond the deck wire, m.
const MIN_PAYOUT_BEYOND_DECK_M: f64 = 1.0;

/// Segment length of a wire with mass whose segment count is not given, m
/// (1500 m of wire in 30 segments).
pub const DEFAULT_SEGMENT_LENGTH_M: f64 = 50.0;

/// Fewest segments of a wire with mass whose segment count is not given.
pub const MIN_DEFAULT_SEGMENTS: u32 = 4;

/// Most segments of a wire.
pub const MAX_SEGMENTS: u32 = 1000;

/// Room for nodes beyond those of the longest planned wire, as a share of
/// them (heave compensation and a set-down pay out past the plan's
/// deepest point), and at least this many.
const EXTRA_NODE_SHARE: f64 = 0.1;
const EXTRA_NODES: usize = 4;

/// `[wire]` as written.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WireConfig {
    /// Effective Young's modulus, Pa, in [1e9, 3e11]. Default 1.4e11 (the
    /// thesis: 2/3 of solid steel).
    pub e_pa: f64,
    /// Diameter, m, in (0, 0.5]; the area is `pi d^2 / 4`. Default 0.075.
    pub diameter_m: f64,
    /// Unstretched length when the payload's lowest point is at the still
    /// water level, m, in (0, 1e4]. Default 75 (`k = E A / l` = 8.25e6 N/m,
    /// thesis 5.13).
    pub length_at_surface_m: f64,
    /// Damping ratio of the axial wire-payload mode, in [0, 1]. Default
    /// 0.02 (not in the thesis: small structural damping).
    pub damping_ratio: f64,
    /// Minimum breaking load, N, in (0, 1e9]; `None` (default): not checked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mbl_n: Option<f64>,
    /// Safe working load, N, in (0, 1e9] and at most `mbl_n`; `None`
    /// (default): `mbl_n`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub swl_n: Option<f64>,
    /// Mass per unit length in air, kg/m, in [0, 1000]. Default 0: the
    /// thesis's massless wire (thesis 3.5.1), one segment.
    pub mass_per_length_kg_m: f64,
    /// Segments of the hanging wire at the plan's deepest point, in [1,
    /// 1000]; more than one needs `mass_per_length_kg_m > 0` (crate
    /// wire-winch's `line`: nodes are added and removed at the top as the
    /// winch pays out, each segment of the same length). `None`
    /// (default): 1 for a massless wire, else one per
    /// [`DEFAULT_SEGMENT_LENGTH_M`] and at least [`MIN_DEFAULT_SEGMENTS`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segments: Option<u32>,
    /// Normal (cross-flow) drag coefficient of a wire with more than one
    /// segment, on its diameter, in [0, 5]. Default 1.2 (a stranded wire
    /// rope; DNV-RP-C205 gives 1.0-1.5 by roughness and Reynolds number).
    pub drag_coefficient_normal: f64,
    /// Tangential (skin-friction) drag coefficient, on the circumference
    /// `pi d`, in [0, 1]. Default 0.008 (OrcaFlex's for wire rope).
    pub drag_coefficient_tangential: f64,
    /// Normal added-mass coefficient, on `pi d^2 / 4`, in [0, 5]. Default
    /// 1 (a circular cylinder, DNV-RP-H103 Table A-1).
    pub added_mass_coefficient_normal: f64,
}

impl Default for WireConfig {
    fn default() -> Self {
        Self {
            e_pa: thesis::WIRE_E_PA,
            diameter_m: thesis::WIRE_DIAMETER_M,
            length_at_surface_m: thesis::WIRE_LENGTH_AT_SURFACE_M,
            damping_ratio: 0.02,
            mbl_n: None,
            swl_n: None,
            mass_per_length_kg_m: 0.0,
            segments: None,
            drag_coefficient_normal: 1.2,
            drag_coefficient_tangential: 0.008,
            added_mass_coefficient_normal: 1.0,
        }
    }
}

/// `[winch]` as written. Limits not given are unlimited (the thesis has
/// none; a run reports what the compensation needs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WinchConfig {
    /// Drum radius, m, in (0, 10]. Default 1 (thesis 5.3).
    pub drum_radius_m: f64,
    /// Drum (and motor) inertia about its axis, kg m^2, in (0, 1e8].
    /// Default 15 700 (thesis 5.14, which calls it the payload's).
    pub drum_inertia_kg_m2: f64,
    /// Motor speed-loop gain, N s/m: drum-rim force per pay-out speed error,
    /// in (0, 1e12]. Default 25 000 (thesis 5.3, which gives no unit).
    pub kv: f64,
    /// Motor position-loop gain, 1/s: pay-out speed reference per position
    /// error, in (0, 1e6]. Default 15 (thesis 5.3).
    pub kp: f64,
    /// Wire speed limit, m/s, in (0, 100].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_speed_m_s: Option<f64>,
    /// Wire acceleration limit, m/s^2, in (0, 1000].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_accel_m_s2: Option<f64>,
    /// Motor torque limit, N m, in (0, 1e9].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_torque_n_m: Option<f64>,
    /// Motor power limit, W, in (0, 1e10].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_power_w: Option<f64>,
}

impl Default for WinchConfig {
    fn default() -> Self {
        Self {
            drum_radius_m: thesis::DRUM_RADIUS_M,
            drum_inertia_kg_m2: thesis::DRUM_INERTIA_KG_M2,
            kv: thesis::WINCH_KV_N_S_M,
            kp: thesis::WINCH_KP_1_S,
            max_speed_m_s: None,
            max_accel_m_s2: None,
            max_torque_n_m: None,
            max_power_w: None,
        }
    }
}

impl WireConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        let f = |name| field(at, name);
        let mbl = Range::Pos(1e9).check_opt(&f("mbl_n"), self.mbl_n)?;
        let swl = Range::Pos(1e9).check_opt(&f("swl_n"), self.swl_n)?;
        if let (Some(m), Some(s)) = (mbl, swl)
            && s > m
        {
            return Err(InvalidParameter::new(
                f("swl_n"),
                fmt_number(s),
                format!("must be <= {} ({m})", f("mbl_n")),
            ));
        }
        Range::In(1e9, 3e11).check(&f("e_pa"), self.e_pa)?;
        Range::Pos(0.5).check(&f("diameter_m"), self.diameter_m)?;
        Range::Pos(1e4).check(&f("length_at_surface_m"), self.length_at_surface_m)?;
        Range::NonNeg(1.0).check(&f("damping_ratio"), self.damping_ratio)?;
        Range::NonNeg(1000.0).check(&f("mass_per_length_kg_m"), self.mass_per_length_kg_m)?;
        Range::NonNeg(5.0).check(&f("drag_coefficient_normal"), self.drag_coefficient_normal)?;
        Range::NonNeg(1.0).check(
            &f("drag_coefficient_tangential"),
            self.drag_coefficient_tangential,
        )?;
        Range::NonNeg(5.0).check(
            &f("added_mass_coefficient_normal"),
            self.added_mass_coefficient_normal,
        )?;
        if let Some(n) = self.segments {
            if !(1..=MAX_SEGMENTS).contains(&n) {
                return Err(InvalidParameter::new(
                    f("segments"),
                    n,
                    format!("must be an integer in [1, {MAX_SEGMENTS}]"),
                ));
            }
            if n > 1 && self.mass_per_length_kg_m <= 0.0 {
                return Err(InvalidParameter::new(
                    f("segments"),
                    n,
                    format!(
                        "more than one segment needs {} > 0 (the nodes carry the wire's mass)",
                        f("mass_per_length_kg_m")
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The segment count for a wire whose longest hanging part is
    /// `longest_hanging_m` (m): [`Self::segments`] or its default.
    pub fn segments_for(&self, longest_hanging_m: f64) -> u32 {
        match self.segments {
            Some(n) => n,
            None if self.mass_per_length_kg_m <= 0.0 => 1,
            None => {
                let n = (longest_hanging_m / DEFAULT_SEGMENT_LENGTH_M).ceil();
                if n.is_finite() {
                    (n as u32).clamp(MIN_DEFAULT_SEGMENTS, MAX_SEGMENTS)
                } else {
                    MIN_DEFAULT_SEGMENTS
                }
            }
        }
    }

    /// The distribution of a wire whose longest hanging part is
    /// `longest_hanging_m` (m) in water of density `water_density_kg_m3`:
    /// one segment (the massless wire) or [`Self::segments_for`] segments
    /// of equal length, with room for more nodes than the longest wire
    /// needs.
    pub fn line_spec(&self, longest_hanging_m: f64, water_density_kg_m3: f64) -> LineSpec {
        let n = self.segments_for(longest_hanging_m);
        if n <= 1 {
            return LineSpec::one_segment(water_density_kg_m3);
        }
        let nodes = n as usize - 1;
        LineSpec {
            mass_per_length_kg_m: self.mass_per_length_kg_m,
            hydro_diameter_m: self.diameter_m,
            drag_coefficient_normal: self.drag_coefficient_normal,
            drag_coefficient_tangential: self.drag_coefficient_tangential,
            added_mass_coefficient_normal: self.added_mass_coefficient_normal,
            segment_length_m: longest_hanging_m / f64::from(n),
            max_nodes: nodes + EXTRA_NODES.max((EXTRA_NODE_SHARE * nodes as f64).ceil() as usize),
            water_density_kg_m3,
            highest_mode_damping_ratio: HIGHEST_MODE_DAMPING_RATIO,
        }
    }

    /// Metallic cross-section `pi d^2 / 4`, m^2.
    pub fn area_m2(&self) -> f64 {
        core::f64::consts::PI * self.diameter_m * self.diameter_m / 4.0
    }

    /// Axial stiffness `E A / l` at the length at the surface, N/m (the
    /// thesis's 8.25e6 N/m, eq. 5.13).
    pub fn stiffness_at_surface_n_m(&self) -> f64 {
        self.e_pa * self.area_m2() / self.length_at_surface_m
    }

    /// The wire in this crate's terms. Loads not given are not checked (the
    /// largest finite load).
    pub fn spec(&self) -> WireSpec {
        WireSpec {
            diameter_m: self.diameter_m,
            youngs_modulus_pa: self.e_pa,
            fill_factor: 1.0,
            damping: if self.damping_ratio > 0.0 {
                WireDamping::Ratio(self.damping_ratio)
            } else {
                WireDamping::None
            },
            mbl_n: self.mbl_n.unwrap_or(f64::MAX),
            swl_n: self.swl_n.or(self.mbl_n).unwrap_or(f64::MAX),
        }
    }
}

impl WinchConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        let f = |name| field(at, name);
        Range::Pos(10.0).check(&f("drum_radius_m"), self.drum_radius_m)?;
        Range::Pos(1e8).check(&f("drum_inertia_kg_m2"), self.drum_inertia_kg_m2)?;
        Range::Pos(1e12).check(&f("kv"), self.kv)?;
        Range::Pos(1e6).check(&f("kp"), self.kp)?;
        Range::Pos(100.0).check_opt(&f("max_speed_m_s"), self.max_speed_m_s)?;
        Range::Pos(1000.0).check_opt(&f("max_accel_m_s2"), self.max_accel_m_s2)?;
        Range::Pos(1e9).check_opt(&f("max_torque_n_m"), self.max_torque_n_m)?;
        Range::Pos(1e10).check_opt(&f("max_power_w"), self.max_power_w)?;
        Ok(())
    }

    /// The drive limits (unlimited where not given).
    pub fn drive_limits(&self) -> DriveLimits {
        DriveLimits {
            max_speed_m_s: self.max_speed_m_s.unwrap_or(f64::INFINITY),
            max_accel_m_s2: self.max_accel_m_s2.unwrap_or(f64::INFINITY),
            max_torque_n_m: self.max_torque_n_m.unwrap_or(f64::INFINITY),
            max_power_w: self.max_power_w.unwrap_or(f64::INFINITY),
        }
    }

    /// The winch in this crate's terms, with `deck_wire_length_m` of wire
    /// between the drum and the crane-tip sheave.
    pub fn spec(&self, deck_wire_length_m: f64) -> WinchSpec {
        WinchSpec {
            drum: DrumSpec {
                radius_m: self.drum_radius_m,
                inertia_kg_m2: self.drum_inertia_kg_m2,
                capacity_m: DRUM_CAPACITY_M,
                min_payout_m: deck_wire_length_m.max(0.0) + MIN_PAYOUT_BEYOND_DECK_M,
            },
            limits: self.drive_limits(),
            speed_loop: SpeedLoop {
                kv_n_s_m: self.kv,
                kp_1_s: self.kp,
                load_feedforward: true,
            },
            deck_wire_length_m,
        }
    }
}

/// The wire, winch and payload of a lift: `hanging_length_at_surface_m` is
/// the distance from the crane-tip sheave to the payload's centre with the
/// payload's lowest point at the still water level and the vessel at rest,
/// m; the rest of `wire.length_at_surface_m` is the deck wire (drum to
/// sheave). Gravity `gravity_m_s2`.
pub fn lift_system(
    wire: &WireConfig,
    winch: &WinchConfig,
    payload_mass_kg: f64,
    hanging_length_at_surface_m: f64,
    gravity_m_s2: f64,
) -> Result<LiftSystem, Error> {
    let deck_wire_length_m = wire.length_at_surface_m - hanging_length_at_surface_m;
    if deck_wire_length_m.is_nan() || deck_wire_length_m < 0.0 {
        return Err(InvalidParameter::new(
            "wire.length_at_surface_m",
            wire.length_at_surface_m,
            format!(
                "shorter than the crane tip's height above the payload at the surface \
                 ({hanging_length_at_surface_m:.2} m): the wire must reach from the drum over the tip"
            ),
        )
        .into());
    }
    LiftSystem::new(
        wire.spec(),
        winch.spec(deck_wire_length_m),
        PayloadSpec {
            mass_kg: payload_mass_kg,
        },
    )?
    .with_gravity(gravity_m_s2)
}

/// The distributed wire of a lift ([`lift_system`]'s wire, winch and
/// payload) whose longest hanging wire is `longest_hanging_m` (m), in
/// water of density `water_density_kg_m3` (the current is added with
/// [`LineLift::with_current`]).
pub fn line_lift(
    lift: LiftSystem,
    wire: &WireConfig,
    longest_hanging_m: f64,
    water_density_kg_m3: f64,
) -> Result<LineLift, Error> {
    LineLift::new(lift, wire.line_spec(longest_hanging_m, water_density_kg_m3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_the_thesis_wire_and_winch() {
        let w = WireConfig::default();
        assert!((w.stiffness_at_surface_n_m() - 8.2467e6).abs() < 1e3);
        assert!(w.validate("wire").is_ok());
        assert!(WinchConfig::default().validate("winch").is_ok());
        assert_eq!(
            WinchConfig::default().drive_limits(),
            DriveLimits::unlimited()
        );
    }

    #[test]
    fn the_segment_count_follows_the_wire() {
        let w = WireConfig::default();
        assert_eq!(w.segments_for(1500.0), 1);
        assert!(!w.line_spec(1500.0, 1025.0).is_distributed());
        let heavy = WireConfig {
            mass_per_length_kg_m: 40.0,
            ..w
        };
        assert_eq!(heavy.segments_for(1500.0), 30);
        assert_eq!(heavy.segments_for(20.0), MIN_DEFAULT_SEGMENTS);
        let spec = heavy.line_spec(1500.0, 1025.0);
        assert_eq!(spec.segment_length_m, 50.0);
        assert!(spec.max_nodes >= 29 + 4);
        let e = WireConfig {
            segments: Some(10),
            ..w
        }
        .validate("wire")
        .unwrap_err();
        assert_eq!(e.name, "wire.segments");
        assert!(e.allowed.contains("wire.mass_per_length_kg_m"), "{e}");
        let e = WireConfig {
            segments: Some(0),
            ..heavy
        }
        .validate("wire")
        .unwrap_err();
        assert!(e.allowed.contains("[1, 1000]"), "{e}");
    }

    #[test]
    fn unknown_wire_keys_are_refused() {
        let e = toml::from_str::<WireConfig>("mass_per_length = 3.0").unwrap_err();
        assert!(e.to_string().contains("unknown field"), "{e}");
    }

    #[test]
    fn loads_are_consistent() {
        let w = WireConfig {
            mbl_n: Some(1e6),
            swl_n: Some(2e6),
            ..WireConfig::default()
        };
        let e = w.validate("wire").unwrap_err();
        assert_eq!(e.name, "wire.swl_n");
        assert!(e.allowed.contains("wire.mbl_n"), "{e}");
    }

    #[test]
    fn a_wire_too_short_for_the_tip_is_refused() {
        let e = lift_system(
            &WireConfig::default(),
            &WinchConfig::default(),
            21_000.0,
            80.0,
            9.80665,
        )
        .unwrap_err();
        assert!(e.to_string().contains("wire.length_at_surface_m"), "{e}");
    }
}
