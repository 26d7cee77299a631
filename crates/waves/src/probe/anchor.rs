//! An anchor that follows the payload every step without trigonometry.
//!
//! The sea at the payload is `Re{sum_i c_i(x) e^{i w_i t}}` with
//! coefficients that depend on the anchor point `x` only through each
//! component's spatial phasor `e_i = exp(i psi_i)`,
//! `psi_i = phase_i - k_i (x cos dir_i + y sin dir_i)`, and its depth
//! factors `C_i(z)`, `S_i(z)` ([`crate::AnchorFactors`]). Moving the anchor
//! by `(dx, dy, dz)` is exact as
//!
//! ```text
//! e_i  <- e_i exp(-i a_i),              a_i = k_i (dx cos dir_i + dy sin dir_i)
//! C_i  <- C_i cosh b_i - S_i sinh b_i,  b_i = k_i dz
//! S_i  <- S_i cosh b_i - C_i sinh b_i
//! ```
//!
//! (the addition theorems of cosh/sinh of `k (h - z)`; in deep water
//! `C = S = e^{-k z}` and the update is the factor `e^{-b}`). Over one step
//! the payload moves centimetres to a decimetre, so `|a|, |b| < 1` and
//! [`small_sin_cos`] / [`small_sinh_cosh`] take a 7-term Taylor series
//! (no library call): for `|a| <= SMALL_ANGLE = 0.25` the truncation error
//! is at most `1.03 a^14/14! <= 4.4e-20` (cos, cosh) and
//! `1.03 |a|^13/13! <= 2.5e-18` (sin, sinh: 1e-17 of the value), below half
//! an ulp; a larger angle (a fast payload on a long grid step) falls back
//! to the exact `sin_cos` / `sinh`, `cosh`.
//!
//! Each move rounds (a few ulps), and the rounding accumulates like a
//! random walk; every [`RESYNC_MOVES`] moves the factors are recomputed
//! exactly at the tracked anchor ([`crate::WaveRealisation::fill_anchor_factors`]),
//! as [`liftsim_core::phasor::PhasorClock`] resynchronises its phasors, so
//! the drift stays ~1e-14 and the step made by the resync is round-off.
//! Everything is deterministic and allocation-free after construction.

use crate::{AnchorFactors, WaveRealisation};
use liftsim_core::phasor::PhasorClock;

use super::WaveRow;

/// Largest `|angle|` (rad) for the Taylor series of [`small_sin_cos`] and
/// [`small_sinh_cosh`]; beyond it the exact functions are called.
pub const SMALL_ANGLE: f64 = 0.25;

/// Moves between exact recomputations of the factors.
pub const RESYNC_MOVES: u32 = 1000;

/// Taylor coefficients `1/3!` ... `1/11!` and `1/2!` ... `1/12!`
/// (multiplications, not divisions, in the loops).
const S: [f64; 5] = [
    1.0 / 6.0,
    1.0 / 120.0,
    1.0 / 5040.0,
    1.0 / 362_880.0,
    1.0 / 39_916_800.0,
];
const C: [f64; 6] = [
    1.0 / 2.0,
    1.0 / 24.0,
    1.0 / 720.0,
    1.0 / 40_320.0,
    1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
];

/// `(sin a, cos a)`: Taylor series to `a^11` / `a^12` for
/// `|a| <= SMALL_ANGLE` (module documentation), else `a.sin_cos()`.
#[inline(always)]
pub fn small_sin_cos(a: f64) -> (f64, f64) {
    if a.abs() <= SMALL_ANGLE {
        taylor_sin_cos(a)
    } else {
        a.sin_cos()
    }
}

/// `(sinh b, cosh b)`: Taylor series to `b^11` / `b^12` for
/// `|b| <= SMALL_ANGLE` (module documentation), else the library's.
#[inline(always)]
pub fn small_sinh_cosh(b: f64) -> (f64, f64) {
    if b.abs() <= SMALL_ANGLE {
        taylor_sinh_cosh(b)
    } else {
        (b.sinh(), b.cosh())
    }
}

