//! The natural periods of a scenario's crane-wire-payload system at chosen
//! wire lengths (`liftsim modes`): the scenario's wire, with the segment
//! count `[wire]` gives it for that length, hanging below the crane tip at
//! rest with the payload fully submerged (its mass plus its heave added
//! mass, its buoyancy), linearised by `wire_winch::line::modes`.
//!
//! The depth at which the first vertical period meets the sea's peak
//! period is found by bisection on the hanging length (the first period
//! grows with it) between 1 m and the sea's depth (or
//! [`MAX_LENGTH_M`]).

use liftsim_core::InvalidParameter;
use liftsim_core::consts::STANDARD_GRAVITY_M_S2 as G_M_S2;
use serde::Serialize;
use sim_runner::Error;
use wire_winch::ModeInput;

use crate::Scenario;
use crate::build::{lift_system, tip_body};

/// The longest hanging wire `liftsim modes` takes, m.
pub const MAX_LENGTH_M: f64 = 1.0e4;

/// Default lengths of `liftsim modes`, m.
pub const DEFAULT_LENGTHS_M: [f64; 5] = [100.0, 500.0, 1000.0, 2000.0, 3000.0];

/// Bisection steps for the resonant length (1 m to 1e4 m to below a
/// millimetre).
const BISECTION_STEPS: usize = 40;

/// The modes at one length.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LengthModes {
    /// Hanging (unstretched) wire from the crane tip to the payload, m.
    pub length_m: f64,
    /// Segments of the wire at this length.
    pub segments: usize,
    /// Depth of the payload's centre at rest, m (positive down).
    pub payload_depth_m: f64,
    /// Static tension at the crane tip, N.
    pub top_tension_n: f64,
    /// Vertical (axial) natural periods, s, longest first.
    pub vertical_periods_s: Vec<f64>,
    /// Pendulum natural periods, s, longest first.
    pub pendulum_periods_s: Vec<f64>,
}

/// What `liftsim modes` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesReport {
    /// The wire's axial stiffness `E A`, N.
    pub ea_n: f64,
    /// The wire's mass per length in air, kg/m.
    pub mass_per_length_kg_m: f64,
    /// The payload's mass, kg.
    pub payload_mass_kg: f64,
    /// The payload's heave added mass fully submerged, kg.
    pub payload_added_mass_kg: f64,
    /// The sea's peak period, s.
    pub peak_period_s: f64,
    /// The modes at each length asked for.
    pub modes: Vec<LengthModes>,
    /// The hanging length at which the first vertical period equals the
    /// peak period, m (`None` if not between 1 m and the sea's depth or
    /// [`MAX_LENGTH_M`]).
    pub resonant_length_m: Option<f64>,
    /// The payload's depth at that length, m (positive down).
    pub resonant_depth_m: Option<f64>,
}

/// Checks lengths asked for, naming `--lengths-m`.
pub fn check_lengths(lengths_m: &[f64]) -> Result<(), InvalidParameter> {
    if lengths_m.is_empty() {
        return Err(InvalidParameter::new(
            "lengths_m",
            "[]",
            "at least one length, m",
        ));
    }
    for &l in lengths_m {
        liftsim_core::check::Range::Pos(MAX_LENGTH_M).check("lengths_m", l)?;
    }
    Ok(())
}

/// The modes of scenario `s` at the hanging lengths `lengths_m` (m).
pub fn modes(s: &Scenario, lengths_m: &[f64]) -> Result<ModesReport, Error> {
    check_lengths(lengths_m)?;
    let tip = tip_body(s)?;
    let lift = lift_system(s, &tip)?;
    let hydro = s.payload.hydro_model(G_M_S2)?;
    let added = hydro.coefficients().added_mass_full_kg;
    let rho = s.payload.water_density_kg_m3;
    let input = |l: f64| ModeInput {
        hanging_length_m: l,
        tip_z_m: tip.position_m.z(),
        added_mass_vertical_kg: added[2],
        added_mass_horizontal_kg: 0.5 * (added[0] + added[1]),
        static_force_z_n: -rho * G_M_S2 * s.payload.volume_m3(),
    };
    let at = |l: f64| -> Result<LengthModes, Error> {
        let line = wire_winch::line_lift(lift, &s.wire, l, rho)?;
        let m = line.modes(&input(l))?;
        Ok(LengthModes {
            length_m: l,
            segments: m.nodes + 1,
            payload_depth_m: m.payload_depth_m,
            top_tension_n: m.top_tension_n,
            vertical_periods_s: m.vertical_periods_s,
            pendulum_periods_s: m.pendulum_periods_s,
        })
    };
    let modes = lengths_m.iter().map(|&l| at(l)).collect::<Result<_, _>>()?;
    let tp = s.sea.peak_period_s();
    let first = |l: f64| -> Result<f64, Error> {
        Ok(at(l)?
            .vertical_periods_s
            .first()
            .copied()
            .unwrap_or(f64::NAN))
    };
    let hi = s.sea.depth_m.unwrap_or(MAX_LENGTH_M).min(MAX_LENGTH_M);
    let (mut a, mut b) = (1.0, hi);
    let resonant_length_m = if first(a)? <= tp && first(b)? >= tp {
        for _ in 0..BISECTION_STEPS {
            let m = 0.5 * (a + b);
            if first(m)? < tp {
                a = m;
            } else {
                b = m;
            }
        }
        Some(0.5 * (a + b))
    } else {
        None
    };
    let resonant_depth_m = match resonant_length_m {
        Some(l) => Some(at(l)?.payload_depth_m),
        None => None,
    };
    Ok(ModesReport {
        ea_n: lift.wire().ea_n(),
        mass_per_length_kg_m: s.wire.mass_per_length_kg_m,
        payload_mass_kg: s.payload.mass_kg,
        payload_added_mass_kg: added[2],
        peak_period_s: tp,
        modes,
        resonant_length_m,
        resonant_depth_m,
    })
}
