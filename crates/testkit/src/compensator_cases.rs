//! The compensator figures of docs/control.md ("Passive, active and
//! hybrid"), shared by `tests/it/compensator_figures.rs` and
//! `examples/compensator_figures.rs`:
//!
//! * the thesis sea states SS3-SS6 lowered with no compensation, active
//!   (winch) heave compensation, the passive compensator of `passive-ss5`
//!   and the hybrid of `hybrid-ss5` (and its active-only variant), each
//!   held at 20 m to 300 s;
//! * the passive compensator's efficiency against the period of a regular
//!   wave, the payload held in air, beside the damped sprung mass's
//!   closed form.

use std::f64::consts::PI;
use std::path::Path;

use liftsim_scenario::{RunResult, Scenario, parse_scenario, run_scenario};
use nalgebra::{DMatrix, DVector};
use sim_runner::Sample;

use crate::control_harness::{scenario, std};

/// Start of the hold at 20 m, s (the lowering ends at 85.5 s; the
/// compensators settle by then).
pub const HOLD_FROM_S: f64 = 120.0;

/// What compensates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Compensation {
    /// Nothing: the winch pays out the plan.
    None,
    /// The winch compensates (`control.mode = "heave"`).
    ActiveWinch,
    /// The passive compensator of `passive-ss5`.
    Passive,
    /// The hybrid of `hybrid-ss5`.
    Hybrid,
    /// `hybrid-ss5`'s cylinder without its gas (active only).
    ActiveCylinder,
}

impl Compensation {
    /// Every case, in table order.
    pub const ALL: [Self; 5] = [
        Self::None,
        Self::ActiveWinch,
        Self::Passive,
        Self::Hybrid,
        Self::ActiveCylinder,
    ];

    /// Its name in the tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::ActiveWinch => "active (winch)",
            Self::Passive => "passive",
            Self::Hybrid => "hybrid",
            Self::ActiveCylinder => "active cylinder",
        }
    }
}

/// Thesis sea state `ss` (3..=6) lowered with `c`, held to 300 s.
pub fn sea_state_case(ss: u8, c: Compensation) -> Scenario {
    let sea = scenario(&format!("thesis-ss{ss}"), &[]).sea;
    let sea_sets = [
        format!("sea.hs_m={}", sea.hs_m.unwrap_or(f64::NAN)),
        format!("sea.wp_rad_s={}", sea.peak_omega_rad_s()),
        format!("sea.seed={}", sea.seed),
    ];
    let mut sets: Vec<&str> = sea_sets.iter().map(String::as_str).collect();
    let base = match c {
        Compensation::None => "thesis-ss5",
        Compensation::ActiveWinch => {
            sets.extend(["control.mode=\"heave\"", "control.feedforward=\"velocity\""]);
            "thesis-ss5"
        }
        Compensation::Passive => "passive-ss5",
        Compensation::Hybrid => "hybrid-ss5",
        Compensation::ActiveCylinder => {
            sets.push("compensator.active.gas=false");
            "hybrid-ss5"
        }
    };
    sets.push("simulation.duration_s=300.0");
    scenario(base, &sets)
}

/// One row of the sea-state table.
#[derive(Clone, Debug)]
pub struct SeaStateRow {
    /// Sea state, 3..=6.
    pub ss: u8,
    /// What compensates.
    pub compensation: Compensation,
    /// Crane tip heave in the hold, m (std).
    pub tip_heave_m: f64,
    /// Payload heave in the hold, m (std of its elevation).
    pub payload_heave_m: f64,
    /// `1 - payload / tip` in the hold.
    pub efficiency: f64,
    /// Largest less smallest wire tension over the run, N.
    pub tension_range_n: f64,
    /// Slack events and the largest snap load, N.
    pub slack_events: u64,
    /// Largest snap load, N (0 without slack).
    pub max_snap_n: f64,
    /// Largest |winch power|, W.
    pub max_winch_power_w: f64,
    /// Largest |active cylinder power|, W (0 without one).
    pub max_active_power_w: f64,
    /// Active cylinder energy, J (0 without one).
    pub active_energy_j: f64,
    /// End-stop hits of the compensator (0 without one).
    pub end_stop_hits: u64,
}

/// Runs `s` (panics on error: the cases are bundled files).
pub fn run(s: &Scenario) -> RunResult {
    run_scenario(s, &mut |_| {}).expect("the run completes")
}

/// Std of `f` over the samples from [`HOLD_FROM_S`].
pub fn hold_std(samples: &[Sample], f: fn(&Sample) -> f64) -> f64 {
    let v: Vec<f64> = samples
        .iter()
        .filter(|s| s.t_s >= HOLD_FROM_S)
        .map(f)
        .collect();
    std(&v)
}

