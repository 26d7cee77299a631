//! `[vessel]` and `[second_vessel]`: the crane vessel and the receiving
//! vessel of a scenario, as the file writes them.
//!
//! RAO file paths are written relative to the scenario file;
//! [`VesselConfig::resolve_paths`] makes them relative to the process (the
//! scenario layer calls it with the scenario's directory). The sub-table
//! `import` (`[vessel.import]`, `[second_vessel.import]`) holds the
//! [`ImportOptions`] the file is read with ([`crate::import_table`]).

use std::path::{Path, PathBuf};

use liftsim_core::InvalidParameter;
use liftsim_core::check::{Range, field, require_vec3};
use liftsim_core::wave::WaveComponent;
use serde::{Deserialize, Serialize};

use crate::{Error, ImportOptions, ImportedTable, Placement, RaoTable, RaoVessel, import_table};

/// `[vessel]`: the crane vessel.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VesselConfig {
    /// The motion RAOs (liftsim `.json`, WAMIT `.4` or Capytaine `.nc`);
    /// required.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rao_file: Option<PathBuf>,
    /// Heading of the bow, deg from north towards east, in [-360, 360].
    /// Default 0.
    pub heading_deg: f64,
    /// `[vessel.import]`: how to read `rao_file`. Default: everything from
    /// the file (and a WAMIT run's `.out` / `.cfg`).
    #[serde(skip_serializing_if = "ImportOptions::is_empty")]
    pub import: ImportOptions,
}

/// `[second_vessel]`: the receiving vessel of a vessel-to-vessel transfer
/// and the landing point on its deck.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SecondVesselConfig {
    /// Its motion RAOs (`.json`, WAMIT `.4` or Capytaine `.nc`); required.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rao_file: Option<PathBuf>,
    /// Its origin relative to the crane vessel's mean position, m, NED,
    /// each in [-1e4, 1e4]; required.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub offset_m: Option<[f64; 3]>,
    /// Heading of its bow, deg from north towards east, in [-360, 360].
    /// Default 0.
    pub heading_deg: f64,
    /// The landing point on its deck, m, in its own BODY frame (z down: a
    /// deck 3 m above its origin has z = -3), each in [-500, 500];
    /// required.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub landing_point_body_m: Option<[f64; 3]>,
    /// `[second_vessel.import]`: how to read `rao_file`, as
    /// [`VesselConfig::import`].
    #[serde(skip_serializing_if = "ImportOptions::is_empty")]
    pub import: ImportOptions,
}

/// Checks an RAO file name: given, and a `.json`, `.4` or `.nc` file (the
/// extensions [`import_table`] reads, in lower case).
fn check_rao_file(name: &str, v: &Option<PathBuf>) -> Result<PathBuf, InvalidParameter> {
    let Some(p) = v else {
        return Err(InvalidParameter::new(
            name,
            "(missing)",
            "required: an RAO file (liftsim .json, WAMIT .4 or Capytaine .nc), relative to the \
             scenario file",
        ));
    };
    let ext = p.extension().and_then(|e| e.to_str());
    if !matches!(ext, Some("json") | Some("4") | Some("nc")) {
        return Err(InvalidParameter::new(
            name,
            format!("\"{}\"", p.display()),
            "must name a liftsim .json, WAMIT .4 or Capytaine .nc RAO file",
        ));
    }
    Ok(p.clone())
}

/// Replaces the path in `p` by `resolve(p)`.
fn resolve_in(p: &mut Option<PathBuf>, resolve: impl Fn(&Path) -> PathBuf) {
    if let Some(f) = p {
        *f = resolve(f);
    }
}

impl VesselConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        check_rao_file(&field(at, "rao_file"), &self.rao_file)?;
        Range::In(-360.0, 360.0).check(&field(at, "heading_deg"), self.heading_deg)?;
        self.import.validate(&field(at, "import"))
    }

    /// Replaces `rao_file` (as written, relative to the scenario file) by
    /// `resolve(rao_file)` (the scenario layer's path resolution).
    pub fn resolve_paths(&mut self, resolve: impl Fn(&Path) -> PathBuf) {
        resolve_in(&mut self.rao_file, resolve);
    }

    /// The RAO table read from `rao_file` with the `import` options, and
    /// its provenance.
    pub fn import_table(&self) -> Result<ImportedTable, Error> {
        let path = check_rao_file("vessel.rao_file", &self.rao_file)?;
        import_table(&path, &self.import)
    }

    /// The vessel at its mean position (the NED origin) moving in the sea
    /// of `components`, with its RAO table `table` (what
    /// [`Self::import_table`] reads).
    pub fn vessel(
        &self,
        table: &RaoTable,
        components: &[WaveComponent],
    ) -> Result<RaoVessel, Error> {
        RaoVessel::new(
            table,
            components,
            Placement::new(0.0, 0.0, self.heading_deg.to_radians())?,
        )
    }
}