/// The odd and even Taylor series `(a (1 + x/3! + x^2/5! + ...), 1 + x/2! +
/// x^2/4! + ...)` to `a^11` / `a^12`: `(sin a, cos a)` for `x = -a^2`,
/// `(sinh a, cosh a)` for `x = a^2`.
#[inline(always)]
fn taylor(a: f64, x: f64) -> (f64, f64) {
    let s = a * (1.0 + x * (S[0] + x * (S[1] + x * (S[2] + x * (S[3] + x * S[4])))));
    let c = 1.0 + x * (C[0] + x * (C[1] + x * (C[2] + x * (C[3] + x * (C[4] + x * C[5])))));
    (s, c)
}

/// The Taylor series of [`small_sin_cos`] without its range test: for
/// loops whose caller has bounded every angle by [`SMALL_ANGLE`] (no
/// branch per element, so the loop vectorises).
#[inline(always)]
fn taylor_sin_cos(a: f64) -> (f64, f64) {
    taylor(a, -a * a)
}

/// The Taylor series of [`small_sinh_cosh`] without its range test (as
/// [`taylor_sin_cos`]).
#[inline(always)]
fn taylor_sinh_cosh(b: f64) -> (f64, f64) {
    taylor(b, b * b)
}

/// Components per chunk of the loops (the arrays are padded to a multiple
/// with inert components: zero amplitude and wave number).
const CHUNK: usize = 4;

/// Four components' values of one quantity.
type Chunk = [f64; CHUNK];

/// The anchor's factors, moved incrementally. Structure of arrays in
/// chunks of [`CHUNK`] components (component order) so the per-component
/// loops vectorise; each chunk lane keeps its own partial sums, added in
/// a fixed order at the end (deterministic).
#[derive(Clone, Debug)]
pub struct FollowingAnchor {
    /// Number of real components.
    n: usize,
    /// `k_i cos dir_i`, `k_i sin dir_i`, `k_i`, rad/m.
    kx: Vec<Chunk>,
    ky: Vec<Chunk>,
    k: Vec<Chunk>,
    /// Largest wave number, rad/m.
    k_max: f64,
    /// `a_i`, m; `a_i w_i cos dir_i`, `a_i w_i sin dir_i`, `a_i w_i`, m/s.
    amp: Vec<Chunk>,
    awc: Vec<Chunk>,
    aws: Vec<Chunk>,
    aw: Vec<Chunk>,
    /// The factors: spatial phasor (re, im), `C_i`, `S_i`.
    e_re: Vec<Chunk>,
    e_im: Vec<Chunk>,
    ch: Vec<Chunk>,
    sh: Vec<Chunk>,
    /// Tracked anchor: north, east, clamped depth, m (NED).
    x_m: f64,
    y_m: f64,
    z_m: f64,
    moves: u32,
    /// Scratch for the exact factors (no allocation after construction).
    scratch: Vec<AnchorFactors>,
}

/// `f(i)` for every component `i < n`, padded with `pad` to whole chunks.
fn chunked(n: usize, pad: f64, f: impl Fn(usize) -> f64) -> Vec<Chunk> {
    (0..n.div_ceil(CHUNK))
        .map(|c| {
            core::array::from_fn(|j| {
                if c * CHUNK + j < n {
                    f(c * CHUNK + j)
                } else {
                    pad
                }
            })
        })
        .collect()
}

/// The clock's phasors (re, im) and frequencies of chunk `c`, padded with
/// `(1, 0)` and 0.
#[inline(always)]
fn clock_chunk(clock: &PhasorClock, c: usize) -> (Chunk, Chunk, Chunk) {
    let (u, w) = (clock.phasors(), clock.omega_rad_s());
    let i0 = c * CHUNK;
    match (u.get(i0..i0 + CHUNK), w.get(i0..i0 + CHUNK)) {
        (Some(u), Some(w)) => (
            core::array::from_fn(|j| u[j].re),
            core::array::from_fn(|j| u[j].im),
            core::array::from_fn(|j| w[j]),
        ),
        _ => (
            core::array::from_fn(|j| u.get(i0 + j).map_or(1.0, |u| u.re)),
            core::array::from_fn(|j| u.get(i0 + j).map_or(0.0, |u| u.im)),
            core::array::from_fn(|j| w.get(i0 + j).copied().unwrap_or(0.0)),
        ),
    }
}

