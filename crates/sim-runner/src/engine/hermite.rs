//! Quintic Hermite interpolation inside one interval of a coarse grid:
//! value, first and second derivative at the fractions `j / K` of the
//! interval, from value, rate and acceleration at both ends.
//!
//! With `s = (t - t0) / H` and the basis
//!
//! ```text
//! H0 = 1 - 10 s^3 + 15 s^4 - 6 s^5          H1 = 1 - H0
//! H2 = s - 6 s^3 + 8 s^4 - 3 s^5            H3 = -4 s^3 + 7 s^4 - 3 s^5
//! H4 = (s^2 - 3 s^3 + 3 s^4 - s^5) / 2      H5 = (s^3 - 2 s^4 + s^5) / 2
//! ```
//!
//! the interpolant is `p = f0 H0 + f1 H1 + H (f0' H2 + f1' H3) + H^2 (f0''
//! H4 + f1'' H5)`. It is exact for polynomials up to degree 5; for a
//! harmonic of frequency `omega` its value is off by at most `(omega
//! H)^6 / 46080` of the amplitude (the remainder `f^(6) (t - t0)^3 (t -
//! t1)^3 / 720` at the interval's middle), its rate by O(`(omega H)^5`)
//! and its acceleration by O(`(omega H)^4`) of the amplitude's rate and
//! acceleration. The unit tests check the exactness and these orders.

/// Weights of `[f0, f1, f0', f1', f0'', f1'']` for the value, the rate and
/// the acceleration at one fraction of the interval (the interval length
/// folded in).
pub type Weights = [[f64; 6]; 3];

/// The weights at `s` in `[0, 1]` of an interval of length `h_s`.
pub fn weights(s: f64, h_s: f64) -> Weights {
    let (s2, s3, s4, s5) = (s * s, s * s * s, s * s * s * s, s * s * s * s * s);
    let b = [
        1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5,
        10.0 * s3 - 15.0 * s4 + 6.0 * s5,
        s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
        -4.0 * s3 + 7.0 * s4 - 3.0 * s5,
        0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5),
        0.5 * (s3 - 2.0 * s4 + s5),
    ];
    let d = [
        -30.0 * s2 + 60.0 * s3 - 30.0 * s4,
        30.0 * s2 - 60.0 * s3 + 30.0 * s4,
        1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4,
        -12.0 * s2 + 28.0 * s3 - 15.0 * s4,
        0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4),
        0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4),
    ];
    let dd = [
        -60.0 * s + 180.0 * s2 - 120.0 * s3,
        60.0 * s - 180.0 * s2 + 120.0 * s3,
        -36.0 * s + 96.0 * s2 - 60.0 * s3,
        -24.0 * s + 84.0 * s2 - 60.0 * s3,
        0.5 * (2.0 - 18.0 * s + 36.0 * s2 - 20.0 * s3),
        0.5 * (6.0 * s - 24.0 * s2 + 20.0 * s3),
    ];
    // d/dt = (1/H) d/ds: basis k multiplies H^(k/2) f^(k/2).
    let h = h_s;
    let scale = |v: [f64; 6], p: i32| {
        let mut out = [0.0; 6];
        for (k, o) in out.iter_mut().enumerate() {
            *o = v[k] * h.powi((k / 2) as i32 - p);
        }
        out
    };
    [scale(b, 0), scale(d, 1), scale(dd, 2)]
}

/// Value, rate and acceleration from `f0 = [value, rate, accel]` at the
/// interval's start and `f1` at its end, with weights `w` ([`weights`]).
#[inline]
pub fn interpolate(w: &Weights, f0: [f64; 3], f1: [f64; 3]) -> [f64; 3] {
    let one = |f: [f64; 3]| f.map(|v| [v]);
    interpolate_all(w, &one(f0), &one(f1)).map(|[v]| v)
}

