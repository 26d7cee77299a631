//! The passive spring-damper running wheel of thesis figure 2.13,
//! equations 3.41-3.42, as an ODE the runner integrates.
//!
//! A payload of mass `m` hangs on a wire of length `l` from a running wheel
//! that slides along the A-frame (horizontal, in the swing plane) and is
//! held to the crane-tip point `x0` by a spring `k` and damper `d`; the
//! pendulum has its own friction `b`. With the **corrected** kinetic energy
//! (docs/theory.md C4: `v^2 = xdot^2 + 2 xdot thetadot l cos(theta) + l^2
//! thetadot^2`, eqs. 3.26-3.28) Lagrange's equations give 3.41-3.42 as
//! printed, to which we add the wheel's own mass `m_w`:
//!
//! ```text
//! (m + m_w) x'' + m l cos(theta) theta'' - m l theta'^2 sin(theta) + k (x - x0) + d (x' - x0') = 0   (3.41)
//! m l cos(theta) x''  + m l^2 theta''   + m g l sin(theta) + b theta'                                = 0   (3.42)
//! ```
//!
//! **Why `m_w > 0`.** The thesis takes the wheel massless; then the mass
//! matrix `[[m, m l c], [m l c, m l^2]]` has determinant `m^2 l^2 sin^2
//! theta`, singular at `theta = 0`: the massless system is differential-
//! algebraic (the wheel's spring-damper force must equal the wire's
//! horizontal force). We keep a small positive wheel mass, which is
//! physical and makes it an ODE; `m_w -> 0` is the thesis's limit.
//! Vertical acceleration of the crane tip enters as an effective gravity
//! `g + a_tip_up`. The payload position relative to the wheel is eq. 3.43,
//! its acceleration eq. 3.45 with the corrected term `- l theta'^2
//! sin(theta)` (docs/theory.md C5). The wire length is held constant
//! within a step (no `l'` terms).
//!
//! **Tuning.** For a light wheel and a weak spring the wheel is a pure
//! damper in series with the pendulum's horizontal stiffness `m g / l`;
//! then the swing mode is `s^2 + (m g / (l d)) s + g / l = 0`, i.e.
//! `omega = sqrt(g / l)` and damping ratio `zeta = m omega / (2 d)`, so
//! `d = m omega / (2 zeta)` gives a wanted `zeta` (the default, 7e4 N s/m
//! for 21 t on 20 m, gives about 0.1). The wheel's own time constant
//! `m_w / d` must be resolved by the integrator step (`dt < ~2 m_w / d`).
//!
//! State `[x, theta, x', theta']`: `x` the wheel's horizontal position, m,
//! in the same inertial horizontal axis as `x0`; `theta` the wire angle
//! from the vertical, rad, positive when the payload is at `+x` of the
//! wheel.

use liftsim_core::check;
use liftsim_core::consts::STANDARD_GRAVITY_M_S2;
use liftsim_core::ode::Dynamics;
use nalgebra::{Complex, Matrix4, Vector4};
use serde::{Deserialize, Serialize};

use crate::Error;

/// Parameters of the running wheel and pendulum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunningWheelConfig {
    /// Payload mass, kg (> 0). Default: the thesis's 21 000 kg.
    pub payload_mass_kg: f64,
    /// Running-wheel mass, kg (> 0; see the module doc).
    pub wheel_mass_kg: f64,
    /// Wire (pendulum) length, m (> 0).
    pub length_m: f64,
    /// Spring stiffness between wheel and tip point, N/m (>= 0).
    pub spring_n_m: f64,
    /// Damper between wheel and tip point, N s/m (>= 0).
    pub damper_n_s_m: f64,
    /// Pendulum friction `b`, N m s/rad (>= 0).
    pub pendulum_friction_n_m_s: f64,
    /// Gravity, m/s^2 (> 0).
    pub gravity_m_s2: f64,
}

impl Default for RunningWheelConfig {
    fn default() -> Self {
        Self {
            payload_mass_kg: 21_000.0,
            wheel_mass_kg: 2000.0,
            length_m: 20.0,
            spring_n_m: 1.0e3,
            damper_n_s_m: 7.0e4,
            pendulum_friction_n_m_s: 0.0,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
        }
    }
}

