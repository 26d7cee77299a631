//! `[operation]`: the operator's lowering plan, as phases.
//!
//! [`OperationConfig`] is the section as a scenario file writes it (each
//! `[[operation.phases]]` entry a [`PhaseConfig`] with a `kind` and that
//! kind's fields); [`OperationConfig::plan`] checks it and gives the typed
//! [`Operation`], which [`crate::reference`] compiles into the operator's
//! reference path.

use liftsim_core::InvalidParameter;
use liftsim_core::check::{Range, field, fmt_number, unused};
use serde::{Deserialize, Serialize};

use crate::reference::ReferencePath;

/// Largest accepted `max_accel_m_s2`, m/s^2.
pub const MAX_REFERENCE_ACCEL_M_S2: f64 = 10.0;

/// Largest phase speed, m/s.
const MAX_SPEED_M_S: f64 = 10.0;

/// `[operation]` as written. Every field has a default: the thesis-like plan
/// (hold 10 s in air 5 m above still water, through the splash zone at
/// 0.2 m/s, on at 0.5 m/s to 20 m) with ramped speed changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OperationConfig {
    /// Height of the payload's lowest point above the still water level at
    /// t = 0, m, in (0, 1000] (the payload starts in air). Default 5.
    pub initial_clearance_m: f64,
    /// How the reference's speed changes where two phases meet. Default
    /// `ramp`.
    pub transitions: Transitions,
    /// Acceleration of the `ramp` transitions, m/s^2, in (0, 10] and at
    /// least what the plan's shortest phase needs (kept and checked with
    /// `step` too, unused there). Default 0.2: an operator's lever or a
    /// winch drive's speed ramp, 0.5 m/s reached in 2.5 s
    /// (docs/scenario.md).
    pub max_accel_m_s2: f64,
    /// The phases, in order (at least one); after the last one the
    /// reference holds.
    pub phases: Vec<PhaseConfig>,
}

impl Default for OperationConfig {
    fn default() -> Self {
        let phase = |kind| PhaseConfig {
            kind,
            duration_s: None,
            speed_m_s: None,
            to_depth_m: None,
            margin_m: None,
            tension_fraction: None,
            overrun_m: None,
        };
        Self {
            initial_clearance_m: 5.0,
            transitions: Transitions::Ramp,
            max_accel_m_s2: 0.2,
            phases: vec![
                PhaseConfig {
                    duration_s: Some(10.0),
                    ..phase(PhaseKind::Hold)
                },
                PhaseConfig {
                    speed_m_s: Some(0.2),
                    margin_m: Some(1.0),
                    ..phase(PhaseKind::Splash)
                },
                PhaseConfig {
                    speed_m_s: Some(0.5),
                    to_depth_m: Some(20.0),
                    ..phase(PhaseKind::Lower)
                },
            ],
        }
    }
}

/// How the operator's reference passes from one phase's speed to the next
/// (see [`crate::reference`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Transitions {
    /// Constant-acceleration blends of `max_accel_m_s2`, centred on each
    /// phase boundary: continuous speed, phase timing unchanged.
    #[default]
    Ramp,
    /// Speed steps at the boundaries (the thesis's piecewise-linear z*_w).
    Step,
}

/// The kind of a phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PhaseKind {
    /// Keep the reference still for `duration_s`.
    Hold,
    /// Lower at `speed_m_s` until the payload's lowest point is
    /// `to_depth_m` below the still water level.
    Lower,
    /// Lower through the splash zone at `speed_m_s` until the payload's top
    /// is `margin_m` under the still water level.
    Splash,
    /// Approach the second vessel's landing point at `speed_m_s` relative
    /// to it (last phase; needs `[second_vessel]`).
    Land,
    /// Lower at `speed_m_s` onto the seabed and on, paying out until the
    /// wire's tension at the payload is `tension_fraction` of the
    /// payload's submerged weight, then hold (last phase; needs
    /// `[seabed]`).
    SetDown,
}

impl PhaseKind {
    /// The name in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Self::Hold => "hold",
            Self::Lower => "lower",
            Self::Splash => "splash",
            Self::Land => "land",
            Self::SetDown => "set-down",
        }
    }
}

