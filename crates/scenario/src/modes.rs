//! The natural periods of a scenario's crane-wire-payload system at chosen
//! wire lengths (`liftsim modes`): the scenario's wire, with the segment
//! count `[wire]` gives it for that length, hanging below the crane tip at
//! rest with the payload fully submerged (its mass plus its heave added
//! mass, its buoyancy), linearised by `wire_winch::line::modes`.
//!
//! With a `[compensator]` the load path holds it too: its moving mass and
//! its stiffness linearised at its static stroke, with the gas as it is at
//! depth (`wire_winch::Cylinder::stiffness_n_m`), in series with the wire:
//! crown-mounted, between the wire's top and the crane tip
//! (`wire_winch::CompensatedLine::modes`, or
//! `wire_winch::CompensatedLift::modes` on the one-segment wire);
//! in-line, between the one-segment wire and the payload. The hanging
//! length is then the wire's below the sheave or above the hook.
//!
//! The depth at which the first vertical period meets the sea's peak
//! period is the shallowest crossing: the hanging length from 1 m to the
//! sea's depth (or [`MAX_LENGTH_M`]) scanned at [`SCAN_POINTS`] lengths,
//! and the first interval where the first period passes the peak period
//! bisected. Without a compensator the first period grows with the
//! length and there is at most one crossing. With one it need not: the
//! gas sized for the wire's weight at depth sits on its lower stop in
//! shallow water (the stop stiff, the period the wire's) and lifts off
//! where the wire's weight reaches its pre-charge, so that the period
//! jumps over the peak period there, and then falls as the gas is
//! compressed further. A jump, where the period is discontinuous in the
//! length, is no crossing: the scan goes on past it.

use liftsim_core::InvalidParameter;
use liftsim_core::consts::STANDARD_GRAVITY_M_S2 as G_M_S2;
use serde::Serialize;
use sim_runner::Error;
use wire_winch::ModeInput;

use crate::Scenario;
use crate::build::{compensated_lift, compensated_line, lift_system, tip_body};

/// The longest hanging wire `liftsim modes` takes, m.
pub const MAX_LENGTH_M: f64 = 1.0e4;

/// Default lengths of `liftsim modes`, m.
pub const DEFAULT_LENGTHS_M: [f64; 5] = [100.0, 500.0, 1000.0, 2000.0, 3000.0];

/// Bisection steps for the resonant length (an interval of the scan to
/// below a micrometre).
const BISECTION_STEPS: usize = 40;

/// Lengths of the scan for the resonant length, evenly spaced from 1 m to
/// the sea's depth.
pub const SCAN_POINTS: usize = 64;

/// A bisected interval whose first periods still differ by more than this
/// fraction of the peak period holds a jump, not a crossing.
const JUMP_FRACTION: f64 = 1e-3;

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
    /// The compensator's static stroke at rest, m (absent without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensator_stroke_m: Option<f64>,
    /// The compensator's linearised stiffness there, N/m, in series with
    /// the wire (absent without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensator_stiffness_n_m: Option<f64>,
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