/// Horizontal motion of the crane-tip point the spring is attached to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipInput {
    /// Tip horizontal position `x0`, m (same axis as the wheel).
    pub x0_m: f64,
    /// Tip horizontal velocity `x0'`, m/s.
    pub x0_rate_m_s: f64,
    /// Tip vertical acceleration, m/s^2, positive up (adds to gravity).
    pub accel_up_m_s2: f64,
}

/// One mode of the linearised system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode2 {
    /// Undamped natural frequency `|lambda|`, rad/s.
    pub omega_n_rad_s: f64,
    /// Damped frequency `Im(lambda)`, rad/s.
    pub omega_d_rad_s: f64,
    /// Damping ratio `-Re(lambda) / |lambda|`.
    pub zeta: f64,
}

/// The running-wheel pendulum model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunningWheel {
    cfg: RunningWheelConfig,
}

impl RunningWheel {
    /// Validates and builds the model.
    pub fn new(cfg: RunningWheelConfig) -> Result<Self, Error> {
        check::positive("running_wheel.payload_mass_kg", cfg.payload_mass_kg)?;
        check::positive("running_wheel.wheel_mass_kg", cfg.wheel_mass_kg)?;
        check::positive("running_wheel.length_m", cfg.length_m)?;
        check::non_negative("running_wheel.spring_n_m", cfg.spring_n_m)?;
        check::non_negative("running_wheel.damper_n_s_m", cfg.damper_n_s_m)?;
        check::non_negative(
            "running_wheel.pendulum_friction_n_m_s",
            cfg.pendulum_friction_n_m_s,
        )?;
        check::positive("running_wheel.gravity_m_s2", cfg.gravity_m_s2)?;
        Ok(Self { cfg })
    }

    /// The parameters.
    pub fn config(&self) -> &RunningWheelConfig {
        &self.cfg
    }

    /// State derivative of eqs. 3.41-3.42 at state `s = [x, theta, x',
    /// theta']` with tip input `u`.
    pub fn derivative(&self, s: &Vector4<f64>, u: &TipInput) -> Vector4<f64> {
        let c = &self.cfg;
        let (m, mw, l) = (c.payload_mass_kg, c.wheel_mass_kg, c.length_m);
        let g = c.gravity_m_s2 + u.accel_up_m_s2;
        let (x, th, xd, thd) = (s[0], s[1], s[2], s[3]);
        let (sn, cs) = th.sin_cos();
        // M [x'', theta''] = f
        let m11 = m + mw;
        let m12 = m * l * cs;
        let m22 = m * l * l;
        let f1 = m * l * thd * thd * sn
            - c.spring_n_m * (x - u.x0_m)
            - c.damper_n_s_m * (xd - u.x0_rate_m_s);
        let f2 = -m * g * l * sn - c.pendulum_friction_n_m_s * thd;
        let det = m11 * m22 - m12 * m12; // = m l^2 (m_w + m sin^2) > 0
        let xdd = (m22 * f1 - m12 * f2) / det;
        let thdd = (m11 * f2 - m12 * f1) / det;
        Vector4::new(xd, thd, xdd, thdd)
    }

    /// Payload position relative to the wheel (eq. 3.43): `(x_p - x, depth
    /// below the wheel)`, m.
    pub fn payload_offset_m(&self, s: &Vector4<f64>) -> (f64, f64) {
        let l = self.cfg.length_m;
        (l * s[1].sin(), l * s[1].cos())
    }

    /// Payload horizontal acceleration (eq. 3.45, corrected: `- l
    /// theta'^2 sin theta`), m/s^2, given the wheel acceleration `xdd` and
    /// `theta''`.
    pub fn payload_horizontal_accel_m_s2(&self, s: &Vector4<f64>, xdd: f64, thdd: f64) -> f64 {
        let l = self.cfg.length_m;
        let (sn, cs) = s[1].sin_cos();
        xdd + l * thdd * cs - l * s[3] * s[3] * sn
    }

