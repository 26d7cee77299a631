//! The campaign file (TOML): base scenario, axes, seeds and operability
//! criteria, as read by serde, and its validation. docs/campaigns.md
//! documents the format field by field.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::metrics::{Metric, Timing};

/// Largest number of seeds per case a campaign may ask for.
pub const MAX_SEEDS: u32 = 100_000;
/// Largest number of values one grid may expand to.
pub const MAX_GRID_VALUES: usize = 100_000;

/// A campaign file as written by the user.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignFile {
    /// Free-form name, echoed in reports.
    #[serde(default)]
    pub name: Option<String>,
    /// The scenario every case starts from, relative to the campaign file.
    pub base_scenario: PathBuf,
    /// The campaign seed; the per-case seed list is derived from it
    /// (see [`crate::cases::derive_seeds`]).
    #[serde(default = "default_campaign_seed")]
    pub seed: u64,
    /// Number of seeds (wave realisations) per case; every case gets the
    /// same seed list (common random numbers across cases).
    #[serde(default = "default_seeds")]
    pub seeds: u32,
    /// Fixed overrides applied to every case: TOML path to TOML value.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// The timing metrics left out of every record because they are not
    /// a function of the inputs (`wall_seconds`, `realtime_factor`); keeps
    /// outputs bitwise deterministic.
    #[serde(default = "default_drop_metrics")]
    pub drop_metrics: Vec<Timing>,
    /// The control mode the gain from compensation is measured against.
    #[serde(default = "default_baseline_mode")]
    pub baseline_mode: String,
    /// The scenario TOML paths the named axes and the seed set.
    #[serde(default)]
    pub paths: Paths,
    /// The named axes.
    #[serde(default)]
    pub axes: NamedAxes,
    /// A list of sea states (Hs with Tp or wp, paired), instead of the
    /// Hs x Tp grid of `axes`.
    #[serde(default, rename = "sea_state", skip_serializing_if = "Vec::is_empty")]
    pub sea_states: Vec<SeaState>,
    /// Generic axes: any scenario field by its TOML path.
    #[serde(default, rename = "axis", skip_serializing_if = "Vec::is_empty")]
    pub axis: Vec<GenericAxis>,
    /// The operability criteria.
    #[serde(default)]
    pub criteria: Criteria,
}

fn default_campaign_seed() -> u64 {
    1
}
fn default_seeds() -> u32 {
    1
}
fn default_drop_metrics() -> Vec<Timing> {
    vec![Timing::WallSeconds, Timing::RealtimeFactor]
}
fn default_baseline_mode() -> String {
    "none".to_owned()
}

/// The scenario TOML paths that the named axes and the seed write to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Paths {
    /// Significant wave height, m.
    pub hs_m: String,
    /// Peak period, s.
    pub tp_s: String,
    /// Peak frequency, rad/s.
    pub wp_rad_s: String,
    /// Wave heading, degrees.
    pub heading_deg: String,
    /// Control mode name.
    pub control_mode: String,
    /// Wave realisation seed (an integer).
    pub seed: String,
    /// Which scenario field the period axis writes: `"tp_s"` or
    /// `"wp_rad_s"`, converting with `wp = 2 pi / Tp`; by default the
    /// field the axis is given as. Lets a Tp grid drive a base scenario
    /// that gives its sea state as wp (a scenario takes only one of them).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period_as: Option<String>,
}

impl Default for Paths {
    fn default() -> Self {
        Self {
            hs_m: "sea.hs_m".to_owned(),
            tp_s: "sea.tp_s".to_owned(),
            wp_rad_s: "sea.wp_rad_s".to_owned(),
            heading_deg: "sea.heading_deg".to_owned(),
            control_mode: "control.mode".to_owned(),
            seed: "sea.seed".to_owned(),
            period_as: None,
        }
    }
}

/// A list of numbers: explicit, or `{ from, to, step }` (both ends
/// included; value i is `from + i * step` rounded to 1e-9).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Grid {
    /// Explicit values, in the given order.
    List(Vec<f64>),
    /// An arithmetic progression.
    Range {
        /// First value.
        from: f64,
        /// Last value (included when on the grid).
        to: f64,
        /// Step, > 0.
        step: f64,
    },
}

