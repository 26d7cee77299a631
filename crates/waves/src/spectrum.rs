//! One-sided wave spectra S(omega), m^2 s/rad, and their parameters.
//!
//! * Pierson-Moskowitz, two-parameter (Hs, Tp) form
//!   `S(w) = (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (wp/w)^4)`, `wp = 2 pi / Tp`;
//!   also from `wp` directly (the thesis's Table 5.1 gives `wp`: its
//!   "average period (omega_0)" column is the peak frequency, see
//!   docs/theory.md, C12).
//! * The ITTC / MSS "modified Pierson-Moskowitz" parametrisations by the
//!   mean period T1, the zero-crossing period Tz or the modal period T0
//!   ([`ModifiedPmPeriod`]). They are the same two-parameter family
//!   `A w^-5 exp(-B w^-4)`; the literature's rounded period ratios
//!   (`Tz = 0.710 T0`, `Tz = 0.921 T1`, `A = 173 Hs^2/T1^4`, ...) are replaced
//!   here by the exact ratios of that family, so that the stated period is
//!   the spectrum's period and `4 sqrt(m0) = Hs` exactly.
//! * JONSWAP: `S_J(w) = C(gamma) S_PM(w) gamma^r`,
//!   `r = exp(-(w - wp)^2 / (2 sigma^2 wp^2))`, `sigma = 0.07` for `w <= wp`,
//!   `0.09` above. `C(gamma)` is computed numerically (Simpson quadrature
//!   of `S_PM (gamma^r - 1)`, relative error < 1e-10) so that
//!   `4 sqrt(m0) = Hs`; the usual closed form `1 - 0.287 ln(gamma)` is only
//!   an approximation (about 1 % off at gamma = 3.3) and is not used.
//!   Without a gamma, the DNV-RP-C205 rule [`dnv_gamma`] gives it from
//!   `Tp / sqrt(Hs)`.

use core::f64::consts::PI;

use liftsim_core::check;

use crate::error::{Result, invalid};
use crate::quadrature::simpson;

/// Gamma(3/4), for the mean period T1 of the Pierson-Moskowitz family.
const GAMMA_3_4: f64 = 1.225_416_702_465_177;
/// JONSWAP peak width below the peak frequency.
pub const JONSWAP_SIGMA_A: f64 = 0.07;
/// JONSWAP peak width above the peak frequency.
pub const JONSWAP_SIGMA_B: f64 = 0.09;
/// Largest accepted JONSWAP peak enhancement factor.
pub const GAMMA_MAX: f64 = 20.0;

/// Which spectral shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SpectrumKind {
    /// Pierson-Moskowitz (fully developed sea).
    PiersonMoskowitz,
    /// JONSWAP (fetch-limited sea, peak enhancement gamma).
    Jonswap,
}

impl SpectrumKind {
    /// The name used on the command line and in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            Self::PiersonMoskowitz => "pierson-moskowitz",
            Self::Jonswap => "jonswap",
        }
    }
}

impl core::str::FromStr for SpectrumKind {
    type Err = crate::Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "pierson-moskowitz" | "pm" => Ok(Self::PiersonMoskowitz),
            "jonswap" => Ok(Self::Jonswap),
            other => Err(invalid(
                "kind",
                other,
                "must be pierson-moskowitz (or pm) or jonswap",
            )),
        }
    }
}

/// The period that parametrises a modified (ITTC / MSS) Pierson-Moskowitz
/// spectrum, s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ModifiedPmPeriod {
    /// Mean period `T1 = 2 pi m0 / m1`, s.
    T1(f64),
    /// Zero-crossing period `Tz = 2 pi sqrt(m0 / m2)`, s.
    Tz(f64),
    /// Modal (peak) period `T0 = 2 pi / wp`, s.
    T0(f64),
}

/// Periods and height derived from the spectral moments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralParameters {
    /// Significant wave height `Hm0 = 4 sqrt(m0)`, m.
    pub hm0_m: f64,
    /// Peak period `2 pi / wp` (the argmax of S), s.
    pub tp_s: f64,
    /// Mean period `Tm01 = 2 pi m0 / m1`, s.
    pub tm01_s: f64,
    /// Zero up-crossing period `Tz = Tm02 = 2 pi sqrt(m0 / m2)`, s.
    pub tz_s: f64,
    /// Energy period `Te = Tm-10 = 2 pi m_-1 / m0`, s.
    pub te_s: f64,
}