    /// State matrix of the linearisation about rest (`theta = 0`, tip
    /// fixed, no vertical acceleration).
    pub fn linear_state_matrix(&self) -> Matrix4<f64> {
        let c = &self.cfg;
        let (m, mw, l, g) = (
            c.payload_mass_kg,
            c.wheel_mass_kg,
            c.length_m,
            c.gravity_m_s2,
        );
        // M q'' + D q' + K q = 0 with q = [x, theta]
        let mm = nalgebra::Matrix2::new(m + mw, m * l, m * l, m * l * l);
        let dd = nalgebra::Matrix2::new(c.damper_n_s_m, 0.0, 0.0, c.pendulum_friction_n_m_s);
        let kk = nalgebra::Matrix2::new(c.spring_n_m, 0.0, 0.0, m * g * l);
        let mi = mm.try_inverse().unwrap_or_else(nalgebra::Matrix2::zeros);
        let a21 = -mi * kk;
        let a22 = -mi * dd;
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        for i in 0..2 {
            for j in 0..2 {
                a[(2 + i, j)] = a21[(i, j)];
                a[(2 + i, 2 + j)] = a22[(i, j)];
            }
        }
        a
    }

    /// Coefficients `[c4, c3, c2, c1, c0]` of the characteristic polynomial
    /// `det(M s^2 + D s + K)` of the linearisation:
    /// `(M s^2 + d s + k)(m l^2 s^2 + b s + m g l) - m^2 l^2 s^4`.
    pub fn characteristic_polynomial(&self) -> [f64; 5] {
        let c = &self.cfg;
        let (m, mw, l, g) = (
            c.payload_mass_kg,
            c.wheel_mass_kg,
            c.length_m,
            c.gravity_m_s2,
        );
        let (k, d, b) = (c.spring_n_m, c.damper_n_s_m, c.pendulum_friction_n_m_s);
        let mt = m + mw;
        [
            mw * m * l * l,
            mt * b + d * m * l * l,
            mt * m * g * l + d * b + k * m * l * l,
            d * m * g * l + k * b,
            k * m * g * l,
        ]
    }

    /// Eigenvalues of the linearisation, 1/s.
    pub fn linear_eigenvalues(&self) -> [Complex<f64>; 4] {
        let e = self.linear_state_matrix().complex_eigenvalues();
        [e[0], e[1], e[2], e[3]]
    }

    /// The oscillatory modes (eigenvalues with positive imaginary part),
    /// sorted by frequency: the swing mode first. Over-damped (real) modes
    /// are left out.
    pub fn linear_modes(&self) -> Vec<Mode2> {
        let mut v: Vec<Mode2> = self
            .linear_eigenvalues()
            .iter()
            .filter(|l| l.im > 1e-12)
            .map(|l| Mode2 {
                omega_n_rad_s: l.norm(),
                omega_d_rad_s: l.im,
                zeta: -l.re / l.norm(),
            })
            .collect();
        v.sort_by(|a, b| a.omega_d_rad_s.total_cmp(&b.omega_d_rad_s));
        v
    }
}

/// [`RunningWheel`] driven by a tip motion given as a function of time, as a
/// [`Dynamics`] for [`liftsim_core::ode::rk4_step`].
pub struct RunningWheelDynamics<'a, F: Fn(f64) -> TipInput> {
    /// The model.
    pub model: &'a RunningWheel,
    /// Tip motion at time `t_s`.
    pub tip: F,
}

impl<F: Fn(f64) -> TipInput> Dynamics<4> for RunningWheelDynamics<'_, F> {
    fn derivative(&self, t_s: f64, x: &Vector4<f64>) -> Vector4<f64> {
        self.model.derivative(x, &(self.tip)(t_s))
    }
}

/// Horizontal BODY axis a running wheel's rail runs along.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WheelAxis {
    /// Fore-aft (BODY x).
    X,
    /// Athwartships (BODY y).
    #[default]
    Y,
}

