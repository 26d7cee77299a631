//! `[current]`: a steady current as a scenario writes it (uniform, a
//! power law in depth, or a table of speed and direction against depth),
//! and the [`CurrentProfile`] the engine and the wire's nodes read.
//!
//! Direction convention as the waves' (`liftsim_core::wave`): the
//! direction the water flows **towards**, degrees from north towards east.
//! Depth `z` positive down from the still water level.
//!
//! ```text
//! uniform:    U(z) = U0
//! power-law:  U(z) = U0 ((d - z) / d)^alpha     (0 <= z <= d; 0 below d)
//! table:      U(z) linear between the rows, held beyond the first and last
//! ```
//!
//! `d` is `reference_depth_m`, by default the sea's depth; `alpha` the
//! exponent (1/7 by default, DNV-RP-C205 4.1.4 for a tidal current).

use liftsim_core::InvalidParameter;
use liftsim_core::check::{Range, field, fmt_number};
use liftsim_core::current::CurrentProfile;
use serde::{Deserialize, Serialize};

/// Depth step at which a power law or a table is sampled, m.
pub const SAMPLE_STEP_M: f64 = 1.0;

/// Default exponent of a power-law current (DNV-RP-C205 4.1.4).
pub const DEFAULT_POWER_LAW_EXPONENT: f64 = 1.0 / 7.0;

/// The shape of the current against depth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum CurrentKind {
    /// The same speed and direction at every depth.
    #[default]
    Uniform,
    /// `speed_m_s` at the surface, falling as a power of the height above
    /// `reference_depth_m`.
    PowerLaw,
    /// Rows of `depths_m`, `speeds_m_s`, `directions_deg`.
    Table,
}

/// `[current]` as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CurrentConfig {
    /// `"uniform"` (default), `"power-law"` or `"table"`.
    pub kind: CurrentKind,
    /// Uniform and power-law: the speed (at the surface for a power law),
    /// m/s, in [0, 5]. Default 0.
    pub speed_m_s: f64,
    /// Uniform and power-law: the direction the water flows towards, deg
    /// from north towards east, in [-360, 360]. Default 0.
    pub direction_deg: f64,
    /// Power-law: the exponent `alpha`, in (0, 1]. Default 1/7.
    pub exponent: f64,
    /// Power-law: the depth at which the speed falls to zero, m, in (0,
    /// 1e4]. `None` (default): the sea's depth (`sea.depth_m`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_depth_m: Option<f64>,
    /// Table: depths of the rows, m, increasing, each in [0, 1e4].
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub depths_m: Vec<f64>,
    /// Table: speed at each row, m/s, each in [0, 5].
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub speeds_m_s: Vec<f64>,
    /// Table: direction at each row, deg (as `direction_deg`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub directions_deg: Vec<f64>,
}

impl Default for CurrentConfig {
    fn default() -> Self {
        Self {
            kind: CurrentKind::Uniform,
            speed_m_s: 0.0,
            direction_deg: 0.0,
            exponent: DEFAULT_POWER_LAW_EXPONENT,
            reference_depth_m: None,
            depths_m: Vec::new(),
            speeds_m_s: Vec::new(),
            directions_deg: Vec::new(),
        }
    }
}

