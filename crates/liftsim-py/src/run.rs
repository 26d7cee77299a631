//! `run`, `check` and `scenarios`: one scenario as `liftsim run`, `liftsim
//! check` and `liftsim scenarios` take it, and the [`NativeRun`] a run
//! returns (its summary as `summary.json`'s text, its time series as
//! `timeseries.csv`'s columns, and `save`, which writes what `liftsim
//! run` writes).

use std::path::PathBuf;

use liftsim_output::{Plots, timeseries_csv, write_run_result};
use liftsim_scenario::{ControllerContext, RunResult, Scenario};
use pyo3::prelude::*;

use crate::controller::PyController;
use crate::error::{Error, Result};
use crate::progress::Progress;
use crate::scenario_arg::{ScenarioArg, sets_from_py};
use crate::table;

/// The result of one run.
#[pyclass(frozen, module = "liftsim._liftsim")]
pub struct NativeRun {
    result: RunResult,
    notes: Vec<String>,
}

#[pymethods]
impl NativeRun {
    /// `summary.json`'s text.
    fn summary_json(&self) -> PyResult<String> {
        self.result
            .summary
            .to_json()
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("summary.json: {e}")))
    }

    /// `timeseries.csv`'s columns as `(name, array)` pairs, from the
    /// file's very text.
    fn columns(&self, py: Python<'_>) -> PyResult<Vec<(String, Py<PyAny>)>> {
        let columns = py.detach(|| -> Result<table::Columns> {
            let csv = timeseries_csv(self.result.samples())?;
            table::parse(&csv, "timeseries.csv")
        })?;
        table::to_python(py, columns)
    }

    /// What loading noted about the scenario (as `liftsim run` prints on
    /// stderr after `note:`).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.notes.clone()
    }

    /// Writes `dir/timeseries.csv`, `dir/summary.json`,
    /// `dir/tension_profile.csv` (with `simulation.profile_depths_m`) and
    /// `dir/plots/` (all or nothing, creating `dir`), as `liftsim run
    /// --out dir`; returns the paths written.
    fn save(&self, py: Python<'_>, dir: PathBuf) -> PyResult<Vec<PathBuf>> {
        Ok(py.detach(|| -> Result<Vec<PathBuf>> {
            std::fs::create_dir_all(&dir)
                .map_err(|e| Error::Io(format!("{}: {e}", dir.display())))?;
            Ok(write_run_result(&dir, &self.result, Plots::Write)?)
        })?)
    }
}

/// The notes of a loaded scenario, as `liftsim` prints them after `note:`.
pub fn notes_of(s: &Scenario) -> Vec<String> {
    let mut notes = s.notes.clone();
    for import in &s.imports {
        for note in &import.provenance.notes {
            notes.push(format!("{}.rao_file: {note}", import.section));
        }
    }
    notes
}

/// Loads a scenario argument with its overrides, with the GIL released.
pub fn load(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    set: Option<&Bound<'_, PyAny>>,
) -> Result<Scenario> {
    let arg = ScenarioArg::from_py(scenario)?;
    let sets = sets_from_py(set)?;
    py.detach(|| arg.load(&sets))
}

/// Runs a scenario: with the stock controller of `[control]`, or with
/// the Python `controller`. `progress` is called with the fraction done.
#[pyfunction]
#[pyo3(signature = (scenario, set = None, controller = None, progress = None))]
pub fn run(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    set: Option<&Bound<'_, PyAny>>,
    controller: Option<&Bound<'_, PyAny>>,
    progress: Option<Py<PyAny>>,
) -> PyResult<NativeRun> {
    let s = load(py, scenario, set)?;
    let notes = notes_of(&s);
    let mut reporter = Progress::new(progress);
    let controller = match controller.filter(|c| !c.is_none()) {
        Some(c) => {
            let ctx = ControllerContext::of(&s).map_err(Error::from)?;
            Some(PyController::new(py, c, &ctx)?)
        }
        None => None,
    };
    let outcome = py.detach(|| match controller {
        None => (
            liftsim_scenario::run_scenario_until(&s, &mut |f| reporter.report(f)),
            None,
        ),
        Some(c) => {
            let mut slot = None;
            let r = liftsim_scenario::run_scenario_with_controller(
                &s,
                Recording {
                    inner: c,
                    slot: &mut slot,
                },
                &mut |f| reporter.report(f),
            );
            (r, slot)
        }
    });
    let (result, controller_error) = outcome;
    if let Some(e) = controller_error {
        return Err(e);
    }
    if let Some(e) = reporter.error {
        return Err(e);
    }
    Ok(NativeRun {
        result: result.map_err(Error::from)?,
        notes,
    })
}

/// A [`PyController`] that hands its exception to `slot` when the engine
/// drops it (the engine owns its controller).
struct Recording<'a> {
    inner: PyController,
    slot: &'a mut Option<PyErr>,
}

impl Drop for Recording<'_> {
    fn drop(&mut self) {
        if let Some(e) = self.inner.error.take() {
            *self.slot = Some(e);
        }
    }
}

impl liftsim_core::control::Controller for Recording<'_> {
    type Report = control::ControlReport;

    fn update(
        &mut self,
        t_s: f64,
        meas: &liftsim_core::control::Measurements,
        op: &liftsim_core::control::OperatorReference,
    ) -> liftsim_core::control::ActuatorCommand {
        self.inner.update(t_s, meas, op)
    }

    fn step_report(&self) -> liftsim_core::control::StepReport {
        self.inner.step_report()
    }

    fn report(&self) -> Self::Report {
        self.inner.report()
    }

    fn mode_name(&self) -> &str {
        self.inner.mode_name()
    }

    fn stop_requested(&self) -> bool {
        self.inner.stop_requested()
    }

    fn reads_wire_angles(&self) -> bool {
        self.inner.reads_wire_angles()
    }
}

/// Resolves and validates a scenario as `liftsim check` does; returns
/// the resolved scenario as JSON text (as echoed in `summary.json`) and
/// the notes.
#[pyfunction]
#[pyo3(signature = (scenario, set = None))]
pub fn check(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<(String, Vec<String>)> {
    let s = load(py, scenario, set)?;
    let json = serde_json::to_string(&s)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("scenario: {e}")))?;
    Ok((json, notes_of(&s)))
}

/// The bundled scenarios as `(name, description)` pairs, as `liftsim
/// scenarios` lists them.
#[pyfunction]
pub fn scenarios() -> Vec<(String, String)> {
    liftsim_scenario::list_bundled()
        .into_iter()
        .map(|b| (b.name, b.description))
        .collect()
}

/// The bundled data directory (`scenarios/`, `vessels/`, `campaigns/`),
/// as `liftsim` finds it (`$LIFTSIM_DATA`, else the data embedded in the
/// module, written out under the user's cache).
#[pyfunction]
pub fn data_dir() -> PathBuf {
    liftsim_scenario::data_dir()
}