/// Parameters of a running wheel on a horizontal rail at the crane tip, as
/// the engine couples it to the full 3-D payload-on-wire model (a
/// scenario's `[control.running_wheel]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RailWheelConfig {
    /// The rail's direction. Default `y` (athwartships).
    pub axis: WheelAxis,
    /// Wheel (sheave carriage) mass, kg, in (0, 1e6]. Default 2000 (> 0:
    /// the massless wheel of the thesis is singular at theta = 0).
    pub wheel_mass_kg: f64,
    /// Spring between wheel and nominal tip, N/m, in [0, 1e9]. Default 1000.
    pub spring_n_m: f64,
    /// Damper between wheel and nominal tip, N s/m, in [0, 1e9]. Default
    /// 70 000 (zeta ~ m omega / (2 d) for a light wheel).
    pub damper_n_s_m: f64,
}

impl Default for RailWheelConfig {
    fn default() -> Self {
        Self {
            axis: WheelAxis::Y,
            wheel_mass_kg: 2000.0,
            spring_n_m: 1.0e3,
            damper_n_s_m: 7.0e4,
        }
    }
}

impl RailWheelConfig {
    /// The rail's direction in the vessel's BODY x-y plane, a unit vector
    /// `[x, y]`.
    pub fn axis_body(&self) -> [f64; 2] {
        match self.axis {
            WheelAxis::X => [1.0, 0.0],
            WheelAxis::Y => [0.0, 1.0],
        }
    }

    /// Checks every field; `at` is the table's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), liftsim_core::InvalidParameter> {
        use liftsim_core::check::{Range, field};
        let f = |name| field(at, name);
        Range::Pos(1e6).check(&f("wheel_mass_kg"), self.wheel_mass_kg)?;
        Range::NonNeg(1e9).check(&f("spring_n_m"), self.spring_n_m)?;
        Range::NonNeg(1e9).check(&f("damper_n_s_m"), self.damper_n_s_m)?;
        Ok(())
    }
}

/// The forces on the wheel over one step (held constant over it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RailWheelInput {
    /// Wire force on the sheave along the rail, N (the wire pulls the
    /// sheave towards the payload: `T` times the wire direction's rail
    /// component).
    pub wire_force_along_n: f64,
    /// Specific force of the nominal tip along the rail, m/s^2: its
    /// inertial acceleration minus gravity, `(a_tip - g) . e` (zero for a
    /// tip at rest on a level vessel).
    pub tip_specific_force_along_m_s2: f64,
}

/// A running wheel on a rail at the crane tip (thesis fig. 2.13): the wheel
/// offset `u` from the nominal tip along the rail obeys
///
/// ```text
/// m_w u'' = F_wire . e - m_w (a_tip - g) . e - k u - d u'
/// ```
///
/// which is eq. 3.41 with the wire force in place of the pendulum's
/// reaction (the runner's payload is the full 3-D point mass on the
/// elastic wire, so eq. 3.42 is the runner's own payload dynamics) and the
/// rail moving with the vessel (rotation-rate terms of the rail neglected).
/// The coupling is partitioned: the runner holds the wire force over a
/// step, this integrates the wheel over the step (RK4 sub-steps resolving
/// the wheel's time constant `m_w / d`), and the runner moves the tip by
/// the wheel's offset, at constant velocity within the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RailWheel {
    cfg: RailWheelConfig,
    u_m: f64,
    u_rate_m_s: f64,
    peak_offset_m: f64,
}

