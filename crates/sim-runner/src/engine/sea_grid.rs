//! The sea at the payload on the coarse grid of `K` steps, interpolated in
//! time and corrected in space on the step grid in between.
//!
//! The sea's kinematics are band-limited in time like the vessels'
//! ([`super::vessel_grid`]), but the payload moves through them. So the
//! probe ([`SeaModel::Probe`]) is moved only at the grid's instants `T`,
//! to the payload's point predicted half an interval ahead (its submerged
//! centroid, the surface extrapolated as far), and there the sea gives its
//! kinematics and their horizontal gradients
//! ([`SeaModel::kinematics_and_gradient`]) at `T` and `T + H`. Within the
//! interval both are the quintic Hermite interpolants in time
//! ([`super::hermite`]), and the payload's point runs along the straight
//! track `d(s) = D (1 - 2 s)` from the probe (`s = (t - T) / H`, `D` the
//! payload's point at `T` less the probe's), so that the kinematics at the
//! payload are
//!
//! `k(t) = k_P(t) + G_P(t) d(s)`
//!
//! ([`SeaGradient::change`]): first order in a distance of at most half an
//! interval's motion, the error second order. The kinematics change
//! continuously within an interval; at a move they step by the second-order
//! remainder and by the gradient times the track's departure from a
//! straight line over one interval (acceleration x H^2 / 2), a millimetre
//! at most. The acceleration is the local one (`d/dt` at a fixed point,
//! linear theory): the interpolant of `G_P`'s rate, not the rate of `k`
//! along the track.
//!
//! The RK4 midpoint's sea is the same interpolant at the step's middle
//! ([`SeaGrid::midpoint`]). The grid's clock stands at the end of the
//! current interval; a move happens when the interval has ended, at the
//! clock's time.

use liftsim_core::hydro::HydroForceModel;
use liftsim_core::phasor::PhasorClock;
use liftsim_core::wave::{
    ParticleKinematics, SeaGradient, SeaKinematics, SeaModel, SurfaceKinematics,
};
use liftsim_core::{Ned, Vec3};

use super::hermite::{self, Weights};
use crate::Error;

/// Signals interpolated per step: the surface elevation, the particle
/// velocity (3), the surface's gradient (2 axes) and the velocity's (2 axes
/// x 3), each as `[value, rate, acceleration]`.
const SIGNALS: usize = 12;

/// The sea at one grid instant: [`SIGNALS`] (order-major:
/// `signals[order][signal]`, for [`hermite::interpolate_all`]) and the
/// elevation at the recorded fixed point.
#[derive(Clone, Copy, Debug, Default)]
struct Knot {
    signals: [[f64; SIGNALS]; 3],
    origin: [f64; 3],
}

impl Knot {
    /// The signals of kinematics `k` with gradient `g`.
    fn new(k: &SeaKinematics, g: &SeaGradient, origin: [f64; 3]) -> Self {
        let s = k.surface;
        let surface = [s.elevation_up_m, s.rate_up_m_s, s.accel_up_m_s2];
        let water = [
            k.water.velocity_m_s,
            k.water.acceleration_m_s2,
            k.water_jerk_m_s3,
        ];
        let signals = core::array::from_fn(|o| {
            let (w, gx, gy) = (water[o], g.water[0][o], g.water[1][o]);
            [
                surface[o],
                w.x(),
                w.y(),
                w.z(),
                g.surface[0][o],
                g.surface[1][o],
                gx.x(),
                gx.y(),
                gx.z(),
                gy.x(),
                gy.y(),
                gy.z(),
            ]
        });
        Self { signals, origin }
    }
}

/// The kinematics and gradient from interpolated signals (order-major, as
/// [`Knot::signals`]).
fn unpack(out: &[[f64; SIGNALS]; 3]) -> (SeaKinematics, SeaGradient) {
    let v = |o: usize, i: usize| Vec3::new(out[o][i], out[o][i + 1], out[o][i + 2]);
    let k = SeaKinematics {
        surface: SurfaceKinematics {
            elevation_up_m: out[0][0],
            rate_up_m_s: out[1][0],
            accel_up_m_s2: out[2][0],
        },
        water: ParticleKinematics {
            velocity_m_s: v(0, 1),
            acceleration_m_s2: v(1, 1),
        },
        water_jerk_m_s3: v(2, 1),
    };
    let mut g = SeaGradient::default();
    for axis in 0..2 {
        g.surface[axis] = [out[0][4 + axis], out[1][4 + axis], out[2][4 + axis]];
        for (o, w) in g.water[axis].iter_mut().enumerate() {
            *w = v(o, 6 + 3 * axis);
        }
    }
    (k, g)
}

/// The sea at the payload on the coarse grid (module documentation).
pub struct SeaGrid<S: SeaModel> {
    /// At the end of the current interval.
    clock: PhasorClock,
    probe: S::Probe,
    origin: S::SurfacePoint,
    substeps: u32,
    /// Steps since the interval's start (`substeps` at its end).
    j: u32,
    /// The payload's point at the interval's start less the probe's, m,
    /// NED (the track's `D`).
    track_start_m: Vec3<Ned>,
    start: Knot,
    end: Knot,
    /// Hermite weights at `j / K`, `j = 0 ..= K`.
    weights: Vec<Weights>,
    /// Hermite weights at `(j + 1/2) / K`, `j = 0 .. K`.
    mid_weights: Vec<Weights>,
}

