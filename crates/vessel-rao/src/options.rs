//! How to read an RAO file ([`ImportOptions`]), the values used where
//! neither the user nor the file says anything ([`DEFAULTS`]), and what was
//! used and where it came from ([`Provenance`], the block `liftsim rao
//! --info` prints).
//!
//! Every option is `None` by default: "take it from the file (or the WAMIT
//! `.out` / `.cfg` beside a `.4`), else from [`DEFAULTS`]". `Some(..)` is
//! the user's override. [`ImportOptions`] deserializes (snake_case keys,
//! units in the names, unknown keys rejected) so that a scenario file can
//! hold it as a sub-table.

use std::fmt;

use liftsim_core::InvalidParameter;
use liftsim_core::check::{Range, field, fmt_number, vec3_within};
use serde::{Deserialize, Serialize};

use crate::Dof;

/// An option's name in [`ImportOptions`] and its command-line flag, used
/// in error messages and in the provenance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OptionName {
    /// Field of [`ImportOptions`] (scenario key).
    pub field: &'static str,
    /// Command-line flag of `liftsim rao`.
    pub flag: &'static str,
}

/// The names of the options.
pub mod names {
    use super::OptionName;
    /// [`super::ImportOptions::ulen_m`].
    pub const ULEN: OptionName = OptionName {
        field: "ulen_m",
        flag: "--ulen",
    };
    /// [`super::ImportOptions::period_column`].
    pub const PERIOD_COLUMN: OptionName = OptionName {
        field: "period_column",
        flag: "--period-column",
    };
    /// [`super::ImportOptions::header_lines`].
    pub const HEADER_LINES: OptionName = OptionName {
        field: "header_lines",
        flag: "--header-lines",
    };
    /// [`super::ImportOptions::solved_modes`].
    pub const SOLVED_MODES: OptionName = OptionName {
        field: "solved_modes",
        flag: "--solved-modes",
    };
    /// [`super::ImportOptions::xbody_m`].
    pub const XBODY: OptionName = OptionName {
        field: "xbody_m",
        flag: "--xbody",
    };
    /// [`super::ImportOptions::water_depth_m`].
    pub const WATER_DEPTH: OptionName = OptionName {
        field: "water_depth_m",
        flag: "--water-depth",
    };
    /// [`super::ImportOptions::mirror_port_starboard`].
    pub const MIRROR: OptionName = OptionName {
        field: "mirror_port_starboard",
        flag: "--mirror",
    };
    /// [`super::ImportOptions::free_floating`].
    pub const FREE_FLOATING: OptionName = OptionName {
        field: "free_floating",
        flag: "--free-floating",
    };
    /// [`super::ImportOptions::long_wave_check`].
    pub const LONG_WAVE_CHECK: OptionName = OptionName {
        field: "long_wave_check",
        flag: "--long-wave-check",
    };
}

/// What the first column of a WAMIT numeric output file holds (WAMIT's
/// `IPEROUT`, 1..4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PeriodColumn {
    /// `IPEROUT = 1`: wave period `T`, s (`-1` = infinite, `0` = zero period).
    Period,
    /// `IPEROUT = 2`: wave frequency `w = 2 pi / T`, rad/s.
    Frequency,
    /// `IPEROUT = 3`: infinite-depth wavenumber, non-dimensional,
    /// `K L = w^2 L / g` (`L` = ULEN).
    InfiniteDepthWavenumber,
    /// `IPEROUT = 4`: finite-depth wavenumber, non-dimensional, `nu L` with
    /// `nu tanh(nu h) = w^2 / g`.
    FiniteDepthWavenumber,
}

impl PeriodColumn {
    /// All four, in `IPEROUT` order.
    pub const ALL: [PeriodColumn; 4] = [
        PeriodColumn::Period,
        PeriodColumn::Frequency,
        PeriodColumn::InfiniteDepthWavenumber,
        PeriodColumn::FiniteDepthWavenumber,
    ];

    /// WAMIT's `IPEROUT` value.
    pub const fn iperout(self) -> u8 {
        match self {
            PeriodColumn::Period => 1,
            PeriodColumn::Frequency => 2,
            PeriodColumn::InfiniteDepthWavenumber => 3,
            PeriodColumn::FiniteDepthWavenumber => 4,
        }
    }