impl Grid {
    /// The values of the grid, or a message saying what is wrong.
    pub fn values(&self) -> std::result::Result<Vec<f64>, String> {
        let v = match self {
            Self::List(v) => v.clone(),
            Self::Range { from, to, step } => {
                if !(from.is_finite() && to.is_finite() && step.is_finite()) {
                    return Err("from, to and step must be finite".to_owned());
                }
                if *step <= 0.0 {
                    return Err("step must be > 0".to_owned());
                }
                if to < from {
                    return Err("to must be >= from".to_owned());
                }
                let n = ((to - from) / step + 1e-9).floor();
                if n >= MAX_GRID_VALUES as f64 {
                    return Err(format!("at most {MAX_GRID_VALUES} values"));
                }
                // n is a small non-negative integer here.
                let n = n as usize;
                (0..=n)
                    .map(|i| ((from + i as f64 * step) * 1e9).round() / 1e9)
                    .collect()
            }
        };
        if v.is_empty() {
            return Err("at least one value".to_owned());
        }
        if v.len() > MAX_GRID_VALUES {
            return Err(format!("at most {MAX_GRID_VALUES} values"));
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err("values must be finite".to_owned());
        }
        Ok(v)
    }
}

/// The named axes (each optional; absent means the base scenario's value).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NamedAxes {
    /// Significant wave heights, m (> 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hs_m: Option<Grid>,
    /// Peak periods, s (> 0). Not with `wp_rad_s`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tp_s: Option<Grid>,
    /// Peak frequencies, rad/s (> 0). Not with `tp_s`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wp_rad_s: Option<Grid>,
    /// Wave headings, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<Grid>,
    /// Control mode names (`none`, `heave`, `wave-sync`, ...).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control_mode: Option<Vec<String>>,
}

/// One sea state of a `[[sea_state]]` list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaState {
    /// Label (e.g. `SS5`), a column of the reports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Significant wave height, m (> 0).
    pub hs_m: f64,
    /// Peak period, s (> 0); exactly one of `tp_s`, `wp_rad_s`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tp_s: Option<f64>,
    /// Peak frequency, rad/s (> 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wp_rad_s: Option<f64>,
}

/// A generic axis: any scenario field by its TOML path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GenericAxis {
    /// TOML path in the scenario, e.g. `wire.diameter_m`.
    pub path: String,
    /// Column name in the reports; the path when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The values (any TOML value).
    pub values: Vec<toml::Value>,
}

/// Limit on the maximum wire tension: a number in N or `"swl"` (the
/// summary's `safe_working_load_n`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TensionLimit {
    /// An explicit limit, N.
    Newton(f64),
    /// `"swl"`: the run's own `safe_working_load_n`.
    Named(String),
}

/// A limit on any summary metric.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricLimit {
    /// The metric (its `summary.json` key).
    pub metric: Metric,
    /// Largest allowed value (inclusive).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// Smallest allowed value (inclusive).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
}

/// Operability criteria, each optional. A run passes when it completed
/// and meets every criterion given; a case is operable when at least
/// `pass_fraction` of its seeds pass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Criteria {
    /// `slack_events == 0`.
    #[serde(default)]
    pub no_slack: bool,
    /// `dnv_slack_sling_ok == true` (DNV-RP-H103 slack sling criterion).
    #[serde(default)]
    pub dnv_slack_sling: bool,
    /// `max_wire_tension_n <=` this value (N) or the SWL.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_tension_n: Option<TensionLimit>,
    /// `landing_relative_velocity_m_s <=` this, m/s (null passes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub landing_velocity_m_s: Option<f64>,
    /// `max_winch_speed_m_s <=` this, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_winch_speed_m_s: Option<f64>,
    /// `max_winch_power_w <=` this, W.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_winch_power_w: Option<f64>,
    /// Fraction of seeds that must pass for the case to be operable,
    /// in (0, 1].
    #[serde(default = "default_pass_fraction")]
    pub pass_fraction: f64,
    /// Further limits on any summary metric.
    #[serde(default, rename = "metric", skip_serializing_if = "Vec::is_empty")]
    pub metric: Vec<MetricLimit>,
}

fn default_pass_fraction() -> f64 {
    1.0
}

impl Default for Criteria {
    fn default() -> Self {
        Self {
            no_slack: false,
            dnv_slack_sling: false,
            max_tension_n: None,
            landing_velocity_m_s: None,
            max_winch_speed_m_s: None,
            max_winch_power_w: None,
            pass_fraction: 1.0,
            metric: Vec::new(),
        }
    }
}

