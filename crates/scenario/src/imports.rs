//! The RAO tables a scenario refers to, read as a run reads them (each
//! vessel's `rao_file` with its `[*.import]` options, through
//! [`vessel_rao::import_table`]), and the rule between them and `[sea]`:
//! every wave direction a run or the DNV method gives a vessel, relative
//! to its bow, lies within the headings its table covers (or within
//! [`vessel_rao::HEADING_TOLERANCE_DEG`] of them).
//!
//! [`crate::load_scenario`] runs both when it checks the referenced files,
//! so `liftsim check` and `liftsim run` refuse such a scenario before it
//! runs, with the file and line of `sea.heading_deg`.

use std::path::PathBuf;
use std::sync::Arc;

use liftsim_core::InvalidParameter;
use liftsim_core::check::fmt_number;
use vessel_rao::options::names;
use vessel_rao::{HEADING_TOLERANCE_DEG, ImportOptions, ImportedTable, Provenance, RaoTable};
use waves::Spreading;
use waves::realisation::DEFAULT_DIRECTIONS;

use crate::Scenario;
use crate::dnv::DIRECTION_BINS;
use crate::error::FieldError;
use crate::locate::Locator;

/// What one vessel's RAO import used, and what its table covers.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoImport {
    /// The scenario section: `vessel` or `second_vessel`.
    pub section: &'static str,
    /// What was used to read the table and where each value came from.
    pub provenance: Provenance,
    /// Number of tabulated frequencies.
    pub frequencies: usize,
    /// Lowest and highest tabulated frequency, rad/s.
    pub omega_range_rad_s: [f64; 2],
    /// The tabulated headings (liftsim convention, deg in [0, 360)).
    pub headings_deg: Vec<f64>,
    /// The covered headings in words (`the full circle`, `180 deg`, ...).
    pub covered: String,
    /// The table, kept so that a run builds the vessel without reading
    /// the file again ([`table`]).
    pub table: SharedTable,
}

/// A table read once and shared, with the `rao_file` and `[*.import]`
/// options it was read with. Its `Debug` names its size, not its values.
#[derive(Clone, PartialEq)]
pub struct SharedTable {
    table: Arc<RaoTable>,
    rao_file: Option<PathBuf>,
    options: ImportOptions,
}

impl std::fmt::Debug for SharedTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "RaoTable({} frequencies x {} headings)",
            self.table.omega_rad_s().len(),
            self.table.heading_deg().len()
        )
    }
}

/// The RAO table of `section` (`vessel` or `second_vessel`), which names
/// `rao_file` and `options`: the one [`import_all`] read, while the
/// section still names the same file and options, else `read()`.
pub(crate) fn table(
    s: &Scenario,
    section: &str,
    rao_file: &Option<PathBuf>,
    options: &ImportOptions,
    read: impl FnOnce() -> Result<ImportedTable, vessel_rao::Error>,
) -> Result<Arc<RaoTable>, vessel_rao::Error> {
    let kept = s.imports.iter().find(|i| {
        i.section == section && &i.table.rao_file == rao_file && &i.table.options == options
    });
    match kept {
        Some(i) => Ok(Arc::clone(&i.table.table)),
        None => Ok(Arc::new(read()?.table)),
    }
}

/// Why an import failed: the file (or an option) was refused, or the sea
/// is outside what the table covers.
pub(crate) enum ImportFailure {
    /// `vessel_rao` refused the file (`message`, its error); `path` is the
    /// TOML path to blame, `value` its value.
    File {
        path: String,
        value: String,
        message: String,
    },
    /// A wave direction outside the table's headings.
    Heading(InvalidParameter),
}

impl ImportFailure {
    /// The error with the file and line of its TOML path.
    pub(crate) fn locate(self, loc: &Locator) -> FieldError {
        match self {
            ImportFailure::File {
                path,
                value,
                message,
            } => loc.error(&path, value, message),
            ImportFailure::Heading(p) => loc.error(&p.name, p.value, p.allowed),
        }
    }
}

/// Reads the crane vessel's table and the second vessel's, if any, and
/// checks that they cover the sea's directions.
pub(crate) fn import_all(s: &Scenario) -> Result<Vec<RaoImport>, ImportFailure> {
    let mut out = Vec::new();
    let v = &s.vessel;
    let imported = v
        .import_table()
        .map_err(|e| refused("vessel", &v.import, v.rao_file.as_deref(), e))?;
    check_heading_coverage(
        s,
        "vessel",
        v.heading_deg,
        &imported.table,
        &imported.provenance.file,
    )
    .map_err(ImportFailure::Heading)?;
    out.push(summary("vessel", imported, &v.rao_file, &v.import));
    if let Some(v) = &s.second_vessel {
        let imported = v
            .import_table()
            .map_err(|e| refused("second_vessel", &v.import, v.rao_file.as_deref(), e))?;
        check_heading_coverage(
            s,
            "second_vessel",
            v.heading_deg,
            &imported.table,
            &imported.provenance.file,
        )
        .map_err(ImportFailure::Heading)?;
        out.push(summary("second_vessel", imported, &v.rao_file, &v.import));
    }
    Ok(out)
}

