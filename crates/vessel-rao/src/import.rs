//! Reading any RAO file into a table with its [`Provenance`]:
//! [`import_table`] chooses the format by extension and applies, to every
//! format, the same last steps: mirroring, the free-floating decision and
//! the long-wave check ([`crate::long_wave`]).

use std::path::Path;

use crate::long_wave::{self, LongWaveSummary};
use crate::options::{
    DEFAULTS, Format, ImportOptions, LongWaveOutcome, Origin, PeriodColumn, Provenance, Setting,
    names,
};
use crate::table::RaoTable;
use crate::{Dof, Error, capytaine, json, wamit};

/// A table and how it was read.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportedTable {
    /// The RAOs, in liftsim's convention.
    pub table: RaoTable,
    /// What was used to read them and where each value came from.
    pub provenance: Provenance,
}

/// Reads an RAO file with its provenance, choosing the format by extension:
/// `.json` (liftsim), `.4` (WAMIT, with the `.out` and `.cfg` of the same
/// stem when they exist), `.nc` (Capytaine netCDF).
pub fn import_table(path: &Path, options: &ImportOptions) -> Result<ImportedTable, Error> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("json") => import_json(path, options),
        Some("4") => wamit::import_wamit4(path, options),
        Some("nc") => capytaine::import_netcdf(path, options),
        other => Err(Error::table(
            &path.display().to_string(),
            format!(
                "unknown RAO file extension {:?}: use .json (liftsim), .4 (WAMIT) or .nc (Capytaine)",
                other.unwrap_or("")
            ),
        )),
    }
}

fn import_json(path: &Path, options: &ImportOptions) -> Result<ImportedTable, Error> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    import_json_text(&text, &name, options)
}

/// As [`import_table`] for the text of a liftsim JSON file.
pub fn import_json_text(
    text: &str,
    source_name: &str,
    options: &ImportOptions,
) -> Result<ImportedTable, Error> {
    let mut table = json::parse_json(text, source_name)?;
    let mirror_origin = Origin::file(source_name, None, "mirror_port_starboard");
    let mirror = match options.mirror_port_starboard {
        Some(m) if m != table.mirror_port_starboard() => {
            table = table
                .with_mirroring(m)
                .map_err(|e| mirror_refusal(source_name, e))?;
            Setting::new(m, Origin::User)
        }
        Some(m) => Setting::new(m, Origin::User),
        None => Setting::new(table.mirror_port_starboard(), mirror_origin),
    };
    let mut notes = Vec::new();
    for (field, given) in [
        (names::ULEN.field, options.ulen_m.is_some()),
        (names::PERIOD_COLUMN.field, options.period_column.is_some()),
        (names::HEADER_LINES.field, options.header_lines.is_some()),
        (names::SOLVED_MODES.field, options.solved_modes.is_some()),
        (names::XBODY.field, options.xbody_m.is_some()),
    ] {
        if given {
            notes.push(format!(
                "option {field} does not apply to liftsim JSON: ignored"
            ));
        }
    }
    let depth = water_depth(options.water_depth_m, None, source_name)?;
    let gravity = Setting::new(DEFAULTS.gravity_m_s2, Origin::Default);
    let free = Setting::pick(options.free_floating, None, DEFAULTS.free_floating);
    let long_wave_check = apply_long_wave_check(
        &table,
        &LongWaveInputs {
            source_name,
            free: &free,
            user_check: options.long_wave_check,
            depth_m: depth.value,
            gravity_m_s2: gravity.value,
            reread: None,
            ulen: None,
            solved: &Dof::ALL,
        },
    )?;
    let provenance = Provenance {
        file: source_name.to_string(),
        format: Format::LiftsimJson,
        companions: Vec::new(),
        ulen_m: None,
        period_column: None,
        header_lines: None,
        solved_modes: Setting::new(
            Dof::ALL.to_vec(),
            Origin::file(source_name, None, "all six DOFs are required"),
        ),
        xbody_m: None,
        water_depth_m: depth,
        gravity_m_s2: gravity,
        mirror_port_starboard: mirror,
        free_floating: free,
        long_wave_check,
        notes,
    };
    Ok(ImportedTable { table, provenance })
}

/// The water depth: the user's, else the file's, else deep; must be > 0.
pub(crate) fn water_depth(
    user: Option<f64>,
    file: Option<(f64, Origin)>,
    source_name: &str,
) -> Result<Setting<f64>, Error> {
    let s = Setting::pick(user, file, DEFAULTS.water_depth_m);
    if s.value.is_nan() || s.value <= 0.0 {
        let line = match &s.origin {
            Origin::File { line, .. } => *line,
            _ => None,
        };
        return Err(Error::import(
            source_name,
            line,
            names::WATER_DEPTH,
            format!(
                "water depth {} m ({}): must be > 0 (infinite for deep water)",
                s.value, s.origin
            ),
        ));
    }
    Ok(s)
}

/// A table refused for mirroring (a heading given with its mirror image)
/// as an import refusal naming the file and the option; other errors as
/// they are.
pub(crate) fn mirror_refusal(source_name: &str, e: Error) -> Error {
    match e {
        Error::Table { message, .. } if message.starts_with("mirror_port_starboard is set") => {
            Error::import(source_name, None, names::MIRROR, message)
        }
        other => other,
    }
}