    /// From WAMIT's `IPEROUT` value.
    pub fn from_iperout(iperout: i64) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|p| i64::from(p.iperout()) == iperout)
    }

    /// The option's value as written in a scenario or on the command line.
    pub const fn key(self) -> &'static str {
        match self {
            PeriodColumn::Period => "period",
            PeriodColumn::Frequency => "frequency",
            PeriodColumn::InfiniteDepthWavenumber => "infinite_depth_wavenumber",
            PeriodColumn::FiniteDepthWavenumber => "finite_depth_wavenumber",
        }
    }
}

impl fmt::Display for PeriodColumn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self {
            PeriodColumn::Period => "period, s",
            PeriodColumn::Frequency => "frequency, rad/s",
            PeriodColumn::InfiniteDepthWavenumber => "infinite-depth wavenumber K L",
            PeriodColumn::FiniteDepthWavenumber => "finite-depth wavenumber nu L",
        };
        write!(f, "{what} (IPEROUT = {})", self.iperout())
    }
}

/// How to read an RAO file. `None` everywhere (the `Default`) reads
/// everything from the file and the WAMIT `.out` / `.cfg` beside it, and
/// falls back to [`DEFAULTS`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImportOptions {
    /// WAMIT length scale ULEN, m (rotations in `.4` files are given per
    /// `A / ULEN`). `None`: the `.out`'s "Length scale", else 1 m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ulen_m: Option<f64>,
    /// What the first column of a `.4` holds (WAMIT's IPEROUT). `None`:
    /// the `.cfg`'s IPEROUT, else the `.out`'s list of periods matched
    /// against the column, else the period.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period_column: Option<PeriodColumn>,
    /// Number of header lines at the top of a `.4` (WAMIT's `NUMHDR = 1`
    /// writes one). `None`: the `.cfg`'s NUMHDR, else the leading lines that
    /// are text (not numbers), else 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub header_lines: Option<usize>,
    /// The modes that were solved (WAMIT `IMODE = 1`); the others are zero
    /// (restrained). `None`: the `.out`'s added-mass table (or the Capytaine
    /// file's DOFs), else all six, each required in the file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solved_modes: Option<Vec<Dof>>,
    /// The body origin (WAMIT's XBODY(1..3); Capytaine's rotation centre)
    /// in the solver's global frame (x forward, y to port, z up), m. The
    /// solver's phases refer to the wave elevation at the global origin;
    /// they are shifted to the elevation at the body origin. `None`: the
    /// `.out`'s XBODY (the Capytaine file's rotation centre), else 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub xbody_m: Option<[f64; 3]>,
    /// Water depth, m (`> 0`, may be infinite), for a finite-depth
    /// wavenumber column, the phase shift and the long-wave limits. `None`:
    /// the `.out`'s "Water depth" (the Capytaine file's `water_depth`),
    /// else deep water.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub water_depth_m: Option<f64>,
    /// Port-starboard mirroring: `Some(true/false)` forces it; `None`: the
    /// JSON file's field, else mirror when the headings lie on one side
    /// only (no heading together with its mirror image, 0 and 180 excepted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mirror_port_starboard: Option<bool>,
    /// Whether the body floats freely (no mooring or other external
    /// stiffness), which decides whether the long-wave check applies.
    /// `None`: the `.out`'s "external stiffness" matrix (the Capytaine
    /// file's `stiffness` variable) is absent or zero, else free floating.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_floating: Option<bool>,
    /// Whether to check the long-wave limit of a free-floating body's
    /// table (see [`crate::long_wave`]). `None`: yes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub long_wave_check: Option<bool>,
}

impl ImportOptions {
    /// Whether no option is given (the [`Default`]): everything is read
    /// from the file and its companions.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// Checks the values given; `at` is the table's TOML path (e.g.
    /// `vessel.import`). What depends on the file (header lines against its
    /// length, a mode declared unsolved against its rows) is checked when
    /// the file is read.
    pub fn validate(&self, at: &str) -> Result<(), InvalidParameter> {
        Range::Pos(1e4).check_opt(&field(at, names::ULEN.field), self.ulen_m)?;
        if let Some(h) = self.water_depth_m
            && !(h > 0.0 && (h <= 1e4 || h == f64::INFINITY))
        {
            return Err(InvalidParameter::new(
                field(at, names::WATER_DEPTH.field),
                fmt_number(h),
                "must be a number in (0, 1e4], or inf for deep water",
            ));
        }
        if let Some(x) = self.xbody_m {
            vec3_within(&field(at, names::XBODY.field), x, 1e4)?;
        }
        if let Some(modes) = &self.solved_modes {
            let name = field(at, names::SOLVED_MODES.field);
            let shown = || {
                let m: Vec<String> = modes.iter().map(|d| format!("\"{}\"", d.name())).collect();
                format!("[{}]", m.join(", "))
            };
            if modes.is_empty() {
                return Err(InvalidParameter::new(
                    name,
                    "[]",
                    "must list at least one of \"surge\", \"sway\", \"heave\", \"roll\", \"pitch\", \"yaw\"",
                ));
            }
            if let Some(d) = modes
                .iter()
                .enumerate()
                .find_map(|(i, d)| modes[..i].contains(d).then_some(d))
            {
                return Err(InvalidParameter::new(
                    name,
                    shown(),
                    format!("lists \"{}\" twice: each DOF at most once", d.name()),
                ));
            }
        }
        Ok(())
    }
}

