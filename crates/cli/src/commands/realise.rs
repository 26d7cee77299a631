//! `liftsim realise`: a seeded realisation of a sea state, printed as CSV
//! `t_s,elevation_up_m` (elevation at the NED origin, positive up, on the
//! grid `t = i dt`, `0 <= t <= duration`), with the sample's
//! `Hm0 = 4 sqrt(variance)` and the target Hs on stderr. The record is
//! computed with the fixed-point phasor path of the `waves` crate.

use std::io::Write;

use clap::Args;
use liftsim_core::{InvalidParameter, Ned, Vec3, check};
use waves::{FixedPointEvaluator, RealisationBuilder};

use super::spectrum::{SeaArgs, arg};
use crate::Error;

/// Largest accepted number of output samples.
pub const MAX_SAMPLES: f64 = 1e8;

/// Arguments of `liftsim realise`.
#[derive(Debug, Args)]
pub struct RealiseArgs {
    /// The sea state.
    #[command(flatten)]
    pub sea: SeaArgs,
    /// Number of harmonic components N (1..=100000).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub components: i64,
    /// Seed of the ChaCha20 generator (the same seed gives the same record).
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// Record length, s (> 0).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub duration_s: f64,
    /// Sample interval, s (> 0).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub dt_s: f64,
    /// Water depth, m (> 0); deep water when absent.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub depth: Option<f64>,
}

/// Runs `liftsim realise`: CSV to `out`, Hm0 and Hs to stderr.
pub fn run(args: &RealiseArgs, out: &mut dyn Write) -> Result<(), Error> {
    writeln!(out, "t_s,elevation_up_m")?;
    let r = realise_each(args, &mut |t, e| Ok(writeln!(out, "{t},{e}")?))?;
    eprintln!(
        "sample Hm0 = 4 sqrt(variance) = {:.4} m over {} samples; target Hs = {} m",
        r.hm0_m, r.samples, r.hs_m
    );
    Ok(())
}

/// What a realisation's record holds besides its samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordStats {
    /// Number of samples.
    pub samples: u64,
    /// The sample's `Hm0 = 4 sqrt(variance)`, m.
    pub hm0_m: f64,
    /// The sea state's target Hs, m.
    pub hs_m: f64,
}

/// Validates `args` (errors name the argument and its allowed range) and
/// hands each sample `(t_s, elevation_up_m)` of the record to `sample` in
/// time order: what `liftsim realise` prints, and what Python's
/// `liftsim.realise` returns.
pub fn realise_each(
    args: &RealiseArgs,
    sample: &mut dyn FnMut(f64, f64) -> Result<(), Error>,
) -> Result<RecordStats, Error> {
    let (spectrum, lo, hi) = args.sea.spectrum_and_band()?;
    let max_n = waves::realisation::MAX_COMPONENTS as i64;
    if !(1..=max_n).contains(&args.components) {
        return Err(Error::argument(
            "components",
            InvalidParameter::new(
                "components",
                args.components,
                format!("must be within 1..={max_n}"),
            ),
        ));
    }
    let duration = arg("duration-s", check::positive("duration_s", args.duration_s))?;
    let dt = arg("dt-s", check::positive("dt_s", args.dt_s))?;
    if let Some(h) = args.depth {
        arg("depth", check::positive("water_depth_m", h))?;
    }
    let samples = (duration / dt * (1.0 + 1e-12)).floor() + 1.0;
    if samples.is_nan() || samples > MAX_SAMPLES {
        return Err(Error::argument(
            "dt-s",
            InvalidParameter::new(
                "dt_s",
                dt,
                format!(
                    "must give at most {MAX_SAMPLES:e} samples over {duration} s (this gives {samples:e})"
                ),
            ),
        ));
    }
    let field = RealisationBuilder::new(spectrum)
        .components(args.components as usize)
        .seed(args.seed)
        .omega_range_rad_s(lo, hi)
        .water_depth_m(args.depth)
        .build()?;
    let mut ev = FixedPointEvaluator::new(&field, Vec3::<Ned>::zeros(), 0.0, dt)?;
    // Welford's running mean and variance.
    let (mut mean, mut m2) = (0.0, 0.0);
    let n = samples as u64;
    for i in 0..n {
        if i > 0 {
            ev.advance();
        }
        let e = ev.surface().elevation_up_m;
        sample(ev.time_s(), e)?;
        let k = (i + 1) as f64;
        let d = e - mean;
        mean += d / k;
        m2 += d * (e - mean);
    }
    Ok(RecordStats {
        samples: n,
        hm0_m: 4.0 * (m2 / n as f64).sqrt(),
        hs_m: spectrum.hs_m(),
    })
}
