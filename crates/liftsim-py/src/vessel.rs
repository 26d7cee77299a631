//! Vessels and `rao`: an RAO table read from a file ([`vessel_from_file`],
//! as `liftsim rao FILE` with its import options) or from a Capytaine
//! dataset's arrays ([`vessel_from_dataset`], the Python layer hands over
//! an `xarray.Dataset`'s variables), and its RAOs in liftsim's convention
//! as `liftsim rao` prints them ([`rao`]).

use std::collections::BTreeMap;

use liftsim::commands::rao::{self as rao_cmd, RaoArgs};
use pyo3::prelude::*;
use vessel_rao::ImportedTable;
use vessel_rao::capytaine::{Dataset, DatasetVariable};

use crate::error::Result;
use crate::table::{self, Column};
use crate::waves::{argv, parse_args};

/// A vessel's RAO table with what was used to read it.
#[pyclass(frozen, module = "liftsim._liftsim")]
pub struct Vessel {
    imported: ImportedTable,
}

#[pymethods]
impl Vessel {
    /// The file (or dataset name) the table was read from.
    #[getter]
    fn source(&self) -> String {
        self.imported.provenance.file.clone()
    }

    /// The format read.
    #[getter]
    fn format(&self) -> String {
        self.imported.provenance.format.to_string()
    }

    /// The tabulated wave frequencies, rad/s.
    #[getter]
    fn omega_rad_s(&self) -> Vec<f64> {
        self.imported.table.omega_rad_s().to_vec()
    }

    /// The tabulated wave headings, deg (liftsim's convention).
    #[getter]
    fn heading_deg(&self) -> Vec<f64> {
        self.imported.table.heading_deg().to_vec()
    }

    /// What the import noted (as `liftsim rao` prints on stderr).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.imported.provenance.notes.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Vessel({:?}, {}, {} frequencies, {} headings)",
            self.imported.provenance.file,
            self.imported.provenance.format,
            self.imported.table.omega_rad_s().len(),
            self.imported.table.heading_deg().len()
        )
    }
}

/// One DOF's RAO: name, unit, real parts, imaginary parts.
type DofRao = (String, String, Vec<f64>, Vec<f64>);

/// The import options as `(keyword, value)` pairs.
type Options<'py> = Vec<(String, Bound<'py, PyAny>)>;

fn import_args(options: &Options<'_>) -> PyResult<Vec<String>> {
    let pairs: Vec<(&str, Option<Bound<'_, PyAny>>)> = options
        .iter()
        .map(|(k, v)| (k.as_str(), Some(v.clone())))
        .collect();
    argv(&pairs)
}

fn options_of<'py>(kwargs: Option<&Bound<'py, pyo3::types::PyDict>>) -> PyResult<Options<'py>> {
    let mut out = Vec::new();
    if let Some(d) = kwargs {
        for (k, v) in d.iter() {
            out.push((k.extract::<String>()?, v));
        }
    }
    Ok(out)
}

/// Reads an RAO file (liftsim JSON, WAMIT `.4`, Capytaine `.nc`) with
/// the import options of `liftsim rao` as keywords (`ulen_m`,
/// `period_column`, `header_lines`, `solved_modes`, `xbody_m`,
/// `water_depth_m`, `mirror`, `free_floating`, `long_wave_check`).
#[pyfunction]
#[pyo3(signature = (path, **options))]
pub fn vessel_from_file(
    py: Python<'_>,
    path: std::path::PathBuf,
    options: Option<&Bound<'_, pyo3::types::PyDict>>,
) -> PyResult<Vessel> {
    let mut argv = import_args(&options_of(options)?)?;
    argv.insert(1, path.to_string_lossy().into_owned());
    let imported = py.detach(|| -> Result<ImportedTable> {
        let args: RaoArgs = parse_args(&argv)?;
        Ok(rao_cmd::load(&args)?)
    })?;
    Ok(Vessel { imported })
}