impl FollowingAnchor {
    /// Exactly at NED (x_m, y_m, z_m) (depth clamped as the waves crate).
    pub fn new(waves: &WaveRealisation, x_m: f64, y_m: f64, z_m: f64) -> Self {
        let c = waves.components();
        let d: Vec<(f64, f64)> = waves.direction_cosines().collect();
        let n = c.len().min(d.len());
        let aw = |i: usize| c[i].amplitude_m * c[i].omega_rad_s;
        let nc = n.div_ceil(CHUNK);
        let mut s = Self {
            n,
            kx: chunked(n, 0.0, |i| c[i].wavenumber_rad_m * d[i].0),
            ky: chunked(n, 0.0, |i| c[i].wavenumber_rad_m * d[i].1),
            k: chunked(n, 0.0, |i| c[i].wavenumber_rad_m),
            k_max: c.iter().map(|c| c.wavenumber_rad_m).fold(0.0, f64::max),
            amp: chunked(n, 0.0, |i| c[i].amplitude_m),
            awc: chunked(n, 0.0, |i| aw(i) * d[i].0),
            aws: chunked(n, 0.0, |i| aw(i) * d[i].1),
            aw: chunked(n, 0.0, aw),
            e_re: vec![[1.0; CHUNK]; nc],
            e_im: vec![[0.0; CHUNK]; nc],
            ch: vec![[1.0; CHUNK]; nc],
            sh: vec![[1.0; CHUNK]; nc],
            x_m,
            y_m,
            z_m: 0.0,
            moves: 0,
            scratch: vec![AnchorFactors::default(); n],
        };
        s.reset(waves, x_m, y_m, z_m);
        s
    }

    /// Recomputes the factors exactly at NED (x_m, y_m, z_m).
    pub fn reset(&mut self, waves: &WaveRealisation, x_m: f64, y_m: f64, z_m: f64) {
        self.x_m = x_m;
        self.y_m = y_m;
        self.z_m = waves.clamped_depth_m(z_m);
        self.moves = 0;
        waves.fill_anchor_factors(x_m, y_m, self.z_m, &mut self.scratch);
        for (i, f) in self.scratch.iter().enumerate() {
            let (c, j) = (i / CHUNK, i % CHUNK);
            self.e_re[c][j] = f.phasor.re;
            self.e_im[c][j] = f.phasor.im;
            self.ch[c][j] = f.cosh_ratio;
            self.sh[c][j] = f.sinh_ratio;
        }
    }

    /// The tracked anchor (north, east, clamped depth), m, NED.
    #[cfg(test)]
    pub fn position_m(&self) -> [f64; 3] {
        [self.x_m, self.y_m, self.z_m]
    }

    /// Moves the anchor horizontally to (x_m, y_m) (phasors only) and
    /// returns the elevation (up) there at the clock's time with its first
    /// two time derivatives (as [`PhasorClock::response`], summed in
    /// another order).
    pub fn move_horizontally(&mut self, x_m: f64, y_m: f64, clock: &PhasorClock) -> [f64; 3] {
        let (dx, dy) = (x_m - self.x_m, y_m - self.y_m);
        self.x_m = x_m;
        self.y_m = y_m;
        // |k (dx cos + dy sin)| <= k_max (|dx| + |dy|): one test for all.
        if self.k_max * (dx.abs() + dy.abs()) <= SMALL_ANGLE {
            liftsim_core::simd::widest(
                #[inline(always)]
                || self.rotate(dx, dy, clock, taylor_sin_cos),
            )
        } else {
            self.rotate(dx, dy, clock, f64::sin_cos)
        }
    }

