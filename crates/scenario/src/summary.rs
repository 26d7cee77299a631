//! `summary.json`: the metrics, the timing, and the resolved scenario.

use serde::{Deserialize, Serialize};

use liftsim_core::lift::LiftModel;
use sim_runner::metrics::Metrics;
use wire_winch::{CompensatedLift, CompensatorMount};

use crate::Scenario;

/// The `summary.json` keys the issue requires (all present in [`Summary`]'s
/// serialisation; more are welcome).
pub const REQUIRED_SUMMARY_KEYS: [&str; 20] = [
    "max_wire_tension_n",
    "min_wire_tension_n",
    "std_wire_tension_n",
    "slack_events",
    "max_snap_load_n",
    "max_abs_hydro_force_n",
    "splash_zone_max_abs_hydro_force_n",
    "dnv_slack_sling_ok",
    "tip_heave_rms_m",
    "payload_residual_rms_m",
    "compensation_efficiency",
    "max_winch_speed_m_s",
    "max_winch_accel_m_s2",
    "max_winch_power_w",
    "saturation_events",
    "landing_relative_velocity_m_s",
    "sim_seconds",
    "wall_seconds",
    "realtime_factor",
    "scenario",
];

/// Everything `summary.json` holds. The metrics are flattened to the top
/// level (`max_wire_tension_n`, ...); `scenario` echoes the resolved input.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The metrics of the run.
    #[serde(flatten)]
    pub metrics: Metrics,
    /// Simulated time, s.
    pub sim_seconds: f64,
    /// Wall-clock time of the simulation loop, s.
    pub wall_seconds: f64,
    /// `sim_seconds / wall_seconds`.
    pub realtime_factor: f64,
    /// The compensator's linearised properties (absent without one).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub compensator: Option<CompensatorSummary>,
    /// The scenario with every default resolved.
    pub scenario: Scenario,
}

/// A compensator's properties at its balance point, for `summary.json`
/// and `liftsim check`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CompensatorSummary {
    /// Natural period of the payload in air on the gas spring linearised
    /// at the balance stroke, s (`null` for an active-only cylinder).
    #[serde(deserialize_with = "sim_runner::nan_as_null::read")]
    pub compensator_natural_period_s: f64,
    /// The same fully submerged, with the payload's heave added mass, s.
    #[serde(deserialize_with = "sim_runner::nan_as_null::read")]
    pub compensator_natural_period_submerged_s: f64,
    /// Gas pressure at the balance stroke, Pa.
    #[serde(deserialize_with = "sim_runner::nan_as_null::read")]
    pub compensator_balance_pressure_pa: f64,
    /// Gas pressure at zero stroke (the pre-charge), Pa.
    #[serde(deserialize_with = "sim_runner::nan_as_null::read")]
    pub compensator_precharge_pa: f64,
    /// Static stroke under the weight in air, m.
    #[serde(deserialize_with = "sim_runner::nan_as_null::read")]
    pub compensator_static_stroke_in_air_m: f64,
    /// Static stroke under the submerged weight before re-balancing, m:
    /// the splash zone shifts it by `(W_air - W_sub) / k`.
    #[serde(deserialize_with = "sim_runner::nan_as_null::read")]
    pub compensator_static_stroke_submerged_m: f64,
}

impl CompensatorSummary {
    /// The properties of `lift` for the payload of `s`.
    pub fn of(lift: &CompensatedLift, s: &Scenario) -> Self {
        let g = lift.gravity_m_s2();
        let added_kg = s
            .payload
            .hydro_model(g)
            .map_or(0.0, |h| h.coefficients().added_mass_full_kg[2]);
        let moving_n = match lift.config().mount {
            CompensatorMount::InLine => 0.0,
            CompensatorMount::Crown => lift.config().moving_mass_kg * g,
        };
        Self {
            compensator_natural_period_s: lift.natural_period_s(0.0),
            compensator_natural_period_submerged_s: lift.natural_period_s(added_kg),
            compensator_balance_pressure_pa: lift.balance_pressure_pa(),
            compensator_precharge_pa: lift.gas().precharge_pa(),
            compensator_static_stroke_in_air_m: lift
                .static_stroke_m(s.payload.weight_in_air_n(g) + moving_n),
            compensator_static_stroke_submerged_m: lift
                .static_stroke_m(s.payload.submerged_weight_n(g) + moving_n),
        }
    }
}

impl Summary {
    /// Bundles the parts; the realtime factor uses a wall time of at least
    /// 1 ns.
    pub fn new(metrics: Metrics, sim_seconds: f64, wall_seconds: f64, scenario: Scenario) -> Self {
        Self {
            metrics,
            sim_seconds,
            wall_seconds,
            realtime_factor: sim_seconds / wall_seconds.max(1e-9),
            compensator: None,
            scenario,
        }
    }

    /// Pretty JSON (non-finite numbers become `null`).
    pub fn to_json(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }
}
