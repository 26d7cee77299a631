//! A bank of rotating unit phasors `u_i(t_n) = exp(i w_i t_n)` on a fixed
//! time grid `t_n = t0 + n dt`, advanced by one complex multiplication per
//! component per step (no trigonometric call).
//!
//! Any linear response of the wave field at a fixed point is then
//! `Re{ sum_i c_i u_i(t) }` with fixed complex coefficients `c_i` (wave
//! elevation at a point, a vessel DOF through its RAO, a point on the hull).
//! One clock serves every such response.
//!
//! Round-off in the recurrence grows roughly linearly with the number of
//! steps, so every `resync_interval` steps the phasors are recomputed exactly
//! from `w_i (t0 + n dt)` (with `n` counted as an integer, so time itself does
//! not accumulate error). With the default interval of 1024 steps the
//! phasors stay within ~1e-13 of the exact value indefinitely.

use nalgebra::Complex;

use crate::check::{self, InvalidParameter};

/// Default number of steps between exact re-synchronisations.
pub const DEFAULT_RESYNC_INTERVAL: u64 = 1024;

/// Rotating phasors for a set of angular frequencies.
#[derive(Clone, Debug)]
pub struct PhasorClock {
    omega_rad_s: Vec<f64>,
    rot: Vec<Complex<f64>>,
    u: Vec<Complex<f64>>,
    t0_s: f64,
    dt_s: f64,
    step: u64,
    resync_interval: u64,
}

impl PhasorClock {
    /// A clock at `t0_s` that advances by `dt_s` per [`advance`](Self::advance).
    pub fn new(omega_rad_s: &[f64], t0_s: f64, dt_s: f64) -> Result<Self, InvalidParameter> {
        Self::with_resync(omega_rad_s, t0_s, dt_s, DEFAULT_RESYNC_INTERVAL)
    }

    /// As [`new`](Self::new) with an explicit re-synchronisation interval
    /// (steps, >= 1).
    pub fn with_resync(
        omega_rad_s: &[f64],
        t0_s: f64,
        dt_s: f64,
        resync_interval: u64,
    ) -> Result<Self, InvalidParameter> {
        check::finite("t0_s", t0_s)?;
        check::positive("dt_s", dt_s)?;
        if resync_interval == 0 {
            return Err(InvalidParameter::new("resync_interval", 0, "must be >= 1"));
        }
        for (i, &w) in omega_rad_s.iter().enumerate() {
            check::finite(&format!("omega_rad_s[{i}]"), w)?;
        }
        let rot = omega_rad_s
            .iter()
            .map(|&w| Complex::from_polar(1.0, w * dt_s))
            .collect();
        let mut clock = Self {
            omega_rad_s: omega_rad_s.to_vec(),
            rot,
            u: vec![Complex::new(1.0, 0.0); omega_rad_s.len()],
            t0_s,
            dt_s,
            step: 0,
            resync_interval,
        };
        clock.resync();
        Ok(clock)
    }

    /// Recomputes every phasor exactly at the current grid time.
    fn resync(&mut self) {
        let t = self.time_s();
        for (u, &w) in self.u.iter_mut().zip(&self.omega_rad_s) {
            *u = Complex::from_polar(1.0, w * t);
        }
    }

    /// Moves the clock one step `dt_s` forward. O(N), no allocation.
    pub fn advance(&mut self) {
        self.step += 1;
        if self.step.is_multiple_of(self.resync_interval) {
            self.resync();
        } else {
            let (u, rot) = (&mut self.u, &self.rot);
            crate::simd::widest(
                #[inline(always)]
                || {
                    for (u, r) in u.iter_mut().zip(rot) {
                        *u *= *r;
                    }
                },
            );
        }
    }

    /// Current grid time `t0 + n dt`, s.
    pub fn time_s(&self) -> f64 {
        self.t0_s + self.step as f64 * self.dt_s
    }

    /// Number of steps taken.
    pub fn step_index(&self) -> u64 {
        self.step
    }

    /// Step length, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The angular frequencies, rad/s.
    pub fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// The current unit phasors `exp(i w_i t)`.
    pub fn phasors(&self) -> &[Complex<f64>] {
        &self.u
    }

    /// Value, first and second time derivative of `Re{ sum_i c_i u_i(t) }`
    /// for fixed coefficients `c` (same length and order as the clock's
    /// frequencies).
    pub fn response(&self, c: &[Complex<f64>]) -> [f64; 3] {
        debug_assert_eq!(c.len(), self.u.len());
        let mut val = 0.0;
        let mut rate = 0.0;
        let mut acc = 0.0;
        for ((ci, ui), &w) in c.iter().zip(&self.u).zip(&self.omega_rad_s) {
            let z = ci * ui;
            val += z.re;
            // d/dt Re{z e^{iwt}} = Re{i w z} = -w Im z
            rate -= w * z.im;
            acc -= w * w * z.re;
        }
        [val, rate, acc]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stays_exact_over_a_million_steps() {
        let w: Vec<f64> = (0..50).map(|i| 0.2 + 0.037 * i as f64).collect();
        let dt = 0.01;
        let mut clock = PhasorClock::new(&w, 3.0, dt).unwrap();
        for _ in 0..1_000_000 {
            clock.advance();
        }
        let t = clock.time_s();
        assert_eq!(t, 3.0 + 1_000_000.0 * dt);
        for (u, &wi) in clock.phasors().iter().zip(&w) {
            let exact = Complex::from_polar(1.0, wi * t);
            liftsim_validation::check!(
                id: "core.phasor.drift_1e6_steps",
                what: "phasors of a 50-frequency clock after 10^6 steps of dt 0.01 s (with re-synchronisation)",
                reference: "analytic: exp(i w t) evaluated directly",
                unit: "-",
                measured: (u - exact).norm(),
                at_most: 1e-11,
            );
        }
    }

    #[test]
    fn response_derivatives_match_cosine() {
        let w = [0.7];
        let mut clock = PhasorClock::new(&w, 0.0, 0.1).unwrap();
        for _ in 0..7 {
            clock.advance();
        }
        let c = [Complex::from_polar(2.0, 0.4)];
        let [v, r, a] = clock.response(&c);
        let t = clock.time_s();
        assert!((v - 2.0 * (0.7 * t + 0.4).cos()).abs() < 1e-12);
        assert!((r + 2.0 * 0.7 * (0.7 * t + 0.4).sin()).abs() < 1e-12);
        assert!((a + 2.0 * 0.49 * (0.7 * t + 0.4).cos()).abs() < 1e-12);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(PhasorClock::new(&[1.0], 0.0, 0.0).is_err());
        assert!(PhasorClock::new(&[f64::NAN], 0.0, 0.1).is_err());
        assert!(PhasorClock::with_resync(&[1.0], 0.0, 0.1, 0).is_err());
    }
}
