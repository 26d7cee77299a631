//! [`WaveRealisation`] as the engine's sea ([`SeaModel`]): the kinematics
//! at a point that follows the payload, on the shared [`PhasorClock`].
//!
//! A [`WaveProbe`] holds, per component, the four complex coefficients of
//! the elevation and the three particle velocity components at its point
//! ([`WaveRow`]), so that the sea there is `Re{sum_i c_i e^{i w_i t}}`: one
//! fused pass over the components per evaluation, one load of each phasor,
//! the four sums side by side in one array so that the compiler keeps them
//! in SIMD registers. Each sum is accumulated in component order with the
//! same operations as [`PhasorClock::response`], so the result is bitwise
//! four separate calls (`tests` below checks it). The fused pass's third
//! sum of the velocity lanes is the water particle jerk.
//!
//! [`SeaModel::move_probe`] moves the probe incrementally ([`anchor`]:
//! phasor and depth-factor rotations, no trigonometric call for a small
//! move), so the kinematics make no jump larger than one move's motion
//! times their gradient; [`SeaModel::place_probe`] places it exactly.
//! Above the still water level the point's depth is stretched
//! ([`Stretching`]): Wheeler onto the wetted column, or vertical (the
//! still water level's kinematics).

mod anchor;

use liftsim_core::phasor::PhasorClock;
use liftsim_core::wave::{
    ParticleKinematics, SeaGradient, SeaKinematics, SeaModel, SurfaceKinematics,
};
use liftsim_core::{Ned, Vec3};
use nalgebra::Complex;

use self::anchor::FollowingAnchor;
use crate::{Stretching, VelocityCoefficients, WaveRealisation, wheeler_depth_m};

pub use self::anchor::{RESYNC_MOVES, SMALL_ANGLE, small_sin_cos, small_sinh_cosh};

/// Lanes of the fused wave pass: elevation, particle velocity north, east
/// and up.
pub const WAVE_LANES: usize = 4;
const LANE_ELEVATION: usize = 0;
const LANE_NORTH: usize = 1;
const LANE_EAST: usize = 2;
const LANE_UP: usize = 3;

/// One component's factors of the gradient sums: its horizontal wave
/// vector `k (cos dir, sin dir)` (rad/m, NED north and east), and the same
/// times `w` and times `w^2` (`w` its frequency, rad/s), each product
/// taken once, as `(k w)` and `(k (w w))`.
type GradientFactors = [[f64; 2]; 3];

/// One component's coefficients of the fused wave pass, real and
/// imaginary parts split so the lanes are contiguous.
#[derive(Clone, Copy, Debug, Default)]
pub struct WaveRow {
    /// Real parts of the elevation, north, east and up coefficients.
    pub re: [f64; WAVE_LANES],
    /// Imaginary parts of the same.
    pub im: [f64; WAVE_LANES],
}

impl WaveRow {
    /// Adds this component's value, rate and acceleration per lane for
    /// phasor `u` at frequency `w_rad_s` to `sums`: `z = c u` (as
    /// `Complex` multiplies); value Re z, rate -w Im z, acceleration
    /// -(w w) Re z, exactly the arithmetic of [`PhasorClock::response`].
    #[inline(always)]
    pub fn accumulate(&self, u: Complex<f64>, w_rad_s: f64, sums: &mut [[f64; WAVE_LANES]; 3]) {
        let w2 = w_rad_s * w_rad_s;
        let [val, rate, acc] = sums;
        for j in 0..WAVE_LANES {
            let (zr, zi) = self.lane(j, u);
            val[j] += zr;
            rate[j] -= w_rad_s * zi;
            acc[j] -= w2 * zr;
        }
    }

