//! `waves`: wave spectra, seeded realisations, the dispersion relation and
//! wave kinematics, in the NED frame (z down, z = 0 at the still water
//! level) with elevations positive **up**.
//!
//! * [`config`]: `[sea]`, the sea state of a scenario, and its realisation.
//! * [`current`]: `[current]`, a steady current against depth (uniform,
//!   power law or table) and its sampled profile.
//! * [`spectrum`]: Pierson-Moskowitz (Hs/Tp, Hs/wp, and the ITTC/MSS
//!   modified forms by T1, Tz, T0), JONSWAP with exact numerical
//!   normalisation and the DNV gamma rule; moments and Hm0, Tp, Tm01, Tz, Te.
//! * [`spreading`]: long-crested (default) or cos-2s directional spreading.
//! * [`dispersion`]: `w^2 = g k tanh(k h)` solved to 1e-12 relative.
//! * [`realisation`]: seeded ChaCha20 realisation with random-in-bin
//!   frequencies ([`RealisationBuilder`]).
//! * [`field`]: [`WaveRealisation`], the direct-summation reference and
//!   the [`liftsim_core::wave::WaveField`] implementation, with Wheeler or
//!   vertical stretching above the still water level.
//! * [`fast`]: the fixed-point phasor path ([`FixedPointEvaluator`]).
//! * [`probe`]: the realisation as the engine's sea
//!   ([`liftsim_core::wave::SeaModel`]): kinematics at a point that follows
//!   the payload, moved incrementally without trigonometry.
//!
//! Direction convention (`liftsim_core::wave`): the direction a component
//! travels **towards**, from north towards east. See `docs/waves.md`.

pub mod config;
pub mod current;
pub mod dispersion;
pub mod error;
pub mod fast;
pub mod field;
pub mod probe;
mod quadrature;
pub mod realisation;
pub mod spectrum;
pub mod spreading;

pub use config::{SeaConfig, SeaKind};
pub use current::{CurrentConfig, CurrentKind};
pub use dispersion::{wavenumber_rad_m, wavenumber_with_gravity};
pub use error::{Error, Result};
pub use fast::{AnchorFactors, FixedPointEvaluator, VelocityCoefficients};
pub use field::{Stretching, WaveRealisation, wheeler_depth_m};
pub use liftsim_core::wave::{ParticleKinematics, SurfaceKinematics, WaveComponent, WaveField};
pub use probe::WaveProbe;
pub use realisation::RealisationBuilder;
pub use spectrum::{ModifiedPmPeriod, SpectralParameters, Spectrum, SpectrumKind, dnv_gamma};
pub use spreading::Spreading;