fn summary(
    section: &'static str,
    imported: ImportedTable,
    rao_file: &Option<PathBuf>,
    options: &ImportOptions,
) -> RaoImport {
    let t = &imported.table;
    let w = t.omega_rad_s();
    RaoImport {
        section,
        frequencies: w.len(),
        omega_range_rad_s: [w[0], w[w.len() - 1]],
        headings_deg: t.heading_deg().to_vec(),
        covered: t.covered_description(),
        provenance: imported.provenance,
        table: SharedTable {
            table: Arc::new(imported.table),
            rao_file: rao_file.clone(),
            options: options.clone(),
        },
    }
}

/// An import refusal, blamed on the `[*.import]` option it names when the
/// scenario gives that option, else on `rao_file`.
fn refused(
    section: &str,
    options: &ImportOptions,
    rao_file: Option<&std::path::Path>,
    error: vessel_rao::Error,
) -> ImportFailure {
    if let vessel_rao::Error::Import { option, .. } = &error
        && let Some(value) = given_option(options, option)
    {
        return ImportFailure::File {
            path: format!("{section}.import.{option}"),
            value,
            message: error.to_string(),
        };
    }
    ImportFailure::File {
        path: format!("{section}.rao_file"),
        value: format!(
            "\"{}\"",
            rao_file.map_or_else(String::new, |p| p.display().to_string())
        ),
        message: error.to_string(),
    }
}

/// The value of option `field` as TOML writes it, when it is given.
fn given_option(options: &ImportOptions, field: &str) -> Option<String> {
    let known = [
        names::ULEN,
        names::PERIOD_COLUMN,
        names::HEADER_LINES,
        names::SOLVED_MODES,
        names::XBODY,
        names::WATER_DEPTH,
        names::MIRROR,
        names::FREE_FLOATING,
        names::LONG_WAVE_CHECK,
    ];
    if !known.iter().any(|n| n.field == field) {
        return None;
    }
    let table = toml::Value::try_from(options).ok()?;
    table.get(field).map(ToString::to_string)
}

/// The wave directions relative to the bow of a vessel with heading
/// `vessel_heading_deg`, deg: the mean (`sea.heading_deg -
/// vessel_heading_deg`) and, for a cos-2s sea, the direction bins of the
/// realisation ([`DEFAULT_DIRECTIONS`]) and of the DNV method
/// ([`DIRECTION_BINS`]) as [`Spreading::discrete`] gives them.
pub fn relative_headings_deg(
    s: &Scenario,
    vessel_heading_deg: f64,
) -> Result<Vec<f64>, InvalidParameter> {
    let mean = s.sea.heading_deg - vessel_heading_deg;
    let mut out = vec![mean];
    if let Spreading::Cos2s { .. } = s.sea.spreading {
        for m in [DEFAULT_DIRECTIONS, DIRECTION_BINS] {
            let bins = s
                .sea
                .spreading
                .discrete(m)
                .map_err(|e| InvalidParameter::new("sea.spreading", "", e.to_string()))?;
            out.extend(bins.iter().map(|&(offset, _)| mean + offset.to_degrees()));
        }
    }
    Ok(out)
}

fn deg(h: f64) -> String {
    let r = (h.rem_euclid(360.0) * 1e6).round() / 1e6;
    fmt_number(if r >= 360.0 { r - 360.0 } else { r })
}

/// Checks that `table` (the RAOs of `section` read from `file`, whose bow
/// points to `vessel_heading_deg`) covers every wave direction of the scenario
/// relative to that bow; the error names `sea.heading_deg`, its value, the
/// direction not covered and the covered headings.
pub fn check_heading_coverage(
    s: &Scenario,
    section: &str,
    vessel_heading_deg: f64,
    table: &RaoTable,
    file: &str,
) -> Result<(), InvalidParameter> {
    let headings = relative_headings_deg(s, vessel_heading_deg)?;
    let Some(&bad) = headings
        .iter()
        .find(|&&h| table.check_heading_deg(h).is_err())
    else {
        return Ok(());
    };
    let mean = headings[0];
    let (spread, advice) = match s.sea.spreading {
        Spreading::Cos2s { s: exponent } if bad != mean => (
            format!(
                " with sea.spreading = {}, whose direction bins reach {} deg relative to the bow,",
                fmt_number(exponent),
                deg(bad)
            ),
            "a spread sea needs a table that covers its direction bins (nearly the full \
             circle), or spreading = \"none\"",
        ),
        _ => (
            ",".to_string(),
            "change the headings or use a table with more headings",
        ),
    };
    Err(InvalidParameter::new(
        "sea.heading_deg",
        fmt_number(s.sea.heading_deg),
        format!(
            "the waves travel towards {} deg relative to the bow of [{section}] (sea.heading_deg - \
             {section}.heading_deg = {} - {}){spread} outside the headings that {file} covers: {} \
             (tolerance {HEADING_TOLERANCE_DEG} deg); {advice}",
            deg(mean),
            fmt_number(s.sea.heading_deg),
            fmt_number(vessel_heading_deg),
            table.covered_description(),
        ),
    ))
}

#[cfg(test)]
mod tests;