/// Values, rates and accelerations of `N` signals at once, given
/// order-major at both ends (`f[order][signal]`), with weights `w`: each
/// output the weights' dot product with the start's and end's value, rate
/// and acceleration, in that order, in loops over the signals that
/// vectorise ([`interpolate`] is the one-signal case). Always inlined, so
/// that a caller's [`liftsim_core::simd::widest`] compiles it for the
/// CPU's widest SIMD set (the same bits on each).
#[inline(always)]
pub fn interpolate_all<const N: usize>(
    w: &Weights,
    f0: &[[f64; N]; 3],
    f1: &[[f64; N]; 3],
) -> [[f64; N]; 3] {
    let mut out = [[0.0; N]; 3];
    for (o, r) in out.iter_mut().zip(w) {
        for (s, v) in o.iter_mut().enumerate() {
            *v = r[0] * f0[0][s]
                + r[1] * f1[0][s]
                + r[2] * f0[1][s]
                + r[3] * f1[1][s]
                + r[4] * f0[2][s]
                + r[5] * f1[2][s];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Many signals at once are bitwise one at a time.
    #[test]
    fn all_signals_at_once_are_bitwise_one_at_a_time() {
        let f0 = [[0.3, -1.7, 2.9], [4.1, 0.05, -0.6], [9.0, -3.3, 0.7]];
        let f1 = [[-0.2, 1.1, 2.0], [3.9, -0.45, 0.6], [8.0, 2.5, -0.1]];
        for j in 0..=7 {
            let w = weights(f64::from(j) / 7.0, 0.05);
            let all = interpolate_all(&w, &f0, &f1);
            for s in 0..3 {
                let one = interpolate(
                    &w,
                    [f0[0][s], f0[1][s], f0[2][s]],
                    [f1[0][s], f1[1][s], f1[2][s]],
                );
                assert_eq!([all[0][s], all[1][s], all[2][s]], one);
            }
        }
    }

    /// Exact (to rounding) for every polynomial up to degree 5, at every
    /// fraction, for the value, the rate and the acceleration; not for
    /// degree 6.
    #[test]
    fn exact_to_degree_five() {
        let (t0, h) = (0.4, 0.3);
        for p in 0..=6_i32 {
            let der = |t: f64, k: i32| -> f64 {
                if p < k {
                    return 0.0;
                }
                let c: i32 = (0..k).map(|i| p - i).product();
                f64::from(c) * t.powi(p - k)
            };
            let at = |t: f64| [der(t, 0), der(t, 1), der(t, 2)];
            let mut worst: f64 = 0.0;
            for j in 0..=10 {
                let s = f64::from(j) / 10.0;
                let got = interpolate(&weights(s, h), at(t0), at(t0 + h));
                let want = at(t0 + s * h);
                for k in 0..3 {
                    worst = worst.max((got[k] - want[k]).abs());
                }
            }
            assert_eq!(worst < 1e-11, p <= 5, "degree {p}: worst error {worst:e}");
        }
    }

    /// For a harmonic the errors of value, rate and acceleration fall as
    /// H^6, H^5 and H^4: halving H divides them by about 64, 32 and 16.
    #[test]
    fn orders_for_a_harmonic() {
        let w = 2.0_f64;
        let f = |t: f64| [(w * t).sin(), w * (w * t).cos(), -w * w * (w * t).sin()];
        let worst = |h: f64| {
            let mut e = [0.0_f64; 3];
            for j in 0..=20 {
                let s = f64::from(j) / 20.0;
                let got = interpolate(&weights(s, h), f(0.3), f(0.3 + h));
                let want = f(0.3 + s * h);
                for k in 0..3 {
                    e[k] = e[k].max((got[k] - want[k]).abs());
                }
            }
            e
        };
        let (a, b) = (worst(0.1), worst(0.05));
        for (k, order) in [6.0, 5.0, 4.0].into_iter().enumerate() {
            let observed = (a[k] / b[k]).log2();
            assert!(
                (observed - order).abs() < 0.3,
                "derivative {k}: order {observed} (errors {:e}, {:e})",
                a[k],
                b[k]
            );
        }
        // The value's bound (omega H)^6 / 46080 of the amplitude.
        assert!(a[0] <= (w * 0.1_f64).powi(6) / 46080.0 * 1.01, "{:e}", a[0]);
    }
}