impl CurrentConfig {
    /// Checks every field; `at` is the section's TOML path, `sea_depth_m`
    /// the sea's depth (`None`: deep water).
    pub fn validate(&self, at: &str, sea_depth_m: Option<f64>) -> Result<(), InvalidParameter> {
        let f = |name: &str| field(at, name);
        Range::NonNeg(5.0).check(&f("speed_m_s"), self.speed_m_s)?;
        Range::In(-360.0, 360.0).check(&f("direction_deg"), self.direction_deg)?;
        Range::Pos(1.0).check(&f("exponent"), self.exponent)?;
        Range::Pos(1e4).check_opt(&f("reference_depth_m"), self.reference_depth_m)?;
        let why = |k: &str| format!("not used by kind = \"{k}\"");
        let table_used = !(self.depths_m.is_empty()
            && self.speeds_m_s.is_empty()
            && self.directions_deg.is_empty());
        match self.kind {
            CurrentKind::Uniform | CurrentKind::PowerLaw => {
                if table_used {
                    let name = if self.depths_m.is_empty() {
                        if self.speeds_m_s.is_empty() {
                            "directions_deg"
                        } else {
                            "speeds_m_s"
                        }
                    } else {
                        "depths_m"
                    };
                    let k = if self.kind == CurrentKind::Uniform {
                        "uniform"
                    } else {
                        "power-law"
                    };
                    return Err(InvalidParameter::new(f(name), "set", why(k)));
                }
                if self.kind == CurrentKind::Uniform && self.reference_depth_m.is_some() {
                    return Err(InvalidParameter::new(
                        f("reference_depth_m"),
                        "set",
                        why("uniform"),
                    ));
                }
                if self.kind == CurrentKind::PowerLaw
                    && self.reference_depth_m.or(sea_depth_m).is_none()
                {
                    return Err(InvalidParameter::new(
                        f("reference_depth_m"),
                        "unset",
                        "a power-law current needs the depth its speed falls to zero at: \
                         reference_depth_m or sea.depth_m",
                    ));
                }
            }
            CurrentKind::Table => {
                let n = self.depths_m.len();
                if n == 0 {
                    return Err(InvalidParameter::new(
                        f("depths_m"),
                        "[]",
                        "a table current needs at least one row (depths_m, speeds_m_s, directions_deg)",
                    ));
                }
                for (name, len) in [
                    ("speeds_m_s", self.speeds_m_s.len()),
                    ("directions_deg", self.directions_deg.len()),
                ] {
                    if len != n {
                        return Err(InvalidParameter::new(
                            f(name),
                            format!("{len} values"),
                            format!("must have one value per depth ({n}, depths_m)"),
                        ));
                    }
                }
                for i in 0..n {
                    let at_i = |name: &str| format!("{}[{i}]", f(name));
                    Range::NonNeg(1e4).check(&at_i("depths_m"), self.depths_m[i])?;
                    Range::NonNeg(5.0).check(&at_i("speeds_m_s"), self.speeds_m_s[i])?;
                    Range::In(-360.0, 360.0)
                        .check(&at_i("directions_deg"), self.directions_deg[i])?;
                    if i > 0 && self.depths_m[i] <= self.depths_m[i - 1] {
                        return Err(InvalidParameter::new(
                            at_i("depths_m"),
                            fmt_number(self.depths_m[i]),
                            format!(
                                "must be deeper than the row above ({} m): depths increase",
                                fmt_number(self.depths_m[i - 1])
                            ),
                        ));
                    }
                }
                for name in ["speed_m_s", "direction_deg"] {
                    let set = if name == "speed_m_s" {
                        self.speed_m_s != 0.0
                    } else {
                        self.direction_deg != 0.0
                    };
                    if set {
                        return Err(InvalidParameter::new(f(name), "set", why("table")));
                    }
                }
                if self.reference_depth_m.is_some() {
                    return Err(InvalidParameter::new(
                        f("reference_depth_m"),
                        "set",
                        why("table"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// The current's `[north, east]` velocity at depth `z_m`, m/s (module
    /// documentation), with `sea_depth_m` the sea's depth.
    pub fn velocity_m_s(&self, z_m: f64, sea_depth_m: Option<f64>) -> [f64; 2] {
        let along = |speed: f64, dir_deg: f64| {
            let d = dir_deg.to_radians();
            [speed * d.cos(), speed * d.sin()]
        };
        match self.kind {
            CurrentKind::Uniform => along(self.speed_m_s, self.direction_deg),
            CurrentKind::PowerLaw => {
                let d = self
                    .reference_depth_m
                    .or(sea_depth_m)
                    .unwrap_or(f64::INFINITY);
                let h = ((d - z_m) / d).clamp(0.0, 1.0);
                along(self.speed_m_s * h.powf(self.exponent), self.direction_deg)
            }
            CurrentKind::Table => {
                let z = &self.depths_m;
                let n = z.len();
                let row = |i: usize| along(self.speeds_m_s[i], self.directions_deg[i]);
                if n == 0 {
                    return [0.0, 0.0];
                }
                if z_m <= z[0] {
                    return row(0);
                }
                for i in 1..n {
                    if z_m <= z[i] {
                        let f = (z_m - z[i - 1]) / (z[i] - z[i - 1]);
                        let (a, b) = (row(i - 1), row(i));
                        return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
                    }
                }
                row(n - 1)
            }
        }
    }

    /// The profile the engine reads, sampled every [`SAMPLE_STEP_M`] down
    /// to `deepest_m` (m; held below it), with `sea_depth_m` the sea's
    /// depth. `None` for still water.
    pub fn profile(&self, deepest_m: f64, sea_depth_m: Option<f64>) -> Option<CurrentProfile> {
        let still = match self.kind {
            CurrentKind::Table => self.speeds_m_s.iter().all(|&v| v == 0.0),
            _ => self.speed_m_s == 0.0,
        };
        if still {
            return None;
        }
        if self.kind == CurrentKind::Uniform {
            return Some(CurrentProfile::uniform(self.velocity_m_s(0.0, sea_depth_m)));
        }
        let n = (deepest_m.max(0.0) / SAMPLE_STEP_M).ceil() as usize + 2;
        let samples = (0..n)
            .map(|i| self.velocity_m_s(i as f64 * SAMPLE_STEP_M, sea_depth_m))
            .collect();
        CurrentProfile::sampled(SAMPLE_STEP_M, samples)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_gives_its_profile() {
        let u = CurrentConfig {
            speed_m_s: 1.0,
            direction_deg: 90.0,
            ..CurrentConfig::default()
        };
        u.validate("current", None).unwrap();
        let v = u.profile(100.0, None).unwrap().velocity_m_s(50.0);
        assert!((v.y() - 1.0).abs() < 1e-12 && v.x().abs() < 1e-12, "{v:?}");

        let p = CurrentConfig {
            kind: CurrentKind::PowerLaw,
            speed_m_s: 1.2,
            ..CurrentConfig::default()
        };
        let e = p.validate("current", None).unwrap_err();
        assert_eq!(e.name, "current.reference_depth_m");
        p.validate("current", Some(1000.0)).unwrap();
        let prof = p.profile(1000.0, Some(1000.0)).unwrap();
        // Half way down: 1.2 * 0.5^(1/7).
        let want = 1.2 * 0.5f64.powf(1.0 / 7.0);
        assert!((prof.speed_m_s(500.0) - want).abs() < 1e-12);
        assert!(prof.speed_m_s(1000.0).abs() < 1e-12);

        let t = CurrentConfig {
            kind: CurrentKind::Table,
            depths_m: vec![0.0, 100.0, 1000.0],
            speeds_m_s: vec![1.0, 0.5, 0.1],
            directions_deg: vec![0.0, 0.0, 90.0],
            ..CurrentConfig::default()
        };
        t.validate("current", None).unwrap();
        let prof = t.profile(2000.0, None).unwrap();
        assert!((prof.velocity_m_s(50.0).x() - 0.75).abs() < 1e-12);
        assert!((prof.velocity_m_s(1500.0).y() - 0.1).abs() < 1e-12);
        let mut bad = t.clone();
        bad.depths_m[2] = 50.0;
        let e = bad.validate("current", None).unwrap_err();
        assert_eq!(e.name, "current.depths_m[2]");
        let mut bad = t;
        bad.speeds_m_s.pop();
        let e = bad.validate("current", None).unwrap_err();
        assert_eq!(e.name, "current.speeds_m_s");
        assert!(CurrentConfig::default().profile(10.0, None).is_none());
    }
}