/// Reads a Capytaine dataset from its variables: `variables` maps each
/// name to `(dims, shape, values)` (numbers, row-major) or to a list of
/// names (a string coordinate). Import options as [`vessel_from_file`].
#[pyfunction]
#[pyo3(signature = (name, variables, **options))]
pub fn vessel_from_dataset(
    py: Python<'_>,
    name: String,
    variables: &Bound<'_, pyo3::types::PyDict>,
    options: Option<&Bound<'_, pyo3::types::PyDict>>,
) -> PyResult<Vessel> {
    let mut vars = BTreeMap::new();
    for (k, v) in variables.iter() {
        let key: String = k.extract()?;
        let var = if let Ok(names) = v.extract::<Vec<String>>() {
            DatasetVariable::Names(names)
        } else {
            let (dims, shape, values): (Vec<String>, Vec<usize>, Vec<f64>) = v.extract()?;
            DatasetVariable::Numbers {
                dims,
                shape,
                values,
            }
        };
        vars.insert(key, var);
    }
    let dataset = Dataset {
        name,
        variables: vars,
    };
    let mut argv = import_args(&options_of(options)?)?;
    argv.insert(1, dataset.name.clone());
    let imported = py.detach(|| -> Result<ImportedTable> {
        let args: RaoArgs = parse_args(&argv)?;
        Ok(vessel_rao::capytaine::import_dataset(
            &dataset,
            &args.import.options(),
        )?)
    })?;
    Ok(Vessel { imported })
}

/// The RAOs of `vessel` as `liftsim rao` computes them: at each of
/// `omega_rad_s` (rad/s), else at every tabulated frequency, for
/// `heading_deg`; with `point_m` (BODY x, y, z, m) the point's upward
/// motion too. Returns the frequencies and, per DOF (and `point_up`),
/// its unit and the real and imaginary parts of the transfer function.
#[pyfunction]
#[pyo3(signature = (vessel, omega_rad_s = None, heading_deg = None, point_m = None))]
pub fn rao<'py>(
    py: Python<'py>,
    vessel: &Vessel,
    omega_rad_s: Option<Vec<f64>>,
    heading_deg: Option<Bound<'py, PyAny>>,
    point_m: Option<Bound<'py, PyAny>>,
) -> PyResult<(Vec<f64>, Vec<DofRao>)> {
    let mut base = argv(&[("heading_deg", heading_deg), ("point_m", point_m)])?;
    base.insert(1, vessel.imported.provenance.file.clone());
    Ok(py.detach(|| -> Result<_> {
        let args: RaoArgs = parse_args(&base)?;
        match omega_rad_s {
            None => {
                let mut csv = Vec::new();
                rao_cmd::write_table(&args, &vessel.imported, &mut csv)?;
                let cols = table::parse(&csv, "rao")?;
                let get = |name: &str| -> Vec<f64> {
                    cols.iter()
                        .find(|(n, _)| n == name)
                        .and_then(|(_, c)| match c {
                            Column::Float(v) => Some(v.clone()),
                            _ => None,
                        })
                        .unwrap_or_default()
                };
                let omega = get("omega_rad_s");
                let mut out = Vec::new();
                for (n, _) in &cols {
                    if let Some(dof) = n.strip_suffix("_re") {
                        let unit = cols
                            .iter()
                            .find_map(|(c, _)| {
                                c.strip_prefix(&format!("{dof}_amp_"))
                                    .map(|u| u.replace('_', "/"))
                            })
                            .unwrap_or_default();
                        out.push((dof.to_string(), unit, get(n), get(&format!("{dof}_im"))));
                    }
                }
                Ok((omega, out))
            }
            Some(ws) => {
                let mut out: Vec<DofRao> = Vec::new();
                for &w in &ws {
                    let mut a = args.clone();
                    a.omega = Some(w);
                    let mut csv = Vec::new();
                    rao_cmd::write_table(&a, &vessel.imported, &mut csv)?;
                    let cols = table::parse(&csv, "rao")?;
                    let text = |i: usize| match &cols[i].1 {
                        Column::Text(v) => v.clone(),
                        _ => Vec::new(),
                    };
                    let num = |i: usize| match &cols[i].1 {
                        Column::Float(v) => v.clone(),
                        _ => Vec::new(),
                    };
                    // dof,unit,amplitude,phase_deg,re,im
                    let (dofs, units, re, im) = (text(0), text(1), num(4), num(5));
                    for (k, dof) in dofs.iter().enumerate() {
                        if out.len() <= k {
                            out.push((dof.clone(), units[k].clone(), Vec::new(), Vec::new()));
                        }
                        out[k].2.push(re[k]);
                        out[k].3.push(im[k]);
                    }
                }
                Ok((ws, out))
            }
        }
    })?)
}
