//! [`Scenario`]: one whole operation, composed of the subsystem crates'
//! own sections, and the rules that span sections.
//!
//! Each section is its crate's type, which holds its fields, defaults and
//! range checks; this module only adds what needs more than one section:
//! the derived defaults of `[control]` (the wave number of the sea's peak,
//! the payload's height and submerged weight), the plan's depths against
//! the payload's height, the second vessel a landing or `deck` mode needs,
//! the compensator's balance against the payload's weight, the seabed at
//! the sea's depth below the plan, the tension-profile depths above the
//! seabed, the mount a compensator on the wire with mass needs (crown),
//! and the RAO files' paths relative to the scenario file.

use std::path::{Path, PathBuf};

use control::{ControlConfig, Mode, sensor::MeasurementConfig};
use crane_kinematics::CraneConfig;
use hydro::PayloadConfig;
use liftsim_core::InvalidParameter;
use liftsim_core::consts::STANDARD_GRAVITY_M_S2 as G_M_S2;
use serde::{Deserialize, Serialize};
use sim_runner::operation::{Operation, OperationConfig};
use sim_runner::seabed::SeabedConfig;
use sim_runner::simulation::SimulationConfig;
use vessel_rao::{SecondVesselConfig, VesselConfig};
use waves::{CurrentConfig, SeaConfig};
use wire_winch::{CompensatorConfig, CompensatorMount, WinchConfig, WireConfig};

use crate::bundled::normalise;

/// A scenario: every section, validated, with every default resolved
/// ([`Scenario::resolve`]); the TOML keys are the sections' field names.
/// Serialised, it is the scenario file with every default written out (it
/// parses back to itself), which `summary.json` echoes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The scenario file it was read from (not part of the file).
    #[serde(skip)]
    pub file: PathBuf,
    /// What loading noted about it (a `--set` replacing another field),
    /// one line each (not part of the file).
    #[serde(skip)]
    pub notes: Vec<String>,
    /// What importing the RAO files used, and the tables, filled by
    /// [`crate::load_scenario`] when it checks the files; the run builds
    /// its vessels from these tables rather than reading the files again
    /// (not part of the file).
    #[serde(skip)]
    pub imports: Vec<crate::imports::RaoImport>,
    /// One line, shown by `liftsim scenarios`. Default empty.
    #[serde(default)]
    pub description: String,
    /// `[simulation]`.
    #[serde(default)]
    pub simulation: SimulationConfig,
    /// `[sea]` (required).
    pub sea: SeaConfig,
    /// `[vessel]`.
    #[serde(default)]
    pub vessel: VesselConfig,
    /// `[crane]`.
    #[serde(default)]
    pub crane: CraneConfig,
    /// `[wire]`.
    #[serde(default)]
    pub wire: WireConfig,
    /// `[winch]`.
    #[serde(default)]
    pub winch: WinchConfig,
    /// `[payload]`.
    #[serde(default)]
    pub payload: PayloadConfig,
    /// `[operation]`.
    #[serde(default)]
    pub operation: OperationConfig,
    /// `[control]`.
    #[serde(default)]
    pub control: ControlConfig,
    /// `[measurement]`.
    #[serde(default)]
    pub measurement: MeasurementConfig,
    /// `[compensator]`, a passive or hybrid heave compensator in the load
    /// path.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compensator: Option<CompensatorConfig>,
    /// `[second_vessel]`, when the scenario has a receiving vessel.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub second_vessel: Option<SecondVesselConfig>,
    /// `[current]`, a steady current (on the payload and a distributed
    /// wire's nodes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub current: Option<CurrentConfig>,
    /// `[seabed]`, a flat seabed at `sea.depth_m` the payload can land on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seabed: Option<SeabedConfig>,
}

