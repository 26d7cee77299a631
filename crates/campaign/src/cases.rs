//! The cases of a campaign: the Cartesian product of its axes, each with
//! its scenario overrides, the seed list, and the case-seed units that
//! are run, sharded and stored.
//!
//! Order of the product (outermost first): control mode, heading, the
//! generic axes in file order, then the sea (the `[[sea_state]]` list, or
//! period outer and Hs inner). Case `i` of that order has index `i`; a
//! unit is (case, seed index), numbered case-major.

use crate::campaign::{Campaign, Grid};

/// Report columns that no generic axis may be named.
pub const RESERVED_COLUMNS: &[&str] = &[
    "case_id",
    "case_index",
    "seed_index",
    "seed",
    "status",
    "pass",
    "fail_reasons",
    "error",
    "control_mode",
    "heading_deg",
    "sea_state",
    "hs_m",
    "tp_s",
    "wp_rad_s",
];

/// What an axis column means to the reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The sea state's label (`[[sea_state]]` names).
    SeaStateName,
    /// Significant wave height, m.
    Hs,
    /// Peak period (s) or peak frequency (rad/s), see [`Plan::period`].
    Period,
    /// Any other axis: groups the operability tables.
    Group,
}

/// How the period axis is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeriodKind {
    /// Peak period `tp_s`, s.
    TpS,
    /// Peak frequency `wp_rad_s`, rad/s.
    WpRadS,
}

impl PeriodKind {
    /// The column name.
    pub fn column(self) -> &'static str {
        match self {
            Self::TpS => "tp_s",
            Self::WpRadS => "wp_rad_s",
        }
    }
}

/// One axis column of the reports.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Column name.
    pub name: String,
    /// Its meaning.
    pub role: Role,
}

/// One case: a point of the Cartesian product.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Position in the product order.
    pub index: usize,
    /// The value of each [`Plan::columns`] entry, as printed in reports.
    pub labels: Vec<String>,
    /// Significant wave height, m, when Hs is an axis.
    pub hs_m: Option<f64>,
    /// Peak period (s) or frequency (rad/s), when the period is an axis.
    pub period: Option<f64>,
    /// Scenario overrides: the campaign's `set` entries (sorted by path),
    /// then one per axis, as (TOML path, TOML value literal).
    pub overrides: Vec<(String, String)>,
}

/// A case-seed unit: what one run computes and one record stores.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Unit {
    /// Case index.
    pub case: usize,
    /// Index into [`Plan::seeds`].
    pub seed_index: usize,
}

/// The enumerated campaign.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The axis columns, in product order.
    pub columns: Vec<Column>,
    /// The period axis, if any.
    pub period: Option<PeriodKind>,
    /// Every case, in index order.
    pub cases: Vec<Case>,
    /// The seed list every case runs with.
    pub seeds: Vec<u64>,
    /// Digits of the case part of a case id.
    case_digits: usize,
    /// Digits of the seed part of a case id.
    seed_digits: usize,
}

/// Largest campaign (cases x seeds) accepted.
pub const MAX_UNITS: usize = 50_000_000;

/// One level of one factor of the product.
#[derive(Debug, Clone)]
struct Level {
    labels: Vec<String>,
    overrides: Vec<(String, String)>,
    hs_m: Option<f64>,
    period: Option<f64>,
}

/// Renders a float as a TOML literal (always with a decimal point or
/// exponent, so it stays a float).
pub fn toml_float(x: f64) -> String {
    toml::Value::Float(x).to_string()
}

/// Renders a string as a TOML basic string literal, quotes included.
pub fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

/// Renders a TOML value for a report cell: strings without quotes,
/// everything else as its TOML literal.
pub fn label_of(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): a fixed, well-mixed 64-bit hash
/// step used to derive seeds.
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed list of a campaign: seed `j` is the top 53 bits of
/// `splitmix64(campaign_seed + (j + 1) * 0x9E3779B97F4A7C15)`, so every
/// seed fits a TOML integer and a JSON number exactly.
pub fn derive_seeds(campaign_seed: u64, n: usize) -> Vec<u64> {
    (0..n as u64)
        .map(|j| {
            splitmix64(campaign_seed.wrapping_add((j + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15)))
                >> 11
        })
        .collect()
}

/// The (path, TOML value) a period axis value writes, honouring
/// `paths.period_as` (conversion `wp = 2 pi / Tp`).
fn period_override(campaign: &Campaign, kind: PeriodKind, value: f64) -> (String, String) {
    let p = &campaign.file.paths;
    let target = match p.period_as.as_deref() {
        Some("tp_s") => PeriodKind::TpS,
        Some("wp_rad_s") => PeriodKind::WpRadS,
        _ => kind,
    };
    let written = if target == kind {
        value
    } else {
        2.0 * std::f64::consts::PI / value
    };
    let path = match target {
        PeriodKind::TpS => &p.tp_s,
        PeriodKind::WpRadS => &p.wp_rad_s,
    };
    (path.clone(), toml_float(written))
}

