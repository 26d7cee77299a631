//! A vessel's motion on a coarse grid of `K` steps, interpolated on the
//! step grid in between.
//!
//! A vessel's wave-frequency motion is band-limited: its fastest harmonic
//! is the sea's highest frequency `omega_max`, a few rad/s, while the
//! integrator steps at a few ms. So the engine evaluates the vessel (its
//! six DOF sums, the most expensive prescribed part of a step) only every
//! `K` steps, on its own [`PhasorClock`] stepping `K dt`, and takes the
//! steps in between from the quintic Hermite interpolant of `eta`, its rate
//! and acceleration at both ends of the coarse interval
//! ([`super::hermite`]); `nu` and `nu_dot` follow exactly from the
//! interpolated `eta` ([`VesselState::from_eta`]).
//!
//! `K` is the largest whole number of steps in [`VESSEL_GRID_FACTOR`]
//! times the engine's grid step (`EngineSetup::grid_step_s`, default
//! [`MAX_GRID_STEP_S`]) and in [`MAX_OMEGA_GRID_STEP`]` / omega_max`, so
//! that the value's error bound `(omega_max H)^6 / 46080` is below 1e-7 of
//! the fastest harmonic's own amplitude (a far smaller part of the
//! motion), the rate's and the acceleration's correspondingly. The
//! vessels' grid is longer than the sea's ([`super::sea_grid`]) because
//! the vessels' interpolation is in time only: the sea's grid step is set
//! by its correction in space along the payload's track, whose error is
//! second order in the payload's motion over an interval. On the grid's
//! own instants the state is the vessel's, unchanged.

use liftsim_core::phasor::PhasorClock;
use liftsim_core::vessel::{VesselMotion, VesselState};
use liftsim_core::{Body, Ned, Rotation};

use super::hermite::{self, Weights};
use crate::Error;

/// Longest coarse step, s (the default of
/// `EngineSetup::grid_step_s`).
pub const MAX_GRID_STEP_S: f64 = 0.05;

/// Largest `omega_max H` of the coarse step, rad.
pub const MAX_OMEGA_GRID_STEP: f64 = 0.3;

/// The vessels' longest coarse step over the engine's grid step (the
/// sea's): 2 (module documentation).
pub const VESSEL_GRID_FACTOR: f64 = 2.0;

/// Steps per coarse interval for step `dt_s`, the fastest harmonic
/// `omega_max_rad_s` and the longest coarse step `max_step_s` (at least 1).
pub fn substeps(dt_s: f64, omega_max_rad_s: f64, max_step_s: f64) -> u32 {
    let h = if omega_max_rad_s > 0.0 {
        max_step_s.min(MAX_OMEGA_GRID_STEP / omega_max_rad_s)
    } else {
        max_step_s
    };
    // The small excess absorbs rounding in `h / dt`.
    ((h / dt_s * (1.0 + 1e-12)).floor() as u32).max(1)
}

/// One vessel's motion on the coarse grid.
#[derive(Clone, Debug)]
pub struct VesselGrid {
    clock: PhasorClock,
    substeps: u32,
    /// Steps since the coarse interval's start.
    j: u32,
    start: VesselState,
    end: VesselState,
    start_eta: [[f64; 6]; 3],
    end_eta: [[f64; 6]; 3],
    /// Weights at `j / K`, `j = 0 .. K`.
    weights: Vec<Weights>,
}

impl VesselGrid {
    /// The grid for `vessel` from `t = 0`, steps of `dt_s` and `substeps`
    /// of them per coarse interval, the vessel moving in the harmonics
    /// `omega_rad_s`.
    pub fn new<V: VesselMotion>(
        vessel: &V,
        omega_rad_s: &[f64],
        dt_s: f64,
        substeps: u32,
    ) -> Result<Self, Error> {
        let k = substeps.max(1);
        let h = f64::from(k) * dt_s;
        let mut clock = PhasorClock::new(omega_rad_s, 0.0, h)?;
        vessel.check_clock(&clock)?;
        let start = vessel.state_on(&clock);
        clock.advance();
        let end = vessel.state_on(&clock);
        let weights = (0..=k)
            .map(|j| hermite::weights(f64::from(j) / f64::from(k), h))
            .collect();
        Ok(Self {
            clock,
            substeps: k,
            j: 0,
            start_eta: start.eta(),
            start,
            end_eta: end.eta(),
            end,
            weights,
        })
    }

    /// Steps per coarse interval.
    pub fn substeps(&self) -> u32 {
        self.substeps
    }

    /// The state at the current step and its BODY -> NED rotation
    /// ([`VesselState::body_to_ned`]).
    pub fn state_rotated(&self) -> (VesselState, Rotation<Body, Ned>) {
        if self.j == 0 {
            return (self.start, self.start.body_to_ned());
        }
        let w = &self.weights[self.j as usize];
        let eta = liftsim_core::simd::widest(
            #[inline(always)]
            || hermite::interpolate_all(w, &self.start_eta, &self.end_eta),
        );
        VesselState::from_eta_rotated(&eta[0], &eta[1], &eta[2])
    }