impl Scenario {
    /// Checks every section and the rules between them, resolves the RAO
    /// files against the directory of `file`, and fills every derived
    /// default. Errors name the field by its TOML path.
    pub fn resolve(&mut self, file: &Path) -> Result<(), InvalidParameter> {
        self.file = file.to_path_buf();
        self.simulation.validate("simulation")?;
        self.sea.validate("sea")?;
        self.vessel.validate("vessel")?;
        self.crane.validate("crane")?;
        self.wire.validate("wire")?;
        self.winch.validate("winch")?;
        self.payload.validate("payload")?;
        if let Some(v) = &self.second_vessel {
            v.validate("second_vessel")?;
        }
        let has_deck = self.second_vessel.is_some();
        if let Some(c) = &self.current {
            c.validate("current", self.sea.depth_m)?;
        }
        if let Some(b) = &self.seabed {
            b.validate("seabed")?;
            if self.sea.depth_m.is_none() {
                return Err(InvalidParameter::new(
                    "sea.depth_m",
                    "unset",
                    "[seabed] lies at the sea's depth: set sea.depth_m (m, in (0, 10000])",
                ));
            }
        }
        if let Some(depth) = self.sea.depth_m {
            self.check_profile_depths(depth)?;
        }
        let plan = self.plan()?;
        if let Some(c) = &self.compensator
            && c.mount == CompensatorMount::InLine
            && self.wire.segments_for(self.deepest_hanging_m(&plan)) > 1
        {
            return Err(InvalidParameter::new(
                "compensator.mount",
                "\"in-line\"",
                format!(
                    "the distributed wire ({} segments) carries only a crown-mounted compensator: \
                     set compensator.mount = \"crown\", or wire.segments = 1",
                    self.wire.segments_for(self.deepest_hanging_m(&plan))
                ),
            ));
        }
        self.control.validate("control")?;
        if self.control.mode == Mode::Deck && !has_deck {
            return Err(InvalidParameter::new(
                "control.mode",
                "\"deck\"",
                "needs a [second_vessel] section (the deck to track)",
            ));
        }
        self.measurement.validate("measurement")?;
        if let Some(c) = &self.compensator {
            c.validate("compensator")?;
            c.balance_weight_n(
                "compensator",
                self.payload.weight_in_air_n(G_M_S2),
                self.payload.submerged_weight_n(G_M_S2),
            )?;
            if c.active.is_some() {
                self.check_active_cylinder(c)?;
            }
        }

        let dir = file.parent().unwrap_or(Path::new(".")).to_path_buf();
        let resolve = |p: &Path| normalise(&dir.join(p));
        self.vessel.resolve_paths(resolve);
        if let Some(v) = &mut self.second_vessel {
            v.resolve_paths(resolve);
        }
        self.simulation.resolve();
        self.sea.resolve();
        self.crane.resolve();
        self.payload.resolve();
        let c = &mut self.control;
        if c.kappa_wavenumber_rad_m.is_none() {
            let k = waves::wavenumber_rad_m(self.sea.peak_omega_rad_s(), self.sea.depth_m)
                .map_err(|e| InvalidParameter::new("sea", "", e.to_string()))?;
            c.kappa_wavenumber_rad_m = Some(k);
        }
        c.alpha_height_m = Some(c.alpha_height_m.unwrap_or(self.payload.height_m()));
        if c.tension_setpoint_n.is_none() {
            let submerged = self.payload.submerged_weight_n(G_M_S2);
            c.tension_setpoint_n = Some(if submerged > 0.0 {
                submerged
            } else {
                0.1 * self.payload.weight_in_air_n(G_M_S2)
            });
        }
        Ok(())
    }

    /// Every profile depth (`simulation.profile_depths_m`) above the
    /// sea's depth `sea_depth_m`: the payload cannot reach one below it.
    fn check_profile_depths(&self, sea_depth_m: f64) -> Result<(), InvalidParameter> {
        for (i, &d) in self.simulation.profile_depths_m.iter().enumerate() {
            if d > sea_depth_m {
                return Err(InvalidParameter::new(
                    format!("simulation.profile_depths_m[{i}]"),
                    liftsim_core::check::fmt_number(d),
                    format!(
                        "must be a finite number in (0, {}]: the sea's depth (sea.depth_m)",
                        liftsim_core::check::fmt_number(sea_depth_m)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// A hybrid's active cylinder takes the second actuator's command
    /// (`[control.secondary]`), whose stroke must fit either side of the
    /// balance stroke.
    fn check_active_cylinder(&self, c: &CompensatorConfig) -> Result<(), InvalidParameter> {
        let Some(sec) = &self.control.secondary else {
            return Err(InvalidParameter::new(
                "compensator.active",
                "set",
                "needs [control.secondary]: the active cylinder takes the second actuator's command",
            ));
        };
        let room = c.balance_stroke_m().min(c.stroke_m - c.balance_stroke_m());
        if sec.max_stroke_m > room + 1e-12 {
            return Err(InvalidParameter::new(
                "control.secondary.max_stroke_m",
                sec.max_stroke_m,
                format!(
                    "must be <= {} m: the compensator's stroke either side of its balance stroke \
                     ({} m of {} m)",
                    liftsim_core::check::fmt_number(room),
                    liftsim_core::check::fmt_number(c.balance_stroke_m()),
                    liftsim_core::check::fmt_number(c.stroke_m)
                ),
            ));
        }
        Ok(())
    }

    /// The operator's plan, checked against the payload's height and the
    /// second vessel.
    pub fn plan(&self) -> Result<Operation, InvalidParameter> {
        self.operation.plan(
            "operation",
            self.payload.height_m(),
            self.second_vessel.is_some(),
            self.seabed_depth_m(),
        )
    }

    /// Depth of the seabed, m (`None` without `[seabed]`).
    pub fn seabed_depth_m(&self) -> Option<f64> {
        self.seabed.and(self.sea.depth_m)
    }

    /// The longest wire hanging below the crane tip in plan `op`, m: from
    /// the tip (at its highest, with the vessel at rest) to the payload's
    /// top at the plan's deepest point.
    pub fn deepest_hanging_m(&self, op: &Operation) -> f64 {
        let deepest = op
            .phases
            .iter()
            .filter_map(|p| p.target_depth_m())
            .fold(0.0, f64::max);
        let tip_up = self.crane.tip_body().map_or(0.0, |t| -t.position_m.z());
        (tip_up + deepest - self.payload.height_m()).max(1.0)
    }
}
