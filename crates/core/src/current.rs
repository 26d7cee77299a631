//! A steady current's horizontal velocity against depth, as the engine and
//! the wire's nodes look it up: [`CurrentProfile`], a table sampled once
//! at set-up (crate `waves` builds it from a scenario's `[current]`), read
//! in O(1) with no allocation.
//!
//! Frame: NED; depth `z` positive down from the still water level. Above
//! the still water level (`z < 0`) there is no current.

use crate::frame::{Ned, Vec3};

/// The current's NED horizontal velocity at depths `z = i dz`,
/// `i = 0, 1, ...`, linearly interpolated between samples and held below
/// the last one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CurrentProfile {
    /// Sample spacing, m (> 0; infinite for a uniform current).
    dz_m: f64,
    /// North and east velocity, m/s, at each sample depth (empty: still
    /// water).
    samples: Vec<[f64; 2]>,
}

impl CurrentProfile {
    /// Still water.
    pub fn still() -> Self {
        Self::default()
    }

    /// The same velocity `[north, east]`, m/s, at every depth.
    pub fn uniform(velocity_m_s: [f64; 2]) -> Self {
        Self {
            dz_m: f64::INFINITY,
            samples: vec![velocity_m_s],
        }
    }

    /// Samples `[north, east]`, m/s, at depths `0, dz_m, 2 dz_m, ...`
    /// (`dz_m` finite and > 0, at least one sample, every value finite;
    /// else `None`).
    pub fn sampled(dz_m: f64, samples: Vec<[f64; 2]>) -> Option<Self> {
        let ok = dz_m.is_finite()
            && dz_m > 0.0
            && !samples.is_empty()
            && samples.iter().flatten().all(|v| v.is_finite());
        ok.then_some(Self { dz_m, samples })
    }

    /// Whether the water is still at every depth.
    pub fn is_still(&self) -> bool {
        self.samples.iter().all(|v| v[0] == 0.0 && v[1] == 0.0)
    }

    /// The velocity at depth `z_down_m` (NED z), m/s, NED (no vertical
    /// part; zero above the still water level and for a NaN depth).
    #[inline]
    pub fn velocity_m_s(&self, z_down_m: f64) -> Vec3<Ned> {
        let n = self.samples.len();
        if n == 0 || z_down_m.is_nan() || z_down_m < 0.0 {
            return Vec3::zeros();
        }
        let u = z_down_m / self.dz_m;
        let [vn, ve] = if u >= (n - 1) as f64 {
            self.samples[n - 1]
        } else {
            let i = u as usize;
            let f = u - i as f64;
            let (a, b) = (self.samples[i], self.samples[i + 1]);
            [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
        };
        Vec3::new(vn, ve, 0.0)
    }

    /// The speed at depth `z_down_m`, m/s.
    pub fn speed_m_s(&self, z_down_m: f64) -> f64 {
        self.velocity_m_s(z_down_m).norm()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_interpolated_and_held() {
        let c = CurrentProfile::sampled(10.0, vec![[1.0, 0.0], [0.0, 2.0]]).unwrap();
        assert_eq!(c.velocity_m_s(-1.0), Vec3::zeros());
        assert_eq!(c.velocity_m_s(f64::NAN), Vec3::zeros());
        assert_eq!(c.velocity_m_s(0.0), Vec3::new(1.0, 0.0, 0.0));
        let mid = c.velocity_m_s(5.0);
        assert!((mid.x() - 0.5).abs() < 1e-15 && (mid.y() - 1.0).abs() < 1e-15);
        assert_eq!(c.velocity_m_s(500.0), Vec3::new(0.0, 2.0, 0.0));
        assert!(CurrentProfile::sampled(0.0, vec![[1.0, 0.0]]).is_none());
        assert!(CurrentProfile::sampled(1.0, vec![]).is_none());
        let u = CurrentProfile::uniform([0.3, 0.4]);
        assert!((u.speed_m_s(1234.0) - 0.5).abs() < 1e-15);
        assert!(CurrentProfile::still().is_still() && !u.is_still());
    }
}