/// A one-sided wave spectrum S(omega), m^2 s/rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spectrum {
    kind: SpectrumKind,
    hs_m: f64,
    wp_rad_s: f64,
    gamma: f64,
    /// JONSWAP normalisation C(gamma); 1 for Pierson-Moskowitz.
    norm: f64,
}

/// DNV-RP-C205 (sec. 3.5.5.5) peak enhancement factor from `Tp / sqrt(Hs)`
/// (Tp in s, Hs in m): 5 up to 3.6, `exp(5.75 - 1.15 Tp/sqrt(Hs))` between
/// 3.6 and 5, 1 from 5 on.
pub fn dnv_gamma(hs_m: f64, tp_s: f64) -> Result<f64> {
    check::positive("hs_m", hs_m)?;
    check::positive("tp_s", tp_s)?;
    let phi = tp_s / hs_m.sqrt();
    Ok(if phi <= 3.6 {
        5.0
    } else if phi < 5.0 {
        (5.75 - 1.15 * phi).exp()
    } else {
        1.0
    })
}

/// Dimensionless Pierson-Moskowitz shape: `S_PM(w) = Hs^2 / wp * pm_shape(w / wp)`.
fn pm_shape(x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let x4 = x * x * x * x;
    5.0 / 16.0 / (x4 * x) * (-1.25 / x4).exp()
}

/// `gamma^r(x)` of the JONSWAP peak enhancement at `x = w / wp`.
fn peak_factor(ln_gamma: f64, x: f64) -> f64 {
    if ln_gamma == 0.0 {
        return 1.0;
    }
    let sigma = if x <= 1.0 {
        JONSWAP_SIGMA_A
    } else {
        JONSWAP_SIGMA_B
    };
    let d = x - 1.0;
    (ln_gamma * (-d * d / (2.0 * sigma * sigma)).exp()).exp()
}

/// JONSWAP normalisation `C(gamma) = (1/16) / (1/16 + I)`,
/// `I = int pm_shape(x) (gamma^r(x) - 1) dx` by Simpson on each side of the
/// peak (the integrand's second derivative jumps at x = 1). Outside
/// [0.2, 2.5] the integrand is below 1e-28.
fn jonswap_norm(gamma: f64) -> f64 {
    let lg = gamma.ln();
    let f = |x: f64| pm_shape(x) * (peak_factor(lg, x) - 1.0);
    let i = simpson(f, 0.2, 1.0, 4000) + simpson(f, 1.0, 2.5, 6000);
    (1.0 / 16.0) / (1.0 / 16.0 + i)
}

fn check_gamma(gamma: f64) -> Result<f64> {
    if gamma.is_finite() && (1.0..=GAMMA_MAX).contains(&gamma) {
        Ok(gamma)
    } else {
        Err(invalid(
            "gamma",
            gamma,
            "must be finite and within [1, 20] (1 gives Pierson-Moskowitz)",
        ))
    }
}

impl Spectrum {
    /// Pierson-Moskowitz from significant wave height `hs_m` (m) and peak
    /// period `tp_s` (s).
    pub fn pierson_moskowitz(hs_m: f64, tp_s: f64) -> Result<Self> {
        check::positive("tp_s", tp_s)?;
        Self::pierson_moskowitz_wp(hs_m, 2.0 * PI / tp_s)
    }

    /// Pierson-Moskowitz from `hs_m` (m) and peak frequency `wp_rad_s`
    /// (rad/s).
    pub fn pierson_moskowitz_wp(hs_m: f64, wp_rad_s: f64) -> Result<Self> {
        check::positive("hs_m", hs_m)?;
        check::positive("wp_rad_s", wp_rad_s)?;
        Ok(Self {
            kind: SpectrumKind::PiersonMoskowitz,
            hs_m,
            wp_rad_s,
            gamma: 1.0,
            norm: 1.0,
        })
    }

