//! [`Sample`]: one row of `timeseries.csv`, the state of a run at one
//! instant. Field names are the CSV column names.

use liftsim_core::lift::CompensatorOutputs;
use serde::Serialize;

/// The recorded state at one instant. Vertical positions are elevations
/// above the still water level (positive up); `NaN` marks a quantity that
/// does not apply (e.g. deck columns without a second vessel).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Wave elevation at the NED origin (the vessel's mean position), m, up.
    pub wave_at_origin_up_m: f64,
    /// Wave elevation at the payload's horizontal position, m, up.
    pub wave_at_payload_up_m: f64,
    /// Crane tip (sheave) elevation, m, up.
    pub tip_z_up_m: f64,
    /// Payload centre elevation, m, up.
    pub payload_z_up_m: f64,
    /// From the payload's lowest point to the water surface above or below
    /// it, m: positive when clear of the water (the thesis's z_w).
    pub payload_to_surface_m: f64,
    /// The operator's reference for `payload_to_surface_m`, m (the thesis's
    /// z*_w; for `none` / heave modes: the reference clearance above the
    /// still water level).
    pub reference_payload_to_surface_m: f64,
    /// Wire tension at the payload, N (0 when slack).
    pub wire_tension_n: f64,
    /// Total hydrodynamic force on the payload (buoyancy, added mass, drag,
    /// slamming), vertical component, N, up.
    pub hydro_force_up_n: f64,
    /// Wire paid out from the drum since t = 0, m.
    pub winch_payout_m: f64,
    /// Pay-out speed, m/s (positive paying out, i.e. lowering).
    pub winch_speed_m_s: f64,
    /// Swing angle of the wire from the vertical, rad.
    pub swing_angle_rad: f64,
    /// Crane tip vertical velocity, m/s, up.
    pub tip_vz_up_m_s: f64,
    /// Payload vertical velocity, m/s, up.
    pub payload_vz_up_m_s: f64,
    /// Pay-out acceleration, m/s^2 (positive increasing pay-out speed).
    pub winch_accel_m_s2: f64,
    /// Motor torque on the drum, N m (positive paying out).
    pub winch_torque_n_m: f64,
    /// Mechanical power delivered by the motor, W (negative = regenerating).
    pub winch_power_w: f64,
    /// Wave-synchronisation weight alpha(z) kappa(z) of eq. 4.8 in [0, 1]:
    /// 1 = pure wave synchronisation, 0 = pure heave compensation (0 for
    /// modes that do not blend; 1 for `wave-sync`).
    pub control_alpha: f64,
    /// Whether any winch limit (speed, acceleration, torque, power) is active.
    pub winch_saturated: bool,
    /// From the payload's lowest point to the second vessel's landing
    /// point, m (positive above it; `NaN` without a second vessel).
    pub payload_to_deck_m: f64,
    /// Vertical velocity of the landing point, m/s, up (`NaN` without a
    /// second vessel).
    pub deck_vz_up_m_s: f64,
    /// Stroke of the compensator in the load path (its extension under
    /// load), m: outside `[0, stroke]` on an end stop (`NaN` without one).
    pub compensator_stroke_m: f64,
    /// Its gas pressure, Pa (`NaN` without one).
    pub compensator_gas_pressure_pa: f64,
    /// The force it transmits, N, positive in tension (`NaN` without one).
    pub compensator_force_n: f64,
    /// Power taken by its damping, friction and end stops, W, >= 0 (`NaN`
    /// without one).
    pub compensator_dissipated_power_w: f64,
    /// Power of a hybrid's active cylinder, W, positive delivered to the
    /// load (`NaN` without an active cylinder).
    pub compensator_active_power_w: f64,
    /// From the payload's lowest point down to the seabed, m (negative:
    /// pressed into the soil; `NaN` without a seabed).
    pub payload_to_seabed_m: f64,
    /// The seabed's vertical force on the payload, N, up (`NaN` without a
    /// seabed).
    pub seabed_force_up_n: f64,
    /// Wire tension at the crane tip, N (`NaN` for the massless wire,
    /// whose tension is the same along it).
    pub wire_top_tension_n: f64,
}