    /// As [`Self::accumulate`], and adds the horizontal gradients of every
    /// lane's value, rate and acceleration to `grad` (`[axis][order][lane]`)
    /// for the component's [`GradientFactors`]: with `z = c u`,
    /// `d/dx Re z = Re(-i k_x z) = k_x Im z`, so the gradient's sums are
    /// `k_x Im z`, its rate `k_x w Re z`, its acceleration `-k_x w^2 Im z`
    /// (and the same with `k_y`). The value sums are bitwise
    /// [`Self::accumulate`]'s.
    #[inline(always)]
    fn accumulate_with_gradient(
        &self,
        u: Complex<f64>,
        w_rad_s: f64,
        factors: &GradientFactors,
        sums: &mut [[f64; WAVE_LANES]; 3],
        grad: &mut [[[f64; WAVE_LANES]; 3]; 2],
    ) {
        let w2 = w_rad_s * w_rad_s;
        let [val, rate, acc] = sums;
        let [k, kw, kw2] = factors;
        for j in 0..WAVE_LANES {
            let (zr, zi) = self.lane(j, u);
            val[j] += zr;
            rate[j] -= w_rad_s * zi;
            acc[j] -= w2 * zr;
            for (axis, g) in grad.iter_mut().enumerate() {
                g[0][j] += k[axis] * zi;
                g[1][j] += kw[axis] * zr;
                g[2][j] -= kw2[axis] * zi;
            }
        }
    }

    /// Lane `j`'s complex value `z = c u` as `(Re z, Im z)`, the arithmetic
    /// of a `Complex` multiply.
    #[inline(always)]
    fn lane(&self, j: usize, u: Complex<f64>) -> (f64, f64) {
        (
            self.re[j] * u.re - self.im[j] * u.im,
            self.re[j] * u.im + self.im[j] * u.re,
        )
    }
}

/// Value, rate and acceleration of every lane at the clock's time: per
/// lane exactly the arithmetic of [`PhasorClock::response`], in the same
/// order, compiled for the CPU's widest SIMD instruction set
/// ([`liftsim_core::simd::widest`]: the same bits on each). Not inlined: with every lane's three sums live the compiler
/// vectorizes the lanes uniformly (inlined, it drops the unused sums and
/// leaves a slower mix of scalar and vector code).
#[inline(never)]
fn responses(rows: &[WaveRow], clock: &PhasorClock) -> [[f64; WAVE_LANES]; 3] {
    liftsim_core::simd::widest(
        #[inline(always)]
        || {
            let mut sums = [[0.0; WAVE_LANES]; 3];
            let (u, w) = (clock.phasors(), clock.omega_rad_s());
            for ((row, u), &w) in rows.iter().zip(u).zip(w) {
                row.accumulate(*u, w, &mut sums);
            }
            sums
        },
    )
}

/// The fused lanes' value, rate and acceleration sums and their horizontal
/// gradients (`[axis][order][lane]`).
type Sums = ([[f64; WAVE_LANES]; 3], [[[f64; WAVE_LANES]; 3]; 2]);

/// As [`responses`], and the horizontal gradients of every lane's value,
/// rate and acceleration (`[axis][order][lane]`,
/// [`WaveRow::accumulate_with_gradient`]). The value sums are bitwise
/// [`responses`]'.
#[inline(never)]
fn responses_with_gradient(
    rows: &[WaveRow],
    factors: &[GradientFactors],
    clock: &PhasorClock,
) -> Sums {
    liftsim_core::simd::widest(
        #[inline(always)]
        || {
            let mut sums = [[0.0; WAVE_LANES]; 3];
            let mut grad = [[[0.0; WAVE_LANES]; 3]; 2];
            let (u, w) = (clock.phasors(), clock.omega_rad_s());
            for (((row, u), &w), f) in rows.iter().zip(u).zip(w).zip(factors) {
                row.accumulate_with_gradient(*u, w, f, &mut sums, &mut grad);
            }
            (sums, grad)
        },
    )
}

/// The [`SeaGradient`] from the fused lanes' gradient sums.
fn gradient_from_sums(grad: [[[f64; WAVE_LANES]; 3]; 2]) -> SeaGradient {
    let mut out = SeaGradient::default();
    for (axis, g) in grad.iter().enumerate() {
        for (order, l) in g.iter().enumerate() {
            out.surface[axis][order] = l[LANE_ELEVATION];
            out.water[axis][order] = Vec3::new(l[LANE_NORTH], l[LANE_EAST], -l[LANE_UP]);
        }
    }
    out
}