impl SecondVesselConfig {
    /// Checks every field; `at` is the section's TOML path.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        let f = |name| field(at, name);
        check_rao_file(&f("rao_file"), &self.rao_file)?;
        require_vec3(&f("offset_m"), self.offset_m, 1e4)?;
        Range::In(-360.0, 360.0).check(&f("heading_deg"), self.heading_deg)?;
        require_vec3(&f("landing_point_body_m"), self.landing_point_body_m, 500.0)?;
        self.import.validate(&f("import"))
    }

    /// Replaces `rao_file` by `resolve(rao_file)`, as
    /// [`VesselConfig::resolve_paths`].
    pub fn resolve_paths(&mut self, resolve: impl Fn(&Path) -> PathBuf) {
        resolve_in(&mut self.rao_file, resolve);
    }

    /// The RAO table read from `rao_file` with the `import` options, and
    /// its provenance.
    pub fn import_table(&self) -> Result<ImportedTable, Error> {
        let path = check_rao_file("second_vessel.rao_file", &self.rao_file)?;
        import_table(&path, &self.import)
    }

    /// The vessel at its offset, moving in the sea of `components`, with
    /// its RAO table `table` (what [`Self::import_table`] reads).
    pub fn vessel(
        &self,
        table: &RaoTable,
        components: &[WaveComponent],
    ) -> Result<RaoVessel, Error> {
        let [n, e, _] = require_vec3("second_vessel.offset_m", self.offset_m, 1e4)?;
        RaoVessel::new(
            table,
            components,
            Placement::new(n, e, self.heading_deg.to_radians())?,
        )
    }

    /// The landing point, m, in the vessel's BODY frame.
    pub fn landing_point_body_m(&self) -> Result<[f64; 3], InvalidParameter> {
        require_vec3(
            "second_vessel.landing_point_body_m",
            self.landing_point_body_m,
            500.0,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rao_file_is_required_and_a_known_format() {
        let e = VesselConfig::default().validate("vessel").unwrap_err();
        assert_eq!(
            (e.name.as_str(), e.value.as_str()),
            ("vessel.rao_file", "(missing)")
        );
        let v = VesselConfig {
            rao_file: Some("v.csv".into()),
            ..VesselConfig::default()
        };
        assert!(
            v.validate("vessel")
                .unwrap_err()
                .allowed
                .contains(".json, WAMIT .4 or Capytaine .nc")
        );
        let mut v = VesselConfig {
            rao_file: Some("v.json".into()),
            ..VesselConfig::default()
        };
        v.resolve_paths(|p| Path::new("/data/scenarios").join(p));
        assert_eq!(v.rao_file, Some(PathBuf::from("/data/scenarios/v.json")));
    }

    #[test]
    fn import_options_are_a_sub_table_checked_by_toml_path() {
        let v: VesselConfig = toml::from_str(
            "rao_file = \"v.4\"\n[import]\nulen_m = 10.0\nperiod_column = \"frequency\"\n\
             solved_modes = [\"surge\", \"heave\"]\nwater_depth_m = inf\n",
        )
        .unwrap();
        assert_eq!(v.import.ulen_m, Some(10.0));
        assert_eq!(v.import.period_column, Some(crate::PeriodColumn::Frequency));
        assert_eq!(v.import.water_depth_m, Some(f64::INFINITY));
        v.validate("vessel").unwrap();
        // Written back, only the options given appear; none: no table.
        let text = toml::to_string(&v).unwrap();
        assert!(
            text.contains("[import]") && !text.contains("xbody_m"),
            "{text}"
        );
        assert_eq!(toml::from_str::<VesselConfig>(&text).unwrap(), v);
        let plain = VesselConfig {
            rao_file: Some("v.json".into()),
            ..VesselConfig::default()
        };
        assert!(!toml::to_string(&plain).unwrap().contains("import"));
        for (toml_text, name, value) in [
            ("ulen_m = 0.0", "vessel.import.ulen_m", "0"),
            ("water_depth_m = -5.0", "vessel.import.water_depth_m", "-5"),
            ("water_depth_m = nan", "vessel.import.water_depth_m", "nan"),
            (
                "xbody_m = [0.0, 1e9, 0.0]",
                "vessel.import.xbody_m",
                "[0, 1000000000, 0]",
            ),
            ("solved_modes = []", "vessel.import.solved_modes", "[]"),
            (
                "solved_modes = [\"heave\", \"heave\"]",
                "vessel.import.solved_modes",
                "[\"heave\", \"heave\"]",
            ),
        ] {
            let v: VesselConfig =
                toml::from_str(&format!("rao_file = \"v.4\"\n[import]\n{toml_text}\n")).unwrap();
            let e = v.validate("vessel").unwrap_err();
            assert_eq!((e.name.as_str(), e.value.as_str()), (name, value), "{e}");
        }
        let e = toml::from_str::<VesselConfig>("[import]\nulen = 2.0\n").unwrap_err();
        assert!(e.to_string().contains("unknown field `ulen`"), "{e}");
    }
}