impl RailWheel {
    /// Validates and builds the wheel, at rest at the nominal tip.
    pub fn new(cfg: RailWheelConfig) -> Result<Self, Error> {
        check::positive("control.running_wheel.wheel_mass_kg", cfg.wheel_mass_kg)?;
        check::non_negative("control.running_wheel.spring_n_m", cfg.spring_n_m)?;
        check::non_negative("control.running_wheel.damper_n_s_m", cfg.damper_n_s_m)?;
        Ok(Self {
            cfg,
            u_m: 0.0,
            u_rate_m_s: 0.0,
            peak_offset_m: 0.0,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &RailWheelConfig {
        &self.cfg
    }

    /// Offset from the nominal tip along the rail, m.
    pub fn offset_m(&self) -> f64 {
        self.u_m
    }

    /// Largest `|offset|` so far, m (the rail length the wheel used).
    pub fn peak_offset_m(&self) -> f64 {
        self.peak_offset_m
    }

    /// Advances the wheel by `dt_s` with the forces `input` held. Returns
    /// the offset at the start of the step, m, and the mean rate over the
    /// step, m/s (so that `start + rate dt` is the offset at its end).
    pub fn step(&mut self, input: &RailWheelInput, dt_s: f64) -> (f64, f64) {
        let c = &self.cfg;
        let (m, k, d) = (c.wheel_mass_kg, c.spring_n_m, c.damper_n_s_m);
        let f = input.wire_force_along_n - m * input.tip_specific_force_along_m_s2;
        let start = self.u_m;
        // Sub-steps: (d/m + sqrt(k/m)) h <= 0.5 keeps RK4 accurate.
        let rate = d / m + (k / m).sqrt();
        let n = (rate * dt_s / 0.5).ceil().clamp(1.0, 1000.0);
        let n = if n.is_nan() { 1 } else { n as usize };
        let h = dt_s / n as f64;
        let acc = |u: f64, v: f64| (f - k * u - d * v) / m;
        let (mut u, mut v) = (self.u_m, self.u_rate_m_s);
        for _ in 0..n {
            let (k1u, k1v) = (v, acc(u, v));
            let (k2u, k2v) = (v + 0.5 * h * k1v, acc(u + 0.5 * h * k1u, v + 0.5 * h * k1v));
            let (k3u, k3v) = (v + 0.5 * h * k2v, acc(u + 0.5 * h * k2u, v + 0.5 * h * k2v));
            let (k4u, k4v) = (v + h * k3v, acc(u + h * k3u, v + h * k3v));
            u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        self.u_m = u;
        self.u_rate_m_s = v;
        self.peak_offset_m = self.peak_offset_m.max(u.abs());
        (start, (u - start) / dt_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Under a constant force the wheel is a spring-mass-damper: its offset
    /// follows the closed-form step response `f/k (1 - e^{-z w t} (cos wd t
    /// + z w / wd sin wd t))`, and the step's mean rate ends on the offset.
    #[test]
    fn rail_wheel_step_response_matches_the_closed_form() {
        let (m, k, d) = (2000.0, 8.0e4, 4.0e3);
        let mut w = RailWheel::new(RailWheelConfig {
            axis: WheelAxis::Y,
            wheel_mass_kg: m,
            spring_n_m: k,
            damper_n_s_m: d,
        })
        .unwrap();
        let f = 1.0e3;
        let input = RailWheelInput {
            wire_force_along_n: f + m * 0.5,
            tip_specific_force_along_m_s2: 0.5,
        };
        let dt = 0.01;
        let wn = (k / m).sqrt();
        let z = d / (2.0 * (k * m).sqrt());
        let wd = wn * (1.0 - z * z).sqrt();
        let mut worst: f64 = 0.0;
        for n in 0..500 {
            let (u0, rate) = w.step(&input, dt);
            assert!((u0 + rate * dt - w.offset_m()).abs() < 1e-15);
            let t = (n + 1) as f64 * dt;
            let exact = f / k
                * (1.0 - (-z * wn * t).exp() * ((wd * t).cos() + z * wn / wd * (wd * t).sin()));
            worst = worst.max((w.offset_m() - exact).abs());
        }
        assert!(worst < 1e-6 * f / k, "worst error {worst} m");
        assert!(w.peak_offset_m() > f / k);
    }

    #[test]
    fn rail_wheel_rejects_a_bad_mass() {
        let c = RailWheelConfig {
            axis: WheelAxis::X,
            wheel_mass_kg: 0.0,
            ..RailWheelConfig::default()
        };
        assert!(RailWheel::new(c).is_err());
        let e = c.validate("control.running_wheel").unwrap_err();
        assert_eq!(e.name, "control.running_wheel.wheel_mass_kg");
        assert_eq!(c.axis_body(), [1.0, 0.0]);
    }
}