/// One `[[operation.phases]]` entry: a `kind` and only that kind's fields.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhaseConfig {
    /// The kind of phase.
    pub kind: PhaseKind,
    /// `hold`: duration, s, in (0, 1e6].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration_s: Option<f64>,
    /// `lower`, `splash`, `land`: speed, m/s, in (0, 10].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_m_s: Option<f64>,
    /// `lower`: target depth of the payload's lowest point below the still
    /// water level, m (positive down; negative: still above the water), in
    /// [-1000, 1e4] and deeper than at the phase's start.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to_depth_m: Option<f64>,
    /// `splash`: depth of the payload's top at the end of the phase, m, in
    /// [0, 100]. Default 1 ([`DEFAULT_SPLASH_MARGIN_M`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub margin_m: Option<f64>,
    /// `set-down`: the wire's tension at the payload, as a fraction of
    /// the payload's submerged weight, at which the set-down stops paying
    /// out, in (0, 1). Default 0.1 ([`DEFAULT_SET_DOWN_TENSION_FRACTION`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tension_fraction: Option<f64>,
    /// `set-down`: how far below the seabed the reference goes at most
    /// (the wire's stretch and the soil's give are taken up on the way),
    /// m, in (0, 100]. Default 10 ([`DEFAULT_SET_DOWN_OVERRUN_M`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub overrun_m: Option<f64>,
}

/// Default `margin_m` of a `splash` phase, m.
pub const DEFAULT_SPLASH_MARGIN_M: f64 = 1.0;

/// Default `tension_fraction` of a `set-down` phase.
pub const DEFAULT_SET_DOWN_TENSION_FRACTION: f64 = 0.1;

/// Default `overrun_m` of a `set-down` phase, m.
pub const DEFAULT_SET_DOWN_OVERRUN_M: f64 = 10.0;

/// The operator's plan, checked: what [`ReferencePath`] compiles.
#[derive(Debug, Clone, PartialEq)]
pub struct Operation {
    /// Height of the payload's lowest point above the still water level at
    /// t = 0, m (> 0: the payload starts in air).
    pub initial_clearance_m: f64,
    /// The phases, in order; after the last one the reference holds.
    pub phases: Vec<Phase>,
    /// How the reference's speed changes at the phase boundaries.
    pub transitions: Transitions,
    /// Acceleration bound of the `ramp` transitions, m/s^2 (> 0; unused
    /// with `step`).
    pub max_accel_m_s2: f64,
}

/// One phase of the operation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Phase {
    /// Hold the reference still.
    Hold {
        /// Duration, s.
        duration_s: f64,
    },
    /// Lower at a constant speed until the payload's lowest point is at a
    /// depth below the still water level.
    Lower {
        /// Lowering speed, m/s (> 0).
        speed_m_s: f64,
        /// Target depth of the payload's lowest point below the still water
        /// level, m (positive down; negative = still above the water).
        to_depth_m: f64,
    },
    /// Lower through the splash zone at a constant speed until the
    /// payload's top is `margin_m` below the still water level.
    Splash {
        /// Lowering speed, m/s.
        speed_m_s: f64,
        /// Depth of the payload's top at the end of the phase, m.
        margin_m: f64,
    },
    /// Lower onto the second vessel's landing point at a constant speed
    /// relative to it (last phase; needs `[second_vessel]`).
    Land {
        /// Approach speed relative to the deck, m/s.
        speed_m_s: f64,
    },
    /// Lower onto the seabed at a constant speed until the wire's tension
    /// at the payload falls to `tension_fraction` of the payload's
    /// submerged weight (the engine then holds the reference), at most to
    /// `overrun_m` below the seabed (last phase).
    SetDown {
        /// Lowering speed, m/s.
        speed_m_s: f64,
        /// Tension at the payload over its submerged weight at which the
        /// set-down stops.
        tension_fraction: f64,
        /// Depth of the seabed, m (positive down).
        seabed_depth_m: f64,
        /// How far below the seabed the reference goes at most, m.
        overrun_m: f64,
    },
}

impl Phase {
    /// The depth of the payload's lowest point the reference ends at, m
    /// (positive down), for a phase that lowers to a depth.
    pub fn target_depth_m(&self) -> Option<f64> {
        match *self {
            Self::Lower { to_depth_m, .. } => Some(to_depth_m),
            Self::SetDown {
                seabed_depth_m,
                overrun_m,
                ..
            } => Some(seabed_depth_m + overrun_m),
            _ => None,
        }
    }
}

