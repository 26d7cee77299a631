//! One harmonic wave component and the [`WaveField`] trait.
//!
//! Convention (thesis eq. 3.1 / 5.1, MSS): the elevation, positive **up**, of
//! a long- or short-crested sea at NED point (x, y) and time t is
//!
//! ```text
//! zeta(x, y, t) = sum_i a_i cos(w_i t + phase_i - k_i (x cos(dir_i) + y sin(dir_i)))
//! ```
//!
//! where `dir_i` is the direction **towards which** component i travels,
//! measured in the NED horizontal plane from north (x) towards east (y).
//! In complex form each component is `Re{ a_i e^{i phase_i} e^{-i k_i.x} e^{i w_i t} }`.
//!
//! [`WaveField`] answers anywhere at any time (pure functions);
//! [`SeaModel`] is the engine's seam: the kinematics at a point that moves
//! with the payload, on the engine's shared [`PhasorClock`].

use crate::frame::{Ned, Vec3};
use crate::phasor::PhasorClock;

/// One regular (Airy) wave component.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WaveComponent {
    /// Amplitude, m (half the crest-to-trough height).
    pub amplitude_m: f64,
    /// Angular frequency, rad/s (absolute; zero forward speed).
    pub omega_rad_s: f64,
    /// Wave number from the dispersion relation, rad/m.
    pub wavenumber_rad_m: f64,
    /// Direction of propagation, rad, from NED north towards east.
    pub direction_rad: f64,
    /// Phase at t = 0 and the NED origin, rad.
    pub phase_rad: f64,
}

impl WaveComponent {
    /// Phase of this component at NED point (x_m, y_m) and time t_s, rad.
    pub fn phase_at(&self, x_m: f64, y_m: f64, t_s: f64) -> f64 {
        let (sd, cd) = self.direction_rad.sin_cos();
        self.omega_rad_s * t_s + self.phase_rad - self.wavenumber_rad_m * (x_m * cd + y_m * sd)
    }
}

/// Elevation of the free surface and its time derivatives at one
/// horizontal point, all positive **up**.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SurfaceKinematics {
    /// Elevation above the still water level, m (positive up).
    pub elevation_up_m: f64,
    /// d(elevation)/dt, m/s (positive up).
    pub rate_up_m_s: f64,
    /// d2(elevation)/dt2, m/s^2 (positive up).
    pub accel_up_m_s2: f64,
}

/// Water particle kinematics at a point, in NED (z down).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ParticleKinematics {
    /// Particle velocity, m/s, NED components.
    pub velocity_m_s: Vec3<Ned>,
    /// Particle acceleration (local, linear theory), m/s^2, NED components.
    pub acceleration_m_s2: Vec3<Ned>,
}

/// A sea state realised in time: anything that answers surface and particle
/// kinematics anywhere.
///
/// Time argument: `t_s` is seconds since the start of the realisation
/// (t = 0 is where `WaveComponent::phase_rad` applies). Implementations are
/// pure functions of `(point, t_s)`: calling in any order gives the same
/// answer.
pub trait WaveField {
    /// The harmonic components, for models (vessel RAOs, predictors) that
    /// need them.
    fn components(&self) -> &[WaveComponent];

    /// Water depth, m; `None` for deep water.
    fn water_depth_m(&self) -> Option<f64>;

    /// Surface elevation and its time derivatives at NED (x_m, y_m).
    fn surface(&self, x_m: f64, y_m: f64, t_s: f64) -> SurfaceKinematics;

    /// Water particle velocity and acceleration at NED point `p_m`
    /// (z down, z = 0 at the still water level). Above the still water level
    /// the implementation states its stretching rule.
    fn particle(&self, p_m: Vec3<Ned>, t_s: f64) -> ParticleKinematics;
}

/// The sea at one point and instant: surface, particle kinematics and the
/// particle jerk (the engine's RK4 midpoint interpolates the velocity from
/// velocity, acceleration and jerk at both ends of a step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeaKinematics {
    /// Surface elevation and its rates above the point, positive up.
    pub surface: SurfaceKinematics,
    /// Water particle velocity and acceleration at the point, NED.
    pub water: ParticleKinematics,
    /// d/dt of the particle acceleration, m/s^3, NED.
    pub water_jerk_m_s3: Vec3<Ned>,
}

/// The horizontal gradients of a point's [`SeaKinematics`]: how they
/// change when the point moves north (`x`) or east (`y`), at a fixed
/// instant. `[axis][order]`: axis 0 is d/dx, 1 is d/dy (NED, per metre);
/// order 0 the quantity itself, 1 its time rate, 2 its second time rate.
///
/// The vertical derivatives of the particle velocity follow from the
/// horizontal ones in a potential flow (linear waves): irrotational,
/// `dv_n/dz = dv_d/dx` and `dv_e/dz = dv_d/dy`; incompressible,
/// `dv_d/dz = -(dv_n/dx + dv_e/dy)` (NED, z down; [`Self::change`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeaGradient {
    /// Gradient of the surface elevation (up), m/m, of its rate, 1/s, and
    /// of its acceleration, 1/s^2.
    pub surface: [[f64; 3]; 2],
    /// Gradient of the particle velocity (NED), 1/s, of its acceleration,
    /// 1/s^2, and of its jerk, 1/s^3.
    pub water: [[Vec3<Ned>; 3]; 2],
}