fn grid_values(g: &Option<Grid>) -> Vec<f64> {
    // Validated by Campaign::validate; an invalid grid yields no levels.
    g.as_ref().and_then(|g| g.values().ok()).unwrap_or_default()
}

fn digits(n: usize) -> usize {
    n.saturating_sub(1).max(1).to_string().len()
}

impl Plan {
    /// Enumerates a validated campaign.
    pub fn new(campaign: &Campaign) -> Result<Self, String> {
        let f = &campaign.file;
        let p = &f.paths;
        let mut columns = Vec::new();
        let mut factors: Vec<Vec<Level>> = Vec::new();
        let plain = |path: &str, label: String, value: String| Level {
            labels: vec![label],
            overrides: vec![(path.to_owned(), value)],
            hs_m: None,
            period: None,
        };
        if let Some(modes) = &f.axes.control_mode {
            columns.push(Column {
                name: "control_mode".to_owned(),
                role: Role::Group,
            });
            factors.push(
                modes
                    .iter()
                    .map(|m| plain(&p.control_mode, m.clone(), toml_string(m)))
                    .collect(),
            );
        }
        if f.axes.heading_deg.is_some() {
            columns.push(Column {
                name: "heading_deg".to_owned(),
                role: Role::Group,
            });
            factors.push(
                grid_values(&f.axes.heading_deg)
                    .into_iter()
                    .map(|h| plain(&p.heading_deg, format!("{h}"), toml_float(h)))
                    .collect(),
            );
        }
        for a in &f.axis {
            columns.push(Column {
                name: a.name.clone().unwrap_or_else(|| a.path.clone()),
                role: Role::Group,
            });
            factors.push(
                a.values
                    .iter()
                    .map(|v| plain(&a.path, label_of(v), v.to_string()))
                    .collect(),
            );
        }
        let mut period = None;
        if !f.sea_states.is_empty() {
            let kind = if f.sea_states.iter().all(|s| s.tp_s.is_some()) {
                PeriodKind::TpS
            } else {
                PeriodKind::WpRadS
            };
            period = Some(kind);
            let named = f.sea_states.iter().any(|s| s.name.is_some());
            if named {
                columns.push(Column {
                    name: "sea_state".to_owned(),
                    role: Role::SeaStateName,
                });
            }
            columns.push(Column {
                name: kind.column().to_owned(),
                role: Role::Period,
            });
            columns.push(Column {
                name: "hs_m".to_owned(),
                role: Role::Hs,
            });
            factors.push(
                f.sea_states
                    .iter()
                    .map(|s| {
                        let per = s.tp_s.or(s.wp_rad_s).unwrap_or(f64::NAN);
                        let mut labels = Vec::new();
                        if named {
                            labels.push(s.name.clone().unwrap_or_default());
                        }
                        labels.push(format!("{per}"));
                        labels.push(format!("{}", s.hs_m));
                        Level {
                            labels,
                            overrides: vec![
                                (p.hs_m.clone(), toml_float(s.hs_m)),
                                period_override(campaign, kind, per),
                            ],
                            hs_m: Some(s.hs_m),
                            period: Some(per),
                        }
                    })
                    .collect(),
            );
        } else {
            let (kind, grid) = if f.axes.tp_s.is_some() {
                (Some(PeriodKind::TpS), &f.axes.tp_s)
            } else if f.axes.wp_rad_s.is_some() {
                (Some(PeriodKind::WpRadS), &f.axes.wp_rad_s)
            } else {
                (None, &None)
            };
            if let Some(kind) = kind {
                period = Some(kind);
                columns.push(Column {
                    name: kind.column().to_owned(),
                    role: Role::Period,
                });
                factors.push(
                    grid_values(grid)
                        .into_iter()
                        .map(|t| Level {
                            labels: vec![format!("{t}")],
                            overrides: vec![period_override(campaign, kind, t)],
                            hs_m: None,
                            period: Some(t),
                        })
                        .collect(),
                );
            }
            if f.axes.hs_m.is_some() {
                columns.push(Column {
                    name: "hs_m".to_owned(),
                    role: Role::Hs,
                });
                factors.push(
                    grid_values(&f.axes.hs_m)
                        .into_iter()
                        .map(|h| Level {
                            hs_m: Some(h),
                            ..plain(&p.hs_m, format!("{h}"), toml_float(h))
                        })
                        .collect(),
                );
            }
        }
        if factors.iter().any(Vec::is_empty) {
            return Err("an axis has no values".to_owned());
        }
        let n_cases = factors
            .iter()
            .try_fold(1usize, |acc, f| acc.checked_mul(f.len()))
            .ok_or("too many cases")?;
        let n_units = n_cases
            .checked_mul(f.seeds as usize)
            .ok_or("too many cases")?;
        if n_units > MAX_UNITS {
            return Err(format!(
                "{n_cases} cases x {} seeds = {n_units} runs; at most {MAX_UNITS}",
                f.seeds
            ));
        }
        let fixed: Vec<(String, String)> = f
            .set
            .iter()
            .map(|(k, v)| (k.clone(), v.to_string()))
            .collect();
        let mut cases = Vec::with_capacity(n_cases);
        let mut counter = vec![0usize; factors.len()];
        for index in 0..n_cases {
            let mut case = Case {
                index,
                labels: Vec::new(),
                hs_m: None,
                period: None,
                overrides: fixed.clone(),
            };
            for (level, factor) in counter.iter().zip(&factors) {
                if let Some(l) = factor.get(*level) {
                    case.labels.extend(l.labels.iter().cloned());
                    case.overrides.extend(l.overrides.iter().cloned());
                    case.hs_m = case.hs_m.or(l.hs_m);
                    case.period = case.period.or(l.period);
                }
            }
            cases.push(case);
            // Mixed-radix increment, innermost factor fastest.
            for k in (0..factors.len()).rev() {
                counter[k] += 1;
                if counter[k] < factors[k].len() {
                    break;
                }
                counter[k] = 0;
            }
        }
        let seeds = derive_seeds(f.seed, f.seeds as usize);
        Ok(Self {
            columns,
            period,
            case_digits: digits(n_cases).max(4),
            seed_digits: digits(seeds.len()).max(2),
            cases,
            seeds,
        })
    }