    /// The ITTC / MSS modified Pierson-Moskowitz spectrum from `hs_m` and
    /// one of its characteristic periods. Exact relations of the family
    /// `A w^-5 exp(-B w^-4)`, `B = 1.25 wp^4`:
    /// `Tz = 2 pi (pi B)^(-1/4)`, `T1 = 2 pi B^(-1/4) / Gamma(3/4)`,
    /// `T0 = 2 pi / wp`; so `Tz = 0.71043 T0` and `T1 = 0.77177 T0`.
    pub fn modified_pierson_moskowitz(hs_m: f64, period: ModifiedPmPeriod) -> Result<Self> {
        let wp = match period {
            ModifiedPmPeriod::T1(t1) => {
                check::positive("t1_s", t1)?;
                0.8f64.powf(0.25) * 2.0 * PI / (GAMMA_3_4 * t1)
            }
            ModifiedPmPeriod::Tz(tz) => {
                check::positive("tz_s", tz)?;
                (4.0 / (5.0 * PI)).powf(0.25) * 2.0 * PI / tz
            }
            ModifiedPmPeriod::T0(t0) => {
                check::positive("t0_s", t0)?;
                2.0 * PI / t0
            }
        };
        Self::pierson_moskowitz_wp(hs_m, wp)
    }

    /// JONSWAP from `hs_m` (m), peak period `tp_s` (s) and peak enhancement
    /// `gamma` (in [1, 20]); `None` takes [`dnv_gamma`].
    pub fn jonswap(hs_m: f64, tp_s: f64, gamma: Option<f64>) -> Result<Self> {
        check::positive("tp_s", tp_s)?;
        Self::jonswap_wp(hs_m, 2.0 * PI / tp_s, gamma)
    }

    /// JONSWAP from `hs_m` (m), peak frequency `wp_rad_s` (rad/s) and
    /// `gamma`; `None` takes [`dnv_gamma`].
    pub fn jonswap_wp(hs_m: f64, wp_rad_s: f64, gamma: Option<f64>) -> Result<Self> {
        check::positive("hs_m", hs_m)?;
        check::positive("wp_rad_s", wp_rad_s)?;
        let gamma = match gamma {
            Some(g) => check_gamma(g)?,
            None => dnv_gamma(hs_m, 2.0 * PI / wp_rad_s)?,
        };
        Ok(Self {
            kind: SpectrumKind::Jonswap,
            hs_m,
            wp_rad_s,
            gamma,
            norm: jonswap_norm(gamma),
        })
    }

    /// From scenario or command-line fields: exactly one of `tp_s` and
    /// `wp_rad_s`; `gamma` only for JONSWAP (`None`: DNV rule).
    pub fn from_parts(
        kind: SpectrumKind,
        hs_m: f64,
        tp_s: Option<f64>,
        wp_rad_s: Option<f64>,
        gamma: Option<f64>,
    ) -> Result<Self> {
        let wp = match (tp_s, wp_rad_s) {
            (Some(tp), None) => 2.0 * PI / check::positive("tp_s", tp)?,
            (None, Some(wp)) => check::positive("wp_rad_s", wp)?,
            (Some(tp), Some(_)) => {
                return Err(invalid(
                    "tp_s",
                    tp,
                    "give either tp_s or wp_rad_s, not both",
                ));
            }
            (None, None) => {
                return Err(invalid(
                    "tp_s",
                    "none",
                    "one of tp_s (peak period) or wp_rad_s (peak frequency) is required",
                ));
            }
        };
        match kind {
            SpectrumKind::PiersonMoskowitz => match gamma {
                None => Self::pierson_moskowitz_wp(hs_m, wp),
                Some(g) => Err(invalid(
                    "gamma",
                    g,
                    "applies to kind jonswap only (Pierson-Moskowitz has no gamma)",
                )),
            },
            SpectrumKind::Jonswap => Self::jonswap_wp(hs_m, wp, gamma),
        }
    }

    /// The spectral shape.
    pub fn kind(&self) -> SpectrumKind {
        self.kind
    }
    /// Target significant wave height Hs, m.
    pub fn hs_m(&self) -> f64 {
        self.hs_m
    }
    /// Peak (modal) frequency, rad/s.
    pub fn wp_rad_s(&self) -> f64 {
        self.wp_rad_s
    }
    /// Peak period `2 pi / wp`, s.
    pub fn tp_s(&self) -> f64 {
        2.0 * PI / self.wp_rad_s
    }
    /// Peak enhancement factor (1 for Pierson-Moskowitz).
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
    /// The JONSWAP normalisation factor C(gamma) (1 for Pierson-Moskowitz).
    pub fn normalisation(&self) -> f64 {
        self.norm
    }