impl<S: SeaModel> SeaGrid<S> {
    /// The grid for `sea` from `t = 0` with `substeps` steps of `dt_s` per
    /// interval, the probe at `probe_m` (as given) and the recorded fixed
    /// point at the NED origin. It starts at the end of an empty interval
    /// at `t = 0` (kinematics held, no gradient) so that the first
    /// [`Self::reanchor`] places the probe at `t = 0`.
    pub fn new(sea: &S, dt_s: f64, substeps: u32, probe_m: Vec3<Ned>) -> Result<Self, Error> {
        let k = substeps.max(1);
        let h = f64::from(k) * dt_s;
        let clock = PhasorClock::new(&sea.clock_omega_rad_s(), 0.0, h)?;
        let probe = sea.probe(&clock, probe_m);
        let origin = sea.surface_point(0.0, 0.0);
        let knot = Knot::new(
            &sea.kinematics(&probe, &clock),
            &SeaGradient::default(),
            Self::origin_of(sea, &origin, &clock),
        );
        let at = |s: f64| hermite::weights(s, h);
        Ok(Self {
            clock,
            probe,
            origin,
            substeps: k,
            j: k,
            track_start_m: Vec3::zeros(),
            start: knot,
            end: knot,
            weights: (0..=k).map(|j| at(f64::from(j) / f64::from(k))).collect(),
            mid_weights: (0..k)
                .map(|j| at((f64::from(j) + 0.5) / f64::from(k)))
                .collect(),
        })
    }

    /// Steps per interval.
    pub fn substeps(&self) -> u32 {
        self.substeps
    }

    /// The elevation at the recorded fixed point, its rate and
    /// acceleration (the rates make its interpolant quintic).
    fn origin_of(sea: &S, origin: &S::SurfacePoint, clock: &PhasorClock) -> [f64; 3] {
        let s = sea.surface_at(origin, clock);
        [s.elevation_up_m, s.rate_up_m_s, s.accel_up_m_s2]
    }

    /// The knot at the clock's time at the probe.
    fn knot(&self, sea: &S) -> Knot {
        let (k, g) = sea.kinematics_and_gradient(&self.probe, &self.clock);
        Knot::new(&k, &g, Self::origin_of(sea, &self.origin, &self.clock))
    }

    /// The signals at weights `w`, corrected to the track at fraction `s`.
    fn at(&self, w: &Weights, s: f64) -> SeaKinematics {
        let (k, g) = unpack(&liftsim_core::simd::widest(
            #[inline(always)]
            || hermite::interpolate_all(w, &self.start.signals, &self.end.signals),
        ));
        k + g.change(self.track_start_m * (1.0 - 2.0 * s))
    }

    /// The sea at the payload at the current step.
    pub fn kinematics(&self) -> SeaKinematics {
        let s = f64::from(self.j) / f64::from(self.substeps);
        self.at(&self.weights[self.j as usize], s)
    }

    /// The sea at the payload at the middle of the step that ended at the
    /// current one (`j >= 1`; at `j = 0` the step before the move).
    pub fn midpoint(&self) -> SeaKinematics {
        let j = self.j.max(1) - 1;
        let s = (f64::from(j) + 0.5) / f64::from(self.substeps);
        self.at(&self.mid_weights[j as usize], s)
    }

    /// Surface elevation at the NED origin at the current step, m, up.
    pub fn elevation_at_origin_up_m(&self) -> f64 {
        hermite::interpolate(
            &self.weights[self.j as usize],
            self.start.origin,
            self.end.origin,
        )[0]
    }

    /// One step forward. At the end of an interval without a move the
    /// probe stays and the next interval holds its kinematics there.
    pub fn advance(&mut self, sea: &S) {
        if self.j == self.substeps {
            self.start = self.end;
            self.clock.advance();
            self.end = self.knot(sea);
            self.track_start_m = Vec3::zeros();
            self.j = 0;
        }
        self.j += 1;
    }

    /// Whether the current step ends an interval (the time to move).
    pub fn at_interval_end(&self) -> bool {
        self.j == self.substeps
    }

    /// At the end of an interval: moves the probe to where the payload,
    /// centred at `center_m` moving at `velocity_m_s` (NED), will be half
    /// an interval later (its submerged centroid under the surface
    /// extrapolated as far), starts the next interval there, and returns
    /// the sea at the payload now. Between intervals nothing changes.
    pub fn reanchor<H: HydroForceModel>(
        &mut self,
        sea: &S,
        center_m: Vec3<Ned>,
        velocity_m_s: Vec3<Ned>,
        hydro: &H,
    ) -> SeaKinematics {
        if self.j != self.substeps {
            return self.kinematics();
        }
        let half_s = 0.5 * self.clock.dt_s();
        let c = center_m + velocity_m_s * half_s;
        let (k, g) = sea.move_probe(
            &mut self.probe,
            &self.clock,
            c.x(),
            c.y(),
            |[zeta0, zeta_rate, zeta_acc]| {
                let zeta = zeta0 + half_s * (zeta_rate + 0.5 * half_s * zeta_acc);
                (hydro.submerged_centroid_m(c, zeta).z(), zeta)
            },
        );
        // The move's kinematics start the interval; the fixed point's
        // elevation at this instant is the ending interval's.
        self.start = Knot::new(&k, &g, self.end.origin);
        // The payload's point now: its centroid under the surface at its
        // own horizontal position.
        let p = sea.probe_position_m(&self.probe);
        let dh = Vec3::<Ned>::new(center_m.x() - p.x(), center_m.y() - p.y(), 0.0);
        let zeta = k.surface.elevation_up_m + g.change(dh).surface.elevation_up_m;
        let z = sea.stretched_depth_m(hydro.submerged_centroid_m(center_m, zeta).z(), zeta);
        self.track_start_m = Vec3::new(dh.x(), dh.y(), z - p.z());
        self.clock.advance();
        self.end = self.knot(sea);
        self.j = 0;
        self.kinematics()
    }
}