/// Mirroring for formats without a mirroring field: the user's choice, else
/// mirror when the headings (liftsim convention) lie on one side only.
pub(crate) fn mirror_setting(user: Option<bool>, headings_deg: &[f64]) -> Setting<bool> {
    match user {
        Some(m) => Setting::new(m, Origin::User),
        None => {
            let self_sym = |h: f64| h.abs() < 1e-9 || (h - 180.0).abs() < 1e-9;
            let two_sided = headings_deg.iter().any(|&h| {
                !self_sym(h)
                    && headings_deg
                        .iter()
                        .any(|&g| ((360.0 - h).rem_euclid(360.0) - g).abs() < 1e-9)
            });
            Setting::new(!two_sided, Origin::Default)
        }
    }
}

/// What the long-wave check needs besides the table: the importer's
/// settings for it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LongWaveInputs<'a> {
    /// The file, for messages.
    pub source_name: &'a str,
    /// Whether the body floats freely (only then is there a limit).
    pub free: &'a Setting<bool>,
    /// The user's `long_wave_check` option, if given.
    pub user_check: Option<bool>,
    /// Water depth, m (infinite allowed).
    pub depth_m: f64,
    /// Gravity, m/s^2.
    pub gravity_m_s2: f64,
    /// The other reading of a WAMIT period or frequency column
    /// (`w -> 2 pi / w`) to test as an explanation.
    pub reread: Option<PeriodColumn>,
    /// The ULEN used, to suggest another.
    pub ulen: Option<&'a Setting<f64>>,
    /// The degrees of freedom the file solves.
    pub solved: &'a [Dof],
}

/// Runs the long-wave check if it applies; a failure is an error that says
/// why and what to do ([`LongWaveInputs`]).
pub(crate) fn apply_long_wave_check(
    table: &RaoTable,
    inputs: &LongWaveInputs<'_>,
) -> Result<LongWaveOutcome, Error> {
    let LongWaveInputs {
        free,
        user_check,
        depth_m,
        gravity_m_s2,
        solved,
        ..
    } = *inputs;
    if user_check == Some(false) {
        return Ok(LongWaveOutcome::Skipped(format!(
            "turned off ({} = false)",
            names::LONG_WAVE_CHECK.field
        )));
    }
    if !free.value {
        return Ok(LongWaveOutcome::Skipped(format!(
            "the body is not free floating ({}): a moored body has no long-wave limit",
            free.origin
        )));
    }
    let Some(summary) = long_wave::check(table, depth_m, gravity_m_s2, solved) else {
        return Ok(LongWaveOutcome::Skipped(
            "the table has no positive frequency".to_string(),
        ));
    };
    if summary.passes() {
        return Ok(LongWaveOutcome::Passed(summary));
    }
    Err(long_wave_refusal(table, &summary, inputs))
}

fn long_wave_refusal(
    table: &RaoTable,
    summary: &LongWaveSummary,
    inputs: &LongWaveInputs<'_>,
) -> Error {
    let LongWaveInputs {
        source_name,
        depth_m,
        gravity_m_s2,
        reread,
        ulen,
        solved,
        ..
    } = *inputs;
    let what = format!(
        "refused: the table does not tend to the long-wave limit of a free-floating body: {}",
        summary.failures().join("; ")
    );
    // The other reading of the column: frequencies w' = 2 pi / w, whose
    // lowest is the table's highest frequency.
    if let Some(col) = reread {
        let ws = table.omega_rad_s();
        let iw = ws.len() - 1;
        if ws[iw] > 0.0 {
            let alt = long_wave::evaluate(
                table,
                iw,
                std::f64::consts::TAU / ws[iw],
                depth_m,
                gravity_m_s2,
                solved,
            );
            if alt.translations_pass() {
                let (looks, key) = match col {
                    PeriodColumn::Period => ("frequency (rad/s), not period", "frequency"),
                    _ => ("period (s), not frequency", "period"),
                };
                return Error::import(
                    source_name,
                    None,
                    names::PERIOD_COLUMN,
                    format!(
                        "{what}. The first column looks like {looks}: read as {key} it meets the limit \
                         ({alt}); pass `{} {key}` ({} = \"{key}\")",
                        names::PERIOD_COLUMN.flag,
                        names::PERIOD_COLUMN.field
                    ),
                );
            }
        }
    }
    if let (Some(f), Some(u)) = (summary.rotation_scale(), ulen) {
        let suggested = u.value * f;
        return Error::import(
            source_name,
            None,
            names::ULEN,
            format!(
                "{what}. The translations meet the limit but the rotations are about {f:.3} times the \
                 wave slope: the rotations look scaled by a wrong ULEN ({} m, {}); ULEN = {suggested:.4} m \
                 would fit: pass `{} {suggested:.4}` ({} = {suggested:.4})",
                u.value,
                u.origin,
                names::ULEN.flag,
                names::ULEN.field
            ),
        );
    }
    Error::import(
        source_name,
        None,
        names::LONG_WAVE_CHECK,
        format!(
            "{what}. If the body is moored, set {} = false ({} false); if the table starts at waves \
             too short for the limit, set {} = false ({} false)",
            names::FREE_FLOATING.field,
            names::FREE_FLOATING.flag,
            names::LONG_WAVE_CHECK.field,
            names::LONG_WAVE_CHECK.flag
        ),
    )
}