/// Surface and water particle kinematics and jerk from the fused lanes'
/// value, rate and acceleration sums.
fn sea_from_sums([val, rate, acc]: [[f64; WAVE_LANES]; 3]) -> SeaKinematics {
    SeaKinematics {
        surface: SurfaceKinematics {
            elevation_up_m: val[LANE_ELEVATION],
            rate_up_m_s: rate[LANE_ELEVATION],
            accel_up_m_s2: acc[LANE_ELEVATION],
        },
        water: ParticleKinematics {
            velocity_m_s: Vec3::new(val[LANE_NORTH], val[LANE_EAST], -val[LANE_UP]),
            acceleration_m_s2: Vec3::new(rate[LANE_NORTH], rate[LANE_EAST], -rate[LANE_UP]),
        },
        water_jerk_m_s3: Vec3::new(acc[LANE_NORTH], acc[LANE_EAST], -acc[LANE_UP]),
    }
}

/// A point of a [`WaveRealisation`] that follows the payload (see the
/// module documentation). No allocation after construction.
#[derive(Clone, Debug)]
pub struct WaveProbe {
    /// The fused pass's coefficients.
    rows: Vec<WaveRow>,
    /// Each component's factors of the gradient sums.
    gradient_factors: Vec<GradientFactors>,
    /// The incremental mover.
    follower: FollowingAnchor,
    /// Scratch for exact placement: elevation and velocity coefficients.
    elevation: Vec<Complex<f64>>,
    velocity: VelocityCoefficients,
    /// Where the kinematics are evaluated (stretched depth), m, NED.
    position_m: Vec3<Ned>,
}

impl WaveProbe {
    /// Where the kinematics are evaluated: the point's horizontal position
    /// and its stretched depth, m, NED.
    pub fn position_m(&self) -> Vec3<Ned> {
        self.position_m
    }

    /// Loads the exact coefficients at `p` (depth as given) into the rows.
    fn load_exact(&mut self, waves: &WaveRealisation, p: Vec3<Ned>) {
        self.position_m = p;
        waves.fill_velocity_coefficients(p.x(), p.y(), p.z(), &mut self.velocity);
        for (i, row) in self.rows.iter_mut().enumerate() {
            let c = [
                self.elevation[i],
                self.velocity.north[i],
                self.velocity.east[i],
                self.velocity.up[i],
            ];
            for (lane, ci) in c.iter().enumerate() {
                row.re[lane] = ci.re;
                row.im[lane] = ci.im;
            }
        }
        self.follower.reset(waves, p.x(), p.y(), p.z());
    }
}

impl WaveRealisation {
    /// The depth at which the kinematics of a point at NED depth `z_m`
    /// under a surface at `elevation_up_m` are evaluated: Wheeler-stretched
    /// onto the wetted column, or vertical stretching (the still water
    /// level's kinematics above it).
    pub fn kinematics_depth_m(&self, z_m: f64, elevation_up_m: f64) -> f64 {
        match self.stretching() {
            Stretching::Wheeler => {
                wheeler_depth_m(z_m, elevation_up_m, self.water_depth_m()).unwrap_or(0.0)
            }
            Stretching::Vertical => z_m.max(0.0),
        }
    }
}

impl SeaModel for WaveRealisation {
    type Probe = WaveProbe;
    type SurfacePoint = Vec<Complex<f64>>;

    fn clock_omega_rad_s(&self) -> Vec<f64> {
        self.components().iter().map(|c| c.omega_rad_s).collect()
    }

    fn probe(&self, _clock: &PhasorClock, p_m: Vec3<Ned>) -> WaveProbe {
        let n = self.components().len();
        let zero = Complex::new(0.0, 0.0);
        let mut probe = WaveProbe {
            rows: vec![WaveRow::default(); n],
            gradient_factors: (0..n)
                .map(|i| {
                    let (cd, sd) = self.direction_cos_sin(i);
                    let c = &self.components()[i];
                    let (k, w) = (c.wavenumber_rad_m, c.omega_rad_s);
                    let kxy = [k * cd, k * sd];
                    let w2 = w * w;
                    [kxy, kxy.map(|k| k * w), kxy.map(|k| k * w2)]
                })
                .collect(),
            follower: FollowingAnchor::new(self, p_m.x(), p_m.y(), p_m.z()),
            elevation: vec![zero; n],
            velocity: VelocityCoefficients {
                north: vec![zero; n],
                east: vec![zero; n],
                up: vec![zero; n],
            },
            position_m: p_m,
        };
        self.fill_point_coefficients(p_m.x(), p_m.y(), &mut probe.elevation);
        probe.load_exact(self, p_m);
        probe
    }

