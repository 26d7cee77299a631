//! The bundled scenarios, loaded and run the way every end-to-end test
//! wants them: by name, with `--set` style overrides, panicking with the
//! scenario's error (a test fixture that does not load is a broken test).

use liftsim_scenario::{
    FileCheck, RunResult, Scenario, ScenarioError, load_scenario, resolve_scenario_path,
    run_scenario,
};

/// Bundled scenario `name` (as `liftsim run NAME`) with the overrides
/// `sets` (as `--set`, e.g. `"control.mode=\"heave\""`).
pub fn bundled(name: &str, sets: &[&str]) -> Scenario {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    try_bundled(name, &sets).unwrap_or_else(|e| panic!("{name} with {sets:?}: {e}"))
}

/// [`bundled`] returning the error, for callers that report it (the
/// examples).
pub fn try_bundled(name: &str, sets: &[String]) -> Result<Scenario, ScenarioError> {
    load_scenario(&resolve_scenario_path(name)?, sets, FileCheck::Check)
}

/// Runs a scenario to its end (no progress callback).
pub fn run(s: &Scenario) -> RunResult {
    run_scenario(s, &mut |_| {}).unwrap_or_else(|e| panic!("run: {e}"))
}

/// [`bundled`], then [`run`].
pub fn bundled_run(name: &str, sets: &[&str]) -> RunResult {
    run(&bundled(name, sets))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_reach_the_scenario() {
        let s = bundled("regular-wave", &["simulation.duration_s=2.0"]);
        assert_eq!(s.simulation.duration_s, 2.0);
    }

    #[test]
    #[should_panic(expected = "no-such-scenario")]
    fn an_unknown_name_panics_naming_it() {
        bundled("no-such-scenario", &[]);
    }
}
