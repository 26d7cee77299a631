//! A scenario as Python gives it: a bundled name (`"thesis-ss5"`), a path
//! (`str` or `os.PathLike`), or a dict in the scenario format
//! (docs/scenario.md), which is serialised to TOML and read by
//! `liftsim_scenario` exactly as a file is; and the `set` overrides, a
//! dict `{"sea.hs_m": 2.5}` or a list of `"key.path=value"` strings, as
//! `liftsim run --set` takes them.

use std::path::{Path, PathBuf};

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use liftsim_scenario::{FileCheck, Scenario};

use crate::error::{Error, Result};

/// The file name a scenario given as a dict has in messages (relative
/// RAO paths in it are taken relative to the working directory).
pub const DICT_FILE: &str = "<dict>";

/// A scenario argument.
#[derive(Debug, Clone)]
pub enum ScenarioArg {
    /// A bundled name or a path.
    Path(String),
    /// Scenario text serialised from a dict.
    Text(String),
}

impl ScenarioArg {
    /// Reads the Python argument.
    pub fn from_py(obj: &Bound<'_, PyAny>) -> Result<Self> {
        if let Ok(d) = obj.cast::<PyDict>() {
            let table = table_of(d, "")?;
            let text = toml::to_string(&table)
                .map_err(|e| Error::Toml(format!("scenario dict: cannot write it as TOML: {e}")))?;
            return Ok(Self::Text(text));
        }
        if let Ok(s) = obj.cast::<PyString>() {
            return Ok(Self::Path(s.to_cow()?.into_owned()));
        }
        match obj.extract::<PathBuf>() {
            Ok(p) => Ok(Self::Path(p.to_string_lossy().into_owned())),
            Err(_) => Err(Error::Toml(format!(
                "scenario: expected a bundled name, a path or a dict, not {}",
                type_name(obj)
            ))),
        }
    }

    /// Resolves, overrides, validates and (with [`FileCheck::Check`])
    /// imports the RAO files, as `liftsim check` and `liftsim run` do.
    pub fn load(&self, sets: &[String]) -> Result<Scenario> {
        Ok(match self {
            Self::Path(name) => {
                let path = liftsim_scenario::resolve_scenario_path(name)?;
                liftsim_scenario::load_scenario(&path, sets, FileCheck::Check)?
            }
            Self::Text(text) => liftsim_scenario::load_scenario_text(
                text,
                Path::new(DICT_FILE),
                sets,
                FileCheck::Check,
            )?,
        })
    }
}

/// The `set` argument as `--set` strings: `None`, a dict of path -> value
/// (a `str` value is passed as written, as on the command line, so
/// `{"control.mode": "heave"}` works; any other value is written as a
/// TOML literal), or a list of `"key.path=value"` strings.
pub fn sets_from_py(obj: Option<&Bound<'_, PyAny>>) -> Result<Vec<String>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(Vec::new());
    };
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut out = Vec::with_capacity(d.len());
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                Error::Toml(format!(
                    "set: keys are TOML paths such as \"sea.hs_m\", not {}",
                    type_name(&k)
                ))
            })?;
            let value = if let Ok(s) = v.cast::<PyString>() {
                s.to_cow()?.into_owned()
            } else {
                value_of(&v, &key)?.to_string()
            };
            out.push(format!("{key}={value}"));
        }
        return Ok(out);
    }
    if obj.cast::<PyString>().is_ok() {
        return Err(Error::Toml(
            "set: expected a dict {\"sea.hs_m\": 2.5} or a list of \"key.path=value\" strings, \
             not a single string"
                .into(),
        ));
    }
    obj.extract::<Vec<String>>().map_err(|_| {
        Error::Toml(format!(
            "set: expected a dict {{\"sea.hs_m\": 2.5}} or a list of \"key.path=value\" strings, \
             not {}",
            type_name(obj)
        ))
    })
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string())
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// A dict as a TOML table; `path` names it in messages.
fn table_of(d: &Bound<'_, PyDict>, path: &str) -> Result<toml::Table> {
    let mut t = toml::Table::new();
    for (k, v) in d.iter() {
        let key: String = k.extract().map_err(|_| {
            Error::Toml(format!(
                "scenario dict: {}: keys must be strings, not {}",
                if path.is_empty() { "(top level)" } else { path },
                type_name(&k)
            ))
        })?;
        let p = join(path, &key);
        t.insert(key, value_of(&v, &p)?);
    }
    Ok(t)
}

/// A Python value as a TOML value; `path` names it in messages.
fn value_of(v: &Bound<'_, PyAny>, path: &str) -> Result<toml::Value> {
    // bool before int: Python's bool is an int.
    if let Ok(b) = v.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if v.cast::<PyInt>().is_ok() {
        return v.extract::<i64>().map(toml::Value::Integer).map_err(|_| {
            Error::Toml(format!(
                "scenario dict: {path} = {v}: integers must fit in 64 bits"
            ))
        });
    }
    if v.cast::<PyFloat>().is_ok() {
        return Ok(toml::Value::Float(v.extract::<f64>()?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        return Ok(toml::Value::Table(table_of(d, path)?));
    }
    if v.cast::<PyList>().is_ok() || v.cast::<PyTuple>().is_ok() {
        let mut a = Vec::new();
        for (i, item) in v.try_iter()?.enumerate() {
            a.push(value_of(&item?, &format!("{path}[{i}]"))?);
        }
        return Ok(toml::Value::Array(a));
    }
    // numpy scalars and other numbers: integers through __index__, the
    // rest through __float__.
    if v.hasattr("__index__")?
        && let Ok(i) = v.extract::<i64>()
    {
        return Ok(toml::Value::Integer(i));
    }
    if v.hasattr("__float__")?
        && let Ok(x) = v.extract::<f64>()
    {
        return Ok(toml::Value::Float(x));
    }
    if v.hasattr("tolist")? {
        // A numpy array.
        return value_of(&v.call_method0("tolist")?, path);
    }
    Err(Error::Toml(format!(
        "scenario dict: {path} = {}: a {} has no TOML form (use a number, bool, string, \
         list or dict; leave a key out for its default)",
        v.repr().map_or_else(|_| "?".to_string(), |r| r.to_string()),
        type_name(v)
    )))
}