/// The values used where neither the user nor the file gives one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Defaults {
    /// ULEN, m.
    pub ulen_m: f64,
    /// The first column of a `.4`.
    pub period_column: PeriodColumn,
    /// Header lines of a `.4` whose first line holds numbers.
    pub header_lines: usize,
    /// Body origin in the solver's global frame, m.
    pub xbody_m: [f64; 3],
    /// Water depth, m.
    pub water_depth_m: f64,
    /// Acceleration of gravity, m/s^2.
    pub gravity_m_s2: f64,
    /// Free floating.
    pub free_floating: bool,
    /// Check the long-wave limit.
    pub long_wave_check: bool,
}

/// The fallback values: the only place they are written. (Solved modes:
/// all six; mirroring: when the headings lie on one side only.)
pub const DEFAULTS: Defaults = Defaults {
    ulen_m: 1.0,
    period_column: PeriodColumn::Period,
    header_lines: 0,
    xbody_m: [0.0; 3],
    water_depth_m: f64::INFINITY,
    gravity_m_s2: liftsim_core::consts::STANDARD_GRAVITY_M_S2,
    free_floating: true,
    long_wave_check: true,
};

/// Where a value used to read a table came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// [`DEFAULTS`] (or, for mirroring, the one-sided-headings rule).
    Default,
    /// The user's [`ImportOptions`].
    User,
    /// A file: the table itself or a companion (`.out`, `.cfg`).
    File {
        /// File name.
        file: String,
        /// 1-based line, where one applies.
        line: Option<usize>,
        /// How the value was read or inferred, e.g. `"Length scale"`.
        how: String,
    },
}

impl Origin {
    pub(crate) fn file(file: &str, line: Option<usize>, how: impl Into<String>) -> Self {
        Origin::File {
            file: file.to_string(),
            line,
            how: how.into(),
        }
    }
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::Default => write!(f, "default"),
            Origin::User => write!(f, "user option"),
            Origin::File { file, line, how } => {
                write!(f, "{file}")?;
                if let Some(l) = line {
                    write!(f, " line {l}")?;
                }
                if !how.is_empty() {
                    write!(f, ": {how}")?;
                }
                Ok(())
            }
        }
    }
}

/// A value used to read a table and where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Setting<T> {
    /// The value.
    pub value: T,
    /// Where it came from.
    pub origin: Origin,
}

impl<T> Setting<T> {
    pub(crate) fn new(value: T, origin: Origin) -> Self {
        Self { value, origin }
    }
    /// The user's value if given, else `file`'s, else the default.
    pub(crate) fn pick(user: Option<T>, file: Option<(T, Origin)>, default: T) -> Self {
        match (user, file) {
            (Some(v), _) => Self::new(v, Origin::User),
            (None, Some((v, o))) => Self::new(v, o),
            (None, None) => Self::new(default, Origin::Default),
        }
    }
}

/// The file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// liftsim JSON (`.json`).
    LiftsimJson,
    /// WAMIT motion RAOs (`.4`), with its `.out` / `.cfg` when present.
    Wamit4,
    /// Capytaine dataset (`.nc`, netCDF-3 or netCDF-4).
    CapytaineNetcdf,
    /// Capytaine dataset handed over in memory (its arrays, e.g. from
    /// Python's xarray), read as [`Format::CapytaineNetcdf`].
    CapytaineDataset,
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Format::LiftsimJson => "liftsim JSON",
            Format::Wamit4 => "WAMIT .4 motion RAOs",
            Format::CapytaineNetcdf => "Capytaine netCDF dataset",
            Format::CapytaineDataset => "Capytaine dataset (in memory)",
        })
    }
}