/// The columns of parts a run may not have (a second vessel, a
/// compensator, a seabed, a wire with mass): `NaN` without the part, and
/// left out of `timeseries.csv` when `NaN` throughout.
pub const OPTIONAL_COLUMNS: [&str; 10] = [
    "payload_to_deck_m",
    "deck_vz_up_m_s",
    "compensator_stroke_m",
    "compensator_gas_pressure_pa",
    "compensator_force_n",
    "compensator_dissipated_power_w",
    "compensator_active_power_w",
    "payload_to_seabed_m",
    "seabed_force_up_n",
    "wire_top_tension_n",
];

impl Sample {
    /// The values of the optional columns, in the order of
    /// [`OPTIONAL_COLUMNS`].
    pub fn optional_values(&self) -> [f64; OPTIONAL_COLUMNS.len()] {
        [
            self.payload_to_deck_m,
            self.deck_vz_up_m_s,
            self.compensator_stroke_m,
            self.compensator_gas_pressure_pa,
            self.compensator_force_n,
            self.compensator_dissipated_power_w,
            self.compensator_active_power_w,
            self.payload_to_seabed_m,
            self.seabed_force_up_n,
            self.wire_top_tension_n,
        ]
    }

    /// A sample with only the compensator columns set from `c` (`NaN`
    /// without a compensator; the active power `NaN` when it is passive),
    /// the rest as [`Sample::default`].
    pub fn compensator_columns(c: Option<&CompensatorOutputs>) -> Self {
        match c {
            Some(c) => Self {
                compensator_stroke_m: c.stroke_m,
                compensator_gas_pressure_pa: c.gas_pressure_pa,
                compensator_force_n: c.force_n,
                compensator_dissipated_power_w: c.dissipated_power_w,
                compensator_active_power_w: if c.active { c.active_power_w } else { f64::NAN },
                ..Self::default()
            },
            None => Self::default(),
        }
    }
}

impl Default for Sample {
    /// All zeros, except the optional columns ([`OPTIONAL_COLUMNS`]),
    /// which are `NaN` (no deck, no compensator).
    fn default() -> Self {
        Self {
            t_s: 0.0,
            wave_at_origin_up_m: 0.0,
            wave_at_payload_up_m: 0.0,
            tip_z_up_m: 0.0,
            payload_z_up_m: 0.0,
            payload_to_surface_m: 0.0,
            reference_payload_to_surface_m: 0.0,
            wire_tension_n: 0.0,
            hydro_force_up_n: 0.0,
            winch_payout_m: 0.0,
            winch_speed_m_s: 0.0,
            swing_angle_rad: 0.0,
            tip_vz_up_m_s: 0.0,
            payload_vz_up_m_s: 0.0,
            winch_accel_m_s2: 0.0,
            winch_torque_n_m: 0.0,
            winch_power_w: 0.0,
            control_alpha: 0.0,
            winch_saturated: false,
            payload_to_deck_m: f64::NAN,
            deck_vz_up_m_s: f64::NAN,
            compensator_stroke_m: f64::NAN,
            compensator_gas_pressure_pa: f64::NAN,
            compensator_force_n: f64::NAN,
            compensator_dissipated_power_w: f64::NAN,
            compensator_active_power_w: f64::NAN,
            payload_to_seabed_m: f64::NAN,
            seabed_force_up_n: f64::NAN,
            wire_top_tension_n: f64::NAN,
        }
    }
}

/// The CSV columns the issue requires, in order (all present in [`Sample`]).
pub const REQUIRED_COLUMNS: [&str; 12] = [
    "t_s",
    "wave_at_origin_up_m",
    "wave_at_payload_up_m",
    "tip_z_up_m",
    "payload_z_up_m",
    "payload_to_surface_m",
    "reference_payload_to_surface_m",
    "wire_tension_n",
    "hydro_force_up_n",
    "winch_payout_m",
    "winch_speed_m_s",
    "swing_angle_rad",
];