/// The row of sea state `ss` with `c`.
pub fn sea_state_row(ss: u8, c: Compensation) -> SeaStateRow {
    let r = run(&sea_state_case(ss, c));
    let m = &r.summary.metrics;
    let tip = hold_std(r.samples(), |s| s.tip_z_up_m);
    let payload = hold_std(r.samples(), |s| s.payload_z_up_m);
    let comp = m.compensator.as_ref();
    SeaStateRow {
        ss,
        compensation: c,
        tip_heave_m: tip,
        payload_heave_m: payload,
        efficiency: 1.0 - payload / tip,
        tension_range_n: m.max_wire_tension_n - m.min_wire_tension_n,
        slack_events: m.slack_events,
        max_snap_n: m.max_snap_load_n.unwrap_or(0.0),
        max_winch_power_w: m.max_winch_power_w,
        max_active_power_w: comp
            .and_then(|c| c.compensator_max_active_power_w)
            .unwrap_or(0.0),
        active_energy_j: comp
            .and_then(|c| c.compensator_active_energy_j)
            .unwrap_or(0.0),
        end_stop_hits: comp.map_or(0, |c| c.compensator_end_stop_hits),
    }
}

/// Natural period of the in-air passive compensator of the period sweep, s.
pub const SWEEP_T0_S: f64 = 15.0;
/// Its damping ratio (laminar damping).
pub const SWEEP_ZETA: f64 = 0.1;

/// The sweep's scenario at wave period `t_s`: the thesis sphere held in
/// air 5 m above a regular wave of 0.2 m amplitude, on an in-line
/// compensator balanced for its weight in air with natural period
/// [`SWEEP_T0_S`] and laminar damping [`SWEEP_ZETA`] (no orifice, no
/// friction), for 12 natural periods.
pub fn period_case(t_s: f64) -> Scenario {
    let m = 21_000.0_f64;
    let g = liftsim_core::consts::STANDARD_GRAVITY_M_S2;
    let (a, n, stroke) = (0.05_f64, 1.4, 5.0);
    let k = m * (2.0 * PI / SWEEP_T0_S).powi(2);
    let v_b = n * m * g * a / k;
    let c = 2.0 * SWEEP_ZETA * (k * m).sqrt();
    let vessel = liftsim_scenario::data_dir().join("vessels/construction_vessel.json");
    let text = format!(
        r#"
description = "passive compensator, regular wave {t_s} s"
[simulation]
duration_s = {duration}
dt_s = 0.005
output_interval_s = 0.05
[sea]
kind = "regular"
amplitude_m = 0.2
omega_rad_s = {omega}
heading_deg = 225.0
[vessel]
rao_file = "{vessel}"
[payload]
mass_kg = {m}
[operation]
initial_clearance_m = 5.0
[[operation.phases]]
kind = "hold"
duration_s = {duration}
[compensator]
piston_area_m2 = {a}
stroke_m = {stroke}
gas_volume_m3 = {v0}
polytropic_exponent = {n}
laminar_damping_n_s_m = {c}
moving_mass_kg = 2000.0
"#,
        duration = 12.0 * SWEEP_T0_S,
        omega = 2.0 * PI / t_s,
        vessel = vessel.display(),
        v0 = v_b + a * 0.5 * stroke,
    );
    parse_scenario(&text, Path::new("period-sweep.toml"), &[]).expect("a valid sweep case")
}

/// Amplitude of `z` at angular frequency `omega` (least squares on sine,
/// cosine and a constant) over `(t, z)`.
pub fn amplitude_at(points: &[(f64, f64)], omega_rad_s: f64) -> f64 {
    let a = DMatrix::from_fn(points.len(), 3, |i, j| {
        let t = points[i].0;
        match j {
            0 => (omega_rad_s * t).sin(),
            1 => (omega_rad_s * t).cos(),
            _ => 1.0,
        }
    });
    let b = DVector::from_iterator(points.len(), points.iter().map(|p| p.1));
    let x = a.svd(true, true).solve(&b, 1e-12).expect("least squares");
    x[0].hypot(x[1])
}

/// The damped sprung mass's transmissibility at `omega / omega0 = r`:
/// `sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2))`.
pub fn transmissibility(r: f64, zeta: f64) -> f64 {
    let c2 = (2.0 * zeta * r).powi(2);
    ((1.0 + c2) / ((1.0 - r * r).powi(2) + c2)).sqrt()
}

/// One point of the period sweep: `(period_s, simulated efficiency,
/// closed-form efficiency)`, efficiency = 1 - payload amplitude / tip
/// amplitude, over the last 4 natural periods.
pub fn period_point(t_s: f64) -> (f64, f64, f64) {
    let r = run(&period_case(t_s));
    let t_from = 8.0 * SWEEP_T0_S;
    let pts = |f: fn(&Sample) -> f64| -> Vec<(f64, f64)> {
        r.samples()
            .iter()
            .filter(|s| s.t_s >= t_from)
            .map(|s| (s.t_s, f(s)))
            .collect()
    };
    let w = 2.0 * PI / t_s;
    let tip = amplitude_at(&pts(|s| s.tip_z_up_m), w);
    let payload = amplitude_at(&pts(|s| s.payload_z_up_m), w);
    let closed = 1.0 - transmissibility(SWEEP_T0_S / t_s, SWEEP_ZETA);
    (t_s, 1.0 - payload / tip, closed)
}

/// The sweep's wave periods, s.
pub const SWEEP_PERIODS_S: [f64; 15] = [
    5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0, 20.0,
];