    /// Dimensionless shape `g(x)`, `S(w) = Hs^2 / wp * g(w / wp)`.
    fn shape(&self, x: f64) -> f64 {
        let pm = pm_shape(x);
        if self.gamma == 1.0 {
            pm
        } else {
            self.norm * pm * peak_factor(self.gamma.ln(), x)
        }
    }

    /// Spectral density S(omega), m^2 s/rad (0 for omega <= 0).
    pub fn density(&self, omega_rad_s: f64) -> f64 {
        self.hs_m * self.hs_m / self.wp_rad_s * self.shape(omega_rad_s / self.wp_rad_s)
    }

    /// The default frequency range for discretisation and output,
    /// `[0.5 wp, 5 wp]` rad/s: it holds all but about 0.2 % of m0 of a
    /// Pierson-Moskowitz spectrum (less for JONSWAP).
    pub fn default_omega_range_rad_s(&self) -> (f64, f64) {
        (0.5 * self.wp_rad_s, 5.0 * self.wp_rad_s)
    }

    /// `int_lo^hi S(w) dw`, m^2 (the variance in that band). The
    /// Pierson-Moskowitz part is integrated in closed form,
    /// `int_0^w S_PM = (Hs^2/16) exp(-1.25 (wp/w)^4)`; the JONSWAP excess
    /// `S_PM (gamma^r - 1)`, which is below 1e-28 of the peak outside
    /// [0.2 wp, 2.5 wp], by Simpson there with steps <= 0.002 wp, split at
    /// wp. Cost is bounded whatever the band (0 for an empty band).
    pub fn band_variance_m2(&self, lo_rad_s: f64, hi_rad_s: f64) -> f64 {
        let lo = lo_rad_s.max(0.0);
        if hi_rad_s.is_nan() || hi_rad_s <= lo {
            return 0.0;
        }
        let (xa, xb) = (lo / self.wp_rad_s, hi_rad_s / self.wp_rad_s);
        // exp(-1.25 xb^-4) - exp(-1.25 xa^-4) without cancellation
        let a = if xb > 0.0 {
            1.25 / xb.powi(4)
        } else {
            f64::INFINITY
        };
        let b = if xa > 0.0 {
            1.25 / xa.powi(4)
        } else {
            f64::INFINITY
        };
        let pm = if a.is_finite() {
            (-a).exp() * -(a - b).exp_m1()
        } else {
            0.0
        };
        let mut excess = 0.0;
        if self.gamma != 1.0 {
            let lg = self.gamma.ln();
            let f = |x: f64| pm_shape(x) * (peak_factor(lg, x) - 1.0);
            for (p, q) in [(0.2, 1.0), (1.0, 2.5)] {
                let (u, v) = (xa.max(p), xb.min(q));
                if v > u {
                    let n = ((v - u) / 0.002).ceil() as usize;
                    excess += simpson(f, u, v, n.max(8));
                }
            }
        }
        self.hs_m * self.hs_m * self.norm * (pm / 16.0 + excess)
    }

    /// Spectral moment `m_n = int_0^inf w^n S(w) dw`, m^2 (rad/s)^n, for
    /// `n` in -4..=3 (m_4 and higher diverge for these w^-5 tails).
    /// Simpson quadrature on [0.2 wp, 20 wp], split at wp, plus the
    /// closed-form tail beyond 20 wp; relative error < 1e-9.
    pub fn moment(&self, n: i32) -> Result<f64> {
        if !(-4..=3).contains(&n) {
            return Err(invalid("n", n, "moment order must be within -4..=3"));
        }
        let f = |x: f64| x.powi(n) * self.shape(x);
        let body =
            simpson(f, 0.2, 1.0, 4000) + simpson(f, 1.0, 3.0, 4000) + simpson(f, 3.0, 20.0, 4000);
        // Beyond x = 20, gamma^r = 1 to double precision and
        // exp(-1.25 x^-4) = 1 - 1.25 x^-4 + 0.78125 x^-8 - ...
        let big_x = 20.0f64;
        let nf = f64::from(n);
        let tail = self.norm * 5.0 / 16.0
            * (big_x.powf(nf - 4.0) / (4.0 - nf) - 1.25 * big_x.powf(nf - 8.0) / (8.0 - nf)
                + 0.78125 * big_x.powf(nf - 12.0) / (12.0 - nf));
        Ok(self.hs_m * self.hs_m * self.wp_rad_s.powi(n) * (body + tail))
    }

