//! A campaign CSV read for the results pages: a header row and string
//! cells, looked up by column name, numbers parsed on demand.

use std::path::{Path, PathBuf};

/// A CSV file with a header row.
#[derive(Debug, Clone)]
pub struct CsvTable {
    /// Where it was read from (for messages).
    pub path: PathBuf,
    /// The column names.
    pub headers: Vec<String>,
    /// The records, each as long as `headers`.
    pub rows: Vec<Vec<String>>,
}

/// One record of a [`CsvTable`].
#[derive(Debug, Clone, Copy)]
pub struct Row<'a> {
    table: &'a CsvTable,
    cells: &'a [String],
}

impl CsvTable {
    /// Reads `path`.
    pub fn load(path: &Path) -> Result<Self, String> {
        let mut r = csv::Reader::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let headers = r
            .headers()
            .map_err(|e| format!("{}: {e}", path.display()))?
            .iter()
            .map(str::to_owned)
            .collect();
        let rows = r
            .records()
            .map(|rec| {
                rec.map(|r| r.iter().map(str::to_owned).collect())
                    .map_err(|e| format!("{}: {e}", path.display()))
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            path: path.to_owned(),
            headers,
            rows,
        })
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize, String> {
        self.headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{}: no column `{name}`", self.path.display()))
    }

    /// Every record, in file order.
    pub fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.rows.iter().map(|cells| Row { table: self, cells })
    }

    /// The records whose column `name` holds `value` for every pair of
    /// `filter`, in file order.
    pub fn select(&self, filter: &[(&str, &str)]) -> Result<Vec<Row<'_>>, String> {
        let cols = filter
            .iter()
            .map(|(c, v)| Ok((self.column(c)?, *v)))
            .collect::<Result<Vec<_>, String>>()?;
        Ok(self
            .rows()
            .filter(|r| {
                cols.iter()
                    .all(|(c, v)| r.cells.get(*c).map(String::as_str) == Some(v))
            })
            .collect())
    }

    /// The one record matching `filter`; an error for none or several.
    pub fn one(&self, filter: &[(&str, &str)]) -> Result<Row<'_>, String> {
        let rows = self.select(filter)?;
        match rows.as_slice() {
            [r] => Ok(*r),
            _ => Err(format!(
                "{}: {} records with {filter:?}, expected one",
                self.path.display(),
                rows.len()
            )),
        }
    }

    /// The distinct values of column `name`, in order of first appearance.
    pub fn distinct(&self, name: &str) -> Result<Vec<String>, String> {
        let c = self.column(name)?;
        let mut out: Vec<String> = Vec::new();
        for r in &self.rows {
            let v = r.get(c).cloned().unwrap_or_default();
            if !out.contains(&v) {
                out.push(v);
            }
        }
        Ok(out)
    }
}

impl Row<'_> {
    /// The cell of column `name` as written.
    pub fn str(&self, name: &str) -> Result<&str, String> {
        let c = self.table.column(name)?;
        Ok(self.cells.get(c).map_or("", String::as_str))
    }

    /// The cell of column `name` as a number; `None` when it is empty.
    pub fn opt(&self, name: &str) -> Result<Option<f64>, String> {
        let s = self.str(name)?.trim();
        if s.is_empty() {
            return Ok(None);
        }
        s.parse().map(Some).map_err(|_| {
            format!(
                "{}: column `{name}`: `{s}` is not a number",
                self.table.path.display()
            )
        })
    }

    /// The cell of column `name` as a number; an error when it is empty.
    pub fn num(&self, name: &str) -> Result<f64, String> {
        self.opt(name)?
            .ok_or_else(|| format!("{}: column `{name}` is empty", self.table.path.display()))
    }
}