impl OperationConfig {
    /// Checks the section and gives the typed plan. `at` is the section's
    /// TOML path; `payload_height_m` is the payload's vertical extent (the
    /// splash zone's depth); `has_deck` whether there is a second vessel to
    /// land on; `seabed_depth_m` the depth of a seabed to set down on, m.
    pub fn plan(
        &self,
        at: &str,
        payload_height_m: f64,
        has_deck: bool,
        seabed_depth_m: Option<f64>,
    ) -> Result<Operation, InvalidParameter> {
        let f = |name| field(at, name);
        let initial_clearance_m =
            Range::Pos(1000.0).check(&f("initial_clearance_m"), self.initial_clearance_m)?;
        let max_accel_m_s2 = Range::Pos(MAX_REFERENCE_ACCEL_M_S2)
            .check(&f("max_accel_m_s2"), self.max_accel_m_s2)?;
        if self.phases.is_empty() {
            return Err(InvalidParameter::new(
                f("phases"),
                "[]",
                "needs at least one phase (or leave it out for the default plan)",
            ));
        }
        let n = self.phases.len();
        // Depth of the payload's lowest point at the start of each phase.
        let mut depth_m = -initial_clearance_m;
        let mut phases = Vec::with_capacity(n);
        for (i, p) in self.phases.iter().enumerate() {
            let at_phase = format!("{}[{i}]", f("phases"));
            let context = PhaseContext {
                last: i + 1 == n,
                depth_m,
                payload_height_m,
                has_deck,
                seabed_depth_m,
            };
            let phase = p.typed(&at_phase, &context)?;
            depth_m = match phase {
                Phase::Lower { .. } | Phase::SetDown { .. } => {
                    phase.target_depth_m().unwrap_or(depth_m)
                }
                Phase::Splash { margin_m, .. } => payload_height_m + margin_m,
                Phase::Hold { .. } | Phase::Land { .. } => depth_m,
            };
            if let (Some(seabed), Phase::Lower { to_depth_m, .. }) = (seabed_depth_m, phase)
                && to_depth_m >= seabed
            {
                return Err(InvalidParameter::new(
                    field(&at_phase, "to_depth_m"),
                    fmt_number(to_depth_m),
                    format!(
                        "must be above the seabed ({} m deep, sea.depth_m); land with kind = \"set-down\"",
                        fmt_number(seabed)
                    ),
                ));
            }
            phases.push(phase);
        }
        let op = Operation {
            initial_clearance_m,
            phases,
            transitions: self.transitions,
            max_accel_m_s2,
        };
        let a_min = ReferencePath::min_accel_m_s2(&op, payload_height_m);
        if op.transitions == Transitions::Ramp && op.max_accel_m_s2 < a_min {
            return Err(InvalidParameter::new(
                f("max_accel_m_s2"),
                fmt_number(op.max_accel_m_s2),
                format!(
                    "too small for this plan: the speed ramps at the ends of its shortest phase would overlap; \
                     must be a finite number in [{}, {MAX_REFERENCE_ACCEL_M_S2}] (or transitions = \"step\")",
                    fmt_number((a_min * 1e6).ceil() / 1e6)
                ),
            ));
        }
        Ok(op)
    }
}

/// What a phase is checked against.
struct PhaseContext {
    /// Whether it is the plan's last phase.
    last: bool,
    /// Depth of the payload's lowest point at its start, m.
    depth_m: f64,
    /// The payload's vertical extent, m.
    payload_height_m: f64,
    /// Whether there is a second vessel to land on.
    has_deck: bool,
    /// Depth of the seabed, m.
    seabed_depth_m: Option<f64>,
}

