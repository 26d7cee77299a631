//! The blend factor `alpha` between wave synchronisation and heave
//! compensation (thesis eqs. 4.8-4.9).
//!
//! Blended law (eq. 4.8 with `zeta_0` the tip-to-surface distance, which
//! makes it identical to):
//!
//! ```text
//! pdot_d = pdot*_m + tipdot - alpha(c) kappa(d) zetadot      (and its position form)
//! ```
//!
//! `alpha = 1` is pure wave synchronisation, `alpha = 0` pure heave
//! compensation. `alpha` is **zero when the payload is
//! fully submerged and one when it is clear of the water** (docs/theory.md,
//! C22). Its argument is
//! the payload bottom's clearance `c` above the local surface (positive
//! clear): with the payload height `h_p` the normalised position is
//! `x = clamp((c + h_p) / h_p, 0, 1)` (eq. 4.9's `z / h_p` with `z` the
//! height of the payload's *top* above the surface) and `alpha = shape(x)`.
//! Every shape is continuous with `shape(0) = 0`, `shape(1) = 1`, so the
//! winch reference is continuous at both splash-zone boundaries; the
//! smooth shapes also have zero slope there, so the reference *rate* has no
//! kink either.

use liftsim_core::check;
use serde::{Deserialize, Serialize};

use crate::Error;

/// Shape of `alpha` on the normalised splash-zone coordinate `x in [0, 1]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BlendShape {
    /// `x` (thesis eq. 4.9).
    #[default]
    Linear,
    /// `3x^2 - 2x^3`: zero slope at both ends.
    SmoothStep,
    /// `6x^5 - 15x^4 + 10x^3`: zero slope and curvature at both ends.
    SmootherStep,
    /// `(1 - cos(pi x)) / 2`.
    Cosine,
}

impl BlendShape {
    /// The shape at `x` (clamped to [0, 1]).
    pub fn eval(self, x: f64) -> f64 {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        match self {
            Self::Linear => x,
            Self::SmoothStep => x * x * (3.0 - 2.0 * x),
            Self::SmootherStep => x * x * x * (x * (6.0 * x - 15.0) + 10.0),
            Self::Cosine => 0.5 * (1.0 - (std::f64::consts::PI * x).cos()),
        }
    }

    /// The shape's slope `d shape / dx` at `x`: 0 outside (0, 1) (the
    /// clamp), the one-sided inner slope at the ends themselves.
    pub fn slope(self, x: f64) -> f64 {
        if x.is_nan() || !(0.0..=1.0).contains(&x) {
            return 0.0;
        }
        match self {
            Self::Linear => 1.0,
            Self::SmoothStep => 6.0 * x * (1.0 - x),
            Self::SmootherStep => 30.0 * x * x * (1.0 - x) * (1.0 - x),
            Self::Cosine => 0.5 * std::f64::consts::PI * (std::f64::consts::PI * x).sin(),
        }
    }
}

/// Parameters of the blend.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendConfig {
    /// Shape of `alpha`.
    pub shape: BlendShape,
    /// Payload height `h_p`, m (> 0): the splash-zone width of eq. 4.9.
    /// Default: the thesis sphere's diameter, 2.5 m.
    pub payload_height_m: f64,
}

impl Default for BlendConfig {
    fn default() -> Self {
        Self {
            shape: BlendShape::Linear,
            payload_height_m: 2.5,
        }
    }
}

impl BlendConfig {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), Error> {
        check::positive("control.blend.payload_height_m", self.payload_height_m)?;
        Ok(())
    }

    /// `alpha` for the payload bottom's clearance above the surface, m
    /// (0 when fully submerged, 1 when clear of the water).
    pub fn alpha(&self, clearance_m: f64) -> f64 {
        self.shape
            .eval((clearance_m + self.payload_height_m) / self.payload_height_m)
    }

    /// `d alpha / d clearance`, 1/m, at the payload bottom's clearance, m.
    pub fn alpha_slope_1_m(&self, clearance_m: f64) -> f64 {
        self.shape
            .slope((clearance_m + self.payload_height_m) / self.payload_height_m)
            / self.payload_height_m
    }
}