    /// Hm0, Tp, Tm01, Tz and Te from the moments.
    pub fn parameters(&self) -> SpectralParameters {
        // Orders -1..=2 are always within range, so these cannot fail;
        // fall back to NaN rather than panic.
        let m = |n| self.moment(n).unwrap_or(f64::NAN);
        let (m_1, m0, m1, m2) = (m(-1), m(0), m(1), m(2));
        SpectralParameters {
            hm0_m: 4.0 * m0.sqrt(),
            tp_s: self.tp_s(),
            tm01_s: 2.0 * PI * m0 / m1,
            tz_s: 2.0 * PI * (m0 / m2).sqrt(),
            te_s: 2.0 * PI * m_1 / m0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed form for the PM family: m_n = A/4 B^((n-4)/4) Gamma(1 - n/4).
    #[test]
    fn pm_moments_match_closed_form() {
        let s = Spectrum::pierson_moskowitz(3.0, 9.0).unwrap();
        let wp = s.wp_rad_s();
        let a = 5.0 / 16.0 * 9.0 * wp.powi(4);
        let b = 1.25 * wp.powi(4);
        // Gamma(1) = 1, Gamma(3/4), Gamma(1/2) = sqrt(pi), Gamma(5/4) = Gamma(1/4)/4
        let gamma_1_4 = 3.625_609_908_221_908;
        let cases = [
            (0, 1.0),
            (1, GAMMA_3_4),
            (2, PI.sqrt()),
            (-1, gamma_1_4 / 4.0),
        ];
        for (n, g) in cases {
            let exact = a / 4.0 * b.powf((f64::from(n) - 4.0) / 4.0) * g;
            let got = s.moment(n).unwrap();
            assert!(
                ((got - exact) / exact).abs() < 1e-9,
                "n={n}: {got} vs {exact}"
            );
        }
    }

    #[test]
    fn modified_pm_periods_are_the_stated_periods() {
        let p = Spectrum::modified_pierson_moskowitz(2.0, ModifiedPmPeriod::Tz(6.0))
            .unwrap()
            .parameters();
        assert!((p.tz_s - 6.0).abs() < 1e-8);
        let p = Spectrum::modified_pierson_moskowitz(2.0, ModifiedPmPeriod::T1(7.0))
            .unwrap()
            .parameters();
        assert!((p.tm01_s - 7.0).abs() < 1e-8);
        let p = Spectrum::modified_pierson_moskowitz(2.0, ModifiedPmPeriod::T0(8.0))
            .unwrap()
            .parameters();
        assert!((p.tp_s - 8.0).abs() < 1e-12);
        // the literature's rounded ratios
        assert!((p.tz_s / 8.0 - 0.710).abs() < 1e-3);
        assert!((p.tm01_s / 8.0 - 0.772).abs() < 1e-3);
    }

    #[test]
    fn jonswap_norm_is_close_to_the_approximate_factor() {
        // 1 - 0.287 ln(gamma) is good to about 1-2 % at gamma = 3.3.
        let c = jonswap_norm(3.3);
        let approx = 1.0 - 0.287 * 3.3f64.ln();
        assert!((c / approx - 1.0).abs() < 0.03, "{c} vs {approx}");
        assert_eq!(jonswap_norm(1.0), 1.0);
    }

    #[test]
    fn dnv_gamma_rule() {
        assert_eq!(dnv_gamma(4.0, 7.0).unwrap(), 5.0); // 3.5
        assert_eq!(dnv_gamma(1.0, 6.0).unwrap(), 1.0); // 6
        let g = dnv_gamma(4.0, 8.4).unwrap(); // 4.2
        assert!((g - (5.75 - 1.15 * 4.2f64).exp()).abs() < 1e-12);
    }
}