/// The modes of scenario `s` at the hanging lengths `lengths_m` (m). A
/// payload no heavier than the water it displaces would float, not hang,
/// fully submerged: an error naming `payload.mass_kg`.
pub fn modes(s: &Scenario, lengths_m: &[f64]) -> Result<ModesReport, Error> {
    check_lengths(lengths_m)?;
    let tip = tip_body(s)?;
    let lift = lift_system(s, &tip)?;
    let hydro = s.payload.hydro_model(G_M_S2)?;
    let added = hydro.coefficients().added_mass_full_kg;
    let rho = s.payload.water_density_kg_m3;
    let displaced_kg = rho * s.payload.volume_m3();
    if s.payload.mass_kg <= displaced_kg {
        return Err(InvalidParameter::new(
            "payload.mass_kg",
            s.payload.mass_kg,
            format!(
                "must be more than the {displaced_kg:.0} kg of water the payload displaces \
                 ({:.2} m^3): liftsim modes hangs it fully submerged, where this one would float",
                s.payload.volume_m3()
            ),
        )
        .into());
    }
    let input = |l: f64| ModeInput {
        hanging_length_m: l,
        tip_z_m: tip.position_m.z(),
        added_mass_vertical_kg: added[2],
        added_mass_horizontal_kg: 0.5 * (added[0] + added[1]),
        static_force_z_n: -rho * G_M_S2 * s.payload.volume_m3(),
    };
    let at = |l: f64| -> Result<LengthModes, Error> {
        let line = wire_winch::line_lift(lift, &s.wire, l, rho)?;
        let m = if !line.spec().is_distributed()
            && let Some(c) = compensated_lift(s, lift)?
        {
            c.modes(&input(l))?
        } else if let Some(c) = compensated_line(s, line.clone())? {
            c.modes(&input(l))?
        } else {
            line.modes(&input(l))?
        };
        Ok(LengthModes {
            length_m: l,
            segments: m.nodes + 1,
            payload_depth_m: m.payload_depth_m,
            top_tension_n: m.top_tension_n,
            vertical_periods_s: m.vertical_periods_s,
            pendulum_periods_s: m.pendulum_periods_s,
            compensator_stroke_m: m.compensator_stroke_m,
            compensator_stiffness_n_m: m.compensator_stiffness_n_m,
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
    let resonant_length_m = resonant_length(1.0, hi, tp, first)?;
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

/// The shallowest length in `[lo_m, hi_m]` at which `first(l)` (the first
/// vertical period, s) crosses `tp_s` continuously (module
/// documentation), m; `None` if none does.
fn resonant_length(
    lo_m: f64,
    hi_m: f64,
    tp_s: f64,
    first: impl Fn(f64) -> Result<f64, Error>,
) -> Result<Option<f64>, Error> {
    if hi_m <= lo_m {
        return Ok(None);
    }
    let step = (hi_m - lo_m) / (SCAN_POINTS - 1) as f64;
    let length = |i: usize| {
        if i + 1 == SCAN_POINTS {
            hi_m
        } else {
            lo_m + i as f64 * step
        }
    };
    let mut prev = (lo_m, first(lo_m)?);
    for i in 1..SCAN_POINTS {
        let next = (length(i), first(length(i))?);
        if (prev.1 - tp_s) * (next.1 - tp_s) <= 0.0 {
            let (mut a, mut b) = (prev, next);
            for _ in 0..BISECTION_STEPS {
                let l = 0.5 * (a.0 + b.0);
                let m = (l, first(l)?);
                if (a.1 - tp_s) * (m.1 - tp_s) <= 0.0 {
                    b = m;
                } else {
                    a = m;
                }
            }
            if (a.1 - b.1).abs() <= JUMP_FRACTION * tp_s {
                return Ok(Some(0.5 * (a.0 + b.0)));
            }
        }
        prev = next;
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_resonant_length_is_the_first_continuous_crossing() {
        let tp = 8.0;
        // A period growing with the length crosses once.
        let rising = |l: f64| Ok(2.0 * l.sqrt() / 10.0);
        let l = resonant_length(1.0, 5000.0, tp, rising).unwrap().unwrap();
        assert!((l - 1600.0).abs() < 1e-6, "{l}");
        // A jump over Tp (a stop let go of) and nothing after it: none.
        let jump = |l: f64| Ok(if l < 437.0 { 3.0 } else { 22.0 - l / 1000.0 });
        assert_eq!(resonant_length(1.0, 1500.0, tp, jump).unwrap(), None);
        // A jump, then a crossing on the way down: the crossing.
        let down = |l: f64| Ok(if l < 437.0 { 3.0 } else { 22.0 - l / 100.0 });
        let l = resonant_length(1.0, 3000.0, tp, down).unwrap().unwrap();
        assert!((l - 1400.0).abs() < 1e-6, "{l}");
        // Never reaching Tp: none.
        assert_eq!(resonant_length(1.0, 3000.0, tp, |_| Ok(5.0)).unwrap(), None);
    }
}
