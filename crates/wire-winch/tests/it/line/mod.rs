//! The distributed (lumped-mass) wire against closed forms and
//! independent solutions: the elastic rod with an end mass (modes and
//! forced response), convergence with the segment count, the static
//! tension profile, the one-segment wire as its N = 1 case, payout and
//! haul-in through node changes, the steady state in a current, the
//! terminal speed of a slack payload and the energy balance.

mod current;
mod dynamics;
mod modes;
mod payout;
mod statics;

use liftsim_core::lift::{LiftInput, LiftModel, WinchCommand};
use liftsim_core::ode::{Rk4, Stage};
use liftsim_core::{Ned, Vec3};
use wire_winch::{
    DriveLimits, LiftSystem, LineLift, LineSpec, LineState, PayloadSpec, SpeedLoop, WinchSpec,
    WireDamping, WireSpec,
};

pub const G: f64 = 9.80665;
pub const RHO: f64 = 1025.0;
/// The reference rod: E A = 3e8 N, m = 25 kg/m, M_eff = 100 t.
pub const EA_N: f64 = 3.0e8;
pub const MU_KG_M: f64 = 25.0;
pub const M_KG: f64 = 1.0e5;
pub const D_M: f64 = 0.06;

/// A wire of axial stiffness `ea_n` on a diameter of `D_M`, undamped.
pub fn wire(ea_n: f64) -> WireSpec {
    let area = std::f64::consts::PI * D_M * D_M / 4.0;
    WireSpec {
        diameter_m: D_M,
        youngs_modulus_pa: ea_n / area,
        fill_factor: 1.0,
        damping: WireDamping::None,
        mbl_n: 1e9,
        swl_n: 1e9,
    }
}

/// A winch with no deck wire (the sheave is the drum), a large drum, an
/// unlimited drive with a 10 rad/s speed loop.
pub fn winch() -> WinchSpec {
    let mut w = WinchSpec::thesis();
    w.drum.capacity_m = 1.0e5;
    w.limits = DriveLimits::unlimited();
    w.speed_loop = SpeedLoop::with_bandwidth(10.0, w.drum.reduced_mass_kg(), 1.0);
    w
}

/// The line spec of the rod tests: segments of `segment_m`, room for
/// `max_nodes`, no drag, no added mass.
pub fn rod_spec(segment_m: f64, max_nodes: usize) -> LineSpec {
    LineSpec {
        mass_per_length_kg_m: MU_KG_M,
        hydro_diameter_m: D_M,
        drag_coefficient_normal: 0.0,
        drag_coefficient_tangential: 0.0,
        added_mass_coefficient_normal: 0.0,
        segment_length_m: segment_m,
        max_nodes,
        water_density_kg_m3: RHO,
        highest_mode_damping_ratio: 1.0,
    }
}

/// The reference rod with the end mass `M_KG` on segments of `segment_m`.
pub fn rod(segment_m: f64, max_nodes: usize) -> LineLift {
    let sys = LiftSystem::new(wire(EA_N), winch(), PayloadSpec { mass_kg: M_KG })
        .unwrap()
        .with_gravity(G)
        .unwrap();
    LineLift::new(sys, rod_spec(segment_m, max_nodes)).unwrap()
}

/// The roots `kL` of `kL tan kL = r` (the elastic rod with an end mass),
/// the first `count`, by bisection on each branch `(j pi, j pi + pi/2)`.
pub fn rod_roots(r: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|j| {
            let (mut a, mut b) = (
                j as f64 * std::f64::consts::PI + 1e-12,
                j as f64 * std::f64::consts::PI + std::f64::consts::FRAC_PI_2 - 1e-12,
            );
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if m * m.tan() - r > 0.0 {
                    b = m;
                } else {
                    a = m;
                }
            }
            0.5 * (a + b)
        })
        .collect()
}

/// The exact rod's natural periods at length `l_m`, s.
pub fn rod_periods_s(l_m: f64, count: usize) -> Vec<f64> {
    let c = (EA_N / MU_KG_M).sqrt();
    rod_roots(MU_KG_M * l_m / M_KG, count)
        .into_iter()
        .map(|kl| 2.0 * std::f64::consts::PI * l_m / (kl * c))
        .collect()
}

/// The input with the tip at `tip`, moving at `tip_v`, the drum braked
/// at `payout_m`.
pub fn braked(tip: Vec3<Ned>, tip_v: Vec3<Ned>, payout_m: f64) -> LiftInput {
    LiftInput {
        tip_position_m: tip,
        tip_velocity_m_s: tip_v,
        winch: WinchCommand {
            payout_ref_m: payout_m,
            brake: true,
            ..WinchCommand::default()
        },
        ..LiftInput::default()
    }
}

/// Integrates `lift` from `x` for `steps` steps of `dt_s`, the input at
/// time `t` given by `input(t, x)`, remeshing after each step; `after(t,
/// x)` is called after each step.
pub fn integrate(
    lift: &LineLift,
    x: &mut LineState,
    dt_s: f64,
    steps: usize,
    input: impl Fn(f64, &LineState) -> LiftInput,
    mut after: impl FnMut(f64, &LineState),
) {
    let mut rk = Rk4::new(&*x);
    for i in 0..steps {
        let t0 = i as f64 * dt_s;
        rk.step(x, dt_s, |stage: Stage, xs, dx| {
            let u = input(t0 + stage.fraction() * dt_s, xs);
            lift.derivative(xs, &u, dx);
        });
        let end = input(t0 + dt_s, x);
        lift.between_steps(x, end.tip_position_m, end.tip_velocity_m_s);
        after(t0 + dt_s, x);
    }
}
