//! The interface between the campaign machinery and the simulator: a
//! [`CaseRunner`] runs one scenario with overrides and a seed and returns
//! its summary metrics. [`ProcessRunner`] shells out to the `liftsim`
//! binary; the in-process [`super::sim::SimRunner`] calls crate
//! sim-runner directly.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde::Deserialize;

use crate::metrics::RunMetrics;
use crate::timeseries::TimeSeries;

/// Runs one case-seed of a campaign.
///
/// `overrides` are (TOML path, TOML value literal) pairs exactly as
/// `liftsim run --set PATH=VALUE` takes them: the value is a TOML value
/// expression, so numbers are bare (`2.5`), strings are quoted
/// (`"heave"`), arrays are `[1.0, 2.0]`. They come in a fixed order (the
/// campaign's `set` entries, then one per axis) and no path occurs twice.
/// `seed` is the wave realisation seed (< 2^53); the runner writes it to
/// the scenario's seed field itself.
///
/// Must be deterministic (same inputs, bitwise same metrics) and safe to
/// call from many threads at once. An `Err` is recorded as a failed case
/// with that message; the campaign goes on.
pub trait CaseRunner: Sync {
    /// Runs the base scenario with the overrides and seed; returns the
    /// run's metrics.
    fn run(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<RunMetrics, String>;

    /// As [`CaseRunner::run`], and also keeps the run's full output
    /// (time series, plots) in `keep_dir` (`--keep-timeseries`). The
    /// default refuses: override it in runners that can write output.
    fn run_keeping_output(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
        keep_dir: &Path,
    ) -> Result<RunMetrics, String> {
        let _ = (base_scenario, overrides, seed, keep_dir);
        Err("this runner cannot keep time series (--keep-timeseries)".to_owned())
    }

    /// The time series of one case-seed, for the report's plots. The
    /// default refuses: the report then says so in place of the plots.
    fn time_series(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<TimeSeries, String> {
        let _ = (base_scenario, overrides, seed);
        Err("this runner gives no time series".to_owned())
    }
}

/// What the campaign reads of a `summary.json`: the metrics, and the
/// wire's safe working load from the scenario echo.
#[derive(Debug, Deserialize)]
struct SummaryJson {
    #[serde(flatten)]
    metrics: RunMetrics,
    #[serde(default)]
    scenario: Option<ScenarioEcho>,
}

#[derive(Debug, Deserialize)]
struct ScenarioEcho {
    #[serde(default)]
    wire: Option<WireEcho>,
}

#[derive(Debug, Deserialize)]
struct WireEcho {
    #[serde(default)]
    swl_n: Option<f64>,
}

/// The [`RunMetrics`] of a `summary.json` text (the scenario echo's
/// `wire.swl_n` becomes `safe_working_load_n`).
pub fn metrics_of_summary_json(text: &str) -> Result<RunMetrics, String> {
    let s: SummaryJson = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let mut m = s.metrics;
    if m.safe_working_load_n.is_none() {
        m.safe_working_load_n = s.scenario.and_then(|e| e.wire).and_then(|w| w.swl_n);
    }
    Ok(m)
}

/// Runs each case as a child process:
/// `liftsim run BASE --set P=V ... --set SEED_PATH=SEED --out DIR --quiet`,
/// then reads `DIR/summary.json` (DIR is a fresh temporary directory,
/// removed afterwards, or the keep directory).
#[derive(Debug, Clone)]
pub struct ProcessRunner {
    /// The `liftsim` executable.
    pub program: PathBuf,
    /// The scenario TOML path of the wave seed (campaign `paths.seed`).
    pub seed_path: String,
}

impl ProcessRunner {
    /// A runner for `program`, writing the seed to `seed_path`.
    pub fn new(program: impl Into<PathBuf>, seed_path: impl Into<String>) -> Self {
        Self {
            program: program.into(),
            seed_path: seed_path.into(),
        }
    }

    /// The default `liftsim` executable: `$LIFTSIM` if set, else a
    /// `liftsim` next to the running executable (the same cargo target
    /// directory and profile), else the release build in that target
    /// directory (`cargo xtask` runs a debug xtask), else `liftsim` on the
    /// `PATH`.
    pub fn default_program() -> PathBuf {
        if let Some(p) = std::env::var_os("LIFTSIM") {
            return PathBuf::from(p);
        }
        if let Ok(exe) = std::env::current_exe()
            && let Some(dir) = exe.parent()
        {
            let name = format!("liftsim{}", std::env::consts::EXE_SUFFIX);
            for candidate in [dir.join(&name), dir.join("..").join("release").join(&name)] {
                if candidate.is_file() {
                    return candidate;
                }
            }
        }
        PathBuf::from("liftsim")
    }

    fn run_in(
        &self,
        base: &Path,
        overrides: &[(String, String)],
        seed: u64,
        out: &Path,
    ) -> Result<RunMetrics, String> {
        let mut cmd = Command::new(&self.program);
        cmd.arg("run").arg(base);
        for (k, v) in overrides {
            cmd.arg("--set").arg(format!("{k}={v}"));
        }
        cmd.arg("--set").arg(format!("{}={seed}", self.seed_path));
        cmd.arg("--out").arg(out).arg("--quiet");
        let output = cmd
            .output()
            .map_err(|e| format!("cannot start {}: {e}", self.program.display()))?;
        if !output.status.success() {
            let stderr = String::from_utf8_lossy(&output.stderr);
            let msg = stderr.trim();
            return Err(format!(
                "liftsim run exited with {}: {}",
                output.status,
                if msg.is_empty() { "(no message)" } else { msg }
            ));
        }
        let path = out.join("summary.json");
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        metrics_of_summary_json(&text).map_err(|e| format!("{}: {e}", path.display()))
    }
}

impl CaseRunner for ProcessRunner {
    fn run(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
    ) -> Result<RunMetrics, String> {
        let dir = tempfile::tempdir().map_err(|e| format!("temporary directory: {e}"))?;
        self.run_in(base_scenario, overrides, seed, dir.path())
    }

    fn run_keeping_output(
        &self,
        base_scenario: &Path,
        overrides: &[(String, String)],
        seed: u64,
        keep_dir: &Path,
    ) -> Result<RunMetrics, String> {
        self.run_in(base_scenario, overrides, seed, keep_dir)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn template(window: &str) -> String {
        let mut m = crate::synthetic::SyntheticRunner::default()
            .run(Path::new("b"), &[], 1)
            .unwrap();
        m.metrics.payload_residual_window = window.to_owned();
        m.safe_working_load_n = None;
        let mut v = serde_json::to_value(&m).unwrap();
        v["scenario"] = serde_json::json!({"wire": {"swl_n": 2.5e5, "mbl_n": null}, "sea": {}});
        v.to_string()
    }

    #[test]
    fn summary_json_reads_into_typed_metrics() {
        let m = metrics_of_summary_json(&template("w")).unwrap();
        assert_eq!(m.safe_working_load_n, Some(2.5e5));
        assert_eq!(m.metrics.payload_residual_window, "w");
        let e = metrics_of_summary_json("{\"samples\": 3}").unwrap_err();
        assert!(e.contains("missing field"), "{e}");
        assert!(metrics_of_summary_json("true").is_err());
    }

    #[test]
    fn process_runner_reports_a_missing_program() {
        let r = ProcessRunner::new("/nonexistent/liftsim", "sea.seed");
        let e = r.run(Path::new("b.toml"), &[], 1).unwrap_err();
        assert!(e.contains("cannot start"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn process_runner_passes_overrides_and_reads_summary() {
        // A stand-in `liftsim` shell script that echoes its arguments into
        // summary.json, checking the command line the runner builds.
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let script = dir.path().join("liftsim");
        let tpl = dir.path().join("summary.tpl");
        std::fs::write(&tpl, template("ARGS")).unwrap();
        std::fs::write(
            &script,
            format!(
                "#!/bin/sh\n\
                 [ \"$1\" = run ] || exit 3\n\
                 args=\"$*\"\n\
                 while [ $# -gt 0 ]; do if [ \"$1\" = --out ]; then out=$2; fi; shift; done\n\
                 q=$(echo $args | sed 's/\"/Q/g')\n\
                 sed \"s|ARGS|$q|\" {} > \"$out/summary.json\"\n",
                tpl.display()
            ),
        )
        .unwrap();
        std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755)).unwrap();
        let r = ProcessRunner::new(&script, "sea.seed");
        let m = r
            .run(
                Path::new("base.toml"),
                &[
                    ("sea.hs_m".to_owned(), "2.5".to_owned()),
                    ("control.mode".to_owned(), "\"heave\"".to_owned()),
                ],
                42,
            )
            .unwrap();
        let args = m.metrics.payload_residual_window.as_str();
        assert!(
            args.starts_with(
                "run base.toml --set sea.hs_m=2.5 --set control.mode=QheaveQ --set sea.seed=42 --out "
            ),
            "{args}"
        );
        assert!(args.ends_with(" --quiet"), "{args}");
        let fail = dir.path().join("fail");
        std::fs::write(&fail, "#!/bin/sh\necho 'bad field sea.hs_m' >&2\nexit 2\n").unwrap();
        std::fs::set_permissions(&fail, std::fs::Permissions::from_mode(0o755)).unwrap();
        let e = ProcessRunner::new(&fail, "sea.seed")
            .run(Path::new("b.toml"), &[], 1)
            .unwrap_err();
        assert!(e.contains("bad field sea.hs_m"), "{e}");
    }
}