/// The outcome of the long-wave check of an imported table.
#[derive(Clone, Debug, PartialEq)]
pub enum LongWaveOutcome {
    /// Checked and passed: the worst deviations at the lowest frequency.
    Passed(crate::long_wave::LongWaveSummary),
    /// Not checked, and why.
    Skipped(String),
}

/// What was used to read a table and where each value came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    /// The table file.
    pub file: String,
    /// Its format.
    pub format: Format,
    /// Companion files read (WAMIT `.out`, `.cfg`).
    pub companions: Vec<String>,
    /// ULEN, m (WAMIT only).
    pub ulen_m: Option<Setting<f64>>,
    /// The first column of a `.4` (WAMIT only).
    pub period_column: Option<Setting<PeriodColumn>>,
    /// Header lines skipped (WAMIT only).
    pub header_lines: Option<Setting<usize>>,
    /// Modes solved; the others are zero.
    pub solved_modes: Setting<Vec<Dof>>,
    /// Body origin in the solver's global frame, m (WAMIT XBODY,
    /// Capytaine rotation centre), to which the phases were shifted.
    pub xbody_m: Option<Setting<[f64; 3]>>,
    /// Water depth, m.
    pub water_depth_m: Setting<f64>,
    /// Gravity, m/s^2.
    pub gravity_m_s2: Setting<f64>,
    /// Port-starboard mirroring.
    pub mirror_port_starboard: Setting<bool>,
    /// Free floating (the long-wave check applies).
    pub free_floating: Setting<bool>,
    /// The long-wave check.
    pub long_wave_check: LongWaveOutcome,
    /// One-line notes (skipped rows, multi-body runs, ...).
    pub notes: Vec<String>,
}

fn modes(m: &[Dof]) -> String {
    if m.len() == 6 {
        return "all six".to_string();
    }
    let names: Vec<&str> = m.iter().map(|d| d.name()).collect();
    format!(
        "{} (the others zero)",
        if names.is_empty() {
            "none".to_string()
        } else {
            names.join(", ")
        }
    )
}

impl fmt::Display for Provenance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "file: {} ({})", self.file, self.format)?;
        if !self.companions.is_empty() {
            writeln!(f, "read with: {}", self.companions.join(", "))?;
        }
        let row = |f: &mut fmt::Formatter<'_>, name: &str, value: String, origin: &Origin| {
            writeln!(f, "  {name:<22} {value:<34} [{origin}]")
        };
        if let Some(s) = &self.ulen_m {
            row(f, "ULEN", format!("{} m", s.value), &s.origin)?;
        }
        if let Some(s) = &self.period_column {
            row(f, "first column", s.value.to_string(), &s.origin)?;
        }
        if let Some(s) = &self.header_lines {
            row(f, "header lines", s.value.to_string(), &s.origin)?;
        }
        row(
            f,
            "solved modes",
            modes(&self.solved_modes.value),
            &self.solved_modes.origin,
        )?;
        if let Some(s) = &self.xbody_m {
            let [x, y, z] = s.value;
            row(
                f,
                "body origin (global)",
                format!("({x}, {y}, {z}) m"),
                &s.origin,
            )?;
        }
        let depth = &self.water_depth_m;
        row(
            f,
            "water depth",
            if depth.value.is_infinite() {
                "deep".to_string()
            } else {
                format!("{} m", depth.value)
            },
            &depth.origin,
        )?;
        row(
            f,
            "gravity",
            format!("{} m/s^2", self.gravity_m_s2.value),
            &self.gravity_m_s2.origin,
        )?;
        row(
            f,
            "mirror port-starboard",
            if self.mirror_port_starboard.value {
                "yes"
            } else {
                "no"
            }
            .to_string(),
            &self.mirror_port_starboard.origin,
        )?;
        row(
            f,
            "free floating",
            if self.free_floating.value {
                "yes"
            } else {
                "no (moored)"
            }
            .to_string(),
            &self.free_floating.origin,
        )?;
        match &self.long_wave_check {
            LongWaveOutcome::Passed(s) => writeln!(f, "  long-wave check        passed: {s}")?,
            LongWaveOutcome::Skipped(why) => {
                writeln!(f, "  long-wave check        skipped: {why}")?
            }
        }
        for n in &self.notes {
            writeln!(f, "  note: {n}")?;
        }
        Ok(())
    }
}