    /// One step forward; at the end of the coarse interval the vessel is
    /// evaluated one coarse step further.
    pub fn advance<V: VesselMotion>(&mut self, vessel: &V) {
        self.j += 1;
        if self.j == self.substeps {
            self.j = 0;
            self.start = self.end;
            self.start_eta = self.end_eta;
            self.clock.advance();
            self.end = vessel.state_on(&self.clock);
            self.end_eta = self.end.eta();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use liftsim_core::Vec3;

    /// Heave, roll, pitch and yaw as sums of harmonics, evaluated exactly.
    struct Harmonic {
        omega_rad_s: Vec<f64>,
    }

    impl Harmonic {
        /// DOF `dof`'s value, rate and acceleration at `t_s`.
        fn dof(&self, dof: usize, t_s: f64) -> [f64; 3] {
            let mut out = [0.0; 3];
            for (i, &w) in self.omega_rad_s.iter().enumerate() {
                let a = if dof < 3 { 0.8 } else { 0.03 } / (1.0 + i as f64);
                let ph = w * t_s + 0.7 * (dof + i) as f64;
                out[0] += a * ph.sin();
                out[1] += a * w * ph.cos();
                out[2] -= a * w * w * ph.sin();
            }
            out
        }
    }

    impl VesselMotion for Harmonic {
        fn state_at(&self, t_s: f64) -> VesselState {
            let mut eta = [[0.0; 6]; 3];
            for dof in 0..6 {
                for (e, v) in eta.iter_mut().zip(self.dof(dof, t_s)) {
                    e[dof] = v;
                }
            }
            VesselState::from_eta(&eta[0], &eta[1], &eta[2])
        }
        fn at_rest(&self) -> VesselState {
            VesselState::default()
        }
    }

    /// The worst position, BODY velocity and BODY acceleration errors of
    /// the interpolated state over 300 s at step `dt` and `k` substeps,
    /// on 12 harmonics up to 3.05 rad/s; on the grid's own instants the
    /// state is the exact one.
    fn worst_errors(dt: f64, k: u32) -> [f64; 3] {
        let omega: Vec<f64> = (0..12).map(|i| 0.3 + 0.25 * f64::from(i)).collect();
        let v = Harmonic {
            omega_rad_s: omega.clone(),
        };
        let mut grid = VesselGrid::new(&v, &omega, dt, k).unwrap();
        let mut worst = [0.0_f64; 3];
        let steps = (300.0 / dt).round() as u32;
        for n in 0..steps {
            let t = f64::from(n) * dt;
            let (got, rotation) = grid.state_rotated();
            assert_eq!(rotation, got.body_to_ned());
            let want = v.state_at(t);
            if n % k == 0 {
                // The grid's clock against direct trigonometry.
                assert!((got.position_m - want.position_m).norm() < 1e-9);
            }
            let e = |a: Vec3<liftsim_core::Ned>, b: Vec3<liftsim_core::Ned>| (a - b).norm();
            let eb = |a: Vec3<liftsim_core::Body>, b: Vec3<liftsim_core::Body>| (a - b).norm();
            worst[0] = worst[0].max(e(got.position_m, want.position_m));
            worst[1] = worst[1].max(eb(got.linear_velocity_m_s, want.linear_velocity_m_s));
            worst[2] = worst[2].max(eb(got.linear_accel_m_s2, want.linear_accel_m_s2));
            grid.advance(&v);
        }
        worst
    }

    /// On every step the interpolated state is within the bound of the
    /// exact one: at the sea's grid step (0.05 s) positions to 1e-9 m,
    /// BODY velocities to 1e-7 m/s, accelerations to 1e-5 m/s^2; at the
    /// vessels' (0.095 s, 0.3 rad of the fastest harmonic) the errors grow
    /// as `(omega H)^6`, `^5` and `^4` (47, 25 and 13 times), within 1e-8 m,
    /// 1e-6 m/s and 5e-5 m/s^2.
    #[test]
    fn interpolated_states_match_the_exact_ones() {
        let dt = 0.005;
        let k = substeps(dt, 3.05, MAX_GRID_STEP_S);
        assert_eq!(k, 10, "0.05 s over 0.005 s, omega H = 0.15 < 0.3");
        let worst = worst_errors(dt, k);
        assert!(worst[0] < 1e-9, "position {:e} m", worst[0]);
        assert!(worst[1] < 1e-7, "velocity {:e} m/s", worst[1]);
        assert!(worst[2] < 1e-5, "acceleration {:e} m/s^2", worst[2]);
        let k = substeps(dt, 3.05, VESSEL_GRID_FACTOR * MAX_GRID_STEP_S);
        assert_eq!(k, 19, "0.3 rad / 3.05 rad/s over 0.005 s");
        let worst = worst_errors(dt, k);
        assert!(worst[0] < 1e-8, "position {:e} m", worst[0]);
        assert!(worst[1] < 1e-6, "velocity {:e} m/s", worst[1]);
        assert!(worst[2] < 5e-5, "acceleration {:e} m/s^2", worst[2]);
    }

    #[test]
    fn substeps_follow_the_fastest_harmonic() {
        assert_eq!(substeps(0.005, 1.0, MAX_GRID_STEP_S), 10);
        assert_eq!(substeps(0.01, 1.0, MAX_GRID_STEP_S), 5);
        assert_eq!(substeps(0.005, 12.0, MAX_GRID_STEP_S), 5);
        assert_eq!(substeps(0.1, 1.0, MAX_GRID_STEP_S), 1);
        assert_eq!(substeps(0.005, 0.0, MAX_GRID_STEP_S), 10);
        assert_eq!(substeps(0.005, 1.0, 0.0), 1);
    }
}