/// A loaded and validated campaign with the file it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Campaign {
    /// The campaign as written.
    pub file: CampaignFile,
    /// The campaign file's path.
    pub path: PathBuf,
    /// The campaign file's text, copied into the output directory.
    pub text: String,
}

impl Campaign {
    /// Reads and validates a campaign file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::from_toml(&text, path)
    }

    /// Parses and validates campaign text; `path` is used for messages
    /// and to resolve the base scenario.
    pub fn from_toml(text: &str, path: &Path) -> Result<Self> {
        let file: CampaignFile = toml::from_str(text).map_err(|e| Error::CampaignParse {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        let campaign = Self {
            file,
            path: path.to_owned(),
            text: text.to_owned(),
        };
        campaign.validate()?;
        Ok(campaign)
    }

    /// The base scenario's path, resolved against the campaign file's
    /// directory.
    pub fn base_scenario(&self) -> PathBuf {
        let dir = self.path.parent().unwrap_or_else(|| Path::new(""));
        dir.join(&self.file.base_scenario)
    }

    fn invalid(&self, field: &str, value: impl std::fmt::Display, allowed: &str) -> Error {
        Error::CampaignInvalid {
            path: self.path.clone(),
            field: field.to_owned(),
            value: value.to_string(),
            allowed: allowed.to_owned(),
        }
    }

    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<()> {
        let f = &self.file;
        if f.seeds == 0 || f.seeds > MAX_SEEDS {
            return Err(self.invalid("seeds", f.seeds, "an integer in 1..=100000"));
        }
        let positive_grid = |field: &str, g: &Option<Grid>| -> Result<()> {
            if let Some(g) = g {
                let v = g
                    .values()
                    .map_err(|m| self.invalid(field, format!("{g:?}"), &m))?;
                if let Some(bad) = v.iter().find(|x| **x <= 0.0) {
                    return Err(self.invalid(field, bad, "values must be > 0"));
                }
            }
            Ok(())
        };
        positive_grid("axes.hs_m", &f.axes.hs_m)?;
        positive_grid("axes.tp_s", &f.axes.tp_s)?;
        positive_grid("axes.wp_rad_s", &f.axes.wp_rad_s)?;
        if let Some(g) = &f.axes.heading_deg {
            g.values()
                .map_err(|m| self.invalid("axes.heading_deg", format!("{g:?}"), &m))?;
        }
        if f.axes.tp_s.is_some() && f.axes.wp_rad_s.is_some() {
            return Err(self.invalid(
                "axes.wp_rad_s",
                "(given with axes.tp_s)",
                "give the period axis as tp_s or as wp_rad_s, not both",
            ));
        }
        if let Some(modes) = &f.axes.control_mode {
            if modes.is_empty() {
                return Err(self.invalid("axes.control_mode", "[]", "at least one mode"));
            }
            if let Some(m) = modes.iter().find(|m| m.trim().is_empty()) {
                return Err(self.invalid("axes.control_mode", format!("{m:?}"), "non-empty names"));
            }
            check_unique(modes.iter().map(String::as_str))
                .map_err(|d| self.invalid("axes.control_mode", d, "each mode once"))?;
        }
        if let Some(p) = &f.paths.period_as
            && p != "tp_s"
            && p != "wp_rad_s"
        {
            return Err(self.invalid(
                "paths.period_as",
                format!("{p:?}"),
                "\"tp_s\" or \"wp_rad_s\"",
            ));
        }
        self.validate_sea_states()?;
        self.validate_generic_axes()?;
        self.validate_criteria()?;
        Ok(())
    }

    fn validate_sea_states(&self) -> Result<()> {
        let f = &self.file;
        if f.sea_states.is_empty() {
            return Ok(());
        }
        if f.axes.hs_m.is_some() || f.axes.tp_s.is_some() || f.axes.wp_rad_s.is_some() {
            return Err(self.invalid(
                "sea_state",
                "(given with axes.hs_m / tp_s / wp_rad_s)",
                "give either a [[sea_state]] list or Hs/period axes, not both",
            ));
        }
        let uses_tp = f.sea_states.first().is_some_and(|s| s.tp_s.is_some());
        for (i, s) in f.sea_states.iter().enumerate() {
            let field = |name: &str| format!("sea_state[{i}].{name}");
            if !(s.hs_m.is_finite() && s.hs_m > 0.0) {
                return Err(self.invalid(&field("hs_m"), s.hs_m, "a finite value > 0"));
            }
            match (s.tp_s, s.wp_rad_s) {
                (Some(_), Some(_)) | (None, None) => {
                    return Err(self.invalid(
                        &field("tp_s"),
                        format!("{:?} / wp_rad_s {:?}", s.tp_s, s.wp_rad_s),
                        "exactly one of tp_s and wp_rad_s",
                    ));
                }
                (Some(p), None) | (None, Some(p)) => {
                    if !(p.is_finite() && p > 0.0) {
                        return Err(self.invalid(&field("tp_s|wp_rad_s"), p, "a finite value > 0"));
                    }
                }
            }
            if s.tp_s.is_some() != uses_tp {
                return Err(self.invalid(
                    &field("tp_s|wp_rad_s"),
                    "(mixed)",
                    "every sea state gives the same one of tp_s and wp_rad_s",
                ));
            }
        }
        let names: Vec<&str> = f
            .sea_states
            .iter()
            .filter_map(|s| s.name.as_deref())
            .collect();
        if !names.is_empty() && names.len() != f.sea_states.len() {
            return Err(self.invalid(
                "sea_state.name",
                "(some missing)",
                "name all sea states or none",
            ));
        }
        check_unique(names.iter().copied())
            .map_err(|d| self.invalid("sea_state.name", d, "unique names"))?;
        Ok(())
    }

    fn validate_generic_axes(&self) -> Result<()> {
        let f = &self.file;
        let mut paths: Vec<&str> = f.set.keys().map(String::as_str).collect();
        let p = &f.paths;
        let has_tp = f.axes.tp_s.is_some() || f.sea_states.iter().any(|s| s.tp_s.is_some());
        let has_wp = f.axes.wp_rad_s.is_some() || f.sea_states.iter().any(|s| s.wp_rad_s.is_some());
        // The field the period axis writes (paths.period_as may redirect it).
        let (writes_tp, writes_wp) = match p.period_as.as_deref() {
            Some("tp_s") => (has_tp || has_wp, false),
            Some("wp_rad_s") => (false, has_tp || has_wp),
            _ => (has_tp, has_wp),
        };
        let named_in_use = [
            (
                f.axes.hs_m.is_some() || !f.sea_states.is_empty(),
                p.hs_m.as_str(),
            ),
            (writes_tp, p.tp_s.as_str()),
            (writes_wp, p.wp_rad_s.as_str()),
            (f.axes.heading_deg.is_some(), p.heading_deg.as_str()),
            (f.axes.control_mode.is_some(), p.control_mode.as_str()),
            (true, p.seed.as_str()),
        ];
        paths.extend(named_in_use.iter().filter(|(u, _)| *u).map(|(_, p)| *p));
        let mut names: Vec<String> = Vec::new();
        for (i, a) in f.axis.iter().enumerate() {
            if a.path.trim().is_empty() {
                return Err(self.invalid(&format!("axis[{i}].path"), "\"\"", "a TOML path"));
            }
            if a.values.is_empty() {
                return Err(self.invalid(&format!("axis[{i}].values"), "[]", "at least one value"));
            }
            if a.values.len() > MAX_GRID_VALUES {
                return Err(self.invalid(
                    &format!("axis[{i}].values"),
                    a.values.len(),
                    "at most 100000 values",
                ));
            }
            paths.push(a.path.as_str());
            names.push(a.name.clone().unwrap_or_else(|| a.path.clone()));
        }
        check_unique(paths.iter().copied()).map_err(|d| {
            self.invalid(
                "axis.path / set",
                d,
                "each scenario path is set by one axis, `set` entry or named axis only",
            )
        })?;
        let reserved = crate::cases::RESERVED_COLUMNS;
        if let Some(n) = names
            .iter()
            .find(|n| reserved.contains(&n.as_str()) || n.is_empty())
        {
            return Err(self.invalid(
                "axis.name",
                format!("{n:?}"),
                "a non-empty name that is not a named axis or report column",
            ));
        }
        check_unique(names.iter().map(String::as_str))
            .map_err(|d| self.invalid("axis.name", d, "unique column names"))?;
        Ok(())
    }

    fn validate_criteria(&self) -> Result<()> {
        let c = &self.file.criteria;
        if !(c.pass_fraction > 0.0 && c.pass_fraction <= 1.0) {
            return Err(self.invalid(
                "criteria.pass_fraction",
                c.pass_fraction,
                "a value in (0, 1]",
            ));
        }
        let positive = |field: &str, v: Option<f64>| -> Result<()> {
            match v {
                Some(x) if !(x.is_finite() && x > 0.0) => {
                    Err(self.invalid(field, x, "a finite value > 0"))
                }
                _ => Ok(()),
            }
        };
        match &c.max_tension_n {
            Some(TensionLimit::Newton(x)) => positive("criteria.max_tension_n", Some(*x))?,
            Some(TensionLimit::Named(s)) if s != "swl" => {
                return Err(self.invalid(
                    "criteria.max_tension_n",
                    format!("{s:?}"),
                    "a tension in N or \"swl\"",
                ));
            }
            _ => {}
        }
        positive("criteria.landing_velocity_m_s", c.landing_velocity_m_s)?;
        positive("criteria.max_winch_speed_m_s", c.max_winch_speed_m_s)?;
        positive("criteria.max_winch_power_w", c.max_winch_power_w)?;
        for (i, m) in c.metric.iter().enumerate() {
            if m.max.is_none() && m.min.is_none() {
                return Err(self.invalid(
                    &format!("criteria.metric[{i}]"),
                    m.metric,
                    "give max, min or both",
                ));
            }
            for v in [m.max, m.min].into_iter().flatten() {
                if !v.is_finite() {
                    return Err(self.invalid(&format!("criteria.metric[{i}]"), v, "finite limits"));
                }
            }
        }
        Ok(())
    }
}

/// `Err(duplicate)` when a name occurs twice.
fn check_unique<'a>(names: impl Iterator<Item = &'a str>) -> std::result::Result<(), String> {
    let mut seen = std::collections::BTreeSet::new();
    for n in names {
        if !seen.insert(n) {
            return Err(format!("{n:?} twice"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Campaign> {
        Campaign::from_toml(text, Path::new("/x/c.toml"))
    }

    #[test]
    fn range_grid_includes_both_ends_without_drift() {
        let g = Grid::Range {
            from: 1.0,
            to: 6.0,
            step: 0.5,
        };
        let v = g.values().unwrap();
        assert_eq!(v.len(), 11);
        assert_eq!(v[0], 1.0);
        assert_eq!(v[10], 6.0);
        let g = Grid::Range {
            from: 0.1,
            to: 0.3,
            step: 0.1,
        };
        assert_eq!(g.values().unwrap(), vec![0.1, 0.2, 0.3]);
    }

    #[test]
    fn unknown_field_is_rejected_with_its_name() {
        let e = parse("base_scenario = \"b.toml\"\nsedes = 3\n").unwrap_err();
        assert!(e.to_string().contains("sedes"), "{e}");
    }

    #[test]
    fn bad_values_name_the_field() {
        let e = parse("base_scenario = \"b.toml\"\n[axes]\nhs_m = [1.0, -2.0]\n").unwrap_err();
        assert!(e.to_string().contains("axes.hs_m"), "{e}");
        let e = parse("base_scenario = \"b.toml\"\n[axes]\ntp_s = [5.0]\nwp_rad_s = [1.0]\n")
            .unwrap_err();
        assert!(e.to_string().contains("wp_rad_s"), "{e}");
        let e = parse("base_scenario = \"b.toml\"\n[criteria]\npass_fraction = 1.5\n").unwrap_err();
        assert!(e.to_string().contains("pass_fraction"), "{e}");
        let e =
            parse("base_scenario = \"b.toml\"\n[criteria]\nmax_tension_n = \"mbl\"\n").unwrap_err();
        assert!(e.to_string().contains("swl"), "{e}");
        let e =
            parse("base_scenario = \"b.toml\"\n[set]\n\"sea.hs_m\" = 2.0\n[axes]\nhs_m = [1.0]\n")
                .unwrap_err();
        assert!(e.to_string().contains("sea.hs_m"), "{e}");
    }

    #[test]
    fn base_scenario_resolves_against_campaign_dir() {
        let c = parse("base_scenario = \"../scenarios/s.toml\"\n").unwrap();
        assert_eq!(c.base_scenario(), PathBuf::from("/x/../scenarios/s.toml"));
    }
}
