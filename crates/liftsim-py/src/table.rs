//! CSV text as named columns: each column is numbers (`f64`, an empty
//! cell is `NaN`), booleans (`true`/`false` throughout) or text, and
//! becomes a numpy array (`float64`, `bool`) or a list of `str` in
//! Python. Used for `timeseries.csv` (the very bytes `liftsim run`
//! writes, so the values are the file's), the campaign tables and the
//! CSV of `liftsim spectrum` and `liftsim rao`.

use numpy::PyArray1;
use pyo3::prelude::*;

use crate::error::{Error, Result};

/// One column's values.
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Numbers.
    Float(Vec<f64>),
    /// Booleans.
    Bool(Vec<bool>),
    /// Anything else, as written.
    Text(Vec<String>),
}

/// Columns of a CSV text, in the file's order, each with its header name.
pub type Columns = Vec<(String, Column)>;

fn column_of(cells: Vec<String>) -> Column {
    if cells.iter().all(|c| c == "true" || c == "false") && !cells.is_empty() {
        return Column::Bool(cells.iter().map(|c| c == "true").collect());
    }
    let numbers: Option<Vec<f64>> = cells
        .iter()
        .map(|c| {
            if c.is_empty() {
                Some(f64::NAN)
            } else {
                c.parse::<f64>().ok()
            }
        })
        .collect();
    match numbers {
        Some(v) => Column::Float(v),
        None => Column::Text(cells),
    }
}

/// Reads CSV `text` (a header row, then records); `what` names it in
/// messages.
pub fn parse(text: &[u8], what: &str) -> Result<Columns> {
    let mut r = csv::Reader::from_reader(text);
    let header = r
        .headers()
        .map_err(|e| Error::Csv(format!("{what}: {e}")))?
        .clone();
    let mut cells: Vec<Vec<String>> = vec![Vec::new(); header.len()];
    for rec in r.records() {
        let rec = rec.map_err(|e| Error::Csv(format!("{what}: {e}")))?;
        for (i, col) in cells.iter_mut().enumerate() {
            col.push(rec.get(i).unwrap_or_default().to_string());
        }
    }
    Ok(header
        .iter()
        .map(str::to_string)
        .zip(cells.into_iter().map(column_of))
        .collect())
}

/// The columns as `(name, array or list)` pairs for Python.
pub fn to_python(py: Python<'_>, columns: Columns) -> PyResult<Vec<(String, Py<PyAny>)>> {
    columns
        .into_iter()
        .map(|(name, col)| {
            let obj: Py<PyAny> = match col {
                Column::Float(v) => PyArray1::from_vec(py, v).into_any().unbind(),
                Column::Bool(v) => PyArray1::from_vec(py, v).into_any().unbind(),
                Column::Text(v) => v.into_pyobject(py)?.into_any().unbind(),
            };
            Ok((name, obj))
        })
        .collect()
}
