//! Statistics over the seeds of a case: mean, sample standard deviation,
//! extremes, and the Gumbel (type I extreme value) fit of per-seed maxima
//! whose mode is the most probable maximum (MPM).
//!
//! Gumbel for maxima: `F(x) = exp(-exp(-(x - mu) / beta))`, mode `mu`,
//! mean `mu + gamma beta`, variance `pi^2 beta^2 / 6`. The fit is by
//! maximum likelihood (the likelihood equations solved for `beta` by
//! bisection, the root being unique), starting from and falling back to
//! the method of moments. Sums run in seed order, so the result does not
//! depend on the thread count.

/// Euler-Mascheroni constant.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Mean, sample standard deviation and extremes of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Sample size.
    pub n: usize,
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation (divisor n - 1; 0 for n = 1).
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

/// Moments of a non-empty sample of finite values; `None` when empty.
pub fn moments(x: &[f64]) -> Option<Moments> {
    let n = x.len();
    if n == 0 {
        return None;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let ss: f64 = x.iter().map(|v| (v - mean) * (v - mean)).sum();
    let std = if n > 1 {
        (ss / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some(Moments {
        n,
        mean,
        std,
        min,
        max,
    })
}

/// A Gumbel distribution for maxima.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gumbel {
    /// Location `mu`, also the mode: the most probable maximum.
    pub location: f64,
    /// Scale `beta` >= 0 (0 for a degenerate sample).
    pub scale: f64,
}

/// Method-of-moments fit: `beta = s sqrt(6) / pi`, `mu = mean - gamma
/// beta`. `None` for an empty sample.
pub fn gumbel_moments(x: &[f64]) -> Option<Gumbel> {
    let m = moments(x)?;
    let scale = m.std * 6f64.sqrt() / std::f64::consts::PI;
    Some(Gumbel {
        location: m.mean - EULER_GAMMA * scale,
        scale,
    })
}

/// Maximum-likelihood fit. With `y = x - min(x)`, `beta` solves
/// `beta = mean(y) - sum(y w) / sum(w)`, `w = exp(-y / beta)`, and
/// `mu = min(x) - beta ln(mean(w))`. A sample of one value, or of equal
/// values, gives `beta = 0`, `mu` = that value. `None` for an empty
/// sample.
pub fn gumbel_mle(x: &[f64]) -> Option<Gumbel> {
    let m = moments(x)?;
    if m.n < 2 || m.max == m.min {
        return Some(Gumbel {
            location: m.mean,
            scale: 0.0,
        });
    }
    let lo_x = m.min;
    let y_mean = m.mean - lo_x;
    let g = |beta: f64| -> f64 {
        let (mut sw, mut syw) = (0.0, 0.0);
        for v in x {
            let y = v - lo_x;
            let w = (-y / beta).exp();
            sw += w;
            syw += y * w;
        }
        beta - y_mean + syw / sw
    };
    // g increases from -mean(y) (beta -> 0) to +inf: bracket, then bisect.
    let start = gumbel_moments(x)
        .map_or(m.std, |g| g.scale)
        .max(f64::MIN_POSITIVE);
    let mut hi = start;
    let mut tries = 0;
    while g(hi) <= 0.0 {
        hi *= 2.0;
        tries += 1;
        if tries > 200 || !hi.is_finite() {
            return gumbel_moments(x);
        }
    }
    let mut lo = hi;
    tries = 0;
    while g(lo) > 0.0 {
        lo *= 0.5;
        tries += 1;
        if tries > 2000 || lo == 0.0 {
            return gumbel_moments(x);
        }
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let beta = 0.5 * (lo + hi);
    let mean_w = x.iter().map(|v| (-(v - lo_x) / beta).exp()).sum::<f64>() / m.n as f64;
    Some(Gumbel {
        location: lo_x - beta * mean_w.ln(),
        scale: beta,
    })
}

/// Most probable maximum of a metric from its per-seed maxima (Gumbel MLE
/// mode). For per-seed minima (`most_probable_minimum`), the fit is of the
/// negated values.
pub fn most_probable_maximum(x: &[f64]) -> Option<f64> {
    gumbel_mle(x).map(|g| g.location)
}

/// Most probable minimum from per-seed minima: `-MPM(-x)`.
pub fn most_probable_minimum(x: &[f64]) -> Option<f64> {
    let neg: Vec<f64> = x.iter().map(|v| -v).collect();
    most_probable_maximum(&neg).map(|m| -m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn gumbel_sample(mu: f64, beta: f64, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                let u: f64 = rng.random_range(f64::EPSILON..1.0);
                mu - beta * (-u.ln()).ln()
            })
            .collect()
    }

    #[test]
    fn moments_of_a_known_sample() {
        let m = moments(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!(m.mean, 5.0);
        // Sum of squares 32, n - 1 = 7.
        assert!((m.std - (32.0f64 / 7.0).sqrt()).abs() < 1e-15);
        assert_eq!((m.min, m.max), (2.0, 9.0));
        assert!(moments(&[]).is_none());
    }

    #[test]
    fn mle_recovers_a_known_gumbel_within_four_standard_errors() {
        // Asymptotic standard errors of the Gumbel MLE: sd(mu) = 1.053
        // beta / sqrt(n), sd(beta) = 0.780 beta / sqrt(n).
        let (mu, beta, n) = (250_000.0, 12_000.0, 4000);
        for seed in 1..=3 {
            let x = gumbel_sample(mu, beta, n, seed);
            let g = gumbel_mle(&x).unwrap();
            let se_mu = 1.053 * beta / (n as f64).sqrt();
            let se_beta = 0.780 * beta / (n as f64).sqrt();
            liftsim_validation::check!(
                id: "campaign.stats.gumbel_mle_location",
                what: "Gumbel MLE location of 3 seeded samples of 4000 (mu 250 kN, beta 12 kN)",
                reference: "analytic: the generating distribution, in asymptotic standard errors 1.053 beta / sqrt n",
                unit: "standard errors",
                measured: (g.location - mu).abs() / se_mu,
                at_most: 4.0,
                "{g:?}"
            );
            liftsim_validation::check!(
                id: "campaign.stats.gumbel_mle_scale",
                what: "Gumbel MLE scale of the same samples",
                reference: "analytic: the generating distribution, in asymptotic standard errors 0.780 beta / sqrt n",
                unit: "standard errors",
                measured: (g.scale - beta).abs() / se_beta,
                at_most: 4.0,
                "{g:?}"
            );
            let mm = gumbel_moments(&x).unwrap();
            assert!((mm.location - mu).abs() < 6.0 * se_mu, "{mm:?}");
        }
    }

    #[test]
    fn mle_satisfies_the_likelihood_equations() {
        // d lnL / d mu = 0  <=>  sum exp(-(x - mu) / beta) = n;
        // d lnL / d beta = 0 <=> sum z (1 - exp(-z)) = n, z = (x - mu)/beta.
        let x = gumbel_sample(3.0, 0.5, 20, 9);
        let g = gumbel_mle(&x).unwrap();
        let z: Vec<f64> = x.iter().map(|v| (v - g.location) / g.scale).collect();
        let s1: f64 = z.iter().map(|z| (-z).exp()).sum();
        let s2: f64 = z.iter().map(|z| z * (1.0 - (-z).exp())).sum();
        liftsim_validation::check!(
            id: "campaign.stats.gumbel_likelihood_equations",
            what: "likelihood equations at the fitted Gumbel (n = 20)",
            reference: "analytic: sum exp(-z) = n and sum z (1 - exp(-z)) = n at the MLE",
            unit: "-",
            measured: (s1 - 20.0).abs().max((s2 - 20.0).abs()),
            at_most: 1e-9,
            "{s1} {s2}"
        );
    }

    #[test]
    fn moments_fit_matches_its_definition() {
        let x = [1.0, 2.0, 3.0, 4.0];
        let g = gumbel_moments(&x).unwrap();
        let s = (5.0f64 / 3.0).sqrt();
        let beta = s * 6f64.sqrt() / std::f64::consts::PI;
        assert!((g.scale - beta).abs() < 1e-15);
        assert!((g.location - (2.5 - EULER_GAMMA * beta)).abs() < 1e-15);
    }

    #[test]
    fn degenerate_samples() {
        assert_eq!(most_probable_maximum(&[7.0]), Some(7.0));
        assert_eq!(most_probable_maximum(&[7.0, 7.0, 7.0]), Some(7.0));
        assert_eq!(most_probable_maximum(&[]), None);
        // Minima: the mirror image.
        let x = gumbel_sample(0.0, 1.0, 50, 4);
        let neg: Vec<f64> = x.iter().map(|v| -v).collect();
        assert_eq!(
            most_probable_minimum(&neg),
            most_probable_maximum(&x).map(|m| -m)
        );
    }
}
