//! One run of a resolved scenario, as a library call: what `liftsim run`,
//! the reference comparison and `cargo xtask sweep` all use.

use sim_runner::engine::{Engine, RunOutput};
use sim_runner::sample::Sample;

use crate::build::{compensated_lift, engine_setup, line_lift};
use crate::summary::CompensatorSummary;
use crate::{Scenario, ScenarioError, Summary};

/// The result of one run: the summary (metrics, timing, scenario echo), the
/// recorded samples, and the engine's full output.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// What `summary.json` holds.
    pub summary: Summary,
    /// The engine's output (samples, slack monitor, saturations, control report).
    pub output: RunOutput,
}

impl RunResult {
    /// The recorded samples.
    pub fn samples(&self) -> &[Sample] {
        &self.output.samples
    }
}

/// Builds and runs `scenario`: on the stock models, or with the
/// compensator of `[compensator]` in the load path. `progress` is called
/// with the fraction done.
pub fn run_scenario(
    scenario: &Scenario,
    progress: &mut dyn FnMut(f64),
) -> Result<RunResult, ScenarioError> {
    let (setup, metrics_cfg) = engine_setup(scenario)?;
    let line = line_lift(scenario, &setup.lift)?;
    let (output, compensator) = match compensated_lift(scenario, setup.lift)? {
        None => match line {
            None => (Engine::new(setup, metrics_cfg)?.run(progress)?, None),
            Some(line) => (
                Engine::new(setup.with_lift(line), metrics_cfg)?.run(progress)?,
                None,
            ),
        },
        Some(lift) => {
            let summary = CompensatorSummary::of(&lift, scenario);
            let engine = Engine::new(setup.with_lift(lift), metrics_cfg)?;
            (engine.run(progress)?, Some(summary))
        }
    };
    let mut summary = Summary::new(
        output.metrics.clone(),
        output.sim_seconds,
        output.wall_seconds,
        scenario.clone(),
    );
    summary.compensator = compensator;
    Ok(RunResult { summary, output })
}