impl SeaGradient {
    /// The change of the kinematics over the displacement `d_m` (m, NED)
    /// from the point, to first order: the surface by its horizontal
    /// gradient, the particle velocity, acceleration and jerk by their
    /// full gradient (vertical derivatives from the potential flow's
    /// identities, type documentation).
    pub fn change(&self, d_m: Vec3<Ned>) -> SeaKinematics {
        let (dx, dy, dz) = (d_m.x(), d_m.y(), d_m.z());
        let s = |o: usize| self.surface[0][o] * dx + self.surface[1][o] * dy;
        let w = |o: usize| {
            let (gx, gy) = (self.water[0][o], self.water[1][o]);
            // d/dz of (v_n, v_e, v_d): (dv_d/dx, dv_d/dy, -(dv_n/dx + dv_e/dy)).
            let gz = Vec3::new(gx.z(), gy.z(), -(gx.x() + gy.y()));
            gx * dx + gy * dy + gz * dz
        };
        SeaKinematics {
            surface: SurfaceKinematics {
                elevation_up_m: s(0),
                rate_up_m_s: s(1),
                accel_up_m_s2: s(2),
            },
            water: ParticleKinematics {
                velocity_m_s: w(0),
                acceleration_m_s2: w(1),
            },
            water_jerk_m_s3: w(2),
        }
    }
}

impl core::ops::Add for SeaKinematics {
    type Output = Self;

    /// Field by field.
    fn add(self, o: Self) -> Self {
        Self {
            surface: SurfaceKinematics {
                elevation_up_m: self.surface.elevation_up_m + o.surface.elevation_up_m,
                rate_up_m_s: self.surface.rate_up_m_s + o.surface.rate_up_m_s,
                accel_up_m_s2: self.surface.accel_up_m_s2 + o.surface.accel_up_m_s2,
            },
            water: ParticleKinematics {
                velocity_m_s: self.water.velocity_m_s + o.water.velocity_m_s,
                acceleration_m_s2: self.water.acceleration_m_s2 + o.water.acceleration_m_s2,
            },
            water_jerk_m_s3: self.water_jerk_m_s3 + o.water_jerk_m_s3,
        }
    }
}

/// A sea as the engine uses it: surface and particle kinematics at points
/// that move (the payload), evaluated on the engine's [`PhasorClock`].
///
/// Time argument: every method reads the time from `clock`
/// (`clock.time_s()`, s since the start of the realisation; the engine
/// builds the clock from [`Self::clock_omega_rad_s`] and advances it by one
/// step at a time). A model that is not a sum of harmonics may use the time
/// alone. A probe's depth is chosen by the caller from the surface
/// elevation at the probe's horizontal position (`depth_m` closures: they
/// get the surface `[elevation, rate, acceleration]` (up) at the clock's
/// time and return the point's NED depth and the surface elevation the
/// model's stretching rule should use there); the model applies its own
/// stretching above the still water level.
pub trait SeaModel {
    /// A point that follows the payload, holding whatever makes its
    /// kinematics cheap to update.
    type Probe: Clone + core::fmt::Debug;
    /// A fixed horizontal point whose surface elevation is recorded.
    type SurfacePoint: Clone + core::fmt::Debug;

    /// The angular frequencies the engine's clock rotates, rad/s (the
    /// components', for a linear sea; called once, when the engine is
    /// built).
    fn clock_omega_rad_s(&self) -> Vec<f64>;

    /// A probe at NED `p_m` as given (no stretching).
    fn probe(&self, clock: &PhasorClock, p_m: Vec3<Ned>) -> Self::Probe;

    /// Places `probe` exactly at horizontal `(x_m, y_m)` at the depth
    /// `depth_m` chooses.
    fn place_probe(
        &self,
        probe: &mut Self::Probe,
        clock: &PhasorClock,
        x_m: f64,
        y_m: f64,
        depth_m: impl FnOnce([f64; 3]) -> (f64, f64),
    );

    /// Moves `probe` to horizontal `(x_m, y_m)` and the depth `depth_m`
    /// chooses, incrementally (the move is small: one or two steps of the
    /// payload's motion), and returns the kinematics there with their
    /// horizontal gradients, bitwise [`Self::kinematics_and_gradient`]'s
    /// after the move.
    fn move_probe(
        &self,
        probe: &mut Self::Probe,
        clock: &PhasorClock,
        x_m: f64,
        y_m: f64,
        depth_m: impl FnOnce([f64; 3]) -> (f64, f64),
    ) -> (SeaKinematics, SeaGradient);

    /// The kinematics at `probe` at the clock's time.
    fn kinematics(&self, probe: &Self::Probe, clock: &PhasorClock) -> SeaKinematics;

    /// The kinematics at `probe` and their horizontal gradients at the
    /// clock's time. The default has no gradient (zero): the engine then
    /// holds the probe's kinematics, unchanged, while the payload moves
    /// away from it between two moves.
    fn kinematics_and_gradient(
        &self,
        probe: &Self::Probe,
        clock: &PhasorClock,
    ) -> (SeaKinematics, SeaGradient) {
        (self.kinematics(probe, clock), SeaGradient::default())
    }

    /// Where `probe`'s kinematics are evaluated, m, NED (its depth after
    /// the model's stretching).
    fn probe_position_m(&self, probe: &Self::Probe) -> Vec3<Ned>;

    /// The depth, m (NED, down), at which the model evaluates the
    /// kinematics of a point at NED depth `z_m` under a surface at
    /// `elevation_up_m` (its stretching rule above the still water level).
    fn stretched_depth_m(&self, z_m: f64, elevation_up_m: f64) -> f64;

    /// A fixed horizontal point `(x_m, y_m)`.
    fn surface_point(&self, x_m: f64, y_m: f64) -> Self::SurfacePoint;

    /// Surface elevation at `point` and its rates at the clock's time (up).
    fn surface_at(&self, point: &Self::SurfacePoint, clock: &PhasorClock) -> SurfaceKinematics;
}