    /// Number of case-seed units.
    pub fn n_units(&self) -> usize {
        self.cases.len() * self.seeds.len()
    }

    /// Unit number `k` (case-major).
    pub fn unit(&self, k: usize) -> Unit {
        let n = self.seeds.len().max(1);
        Unit {
            case: k / n,
            seed_index: k % n,
        }
    }

    /// The id of a unit, also its record's file stem: `c0012-s03`.
    pub fn unit_id(&self, u: Unit) -> String {
        format!(
            "c{:0cw$}-s{:0sw$}",
            u.case,
            u.seed_index,
            cw = self.case_digits,
            sw = self.seed_digits
        )
    }

    /// The unit of an id written by [`Plan::unit_id`], `None` for any
    /// other text.
    pub fn parse_unit_id(&self, id: &str) -> Option<Unit> {
        let (c, s) = id.strip_prefix('c')?.split_once("-s")?;
        let u = Unit {
            case: c.parse().ok()?,
            seed_index: s.parse().ok()?,
        };
        (u.case < self.cases.len() && u.seed_index < self.seeds.len() && self.unit_id(u) == id)
            .then_some(u)
    }

    /// The units of shard `shard` (see [`Shard`]), in unit order.
    pub fn shard_units(&self, shard: Shard) -> Vec<Unit> {
        (0..self.n_units())
            .filter(|k| shard.contains(*k))
            .map(|k| self.unit(k))
            .collect()
    }
}

/// `--shard I/N`: slice `index` (0-based) of `count` slices. Unit `k`
/// belongs to slice `k mod count` (round robin, so slow high-Hs cases
/// spread over all slices).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Slice index, `0 <= index < count`.
    pub index: usize,
    /// Number of slices, >= 1.
    pub count: usize,
}

impl Shard {
    /// The whole campaign.
    pub const ALL: Self = Self { index: 0, count: 1 };

    /// Whether unit `k` belongs to this slice.
    pub fn contains(self, k: usize) -> bool {
        k % self.count == self.index
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("--shard {s:?}: expected I/N with 0 <= I < N, e.g. 0/4");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn period_as_converts_tp_to_wp() {
        let c = Campaign::from_toml(
            "base_scenario = \"b\"\n[paths]\nperiod_as = \"wp_rad_s\"\n[axes]\ntp_s = [4.0, 2.0]\n",
            Path::new("c.toml"),
        )
        .unwrap();
        let p = Plan::new(&c).unwrap();
        assert_eq!(p.cases[0].labels, ["4"]);
        assert_eq!(p.cases[0].period, Some(4.0));
        let (path, v) = &p.cases[0].overrides[0];
        assert_eq!(path, "sea.wp_rad_s");
        let wp: f64 = v.parse().unwrap();
        assert!((wp - std::f64::consts::PI / 2.0).abs() < 1e-15);
        assert!(
            Campaign::from_toml(
                "base_scenario = \"b\"\n[paths]\nperiod_as = \"tp\"\n",
                Path::new("c.toml")
            )
            .is_err()
        );
    }

    #[test]
    fn seeds_are_reproducible_and_distinct() {
        let a = derive_seeds(2008, 20);
        assert_eq!(a, derive_seeds(2008, 20));
        assert_eq!(a[..5], derive_seeds(2008, 5)[..]);
        let mut b = a.clone();
        b.sort_unstable();
        b.dedup();
        assert_eq!(b.len(), 20);
        assert_ne!(a, derive_seeds(2009, 20));
    }
}
