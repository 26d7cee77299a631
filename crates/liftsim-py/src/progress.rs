//! Progress, Ctrl-C and the GIL. Rust runs with the GIL released; every
//! so often (each 1 % of a run's steps, every 0.1 s of a campaign) the
//! binding takes the GIL back for a moment to check for signals
//! (`Python::check_signals`, which runs Python's signal handlers: Ctrl-C
//! raises `KeyboardInterrupt` there) and to call the Python progress
//! callback, then releases it again. A raised exception is kept and stops
//! the work; the caller re-raises it.

use std::ops::ControlFlow;

use pyo3::prelude::*;

/// The progress reporter of one call: an optional Python callable taking
/// the fraction done (`0.0..=1.0`), and the first exception raised while
/// checking signals or calling it.
#[derive(Debug)]
pub struct Progress {
    callback: Option<Py<PyAny>>,
    /// The first exception raised (a signal handler's, e.g.
    /// `KeyboardInterrupt`, or the callback's).
    pub error: Option<PyErr>,
}

impl Progress {
    /// A reporter calling `callback` (none when `None` or Python `None`).
    pub fn new(callback: Option<Py<PyAny>>) -> Self {
        Self {
            callback,
            error: None,
        }
    }

    /// Called with the GIL released: checks for signals and reports
    /// `done`; [`ControlFlow::Break`] once an exception was raised.
    pub fn report(&mut self, done: f64) -> ControlFlow<()> {
        if self.error.is_some() {
            return ControlFlow::Break(());
        }
        let result = Python::attach(|py| -> PyResult<()> {
            py.check_signals()?;
            if let Some(cb) = &self.callback {
                cb.call1(py, (done,))?;
            }
            Ok(())
        });
        match result {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        }
    }
}