impl PhaseConfig {
    /// The typed phase at `at` in context `c`.
    fn typed(&self, at: &str, c: &PhaseContext) -> Result<Phase, InvalidParameter> {
        let PhaseContext {
            last,
            depth_m,
            payload_height_m,
            has_deck,
            seabed_depth_m,
        } = *c;
        let f = |name| field(at, name);
        let why = format!("by kind = \"{}\"", self.kind.name());
        let k = self.kind;
        if k != PhaseKind::Hold {
            unused(&f("duration_s"), &self.duration_s, &why)?;
        }
        if k != PhaseKind::Lower {
            unused(&f("to_depth_m"), &self.to_depth_m, &why)?;
        }
        if k != PhaseKind::Splash {
            unused(&f("margin_m"), &self.margin_m, &why)?;
        }
        if k != PhaseKind::SetDown {
            unused(&f("tension_fraction"), &self.tension_fraction, &why)?;
            unused(&f("overrun_m"), &self.overrun_m, &why)?;
        }
        if k == PhaseKind::Hold {
            unused(&f("speed_m_s"), &self.speed_m_s, &why)?;
        }
        let speed = Range::Pos(MAX_SPEED_M_S);
        Ok(match k {
            PhaseKind::Hold => Phase::Hold {
                duration_s: Range::Pos(1e6).require(&f("duration_s"), self.duration_s)?,
            },
            PhaseKind::Lower => {
                let speed_m_s = speed.require(&f("speed_m_s"), self.speed_m_s)?;
                let to = Range::In(-1000.0, 1e4).require(&f("to_depth_m"), self.to_depth_m)?;
                if to <= depth_m {
                    return Err(InvalidParameter::new(
                        f("to_depth_m"),
                        fmt_number(to),
                        format!(
                            "must be deeper than the reference at the start of this phase ({} m; positive down)",
                            fmt_number(depth_m)
                        ),
                    ));
                }
                Phase::Lower {
                    speed_m_s,
                    to_depth_m: to,
                }
            }
            PhaseKind::Splash => {
                let speed_m_s = speed.require(&f("speed_m_s"), self.speed_m_s)?;
                let margin_m = Range::NonNeg(100.0).check(
                    &f("margin_m"),
                    self.margin_m.unwrap_or(DEFAULT_SPLASH_MARGIN_M),
                )?;
                if payload_height_m + margin_m <= depth_m {
                    return Err(InvalidParameter::new(
                        f("kind"),
                        "\"splash\"",
                        format!(
                            "the payload is already through the splash zone here (lowest point {} m deep)",
                            fmt_number(depth_m)
                        ),
                    ));
                }
                Phase::Splash {
                    speed_m_s,
                    margin_m,
                }
            }
            PhaseKind::Land => {
                if !has_deck {
                    return Err(InvalidParameter::new(
                        f("kind"),
                        "\"land\"",
                        "needs a [second_vessel] section to land on",
                    ));
                }
                if !last {
                    return Err(InvalidParameter::new(
                        f("kind"),
                        "\"land\"",
                        "must be the last phase",
                    ));
                }
                Phase::Land {
                    speed_m_s: speed.require(&f("speed_m_s"), self.speed_m_s)?,
                }
            }
            PhaseKind::SetDown => {
                let Some(seabed_depth_m) = seabed_depth_m else {
                    return Err(InvalidParameter::new(
                        f("kind"),
                        "\"set-down\"",
                        "needs a [seabed] section (and sea.depth_m) to set down on",
                    ));
                };
                if !last {
                    return Err(InvalidParameter::new(
                        f("kind"),
                        "\"set-down\"",
                        "must be the last phase",
                    ));
                }
                if depth_m >= seabed_depth_m {
                    return Err(InvalidParameter::new(
                        f("kind"),
                        "\"set-down\"",
                        format!(
                            "the payload is already at the seabed here (lowest point {} m deep, the seabed {} m)",
                            fmt_number(depth_m),
                            fmt_number(seabed_depth_m)
                        ),
                    ));
                }
                let fraction = self
                    .tension_fraction
                    .unwrap_or(DEFAULT_SET_DOWN_TENSION_FRACTION);
                if !(fraction > 0.0 && fraction < 1.0) {
                    return Err(InvalidParameter::new(
                        f("tension_fraction"),
                        fmt_number(fraction),
                        "must be a number in (0, 1): the share of the submerged weight left on the wire",
                    ));
                }
                Phase::SetDown {
                    speed_m_s: speed.require(&f("speed_m_s"), self.speed_m_s)?,
                    tension_fraction: fraction,
                    seabed_depth_m,
                    overrun_m: Range::Pos(100.0).check(
                        &f("overrun_m"),
                        self.overrun_m.unwrap_or(DEFAULT_SET_DOWN_OVERRUN_M),
                    )?,
                }
            }
        })
    }
}