    fn place_probe(
        &self,
        probe: &mut WaveProbe,
        clock: &PhasorClock,
        x_m: f64,
        y_m: f64,
        depth_m: impl FnOnce([f64; 3]) -> (f64, f64),
    ) {
        self.fill_point_coefficients(x_m, y_m, &mut probe.elevation);
        let (z, zeta) = depth_m(clock.response(&probe.elevation));
        let z = self.kinematics_depth_m(z, zeta);
        probe.load_exact(self, Vec3::new(x_m, y_m, z));
    }

    fn move_probe(
        &self,
        probe: &mut WaveProbe,
        clock: &PhasorClock,
        x_m: f64,
        y_m: f64,
        depth_m: impl FnOnce([f64; 3]) -> (f64, f64),
    ) -> (SeaKinematics, SeaGradient) {
        let surface = probe.follower.move_horizontally(x_m, y_m, clock);
        let (z, zeta) = depth_m(surface);
        let z = self.kinematics_depth_m(z, zeta);
        probe.position_m = Vec3::new(x_m, y_m, z);
        probe.follower.move_vertically(self, z, &mut probe.rows);
        self.kinematics_and_gradient(probe, clock)
    }

    fn kinematics(&self, probe: &WaveProbe, clock: &PhasorClock) -> SeaKinematics {
        sea_from_sums(responses(&probe.rows, clock))
    }

    fn kinematics_and_gradient(
        &self,
        probe: &WaveProbe,
        clock: &PhasorClock,
    ) -> (SeaKinematics, SeaGradient) {
        let (sums, grad) = responses_with_gradient(&probe.rows, &probe.gradient_factors, clock);
        (sea_from_sums(sums), gradient_from_sums(grad))
    }

    fn probe_position_m(&self, probe: &WaveProbe) -> Vec3<Ned> {
        probe.position_m
    }

    fn stretched_depth_m(&self, z_m: f64, elevation_up_m: f64) -> f64 {
        self.kinematics_depth_m(z_m, elevation_up_m)
    }

    fn surface_point(&self, x_m: f64, y_m: f64) -> Vec<Complex<f64>> {
        self.point_coefficients(x_m, y_m)
    }