    #[inline(always)]
    fn rotate(
        &mut self,
        dx: f64,
        dy: f64,
        clock: &PhasorClock,
        sin_cos: impl Fn(f64) -> (f64, f64),
    ) -> [f64; 3] {
        // Two passes, each a plain loop over whole chunks that vectorises:
        // rotate the phasors, then sum the elevation at the clock's time.
        let chunks = self.kx.iter().zip(&self.ky);
        for ((kx, ky), (er, ei)) in chunks.zip(self.e_re.iter_mut().zip(self.e_im.iter_mut())) {
            for j in 0..CHUNK {
                let (s, co) = sin_cos(kx[j] * dx + ky[j] * dy);
                let (r, m) = (er[j] * co + ei[j] * s, ei[j] * co - er[j] * s);
                er[j] = r;
                ei[j] = m;
            }
        }
        let mut val = [0.0; CHUNK];
        let mut rate = [0.0; CHUNK];
        let mut acc = [0.0; CHUNK];
        let chunks = self.amp.iter().zip(self.e_re.iter().zip(&self.e_im));
        for (c, (amp, (er, ei))) in chunks.enumerate() {
            let (ur, ui, w) = clock_chunk(clock, c);
            for j in 0..CHUNK {
                let (r, m) = (er[j], ei[j]);
                let zr = amp[j] * (r * ur[j] - m * ui[j]);
                let zi = amp[j] * (r * ui[j] + m * ur[j]);
                val[j] += zr;
                rate[j] -= w[j] * zi;
                acc[j] -= w[j] * w[j] * zr;
            }
        }
        let sum = |x: Chunk| x.iter().sum::<f64>();
        [sum(val), sum(rate), sum(acc)]
    }

    /// Moves the anchor to NED depth `z_m` (clamped; exact resync every
    /// [`RESYNC_MOVES`] calls) and writes every component's four fused-pass
    /// coefficients (elevation, velocity north, east, up) into `rows`.
    pub fn move_vertically(&mut self, waves: &WaveRealisation, z_m: f64, rows: &mut [WaveRow]) {
        let z = waves.clamped_depth_m(z_m);
        self.moves += 1;
        let dz = if self.moves >= RESYNC_MOVES {
            self.reset(waves, self.x_m, self.y_m, z);
            0.0
        } else {
            let dz = z - self.z_m;
            self.z_m = z;
            dz
        };
        if dz == 0.0 {
            // Nothing to move (clear of the water, or a resync).
        } else if self.k_max * dz.abs() <= SMALL_ANGLE {
            liftsim_core::simd::widest(
                #[inline(always)]
                || self.deepen(dz, taylor_sinh_cosh),
            );
        } else {
            self.deepen(dz, |b| (b.sinh(), b.cosh()));
        }
        liftsim_core::simd::widest(
            #[inline(always)]
            || self.write_rows(rows),
        );
    }

    #[inline(always)]
    fn deepen(&mut self, dz: f64, sinh_cosh: impl Fn(f64) -> (f64, f64)) {
        for ((k, ch), sh) in self.k.iter().zip(&mut self.ch).zip(&mut self.sh) {
            for j in 0..CHUNK {
                let (sb, cb) = sinh_cosh(k[j] * dz);
                let (c, s) = (ch[j] * cb - sh[j] * sb, sh[j] * cb - ch[j] * sb);
                ch[j] = c;
                sh[j] = s;
            }
        }
    }