impl Operation {
    /// The section as written for this plan (the inverse of
    /// [`OperationConfig::plan`]).
    pub fn to_config(&self) -> OperationConfig {
        let phase = |kind| PhaseConfig {
            kind,
            duration_s: None,
            speed_m_s: None,
            to_depth_m: None,
            margin_m: None,
            tension_fraction: None,
            overrun_m: None,
        };
        OperationConfig {
            initial_clearance_m: self.initial_clearance_m,
            transitions: self.transitions,
            max_accel_m_s2: self.max_accel_m_s2,
            phases: self
                .phases
                .iter()
                .map(|p| match *p {
                    Phase::Hold { duration_s } => PhaseConfig {
                        duration_s: Some(duration_s),
                        ..phase(PhaseKind::Hold)
                    },
                    Phase::Lower {
                        speed_m_s,
                        to_depth_m,
                    } => PhaseConfig {
                        speed_m_s: Some(speed_m_s),
                        to_depth_m: Some(to_depth_m),
                        ..phase(PhaseKind::Lower)
                    },
                    Phase::Splash {
                        speed_m_s,
                        margin_m,
                    } => PhaseConfig {
                        speed_m_s: Some(speed_m_s),
                        margin_m: Some(margin_m),
                        ..phase(PhaseKind::Splash)
                    },
                    Phase::Land { speed_m_s } => PhaseConfig {
                        speed_m_s: Some(speed_m_s),
                        ..phase(PhaseKind::Land)
                    },
                    Phase::SetDown {
                        speed_m_s,
                        tension_fraction,
                        overrun_m,
                        ..
                    } => PhaseConfig {
                        speed_m_s: Some(speed_m_s),
                        tension_fraction: Some(tension_fraction),
                        overrun_m: Some(overrun_m),
                        ..phase(PhaseKind::SetDown)
                    },
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_plan_is_the_thesis_lowering() {
        let op = OperationConfig::default()
            .plan("operation", 2.5, false, None)
            .unwrap();
        assert_eq!(
            op.phases,
            [
                Phase::Hold { duration_s: 10.0 },
                Phase::Splash {
                    speed_m_s: 0.2,
                    margin_m: 1.0
                },
                Phase::Lower {
                    speed_m_s: 0.5,
                    to_depth_m: 20.0
                },
            ]
        );
        assert_eq!(op.to_config(), OperationConfig::default());
    }

    #[test]
    fn phase_rules_name_the_entry() {
        let mut c = OperationConfig::default();
        c.phases[2].to_depth_m = Some(1.0);
        let e = c.plan("operation", 2.5, false, None).unwrap_err();
        assert_eq!(e.name, "operation.phases[2].to_depth_m");
        assert!(e.allowed.contains("deeper"), "{e}");
        let mut c = OperationConfig::default();
        c.phases[0].speed_m_s = Some(1.0);
        let e = c.plan("operation", 2.5, false, None).unwrap_err();
        assert!(e.allowed.contains("not used by kind = \"hold\""), "{e}");
        let mut c = OperationConfig::default();
        c.phases[2].kind = PhaseKind::Land;
        c.phases[2].to_depth_m = None;
        let e = c.plan("operation", 2.5, false, None).unwrap_err();
        assert!(e.allowed.contains("[second_vessel]"), "{e}");
    }

    #[test]
    fn a_set_down_needs_a_seabed_below_and_comes_last() {
        let mut c = OperationConfig::default();
        c.phases[2].to_depth_m = Some(100.0);
        c.phases.push(PhaseConfig {
            kind: PhaseKind::SetDown,
            speed_m_s: Some(0.3),
            duration_s: None,
            to_depth_m: None,
            margin_m: None,
            tension_fraction: None,
            overrun_m: None,
        });
        let e = c.plan("operation", 2.5, false, None).unwrap_err();
        assert!(e.allowed.contains("[seabed]"), "{e}");
        let op = c.plan("operation", 2.5, false, Some(150.0)).unwrap();
        assert_eq!(
            op.phases[3],
            Phase::SetDown {
                speed_m_s: 0.3,
                tension_fraction: DEFAULT_SET_DOWN_TENSION_FRACTION,
                seabed_depth_m: 150.0,
                overrun_m: DEFAULT_SET_DOWN_OVERRUN_M,
            }
        );
        assert_eq!(op.phases[3].target_depth_m(), Some(160.0));
        let e = c.plan("operation", 2.5, false, Some(90.0)).unwrap_err();
        assert_eq!(e.name, "operation.phases[2].to_depth_m");
        assert!(e.allowed.contains("seabed"), "{e}");
        c.phases[3].tension_fraction = Some(1.0);
        let e = c.plan("operation", 2.5, false, Some(150.0)).unwrap_err();
        assert_eq!(e.name, "operation.phases[3].tension_fraction");
        c.phases[3].tension_fraction = None;
        c.phases[0].overrun_m = Some(1.0);
        let e = c.plan("operation", 2.5, false, Some(150.0)).unwrap_err();
        assert!(e.allowed.contains("not used by kind = \"hold\""), "{e}");
    }
}