    fn surface_at(&self, point: &Vec<Complex<f64>>, clock: &PhasorClock) -> SurfaceKinematics {
        let [elevation_up_m, rate_up_m_s, accel_up_m_s2] = clock.response(point);
        SurfaceKinematics {
            elevation_up_m,
            rate_up_m_s,
            accel_up_m_s2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{RealisationBuilder, Spectrum};

    fn sea(depth_m: Option<f64>) -> WaveRealisation {
        RealisationBuilder::new(Spectrum::pierson_moskowitz_wp(3.0, 1.05).unwrap())
            .components(37)
            .seed(3)
            .water_depth_m(depth_m)
            .mean_direction_rad(1.2)
            .build()
            .unwrap()
    }

    /// The fused pass gives bitwise what four separate responses give, and
    /// placing the probe changes the kinematics to the new point's.
    #[test]
    fn fused_wave_pass_is_bitwise_the_separate_responses() {
        let waves = sea(Some(40.0));
        let mut clock = waves.phasor_clock(0.0, 0.005).unwrap();
        let p = Vec3::new(3.0, -7.0, 1.5);
        let mut probe = waves.probe(&clock, p);
        for n in 0..300 {
            if n == 150 {
                let before = waves.kinematics(&probe, &clock);
                waves.place_probe(&mut probe, &clock, -4.0, 20.0, |_| (0.2, 0.0));
                let after = waves.kinematics(&probe, &clock);
                assert_ne!(before.surface.elevation_up_m, after.surface.elevation_up_m);
            }
            let got = waves.kinematics(&probe, &clock);
            let q = probe.position_m();
            let el = waves.point_coefficients(q.x(), q.y());
            let v = waves.velocity_coefficients(q.x(), q.y(), q.z());
            let [e, er, ea] = clock.response(&el);
            let [vn, an, jn] = clock.response(&v.north);
            let [ve, ae, je] = clock.response(&v.east);
            let [vu, au, ju] = clock.response(&v.up);
            assert_eq!(
                [
                    got.surface.elevation_up_m,
                    got.surface.rate_up_m_s,
                    got.surface.accel_up_m_s2
                ],
                [e, er, ea]
            );
            assert_eq!(got.water.velocity_m_s, Vec3::new(vn, ve, -vu));
            assert_eq!(got.water.acceleration_m_s2, Vec3::new(an, ae, -au));
            assert_eq!(got.water_jerk_m_s3, Vec3::new(jn, je, -ju));
            clock.advance();
        }
    }

    /// Moving the probe along a path stays within round-off of placing it
    /// exactly at the same points, with the same stretching.
    #[test]
    fn moving_matches_exact_placement() {
        for depth in [Some(35.0), None] {
            let waves = sea(depth);
            let mut clock = waves.phasor_clock(0.0, 0.01).unwrap();
            let mut moved = waves.probe(&clock, Vec3::new(-5.0, 20.0, -1.0));
            let mut exact = moved.clone();
            for n in 0..1500 {
                let t = f64::from(n) * 0.01;
                let (x, y) = (-5.0 + 0.3 * t.sin(), 20.0 + 0.1 * t);
                let depth_rule = |[z0, _, _]: [f64; 3]| (-1.0 + 0.02 * t, z0);
                let (k, g) = waves.move_probe(&mut moved, &clock, x, y, depth_rule);
                assert_eq!(
                    format!("{:?}", (k, g)),
                    format!("{:?}", waves.kinematics_and_gradient(&moved, &clock))
                );
                waves.place_probe(&mut exact, &clock, x, y, depth_rule);
                let e = waves.kinematics(&exact, &clock);
                let d = (e.water.velocity_m_s - k.water.velocity_m_s).norm()
                    + (e.water.acceleration_m_s2 - k.water.acceleration_m_s2).norm()
                    + (e.surface.elevation_up_m - k.surface.elevation_up_m).abs();
                assert!(d < 1e-11, "step {n}: {d:e}");
                assert!((exact.position_m() - moved.position_m()).norm() < 1e-11);
                clock.advance();
            }
        }
    }

    /// The gradients match central differences of the exact kinematics in
    /// every direction (x, y measured; z from the potential-flow
    /// identities), for every order, finite and deep water; the value
    /// part is bitwise [`SeaModel::kinematics`].
    #[test]
    fn gradients_match_central_differences() {
        let flat = |k: &SeaKinematics| {
            let (s, w, j) = (k.surface, k.water, k.water_jerk_m_s3);
            let mut v = vec![s.elevation_up_m, s.rate_up_m_s, s.accel_up_m_s2];
            for q in [w.velocity_m_s, w.acceleration_m_s2, j] {
                v.extend([q.x(), q.y(), q.z()]);
            }
            v
        };
        for depth in [Some(30.0), None] {
            let waves = sea(depth);
            let mut clock = waves.phasor_clock(0.0, 0.37).unwrap();
            let p = Vec3::new(3.0, -7.0, 2.5);
            let probe = waves.probe(&clock, p);
            let h = 1e-3;
            for _ in 0..20 {
                let (k, g) = waves.kinematics_and_gradient(&probe, &clock);
                assert_eq!(
                    format!("{k:?}"),
                    format!("{:?}", waves.kinematics(&probe, &clock))
                );
                let scale = flat(&k).iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                for axis in 0..3 {
                    let mut e = [0.0; 3];
                    e[axis] = h;
                    let d = Vec3::new(e[0], e[1], e[2]);
                    let at =
                        |q: Vec3<Ned>| flat(&waves.kinematics(&waves.probe(&clock, q), &clock));
                    let (plus, minus) = (at(p + d), at(p + d * -1.0));
                    let mut want = flat(&g.change(d));
                    if axis == 2 {
                        // The surface has no vertical gradient.
                        want[..3].fill(0.0);
                    }
                    for (i, w) in want.iter().enumerate() {
                        let fd = if axis == 2 && i < 3 {
                            0.0
                        } else {
                            0.5 * (plus[i] - minus[i])
                        };
                        assert!(
                            (fd - w).abs() < 1e-8 * scale,
                            "depth {depth:?} axis {axis} field {i}: {fd:e} vs {w:e}"
                        );
                    }
                    assert!(want.iter().any(|w| w.abs() > 1e-5 * scale), "axis {axis}");
                }
                clock.advance();
            }
        }
    }
}