    /// Writes the rows from the factors, chunk by chunk.
    #[inline(always)]
    fn write_rows(&self, rows: &mut [WaveRow]) {
        let n = self.n.min(rows.len());
        let phasors = self.e_re.iter().zip(&self.e_im);
        let horizontal = self.awc.iter().zip(&self.aws).zip(&self.ch);
        let vertical = self.aw.iter().zip(&self.sh).zip(&self.amp);
        let chunks = phasors.zip(horizontal).zip(vertical);
        for (rc, (((er, ei), ((awc, aws), ch)), ((aw, sh), amp))) in
            rows[..n].chunks_mut(CHUNK).zip(chunks)
        {
            let row = |j: usize| {
                let (hc, hs, v) = (awc[j] * ch[j], aws[j] * ch[j], aw[j] * sh[j]);
                let (a, er, ei) = (amp[j], er[j], ei[j]);
                WaveRow {
                    re: [a * er, hc * er, hs * er, -v * ei],
                    im: [a * ei, hc * ei, hs * ei, v * er],
                }
            };
            // A whole chunk as an array, so that the compiler sees four
            // lanes and vectorises; the last chunk may be shorter.
            if let Ok(full) = <&mut [WaveRow; CHUNK]>::try_from(&mut *rc) {
                for (j, r) in full.iter_mut().enumerate() {
                    *r = row(j);
                }
            } else {
                for (j, r) in rc.iter_mut().enumerate() {
                    *r = row(j);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{RealisationBuilder, Spectrum};
    use nalgebra::Complex;

    #[test]
    fn taylor_series_are_within_their_bound_and_fall_back_beyond() {
        let mut worst = [0.0_f64; 4];
        for j in -3000..=3000 {
            let a = SMALL_ANGLE * f64::from(j) / 3000.0;
            let (s, c) = small_sin_cos(a);
            let (sh, ch) = small_sinh_cosh(a);
            let e = [
                (s - a.sin()).abs(),
                (c - a.cos()).abs(),
                (sh - a.sinh()).abs(),
                (ch - a.cosh()).abs(),
            ];
            for (w, x) in worst.iter_mut().zip(e) {
                *w = w.max(x);
            }
        }
        // Truncation <= 2.5e-18, plus the library's and our rounding.
        assert!(worst.iter().all(|&w| w <= 4.0 * f64::EPSILON), "{worst:?}");
        assert_eq!(small_sin_cos(0.5), 0.5_f64.sin_cos());
        assert_eq!(
            small_sinh_cosh(-0.3),
            ((-0.3_f64).sinh(), (-0.3_f64).cosh())
        );
    }

    /// Following a wandering path for 5 000 small moves (with resyncs, and
    /// across the clamp at the surface) stays within round-off of the exact
    /// coefficients at the end point, in finite and deep water.
    #[test]
    fn following_matches_the_exact_anchor() {
        for depth in [Some(35.0), None] {
            let waves = RealisationBuilder::new(Spectrum::pierson_moskowitz_wp(3.0, 1.05).unwrap())
                .components(60)
                .seed(11)
                .water_depth_m(depth)
                .mean_direction_rad(0.4)
                .build()
                .unwrap();
            let clock = waves.phasor_clock(3.0, 0.01).unwrap();
            let mut f = FollowingAnchor::new(&waves, 1.0, 2.0, 3.0);
            let n = waves.components().len();
            let mut rows = vec![WaveRow::default(); n];
            let (mut x, mut y, mut z) = (1.0, 2.0, 3.0);
            for m in 0..5000 {
                let t = f64::from(m) * 0.01;
                x += 0.01 * (0.7 * t).sin() + 0.04; // up to 5 cm per move (fallback)
                y -= 0.006 * (0.3 * t).cos();
                z = 3.0 * (0.05 * t).sin() + 0.02 * (2.0 * t).sin();
                let el = f.move_horizontally(x, y, &clock);
                let exact_el = clock.response(&waves.point_coefficients(x, y));
                for (g, e) in el.iter().zip(exact_el) {
                    assert!((g - e).abs() < 1e-11, "{g} vs {e}");
                }
                f.move_vertically(&waves, z, &mut rows);
            }
            let el = waves.point_coefficients(x, y);
            let v = waves.velocity_coefficients(x, y, z);
            let mut worst = 0.0_f64;
            for (i, r) in rows.iter().enumerate() {
                let c: Vec<Complex<f64>> = (0..4).map(|j| Complex::new(r.re[j], r.im[j])).collect();
                let exact = [el[i], v.north[i], v.east[i], v.up[i]];
                let scale = exact.iter().map(|e| e.norm()).fold(1e-300, f64::max);
                for (g, e) in c.iter().zip(exact) {
                    worst = worst.max((g - e).norm() / scale);
                }
            }
            assert!(worst < 1e-11, "{depth:?}: relative error {worst:e}");
            assert_eq!(f.position_m()[2], waves.clamped_depth_m(z));
        }
    }
}
